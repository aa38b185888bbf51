//! The report of an identification (`tirevib identify … --report DIR`): one page, `index.html`,
//! with the measured data against the start and the fitted model, the residual after each
//! stage and the fitted parameters; the numbers of every figure and table beside it as CSV and
//! JSON. The folder is written like the main report: built in a hidden sibling folder and
//! renamed into place (as [`crate::run_with`] does), every file atomically.

use crate::html::{Block, Section, Table, TyrePart};
use crate::plot::{self, Bode, ColourMap, Corner, LinePlot, Series};
use crate::sections::{png_figure, svg_figure, table};
use crate::{fmt_num, Ctx, Summary, GENERATOR_MARK};
use serde::Serialize;
use std::path::Path;
use std::time::Instant;
use tirevib::diagnostics::Warning;
use tirevib::identify::belt::{BeltFit, StageReport};
use tirevib::identify::compare::{mobility_rows, BeltComparison, ComponentComparison};
use tirevib::identify::frequencies::FrequencyFit;
use tirevib::identify::{Fitted, FittedParam};

/// Where the files go inside the report folder.
const DIR: &str = "identify";
/// The orders drawn as curves (those the data have).
const CURVE_ORDERS: [u32; 6] = [0, 1, 2, 4, 9, 12];

/// What the page says about the run.
#[derive(Debug, Clone)]
pub struct About {
    /// The command (`identify belt`).
    pub command: String,
    /// The measured file.
    pub measured: String,
    /// The start tyre's origin (`preset wrangler-fig13`, a file name).
    pub start: String,
    /// One paragraph: stages, fitted list, residuals, time.
    pub summary: String,
}

/// One row of the correlation file.
#[derive(Debug, Clone, Serialize)]
struct CorrelationRow<'a> {
    a: &'a str,
    b: &'a str,
    correlation: f64,
}

/// One row of the residual file: the start, then each stage.
#[derive(Debug, Clone, Serialize)]
struct ResidualRow<'a> {
    step: usize,
    stage: &'a str,
    skipped: bool,
    residual_rms: f64,
    feature: &'a str,
}

/// One run of the report: what it is about, where it goes, when it started.
struct Run<'a> {
    about: &'a About,
    out: &'a Path,
    t0: Instant,
}

fn page(run: &Run, params: Table, sections: Vec<Section>, warnings: &[Warning]) -> String {
    let (about, out, t0) = (run.about, run.out, run.t0);
    let part = TyrePart {
        id: DIR.into(),
        name: format!("tirevib {}: {}", about.command, about.measured),
        origin: format!("measured {}, start tyre {}", about.measured, about.start),
        description: Some(about.summary.clone()),
        inputs: params,
        sections,
    };
    let health: Vec<String> = warnings.iter().map(|w| w.message.clone()).collect();
    let footer = format!(
        "{GENERATOR_MARK} {} ({}) in {:.2} s into {}. Every figure and table links to the CSV/JSON with its numbers. Units: SI; frequencies in Hz.",
        env!("CARGO_PKG_VERSION"),
        about.command,
        t0.elapsed().as_secs_f64(),
        out.display()
    );
    crate::html::page(&[part], &[], &health, &footer)
}

/// The fitted-parameter table (start, fitted, standard error) and the correlation table, with
/// their data files (`parameters.csv/json` — the `parameters` of the command's JSON —,
/// `correlation.csv/json`).
fn parameter_blocks(g: &Fitted, ctx: &mut Ctx) -> crate::Result<(Table, Block)> {
    let data = ctx.data(
        "parameters",
        "parameters",
        &g.params,
        Some(tirevib::json_object! { "correlation": g.correlation }?),
    )?;
    let params = Table {
        caption: "Fitted parameters (start = the start tyre's value; std_error from the Jacobian at the solution)"
            .into(),
        header: ["name", "unit", "start", "fitted", "std_error", "at_bound"]
            .map(String::from)
            .to_vec(),
        rows: g
            .params
            .iter()
            .map(|p: &FittedParam| {
                vec![
                    p.name.clone(),
                    p.unit.clone(),
                    fmt_num(p.start),
                    fmt_num(p.fitted),
                    fmt_num(p.std_error),
                    if p.at_bound { "at bound" } else { "" }.to_string(),
                ]
            })
            .collect(),
        data,
    };
    let mut rows = Vec::new();
    for (i, a) in g.params.iter().enumerate() {
        for (j, b) in g.params.iter().enumerate() {
            rows.push(CorrelationRow {
                a: &a.name,
                b: &b.name,
                correlation: g.correlation[i][j],
            });
        }
    }
    let data = ctx.data("correlation", "correlation", &rows, None)?;
    let mut header: Vec<&str> = vec![""];
    header.extend(g.params.iter().map(|p| p.name.as_str()));
    let corr = table(
        "Parameter correlations (|r| > 0.99: the data fix only a combination)",
        &header,
        g.params
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let mut r = vec![p.name.clone()];
                r.extend(g.correlation[i].iter().map(|&c| format!("{c:.3}")));
                r
            })
            .collect(),
        data,
    );
    Ok((params, corr))
}

fn residual_blocks(start_rms: f64, stages: &[StageReport], ctx: &mut Ctx) -> crate::Result<Vec<Block>> {
    let mut rows = vec![ResidualRow {
        step: 0,
        stage: "start",
        skipped: false,
        residual_rms: start_rms,
        feature: "the start tyre",
    }];
    rows.extend(stages.iter().enumerate().map(|(k, s)| ResidualRow {
        step: k + 1,
        stage: &s.stage,
        skipped: s.skipped,
        residual_rms: s.residual_rms,
        feature: &s.feature,
    }));
    let data = ctx.data("residuals", "residuals", &rows, None)?;
    let tbl = table(
        "Residual after each stage: RMS of ln(Y_model/Y_measured) over all measured values",
        &["step", "stage", "skipped", "residual_rms", "feature"],
        rows.iter()
            .map(|r| {
                vec![
                    r.step.to_string(),
                    r.stage.to_string(),
                    if r.skipped { "skipped" } else { "" }.to_string(),
                    fmt_num(r.residual_rms),
                    r.feature.to_string(),
                ]
            })
            .collect(),
        data.clone(),
    );
    // On a log scale: the stages and the global step change the residual by decades.
    let pts: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| (r.step as f64, r.residual_rms.max(1e-300).log10()))
        .collect();
    let plot = LinePlot {
        title: "Residual after each stage".into(),
        x_label: "step (0 = start; the caption and the table name the stages)".into(),
        y_label: "log10 RMS of ln(Y_model/Y_measured)".into(),
        series: vec![Series::line("residual RMS", pts, 0).with_markers()],
        x_range: Some((-0.3, rows.len() as f64 - 0.7)),
        y_range: None,
        legend: Corner::UpperRight,
    };
    let names: Vec<String> = rows.iter().map(|r| format!("{} = {}", r.step, r.stage)).collect();
    let fig = svg_figure(
        ctx,
        "residuals",
        &plot::line_svg(&plot, (780, 420))?,
        &format!(
            "Global residual (log-magnitude in nepers and phase in radians, RMS per value) after each step: {}.",
            names.join(", ")
        ),
        data,
    )?;
    Ok(vec![tbl, fig])
}

fn log_abs(rows: &[Vec<tirevib::C64>]) -> Vec<f64> {
    rows.iter()
        .flat_map(|r| r.iter().map(|z| z.norm().max(1e-300).log10()))
        .collect()
}

fn components_blocks(c: &ComponentComparison, ctx: &mut Ctx) -> crate::Result<Vec<Block>> {
    let rows = c.rows();
    let data = ctx.data(
        "components",
        "components",
        &rows,
        Some(tirevib::json_object! { "set": c.label }?),
    )?;
    let (f0, f1) = (c.f_hz[0], c.f_hz[c.f_hz.len() - 1]);
    let df = if c.f_hz.len() > 1 {
        (f1 - f0) / (c.f_hz.len() - 1) as f64
    } else {
        1.0
    };
    let maps = [("measured", &c.measured), ("start", &c.start), ("fitted", &c.fitted)];
    let all: Vec<f64> = maps.iter().flat_map(|(_, m)| log_abs(m)).collect();
    let lo = all
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
        .max(all.iter().copied().fold(f64::NEG_INFINITY, f64::max) - 6.0);
    let hi = all.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mut blocks = vec![Block::Text(format!(
        "Radial Fourier components |Y_n(f)| of the {} — the measured ones by mirroring in θ and a DFT (Section 3.3, as the fit uses them), the start and the fitted model's by the coupled solve per (n, f). Same colour scale in the three maps (six decades).",
        c.label
    ))];
    for (name, m) in maps {
        let png = plot::colour_map_png(
            &ColourMap {
                title: format!("{name}: log10 |Y_n(f)|"),
                x_label: "frequency [Hz]".into(),
                y_label: "circumferential order n".into(),
                z_label: "log10 |Y_n| [m/(N s)]".into(),
                x_range: (f0 - 0.5 * df, f1 + 0.5 * df),
                y_range: (-0.5, f64::from(c.nmax) + 0.5),
                nx: c.f_hz.len(),
                ny: c.nmax as usize + 1,
                values: log_abs(m),
                z_range: Some((lo, hi)),
                overlays: Vec::new(),
            },
            (600, 420),
        )?;
        blocks.push(png_figure(
            ctx,
            &format!("components_map_{name}"),
            &png,
            &format!(
                "Frequency–wavenumber map of the {name} radial components, n = 0…{}.",
                c.nmax
            ),
            data.clone(),
        )?);
    }
    let panels: Vec<LinePlot> = CURVE_ORDERS
        .iter()
        .filter(|&&n| n <= c.nmax)
        .map(|&n| {
            let db = |m: &[Vec<tirevib::C64>]| -> Vec<(f64, f64)> {
                c.f_hz
                    .iter()
                    .zip(&m[n as usize])
                    .map(|(&f, z)| (f, 20.0 * z.norm().max(1e-300).log10()))
                    .collect()
            };
            LinePlot {
                title: format!("n = {n}"),
                x_label: "frequency [Hz]".into(),
                y_label: "|Y_n| [dB re 1 m/(N s)]".into(),
                series: vec![
                    Series::line("measured", db(&c.measured), 0),
                    Series::line("start", db(&c.start), 1).dashed(plot::Dash::Dotted),
                    Series::line("fitted", db(&c.fitted), 2).dashed(plot::Dash::Dashed),
                ],
                x_range: None,
                y_range: None,
                legend: Corner::UpperRight,
            }
        })
        .collect();
    let rows_n = panels.len().div_ceil(2);
    blocks.push(svg_figure(
        ctx,
        "components_curves",
        &plot::panels_svg(
            &panels,
            rows_n,
            2,
            (1200, 300 * rows_n as u32),
            "radial components per order",
        )?,
        "Measured (solid), start (dotted) and fitted (dashed) radial components |Y_n(f)| per order n.",
        data,
    )?);
    Ok(blocks)
}

fn mobility_blocks(cmp: &BeltComparison, ctx: &mut Ctx) -> crate::Result<Vec<Block>> {
    let Some(first) = cmp.mobilities.first() else {
        return Ok(Vec::new());
    };
    let rows = mobility_rows(&cmp.mobilities);
    let data = ctx.data(
        "mobilities",
        "mobilities",
        &rows,
        Some(tirevib::json_object! { "set": first.label }?),
    )?;
    let mut blocks = vec![Block::Text(format!(
        "Mobilities of the {} at measured angles: measured, start tyre, fitted tyre (the θ synthesis over n = −N…N that the global fit compares with).",
        first.label
    ))];
    for m in &cmp.mobilities {
        let bode = Bode {
            title: format!("θ = {}°, l = {} m", fmt_num(m.theta_deg), fmt_num(m.l_m)),
            magnitude_label: "|Y| [dB re 1 m/(N s)]".into(),
            curves: vec![
                ("measured".into(), m.f_hz.clone(), m.measured.clone()),
                ("start".into(), m.f_hz.clone(), m.start.clone()),
                ("fitted".into(), m.f_hz.clone(), m.fitted.clone()),
            ],
        };
        blocks.push(svg_figure(
            ctx,
            &format!("mobility_theta_{}", fmt_num(m.theta_deg).replace('.', "p")),
            &plot::bode_svg(&bode, (640, 520))?,
            &format!(
                "Mobility at θ = {}°, l = {} m: magnitude and phase; a curve within 0.5 dB of an earlier one is dashed over it.",
                fmt_num(m.theta_deg),
                fmt_num(m.l_m)
            ),
            data.clone(),
        )?);
    }
    Ok(blocks)
}

/// Write the report of `identify belt` into `out` (replaced like the main report's folder).
pub fn belt(out: &Path, fit: &BeltFit, cmp: &BeltComparison, about: &About) -> crate::Result<Summary> {
    write_report(out, about, &fit.warnings, |ctx| {
        let (params, corr) = parameter_blocks(&fit.global, ctx)?;
        let components = match &cmp.components {
            Ok(c) => components_blocks(c, ctx)?,
            Err(why) => vec![Block::Text(format!("No Fourier components: {why}."))],
        };
        let sections = vec![
            Section {
                id: "identify-components".into(),
                title: "Measured vs model: radial Fourier components per n".into(),
                blocks: components,
            },
            Section {
                id: "identify-mobilities".into(),
                title: "Measured vs model: mobilities at measured angles".into(),
                blocks: mobility_blocks(cmp, ctx)?,
            },
            Section {
                id: "identify-residuals".into(),
                title: "Residual per stage".into(),
                blocks: residual_blocks(fit.start_residual_rms, &fit.stages, ctx)?,
            },
            Section {
                id: "identify-correlation".into(),
                title: "Correlations of the fitted parameters".into(),
                blocks: vec![corr],
            },
        ];
        Ok((params, sections))
    })
}

/// Stage the report folder: `build` writes the figures and data under `identify/` and returns
/// the parameter table and the sections; then `index.html` and `warnings.json` (the fit's
/// warnings, section `identify`, quantity `parameters`), then the folder is renamed into place.
fn write_report(
    out: &Path,
    about: &About,
    warnings: &[Warning],
    build: impl FnOnce(&mut Ctx) -> crate::Result<(Table, Vec<Section>)>,
) -> crate::Result<Summary> {
    let run = Run {
        about,
        out,
        t0: Instant::now(),
    };
    plot::register_font();
    let mut summary = crate::staged(out, "--report", |staging| {
        let mut ctx = Ctx::new(staging, DIR);
        let (params, sections) = build(&mut ctx)?;
        let n_sections = sections.len();
        let html = page(&run, params, sections, warnings);
        staging.write("index.html", html.as_bytes())?;
        // The page's health list links to the machine-readable list, as the main report's.
        let raised: Vec<crate::SectionWarning> = warnings
            .iter()
            .map(|w| crate::SectionWarning {
                tyre: about.start.clone(),
                model: "identify",
                quantity: "parameters".into(),
                command: format!("tirevib {} --measured {}", about.command, about.measured),
                warning: w.clone(),
            })
            .collect();
        staging.write(crate::WARNINGS_FILE, crate::warnings_json(&raised)?.as_bytes())?;
        let mut files = ctx.files().to_vec();
        files.push("index.html".into());
        files.push(crate::WARNINGS_FILE.into());
        Ok(Summary {
            index: out.join("index.html"),
            files,
            tyres: 1,
            sections: n_sections,
            elapsed: run.t0.elapsed(),
            warnings: Vec::new(),
        })
    })?;
    summary.elapsed = run.t0.elapsed();
    Ok(summary)
}

/// One row of the frequencies' data file: a measured natural frequency and both models'.
#[derive(Debug, Clone, Serialize)]
struct FrequencyRow {
    n: u32,
    m: Option<i32>,
    speed_rad_s: f64,
    f_measured_hz: f64,
    f_start_hz: f64,
    f_fitted_hz: f64,
}

/// Write the report of `identify ring|shell|rolling` into `out`: measured vs start vs fitted
/// natural frequencies per n, and the parameter and correlation tables.
pub fn frequencies(out: &Path, fit: &FrequencyFit, about: &About) -> crate::Result<Summary> {
    write_report(out, about, &fit.fitted.warnings, |ctx| {
        let (params, corr) = parameter_blocks(&fit.fitted, ctx)?;
        let rows: Vec<FrequencyRow> = fit
            .residuals
            .iter()
            .map(|r| FrequencyRow {
                n: r.n,
                m: r.m,
                speed_rad_s: r.speed_rad_s,
                f_measured_hz: r.f_measured_hz,
                f_start_hz: r.f_start_hz,
                f_fitted_hz: r.f_fitted_hz,
            })
            .collect();
        let data = ctx.data("frequencies", "frequencies", &rows, None)?;
        // Markers only: each point its own run (NaN breaks), as the rows may mix m and speeds.
        let scatter = |g: &dyn Fn(&FrequencyRow) -> f64| -> Vec<(f64, f64)> {
            rows.iter()
                .flat_map(|r| [(f64::from(r.n), g(r)), (f64::NAN, f64::NAN)])
                .collect()
        };
        let plot = LinePlot {
            title: "Natural frequencies: measured, start, fitted".into(),
            x_label: "circumferential order n".into(),
            y_label: "frequency [Hz]".into(),
            series: vec![
                Series::line("measured", scatter(&|r| r.f_measured_hz), 0).with_markers(),
                Series::line("start", scatter(&|r| r.f_start_hz), 1).with_markers(),
                Series::line("fitted", scatter(&|r| r.f_fitted_hz), 2).with_markers(),
            ],
            x_range: None,
            y_range: None,
            legend: Corner::UpperLeft,
        };
        let fig = svg_figure(
            ctx,
            "frequencies",
            &plot::line_svg(&plot, (780, 480))?,
            &format!(
                "Measured natural frequencies against the start and the fitted model's (relative RMS {} → {}).",
                fmt_num(fit.start_rms_rel),
                fmt_num(fit.rms_rel)
            ),
            data.clone(),
        )?;
        let tbl = table(
            "Natural frequencies",
            &["n", "m", "speed_rad_s", "f_measured_hz", "f_start_hz", "f_fitted_hz"],
            rows.iter()
                .map(|r| {
                    vec![
                        r.n.to_string(),
                        r.m.map_or(String::new(), |m| m.to_string()),
                        fmt_num(r.speed_rad_s),
                        fmt_num(r.f_measured_hz),
                        fmt_num(r.f_start_hz),
                        fmt_num(r.f_fitted_hz),
                    ]
                })
                .collect(),
            data,
        );
        let sections = vec![
            Section {
                id: "identify-frequencies".into(),
                title: "Measured vs model: natural frequencies per n".into(),
                blocks: vec![fig, tbl],
            },
            Section {
                id: "identify-correlation".into(),
                title: "Correlations of the fitted parameters".into(),
                blocks: vec![corr],
            },
        ];
        Ok((params, sections))
    })
}
