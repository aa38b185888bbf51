//! Command-line tests of `tirevib identify ring|shell|rolling`: synthetic measurements made by
//! tirevib itself from a tyre that differs from the start preset, fitted back, and the fitted
//! tyre file accepted by the model commands; bad inputs fail with one-line errors.

use assert_cmd::Command;
use serde_json::Value;
use std::path::Path;

fn tirevib() -> Command {
    Command::cargo_bin("tirevib").unwrap()
}

fn run_json(args: &[&str]) -> Value {
    run_json_stderr(args).0
}

/// The JSON on stdout and the text on stderr of a successful run with `--format json`.
fn run_json_stderr(args: &[&str]) -> (Value, String) {
    let out = tirevib()
        .args(args)
        .args(["--format", "json"])
        .assert()
        .success()
        .get_output()
        .clone();
    (
        serde_json::from_slice(&out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// `dir/NAME.csv`: the inextensible natural frequencies at rest (one per n of `n`) of
/// ring-wrangler with `changes`, made by `tirevib ring modes`.
fn ring_measured(dir: &Path, name: &str, changes: &[(&str, f64)], n: &str) -> std::path::PathBuf {
    let truth = dir.join(format!("{name}.toml"));
    std::fs::write(&truth, perturbed("ring-wrangler", changes)).unwrap();
    let modes = run_json(&[
        "ring",
        "modes",
        "--tire",
        s(&truth),
        "--speeds",
        "0",
        "--n",
        n,
        "--model",
        "inextensible",
    ]);
    let mut csv = String::from("n,f_hz\n");
    for m in modes["modes"].as_array().unwrap().iter().step_by(2) {
        csv += &format!("{},{}\n", m["n"], m["f_rotating_hz"]);
    }
    let measured = dir.join(format!("{name}.csv"));
    std::fs::write(&measured, csv).unwrap();
    measured
}

fn failure(args: &[&str]) -> (i32, String) {
    let out = tirevib().args(args).assert().failure().get_output().clone();
    (out.status.code().unwrap(), String::from_utf8(out.stderr).unwrap())
}

/// The preset's TOML with `key = old` lines replaced.
fn perturbed(preset: &str, changes: &[(&str, f64)]) -> String {
    let toml = String::from_utf8(tirevib().args(["presets", "--show", preset]).output().unwrap().stdout).unwrap();
    let mut t: toml::Table = toml::from_str(&toml).unwrap();
    for (path, v) in changes {
        let (s, k) = path.split_once('.').unwrap();
        t[s].as_table_mut().unwrap()[k] = toml::Value::Float(*v);
    }
    toml::to_string(&t).unwrap()
}

fn param<'a>(v: &'a Value, name: &str) -> &'a Value {
    v["parameters"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == name)
        .unwrap()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn ring_fit_recovers_e_and_k_and_writes_a_usable_tyre() {
    let dir = tempfile::tempdir().unwrap();
    // ring-wrangler: E = 6.455e9 Pa, k = 1.904e7 N/m^3; the truth differs by +15 % / -12 %.
    let measured = ring_measured(
        dir.path(),
        "ring",
        &[
            ("ring.youngs_modulus", 7.42325e9),
            ("ring.foundation_stiffness", 1.67552e7),
        ],
        "2..8",
    );
    let fitted = dir.path().join("fitted.toml");
    let v = run_json(&[
        "identify",
        "ring",
        "--measured",
        s(&measured),
        "--preset",
        "ring-wrangler",
        "--out",
        s(&fitted),
    ]);
    let e = param(&v, "ring.youngs_modulus");
    assert_eq!(v["warnings"], serde_json::json!([]), "{v}");
    assert_eq!(e["start"].as_f64().unwrap(), 6.455e9);
    assert!((e["fitted"].as_f64().unwrap() / 7.42325e9 - 1.0).abs() < 1e-6, "{v}");
    let k = param(&v, "ring.foundation_stiffness");
    assert!((k["fitted"].as_f64().unwrap() / 1.67552e7 - 1.0).abs() < 1e-6, "{v}");
    assert!(e["std_error"].as_f64().unwrap() >= 0.0);
    assert!(v["rms_rel"].as_f64().unwrap() < 1e-8 && v["start_rms_rel"].as_f64().unwrap() > 0.01);
    let names: Vec<&str> = v["derived"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["K", "H", "E_h3", "p0_over_a_plus_k"]);
    assert_eq!(v["correlation"].as_array().unwrap().len(), 2);
    assert!(!v.to_string().contains("null"));
    // The fitted tyre reproduces the measured frequencies through `ring modes`.
    let again = run_json(&[
        "ring",
        "modes",
        "--tire",
        s(&fitted),
        "--speeds",
        "0",
        "--n",
        "2..8",
        "--model",
        "inextensible",
    ]);
    let measured_hz: Vec<f64> = std::fs::read_to_string(&measured)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    let again = again["modes"].as_array().unwrap();
    assert_eq!(again.len(), 2 * measured_hz.len());
    for (a, &fb) in again.iter().step_by(2).zip(&measured_hz) {
        let fa = a["f_rotating_hz"].as_f64().unwrap();
        assert!((fa / fb - 1.0).abs() < 1e-7, "{fa} vs {fb}");
    }
    // Table output names the sections.
    let out = tirevib()
        .args(["identify", "ring", "--measured", s(&measured)])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("ring.youngs_modulus") && text.contains("f_measured_hz"),
        "{text}"
    );
}

#[test]
fn shell_fit_recovers_youngs_modulus_from_labelled_modes() {
    let dir = tempfile::tempdir().unwrap();
    let truth = dir.path().join("truth.toml");
    // shell-example: E = 0.45 GPa; the truth is 12 % stiffer and k_z = 2e6 N/m^3.
    std::fs::write(
        &truth,
        perturbed(
            "shell-example",
            &[("shell.youngs_modulus", 0.504e9), ("shell.foundation_radial", 2.0e6)],
        ),
    )
    .unwrap();
    let modes = run_json(&[
        "shell",
        "modes",
        "--tire",
        s(&truth),
        "--speeds",
        "0",
        "--n",
        "2..9",
        "--fmax",
        "700",
    ]);
    let mut csv = String::from("n,m,parity,f_hz\n");
    for m in modes["modes"].as_array().unwrap() {
        if m["kind"] == "bending" && (m["m"] == -1 || m["m"] == 0) {
            csv += &format!(
                "{},{},{},{}\n",
                m["n"],
                m["m"],
                m["parity"].as_str().unwrap(),
                m["f_hz"]
            );
        }
    }
    let measured = dir.path().join("shell.csv");
    std::fs::write(&measured, &csv).unwrap();
    let fitted = dir.path().join("fitted.toml");
    let v = run_json(&[
        "identify",
        "shell",
        "--measured",
        s(&measured),
        "--preset",
        "shell-example",
        "--fit",
        "shell.youngs_modulus,shell.foundation_radial",
        "--out",
        s(&fitted),
    ]);
    assert_eq!(v["warnings"], serde_json::json!([]), "{v}");
    assert!(
        (param(&v, "shell.youngs_modulus")["fitted"].as_f64().unwrap() / 0.504e9 - 1.0).abs() < 1e-5,
        "{v}"
    );
    assert!(
        (param(&v, "shell.foundation_radial")["fitted"].as_f64().unwrap() / 2.0e6 - 1.0).abs() < 1e-3,
        "{v}"
    );
    let first = &v["residuals"][0];
    assert_eq!(
        (first["n"].as_u64(), first["m"].as_i64(), first["parity"].as_str()),
        (Some(2), Some(-1), Some("symmetric")),
        "{v}"
    );
    tirevib()
        .args(["shell", "modes", "--tire", s(&fitted), "--speeds", "0", "--n", "2"])
        .assert()
        .success();
}

#[test]
fn rolling_fit_starts_from_remark_1_and_writes_a0_a1_a2() {
    let dir = tempfile::tempdir().unwrap();
    let measured = dir.path().join("rolling.csv");
    // The frequencies of `rolling identify`'s test (Input I).
    std::fs::write(
        &measured,
        "n,f_hz\n0,99.13841513741201\n1,101.49766226\n2,117.69287738\n3,143.10115097\n4,173.00344113\n",
    )
    .unwrap();
    let fitted = dir.path().join("fitted.toml");
    let v = run_json(&["identify", "rolling", "--measured", s(&measured), "--out", s(&fitted)]);
    assert_eq!(v["warnings"], serde_json::json!([]), "{v}");
    assert!(
        (param(&v, "rolling.a0")["fitted"].as_f64().unwrap() + 8045.37).abs() < 1e-2,
        "{v}"
    );
    assert!(
        (param(&v, "rolling.a1")["fitted"].as_f64().unwrap() - 55661.5).abs() < 0.1,
        "{v}"
    );
    assert!(
        (param(&v, "rolling.a2")["fitted"].as_f64().unwrap() + 58109.6).abs() < 0.1,
        "{v}"
    );
    tirevib()
        .args(["rolling", "modes", "--tire", s(&fitted), "--speeds", "0"])
        .assert()
        .success();
}

#[test]
fn bad_inputs_fail_with_one_line_naming_the_problem() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "mode,f_hz\n2,100\n").unwrap();
    let (code, e) = failure(&["identify", "ring", "--measured", s(&bad)]);
    assert_eq!(code, 1);
    assert!(e.contains("missing column 'n'") && e.trim().lines().count() == 1, "{e}");
    std::fs::write(&bad, "n,f_hz\n2,100\n3,nan\n").unwrap();
    let (_, e) = failure(&["identify", "ring", "--measured", s(&bad)]);
    assert!(e.contains("line 3") && e.contains("f_hz"), "{e}");
    std::fs::write(&bad, "n,f_hz\n2,100\n3,120\n").unwrap();
    let (_, e) = failure(&["identify", "ring", "--measured", s(&bad), "--fit", "ring.colour"]);
    assert!(
        e.contains("--fit") && e.contains("ring.colour") && e.contains("ring.youngs_modulus"),
        "{e}"
    );
    let (_, e) = failure(&[
        "identify",
        "ring",
        "--measured",
        s(&bad),
        "--fit",
        "ring.pressure,ring.foundation_stiffness",
    ]);
    assert!(e.contains("do not determine"), "{e}");
    std::fs::write(&bad, "n,f_hz\n2,100\n").unwrap();
    let (_, e) = failure(&["identify", "ring", "--measured", s(&bad)]);
    assert!(
        e.contains("1 measured frequencies cannot determine 2 parameters"),
        "{e}"
    );
    let (_, e) = failure(&["identify", "shell", "--measured", s(&bad)]);
    assert!(e.contains("missing column 'm'"), "{e}");
}

/// Radial/radial mobilities of `tyre` on a θ × l × f grid as a measured CSV (rows shuffled by
/// writing frequency-major).
fn belt_csv(tyre: &tirevib::tyre::Tyre, path: &Path, positions: &[f64], nmax: u32) {
    use tirevib::identify::synthetic::{synthetic_mobilities, MeasurementGrid};
    let theta: Vec<f64> = (0..=18).map(|j| j as f64 * 10.0).collect();
    let f: Vec<f64> = (1..=60).map(|k| k as f64 * 8.0).collect();
    let grid = MeasurementGrid::radial(positions, &theta, &f, nmax);
    // Position-major, then angle, then frequency: every f.len()-th point has one frequency.
    let points = synthetic_mobilities(tyre, &grid, 0.0, 0).unwrap();
    let mut csv = String::from("f_hz,theta_deg,l_m,force,response,re,im\n");
    for k in 0..f.len() {
        for p in points.iter().skip(k).step_by(f.len()) {
            csv += &format!(
                "{},{},{},radial,radial,{:e},{:e}\n",
                p.f_hz, p.theta_deg, p.l_m, p.y.re, p.y.im
            );
        }
    }
    std::fs::write(path, csv).unwrap();
}

/// `dir/measured.csv`: the radial maps at l = 0 and 0.06 m of `wrangler-fig13` with a22 = 23e6
/// N/m and b22 = 14 N m (the preset: 20e6, 16), synthesis n ≤ 18.
fn belt_measured(dir: &Path) -> std::path::PathBuf {
    let start = tirevib::tyre::preset("wrangler-fig13").unwrap().tyre;
    let truth = tirevib::identify::params::set(&start, &["belt.a22", "belt.b22"], &[23e6, 14.0]).unwrap();
    let measured = dir.join("measured.csv");
    belt_csv(&truth, &measured, &[0.0, 0.06], 18);
    measured
}

#[test]
fn belt_fit_from_a_measured_csv_writes_a_usable_tyre() {
    let dir = tempfile::tempdir().unwrap();
    let measured = belt_measured(dir.path());
    let fitted = dir.path().join("fitted.toml");
    let v = run_json(&[
        "identify",
        "belt",
        "--measured",
        s(&measured),
        "--preset",
        "wrangler-fig13",
        "--fit",
        "belt.a22,belt.b22",
        "--stages",
        "global",
        "--nmax",
        "18",
        "--out",
        s(&fitted),
    ]);
    let a22 = param(&v, "belt.a22");
    assert_eq!(v["warnings"], serde_json::json!([]), "{v}");
    assert_eq!(a22["start"].as_f64().unwrap(), 20e6);
    assert!((a22["fitted"].as_f64().unwrap() / 23e6 - 1.0).abs() < 1e-5, "{v}");
    assert!(
        (param(&v, "belt.b22")["fitted"].as_f64().unwrap() / 14.0 - 1.0).abs() < 1e-5,
        "{v}"
    );
    assert_eq!(v["stages"].as_array().unwrap().len(), 1);
    assert_eq!(v["stages"][0]["stage"], "global");
    assert!(
        v["final_residual_rms"].as_f64().unwrap() < 1e-6 && v["start_residual_rms"].as_f64().unwrap() > 0.05,
        "{v}"
    );
    assert_eq!(v["measured_values"].as_u64().unwrap(), 2 * 19 * 60);
    assert!(!v.to_string().contains("null"));
    tirevib()
        .args(["belt", "mobility", "--tire", s(&fitted)])
        .assert()
        .success();
    // The paper's stages run and report a residual each.
    let v = run_json(&[
        "identify",
        "belt",
        "--measured",
        s(&measured),
        "--stages",
        "paper",
        "--nmax",
        "18",
    ]);
    let stages = v["stages"].as_array().unwrap();
    assert_eq!(stages.len(), 7);
    assert!(stages[0]["skipped"].as_bool().unwrap(), "{v}");
    assert!(stages.iter().all(|s| s["residual_rms"].as_f64().unwrap() >= 0.0));
    // Bad data: a missing force column, a wrong direction, angles in radians.
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "f_hz,theta_deg,l_m,response,re,im\n10,0,0,radial,1,0\n").unwrap();
    let (code, e) = failure(&["identify", "belt", "--measured", s(&bad)]);
    assert!(
        code == 1 && e.contains("missing column 'force'") && e.trim().lines().count() == 1,
        "{e}"
    );
    std::fs::write(&bad, "f_hz,theta_deg,l_m,force,response,re,im\n10,0,0,up,radial,1,0\n").unwrap();
    let (_, e) = failure(&["identify", "belt", "--measured", s(&bad)]);
    assert!(e.contains("line 2") && e.contains("force = \"up\""), "{e}");
    let mut csv = String::from("f_hz,theta_deg,l_m,force,response,re,im\n");
    for f in [10, 20] {
        for t in [0.0, std::f64::consts::FRAC_PI_2, std::f64::consts::PI] {
            csv += &format!("{f},{t},0,radial,radial,1,0.5\n");
        }
    }
    std::fs::write(&bad, csv).unwrap();
    let (_, e) = failure(&["identify", "belt", "--measured", s(&bad), "--stages", "paper"]);
    assert!(e.contains("radians"), "{e}");
}

/// Frequencies of a ring with half the foundation and no pressure, fitted by the pressure
/// alone from ring-wrangler: the optimum lies below 0 Pa, the fit stops at the bound and says
/// so in `warnings` and on stderr.
#[test]
fn a_fit_at_its_bound_is_flagged() {
    let dir = tempfile::tempdir().unwrap();
    let measured = ring_measured(
        dir.path(),
        "soft",
        &[("ring.pressure", 0.0), ("ring.foundation_stiffness", 0.952e7)],
        "2..6",
    );
    let args = [
        "identify",
        "ring",
        "--measured",
        s(&measured),
        "--preset",
        "ring-wrangler",
        "--fit",
        "ring.pressure",
    ];
    let v = run_json(&args);
    assert_eq!(param(&v, "ring.pressure")["at_bound"], true, "{v}");
    let w = v["warnings"].as_array().unwrap();
    assert_eq!(w.len(), 1, "{v}");
    assert_eq!(w[0]["kind"], "ill-determined");
    assert!(w[0]["message"].as_str().unwrap().contains("ring.pressure"), "{v}");
    let out = tirevib().args(args).assert().success().get_output().clone();
    let e = String::from_utf8(out.stderr).unwrap();
    assert_eq!(
        e.lines()
            .filter(|l| l.starts_with("warning: identify: ring.pressure"))
            .count(),
        1,
        "{e}"
    );
}

/// The page of a report folder: self-contained, every reference resolves; returns the
/// references.
fn report_page(dir: &Path) -> Vec<String> {
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(html.contains("Generated by tirevib"), "{html}");
    crate::report_cli::check_self_contained(&html);
    crate::report_cli::check_references(&html, dir)
}

fn json_file(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// The texts (title, axis labels, legend) of a report figure, which must hold `expected`.
fn assert_figure_texts(dir: &Path, name: &str, expected: &[&str]) {
    let svg = std::fs::read_to_string(dir.join("identify").join(name)).unwrap();
    let texts = tirevib_report::plot::svg_texts(&svg);
    for e in expected {
        assert!(texts.iter().any(|t| t == e), "{name}: no text {e:?} in {texts:?}");
    }
}

/// `identify belt --report DIR`: the page and its data files, whose numbers are those of the
/// command's JSON (parameters, correlation, stage residuals) and of the fit's own conversion
/// (the measured Fourier components); every reference of the page resolves and the figures
/// hold the measured, start and fitted series; a second run replaces the folder.
#[test]
fn belt_report_shows_the_fit_with_the_numbers_of_its_json() {
    let dir = tempfile::tempdir().unwrap();
    let start = tirevib::tyre::preset("wrangler-fig13").unwrap().tyre;
    let measured = belt_measured(dir.path());
    let report = dir.path().join("rep");
    let args = [
        "identify",
        "belt",
        "--measured",
        s(&measured),
        "--fit",
        "belt.a22,belt.b22",
        "--nmax",
        "18",
        "--report",
        s(&report),
    ];
    let (v, err) = run_json_stderr(&args);
    assert!(
        err.contains(&format!("report: {} (", report.join("index.html").display())),
        "{err}"
    );
    assert_eq!(v["report"], s(&report));
    let refs = report_page(&report);
    let mut files = vec![
        "parameters.csv",
        "parameters.json",
        "correlation.csv",
        "correlation.json",
        "residuals.svg",
        "residuals.csv",
        "residuals.json",
        "components.csv",
        "components.json",
        "components_map_measured.png",
        "components_map_start.png",
        "components_map_fitted.png",
        "components_curves.svg",
        "mobilities.csv",
        "mobilities.json",
    ];
    let angles = ["0", "40", "90", "180"];
    let bode: Vec<String> = angles.iter().map(|a| format!("mobility_theta_{a}.svg")).collect();
    files.extend(bode.iter().map(String::as_str));
    for name in &files {
        assert!(
            refs.contains(&format!("identify/{name}")),
            "{name} not on the page: {refs:?}"
        );
    }
    let mut written: Vec<String> = std::fs::read_dir(report.join("identify"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    written.sort();
    let mut listed: Vec<String> = files.iter().map(|f| f.to_string()).collect();
    listed.sort();
    assert_eq!(written, listed, "the folder holds exactly the page's files");
    // The figures: measured, start and fitted curves, labelled axes with units.
    assert_figure_texts(
        &report,
        "components_curves.svg",
        &[
            "n = 0",
            "n = 12",
            "measured",
            "start",
            "fitted",
            "frequency [Hz]",
            "|Y_n| [dB re 1 m/(N s)]",
        ],
    );
    for (a, name) in angles.iter().zip(&bode) {
        assert_figure_texts(
            &report,
            name,
            &[
                &format!("θ = {a}°, l = 0 m"),
                "measured",
                "start",
                "fitted",
                "|Y| [dB re 1 m/(N s)]",
                "phase [deg]",
            ],
        );
    }
    assert_figure_texts(
        &report,
        "residuals.svg",
        &["residual RMS", "log10 RMS of ln(Y_model/Y_measured)"],
    );
    // The data files carry the numbers of the command's JSON.
    let p = json_file(&report.join("identify/parameters.json"));
    assert_eq!(p["parameters"], v["parameters"]);
    assert_eq!(p["correlation"], v["correlation"]);
    let r = json_file(&report.join("identify/residuals.json"));
    let rows = r["residuals"].as_array().unwrap();
    assert_eq!(rows[0]["residual_rms"], v["start_residual_rms"]);
    let stages = v["stages"].as_array().unwrap();
    assert_eq!(rows.len(), stages.len() + 1);
    for (row, st) in rows[1..].iter().zip(stages) {
        assert_eq!(
            (&row["stage"], &row["residual_rms"], &row["feature"]),
            (&st["stage"], &st["residual_rms"], &st["feature"])
        );
    }
    assert_eq!(rows.last().unwrap()["residual_rms"], v["final_residual_rms"]);
    // The measured components are the fit's mirror + DFT of the l = 0 set.
    let points = tirevib::identify::csv::read_mobility_csv(&std::fs::read_to_string(&measured).unwrap(), "m").unwrap();
    let data = tirevib::identify::belt::BeltData::new(&points, "m", &start).unwrap();
    let set = data.sets.iter().find(|x| x.l_m == 0.0).unwrap();
    let dft = tirevib::identify::fourier::components(set, "m").unwrap();
    let c = json_file(&report.join("identify/components.json"));
    let rows = c["components"].as_array().unwrap();
    assert_eq!(rows.len(), 19 * 60);
    for row in rows.iter().step_by(37) {
        let n = row["n"].as_u64().unwrap() as usize;
        let f = row["f_hz"].as_f64().unwrap();
        let k = set.f_hz.iter().position(|&x| x == f).unwrap();
        // To the last bit but one (serde_json's reading of a float may round it once).
        let same = |key: &str, x: f64| (row[key].as_f64().unwrap() - x).abs() <= 2.0 * f64::EPSILON * x.abs();
        assert!(
            same("measured_re", dft[n][k].re) && same("measured_im", dft[n][k].im),
            "{row}"
        );
        for key in ["start_re", "start_im", "fitted_re", "fitted_im"] {
            assert!(row[key].is_f64(), "{key}: {row}");
        }
    }
    let m = json_file(&report.join("identify/mobilities.json"));
    let rows = m["mobilities"].as_array().unwrap();
    assert_eq!(rows.len(), 4 * 60);
    let shown: Vec<f64> = rows
        .iter()
        .step_by(60)
        .map(|r| r["theta_deg"].as_f64().unwrap())
        .collect();
    assert_eq!(shown, [0.0, 40.0, 90.0, 180.0]);
    for key in [
        "l_m",
        "f_hz",
        "measured_re",
        "measured_im",
        "start_re",
        "start_im",
        "fitted_re",
        "fitted_im",
    ] {
        assert!(rows[0][key].is_f64(), "{key}: {}", rows[0]);
    }
    // A second run replaces the report.
    std::fs::write(report.join("identify/stale.csv"), "old").unwrap();
    tirevib().args(args).assert().success();
    assert!(!report.join("identify/stale.csv").exists());
    report_page(&report);
}

/// `--report DIR` that is not a report folder (a user's folder, a file, a path under a file)
/// fails with one line naming it before anything is fitted or written (no `--out` file).
#[test]
fn an_unusable_report_folder_is_refused_before_the_fit() {
    let dir = tempfile::tempdir().unwrap();
    let measured = belt_measured(dir.path());
    let ring = dir.path().join("ring.csv");
    std::fs::write(&ring, "n,f_hz\n2,60\n3,75\n4,95\n").unwrap();
    let mine = dir.path().join("mine");
    std::fs::create_dir(&mine).unwrap();
    std::fs::write(mine.join("notes.txt"), "mine").unwrap();
    let file = dir.path().join("file.txt");
    std::fs::write(&file, "a file").unwrap();
    let under_file = file.join("rep");
    let fitted = dir.path().join("fitted.toml");
    for (bad, why) in [
        (&mine, "is not a tirevib report (it is not empty and has no index.html written by tirevib); choose another --report"),
        (&file, "is not a tirevib report (it is not a folder); choose another --report"),
        (&under_file, "cannot read"),
    ] {
        for measured_args in [
            ["belt", "--measured", s(&measured)],
            ["ring", "--measured", s(&ring)],
        ] {
            let mut args = vec!["identify"];
            args.extend(measured_args);
            args.extend(["--out", s(&fitted), "--report", s(bad)]);
            let (code, e) = failure(&args);
            assert!(code != 0 && e.lines().count() == 1, "{e}");
            assert!(e.contains(s(bad)) && e.contains(why), "{e}");
            assert!(!fitted.exists(), "{args:?} wrote --out before refusing --report");
        }
    }
    assert_eq!(std::fs::read_to_string(mine.join("notes.txt")).unwrap(), "mine");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "a file");
}

/// `identify ring --report DIR`: measured vs start vs fitted frequencies per n and the
/// parameter table, with the numbers of the command's JSON.
#[test]
fn ring_report_shows_the_frequencies_of_its_json() {
    let dir = tempfile::tempdir().unwrap();
    let measured = dir.path().join("ring.csv");
    std::fs::write(&measured, "n,f_hz\n2,60\n3,75\n4,95\n5,120\n6,150\n").unwrap();
    let report = dir.path().join("rep");
    let v = run_json(&["identify", "ring", "--measured", s(&measured), "--report", s(&report)]);
    assert_eq!(v["report"], s(&report));
    let refs = report_page(&report);
    for name in [
        "frequencies.svg",
        "frequencies.csv",
        "frequencies.json",
        "parameters.csv",
        "parameters.json",
        "correlation.csv",
        "correlation.json",
    ] {
        assert!(refs.contains(&format!("identify/{name}")), "{name}: {refs:?}");
    }
    assert_figure_texts(
        &report,
        "frequencies.svg",
        &[
            "measured",
            "start",
            "fitted",
            "frequency [Hz]",
            "circumferential order n",
        ],
    );
    let f = json_file(&report.join("identify/frequencies.json"));
    let rows = f["frequencies"].as_array().unwrap();
    let res = v["residuals"].as_array().unwrap();
    assert_eq!(rows.len(), 5);
    for (a, b) in rows.iter().zip(res) {
        for key in ["n", "speed_rad_s", "f_measured_hz", "f_start_hz", "f_fitted_hz"] {
            assert_eq!(a[key], b[key], "{key}");
        }
    }
    let p = json_file(&report.join("identify/parameters.json"));
    assert_eq!(p["parameters"], v["parameters"]);
    let c = json_file(&report.join("identify/correlation.json"));
    let pairs = c["correlation"].as_array().unwrap();
    assert_eq!(pairs.len(), 4);
    assert_eq!(
        (&pairs[1]["a"], &pairs[1]["b"], &pairs[1]["correlation"]),
        (
            &v["parameters"][0]["name"],
            &v["parameters"][1]["name"],
            &v["correlation"][0][1]
        )
    );
}

/// `belt mobility --format uff58` writes the geometry that `identify belt --measured` reads:
/// the file gives the points of `--format csv` (angles, positions, directions, values to the
/// 13 digits of the file), and a fit from the tyre that made it starts at that residual.
#[test]
fn belt_mobility_uff58_reads_back_in_identify() {
    use tirevib::belt::Component;
    use tirevib::identify::uff::{read_mobility_uff, UffOptions};
    let dir = tempfile::tempdir().unwrap();
    let start = tirevib::tyre::preset("wrangler-fig13").unwrap().tyre;
    let (belt, _) = start.belt().unwrap();
    let opts = UffOptions {
        axis: None,
        belt_radius_m: Some(belt.radius),
        belt_width_m: Some(belt.width),
    };
    for (force, response, force_at, response_at) in [
        (Component::Radial, Component::Radial, 0.0, 0.03),
        (Component::Radial, Component::Circumferential, 0.02, -0.03),
        (Component::Axial, Component::Axial, 0.0, 0.0),
    ] {
        let (fa, ra) = (force_at.to_string(), response_at.to_string());
        let (fs, rs) = (force.to_string(), response.to_string());
        let run = |format: &str, out: &Path| {
            tirevib()
                .args(["belt", "mobility", "--preset", "wrangler-fig13", "--nmax", "18"])
                .args(["--theta", "0,30,60,90,120,150,180", "--fmax", "120", "--df", "4"])
                .args([
                    "--force",
                    &fs,
                    "--response",
                    &rs,
                    "--force-at",
                    &fa,
                    "--response-at",
                    &ra,
                ])
                .args(["--format", format, "--out"])
                .arg(out)
                .assert()
                .success();
        };
        let (uff, csv) = (dir.path().join("m.uff"), dir.path().join("m.csv"));
        run("uff58", &uff);
        run("csv", &csv);
        let points = read_mobility_uff(&std::fs::read_to_string(&uff).unwrap(), "m.uff", &opts).unwrap();
        let mut rdr = csv::Reader::from_path(&csv).unwrap();
        let rows: Vec<[f64; 4]> = rdr
            .records()
            .map(|r| {
                let r = r.unwrap();
                [0, 1, 2, 3].map(|c| r[c].parse::<f64>().unwrap())
            })
            .collect();
        assert_eq!(points.len(), rows.len());
        assert_eq!(points.len(), 7 * 30);
        for (p, r) in points.iter().zip(&rows) {
            assert_eq!(
                (p.theta_deg, p.f_hz, p.l_m, p.force_l_m),
                (r[0], r[1], response_at, force_at)
            );
            assert_eq!((p.force, p.response), (force, response));
            let y = num_complex::Complex64::new(r[2], r[3]);
            assert!(
                (p.y - y).norm() <= 1e-12 * y.norm(),
                "{force}/{response} {r:?}: {}",
                p.y
            );
        }
        let v = run_json(&[
            "identify",
            "belt",
            "--measured",
            s(&uff),
            "--fit",
            "belt.a22",
            "--stages",
            "global",
            "--nmax",
            "18",
        ]);
        let rms = v["start_residual_rms"].as_f64().unwrap();
        assert!(rms < 1e-11, "{force}/{response}: start residual {rms}");
        let a22 = param(&v, "belt.a22");
        let (fitted, was) = (a22["fitted"].as_f64().unwrap(), a22["start"].as_f64().unwrap());
        assert!((fitted - was).abs() <= 1e-9 * was, "{fitted} {was}");
    }
}

/// The report's belt UFF files are in the convention of `belt mobility --format uff58`, so
/// `identify belt --measured` reads them back: the points of the report's CSV (θ, l, the
/// directions and the values to their 13 digits), and `identify belt` fits them.
#[test]
fn report_belt_uff_reads_back_in_identify() {
    use tirevib::belt::Component;
    use tirevib::identify::uff::{read_mobility_uff, UffOptions};
    let dir = tempfile::tempdir().unwrap();
    let rep = dir.path().join("report");
    tirevib()
        .args(["report", "--preset", "wrangler-fig13", "--out"])
        .arg(&rep)
        .assert()
        .success();
    let tyre = tirevib::tyre::preset("wrangler-fig13").unwrap().tyre;
    let (belt, _) = tyre.belt().unwrap();
    let opts = UffOptions {
        axis: None,
        belt_radius_m: Some(belt.radius),
        belt_width_m: Some(belt.width),
    };
    let l_t = 0.25 * belt.width;
    for (file, component, places) in [
        (
            "belt_mobility",
            Component::Radial,
            vec![(0.0, 0.0), (45.0, 0.0), (90.0, 0.0), (180.0, 0.0)],
        ),
        (
            "belt_azimuthal_mobility",
            Component::Circumferential,
            vec![(0.0, 0.0), (0.0, l_t)],
        ),
    ] {
        let uff = rep.join(format!("wrangler-fig13/{file}.uff"));
        let points = read_mobility_uff(&std::fs::read_to_string(&uff).unwrap(), "r.uff", &opts).unwrap();
        let mut rdr = csv::Reader::from_path(uff.with_extension("csv")).unwrap();
        let rows: Vec<[f64; 3]> = rdr
            .records()
            .map(|r| {
                let r = r.unwrap();
                [1, 2, 3].map(|c| r[c].parse::<f64>().unwrap())
            })
            .collect();
        assert_eq!(points.len(), rows.len(), "{file}");
        let per_curve = rows.len() / places.len();
        for (k, (p, r)) in points.iter().zip(&rows).enumerate() {
            let (theta, l) = places[k / per_curve];
            assert_eq!(
                (p.theta_deg, p.f_hz, p.l_m, p.force_l_m),
                (theta, r[0], l, 0.0),
                "{file}"
            );
            assert_eq!((p.force, p.response), (component, component), "{file}");
            let y = num_complex::Complex64::new(r[1], r[2]);
            assert!((p.y - y).norm() <= 1e-12 * y.norm(), "{file} {r:?}: {}", p.y);
        }
    }
    let uff = rep.join("wrangler-fig13/belt_mobility.uff");
    let v = run_json(&[
        "identify",
        "belt",
        "--measured",
        s(&uff),
        "--fit",
        "belt.a22",
        "--stages",
        "global",
        "--nmax",
        "2",
    ]);
    // Every value of the file is measured data (N = 48 would take 10^7 solves here: the
    // residual of the report's own N is checked on `belt mobility` files above).
    assert_eq!(v["measured_values"], 4 * 400, "{v}");
}
