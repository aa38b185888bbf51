//! `tirevib shell …`

use super::common::{check_work, choice, parse_f64_list, parse_int_list, parse_range, OutputArgs, TyreArgs, ROW_COST};
use crate::common::{emit, emit_rows, print_warnings, with_warnings};
use clap::{Args, Subcommand};
use tirevib::output::{render_rows, Format};
use tirevib::shell::{self, Direction, ShapeSettings, ShellParams, ShellSettings, Theory};
use tirevib::tyre::InputError;

/// Default preset of the shell commands.
pub const DEFAULT_PRESET: &str = "shell-example";

#[derive(Debug, Subcommand)]
pub enum ShellCommand {
    /// Natural frequencies (exact): forward and backward, rotating and fixed frames, labels.
    Modes(ModesArgs),
    /// One mode shape: CSV/JSON of x, U, V, W (or the full field u, v, w(x, φ, t)).
    Shape(ShapeArgs),
    /// Campbell diagram: branches tracked by MAC over a speed range.
    Campbell(CampbellArgs),
}

#[derive(Debug, Args)]
pub struct ModesArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Speeds Ω [rad/s], comma-separated.
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    pub speeds: String,
    /// Circumferential wave numbers: a range `0..16` (inclusive) or a list `2,3,5`.
    #[arg(long, default_value = "0..16")]
    pub n: String,
    /// Highest rotating-frame frequency [Hz].
    #[arg(long, default_value_t = 1500.0)]
    pub fmax: f64,
    /// Check the spectrum against the independent Rayleigh–Ritz solver: recover modes the
    /// scan missed from Ritz brackets, refine complex eigenvalues (paper form with axial
    /// tension), and fail on any remaining missing or extra mode or a relative difference
    /// above 1e-5.
    #[arg(long)]
    pub verify: bool,
    /// Shell theory: `paper` (the paper's Love-type twist) or `sanders` (Sanders–Koiter twist,
    /// beyond the paper; rigid-body motions carry no strain energy). Overrides the tyre file's
    /// `[shell] theory` (default paper).
    #[arg(long, value_parser = choice::<Theory>())]
    pub theory: Option<Theory>,
    #[command(flatten)]
    pub output: OutputArgs,
}

#[derive(Debug, Args)]
pub struct ShapeArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Circumferential wave number.
    #[arg(long, default_value_t = 9)]
    pub n: u32,
    /// Axial index m (−1, 1, 3, … symmetric; 0, 2, 4, … antisymmetric).
    #[arg(long, default_value_t = 0, allow_hyphen_values = true)]
    pub m: i32,
    /// Speed Ω [rad/s].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub speed: f64,
    /// Direction (default: standing at Ω = 0 or n = 0, backward otherwise).
    #[arg(long, value_parser = choice::<Direction>())]
    pub direction: Option<Direction>,
    /// Select the in-plane family's m instead of the bending family's.
    #[arg(long)]
    pub in_plane: bool,
    /// Search range for the mode [Hz].
    #[arg(long, default_value_t = 3000.0)]
    pub fmax: f64,
    /// Number of axial points from −L/2 to L/2.
    #[arg(long, default_value_t = 101)]
    pub points: usize,
    /// Write the full field u, v, w(x, φ, t) on points × phi-points instead of U, V, W(x).
    #[arg(long)]
    pub field: bool,
    /// Angles from 0 to 2π for --field.
    #[arg(long, default_value_t = 73)]
    pub phi_points: usize,
    /// Time t [s] for --field.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub time: f64,
    /// Shell theory: `paper` (the paper's Love-type twist) or `sanders` (Sanders–Koiter twist,
    /// beyond the paper; rigid-body motions carry no strain energy). Overrides the tyre file's
    /// `[shell] theory` (default paper).
    #[arg(long, value_parser = choice::<Theory>())]
    pub theory: Option<Theory>,
    /// Output format (default CSV); `uff55` writes the complex mode on the grid --points ×
    /// (--phi-points − 1) of the cylinder (UFF datasets 2411 and 55; --field and --time are not
    /// needed: Re[ψ e^{iωt}] is the field at every time).
    #[arg(long, value_parser = choice::<Format>(), default_value_t = Format::Csv)]
    pub format: Format,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
}

#[derive(Debug, Args)]
pub struct CampbellArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Speed range start:stop:count [rad/s].
    #[arg(long, default_value = "0:200:41", allow_hyphen_values = true)]
    pub speed_range: String,
    /// Circumferential wave numbers.
    #[arg(long, default_value = "0..16")]
    pub n: String,
    /// Highest rotating-frame frequency [Hz].
    #[arg(long, default_value_t = 1500.0)]
    pub fmax: f64,
    /// Shell theory: `paper` (the paper's Love-type twist) or `sanders` (Sanders–Koiter twist,
    /// beyond the paper; rigid-body motions carry no strain energy). Overrides the tyre file's
    /// `[shell] theory` (default paper).
    #[arg(long, value_parser = choice::<Theory>())]
    pub theory: Option<Theory>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The shell section of the tyre, with `--theory` overriding the file's `[shell] theory`.
fn shell_params(tyre: &tirevib::tyre::Tyre, theory: Option<Theory>) -> Result<ShellParams, InputError> {
    let p = *tyre.shell()?;
    Ok(theory.map_or(p, |t| p.with_theory(t)))
}

/// JSON extras with `theory: "sanders"` added when that theory is used (the paper's form keeps
/// its output unchanged).
fn with_theory_flag(p: &ShellParams, mut extra: serde_json::Value) -> serde_json::Value {
    if p.theory == Theory::Sanders {
        extra["theory"] = serde_json::Value::String("sanders".into());
    }
    extra
}

/// The scan of every wave number at every speed within `--max-work`.
fn check_scan_work(p: &ShellParams, s: &ShellSettings) -> Result<(), InputError> {
    let fmax = s.get_fmax_hz();
    let per_speed: f64 = s
        .get_speeds_rad_s()
        .iter()
        .map(|&v| shell::scan_points(p, v, fmax))
        .sum();
    check_work(
        per_speed * s.get_n().len() as f64,
        "characteristic-function evaluations of the scan: wave numbers x speeds x grid points",
        "--n, --speeds/--speed-range or --fmax",
    )
}

/// The settings of a shape request (the library's ranges, named as the options).
pub fn shape_settings(a: &ShapeArgs) -> Result<ShapeSettings, InputError> {
    ShapeSettings::default()
        .n(a.n)
        .map_err(|e| e.for_field("--n"))?
        .m(a.m)
        .speed_rad_s(a.speed)
        .map_err(|e| e.for_field("--speed"))?
        .time_s(a.time)
        .map_err(|e| e.for_field("--time"))?
        .fmax_hz(a.fmax)
        .map_err(|e| e.for_field("--fmax"))?
        .points(a.points)
        .map_err(|e| e.for_field("--points"))?
        .phi_points(a.phi_points)
        .map_err(|e| e.for_field("--phi-points"))
        .map(|s| s.direction(a.direction).in_plane(a.in_plane))
}

/// The printed edge conditions with N_x,i ≠ 0 are not self-adjoint: complex eigenvalues
/// (flutter) are possible, and only `modes --verify` finds them.
fn note_non_self_adjoint(p: &shell::ShellParams) {
    if p.edge_conditions == shell::EdgeConditions::Paper && p.axial_tension != 0.0 {
        eprintln!(
            "note: edge_conditions = \"paper\" with axial_tension = {} N/m is not self-adjoint; \
             only real natural frequencies are listed — run `shell modes --verify` to find complex \
             eigenvalues (flutter)",
            p.axial_tension
        );
    }
}

/// `shell shape --format uff55`: the complex mode on the cylinder grid `--points` ×
/// (`--phi-points` − 1) (datasets 2411 and 55, [`tirevib::output::uff55::shell_mode`]) at the
/// co-rotating frequency.
fn shape_uff55(
    tyre: &str,
    params: &ShellParams,
    a: &ShapeArgs,
    mode: &shell::ShellMode,
    shape: &shell::ModeShape,
) -> crate::Result<String> {
    use tirevib::output::uff55;
    let samples = shape.sample(a.points);
    tirevib::output::ensure_finite(&samples)?;
    let header = uff55::Mode55 {
        description: format!(
            "shell n = {}, m = {}, {}, speed {} rad/s, {} Hz fixed frame",
            mode.n, mode.m, mode.direction, mode.speed_rad_s, mode.f_fixed_hz
        ),
        source: format!(
            "tirevib shell shape, {} {}, theory {}, tyre {tyre}",
            mode.parity,
            match mode.kind {
                shell::Kind::Bending => "bending",
                shell::Kind::InPlane => "in-plane",
                shell::Kind::Rigid => "rigid",
            },
            params.theory
        ),
        date: tirevib::output::uff::uff_date_now(),
        meaning: "complex: Re[psi exp(i 2 pi f t)], co-rotating frame; X axial".into(),
        mode_number: 1,
        f_hz: mode.f_hz,
    };
    let nodal = uff55::shell_mode(params.radius, mode.n, mode.omega_rad_s, &samples, a.phi_points)?;
    Ok(uff55::mode_file(&header, &nodal)?)
}

pub fn run(cmd: &ShellCommand) -> crate::Result<()> {
    match cmd {
        ShellCommand::Modes(a) => {
            let tyre = a.tyre.load(DEFAULT_PRESET)?;
            let params = &shell_params(&tyre, a.theory)?;
            // The command line's order of checks: --n, --speeds, --fmax.
            let ns = ShellSettings::default()
                .n(parse_int_list("--n", &a.n)?)
                .map_err(|e| e.for_field("--n"))?;
            let settings = ns
                .speeds_rad_s(&parse_f64_list("--speeds", &a.speeds)?)
                .map_err(|e| e.for_field("--speeds"))?
                .fmax_hz(a.fmax)
                .map_err(|e| e.for_field("--fmax"))?;
            check_scan_work(params, &settings)?;
            if !a.verify {
                note_non_self_adjoint(params);
            }
            let mut checks = Vec::new();
            let (modes, warnings) = if a.verify {
                let res = shell::verified_modes(params, &settings)?;
                for c in &res.checks {
                    let (s, v) = (c.speed_rad_s, &c.verification);
                    for r in &v.recovered {
                        eprintln!(
                            "warning: n={} {} mode at {:.6} Hz was missed by the scan and recovered from the Ritz bracket at {:.6} Hz",
                            r.n, r.parity, r.f_hz, r.ritz_hz
                        );
                    }
                    for cm in &v.complex_modes {
                        eprintln!(
                            "warning: n={} {} has a complex eigenvalue pair {:.6} ± {:.6}i rad/s ({:.4} Hz, growth rate {:.4} 1/s; flutter, or divergence if the real part is 0): the paper's edge conditions are not self-adjoint with axial_tension != 0",
                            cm.n, cm.parity, cm.omega_rad_s, cm.omega_im_rad_s, cm.f_hz, cm.omega_im_rad_s
                        );
                    }
                    let listed = res.modes.iter().filter(|m| m.speed_rad_s == s).count();
                    eprintln!(
                        "verified at {s} rad/s: {listed} modes listed; {} signed frequencies (a standing mode is +ω and −ω) agree with Rayleigh-Ritz (max relative difference {:.1e}, {} recovered)",
                        v.compared,
                        v.max_rel_diff,
                        v.recovered.len()
                    );
                    checks.push(tirevib::json_object! { "speed_rad_s": s, "verification": v }?);
                }
                (res.modes, res.warnings)
            } else {
                shell::modes_checked(params, &settings)?
            };
            let mut extra = with_warnings(
                tirevib::json_object! {
                    "tyre": tyre.name,
                    "edge_conditions": params.edge_conditions,
                    "fmax_hz": a.fmax,
                }?,
                &warnings,
            )?;
            extra = with_theory_flag(params, extra);
            if a.verify {
                extra["verify"] = serde_json::Value::Array(checks);
            }
            emit_rows(
                &modes,
                "modes",
                Some(extra),
                a.output.format,
                a.output.out.as_deref(),
                || {
                    format!(
                        "no natural frequency below --fmax {} Hz for these wave numbers and speeds",
                        a.fmax
                    )
                },
            )?;
            print_warnings(&warnings);
            Ok(())
        }
        ShellCommand::Shape(a) => {
            let tyre = a.tyre.load(DEFAULT_PRESET)?;
            let params = &shell_params(&tyre, a.theory)?;
            let settings = shape_settings(a)?;
            let uff55 = a.format == Format::Uff55;
            let rows = if a.field || uff55 {
                a.points * a.phi_points
            } else {
                a.points
            };
            check_work(
                shell::scan_points(params, a.speed, a.fmax) + rows as f64 * ROW_COST,
                "the scan of one wave number plus 10 per output row",
                "--points, --phi-points or --fmax",
            )?;
            let (mode, shape, warnings) = shell::mode_shape_checked(params, &settings)?;
            if uff55 {
                emit(&shape_uff55(&tyre.name, params, a, &mode, &shape)?, a.out.as_deref())?;
                print_warnings(&warnings);
                return Ok(());
            }
            let extra = with_theory_flag(
                params,
                with_warnings(tirevib::json_object! { "tyre": tyre.name, "mode": mode }?, &warnings)?,
            );
            let text = if a.field {
                render_rows(
                    &shape.field(a.points, a.phi_points, a.time, a.speed),
                    "field",
                    Some(extra),
                    a.format,
                )?
            } else {
                render_rows(&shape.sample(a.points), "shape", Some(extra), a.format)?
            };
            emit(&text, a.out.as_deref())?;
            print_warnings(&warnings);
            Ok(())
        }
        ShellCommand::Campbell(a) => {
            let tyre = a.tyre.load(DEFAULT_PRESET)?;
            let params = &shell_params(&tyre, a.theory)?;
            let ns = ShellSettings::default()
                .n(parse_int_list("--n", &a.n)?)
                .map_err(|e| e.for_field("--n"))?;
            let settings = ns
                .speeds_rad_s(&parse_range("--speed-range", &a.speed_range)?)
                .map_err(|e| e.for_field("--speed-range"))?
                .fmax_hz(a.fmax)
                .map_err(|e| e.for_field("--fmax"))?;
            check_scan_work(params, &settings)?;
            note_non_self_adjoint(params);
            let (pts, warnings) = shell::campbell_checked(params, &settings)?;
            let extra = with_theory_flag(
                params,
                with_warnings(
                    tirevib::json_object! { "tyre": tyre.name, "edge_conditions": params.edge_conditions }?,
                    &warnings,
                )?,
            );
            emit_rows(
                &pts,
                "branches",
                Some(extra),
                a.output.format,
                a.output.out.as_deref(),
                || {
                    format!(
                        "no natural frequency below --fmax {} Hz for these wave numbers and speeds",
                        a.fmax
                    )
                },
            )?;
            print_warnings(&warnings);
            Ok(())
        }
    }
}
