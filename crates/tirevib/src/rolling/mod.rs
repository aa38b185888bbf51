//! Loaded rolling tyre with a contact patch (`rolling-contact-patch.txt`).
//!
//! In-plane vibration of the tread about steady rolling at speed Ω, in the Eulerian angle
//! α = φ + Ωt − π/2 (space-fixed; the material moves towards +α for Ω > 0). With
//! V_vib = e^{iωt} X(α) and m = ρr³ the tangential displacement obeys (3.4)
//!
//! `a0 X⁗ + 2imΩω X‴ + (a1 − mω²) X″ + 2imΩω X′ + (a2 + mω²) X = 0`
//!
//! on the free arc [α2, α1 + 2π] (length L = 2π − Δα) with X = X′ = 0 at both patch edges
//! (3.5): a clamped–clamped gyroscopic arc. Frequencies are in rad/s inside, Hz for users;
//! only ω > 0 is reported (ω → −ω is complex conjugation of the mode).
//!
//! * [`quartic`] — (3.6), its roots, the discriminant D (closed form, D4 corrected) and its
//!   zeros in ω.
//! * [`frequency`] — the paper's f (3.9) and the spurious-free F = M e^{imΩωL/a0}, M the 2×2
//!   minor of the transfer matrix over the free arc (real for real ω, only the true zeros);
//!   natural frequencies below f_max.
//! * [`shape`](mod@shape) — X(α) in the basis (3.7)/(3.8), or the confluent basis (3.11) at multiple
//!   roots; radial displacement U_vib = −X′ from linearised inextensibility.
//! * [`special`] — the special point of two double roots (3.10)–(3.14), Remarks 3 and 4.
//! * [`unloaded`] — the free ring X = e^{inα}: forward/backward frequencies per n.
//! * `campbell` — loaded and unloaded branches versus speed, tracking and veering.
//! * [`identify`] — a0, a1, a2 from unloaded non-rotating frequencies (Remark 1).
//!
//! Patch placement: α1 = −π − Δα/2, α2 = −π + Δα/2 (centred at α = −π ≡ π); α1 changes only
//! the phase of f, nothing else.
//!
//! Errata and notes (beyond `ERRATA.md`, all tested): with (3.13) as printed the fourth row of
//! (3.12) gives −f e^{−(2p1+2p3)(α1+2π)} (the paper says +f…; a sign of G5*); the paper's f
//! (3.9) equals −e^{(Σp)α2} V M, V = Π_{i<j}(p_j − p_i); the rounded ρ = 4.70584 kg/m,
//! r = 0.3169 m of the issue give 92.019944 Hz and 174.03712 km/h, so the preset keeps the
//! digits deduced from the special point.

pub(crate) mod campbell;
pub mod frequency;
pub mod identify;
mod params;
pub mod quartic;
mod settings;
pub mod shape;
pub mod special;
pub mod unloaded;

pub use crate::labels::Direction;
pub use campbell::{Campbell, CampbellPoint, Veering};
pub use params::RollingParams;
pub use settings::{RollingSettings, ShapeSettings, Which, MAX_FMAX_HZ, MAX_POINTS, MAX_SPEED_RAD_S};
pub use special::{special_point, special_point_checked};

use crate::input::InputError;
use crate::numerics::diagnostics::Warning;
use crate::numerics::NumericsError;
use serde::Serialize;
use std::f64::consts::PI;
use thiserror::Error;

/// Failures of the rolling-tyre model.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RollingError {
    /// The frequency function is not finite (overflow for extreme inputs).
    #[error("rolling: frequency function is not finite at omega = {omega} rad/s, speed = {speed} rad/s")]
    NonFinite {
        /// Angular frequency ω \[rad/s\].
        omega: f64,
        /// Rolling speed Ω \[rad/s\].
        speed: f64,
    },
    /// The coefficients admit no real special point (Eq 3.10 gives ω*² or Ω*² not positive).
    #[error("rolling: no real special point of two double roots for a0 = {a0}, a1 = {a1}, a2 = {a2}: omega*^2 = (a0 - a2)/(rho r^3) = {omega_sq:e} and Omega*^2 = a0 (3 a0 - a1 - a2)/(rho r^3 (a0 - a2)) = {speed_sq:e} must both be finite and > 0")]
    NoSpecialPoint {
        /// The `a0` of the tyre \[N m\].
        a0: f64,
        /// The `a1` of the tyre \[N m\].
        a1: f64,
        /// The `a2` of the tyre \[N m\].
        a2: f64,
        /// ω*² from the coefficients (Eq 3.10) \[rad²/s²\].
        omega_sq: f64,
        /// Ω*² from the coefficients (Eq 3.10) \[rad²/s²\].
        speed_sq: f64,
    },
    /// Identification needs at least three distinct wave numbers.
    #[error("rolling identify: need frequencies for at least 3 distinct wave numbers n, got {distinct_n}")]
    TooFewFrequencies {
        /// How many distinct wave numbers were given.
        distinct_n: usize,
    },
    /// A measured frequency is not positive.
    #[error("rolling identify: frequency for n = {n} is {f_hz} Hz: allowed > 0")]
    BadFrequency {
        /// Wave number n of the measurement.
        n: u32,
        /// The frequency given \[Hz\].
        f_hz: f64,
    },
    /// A numerical kernel failed.
    #[error("rolling: {0}")]
    Numerics(#[from] NumericsError),
    /// Invalid settings.
    #[error(transparent)]
    Input(#[from] InputError),
}

/// One natural frequency of the loaded or the unloaded tyre at one speed: a row of `tirevib
/// rolling modes` (space-fixed frame, Eulerian α).
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct RollingMode {
    /// Ω \[rad/s\].
    pub speed_rad_s: f64,
    /// The tread speed r Ω \[km/h\].
    pub speed_kmh: f64,
    /// Natural frequency \[Hz\].
    pub f_hz: f64,
    /// The same as an angular frequency ω = 2π f \[rad/s\].
    pub omega_rad_s: f64,
    /// With the contact patch (zeros of F, Eqs 3.8–3.9) or the free ring.
    pub loaded: bool,
    /// Wave number (unloaded modes only; `null` in JSON for loaded ones).
    pub n: Option<u32>,
    /// Direction relative to the rotation (unloaded modes only).
    pub direction: Option<Direction>,
}

/// The natural frequencies 0 < f ≤ f_max at every speed of the settings (`tirevib rolling
/// modes`): per speed, the loaded tyre's (zeros of the spurious-free frequency function F,
/// Eqs 3.8–3.9, ascending) then the unloaded ring's (n = 0, 1, 2, …), as the settings' `which`
/// asks.
///
/// ```
/// use tirevib::rolling::{self, RollingSettings, Which};
/// let params = *tirevib::tyre::preset("input-i")?.tyre.rolling()?;
/// let settings = RollingSettings::default().speeds_rad_s(&[0.0])?.fmax_hz(100.0)?.which(Which::Loaded);
/// let modes = rolling::modes(&params, &settings)?;
/// assert!(modes.iter().all(|m| m.loaded && m.f_hz > 0.0 && m.f_hz <= 100.0));
/// # Ok::<(), tirevib::Error>(())
/// ```
pub fn modes(params: &RollingParams, settings: &RollingSettings) -> Result<Vec<RollingMode>, RollingError> {
    Ok(modes_checked(params, settings)?.0)
}

/// [`modes`] and the warnings of the loaded natural frequencies' numerical health
/// ([`frequency::natural_frequencies_checked`] at every speed; the unloaded ring's are closed
/// forms): empty when every frequency is trustworthy. The `warnings` of `tirevib rolling modes`.
///
/// ```
/// use tirevib::rolling::{self, RollingSettings};
/// let params = *tirevib::tyre::preset("input-i")?.tyre.rolling()?;
/// let settings = RollingSettings::default().speeds_rad_s(&[0.0, 100.0])?.fmax_hz(200.0)?;
/// let (modes, warnings) = rolling::modes_checked(&params, &settings)?;
/// assert!(!modes.is_empty() && warnings.is_empty());
/// # Ok::<(), tirevib::Error>(())
/// ```
pub fn modes_checked(
    params: &RollingParams,
    settings: &RollingSettings,
) -> Result<(Vec<RollingMode>, Vec<Warning>), RollingError> {
    let om_max = settings.get_omega_max_rad_s();
    let which = settings.get_which();
    let mut rows = Vec::new();
    let mut warnings = Vec::new();
    for &s in settings.get_speeds_rad_s() {
        if which != Which::Unloaded {
            let (roots, w) = frequency::natural_frequencies_checked(params, s, om_max)?;
            warnings.extend(w);
            for w in roots {
                rows.push(RollingMode {
                    speed_rad_s: s,
                    speed_kmh: params.speed_kmh(s),
                    f_hz: w / (2.0 * PI),
                    omega_rad_s: w,
                    loaded: true,
                    n: None,
                    direction: None,
                });
            }
        }
        if which != Which::Loaded {
            for m in unloaded::modes(params, s, om_max) {
                rows.push(RollingMode {
                    speed_rad_s: s,
                    speed_kmh: params.speed_kmh(s),
                    f_hz: m.omega / (2.0 * PI),
                    omega_rad_s: m.omega,
                    loaded: false,
                    n: Some(m.n),
                    direction: Some(m.direction),
                });
            }
        }
    }
    Ok((rows, warnings))
}

/// The Campbell diagram over the settings' speeds up to its f_max (`tirevib rolling campbell`):
/// tracked loaded branches `L1`, `L2`, … with their veering points, and the unloaded branches
/// (see `campbell`). The settings' `which` is not used.
pub fn campbell(params: &RollingParams, settings: &RollingSettings) -> Result<campbell::Campbell, RollingError> {
    campbell::campbell(params, settings.get_speeds_rad_s(), settings.get_omega_max_rad_s())
}

/// The zeros of the discriminant D(ω) of the quartic (3.6) (Appendix D) in (0, ω_max] at the
/// first speed of the settings \[rad/s, ascending\] (`tirevib rolling discriminant`): where two
/// roots p of (3.6) coincide.
pub fn discriminant(params: &RollingParams, settings: &RollingSettings) -> Result<Vec<f64>, RollingError> {
    Ok(quartic::discriminant_zeros(
        params,
        settings.get_speeds_rad_s()[0],
        settings.get_omega_max_rad_s(),
    )?)
}

/// [`discriminant`] and the warnings of its zeros' numerical health
/// ([`quartic::discriminant_zeros_checked`]): empty when every zero is trustworthy. The
/// `warnings` of `tirevib rolling discriminant`.
///
/// ```
/// use tirevib::rolling::{self, RollingSettings};
/// let params = *tirevib::tyre::preset("input-i")?.tyre.rolling()?;
/// let settings = RollingSettings::default().speeds_rad_s(&[154.0])?.fmax_hz(200.0)?;
/// let (zeros, warnings) = rolling::discriminant_checked(&params, &settings)?;
/// assert!(!zeros.is_empty() && warnings.is_empty());
/// # Ok::<(), tirevib::Error>(())
/// ```
pub fn discriminant_checked(
    params: &RollingParams,
    settings: &RollingSettings,
) -> Result<(Vec<f64>, Vec<Warning>), RollingError> {
    Ok(quartic::discriminant_zeros_checked(
        params,
        settings.get_speeds_rad_s()[0],
        settings.get_omega_max_rad_s(),
    )?)
}

/// The mode shape X(α) at the settings' speed and frequency (Eqs 3.7, 3.8, or the confluent
/// basis 3.11 at multiple roots; `tirevib rolling shape`); sample it with
/// [`Shape::sample`](shape::Shape::sample)`(settings.get_points())`. Its `bc_residual` says how
/// far the frequency is from a natural one.
pub fn shape(params: &RollingParams, settings: &ShapeSettings) -> Result<shape::Shape, RollingError> {
    shape::mode_shape(params, 2.0 * PI * settings.get_f_hz(), settings.get_speed_rad_s())
}

/// [`shape()`] and the warning of its numerical health: a `residual` warning when its
/// `bc_residual` (σ_min/σ_max of the boundary-condition matrix) is above
/// [`MAX_SHAPE_RESIDUAL`](crate::numerics::diagnostics::MAX_SHAPE_RESIDUAL), i.e. the
/// frequency is not a natural frequency at the speed to six digits.
pub fn shape_checked(
    params: &RollingParams,
    settings: &ShapeSettings,
) -> Result<(shape::Shape, Vec<Warning>), RollingError> {
    use crate::numerics::diagnostics::{WarningKind, MAX_SHAPE_RESIDUAL};
    let s = shape(params, settings)?;
    let (speed, f_hz) = (settings.get_speed_rad_s(), settings.get_f_hz());
    let r = s.bc_residual;
    let warnings = Warning::above(WarningKind::Residual, r, MAX_SHAPE_RESIDUAL, || {
        format!(
            "{f_hz} Hz is not a natural frequency at {speed} rad/s (boundary-condition residual {r:.3e}); the shape is the best approximate solution"
        )
    })
    .map(|w| w.at(None, Some(speed), Some(f_hz)));
    Ok((s, warnings.into_iter().collect()))
}

/// The paper's Input I (the `input-i` preset), for tests.
#[cfg(test)]
pub(crate) fn input_i() -> RollingParams {
    *crate::tyre::preset("input-i").unwrap().tyre.rolling().unwrap()
}
