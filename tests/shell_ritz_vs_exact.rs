//! Completeness of the exact shell solver, proved with the independent Rayleigh–Ritz solver:
//! the same list of modes (none missing, none spurious) and the same frequencies.

use tirevib::shell::ritz::{spectra, RitzMode, RitzOptions};
use tirevib::shell::{spectrum, EdgeConditions, Kind, Parity, ShellMode, ShellParams};

fn example() -> ShellParams {
    ShellParams {
        radius: 0.1,
        thickness: 0.002,
        length: 0.2,
        poisson_ratio: 0.45,
        density: 1452.0,
        youngs_modulus: 0.45e9,
        foundation_radial: 0.0,
        foundation_tangential: 0.0,
        pressure: 0.0,
        axial_tension: 0.0,
        edge_conditions: EdgeConditions::Paper,
    }
}

/// A tyre-like shell with every term non-zero.
fn tyre_like(edges: EdgeConditions) -> ShellParams {
    ShellParams {
        radius: 0.3,
        thickness: 0.01,
        length: 0.18,
        poisson_ratio: 0.3,
        density: 1100.0,
        youngs_modulus: 1.5e8,
        foundation_radial: 1.0e6,
        foundation_tangential: 4.0e5,
        pressure: 2.0e5,
        axial_tension: 3.0e4,
        edge_conditions: edges,
    }
}

/// Compare both solvers for n in `ns`; returns the largest relative difference. The exact
/// solver lists a standing mode once (ω ≥ 0) when the problem is even in ω (Ω = 0 or n = 0).
fn compare(p: &ShellParams, ns: &[u32], speed: f64, fmax: f64) -> f64 {
    let exact = spectrum(p, ns, speed, fmax).unwrap();
    let ritz = spectra(p, ns, speed, fmax, &RitzOptions::default()).unwrap();
    let mut worst: f64 = 0.0;
    for &n in ns {
        let even = speed == 0.0 || n == 0;
        for sym in [true, false] {
            let parity = if sym { Parity::Symmetric } else { Parity::Antisymmetric };
            let mut e: Vec<&ShellMode> = exact.iter().filter(|m| m.n == n && m.parity == parity).collect();
            e.sort_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s));
            let mut r: Vec<&RitzMode> = ritz
                .iter()
                .filter(|m| m.n == n && m.symmetric == sym && (!even || m.omega_rad_s >= 0.0))
                .collect();
            r.sort_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s));
            let ew: Vec<f64> = e.iter().map(|m| m.omega_rad_s).collect();
            let rw: Vec<f64> = r.iter().map(|m| m.omega_rad_s).collect();
            // A mode within 1e-6 of fmax may fall on either side in one solver.
            let near_edge = |w: f64| (w.abs() / (2.0 * std::f64::consts::PI) - fmax).abs() < 1e-6 * fmax;
            let ew: Vec<f64> = ew.into_iter().filter(|w| !near_edge(*w)).collect();
            let rw: Vec<f64> = rw.into_iter().filter(|w| !near_edge(*w)).collect();
            assert_eq!(
                ew.len(),
                rw.len(),
                "Ω = {speed}, n = {n}, {parity}: exact {ew:?}\nritz {rw:?}"
            );
            for ((a, b), (em, rm)) in ew.iter().zip(&rw).zip(e.iter().zip(&r)) {
                assert_eq!(
                    em.kind == Kind::Rigid,
                    rm.rigid,
                    "Ω = {speed}, n = {n}: {em:?} vs {rm:?}"
                );
                assert_eq!(rm.omega_im_rad_s, 0.0);
                let d = (a - b).abs() / a.abs().max(1e-9);
                assert!(d <= 1e-5, "Ω = {speed}, n = {n}, {parity}: exact {a} vs ritz {b}");
                if a.abs() > 1e-6 {
                    worst = worst.max(d);
                }
            }
        }
    }
    worst
}

#[test]
fn example_shell_same_modes_at_0_100_200_rad_s() {
    let ns: Vec<u32> = (0..=16).collect();
    for speed in [0.0, 100.0, 200.0] {
        let worst = compare(&example(), &ns, speed, 1500.0);
        eprintln!("example shell, Ω = {speed} rad/s: largest relative difference {worst:e}");
    }
}

#[test]
fn tyre_like_shell_same_modes_both_edge_forms() {
    let ns: Vec<u32> = (0..=12).collect();
    for edges in [EdgeConditions::Paper, EdgeConditions::Natural] {
        for speed in [0.0, 150.0] {
            let worst = compare(&tyre_like(edges), &ns, speed, 600.0);
            eprintln!("tyre-like {edges:?}, Ω = {speed} rad/s: largest relative difference {worst:e}");
        }
    }
}
