//! `tirevib identify …`: fit tyre-file parameters to measured data and write the fitted tyre.

use crate::common::{choice, emit, print_warnings, read_file, TyreArgs};
use clap::{Args, Subcommand};
use serde::Serialize;
use std::path::PathBuf;
use tirevib::identify::belt::{identify_belt, BeltData, Stages};
use tirevib::identify::compare::compare;
use tirevib::identify::csv::{read_frequency_csv, read_mobility_csv};
use tirevib::identify::frequencies::{self, default_fit, fit_frequencies, FrequencyFit, FrequencyModel};
use tirevib::identify::params::{parse_list, to_toml};
use tirevib::identify::uff::{is_uff, read_mobility_uff, TyreAxis, UffOptions};
use tirevib::input::Sig;
use tirevib::labels::Frame;
use tirevib::output::{render_rows, Format};
use tirevib::ring::RingModel;

#[derive(Debug, Subcommand)]
pub enum IdentifyCommand {
    /// Belt + sidewall: the paper's Section 4.2 stages and a global fit to measured mobilities.
    Belt(BeltArgs),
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
    #[command(flatten)]
    pub result: ResultArgs,
}

/// Where the results of an identification go (every identify command).
#[derive(Debug, Args)]
pub struct ResultArgs {
    /// Write the fitted tyre (the start tyre with the fitted values) to this TOML file.
    #[arg(long, value_name = "FILE.toml")]
    pub out: Option<PathBuf>,
    /// Output format of the fit report (stdout).
    #[arg(long, value_parser = choice::<Format>(), default_value_t = Format::Table)]
    pub format: Format,
    /// Also write an HTML report into this folder (index.html: measured vs start vs fitted,
    /// the residual per stage, the fitted parameters; CSV/JSON beside every figure).
    #[arg(long, value_name = "DIR")]
    pub report: Option<PathBuf>,
}

impl ResultArgs {
    /// Refuse an unusable `--report` folder before the fit starts.
    fn check_report(&self) -> crate::Result<()> {
        if let Some(dir) = &self.report {
            tirevib_report::check_out(dir, "--report")?;
        }
        Ok(())
    }

    /// The JSON's `out` and `report` fields, where given.
    fn name_files(&self, extra: &mut serde_json::Value) {
        if let Some(p) = &self.out {
            extra["out"] = serde_json::Value::String(p.display().to_string());
        }
        if let Some(p) = &self.report {
            extra["report"] = serde_json::Value::String(p.display().to_string());
        }
    }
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
    a.result.check_report()?;
    let t0 = std::time::Instant::now();
    let fit = fit_frequencies(&start, &params, &data, model, &origin)?;
    let seconds = t0.elapsed().as_secs_f64();
    if let Some(path) = &a.result.out {
        let mut tyre = fit.fitted.tyre.clone();
        tyre.description = Some(describe(&start.origin, &origin, &fit));
        tirevib::output::write_atomic(path, to_toml(&tyre)?.as_bytes())?;
    }
    if let Some(dir) = &a.result.report {
        let about = tirevib_report::identify::About {
            command: match model {
                FrequencyModel::Ring { .. } => "identify ring",
                FrequencyModel::Shell { .. } => "identify shell",
                FrequencyModel::Rolling => "identify rolling",
            }
            .into(),
            measured: origin.clone(),
            start: start.origin.clone(),
            summary: describe(&start.origin, &origin, &fit),
        };
        report_written(&tirevib_report::identify::frequencies(dir, &fit, &about)?);
    }
    emit(&render(&fit, a, seconds)?, None)?;
    print_warnings(&fit.fitted.warnings);
    Ok(())
}

/// The report's line on stderr (stdout holds the fit's table or JSON).
fn report_written(s: &tirevib_report::Summary) {
    eprintln!("report: {} ({} files)", s.index.display(), s.files.len());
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
    Ok(match a.result.format {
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
                "warnings": fit.fitted.warnings,
            }?;
            if !fit.derived.is_empty() {
                extra["derived"] = tirevib::output::value("derived", &fit.derived)?;
            }
            a.result.name_files(&mut extra);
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
        IdentifyCommand::Belt(a) => belt_cmd(a),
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

#[derive(Debug, Args)]
pub struct BeltArgs {
    /// Measured mobilities: CSV `f_hz,theta_deg,l_m,force,response,re,im[,force_l_m]`, or a
    /// UFF (datasets 58 with the geometry of 2411/15; by the name .uff/.unv/.uf or the content).
    #[arg(long, value_name = "FILE")]
    pub measured: PathBuf,
    /// UFF with Cartesian geometry: the global axis that is the tyre axis (default x; θ from
    /// +y towards +z for x, +z towards +x for y, +x towards +y for z).
    #[arg(long, value_parser = choice::<TyreAxis>(), value_name = "x|y|z")]
    pub uff_axis: Option<TyreAxis>,
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Tyre-file fields of the global fit, comma-separated (default: the fields the stages set).
    #[arg(long, value_name = "LIST")]
    pub fit: Option<String>,
    /// The paper's stages (Section 4.2), the global fit, or both (stages first).
    #[arg(long, value_parser = choice::<Stages>(), default_value_t = Stages::Both)]
    pub stages: Stages,
    /// Highest wave number of the model's synthesis in θ (n = −N..N).
    #[arg(long, default_value_t = 36)]
    pub nmax: u32,
    #[command(flatten)]
    pub result: ResultArgs,
}

#[derive(Serialize)]
struct StageRow<'a> {
    stage: &'a str,
    skipped: bool,
    residual_rms: f64,
    feature: &'a str,
}

fn belt_cmd(a: &BeltArgs) -> crate::Result<()> {
    let start = a.tyre.load(crate::belt::DEFAULT_PRESET)?;
    if !(1..=200).contains(&a.nmax) {
        return Err(
            tirevib::input::InputError::bad_option("--nmax", a.nmax.to_string(), "allowed range [1, 200]").into(),
        );
    }
    let origin = a.measured.display().to_string();
    let bytes = std::fs::read(&a.measured).map_err(|source| tirevib::Error::Io {
        action: "cannot read measured file",
        path: a.measured.clone(),
        source,
    })?;
    let lossy = String::from_utf8_lossy(&bytes);
    let points = if is_uff(&origin, &lossy) {
        let (belt, _) = start.belt()?;
        let opts = UffOptions {
            axis: a.uff_axis,
            belt_radius_m: Some(belt.radius),
            belt_width_m: Some(belt.width),
        };
        read_mobility_uff(&lossy, &origin, &opts)?
    } else {
        if a.uff_axis.is_some() {
            return Err(tirevib::input::InputError::bad_option(
                "--uff-axis",
                a.uff_axis.map(|x| x.to_string()).unwrap_or_default(),
                "only for UFF measured files (the CSV gives theta_deg and l_m directly)",
            )
            .into());
        }
        let text = read_file(&a.measured, "cannot read measured file")?;
        read_mobility_csv(&text, &origin)?
    };
    let data = BeltData::new(&points, &origin, &start)?;
    let solves = data.len() as f64 / data.sets.len().max(1) as f64 * (a.nmax as f64 + 1.0);
    crate::common::check_work(
        solves * 200.0,
        "coupled solves of the fit, about 200 model evaluations",
        "--nmax or the measured data",
    )?;
    a.result.check_report()?;
    let t0 = std::time::Instant::now();
    let r = identify_belt(&start, &data, a.fit.as_deref(), a.stages, a.nmax)?;
    let list: Vec<&str> = r.global.params.iter().map(|p| p.name.as_str()).collect();
    let list = list.join(",");
    let seconds = t0.elapsed().as_secs_f64();
    if let Some(path) = &a.result.out {
        let mut tyre = r.tyre.clone();
        tyre.description = Some(format!(
            "fitted by tirevib identify belt (stages {}) from {} to {}: {} (RMS of ln(Y_model/Y_measured) {} -> {})",
            a.stages,
            start.origin,
            origin,
            list,
            Sig(r.start_residual_rms),
            Sig(r.final_residual_rms)
        ));
        tirevib::output::write_atomic(path, to_toml(&tyre)?.as_bytes())?;
    }
    let g = &r.global;
    if let Some(dir) = &a.result.report {
        let cmp = compare(&start, &r.tyre, &data, a.nmax)?;
        let about = tirevib_report::identify::About {
            command: "identify belt".into(),
            measured: origin.clone(),
            start: start.origin.clone(),
            summary: format!(
                "--stages {}, global fit of {list}: RMS of ln(Y_model/Y_measured) {} -> {} over {} measured values (synthesis n = -{}..{}), {:.2} s.",
                a.stages,
                Sig(r.start_residual_rms),
                Sig(r.final_residual_rms),
                data.len(),
                a.nmax,
                a.nmax,
                seconds
            ),
        };
        report_written(&tirevib_report::identify::belt(dir, &r, &cmp, &about)?);
    }
    let text = match a.result.format {
        Format::Json => {
            let mut extra = tirevib::json_object! {
                "stages": r.stages,
                "correlation": g.correlation,
                "start_residual_rms": r.start_residual_rms,
                "final_residual_rms": r.final_residual_rms,
                "iterations": g.iterations,
                "evaluations": g.evaluations,
                "termination": g.termination,
                "measured_values": data.len(),
                "nmax": a.nmax,
                "seconds": seconds,
                "measured": origin,
                "warnings": r.warnings,
            }?;
            a.result.name_files(&mut extra);
            render_rows(&g.params, "parameters", Some(extra), Format::Json)?
        }
        f => {
            let rows: Vec<StageRow> = r
                .stages
                .iter()
                .map(|s| StageRow {
                    stage: &s.stage,
                    skipped: s.skipped,
                    residual_rms: s.residual_rms,
                    feature: &s.feature,
                })
                .collect();
            format!(
                "{}\n{}\n{}",
                render_rows(&g.params, "parameters", None, f)?,
                render_rows(&rows, "stages", None, f)?,
                render_rows(
                    &[BeltSummary {
                        start_residual_rms: r.start_residual_rms,
                        final_residual_rms: r.final_residual_rms,
                        measured_values: data.len(),
                        seconds,
                    }],
                    "summary",
                    None,
                    f
                )?
            )
        }
    };
    emit(&text, None)?;
    print_warnings(&r.warnings);
    Ok(())
}

#[derive(Serialize)]
struct BeltSummary {
    start_residual_rms: f64,
    final_residual_rms: f64,
    measured_values: usize,
    seconds: f64,
}
