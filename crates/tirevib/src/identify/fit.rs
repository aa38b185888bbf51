//! The fit driver shared by every identification: tyre-file fields in, the bounded
//! Levenberg–Marquardt solver of `numerics::lsq` on a residual function of the tyre,
//! fitted values with standard errors and correlations out.

use super::params::{set, FitParam};
use crate::input::{InputError, Sig};
use crate::numerics::diagnostics::{Warning, WarningKind, MAX_CORRELATION};
use crate::numerics::lsq::{self, LsqError, LsqOptions};
use crate::tyre::Tyre;
use serde::Serialize;

/// One fitted parameter: a row of the `parameters` list of `tirevib identify …`.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct FittedParam {
    /// Tyre-file field (`belt.a22`).
    pub name: String,
    /// SI unit of the field (`-` for none).
    pub unit: String,
    /// Start value (in `unit`).
    pub start: f64,
    /// Fitted value (in `unit`).
    pub fitted: f64,
    /// One standard error (from the Jacobian at the solution and the residual variance).
    pub std_error: f64,
    /// Whether the value ended at a bound (its standard error then means little).
    pub at_bound: bool,
}

/// The outcome of a fit.
#[derive(Debug, Clone)]
pub struct Fitted {
    /// The start tyre with the fitted values.
    pub tyre: Tyre,
    /// The fitted parameters, in the order asked for.
    pub params: Vec<FittedParam>,
    /// Correlation matrix of the fitted parameters (order of `params`).
    pub correlation: Vec<Vec<f64>>,
    /// Covariance in the tyre-file units.
    pub covariance: Vec<Vec<f64>>,
    /// RMS of the residuals at the start.
    pub start_rms: f64,
    /// RMS of the residuals at the solution.
    pub rms: f64,
    /// The residuals at the solution.
    pub residuals: Vec<f64>,
    /// Solver steps tried (accepted or rejected).
    pub iterations: usize,
    /// Residual evaluations (including the Jacobian's).
    pub evaluations: usize,
    /// Why the solver stopped (`cost`, `step`, `damping`, `iterations`).
    pub termination: &'static str,
    /// The warnings of the fit's numerical health ([`fit_warnings`]): empty when the solver
    /// converged inside the bounds and the data determine every parameter separately.
    pub warnings: Vec<Warning>,
}

/// The warnings of a fit: the Levenberg–Marquardt iteration stopped at its limit
/// (`not-converged`: neither the cost nor the step converged), a parameter ended at a bound of
/// its range (`ill-determined`: the minimum may lie beyond it, and its standard error means
/// little), or two parameters are correlated beyond
/// [`MAX_CORRELATION`] (`ill-determined`: the data fix only a combination of them). A
/// singular Jacobian (a parameter the data do not determine at all) is an error of [`fit`]
/// itself, never a result.
pub fn fit_warnings(
    params: &[FittedParam],
    bounds: &[(f64, f64)],
    correlation: &[Vec<f64>],
    termination: &str,
    iterations: usize,
    max_iterations: usize,
) -> Vec<Warning> {
    let mut out = Vec::new();
    // No steps asked for (the standard errors at given values): nothing to converge.
    if max_iterations > 0 && termination == lsq::Termination::Iterations.name() {
        out.push(Warning::new(
            WarningKind::NotConverged,
            format!(
                "identify: the Levenberg-Marquardt fit stopped at its iteration limit ({iterations} of {max_iterations} steps) before the cost or the step converged: the parameters may not be at the optimum"
            ),
            iterations as f64,
            max_iterations as f64,
        ));
    }
    for (p, &(lo, hi)) in params.iter().zip(bounds) {
        if p.at_bound {
            let bound = if (p.fitted - lo).abs() <= (p.fitted - hi).abs() {
                lo
            } else {
                hi
            };
            out.push(Warning::new(
                WarningKind::IllDetermined,
                format!(
                    "identify: {} = {} {} ended at the bound {} of its range: the optimum may lie beyond it, its standard error means little",
                    p.name,
                    Sig(p.fitted),
                    p.unit,
                    Sig(bound)
                ),
                p.fitted,
                bound,
            ));
        }
    }
    for i in 0..params.len() {
        for j in i + 1..params.len() {
            let c = correlation[i][j];
            out.extend(Warning::above(WarningKind::IllDetermined, c.abs(), MAX_CORRELATION, || {
                format!(
                    "identify: {} and {} are correlated {c:.4} (limit |r| <= {MAX_CORRELATION}): the data determine only a combination of them; fix one or add measurements",
                    params[i].name, params[j].name
                )
            }));
        }
    }
    out
}

/// Fit `params` of `start` by minimising Σ r² of `residuals(tyre)` (None where the model
/// cannot be evaluated for a trial tyre). `what` names the residuals in errors.
pub fn fit<F>(start: &Tyre, params: &[FitParam], residuals: F, opts: LsqOptions) -> Result<Fitted, InputError>
where
    F: Fn(&Tyre) -> Option<Vec<f64>> + Sync,
{
    let names: Vec<&str> = params.iter().map(|p| p.name).collect();
    let x0: Vec<f64> = params.iter().map(|p| p.to_internal(p.start)).collect();
    let (lo, hi): (Vec<f64>, Vec<f64>) = params.iter().map(|p| p.internal_bounds()).unzip();
    let values = |x: &[f64]| -> Vec<f64> { params.iter().zip(x).map(|(p, &x)| p.to_value(x)).collect() };
    let f = |x: &[f64]| -> Option<Vec<f64>> {
        let t = set(start, &names, &values(x)).ok()?;
        residuals(&t)
    };
    let r = lsq::minimize(f, &x0, &lo, &hi, opts).map_err(|e| match e {
        LsqError::BadStart => InputError::bad_option(
            "--fit",
            names.join(","),
            "the model cannot be evaluated for the start tyre and these data",
        ),
        LsqError::TooFewResiduals { m, p } => InputError::bad_option(
            "--fit",
            names.join(","),
            format!("{m} measured values cannot determine {p} parameters"),
        ),
        LsqError::Undetermined(idx) => {
            let which: Vec<&str> = idx.iter().map(|&j| names[j]).collect();
            InputError::bad_option(
                "--fit",
                names.join(","),
                format!(
                    "the data do not determine {} (no effect on the fitted quantities, or the same effect as another parameter); drop it from --fit",
                    which.join(", ")
                ),
            )
        }
    })?;
    let fitted = values(&r.x);
    let tyre = set(start, &names, &fitted)?;
    let d: Vec<f64> = params.iter().zip(&fitted).map(|(p, &v)| p.derivative(v)).collect();
    let p = params.len();
    let covariance: Vec<Vec<f64>> = (0..p)
        .map(|i| (0..p).map(|j| r.covariance[i][j] * d[i] * d[j]).collect())
        .collect();
    let rows: Vec<FittedParam> = params
        .iter()
        .enumerate()
        .map(|(j, pp)| FittedParam {
            name: pp.name.to_string(),
            unit: pp.unit.to_string(),
            start: pp.start,
            fitted: fitted[j],
            std_error: covariance[j][j].max(0.0).sqrt(),
            at_bound: r.at_bound.contains(&j),
        })
        .collect();
    let m = r.residuals.len().max(1) as f64;
    let correlation = r.correlation();
    let bounds: Vec<(f64, f64)> = params.iter().map(|p| (p.lo, p.hi)).collect();
    let warnings = fit_warnings(
        &rows,
        &bounds,
        &correlation,
        r.termination.name(),
        r.iterations,
        opts.max_iterations,
    );
    Ok(Fitted {
        tyre,
        params: rows,
        correlation,
        warnings,
        covariance,
        start_rms: (2.0 * r.start_cost / m).sqrt(),
        rms: (2.0 * r.cost / m).sqrt(),
        residuals: r.residuals,
        iterations: r.iterations,
        evaluations: r.evaluations,
        termination: r.termination.name(),
    })
}
