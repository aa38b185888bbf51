//! Loaded rolling tyre with a contact patch (`rolling-contact-patch.txt`).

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
