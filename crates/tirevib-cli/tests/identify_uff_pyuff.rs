//! Measured mobilities as Universal Files written by pyuff (issue 11): datasets 2411 and 15
//! with the coordinate systems of 2420 and 18, in Cartesian and cylindrical form, and FRFs
//! (dataset 58) as mobility, receptance and accelerance, double and single precision, evenly
//! and unevenly spaced, are read by `tirevib::identify::uff` into the points the CSV reader
//! gives for the same values (to 1e-9 relative; exactly for the same decimal values), and
//! `identify belt` fits a UFF and its CSV to the same result. Every rejection is one line
//! naming the dataset, node or field. The pyuff venv is the one of `report_uff_pyuff.rs`.

use super::report_uff_pyuff::pyuff_python;
use serde_json::{json, Value};
use std::path::Path;
use std::process::Command;
use tirevib::belt::Component;
use tirevib::identify::csv::{read_mobility_csv, MobilityPoint};
use tirevib::identify::uff::{read_mobility_uff, TyreAxis, UffOptions};
use tirevib::C64;

/// Writes the files of a JSON spec `{path: [dataset, …]}` with pyuff. A dataset is a pyuff
/// dictionary with lists for arrays; `re`/`im` become the complex `data` (`re` alone: real),
/// `double: false` writes single precision.
const WRITER: &str = r#"
import json, sys
import numpy as np
import pyuff
spec = json.load(open(sys.argv[1]))
for path, sets in spec.items():
    uff = pyuff.UFF(path)
    mode = 'overwrite'
    for d in sets:
        d = dict(d)
        double = d.pop('double', True)
        if 're' in d:
            re = np.asarray(d.pop('re'), dtype=float)
            im = d.pop('im', None)
            d['data'] = re if im is None else re + 1j * np.asarray(im, dtype=float)
            d['x'] = np.asarray(d['x'], dtype=float)
            if not double:
                d['ord_data_type'] = 5 if im is not None else 2
        if d['type'] == 2420:
            d['CS_matrices'] = [np.asarray(m, dtype=float) for m in d['CS_matrices']]
        if d['type'] in (15, 2411):
            for k in ('x', 'y', 'z'):
                d[k] = np.asarray(d[k], dtype=float)
        uff.write_sets(d, mode=mode, force_double=double)
        mode = 'add'
"#;

/// Reads every dataset 58 of a file with pyuff: abscissa and complex values.
const READER: &str = r#"
import json, sys
import pyuff
out = []
for s in pyuff.UFF(sys.argv[1]).read_sets():
    if s['type'] == 58:
        out.append({'x': s['x'].tolist(), 're': s['data'].real.tolist(), 'im': s['data'].imag.tolist()})
print(json.dumps(out))
"#;

fn write_files(py: &Path, dir: &Path, spec: &Value) {
    let sp = dir.join("spec.json");
    std::fs::write(&sp, spec.to_string()).unwrap();
    let out = Command::new(py).arg("-c").arg(WRITER).arg(&sp).output().unwrap();
    assert!(
        out.status.success(),
        "pyuff writer: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// 12 significant digits, as pyuff's `%20.11e` writes them.
fn digits12(v: f64) -> f64 {
    format!("{v:.11e}").parse().unwrap()
}

struct Truth {
    radius: f64,
    theta: Vec<f64>,
    ls: Vec<f64>,
    f: Vec<f64>,
    /// `y[il][j][k]`: radial/radial mobility at l, θ_j, f_k (12 digits).
    y: Vec<Vec<Vec<C64>>>,
}

/// Radial/radial mobilities of `wrangler-fig13` with a22 and b22 changed, at 19 angles, two
/// axial positions and 60 frequencies.
fn truth() -> Truth {
    let theta: Vec<f64> = (0..=18).map(|j| j as f64 * 10.0).collect();
    let f: Vec<f64> = (1..=60).map(|k| k as f64 * 8.0).collect();
    truth_on(theta, vec![0.0, 0.06], f)
}

/// Radial/radial mobilities of `wrangler-fig13` with a22 = 23e6 N/m and b22 = 14 N m
/// (the preset: 20e6, 16) on the grid given.
fn truth_on(theta: Vec<f64>, ls: Vec<f64>, f: Vec<f64>) -> Truth {
    use tirevib::identify::synthetic::{synthetic_mobilities, MeasurementGrid};
    let start = tirevib::tyre::preset("wrangler-fig13").unwrap().tyre;
    let tyre = tirevib::identify::params::set(&start, &["belt.a22", "belt.b22"], &[23e6, 14.0]).unwrap();
    let grid = MeasurementGrid::radial(&ls, &theta, &f, 18);
    // Position-major, then angle, then frequency: y[position][angle][frequency].
    let points = synthetic_mobilities(&tyre, &grid, 0.0, 0).unwrap();
    let y = points
        .chunks(theta.len() * f.len())
        .map(|s| {
            s.chunks(f.len())
                .map(|row| {
                    row.iter()
                        .map(|p| C64::new(digits12(p.y.re), digits12(p.y.im)))
                        .collect()
                })
                .collect()
        })
        .collect();
    Truth {
        radius: start.belt().unwrap().0.radius,
        theta,
        ls,
        f,
        y,
    }
}

impl Truth {
    /// The CSV of the points, FRF by FRF (l, then θ), as the UFF files order them.
    fn csv(&self) -> String {
        let mut s = String::from("f_hz,theta_deg,l_m,force,response,re,im\n");
        for (il, l) in self.ls.iter().enumerate() {
            for (j, th) in self.theta.iter().enumerate() {
                for (k, f) in self.f.iter().enumerate() {
                    let y = self.y[il][j][k];
                    s += &format!("{f},{th},{l},radial,radial,{:e},{:e}\n", y.re, y.im);
                }
            }
        }
        s
    }

    /// Node number of (l index, θ index); node 1 is the force at θ = 0, l = 0.
    fn node(&self, il: usize, j: usize) -> i64 {
        1 + (il * self.theta.len() + j) as i64
    }

    /// One dataset 58 per (l, θ): `kind` 11 mobility, 8 receptance, 12 accelerance; `even`
    /// or one abscissa per value; `rotate` adds an angle to every node (the reference too);
    /// `dir(j)` the response and reference direction codes and the sign of the written value.
    fn frfs(&self, kind: i64, even: bool, double: bool, dir: &dyn Fn(usize) -> (i64, i64, f64)) -> Vec<Value> {
        let mut out = Vec::new();
        for il in 0..self.ls.len() {
            for j in 0..self.theta.len() {
                let (rd, fd, sign) = dir(j);
                let (re, im): (Vec<f64>, Vec<f64>) = self
                    .f
                    .iter()
                    .zip(&self.y[il][j])
                    .map(|(&f, &y)| {
                        let iw = C64::new(0.0, std::f64::consts::TAU * f);
                        let v = sign
                            * match kind {
                                8 => y / iw,
                                12 => y * iw,
                                _ => y,
                            };
                        (v.re, v.im)
                    })
                    .unzip();
                out.push(json!({
                    "type": 58, "func_type": 4, "id1": format!("FRF l {} theta {}", self.ls[il], self.theta[j]),
                    "rsp_node": self.node(il, j), "rsp_dir": rd, "ref_node": 1, "ref_dir": fd,
                    "abscissa_spacing": i64::from(even), "abscissa_spec_data_type": 18,
                    "ordinate_spec_data_type": kind, "orddenom_spec_data_type": 13,
                    "ordinate_len_unit_exp": 1, "orddenom_force_unit_exp": 1,
                    "x": self.f, "re": re, "im": im, "double": double
                }));
            }
        }
        out
    }

    /// Every node: (label, l, θ [deg]).
    fn nodes(&self, rotate: f64) -> Vec<(i64, f64, f64)> {
        let mut v = Vec::new();
        for (il, &l) in self.ls.iter().enumerate() {
            for (j, &th) in self.theta.iter().enumerate() {
                v.push((self.node(il, j), l, th + rotate));
            }
        }
        v
    }
}

/// Geometry datasets: `dataset` 2411 or 15 with the nodes' coordinates from `coords` and the
/// given coordinate systems.
fn geometry(
    dataset: i64,
    nodes: &[(i64, f64, f64)],
    def: &dyn Fn(i64) -> i64,
    disp: &dyn Fn(i64) -> i64,
    coords: &dyn Fn(f64, f64) -> [f64; 3],
) -> Value {
    let c: Vec<[f64; 3]> = nodes.iter().map(|n| coords(n.1, n.2)).collect();
    json!({
        "type": dataset,
        "node_nums": nodes.iter().map(|n| n.0).collect::<Vec<_>>(),
        "def_cs": nodes.iter().map(|n| def(n.0)).collect::<Vec<_>>(),
        "disp_cs": nodes.iter().map(|n| disp(n.0)).collect::<Vec<_>>(),
        "color": vec![1; nodes.len()],
        "x": c.iter().map(|p| p[0]).collect::<Vec<_>>(),
        "y": c.iter().map(|p| p[1]).collect::<Vec<_>>(),
        "z": c.iter().map(|p| p[2]).collect::<Vec<_>>(),
    })
}

/// A dataset 2420 with the systems `(label, type, [row1, row2, row3, origin])`.
fn systems(cs: &[(i64, i64, [[f64; 3]; 4])]) -> Value {
    json!({
        "type": 2420, "Part_UID": 1, "Part_Name": "tyre",
        "CS_sys_labels": cs.iter().map(|c| c.0).collect::<Vec<_>>(),
        "CS_types": cs.iter().map(|c| c.1).collect::<Vec<_>>(),
        "CS_colors": vec![1; cs.len()],
        "CS_names": cs.iter().map(|c| format!("CS{}", c.0)).collect::<Vec<_>>(),
        "CS_matrices": cs.iter().map(|c| c.2.to_vec()).collect::<Vec<_>>(),
    })
}

/// A cylindrical system whose z is the global X and θ runs from +Y towards +Z, at `origin`.
fn cyl_about_x(origin: [f64; 3]) -> [[f64; 3]; 4] {
    [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], origin]
}

fn opts(radius: f64) -> UffOptions {
    UffOptions {
        axis: None,
        belt_radius_m: Some(radius),
        belt_width_m: Some(0.2),
    }
}

fn read(path: &Path, o: &UffOptions) -> Result<Vec<MobilityPoint>, String> {
    let text = std::fs::read_to_string(path).unwrap();
    read_mobility_uff(&text, &path.display().to_string(), o).map_err(|e| e.to_string())
}

/// `a` and `b` are the same points to `rel` of each value's magnitude (lines aside).
fn same_points(a: &[MobilityPoint], b: &[MobilityPoint], rel: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: point count");
    for (p, q) in a.iter().zip(b) {
        assert_eq!(
            (p.f_hz, p.theta_deg, p.l_m, p.force, p.force_l_m, p.response),
            (q.f_hz, q.theta_deg, q.l_m, q.force, q.force_l_m, q.response),
            "{what}"
        );
        assert!(
            (p.y - q.y).norm() <= rel * q.y.norm(),
            "{what}: f {} theta {} l {}: {} vs {}",
            p.f_hz,
            p.theta_deg,
            p.l_m,
            p.y,
            q.y
        );
    }
}

/// Our reader's values of `path` equal pyuff's reading of the same file (the text's decimals).
fn agrees_with_pyuff(py: &Path, path: &Path, points: &[MobilityPoint], kind: i64, sign: &dyn Fn(usize) -> f64) {
    let out = Command::new(py).arg("-c").arg(READER).arg(path).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let sets: Vec<Value> = serde_json::from_slice(&out.stdout).unwrap();
    let mut k = 0;
    for (d, s) in sets.iter().enumerate() {
        let x: Vec<f64> = serde_json::from_value(s["x"].clone()).unwrap();
        let re: Vec<f64> = serde_json::from_value(s["re"].clone()).unwrap();
        let im: Vec<f64> = serde_json::from_value(s["im"].clone()).unwrap();
        for i in 0..x.len() {
            let iw = C64::new(0.0, std::f64::consts::TAU * x[i]);
            let h = C64::new(re[i], im[i]) * sign(d);
            let y = match kind {
                8 => h * iw,
                12 => h / iw,
                _ => h,
            };
            let p = &points[k];
            assert!((p.f_hz - x[i]).abs() <= 1e-12 * x[i], "{}: f", path.display());
            assert!(
                (p.y - y).norm() <= 1e-12 * y.norm(),
                "{}: {} vs {}",
                path.display(),
                p.y,
                y
            );
            k += 1;
        }
    }
    assert_eq!(k, points.len());
}

#[test]
fn pyuff_files_give_the_points_of_the_csv() {
    let Some(py) = pyuff_python() else { return };
    let dir = tempfile::tempdir().unwrap();
    let t = truth();
    let r = t.radius;
    let csv = read_mobility_csv(&t.csv(), "m.csv").unwrap();
    let nodes = t.nodes(0.0);
    let p = |name: &str| dir.path().join(name);
    let radial = |_j: usize| (1, 1, 1.0);
    // A. 2411 in a cylindrical system (2420) about the global X, origin off zero: mobility,
    //    double precision, even.
    // B. 2411 global Cartesian with one local Cartesian displacement system per node (rows:
    //    radial, circumferential, axial): receptance, uneven.
    // C. 15 in a cylindrical system of dataset 18: accelerance, single precision, even.
    // D. 15 global Cartesian about Y at quarter angles (directions ±X, ±Z) with the reference
    //    node at 90°: mobility, double, even.
    let local: Vec<(i64, i64, [[f64; 3]; 4])> = nodes
        .iter()
        .map(|&(k, _, th)| {
            let (c, s) = (th.to_radians().cos(), th.to_radians().sin());
            (100 + k, 0, [[0.0, c, s], [0.0, -s, c], [1.0, 0.0, 0.0], [0.0; 3]])
        })
        .collect();
    let quarter = Truth {
        theta: vec![0.0, 90.0, 180.0],
        y: t.y
            .iter()
            .map(|s| vec![s[0].clone(), s[9].clone(), s[18].clone()])
            .collect(),
        ls: t.ls.clone(),
        f: t.f.clone(),
        radius: r,
    };
    // Node 1 (the reference) at 90°: radial +X; at 180° radial is −Z (code 3 = −radial: the
    // value is written negated); at 270° −X (code −1 = +radial).
    let qdir = |j: usize| match j {
        0 => (1, 1, 1.0),
        1 => (3, 1, -1.0),
        _ => (-1, 1, 1.0),
    };
    let about_y = |l: f64, th: f64| {
        let a = th.to_radians();
        [r * a.sin(), l, r * a.cos()]
    };
    let cat = |head: Vec<Value>, tail: Vec<Value>| Value::Array(head.into_iter().chain(tail).collect());
    let files = [
        (
            "a.uff",
            cat(
                vec![
                    systems(&[(5, 1, cyl_about_x([0.1, 0.2, -0.05]))]),
                    geometry(2411, &nodes, &|_| 5, &|_| 5, &|l, th| [r, th, l]),
                ],
                t.frfs(11, true, true, &radial),
            ),
        ),
        (
            "b.unv",
            cat(
                vec![
                    systems(&local),
                    geometry(2411, &nodes, &|_| 0, &|k| 100 + k, &|l, th| {
                        [l, r * th.to_radians().cos(), r * th.to_radians().sin()]
                    }),
                ],
                t.frfs(8, false, true, &radial),
            ),
        ),
        (
            "c.uff",
            cat(
                vec![
                    json!({"type": 18, "cs_num": [6], "cs_type": [1], "ref_cs_num": [0], "cs_name": ["cyl"],
                           "ref_o": [[0.0, 0.0, 0.0]], "x_point": [[0.0, 1.0, 0.0]], "xz_point": [[1.0, 0.0, 0.0]]}),
                    geometry(15, &nodes, &|_| 6, &|_| 6, &|l, th| [r, th, l]),
                ],
                t.frfs(12, true, false, &radial),
            ),
        ),
        (
            "d.uff",
            cat(
                vec![geometry(15, &quarter.nodes(90.0), &|_| 0, &|_| 0, &about_y)],
                quarter.frfs(11, true, true, &qdir),
            ),
        ),
    ];
    let spec = Value::Object(
        files
            .into_iter()
            .map(|(name, sets)| (p(name).display().to_string(), sets))
            .collect(),
    );
    write_files(&py, dir.path(), &spec);
    let a = read(&p("a.uff"), &opts(r)).unwrap();
    assert_eq!(a.len(), 2 * 19 * 60);
    // The same decimal values: exactly the CSV's points.
    let strip = |v: &[MobilityPoint]| v.iter().map(|q| MobilityPoint { line: 0, ..*q }).collect::<Vec<_>>();
    assert_eq!(strip(&a), strip(&csv));
    agrees_with_pyuff(&py, &p("a.uff"), &a, 11, &|_| 1.0);
    let b = read(&p("b.unv"), &opts(r)).unwrap();
    same_points(&b, &csv, 1e-9, "B: Cartesian 2411, local systems, receptance, uneven");
    agrees_with_pyuff(&py, &p("b.unv"), &b, 8, &|_| 1.0);
    let c = read(&p("c.uff"), &opts(r)).unwrap();
    same_points(&c, &csv, 1e-5, "C: cylindrical 15 + 18, accelerance, single precision");
    agrees_with_pyuff(&py, &p("c.uff"), &c, 12, &|_| 1.0);
    let quarter_csv = read_mobility_csv(&quarter.csv(), "q.csv").unwrap();
    let y_axis = UffOptions {
        axis: Some(TyreAxis::Y),
        ..opts(r)
    };
    let d = read(&p("d.uff"), &y_axis).unwrap();
    same_points(
        &d,
        &quarter_csv,
        1e-15,
        "D: Cartesian 15 about Y, reference at 90°, signed directions",
    );
    agrees_with_pyuff(&py, &p("d.uff"), &d, 11, &|d| qdir(d % 3).2);
    // About the default X axis the same file is off the belt (the radius is measured in the
    // X = l plane), with a hint at --uff-axis.
    let e = read(&p("d.uff"), &opts(r)).unwrap_err();
    assert!(e.contains("node ") && e.contains("--uff-axis"), "{e}");

    // The CLI fits the UFF and the CSV to the same tyre.
    let csv_path = p("m.csv");
    std::fs::write(&csv_path, t.csv()).unwrap();
    let fit = |measured: &Path| -> Value {
        let out = Command::new(env!("CARGO_BIN_EXE_tirevib"))
            .args(["identify", "belt", "--measured"])
            .arg(measured)
            .args([
                "--preset",
                "wrangler-fig13",
                "--fit",
                "belt.a22,belt.b22",
                "--stages",
                "global",
                "--nmax",
                "18",
                "--format",
                "json",
            ])
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let mut v: Value = serde_json::from_slice(&out.stdout).unwrap();
        for k in ["seconds", "measured"] {
            v.as_object_mut().unwrap().remove(k);
        }
        v
    };
    let (from_csv, from_uff) = (fit(&csv_path), fit(&p("a.uff")));
    assert_eq!(from_csv, from_uff);
    let a22 = from_uff["parameters"][0]["fitted"].as_f64().unwrap();
    assert!((a22 / 23e6 - 1.0).abs() < 1e-5, "{from_uff}");
}

/// pyuff datasets for the error cases: two nodes of radius 0.3 m at θ = 0 and 90° (global
/// Cartesian about X) and an FRF between them.
fn frf(rsp: i64, rsp_dir: i64, ref_dir: i64) -> Value {
    json!({
        "type": 58, "func_type": 4, "rsp_node": rsp, "rsp_dir": rsp_dir, "ref_node": 1, "ref_dir": ref_dir,
        "abscissa_spacing": 1, "abscissa_spec_data_type": 18, "ordinate_spec_data_type": 11,
        "orddenom_spec_data_type": 13, "x": [10.0, 20.0], "re": [1e-3, 2e-3], "im": [-1e-3, 5e-4]
    })
}

fn nodes2(second: [f64; 3], def: i64) -> Value {
    json!({"type": 2411, "node_nums": [1, 2], "def_cs": [0, def], "disp_cs": [0, def], "color": [1, 1],
           "x": [0.0, second[0]], "y": [0.3, second[1]], "z": [0.0, second[2]]})
}

#[test]
fn pyuff_files_with_missing_or_inconsistent_data_are_refused_in_one_line() {
    let Some(py) = pyuff_python() else { return };
    let dir = tempfile::tempdir().unwrap();
    let good = || frf(2, 3, 2);
    let at90 = [0.0, 0.0, 0.3];
    let with = |f: &dyn Fn(&mut Value)| {
        let mut v = good();
        f(&mut v);
        v
    };
    let s45 = 0.3 * std::f64::consts::FRAC_1_SQRT_2;
    let cases: Vec<(&str, Vec<Value>, &str)> = vec![
        ("ok", vec![nodes2(at90, 0), good()], ""),
        ("real", vec![nodes2(at90, 0), with(&|v| {
            v.as_object_mut().unwrap().remove("im");
        })], "ordinate data type 4 is real-only"),
        ("time", vec![nodes2(at90, 0), with(&|v| v["func_type"] = 1.into())], "function type 1 (time response) is not a frequency response function"),
        ("general", vec![nodes2(at90, 0), with(&|v| v["ordinate_spec_data_type"] = 1.into())], "ordinate specific data type 1 (general)"),
        ("denominator", vec![nodes2(at90, 0), with(&|v| v["orddenom_spec_data_type"] = 0.into())], "denominator specific data type 0 is not excitation force (13)"),
        ("abscissa", vec![nodes2(at90, 0), with(&|v| v["abscissa_spec_data_type"] = 17.into())], "abscissa specific data type 17 (time)"),
        ("missing-node", vec![nodes2(at90, 0), frf(9, 3, 2)], "response node 9 has no geometry"),
        ("no-geometry", vec![good()], "no node geometry"),
        ("duplicate", vec![nodes2(at90, 0), good(), frf(2, -3, -2)], "duplicates the FRF of dataset 58 at line"),
        ("rotation", vec![nodes2(at90, 0), frf(2, 5, 2)], "response direction 5 of node 2 is a rotation"),
        ("misaligned", vec![nodes2([0.0, s45, s45], 0), good()], "response direction +3 of node 2 (displacement coordinate system 0) is not along the radial, circumferential or axial direction at its angle 45 deg"),
        ("twice", vec![nodes2([0.0, 0.0, 0.45], 0), json!({"type": 2411, "node_nums": [1, 2], "def_cs": [0, 0], "disp_cs": [0, 0], "color": [1, 1], "x": [0.0, 0.0], "y": [0.45, 0.0], "z": [0.0, 0.45]}), good()], "node 1 is defined twice"),
        ("radius", vec![nodes2([0.0, 0.0, 0.33], 0), good()], "node 2: radius 0.33 m from the tyre axis differs from the median radius 0.3 m"),
        ("mm", vec![json!({"type": 2411, "node_nums": [1, 2], "def_cs": [0, 0], "disp_cs": [0, 0], "color": [1, 1], "x": [0.0, 0.0], "y": [300.0, 0.0], "z": [0.0, 300.0]}), good()], "node 2: radius 300 m from the tyre axis is off the belt: the start tyre's belt.radius is 0.3 m (allowed ±15 %) — millimetres?"),
        ("width", vec![nodes2([0.15, 0.0, 0.3], 0), good()], "node 2: axial position l = 0.15 m is off the belt"),
        ("undefined-cs", vec![nodes2(at90, 7), good()], "node 2: definition coordinate system 7 is not defined"),
        ("spherical", vec![systems(&[(7, 2, cyl_about_x([0.0; 3]))]), nodes2(at90, 7), good()], "coordinate system 7 is spherical"),
        ("not-rotation", vec![systems(&[(7, 0, [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [0.0; 3]])]), nodes2(at90, 7), good()], "coordinate system 7: the axes are left-handed"),
        ("mixed", vec![systems(&[(7, 1, cyl_about_x([0.0; 3]))]), nodes2([0.3, 90.0, 0.0], 7), good()], "node 1 is defined in Cartesian coordinate system 0 but node 2 in cylindrical system 7"),
        ("binary", vec![nodes2(at90, 0), with(&|v| v["binary"] = 1.into())], "binary dataset 58b is not supported"),
        ("units", vec![json!({"type": 164, "units_code": 5, "units_description": "mm/N", "temp_mode": 1, "length": 1000.0, "force": 1.0, "temp": 1.0, "temp_offset": 273.15}), nodes2(at90, 0), good()], "are not SI: length factor 1000"),
    ];
    let mut spec = serde_json::Map::new();
    for (name, sets, _) in &cases {
        spec.insert(
            dir.path().join(format!("{name}.uff")).display().to_string(),
            Value::Array(sets.clone()),
        );
    }
    write_files(&py, dir.path(), &Value::Object(spec));
    for (name, _, expected) in &cases {
        let path = dir.path().join(format!("{name}.uff"));
        let text = String::from_utf8_lossy(&std::fs::read(&path).unwrap()).into_owned();
        let got = read_mobility_uff(&text, &format!("{name}.uff"), &opts(0.3)).map_err(|e| e.to_string());
        if expected.is_empty() {
            let p = got.unwrap();
            assert_eq!((p.len(), p[0].theta_deg, p[0].response), (2, 90.0, Component::Radial));
            continue;
        }
        let e = got.expect_err(name);
        assert!(
            e.starts_with(&format!("{name}.uff: ")) && e.contains(expected),
            "{name}: {e}"
        );
        assert!(!e.contains('\n'), "{name}: {e}");
        assert!(e.contains("dataset") || e.contains("node"), "{name}: {e}");
    }
    // The CLI: exit 1, one line; --uff-axis on cylindrical geometry or on a CSV is refused.
    let run = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_tirevib")).args(args).output().unwrap();
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).trim().to_string(),
        )
    };
    let bad = dir.path().join("misaligned.uff");
    let (code, e) = run(&["identify", "belt", "--measured", bad.to_str().unwrap()]);
    assert!(code == Some(1) && e.lines().count() == 1 && e.contains("node 2"), "{e}");
    let cyl = dir.path().join("cyl.uff");
    write_files(
        &py,
        dir.path(),
        &json!({cyl.display().to_string(): [
            systems(&[(7, 1, cyl_about_x([0.0; 3]))]),
            json!({"type": 2411, "node_nums": [1, 2], "def_cs": [7, 7], "disp_cs": [7, 7], "color": [1, 1],
                   "x": [0.3, 0.3], "y": [0.0, 90.0], "z": [0.0, 0.0]}),
            frf(2, 1, 1),
        ]}),
    );
    let text = std::fs::read_to_string(&cyl).unwrap();
    let p = read_mobility_uff(&text, "cyl.uff", &opts(0.3)).unwrap();
    assert_eq!(
        (p[1].theta_deg, p[1].response, p[1].y),
        (90.0, Component::Radial, C64::new(2e-3, 5e-4))
    );
    let (code, e) = run(&[
        "identify",
        "belt",
        "--measured",
        cyl.to_str().unwrap(),
        "--uff-axis",
        "z",
    ]);
    assert!(
        code == Some(1) && e.contains("--uff-axis z applies to Cartesian geometry"),
        "{e}"
    );
    let csv = dir.path().join("m.csv");
    std::fs::write(
        &csv,
        "f_hz,theta_deg,l_m,force,response,re,im\n10,0,0,radial,radial,1,0\n",
    )
    .unwrap();
    let (code, e) = run(&[
        "identify",
        "belt",
        "--measured",
        csv.to_str().unwrap(),
        "--uff-axis",
        "y",
    ]);
    assert!(
        code == Some(1) && e.contains("--uff-axis") && e.contains("only for UFF"),
        "{e}"
    );
}

/// The README's example `docs/examples/measured-belt.uff` as pyuff writes it: units (SI), a
/// cylindrical coordinate system about the global X (2420), 19 nodes at θ = 0, 10, …, 180° on
/// the belt centre line (2411) and their radial/radial mobilities at 16, 32, …, 480 Hz (58).
fn example_spec(path: &Path) -> Value {
    let theta: Vec<f64> = (0..=18).map(|j| j as f64 * 10.0).collect();
    let f: Vec<f64> = (1..=30).map(|k| k as f64 * 16.0).collect();
    let t = truth_on(theta, vec![0.0], f);
    let r = t.radius;
    let mut sets = vec![
        json!({"type": 164, "units_code": 1, "units_description": "SI", "temp_mode": 2,
               "length": 1.0, "force": 1.0, "temp": 1.0, "temp_offset": 273.15}),
        systems(&[(2, 1, cyl_about_x([0.0; 3]))]),
        geometry(2411, &t.nodes(0.0), &|_| 2, &|_| 2, &|l, th| [r, th, l]),
    ];
    sets.extend(t.frfs(11, true, true, &|_| (1, 1, 1.0)));
    json!({path.display().to_string(): sets})
}

/// The README's command, run from the repository root.
const README_EXAMPLE: &str = "tirevib identify belt --measured docs/examples/measured-belt.uff --preset wrangler-fig13 --fit belt.a22,belt.b22 --stages global --nmax 18";

#[test]
fn the_readme_uff_example_is_what_pyuff_writes_and_fits_back() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    assert!(readme.contains(README_EXAMPLE), "the README shows {README_EXAMPLE}");
    let committed = root.join("docs/examples/measured-belt.uff");
    if let Some(py) = pyuff_python() {
        let dir = tempfile::tempdir().unwrap();
        let fresh = dir.path().join("measured-belt.uff");
        write_files(&py, dir.path(), &example_spec(&fresh));
        let fresh = std::fs::read(&fresh).unwrap();
        if std::env::var_os("TIREVIB_BLESS").is_some() {
            std::fs::create_dir_all(committed.parent().unwrap()).unwrap();
            std::fs::write(&committed, &fresh).unwrap();
        }
        assert!(
            std::fs::read(&committed).ok() == Some(fresh),
            "{} differs from what pyuff writes (TIREVIB_BLESS=1 rewrites it)",
            committed.display()
        );
    }
    let args: Vec<&str> = README_EXAMPLE.split_whitespace().skip(1).collect();
    let out = Command::new(env!("CARGO_BIN_EXE_tirevib"))
        .args(&args)
        .args(["--format", "json"])
        .current_dir(&root)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["measured_values"], 19 * 30);
    let fitted = |k: usize| v["parameters"][k]["fitted"].as_f64().unwrap();
    assert!(
        (fitted(0) / 23e6 - 1.0).abs() < 1e-5 && (fitted(1) / 14.0 - 1.0).abs() < 1e-5,
        "{v}"
    );
}
