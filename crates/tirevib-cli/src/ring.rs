//! `tirevib ring …`

use super::common::{check_work, choice, parse_f64_list, parse_int_list, OutputArgs, TyreArgs, ROW_COST};
use crate::common::{emit, emit_rows, print_warnings, with_warnings};
use clap::{Args, Subcommand};
use tirevib::output::{render_rows, Format};
use tirevib::ring::{self, RingModel, RingSettings, ShapeSettings};
use tirevib::tyre::InputError;

/// Default preset of the ring commands.
pub const DEFAULT_PRESET: &str = "ring-wrangler";

#[derive(Debug, Subcommand)]
pub enum RingCommand {
    /// Natural frequencies: forward and backward waves, rotating and fixed frames.
    Modes(ModesArgs),
    /// Critical speeds per wave number: p̄ = 0 and the standing-wave speed.
    CriticalSpeeds(CriticalArgs),
    /// Standing-wave shape of Eq (39) at one time (CSV/JSON of φ, w, v).
    Shape(ShapeArgs),
}

#[derive(Debug, Args)]
pub struct ModesArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Speeds Ω [rad/s], comma-separated.
    #[arg(long, default_value = "0,50,100", allow_hyphen_values = true)]
    pub speeds: String,
    /// Wave numbers: a range `2..8` (inclusive) or a list `2,3,5`.
    #[arg(long, default_value = "2..8")]
    pub n: String,
    /// Which ring model.
    #[arg(long, value_parser = choice::<RingModel>(), default_value_t = RingModel::Both)]
    pub model: RingModel,
    /// Include the hoop tension ρha²Ω² of the spin (beyond the paper; same as
    /// `[ring] spin_tension = true` in the tyre file).
    #[arg(long)]
    pub spin_tension: bool,
    #[command(flatten)]
    pub output: OutputArgs,
}

#[derive(Debug, Args)]
pub struct CriticalArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Wave numbers (s ≥ 2).
    #[arg(long, default_value = "2..8")]
    pub n: String,
    /// Include the hoop tension ρha²Ω² of the spin (beyond the paper; same as
    /// `[ring] spin_tension = true` in the tyre file).
    #[arg(long)]
    pub spin_tension: bool,
    #[command(flatten)]
    pub output: OutputArgs,
}

#[derive(Debug, Args)]
pub struct ShapeArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Wave number s ≥ 1.
    #[arg(long, default_value_t = 2)]
    pub n: u32,
    /// Speed Ω [rad/s].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub speed: f64,
    /// Time t [s].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub time: f64,
    /// Number of angles from 0° to 360°.
    #[arg(long, default_value_t = 361)]
    pub points: usize,
    /// Include the hoop tension ρha²Ω² of the spin (beyond the paper; same as
    /// `[ring] spin_tension = true` in the tyre file).
    #[arg(long)]
    pub spin_tension: bool,
    /// Output format (default CSV); `uff55` writes the snapshot as a real mode on the circle
    /// (UFF datasets 2411 and 55), the angle 360° being node 1 again.
    #[arg(long, value_parser = choice::<Format>(), default_value_t = Format::Csv)]
    pub format: Format,
    /// Write to this file instead of standard output.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
}

/// The ring section of the tyre, with the spin tension switched on by `--spin-tension` (a
/// tyre file's `spin_tension = true` stays on without it).
fn ring_params(tyre: &tirevib::tyre::Tyre, spin_tension: bool) -> Result<ring::RingParams, InputError> {
    let p = *tyre.ring()?;
    Ok(if spin_tension { p.with_spin_tension(true) } else { p })
}

/// JSON extras of a ring result with `spin_tension: true` added when the tension is on (the
/// paper's form keeps its output unchanged).
fn with_spin_flag(p: &ring::RingParams, mut extra: serde_json::Value) -> serde_json::Value {
    if p.spin_tension {
        extra["spin_tension"] = serde_json::Value::Bool(true);
    }
    extra
}

/// The settings with `--n` parsed and checked (the library's range, named as the option).
fn with_n(settings: RingSettings, text: &str) -> Result<RingSettings, InputError> {
    settings.n(parse_int_list("--n", text)?).map_err(|e| e.for_field("--n"))
}

/// `ring shape --format uff55`: the snapshot on the circle of radius a (datasets 2411 and 55,
/// [`tirevib::output::uff55::ring_mode`]), a real mode at the standing-wave frequency p̄/2π.
fn shape_uff55(
    tyre: &str,
    params: &ring::RingParams,
    a: &ShapeArgs,
    pts: &[ring::ShapePoint],
) -> crate::Result<String> {
    use tirevib::output::uff55;
    tirevib::output::ensure_finite(pts)?;
    let f_hz = ring::inextensible::pbar(params, a.n, a.speed)? / (2.0 * std::f64::consts::PI);
    let node_speed = ring::inextensible::node_speed_ratio(a.n) * a.speed;
    let header = uff55::Mode55 {
        description: format!(
            "ring n = {}, standing wave (Eq 39), speed {} rad/s, t = {} s",
            a.n, a.speed, a.time
        ),
        source: format!(
            "tirevib ring shape, inextensible{}, tyre {tyre}",
            if params.spin_tension { ", spin tension" } else { "" }
        ),
        date: tirevib::output::uff::uff_date_now(),
        meaning: format!("real snapshot, space-fixed; X axial; nodes turn at {node_speed} rad/s"),
        mode_number: 1,
        f_hz,
    };
    Ok(uff55::mode_file(&header, &uff55::ring_mode(params.radius, pts)?)?)
}

pub fn run(cmd: &RingCommand) -> crate::Result<()> {
    match cmd {
        RingCommand::Modes(a) => {
            let tyre = a.tyre.load(DEFAULT_PRESET)?;
            let params = ring_params(&tyre, a.spin_tension)?;
            let settings = with_n(RingSettings::default(), &a.n)?
                .speeds_rad_s(&parse_f64_list("--speeds", &a.speeds)?)
                .map_err(|e| e.for_field("--speeds"))?
                .model(a.model);
            check_work(
                (settings.get_n().len() * settings.get_speeds_rad_s().len()) as f64 * (2.0 + 6.0 * ROW_COST),
                "2 root sets and up to 6 rows per wave number and speed",
                "--n or --speeds",
            )?;
            let res = ring::modes(&params, &settings)?;
            for u in &res.unstable {
                eprintln!("warning: {}", u.message);
            }
            let extra = with_spin_flag(
                &params,
                with_warnings(
                    tirevib::json_object! { "tyre": tyre.name, "unstable": res.unstable }?,
                    &res.warnings,
                )?,
            );
            emit(
                &render_rows(&res.modes, "modes", Some(extra), a.output.format)?,
                a.output.out.as_deref(),
            )?;
            print_warnings(&res.warnings);
            Ok(())
        }
        RingCommand::CriticalSpeeds(a) => {
            let tyre = a.tyre.load(DEFAULT_PRESET)?;
            let params = ring_params(&tyre, a.spin_tension)?;
            let (rows, warnings) = ring::critical_speeds_checked(&params, &with_n(RingSettings::default(), &a.n)?);
            if rows.iter().any(|r| r.note.is_some()) {
                eprintln!("note: critical speeds: {}", ring::NO_CRITICAL_SPEED);
            }
            let extra = with_spin_flag(
                &params,
                with_warnings(tirevib::json_object! { "tyre": tyre.name }?, &warnings)?,
            );
            emit_rows(
                &rows,
                "critical_speeds",
                Some(extra),
                a.output.format,
                a.output.out.as_deref(),
                || "only wave numbers s >= 2 have critical speeds (s = 1 is a rigid translation)".into(),
            )?;
            print_warnings(&warnings);
            Ok(())
        }
        RingCommand::Shape(a) => {
            let tyre = a.tyre.load(DEFAULT_PRESET)?;
            let settings = ShapeSettings::default()
                .n(a.n)
                .points(a.points)
                .map_err(|e| e.for_field("--points"))?
                .speed_rad_s(a.speed)
                .map_err(|e| e.for_field("--speed"))?
                .time_s(a.time)
                .map_err(|e| e.for_field("--time"))?;
            check_work(a.points as f64 * ROW_COST, "one row per point", "--points")?;
            let params = ring_params(&tyre, a.spin_tension)?;
            let pts = ring::shape(&params, &settings)?;
            if a.format == Format::Uff55 {
                return emit(&shape_uff55(&tyre.name, &params, a, &pts)?, a.out.as_deref());
            }
            emit(&render_rows(&pts, "shape", None, a.format)?, a.out.as_deref())
        }
    }
}
