//! Where thin-shell theory ends: the example shell with h/a = 0.005, 0.02, 0.05 and 0.1 at rest
//! against CalculiX (cases `fe/cases/shell-thin.toml`, `shell.toml`, `shell-thick.toml`,
//! `shell-thicker.toml`; S8R shells for the two thin ones, C3D20R bricks, 2 through the
//! thickness, for the thick ones). The Sanders–Koiter error of the Rayleigh and Love modes
//! n = 2..4 grows with h/a (transverse shear and rotary inertia, which neither thin-shell theory
//! has); it is within 0.5 % at h/a ≤ 0.02 and beyond 1 % for every mode n ≥ 3 at h/a = 0.1.

use tirevib::fe_reference::{self, ThicknessComparison};

/// Rayleigh (m = −1) and Love (m = 0) modes, n = 2..4.
const PAIRS: &[(u32, i32)] = &[(2, -1), (2, 0), (3, -1), (3, 0), (4, -1), (4, 0)];

fn rows() -> Vec<ThicknessComparison> {
    fe_reference::thickness_study(PAIRS).unwrap()
}

#[test]
fn sanders_error_grows_with_thickness_and_is_below_half_a_percent_for_thin_shells() {
    let rows = rows();
    assert_eq!(rows.len(), 4 * PAIRS.len());
    eprintln!("   h/a   n   m    FE [Hz]  paper [%]  sanders [%]");
    for r in &rows {
        let [ep, es] = r.errors();
        eprintln!(
            "{:6.3} {:3} {:3} {:10.3} {:+9.2} {:+10.2}",
            r.h_over_a,
            r.n,
            r.m,
            r.fe_hz,
            100.0 * ep,
            100.0 * es
        );
    }
    for &(n, m) in PAIRS {
        let e: Vec<(f64, f64)> = rows
            .iter()
            .filter(|r| (r.n, r.m) == (n, m))
            .map(|r| (r.h_over_a, r.errors()[1]))
            .collect();
        let ha: Vec<f64> = e.iter().map(|x| x.0).collect();
        assert!(
            ha.iter()
                .zip([0.005, 0.02, 0.05, 0.1])
                .all(|(a, b)| (a - b).abs() < 1e-12),
            "{ha:?}"
        );
        // Thin: within 0.5 % (measured −0.14 … +0.25 %; at h/a = 0.005 the FE meshes themselves
        // differ by up to 0.28 %).
        for &(ha, x) in &e[..2] {
            assert!(x.abs() <= 0.005, "n = {n}, m = {m}, h/a = {ha}: Sanders off by {x}");
        }
        // Thick: the theory is too stiff, and more so the thicker the shell.
        assert!(
            e[3].1 > e[2].1 && e[2].1 > e[1].1.abs().max(e[0].1.abs()),
            "n = {n}, m = {m}: errors {e:?}"
        );
        // At h/a = 0.1 (measured): Rayleigh n = 2, 3, 4 +0.55, +1.58, +3.05 %, Love +1.74, +2.59,
        // +3.92 %.
        if n >= 3 {
            assert!(
                e[3].1 > 0.01,
                "n = {n}, m = {m}: Sanders off by only {} at h/a = 0.1",
                e[3].1
            );
        }
    }
}

#[test]
fn fe_thickness_meshes_are_converged() {
    for r in rows() {
        let d = (r.fe_hz - r.fe_coarse_hz).abs() / r.fe_hz;
        // Measured ≤ 2.8e-3 (h/a = 0.005, n = 4 Love; 48 × 6 and 72 × 9 S8R), ≤ 2.2e-3 for the
        // thick shells (h/a = 0.05, n = 4 Love), ≤ 3e-5 for the example shell.
        assert!(d <= 3e-3, "{r:?}: meshes differ by {d}");
    }
}
