//! The independent Rayleigh–Ritz solver of the free-edge shell (`shell::ritz`): paper values,
//! convergence, closed-form limits and invariants.

use std::f64::consts::PI;
use tirevib::shell::ritz::{omegas_at_order, spectra, spectrum, RitzMode, RitzOptions};
use tirevib::shell::Parity;
use tirevib::shell::{EdgeConditions, ShellParams};

/// Table 2 of the paper (preset `shell-example`).
fn example() -> ShellParams {
    tirevib::tyre::preset("shell-example").unwrap().tyre.shell.unwrap()
}

fn tyre_like(edges: EdgeConditions) -> ShellParams {
    ShellParams::tyre_like(edges)
}

fn opts() -> RitzOptions {
    RitzOptions::default()
}

/// Positive-ω, non-rigid modes of one parity, ascending.
fn positive(modes: &[RitzMode], symmetric: bool) -> Vec<f64> {
    let mut f: Vec<f64> = modes
        .iter()
        .filter(|m| m.parity.is_symmetric() == symmetric && !m.rigid && m.omega_rad_s > 0.0)
        .map(|m| m.f_hz)
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

#[test]
fn paper_love_n9_and_rayleigh_n16_at_rest() {
    // Fig. 3: the paper's 0.1 Hz scan brackets [455.1, 455.2) and [1437.5, 1437.6).
    let love = positive(&spectrum(&example(), 9, 0.0, 1500.0, &opts()).unwrap(), false)[0];
    assert!((455.1..455.2).contains(&love), "Love m = 0, n = 9: {love} Hz");
    let rayleigh = positive(&spectrum(&example(), 16, 0.0, 1500.0, &opts()).unwrap(), true)[0];
    assert!(
        (1437.5..1437.6).contains(&rayleigh),
        "Rayleigh m = -1, n = 16: {rayleigh} Hz"
    );
}

#[test]
fn converges_with_order_to_1e7_on_the_example_shell() {
    // The error of the Love n = 9 mode against a high-degree reference falls geometrically.
    let reference = omegas_at_order(&example(), 9, 0.0, 600.0, 60, Parity::Antisymmetric).unwrap();
    let love_ref = reference.iter().copied().find(|w| *w > 0.0).unwrap();
    let mut errs = Vec::new();
    for order in [8, 12, 16, 20, 24] {
        let w = omegas_at_order(&example(), 9, 0.0, 600.0, order, Parity::Antisymmetric).unwrap();
        let love = w.iter().copied().find(|w| *w > 0.0).unwrap();
        // Ritz values of the self-adjoint problem are upper bounds.
        assert!(love >= love_ref * (1.0 - 1e-13), "order {order}");
        errs.push((love - love_ref) / love_ref);
    }
    for p in errs.windows(2) {
        assert!(p[1] < 0.2 * p[0] || p[1] < 1e-12, "not converging fast: {errs:?}");
    }
}

#[test]
fn adaptive_spectrum_agrees_with_degree_60_for_n_0_to_16_at_three_speeds() {
    // Every mode up to 1.5 kHz, n = 0..16, Ω = 0, 100, 200 rad/s: the adaptive solver (two
    // degrees agreeing to 1e-9) against a fixed degree-60 solution, same list, ≤ 1e-7.
    let ns: Vec<u32> = (0..=16).collect();
    for speed in [0.0, 100.0, 200.0] {
        let all = spectra(&example(), &ns, speed, 1500.0, &opts()).unwrap();
        for &n in &ns {
            convergence_check(&all, n, speed);
        }
    }
}

fn convergence_check(all: &[RitzMode], n: u32, speed: f64) {
    let modes: Vec<RitzMode> = all.iter().filter(|m| m.n == n).copied().collect();
    {
        for sym in [true, false] {
            let got: Vec<f64> = {
                let mut v: Vec<f64> = modes
                    .iter()
                    .filter(|m| m.parity.is_symmetric() == sym && m.omega_rad_s.abs() > 1e-3)
                    .map(|m| m.omega_rad_s)
                    .collect();
                v.sort_by(f64::total_cmp);
                v
            };
            let want: Vec<f64> = omegas_at_order(&example(), n, speed, 1500.0, 60, Parity::from_symmetric(sym))
                .unwrap()
                .into_iter()
                .filter(|w| w.abs() > 1e-3)
                .collect();
            assert_eq!(got.len(), want.len(), "n = {n} sym = {sym}: {got:?} vs {want:?}");
            for (g, w) in got.iter().zip(&want) {
                assert!(((g - w) / w).abs() <= 1e-7, "n = {n}: {g} vs {w}");
            }
        }
    }
}

#[test]
fn rest_spectra_are_symmetric_in_omega_and_rigid_modes_are_flagged() {
    for n in 0..=16u32 {
        let modes = spectrum(&example(), n, 0.0, 1500.0, &opts()).unwrap();
        for sym in [true, false] {
            let mut pos: Vec<f64> = modes
                .iter()
                .filter(|m| m.parity.is_symmetric() == sym && !m.rigid && m.omega_rad_s > 0.0)
                .map(|m| m.omega_rad_s)
                .collect();
            let mut neg: Vec<f64> = modes
                .iter()
                .filter(|m| m.parity.is_symmetric() == sym && !m.rigid && m.omega_rad_s < 0.0)
                .map(|m| -m.omega_rad_s)
                .collect();
            pos.sort_by(f64::total_cmp);
            neg.sort_by(f64::total_cmp);
            assert_eq!(pos.len(), neg.len(), "n = {n}");
            for (a, b) in pos.iter().zip(&neg) {
                assert!((a - b).abs() <= 1e-10 * a, "n = {n}: {a} vs {b}");
            }
        }
        assert!(modes.iter().all(|m| m.omega_im_rad_s == 0.0 && m.residual < 1e-12));
        let rigid: Vec<&RitzMode> = modes.iter().filter(|m| m.rigid).collect();
        match n {
            // Torsion (V = const, symmetric class) and axial translation (U = const).
            0 => assert_eq!(
                rigid.iter().map(|m| m.parity.is_symmetric()).collect::<Vec<_>>(),
                [true, false]
            ),
            // Transverse translation. The tilt is not free in this Love-type model: Eq (29)
            // gives it T_xφ = βK/a ≠ 0, a 2.33 Hz antisymmetric mode.
            1 => {
                assert!(rigid.len() == 1 && rigid[0].parity.is_symmetric());
                let tilt = positive(&modes, false)[0];
                assert!((tilt - 2.3259).abs() < 1e-3, "{tilt}");
            }
            _ => assert!(rigid.is_empty()),
        }
        for m in &rigid {
            assert_eq!(m.multiplicity, 2);
        }
    }
}

#[test]
fn rotation_splits_forward_and_backward_and_keeps_space_fixed_translation() {
    let speed = 200.0;
    let modes = spectrum(&example(), 1, speed, 1500.0, &opts()).unwrap();
    // n = 1 without foundation: a translation fixed in space is a double root at ω = +Ω.
    let fixed = modes
        .iter()
        .find(|m| (m.omega_rad_s - speed).abs() < 1e-9 * speed)
        .unwrap();
    assert!(fixed.parity.is_symmetric() && fixed.multiplicity == 2 && fixed.rigid && fixed.f_fixed_hz < 1e-6);
    // n = 2: forward (ω < 0) and backward branches differ.
    let modes = spectrum(&example(), 2, speed, 1500.0, &opts()).unwrap();
    let fwd = modes
        .iter()
        .filter(|m| m.omega_rad_s < 0.0 && m.parity.is_symmetric())
        .map(|m| -m.omega_rad_s);
    let bwd = modes
        .iter()
        .filter(|m| m.omega_rad_s > 0.0 && m.parity.is_symmetric())
        .map(|m| m.omega_rad_s);
    let f0 = fwd.fold(f64::INFINITY, f64::min);
    let b0 = bwd.fold(f64::INFINITY, f64::min);
    assert!((f0 - b0).abs() > 0.1 * b0, "{f0} vs {b0}");
}

#[test]
fn natural_equals_paper_without_pretension() {
    let mut p = tyre_like(EdgeConditions::Paper);
    p.axial_tension = 0.0;
    let mut q = p;
    q.edge_conditions = EdgeConditions::Natural;
    for n in [0u32, 3, 7] {
        let a = spectrum(&p, n, 120.0, 400.0, &opts()).unwrap();
        let b = spectrum(&q, n, 120.0, 400.0, &opts()).unwrap();
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(x.parity.is_symmetric(), y.parity.is_symmetric());
            assert!((x.omega_rad_s - y.omega_rad_s).abs() <= 1e-12 * x.omega_rad_s.abs().max(1.0));
        }
    }
}

#[test]
fn radial_foundation_shifts_omega_squared_by_kz_over_rho_h() {
    // First order (Hellmann–Feynman): δ(ω²) = (k_z/ρh) · (radial share of ∫ρh|q|²); the
    // n = 0 torsion modes (W ≡ 0) do not move at all.
    let p0 = example();
    let rho_h = p0.density * p0.thickness;
    let base = spectrum(&p0, 0, 0.0, 1200.0, &opts()).unwrap();
    let kz = 1.0e4; // tiny: δω/ω ~ 1e-4
    let mut p1 = p0;
    p1.foundation_radial = kz;
    let shifted = spectrum(&p1, 0, 0.0, 1200.0, &opts()).unwrap();
    let b: Vec<&RitzMode> = base.iter().filter(|m| m.omega_rad_s > 0.0).collect();
    let s: Vec<&RitzMode> = shifted.iter().filter(|m| m.omega_rad_s > 0.0).collect();
    assert_eq!(b.len(), s.len());
    let mut breathing = false;
    for (x, y) in b.iter().zip(&s) {
        let d = y.omega_rad_s.powi(2) - x.omega_rad_s.powi(2);
        let predicted = kz / rho_h * x.mass_share_w;
        assert!(
            (d - predicted).abs() <= 1e-3 * kz / rho_h,
            "{} Hz: {d} vs {predicted}",
            x.f_hz
        );
        breathing |= x.mass_share_w > 0.8;
    }
    assert!(breathing);
    // A stiff foundation (δω/ω ~ 1): by Weyl's inequality every eigenvalue ω_k² of a class
    // rises by at most k_z/ρh, and the breathing mode by nearly that much.
    let kz = 2.0e8;
    p1.foundation_radial = kz;
    let stiff = spectrum(&p1, 0, 0.0, 3000.0, &opts()).unwrap();
    let mut largest: f64 = 0.0;
    for sym in [true, false] {
        let lo: Vec<f64> = positive_omegas(&base, sym);
        let hi: Vec<f64> = positive_omegas(&stiff, sym);
        assert!(hi.len() >= lo.len());
        for (a, b) in lo.iter().zip(&hi) {
            let d = b * b - a * a;
            assert!(d >= -1e-9 * a * a && d <= kz / rho_h * (1.0 + 1e-9), "{a} -> {b}");
            largest = largest.max(d);
        }
    }
    assert!(largest >= 0.85 * kz / rho_h, "{largest} vs {}", kz / rho_h);
}

fn positive_omegas(modes: &[RitzMode], symmetric: bool) -> Vec<f64> {
    positive(modes, symmetric).iter().map(|f| 2.0 * PI * f).collect()
}

#[test]
fn pretension_paper_form_is_not_self_adjoint_but_reported_honestly() {
    let paper = tyre_like(EdgeConditions::Paper);
    let natural = tyre_like(EdgeConditions::Natural);
    let a = spectrum(&paper, 4, 0.0, 300.0, &opts()).unwrap();
    let b = spectrum(&natural, 4, 0.0, 300.0, &opts()).unwrap();
    // The natural (dead-load) problem is self-adjoint: real, ± symmetric.
    assert!(b.iter().all(|m| m.omega_im_rad_s == 0.0));
    // The paper form at rest: eigenvalues come as ±ω and conjugate pairs; whatever is
    // complex is reported with its imaginary part.
    for m in &a {
        let partner = a.iter().any(|o| {
            (o.omega_rad_s + m.omega_rad_s).abs() <= 1e-9 * m.f_hz.max(1.0)
                && (o.omega_im_rad_s.abs() - m.omega_im_rad_s.abs()).abs() <= 1e-9 * m.f_hz.max(1.0)
        });
        assert!(partner, "{m:?}");
        assert!(m.residual < 1e-10);
    }
    // The two forms differ strongly for a tyre-like pre-tension (N_x a²/D ≈ 200 here).
    let fa = positive(&a, true)[0];
    let fb = positive(&b, true)[0];
    assert!((fa - fb).abs() > 1e-3 * fb, "{fa} vs {fb}");
}

#[test]
fn tyre_like_shell_rotating_converges() {
    for edges in [EdgeConditions::Paper, EdgeConditions::Natural] {
        // n = 12 has its lowest mode near 0.55 kHz (hoop tension a·p0 dominates).
        for n in [0u32, 1, 2, 6, 9] {
            let modes = spectrum(&tyre_like(edges), n, 150.0, 500.0, &opts()).unwrap();
            assert!(!modes.is_empty(), "{edges:?} n = {n}");
            for m in &modes {
                assert!(m.rel_change <= 1e-9 && m.residual < 1e-10, "{m:?}");
                assert!(m.f_hz <= 500.0);
                assert!((m.f_hz - m.omega_rad_s.hypot(m.omega_im_rad_s) / (2.0 * PI)).abs() < 1e-9 * m.f_hz.max(1.0));
            }
        }
    }
}

#[test]
fn bad_input_is_rejected_with_the_field_named() {
    let mut p = example();
    p.poisson_ratio = 0.7;
    let e = spectrum(&p, 2, 0.0, 1000.0, &opts()).unwrap_err().to_string();
    assert!(e.contains("shell.poisson_ratio") && e.contains("0.7"), "{e}");
    let e = spectrum(&example(), 2, 0.0, -1.0, &opts()).unwrap_err().to_string();
    assert!(e.contains("fmax_hz"), "{e}");
    let e = spectrum(&example(), 2, f64::NAN, 100.0, &opts())
        .unwrap_err()
        .to_string();
    assert!(e.contains("speed_rad_s"), "{e}");
    let bad = RitzOptions { order: 3, ..opts() };
    assert!(spectrum(&example(), 2, 0.0, 100.0, &bad).is_err());
}

/// Close distinct eigenvalues must not be merged into one "defective" double eigenvalue:
/// shells found by the property test below, checked against the exact solver.
#[test]
fn close_distinct_eigenvalues_are_not_merged() {
    let cases = [
        // (radius, h/a, L/a, mu, p0, N_x,i/(E h), n, fmax)
        (
            0.05,
            0.01153119485168439,
            2.60656423373951,
            0.0,
            222558.12653390088,
            0.0,
            2u32,
            2300.0,
        ),
        (
            0.05,
            0.022887423106960434,
            2.955321574629619,
            0.40792841882439845,
            162418.4383830188,
            0.004604349416227544,
            9,
            2400.0,
        ),
    ];
    for (radius, h_ratio, l_ratio, mu, p0, nx_ratio, n, fmax) in cases {
        let e = 2e8;
        let h = radius * h_ratio;
        let p = ShellParams {
            radius,
            thickness: h,
            length: radius * l_ratio,
            poisson_ratio: mu,
            density: 1200.0,
            youngs_modulus: e,
            foundation_radial: 0.0,
            foundation_tangential: 0.0,
            pressure: p0,
            axial_tension: nx_ratio * e * h,
            edge_conditions: EdgeConditions::Natural,
            theory: Default::default(),
        };
        let ritz = spectrum(&p, n, 0.0, fmax, &opts()).unwrap();
        let exact = tirevib::shell::spectrum(&p, &[n], 0.0, fmax).unwrap();
        for m in ritz.iter().filter(|m| !m.rigid && m.omega_rad_s > 0.0) {
            assert_eq!(m.multiplicity, 1, "{m:?}");
            assert!(m.residual < 1e-10, "{m:?}");
            let nearest = exact
                .iter()
                .map(|x| (x.f_hz - m.f_hz).abs())
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest <= 1e-6 * m.f_hz,
                "Ritz {} Hz has no exact partner ({nearest} Hz off)",
                m.f_hz
            );
        }
    }
}

mod invariants {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 12, .. ProptestConfig::default() })]

        /// Random valid shells with dead-load edges at rest: a self-adjoint problem, so every
        /// eigenvalue is real, ±ω come in pairs, and each refined pair has a tiny residual.
        #[test]
        fn self_adjoint_rest_spectra_are_real_and_paired(
            radius in 0.05f64..0.5,
            h_ratio in 0.005f64..0.05,
            l_ratio in 0.3f64..3.0,
            mu in 0.0f64..0.49,
            kz in 0.0f64..1e7,
            kphi in 0.0f64..1e6,
            p0 in 0.0f64..3e5,
            nx_ratio in -0.002f64..0.01,
            n in 0u32..10,
        ) {
            let e = 2e8;
            let h = radius * h_ratio;
            let p = ShellParams {
                radius,
                thickness: h,
                length: radius * l_ratio,
                poisson_ratio: mu,
                density: 1200.0,
                youngs_modulus: e,
                foundation_radial: kz,
                foundation_tangential: kphi,
                pressure: p0,
                axial_tension: nx_ratio * e * h,
                edge_conditions: EdgeConditions::Natural,
                theory: Default::default(),
            };
            // Up to about twice the shell's membrane ring frequency c/(2πa).
            let fmax = 2.0 * (e / 1200.0).sqrt() / (2.0 * PI * radius);
            let modes = spectrum(&p, n, 0.0, fmax, &opts()).unwrap();
            for m in &modes {
                prop_assert_eq!(m.omega_im_rad_s, 0.0);
                prop_assert!(m.residual < 1e-10, "{:?}", m);
                let paired = modes.iter().any(|o| {
                    o.parity.is_symmetric() == m.parity.is_symmetric()
                        && (o.omega_rad_s + m.omega_rad_s).abs() <= 1e-9 * m.f_hz.max(1e-3)
                });
                prop_assert!(paired || m.rigid, "{:?}", m);
            }
        }
    }
}
