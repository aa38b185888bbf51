//! `tirevib shell …`

use super::common::{
    check_each, check_work, choice, parse_f64_list, parse_int_list, parse_range, OutputArgs, TyreArgs, ROW_COST,
};
use crate::common::{emit, emit_rows};
use clap::{Args, Subcommand};
use tirevib::output::{render_rows, Format};
use tirevib::shell::{self, Direction, Kind, ModeShape, Parity, ShellError, ShellMode, ShellParams, Theory};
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
    /// Output format (default CSV).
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

fn wave_numbers(text: &str) -> Result<Vec<u32>, InputError> {
    parse_int_list("--n", text)?
        .into_iter()
        .map(|n| {
            u32::try_from(n).ok().filter(|&n| n <= shell::MAX_N).ok_or_else(|| {
                InputError::bad_option("--n", n.to_string(), format!("allowed range [0, {}]", shell::MAX_N))
            })
        })
        .collect()
}

fn check_fmax(fmax: f64) -> Result<(), InputError> {
    check_each("--fmax", &[fmax], 1e-3, 1e6, "Hz")
}

/// The scan of every wave number at every speed within `--max-work`.
fn check_scan_work(p: &ShellParams, ns: &[u32], speeds: &[f64], fmax: f64) -> Result<(), InputError> {
    let per_speed: f64 = speeds.iter().map(|&s| shell::scan_points(p, s, fmax)).sum();
    check_work(
        per_speed * ns.len() as f64,
        "characteristic-function evaluations of the scan: wave numbers x speeds x grid points",
        "--n, --speeds/--speed-range or --fmax",
    )
}

/// The mode of a shape request, found in the spectrum at the requested speed.
pub fn find_mode(p: &ShellParams, a: &ShapeArgs) -> Result<ShellMode, ShellError> {
    let parity = if a.m.rem_euclid(2) == 1 {
        Parity::Symmetric
    } else {
        Parity::Antisymmetric
    };
    let direction = a.direction.unwrap_or(if a.speed == 0.0 || a.n == 0 {
        Direction::Standing
    } else {
        Direction::Backward
    });
    shell::spectrum(p, &[a.n], a.speed, a.fmax)?
        .into_iter()
        .find(|m| {
            m.m == a.m
                && m.parity == parity
                && m.direction == direction
                && (m.kind == Kind::InPlane || (m.kind == Kind::Rigid && m.w_share < 0.25)) == a.in_plane
        })
        .ok_or_else(|| ShellError::NoSuchMode {
            n: a.n,
            m: a.m,
            parity: parity.to_string(),
            direction: direction.to_string(),
            speed_rad_s: a.speed,
            fmax_hz: a.fmax,
        })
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

pub fn run(cmd: &ShellCommand) -> crate::Result<()> {
    match cmd {
        ShellCommand::Modes(a) => {
            let tyre = a.tyre.load(DEFAULT_PRESET)?;
            let params = &shell_params(&tyre, a.theory)?;
            let ns = wave_numbers(&a.n)?;
            let speeds = parse_f64_list("--speeds", &a.speeds)?;
            check_each("--speeds", &speeds, -1e4, 1e4, "rad/s")?;
            check_fmax(a.fmax)?;
            check_scan_work(params, &ns, &speeds, a.fmax)?;
            if !a.verify {
                note_non_self_adjoint(params);
            }
            let mut modes = Vec::new();
            let mut checks = Vec::new();
            for &s in &speeds {
                let mut m = shell::spectrum(params, &ns, s, a.fmax)?;
                if a.verify {
                    let v = shell::verify(params, &mut m, &ns, s, a.fmax)?;
                    if !v.mismatches.is_empty() {
                        return Err(ShellError::VerifyFailed {
                            details: v.mismatches.join("; "),
                        }
                        .into());
                    }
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
                    eprintln!(
                        "verified at {s} rad/s: {} modes agree with Rayleigh-Ritz (max relative difference {:.1e}, {} recovered)",
                        v.compared,
                        v.max_rel_diff,
                        v.recovered.len()
                    );
                    checks.push(tirevib::json_object! { "speed_rad_s": s, "verification": v }?);
                }
                modes.extend(m);
            }
            let mut extra = tirevib::json_object! {
                "tyre": tyre.name,
                "edge_conditions": params.edge_conditions,
                "fmax_hz": a.fmax,
            }?;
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
            )
        }
        ShellCommand::Shape(a) => {
            let tyre = a.tyre.load(DEFAULT_PRESET)?;
            let params = &shell_params(&tyre, a.theory)?;
            if a.n > shell::MAX_N {
                return Err(InputError::bad_option(
                    "--n",
                    a.n.to_string(),
                    format!("allowed range [0, {}]", shell::MAX_N),
                )
                .into());
            }
            check_each("--speed", &[a.speed], -1e4, 1e4, "rad/s")?;
            check_each("--time", &[a.time], -1e6, 1e6, "s")?;
            check_fmax(a.fmax)?;
            if !(2..=100_000).contains(&a.points) {
                return Err(
                    InputError::bad_option("--points", a.points.to_string(), "allowed range [2, 100000]").into(),
                );
            }
            if !(2..=10_000).contains(&a.phi_points) {
                return Err(InputError::bad_option(
                    "--phi-points",
                    a.phi_points.to_string(),
                    "allowed range [2, 10000]",
                )
                .into());
            }
            let rows = if a.field { a.points * a.phi_points } else { a.points };
            check_work(
                shell::scan_points(params, a.speed, a.fmax) + rows as f64 * ROW_COST,
                "the scan of one wave number plus 10 per output row",
                "--points, --phi-points or --fmax",
            )?;
            let mode = find_mode(params, a)?;
            let shape = ModeShape::new(params, mode.n, mode.parity, a.speed, mode.omega_rad_s)?;
            let extra = with_theory_flag(params, tirevib::json_object! { "tyre": tyre.name, "mode": mode }?);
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
            emit(&text, a.out.as_deref())
        }
        ShellCommand::Campbell(a) => {
            let tyre = a.tyre.load(DEFAULT_PRESET)?;
            let params = &shell_params(&tyre, a.theory)?;
            let ns = wave_numbers(&a.n)?;
            let speeds = parse_range("--speed-range", &a.speed_range)?;
            check_each("--speed-range", &speeds, -1e4, 1e4, "rad/s")?;
            check_fmax(a.fmax)?;
            check_scan_work(params, &ns, &speeds, a.fmax)?;
            note_non_self_adjoint(params);
            let pts = shell::campbell(params, &ns, &speeds, a.fmax)?;
            let extra = with_theory_flag(
                params,
                tirevib::json_object! { "tyre": tyre.name, "edge_conditions": params.edge_conditions }?,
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
            )
        }
    }
}
