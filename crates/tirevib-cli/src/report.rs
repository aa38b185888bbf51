//! `tirevib report`

use crate::progress::Bar;
use clap::Args;
use std::path::{Path, PathBuf};
use tirevib::progress::Progress;
use tirevib::tyre::{preset, preset_names, Tyre};
use tirevib_report::{self as report, DEFAULT_PRESETS};

#[derive(Debug, Args)]
pub struct ReportArgs {
    /// Tyre files (TOML); every model section present is reported. Repeatable.
    #[arg(long, value_name = "FILE")]
    pub tire: Vec<PathBuf>,
    /// Built-in presets (see `tirevib presets`). Repeatable. Without --tire and --preset: the
    /// paper presets ring-wrangler, shell-example, wrangler-fig13, input-i (those available).
    #[arg(long, value_name = "NAME")]
    pub preset: Vec<String>,
    /// Output directory.
    #[arg(long, value_name = "DIR", default_value = "report")]
    pub out: PathBuf,
    /// Open index.html with xdg-open when done (a missing xdg-open is not an error).
    #[arg(long)]
    pub open: bool,
    /// Append "Beyond the papers: against finite elements" (ring with/without spin tension,
    /// shell in the paper's and Sanders' theory, against CalculiX). The default report (no
    /// --tire, no --preset) always has it.
    #[arg(long)]
    pub fe: bool,
}

/// The tyres to report, each with its directory name.
fn tyres(a: &ReportArgs) -> crate::Result<Vec<(Tyre, String)>> {
    let mut out = Vec::new();
    for path in &a.tire {
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        out.push((Tyre::from_file(path)?, stem));
    }
    for name in &a.preset {
        out.push((preset(name)?.tyre, name.clone()));
    }
    if out.is_empty() {
        let available = preset_names();
        for name in DEFAULT_PRESETS.iter().filter(|n| available.contains(n)) {
            out.push((preset(name)?.tyre, name.to_string()));
        }
    }
    Ok(out)
}

/// Open `index` with xdg-open, its own output silenced: when it fails within 3 s (no browser,
/// no desktop) one note line says so; a browser that keeps running is left alone.
fn open(index: &Path) {
    use std::process::{Command, Stdio};
    use std::time::{Duration, Instant};
    let spawned = Command::new("xdg-open")
        .arg(index)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn();
    let mut child = match spawned {
        Ok(c) => c,
        Err(e) => {
            eprintln!("note: could not run xdg-open ({e}); open {} yourself", index.display());
            return;
        }
    };
    let start = Instant::now();
    while start.elapsed() < Duration::from_secs(3) {
        match child.try_wait() {
            Ok(Some(status)) if status.success() => return,
            Ok(Some(status)) => {
                eprintln!(
                    "note: xdg-open found no way to open a browser ({status}); open {} yourself",
                    index.display()
                );
                return;
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(50)),
            Err(_) => return,
        }
    }
}

pub fn run(a: &ReportArgs) -> crate::Result<()> {
    let tyres = tyres(a)?;
    let bar = Bar::on_terminal("report {bar:30} {pos}/{len} sections {elapsed}");
    let options = report::Options {
        fe_comparison: a.fe || (a.tire.is_empty() && a.preset.is_empty()),
    };
    let s = report::run_with(&tyres, &a.out, bar.as_ref().map(|b| b as &dyn Progress), options)?;
    drop(bar);
    eprintln!(
        "report: {} ({} tyres, {} sections, {} files) in {:.2} s",
        s.index.display(),
        s.tyres,
        s.sections,
        s.files.len(),
        s.elapsed.as_secs_f64()
    );
    for line in s.health_lines() {
        eprintln!("warning: {}", tirevib::input::one_line(&line));
    }
    if a.open {
        open(&s.index);
    }
    Ok(())
}
