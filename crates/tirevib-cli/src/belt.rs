//! `tirevib belt …`

use super::common::{check_work, choice, parse_f64_list, parse_int_list, OutputArgs, TyreArgs, ROW_COST};
use crate::common::{emit, emit_rows, print_warnings, with_warnings};
use crate::progress::Bar;
use clap::{Args, Subcommand};
use serde::Serialize;
use tirevib::belt::sweep::Probe;
use tirevib::belt::{self, BeltModel, BeltSettings, BeltTyre, Component};
use tirevib::grid::Grid;
use tirevib::output::{render_rows, Format};
use tirevib::progress::Progress;
use tirevib::tyre::InputError;
use tirevib::C64;

/// Default preset of the belt commands.
pub const DEFAULT_PRESET: &str = "wrangler-fig13";

/// Statement of the transform convention, added to every JSON result.
const CONVENTION: &str = "mobility = i*omega*g(n, l, omega), g the transform of Eq (25) without 1/(2 pi): the response at angle theta is (1/2 pi) sum_n mobility(n) exp(i n theta); e^{+i omega t}; m/s/N";

#[derive(Debug, Subcommand)]
pub enum BeltCommand {
    /// Closed-form estimates of the paper, each with its equation number.
    ClosedForm(super::belt_closed::ClosedFormArgs),
    /// Frequency–wavenumber map of the mobility iω ĝ(n, l, ω) [m/s/N].
    Map(MapArgs),
    /// Transfer mobility at angles θ (inverse DFT over n = −N..N) [m/s/N].
    Mobility(MobilityArgs),
    /// Resonance peaks of Fourier components: frequency, height, half-power loss factor.
    Peaks(PeaksArgs),
    /// Velocity impulse response in time at angles θ (inverse FFT of the mobility).
    Impulse(ImpulseArgs),
}

/// Options shared by the belt response commands.
#[derive(Debug, Args)]
pub struct ResponseArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Highest Fourier order N (maps: n = 0..N at rest, −N..N when rotating; sums: −N..N).
    /// Default 36; `belt mobility` without --nmax chooses N itself: 36 doubled until the
    /// truncation change is at most --nmax-tolerance (1 %) of the peak at every angle, at most
    /// N = --nmax-cap (576).
    #[arg(long)]
    pub nmax: Option<u32>,
    /// Highest frequency [Hz].
    #[arg(long, default_value_t = 1000.0)]
    pub fmax: f64,
    /// Frequency step [Hz]; the grid is df, 2 df, …, ≤ fmax.
    #[arg(long, default_value_t = 1.0)]
    pub df: f64,
    /// Rotation speed Ω [rad/s] (frequencies are then in the rotating frame).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub speed: f64,
    /// Direction of the point force.
    #[arg(long, value_parser = choice::<Component>(), default_value_t = Component::Radial)]
    pub force: Component,
    /// Direction of the response (default: the force direction).
    #[arg(long, value_parser = choice::<Component>())]
    pub response: Option<Component>,
    /// Axial position of the force [m from the belt centre].
    #[arg(long = "force-at", default_value_t = 0.0, allow_hyphen_values = true)]
    pub force_at: f64,
    /// Axial position of the response [m from the belt centre].
    #[arg(long = "response-at", default_value_t = 0.0, allow_hyphen_values = true)]
    pub response_at: f64,
    #[command(flatten)]
    pub output: OutputArgs,
}

#[derive(Debug, Args)]
pub struct MapArgs {
    #[command(flatten)]
    pub common: ResponseArgs,
}

#[derive(Debug, Args)]
pub struct MobilityArgs {
    #[command(flatten)]
    pub common: ResponseArgs,
    /// Angles θ between force and response [deg], comma-separated.
    #[arg(long, default_value = "0,45,90,180", allow_hyphen_values = true)]
    pub theta: String,
    /// The automatic choice of N (without --nmax) stops when truncating the sum at N/2 changes
    /// the mobility by at most this fraction of its peak at every angle, in [1e-6, 1]
    /// [default: 0.01]. Not with --nmax (a given N is not chosen).
    #[arg(long = "nmax-tolerance", value_name = "FRACTION", conflicts_with = "nmax")]
    pub nmax_tolerance: Option<f64>,
    /// The largest N the automatic choice (without --nmax) tries, in [36, 2000]
    /// [default: 576]; the result is marked not converged if the tolerance is still missed
    /// there. Not with --nmax.
    #[arg(long = "nmax-cap", value_name = "N", conflicts_with = "nmax")]
    pub nmax_cap: Option<u32>,
}

#[derive(Debug, Args)]
pub struct PeaksArgs {
    #[command(flatten)]
    pub common: ResponseArgs,
    /// Fourier orders: `0`, a list `0,1,2` or a range `0..4`.
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    pub n: String,
}

#[derive(Debug, Args)]
pub struct ImpulseArgs {
    #[command(flatten)]
    pub common: ResponseArgs,
    /// Angles θ between force and response [deg], comma-separated.
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    pub theta: String,
}

/// The library's names of the settings and the options that set them.
const OPTIONS: &[(&str, &str)] = &[
    ("nmax_tolerance", "--nmax-tolerance"),
    ("nmax_cap", "--nmax-cap"),
    ("nmax", "--nmax"),
    ("fmax_hz", "--fmax"),
    ("df_hz", "--df"),
    ("speed_rad_s", "--speed"),
    ("force_at_m", "--force-at"),
    ("response_at_m", "--response-at"),
    ("theta_deg", "--theta"),
];

struct Setup {
    tyre_name: String,
    tyre: BeltTyre,
    settings: BeltSettings,
    model: BeltModel,
    probe: Probe,
    f_hz: Vec<f64>,
}

/// The tyre and the checked settings of a response command (the library's checks, named as
/// the options; `theta` is the `--theta` list of mobility and impulse).
fn setup(a: &ResponseArgs, theta: Option<&str>) -> crate::Result<Setup> {
    let tyre = a.tyre.load(DEFAULT_PRESET)?;
    let belt_tyre = BeltTyre::from_tyre(&tyre)?;
    let named = |e: InputError| e.for_options(OPTIONS);
    let mut settings = a
        .nmax
        .map_or(Ok(BeltSettings::default()), |n| BeltSettings::default().nmax(n))
        .and_then(|s| s.fmax_hz(a.fmax))
        .and_then(|s| s.df_hz(a.df))
        .and_then(|s| s.speed_rad_s(a.speed))
        .map_err(named)?
        .force(a.force)
        .response(a.response)
        .force_at_m(a.force_at)
        .response_at_m(a.response_at);
    settings.check(&belt_tyre.belt).map_err(named)?;
    let model = belt_tyre.model(a.speed)?;
    if let Some(text) = theta {
        settings = settings.theta_deg(&parse_f64_list("--theta", text)?).map_err(named)?;
    }
    Ok(Setup {
        tyre_name: tyre.name.clone(),
        tyre: belt_tyre,
        probe: settings.probe(),
        f_hz: settings.frequencies_hz(),
        settings,
        model,
    })
}

/// A progress bar on stderr for long sweeps (≥ 20 000 solves), only when stderr is a terminal.
fn progress(solves: usize) -> Option<Bar> {
    if solves < 20_000 {
        return None;
    }
    Bar::on_terminal("{bar:40} {pos}/{len} frequencies {elapsed}/{duration}")
}

fn meta(s: &Setup, a: &ResponseArgs) -> Result<serde_json::Value, tirevib::output::OutputError> {
    tirevib::json_object! {
        "tyre": s.tyre_name,
        "force": s.probe.force,
        "response": s.probe.response,
        "force_at_m": s.probe.force_at,
        "response_at_m": s.probe.response_at,
        "speed_rad_s": a.speed,
        "sidewall_form": s.model.sidewall.form,
        "convention": CONVENTION,
    }
}

fn merge(mut base: serde_json::Value, extra: serde_json::Value) -> serde_json::Value {
    if let (Some(b), serde_json::Value::Object(e)) = (base.as_object_mut(), extra) {
        b.extend(e);
    }
    base
}

fn json_text(v: &serde_json::Value) -> crate::Result<String> {
    Ok(tirevib::output::pretty_json(v)?)
}

/// The JSON of `belt map`: the fields of [`meta`], the map and the warnings, serialised
/// directly (a 37 000-point map as a `serde_json::Value` cost a sixth of the command); the
/// fields in sorted order, as `serde_json::Map` writes every other JSON object. The warnings
/// stay a `serde_json::Value` (as in every other command), so that their fields are sorted too.
#[derive(Serialize)]
struct MapJson<'a> {
    convention: &'static str,
    f_hz: &'a [f64],
    force: Component,
    force_at_m: f64,
    mobility: &'a Grid<C64>,
    n: &'a [i64],
    response: Component,
    response_at_m: f64,
    sidewall_form: belt::SidewallForm,
    speed_rad_s: f64,
    tyre: &'a str,
    warnings: serde_json::Value,
}

#[derive(Serialize)]
struct MapRow {
    n: i64,
    f_hz: f64,
    mobility_re: f64,
    mobility_im: f64,
    mobility_abs: f64,
}

#[derive(Serialize)]
struct ThetaRow {
    theta_deg: f64,
    f_hz: f64,
    mobility_re: f64,
    mobility_im: f64,
    mobility_abs: f64,
}

#[derive(Serialize)]
struct ImpulseRow {
    theta_deg: f64,
    t_s: f64,
    velocity: f64,
}

fn run_map(a: &MapArgs) -> crate::Result<()> {
    let c = &a.common;
    let s = setup(c, None)?;
    let ns = belt::orders(&s.model, s.settings.get_nmax());
    check_work(
        (ns.len() * s.f_hz.len()) as f64 * (1.0 + ROW_COST),
        "one solve and one row per order and frequency",
        "--nmax, --fmax or raise --df",
    )?;
    let pb = progress(ns.len() * s.f_hz.len());
    let m = belt::map(&s.tyre, &s.settings, pb.as_ref().map(|b| b as &dyn Progress))?;
    drop(pb);
    let text = match c.output.format {
        Format::Json => tirevib::output::json_string(&MapJson {
            convention: CONVENTION,
            f_hz: &m.f_hz,
            force: s.probe.force,
            force_at_m: s.probe.force_at,
            mobility: &m.mobility,
            n: &m.n,
            response: s.probe.response,
            response_at_m: s.probe.response_at,
            sidewall_form: s.model.sidewall.form,
            speed_rad_s: c.speed,
            tyre: &s.tyre_name,
            warnings: tirevib::output::value("warnings", &m.warnings)?,
        })?,
        f => {
            let rows = flatten(&m.n, &m.f_hz, &m.mobility, |n, f_hz, y| MapRow {
                n,
                f_hz,
                mobility_re: y.re,
                mobility_im: y.im,
                mobility_abs: y.norm(),
            });
            render_rows(&rows, "map", None, f)?
        }
    };
    emit(&text, c.output.out.as_deref())?;
    print_warnings(&m.warnings);
    Ok(())
}

/// Rows of a (key × frequency) table of complex values, key-major, for CSV and table output.
fn flatten<K: Copy, R>(keys: &[K], f_hz: &[f64], values: &Grid<C64>, row: impl Fn(K, f64, C64) -> R) -> Vec<R> {
    keys.iter()
        .zip(values.rows())
        .flat_map(|(&k, vals)| f_hz.iter().zip(vals).map(move |(&f, &y)| (k, f, y)))
        .map(|(k, f, y)| row(k, f, y))
        .collect()
}

/// The set-up, the angles θ [deg] of `--theta` and the mobility synthesised at them (with a
/// progress bar on a terminal): the common part of `belt mobility` and `belt impulse`.
///
/// With `auto` = Some((tolerance, cap)) and no `--nmax`, N is chosen by the library
/// ([`BeltSettings::auto_nmax`]); the work check then counts the cap's N: doubling keeps the
/// solved orders, so the cap bounds the solves.
fn theta_sweep(
    c: &ResponseArgs,
    theta: &str,
    auto: Option<(f64, u32)>,
) -> crate::Result<(Setup, Vec<f64>, belt::ThetaMobility)> {
    let mut s = setup(c, Some(theta))?;
    if let (Some((tolerance, cap)), None) = (auto, c.nmax) {
        s.settings = s
            .settings
            .auto_nmax(tolerance, cap)
            .map_err(|e| e.for_options(OPTIONS))?;
        s.settings.check(&s.tyre.belt).map_err(|e| e.for_options(OPTIONS))?;
    }
    let th = s.settings.get_theta_deg().to_vec();
    let (nmax, unit) = match s.settings.get_auto_nmax() {
        Some(a) => (
            a.cap,
            "cap + 1 solves per frequency (N chosen automatically up to the cap) plus 10 per output row",
        ),
        None => (
            s.settings.get_nmax(),
            "nmax + 1 solves per frequency plus 10 per output row",
        ),
    };
    check_work(
        ((nmax as usize + 1) + th.len() * 10) as f64 * s.f_hz.len() as f64,
        unit,
        "--nmax (give it to fix N), --theta, --fmax or raise --df",
    )?;
    let solves = (nmax as usize + 1) * s.f_hz.len();
    let pb = progress(solves);
    let r = belt::mobility(&s.tyre, &s.settings, pb.as_ref().map(|b| b as &dyn Progress))?;
    drop(pb);
    Ok((s, th, r))
}

fn run_mobility(a: &MobilityArgs) -> crate::Result<()> {
    let c = &a.common;
    let auto = (
        a.nmax_tolerance.unwrap_or(belt::AUTO_NMAX_TOLERANCE),
        a.nmax_cap.unwrap_or(belt::AUTO_NMAX_CAP),
    );
    let (s, th, r) = theta_sweep(c, &a.theta, Some(auto))?;
    let change = &r.truncation_change;
    let nmax = r.nmax;
    if let Some(note) = r.nmax_selection.note(nmax) {
        eprintln!("note: {}", option_names(&note));
    }
    for (t, ch) in th.iter().zip(change) {
        if *ch > 0.05 {
            eprintln!(
                "note: theta = {t} deg: truncating the sum at N = {} instead of {} changes the mobility by up to {:.1} % of its peak; raise --nmax to check convergence",
                nmax / 2,
                nmax,
                100.0 * ch
            );
        }
    }
    if c.output.format == Format::Uff58 {
        emit(&mobility_uff58(&s, &th, &r.mobility)?, c.output.out.as_deref())?;
        print_warnings(&r.warnings);
        return Ok(());
    }
    let text = match c.output.format {
        Format::Json => json_text(&with_warnings(
            merge(
                merge(meta(&s, c)?, nmax_selection(&r.nmax_selection)?),
                tirevib::json_object! {
                    "f_hz": s.f_hz,
                    "theta_deg": th,
                    "mobility": r.mobility,
                    "nmax": nmax,
                    "truncation": tirevib::json_object! {
                        "compared_nmax": nmax / 2,
                        "max_relative_change": change,
                        "meaning": "max over f of |Y_N - Y_{N/2}| / max over f of |Y_N|, per theta",
                    }?,
                }?,
            ),
            &r.warnings,
        )?)?,
        f => {
            let rows = flatten(&th, &s.f_hz, &r.mobility, |theta_deg, f_hz, y| ThetaRow {
                theta_deg,
                f_hz,
                mobility_re: y.re,
                mobility_im: y.im,
                mobility_abs: y.norm(),
            });
            render_rows(&rows, "mobility", None, f)?
        }
    };
    emit(&text, c.output.out.as_deref())?;
    print_warnings(&r.warnings);
    Ok(())
}

/// A library text with its settings' names (whole words such as `nmax_cap`) as the options
/// that set them (`--nmax-cap`).
fn option_names(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut word = String::new();
    let flush = |word: &mut String, out: &mut String| {
        let w = std::mem::take(word);
        out.push_str(
            OPTIONS
                .iter()
                .find(|(lib, _)| *lib == w)
                .map_or(w.as_str(), |(_, opt)| opt),
        );
    };
    for c in text.chars() {
        if c.is_ascii_alphanumeric() || c == '_' {
            word.push(c);
        } else {
            flush(&mut word, &mut out);
            out.push(c);
        }
    }
    flush(&mut word, &mut out);
    out
}

/// The JSON fields of how N was chosen: `nmax_selection: "given"`, or `"auto"` with
/// `nmax_tolerance`, `nmax_cap`, `nmax_converged` and `nmax_tried` ([[N, largest truncation
/// change over θ], …]).
fn nmax_selection(sel: &belt::NmaxSelection) -> Result<serde_json::Value, tirevib::output::OutputError> {
    match sel {
        belt::NmaxSelection::Given => tirevib::json_object! { "nmax_selection": "given" },
        belt::NmaxSelection::Auto {
            tolerance,
            cap,
            converged,
            tried,
        } => tirevib::json_object! {
            "nmax_selection": "auto",
            "nmax_tolerance": tolerance,
            "nmax_cap": cap,
            "nmax_converged": converged,
            "nmax_tried": tried,
        },
    }
}

/// The file of `--format uff58`: the geometry and one dataset 58 per angle
/// (`output::uff::belt_mobility_file`).
fn mobility_uff58(s: &Setup, theta_deg: &[f64], mobility: &Grid<C64>) -> crate::Result<String> {
    let rows: Vec<&[C64]> = mobility.rows().collect();
    Ok(tirevib::output::uff::belt_mobility_file(
        s.tyre.belt.radius,
        &s.probe,
        theta_deg,
        &s.f_hz,
        &rows,
        &tirevib::output::uff::uff_date_now(),
    )?)
}

fn run_peaks(a: &PeaksArgs) -> crate::Result<()> {
    let c = &a.common;
    let mut s = setup(c, None)?;
    s.settings = s
        .settings
        .n(&parse_int_list("--n", &a.n)?)
        .map_err(|e| e.for_field("--n"))?;
    let ns = s.settings.get_n();
    check_work(
        (ns.len() * s.f_hz.len()) as f64,
        "one solve per order and frequency",
        "--n, --fmax or raise --df",
    )?;
    // A failure inside the refinement is NaN in a row, refused by the output check.
    let (rows, warnings) = belt::peaks_checked(&s.tyre, &s.settings)?;
    let extra = with_warnings(
        merge(meta(&s, c)?, tirevib::json_object! { "f_hz_grid_step": c.df }?),
        &warnings,
    )?;
    emit_rows(
        &rows,
        "peaks",
        Some(extra),
        c.output.format,
        c.output.out.as_deref(),
        || "no resonance peak on the frequency grid (a peak needs a local maximum between df and fmax)".into(),
    )?;
    print_warnings(&warnings);
    Ok(())
}

fn run_impulse(a: &ImpulseArgs) -> crate::Result<()> {
    let c = &a.common;
    let (s, th, r) = theta_sweep(c, &a.theta, None)?;
    let imp = belt::impulse_of(&r, c.df);
    let (t_s, vel) = (imp.t_s, imp.velocity);
    let text = match c.output.format {
        Format::Json => json_text(&with_warnings(
            merge(
                meta(&s, c)?,
                tirevib::json_object! {
                    "t_s": t_s,
                    "theta_deg": th,
                    "velocity": vel,
                    "nmax": r.nmax,
                    "units": "m/s per N s (velocity response to a unit impulse)",
                }?,
            ),
            &r.warnings,
        )?)?,
        f => {
            let rows: Vec<ImpulseRow> = th
                .iter()
                .zip(vel.rows())
                .flat_map(|(&theta, v)| {
                    t_s.iter().zip(v).map(move |(&t, &x)| ImpulseRow {
                        theta_deg: theta,
                        t_s: t,
                        velocity: x,
                    })
                })
                .collect();
            render_rows(&rows, "impulse", None, f)?
        }
    };
    emit(&text, c.output.out.as_deref())?;
    print_warnings(&r.warnings);
    Ok(())
}

pub fn run(cmd: &BeltCommand) -> crate::Result<()> {
    match cmd {
        BeltCommand::ClosedForm(a) => super::belt_closed::run(a),
        BeltCommand::Map(a) => run_map(a),
        BeltCommand::Mobility(a) => run_mobility(a),
        BeltCommand::Peaks(a) => run_peaks(a),
        BeltCommand::Impulse(a) => run_impulse(a),
    }
}
