//! Every `tirevib …` command of the README's shell blocks runs as printed (issue 15). Commands
//! run in a temporary folder with the README's example files: `my.toml` holding every model's
//! section (made from the presets) and `my-sidewall.csv` (the paper's thickness table);
//! `> FILE` redirections are honoured. Commands that
//! read the user's own measurements (`--measured`, `--frequencies`) or open a browser are left
//! out: `identify_cli.rs` and `report_cli.rs` run them on generated data.

use std::path::Path;
use std::process::Command;

/// The repository's README.
fn readme() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md")).unwrap()
}

/// The README's `tirevib` command lines (continuation lines joined, comments dropped).
fn readme_commands() -> Vec<String> {
    let text = readme();
    let mut out = Vec::new();
    let mut in_block = false;
    let mut pending = String::new();
    for line in text.lines() {
        let t = line.trim();
        if t.starts_with("```") {
            in_block = !in_block && matches!(t, "```sh" | "```bash" | "```console");
            continue;
        }
        if !in_block {
            continue;
        }
        let code = t.split(" #").next().unwrap().trim();
        if !pending.is_empty() {
            pending.push(' ');
            pending.push_str(code.trim_end_matches('\\').trim());
        } else if code.starts_with("tirevib ") {
            pending = code.trim_end_matches('\\').trim().to_string();
        } else {
            continue;
        }
        if !code.ends_with('\\') {
            out.push(std::mem::take(&mut pending));
        }
    }
    out
}

/// One tyre file with the ring, shell, belt + sidewall and rolling sections of the presets.
fn all_models_tyre() -> String {
    let mut all = toml::Table::new();
    for name in ["ring-wrangler", "shell-example", "wrangler-fig13", "input-i"] {
        let t: toml::Table = toml::from_str(tirevib::tyre::preset(name).unwrap().toml).unwrap();
        for (k, v) in t {
            if v.is_table() {
                all.insert(k, v);
            }
        }
    }
    all.insert("name".into(), "my tyre".into());
    toml::to_string(&all).unwrap()
}

#[test]
fn every_readme_command_runs_as_printed() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("my.toml"), all_models_tyre()).unwrap();
    // The README's sidewall thickness table (`--thickness-csv`): the paper's Table 2.
    let table = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tirevib/data/wrangler-sidewall-thickness.csv");
    std::fs::copy(table, dir.path().join("my-sidewall.csv")).unwrap();
    let bin = assert_cmd::cargo::cargo_bin("tirevib");
    let cmds = readme_commands();
    assert!(cmds.len() >= 30, "only {} commands found", cmds.len());
    let mut ran = 0;
    let mut failures = Vec::new();
    for cmd in &cmds {
        if cmd.contains("--measured") || cmd.contains("--frequencies") || cmd.contains("--open") {
            continue;
        }
        let (args, redirect) = match cmd.split_once(" > ") {
            Some((a, f)) => (a, Some(f.trim())),
            None => (cmd.as_str(), None),
        };
        let words: Vec<&str> = args.split_whitespace().skip(1).collect();
        // `--tire fitted.toml` follows an identify command that is left out.
        if words
            .windows(2)
            .any(|w| w[0] == "--tire" && !dir.path().join(w[1]).exists())
        {
            continue;
        }
        let out = Command::new(&bin)
            .args(&words)
            .current_dir(dir.path())
            .output()
            .unwrap();
        if !out.status.success() {
            failures.push(format!("{cmd}: {}", String::from_utf8_lossy(&out.stderr).trim()));
        } else if let Some(f) = redirect {
            assert!(!out.stdout.is_empty(), "{cmd}: no output");
            std::fs::write(dir.path().join(f), &out.stdout).unwrap();
        }
        ran += 1;
    }
    assert!(
        failures.is_empty(),
        "README commands that fail:\n{}",
        failures.join("\n")
    );
    assert!(ran >= 25, "only {ran} commands ran");
}

/// Every TOML block of the README is a valid tyre file (a block without `name` is a section
/// shown alone and gets one), so the documented keys, units and ranges cannot drift.
#[test]
fn every_readme_tyre_file_is_valid() {
    let text = readme();
    let blocks: Vec<&str> = text
        .split("```toml\n")
        .skip(1)
        .map(|b| b.split("```").next().unwrap())
        .collect();
    assert!(blocks.len() >= 3, "only {} TOML blocks", blocks.len());
    let mut sections = 0;
    for b in &blocks {
        let file = if b.contains("name = ") {
            b.to_string()
        } else {
            format!("name = \"readme\"\n{b}")
        };
        let t = tirevib::tyre::Tyre::from_toml(&file, "README block").unwrap_or_else(|e| panic!("{e}\n{b}"));
        sections += [
            t.ring.is_some(),
            t.shell.is_some(),
            t.belt.is_some(),
            t.sidewall.is_some(),
            t.rolling.is_some(),
        ]
        .iter()
        .filter(|&&x| x)
        .count();
    }
    // ring, shell, belt, sidewall and rolling each shown at least once.
    assert!(sections >= 5, "{sections} sections");
}
