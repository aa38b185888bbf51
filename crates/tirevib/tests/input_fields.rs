//! The README's table of input fields and the code cannot drift apart: the table is generated
//! from `tirevib::input::fields::FIELDS`, every numeric key of every preset is listed there,
//! and every listed bound is enforced (a value just outside it is rejected naming the key).

use tirevib::input::fields::{markdown_table, FIELDS};
use tirevib::tyre::{preset, preset_names, Tyre};

fn readme() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../README.md")).unwrap()
}

#[test]
fn the_readme_table_is_the_generated_one() {
    let text = readme();
    let begin = "<!-- fields:begin -->\n";
    let a = text.find(begin).expect("README has <!-- fields:begin -->") + begin.len();
    let b = text
        .find("<!-- fields:end -->")
        .expect("README has <!-- fields:end -->");
    if std::env::var_os("TIREVIB_BLESS").is_some() {
        let new = format!("{}{}{}", &text[..a], markdown_table(), &text[b..]);
        std::fs::write(concat!(env!("CARGO_MANIFEST_DIR"), "/../../README.md"), new).unwrap();
        return;
    }
    assert_eq!(
        &text[a..b],
        markdown_table(),
        "README's field table differs from the code: run this test with TIREVIB_BLESS=1 to regenerate it"
    );
}

/// Every numeric key of every section of every preset, as `section.key`.
fn preset_numeric_keys() -> Vec<String> {
    let mut keys = Vec::new();
    for name in preset_names() {
        let t: toml::Table = toml::from_str(preset(name).unwrap().toml).unwrap();
        for (section, v) in &t {
            if let Some(tab) = v.as_table() {
                for (k, v) in tab {
                    if v.is_float() || v.is_integer() {
                        let key = format!("{section}.{k}");
                        if !keys.contains(&key) {
                            keys.push(key);
                        }
                    }
                }
            }
        }
    }
    keys
}

#[test]
fn every_numeric_key_is_in_the_table() {
    for key in preset_numeric_keys() {
        assert!(
            FIELDS.iter().any(|f| f.key == key),
            "{key} is not in input::fields::FIELDS"
        );
    }
}

/// The preset holding `section`, with `key = value` substituted.
fn with_value(key: &str, value: f64) -> Option<Result<Tyre, String>> {
    let (section, k) = key.split_once('.').unwrap();
    for name in preset_names() {
        let mut t: toml::Table = toml::from_str(preset(name).unwrap().toml).unwrap();
        let Some(sec) = t.get_mut(section).and_then(|v| v.as_table_mut()) else {
            continue;
        };
        sec.insert(k.to_string(), toml::Value::Float(value));
        let text = toml::to_string(&t).unwrap();
        return Some(Tyre::from_toml(&text, "test").map_err(|e| e.to_string()));
    }
    None
}

#[test]
fn every_physical_bound_is_enforced_and_named() {
    let mut checked = 0;
    for f in FIELDS {
        for (bad, ok) in [
            (f.max_abs.map(|m| m * 1.5), f.max_abs.map(|m| m * 0.999)),
            (f.min_abs.map(|m| m / 1.5), f.min_abs.map(|m| m * 1.001)),
        ] {
            let Some(bad) = bad else { continue };
            let Some(r) = with_value(f.key, bad) else { continue };
            let e = r.expect_err(&format!("{} = {bad} was accepted", f.key));
            assert!(e.starts_with(&format!("{} = ", f.key)), "{}: {e}", f.key);
            assert!(e.contains("physical bound"), "{e}");
            // Just inside the bound the physical check passes (other rules may still apply).
            if let Some(Err(e)) = with_value(f.key, ok.unwrap()) {
                assert!(!e.contains("physical bound") || !e.starts_with(f.key), "{}: {e}", f.key);
            }
            checked += 1;
        }
    }
    assert!(checked >= 40, "only {checked} bounds checked");
}

#[test]
fn ratio_rules_reject_vanishing_and_absurd_dimensions() {
    for (key, value, needle) in [
        ("ring.thickness", 1e-100, "ring.thickness = 1e-100 is out of range"),
        ("shell.length", 1e-308, "shell.length = 1e-308 is out of range"),
        ("shell.length", 1e3, "shell.length = 1000 is out of range"),
        ("shell.thickness", 1e-12, "shell.thickness = 1e-12 is out of range"),
        (
            "shell.youngs_modulus",
            5e-324,
            "shell.youngs_modulus = 5e-324 is out of range",
        ),
    ] {
        let e = with_value(key, value).unwrap().unwrap_err();
        assert!(e.starts_with(needle), "{e}");
    }
}
