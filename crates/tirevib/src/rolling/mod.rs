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
//! * [`shape`] — X(α) in the basis (3.7)/(3.8), or the confluent basis (3.11) at multiple
//!   roots; radial displacement U_vib = −X′ from linearised inextensibility.
//! * [`special`] — the special point of two double roots (3.10)–(3.14), Remarks 3 and 4.
//! * [`unloaded`] — the free ring X = e^{inα}: forward/backward frequencies per n.
//! * [`campbell`] — loaded and unloaded branches versus speed, tracking and veering.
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

pub mod campbell;
pub mod frequency;
pub mod identify;
mod params;
pub mod quartic;
pub mod shape;
pub mod special;
pub mod unloaded;

pub use params::RollingParams;

use crate::numerics::NumericsError;
use thiserror::Error;

/// Failures of the rolling-tyre model.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RollingError {
    /// The frequency function is not finite (overflow for extreme inputs).
    #[error("rolling: frequency function is not finite at omega = {omega} rad/s, speed = {speed} rad/s")]
    NonFinite { omega: f64, speed: f64 },
    /// The coefficients admit no real special point.
    #[error("rolling: no real special point of two double roots: omega*^2 = {omega_sq:e}, Omega*^2 = {speed_sq:e} (both must be > 0)")]
    NoSpecialPoint { omega_sq: f64, speed_sq: f64 },
    /// Identification needs at least three distinct wave numbers.
    #[error("rolling identify: need frequencies for at least 3 distinct wave numbers n, got {distinct_n}")]
    TooFewFrequencies { distinct_n: usize },
    /// A measured frequency is not positive.
    #[error("rolling identify: frequency for n = {n} is {f_hz} Hz: allowed > 0")]
    BadFrequency { n: u32, f_hz: f64 },
    /// A numerical kernel failed.
    #[error("rolling: {0}")]
    Numerics(#[from] NumericsError),
}

/// The paper's Input I (the `input-i` preset), for tests.
#[cfg(test)]
pub(crate) fn input_i() -> RollingParams {
    *crate::tyre::preset("input-i").unwrap().tyre.rolling().unwrap()
}
