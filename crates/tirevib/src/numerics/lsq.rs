//! Bounded nonlinear least squares: Levenberg–Marquardt with Marquardt's diagonal scaling,
//! steps projected onto box bounds, a forward-difference Jacobian (columns evaluated in
//! parallel), and the covariance of the solution from the QR factor of the Jacobian.
//!
//! Minimises `½ Σ r_i(x)²` over `lo ≤ x ≤ hi`. Each step solves the damped problem
//! `min ‖J δ + r‖² + λ ‖D δ‖²`, D = diag(‖J_j‖), as the stacked least-squares system
//! `[J; √λ D] δ = [−r; 0]` by Householder QR (faer), which never forms JᵀJ and so keeps the
//! conditioning of J, not its square. A step that lowers the cost is taken and λ shrinks;
//! otherwise λ grows. Written here rather than taken from a crate: the available crate
//! (`levenberg-marquardt`) brings a second linear-algebra stack (nalgebra) next to faer and
//! has no bounds, and argmin has no Levenberg–Marquardt solver.
//!
//! Standard errors: at the solution, `cov = s² (JᵀJ)⁻¹ = s² R⁻¹R⁻ᵀ` with `s² = 2·cost/(m − p)`
//! (the residual variance), `J = QR`. A parameter whose column of R is negligible
//! (|R_jj| < 1e-5 with unit columns: a correlation with the others beyond 1 − 5·10⁻¹¹, below
//! the noise of the forward differences) is not determined by the data: the solver reports it instead
//! of a meaningless covariance.

use faer::linalg::solvers::SolveLstsq;
use faer::Mat;
use rayon::prelude::*;

/// Options of [`minimize`].
#[derive(Debug, Clone, Copy)]
pub struct LsqOptions {
    /// Largest number of accepted or rejected steps.
    pub max_iterations: usize,
    /// Stop when a step lowers the cost by less than this fraction.
    pub cost_tolerance: f64,
    /// Stop when no component of a step exceeds this (internal units).
    pub step_tolerance: f64,
    /// Relative forward-difference step of the Jacobian (times max(|x_j|, 1)).
    pub diff_step: f64,
    /// Initial damping λ.
    pub lambda: f64,
}

impl Default for LsqOptions {
    fn default() -> Self {
        LsqOptions {
            max_iterations: 100,
            cost_tolerance: 1e-10,
            step_tolerance: 1e-10,
            diff_step: 1e-6,
            lambda: 1e-3,
        }
    }
}

/// Why the iteration stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Termination {
    /// The relative cost decrease fell below the tolerance.
    Cost,
    /// The step became negligible.
    Step,
    /// The damping grew past its limit without a lower cost (a minimum to working precision).
    Damping,
    /// The iteration limit was reached.
    Iterations,
}

impl Termination {
    /// Lower-case name (JSON).
    pub fn name(self) -> &'static str {
        match self {
            Termination::Cost => "cost",
            Termination::Step => "step",
            Termination::Damping => "damping",
            Termination::Iterations => "iterations",
        }
    }
}

/// The result of [`minimize`].
#[derive(Debug, Clone)]
pub struct LsqResult {
    /// The solution (internal units).
    pub x: Vec<f64>,
    /// Residuals at the solution.
    pub residuals: Vec<f64>,
    /// ½ Σ r² at the solution.
    pub cost: f64,
    /// ½ Σ r² at the start.
    pub start_cost: f64,
    /// Steps tried.
    pub iterations: usize,
    /// Residual evaluations (including the Jacobian's).
    pub evaluations: usize,
    /// Why the iteration stopped.
    pub termination: Termination,
    /// Covariance of x (internal units), p × p row-major.
    pub covariance: Vec<Vec<f64>>,
    /// Indices of parameters at a bound at the solution.
    pub at_bound: Vec<usize>,
}

impl LsqResult {
    /// Standard error of x_j (internal units).
    pub fn std_error(&self, j: usize) -> f64 {
        self.covariance[j][j].max(0.0).sqrt()
    }

    /// Correlation matrix.
    pub fn correlation(&self) -> Vec<Vec<f64>> {
        let p = self.x.len();
        let s: Vec<f64> = (0..p).map(|j| self.std_error(j)).collect();
        (0..p)
            .map(|i| {
                (0..p)
                    .map(|j| {
                        if s[i] > 0.0 && s[j] > 0.0 {
                            (self.covariance[i][j] / (s[i] * s[j])).clamp(-1.0, 1.0)
                        } else if i == j {
                            1.0
                        } else {
                            0.0
                        }
                    })
                    .collect()
            })
            .collect()
    }
}

/// Failures of [`minimize`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LsqError {
    /// The residuals cannot be evaluated at the start.
    #[error("the residuals cannot be evaluated at the start point")]
    BadStart,
    /// Fewer residuals than parameters.
    #[error("{m} residuals cannot determine {p} parameters")]
    TooFewResiduals {
        /// Number of residuals.
        m: usize,
        /// Number of parameters.
        p: usize,
    },
    /// Parameters (indices) the data do not determine: their Jacobian columns vanish or are
    /// linear combinations of the others.
    #[error("the data do not determine parameters {0:?}")]
    Undetermined(Vec<usize>),
}

fn cost_of(r: &[f64]) -> f64 {
    0.5 * r.iter().map(|v| v * v).sum::<f64>()
}

/// Forward-difference Jacobian (m × p), backward where the forward point leaves the box.
fn jacobian<F>(f: &F, x: &[f64], r0: &[f64], lo: &[f64], hi: &[f64], h_rel: f64) -> Option<Mat<f64>>
where
    F: Fn(&[f64]) -> Option<Vec<f64>> + Sync,
{
    let p = x.len();
    let cols: Vec<Option<Vec<f64>>> = (0..p)
        .into_par_iter()
        .map(|j| {
            let mut h = h_rel * x[j].abs().max(1.0);
            if x[j] + h > hi[j] {
                h = -h;
            }
            let mut xp = x.to_vec();
            xp[j] += h;
            if xp[j] < lo[j] {
                xp[j] = lo[j];
                h = xp[j] - x[j];
            }
            if h == 0.0 {
                return Some(vec![0.0; r0.len()]);
            }
            let rp = f(&xp)?;
            Some(rp.iter().zip(r0).map(|(a, b)| (a - b) / h).collect())
        })
        .collect();
    let m = r0.len();
    let mut jac = Mat::<f64>::zeros(m, p);
    for (j, c) in cols.into_iter().enumerate() {
        let c = c?;
        for i in 0..m {
            jac[(i, j)] = c[i];
        }
    }
    Some(jac)
}

/// Covariance s²(JᵀJ)⁻¹ from the R factor of J, or the undetermined parameters.
fn covariance(jac: &Mat<f64>, cost: f64) -> Result<Vec<Vec<f64>>, LsqError> {
    let (m, p) = (jac.nrows(), jac.ncols());
    // Scale columns first so that the test on R's diagonal is relative to each column.
    let norms: Vec<f64> = (0..p)
        .map(|j| (0..m).map(|i| jac[(i, j)].powi(2)).sum::<f64>().sqrt())
        .collect();
    let zero: Vec<usize> = (0..p).filter(|&j| norms[j].is_nan() || norms[j] <= 0.0).collect();
    if !zero.is_empty() {
        return Err(LsqError::Undetermined(zero));
    }
    let scaled = Mat::from_fn(m, p, |i, j| jac[(i, j)] / norms[j]);
    let qr = scaled.qr();
    let r = qr.thin_R();
    let bad: Vec<usize> = (0..p).filter(|&j| r[(j, j)].abs() < 1e-5).collect();
    if !bad.is_empty() {
        return Err(LsqError::Undetermined(bad));
    }
    // R⁻¹ by back substitution (upper triangular).
    let mut rinv = vec![vec![0.0; p]; p];
    for j in 0..p {
        rinv[j][j] = 1.0 / r[(j, j)];
        for i in (0..j).rev() {
            let s: f64 = (i + 1..=j).map(|k| r[(i, k)] * rinv[k][j]).sum();
            rinv[i][j] = -s / r[(i, i)];
        }
    }
    let s2 = if m > p { 2.0 * cost / (m - p) as f64 } else { 0.0 };
    Ok((0..p)
        .map(|a| {
            (0..p)
                .map(|b| {
                    let v: f64 = (0..p).map(|k| rinv[a][k] * rinv[b][k]).sum();
                    s2 * v / (norms[a] * norms[b])
                })
                .collect()
        })
        .collect())
}

/// Minimise ½‖r(x)‖² over the box [lo, hi] from `x0` (clamped into the box). `f` returns
/// `None` where the model cannot be evaluated; such trial points are rejected like a higher
/// cost.
pub fn minimize<F>(f: F, x0: &[f64], lo: &[f64], hi: &[f64], opts: LsqOptions) -> Result<LsqResult, LsqError>
where
    F: Fn(&[f64]) -> Option<Vec<f64>> + Sync,
{
    let p = x0.len();
    let mut x: Vec<f64> = (0..p).map(|j| x0[j].clamp(lo[j], hi[j])).collect();
    let mut r = f(&x).ok_or(LsqError::BadStart)?;
    let m = r.len();
    if m < p {
        return Err(LsqError::TooFewResiduals { m, p });
    }
    if r.iter().any(|v| !v.is_finite()) {
        return Err(LsqError::BadStart);
    }
    let mut evaluations = 1;
    let mut cost = cost_of(&r);
    let start_cost = cost;
    let mut lambda = opts.lambda;
    let mut iterations = 0;
    let mut termination = Termination::Iterations;
    let mut jac = jacobian(&f, &x, &r, lo, hi, opts.diff_step).ok_or(LsqError::BadStart)?;
    evaluations += p;
    while iterations < opts.max_iterations {
        iterations += 1;
        let d: Vec<f64> = (0..p)
            .map(|j| (0..m).map(|i| jac[(i, j)].powi(2)).sum::<f64>().sqrt().max(1e-300))
            .collect();
        let a = Mat::from_fn(m + p, p, |i, j| {
            if i < m {
                jac[(i, j)]
            } else if i - m == j {
                lambda.sqrt() * d[j]
            } else {
                0.0
            }
        });
        let b = Mat::from_fn(m + p, 1, |i, _| if i < m { -r[i] } else { 0.0 });
        let delta = a.qr().solve_lstsq(&b);
        let trial: Vec<f64> = (0..p).map(|j| (x[j] + delta[(j, 0)]).clamp(lo[j], hi[j])).collect();
        let step = (0..p).map(|j| (trial[j] - x[j]).abs()).fold(0.0, f64::max);
        if step.is_nan() || step <= opts.step_tolerance {
            termination = Termination::Step;
            break;
        }
        evaluations += 1;
        let rt = f(&trial).filter(|v| v.len() == m && v.iter().all(|y| y.is_finite()));
        match rt {
            Some(rt) if cost_of(&rt) < cost => {
                let new_cost = cost_of(&rt);
                let gain = (cost - new_cost) / cost.max(1e-300);
                x = trial;
                r = rt;
                cost = new_cost;
                lambda = (lambda / 3.0).max(1e-12);
                match jacobian(&f, &x, &r, lo, hi, opts.diff_step) {
                    Some(j) => jac = j,
                    None => {
                        termination = Termination::Damping;
                        break;
                    }
                }
                evaluations += p;
                if gain < opts.cost_tolerance || cost == 0.0 {
                    termination = Termination::Cost;
                    break;
                }
            }
            _ => {
                lambda *= 4.0;
                if lambda > 1e12 {
                    termination = Termination::Damping;
                    break;
                }
            }
        }
    }
    let covariance = covariance(&jac, cost)?;
    let at_bound = (0..p).filter(|&j| x[j] <= lo[j] || x[j] >= hi[j]).collect();
    Ok(LsqResult {
        x,
        residuals: r,
        cost,
        start_cost,
        iterations,
        evaluations,
        termination,
        covariance,
        at_bound,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exponential decay y = a e^{−b t} + c fitted to exact data from a distant start.
    #[test]
    fn recovers_exact_parameters() {
        let t: Vec<f64> = (0..40).map(|i| i as f64 * 0.1).collect();
        let truth = [2.5, 1.3, 0.4];
        let y: Vec<f64> = t.iter().map(|&t| truth[0] * (-truth[1] * t).exp() + truth[2]).collect();
        let f = |x: &[f64]| {
            Some(
                t.iter()
                    .zip(&y)
                    .map(|(&t, &y)| x[0] * (-x[1] * t).exp() + x[2] - y)
                    .collect(),
            )
        };
        let inf = f64::INFINITY;
        let r = minimize(f, &[1.0, 0.5, 0.0], &[-inf; 3], &[inf; 3], LsqOptions::default()).unwrap();
        for (x, t) in r.x.iter().zip(truth) {
            assert!((x - t).abs() < 1e-7, "{:?}", r.x);
        }
        assert!(r.cost < 1e-16);
    }

    /// Linear model: the covariance equals the textbook s²(AᵀA)⁻¹ and the bounds hold.
    #[test]
    fn linear_covariance_and_bounds() {
        let t: Vec<f64> = (0..20).map(|i| i as f64).collect();
        // Deterministic "noise" with zero mean.
        let e: Vec<f64> = (0..20).map(|i| ((i * 7919) % 13) as f64 / 13.0 - 0.5).collect();
        let y: Vec<f64> = t.iter().zip(&e).map(|(t, e)| 1.0 + 2.0 * t + e).collect();
        let f = |x: &[f64]| Some(t.iter().zip(&y).map(|(t, y)| x[0] + x[1] * t - y).collect::<Vec<_>>());
        let inf = f64::INFINITY;
        let r = minimize(f, &[0.0, 0.0], &[-inf; 2], &[inf; 2], LsqOptions::default()).unwrap();
        let n = t.len() as f64;
        let (st, stt) = (t.iter().sum::<f64>(), t.iter().map(|t| t * t).sum::<f64>());
        let det = n * stt - st * st;
        let s2 = 2.0 * r.cost / (n - 2.0);
        assert!((r.covariance[0][0] - s2 * stt / det).abs() < 1e-9 * s2);
        assert!((r.covariance[1][1] - s2 * n / det).abs() < 1e-9 * s2);
        assert!((r.covariance[0][1] + s2 * st / det).abs() < 1e-9 * s2);
        let rb = minimize(f, &[0.0, 0.0], &[-inf, -inf], &[inf, 1.5], LsqOptions::default()).unwrap();
        assert_eq!(rb.x[1], 1.5);
        assert_eq!(rb.at_bound, vec![1]);
    }

    #[test]
    fn undetermined_parameter_is_reported() {
        let f = |x: &[f64]| Some(vec![x[0] - 1.0, x[0] + 1.0, 2.0 * x[0]]);
        let inf = f64::INFINITY;
        let e = minimize(
            |x: &[f64]| {
                f(x).map(|mut v| {
                    v[2] += 0.0 * x[1];
                    v
                })
            },
            &[0.0, 0.0],
            &[-inf; 2],
            &[inf; 2],
            LsqOptions::default(),
        )
        .unwrap_err();
        assert_eq!(e, LsqError::Undetermined(vec![1]));
    }
}
