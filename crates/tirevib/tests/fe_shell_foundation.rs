//! The example shell on an elastic foundation (k_z = 1e5, k_φ = 2e4 N/m³), at rest and spinning
//! at 100 and 200 rad/s, against CalculiX (fixtures `fe/results/shell-foundation.csv`, case
//! `fe/cases/shell-foundation.toml`: C3D20R bricks with the centrifugal pre-stress and
//! Coriolis, two meshes): Sanders–Koiter within 0.5 % of every bending mode n ≥ 2 up to 120 Hz,
//! forward and backward; the paper's theory as close for the Rayleigh modes but ≥ 1.5 % too
//! stiff at the n = 2 Love mode at every speed; the FE meshes converged.

use tirevib::fe_reference::{self, ShellComparison};

/// Upper rotating-frame frequency of the comparison [Hz].
const FMAX_HZ: f64 = 120.0;

fn rows() -> Vec<ShellComparison> {
    fe_reference::shell_comparison("shell-foundation", 2, FMAX_HZ).unwrap()
}

#[test]
fn sanders_matches_the_rotating_shell_on_a_foundation_within_half_a_percent() {
    let rows = rows();
    eprintln!("  n  speed  wave      parity         nodes   FE [Hz]  paper [%]  sanders [%]");
    let mut worst = 0.0f64;
    for f in &rows {
        let [ep, es] = f.errors();
        eprintln!(
            "{:3} {:6} {:9} {:13} {:5} {:9.3} {:+9.3} {:+10.3}",
            f.n,
            f.speed_rad_s,
            f.direction,
            f.parity,
            f.axial_nodes,
            f.fe_hz,
            100.0 * ep,
            100.0 * es
        );
        // Measured: Sanders ≤ 0.19 % (n = 4 Love at rest), the paper's Rayleigh modes ≤ 0.09 %.
        assert!(es.abs() <= 0.005, "{f:?}: Sanders off by {es}");
        if f.axial_nodes == 0 {
            assert!(ep.abs() <= 0.005, "{f:?}: paper off by {ep}");
        }
        if f.axial_nodes == 1 && f.n == 2 {
            // Measured +3.10 % (rest), +3.08 / +1.70 % (100 rad/s forward / backward), +1.98 %
            // (200 rad/s forward): the paper's twist term, on a foundation and spinning.
            assert!(ep > 0.015, "{f:?}: paper off by {ep}");
        }
        worst = worst.max(es.abs());
    }
    eprintln!("worst Sanders error {:.3} %", 100.0 * worst);
    // n = 2..4, both parities: standing at rest, forward and backward at 100 rad/s; at 200 rad/s
    // n = 2 forward and n = 3 both ways below 120 Hz. CalculiX's complex-frequency step returned
    // 27 (coarse) and 28 (fine) of the 30 requested modes at 200 rad/s and lacks the n = 2
    // backward pair (the theories: 74.35 and 74.68 Hz), so it is not compared.
    let count = |speed: f64, dir: &str| {
        rows.iter()
            .filter(|f| f.speed_rad_s == speed && f.direction == dir)
            .count()
    };
    assert_eq!(count(0.0, "standing"), 6);
    assert_eq!((count(100.0, "forward"), count(100.0, "backward")), (6, 6));
    assert_eq!((count(200.0, "forward"), count(200.0, "backward")), (4, 2));
    assert_eq!(rows.len(), 24);
}

#[test]
fn fe_shell_foundation_meshes_are_converged() {
    for f in rows() {
        let d = (f.fe_hz - f.fe_coarse_hz).abs() / f.fe_hz;
        // Measured ≤ 1.95e-3 (n = 4 Love at rest; coarse 40 × 2 × 6, fine 60 × 2 × 9 elements),
        // so that the fine mesh is within ≈ 5e-4 (quadratic elements: the difference shrinks
        // as the element size to the 4th power, 1.5⁴ − 1 ≈ 4).
        assert!(d <= 2.5e-3, "{f:?}: meshes differ by {d}");
    }
}
