//! Rotating cylindrical shell with free edges (`shell-free-edges-rotating.txt`).
//!
//! Equations of motion (1)–(11) with the elastic foundation (k_z, k_φ), inflation pressure p0,
//! axial pre-tension N_x,i, hoop tension N_φ,i = ρha²Ω² + a p0, Coriolis and centrifugal terms,
//! and free edges at x = ±L/2, solved exactly:
//!
//! * `coeffs`: the nondimensional 3×3 matrix of Eq (15) (x-row negated, symmetric), its
//!   determinant as a quartic in s = α² (Eq 16), null vectors from the adjugate.
//! * `charfn`: the spurious-free real characteristic function F(ω) = det B / det Y₀ per
//!   parity (symmetric / antisymmetric halves of the 8×8 problem), one general complex
//!   formulation for all eight root types of Table 1, scaled hyperbolic functions.
//! * [`spectrum`](fn@spectrum): coarse sign-change scan + Brent, rigid modes at ω = 0 by a sign
//!   test in λ = ω², labels n, m, parity, direction, root type, kind.
//! * `shape`: mode shapes U, V, W(x), the field u, v, w(x, φ, t), energy shares, edge
//!   residuals.
//! * `campbell`: frequencies against speed, branches tracked by MAC.
//! * [`ritz`]: an independent Legendre Rayleigh–Ritz solver of the same model.
//! * `verify`: the exact spectrum against Ritz at run time — missed modes
//!   recovered from Ritz brackets, complex eigenvalues of the paper form refined exactly.
//!
//! ## Conventions
//! Displacements are u = U(x) cos(nφ + ωt), v = V(x) sin(nφ + ωt), w = W(x) cos(nφ + ωt)
//! (Eqs 12–14) with φ fixed to the shell (co-rotating frame). ω is signed: with Ω > 0 a mode at
//! ω < 0 travels towards +φ, with the rotation (forward); ω > 0 is backward (paper, Section 2).
//! The space-fixed frame has φ_fixed = φ + Ωt, so f_fixed = |ω − nΩ|/(2π). At Ω = 0, and for
//! n = 0 at any speed (the Coriolis coupling then only flips the sign of V), ±ω are the same
//! standing mode, listed once with ω ≥ 0. `f_hz` = |ω|/(2π) is the rotating-frame frequency.
//!
//! ## Edge conditions
//! `edge_conditions = "paper"`: Eqs (26)–(29) as printed (with N_x,i ≠ 0 a follower axial
//! load). `"natural"`: the energy's natural conditions for a dead axial load (ERRATA), in the
//! nondimensional form (′ = a d/dx, n_x = N_x,i/K, β = h²/12a²):
//! N_x: (1+n_x)U′ + μW + μnV; M_x unchanged; V_xz: W‴ − ((2−μ)n² + n_x/β)W′ − nV′;
//! T_xφ: nU − (1 + β + 2n_x/(1−μ))V′ − 2βnW′.
//!
//! ## Shell theory
//! `theory = "paper"` (default): the paper's Love-type operators (2)–(10) and conditions
//! (26)–(29). `"sanders"` (beyond the paper): the Sanders–Koiter twist, which vanishes for
//! rigid-body motions (the paper's gives the n = 1 tilt a restoring force); everything else is
//! the same. The changed matrix entries and edge resultants are derived in `coeffs`; see
//! [`Theory`].
//!
//! ## Errata used
//! Eq (6)'s trailing "v" is the factor (k_φa² + N_φ,i)/a²; Eq (15) is symmetric only after
//! negating the x-row; the α = 0 spurious point at f = n c_T/(2πa) and the degenerate null
//! vectors are removed by construction (see `charfn`); the n = 1 rigid translation at Ω = 0
//! is a double zero in ω, found as a simple zero in λ.

pub(crate) mod campbell;
pub(crate) mod charfn;
pub(crate) mod coeffs;
mod params;
pub mod ritz;
mod settings;
pub(crate) mod shape;
mod spectrum;
pub(crate) mod verify;

pub use crate::labels::{Direction, Parity};
pub use campbell::CampbellPoint;
pub use charfn::{characteristic, RootSet};
pub use coeffs::{Coeffs, Freq};
pub use params::{EdgeConditions, ShellParams, Theory};
pub use settings::{
    ShapeSettings, ShellSettings, MAX_FMAX_HZ, MAX_PHI_POINTS, MAX_POINTS, MAX_SPEED_RAD_S, MAX_TIME_S, MIN_FMAX_HZ,
};
pub use shape::{EnergyShares, FieldPoint, ModeShape, ShapePoint};
pub use spectrum::{scan_points, spectrum, spectrum_checked, MAX_SCAN_POINTS};
pub use verify::{verify, ComplexMode, Recovered, Verification};

use crate::input::InputError;
use crate::numerics::diagnostics::Warning;
use crate::numerics::NumericsError;
use serde::Serialize;
use thiserror::Error;

/// Largest circumferential wave number accepted.
pub const MAX_N: u32 = 200;

/// Failures of the shell model.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ShellError {
    /// Invalid shell parameters.
    #[error(transparent)]
    Input(#[from] InputError),
    /// fmax out of range.
    #[error("shell: fmax = {fmax_hz} Hz is out of range: allowed (0, 1e6] Hz")]
    Fmax {
        /// The limit given \[Hz\].
        fmax_hz: f64,
    },
    /// Non-finite speed.
    #[error("shell: speed = {speed_rad_s} rad/s is not a finite number")]
    Speed {
        /// The speed given \[rad/s\].
        speed_rad_s: f64,
    },
    /// Wave number too large.
    #[error("shell: wave number n = {n} is out of range: allowed 0..={MAX_N}")]
    WaveNumber {
        /// The wave number given.
        n: u32,
    },
    /// No mode matches a request.
    #[error("shell: no {parity} mode n = {n}, m = {m} ({direction}) below {fmax_hz} Hz at {speed_rad_s} rad/s")]
    NoSuchMode {
        /// Circumferential wave number n asked for.
        n: u32,
        /// Axial index m asked for.
        m: i32,
        /// Parity asked for.
        parity: String,
        /// Direction asked for.
        direction: String,
        /// Rotation speed Ω \[rad/s\].
        speed_rad_s: f64,
        /// The search limit \[Hz\].
        fmax_hz: f64,
    },
    /// The independent solver failed during `--verify`.
    #[error("shell verify: {message}")]
    Verify {
        /// The independent solver's error.
        message: String,
    },
    /// `--verify` found a difference between the exact and the independent solver.
    #[error("shell verify: exact and Ritz spectra differ: {details}")]
    VerifyFailed {
        /// Which modes differ, and by how much.
        details: String,
    },
    /// A numerical kernel failed.
    #[error("shell: {0}")]
    Numerics(#[from] NumericsError),
}

/// Character of a mode from its kinetic energy shares (see the README): in-plane when the
/// axial and tangential motion not tied to w by the inextensional relation |V| = |W|/n
/// carries more kinetic energy than the radial motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Kind {
    /// Radial (bending-type: Rayleigh, Love and higher axial) motion dominates.
    #[serde(rename = "bending")]
    Bending,
    /// Longitudinal/torsional in-plane motion dominates.
    #[serde(rename = "in-plane")]
    InPlane,
    /// No strain energy (rigid-body motion, f_fixed = 0).
    #[serde(rename = "rigid")]
    Rigid,
}

/// An all-zero row (its column names give the header of an empty table).
impl Default for ShellMode {
    fn default() -> Self {
        ShellMode {
            n: 0,
            m: 0,
            parity: Parity::Symmetric,
            speed_rad_s: 0.0,
            direction: Direction::Standing,
            f_hz: 0.0,
            f_fixed_hz: 0.0,
            omega_rad_s: 0.0,
            root_type: 0,
            kind: Kind::Bending,
            bending_share: 0.0,
            w_share: 0.0,
        }
    }
}

/// One natural mode at one speed: a row of `tirevib shell modes`.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ShellMode {
    /// Circumferential wave number n.
    pub n: u32,
    /// Axial index m (−1 lowest symmetric/Rayleigh, 0 lowest antisymmetric/Love, …).
    pub m: i32,
    /// Symmetric or antisymmetric about the mid-plane.
    pub parity: Parity,
    /// Ω \[rad/s\].
    pub speed_rad_s: f64,
    /// Forward or backward relative to the spin (standing at Ω = 0).
    pub direction: Direction,
    /// Rotating-frame frequency |ω|/2π \[Hz\].
    pub f_hz: f64,
    /// Space-fixed frequency |ω − nΩ|/2π \[Hz\].
    pub f_fixed_hz: f64,
    /// Signed co-rotating angular frequency ω \[rad/s\] of Eqs (12)–(14).
    pub omega_rad_s: f64,
    /// Root type 1–8 of Table 1 at this frequency (0: a combination not in the table).
    pub root_type: u8,
    /// Bending, or in-plane (axial or circumferential) dominated.
    pub kind: Kind,
    /// Bending share of the strain energy.
    pub bending_share: f64,
    /// Kinetic energy share of the radial motion w.
    pub w_share: f64,
}

/// The exact spectrum at every speed of the settings (`tirevib shell modes`): per speed, the
/// zeros of the spurious-free characteristic function F(ω) (Eqs 26–35) of every wave number
/// and parity below f_max, labelled as [`spectrum`](fn@spectrum) does; rows in the order speed,
/// then the spectrum's order.
///
/// ```
/// use tirevib::shell::{self, ShellSettings};
/// let params = *tirevib::tyre::preset("shell-example")?.tyre.shell()?;
/// let settings = ShellSettings::default().n([9])?.fmax_hz(500.0)?;
/// let love = shell::modes(&params, &settings)?.into_iter().find(|m| m.m == 0).unwrap();
/// assert!((love.f_hz - 455.16).abs() < 0.01); // Table 2 of the paper
/// # Ok::<(), tirevib::Error>(())
/// ```
pub fn modes(params: &ShellParams, settings: &ShellSettings) -> Result<Vec<ShellMode>, ShellError> {
    Ok(modes_checked(params, settings)?.0)
}

/// [`modes`] and the warnings of their numerical health ([`spectrum_checked`] at every
/// speed; see [`diagnostics`](crate::numerics::diagnostics)): empty when every mode is
/// trustworthy. The `warnings` of `tirevib shell modes`.
///
/// ```
/// use tirevib::shell::{self, ShellSettings};
/// let params = *tirevib::tyre::preset("shell-example")?.tyre.shell()?;
/// let settings = ShellSettings::default().n([9])?.fmax_hz(500.0)?;
/// let (modes, warnings) = shell::modes_checked(&params, &settings)?;
/// assert!(!modes.is_empty() && warnings.is_empty());
/// # Ok::<(), tirevib::Error>(())
/// ```
pub fn modes_checked(
    params: &ShellParams,
    settings: &ShellSettings,
) -> Result<(Vec<ShellMode>, Vec<Warning>), ShellError> {
    let (mut out, mut warnings) = (Vec::new(), Vec::new());
    for &s in settings.get_speeds_rad_s() {
        let (m, w) = spectrum_checked(params, settings.get_n(), s, settings.get_fmax_hz())?;
        out.extend(m);
        warnings.extend(w);
    }
    Ok((out, warnings))
}

/// The verification of the spectrum at one speed (an entry of `verify` in the JSON of
/// `tirevib shell modes --verify`).
#[derive(Debug, Clone, Serialize)]
pub struct SpeedVerification {
    /// Ω \[rad/s\].
    pub speed_rad_s: f64,
    /// The comparison with the Rayleigh–Ritz solver at this speed.
    pub verification: Verification,
}

/// The spectrum checked against the independent Rayleigh–Ritz solver, and the checks.
#[derive(Debug, Clone)]
pub struct VerifiedModes {
    /// The modes, with those the scan missed recovered from Ritz brackets.
    pub modes: Vec<ShellMode>,
    /// One verification per speed, in the settings' order.
    pub checks: Vec<SpeedVerification>,
    /// The warnings of the scanned spectra's numerical health (as [`modes_checked`]).
    pub warnings: Vec<Warning>,
}

/// [`modes`] checked against the Rayleigh–Ritz solver at every speed (`tirevib shell modes
/// --verify`, see [`verify`](fn@verify)): modes the scan missed are recovered from Ritz
/// brackets, complex eigenvalues of the paper form are refined exactly and reported, and any
/// remaining missing or extra mode or a relative difference above 1e-5 is an error
/// ([`ShellError::VerifyFailed`], at the first speed that has one).
pub fn verified_modes(params: &ShellParams, settings: &ShellSettings) -> Result<VerifiedModes, ShellError> {
    let (ns, fmax) = (settings.get_n(), settings.get_fmax_hz());
    let mut out = VerifiedModes {
        modes: Vec::new(),
        checks: Vec::new(),
        warnings: Vec::new(),
    };
    for &s in settings.get_speeds_rad_s() {
        let (mut m, w) = spectrum_checked(params, ns, s, fmax)?;
        out.warnings.extend(w);
        let v = verify(params, &mut m, ns, s, fmax)?;
        if !v.mismatches.is_empty() {
            return Err(ShellError::VerifyFailed {
                details: v.mismatches.join("; "),
            });
        }
        out.modes.extend(m);
        out.checks.push(SpeedVerification {
            speed_rad_s: s,
            verification: v,
        });
    }
    Ok(out)
}

/// The Campbell diagram over the settings' speeds (`tirevib shell campbell`): the spectrum of
/// every wave number at each speed, branches tracked by the MAC of their mode shapes between
/// successive speeds (see `campbell`).
pub fn campbell(params: &ShellParams, settings: &ShellSettings) -> Result<Vec<CampbellPoint>, ShellError> {
    Ok(campbell_checked(params, settings)?.0)
}

/// [`campbell`](fn@campbell) and the warnings of the spectra behind it (as
/// [`modes_checked`]; the `warnings` of `tirevib shell campbell`).
pub fn campbell_checked(
    params: &ShellParams,
    settings: &ShellSettings,
) -> Result<(Vec<CampbellPoint>, Vec<Warning>), ShellError> {
    campbell::campbell_checked(
        params,
        settings.get_n(),
        settings.get_speeds_rad_s(),
        settings.get_fmax_hz(),
    )
}

/// The mode the settings name, found in the spectrum of its wave number at its speed below its
/// f_max: the (n, m) with the parity of m, the direction (default: standing at Ω = 0 or n = 0,
/// backward otherwise) and the family (in-plane, or bending with the rigid modes whose radial
/// kinetic share is at least 1/4). [`ShellError::NoSuchMode`] when there is none.
pub fn find_mode(params: &ShellParams, settings: &ShapeSettings) -> Result<ShellMode, ShellError> {
    Ok(find_mode_checked(params, settings)?.0)
}

/// [`find_mode`] and the warnings of that mode's numerical health, as [`spectrum_checked`]
/// gives them for it: the refinement and residual ratio of F at its root, the relative
/// residual of the free-edge conditions of its shape ([`ModeShape::edge_residual`] above
/// [`MAX_EDGE_RESIDUAL`](crate::numerics::diagnostics::MAX_EDGE_RESIDUAL)) and the null-space
/// gap of its boundary matrix.
pub fn find_mode_checked(
    params: &ShellParams,
    settings: &ShapeSettings,
) -> Result<(ShellMode, Vec<Warning>), ShellError> {
    let (n, m, speed, fmax) = (
        settings.get_n(),
        settings.get_m(),
        settings.get_speed_rad_s(),
        settings.get_fmax_hz(),
    );
    let parity = if m.rem_euclid(2) == 1 {
        Parity::Symmetric
    } else {
        Parity::Antisymmetric
    };
    let direction = settings.get_direction().unwrap_or(if speed == 0.0 || n == 0 {
        Direction::Standing
    } else {
        Direction::Backward
    });
    let in_plane = settings.get_in_plane();
    let (modes, warnings) = spectrum_checked(params, &[n], speed, fmax)?;
    let mode = modes
        .into_iter()
        .find(|x| {
            x.m == m
                && x.parity == parity
                && x.direction == direction
                && (x.kind == Kind::InPlane || (x.kind == Kind::Rigid && x.w_share < 0.25)) == in_plane
        })
        .ok_or_else(|| ShellError::NoSuchMode {
            n,
            m,
            parity: parity.to_string(),
            direction: direction.to_string(),
            speed_rad_s: speed,
            fmax_hz: fmax,
        })?;
    // The warnings of one root carry its (n, speed, f); a sign change that was not a zero is
    // at another frequency.
    let warnings = warnings
        .into_iter()
        .filter(|w| w.f_hz == Some(mode.f_hz) && w.kind != crate::numerics::diagnostics::WarningKind::BracketLost)
        .collect();
    Ok((mode, warnings))
}

/// The mode of [`find_mode`] and its shape U, V, W(x) (Eqs 12–14); sample it with
/// [`ModeShape::sample`]`(settings.get_points())` or [`ModeShape::field`].
pub fn mode_shape(params: &ShellParams, settings: &ShapeSettings) -> Result<(ShellMode, ModeShape), ShellError> {
    let (mode, shape, _) = mode_shape_checked(params, settings)?;
    Ok((mode, shape))
}

/// The mode, its shape and the warnings of its numerical health (`tirevib shell shape`;
/// [`find_mode_checked`]): flagged when the shape does not satisfy the free-edge conditions
/// to [`MAX_EDGE_RESIDUAL`](crate::numerics::diagnostics::MAX_EDGE_RESIDUAL), when two modes
/// share the frequency (the shape is not determined) or when its root did not converge.
pub fn mode_shape_checked(
    params: &ShellParams,
    settings: &ShapeSettings,
) -> Result<(ShellMode, ModeShape, Vec<Warning>), ShellError> {
    let (mode, warnings) = find_mode_checked(params, settings)?;
    let shape = ModeShape::new(
        params,
        mode.n,
        mode.parity,
        settings.get_speed_rad_s(),
        mode.omega_rad_s,
    )?;
    Ok((mode, shape, warnings))
}
