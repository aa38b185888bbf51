//! `tirevib identify …`: fit tyre-file parameters to measured data and write the fitted tyre.

use crate::common::{choice, emit, read_file, TyreArgs};
use clap::{Args, Subcommand};
use serde::Serialize;
use std::path::PathBuf;
use tirevib::identify::csv::read_frequency_csv;
use tirevib::identify::frequencies::{self, default_fit, fit_frequencies, FrequencyFit, FrequencyModel};
use tirevib::identify::params::{parse_list, to_toml};
use tirevib::labels::Frame;
use tirevib::output::{render_rows, Format};
use tirevib::ring::RingModel;

#[derive(Debug, Subcommand)]
pub enum IdentifyCommand {
    /// Ring: Tielking's K and H (Eq 26) and the chosen fields from natural frequencies per n.
    Ring(RingArgs),
    /// Free-edge shell: chosen fields from natural frequencies labelled (n, m, parity).
    Shell(ShellArgs),
    /// Rolling tyre: a0, a1, a2 from unloaded natural frequencies (Remark 1, then refined).
    Rolling(RollingArgs),
}

/// Options shared by every identification.
#[derive(Debug, Args)]
pub struct CommonArgs {
    /// Measured natural frequencies (CSV `n,f_hz[,speed_rad_s]`; the shell also needs `m`).
    #[arg(long, value_name = "FILE.csv")]
    pub measured: PathBuf,
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Tyre-file fields to fit, comma-separated (`ring.youngs_modulus,ring.pressure`).
    #[arg(long, value_name = "LIST")]
    pub fit: Option<String>,
    /// Write the fitted tyre (the start tyre with the fitted values) to this TOML file.
    #[arg(long, value_name = "FILE.toml")]
    pub out: Option<PathBuf>,
    /// Output format of the fit report (stdout).
    #[arg(long, value_parser = choice::<Format>(), default_value_t = Format::Table)]
    pub format: Format,
}

#[derive(Debug, Args)]
pub struct RingArgs {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Ring model: inextensible (Eq 40) or extensible (Eqs 18–19).
    #[arg(long, value_parser = choice::<RingModel>(), default_value_t = RingModel::Inextensible)]
    pub model: RingModel,
    /// Frame of the measured frequencies at speed (rotating = on the tyre).
    #[arg(long, value_parser = choice::<Frame>(), default_value_t = Frame::Rotating)]
    pub frame: Frame,
}

#[derive(Debug, Args)]
pub struct ShellArgs {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Frame of the measured frequencies at speed (rotating = on the tyre).
    #[arg(long, value_parser = choice::<Frame>(), default_value_t = Frame::Rotating)]
    pub frame: Frame,
}

#[derive(Debug, Args)]
pub struct RollingArgs {
    #[command(flatten)]
    pub common: CommonArgs,
}

#[derive(Serialize)]
struct Summary {
    start_rms_rel: f64,
    rms_rel: f64,
    iterations: usize,
    evaluations: usize,
    termination: &'static str,
}

fn run_fit(a: &CommonArgs, model: FrequencyModel, default_preset: &str, rolling: bool) -> crate::Result<()> {
    let mut start = a.tyre.load(default_preset)?;
    let origin = a.measured.display().to_string();
    let text = read_file(&a.measured, "cannot read measured file")?;
    let shell = matches!(model, FrequencyModel::Shell { .. });
    let data = read_frequency_csv(&text, &origin, shell)?;
    if rolling && a.fit.is_none() {
        start = frequencies::rolling_linear_start(&start, &data)?;
    }
    let params = parse_list(&start, a.fit.as_deref().unwrap_or(default_fit(model)))?;
    let t0 = std::time::Instant::now();
    let fit = fit_frequencies(&start, &params, &data, model, &origin)?;
    let seconds = t0.elapsed().as_secs_f64();
    if let Some(path) = &a.out {
        let mut tyre = fit.fitted.tyre.clone();
        tyre.description = Some(describe(&start.origin, &origin, &fit));
        tirevib::output::write_atomic(path, to_toml(&tyre)?.as_bytes())?;
    }
    emit(&render(&fit, a, seconds)?, None)
}

/// The fitted tyre's description: where it came from.
fn describe(start: &str, measured: &str, fit: &FrequencyFit) -> String {
    let names: Vec<&str> = fit.params().iter().map(|p| p.name.as_str()).collect();
    format!(
        "fitted by tirevib identify from {start} to {measured}: {} (relative RMS {:.3e})",
        names.join(", "),
        fit.rms_rel
    )
}

fn render(fit: &FrequencyFit, a: &CommonArgs, seconds: f64) -> crate::Result<String> {
    let summary = Summary {
        start_rms_rel: fit.start_rms_rel,
        rms_rel: fit.rms_rel,
        iterations: fit.fitted.iterations,
        evaluations: fit.fitted.evaluations,
        termination: fit.fitted.termination,
    };
    Ok(match a.format {
        Format::Json => {
            let mut extra = tirevib::json_object! {
                "residuals": fit.residuals,
                "correlation": fit.fitted.correlation,
                "start_rms_rel": fit.start_rms_rel,
                "rms_rel": fit.rms_rel,
                "iterations": fit.fitted.iterations,
                "evaluations": fit.fitted.evaluations,
                "termination": fit.fitted.termination,
                "seconds": seconds,
                "measured": a.measured.display().to_string(),
            }?;
            if !fit.derived.is_empty() {
                extra["derived"] = tirevib::output::value("derived", &fit.derived)?;
            }
            if let Some(p) = &a.out {
                extra["out"] = serde_json::Value::String(p.display().to_string());
            }
            render_rows(fit.params(), "parameters", Some(extra), Format::Json)?
        }
        f => {
            let mut s = render_rows(fit.params(), "parameters", None, f)?;
            if !fit.derived.is_empty() {
                s.push('\n');
                s.push_str(&render_rows(&fit.derived, "derived", None, f)?);
            }
            s.push('\n');
            s.push_str(&render_rows(&fit.residuals, "residuals", None, f)?);
            s.push('\n');
            s.push_str(&render_rows(&[summary], "summary", None, f)?);
            s
        }
    })
}

pub fn run(cmd: &IdentifyCommand) -> crate::Result<()> {
    match cmd {
        IdentifyCommand::Ring(a) => run_fit(
            &a.common,
            FrequencyModel::Ring {
                model: a.model,
                frame: a.frame,
            },
            crate::ring::DEFAULT_PRESET,
            false,
        ),
        IdentifyCommand::Shell(a) => run_fit(
            &a.common,
            FrequencyModel::Shell { frame: a.frame },
            "shell-example",
            false,
        ),
        IdentifyCommand::Rolling(a) => {
            run_fit(&a.common, FrequencyModel::Rolling, crate::rolling::DEFAULT_PRESET, true)
        }
    }
}
