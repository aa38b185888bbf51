//! Shared numerics used by every model.
//!
//! * [`poly`] — complex polynomial roots (Aberth–Ehrlich via the `aberth` crate, Newton-polished),
//!   with a fixed-size front end for the quartics the models produce.
//! * [`bracket`] — Brent's method on a real bracket, and sign-change detection on a grid with
//!   adaptive refinement (zeros of real characteristic functions).
//! * [`diagnostics`] — numerical health of results: root refinement status, residuals,
//!   condition estimates, the thresholds that make a result untrustworthy and its [`Warning`](diagnostics::Warning)s.
//! * [`complex`] — algebraic complex square root, |·|₁ and paired exponentials for inner
//!   loops (no polar form, no `hypot`).
//! * [`expm`] — exponential of small complex matrices (scaling and squaring) and the second
//!   additive compound (2×2 minors of transfer matrices without cancellation).
//! * [`quad`] — Simpson quadrature of tabulated data on irregular grids.
//! * [`linalg`] — small dense complex linear algebra (null vectors with a conditioning
//!   measure) through `faer`.
//! * [`lsq`] — bounded Levenberg–Marquardt least squares with standard errors (identification).
//!
//! Tolerances are relative to the size of the problem (largest coefficient, bracket width,
//! matrix norm), never absolute.

pub mod bracket;
pub mod complex;
pub mod diagnostics;
pub mod expm;
pub mod legendre;
pub mod linalg;
pub mod lsq;
pub mod mac;
pub mod poly;
pub mod quad;
pub mod quartic;
pub mod small;

/// A reproducible pseudo-random sequence in [−1, 1) (xorshift64) for the tests of the small
/// dense routines.
#[cfg(test)]
pub(crate) fn test_sequence(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

pub use num_complex::Complex64 as C64;

/// The complex zero, for array initialisers and exact-zero tests.
pub const ZERO: C64 = C64::new(0.0, 0.0);

use thiserror::Error;

/// Failures of the shared numerical kernels.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum NumericsError {
    /// The polynomial has a zero (or non-finite) leading coefficient, so its degree is lower
    /// than the caller expects.
    #[error("polynomial of nominal degree {degree} has a vanishing leading coefficient ({leading:e} relative to the largest)")]
    DegenerateLeading {
        /// The nominal degree.
        degree: usize,
        /// |leading coefficient| relative to the largest |coefficient|.
        leading: f64,
    },
    /// A coefficient is NaN or infinite.
    #[error("polynomial coefficient {index} is not finite")]
    NonFiniteCoefficient {
        /// Index of the coefficient (ascending powers: 0 is the constant term).
        index: usize,
    },
    /// The root finder did not converge.
    #[error("polynomial root finder did not converge for degree {degree} after {iterations} iterations")]
    RootsNotConverged {
        /// Degree of the polynomial.
        degree: usize,
        /// Aberth iterations taken.
        iterations: u32,
    },
    /// The roots are too large or too small for floating point (the bound e^{ln_bound} on
    /// their size overflows or underflows): the coefficients span more than f64 can hold.
    #[error("polynomial of degree {degree}: its roots are beyond the range of floating point (size about e^{ln_bound:.0}); the inputs are far outside any physical range")]
    RootsOutOfRange {
        /// Degree of the polynomial.
        degree: usize,
        /// Natural logarithm of the bound on the roots' size.
        ln_bound: f64,
    },
    /// `f(a)` and `f(b)` have the same sign.
    #[error("interval [{a}, {b}] does not bracket a zero (f(a) = {fa:e}, f(b) = {fb:e})")]
    NoBracket {
        /// Left end of the interval.
        a: f64,
        /// Right end of the interval.
        b: f64,
        /// f(a).
        fa: f64,
        /// f(b).
        fb: f64,
    },
    /// The function returned NaN or infinity inside the bracket.
    #[error("function is not finite at x = {x}")]
    NonFiniteValue {
        /// Where f is not finite.
        x: f64,
    },
    /// Brent's method hit its iteration limit.
    #[error("Brent's method did not converge in [{a}, {b}] after {iterations} iterations")]
    BrentNotConverged {
        /// Left end of the initial bracket.
        a: f64,
        /// Right end of the initial bracket.
        b: f64,
        /// Function evaluations made.
        iterations: usize,
    },
    /// A linear system is singular to working precision.
    #[error("matrix of size {n} is singular to working precision")]
    Singular {
        /// Size of the (n × n) matrix.
        n: usize,
    },
    /// An eigenvalue problem did not converge.
    #[error("eigenvalue solver failed for a matrix of size {n}")]
    EigenFailed {
        /// Size of the (n × n) matrix.
        n: usize,
    },
}
