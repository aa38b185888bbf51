//! `tirevib rolling …`

use super::common::{check_work, choice, parse_f64_list, parse_range, read_file, OutputArgs, TyreArgs, ROW_COST};
use crate::common::{emit, emit_rows, print_warnings, with_warnings};
use clap::{Args, Subcommand};
use serde::Serialize;
use std::f64::consts::PI;
use std::path::PathBuf;
use tirevib::output::{render_rows, Format};
use tirevib::rolling::{self, identify, quartic, special, RollingParams, RollingSettings, ShapeSettings, Which};
use tirevib::tyre::InputError;

/// Default preset of the rolling commands.
pub const DEFAULT_PRESET: &str = "input-i";

#[derive(Debug, Subcommand)]
pub enum RollingCommand {
    /// Natural frequencies of the loaded (and unloaded) tyre at given speeds.
    Modes(ModesArgs),
    /// The special point of two double roots (ω*, Ω*, p1, p3) and Eq (3.14).
    SpecialPoint(SpecialArgs),
    /// Zeros of the discriminant D(ω) of the quartic (3.6) at one speed.
    Discriminant(DiscriminantArgs),
    /// Campbell diagram: tracked loaded and unloaded branches versus speed.
    Campbell(CampbellArgs),
    /// Mode shape X(α) and tread displacements at one speed and frequency (CSV).
    Shape(ShapeArgs),
    /// Identify a0, a1, a2 from unloaded non-rotating natural frequencies (Remark 1).
    Identify(IdentifyArgs),
}

#[derive(Debug, Args)]
pub struct ModesArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Speeds Ω [rad/s], comma-separated.
    #[arg(
        long,
        default_value = "0,151,154",
        conflicts_with = "speeds_kmh",
        allow_hyphen_values = true
    )]
    pub speeds: String,
    /// Speeds as tread speeds r Ω [km/h], comma-separated (instead of --speeds).
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub speeds_kmh: Option<String>,
    /// Highest frequency [Hz].
    #[arg(long, default_value_t = 200.0)]
    pub fmax: f64,
    /// Which tyre states.
    #[arg(long, value_parser = choice::<Which>(), default_value_t = Which::Both)]
    pub which: Which,
    #[command(flatten)]
    pub output: OutputArgs,
}

#[derive(Debug, Args)]
pub struct SpecialArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    #[command(flatten)]
    pub output: OutputArgs,
}

#[derive(Debug, Args)]
pub struct DiscriminantArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Speed Ω [rad/s].
    #[arg(long, default_value_t = 152.55, allow_hyphen_values = true)]
    pub speed: f64,
    /// Highest frequency [Hz].
    #[arg(long, default_value_t = 200.0)]
    pub fmax: f64,
    #[command(flatten)]
    pub output: OutputArgs,
}

#[derive(Debug, Args)]
pub struct CampbellArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Speeds `start:stop:count` [rad/s].
    #[arg(long, default_value = "0:200:401", allow_hyphen_values = true)]
    pub speed_range: String,
    /// Highest frequency [Hz].
    #[arg(long, default_value_t = 200.0)]
    pub fmax: f64,
    #[command(flatten)]
    pub output: OutputArgs,
}

#[derive(Debug, Args)]
pub struct ShapeArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Speed Ω [rad/s].
    #[arg(long, allow_hyphen_values = true)]
    pub speed: f64,
    /// Frequency [Hz] (a natural frequency from `rolling modes`, or any value: then the shape
    /// is the best approximate solution and `bc_residual` says how far from a mode it is).
    #[arg(long)]
    pub f: f64,
    /// Number of angles from −180° to 180°.
    #[arg(long, default_value_t = 361)]
    pub points: usize,
    /// Output format (default CSV).
    #[arg(long, value_parser = choice::<Format>(), default_value_t = Format::Csv)]
    pub format: Format,
    /// Write to this file instead of standard output.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct IdentifyArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// CSV of measured unloaded non-rotating natural frequencies: header with columns `n`
    /// (wave number) and `f_hz` (frequency in Hz), one row per mode.
    #[arg(long, value_name = "FILE.csv")]
    pub frequencies: PathBuf,
    /// ρr³ [kg m²] to use instead of the tyre's linear_density × radius³.
    #[arg(long, value_name = "KG_M2")]
    pub rho_r3: Option<f64>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The settings with `--fmax` checked (the library's range, named as the option).
fn with_fmax(settings: RollingSettings, fmax: f64) -> Result<RollingSettings, InputError> {
    settings.fmax_hz(fmax).map_err(|e| e.for_field("--fmax"))
}

/// Scan points of the natural-frequency search up to `fmax_hz` (one per 0.5 Hz).
fn scan_points(fmax_hz: f64) -> f64 {
    fmax_hz / 0.5 + 3.0
}

fn modes(a: &ModesArgs) -> crate::Result<()> {
    let tyre = a.tyre.load(DEFAULT_PRESET)?;
    let p = tyre.rolling()?;
    let settings = with_fmax(RollingSettings::default(), a.fmax)?;
    let settings = match &a.speeds_kmh {
        Some(text) => settings
            .speeds_kmh(&parse_f64_list("--speeds-kmh", text)?, p)
            .map_err(|e| e.for_field("--speeds-kmh"))?,
        None => settings
            .speeds_rad_s(&parse_f64_list("--speeds", &a.speeds)?)
            .map_err(|e| e.for_field("--speeds"))?,
    }
    .which(a.which);
    check_work(
        settings.get_speeds_rad_s().len() as f64 * scan_points(a.fmax),
        "frequency-function evaluations: speeds x scan points (one per 0.5 Hz)",
        "--speeds or --fmax",
    )?;
    let (rows, warnings) = rolling::modes_checked(p, &settings)?;
    let extra = with_warnings(
        tirevib::json_object! { "tyre": tyre.name, "fmax_hz": a.fmax, "frame": "space-fixed (Eulerian alpha)" }?,
        &warnings,
    )?;
    emit_rows(
        &rows,
        "modes",
        Some(extra),
        a.output.format,
        a.output.out.as_deref(),
        || format!("no natural frequency below --fmax {} Hz at these speeds", a.fmax),
    )?;
    print_warnings(&warnings);
    Ok(())
}

fn special_point(a: &SpecialArgs) -> crate::Result<()> {
    let tyre = a.tyre.load(DEFAULT_PRESET)?;
    let p = tyre.rolling()?;
    let (s, warnings) = special::special_point_checked(p)?;
    let text = match a.output.format {
        Format::Json => {
            let (al1, al2) = p.patch_edges();
            let pairs = special::opposite_pairs(p)
                .iter()
                .map(|o| {
                    tirevib::json_object! {
                        "omega_rad_s": o.omega, "f_hz": o.omega / (2.0 * PI), "p1": o.p1, "f": o.f,
                        "mode_exists": false,
                    }
                })
                .collect::<Result<Vec<_>, _>>()?;
            let v = tirevib::json_object! {
                "tyre": tyre.name,
                "omega_rad_s": s.omega,
                "f_hz": s.omega / (2.0 * PI),
                "speed_rad_s": s.speed,
                "speed_kmh": p.speed_kmh(s.speed),
                "p1": s.p1,
                "p3": s.p3,
                "x": s.x,
                "eq_3_14_f1": s.f1.re,
                "eq_3_14_f": s.f,
                "mode_exists": s.mode_exists(),
                "alpha1_rad": al1,
                "alpha2_rad": al2,
                "fourfold_root_omega_rad_s": special::fourfold_root(p),
                "remark4_opposite_pairs": pairs,
            }?;
            tirevib::output::pretty_json(&with_warnings(v, &warnings)?)?
        }
        f => {
            let row = s.row(p);
            render_rows(&[row], "special_point", None, f)?
        }
    };
    emit(&text, a.output.out.as_deref())?;
    print_warnings(&warnings);
    Ok(())
}

#[derive(Debug, Serialize, Default)]
struct ZeroRow {
    f_hz: f64,
    omega_rad_s: f64,
}

fn discriminant(a: &DiscriminantArgs) -> crate::Result<()> {
    let tyre = a.tyre.load(DEFAULT_PRESET)?;
    let p = tyre.rolling()?;
    let settings = with_fmax(RollingSettings::default(), a.fmax)?
        .speeds_rad_s(&[a.speed])
        .map_err(|e| e.for_field("--speed"))?;
    let (zeros, warnings) = rolling::discriminant_checked(p, &settings)?;
    let rows: Vec<ZeroRow> = zeros
        .iter()
        .map(|&w| ZeroRow {
            f_hz: w / (2.0 * PI),
            omega_rad_s: w,
        })
        .collect();
    let text = match a.output.format {
        Format::Json => {
            let v = tirevib::json_object! {
                "tyre": tyre.name,
                "speed_rad_s": a.speed,
                "fmax_hz": a.fmax,
                "zeros_hz": rows.iter().map(|r| r.f_hz).collect::<Vec<_>>(),
                "coefficients_d0_to_d10": quartic::discriminant_coefficients(p, a.speed),
            }?;
            tirevib::output::pretty_json(&with_warnings(v, &warnings)?)?
        }
        f => {
            emit_rows(&rows, "zeros", None, f, a.output.out.as_deref(), || {
                format!(
                    "the discriminant has no zero below --fmax {} Hz at {} rad/s",
                    a.fmax, a.speed
                )
            })?;
            print_warnings(&warnings);
            return Ok(());
        }
    };
    emit(&text, a.output.out.as_deref())?;
    print_warnings(&warnings);
    Ok(())
}

fn campbell_cmd(a: &CampbellArgs) -> crate::Result<()> {
    let tyre = a.tyre.load(DEFAULT_PRESET)?;
    let p = tyre.rolling()?;
    let speeds = parse_range("--speed-range", &a.speed_range)?;
    let settings = with_fmax(RollingSettings::default(), a.fmax)?
        .speeds_rad_s(&speeds)
        .map_err(|e| e.for_field("--speed-range"))?;
    if speeds.len() > 100_000 {
        return Err(InputError::bad_option("--speed-range", &a.speed_range, "count must be at most 100000").into());
    }
    check_work(
        speeds.len() as f64 * scan_points(a.fmax),
        "frequency-function evaluations: speeds x scan points (one per 0.5 Hz)",
        "--speed-range or --fmax",
    )?;
    let c = rolling::campbell(p, &settings)?;
    let extra = with_warnings(
        tirevib::json_object! { "tyre": tyre.name, "fmax_hz": a.fmax, "veering": c.veering }?,
        &c.warnings,
    )?;
    emit_rows(
        &c.points,
        "campbell",
        Some(extra),
        a.output.format,
        a.output.out.as_deref(),
        || format!("no natural frequency below --fmax {} Hz over --speed-range", a.fmax),
    )?;
    print_warnings(&c.warnings);
    Ok(())
}

fn shape_cmd(a: &ShapeArgs) -> crate::Result<()> {
    let tyre = a.tyre.load(DEFAULT_PRESET)?;
    let p = tyre.rolling()?;
    // The command line's order of checks: --points, --speed, --f.
    tirevib::input::validate::count_in_range("--points", a.points, 2, rolling::MAX_POINTS)?;
    let settings = ShapeSettings::new(a.speed, a.f)
        .map_err(|e| {
            let f = matches!(&e, InputError::BadOption { option, .. } if option == "f_hz");
            e.for_field(if f { "--f" } else { "--speed" })
        })?
        .points(a.points)?;
    check_work(a.points as f64 * ROW_COST, "one row per point", "--points")?;
    let (s, warnings) = rolling::shape_checked(p, &settings)?;
    let extra = with_warnings(
        tirevib::json_object! {
            "tyre": tyre.name, "speed_rad_s": a.speed, "f_hz": a.f,
            "bc_residual": s.bc_residual, "basis": s.basis, "radius_m": p.radius,
        }?,
        &warnings,
    )?;
    emit(
        &render_rows(&s.sample(a.points), "shape", Some(extra), a.format)?,
        a.out.as_deref(),
    )?;
    print_warnings(&warnings);
    Ok(())
}

#[derive(Debug, Serialize)]
struct IdentifyRow {
    a0: f64,
    a1: f64,
    a2: f64,
    rho_r3: f64,
    rms_hz: f64,
}

fn identify_cmd(a: &IdentifyArgs) -> crate::Result<()> {
    let rho_r3 = match a.rho_r3 {
        Some(v) => {
            tirevib::input::validate::positive("--rho-r3", v, "kg m^2")?;
            v
        }
        None => a.tyre.load(DEFAULT_PRESET)?.rolling().map(RollingParams::rho_r3)?,
    };
    let text = read_file(&a.frequencies, "cannot read frequencies file")?;
    let data = identify::parse_csv(&text, &a.frequencies.display().to_string())?;
    let id = identify::identify(&data, rho_r3)?;
    let extra = with_warnings(
        tirevib::json_object! {
            "a0": id.a[0], "a1": id.a[1], "a2": id.a[2], "rho_r3": id.rho_r3,
            "a0_over_rho_r3": id.a_over_rho_r3[0], "a1_over_rho_r3": id.a_over_rho_r3[1],
            "a2_over_rho_r3": id.a_over_rho_r3[2], "rms_hz": id.rms_hz,
            "sensitivity_over_rho_r3": id.sensitivity,
        }?,
        &id.warnings,
    )?;
    let text = match a.output.format {
        Format::Json => render_rows(&id.residuals, "residuals", Some(extra), Format::Json)?,
        f => {
            let head = render_rows(
                &[IdentifyRow {
                    a0: id.a[0],
                    a1: id.a[1],
                    a2: id.a[2],
                    rho_r3: id.rho_r3,
                    rms_hz: id.rms_hz,
                }],
                "identified",
                None,
                f,
            )?;
            format!("{head}\n{}", render_rows(&id.residuals, "residuals", None, f)?)
        }
    };
    emit(&text, a.output.out.as_deref())?;
    print_warnings(&id.warnings);
    Ok(())
}

pub fn run(cmd: &RollingCommand) -> crate::Result<()> {
    match cmd {
        RollingCommand::Modes(a) => modes(a),
        RollingCommand::SpecialPoint(a) => special_point(a),
        RollingCommand::Discriminant(a) => discriminant(a),
        RollingCommand::Campbell(a) => campbell_cmd(a),
        RollingCommand::Shape(a) => shape_cmd(a),
        RollingCommand::Identify(a) => identify_cmd(a),
    }
}
