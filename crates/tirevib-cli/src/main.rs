//! The `tirevib` command line. Each model has a subcommand group in its own file; errors are
//! printed as one line (`error: …`) and the process exits with status 1 (2 for usage errors,
//! from clap).
//!
//! Doc comments of the argument structs are clap's `--help` text, so units are written as users
//! read them (`[Hz]`), not escaped for rustdoc; rustdoc's link check is off for this crate.

#![allow(rustdoc::broken_intra_doc_links)]

mod belt;
mod belt_closed;
mod common;
mod error;
mod progress;
mod report;
mod ring;
mod rolling;
mod shell;

pub use error::{Error, Result};

use crate::common::emit;
use clap::{Parser, Subcommand};
use serde::Serialize;
use tirevib::output::render_rows;

#[derive(Debug, Parser)]
#[command(name = "tirevib", version, about = "Analytical tyre vibration models: natural frequencies, mode shapes, Campbell diagrams, mobilities", long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Rotating ring on an elastic foundation (Tielking 1965).
    #[command(subcommand)]
    Ring(ring::RingCommand),
    /// Rotating cylindrical shell with free edges: exact spectrum, mode shapes, Campbell diagrams.
    #[command(subcommand)]
    Shell(shell::ShellCommand),
    /// Belt + sidewall shell model: forced response, mobilities, maps, closed forms.
    #[command(subcommand)]
    Belt(belt::BeltCommand),
    /// The HTML report with figures, CSV/JSON and UFF58 files (the main job).
    Report(report::ReportArgs),
    /// Loaded rolling tyre with a contact patch: spectrum versus speed, discriminant, shapes.
    #[command(subcommand)]
    Rolling(rolling::RollingCommand),
    /// List the built-in presets, or print one as a tyre file.
    Presets(PresetsArgs),
}

#[derive(Debug, clap::Args)]
pub struct PresetsArgs {
    /// Print this preset's TOML (a starting point for your own tyre file).
    #[arg(long, value_name = "NAME")]
    pub show: Option<String>,
}

#[derive(Serialize)]
struct PresetRow {
    name: &'static str,
    sections: String,
    title: String,
}

fn presets(a: &PresetsArgs) -> crate::Result<()> {
    if let Some(name) = &a.show {
        return emit(tirevib::tyre::preset(name)?.toml, None);
    }
    let mut rows = Vec::new();
    for name in tirevib::tyre::preset_names() {
        let p = tirevib::tyre::preset(name)?;
        let t: toml::Table = toml::from_str(p.toml).map_err(|e| tirevib::input::InputError::Parse {
            origin: format!("preset {name}"),
            message: e.to_string(),
        })?;
        let sections: Vec<&str> = t
            .iter()
            .filter(|(_, v)| v.is_table())
            .map(|(k, _)| k.as_str())
            .collect();
        rows.push(PresetRow {
            name,
            sections: sections.join(" "),
            title: p.tyre.name,
        });
    }
    emit(
        &render_rows(&rows, "presets", None, tirevib::output::Format::Table)?,
        None,
    )
}

/// Run a parsed command.
pub fn run(cli: &Cli) -> Result<()> {
    match &cli.command {
        Command::Ring(c) => ring::run(c),
        Command::Shell(c) => shell::run(c),
        Command::Belt(c) => belt::run(c),
        Command::Report(a) => report::run(a),
        Command::Rolling(c) => rolling::run(c),
        Command::Presets(a) => presets(a),
    }
}

/// Parse the process arguments, run, print any error as one line; returns the exit status.
fn run_cli() -> i32 {
    let cli = Cli::parse();
    match run(&cli) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error: {}", e.to_string().replace('\n', " "));
            1
        }
    }
}

fn main() {
    std::process::exit(run_cli());
}
