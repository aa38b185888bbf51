//! Numerical health of a result: how each root was refined, how well it satisfies its
//! equations, how well conditioned the linear systems behind it were, and the [`Warning`]s
//! that flag a result as untrustworthy (issue 13).
//!
//! The diagnostics are computed once per found root (shell, rolling), once per solve of a
//! small linear system (belt: one comparison per pivot) or once per row (ring), never per
//! scan cell, so they cost nothing measurable (README "Instruction counts").
//!
//! **What is measured, and the thresholds.** Every threshold is relative, and those that
//! depend on the size of the problem are scaled with it:
//!
//! | diagnostic | measure | flagged when |
//! |---|---|---|
//! | root refinement | [`Refinement`] of Brent's method on the cell that bracketed the root | not [`Refinement::Converged`] |
//! | residual of a characteristic function | \|F(x*)\| / max(\|F(a)\|, \|F(b)\|) over the bracketing cell \[a, b\] (`bracket::Zero::residual`) | above [`root_residual_limit`]`(cells)` |
//! | residual of the boundary conditions (shell) | the largest relative residual of the four free-edge conditions of the mode shape (`ModeShape::edge_residual`) | above [`MAX_EDGE_RESIDUAL`] |
//! | residual of the boundary conditions (rolling shape) | σ_min/σ_max of the boundary-condition matrix at the shape's frequency (`Shape::bc_residual`) | above [`MAX_SHAPE_RESIDUAL`] |
//! | second singular value of the boundary matrix at a root (shell) | σ₃/σ₁ of the row-equilibrated 4×4 boundary matrix (σ₄ ≈ 0 at a root) | below [`MIN_NULL_GAP`] (a two-dimensional null space: two modes at one frequency) |
//! | pivots of a linear system (belt) | min \|u_kk\| / max \|u_kk\| of the row-equilibrated LU (pivot ratio, ≈ 1/condition) | below [`pivot_ratio_limit`]`(N)` |
//! | cancellation of a closed form (ring) | estimated relative error ε·(Σ\|terms\|)/\|result\| of p̄ and of the fixed-frame frequency | above [`TARGET_ACCURACY`] |
//! | cancellation of a closed form (belt) | [`cancellation_error`] of Eq (93)'s stiffness and of the denominator sin φ_s − (1 − p_iR_s/a_s) φ_s cos φ_s of Eqs (45)–(47) | above [`TARGET_ACCURACY`] |
//! | a fit (identification) | Levenberg–Marquardt status, parameters at their bounds, the rank of the Jacobian, the correlations of the parameters | not converged, at a bound, singular, or \|correlation\| above [`MAX_CORRELATION`] |

use serde::Serialize;

/// The accuracy a result must be expected to have to pass unflagged: one part in a million.
/// Every threshold below is derived from it (or, for the shell's edge residual, set well
/// below it).
pub const TARGET_ACCURACY: f64 = 1e-6;

/// Slack of [`root_residual_limit`] over the round-off floor of a converged simple zero.
///
/// Brent's method stops when the bracket is narrower than a few ε|x|; at a simple zero F is
/// then about |F′|·4ε|x|, while the cell ends of a grid of `cells` cells over [0, x_max] hold
/// values of about |F′|·h/2 with h ≥ x_max/cells, so the residual ratio of a converged simple
/// zero is at most about 8ε·cells. Round-off in evaluating F near its zero adds to that; this
/// factor leaves room for it (a factor 1e6 is the same headroom as [`TARGET_ACCURACY`]).
pub const RESIDUAL_SLACK: f64 = 1e6;

/// The largest acceptable residual ratio |F(x*)| / max(|F(a)|, |F(b)|) of a zero found on a
/// scan grid of `cells` cells: [`RESIDUAL_SLACK`] · 8ε · cells (at least 8ε · 1e6).
pub fn root_residual_limit(cells: usize) -> f64 {
    RESIDUAL_SLACK * 8.0 * f64::EPSILON * cells.max(1) as f64
}

/// The largest acceptable relative residual of the shell's free-edge conditions at a found
/// frequency (`ModeShape::edge_residual`). Exact natural frequencies give ≤ 1e-10 (unit tests
/// of the shape); a shape 1e-7 away from the null vector already gives more than 1e-8, so 1e-7
/// separates the two with a margin of 1000 over the clean cases.
pub const MAX_EDGE_RESIDUAL: f64 = 1e-7;

/// The largest acceptable σ_min/σ_max of the rolling tyre's boundary-condition matrix at the
/// frequency of a mode shape (`rolling::shape::Shape::bc_residual`): its relative distance
/// from a singular matrix, which grows in proportion to the distance of the frequency from a
/// natural one. Natural frequencies found by the root finder give 1e-16…1e-10; above
/// [`TARGET_ACCURACY`] the frequency is not a natural frequency to six digits and the shape is
/// only the best approximate solution of the boundary conditions.
pub const MAX_SHAPE_RESIDUAL: f64 = TARGET_ACCURACY;

/// The smallest acceptable σ₃/σ₁ of the shell's row-equilibrated 4×4 boundary matrix at a
/// root. At a simple natural frequency only σ₄ vanishes; when σ₃ is also at the round-off
/// level two modes of one parity share the frequency (or the root is double), so the mode
/// shape — and with it the labels m, kind and the energy shares — is not determined:
/// 4·ε/[`TARGET_ACCURACY`] ≈ 1e-9.
pub const MIN_NULL_GAP: f64 = 4.0 * f64::EPSILON / TARGET_ACCURACY;

/// The smallest acceptable pivot ratio min|u_kk|/max|u_kk| of the row-equilibrated LU
/// factorisation of an N×N system. The solution's relative error is about N·ε times the
/// condition number, and the inverse pivot ratio estimates the condition number from below,
/// so the limit is N·ε/[`TARGET_ACCURACY`] (1.8e-9 for the belt's 8×8 edge system).
pub fn pivot_ratio_limit(n: usize) -> f64 {
    n as f64 * f64::EPSILON / TARGET_ACCURACY
}

/// The estimated relative error of a sum of terms from cancellation: ε · Σ|terms| / |Σ terms|
/// (`sum_abs` = Σ|terms|, `result` = Σ terms, both as computed). About ε for a sum of
/// terms of one sign; above [`TARGET_ACCURACY`] fewer than six digits of the result are
/// significant. 0 for an exact zero of every term, infinite when only the result vanishes.
pub fn cancellation_error(sum_abs: f64, result: f64) -> f64 {
    if sum_abs == 0.0 {
        0.0
    } else {
        f64::EPSILON * sum_abs / result.abs()
    }
}

/// The largest |correlation| of two fitted parameters that leaves them separately determined
/// by the data: beyond 0.99 the standard errors grow by more than √(1/(1 − 0.99²)) ≈ 7 over
/// those of independent parameters, and the fit trades one parameter for the other.
pub const MAX_CORRELATION: f64 = 0.99;

/// The smallest acceptable min R_jj / max R_jj of the QR factor of a column-scaled N-column
/// least-squares matrix (an estimate of its inverse condition number κ⁻¹). A least-squares
/// solution with a non-zero residual — measured data — has a relative error of about
/// N·ε·κ², so the limit is √(N·ε/[`TARGET_ACCURACY`]) (2.6e-5 for three columns).
pub fn lsq_ratio_limit(n: usize) -> f64 {
    (n as f64 * f64::EPSILON / TARGET_ACCURACY).sqrt()
}

/// How the refinement of a bracketed root ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Refinement {
    /// The bracket shrank below its tolerance (or F vanished exactly).
    #[default]
    Converged,
    /// The iteration budget ran out first: the abscissa is the best point of a bracket wider
    /// than the tolerance.
    IterationLimit,
    /// The sign change did not converge to a zero: |F| at the converged point is not smaller
    /// than at the ends of the bracket (a pole or a jump of F, not a root).
    BracketLost,
}

impl Refinement {
    /// The name used in messages and JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            Refinement::Converged => "converged",
            Refinement::IterationLimit => "iteration-limit",
            Refinement::BracketLost => "bracket-lost",
        }
    }
}

/// What makes a result untrustworthy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum WarningKind {
    /// A root's refinement stopped at its iteration limit.
    NotConverged,
    /// A sign change of a characteristic function that has no poles did not refine to a zero.
    BracketLost,
    /// The characteristic function or the boundary conditions are not satisfied at the found
    /// frequency to the expected accuracy.
    Residual,
    /// A linear system (or the null space at a root) is ill-conditioned: the result may have
    /// fewer significant digits than [`TARGET_ACCURACY`] asks.
    IllConditioned,
    /// A closed form loses digits by cancellation near a critical speed (ring: p̄ → 0, or the
    /// backward wave nearly standing in space).
    NearCritical,
    /// A closed form (or its denominator) is a difference of nearly equal terms: estimated
    /// relative error [`cancellation_error`] above [`TARGET_ACCURACY`] (belt closed forms).
    Cancellation,
    /// A fit did not reach its optimum or its parameters are not determined by the data:
    /// Levenberg–Marquardt not converged, a parameter at its bound, a singular Jacobian or two
    /// parameters correlated beyond [`MAX_CORRELATION`] (identification).
    IllDetermined,
}

impl WarningKind {
    /// The name used in messages and JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            WarningKind::NotConverged => "not-converged",
            WarningKind::BracketLost => "bracket-lost",
            WarningKind::Residual => "residual",
            WarningKind::IllConditioned => "ill-conditioned",
            WarningKind::NearCritical => "near-critical",
            WarningKind::Cancellation => "cancellation",
            WarningKind::IllDetermined => "ill-determined",
        }
    }
}

/// A result flagged as untrustworthy: one entry of the `warnings` array of the JSON output
/// (and one `warning: …` line on stderr for the other formats).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Warning {
    /// What is wrong.
    pub kind: WarningKind,
    /// One line for people: the model, where, what was measured and the limit.
    pub message: String,
    /// The wave number (order) of the result, where it has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub n: Option<i64>,
    /// The speed Ω \[rad/s\] of the result, where it has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speed_rad_s: Option<f64>,
    /// The frequency \[Hz\] of the result (rotating frame where the model has two).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f_hz: Option<f64>,
    /// The measured diagnostic (residual, pivot ratio, estimated relative error, …).
    pub value: f64,
    /// The threshold it crossed.
    pub limit: f64,
}

impl Warning {
    /// A warning without location; add it with [`Warning::at`].
    pub fn new(kind: WarningKind, message: String, value: f64, limit: f64) -> Self {
        Self {
            kind,
            message,
            n: None,
            speed_rad_s: None,
            f_hz: None,
            value: finite_or_max(value),
            limit: finite_or_max(limit),
        }
    }

    /// A warning when `value` exceeds `limit` or is NaN (a NaN estimate is the worst), with
    /// the message built only then; `None` otherwise.
    pub fn above(kind: WarningKind, value: f64, limit: f64, message: impl FnOnce() -> String) -> Option<Self> {
        (value.is_nan() || value > limit).then(|| Self::new(kind, message(), value, limit))
    }

    /// A warning when `value` is below `limit` or is NaN (for ratios where small is bad), with
    /// the message built only then; `None` otherwise.
    pub fn below(kind: WarningKind, value: f64, limit: f64, message: impl FnOnce() -> String) -> Option<Self> {
        (value.is_nan() || value < limit).then(|| Self::new(kind, message(), value, limit))
    }

    /// The same warning located at (n, Ω, f); `None` leaves a field out. Non-finite numbers
    /// are clamped to ±f64::MAX so that a warning never carries NaN or infinity.
    pub fn at(mut self, n: Option<i64>, speed_rad_s: Option<f64>, f_hz: Option<f64>) -> Self {
        self.n = n;
        self.speed_rad_s = speed_rad_s.map(finite_or_max);
        self.f_hz = f_hz.map(finite_or_max);
        self
    }
}

/// `x`, with NaN as f64::MAX and ±∞ as ±f64::MAX (a diagnostic must always be writable).
pub fn finite_or_max(x: f64) -> f64 {
    if x.is_nan() {
        f64::MAX
    } else {
        x.clamp(-f64::MAX, f64::MAX)
    }
}

/// The warnings of one bracketed root of a characteristic function: its refinement status
/// and its residual ratio against [`root_residual_limit`]`(cells)`. `what` names the model
/// and the root in the message (e.g. `"rolling: natural frequency 92.0 Hz at 150 rad/s"`).
pub fn root_warnings(what: &str, refinement: Refinement, residual: f64, cells: usize) -> Vec<Warning> {
    let limit = root_residual_limit(cells);
    let mut out = Vec::new();
    match refinement {
        Refinement::Converged => {}
        Refinement::IterationLimit => out.push(Warning::new(
            WarningKind::NotConverged,
            format!("{what}: the root refinement stopped at its iteration limit (residual ratio {residual:.1e})"),
            residual,
            limit,
        )),
        Refinement::BracketLost => out.push(Warning::new(
            WarningKind::BracketLost,
            format!("{what}: the sign change did not refine to a zero (residual ratio {residual:.1e}): a jump of the characteristic function, not a root"),
            residual,
            1.0,
        )),
    }
    if refinement != Refinement::BracketLost && residual > limit {
        out.push(Warning::new(
            WarningKind::Residual,
            format!("{what}: the characteristic function at the root is {residual:.1e} of its size over the bracket (limit {limit:.1e})"),
            residual,
            limit,
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_scale_with_the_problem() {
        assert!(root_residual_limit(1000) > root_residual_limit(10));
        assert!((pivot_ratio_limit(8) - 8.0 * f64::EPSILON / TARGET_ACCURACY).abs() < 1e-24);
        const { assert!(MIN_NULL_GAP > 1e-10 && MIN_NULL_GAP < 1e-8) };
    }

    #[test]
    fn a_converged_root_with_a_small_residual_has_no_warning() {
        assert!(root_warnings("x", Refinement::Converged, 1e-14, 100).is_empty());
        let w = root_warnings("x", Refinement::IterationLimit, 1e-3, 100);
        assert_eq!(
            w.iter().map(|w| w.kind).collect::<Vec<_>>(),
            [WarningKind::NotConverged, WarningKind::Residual]
        );
        let w = root_warnings("x", Refinement::BracketLost, 5.0, 100);
        assert_eq!(w.len(), 1);
        assert_eq!(w[0].kind, WarningKind::BracketLost);
    }

    #[test]
    fn warnings_never_hold_non_finite_numbers() {
        let w = Warning::new(WarningKind::Residual, "m".into(), f64::NAN, f64::INFINITY).at(
            Some(2),
            Some(f64::NEG_INFINITY),
            None,
        );
        assert_eq!((w.value, w.limit, w.speed_rad_s), (f64::MAX, f64::MAX, Some(-f64::MAX)));
        let v = serde_json::to_value(&w).unwrap();
        assert_eq!(v["kind"], "residual");
        assert!(v.get("f_hz").is_none());
    }

    #[test]
    fn above_and_below_warn_beyond_the_limit_and_on_nan_only() {
        let kind = WarningKind::Residual;
        let built = std::cell::Cell::new(0);
        let msg = || {
            built.set(built.get() + 1);
            "m".to_string()
        };
        assert!(Warning::above(kind, 1.0, 1.0, msg).is_none());
        assert!(Warning::below(kind, 1.0, 1.0, msg).is_none());
        assert_eq!(built.get(), 0, "no message is built without a warning");
        let w = Warning::above(kind, 2.0, 1.0, msg).unwrap();
        assert_eq!((w.value, w.limit, w.message.as_str()), (2.0, 1.0, "m"));
        assert_eq!(Warning::below(kind, 0.5, 1.0, msg).unwrap().value, 0.5);
        assert!(Warning::above(kind, 0.5, 1.0, msg).is_none());
        assert!(Warning::below(kind, 2.0, 1.0, msg).is_none());
        assert_eq!(Warning::above(kind, f64::NAN, 1.0, msg).unwrap().value, f64::MAX);
        assert_eq!(Warning::below(kind, f64::NAN, 1.0, msg).unwrap().value, f64::MAX);
        assert_eq!(built.get(), 4);
    }
}
