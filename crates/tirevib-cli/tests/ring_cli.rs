//! Command-line contract of `tirevib ring` and of tyre-file errors.

use assert_cmd::Command;
use std::io::Write;

fn tirevib() -> Command {
    Command::cargo_bin("tirevib").unwrap()
}

const GOOD: &str = r#"name = "cli test"
[ring]
radius = 0.30
thickness = 0.010
density = 1100.0
youngs_modulus = 0.5e9
pressure = 2.0e5
foundation_stiffness = 2.0e6
"#;

fn tyre_file(text: &str) -> tempfile::NamedTempFile {
    let mut f = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
    f.write_all(text.as_bytes()).unwrap();
    f
}

fn stderr_of(args: &[&str]) -> String {
    let out = tirevib().args(args).output().unwrap();
    assert!(!out.status.success(), "expected failure for {args:?}");
    let e = String::from_utf8(out.stderr).unwrap();
    assert_eq!(e.trim_end().lines().count(), 1, "one line expected: {e}");
    e
}

#[test]
fn json_has_the_documented_fields() {
    let out = tirevib()
        .args([
            "ring",
            "modes",
            "--preset",
            "ring-wrangler",
            "--speeds",
            "0,50",
            "--n",
            "2..4",
            "--format",
            "json",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let modes = v["modes"].as_array().unwrap();
    // 3 wave numbers × 2 speeds × (2 inextensible + 4 extensible) modes.
    assert_eq!(modes.len(), 3 * 2 * 6);
    for m in modes {
        for key in [
            "n",
            "speed_rad_s",
            "direction",
            "f_rotating_hz",
            "f_fixed_hz",
            "standing_hz",
            "node_speed_ratio",
            "model",
            "branch",
        ] {
            assert!(m.get(key).is_some(), "missing {key} in {m}");
        }
        assert!(["forward", "backward"].contains(&m["direction"].as_str().unwrap()));
        assert!(["inextensible", "extensible"].contains(&m["model"].as_str().unwrap()));
        assert!(["bending", "extensional"].contains(&m["branch"].as_str().unwrap()));
        assert!(m["f_rotating_hz"].as_f64().unwrap() >= 0.0);
        assert!(m["f_fixed_hz"].as_f64().unwrap() >= 0.0);
    }
    // Inextensible, n = 2, Ω = 0: both waves at p̄; Table I ratio 0.6.
    let m = modes
        .iter()
        .find(|m| m["model"] == "inextensible" && m["n"] == 2 && m["speed_rad_s"] == 0.0)
        .unwrap();
    assert!((m["node_speed_ratio"].as_f64().unwrap() - 0.6).abs() < 1e-12);
}

#[test]
fn csv_has_the_same_columns_and_out_writes_a_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("modes.csv");
    tirevib()
        .args(["ring", "modes", "--model", "inextensible", "--format", "csv", "--out"])
        .arg(&path)
        .assert()
        .success();
    let text = std::fs::read_to_string(&path).unwrap();
    let header = text.lines().next().unwrap();
    assert_eq!(
        header,
        "model,branch,n,speed_rad_s,direction,f_rotating_hz,f_fixed_hz,direction_fixed,standing_hz,node_speed_ratio,p_rad_s"
    );
    // Default --n 2..8 and --speeds 0,50,100: 7 × 3 × 2 rows.
    assert_eq!(text.lines().count(), 1 + 7 * 3 * 2);
}

#[test]
fn nafems_values_through_the_cli() {
    let out = tirevib()
        .args([
            "ring",
            "modes",
            "--preset",
            "ring-nafems-steel",
            "--n",
            "2,3,4",
            "--speeds",
            "0",
        ])
        .args(["--model", "inextensible", "--format", "json"])
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let f: Vec<f64> = v["modes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["direction"] == "forward")
        .map(|m| m["standing_hz"].as_f64().unwrap())
        .collect();
    let expect = [53.38, 150.99, 289.51];
    for (g, e) in f.iter().zip(expect) {
        assert!((g - e).abs() < 0.005, "{g} vs {e}");
    }
}

#[test]
fn tyre_file_works_and_unknown_key_is_named() {
    let f = tyre_file(GOOD);
    tirevib()
        .args(["ring", "modes", "--tire"])
        .arg(f.path())
        .assert()
        .success();
    let bad = tyre_file(&GOOD.replace("pressure", "presure"));
    let e = stderr_of(&["ring", "modes", "--tire", bad.path().to_str().unwrap()]);
    assert!(e.starts_with("error: ") && e.contains("unknown field `presure`"), "{e}");
}

#[test]
fn bad_values_name_the_field_value_and_range() {
    let cases = [
        (
            "radius = 0.30",
            "radius = -0.3",
            "ring.radius = -0.3 is out of range: allowed > 0 m",
        ),
        (
            "thickness = 0.010",
            "thickness = 0.0",
            "ring.thickness = 0 is out of range: allowed > 0 m",
        ),
        (
            "pressure = 2.0e5",
            "pressure = -1.0",
            "ring.pressure = -1 is out of range: allowed >= 0 Pa",
        ),
        (
            "density = 1100.0",
            "density = nan",
            "ring.density = NaN is not a finite number",
        ),
        (
            "youngs_modulus = 0.5e9",
            "youngs_modulus = inf",
            "ring.youngs_modulus = inf is not a finite number",
        ),
    ];
    for (from, to, msg) in cases {
        let f = tyre_file(&GOOD.replace(from, to));
        let e = stderr_of(&["ring", "modes", "--tire", f.path().to_str().unwrap()]);
        assert!(e.contains(msg), "{to}: {e}");
    }
    let f = tyre_file(&GOOD.replace("density = 1100.0\n", ""));
    let e = stderr_of(&["ring", "modes", "--tire", f.path().to_str().unwrap()]);
    assert!(e.contains("missing field `density`"), "{e}");
}

#[test]
fn missing_section_preset_and_file_errors() {
    let f = tyre_file("name = \"no ring\"\n");
    let e = stderr_of(&["ring", "modes", "--tire", f.path().to_str().unwrap()]);
    assert!(e.contains("has no [ring] section"), "{e}");
    let e = stderr_of(&["ring", "modes", "--preset", "nope"]);
    assert!(
        e.contains("unknown preset 'nope'") && e.contains("ring-wrangler"),
        "{e}"
    );
    let e = stderr_of(&["ring", "modes", "--tire", "/nonexistent/tyre.toml"]);
    assert!(e.contains("cannot read tyre file /nonexistent/tyre.toml"), "{e}");
    let e = stderr_of(&["ring", "modes", "--n", "0..3"]);
    assert!(e.contains("--n") && e.contains("[1, 10000]"), "{e}");
    let e = stderr_of(&["ring", "modes", "--speeds", "0,abc"]);
    assert!(e.contains("--speeds"), "{e}");
}

#[test]
fn beyond_critical_speed_warns_and_writes_no_nan() {
    let out = tirevib()
        .args([
            "ring",
            "modes",
            "--n",
            "2",
            "--speeds",
            "0,5000",
            "--model",
            "inextensible",
            "--format",
            "json",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let e = String::from_utf8(out.stderr).unwrap();
    assert!(
        e.contains("warning: ring s = 2 at 5000 rad/s is beyond the critical speed"),
        "{e}"
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(!text.contains("NaN") && !text.contains("null"));
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["modes"].as_array().unwrap().len(), 2);
    assert_eq!(v["unstable"][0]["n"], 2);
}

#[test]
fn critical_speeds_and_shape_commands() {
    let out = tirevib()
        .args(["ring", "critical-speeds", "--format", "json"])
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = v["critical_speeds"].as_array().unwrap();
    assert_eq!(rows.len(), 7);
    for r in rows {
        assert!(r["standing_wave_rad_s"].as_f64().unwrap() < r["instability_rad_s"].as_f64().unwrap());
    }
    let out = tirevib()
        .args(["ring", "shape", "--n", "3", "--points", "5"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().next().unwrap(), "phi_deg,w,v");
    assert_eq!(text.lines().count(), 6);
}

#[test]
fn presets_are_listed_and_shown() {
    let out = tirevib().arg("presets").output().unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("ring-wrangler") && text.contains("ring-nafems-steel"));
    let out = tirevib().args(["presets", "--show", "ring-wrangler"]).output().unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("[ring]") && text.contains("radius = 0.346"));
}

#[test]
fn negative_speeds_may_follow_the_option_as_a_separate_argument() {
    // `--speeds -50,50` (not only `--speeds=-50,50`): a negative list is a value, not a flag.
    let out = tirevib()
        .args(["ring", "shape", "--speed", "-50", "--time", "-0.01"])
        .assert()
        .success();
    assert!(!out.get_output().stdout.is_empty());
    let out = tirevib()
        .args(["ring", "modes", "--speeds", "-50,50", "--n", "2", "--format", "json"])
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    let speeds: Vec<f64> = v["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["speed_rad_s"].as_f64().unwrap())
        .collect();
    assert!(speeds.contains(&-50.0) && speeds.contains(&50.0), "{speeds:?}");
}

/// `ring shape --format uff55 --out FILE`: dataset 2411 with `--points − 1` nodes on the
/// circle of radius a (360° repeats node 1), then dataset 55 of a real mode at p̄/2π, the
/// `standing_hz` of `ring modes`.
#[test]
fn shape_uff55_writes_the_circle_and_the_real_mode() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("sub/ring.uff");
    tirevib()
        .args([
            "ring", "shape", "--n", "3", "--speed", "50", "--time", "0.002", "--points", "37",
        ])
        .args(["--format", "uff55", "--out"])
        .arg(&path)
        .assert()
        .success();
    let text = std::fs::read_to_string(&path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!((lines[0], lines[1]), ("    -1", "  2411"));
    let end = lines.iter().skip(1).position(|l| *l == "    -1").unwrap() + 1;
    assert_eq!(end - 2, 2 * 36, "36 nodes of two records");
    let radius = 0.346; // ring-wrangler
    for k in 0..36 {
        assert_eq!(lines[2 + 2 * k][..10].trim(), (k + 1).to_string());
        let xyz: Vec<f64> = lines[3 + 2 * k]
            .split_whitespace()
            .map(|s| s.replace('D', "E").parse().unwrap())
            .collect();
        let phi = (10.0 * k as f64).to_radians();
        assert!((xyz[1] - radius * phi.cos()).abs() < 1e-12 && (xyz[2] - radius * phi.sin()).abs() < 1e-12);
        assert_eq!(xyz[0], 0.0);
    }
    let d55 = &lines[end + 1..];
    assert_eq!((d55[0], d55[1]), ("    -1", "    55"));
    assert!(d55[2].starts_with("ring n = 3, standing wave (Eq 39), speed 50 rad/s, t = 0.002 s"));
    assert_eq!(
        d55[7], "         1         2         2         8         2         3",
        "real"
    );
    assert_eq!(d55[8], "         2         4         1         1");
    let f: f64 = d55[9][..13].trim().parse().unwrap();
    let modes = tirevib()
        .args([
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
        ])
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_slice(&modes.stdout).unwrap();
    let standing = v["modes"][0]["standing_hz"].as_f64().unwrap();
    assert!((f - standing).abs() <= 1e-9 * standing, "{f} vs {standing}");
    assert_eq!(d55.len(), 10 + 2 * 36 + 1);
    assert!(d55[10..10 + 72].chunks(2).all(|c| c[1].len() == 39));
}

#[test]
fn uff_formats_only_where_they_apply() {
    let e = stderr_of(&["ring", "modes", "--format", "uff55"]);
    assert!(e.contains("--format uff55 is only available for mode shapes"), "{e}");
    let e = stderr_of(&["ring", "shape", "--format", "uff58"]);
    assert!(
        e.contains("--format uff58 is only available for frequency response functions"),
        "{e}"
    );
}
