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
        for m in ritz_modes.iter().filter(|m| m.symmetric == symmetric) {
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
