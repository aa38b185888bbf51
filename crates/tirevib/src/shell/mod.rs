//! Rotating cylindrical shell with free edges (`shell-free-edges-rotating.txt`).
//!
//! Equations of motion (1)–(11) with the elastic foundation (k_z, k_φ), inflation pressure p0,
//! axial pre-tension N_x,i, hoop tension N_φ,i = ρha²Ω² + a p0, Coriolis and centrifugal terms,
//! and free edges at x = ±L/2, solved exactly:
//!
//! * [`coeffs`]: the nondimensional 3×3 matrix of Eq (15) (x-row negated, symmetric), its
//!   determinant as a quartic in s = α² (Eq 16), null vectors from the adjugate.
//! * [`charfn`]: the spurious-free real characteristic function F(ω) = det B / det Y₀ per
//!   parity (symmetric / antisymmetric halves of the 8×8 problem), one general complex
//!   formulation for all eight root types of Table 1, scaled hyperbolic functions.
//! * [`spectrum`](fn@spectrum): coarse sign-change scan + Brent, rigid modes at ω = 0 by a sign
//!   test in λ = ω², labels n, m, parity, direction, root type, kind.
//! * [`shape`]: mode shapes U, V, W(x), the field u, v, w(x, φ, t), energy shares, edge
//!   residuals.
//! * [`campbell`](mod@campbell): frequencies against speed, branches tracked by MAC.
//! * [`ritz`]: an independent Legendre Rayleigh–Ritz solver of the same model.
//! * [`verify`](mod@verify): the exact spectrum against Ritz at run time — missed modes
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
//! the same. The changed matrix entries and edge resultants are derived in [`coeffs`]; see
//! [`Theory`].
//!
//! ## Errata used
//! Eq (6)'s trailing "v" is the factor (k_φa² + N_φ,i)/a²; Eq (15) is symmetric only after
//! negating the x-row; the α = 0 spurious point at f = n c_T/(2πa) and the degenerate null
//! vectors are removed by construction (see [`charfn`]); the n = 1 rigid translation at Ω = 0
//! is a double zero in ω, found as a simple zero in λ.

pub mod campbell;
pub mod charfn;
pub mod coeffs;
mod params;
pub mod ritz;
pub mod shape;
mod spectrum;
pub mod verify;

pub use crate::labels::{Direction, Parity};
pub use campbell::{campbell, CampbellPoint};
pub use params::{EdgeConditions, ShellParams, Theory};
pub use shape::{EnergyShares, FieldPoint, ModeShape, ShapePoint};
pub use spectrum::{scan_points, spectrum, MAX_SCAN_POINTS};
pub use verify::{verify, ComplexMode, Recovered, Verification};

use crate::input::InputError;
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
    Fmax { fmax_hz: f64 },
    /// Non-finite speed.
    #[error("shell: speed = {speed_rad_s} rad/s is not a finite number")]
    Speed { speed_rad_s: f64 },
    /// Wave number too large.
    #[error("shell: wave number n = {n} is out of range: allowed 0..={MAX_N}")]
    WaveNumber { n: u32 },
    /// No mode matches a request.
    #[error("shell: no {parity} mode n = {n}, m = {m} ({direction}) below {fmax_hz} Hz at {speed_rad_s} rad/s")]
    NoSuchMode {
        n: u32,
        m: i32,
        parity: String,
        direction: String,
        speed_rad_s: f64,
        fmax_hz: f64,
    },
    /// The independent solver failed during `--verify`.
    #[error("shell verify: {message}")]
    Verify { message: String },
    /// `--verify` found a difference between the exact and the independent solver.
    #[error("shell verify: exact and Ritz spectra differ: {details}")]
    VerifyFailed { details: String },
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
    pub parity: Parity,
    /// Ω \[rad/s\].
    pub speed_rad_s: f64,
    pub direction: Direction,
    /// Rotating-frame frequency |ω|/2π \[Hz\].
    pub f_hz: f64,
    /// Space-fixed frequency |ω − nΩ|/2π \[Hz\].
    pub f_fixed_hz: f64,
    /// Signed co-rotating angular frequency ω \[rad/s\] of Eqs (12)–(14).
    pub omega_rad_s: f64,
    /// Root type 1–8 of Table 1 at this frequency (0: a combination not in the table).
    pub root_type: u8,
    pub kind: Kind,
    /// Bending share of the strain energy.
    pub bending_share: f64,
    /// Kinetic energy share of the radial motion w.
    pub w_share: f64,
}
