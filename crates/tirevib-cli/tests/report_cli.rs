//! `tirevib report`: the default report and a single-section tyre file; every file the page
//! references exists; the page is self-contained; the figures carry their labels and series.

use assert_cmd::Command;
use std::path::Path;
use tirevib_report::html::references;
use tirevib_report::plot::svg_texts;

fn tirevib() -> Command {
    Command::cargo_bin("tirevib").unwrap()
}

/// Run the report into `dir`; returns (index.html text, stderr).
fn report(args: &[&str], dir: &Path) -> (String, String) {
    let out = tirevib()
        .arg("report")
        .args(args)
        .arg("--out")
        .arg(dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "report failed: {stderr}");
    (std::fs::read_to_string(dir.join("index.html")).unwrap(), stderr)
}

/// Every src/href of the page exists under `dir` and is not empty; returns the targets.
pub(crate) fn check_references(html: &str, dir: &Path) -> Vec<String> {
    let refs = references(html);
    assert!(!refs.is_empty());
    for r in &refs {
        assert!(!r.contains("..") && !r.starts_with('/'), "non-local reference {r}");
        let p = dir.join(r);
        let len = std::fs::metadata(&p).map(|m| m.len()).unwrap_or(0);
        assert!(len > 0, "{r} referenced by index.html is missing or empty");
    }
    refs
}

/// No network resource of any kind: no URL scheme other than relative paths, no script, no
/// external stylesheet or font.
pub(crate) fn check_self_contained(html: &str) {
    let lower = html.to_lowercase();
    for bad in ["http:", "https:", "ftp:", "//", "<script", "<link", "@import", "url("] {
        let hits: Vec<usize> = lower.match_indices(bad).map(|(i, _)| i).collect();
        assert!(hits.is_empty(), "page contains {bad:?} at {hits:?}");
    }
}

#[test]
fn default_report_is_complete_and_self_contained() {
    let dir = tempfile::tempdir().unwrap();
    let (html, stderr) = report(&[], dir.path());
    assert!(stderr.contains("report:") && stderr.contains(" s"), "{stderr}");
    assert!(!stderr.contains('\r'), "no progress bar when stderr is not a terminal");
    check_self_contained(&html);
    let refs = check_references(&html, dir.path());
    // Every available default preset has its own directory and section.
    let names = tirevib::tyre::preset_names();
    for p in tirevib_report::DEFAULT_PRESETS.iter().filter(|p| names.contains(p)) {
        assert!(html.contains(&format!("id=\"{p}\"")), "no part for {p}");
        assert!(refs.iter().any(|r| r.starts_with(&format!("{p}/"))), "no files for {p}");
    }
    // Each figure links to the CSV and JSON behind it.
    let figures = html.matches("<figure>").count();
    assert!(figures >= 5, "{figures} figures");
    assert!(
        html.matches("<figure>").count() <= html.matches("data: <a").count(),
        "a figure without data links"
    );
    // Numerical health: every warning of the sections is listed on the page and printed as a
    // `warning:` line; the paper presets have none (the ring's Campbell grid passes through the
    // n = 6 standing-wave speed, where the fixed-frame frequency is 0 to round-off: a standing
    // wave, not a loss of digits).
    assert!(html.contains("<h2>Numerical health</h2><p>No warnings"), "{stderr}");
    let health: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("warnings.json")).unwrap()).unwrap();
    assert_eq!(health, serde_json::json!({ "warnings": [] }));
    let lines: Vec<&str> = stderr.lines().filter(|l| l.starts_with("warning: ")).collect();
    assert_eq!(html.matches("<li>").count(), lines.len(), "{stderr}");
    for l in &lines {
        let text = tirevib_report::html::escape(l.trim_start_matches("warning: "));
        assert!(html.contains(&format!("<li>{text}</li>")), "{l} not on the page");
    }
    // Ring tables: n, Hz.
    assert!(html.contains("Natural frequencies at rest"));
    assert!(
        html.contains("<td>144.142</td>"),
        "ring-wrangler n = 2 at rest, 144.142 Hz"
    );
}

/// The page and the images it shows stay small (each SVG carries only the glyphs it uses, as
/// WOFF), and every image's alt text is its whole caption (not cut at a decimal point).
#[test]
fn default_report_is_small_and_alt_texts_are_whole() {
    let dir = tempfile::tempdir().unwrap();
    let (html, _) = report(&[], dir.path());
    let mut shown = html.len() as u64;
    let mut svgs = 0;
    for r in references(&html) {
        let len = std::fs::metadata(dir.path().join(&r)).unwrap().len();
        if r.ends_with(".svg") {
            let svg = std::fs::read_to_string(dir.path().join(&r)).unwrap();
            assert!(svg.contains("src:url(data:font/woff;base64,"), "{r}: subset WOFF font");
            let font = svg.split("base64,").nth(1).unwrap().split(')').next().unwrap().len();
            assert!(font < 160_000, "{r}: embedded font of {font} bytes");
            svgs += 1;
        }
        if r.ends_with(".svg") || r.ends_with(".png") {
            shown += len;
        }
    }
    assert!(svgs >= 10, "{svgs} SVG figures");
    assert!(shown <= 3_000_000, "page and images: {shown} bytes");
    // Alt texts: the caption in full, including sentences after numbers like "1.5".
    let mut figures = 0;
    for fig in html.split("<figure>").skip(1) {
        let alt = fig.split("alt=\"").nth(1).unwrap().split('"').next().unwrap();
        let caption = fig.split("<figcaption>").nth(1).unwrap().split("<div").next().unwrap();
        assert_eq!(alt, caption, "alt text is the whole caption");
        figures += 1;
    }
    assert!(figures >= 10);
}

#[test]
fn ring_campbell_svg_has_axes_legend_and_all_series() {
    let dir = tempfile::tempdir().unwrap();
    report(&["--preset", "ring-wrangler"], dir.path());
    let svg = std::fs::read_to_string(dir.path().join("ring-wrangler/ring_campbell_rotating.svg")).unwrap();
    let texts = svg_texts(&svg);
    for t in [
        "speed Ω [rad/s]",
        "frequency on the tyre |p|/2π [Hz]",
        "ω = nΩ, n = 2…6",
    ] {
        assert!(texts.iter().any(|x| x == t), "missing {t:?} in {texts:?}");
    }
    // 5 wave numbers × (forward, backward) legend entries, plus the engine-order lines.
    let legend: Vec<&String> = texts.iter().filter(|t| t.starts_with("n = ")).collect();
    assert_eq!(legend.len(), 10, "{legend:?}");
    for n in 2..=6 {
        for d in ["forward", "backward"] {
            assert!(legend.iter().any(|t| **t == format!("n = {n} {d}")));
        }
    }
    // 10 branches (solid or dashed segments) + 5 order lines: at least 15 drawn paths.
    assert!(svg.matches("<polyline").count() >= 15);
    // The CSV behind it: header and one row per (n, speed, direction).
    let csv = std::fs::read_to_string(dir.path().join("ring-wrangler/ring_campbell.csv")).unwrap();
    assert!(csv.starts_with("n,speed_rad_s,direction,f_rotating_hz,f_fixed_hz,direction_fixed"));
    assert_eq!(csv.lines().count(), 1 + 5 * 121 * 2);
    let png = std::fs::read(dir.path().join("ring-wrangler/ring_precession_map.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
}

#[test]
fn tyre_file_with_one_section_reports_only_that_model() {
    let dir = tempfile::tempdir().unwrap();
    let toml = tirevib()
        .args(["presets", "--show", "ring-nafems-steel"])
        .output()
        .unwrap()
        .stdout;
    let file = dir.path().join("steel ring.toml");
    std::fs::write(&file, toml).unwrap();
    let out = dir.path().join("out");
    let (html, _) = report(&["--tire", file.to_str().unwrap()], &out);
    check_self_contained(&html);
    let refs = check_references(&html, &out);
    // The tyre's files, and the report's list of warnings.
    assert!(
        refs.iter()
            .all(|r| r.starts_with("steel-ring/") || r == "warnings.json"),
        "{refs:?}"
    );
    assert!(html.contains("id=\"steel-ring-ring\""));
    assert_eq!(html.matches("<section class=\"model\"").count(), 1);
    // NAFEMS free steel ring: n = 2 at 53.38 Hz (inextensible 53.39, extensible 53.376).
    assert!(html.contains("<td>53.3762</td>"), "extensible n = 2 of the steel ring");
    // The Campbell grid passes exactly through the n = 2 standing-wave speed (0.8 of its top
    // speed): there the fixed-frame frequency is 0 to round-off, a standing wave to the target
    // accuracy, not a loss of digits (`ring::cancellation_error`): no warning.
    assert!(html.contains("<h2>Numerical health</h2><p>No warnings"), "{html}");
    let (html, stderr) = report(&["--preset", "shell-example"], &dir.path().join("shell"));
    assert!(
        html.contains("<h2>Numerical health</h2><p>No warnings") && !stderr.contains("warning"),
        "the shell's results are all healthy: {stderr}"
    );
}

#[test]
fn tyre_without_reportable_section_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("empty.toml");
    std::fs::write(&file, "name = \"nothing\"\n").unwrap();
    let out = tirevib()
        .args(["report", "--tire"])
        .arg(&file)
        .arg("--out")
        .arg(dir.path().join("r"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains("empty.toml has no model section the report can show"), "{e}");
    let out = tirevib()
        .args(["report", "--preset", "nope", "--out"])
        .arg(dir.path().join("r"))
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&out.stderr).contains("unknown preset 'nope'"));
}

#[test]
fn rolling_section_shows_the_special_point_and_discriminant_zeros() {
    if !tirevib::tyre::preset_names().contains(&"input-i") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let (html, _) = report(&["--preset", "input-i"], dir.path());
    check_references(&html, dir.path());
    // The paper's special point: Ω* = 152.55167 rad/s, 174.03705 km/h, 92.019909 Hz.
    for v in ["<td>92.0199</td>", "<td>152.552</td>", "<td>174.037</td>"] {
        assert!(html.contains(v), "missing {v}");
    }
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("input-i/rolling_discriminant.json")).unwrap())
            .unwrap();
    let zeros: Vec<f64> = serde_json::from_value(j["zeros_hz"].clone()).unwrap();
    assert!(zeros.iter().any(|z| (106.0..107.0).contains(z)), "{zeros:?}");
    let svg = std::fs::read_to_string(dir.path().join("input-i/rolling_campbell.svg")).unwrap();
    let texts = svg_texts(&svg);
    for t in [
        "loaded (tracked branches)",
        "unloaded (forward and backward per n)",
        "speed Ω [rad/s]",
    ] {
        assert!(texts.iter().any(|x| x == t), "missing {t:?}");
    }
}

#[test]
fn shell_section_has_table_campbell_and_shapes() {
    if !tirevib::tyre::preset_names().contains(&"shell-example") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let (html, _) = report(&["--preset", "shell-example"], dir.path());
    let refs = check_references(&html, dir.path());
    assert!(html.contains("Natural frequencies at rest below 600 Hz"));
    for f in ["shell_campbell.svg", "shell_edge_shapes.svg", "shell_shape_n2_m-1.png"] {
        assert!(refs.iter().any(|r| r.ends_with(f)), "missing {f}");
    }
    let svg = std::fs::read_to_string(dir.path().join("shell-example/shell_campbell.svg")).unwrap();
    let texts = svg_texts(&svg);
    for n in 1..=5 {
        for d in ["forward", "backward"] {
            let t = format!("n = {n} {d}");
            assert!(texts.contains(&t), "missing {t}");
        }
    }
}

/// `report --open` without a browser: xdg-open's own complaints are silenced and one note line
/// says what to do (a fake xdg-open that fails as Debian's does without a browser).
#[cfg(unix)]
#[test]
fn report_open_without_a_browser_prints_one_note() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let bin = dir.path().join("bin");
    std::fs::create_dir(&bin).unwrap();
    let fake = bin.join("xdg-open");
    std::fs::write(&fake, "#!/bin/sh\necho \"/usr/bin/xdg-open: 882: w3m: not found\" >&2\necho \"xdg-open: no method available for opening '$1'\" >&2\nexit 3\n").unwrap();
    std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
    let path = format!("{}:{}", bin.display(), std::env::var("PATH").unwrap_or_default());
    let out = tirevib()
        .env("PATH", path)
        .args(["report", "--preset", "ring-wrangler", "--open", "--out"])
        .arg(dir.path().join("rep"))
        .output()
        .unwrap();
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    let lines: Vec<&str> = err
        .lines()
        .filter(|l| !l.starts_with("report: ") && !l.starts_with("warning: "))
        .collect();
    assert_eq!(lines.len(), 1, "{err}");
    assert!(
        lines[0].starts_with("note: xdg-open found no way to open a browser") && lines[0].ends_with("yourself"),
        "{err}"
    );
    assert!(!err.contains("w3m"), "{err}");
}

/// The FE part (issue 14): in the default report and with `--fe`, not otherwise; its tables
/// hold the fixture's numbers (FE ring n = 2 forward at 100 rad/s 35.00 Hz, the issue's 34.99; FE shell Love
/// n = 2 19.071 Hz against the paper's 20.660 Hz) and its figures show every series.
#[test]
fn fe_comparison_part_is_in_the_default_report_and_with_fe() {
    let dir = tempfile::tempdir().unwrap();
    let (html, _) = report(&[], dir.path());
    assert!(
        html.contains("id=\"fe-comparison\""),
        "the default report has the FE part"
    );
    assert!(html.contains("Beyond the papers: against finite elements"));
    let dir = tempfile::tempdir().unwrap();
    let (html, _) = report(&["--preset", "shell-example"], dir.path());
    assert!(!html.contains("fe-comparison") && !dir.path().join("fe").exists());
    let dir = tempfile::tempdir().unwrap();
    let (html, _) = report(&["--preset", "shell-example", "--fe"], dir.path());
    check_self_contained(&html);
    let refs = check_references(&html, dir.path());
    for f in [
        "fe/fe_ring.csv",
        "fe/fe_ring_errors.svg",
        "fe/fe_shell.json",
        "fe/fe_shell_errors.svg",
    ] {
        assert!(refs.iter().any(|r| r == f), "{f} not referenced");
    }
    let json = |name: &str| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("fe").join(name)).unwrap()).unwrap()
    };
    let ring = json("fe_ring.json");
    let n2 = ring["modes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["n"] == 2 && r["speed_rad_s"] == 100.0 && r["direction"] == "forward")
        .unwrap();
    assert!((n2["fe_hz"].as_f64().unwrap() - 34.99).abs() < 0.02, "{n2}");
    let tension = n2["tension_inextensible_hz"].as_f64().unwrap() / n2["fe_hz"].as_f64().unwrap() - 1.0;
    assert!(tension.abs() < 0.01, "{n2}");
    let shell = json("fe_shell.json");
    let love2 = shell["modes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["n"] == 2 && r["axial_nodes"] == 1)
        .unwrap();
    assert!((love2["fe_hz"].as_f64().unwrap() - 19.071).abs() < 0.01, "{love2}");
    assert!((love2["paper_hz"].as_f64().unwrap() - 20.660).abs() < 0.01, "{love2}");
    let texts = svg_texts(&std::fs::read_to_string(dir.path().join("fe/fe_ring_errors.svg")).unwrap());
    for label in [
        "paper, inextensible, forward",
        "spin tension, extensible, backward",
        "(model − FE)/FE [%]",
    ] {
        assert!(
            texts.iter().any(|t| t == label),
            "ring figure lacks {label:?}: {texts:?}"
        );
    }
    let texts = svg_texts(&std::fs::read_to_string(dir.path().join("fe/fe_shell_errors.svg")).unwrap());
    for label in ["paper, Love (1 axial node)", "Sanders, Rayleigh (0 axial nodes)"] {
        assert!(
            texts.iter().any(|t| t == label),
            "shell figure lacks {label:?}: {texts:?}"
        );
    }
}

/// `warnings.json` lists each warning of the page with its tyre, section, quantity and
/// equivalent command: a rolling tyre whose contact angle is 1e-3 short of 2π, where f1(x) of
/// Eq (3.14) cancels. Each entry's command, run on the tyre, reports the same warning.
#[test]
fn warnings_json_lists_the_warnings_of_the_page() {
    let dir = tempfile::tempdir().unwrap();
    let preset = tirevib()
        .args(["presets", "--show", "input-i"])
        .output()
        .unwrap()
        .stdout;
    let angle = 2.0 * std::f64::consts::PI - 1e-3;
    let text: String = String::from_utf8(preset)
        .unwrap()
        .lines()
        .map(|l| {
            if l.starts_with("contact_angle") {
                format!("contact_angle = {angle}\n")
            } else if l.starts_with("name") {
                "name = \"near 2 pi\"\n".to_string()
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    let file = dir.path().join("near.toml");
    std::fs::write(&file, text).unwrap();
    let out = dir.path().join("out");
    let (html, stderr) = report(&["--tire", file.to_str().unwrap()], &out);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("warnings.json")).unwrap()).unwrap();
    let w = v["warnings"].as_array().unwrap();
    let lines: Vec<&str> = stderr.lines().filter(|l| l.starts_with("warning: ")).collect();
    // One page and stderr line per distinct warning of a section; one entry per result that
    // raised it (the bracket lost at rest is in the natural-frequency table and the Campbell
    // diagram).
    let mut distinct: Vec<(&str, &str, &str)> = Vec::new();
    for x in w {
        let key = (
            x["tyre"].as_str().unwrap(),
            x["section"].as_str().unwrap(),
            x["message"].as_str().unwrap(),
        );
        if !distinct.contains(&key) {
            distinct.push(key);
        }
    }
    assert!(!w.is_empty() && distinct.len() == lines.len(), "{v} {stderr}");
    assert_eq!(html.matches("<li>").count(), lines.len());
    assert!(
        w.iter().any(|x| x["quantity"] == "rolling_natural_frequencies")
            && w.iter().any(|x| x["quantity"] == "rolling_campbell")
            && distinct.len() < w.len(),
        "{v}"
    );
    let special: Vec<&serde_json::Value> = w.iter().filter(|x| x["quantity"] == "rolling_special_point").collect();
    assert_eq!(special.len(), 1, "{v}");
    let x = special[0];
    assert_eq!(
        (&x["tyre"], &x["section"], &x["kind"]),
        (
            &serde_json::json!("near 2 pi"),
            &serde_json::json!("rolling"),
            &serde_json::json!("cancellation")
        )
    );
    assert!(
        x["message"].as_str().unwrap().contains("Eq (3.14)")
            && x["value"].as_f64().unwrap() > x["limit"].as_f64().unwrap(),
        "{x}"
    );
    for x in w {
        let line = format!(
            "warning: {} / {}: {}",
            x["tyre"].as_str().unwrap(),
            x["section"].as_str().unwrap(),
            x["message"].as_str().unwrap()
        );
        assert!(lines.contains(&line.as_str()), "{line} not on stderr: {stderr}");
        let command: Vec<&str> = x["command"].as_str().unwrap().split(' ').collect();
        assert_eq!(command[0], "tirevib", "{x}");
        let run = tirevib()
            .args(&command[1..])
            .args(["--tire", file.to_str().unwrap(), "--format", "json"])
            .output()
            .unwrap();
        assert!(
            run.status.success(),
            "{command:?}: {}",
            String::from_utf8_lossy(&run.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
        let same = |y: &serde_json::Value| {
            ["kind", "message", "n", "speed_rad_s", "f_hz", "value", "limit"]
                .iter()
                .all(|k| y[k] == x[k])
        };
        assert!(
            v["warnings"].as_array().unwrap().iter().any(same),
            "{command:?} does not report {x}: {v}"
        );
    }
}
