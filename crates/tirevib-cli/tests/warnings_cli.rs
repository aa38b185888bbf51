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
