//! `--spin-tension` and `[ring] spin_tension` on the ring commands.

use assert_cmd::Command;
use std::io::Write;

fn tirevib() -> Command {
    Command::cargo_bin("tirevib").unwrap()
}

const RING: &str = r#"name = "issue-14 ring"
[ring]
radius = 0.3
thickness = 0.01
density = 1100.0
youngs_modulus = 0.5e9
pressure = 0.0
foundation_stiffness = 1.0e6
"#;

fn tyre_file(text: &str) -> tempfile::NamedTempFile {
    let mut f = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
    f.write_all(text.as_bytes()).unwrap();
    f
}

fn run(args: &[&str]) -> (String, String) {
    let out = tirevib().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    (
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn forward_n2(json: &str) -> f64 {
    let v: serde_json::Value = serde_json::from_str(json).unwrap();
    v["modes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["n"] == 2 && m["direction"] == "forward" && m["model"] == "inextensible")
        .unwrap()["f_rotating_hz"]
        .as_f64()
        .unwrap()
}

#[test]
fn flag_and_tyre_key_give_the_same_modes_and_say_so_in_json() {
    let plain = tyre_file(RING);
    let keyed = tyre_file(&format!("{RING}spin_tension = true\n"));
    let (p, q) = (plain.path().to_str().unwrap(), keyed.path().to_str().unwrap());
    let args = |t: &str| {
        [
            "ring", "modes", "--speeds", "100", "--n", "2..8", "--format", "json", "--tire", t,
        ]
        .map(String::from)
    };
    let (paper, _) = run(&args(p).each_ref().map(String::as_str));
    let mut flagged = args(p).to_vec();
    flagged.push("--spin-tension".into());
    let (with_flag, _) = run(&flagged.iter().map(String::as_str).collect::<Vec<_>>());
    let (with_key, _) = run(&args(q).each_ref().map(String::as_str));
    // Same tyre name in both files, so the outputs are identical.
    assert_eq!(with_flag, with_key);
    let v: serde_json::Value = serde_json::from_str(&with_flag).unwrap();
    assert_eq!(v["spin_tension"], true);
    let v: serde_json::Value = serde_json::from_str(&paper).unwrap();
    assert!(v.get("spin_tension").is_none(), "the paper's output is unchanged");
    // Issue 14: CalculiX gives 34.99 Hz for n = 2 forward at 100 rad/s.
    assert!((forward_n2(&with_flag) / 34.99 - 1.0).abs() < 0.01);
    assert!(forward_n2(&paper) / 34.99 - 1.0 < -0.12);
}

#[test]
fn critical_speeds_say_there_are_none() {
    let t = tyre_file(RING);
    let p = t.path().to_str().unwrap();
    let (json, err) = run(&[
        "ring",
        "critical-speeds",
        "--tire",
        p,
        "--spin-tension",
        "--format",
        "json",
    ]);
    assert!(
        err.contains("note: critical speeds: none with the spin tension"),
        "{err}"
    );
    assert!(!json.contains("NaN"));
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let rows = v["critical_speeds"].as_array().unwrap();
    assert_eq!(rows.len(), 7);
    for r in rows {
        assert!(r["instability_rad_s"].is_null() && r["standing_wave_rad_s"].is_null());
        assert!(r["standing_wave_kmh"].is_null() && r["f0_hz"].as_f64().unwrap() > 0.0);
        assert!(r["note"].as_str().unwrap().starts_with("none with the spin tension"));
    }
    // Same field names in CSV (empty cells), plus the note column.
    let (csv, _) = run(&[
        "ring",
        "critical-speeds",
        "--tire",
        p,
        "--spin-tension",
        "--format",
        "csv",
    ]);
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "n,instability_rad_s,standing_wave_rad_s,standing_wave_kmh,f0_hz,note"
    );
    assert!(lines.next().unwrap().starts_with("2,,,,43.9"));
    // The paper's form: numbers, no note column.
    let (csv, err) = run(&["ring", "critical-speeds", "--tire", p, "--format", "csv"]);
    assert!(err.is_empty(), "{err}");
    assert_eq!(
        csv.lines().next().unwrap(),
        "n,instability_rad_s,standing_wave_rad_s,standing_wave_kmh,f0_hz"
    );
}

#[test]
fn modes_far_beyond_the_paper_critical_speed_are_stable_and_shape_works() {
    let t = tyre_file(RING);
    let p = t.path().to_str().unwrap();
    let (json, err) = run(&[
        "ring",
        "modes",
        "--tire",
        p,
        "--n",
        "2",
        "--speeds",
        "5000",
        "--spin-tension",
        "--format",
        "json",
    ]);
    assert!(!err.contains("warning"), "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["unstable"].as_array().unwrap().len(), 0);
    assert_eq!(v["modes"].as_array().unwrap().len(), 6);
    // The paper's form is unstable there.
    let (_, err) = run(&[
        "ring",
        "modes",
        "--tire",
        p,
        "--n",
        "2",
        "--speeds",
        "5000",
        "--model",
        "inextensible",
    ]);
    assert!(err.contains("beyond the critical speed"), "{err}");
    // The standing wave of Eq (39) at 5000 rad/s exists only with the tension.
    let (csv, _) = run(&[
        "ring",
        "shape",
        "--tire",
        p,
        "--n",
        "2",
        "--speed",
        "5000",
        "--points",
        "5",
        "--spin-tension",
    ]);
    assert_eq!(csv.lines().count(), 6);
    let out = tirevib()
        .args([
            "ring", "shape", "--tire", p, "--n", "2", "--speed", "5000", "--points", "5",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
}
