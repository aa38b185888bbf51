//! UFF round trips through pyuff, the Python UFF reader: the FRF files (dataset 58) written by
//! tirevib are read back and their frequencies and complex values compared with the CSV written
//! next to them, to 1e-9 relative; the mode-shape files of `ring shape` and `shell shape
//! --format uff55` (datasets 2411 and 55) are read back and their node coordinates, nodal
//! displacements and frequency compared with the CSV/JSON of the same command, to 1e-9 of the
//! radius and of the shape's peak. pyuff comes from the Python of `TIREVIB_PYUFF_PYTHON` when
//! that is set (`.ci/run` points it at the venv `.ci/python --venv` made beside the build), else
//! it is installed from PyPI into a virtual environment cached under `target/tmp/pyuff-venv`.
//! Skipped (with a message) only when Python itself is missing.

use std::path::{Path, PathBuf};
use std::process::Command;
use tirevib::belt::Component;
use tirevib::output::uff::Ordinate;
use tirevib::output::write::StagedFolder;
use tirevib::C64;
use tirevib_report::{Ctx, FrfCurve};

/// A python with pyuff importable: `TIREVIB_PYUFF_PYTHON` if set (it must import pyuff), else
/// the cached venv's; `None` when there is no python3 at all.
///
/// The tests of this file run as threads of one process: the first to get here creates the
/// venv and the others wait for it (two `python3 -m venv` on one directory race and fail with
/// "File exists" on a fresh clone).
pub(crate) fn pyuff_python() -> Option<PathBuf> {
    static VENV: std::sync::OnceLock<Option<PathBuf>> = std::sync::OnceLock::new();
    VENV.get_or_init(make_pyuff_venv).clone()
}

fn make_pyuff_venv() -> Option<PathBuf> {
    if let Some(py) = std::env::var_os("TIREVIB_PYUFF_PYTHON") {
        let py = PathBuf::from(py);
        assert!(
            has_pyuff(&py),
            "TIREVIB_PYUFF_PYTHON={} cannot import pyuff",
            py.display()
        );
        return Some(py);
    }
    if Command::new("python3").arg("--version").output().is_err() {
        eprintln!("SKIPPED UFF58 pyuff round trip: python3 is not installed");
        return None;
    }
    let venv = Path::new(env!("CARGO_TARGET_TMPDIR")).join("pyuff-venv");
    let py = venv.join("bin/python");
    if !has_pyuff(&py) {
        let st = Command::new("python3")
            .arg("-m")
            .arg("venv")
            .arg(&venv)
            .status()
            .unwrap();
        assert!(st.success(), "python3 -m venv {} failed", venv.display());
        let out = Command::new(&py)
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
                "pyuff",
            ])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "pip install pyuff failed (network to PyPI needed once; the venv is cached in target/): {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(has_pyuff(&py), "pyuff installed but not importable");
    }
    Some(py)
}

/// Whether `py` runs and imports pyuff.
fn has_pyuff(py: &Path) -> bool {
    Command::new(py)
        .args(["-c", "import pyuff"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

const READER: &str = r#"
import json, sys
import pyuff
sets = pyuff.UFF(sys.argv[1]).read_sets()
if isinstance(sets, dict):
    sets = [sets]
out = []
for s in sets:
    if s['type'] != 58:
        continue
    out.append({k: (s[k].tolist() if hasattr(s[k], 'tolist') else s[k]) for k in
                ['type', 'func_type', 'rsp_node', 'rsp_dir', 'ref_node', 'ref_dir', 'ord_data_type',
                 'abscissa_spacing', 'ordinate_spec_data_type', 'orddenom_spec_data_type',
                 'abscissa_spec_data_type', 'ordinate_len_unit_exp', 'orddenom_force_unit_exp', 'id1']} |
               {'x': s['x'].tolist(), 're': s['data'].real.tolist(), 'im': s['data'].imag.tolist()})
print(json.dumps(out))
"#;

/// The datasets of `uff` as the pyuff `script` prints them (a JSON list).
fn read_with(py: &Path, script: &str, uff: &Path) -> Vec<serde_json::Value> {
    let out = Command::new(py).arg("-c").arg(script).arg(uff).output().unwrap();
    assert!(
        out.status.success(),
        "pyuff could not read {}: {}",
        uff.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// Read `uff` with pyuff and compare each dataset with the rows of `csv` of the same curve.
/// Returns the number of datasets checked.
fn compare(py: &Path, uff: &Path, csv: &Path) -> usize {
    let sets = read_with(py, READER, uff);
    let mut rdr = csv::Reader::from_path(csv).unwrap();
    let mut rows: Vec<(String, f64, f64, f64)> = Vec::new();
    for r in rdr.records() {
        let r = r.unwrap();
        rows.push((
            r[0].to_string(),
            r[1].parse().unwrap(),
            r[2].parse().unwrap(),
            r[3].parse().unwrap(),
        ));
    }
    assert!(!sets.is_empty());
    let rel = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-9 * scale;
    for s in &sets {
        assert_eq!(s["type"], 58);
        assert_eq!(s["func_type"], 4, "FRF");
        assert_eq!(s["ord_data_type"], 6, "complex double");
        assert_eq!(s["abscissa_spacing"], 1, "even");
        assert_eq!(s["abscissa_spec_data_type"], 18, "frequency");
        assert_eq!(s["orddenom_spec_data_type"], 13, "over force");
        assert_eq!(s["orddenom_force_unit_exp"], 1);
        let label = s["id1"].as_str().unwrap().trim().to_string();
        let mine: Vec<&(String, f64, f64, f64)> = rows
            .iter()
            .filter(|r| {
                r.0.chars()
                    .map(|c| if c.is_ascii() { c } else { '?' })
                    .collect::<String>()
                    == label
            })
            .collect();
        let x: Vec<f64> = serde_json::from_value(s["x"].clone()).unwrap();
        let re: Vec<f64> = serde_json::from_value(s["re"].clone()).unwrap();
        let im: Vec<f64> = serde_json::from_value(s["im"].clone()).unwrap();
        assert_eq!(x.len(), mine.len(), "{label}: point count");
        for (k, r) in mine.iter().enumerate() {
            assert!(rel(x[k], r.1, r.1.abs()), "{label}[{k}]: f {} vs {}", x[k], r.1);
            let m = r.2.hypot(r.3);
            assert!(
                rel(re[k], r.2, m) && rel(im[k], r.3, m),
                "{label}[{k}]: ({}, {}) vs ({}, {})",
                re[k],
                im[k],
                r.2,
                r.3
            );
        }
    }
    sets.len()
}

fn sdof_curves() -> Vec<FrfCurve> {
    let f: Vec<f64> = (0..991).map(|k| 5.0 + 0.5 * k as f64).collect();
    let mob: Vec<C64> = f
        .iter()
        .map(|&f| {
            let w = 2.0 * std::f64::consts::PI * f;
            C64::new(0.0, w) / C64::new(4.0e6 - 2.5 * w * w, 12.0 * w)
        })
        .collect();
    let rec: Vec<C64> = f
        .iter()
        .map(|&f| {
            let w = 2.0 * std::f64::consts::PI * f;
            C64::new(1.0, 0.0) / C64::new(9.0e5 - 0.4 * w * w, 3.0 * w) - C64::new(2.0e-7, 0.0)
        })
        .collect();
    vec![
        FrfCurve {
            label: "point mobility 0°".into(),
            theta_deg: 0.0,
            response_at_m: 0.0,
            response: Component::Radial,
            ordinate: Ordinate::Mobility,
            frequencies_hz: f.clone(),
            values: mob,
        },
        FrfCurve {
            label: "transfer receptance 90°".into(),
            theta_deg: 90.0,
            response_at_m: 0.02,
            response: Component::Circumferential,
            ordinate: Ordinate::Receptance,
            frequencies_hz: f,
            values: rec,
        },
    ]
}

#[test]
fn uff58_files_load_in_pyuff_with_the_csv_values() {
    let Some(py) = pyuff_python() else { return };
    // 1. The report's FRF writer on known curves (direction and unit fields checked too).
    let dir = tempfile::tempdir().unwrap();
    let written = dir.path().join("written");
    let staged = StagedFolder::create(&written).unwrap();
    let mut ctx = Ctx::new(&staged, "t");
    ctx.frf("frf", "synthetic", 0.3, (Component::Radial, 0.0), &sdof_curves())
        .unwrap();
    staged.commit(&written).unwrap();
    let uff = written.join("t/frf.uff");
    assert_eq!(compare(&py, &uff, &written.join("t/frf.csv")), 2);
    let out = Command::new(&py).arg("-c").arg(READER).arg(&uff).output().unwrap();
    let sets: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).unwrap();
    // The convention of `belt mobility --format uff58`: node 1 the force, node k + 1 the k-th
    // curve's response point; directions 1/2/3 = radial/circumferential/axial.
    assert_eq!(
        [0, 1].map(|k| ["rsp_node", "rsp_dir", "ref_node", "ref_dir"].map(|f| sets[k][f].as_i64().unwrap())),
        [[2, 1, 1, 1], [3, 2, 1, 1]]
    );
    let geometry = read_with(&py, READER_BELT, &uff);
    assert_eq!(geometry[0]["type"], 2420);
    assert_eq!(geometry[1]["type"], 2411);
    assert_eq!(geometry[1]["node_nums"], serde_json::json!([1.0, 2.0, 3.0]));
    assert_eq!(geometry[1]["y"], serde_json::json!([0.0, 0.0, 90.0]), "angles");
    assert_eq!(geometry[1]["z"], serde_json::json!([0.0, 0.0, 0.02]), "axial positions");
    assert_eq!(sets[0]["ordinate_spec_data_type"], 11, "velocity");
    assert_eq!(sets[0]["ordinate_len_unit_exp"], 1);
    assert_eq!(sets[1]["ordinate_spec_data_type"], 8, "displacement");

    // 2. Every UFF58 file of the default report, against its CSV.
    let rep = dir.path().join("report");
    let st = assert_cmd::Command::cargo_bin("tirevib")
        .unwrap()
        .arg("report")
        .arg("--out")
        .arg(&rep)
        .output()
        .unwrap();
    assert!(st.status.success());
    let mut checked = 0;
    for d in std::fs::read_dir(&rep).unwrap() {
        let d = d.unwrap().path();
        if !d.is_dir() {
            continue;
        }
        for f in std::fs::read_dir(&d).unwrap() {
            let f = f.unwrap().path();
            if f.extension().is_some_and(|e| e == "uff") {
                checked += compare(&py, &f, &f.with_extension("csv"));
                // Radial (1) for the θ mobilities, circumferential (2) for the n = 0 ones.
                let sets = read_with(&py, READER_BELT, &f);
                let dir = if f.ends_with("belt_mobility.uff") { 1 } else { 2 };
                assert_eq!(sets[0]["type"], 2420, "{}", f.display());
                for frf in sets.iter().filter(|s| s["type"] == 58) {
                    assert_eq!(
                        (&frf["rsp_dir"], &frf["ref_dir"], &frf["ref_node"]),
                        (&dir.into(), &dir.into(), &1.into())
                    );
                }
            }
        }
    }
    eprintln!("checked {checked} UFF58 datasets of the default report");
    if tirevib::tyre::preset_names().contains(&"wrangler-fig13") {
        assert!(
            checked >= 2,
            "the belt section writes at least two FRFs, found {checked}"
        );
    }
}

/// Reads a belt mobility file with pyuff: the coordinate system (2420), the nodes (2411) and
/// the FRFs (58) as JSON.
const READER_BELT: &str = r#"
import json, sys
import numpy as np
import pyuff
out = []
for s in pyuff.UFF(sys.argv[1]).read_sets():
    d = {'type': s['type']}
    if s['type'] == 2420:
        d['labels'] = s['CS_sys_labels']
        d['types'] = s['CS_types']
        d['matrix'] = np.asarray(s['CS_matrices'][0]).tolist()
    elif s['type'] == 2411:
        for k in ['node_nums', 'def_cs', 'disp_cs', 'x', 'y', 'z']:
            d[k] = np.asarray(s[k]).tolist()
    else:
        for k in ['rsp_node', 'rsp_dir', 'ref_node', 'ref_dir']:
            d[k] = int(s[k])
        d['x'] = s['x'].tolist()
        d['re'] = s['data'].real.tolist()
        d['im'] = s['data'].imag.tolist()
    out.append(d)
print(json.dumps(out))
"#;

/// `tirevib belt mobility --format uff58` read by pyuff: the tyre's cylindrical system about
/// the global X axis (2420), the force node and one node per angle at the belt radius and the
/// axial positions (2411, in that system), and per angle an FRF with the radial direction 1
/// of that system whose values are those of `--format csv`.
#[test]
fn belt_mobility_format_uff58_loads_in_pyuff_with_the_csv_values() {
    let Some(py) = pyuff_python() else { return };
    let dir = tempfile::tempdir().unwrap();
    let run = |format: &str, out: &Path| {
        let st = assert_cmd::Command::cargo_bin("tirevib")
            .unwrap()
            .args([
                "belt",
                "mobility",
                "--preset",
                "wrangler-fig13",
                "--fmax",
                "120",
                "--df",
                "0.5",
                "--force-at",
                "0.02",
                "--response-at",
                "-0.03",
            ])
            .args(["--theta", "0,45,180", "--format", format, "--out"])
            .arg(out)
            .output()
            .unwrap();
        assert!(st.status.success(), "{}", String::from_utf8_lossy(&st.stderr));
    };
    let (uff, csvp) = (dir.path().join("m.uff"), dir.path().join("m.csv"));
    run("uff58", &uff);
    run("csv", &csvp);
    let sets = read_with(&py, READER_BELT, &uff);
    assert_eq!(sets.len(), 2 + 3);
    assert_eq!((&sets[0]["type"], &sets[1]["type"]), (&2420.into(), &2411.into()));
    assert_eq!(
        (&sets[0]["labels"][0], &sets[0]["types"][0]),
        (&2.into(), &1.into()),
        "cylindrical"
    );
    let m: Vec<Vec<f64>> = serde_json::from_value(sets[0]["matrix"].clone()).unwrap();
    assert_eq!(m, [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]]);
    let radius = tirevib::tyre::preset("wrangler-fig13")
        .unwrap()
        .tyre
        .belt()
        .unwrap()
        .0
        .radius;
    let g = &sets[1];
    // pyuff gives the integer fields of 2411 as floats.
    let col = |k: &str| -> Vec<f64> { serde_json::from_value(g[k].clone()).unwrap() };
    assert_eq!(col("node_nums"), [1.0, 2.0, 3.0, 4.0]);
    assert_eq!((col("def_cs"), col("disp_cs")), (vec![2.0; 4], vec![2.0; 4]));
    assert_eq!(col("x"), [radius; 4], "r");
    assert_eq!(col("y"), [0.0, 0.0, 45.0, 180.0], "θ [deg]");
    assert_eq!(col("z"), [0.02, -0.03, -0.03, -0.03], "l");
    let mut rdr = csv::Reader::from_path(&csvp).unwrap();
    let hdr = rdr.headers().unwrap().clone();
    let col = |name: &str| hdr.iter().position(|h| h == name).unwrap();
    let (ct, cf, cr, ci) = (col("theta_deg"), col("f_hz"), col("mobility_re"), col("mobility_im"));
    let rows: Vec<[f64; 4]> = rdr
        .records()
        .map(|r| {
            let r = r.unwrap();
            [ct, cf, cr, ci].map(|c| r[c].parse::<f64>().unwrap())
        })
        .collect();
    for (k, (s, theta)) in sets[2..].iter().zip([0.0, 45.0, 180.0]).enumerate() {
        assert_eq!(
            (s["rsp_node"].clone(), s["rsp_dir"].clone()),
            ((k + 2).into(), 1.into())
        );
        assert_eq!((s["ref_node"].clone(), s["ref_dir"].clone()), (1.into(), 1.into()));
        let mine: Vec<&[f64; 4]> = rows.iter().filter(|r| r[0] == theta).collect();
        let x: Vec<f64> = serde_json::from_value(s["x"].clone()).unwrap();
        let re: Vec<f64> = serde_json::from_value(s["re"].clone()).unwrap();
        let im: Vec<f64> = serde_json::from_value(s["im"].clone()).unwrap();
        assert_eq!(x.len(), mine.len());
        assert_eq!(x.len(), 240);
        for (i, r) in mine.iter().enumerate() {
            let m = r[2].hypot(r[3]);
            assert!((x[i] - r[1]).abs() <= 1e-9 * r[1], "f {} vs {}", x[i], r[1]);
            assert!(
                (re[i] - r[2]).abs() <= 1e-9 * m && (im[i] - r[3]).abs() <= 1e-9 * m,
                "θ={theta} [{i}]"
            );
        }
    }
}

/// Reads a mode-shape file with pyuff: the geometry (2411) and the mode (55) as JSON.
const READER55: &str = r#"
import json, sys
import numpy as np
import pyuff
sets = pyuff.UFF(sys.argv[1]).read_sets()
out = []
for s in sets:
    d = {'type': s['type']}
    if s['type'] == 2411:
        for k in ['node_nums', 'def_cs', 'disp_cs', 'x', 'y', 'z']:
            d[k] = np.asarray(s[k]).tolist()
    elif s['type'] == 55:
        for k in ['id1', 'model_type', 'analysis_type', 'data_ch', 'spec_data_type', 'data_type',
                  'n_data_per_node', 'load_case', 'mode_n', 'freq', 'modal_m']:
            d[k] = s[k].tolist() if hasattr(s[k], 'tolist') else s[k]
        d['node_nums'] = np.asarray(s['node_nums']).tolist()
        for k in ['r1', 'r2', 'r3']:
            v = np.asarray(s[k])
            d[k + '_re'] = v.real.tolist()
            d[k + '_im'] = (v.imag if np.iscomplexobj(v) else np.zeros_like(v)).tolist()
    out.append(d)
print(json.dumps(out))
"#;

fn read55(py: &Path, uff: &Path) -> (serde_json::Value, serde_json::Value) {
    let sets = read_with(py, READER55, uff);
    assert_eq!(sets.len(), 2, "geometry and mode");
    assert_eq!(sets[0]["type"], 2411);
    assert_eq!(sets[1]["type"], 55);
    (sets[0].clone(), sets[1].clone())
}

fn floats(v: &serde_json::Value) -> Vec<f64> {
    serde_json::from_value(v.clone()).unwrap()
}

/// `tirevib ARGS --out FILE` (FILE in `dir`), returning the path.
fn run_to(dir: &Path, name: &str, args: &[&str]) -> PathBuf {
    let path = dir.join(name);
    let st = assert_cmd::Command::cargo_bin("tirevib")
        .unwrap()
        .args(args)
        .arg("--out")
        .arg(&path)
        .output()
        .unwrap();
    assert!(st.status.success(), "{args:?}: {}", String::from_utf8_lossy(&st.stderr));
    path
}

/// The CSV columns `names` of `path`, one vector of values per row.
fn csv_columns(path: &Path, names: &[&str]) -> Vec<Vec<f64>> {
    let mut rdr = csv::Reader::from_path(path).unwrap();
    let hdr = rdr.headers().unwrap().clone();
    let cols: Vec<usize> = names
        .iter()
        .map(|n| {
            hdr.iter()
                .position(|h| h == *n)
                .unwrap_or_else(|| panic!("no column {n}"))
        })
        .collect();
    rdr.records()
        .map(|r| {
            let r = r.unwrap();
            cols.iter().map(|&c| r[c].parse::<f64>().unwrap()).collect()
        })
        .collect()
}

/// (u, v, w) at φ into (u_X, u_Y, u_Z): X axial, radial w, tangential v towards +φ.
fn cartesian(u: f64, v: f64, w: f64, phi: f64) -> [f64; 3] {
    [u, w * phi.cos() - v * phi.sin(), w * phi.sin() + v * phi.cos()]
}

#[test]
fn ring_shape_uff55_loads_in_pyuff_with_the_csv_values() {
    let Some(py) = pyuff_python() else { return };
    let dir = tempfile::tempdir().unwrap();
    let shape = [
        "ring", "shape", "--n", "3", "--speed", "50", "--time", "0.002", "--points", "73",
    ];
    let uff = run_to(dir.path(), "ring.uff", &[&shape[..], &["--format", "uff55"]].concat());
    let csvp = run_to(dir.path(), "ring.csv", &[&shape[..], &["--format", "csv"]].concat());
    let modes = run_to(
        dir.path(),
        "modes.json",
        &[
            "ring",
            "modes",
            "--n",
            "3",
            "--speeds",
            "50",
            "--model",
            "inextensible",
            "--format",
            "json",
        ],
    );
    let (geo, mode) = read55(&py, &uff);
    let rows = csv_columns(&csvp, &["phi_deg", "w", "v"]);
    assert_eq!(rows.len(), 73);
    let rows = &rows[..72]; // 360° is node 1 again
    let radius = tirevib::tyre::preset("ring-wrangler")
        .unwrap()
        .tyre
        .ring()
        .unwrap()
        .radius;
    let ids = floats(&geo["node_nums"]);
    let (x, y, z) = (floats(&geo["x"]), floats(&geo["y"]), floats(&geo["z"]));
    assert_eq!(ids, (1..=72).map(f64::from).collect::<Vec<_>>());
    for (k, r) in rows.iter().enumerate() {
        let phi = r[0].to_radians();
        assert_eq!(x[k], 0.0);
        assert!((y[k] - radius * phi.cos()).abs() <= 1e-9 * radius, "node {k}: y");
        assert!((z[k] - radius * phi.sin()).abs() <= 1e-9 * radius, "node {k}: z");
    }
    assert_eq!(
        (
            &mode["model_type"],
            &mode["analysis_type"],
            &mode["data_ch"],
            &mode["spec_data_type"]
        ),
        (&1.into(), &2.into(), &2.into(), &8.into()),
        "structural, normal mode, 3 DOF translation, displacement"
    );
    assert_eq!(
        (&mode["data_type"], &mode["n_data_per_node"]),
        (&2.into(), &3.into()),
        "real"
    );
    assert_eq!((&mode["load_case"], &mode["mode_n"]), (&1.into(), &1.into()));
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(modes).unwrap()).unwrap();
    let standing = json["modes"][0]["standing_hz"].as_f64().unwrap();
    let f = mode["freq"].as_f64().unwrap();
    assert!(
        (f - standing).abs() <= 1e-9 * standing,
        "{f} Hz vs standing_hz {standing}"
    );
    assert_eq!(floats(&mode["node_nums"]), ids);
    let re = [floats(&mode["r1_re"]), floats(&mode["r2_re"]), floats(&mode["r3_re"])];
    let want: Vec<[f64; 3]> = rows
        .iter()
        .map(|r| cartesian(0.0, r[2], r[1], r[0].to_radians()))
        .collect();
    let peak = want.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    // The unit-peak standing wave times cos(p̄t) = −0.34 at t = 2 ms.
    assert!(peak > 0.3, "the snapshot's peak, got {peak}");
    for (k, w) in want.iter().enumerate() {
        for d in 0..3 {
            assert!(
                (re[d][k] - w[d]).abs() <= 1e-9 * peak,
                "node {} dof {d}: {} vs {}",
                k + 1,
                re[d][k],
                w[d]
            );
        }
    }
}

#[test]
fn shell_shape_uff55_loads_in_pyuff_with_the_field_at_two_times() {
    let Some(py) = pyuff_python() else { return };
    let dir = tempfile::tempdir().unwrap();
    // A travelling (rotating, forward) mode: the complex vector matters.
    let shape = [
        "shell",
        "shape",
        "--n",
        "4",
        "--m",
        "-1",
        "--speed",
        "100",
        "--direction",
        "forward",
        "--points",
        "11",
        "--phi-points",
        "25",
    ];
    let uff = run_to(dir.path(), "shell.uff", &[&shape[..], &["--format", "uff55"]].concat());
    let jsonp = run_to(dir.path(), "shell.json", &[&shape[..], &["--format", "json"]].concat());
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(jsonp).unwrap()).unwrap();
    let f_hz = json["mode"]["f_hz"].as_f64().unwrap();
    let quarter = (1.0 / (4.0 * f_hz)).to_string();
    let field = |name: &str, t: &str| {
        let p = run_to(
            dir.path(),
            name,
            &[&shape[..], &["--field", "--time", t, "--format", "csv"]].concat(),
        );
        csv_columns(&p, &["x_m", "phi_rad", "u", "v", "w"])
    };
    let (at0, at_quarter) = (field("f0.csv", "0"), field("f1.csv", &quarter));
    // Each axial point's 25 angles end at 2π, which repeats φ = 0: 11 × 24 nodes.
    let keep = |rows: Vec<Vec<f64>>| -> Vec<Vec<f64>> { rows.chunks(25).flat_map(|c| c[..24].to_vec()).collect() };
    let (at0, at_quarter) = (keep(at0), keep(at_quarter));
    assert_eq!(at0.len(), 11 * 24);
    let (geo, mode) = read55(&py, &uff);
    let radius = tirevib::tyre::preset("shell-example")
        .unwrap()
        .tyre
        .shell()
        .unwrap()
        .radius;
    let (x, y, z) = (floats(&geo["x"]), floats(&geo["y"]), floats(&geo["z"]));
    assert_eq!(floats(&geo["node_nums"]), (1..=264).map(f64::from).collect::<Vec<_>>());
    for (k, r) in at0.iter().enumerate() {
        assert!((x[k] - r[0]).abs() <= 1e-9 * radius, "node {k}: x");
        assert!((y[k] - radius * r[1].cos()).abs() <= 1e-9 * radius, "node {k}: y");
        assert!((z[k] - radius * r[1].sin()).abs() <= 1e-9 * radius, "node {k}: z");
    }
    assert_eq!((&mode["analysis_type"], &mode["data_ch"]), (&2.into(), &2.into()));
    assert_eq!(
        (&mode["data_type"], &mode["n_data_per_node"]),
        (&5.into(), &3.into()),
        "complex"
    );
    let f = mode["freq"].as_f64().unwrap();
    assert!((f - f_hz).abs() <= 1e-9 * f_hz, "{f} Hz vs f_hz {f_hz}");
    assert!(mode["id1"]
        .as_str()
        .unwrap()
        .starts_with("shell n = 4, m = -1, forward, speed 100 rad/s"));
    let part = |k: &str| floats(&mode[k]);
    let re = [part("r1_re"), part("r2_re"), part("r3_re")];
    let im = [part("r1_im"), part("r2_im"), part("r3_im")];
    // The field is Re[ψ e^{i2πft}]: ψ's real part at t = 0, minus its imaginary part a quarter
    // period later.
    let cart = |r: &Vec<f64>| cartesian(r[2], r[3], r[4], r[1]);
    let peak = at0.iter().flat_map(cart).fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(peak > 0.5, "a unit-peak shape, got {peak}");
    let mut largest_im = 0.0f64;
    for (k, (r0, r1)) in at0.iter().zip(&at_quarter).enumerate() {
        let (w0, w1) = (cart(r0), cart(r1));
        for d in 0..3 {
            assert!(
                (re[d][k] - w0[d]).abs() <= 1e-9 * peak,
                "node {} dof {d} re: {} vs {}",
                k + 1,
                re[d][k],
                w0[d]
            );
            assert!(
                (-im[d][k] - w1[d]).abs() <= 1e-9 * peak,
                "node {} dof {d} im: {} vs {}",
                k + 1,
                im[d][k],
                w1[d]
            );
            largest_im = largest_im.max(im[d][k].abs());
        }
    }
    assert!(
        largest_im > 0.5,
        "a travelling wave has an imaginary part of the size of the shape"
    );
}
