//! The example shell (Table 2) at rest against CalculiX (fixtures `fe/results/shell.csv`, case
//! `fe/cases/shell.toml`: S8R shells, two meshes): the Sanders–Koiter theory within 1.2 % for
//! every bending mode up to 700 Hz and within 1 % for the Love modes n = 2..4 (issue 14); the
//! paper's Love-type twist 8 % too stiff at n = 2; the FE meshes converged.

use tirevib::fe_reference::{self, FeMode};
use tirevib::shell::{spectrum, Kind, Parity, ShellMode, ShellParams, Theory};

/// One FE mode per (n, parity, axial nodes): the bending modes of `mesh` up to `fmax` Hz with
/// a clean label (the cos/sin pair of every n ≥ 1 appears twice in the table).
fn fe(mesh: &str, fmax: f64) -> Vec<FeMode> {
    let mut out: Vec<FeMode> = Vec::new();
    for m in fe_reference::modes("shell").unwrap() {
        if m.mesh != mesh || m.kind != "bending" || m.f_hz > fmax || m.purity < 0.9 {
            continue;
        }
        if !out
            .iter()
            .any(|o| (o.n, &o.parity, o.axial_nodes) == (m.n, &m.parity, m.axial_nodes))
        {
            out.push(m);
        }
    }
    out
}

fn params() -> ShellParams {
    fe_reference::case("shell").unwrap().shell.unwrap()
}

/// The model's mode of the same wave number, parity and axial index (m = axial nodes − 1:
/// m = −1 Rayleigh, 0 Love, …).
fn model(modes: &[ShellMode], f: &FeMode) -> f64 {
    let parity = if f.parity == "symmetric" {
        Parity::Symmetric
    } else {
        Parity::Antisymmetric
    };
    let m = f.axial_nodes as i32 - 1;
    let hits: Vec<&ShellMode> = modes
        .iter()
        .filter(|x| x.n == f.n && x.m == m && x.parity == parity && x.kind == Kind::Bending)
        .collect();
    assert_eq!(hits.len(), 1, "n = {}, m = {m}, {parity:?}: {hits:?}", f.n);
    hits[0].f_hz
}

#[test]
fn sanders_shell_matches_fe_within_1_2_percent_and_love_modes_within_1_percent() {
    let rows = fe("fine", 700.0);
    assert!(rows.len() >= 25, "only {} FE modes", rows.len());
    let ns: Vec<u32> = (0..=12).collect();
    let paper = spectrum(&params(), &ns, 0.0, 800.0).unwrap();
    let sanders = spectrum(&params().with_theory(Theory::Sanders), &ns, 0.0, 800.0).unwrap();
    eprintln!("  n  parity         nodes   FE [Hz]  paper [%]  sanders [%]");
    let mut worst = 0.0f64;
    for f in &rows {
        let (p, s) = (model(&paper, f), model(&sanders, f));
        let (ep, es) = (p / f.f_hz - 1.0, s / f.f_hz - 1.0);
        eprintln!(
            "{:3}  {:13} {:5} {:9.3} {:+9.2} {:+10.2}",
            f.n,
            f.parity,
            f.axial_nodes,
            f.f_hz,
            100.0 * ep,
            100.0 * es
        );
        assert!(es.abs() <= 0.012, "{f:?}: Sanders {s} Hz, off by {es}");
        if f.axial_nodes == 1 && (2..=4).contains(&f.n) {
            assert!(es.abs() <= 0.01, "Love n = {}: Sanders off by {es}", f.n);
        }
        worst = worst.max(es.abs());
    }
    eprintln!("worst Sanders error {:.2} %", 100.0 * worst);
    // The numbers: the Love mode n = 2 is 19.071 Hz in FE, the paper's theory gives
    // 20.660 Hz (+8.3 %).
    let love2 = rows.iter().find(|f| f.n == 2 && f.axial_nodes == 1).unwrap();
    assert!((love2.f_hz - 19.071).abs() < 0.01, "{}", love2.f_hz);
    let p2 = model(&paper, love2);
    assert!((p2 - 20.660).abs() < 0.01 && p2 / love2.f_hz - 1.0 > 0.08, "{p2}");
}

#[test]
fn fe_shell_meshes_are_converged() {
    let coarse = fe("coarse", 750.0);
    for f in fe("fine", 700.0) {
        let c = coarse
            .iter()
            .find(|c| (c.n, &c.parity, c.axial_nodes) == (f.n, &f.parity, f.axial_nodes))
            .unwrap_or_else(|| panic!("{f:?} not in the coarse mesh"));
        let d = (f.f_hz - c.f_hz).abs() / f.f_hz;
        // Measured ≤ 7.8e-4 (coarse 96 × 16, fine 144 × 24 elements).
        assert!(d <= 1.5e-3, "{f:?}: meshes differ by {d}");
    }
}
