//! `tirevib shell …` end to end.

use assert_cmd::Command;
use std::collections::BTreeMap;

fn tirevib() -> Command {
    Command::cargo_bin("tirevib").unwrap()
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = tirevib().args(args).args(["--format", "json"]).assert().success();
    serde_json::from_slice(&out.get_output().stdout).unwrap()
}

#[test]
fn modes_json_has_the_issue_fields_and_paper_values() {
    let v = json(&[
        "shell",
        "modes",
        "--preset",
        "shell-example",
        "--n",
        "9,16",
        "--speeds",
        "0,100",
    ]);
    let modes = v["modes"].as_array().unwrap();
    for key in [
        "n",
        "m",
        "parity",
        "speed_rad_s",
        "direction",
        "f_hz",
        "f_fixed_hz",
        "root_type",
        "kind",
        "omega_rad_s",
    ] {
        assert!(modes.iter().all(|m| m.get(key).is_some()), "missing {key}");
    }
    let love = modes
        .iter()
        .find(|m| m["n"] == 9 && m["m"] == 0 && m["speed_rad_s"] == 0.0 && m["kind"] == "bending")
        .unwrap();
    assert_eq!(love["parity"], "antisymmetric");
    assert_eq!(love["direction"], "standing");
    assert!((love["f_hz"].as_f64().unwrap() - 455.16).abs() < 0.01);
    // At rest every mode is standing, once; rotating splits into forward and backward.
    let at = |s: f64, d: &str| {
        modes
            .iter()
            .filter(|m| m["speed_rad_s"] == s && m["direction"] == d)
            .count()
    };
    assert_eq!(at(0.0, "forward") + at(0.0, "backward"), 0);
    assert!(at(100.0, "forward") > 0 && at(100.0, "forward") == at(100.0, "backward"));
    assert!(modes.iter().all(|m| m["f_hz"].as_f64().unwrap() >= 0.0));
    assert!(modes
        .iter()
        .all(|m| (1..=8).contains(&m["root_type"].as_u64().unwrap())));
}

#[test]
fn rigid_modes_are_listed_at_zero_hz() {
    let v = json(&["shell", "modes", "--n", "0..1", "--fmax", "100"]);
    let rigid: Vec<_> = v["modes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["kind"] == "rigid")
        .collect();
    assert_eq!(rigid.len(), 3);
    assert!(rigid.iter().all(|m| m["f_hz"] == 0.0));
}

#[test]
fn verify_agrees_with_ritz() {
    let out = tirevib()
        .args([
            "shell", "modes", "--n", "3,9", "--speeds", "0,200", "--verify", "--format", "json",
        ])
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    let checks = v["verify"].as_array().unwrap();
    assert_eq!(checks.len(), 2);
    for c in checks {
        assert!(c["verification"]["mismatches"].as_array().unwrap().is_empty());
        assert!(c["verification"]["max_rel_diff"].as_f64().unwrap() < 1e-5);
        assert!(c["verification"]["compared"].as_u64().unwrap() > 10);
        assert!(c["verification"]["recovered"].as_array().unwrap().is_empty());
    }
    // stderr counts the listed rows of each speed and, separately, the signed frequencies.
    let err = String::from_utf8_lossy(&out.get_output().stderr);
    let modes = v["modes"].as_array().unwrap();
    for c in checks {
        let s = c["speed_rad_s"].as_f64().unwrap();
        let listed = modes.iter().filter(|m| m["speed_rad_s"].as_f64() == Some(s)).count();
        let line = format!(
            "verified at {s} rad/s: {listed} modes listed; {} signed frequencies",
            c["verification"]["compared"]
        );
        assert!(err.contains(&line), "{line}\n{err}");
    }
    assert!(err.contains("agree with Rayleigh-Ritz"));
}

#[test]
fn shape_csv_and_field() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("shape.csv");
    tirevib()
        .args(["shell", "shape", "--n", "9", "--m", "0", "--points", "21", "--out"])
        .arg(&path)
        .assert()
        .success();
    let text = std::fs::read_to_string(&path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "x_m,u,v,w");
    assert_eq!(lines.len(), 22);
    // Love mode: W antisymmetric, one nodal cross-section at x = 0; normalised to 1.
    let w: Vec<f64> = lines[1..]
        .iter()
        .map(|l| l.split(',').nth(3).unwrap().parse().unwrap())
        .collect();
    assert!(w[10].abs() < 1e-9 && (w[0] + w[20]).abs() < 1e-9);
    assert!(w.iter().all(|x| x.abs() <= 1.0 + 1e-12));
    let v = json(&[
        "shell",
        "shape",
        "--n",
        "2",
        "--m",
        "-1",
        "--speed",
        "50",
        "--direction",
        "forward",
        "--field",
        "--points",
        "3",
        "--phi-points",
        "5",
    ]);
    assert_eq!(v["field"].as_array().unwrap().len(), 15);
    assert_eq!(v["mode"]["direction"], "forward");
    fails_with(
        &["shell", "shape", "--n", "2", "--m", "41", "--fmax", "100"],
        "no symmetric mode n = 2, m = 41",
    );
}

#[test]
fn campbell_tracks_branches_by_mac() {
    let v = json(&[
        "shell",
        "campbell",
        "--n",
        "2,9",
        "--speed-range",
        "0:200:11",
        "--fmax",
        "700",
    ]);
    let pts = v["branches"].as_array().unwrap();
    let mut branches: BTreeMap<u64, Vec<&serde_json::Value>> = BTreeMap::new();
    for p in pts {
        branches.entry(p["branch"].as_u64().unwrap()).or_default().push(p);
    }
    let mut full = 0;
    for b in branches.values() {
        // One identity per branch: n, parity, direction never change; frequency moves smoothly.
        assert!(b
            .iter()
            .all(|p| p["n"] == b[0]["n"] && p["parity"] == b[0]["parity"] && p["direction"] == b[0]["direction"]));
        for w in b.windows(2) {
            assert!(w[1]["speed_rad_s"].as_f64().unwrap() > w[0]["speed_rad_s"].as_f64().unwrap());
            assert!(w[1]["mac"].as_f64().unwrap() >= 0.5);
            assert!((w[1]["f_hz"].as_f64().unwrap() - w[0]["f_hz"].as_f64().unwrap()).abs() < 20.0);
        }
        if b.len() == 11 {
            full += 1;
        }
    }
    // n = 2 Rayleigh and n = 9 Love start at rest as one standing mode and split in two.
    let starts = |n: u64, m: i64| {
        branches
            .values()
            .filter(|b| b[0]["n"] == n && b[0]["branch_m"] == m && b[0]["speed_rad_s"] == 0.0 && b.len() == 11)
            .map(|b| b[0]["direction"].as_str().unwrap().to_string())
            .collect::<Vec<_>>()
    };
    assert_eq!(starts(2, -1), vec!["forward".to_string(), "backward".to_string()]);
    assert_eq!(starts(9, 0).len(), 2);
    assert!(full >= 10, "{full}");
}

fn fails_with(args: &[&str], needle: &str) {
    let out = tirevib().args(args).assert().failure();
    let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(err.contains(needle), "{args:?}: {err}");
}

#[test]
fn bad_input_is_reported_with_field_value_and_range() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.toml");
    let file = path.to_str().unwrap();
    let toml = tirevib::tyre::preset("shell-example").unwrap().toml;
    std::fs::write(&path, toml.replace("poisson_ratio = 0.45", "poisson_ratio = 0.7")).unwrap();
    fails_with(&["shell", "modes", "--tire", file], "shell.poisson_ratio = 0.7");
    std::fs::write(
        &path,
        toml.replace("edge_conditions = \"paper\"", "edge_conditions = \"dead\""),
    )
    .unwrap();
    fails_with(&["shell", "modes", "--tire", file], "edge_conditions");
    std::fs::write(&path, toml.replace("axial_tension = 0.0", "axial_tension = -1e9")).unwrap();
    fails_with(&["shell", "modes", "--tire", file], "shell.axial_tension = -1e9");
    fails_with(&["shell", "modes", "--n", "300"], "--n");
    fails_with(&["shell", "modes", "--fmax=-5"], "--fmax");
    fails_with(&["shell", "campbell", "--speed-range", "0:200"], "--speed-range");
    fails_with(&["shell", "modes", "--speeds", "0,inf"], "--speeds");
}

#[test]
fn verify_reports_complex_eigenvalues_of_the_paper_form() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("flutter.toml");
    std::fs::write(
        &path,
        r#"name = "paper form with axial tension"
[shell]
radius = 0.3546
thickness = 0.0011
length = 0.8558
poisson_ratio = 0.2074
density = 1200.0
youngs_modulus = 0.5e9
foundation_radial = 66724.0
foundation_tangential = 15751.0
pressure = 4362.0
axial_tension = 5115.0
"#,
    )
    .unwrap();
    let out = tirevib()
        .args(["shell", "modes", "--tire", path.to_str().unwrap()])
        .args(["--n", "4", "--speeds", "34.2", "--verify", "--format", "json"])
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    let check = &v["verify"][0]["verification"];
    let cm = check["complex_modes"].as_array().unwrap();
    assert!(!cm.is_empty(), "{check}");
    for key in [
        "n",
        "parity",
        "omega_rad_s",
        "omega_im_rad_s",
        "f_hz",
        "ritz_omega_rad_s",
        "ritz_omega_im_rad_s",
    ] {
        assert!(cm[0].get(key).is_some(), "{key} missing: {}", cm[0]);
    }
    assert!(cm.iter().any(|c| (c["f_hz"].as_f64().unwrap() - 887.48).abs() < 0.05));
    let err = String::from_utf8_lossy(&out.get_output().stderr);
    assert!(err.contains("complex eigenvalue pair"), "{err}");
    // Without --verify the user is told that complex eigenvalues are not searched for.
    let out = tirevib()
        .args([
            "shell",
            "modes",
            "--tire",
            path.to_str().unwrap(),
            "--n",
            "4",
            "--speeds",
            "34.2",
        ])
        .assert()
        .success();
    let err = String::from_utf8_lossy(&out.get_output().stderr);
    assert!(err.contains("not self-adjoint") && err.contains("--verify"), "{err}");
}

#[test]
fn negative_speeds_may_follow_the_option_as_a_separate_argument() {
    let v = json(&["shell", "modes", "--speeds", "-120,120", "--n", "2", "--fmax", "100"]);
    let modes = v["modes"].as_array().unwrap();
    let at = |s: f64| modes.iter().filter(|m| m["speed_rad_s"] == s).count();
    assert!(at(-120.0) > 0 && at(-120.0) == at(120.0), "{v}");
    let v = json(&[
        "shell",
        "campbell",
        "--n",
        "2",
        "--speed-range",
        "-50:50:3",
        "--fmax",
        "100",
    ]);
    assert!(v["branches"].as_array().is_some_and(|b| !b.is_empty()), "{v}");
}

#[test]
fn theory_sanders_from_the_option_and_the_tyre_file() {
    // --theory sanders: the n = 1 tilt is rigid (0 Hz) and the n = 2 Love mode drops from the
    // paper's 20.660 Hz to 19.110 Hz; JSON says which theory was used.
    let low = |v: &serde_json::Value| -> Vec<(u64, i64, String, f64)> {
        v["modes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| {
                (
                    m["n"].as_u64().unwrap(),
                    m["m"].as_i64().unwrap(),
                    m["kind"].as_str().unwrap().to_string(),
                    m["f_hz"].as_f64().unwrap(),
                )
            })
            .collect()
    };
    let args = ["shell", "modes", "--n", "1,2", "--fmax", "25"];
    let paper = json(&args);
    assert!(paper.get("theory").is_none());
    let p = low(&paper);
    assert!(
        p.iter()
            .any(|(n, m, k, f)| *n == 1 && *m == 0 && k != "rigid" && (f - 2.326).abs() < 1e-3),
        "{p:?}"
    );
    assert!(
        p.iter()
            .any(|(n, m, _, f)| *n == 2 && *m == 0 && (f - 20.660).abs() < 1e-3),
        "{p:?}"
    );
    let sanders = json(&[&args[..], &["--theory", "sanders"]].concat());
    assert_eq!(sanders["theory"], "sanders");
    let s = low(&sanders);
    assert!(
        s.iter()
            .filter(|m| m.0 == 1)
            .all(|(_, _, k, f)| k == "rigid" && *f == 0.0),
        "{s:?}"
    );
    assert!(
        s.iter()
            .any(|(n, m, _, f)| *n == 2 && *m == 0 && (f - 19.110).abs() < 1e-3),
        "{s:?}"
    );
    // The same from the tyre file; --theory paper overrides the file.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.toml");
    let file = path.to_str().unwrap();
    let toml = tirevib::tyre::preset("shell-example").unwrap().toml;
    let with = toml.replace(
        "edge_conditions = \"paper\"",
        "edge_conditions = \"paper\"\ntheory = \"sanders\"",
    );
    std::fs::write(&path, &with).unwrap();
    assert_eq!(low(&json(&[&args[..], &["--tire", file]].concat())), s);
    let back = json(&[&args[..], &["--tire", file, "--theory", "paper"]].concat());
    assert!(back.get("theory").is_none());
    assert_eq!(low(&back), p);
    let shape = json(&[
        "shell", "shape", "--tire", file, "--n", "2", "--m", "0", "--points", "5",
    ]);
    assert_eq!(shape["theory"], "sanders");
    assert!((shape["mode"]["f_hz"].as_f64().unwrap() - 19.110).abs() < 1e-3);
    // Bad values name the key or the option.
    std::fs::write(&path, with.replace("\"sanders\"", "\"flugge\"")).unwrap();
    fails_with(&["shell", "modes", "--tire", file], "theory");
    fails_with(&["shell", "modes", "--theory", "flugge"], "--theory");
}

/// `shell shape --format uff55 --out FILE`: dataset 2411 with `--points` × (`--phi-points` − 1)
/// nodes on the cylinder, then dataset 55 of a complex mode at the mode's `f_hz`.
#[test]
fn shape_uff55_writes_the_cylinder_and_the_complex_mode() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("shell.uff");
    let args = [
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
    ];
    tirevib()
        .args(args)
        .args(["--points", "5", "--phi-points", "9", "--format", "uff55", "--out"])
        .arg(&path)
        .assert()
        .success();
    let text = std::fs::read_to_string(&path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!((lines[0], lines[1]), ("    -1", "  2411"));
    let nodes = 5 * 8;
    assert_eq!(lines[2 + 2 * nodes], "    -1");
    let d55 = &lines[3 + 2 * nodes..];
    assert_eq!((d55[0], d55[1]), ("    -1", "    55"));
    assert!(
        d55[2].starts_with("shell n = 4, m = -1, forward, speed 100 rad/s"),
        "{}",
        d55[2]
    );
    assert_eq!(
        d55[7], "         1         2         2         8         5         3",
        "complex"
    );
    let json = json(&[&args[..], &["--points", "5"]].concat());
    let f_hz = json["mode"]["f_hz"].as_f64().unwrap();
    let f: f64 = d55[9][..13].trim().parse().unwrap();
    assert!((f - f_hz).abs() <= 1e-9 * f_hz, "{f} vs {f_hz}");
    assert_eq!(d55.len(), 10 + 2 * nodes + 1);
    for (k, pair) in d55[10..10 + 2 * nodes].chunks(2).enumerate() {
        assert_eq!(pair[0].trim(), (k + 1).to_string());
        assert_eq!(pair[1].len(), 78, "six 13-column fields");
    }
    // --field and --time do not change the file (the complex mode holds every time).
    let again = dir.path().join("again.uff");
    tirevib()
        .args(args)
        .args([
            "--points",
            "5",
            "--phi-points",
            "9",
            "--field",
            "--time",
            "0.01",
            "--format",
            "uff55",
            "--out",
        ])
        .arg(&again)
        .assert()
        .success();
    let date_line = 3 + 2 * nodes + 4;
    let strip_date = |t: &str| {
        t.lines()
            .enumerate()
            .filter(|(i, _)| *i != date_line)
            .map(|(_, l)| l.to_string())
            .collect::<Vec<_>>()
    };
    assert_eq!(strip_date(&text), strip_date(&std::fs::read_to_string(&again).unwrap()));
    let out = tirevib()
        .args(["shell", "modes", "--format", "uff55"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--format uff55 is only available for mode shapes"));
}
