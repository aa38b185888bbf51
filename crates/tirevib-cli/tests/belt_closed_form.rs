//! `tirevib belt closed-form` and the wrangler presets: the paper's closed-form numbers through
//! the command line, the presets against the figure captions, identification round trips and
//! error messages.

use assert_cmd::Command;
use serde_json::Value;
use tirevib::belt::closed_form::{report, ReportOptions};
use tirevib::belt::SidewallForm;
use tirevib::tyre::preset;

fn run_json(args: &[&str]) -> Value {
    let out = Command::cargo_bin("tirevib")
        .unwrap()
        .args(["belt", "closed-form", "--format", "json"])
        .args(args)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("valid JSON")
}

fn quantity<'a>(v: &'a Value, key: &str) -> &'a Value {
    v["quantities"]
        .as_array()
        .unwrap()
        .iter()
        .find(|q| q["key"] == key)
        .unwrap_or_else(|| panic!("no quantity {key}"))
}

fn value(v: &Value, key: &str) -> f64 {
    quantity(v, key)["value"].as_f64().unwrap()
}

fn fails_with(args: &[&str], needles: &[&str]) {
    fails_with_status(args, needles, 1)
}

fn fails_with_status(args: &[&str], needles: &[&str], status: i32) {
    let out = Command::cargo_bin("tirevib").unwrap().args(args).output().unwrap();
    assert_eq!(out.status.code(), Some(status), "{args:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    for n in needles {
        assert!(err.contains(n), "{args:?}: {err} lacks {n}");
    }
}

#[test]
fn json_has_every_quantity_with_its_equation_and_the_inputs() {
    let v = run_json(&[]);
    assert_eq!(v["inputs"]["origin"], "preset wrangler-fig13");
    let qs = v["quantities"].as_array().unwrap();
    for q in qs {
        for field in ["key", "name", "equation", "unit", "note"] {
            assert!(q[field].is_string(), "{q}");
        }
        assert!(q["value"].as_f64().unwrap().is_finite());
    }
    for (key, eq) in [
        ("phi_b", "Eq 72"),
        ("t_s", "Eq 73"),
        ("s_i", "Eq 73"),
        ("radial_stiffness", "Eq 47"),
        ("axial_stiffness", "Eq 48 (corrected)"),
        ("axial_stiffness_as_printed", "Eq 48 (printed)"),
        ("rotation_frequency_eq85", "Eq 85"),
        ("rotation_frequency_eq86", "Eq 86"),
        ("breathing_eq93", "Eq 93"),
        ("breathing_eq93_no_pi_sidewall_mass", "Eq 93"),
        ("bending_branch_n12", "Eq 75"),
        ("effective_mass_ratio", "Eqs 94-95"),
    ] {
        assert_eq!(quantity(&v, key)["equation"], eq, "{key}");
    }
    // Not asked for: no identification rows.
    assert!(qs.iter().all(|q| q["key"] != "k_theta_eq85"));
    // Fig. 13 set at its own geometry: s_i ~ 11 kN/m (Sec 4.1.3), n = 0 rotation near 53.5 Hz.
    assert!((value(&v, "s_i") / 1e3 - 11.1).abs() < 0.05);
    assert!((value(&v, "rotation_frequency_eq85") - 53.5).abs() < 0.5);
    assert!((value(&v, "phi_s") - 33.2).abs() < 0.05);
    assert!((value(&v, "effective_mass_ratio") - 0.92).abs() < 0.006);
}

#[test]
fn paper_numbers_through_the_command_line() {
    // Section 2.2.2: p_i = 2.2e5 Pa, phi_s = 30 deg -> 2.7e6 Pa (Eq 47, p_i R_s/a_s neglected)
    // and 1.9e5 Pa (Eq 48 corrected; printed form gives twice that).
    let v = run_json(&[
        "--preset",
        "wrangler-fig9",
        "--phi-s",
        "30",
        "--rotation-frequency",
        "53.5",
    ]);
    assert_eq!((value(&v, "radial_stiffness_inextensible") / 1e5).round(), 27.0);
    let axial = value(&v, "axial_stiffness");
    assert!((axial - 1.9053e5).abs() < 10.0, "{axial}");
    assert!((value(&v, "axial_stiffness_as_printed") - 2.0 * axial).abs() < 1e-6 * axial);
    // Section 4.2.1: k_theta = 2.2e5 N/m^2 from 53.5 Hz.
    assert_eq!((value(&v, "k_theta_eq86") / 1e4).round(), 22.0);
    assert_eq!((value(&v, "k_theta_eq85") / 1e4).round(), 22.0);
    assert_eq!(quantity(&v, "k_theta_eq85")["equation"], "Eq 85");
    assert!(value(&v, "kappa_v") > 0.0);
    // Section 4.2.4: 373 Hz and 314 Hz from Eq 93 with the Fig. 9 set, p_i terms dropped.
    assert_eq!(value(&v, "breathing_eq93_no_pi").round(), 373.0);
    assert_eq!(value(&v, "breathing_eq93_no_pi_sidewall_mass").round(), 314.0);
    assert!(value(&v, "breathing_eq93") < value(&v, "breathing_eq93_no_pi"));
    assert_eq!(v["inputs"]["phi_s_deg"], 30.0);
    assert_eq!(v["inputs"]["rotation_frequency_hz"], 53.5);
}

#[test]
fn identification_flags_round_trip() {
    // Appendix B: l_s = 110 mm -> R_s = 95.5 mm, phi_r = 34.1 deg, phi_b = 31.9 deg.
    let v = run_json(&[
        "--arc-length",
        "0.110",
        "--bandwidth",
        "53.5,2.14",
        "--breathing-frequency",
        "376",
    ]);
    assert!((value(&v, "r_s_from_arc_length") * 1e3 - 95.5).abs() < 0.05);
    assert!((value(&v, "phi_r_from_arc_length") - 34.1).abs() < 0.05);
    assert!((value(&v, "phi_b_from_arc_length") - 31.9).abs() < 0.05);
    assert!((value(&v, "loss_factor") - 0.04).abs() < 1e-12);
    assert!(value(&v, "loss_factor_hysteretic") < 0.04);
    // The preset's own arc length inverts to its own R_s.
    let l_s = value(&v, "arc_length");
    let w = run_json(&["--arc-length", &format!("{l_s:.17}")]);
    assert!((value(&w, "r_s_from_arc_length") - 0.095).abs() < 1e-12);
    // The Eq 85 frequency of the preset inverts to the preset's k_theta.
    let f = value(&v, "rotation_frequency_eq85");
    let w = run_json(&["--rotation-frequency", &format!("{f:.17}")]);
    assert!((value(&w, "k_theta_eq85") / 2.2e5 - 1.0).abs() < 1e-10);
    // The a22 implied by the Eq 93 frequency (p_i terms kept, z_r = 0) is the preset's a22.
    let fb = value(&v, "breathing_eq93");
    let w = run_json(&["--breathing-frequency", &format!("{fb:.17}")]);
    assert!((value(&w, "a22_from_breathing") / 20e6 - 1.0).abs() < 1e-10);
}

#[test]
fn bad_input_errors_name_the_field() {
    fn with<'a>(extra: &[&'a str]) -> Vec<&'a str> {
        [&["belt", "closed-form"][..], extra].concat()
    }
    fails_with(&with(&["--phi-s", "95"]), &["--phi-s", "95"]);
    fails_with(&with(&["--phi-s", "0"]), &["--phi-s"]);
    fails_with(&with(&["--rotation-frequency=-3"]), &["--rotation-frequency", "-3"]);
    fails_with(
        &with(&["--rotation-frequency", "5000"]),
        &["rigid-rotation frequency", "5000"],
    );
    fails_with(&with(&["--arc-length", "0.09"]), &["arc length", "0.09"]);
    fails_with(&with(&["--bandwidth", "53.5"]), &["--bandwidth"]);
    fails_with(&with(&["--bandwidth", "53.5,-1"]), &["bandwidth", "-1"]);
    fails_with(&with(&["--bending-n=-2"]), &["--bending-n"]);
    fails_with(&with(&["--preset", "ring-wrangler"]), &["[belt]"]);
    // A file that cannot be read is an I/O error (exit status 4).
    fails_with_status(
        &with(&["--thickness-csv", "/nonexistent/t.csv"]),
        &["thickness table"],
        4,
    );

    let dir = tempfile::tempdir().unwrap();
    let text = preset("wrangler-fig13")
        .unwrap()
        .toml
        .replace("radius = 0.095", "radius = 0.04");
    let path = dir.path().join("t.toml");
    std::fs::write(&path, text).unwrap();
    fails_with(&with(&["--tire", path.to_str().unwrap()]), &["sidewall.radius", "0.04"]);
    let text = preset("wrangler-fig13")
        .unwrap()
        .toml
        .replace("k_theta = 2.2e5", "k_theta = -1.0");
    std::fs::write(&path, text).unwrap();
    fails_with(&with(&["--tire", path.to_str().unwrap()]), &["sidewall.k_theta", "-1"]);
    let csv = dir.path().join("h.csv");
    std::fs::write(&csv, "l,h\n0,1\n5,1\n4,1\n").unwrap();
    fails_with(
        &with(&["--thickness-csv", csv.to_str().unwrap()]),
        &["h.csv line 4", "increasing"],
    );
}

#[test]
fn user_thickness_csv_table_and_out_file() {
    let dir = tempfile::tempdir().unwrap();
    // A uniform sidewall: the ratio is ~1 (only r_s varies).
    let csv = dir.path().join("uniform.csv");
    let rows: String = (0..=22).map(|i| format!("{},{}\n", i as f64 * 0.005, 0.007)).collect();
    std::fs::write(&csv, format!("arc_length_m,thickness_m\n{rows}")).unwrap();
    let v = run_json(&["--thickness-csv", csv.to_str().unwrap()]);
    assert!((value(&v, "effective_mass_ratio") - 1.0).abs() < 0.02);
    // Table and CSV formats, and --out.
    let out = dir.path().join("cf.csv");
    Command::cargo_bin("tirevib")
        .unwrap()
        .args(["belt", "closed-form", "--format", "csv", "--out", out.to_str().unwrap()])
        .assert()
        .success();
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.starts_with("key,name,equation,value,unit,note\n"));
    assert!(text.contains("breathing_eq93,"));
    let table = Command::cargo_bin("tirevib")
        .unwrap()
        .args(["belt", "closed-form"])
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&table.stdout).contains("Eq 48 (corrected)"));
}

/// The four presets: Table 1 plus each caption, literally.
#[test]
fn presets_reproduce_their_captions() {
    struct Set {
        name: &'static str,
        a11: f64,
        a22: f64,
        a12: f64,
        g12: f64,
        b11: f64,
        r_s: f64,
        scale: f64,
    }
    let sets = [
        Set {
            name: "wrangler-fig9",
            a11: 15e6,
            a22: 15e6,
            a12: 6e6,
            g12: 4.5e6,
            b11: 16.0,
            r_s: 0.104,
            scale: 1.0,
        },
        Set {
            name: "wrangler-fig10",
            a11: 15e6,
            a22: 15e6,
            a12: 6e6,
            g12: 4.5e6,
            b11: 16.0,
            r_s: 0.095,
            scale: 1.0,
        },
        Set {
            name: "wrangler-fig12",
            a11: 14.8e6,
            a22: 14.8e6,
            a12: 5.9e6,
            g12: 4.4e6,
            b11: 16.0,
            r_s: 0.095,
            scale: 0.66,
        },
        Set {
            name: "wrangler-fig13",
            a11: 2.9e6,
            a22: 20e6,
            a12: 4.7e6,
            g12: 8.8e6,
            b11: 13.5,
            r_s: 0.095,
            scale: 0.66,
        },
    ];
    for s in sets {
        let p = preset(s.name).unwrap();
        let t = &p.tyre;
        assert!(t.description.as_deref().unwrap_or("").contains("Table 1"), "{}", s.name);
        let (b, w) = t.belt().unwrap();
        // Table 1.
        assert_eq!(
            (b.width, b.radius, b.mass_per_area, b.pressure),
            (0.201, 0.346, 19.2, 2.2e5)
        );
        assert_eq!((w.height, w.rim_offset, w.mass_per_length), (0.104, 0.002, 0.788));
        // t_i unset: p_i R = 76 120 N/m at rest.
        assert_eq!(b.circumferential_tension, None);
        // Caption.
        assert_eq!((b.a11, b.a22, b.a12, b.g12), (s.a11, s.a22, s.a12, s.g12), "{}", s.name);
        assert_eq!((b.b11, b.b22, b.b12, b.h12), (s.b11, 16.0, 6.4, 19.2), "{}", s.name);
        assert_eq!((b.eta_a, b.eta_b), (0.1, 0.075));
        assert_eq!(w.extensional_stiffness, s.a11, "a_s = a11 ({})", s.name);
        assert_eq!((w.eta_as, w.eta_bs, w.eta_theta), (0.1, 0.075, 0.04));
        assert_eq!((w.radius, w.mass_scale), (s.r_s, s.scale), "{}", s.name);
        // Section 4.2.1 and the paper form.
        assert_eq!(w.k_theta, 2.2e5);
        assert_eq!(w.form, SidewallForm::Paper);
        // Every preset gives finite closed forms.
        let rows = report(b, w, &ReportOptions::default()).unwrap();
        assert!(rows.iter().all(|q| q.value.is_finite()));
    }
}
