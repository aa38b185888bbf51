//! Numerical health on the command line (issue 13): every JSON output of the solving commands
//! has a top-level `warnings` array (empty for the presets), and a flagged result gives one
//! `warning: …` line per warning on stderr while the rows stay as they were.

use assert_cmd::Command;

fn run(args: &[&str]) -> (String, String) {
    let out = Command::cargo_bin("tirevib").unwrap().args(args).output().unwrap();
    let (o, e) = (
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    );
    assert!(out.status.success(), "{args:?} failed: {e}");
    (o, e)
}

fn json(args: &[&str]) -> (serde_json::Value, String) {
    let mut all = args.to_vec();
    all.extend(["--format", "json"]);
    let (o, e) = run(&all);
    (serde_json::from_str(&o).unwrap(), e)
}

#[test]
fn every_solving_command_has_a_warnings_array() {
    let commands: [&[&str]; 10] = [
        &["ring", "modes"],
        &["shell", "modes", "--n", "2..4", "--fmax", "300"],
        &[
            "shell",
            "campbell",
            "--n",
            "2..3",
            "--speed-range",
            "0:100:3",
            "--fmax",
            "250",
        ],
        &["rolling", "modes", "--speeds", "0,100", "--fmax", "150"],
        &["rolling", "campbell", "--speed-range", "0:150:4", "--fmax", "150"],
        &["belt", "map", "--nmax", "4", "--fmax", "100", "--df", "5"],
        &["belt", "mobility", "--nmax", "8", "--fmax", "100", "--df", "5"],
        &["belt", "impulse", "--nmax", "8", "--fmax", "100", "--df", "5"],
        &["shell", "modes", "--n", "2", "--fmax", "300", "--verify"],
        &["ring", "modes", "--model", "extensible", "--speeds", "0,120"],
    ];
    for args in commands {
        let (v, e) = json(args);
        let w = v
            .get("warnings")
            .unwrap_or_else(|| panic!("{args:?}: no warnings field"));
        assert_eq!(w.as_array().map(Vec::len), Some(0), "{args:?}: {w}");
        assert!(!e.contains("warning: "), "{args:?}: {e}");
    }
}

/// The inextensible ring a hair below its n = 2 critical speed: p̄² keeps 1e-12 of its terms.
#[test]
fn a_flagged_result_is_in_the_json_and_on_stderr() {
    let (c, _) = json(&["ring", "critical-speeds", "--n", "2"]);
    let oc = c["critical_speeds"][0]["instability_rad_s"].as_f64().unwrap();
    let speed = format!("{}", oc * (1.0 - 1e-12));
    let args = [
        "ring",
        "modes",
        "--n",
        "2",
        "--model",
        "inextensible",
        "--speeds",
        &speed,
    ];
    let (v, e) = json(&args);
    let w = v["warnings"].as_array().unwrap();
    assert_eq!(w.len(), 2, "{w:?}");
    for x in w {
        assert_eq!(x["kind"], "near-critical");
        assert_eq!(x["n"], 2);
        assert!(x["value"].as_f64().unwrap() > x["limit"].as_f64().unwrap(), "{x}");
        assert!(x["message"].as_str().unwrap().contains("near a critical speed"));
    }
    assert_eq!(v["modes"].as_array().unwrap().len(), 2);
    assert_eq!(
        e.lines()
            .filter(|l| l.starts_with("warning: ring inextensible n = 2"))
            .count(),
        2,
        "{e}"
    );
    // CSV: the same rows as without the check, the warnings on stderr only.
    let mut csv = args.to_vec();
    csv.extend(["--format", "csv"]);
    let (o, e) = run(&csv);
    assert_eq!(o.lines().count(), 3, "{o}");
    assert!(!o.contains("warning"));
    let lines: Vec<&str> = e.lines().collect();
    assert_eq!(lines.len(), 2, "{e}");
    assert!(lines
        .iter()
        .all(|l| l.starts_with("warning: ") && l.contains("estimated relative error")));
}

/// The commands that gained their diagnostics with the shapes, peaks, closed forms and fits:
/// the presets give an empty `warnings` array and no `warning:` line.
#[test]
fn the_other_commands_have_a_warnings_array_too() {
    let dir = tempfile::tempdir().unwrap();
    let (m, _) = json(&[
        "rolling", "modes", "--speeds", "100", "--which", "loaded", "--fmax", "150",
    ]);
    let f = m["modes"][0]["f_hz"].as_f64().unwrap().to_string();
    let freq = dir.path().join("f.csv");
    std::fs::write(
        &freq,
        "n,f_hz\n0,99.13841513741201\n1,101.49766226\n2,117.69287738\n3,143.10115097\n4,173.00344113\n",
    )
    .unwrap();
    let freq = freq.to_str().unwrap();
    let commands: [&[&str]; 9] = [
        &["belt", "peaks", "--n", "0..2", "--fmax", "300", "--df", "2"],
        &["ring", "critical-speeds"],
        &["ring", "critical-speeds", "--spin-tension"],
        &["shell", "shape", "--points", "5"],
        &[
            "shell",
            "shape",
            "--points",
            "3",
            "--field",
            "--phi-points",
            "3",
            "--speed",
            "20",
        ],
        &["rolling", "shape", "--speed", "100", "--f", &f, "--points", "5"],
        &["belt", "closed-form"],
        &["rolling", "identify", "--frequencies", freq],
        &["identify", "rolling", "--measured", freq],
    ];
    for args in commands {
        let (v, e) = json(args);
        let w = v
            .get("warnings")
            .unwrap_or_else(|| panic!("{args:?}: no warnings field"));
        assert_eq!(w.as_array().map(Vec::len), Some(0), "{args:?}: {w}");
        assert!(!e.contains("warning: "), "{args:?}: {e}");
    }
}

/// A nearly flat sidewall (φ_s = 0.001°) makes Eq 47's denominator cancel; a frequency that is
/// not natural gives a rolling shape with a large boundary residual: both in the JSON and on
/// stderr, the rows unchanged.
#[test]
fn closed_form_and_shape_warnings_reach_json_and_stderr() {
    let (v, e) = json(&["belt", "closed-form", "--phi-s", "0.001"]);
    let w = v["warnings"].as_array().unwrap();
    assert_eq!(w.len(), 2, "{w:?}");
    assert!(w.iter().all(|x| x["kind"] == "cancellation"), "{w:?}");
    assert_eq!(
        e.lines().filter(|l| l.starts_with("warning: belt closed form")).count(),
        2,
        "{e}"
    );
    let (plain, _) = json(&["belt", "closed-form"]);
    assert_eq!(
        v["quantities"].as_array().unwrap().len(),
        plain["quantities"].as_array().unwrap().len()
    );
    let (v, e) = json(&["rolling", "shape", "--speed", "100", "--f", "50", "--points", "5"]);
    let w = v["warnings"].as_array().unwrap();
    assert_eq!(w.len(), 1, "{w:?}");
    assert_eq!(
        (w[0]["kind"].as_str(), w[0]["f_hz"].as_f64()),
        (Some("residual"), Some(50.0))
    );
    assert_eq!(w[0]["value"], v["bc_residual"]);
    assert_eq!(
        e.lines()
            .filter(|l| l.starts_with("warning: 50 Hz is not a natural frequency"))
            .count(),
        1,
        "{e}"
    );
    // CSV: the rows only, the warning on stderr.
    let (o, e) = run(&[
        "rolling", "shape", "--speed", "100", "--f", "50", "--points", "5", "--format", "csv",
    ]);
    assert_eq!(o.lines().count(), 6, "{o}");
    assert!(e.starts_with("warning: "), "{e}");
}

/// `rolling special-point` and `rolling discriminant`: Input I gives an empty `warnings` array;
/// a contact angle 1e-3 short of 2π makes f1(x) of Eq (3.14) cancel, flagged in the JSON (with
/// Ω* and f*) and as one stderr line in every format, the rows unchanged.
#[test]
fn special_point_and_discriminant_warnings() {
    for args in [
        &["rolling", "special-point"][..],
        &["rolling", "discriminant", "--speed", "154", "--fmax", "200"],
        &["rolling", "discriminant", "--speed", "0", "--fmax", "400"],
    ] {
        let (v, e) = json(args);
        assert_eq!(v["warnings"].as_array().map(Vec::len), Some(0), "{args:?}: {v}");
        assert!(!e.contains("warning: "), "{args:?}: {e}");
    }
    let dir = tempfile::tempdir().unwrap();
    let (preset, _) = run(&["presets", "--show", "input-i"]);
    let angle = 2.0 * std::f64::consts::PI - 1e-3;
    let text: String = preset
        .lines()
        .map(|l| {
            if l.starts_with("contact_angle") {
                format!("contact_angle = {angle}\n")
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    assert!(text.contains(&format!("contact_angle = {angle}")), "{text}");
    let file = dir.path().join("near-2pi.toml");
    std::fs::write(&file, text).unwrap();
    let file = file.to_str().unwrap();
    let (v, e) = json(&["rolling", "special-point", "--tire", file]);
    let w = v["warnings"].as_array().unwrap();
    assert_eq!(w.len(), 1, "{w:?}");
    assert_eq!(w[0]["kind"], "cancellation");
    assert_eq!(w[0]["speed_rad_s"], v["speed_rad_s"]);
    assert_eq!(w[0]["f_hz"], v["f_hz"]);
    assert!(w[0]["message"].as_str().unwrap().contains("Eq (3.14)"), "{}", w[0]);
    assert_eq!(
        e.lines()
            .filter(|l| l.starts_with("warning: rolling special point"))
            .count(),
        1,
        "{e}"
    );
    let (o, e) = run(&["rolling", "special-point", "--tire", file, "--format", "csv"]);
    assert_eq!(o.lines().count(), 2, "{o}");
    assert_eq!(e.lines().filter(|l| l.starts_with("warning: ")).count(), 1, "{e}");
    // a2 = a0 (1 − 1e-11) with a0 < 0: a0 − a2 < 0, no special point. An input error (status 1)
    // in one line naming the coefficients; with a2 = a0 (1 + 1e-11) a result whose ω* cancels.
    let a0 = -8045.37f64;
    for (a2, ok) in [(a0 * (1.0 - 1e-11), false), (a0 * (1.0 + 1e-11), true)] {
        let text: String = preset
            .lines()
            .map(|l| {
                if l.starts_with("a2 ") {
                    format!("a2 = {a2}\n")
                } else {
                    format!("{l}\n")
                }
            })
            .collect();
        assert!(
            text.contains(&format!("a2 = {a2}")) && text.contains("a0 = -8045.37"),
            "{text}"
        );
        std::fs::write(dir.path().join("a2.toml"), text).unwrap();
        let out = Command::cargo_bin("tirevib")
            .unwrap()
            .args(["rolling", "special-point", "--format", "json", "--tire"])
            .arg(dir.path().join("a2.toml"))
            .output()
            .unwrap();
        let e = String::from_utf8_lossy(&out.stderr);
        if ok {
            assert!(out.status.success(), "{e}");
            let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
            assert_eq!(v["warnings"][0]["kind"], "cancellation", "{v}");
            assert!(v["warnings"][0]["message"].as_str().unwrap().contains("a0 - a2"), "{v}");
        } else {
            assert_eq!(out.status.code(), Some(1), "{e}");
            assert_eq!(e.lines().count(), 1, "{e}");
            assert!(
                e.starts_with("error: ") && e.contains("a0 = -8045.37") && e.contains("(a0 - a2)"),
                "{e}"
            );
        }
    }
}
