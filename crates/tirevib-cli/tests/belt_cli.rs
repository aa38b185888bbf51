//! `tirevib belt map | mobility | peaks | impulse`: layouts, conventions, errors.

use assert_cmd::Command;
use serde_json::Value;
use std::f64::consts::TAU;

/// `tirevib ARGS --format json`: its JSON and its stderr.
fn run(args: &[&str]) -> (Value, String) {
    let out = Command::cargo_bin("tirevib")
        .unwrap()
        .args(args)
        .args(["--format", "json"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    (
        serde_json::from_slice(&out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn run_json(args: &[&str]) -> Value {
    run(args).0
}

fn c(v: &Value) -> (f64, f64) {
    (v[0].as_f64().unwrap(), v[1].as_f64().unwrap())
}

#[test]
fn map_layout_is_n_by_f_of_re_im_pairs() {
    let j = run_json(&["belt", "map", "--nmax", "3", "--fmax", "20", "--df", "5"]);
    assert_eq!(j["f_hz"].as_array().unwrap().len(), 4);
    let ns: Vec<i64> = j["n"].as_array().unwrap().iter().map(|v| v.as_i64().unwrap()).collect();
    assert_eq!(ns, vec![0, 1, 2, 3]);
    let m = j["mobility"].as_array().unwrap();
    assert_eq!(m.len(), 4);
    assert_eq!(m[0].as_array().unwrap().len(), 4);
    assert_eq!(m[0][0].as_array().unwrap().len(), 2);
    assert!(j["convention"].as_str().unwrap().contains("Eq (25)"));
    // Rotating: n = −N..N.
    let j = run_json(&[
        "belt", "map", "--nmax", "2", "--fmax", "10", "--df", "10", "--speed", "40",
    ]);
    let ns: Vec<i64> = j["n"].as_array().unwrap().iter().map(|v| v.as_i64().unwrap()).collect();
    assert_eq!(ns, vec![-2, -1, 0, 1, 2]);
}

/// The map's JSON, serialised directly from the grid (not through a `serde_json::Value`), is
/// the text its value pretty-prints to: every field, the keys sorted as in every other JSON
/// output, two-space indentation and a final newline.
#[test]
fn map_json_is_the_text_of_its_value() {
    let out = Command::cargo_bin("tirevib")
        .unwrap()
        .args([
            "belt", "map", "--nmax", "2", "--fmax", "30", "--df", "10", "--speed", "20",
        ])
        .args(["--format", "json"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let v: Value = serde_json::from_str(&text).unwrap();
    // serde_json's parser may round the last digit of a number; the layout must be the same.
    let again = serde_json::to_string_pretty(&v).unwrap() + "\n";
    assert!(text.ends_with("}\n"));
    assert_eq!(text.lines().count(), again.lines().count());
    for (a, b) in text.lines().zip(again.lines()) {
        if a != b {
            let num = |l: &str| l.trim().trim_end_matches(',').parse::<f64>().unwrap();
            assert!((num(a) - num(b)).abs() <= 1e-15 * num(a).abs(), "{a} | {b}");
        }
    }
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(
        keys,
        [
            "convention",
            "f_hz",
            "force",
            "force_at_m",
            "mobility",
            "n",
            "response",
            "response_at_m",
            "sidewall_form",
            "speed_rad_s",
            "tyre",
            "warnings"
        ]
    );
    assert_eq!(v["speed_rad_s"], 20.0);
    assert_eq!(v["mobility"].as_array().unwrap().len(), 5);
}

#[test]
fn theta_mobility_is_the_inverse_dft_of_the_map() {
    let common = ["--nmax", "6", "--fmax", "300", "--df", "100", "--response-at", "0.03"];
    let map = run_json(&[&["belt", "map"][..], &common[..]].concat());
    let mob = run_json(&[&["belt", "mobility", "--theta", "0,60"][..], &common[..]].concat());
    assert_eq!(mob["theta_deg"].as_array().unwrap().len(), 2);
    for (j, theta) in [0.0f64, 60.0].iter().enumerate() {
        for k in 0..3 {
            // At rest ŵ(−n) = ŵ(n): Y(θ) = (1/2π)(Y0 + 2 Σ_{n≥1} Y_n cos nθ).
            let (mut re, mut im) = (0.0, 0.0);
            for n in 0..=6 {
                let (a, b) = c(&map["mobility"][n][k]);
                let w = if n == 0 {
                    1.0
                } else {
                    2.0 * (n as f64 * theta.to_radians()).cos()
                };
                re += w * a / TAU;
                im += w * b / TAU;
            }
            let (gr, gi) = c(&mob["mobility"][j][k]);
            assert!(
                (gr - re).abs() + (gi - im).abs() < 1e-12 * (re.abs() + im.abs()),
                "θ={theta} k={k}"
            );
        }
    }
    let tr = mob["truncation"]["max_relative_change"].as_array().unwrap();
    assert_eq!(tr.len(), 2);
    assert_eq!(mob["truncation"]["compared_nmax"], 3);
}

#[test]
fn peaks_find_the_rigid_rotation_mode_of_the_default_preset() {
    let j = run_json(&[
        "belt",
        "peaks",
        "--n",
        "0",
        "--force",
        "circumferential",
        "--fmax",
        "120",
        "--df",
        "1",
    ]);
    let p = &j["peaks"][0];
    assert_eq!(p["n"], 0);
    assert!((p["f_hz"].as_f64().unwrap() - 53.5).abs() < 0.5, "{p}");
    assert!((p["loss_factor"].as_f64().unwrap() - 0.04).abs() < 2e-3, "{p}");
    let out = Command::cargo_bin("tirevib")
        .unwrap()
        .args(["belt", "peaks", "--n", "0,1", "--fmax", "120", "--format", "csv"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.starts_with("n,f_hz,height,f_lower_hz,f_upper_hz,bandwidth_hz,loss_factor"),
        "{text}"
    );
}

#[test]
fn impulse_time_grid_and_layout() {
    let j = run_json(&[
        "belt", "impulse", "--nmax", "4", "--fmax", "200", "--df", "2", "--theta", "0,90",
    ]);
    let t = j["t_s"].as_array().unwrap();
    assert_eq!(t.len(), 200);
    assert!((t[1].as_f64().unwrap() - 1.0 / 400.0).abs() < 1e-15);
    let v = j["velocity"].as_array().unwrap();
    assert_eq!(v.len(), 2);
    assert_eq!(v[1].as_array().unwrap().len(), 200);
    // The point response starts with a positive velocity (the force pushes outwards).
    assert!(v[0][0].as_f64().unwrap() > 0.0);
}

#[test]
fn bad_options_are_rejected_with_names_and_ranges() {
    for (args, needle) in [
        (vec!["belt", "map", "--force-at", "0.2"], "--force-at"),
        (vec!["belt", "map", "--df", "0"], "--df"),
        (vec!["belt", "mobility", "--theta", "0,abc"], "--theta"),
        (vec!["belt", "peaks", "--preset", "ring-wrangler"], "[belt]"),
    ] {
        let out = Command::cargo_bin("tirevib").unwrap().args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let e = String::from_utf8_lossy(&out.stderr);
        assert!(e.contains(needle), "{args:?}: {e}");
    }
}

#[test]
fn out_file_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("m.csv");
    Command::cargo_bin("tirevib")
        .unwrap()
        .args(["belt", "map", "--nmax", "1", "--fmax", "2", "--format", "csv", "--out"])
        .arg(&p)
        .assert()
        .success();
    let text = std::fs::read_to_string(&p).unwrap();
    assert!(text.starts_with("n,f_hz,mobility_re,mobility_im,mobility_abs"));
    assert_eq!(text.lines().count(), 5);
}

/// JSON values equal apart from numbers, which agree to `rel` of the larger magnitude (and
/// the `scale` floor: the mobilities' round-off is relative to the largest of them).
fn json_close(a: &serde_json::Value, b: &serde_json::Value, rel: f64, scale: f64) -> bool {
    use serde_json::Value::{Array, Number, Object};
    match (a, b) {
        (Number(x), Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            (x - y).abs() <= rel * x.abs().max(y.abs()).max(scale)
        }
        (Array(x), Array(y)) => x.len() == y.len() && x.iter().zip(y).all(|(p, q)| json_close(p, q, rel, scale)),
        (Object(x), Object(y)) => {
            x.len() == y.len()
                && x.iter()
                    .all(|(k, v)| y.get(k).is_some_and(|w| json_close(v, w, rel, scale)))
        }
        _ => a == b,
    }
}

/// `--nmax` given: the output of the binary before the automatic choice (issue 15), stdout and
/// stderr, apart from the added `"nmax_selection": "given"` and the `"warnings": []` of
/// issue 13 (compared as JSON: every number within 1e-12 relative, since the belt's round 2 of
/// issue 16 changed the solve's arithmetic at the 1e-14 level; every other field equal).
#[test]
fn mobility_with_nmax_given_is_unchanged() {
    let (mut now, now_stderr) = run(&[
        "belt", "mobility", "--nmax", "6", "--fmax", "20", "--df", "5", "--theta", "0,90",
    ]);
    let data = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    let before = std::fs::read_to_string(data.join("belt_mobility_nmax6_before_issue15.json")).unwrap();
    let before: serde_json::Value = serde_json::from_str(&before).unwrap();
    let fields = now.as_object_mut().unwrap();
    assert_eq!(fields.remove("nmax_selection"), Some(serde_json::json!("given")));
    assert_eq!(fields.remove("warnings"), Some(serde_json::json!([])));
    assert!(json_close(&now, &before, 1e-12, 1e-20), "{now}\n{before}");
    let stderr = std::fs::read_to_string(data.join("belt_mobility_nmax6_before_issue15.stderr")).unwrap();
    assert_eq!(now_stderr, stderr);
    assert!(stderr.contains("truncating the sum at N = 3 instead of 6"), "{stderr}");
}

/// Without `--nmax`, N is doubled from 36 until the truncation change is at most 1 % at every
/// angle: the chosen N meets it, the N before it does not, and the sums equal those of the
/// chosen N given.
#[test]
fn mobility_without_nmax_chooses_a_converged_n() {
    let args = ["belt", "mobility", "--fmax", "300", "--df", "3", "--theta", "0,90"];
    let (auto, stderr) = run(&args);
    assert_eq!(auto["nmax_selection"], "auto");
    assert_eq!(auto["nmax_tolerance"], 0.01);
    assert_eq!(auto["nmax_cap"], 576);
    assert_eq!(auto["nmax_converged"], true);
    let n = auto["nmax"].as_u64().unwrap();
    let tried: Vec<(u64, f64)> = serde_json::from_value(auto["nmax_tried"].clone()).unwrap();
    assert_eq!(tried.first().unwrap().0, 36);
    assert_eq!(tried.last().unwrap().0, n);
    for w in tried.windows(2) {
        assert_eq!(w[1].0, 2 * w[0].0, "doubling");
        assert!(w[0].1 > 0.01, "{} already met the tolerance", w[0].0);
    }
    assert!(n > 36, "N = 36 does not converge for this tyre: {tried:?}");
    let changes: Vec<f64> = serde_json::from_value(auto["truncation"]["max_relative_change"].clone()).unwrap();
    assert_eq!(changes.len(), 2);
    assert!(changes.iter().all(|&c| c <= 0.01), "{changes:?}");
    assert_eq!(auto["truncation"]["compared_nmax"].as_u64().unwrap(), n / 2);
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.starts_with(&format!("note: N = {n} chosen automatically")),
        "{stderr}"
    );
    let given = run_json(&[&args[..], &["--nmax", &n.to_string()]].concat());
    assert_eq!(given["nmax_selection"], "given");
    assert_eq!(auto["mobility"], given["mobility"]);
    assert_eq!(auto["truncation"], given["truncation"]);
}

/// `--nmax-tolerance` and `--nmax-cap` set the automatic choice: a tighter tolerance picks an
/// N at least as large, a looser one at most as large, each meeting its own tolerance; the
/// JSON reports the values given; a cap reached first is marked not converged.
#[test]
fn mobility_tolerance_and_cap_options_steer_the_automatic_n() {
    let args = ["belt", "mobility", "--fmax", "300", "--df", "3", "--theta", "0,90"];
    let nmax_of = |extra: &[&str]| -> (Value, u64) {
        let j = run_json(&[&args[..], extra].concat());
        let n = j["nmax"].as_u64().unwrap();
        (j, n)
    };
    let (default, n_default) = nmax_of(&[]);
    assert_eq!(default["nmax_tolerance"], 0.01);
    let (loose, n_loose) = nmax_of(&["--nmax-tolerance", "0.05"]);
    let (tight, n_tight) = nmax_of(&["--nmax-tolerance", "0.004", "--nmax-cap", "1000"]);
    assert!(
        n_loose <= n_default && n_default <= n_tight,
        "{n_loose} {n_default} {n_tight}"
    );
    assert!(
        n_loose < n_tight,
        "the tolerances 5 % and 0.4 % pick the same N = {n_loose}"
    );
    for (j, tol, cap) in [(&loose, 0.05, 576), (&tight, 0.004, 1000)] {
        assert_eq!(j["nmax_selection"], "auto");
        assert_eq!(j["nmax_tolerance"], tol);
        assert_eq!(j["nmax_cap"], cap);
        assert_eq!(j["nmax_converged"], true);
        let changes: Vec<f64> = serde_json::from_value(j["truncation"]["max_relative_change"].clone()).unwrap();
        assert!(changes.iter().all(|&c| c <= tol), "{tol}: {changes:?}");
    }

    let (capped, stderr) = run(&[&args[..], &["--nmax-tolerance", "1e-6", "--nmax-cap", "100"]].concat());
    assert_eq!(capped["nmax"], 100);
    assert_eq!(capped["nmax_cap"], 100);
    assert_eq!(capped["nmax_tolerance"], 1e-6);
    assert_eq!(capped["nmax_converged"], false);
    let tried: Vec<u64> = capped["nmax_tried"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t[0].as_u64().unwrap())
        .collect();
    assert_eq!(tried, [36, 72, 100]);
    assert!(
        stderr.starts_with("note: N = 100 (the automatic choice's cap 100) does not meet the tolerance of 0.0001 %"),
        "{stderr}"
    );
}

/// Out-of-range `--nmax-tolerance` / `--nmax-cap`: one line naming the option, the value and
/// the allowed range (exit status 1); with `--nmax` they are refused as a usage error (exit
/// status 2), since a given N is not chosen.
#[test]
fn nmax_tolerance_and_cap_out_of_range_or_with_nmax_are_refused() {
    let base = ["belt", "mobility", "--fmax", "30", "--df", "3"];
    for (extra, code, line) in [
        (
            &["--nmax-tolerance", "0"][..],
            1,
            r#"error: --nmax-tolerance = "0" is invalid: allowed range [1e-6, 1] (a fraction of the peak)"#,
        ),
        (
            &["--nmax-tolerance", "1.5"],
            1,
            r#"error: --nmax-tolerance = "1.5" is invalid: allowed range [1e-6, 1] (a fraction of the peak)"#,
        ),
        (
            &["--nmax-cap", "20"],
            1,
            r#"error: --nmax-cap = "20" is invalid: allowed range [36, 2000] (at least the first N tried, 36)"#,
        ),
        (
            &["--nmax-cap", "2001"],
            1,
            r#"error: --nmax-cap = "2001" is invalid: allowed range [36, 2000] (at least the first N tried, 36)"#,
        ),
        (
            &["--nmax", "10", "--nmax-cap", "100"],
            2,
            "error: the argument '--nmax <NMAX>' cannot be used with '--nmax-cap <N>'",
        ),
        (
            &["--nmax-tolerance", "0.1", "--nmax", "10"],
            2,
            "error: the argument '--nmax-tolerance <FRACTION>' cannot be used with '--nmax <NMAX>'",
        ),
    ] {
        let out = Command::cargo_bin("tirevib")
            .unwrap()
            .args(base)
            .args(extra)
            .output()
            .unwrap();
        let e = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(code), "{extra:?}: {e}");
        assert_eq!(e.lines().count(), 1, "{extra:?}: {e}");
        assert!(e.starts_with(line), "{extra:?}: {e}");
        assert!(out.stdout.is_empty(), "{extra:?}");
    }
}
