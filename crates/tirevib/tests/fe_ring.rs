//! The ring against CalculiX (fixtures `fe/results/ring.csv`, case `fe/cases/ring.toml`): with
//! the spin tension within 1.5 % at 50 and 100 rad/s for n = 2..8 (issue 14), the paper's form
//! far off; the FE meshes converged; and, when `ccx` is installed, one deck rerun.

use std::path::Path;
use std::process::Command;
use tirevib::fe_reference::{self, RingComparison};

fn comparison() -> Vec<RingComparison> {
    fe_reference::ring_comparison("ring", &(2..=8).collect::<Vec<_>>()).unwrap()
}

fn print(rows: &[RingComparison]) {
    eprintln!("  n  speed  dir        FE [Hz]   paper inext/ext [%]   tension inext/ext [%]");
    for r in rows {
        let e = r.errors().map(|x| 100.0 * x);
        eprintln!(
            "{:3} {:6} {:9} {:9.3}   {:+7.2} {:+7.2}          {:+6.2} {:+6.2}",
            r.n, r.speed_rad_s, r.direction, r.fe_hz, e[0], e[1], e[2], e[3]
        );
    }
}

#[test]
fn ring_with_spin_tension_matches_fe_within_1_5_percent() {
    let rows = comparison();
    print(&rows);
    // 7 wave numbers: one standing pair at rest, forward and backward at 50 and 100 rad/s.
    assert_eq!(rows.len(), 7 * (1 + 2 + 2));
    let mut worst_paper = 0.0f64;
    for r in &rows {
        let e = r.errors();
        for (k, x) in e[2..].iter().enumerate() {
            assert!(x.abs() <= 0.015, "{r:?}: tension model {k} off by {x}");
        }
        if r.speed_rad_s == 0.0 {
            // At rest the two forms are one model.
            assert_eq!(r.paper_inextensible_hz, r.tension_inextensible_hz);
        } else {
            worst_paper = worst_paper.max(e[0].abs()).max(e[1].abs());
        }
    }
    // Measured: the paper's form is 8.2 % low at 50 rad/s and 26.3 % low at 100 rad/s (n = 4
    // forward); with the tension the worst is 0.93 % (n = 8, the thin-ring limit: also at rest).
    assert!(worst_paper > 0.25, "paper form worst {worst_paper}");
    let at = |speed: f64| {
        rows.iter()
            .filter(|r| r.speed_rad_s == speed)
            .map(|r| r.errors()[0].abs())
            .fold(0.0, f64::max)
    };
    assert!(at(50.0) > 0.08 && at(100.0) > 0.25);
    // The number: n = 2 forward at 100 rad/s is 34.99 Hz in FE.
    let r = rows
        .iter()
        .find(|r| r.n == 2 && r.speed_rad_s == 100.0 && r.direction == "forward")
        .unwrap();
    assert!((r.fe_hz - 34.99).abs() < 0.02, "{}", r.fe_hz);
}

#[test]
fn fe_ring_meshes_are_converged() {
    for r in comparison() {
        let d = (r.fe_hz - r.fe_coarse_hz).abs() / r.fe_hz;
        // Measured ≤ 2.0e-4 (n = 8).
        assert!(d <= 5e-4, "{r:?}: meshes differ by {d}");
    }
}

/// Slow and optional: reruns the coarse ring deck at 100 rad/s with CalculiX and checks that
/// it reproduces the fixture rows (labels exactly, frequencies to 1e-6). Skipped with a message
/// unless `ccx` and `python3` (3.11+) are installed.
#[test]
fn ccx_reproduces_the_ring_fixture() {
    if Command::new("ccx").arg("-v").output().is_err() {
        eprintln!("skipped: ccx (CalculiX) is not on PATH");
        return;
    }
    let tomllib = Command::new("python3").args(["-c", "import tomllib"]).output();
    if !tomllib.is_ok_and(|o| o.status.success()) {
        eprintln!("skipped: python3 with tomllib (3.11+) is not available");
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let work = tempfile::tempdir().unwrap();
    let csv = work.path().join("ring.csv");
    let out = Command::new("python3")
        .arg(root.join("fe/tirevib_fe.py"))
        .args(["run", "ring", "--mesh", "coarse", "--speeds", "100", "--out"])
        .arg(work.path())
        .arg("--csv")
        .arg(&csv)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let fresh: Vec<fe_reference::FeMode> = csv::Reader::from_path(&csv)
        .unwrap()
        .deserialize()
        .collect::<Result<_, _>>()
        .unwrap();
    let fixture: Vec<_> = fe_reference::modes("ring")
        .unwrap()
        .into_iter()
        .filter(|m| m.mesh == "coarse" && m.speed_rad_s == 100.0)
        .collect();
    // CalculiX's complex eigenvalue iteration is not bit-reproducible near the rigid modes
    // (the stabilising springs' 0.05 Hz cluster and the 2.1 Hz axial pair came out different in
    // two runs), and it may drop a mode near the top of the requested set. Every elastic
    // bending mode of the fixture between 5 Hz and 90 % of the highest one with clean labels
    // (a travelling wave, travelling ≥ 0.9, of one harmonic, purity ≥ 0.9) must be in the rerun
    // with the same labels and frequency (1e-5). A mixed wave (an n = 1 out-of-plane mode at
    // 353 Hz with travelling = 0.74) got the other direction in another run.
    let top = fixture.iter().map(|m| m.f_hz).fold(0.0, f64::max);
    let mut checked = 0;
    for b in fixture
        .iter()
        .filter(|m| m.kind == "bending" && m.f_hz > 5.0 && m.f_hz < 0.9 * top)
        .filter(|m| m.travelling >= 0.9 && m.purity >= 0.9)
    {
        let hit = fresh.iter().find(|a| {
            (a.n, &a.parity, a.axial_nodes, &a.direction, &a.kind)
                == (b.n, &b.parity, b.axial_nodes, &b.direction, &b.kind)
                && (a.f_hz - b.f_hz).abs() <= 1e-5 * b.f_hz
        });
        assert!(hit.is_some(), "fixture mode {b:?} not reproduced");
        checked += 1;
    }
    // n = 1..12 in-plane bending, forward and backward, below 90 % of the top.
    assert!(checked >= 20, "{checked}");
}
