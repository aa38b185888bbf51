//! The Sanders–Koiter shell theory (`[shell] theory = "sanders"`, beyond the paper): rigid-body
//! motions without strain energy, the exact ring limit, and Rayleigh's inextensional
//! closed forms for a thin free cylinder. (Exact vs Rayleigh–Ritz for this theory is in
//! `shell_completeness.rs`, the comparison with finite elements in `fe_shell.rs`.)

use std::f64::consts::PI;
use tirevib::shell::ritz::{self, RitzOptions};
use tirevib::shell::{spectrum, Kind, Parity, ShellMode, ShellParams, Theory};

fn example() -> ShellParams {
    tirevib::tyre::preset("shell-example").unwrap().tyre.shell.unwrap()
}

fn find(modes: &[ShellMode], n: u32, m: i32) -> f64 {
    let hits: Vec<f64> = modes
        .iter()
        .filter(|x| x.n == n && x.m == m && x.kind == Kind::Bending)
        .map(|x| x.f_hz)
        .collect();
    assert_eq!(hits.len(), 1, "n = {n}, m = {m}: {hits:?}");
    hits[0]
}

/// (K/ρh)/a² [1/s²]: λ = ω²/ω_c² in the nondimensional equations.
fn omega_c2(p: &ShellParams) -> f64 {
    let k = p.youngs_modulus * p.thickness / (1.0 - p.poisson_ratio.powi(2));
    k / (p.density * p.thickness) / p.radius.powi(2)
}

#[test]
fn sanders_has_no_elastic_tilt_at_rest() {
    // The paper's Love-type twist gives the rigid n = 1 tilt a restoring force (2.326 Hz);
    // the Sanders–Koiter twist vanishes for it, so every n = 0 and n = 1 motion below the
    // first elastic mode is rigid (zero frequency), in the exact solver and in Ritz.
    let paper = spectrum(&example(), &[0, 1], 0.0, 50.0).unwrap();
    let tilt: Vec<&ShellMode> = paper.iter().filter(|m| m.kind != Kind::Rigid).collect();
    assert_eq!(tilt.len(), 1, "{tilt:?}");
    assert_eq!((tilt[0].n, tilt[0].parity), (1, Parity::Antisymmetric));
    assert!((tilt[0].f_hz - 2.326).abs() < 1e-3, "{}", tilt[0].f_hz);

    let p = example().with_theory(Theory::Sanders);
    let modes = spectrum(&p, &[0, 1], 0.0, 50.0).unwrap();
    assert!(!modes.is_empty());
    for m in &modes {
        assert_eq!(m.kind, Kind::Rigid, "{m:?}");
        assert_eq!(m.f_hz, 0.0, "{m:?}");
    }
    for n in [0, 1] {
        let r = ritz::spectrum(&p, n, 0.0, 50.0, &RitzOptions::default()).unwrap();
        for m in &r {
            assert!(m.rigid && m.f_hz < 1e-6, "Ritz n = {n}: {m:?}");
        }
    }
    // The first elastic n = 1 mode is far above the paper's tilt.
    let first = spectrum(&p, &[1], 0.0, 2000.0).unwrap();
    let elastic = first
        .iter()
        .filter(|m| m.kind != Kind::Rigid)
        .map(|m| m.f_hz)
        .fold(f64::INFINITY, f64::min);
    assert!(elastic > 100.0, "{elastic}");
}

#[test]
fn sanders_ring_limit_is_the_closed_form() {
    // μ = 0: the x-uniform motions (U = 0, V, W constant) satisfy all four free-edge conditions,
    // so the shell's ring modes are exact for any length. Their twist vanishes in both
    // theories, and the 2×2 problem at α = 0, [(1+β)n² − λ, n(1+βn²); n(1+βn²), 1+βn⁴ − λ],
    // has the closed-form roots λ = (A+C)/2 ∓ √((A−C)²/4 + B²) with
    // AC − B² = βn²(n²−1)² (Flügge's/Sanders' ring: λ₁ ≈ βn²(n²−1)²/(n²+1)).
    for len in [0.2, 1.5] {
        let p = ShellParams {
            poisson_ratio: 0.0,
            length: len,
            ..example()
        }
        .with_theory(Theory::Sanders);
        let wc = omega_c2(&p).sqrt();
        let beta = p.thickness.powi(2) / (12.0 * p.radius.powi(2));
        for n in 0u32..=6 {
            let nn = n as f64;
            let (a, b, c) = (
                (1.0 + beta) * nn * nn,
                nn * (1.0 + beta * nn * nn),
                1.0 + beta * nn.powi(4),
            );
            let disc = ((a - c) * (a - c) / 4.0 + b * b).sqrt();
            let lam = [(a + c) / 2.0 - disc, (a + c) / 2.0 + disc];
            // The lower root from the product form (no cancellation).
            let lam = [beta * nn * nn * (nn * nn - 1.0).powi(2) / lam[1], lam[1]];
            let fmax = 1.01 * lam[1].sqrt() * wc / (2.0 * PI);
            let modes = spectrum(&p, &[n], 0.0, fmax).unwrap();
            for l in lam {
                let f = l.sqrt() * wc / (2.0 * PI);
                if f < 1e-6 {
                    continue; // n = 0 torsion and n = 1 translation: rigid
                }
                let best = modes
                    .iter()
                    .filter(|m| m.parity == Parity::Symmetric)
                    .map(|m| (m.f_hz - f).abs() / f)
                    .fold(f64::INFINITY, f64::min);
                // n = 0 breathing (λ = 1) sits on a root s = 0 of the quartic, where Brent's
                // zero of F is found to ~5e-6 only for the long shell.
                let tol = if n == 0 { 1e-5 } else { 1e-10 };
                assert!(best < tol, "L = {len}, n = {n}: ring {f} Hz, nearest {best:e}");
            }
        }
    }
}

/// Rayleigh's inextensional Rayleigh (W = cos nφ) and Love (W = (x/a) cos nφ) frequencies of a
/// free cylinder [Hz], with the twist t of the inextensional Love field U = −1/n²,
/// V = −ξ/n, W = ξ: the Rayleigh quotient is
/// ω² = ω_R² [1 + 3(1−μ) t²/(2(n²−1)²ℓ²)] / [1 + 3/(n²(n²+1)ℓ²)], ℓ = L/2a,
/// ω_R² = β ω_c² n²(n²−1)²/(n²+1). Sanders: t = 2(n²−1)/n, which is Rayleigh's classical
/// factor 1 + 24(1−μ)a²/(n²L²); the paper's twist: t = (2n²−1)/n.
fn inextensional(p: &ShellParams, n: u32, twist: f64) -> (f64, f64) {
    let nn = n as f64;
    let mu = p.poisson_ratio;
    let beta = p.thickness.powi(2) / (12.0 * p.radius.powi(2));
    let l = p.length / (2.0 * p.radius);
    let r2 = beta * omega_c2(p) * nn * nn * (nn * nn - 1.0).powi(2) / (nn * nn + 1.0);
    let love2 = r2 * (1.0 + 3.0 * (1.0 - mu) * twist * twist / (2.0 * (nn * nn - 1.0).powi(2) * l * l))
        / (1.0 + 3.0 / (nn * nn * (nn * nn + 1.0) * l * l));
    (r2.sqrt() / (2.0 * PI), love2.sqrt() / (2.0 * PI))
}

#[test]
fn thin_shell_tends_to_rayleighs_inextensional_modes() {
    // As h → 0 the membrane stiffness dominates and the free cylinder's lowest modes become
    // inextensional: the exact Rayleigh (m = −1) and Love (m = 0) frequencies tend to the
    // Rayleigh quotients above, each theory to its own twist. The gap shrinks with h.
    for n in [2u32, 3, 4] {
        let nn = n as f64;
        let mut last = [f64::INFINITY; 4];
        for h in [2e-3, 5e-4, 1.25e-4] {
            let base = ShellParams {
                thickness: h,
                ..example()
            };
            let mut gaps = [0.0; 4];
            for (k, (th, twist)) in [
                (Theory::Sanders, 2.0 * (nn * nn - 1.0) / nn),
                (Theory::Paper, (2.0 * nn * nn - 1.0) / nn),
            ]
            .into_iter()
            .enumerate()
            {
                let p = base.with_theory(th);
                let (fr, fl) = inextensional(&p, n, twist);
                let modes = spectrum(&p, &[n], 0.0, 1.2 * fl.max(fr)).unwrap();
                let (er, el) = (find(&modes, n, -1), find(&modes, n, 0));
                // Rayleigh quotients are upper bounds.
                assert!(
                    er <= fr * (1.0 + 1e-9) && el <= fl * (1.0 + 1e-9),
                    "{th:?} n={n} h={h}: {er} {fr} {el} {fl}"
                );
                gaps[2 * k] = 1.0 - er / fr;
                gaps[2 * k + 1] = 1.0 - el / fl;
                println!("{th:?} n={n} h={h}: Rayleigh {er:.4} / {fr:.4} Hz, Love {el:.4} / {fl:.4} Hz");
            }
            for k in 0..4 {
                assert!(gaps[k] < last[k], "n={n} h={h}: gaps {gaps:?} after {last:?}");
            }
            last = gaps;
        }
        for g in last {
            assert!(g < 0.01, "n={n}: {last:?}");
        }
    }
}
