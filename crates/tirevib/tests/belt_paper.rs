//! The full belt + sidewall model against the features the paper fitted (Section 4) and the
//! closed forms of Appendix A.

use num_complex::Complex64 as C64;
use std::f64::consts::TAU;
use tirevib::belt::closed_form::bending_branch_frequency;
use tirevib::belt::peaks::{find_peaks, Peak};
use tirevib::belt::sweep::{frequency_grid, map, Probe};
use tirevib::belt::{solve, BeltModel, BeltParams, Component, FrequencyContext, SidewallForm, SidewallParams};

fn preset(name: &str) -> (BeltParams, SidewallParams) {
    let t = tirevib::tyre::preset(name).unwrap().tyre;
    (t.belt.unwrap(), t.sidewall.unwrap())
}

fn fig13() -> (BeltParams, SidewallParams) {
    preset("wrangler-fig13")
}

/// The isotropic Fig. 9 set (caption): R_s = 0.104 m, unscaled sidewall mass.
fn fig9() -> (BeltParams, SidewallParams) {
    preset("wrangler-fig9")
}

/// The Fig. 10 matched curve: Fig. 9 set with R_s = 0.095 m.
fn fig10() -> (BeltParams, SidewallParams) {
    preset("wrangler-fig10")
}

fn central(dir: Component) -> Probe {
    Probe {
        force: dir,
        force_at: 0.0,
        response: dir,
        response_at: 0.0,
    }
}

fn mobility(m: &BeltModel, p: &Probe, n: i64, f: f64) -> C64 {
    let w = TAU * f;
    let ctx = FrequencyContext::new(m, w).unwrap();
    C64::new(0.0, w)
        * solve(m, &ctx, n, p.force, p.force_at)
            .unwrap()
            .displacement(p.response, p.response_at)
}

fn peaks(m: &BeltModel, p: &Probe, n: i64, fmax: f64, df: f64) -> Vec<Peak> {
    let f = frequency_grid(fmax, df);
    let y = map(m, p, &[n], &f, None).unwrap();
    let v: Vec<f64> = y[0].iter().map(|z| z.norm()).collect();
    find_peaks(|x| mobility(m, p, n, x).norm(), &f, &v)
}

fn peak_in(p: &[Peak], lo: f64, hi: f64) -> Peak {
    let inside: Vec<&Peak> = p.iter().filter(|q| q.f_hz > lo && q.f_hz < hi).collect();
    assert_eq!(inside.len(), 1, "expected one peak in ({lo}, {hi}) Hz: {p:?}");
    *inside[0]
}

/// Section 4.2.1: the n = 0 circumferential (rigid-rotation) peak at 53.5 Hz, whose half-power
/// bandwidth gives η_θ = 0.04.
#[test]
fn n0_circumferential_peak_at_53_5_hz_with_eta_0_04() {
    let (b, s) = fig13();
    let m = BeltModel::new(&b, &s, 0.0).unwrap();
    let p = peak_in(
        &peaks(&m, &central(Component::Circumferential), 0, 150.0, 0.5),
        40.0,
        70.0,
    );
    assert!((p.f_hz - 53.5).abs() < 0.5, "{p:?}");
    assert!((p.loss_factor.unwrap() - 0.04).abs() < 1e-3, "{p:?}");
}

/// Section 4.2.6: with b11 = 13.5 N m (Fig. 13 set) the second n = 0 peak moves to the
/// measured 520 Hz.
#[test]
fn fig13_second_n0_peak_520_hz() {
    let (b, s) = fig13();
    let m = BeltModel::new(&b, &s, 0.0).unwrap();
    let p = peak_in(&peaks(&m, &central(Component::Radial), 0, 700.0, 1.0), 450.0, 650.0);
    assert!((p.f_hz - 520.0).abs() < 5.0, "{p:?}");
}

/// Section 4.2.5 / Fig. 10: the n = 1 radial bounce at 87 Hz with R_s = 0.095 m, and higher
/// with the original R_s = 0.104 m.
#[test]
fn n1_bounce_at_87_hz_with_rs_0_095() {
    let (b, s) = fig10();
    let m = BeltModel::new(&b, &s, 0.0).unwrap();
    let p = peak_in(&peaks(&m, &central(Component::Radial), 1, 150.0, 1.0), 60.0, 120.0);
    assert!((p.f_hz - 87.0).abs() < 1.0, "{p:?}");
    let (b, s) = fig9();
    let m = BeltModel::new(&b, &s, 0.0).unwrap();
    let q = peak_in(&peaks(&m, &central(Component::Radial), 1, 150.0, 1.0), 60.0, 120.0);
    assert!(q.f_hz > p.f_hz + 3.0, "R_s = 0.104 m: {q:?} vs {p:?}");
}

/// Section 4.2.4 / Fig. 9: breathing peak at 376 Hz, second n = 0 peak at 540 Hz.
#[test]
fn fig9_breathing_376_hz_and_second_n0_peak_540_hz() {
    let (b, s) = fig9();
    let m = BeltModel::new(&b, &s, 0.0).unwrap();
    let p = peaks(&m, &central(Component::Radial), 0, 700.0, 1.0);
    let br = peak_in(&p, 300.0, 450.0);
    let second = peak_in(&p, 450.0, 650.0);
    assert!((br.f_hz - 376.0).abs() < 4.0, "{br:?}");
    assert!((second.f_hz - 540.0).abs() < 4.0, "{second:?}");
}

/// Section 4.2.6 / Fig. 13: the n = 1 peak between 400 and 500 Hz sits at 450 Hz.
#[test]
fn fig13_n1_second_peak_450_hz() {
    let (b, s) = fig13();
    let m = BeltModel::new(&b, &s, 0.0).unwrap();
    let p = peak_in(&peaks(&m, &central(Component::Radial), 1, 600.0, 1.0), 400.0, 500.0);
    assert!((p.f_hz - 450.0).abs() < 5.0, "{p:?}");
}

/// Section 4.2.3: for large n the first bending branch approaches the flat-plate Eq (75),
/// M ω² = b22 (n/R)⁴ + t_i (n/R)², from above (width and sidewalls add stiffness).
#[test]
fn bending_branch_approaches_flat_plate_eq_75() {
    let (b, s) = fig13();
    let m = BeltModel::new(&b, &s, 0.0).unwrap();
    let t_i = b.pressure * b.radius;
    let eq75 = |n: u32| bending_branch_frequency(b.mass_per_area, b.b22, t_i, b.radius, n);
    let mut last = f64::INFINITY;
    for n in [12u32, 16, 20] {
        let f75 = eq75(n);
        let p = peaks(&m, &central(Component::Radial), n as i64, 1.25 * f75, 1.0);
        let first = p.first().expect("a bending peak");
        let excess = first.f_hz / f75 - 1.0;
        assert!(
            excess > 0.0 && excess < 0.07,
            "n={n}: {} Hz vs Eq 75 {f75} Hz",
            first.f_hz
        );
        assert!(excess < last, "n={n}: excess {excess} does not decrease");
        last = excess;
    }
    assert!(last < 0.03, "n = 20 still {last} above Eq 75");
}

/// Appendix A.2: at n = 0 and rest the circumferential motion decouples (Eq 77) and with the
/// springs k_θ (Eq 68) it is a string on springs: v̂ = C v_L(l_<) v_R(l_>) with
/// v_L = cos κ(l + b/2) + (k_θ/(B34 κ)) sin κ(l + b/2), v_R likewise from +b/2, κ² of Eq (84),
/// C = −1/(R B34 W), W the Wronskian; W = 0 for symmetric modes is Eq (85).
#[test]
fn n0_circumferential_response_equals_closed_form() {
    for form in [SidewallForm::Paper, SidewallForm::Consistent] {
        let (b, mut s) = fig13();
        s.form = form;
        let m = BeltModel::new(&b, &s, 0.0).unwrap();
        let r = b.radius;
        let half = 0.5 * b.width;
        let b34 = C64::new(b.g12, b.g12 * b.eta_a)
            + C64::new(9.0 * b.h12 / (16.0 * r * r), 9.0 * b.h12 / (16.0 * r * r) * b.eta_b)
            + m.belt.si;
        let kt = C64::new(s.k_theta, s.k_theta * s.eta_theta);
        for f in [10.0, 53.5, 200.0, 900.0] {
            let w = TAU * f;
            let kappa = (b.mass_per_area * w * w / b34).sqrt();
            let g = kt / (b34 * kappa);
            let vl = |l: f64| {
                (
                    (kappa * (l + half)).cos() + g * (kappa * (l + half)).sin(),
                    kappa * (-(kappa * (l + half)).sin() + g * (kappa * (l + half)).cos()),
                )
            };
            let vr = |l: f64| {
                (
                    (kappa * (half - l)).cos() + g * (kappa * (half - l)).sin(),
                    -kappa * (-(kappa * (half - l)).sin() + g * (kappa * (half - l)).cos()),
                )
            };
            let ctx = FrequencyContext::new(&m, w).unwrap();
            for (ld, lr) in [(0.0, 0.0), (0.06, 0.0), (-0.03, 0.09), (0.1005, -0.1005)] {
                let (l0, l0p) = vl(ld);
                let (r0, r0p) = vr(ld);
                let wr = l0 * r0p - l0p * r0;
                let c = -1.0 / (r * b34 * wr);
                let exact = if lr <= ld { c * vl(lr).0 * r0 } else { c * l0 * vr(lr).0 };
                let got = solve(&m, &ctx, 0, Component::Circumferential, ld)
                    .unwrap()
                    .displacement(Component::Circumferential, lr);
                assert!(
                    (got - exact).norm() < 1e-10 * exact.norm(),
                    "{form:?} f={f} ld={ld} lr={lr}: {got} vs {exact}"
                );
                // No radial or axial motion at n = 0 from a circumferential force.
                let w_r = solve(&m, &ctx, 0, Component::Circumferential, ld)
                    .unwrap()
                    .displacement(Component::Radial, lr);
                assert!(w_r.norm() < 1e-12 * exact.norm());
            }
        }
    }
}

/// Rotation (Coriolis 2MΩ∂t, MΩ² and t_i = p_iR + MΩ²R²) splits the n = ±1 bounce in the
/// rotating frame by about 2Ω·n/(n² + 1) = Ω rad/s, as for a rotating ring (Tielking's
/// p = 2Ωs/(s² + 1) ± p̄), the forward wave (n = −1 with e^{i(ωt + nθ)}) being the lower.
#[test]
fn rotation_splits_the_bounce_like_a_rotating_ring() {
    let (mut b, s) = fig13();
    b.circumferential_tension = None;
    let speed = 50.0;
    let m = BeltModel::new(&b, &s, speed).unwrap();
    let fwd = peak_in(&peaks(&m, &central(Component::Radial), -1, 150.0, 1.0), 60.0, 120.0);
    let bwd = peak_in(&peaks(&m, &central(Component::Radial), 1, 150.0, 1.0), 60.0, 120.0);
    let split = bwd.f_hz - fwd.f_hz;
    let ring = speed / std::f64::consts::PI;
    assert!(
        split > 0.0 && (split / ring - 1.0).abs() < 0.1,
        "split {split} Hz vs ring {ring} Hz"
    );
}

#[test]
fn settings_check_their_ranges_and_entry_functions_follow_them() {
    use tirevib::belt::{self, BeltSettings, BeltTyre, Component};
    let e = BeltSettings::default()
        .fmax_hz(100.0)
        .unwrap()
        .df_hz(200.0)
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        r#"df_hz = "200" is invalid: allowed range [1e-6, 100] Hz (and <= fmax_hz)"#
    );
    assert_eq!(
        e.for_options(&[("df_hz", "--df"), ("fmax_hz", "--fmax")]).to_string(),
        r#"--df = "200" is invalid: allowed range [1e-6, 100] Hz (and <= --fmax)"#
    );
    assert!(BeltSettings::default().nmax(2001).is_err());
    assert!(BeltSettings::default().n(&[3000]).is_err());
    assert!(BeltSettings::default().theta_deg(&[400.0]).is_err());
    let tyre = BeltTyre::from_tyre(&tirevib::tyre::preset("wrangler-fig13").unwrap().tyre).unwrap();
    let off = BeltSettings::default().force_at_m(1.0);
    assert!(off
        .check(&tyre.belt)
        .unwrap_err()
        .to_string()
        .starts_with("force_at_m = \"1\""));
    // map = the sweep of the orders 0..N at rest; the θ = 0 mobility is their synthesis.
    let s = BeltSettings::default()
        .nmax(4)
        .unwrap()
        .fmax_hz(200.0)
        .unwrap()
        .df_hz(20.0)
        .unwrap()
        .force(Component::Radial)
        .theta_deg(&[0.0])
        .unwrap();
    let m = belt::map(&tyre, &s, None).unwrap();
    assert_eq!(
        (m.n.clone(), m.mobility.shape()),
        ((0..=4).collect::<Vec<i64>>(), (5, 10))
    );
    let model = tyre.model(0.0).unwrap();
    let direct = belt::sweep::map(&model, &s.probe(), &m.n, &m.f_hz, None).unwrap();
    assert_eq!(tirevib::grid::Grid::from_rows(direct), m.mobility);
    let y = belt::point_mobility(&model, &s.probe(), 2, m.f_hz[3]).unwrap();
    assert_eq!(y, m.mobility[(2, 3)]);
    let r = belt::mobility(&tyre, &s, None).unwrap();
    let k = 5;
    let synth =
        (m.mobility[(0, k)] + 2.0 * (1..=4).map(|i| m.mobility[(i, k)]).sum::<tirevib::C64>()) / std::f64::consts::TAU;
    assert!((r.mobility[(0, k)] - synth).norm() <= 1e-12 * synth.norm());
    let imp = belt::impulse(&tyre, &s, None).unwrap();
    assert_eq!(imp.velocity.shape(), (1, 20));
}

/// The automatic N of `belt::mobility`: doubled from the settings' N until every angle's
/// truncation change meets the tolerance (or the cap is reached, reported as not converged);
/// the sums equal those of that N given; bad tolerances and caps are refused by name.
#[test]
fn automatic_nmax_meets_its_tolerance() {
    use tirevib::belt::{self, BeltSettings, BeltTyre, NmaxSelection};
    let tyre = BeltTyre::from_tyre(&tirevib::tyre::preset("wrangler-fig13").unwrap().tyre).unwrap();
    let base = BeltSettings::default()
        .fmax_hz(200.0)
        .unwrap()
        .df_hz(4.0)
        .unwrap()
        .theta_deg(&[0.0, 180.0])
        .unwrap()
        .nmax(8)
        .unwrap();
    let auto = base.clone().auto_nmax(0.02, 512).unwrap();
    let r = belt::mobility(&tyre, &auto, None).unwrap();
    let NmaxSelection::Auto {
        converged,
        tried,
        tolerance,
        cap,
    } = &r.nmax_selection
    else {
        panic!("{:?}", r.nmax_selection)
    };
    assert_eq!((*tolerance, *cap), (0.02, 512));
    assert!(*converged);
    assert!(
        r.truncation_change.iter().all(|&c| c <= 0.02),
        "{:?}",
        r.truncation_change
    );
    assert_eq!(tried[0].0, 8);
    assert!(tried.len() >= 2, "N = 8 is not converged: {tried:?}");
    assert!(tried[..tried.len() - 1].iter().all(|t| t.1 > 0.02), "{tried:?}");
    assert_eq!(tried.last().unwrap().0, r.nmax);
    let given = belt::mobility(&tyre, &base.clone().nmax(r.nmax).unwrap(), None).unwrap();
    assert_eq!(given.nmax_selection, NmaxSelection::Given);
    assert_eq!(given.mobility, r.mobility, "bit for bit");
    assert_eq!(given.truncation_change, r.truncation_change);

    // The cap reached first: not converged, N = the cap (each doubling limited to it).
    let capped = belt::mobility(&tyre, &base.clone().auto_nmax(1e-6, 20).unwrap(), None).unwrap();
    let NmaxSelection::Auto { converged, tried, .. } = &capped.nmax_selection else {
        panic!()
    };
    assert!(!*converged);
    assert_eq!(tried.iter().map(|t| t.0).collect::<Vec<_>>(), vec![8, 16, 20]);
    assert_eq!(capped.nmax, 20);

    for (tol, cap, field) in [
        (0.0, 100, "nmax_tolerance"),
        (f64::NAN, 100, "nmax_tolerance"),
        (2.0, 100, "nmax_tolerance"),
        (0.01, 0, "nmax_cap"),
        (0.01, 5000, "nmax_cap"),
    ] {
        let e = base.clone().auto_nmax(tol, cap).unwrap_err().to_string();
        assert!(e.contains(field), "{e}");
    }
    // A cap below the first N tried: refused by the builder (N set first) or by `check` (N
    // raised after the cap).
    let e = base.clone().auto_nmax(0.01, 4).unwrap_err().to_string();
    assert_eq!(
        e,
        r#"nmax_cap = "4" is invalid: allowed range [8, 2000] (at least the first N tried, 8)"#
    );
    let late = BeltSettings::default().nmax(1).unwrap().auto_nmax(0.01, 4).unwrap();
    let e = late.clone().nmax(8).unwrap().check(&tyre.belt).unwrap_err().to_string();
    assert_eq!(
        e,
        r#"nmax_cap = "4" is invalid: allowed range [8, 2000] (at least the first N tried, 8)"#
    );
    let e = late.nmax(0).unwrap().check(&tyre.belt).unwrap_err().to_string();
    assert_eq!(
        e,
        r#"nmax = "0" is invalid: the automatic choice of N starts at N >= 1"#
    );
}
