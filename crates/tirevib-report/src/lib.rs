//! `tirevib report`: an HTML report with figures, and the CSV/JSON (and UFF58) files behind
//! every figure and table.
//!
//! * [`plot`] — the figures (plotters): line plots, Campbell diagrams, Bode plots, colour maps
//!   (PNG with a colour bar), polar deformed-ring views.
//! * [`html`] — the self-contained page (inline CSS, no script, no external URL).
//! * [`sections`] — one file per model; each turns a tyre's section into tables and figures.
//!   Adding a model to the report is one line in [`SECTIONS`].
//! * [`identify`] — the page of `tirevib identify … --report DIR` (measured against fitted).
//!
//! The runner ([`run`]) builds every (tyre, model) section in parallel, each writing its files
//! atomically under `DIR/<tyre>/`, then writes `DIR/index.html`. A progress bar is drawn on
//! stderr only when stderr is a terminal.

pub mod bitmap_text;
pub mod font;
pub mod html;
pub mod identify;
pub mod plot;
pub mod sections;

use rayon::prelude::*;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};
use thiserror::Error;
use tirevib::diagnostics::Warning;
use tirevib::output::write::StagedFolder;
use tirevib::output::{render_rows, uff, Format};
use tirevib::progress::Progress;
use tirevib::tyre::Tyre;

/// Failures of the report: a model computation, writing a file, or drawing a figure.
#[derive(Debug, Error)]
pub enum Error {
    /// A model computation or writing a result failed.
    #[error(transparent)]
    Model(#[from] tirevib::Error),
    /// plotters failed to draw a figure.
    #[error("figure '{figure}': {message}")]
    Plot { figure: String, message: String },
    /// The output folder holds something other than a previous report.
    #[error("report: {} exists and is not a tirevib report ({why}); choose another {option}, or empty or remove it", path.display())]
    NotAReport {
        path: PathBuf,
        why: String,
        /// The option that named the folder (`--out`, `--report`).
        option: &'static str,
    },
    /// A tyre has no section the report knows how to show.
    #[error("{origin} has no model section the report can show (known: {known})")]
    NothingToReport { origin: String, known: String },
}

/// Model errors convert through [`tirevib::Error`], so `?` works on every model call.
macro_rules! via_model_error {
    ($($t:ty),+) => {$(
        impl From<$t> for Error {
            fn from(e: $t) -> Self {
                Error::Model(e.into())
            }
        }
    )+};
}
via_model_error!(
    tirevib::tyre::InputError,
    tirevib::NumericsError,
    tirevib::ring::RingError,
    tirevib::shell::ShellError,
    tirevib::belt::BeltError,
    tirevib::rolling::RollingError,
    tirevib::output::uff::UffError,
    tirevib::output::OutputError,
    tirevib::fe_reference::FeError
);

/// Shorthand for results of the report.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// The default report: the paper presets, those that exist in this build.
pub const DEFAULT_PRESETS: &[&str] = &["ring-wrangler", "shell-example", "wrangler-fig13", "input-i"];

/// A model section: its name (the tyre-file section that enables it) and its builder, which
/// returns `None` when the tyre lacks that section.
pub struct SectionKind {
    pub model: &'static str,
    pub build: fn(&Tyre, &mut Ctx) -> crate::Result<Option<Built>>,
}

/// Every model the report can show, in page order.
pub const SECTIONS: &[SectionKind] = &[
    SectionKind {
        model: "ring",
        build: sections::ring::build,
    },
    SectionKind {
        model: "shell",
        build: sections::shell::build,
    },
    SectionKind {
        model: "belt",
        build: sections::belt::build,
    },
    SectionKind {
        model: "rolling",
        build: sections::rolling::build,
    },
];

/// One row of a tyre's inputs table.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct InputRow {
    /// `section.key` as in the tyre file (derived quantities are marked "derived").
    pub key: String,
    pub symbol: String,
    pub value: f64,
    pub unit: String,
    /// Where it enters the model (paper equation numbers).
    pub enters: String,
}

impl InputRow {
    pub fn new(key: &str, symbol: &str, value: f64, unit: &str, enters: &str) -> Self {
        InputRow {
            key: key.into(),
            symbol: symbol.into(),
            value,
            unit: unit.into(),
            enters: enters.into(),
        }
    }
}

/// A built model section: its part of the page and its rows of the inputs table.
pub struct Built {
    pub section: html::Section,
    pub inputs: Vec<InputRow>,
}

/// Where a section writes its files: `dir/…` in the report's staging folder; keeps the list of
/// files written.
pub struct Ctx<'a> {
    staging: &'a StagedFolder,
    dir: String,
    files: Vec<String>,
    warnings: Vec<Raised>,
}

/// A warning recorded by a section: the quantity (data-file stem), the equivalent command and
/// the warning.
type Raised = (String, String, Warning);

impl<'a> Ctx<'a> {
    /// A context writing under `dir/` of the staging folder.
    pub fn new(staging: &'a StagedFolder, dir: &str) -> Self {
        Ctx {
            staging,
            dir: dir.to_string(),
            files: Vec::new(),
            warnings: Vec::new(),
        }
    }

    /// Record the numerical-health warnings of a result shown in the section (README
    /// "Numerical health"); `quantity` names the result (the stem of its data file, e.g.
    /// `ring_critical_speeds`), `command` the `tirevib` command that computes it and reports
    /// the same warnings when given the tyre (`--preset NAME` or `--tire FILE`). The report
    /// lists them all, each once, at the top of the page and in `warnings.json`.
    pub fn warn(&mut self, quantity: &str, command: String, warnings: &[Warning]) {
        for w in warnings {
            let entry = (quantity.to_string(), command.clone(), w.clone());
            if !self.warnings.contains(&entry) {
                self.warnings.push(entry);
            }
        }
    }

    /// The warnings recorded so far, each with its quantity and command.
    pub fn warnings(&self) -> &[(String, String, Warning)] {
        &self.warnings
    }

    /// The tyre's directory name (used as a prefix for anchors).
    pub fn dir(&self) -> &str {
        &self.dir
    }

    /// Write `bytes` to `dir/name` in the staging folder (synced before the folder is renamed
    /// into place, [`StagedFolder::commit`]); returns the path relative to the report root.
    pub fn write(&mut self, name: &str, bytes: &[u8]) -> crate::Result<String> {
        let rel = format!("{}/{}", self.dir, name);
        self.staging.write(&rel, bytes)?;
        self.files.push(rel.clone());
        Ok(rel)
    }

    /// Write rows as `name.csv` and `name.json` (`{key: [...], extra…}`); returns the links.
    pub fn data<T: Serialize>(
        &mut self,
        name: &str,
        key: &str,
        rows: &[T],
        extra: Option<serde_json::Value>,
    ) -> crate::Result<Vec<(String, String)>> {
        let csv = render_rows(rows, key, None, Format::Csv)?;
        let json = render_rows(rows, key, extra, Format::Json)?;
        Ok(vec![
            ("CSV".into(), self.write(&format!("{name}.csv"), csv.as_bytes())?),
            ("JSON".into(), self.write(&format!("{name}.json"), json.as_bytes())?),
        ])
    }

    /// Write a grid `z[j][i]` over `xs` (columns) × `ys` (rows) as `name.csv` (first row: the x
    /// values, first column: the y values) and `name.json` (`{x, y, z, names…}`).
    pub fn grid(
        &mut self,
        name: &str,
        names: [&str; 3],
        xs: &[f64],
        ys: &[f64],
        z: &[f64],
    ) -> crate::Result<Vec<(String, String)>> {
        let rows: Vec<&[f64]> = z.chunks(xs.len().max(1)).collect();
        let json = GridJson {
            x: xs,
            x_name: names[0],
            y: ys,
            y_name: names[1],
            z: &rows,
            z_name: names[2],
        };
        tirevib::output::ensure_finite(&json)?;
        // Formatted in place (writing to a String cannot fail).
        use std::fmt::Write as _;
        let mut csv = format!("{} \\ {}", names[1], names[0]);
        for x in xs {
            let _ = write!(csv, ",{x}");
        }
        csv.push('\n');
        for (y, r) in ys.iter().zip(&rows) {
            let _ = write!(csv, "{y}");
            for v in r.iter() {
                let _ = write!(csv, ",{v}");
            }
            csv.push('\n');
        }
        let text = serde_json::to_string(&json).map_err(tirevib::output::OutputError::from)? + "\n";
        Ok(vec![
            ("CSV".into(), self.write(&format!("{name}.csv"), csv.as_bytes())?),
            ("JSON".into(), self.write(&format!("{name}.json"), text.as_bytes())?),
        ])
    }

    /// Write the FRFs of a point force (direction `force.0` at the axial position `force.1`,
    /// θ = 0) on a belt of radius `belt_radius_m` as `name.csv`/`name.json` (one row per curve
    /// and frequency) and `name.uff`: the geometry and one dataset 58 per curve, in the
    /// convention of `tirevib belt mobility --format uff58`
    /// ([`tirevib::output::uff::belt_frf_file`]); returns the links.
    pub fn frf(
        &mut self,
        name: &str,
        tyre: &str,
        belt_radius_m: f64,
        force: (tirevib::belt::Component, f64),
        curves: &[FrfCurve],
    ) -> crate::Result<Vec<(String, String)>> {
        let mut rows = Vec::new();
        let mut frfs = Vec::new();
        for c in curves {
            rows.extend(c.frequencies_hz.iter().zip(&c.values).map(|(&f, v)| FrfRow {
                curve: c.label.clone(),
                f_hz: f,
                re: v.re,
                im: v.im,
                magnitude: v.norm(),
                phase_deg: v.arg().to_degrees(),
            }));
            frfs.push(uff::BeltFrf {
                description: c.label.clone(),
                theta_deg: c.theta_deg,
                response_at_m: c.response_at_m,
                response: c.response,
                ordinate: c.ordinate,
                frequencies_hz: &c.frequencies_hz,
                values: &c.values,
            });
        }
        let text = uff::belt_frf_file(belt_radius_m, force.0, force.1, &frfs, tyre, &uff::uff_date_now())?;
        let mut links = self.data(name, "frf", &rows, Some(tirevib::json_object! { "tyre": tyre }?))?;
        links.push(("UFF58".into(), self.write(&format!("{name}.uff"), text.as_bytes())?));
        Ok(links)
    }

    /// Files written so far (relative to the report root).
    pub fn files(&self) -> &[String] {
        &self.files
    }
}

/// The JSON of [`Ctx::grid`], serialised directly (not through a `serde_json::Value`): the
/// fields in the sorted order of a `serde_json::Map`, so the text is that of the object.
#[derive(Serialize)]
struct GridJson<'a> {
    x: &'a [f64],
    x_name: &'a str,
    y: &'a [f64],
    y_name: &'a str,
    z: &'a [&'a [f64]],
    z_name: &'a str,
}

/// A finished job: tyre index, its section (if the tyre has that model), files written, and
/// the warnings of its results.
type JobOutput = (usize, Option<Built>, Vec<String>, Vec<Raised>);

/// A numerical-health warning of one report section: the tyre, the model, the quantity and
/// the warning.
#[derive(Debug, Clone, PartialEq)]
pub struct SectionWarning {
    /// The tyre's name.
    pub tyre: String,
    /// The model section (`ring`, `shell`, `belt`, `rolling`).
    pub model: &'static str,
    /// The result it is about: the stem of its data file (`ring_critical_speeds`, …).
    pub quantity: String,
    /// The `tirevib` command that computes that result and reports the warning, without the
    /// tyre (add `--preset NAME` or `--tire FILE`).
    pub command: String,
    /// The warning.
    pub warning: Warning,
}

/// File of the report's warnings, in the report folder (README "The report").
pub const WARNINGS_FILE: &str = "warnings.json";

/// One entry of [`WARNINGS_FILE`]: a [`SectionWarning`] flattened.
#[derive(Debug, Serialize)]
struct WarningEntry<'a> {
    tyre: &'a str,
    section: &'a str,
    quantity: &'a str,
    command: &'a str,
    #[serde(flatten)]
    warning: &'a Warning,
}

/// `{"warnings": [{tyre, section, quantity, command, kind, message, n?, speed_rad_s?, f_hz?,
/// value, limit}, …]}`, an empty list when there are none.
fn warnings_json(warnings: &[SectionWarning]) -> crate::Result<String> {
    let entries: Vec<WarningEntry> = warnings
        .iter()
        .map(|w| WarningEntry {
            tyre: &w.tyre,
            section: w.model,
            quantity: &w.quantity,
            command: &w.command,
            warning: &w.warning,
        })
        .collect();
    Ok(tirevib::output::pretty_json(
        &tirevib::json_object! { "warnings": entries }?,
    )?)
}

/// One FRF curve for [`Ctx::frf`]: the response point on the belt, its direction and the
/// values.
#[derive(Debug, Clone, PartialEq)]
pub struct FrfCurve {
    pub label: String,
    /// Angle θ of the response point from the force \[deg\].
    pub theta_deg: f64,
    /// Axial position l of the response point \[m\].
    pub response_at_m: f64,
    /// Direction of the response.
    pub response: tirevib::belt::Component,
    pub ordinate: uff::Ordinate,
    /// Evenly spaced, with start and step of at most 6 significant digits (UFF58's E13.5).
    pub frequencies_hz: Vec<f64>,
    pub values: Vec<tirevib::C64>,
}

/// One row of an FRF's CSV/JSON.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FrfRow {
    pub curve: String,
    pub f_hz: f64,
    pub re: f64,
    pub im: f64,
    pub magnitude: f64,
    pub phase_deg: f64,
}

/// What `run` did.
#[derive(Debug, Clone)]
pub struct Summary {
    pub index: PathBuf,
    /// Every file written, relative to the output directory (index.html last).
    pub files: Vec<String>,
    pub tyres: usize,
    pub sections: usize,
    pub elapsed: Duration,
    /// The numerical-health warnings of every section, one per result that raised it (the
    /// entries of `warnings.json`).
    pub warnings: Vec<SectionWarning>,
}

impl Summary {
    /// The lines of the page's "Numerical health" list, `TYRE / MODEL: message`: one per
    /// distinct warning of a section (a warning two of its results raise, such as a root of
    /// the rolling tyre at rest in its table and its Campbell diagram, is one line). The
    /// command line prints each as a `warning:` line.
    pub fn health_lines(&self) -> Vec<String> {
        health_lines(&self.warnings)
    }
}

fn health_lines(warnings: &[SectionWarning]) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for w in warnings {
        let line = format!("{} / {}: {}", w.tyre, w.model, w.warning.message);
        if !lines.contains(&line) {
            lines.push(line);
        }
    }
    lines
}

/// A directory name from a preset name or file stem: `[a-z0-9-_]`, never empty.
pub fn slug(text: &str) -> String {
    let s: String = text
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect();
    let s = s.trim_matches('-').to_string();
    if s.is_empty() {
        "tyre".into()
    } else {
        s
    }
}

/// Whether `dir` may be replaced by a new report: absent, an empty folder, or a folder whose
/// `index.html` was written by tirevib. Anything else is refused, so that `--out ~` never
/// deletes a user's files.
fn check_replaceable(dir: &Path, option: &'static str) -> crate::Result<()> {
    let not = |why: &str| Error::NotAReport {
        path: dir.to_path_buf(),
        why: why.into(),
        option,
    };
    let meta = match std::fs::metadata(dir) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(source) => {
            return Err(tirevib::Error::Io {
                action: "cannot read",
                path: dir.to_path_buf(),
                source,
            }
            .into())
        }
    };
    if !meta.is_dir() {
        return Err(not("it is not a folder"));
    }
    let empty = std::fs::read_dir(dir).map(|mut d| d.next().is_none()).unwrap_or(false);
    if empty {
        return Ok(());
    }
    match std::fs::read_to_string(dir.join("index.html")) {
        Ok(t) if t.contains(GENERATOR_MARK) => Ok(()),
        _ => Err(not("it is not empty and has no index.html written by tirevib")),
    }
}

/// Whether a report may be written to `out` (symlinks followed): refuses a file, a folder
/// that is neither empty nor a previous tirevib report, and a path that cannot be read. A
/// command that computes for long before it writes its report calls this first; `option`
/// names the folder's option in the error.
pub fn check_out(out: &Path, option: &'static str) -> crate::Result<()> {
    let target = tirevib::output::write::resolve_links(out).map_err(|source| tirevib::Error::Io {
        action: "cannot resolve",
        path: out.to_path_buf(),
        source,
    })?;
    check_replaceable(&target, option)
}

/// Text of every report's footer, by which a previous report is recognised.
const GENERATOR_MARK: &str = "Generated by tirevib";

/// Build the report for `tyres` (each with its directory slug) into `out`. `progress`, if
/// given, is told the number of sections and advanced as each is built.
///
/// The report is built in a hidden temporary folder next to `out` (`.NAME.tmp-PID`, removed
/// on failure or on SIGINT/SIGTERM by the command line's handler) and renamed into place when
/// complete, so `out` is at every moment absent, the previous report or the whole new one. An
/// existing `out` is replaced only if it is empty or a previous tirevib report. A symlink
/// `out` is followed.
/// What the report shows besides the tyres' model sections.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Options {
    /// Append the part "Beyond the papers: against finite elements" (the ring with and
    /// without the spin tension, the shell in both theories, against the CalculiX fixtures of
    /// `tirevib::fe_reference`), written under `fe/`.
    pub fe_comparison: bool,
}

/// [`run_with`] with the default [`Options`]: the tyres' model sections only.
pub fn run(tyres: &[(Tyre, String)], out: &Path, progress: Option<&dyn Progress>) -> crate::Result<Summary> {
    run_with(tyres, out, progress, Options::default())
}

/// Build the report of `tyres` in the folder `out` (replaced atomically: a finished report
/// or none), with the parts `options` asks for.
pub fn run_with(
    tyres: &[(Tyre, String)],
    out: &Path,
    progress: Option<&dyn Progress>,
    options: Options,
) -> crate::Result<Summary> {
    let start = Instant::now();
    let mut summary = staged(out, "--out", |staging| build(tyres, staging, progress, options))?;
    summary.index = out.join("index.html");
    summary.elapsed = start.elapsed();
    Ok(summary)
}

/// Build a report folder with `build` in a hidden temporary folder next to `out` and rename
/// it into place (see [`run_with`]); `out` may be replaced only if it is empty or a previous
/// tirevib report (else the error names `option`).
fn staged<T>(
    out: &Path,
    option: &'static str,
    build: impl FnOnce(&StagedFolder) -> crate::Result<T>,
) -> crate::Result<T> {
    use tirevib::output::write::{parent_dir, resolve_links};
    let io_err = |action: &'static str| {
        move |source| tirevib::Error::Io {
            action,
            path: out.to_path_buf(),
            source,
        }
    };
    let target = resolve_links(out).map_err(io_err("cannot resolve"))?;
    check_replaceable(&target, option)?;
    std::fs::create_dir_all(parent_dir(&target)).map_err(io_err("cannot create the folder of"))?;
    let staging = StagedFolder::create(&target).map_err(io_err("cannot create a temporary folder for"))?;
    let built = build(&staging)?;
    staging.commit(&target)?;
    Ok(built)
}

fn build(
    tyres: &[(Tyre, String)],
    staging: &StagedFolder,
    progress: Option<&dyn Progress>,
    options: Options,
) -> crate::Result<Summary> {
    let start = Instant::now();
    plot::register_font();
    // Unique directory names (not that of the FE part when it is shown).
    let mut dirs: Vec<String> = Vec::new();
    let reserved = |d: &String| options.fe_comparison && d == sections::fe::DIR;
    for (_, s) in tyres {
        let mut d = slug(s);
        let mut k = 2;
        while dirs.contains(&d) || reserved(&d) {
            d = format!("{}-{k}", slug(s));
            k += 1;
        }
        dirs.push(d);
    }
    let jobs: Vec<(usize, &SectionKind)> = (0..tyres.len())
        .flat_map(|t| SECTIONS.iter().map(move |k| (t, k)))
        .collect();
    if let Some(p) = progress {
        p.start(jobs.len());
    }
    // The sections and the FE part are independent: all run at once.
    let (built, fe) = rayon::join(
        || -> Vec<crate::Result<JobOutput>> {
            jobs.par_iter()
                .map(|&(t, kind)| {
                    let mut ctx = Ctx::new(staging, &dirs[t]);
                    let b = (kind.build)(&tyres[t].0, &mut ctx)?;
                    if let Some(p) = progress {
                        p.advance(1);
                    }
                    Ok((t, b, ctx.files, ctx.warnings))
                })
                .collect()
        },
        || -> Option<crate::Result<(html::Section, Vec<String>)>> {
            options.fe_comparison.then(|| {
                let mut ctx = Ctx::new(staging, sections::fe::DIR);
                Ok((sections::fe::build(&mut ctx)?, ctx.files))
            })
        },
    );
    let mut parts: Vec<html::TyrePart> = Vec::new();
    let mut files: Vec<String> = Vec::new();
    let mut per_tyre: Vec<(Vec<html::Section>, Vec<InputRow>)> = (0..tyres.len()).map(|_| Default::default()).collect();
    let mut warnings: Vec<SectionWarning> = Vec::new();
    for (r, &(_, kind)) in built.into_iter().zip(&jobs) {
        let (t, b, f, w) = r?;
        files.extend(f);
        warnings.extend(w.into_iter().map(|(quantity, command, warning)| SectionWarning {
            tyre: tyres[t].0.name.clone(),
            model: kind.model,
            quantity,
            command,
            warning,
        }));
        if let Some(b) = b {
            per_tyre[t].0.push(b.section);
            per_tyre[t].1.extend(b.inputs);
        }
    }
    let mut n_sections = 0;
    for (t, ((tyre, _), (secs, inputs))) in tyres.iter().zip(per_tyre).enumerate() {
        if secs.is_empty() {
            return Err(Error::NothingToReport {
                origin: tyre.origin.clone(),
                known: SECTIONS.iter().map(|k| k.model).collect::<Vec<_>>().join(", "),
            });
        }
        n_sections += secs.len();
        let mut ctx = Ctx::new(staging, &dirs[t]);
        let data = ctx.data(
            "inputs",
            "inputs",
            &inputs,
            Some(tirevib::json_object! { "tyre": tyre.name }?),
        )?;
        files.extend(ctx.files);
        parts.push(html::TyrePart {
            id: dirs[t].clone(),
            name: tyre.name.clone(),
            origin: tyre.origin.clone(),
            description: tyre.description.clone(),
            inputs: inputs_table(&inputs, data),
            sections: secs,
        });
    }
    let mut extra = Vec::new();
    if let Some(fe) = fe {
        let (section, fe_files) = fe?;
        extra.push(section);
        files.extend(fe_files);
        n_sections += 1;
    }
    let elapsed = start.elapsed();
    let footer = format!(
        "{GENERATOR_MARK} {} in {:.2} s. Every figure and table links to the CSV/JSON with its numbers. Units: SI; frequencies in Hz, speeds in rad/s.",
        env!("CARGO_PKG_VERSION"),
        elapsed.as_secs_f64()
    );
    let health = health_lines(&warnings);
    let page = html::page(&parts, &extra, &health, &footer);
    staging.write(WARNINGS_FILE, warnings_json(&warnings)?.as_bytes())?;
    files.push(WARNINGS_FILE.into());
    let index = staging.path().join("index.html");
    staging.write("index.html", page.as_bytes())?;
    files.push("index.html".into());
    Ok(Summary {
        index,
        files,
        tyres: tyres.len(),
        sections: n_sections,
        elapsed: start.elapsed(),
        warnings,
    })
}

fn inputs_table(rows: &[InputRow], data: Vec<(String, String)>) -> html::Table {
    html::Table {
        caption: "Inputs".into(),
        header: ["key", "symbol", "value", "unit", "enters (paper equations)"]
            .map(String::from)
            .to_vec(),
        rows: rows
            .iter()
            .map(|r| {
                vec![
                    r.key.clone(),
                    r.symbol.clone(),
                    fmt_num(r.value),
                    r.unit.clone(),
                    r.enters.clone(),
                ]
            })
            .collect(),
        data,
    }
}

/// A number for a table cell: 6 significant digits, exponent form when very large or small.
pub fn fmt_num(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 {
        "0".into()
    } else if !(1e-3..1e6).contains(&a) {
        format!("{v:.5e}")
    } else {
        let digits = (5 - a.log10().floor() as i32).max(0) as usize;
        let t = format!("{v:.digits$}");
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slugs_and_numbers() {
        assert_eq!(slug("Ring Wrangler.toml"), "ring-wrangler-toml");
        assert_eq!(slug("///"), "tyre");
        assert_eq!(fmt_num(12.3456789), "12.3457");
        assert_eq!(fmt_num(0.000012), "1.20000e-5");
        assert_eq!(fmt_num(2.2e5), "220000");
        assert_eq!(fmt_num(2.0e9), "2.00000e9");
        assert_eq!(fmt_num(0.0), "0");
    }
}
