//! The example shell (Table 2) at rest against CalculiX (fixtures `fe/results/shell.csv`, case
//! `fe/cases/shell.toml`: S8R shells, two meshes): the Sanders–Koiter theory within 1.2 % for
//! every bending mode up to 700 Hz and within 1 % for the Love modes n = 2..4 (issue 14); the
//! paper's Love-type twist 8 % too stiff at n = 2; the FE meshes converged.

use tirevib::fe_reference::{self, ShellComparison};

fn rows() -> Vec<ShellComparison> {
    fe_reference::shell_comparison("shell", 0, 700.0).unwrap()
}

#[test]
fn sanders_shell_matches_fe_within_1_2_percent_and_love_modes_within_1_percent() {
    let rows = rows();
    assert!(rows.len() >= 25, "only {} FE modes", rows.len());
    eprintln!("  n  parity         nodes   FE [Hz]  paper [%]  sanders [%]");
    let mut worst = 0.0f64;
    for f in &rows {
        let [ep, es] = f.errors();
        eprintln!(
            "{:3}  {:13} {:5} {:9.3} {:+9.2} {:+10.2}",
            f.n,
            f.parity,
            f.axial_nodes,
            f.fe_hz,
            100.0 * ep,
            100.0 * es
        );
        assert!(es.abs() <= 0.012, "{f:?}: Sanders off by {es}");
        if f.axial_nodes == 1 && (2..=4).contains(&f.n) {
            assert!(es.abs() <= 0.01, "Love n = {}: Sanders off by {es}", f.n);
        }
        worst = worst.max(es.abs());
    }
    eprintln!("worst Sanders error {:.2} %", 100.0 * worst);
    // The numbers: the Love mode n = 2 is 19.071 Hz in FE, the paper's theory gives
    // 20.660 Hz (+8.3 %).
    let love2 = rows.iter().find(|f| f.n == 2 && f.axial_nodes == 1).unwrap();
    assert!((love2.fe_hz - 19.071).abs() < 0.01, "{}", love2.fe_hz);
    assert!(
        (love2.paper_hz - 20.660).abs() < 0.01 && love2.errors()[0] > 0.08,
        "{}",
        love2.paper_hz
    );
}

#[test]
fn fe_shell_meshes_are_converged() {
    for f in rows() {
        let d = (f.fe_hz - f.fe_coarse_hz).abs() / f.fe_hz;
        // Measured ≤ 7.8e-4 (coarse 96 × 16, fine 144 × 24 elements).
        assert!(d <= 1.5e-3, "{f:?}: meshes differ by {d}");
    }
}
