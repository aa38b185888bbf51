//! Rotating ring on an elastic foundation with inflation pressure (Tielking 1965,
//! `ring-inextensible-rotating.txt`).
//!
//! * [`inextensible`] — the closed-form model of Eqs (25)–(41): p̄, the rotating-frame roots
//!   p = 2Ωs/(s²+1) ± p̄, space-fixed frequencies, node rotation Ω'/Ω = (s²−1)/(s²+1), the
//!   standing wave of Eq (39), and the critical speeds.
//! * [`extensible`] — the coupled Eqs (18)–(19): a quartic in p per wave number with a bending
//!   and an extensional branch, to show how good the inextensible approximation is.
//!
//! Waves are written `w = A sin(sθ + pt)` in the rotating frame (θ fixed to the tyre), as in
//! the paper, with s ≥ 1. A root p > 0 travels towards −θ relative to the tyre (backward,
//! against the rotation Ω > 0); p < 0 travels forward. In the space-fixed frame (θ = φ − Ωt,
//! Eq 33) the same wave is `sin(sφ + (p − sΩ)t)`: its frequency is |p − sΩ| and it moves
//! forward in space when p − sΩ < 0.
//!
//! ## Spin tension (an option beyond the paper: `[ring] spin_tension = true`)
//!
//! A spinning ring is in equilibrium under its centrifugal load only with a hoop tension:
//! per unit width, T = ρhaΩ² · a = ρha²Ω² (the Ω²a term of Eq 18, balanced by the static part
//! of the strain). Tielking's energy (Eqs 9–14) measures the strain to first order only,
//! e = (w + v′)/a, so the tension does no work on the vibration and is lost; the centrifugal
//! softening −Ω²(w² + v²) of the kinetic energy (7) is kept. Measured to second order, the hoop
//! strain of the mid-line r = (a + w)e_r + v e_θ is
//! ε = (|r′|² − a²)/(2a²) = (w + v′)/a + [(w + v′)² + (w′ − v)²]/(2a²),
//! and the pre-tension adds its second-order work, the geometric stiffness
//!
//! ```text
//! V_T = (T / 2a) ∫ [(w + v′)² + (w′ − v)²] dθ,       T = ρha²Ω²  (per unit width)
//! ```
//!
//! (the shell model's Eq 11 tension N_φ,i = ρha²Ω² + a p0 enters its energy in exactly this
//! form, `n_φ[e² + (V + nW)²]`; the pressure part is left as Tielking modelled it, through the
//! work (13)). Per unit ρha and with w, v ∝ e^{i(sθ+pt)}, V_T is the Hermitian form
//! Ω²[(s²+1)(|W|² + |V|²) + 2is(W̄V − V̄W)]: the extensible matrix of Eqs (18)–(19) gains
//! Ω²(s²+1) on the diagonal and 2isΩ² off it ([`extensible`]). On the inextensible constraint
//! w = −v′ (V = iW/s) only the second square is left, (s − 1/s)²|W|², and with the kinetic
//! energy (1 + 1/s²)|W|² the Rayleigh quotient adds Ω²(s²−1)²/(s²+1) to p̄²; Eq (28) gains
//! +Ω²(s²−1)², Eq (25) gains +Ω²(w^IV + 2w″ + w), and
//!
//! ```text
//! p̄² = K s²(s²−1)²/(s²+1) + H s²/(s²+1) + Ω² s²(s²−1)²/(s²+1)²     (Eq 40 with the spin tension)
//! ```
//!
//! The rotating-frame shift 2Ωs/(s²+1) and the node speed Ω'/Ω = (s²−1)/(s²+1) (Eqs 31, 41) are
//! unchanged. p̄ now grows with the speed, so neither critical speed exists: p̄ never reaches
//! zero, and p̄² − (sΩ(s²−1)/(s²+1))² = p̄²(Ω = 0) > 0, so the backward wave never stands still in
//! space (a string whose wave speed √(T/ρh) = aΩ equals the tread speed, stiffened by bending,
//! foundation and pressure). The foundation's share of the centrifugal load (a fraction
//! k/(k + Eh/a²) of it, 1.8 % for the ring below) is neglected, as in the shell's Eq (11).
//! Checks: the extensible ring with the tension tends to the inextensible one as E h → ∞, and
//! the free-edge shell with μ = 0 (whose x-uniform modes are exact ring modes) agrees with the
//! extensible ring with the tension; finite elements (CalculiX, README) agree within 1 % where
//! the paper's form is 8–26 % low at 100 rad/s for a 0.3 m ring.

pub mod extensible;
pub mod inextensible;
mod params;
mod settings;

pub use crate::labels::Direction;
pub use params::RingParams;
pub use settings::{RingSettings, ShapeSettings, MAX_N, MAX_POINTS, MAX_SPEED_RAD_S, MAX_TIME_S};

use crate::input::InputError;

use crate::numerics::diagnostics::{self, Warning, WarningKind};
use crate::numerics::NumericsError;
use serde::Serialize;
use std::f64::consts::PI;
use thiserror::Error;

/// Failures of the ring model.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RingError {
    /// p̄² < 0: above the critical speed the inextensible model has no real frequency.
    #[error("ring s = {s} at {speed_rad_s} rad/s is beyond the critical speed {critical_speed_rad_s:.6} rad/s: p̄² < 0, the frequency is imaginary (growth rate {growth_rate:.6} 1/s)")]
    Unstable {
        /// Circumferential wave number s.
        s: u32,
        /// Rotation speed Ω \[rad/s\].
        speed_rad_s: f64,
        /// The critical speed of this s, where p̄ = 0 \[rad/s\].
        critical_speed_rad_s: f64,
        /// √(−p̄²): the growth rate of the unstable wave \[1/s\].
        growth_rate: f64,
    },
    /// The extensible ring's quartic has complex roots (divergence or flutter).
    #[error("extensible ring s = {s} at {speed_rad_s} rad/s has a complex frequency (growth rate {growth_rate:.6} 1/s): the ring is unstable at this speed")]
    ComplexFrequency {
        /// Circumferential wave number s.
        s: u32,
        /// Rotation speed Ω \[rad/s\].
        speed_rad_s: f64,
        /// |Im p| of the complex root: the growth rate \[1/s\].
        growth_rate: f64,
    },
    /// Wave number out of range.
    #[error("ring wave number s = {s} is out of range: allowed s >= 1")]
    WaveNumber {
        /// The wave number given.
        s: u32,
    },
    /// A numerical kernel failed.
    #[error("ring: {0}")]
    Numerics(#[from] NumericsError),
    /// Invalid settings.
    #[error(transparent)]
    Input(#[from] InputError),
}

/// Which ring model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RingModel {
    /// Eqs (25)–(41).
    Inextensible,
    /// Eqs (18)–(19).
    Extensible,
    /// Both, one after the other.
    Both,
}

crate::input::named!(RingModel { "inextensible" => Inextensible, "extensible" => Extensible, "both" => Both });

/// One travelling-wave mode of the ring at one speed: a row of `tirevib ring modes`.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct RingMode {
    /// "inextensible" or "extensible".
    pub model: &'static str,
    /// "bending" or "extensional".
    pub branch: &'static str,
    /// Circumferential wave number s.
    pub n: u32,
    /// Ω \[rad/s\].
    pub speed_rad_s: f64,
    /// Direction of travel on the tyre (rotating frame), relative to the sense of rotation.
    pub direction: Direction,
    /// |p| / 2π: frequency seen on the rotating tyre \[Hz\].
    pub f_rotating_hz: f64,
    /// |p − sΩ| / 2π: frequency seen by a fixed observer \[Hz\].
    pub f_fixed_hz: f64,
    /// Direction of travel in the space-fixed frame, relative to the sense of rotation.
    pub direction_fixed: Direction,
    /// p̄/2π \[Hz\]; for the extensible model half the difference of the pair's roots.
    pub standing_hz: f64,
    /// Ω'/Ω: speed of the nodes of the standing wave (Eq 41) over the tyre speed.
    pub node_speed_ratio: f64,
    /// Signed root p \[rad/s\] of `w = A sin(sθ + pt)`.
    pub p_rad_s: f64,
}

/// A wave number and speed at which a model has no real frequency.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Unstable {
    /// Which model: `inextensible` or `extensible`.
    pub model: &'static str,
    /// Circumferential wave number n.
    pub n: u32,
    /// Rotation speed Ω \[rad/s\].
    pub speed_rad_s: f64,
    /// The full message, as printed on stderr.
    pub message: String,
}

/// Modes for a list of wave numbers and speeds, and the combinations with no real frequency.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct RingModes {
    /// The modes found, one row per wave and speed.
    pub modes: Vec<RingMode>,
    /// The (model, n, speed) combinations with no real frequency.
    pub unstable: Vec<Unstable>,
    /// The modes whose frequencies lose digits by cancellation ([`cancellation_error`]
    /// above [`TARGET_ACCURACY`](crate::numerics::diagnostics::TARGET_ACCURACY)): empty away
    /// from the critical speeds. The ring is closed form, so nothing else can go wrong (no
    /// iteration, no linear system; the extensible quartic's roots are polished).
    pub warnings: Vec<Warning>,
}

/// The estimated relative error of a ring mode's frequencies from cancellation, the largest
/// of three:
///
/// * p̄ (inextensible only): p̄² = A − BΩ² (Eq 40) cancels near the critical speed, with an
///   absolute error of about ε(|A| + |BΩ²|), so p̄ is off by δp̄ = ε(|A| + |BΩ²|)/(2p̄);
/// * the rotating-frame root p = 2Ωs/(s²+1) ± p̄: δp = ε(|2Ωs/(s²+1)| + |p|) + δp̄, relative to
///   |p|;
/// * the fixed-frame frequency p − sΩ (the backward wave near its standing-wave speed):
///   δp + ε(|p| + |sΩ|), relative to |p − sΩ|, or to `TARGET_ACCURACY`·(|p| + |sΩ|) when it is
///   smaller: at the standing-wave speed itself the wave stands in space to the target accuracy
///   and its fixed-frame frequency is zero to round-off, which is not a loss of accuracy.
///
/// Infinite where p̄ or p is exactly zero (at the critical speed p̄ = 0 itself). Zero for s = 1,
/// the rigid translation: it has no critical speed (p̄ does not depend on Ω) and its
/// fixed-frame frequency is ±p̄ by structure (exactly 0 without a foundation).
pub fn cancellation_error(params: &RingParams, m: &RingMode) -> f64 {
    let eps = f64::EPSILON;
    let (s, omega, p) = (m.n, m.speed_rad_s, m.p_rad_s);
    if s <= 1 {
        return 0.0;
    }
    let shift = inextensible::rotating_shift(s, omega).abs();
    let (rel_pbar, dp_bar) = if m.model == "inextensible" {
        let a = inextensible::pbar_squared(params, s, 0.0).abs();
        let b = (omega * omega * inextensible::rotation_coefficient(params, s)).abs();
        let pbar = inextensible::pbar_squared(params, s, omega).max(0.0).sqrt();
        let d = if a + b == 0.0 {
            0.0
        } else {
            eps * (a + b) / (2.0 * pbar)
        };
        (if d == 0.0 { 0.0 } else { d / pbar }, d)
    } else {
        (0.0, 0.0)
    };
    let dp = eps * (shift + p.abs()) + dp_bar;
    let s_omega = (s as f64 * omega).abs();
    let d_fixed = dp + eps * (p.abs() + s_omega);
    let rel = |d: f64, x: f64| if d == 0.0 { 0.0 } else { d / x.abs() };
    // A fixed-frame frequency within the target accuracy of zero, on the scale |p| + |sΩ| of
    // the two terms it is the difference of, is a standing wave to that accuracy: its error
    // counts against that floor, not against its own (round-off) size.
    let fixed = (p - s as f64 * omega)
        .abs()
        .max(diagnostics::TARGET_ACCURACY * (p.abs() + s_omega));
    rel_pbar.max(rel(dp, p)).max(rel(d_fixed, fixed))
}

/// The warning of a ring mode whose [`cancellation_error`] exceeds the target accuracy.
fn cancellation_warning(params: &RingParams, m: &RingMode) -> Option<Warning> {
    let err = cancellation_error(params, m);
    let limit = diagnostics::TARGET_ACCURACY;
    // NaN (0/0 cannot occur, but never let a NaN pass unflagged) counts as too large.
    if err <= limit {
        return None;
    }
    Some(
        Warning::new(
            WarningKind::NearCritical,
            format!(
                "ring {} n = {} {} at {} rad/s: near a critical speed the frequencies ({:.6} Hz rotating, {:.6} Hz fixed) lose digits by cancellation (estimated relative error {err:.1e}, limit {limit:.0e})",
                m.model, m.n, m.direction, m.speed_rad_s, m.f_rotating_hz, m.f_fixed_hz
            ),
            err,
            limit,
        )
        .at(Some(m.n as i64), Some(m.speed_rad_s), Some(m.f_rotating_hz)),
    )
}

fn mode(model: &'static str, branch: &'static str, s: u32, omega: f64, p: f64, pair: [f64; 2], ratio: f64) -> RingMode {
    let fixed = p - s as f64 * omega;
    // sin(sθ + pt) travels towards −θ for p > 0: backward when the tyre spins towards +θ
    // (Ω ≥ 0), forward when it spins towards −θ (Ω < 0).
    let spin = if omega < 0.0 { -1.0 } else { 1.0 };
    let dir = |x: f64| {
        if spin * x > 0.0 {
            Direction::Backward
        } else {
            Direction::Forward
        }
    };
    RingMode {
        model,
        branch,
        n: s,
        speed_rad_s: omega,
        direction: dir(p),
        f_rotating_hz: p.abs() / (2.0 * PI),
        f_fixed_hz: fixed.abs() / (2.0 * PI),
        direction_fixed: dir(fixed),
        standing_hz: (pair[0] - pair[1]).abs() / (4.0 * PI),
        node_speed_ratio: ratio,
        p_rad_s: p,
    }
}

/// The two inextensible modes (p₊ first, then p₋; backward then forward for Ω ≥ 0, forward then
/// backward for Ω < 0) of wave number `s` at `omega`.
pub fn inextensible_modes(params: &RingParams, s: u32, omega: f64) -> Result<[RingMode; 2], RingError> {
    let r = inextensible::roots(params, s, omega)?;
    let ratio = inextensible::node_speed_ratio(s);
    Ok([
        mode("inextensible", "bending", s, omega, r[0], r, ratio),
        mode("inextensible", "bending", s, omega, r[1], r, ratio),
    ])
}

/// The four extensible modes of wave number `s` at `omega`: the bending pair, then the
/// extensional pair, each with its larger root first.
pub fn extensible_modes(params: &RingParams, s: u32, omega: f64) -> Result<[RingMode; 4], RingError> {
    let r = extensible::roots(params, s, omega)?;
    let pair = |a: f64, b: f64| if a >= b { [a, b] } else { [b, a] };
    let bend = pair(r[0].p, r[1].p);
    let ext = pair(r[2].p, r[3].p);
    // Node speed of the pair's standing wave: Ω'/Ω = 1 − (p₁ + p₂)/(2sΩ); at Ω = 0, its limit.
    let ratio = |which: usize| -> Result<f64, RingError> {
        let (om, pr) = if omega != 0.0 {
            (omega, if which == 0 { bend } else { ext })
        } else {
            let eps = 1e-7 * (bend[0].abs() + 1.0);
            let rr = extensible::roots(params, s, eps)?;
            (
                eps,
                if which == 0 {
                    [rr[0].p, rr[1].p]
                } else {
                    [rr[2].p, rr[3].p]
                },
            )
        };
        Ok(1.0 - (pr[0] + pr[1]) / (2.0 * s as f64 * om))
    };
    let (rb, re) = (ratio(0)?, ratio(1)?);
    Ok([
        mode("extensible", "bending", s, omega, bend[0], bend, rb),
        mode("extensible", "bending", s, omega, bend[1], bend, rb),
        mode("extensible", "extensional", s, omega, ext[0], ext, re),
        mode("extensible", "extensional", s, omega, ext[1], ext, re),
    ])
}

/// All modes of the settings' model(s) for its wave numbers and speeds (`tirevib ring modes`):
/// per wave number s and speed Ω, the inextensible pair p = 2Ωs/(s²+1) ± p̄ (Eqs 31, 40) and/or
/// the extensible ring's four roots of Eqs (18)–(19), rows in the order s, Ω, model. Speeds at
/// which a model has no real frequency are listed in `unstable` instead of producing NaN.
///
/// ```
/// use tirevib::ring::{self, RingModel, RingParams, RingSettings};
/// let params = RingParams::new(0.3, 0.01, 1100.0, 0.5e9, 2.0e5, 2.0e6)?;
/// let settings = RingSettings::default().speeds_rad_s(&[0.0])?.n([2])?.model(RingModel::Inextensible);
/// let modes = ring::modes(&params, &settings)?.modes;
/// assert_eq!(modes.len(), 2); // backward and forward, equal at rest
/// assert!((modes[0].f_rotating_hz - modes[1].f_rotating_hz).abs() < 1e-9);
/// # Ok::<(), tirevib::Error>(())
/// ```
pub fn modes(params: &RingParams, settings: &RingSettings) -> Result<RingModes, RingError> {
    let (ns, speeds, model) = (settings.get_n(), settings.get_speeds_rad_s(), settings.get_model());
    let mut out = RingModes::default();
    let want_in = matches!(model, RingModel::Inextensible | RingModel::Both);
    let want_ex = matches!(model, RingModel::Extensible | RingModel::Both);
    for &s in ns {
        inextensible::check_s(s)?;
        for &omega in speeds {
            if want_in {
                match inextensible_modes(params, s, omega) {
                    Ok(m) => out.modes.extend(m),
                    Err(e @ RingError::Unstable { .. }) => out.unstable.push(Unstable {
                        model: "inextensible",
                        n: s,
                        speed_rad_s: omega,
                        message: e.to_string(),
                    }),
                    Err(e) => return Err(e),
                }
            }
            if want_ex {
                match extensible_modes(params, s, omega) {
                    Ok(m) => out.modes.extend(m),
                    Err(e @ RingError::ComplexFrequency { .. }) => out.unstable.push(Unstable {
                        model: "extensible",
                        n: s,
                        speed_rad_s: omega,
                        message: e.to_string(),
                    }),
                    Err(e) => return Err(e),
                }
            }
        }
    }
    out.warnings = out
        .modes
        .iter()
        .filter_map(|m| cancellation_warning(params, m))
        .collect();
    Ok(out)
}

/// Critical speeds of one wave number. A speed that does not exist (with the spin tension) is
/// `None` (JSON `null`, an empty CSV cell) and `note` says why; `note` is absent in the paper's
/// form, where both speeds exist for every s ≥ 2.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct CriticalSpeed {
    /// Circumferential wave number n.
    pub n: u32,
    /// Speed at which p̄ = 0 (loss of stability of the inextensible model) \[rad/s\].
    pub instability_rad_s: Option<f64>,
    /// Speed at which the backward wave is stationary in space \[rad/s\].
    pub standing_wave_rad_s: Option<f64>,
    /// The standing-wave speed as a tread speed a Ω \[km/h\].
    pub standing_wave_kmh: Option<f64>,
    /// p̄ at rest \[Hz\].
    pub f0_hz: f64,
    /// Why a speed is missing (only with the spin tension).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<&'static str>,
}

/// Why the ring with the spin tension has no critical speed (the `note` of its rows).
pub const NO_CRITICAL_SPEED: &str = "none with the spin tension: pbar^2 = A + Omega^2 s^2 (s^2-1)^2/(s^2+1)^2 grows with the speed, so pbar never reaches 0 and the backward wave never stands still in space";

/// Critical speeds for every s ≥ 2 of the settings' wave numbers (s = 1 has none;
/// `tirevib ring critical-speeds`; the speeds and the model of the settings are not used):
/// Ω_c where p̄ = 0 (Eq 40) and the speed where the backward wave stands still in space
/// (p̄ = sΩ(s²−1)/(s²+1), Eqs 31, 33). In the paper's form both speeds exist for every s ≥ 2;
/// with the spin tension neither does, and each row says so in `note`.
pub fn critical_speeds(params: &RingParams, settings: &RingSettings) -> Vec<CriticalSpeed> {
    settings
        .get_n()
        .iter()
        .filter(|&&s| s >= 2)
        .map(|&s| {
            let c = inextensible::critical_speed(params, s);
            let w = inextensible::standing_wave_speed(params, s);
            CriticalSpeed {
                n: s,
                instability_rad_s: c,
                standing_wave_rad_s: w,
                standing_wave_kmh: w.map(|w| w * params.radius * 3.6),
                f0_hz: inextensible::pbar_squared(params, s, 0.0).sqrt() / (2.0 * PI),
                note: (c.is_none() || w.is_none()).then_some(NO_CRITICAL_SPEED),
            }
        })
        .collect()
}

/// The Newton correction of a critical speed, relative to the speed: for the instability
/// speed (`standing = false`) the zero of p̄²(Ω) = A − BΩ², δΩ/Ω = p̄²(Ω)/(2BΩ²); for the
/// standing-wave speed (`standing = true`) the zero of g(Ω) = p̄² − (s r Ω)² = A − (B + s²r²)Ω²
/// (r = (s²−1)/(s²+1)), δΩ/Ω = g(Ω)/(2(B + s²r²)Ω²). About ε at a computed critical speed
/// (the closed forms are sums of non-negative terms, nothing cancels); the measure of
/// [`critical_speeds_checked`]'s warnings, above [`TARGET_ACCURACY`](diagnostics::TARGET_ACCURACY)
/// the speed does not solve its own equation to six digits. Infinite (flagged) when the speed
/// or a term is not finite.
pub fn critical_speed_correction(params: &RingParams, s: u32, omega: f64, standing: bool) -> f64 {
    let b = inextensible::rotation_coefficient(params, s);
    let sr2 = if standing {
        (s as f64 * inextensible::node_speed_ratio(s)).powi(2)
    } else {
        0.0
    };
    let g = inextensible::pbar_squared(params, s, omega) - sr2 * omega * omega;
    let slope = 2.0 * (b + sr2) * omega * omega;
    let c = (g / slope).abs();
    if c.is_finite() {
        c
    } else {
        f64::INFINITY
    }
}

/// [`critical_speeds`] and the warnings of the speeds that do not solve their own equation
/// to [`TARGET_ACCURACY`](diagnostics::TARGET_ACCURACY) ([`critical_speed_correction`], kind
/// `residual`): empty for every valid ring (the check guards against overflow and against
/// changes of the closed forms).
pub fn critical_speeds_checked(params: &RingParams, settings: &RingSettings) -> (Vec<CriticalSpeed>, Vec<Warning>) {
    let rows = critical_speeds(params, settings);
    let limit = diagnostics::TARGET_ACCURACY;
    let mut warnings = Vec::new();
    for r in &rows {
        for (speed, standing, what) in [
            (r.instability_rad_s, false, "instability speed (pbar = 0)"),
            (r.standing_wave_rad_s, true, "standing-wave speed"),
        ] {
            let Some(omega) = speed else { continue };
            let c = critical_speed_correction(params, r.n, omega, standing);
            let w = Warning::above(WarningKind::Residual, c, limit, || {
                format!(
                    "ring n = {}: the {what} {omega} rad/s does not solve its equation (relative Newton correction {c:.1e}, limit {limit:.0e})",
                    r.n
                )
            });
            warnings.extend(w.map(|w| w.at(Some(r.n as i64), Some(omega), None)));
        }
    }
    (rows, warnings)
}

/// One point of a ring mode shape in the space-fixed frame.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ShapePoint {
    /// φ \[deg\], space-fixed.
    pub phi_deg: f64,
    /// Radial displacement w.
    pub w: f64,
    /// Tangential displacement v (inextensible: a ψ' = −w, so v = A/s cos(…) per wave).
    pub v: f64,
}

/// The standing wave of Eq (39), w = 2A sin(s[φ − Ω't]) cos(p̄t), with A = 1/2 (unit peak), and
/// its inextensible tangential displacement v, at the settings' time on its angles from 0° to
/// 360° (`tirevib ring shape`).
pub fn shape(params: &RingParams, settings: &ShapeSettings) -> Result<Vec<ShapePoint>, RingError> {
    let (s, omega, t, points) = (
        settings.get_n(),
        settings.get_speed_rad_s(),
        settings.get_time_s(),
        settings.get_points(),
    );
    inextensible::pbar(params, s, omega)?;
    let sf = s as f64;
    let ratio = inextensible::node_speed_ratio(s);
    let c = (inextensible::pbar(params, s, omega)? * t).cos();
    (0..points)
        .map(|k| {
            let phi = 2.0 * PI * k as f64 / (points.max(2) - 1) as f64;
            // w = sin(arg) cos(p̄t)  =>  v = −∫ w dθ (inextensible, a ψ' = −w) = cos(arg) cos(p̄t) / s.
            let arg = sf * (phi - ratio * omega * t);
            Ok(ShapePoint {
                phi_deg: phi.to_degrees(),
                w: inextensible::standing_wave(params, s, omega, 0.5, phi, t)?,
                v: arg.cos() * c / sf,
            })
        })
        .collect()
}

/// One point of the ring's Campbell diagram: a row of the report's `ring_campbell` data.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct CampbellPoint {
    /// Circumferential wave number s.
    pub n: u32,
    /// Ω \[rad/s\].
    pub speed_rad_s: f64,
    /// Direction of travel on the tyre, relative to the sense of rotation.
    pub direction: Direction,
    /// |p| / 2π \[Hz\] (rotating frame).
    pub f_rotating_hz: f64,
    /// |p − sΩ| / 2π \[Hz\] (space-fixed frame).
    pub f_fixed_hz: f64,
    /// Direction of travel in the space-fixed frame.
    pub direction_fixed: Direction,
}

/// The inextensible ring's Campbell diagram (Eqs 31, 33, 40): for every wave number and speed of
/// the settings, in that order, the two waves p₊ (first) and p₋, in the rotating and the fixed
/// frame. Speeds beyond a wave number's critical speed (no real frequency) have no points and
/// are listed in `unstable`; points that lose digits near a critical speed are flagged in
/// `warnings` (as [`modes`]). The settings' model is not used.
pub fn campbell(params: &RingParams, settings: &RingSettings) -> Result<RingCampbell, RingError> {
    let mut out = RingCampbell::default();
    for &s in settings.get_n() {
        for &omega in settings.get_speeds_rad_s() {
            match inextensible_modes(params, s, omega) {
                Ok(m) => {
                    out.warnings
                        .extend(m.iter().filter_map(|mode| cancellation_warning(params, mode)));
                    out.points.extend(m.iter().map(|mode| CampbellPoint {
                        n: s,
                        speed_rad_s: omega,
                        direction: mode.direction,
                        f_rotating_hz: mode.f_rotating_hz,
                        f_fixed_hz: mode.f_fixed_hz,
                        direction_fixed: mode.direction_fixed,
                    }))
                }
                Err(e @ RingError::Unstable { .. }) => out.unstable.push(Unstable {
                    model: "inextensible",
                    n: s,
                    speed_rad_s: omega,
                    message: e.to_string(),
                }),
                Err(e) => return Err(e),
            }
        }
    }
    Ok(out)
}

/// The points of [`campbell`] and the (n, speed) pairs without a real frequency.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct RingCampbell {
    /// Two points per stable (n, speed), p₊ first.
    pub points: Vec<CampbellPoint>,
    /// The (n, speed) pairs beyond the critical speed.
    pub unstable: Vec<Unstable>,
    /// The points whose frequencies lose digits by cancellation near a critical speed (the
    /// measure of [`RingModes::warnings`], [`cancellation_error`]); not part of the points'
    /// own JSON.
    #[serde(skip)]
    pub warnings: Vec<Warning>,
}
