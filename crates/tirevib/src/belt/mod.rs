//! Belt + sidewall shell model (`belt-sidewall-shell.txt`, Section 2 and Appendix A).
//!
//! * `model` — the damped constants (Eq 74) and the coefficients of A and B (Eqs 29–33);
//! * [`modes`] — the eight eigen-solutions of A ĝ + B ĝ′ = 0 from a quartic in λ²;
//! * `sidewall` — the membrane sidewalls (Eqs 39–53, rim condition 71) condensed to a 2×2
//!   junction stiffness, in the paper-literal and the self-consistent form;
//! * `junction` — the belt edge conditions (Eqs 60–70) and the load jump (Eqs 56–57);
//! * `response` — the coupled forced response per (n, ω);
//! * `transfer` — an independent transfer-matrix formulation (compiled for the tests only: it
//!   cross-checks `response` and [`modes`]);
//! * [`sweep`] — frequency–wavenumber maps, mobilities in θ, impulse responses;
//! * [`peaks`](mod@peaks) — resonance peaks and half-power loss factors.
//!
//! ## Conventions
//!
//! θ is fixed to the (rotating) tyre, l is the axial position from the belt centre, the force
//! acts at (θ = 0, l = l_d). Time dependence e^{+iωt}. The transform is the paper's Eq (25),
//! `ĝ(n, l, ω) = ∫∫ g(θ, l, t) e^{−inθ} e^{−iωt} dθ dt` (no 1/2π), so that the response in θ is
//! `g(θ, l, ω) = (1/2π) Σ_n ĝ(n, l, ω) e^{inθ}`. ĝ is a receptance (m/N); maps and mobilities
//! are iω ĝ (m/s/N). A positive force points along +l (axial), +θ (circumferential) or
//! outwards (radial). With rotation (Ω > 0 turns towards +θ) the frequency is the
//! rotating-frame one and n runs over negative values too.
//!
//! ## Errata applied (see `ERRATA.md` and the README)
//!
//! Eq (19) read as corrected; A rows 1, 3, 5 and B (Eq 33) as in ERRATA; the radial load is a
//! jump 1/(R b11) in ŵ‴ (and a circumferential load a jump −1/(R B34) in v̂′ plus
//! B54 Δv̂′/b11 in ŵ‴ — B54 couples them, a consequence of Eq 57 not stated in the paper);
//! d_s in Eqs (51), (65) is a_s; Eq (70)'s exponential is e^{∓Λb/2} at l = ±b/2.

mod api;
pub mod closed_form;
pub(crate) mod junction;
pub(crate) mod model;
pub mod modes;
mod params;
pub mod peaks;
pub(crate) mod response;
mod settings;
pub(crate) mod sidewall;
pub mod sweep;
#[cfg(test)]
mod transfer;

pub use api::{
    impulse, impulse_of, map, mobility, orders, peaks, peaks_checked, peaks_of_map, peaks_of_map_checked,
    point_mobility, BeltTyre, ImpulseResponse, MobilityMap, NmaxSelection, PeakRow, ThetaMobility,
};
pub use junction::Component;
pub use model::{BeltModel, Coefficients};
pub use params::{BeltParams, SidewallForm, SidewallParams};
pub use response::{solve, FrequencyContext, Solution};
pub use settings::{
    AutoNmax, BeltSettings, AUTO_NMAX_CAP, AUTO_NMAX_TOLERANCE, MAX_FMAX_HZ, MAX_FREQUENCIES, MAX_N, MAX_NMAX,
    MAX_SPEED_RAD_S, MAX_THETA_DEG, MIN_HZ,
};

use crate::numerics::NumericsError;
use thiserror::Error;

/// Failures of the belt model.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum BeltError {
    /// Invalid parameters (for example a sidewall radius too small for Eq 72's arc).
    #[error(transparent)]
    Input(#[from] crate::input::InputError),
    /// A position outside the belt.
    #[error("{what} l = {value} m is off the belt: allowed [-{half_width}, {half_width}] m")]
    Position {
        /// Which position: `force position` or `response position`.
        what: &'static str,
        /// The position given \[m\].
        value: f64,
        /// Half the belt width b/2 \[m\].
        half_width: f64,
    },
    /// Non-finite speed.
    #[error("rotation speed = {speed} rad/s is not a finite number")]
    Speed {
        /// The speed given \[rad/s\].
        speed: f64,
    },
    /// A numerical kernel failed at one (n, f).
    #[error("belt model at n = {n}, f = {f_hz} Hz: {source}")]
    Solve {
        /// Circumferential wave number n.
        n: i64,
        /// Frequency \[Hz\].
        f_hz: f64,
        /// The kernel's error.
        #[source]
        source: NumericsError,
    },
}

#[cfg(test)]
pub(crate) mod test_support {
    use super::*;

    /// Table 1 + Fig. 13 caption (the `wrangler-fig13` preset).
    pub fn fig13() -> (BeltParams, SidewallParams) {
        let t = crate::tyre::preset("wrangler-fig13").unwrap().tyre;
        (t.belt.unwrap(), t.sidewall.unwrap())
    }
}
