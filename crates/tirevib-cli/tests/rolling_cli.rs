//! Command-line tests of `tirevib rolling …`.

use assert_cmd::Command;
use serde_json::Value;

fn tirevib() -> Command {
    Command::cargo_bin("tirevib").unwrap()
}

fn json(args: &[&str]) -> Value {
    let out = tirevib()
        .args(args)
        .args(["--format", "json"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    serde_json::from_slice(&out).unwrap()
}

fn stderr_of_failure(args: &[&str]) -> String {
    let out = tirevib().args(args).assert().failure().get_output().stderr.clone();
    String::from_utf8(out).unwrap()
}

#[test]
fn modes_json_has_loaded_and_unloaded_rows() {
    let v = json(&["rolling", "modes", "--speeds", "0,151,154", "--fmax", "200"]);
    let modes = v["modes"].as_array().unwrap();
    let loaded: Vec<&Value> = modes.iter().filter(|m| m["loaded"] == true).collect();
    let unl: Vec<&Value> = modes.iter().filter(|m| m["loaded"] == false).collect();
    assert!(loaded
        .iter()
        .all(|m| m["n"].is_null() && m["f_hz"].as_f64().unwrap() <= 200.0));
    assert!(unl.iter().all(|m| m["n"].is_u64() && m["direction"].is_string()));
    let at154: Vec<f64> = loaded
        .iter()
        .filter(|m| m["speed_rad_s"] == 154.0)
        .map(|m| m["f_hz"].as_f64().unwrap())
        .collect();
    assert!((at154[0] - 93.5679).abs() < 1e-3, "{at154:?}");
    // n = 0 is a standing mode at sqrt(-a2/m)/2π.
    let n0 = unl.iter().find(|m| m["n"] == 0).unwrap();
    assert_eq!(n0["direction"], "standing");
    assert!((n0["f_hz"].as_f64().unwrap() - 99.138415).abs() < 1e-5);
    // km/h input: 174.03705 km/h is Ω* = 152.5517 rad/s.
    let v = json(&["rolling", "modes", "--speeds-kmh", "174.03705", "--which", "loaded"]);
    let s = v["modes"][0]["speed_rad_s"].as_f64().unwrap();
    assert!((s - 152.55167).abs() < 1e-4, "{s}");
}

#[test]
fn special_point_json() {
    let v = json(&["rolling", "special-point"]);
    assert!((v["speed_rad_s"].as_f64().unwrap() - 152.55167).abs() < 1e-5);
    assert!((v["speed_kmh"].as_f64().unwrap() - 174.03705).abs() < 1e-5);
    assert!((v["f_hz"].as_f64().unwrap() - 92.019909).abs() < 1e-6);
    assert!((v["omega_rad_s"].as_f64().unwrap() - 2.0 * std::f64::consts::PI * 92.019909).abs() < 1e-5);
    assert_eq!(v["mode_exists"], false);
    assert!((v["eq_3_14_f1"].as_f64().unwrap() + 235.7).abs() < 0.05);
    assert_eq!(v["p1"].as_array().unwrap().len(), 2);
    assert!((v["p1"][1].as_f64().unwrap() - 2.114735).abs() < 1e-6);
    assert!((v["p3"][1].as_f64().unwrap() + 0.472872).abs() < 1e-6);
}

#[test]
fn discriminant_zeros_json() {
    let v = json(&["rolling", "discriminant", "--speed", "152.55", "--fmax", "200"]);
    let z: Vec<f64> = v["zeros_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(z.iter().any(|f| (106.0..107.0).contains(f)), "{z:?}");
    let v = json(&["rolling", "discriminant", "--speed", "154"]);
    let z: Vec<f64> = v["zeros_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(
        z.iter().any(|f| (f - 91.79).abs() < 0.005) && z.iter().any(|f| (f - 91.96).abs() < 0.005),
        "{z:?}"
    );
}

#[test]
fn campbell_has_tracked_branches() {
    let v = json(&["rolling", "campbell", "--speed-range", "0:200:21", "--fmax", "150"]);
    let rows = v["campbell"].as_array().unwrap();
    let l1 = rows.iter().filter(|r| r["branch"] == "L1").count();
    assert_eq!(l1, 21);
    assert!(rows.iter().any(|r| r["branch"] == "n2-forward" && r["loaded"] == false));
    assert!(v["veering"].is_array());
}

#[test]
fn shape_csv_and_identify() {
    let out = tirevib()
        .args([
            "rolling",
            "shape",
            "--speed",
            "154",
            "--f",
            "93.56792075408893",
            "--points",
            "73",
        ])
        .assert()
        .success()
        .get_output()
        .clone();
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(
        text.lines().next().unwrap(),
        "alpha_rad,alpha_deg,contact,v_re,v_im,u_re,u_im"
    );
    assert_eq!(text.lines().count(), 74);
    assert!(out.stderr.is_empty(), "{}", String::from_utf8_lossy(&out.stderr));
    // Off resonance: a warning.
    let out = tirevib()
        .args(["rolling", "shape", "--speed", "154", "--f", "93"])
        .assert()
        .success()
        .get_output()
        .clone();
    assert!(String::from_utf8_lossy(&out.stderr).contains("not a natural frequency"));

    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("freq.csv");
    // Unloaded non-rotating frequencies of Input I (n = 0..4), from `rolling modes --speeds 0`.
    std::fs::write(
        &f,
        "n,f_hz\n0,99.13841513741201\n1,101.49766226\n2,117.69287738\n3,143.10115097\n4,173.00344113\n",
    )
    .unwrap();
    let v = json(&["rolling", "identify", "--frequencies", f.to_str().unwrap()]);
    assert!((v["a0"].as_f64().unwrap() + 8045.37).abs() < 1e-3, "{v}");
    assert!((v["a1"].as_f64().unwrap() - 55661.5).abs() < 1e-2, "{v}");
    assert!((v["a2"].as_f64().unwrap() + 58109.6).abs() < 1e-2, "{v}");
    assert_eq!(v["residuals"].as_array().unwrap().len(), 5);
    let out_file = dir.path().join("id.csv");
    tirevib()
        .args([
            "rolling",
            "identify",
            "--frequencies",
            f.to_str().unwrap(),
            "--format",
            "csv",
            "--out",
        ])
        .arg(&out_file)
        .assert()
        .success();
    assert!(std::fs::read_to_string(&out_file)
        .unwrap()
        .starts_with("a0,a1,a2,rho_r3,rms_hz"));
}

#[test]
fn bad_input_is_reported_with_field_and_range() {
    let e = stderr_of_failure(&["rolling", "modes", "--fmax=-5"]);
    assert!(e.contains("--fmax") && e.contains("(0, 5000]"), "{e}");
    let e = stderr_of_failure(&["rolling", "modes", "--speeds", "0,abc"]);
    assert!(e.contains("--speeds"), "{e}");
    let e = stderr_of_failure(&["rolling", "discriminant", "--speed", "1e9"]);
    assert!(e.contains("--speed") && e.contains("2000"), "{e}");
    let dir = tempfile::tempdir().unwrap();
    let t = dir.path().join("t.toml");
    std::fs::write(
        &t,
        "name = \"x\"\n[rolling]\na0 = -8045.37\na1 = 55661.5\na2 = -58109.6\nradius = 0.3169\nlinear_density = 4.7\ncontact_angle = 7.0\n",
    )
    .unwrap();
    let e = stderr_of_failure(&["rolling", "modes", "--tire", t.to_str().unwrap()]);
    assert!(
        e.contains("rolling.contact_angle = 7") && e.contains("[0, 2 pi)"),
        "{e}"
    );
    let e = stderr_of_failure(&["rolling", "identify", "--frequencies", "/nonexistent/f.csv"]);
    assert!(e.contains("cannot read frequencies file"), "{e}");
    let f = dir.path().join("bad.csv");
    std::fs::write(&f, "n,f_hz\n0,99\n1,-3\n").unwrap();
    let e = stderr_of_failure(&["rolling", "identify", "--frequencies", f.to_str().unwrap()]);
    assert!(e.contains("line 3") && e.contains("f_hz"), "{e}");
    std::fs::write(&f, "n,f_hz\n0,99\n1,101\n").unwrap();
    let e = stderr_of_failure(&["rolling", "identify", "--frequencies", f.to_str().unwrap()]);
    assert!(e.contains("at least 3 distinct"), "{e}");
    let e = stderr_of_failure(&["rolling", "shape", "--speed", "0", "--f", "0"]);
    assert!(e.contains("--f"), "{e}");
    std::fs::write(
        &t,
        "name = \"x\"\n[rolling]\na0 = 0.0\na1 = 55661.5\na2 = -58109.6\nradius = 0.3169\nlinear_density = 4.7\ncontact_angle = 0.3\n",
    )
    .unwrap();
    let e = stderr_of_failure(&["rolling", "modes", "--tire", t.to_str().unwrap()]);
    assert!(e.contains("rolling.a0 = 0") && e.contains("nonzero"), "{e}");
    // A tyre without the section.
    std::fs::write(&t, "name = \"x\"\n").unwrap();
    let e = stderr_of_failure(&["rolling", "special-point", "--tire", t.to_str().unwrap()]);
    assert!(e.contains("no [rolling] section"), "{e}");
}

#[test]
fn negative_speeds_may_follow_the_option_as_a_separate_argument() {
    // Spinning the other way gives the same frequencies; the value may be a separate argument.
    let f = |speeds: &str| -> Vec<f64> {
        let v = json(&["rolling", "modes", "--speeds", speeds, "--fmax", "120"]);
        v["modes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| m["f_hz"].as_f64().unwrap())
            .collect()
    };
    let (minus, plus) = (f("-100"), f("100"));
    assert!(!plus.is_empty());
    assert_eq!(minus, plus);
    json(&["rolling", "campbell", "--speed-range", "-20:20:3", "--fmax", "120"]);
    json(&["rolling", "modes", "--speeds-kmh", "-50", "--fmax", "120"]);
}
