//! Exact solver against the independent Rayleigh–Ritz solver (`shell::ritz`): the same list of
//! modes (none missing, none extra) and ≤ 1e-5 relative agreement.

use std::f64::consts::PI;
use tirevib::shell::ritz::{self, RitzOptions};
use tirevib::shell::{spectrum, Direction, EdgeConditions, ShellParams};

fn example() -> ShellParams {
    tirevib::tyre::preset("shell-example").unwrap().tyre.shell.unwrap()
}

fn tyre_like(edges: EdgeConditions) -> ShellParams {
    ShellParams::tyre_like(edges)
}

/// Signed ω [rad/s] of every exact mode of one (n, parity): a standing mode stands for ±ω.
fn exact_omegas(p: &ShellParams, n: u32, speed: f64, fmax: f64, symmetric: bool) -> Vec<f64> {
    let mut out = Vec::new();
    for m in spectrum(p, &[n], speed, fmax).unwrap() {
        if (m.parity == tirevib::shell::Parity::Symmetric) != symmetric {
            continue;
        }
        out.push(m.omega_rad_s);
        if m.direction == Direction::Standing && m.omega_rad_s != 0.0 {
            out.push(-m.omega_rad_s);
        }
    }
    out.sort_by(f64::total_cmp);
    out
}

/// Compare one (shell, n, speed): returns the number of modes compared. Ritz eigenvalues with
/// a non-zero imaginary part (the non-self-adjoint paper form with N_x,i ≠ 0) are not real
/// natural frequencies and are counted separately.
fn compare(p: &ShellParams, n: u32, speed: f64, fmax: f64) -> (usize, usize, f64) {
    let wmax = 2.0 * PI * fmax;
    let ritz_modes = ritz::spectrum(p, n, speed, fmax, &RitzOptions::default()).unwrap();
    let mut compared = 0;
    let mut complex = 0;
    let mut worst = 0.0f64;
    for symmetric in [true, false] {
        let mut r: Vec<f64> = Vec::new();
        for m in ritz_modes.iter().filter(|m| m.parity.is_symmetric() == symmetric) {
            if m.omega_im_rad_s.abs() > 1e-6 * m.omega_rad_s.abs().max(1.0) {
                complex += 1;
                continue;
            }
            r.push(m.omega_rad_s);
        }
        // Stay clear of the window edge, where rounding decides membership.
        let inside = |w: &f64| w.abs() < wmax * (1.0 - 1e-6);
        let mut r: Vec<f64> = r.into_iter().filter(inside).collect();
        r.sort_by(f64::total_cmp);
        let e: Vec<f64> = exact_omegas(p, n, speed, fmax, symmetric)
            .into_iter()
            .filter(inside)
            .collect();
        assert_eq!(
            e.len(),
            r.len(),
            "n={n} speed={speed} symmetric={symmetric}\n exact {e:?}\n ritz  {r:?}"
        );
        for (a, b) in e.iter().zip(&r) {
            let scale = a.abs().max(2.0 * PI);
            assert!(
                (a - b).abs() <= 1e-5 * scale,
                "n={n} speed={speed} sym={symmetric}: exact {a} ritz {b}"
            );
            worst = worst.max((a - b).abs() / scale);
        }
        compared += e.len();
    }
    (compared, complex, worst)
}

#[test]
fn example_shell_same_modes_as_ritz_at_0_100_200_rad_s() {
    let p = example();
    let (mut total, mut worst) = (0, 0.0f64);
    for speed in [0.0, 100.0, 200.0] {
        for n in 0..=16 {
            let (c, _, w) = compare(&p, n, speed, 1500.0);
            total += c;
            worst = worst.max(w);
        }
    }
    println!("example shell: {total} modes compared, worst relative difference {worst:.2e}");
    assert!(total > 500, "{total}");
}

#[test]
fn tyre_like_shell_same_modes_as_ritz_both_edge_forms() {
    for edges in [EdgeConditions::Natural, EdgeConditions::Paper] {
        let p = tyre_like(edges);
        let (mut total, mut complex, mut worst) = (0, 0, 0.0f64);
        for speed in [0.0, 150.0] {
            for n in [0, 1, 2, 5, 9, 14] {
                let (c, x, w) = compare(&p, n, speed, 400.0);
                total += c;
                complex += x;
                worst = worst.max(w);
            }
        }
        println!("tyre-like {edges:?}: {total} modes compared, {complex} complex Ritz eigenvalues skipped, worst relative difference {worst:.2e}");
        assert!(total > 50, "{edges:?}: {total}");
    }
}

/// The Sanders–Koiter theory (`theory = "sanders"`) in both solvers: the exact characteristic
/// function (its own matrix and edge resultants) and the Ritz energy (its own twist) must give
/// the same modes to round-off, as the paper form does; with every term present (foundation,
/// pressure, axial pre-tension, rotation) in both edge forms.
#[test]
fn sanders_theory_same_modes_as_ritz() {
    use tirevib::shell::Theory;
    let p = example().with_theory(Theory::Sanders);
    let (mut total, mut worst) = (0, 0.0f64);
    for speed in [0.0, 100.0, 200.0] {
        for n in 0..=16 {
            let (c, _, w) = compare(&p, n, speed, 1500.0);
            total += c;
            worst = worst.max(w);
        }
    }
    println!("example shell, Sanders: {total} modes compared, worst relative difference {worst:.2e}");
    assert!(total > 500, "{total}");
    assert!(worst < 1e-9, "{worst:e}");
    for edges in [EdgeConditions::Natural, EdgeConditions::Paper] {
        let p = tyre_like(edges).with_theory(Theory::Sanders);
        let (mut total, mut worst) = (0, 0.0f64);
        for speed in [0.0, 150.0] {
            for n in [0, 1, 2, 5, 9, 14] {
                let (c, _, w) = compare(&p, n, speed, 400.0);
                total += c;
                worst = worst.max(w);
            }
        }
        println!("tyre-like {edges:?}, Sanders: {total} modes compared, worst relative difference {worst:.2e}");
        assert!(total > 50, "{edges:?}: {total}");
        assert!(worst < 1e-9, "{edges:?}: {worst:e}");
    }
}

/// `verify` recovers a mode the scan did not report: remove one mode from the exact spectrum
/// (forward, backward, and standing, bending and in-plane) and the Ritz bracket must bring it
/// back with the same frequency, labels and place in the list.
#[test]
fn verify_recovers_a_removed_mode_from_its_ritz_bracket() {
    use tirevib::shell::{verify, Kind};
    let p = example();
    let mut cases = 0;
    for (ns, speed, pick) in [
        (vec![3u32], 100.0, Direction::Forward),
        (vec![3], 100.0, Direction::Backward),
        (vec![0, 9], 0.0, Direction::Standing),
        (vec![0], 150.0, Direction::Standing),
    ] {
        let full = spectrum(&p, &ns, speed, 1500.0).unwrap();
        for kind in [Kind::Bending, Kind::InPlane] {
            let Some(k) = full.iter().rposition(|m| m.direction == pick && m.kind == kind) else {
                continue;
            };
            let mut modes = full.clone();
            let removed = modes.remove(k);
            cases += 1;
            let v = verify(&p, &mut modes, &ns, speed, 1500.0).unwrap();
            assert!(v.mismatches.is_empty(), "{:?}", v.mismatches);
            assert_eq!(v.recovered.len(), 1, "{removed:?}: {:?}", v.recovered);
            let r = &v.recovered[0];
            assert_eq!((r.n, r.parity), (removed.n, removed.parity));
            assert!(
                (r.f_hz - removed.f_hz).abs() <= 1e-12 * removed.f_hz,
                "{r:?} vs {removed:?}"
            );
            assert!((r.ritz_hz.abs() - removed.f_hz).abs() <= 1e-5 * removed.f_hz);
            assert_eq!(modes.len(), full.len());
            for (a, b) in modes.iter().zip(&full) {
                assert_eq!(
                    (a.n, a.m, a.parity, a.direction, a.kind),
                    (b.n, b.m, b.parity, b.direction, b.kind)
                );
                assert!((a.f_hz - b.f_hz).abs() <= 1e-12 * b.f_hz.max(1.0));
            }
        }
    }
    assert!(cases >= 7, "{cases} cases");
    // Nothing removed: nothing recovered.
    let mut modes = spectrum(&p, &[5], 200.0, 1500.0).unwrap();
    let v = verify(&p, &mut modes, &[5], 200.0, 1500.0).unwrap();
    assert!(v.recovered.is_empty() && v.mismatches.is_empty() && v.compared > 10);
    // The modes of another speed are refused rather than mislabelled.
    let mut mixed = spectrum(&p, &[5], 0.0, 600.0).unwrap();
    mixed.extend(spectrum(&p, &[5], 100.0, 600.0).unwrap());
    assert!(verify(&p, &mut mixed, &[5], 100.0, 600.0).is_err());
}

/// The paper's edge conditions with N_x,i ≠ 0 are not self-adjoint: this shell has a complex
/// pair near 887.48 ± 0.38i Hz (n = 4, antisymmetric, 34.2 rad/s). `verify` refines the Ritz
/// estimate on the exact characteristic function: the exact zero agrees with Ritz to 1e-5,
/// is a zero to round-off, and its conjugate is one too. The natural (self-adjoint) form of
/// the same shell has no complex eigenvalue.
#[test]
fn verify_refines_complex_eigenvalues_of_the_paper_form() {
    use tirevib::shell::{characteristic, verify, Coeffs, Freq, Parity};
    let p = ShellParams {
        radius: 0.3546,
        thickness: 0.0011,
        length: 0.8558,
        poisson_ratio: 0.2074,
        density: 1200.0,
        youngs_modulus: 0.5e9,
        foundation_radial: 66724.0,
        foundation_tangential: 15751.0,
        pressure: 4362.0,
        axial_tension: 5115.0,
        edge_conditions: EdgeConditions::Paper,
        theory: Default::default(),
    };
    let speed = 34.2;
    let mut modes = spectrum(&p, &[4], speed, 1500.0).unwrap();
    let v = verify(&p, &mut modes, &[4], speed, 1500.0).unwrap();
    assert!(v.mismatches.is_empty(), "{:?}", v.mismatches);
    let cm: Vec<_> = v
        .complex_modes
        .iter()
        .filter(|c| (c.f_hz - 887.48).abs() < 0.05)
        .collect();
    assert_eq!(cm.len(), 1, "{:?}", v.complex_modes);
    let cm = cm[0];
    assert_eq!(cm.parity, Parity::Antisymmetric);
    assert!((cm.omega_im_rad_s / (2.0 * PI) - 0.384).abs() < 0.01, "{cm:?}");
    let d = (cm.omega_rad_s - cm.ritz_omega_rad_s).hypot(cm.omega_im_rad_s - cm.ritz_omega_im_rad_s);
    assert!(d <= 1e-5 * cm.omega_rad_s.abs(), "{cm:?}");
    let c = Coeffs::new(&p, speed);
    let f = |re: f64, im: f64| {
        let w = tirevib::C64::new(re, im) / c.omega_c;
        characteristic(&c, 4, Parity::Antisymmetric, Freq::complex(&c, w))
            .unwrap()
            .0
            .norm()
    };
    let (re, im) = (cm.omega_rad_s, cm.omega_im_rad_s);
    let nearby = f(re + 1e-3 * im, im);
    for s in [1.0, -1.0] {
        assert!(f(re, s * im) <= 1e-8 * nearby, "F = {} vs {nearby}", f(re, s * im));
    }
    let natural = ShellParams {
        edge_conditions: EdgeConditions::Natural,
        theory: Default::default(),
        ..p
    };
    let mut modes = spectrum(&natural, &[4], speed, 1500.0).unwrap();
    let v = verify(&natural, &mut modes, &[4], speed, 1500.0).unwrap();
    assert!(
        v.mismatches.is_empty() && v.complex_ritz == 0 && v.complex_modes.is_empty(),
        "{v:?}"
    );
}

/// Regression: a close pair of zeros (3.4 Hz apart, one scan cell is 8.2 Hz here) in the last
/// cell below fmax was missed, because the hidden-pair test looks for a minimum of |F| at an
/// interior grid point and the grid ended at fmax. The scan now runs two cells past fmax;
/// `verify` (which found the pair from its Ritz brackets) now has nothing to recover.
#[test]
fn a_close_pair_just_below_fmax_is_found_by_the_scan() {
    use tirevib::shell::{verify, Parity};
    let p = ShellParams {
        radius: 0.09456860605890538,
        thickness: 0.002490781270718103,
        length: 0.09977329776654065,
        poisson_ratio: 0.4623954549932364,
        density: 1200.0,
        youngs_modulus: 0.5e9,
        foundation_radial: 231828.53562448814,
        foundation_tangential: 32271.09721685738,
        pressure: 169081.70810222,
        axial_tension: 47.07418560378818,
        edge_conditions: EdgeConditions::Natural,
        theory: Default::default(),
    };
    let speed = 162.83244629700346;
    let mut modes = spectrum(&p, &[1], speed, 1500.0).unwrap();
    for f in [1495.6937713164295, 1499.0711994828616] {
        assert!(
            modes
                .iter()
                .any(|m| m.parity == Parity::Symmetric && (m.f_hz - f).abs() <= 1e-9 * f),
            "{f} Hz missing"
        );
    }
    let v = verify(&p, &mut modes, &[1], speed, 1500.0).unwrap();
    assert!(v.recovered.is_empty() && v.mismatches.is_empty(), "{v:?}");
}

/// The paper form can also diverge: at rest this shell (N_x,i = 14 349 N/m) has a purely
/// imaginary pair ω = ±202.60i rad/s (32.245 Hz) for n = 2, antisymmetric. The secant
/// refinement, which used to stop with an error when two values in F's round-off noise were
/// equal, now settles on it.
#[test]
fn verify_refines_a_divergence_of_the_paper_form_at_rest() {
    use tirevib::shell::{verify, Parity};
    let p = ShellParams {
        radius: 0.06603344524342554,
        thickness: 0.0008424245147857813,
        length: 0.12349560201226685,
        poisson_ratio: 0.45149341203641824,
        density: 1200.0,
        youngs_modulus: 0.5e9,
        foundation_radial: 586141.0385117915,
        foundation_tangential: 39886.59797137102,
        pressure: 32270.52356068023,
        axial_tension: 14348.837894612441,
        edge_conditions: EdgeConditions::Paper,
        theory: Default::default(),
    };
    let mut modes = spectrum(&p, &[2], 0.0, 1500.0).unwrap();
    let v = verify(&p, &mut modes, &[2], 0.0, 1500.0).unwrap();
    assert!(v.mismatches.is_empty(), "{:?}", v.mismatches);
    let d: Vec<_> = v
        .complex_modes
        .iter()
        .filter(|c| c.parity == Parity::Antisymmetric && c.omega_rad_s.abs() <= 1e-6 * c.omega_im_rad_s)
        .collect();
    assert_eq!(d.len(), 1, "{:?}", v.complex_modes);
    assert!(
        (d[0].omega_im_rad_s - 202.60266725645468).abs() <= 1e-6 * 202.6,
        "{:?}",
        d[0]
    );
}

/// Random shells (a fixed sequence, so the run is reproducible), every term present and both
/// edge forms, n = 0..16 up to 1.5 kHz: the scan alone must give the Ritz list — nothing for
/// `verify` to recover, no mismatch. (Two sweeps of 60 such shells, 25 434 and 25 158 signed
/// frequencies, were run the same way when the scan was last changed.)
#[test]
fn random_shells_need_no_recovery() {
    use tirevib::shell::verify;
    let mut seed = 20261213u64;
    let mut rnd = move || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let ns: Vec<u32> = (0..=16).collect();
    let mut compared = 0;
    for k in 0..6 {
        let a = 0.05 + 0.35 * rnd();
        let p = ShellParams {
            radius: a,
            thickness: (0.003 + 0.027 * rnd()) * a,
            length: (0.5 + 2.5 * rnd()) * a,
            poisson_ratio: 0.2 + 0.29 * rnd(),
            density: 1200.0,
            youngs_modulus: 0.5e9,
            foundation_radial: 1e6 * rnd(),
            foundation_tangential: 1e5 * rnd(),
            pressure: 2e5 * rnd(),
            axial_tension: 2e4 * rnd(),
            edge_conditions: if k % 2 == 0 {
                EdgeConditions::Natural
            } else {
                EdgeConditions::Paper
            },
            theory: Default::default(),
        };
        let speed = if k < 2 { 0.0 } else { 200.0 * rnd() };
        let mut modes = spectrum(&p, &ns, speed, 1500.0).unwrap();
        let v = verify(&p, &mut modes, &ns, speed, 1500.0).unwrap();
        assert!(
            v.recovered.is_empty() && v.mismatches.is_empty(),
            "{p:?} at {speed}: {v:?}"
        );
        assert!(v.max_rel_diff <= 1e-8, "{p:?}: {}", v.max_rel_diff);
        compared += v.compared;
    }
    assert!(compared > 1500, "{compared}");
}

/// A long shell (L = 20a) has dense axial spectra: its axial modes of one n crowd together
/// near the bottom of each branch. With the grid density of a short shell the scan missed
/// 28 of 443 modes at rest and 62 of 426 at 100 rad/s (n = 1..12, 500 Hz); the grid is now
/// refined by L/2a, and the scan alone gives the Ritz list.
#[test]
fn long_shell_dense_spectrum_needs_no_recovery() {
    use tirevib::shell::verify;
    let p = ShellParams {
        length: 2.0,
        ..example()
    };
    let ns: Vec<u32> = (2..=8).collect();
    for speed in [0.0, 100.0] {
        let mut modes = spectrum(&p, &ns, speed, 400.0).unwrap();
        let v = verify(&p, &mut modes, &ns, speed, 400.0).unwrap();
        assert!(v.mismatches.is_empty(), "{:?}", v.mismatches);
        assert!(
            v.recovered.is_empty(),
            "{} recovered: {:?}",
            v.recovered.len(),
            v.recovered
        );
        assert!(v.compared > 150, "{}", v.compared);
    }
}

/// At low speed the space-fixed n = 1 translation (a defective double eigenvalue at ω = Ω) is
/// split by the Ritz linearisation into a pair wider than 1 % of Ω (0.45 Ω at 1 rad/s), which
/// the Ritz solver did not recognise as one eigenvalue: its convergence check then failed and
/// `--verify` stopped with an error for n = 1 at 0 < Ω ≲ 60 rad/s. Now the pair is merged.
#[test]
fn verify_works_for_the_n1_translation_at_low_speed() {
    use tirevib::shell::verify;
    let p = example();
    for speed in [1.0, 10.0, 30.0, 50.0] {
        let mut modes = spectrum(&p, &[1], speed, 1500.0).unwrap();
        let v = verify(&p, &mut modes, &[1], speed, 1500.0).unwrap();
        assert!(v.mismatches.is_empty() && v.recovered.is_empty(), "{speed}: {v:?}");
        let r = ritz::spectrum(&p, 1, speed, 1500.0, &RitzOptions::default()).unwrap();
        let t: Vec<_> = r.iter().filter(|m| m.rigid && m.omega_rad_s != 0.0).collect();
        assert_eq!(t.len(), 1, "{speed}: {t:?}");
        assert!((t[0].omega_rad_s - speed).abs() <= 1e-8 * speed, "{:?}", t[0]);
        assert_eq!(t[0].multiplicity, 2);
    }
}
