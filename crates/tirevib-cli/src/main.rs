//! The `tirevib` command line. Each model has a subcommand group in its own file; every
//! failure is printed as one line (`error: …`, clap's usage errors folded too) and the process
//! exits with a status that says what failed (see [`exit`]).
//!
//! Doc comments of the argument structs are clap's `--help` text, so units are written as users
//! read them (`[Hz]`), not escaped for rustdoc; rustdoc's link check is off for this crate.

#![allow(rustdoc::broken_intra_doc_links)]

mod belt;
mod belt_closed;
mod common;
mod error;
mod identify;
mod progress;
mod report;
mod ring;
mod rolling;
mod shell;

pub use error::{Error, Result};

use crate::common::emit;
use clap::{Parser, Subcommand};
use serde::Serialize;
use tirevib::input::one_line;
use tirevib::output::render_rows;

#[derive(Debug, Parser)]
#[command(name = "tirevib", version, about = "Analytical tyre vibration models: natural frequencies, mode shapes, Campbell diagrams, mobilities", long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
    /// Work limit of a request, checked before it starts: model evaluations (solves,
    /// characteristic-function evaluations) plus 10 per output row.
    #[arg(long, global = true, value_name = "UNITS", default_value_t = common::DEFAULT_MAX_WORK)]
    pub max_work: f64,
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
    /// Fit tyre-file parameters to measured natural frequencies or mobilities.
    #[command(subcommand)]
    Identify(identify::IdentifyCommand),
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
    common::set_max_work(cli.max_work)?;
    match &cli.command {
        Command::Ring(c) => ring::run(c),
        Command::Shell(c) => shell::run(c),
        Command::Belt(c) => belt::run(c),
        Command::Report(a) => report::run(a),
        Command::Rolling(c) => rolling::run(c),
        Command::Identify(c) => identify::run(c),
        Command::Presets(a) => presets(a),
    }
}

/// Exit statuses (documented in the README's "Errors" section).
pub mod exit {
    /// Success.
    pub const OK: i32 = 0;
    /// Invalid input: tyre file, preset, option value, or a request beyond the work limit.
    pub const INPUT: i32 = 1;
    /// Usage error: unknown option or subcommand, missing or malformed argument (clap).
    pub const USAGE: i32 = 2;
    /// Numerical failure: a root finder or solver failed, or a result is not finite.
    pub const NUMERICAL: i32 = 3;
    /// Reading or writing a file failed.
    pub const IO: i32 = 4;
    /// Interrupted by SIGINT (128 + 2) or SIGTERM (128 + 15); temporaries were removed.
    pub const SIGINT: i32 = 130;
    /// See [`SIGINT`].
    pub const SIGTERM: i32 = 143;
}

/// The exit status of a failure.
pub fn exit_code(e: &Error) -> i32 {
    match e.kind() {
        tirevib::ErrorKind::Input => exit::INPUT,
        tirevib::ErrorKind::Numerical => exit::NUMERICAL,
        tirevib::ErrorKind::Io => exit::IO,
    }
}

/// clap's message (error, tip, usage, "for more information" over several lines) as one line.
fn usage_error_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let mut parts: Vec<String> = Vec::new();
    let mut usage = None;
    for line in text.lines().map(str::trim).filter(|l| !l.is_empty()) {
        if let Some(u) = line.strip_prefix("Usage:") {
            usage = Some(u.trim().to_string());
        } else if line.starts_with("For more information") {
        } else {
            parts.push(line.trim_start_matches("error:").trim().to_string());
        }
    }
    let mut line = parts.join("; ");
    if let Some(u) = usage {
        line.push_str(&format!(" (usage: {u}; see --help)"));
    }
    one_line(&line)
}

/// Let negative numbers follow an option as a separate argument (`--df -1` as `--df=-1`) in
/// every subcommand.
fn negative_numbers(cmd: clap::Command) -> clap::Command {
    let names: Vec<String> = cmd.get_subcommands().map(|c| c.get_name().to_string()).collect();
    let mut cmd = cmd.allow_negative_numbers(true);
    for n in names {
        cmd = cmd.mut_subcommand(n, negative_numbers);
    }
    cmd
}

/// Remove temporary files and folders on SIGINT/SIGTERM, then exit with 128 + signal.
fn clean_up_on_signals() {
    use signal_hook::consts::{SIGINT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]) else {
        return;
    };
    std::thread::spawn(move || {
        if let Some(sig) = signals.forever().next() {
            tirevib::output::write::remove_temporaries_and_block();
            let name = if sig == SIGINT { "SIGINT" } else { "SIGTERM" };
            eprintln!("error: interrupted by {name}; temporary files removed, no output written");
            std::process::exit(128 + sig);
        }
    });
}

/// Parse the process arguments, run, print any error as one line; returns the exit status.
fn run_cli() -> i32 {
    use clap::{CommandFactory, FromArgMatches};
    let matches = match negative_numbers(Cli::command()).try_get_matches() {
        Ok(m) => m,
        Err(e) => return usage_failure(e),
    };
    let cli = match Cli::from_arg_matches(&matches) {
        Ok(c) => c,
        Err(e) => return usage_failure(e),
    };
    clean_up_on_signals();
    match run(&cli) {
        Ok(()) => exit::OK,
        Err(e) => {
            eprintln!("error: {}", one_line(&e.to_string()));
            exit_code(&e)
        }
    }
}

fn usage_failure(e: clap::Error) -> i32 {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            let _ = e.print();
            exit::OK
        }
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            eprintln!("error: {}", missing_subcommand_line(&e.render().to_string()));
            exit::USAGE
        }
        _ => {
            eprintln!("error: {}", usage_error_line(&e));
            exit::USAGE
        }
    }
}

/// The help that clap prints for a group without its subcommand, as one line naming them.
fn missing_subcommand_line(help: &str) -> String {
    let usage = help
        .lines()
        .find_map(|l| l.trim().strip_prefix("Usage:"))
        .map(str::trim)
        .unwrap_or("tirevib <COMMAND>");
    let commands: Vec<&str> = help
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .collect();
    one_line(&format!(
        "a subcommand is required: {} (usage: {usage}; see --help)",
        commands.join(", ")
    ))
}

fn main() {
    std::process::exit(run_cli());
}
