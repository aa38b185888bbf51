//! Real zeros of real functions: Brent's method on a bracket, and a grid scan that finds every
//! sign change, refines grid cells where two zeros may hide between samples, and rejects
//! sign changes that are poles rather than zeros.
//!
//! Brent's method is written out here (Brent 1973, the `zeroin` algorithm) instead of taken
//! from a crate: the characteristic functions of the shell and rolling models are expensive,
//! and the available crate implementation evaluates `f` twice per iteration and uses only an
//! absolute tolerance.

use super::diagnostics::Refinement;
use super::NumericsError;

/// Convergence control for [`brent`].
#[derive(Debug, Clone, Copy)]
pub struct BrentOptions {
    /// Relative tolerance on the abscissa: stop when the bracket is narrower than
    /// `2 (rel_tol |x| + abs_tol)`.
    pub rel_tol: f64,
    /// Absolute tolerance on the abscissa (for zeros at or near x = 0).
    pub abs_tol: f64,
    /// Maximum number of function evaluations after the two end points.
    pub max_iter: usize,
}

impl Default for BrentOptions {
    fn default() -> Self {
        Self {
            rel_tol: 4.0 * f64::EPSILON,
            abs_tol: 1e-300,
            max_iter: 200,
        }
    }
}

/// A zero found by [`brent`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Zero {
    /// Abscissa of the zero.
    pub x: f64,
    /// Function value there.
    pub fx: f64,
    /// Number of function evaluations used (including the two end points).
    pub evaluations: usize,
    /// How the refinement ended ([`brent_with`] only returns converged zeros; a [`scan`]
    /// keeps a zero whose refinement ran out of iterations, marked
    /// [`Refinement::IterationLimit`]).
    pub refinement: Refinement,
    /// |f(x)| / max(|f(a)|, |f(b)|) over the bracket \[a, b\] that was refined: ≈ 1e-16·(cells)
    /// at a converged simple zero, 0 at an exact zero (see
    /// [`diagnostics`](super::diagnostics)).
    pub residual: f64,
}

/// Find a zero of `f` in `[a, b]`, which must bracket a sign change.
///
/// `fa`, `fb` may be passed when already known (saves two evaluations).
pub fn brent_with<F: FnMut(f64) -> f64>(
    f: F,
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    opts: BrentOptions,
) -> Result<Zero, NumericsError> {
    let z = brent_status(f, a, b, fa, fb, opts)?;
    if z.refinement == Refinement::IterationLimit {
        return Err(NumericsError::BrentNotConverged {
            a,
            b,
            iterations: z.evaluations,
        });
    }
    Ok(z)
}

/// [`brent_with`], but a refinement that runs out of iterations returns its best point
/// marked [`Refinement::IterationLimit`] instead of an error.
pub fn brent_status<F: FnMut(f64) -> f64>(
    mut f: F,
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    opts: BrentOptions,
) -> Result<Zero, NumericsError> {
    let scale = fa.abs().max(fb.abs());
    let residual = |fx: f64| if fx == 0.0 { 0.0 } else { fx.abs() / scale };
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    if !fa.is_finite() {
        return Err(NumericsError::NonFiniteValue { x: a });
    }
    if !fb.is_finite() {
        return Err(NumericsError::NonFiniteValue { x: b });
    }
    if fa == 0.0 {
        return Ok(Zero {
            x: a,
            fx: fa,
            evaluations: 0,
            refinement: Refinement::Converged,
            residual: 0.0,
        });
    }
    if fb == 0.0 {
        return Ok(Zero {
            x: b,
            fx: fb,
            evaluations: 0,
            refinement: Refinement::Converged,
            residual: 0.0,
        });
    }
    if fa.signum() == fb.signum() {
        return Err(NumericsError::NoBracket { a, b, fa, fb });
    }
    let mut c = a;
    let mut fc = fa;
    let mut d = b - a;
    let mut e = d;
    let mut evaluations = 0;
    loop {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * opts.rel_tol * b.abs() + 0.5 * opts.abs_tol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 || evaluations >= opts.max_iter {
            let converged = m.abs() <= tol || fb == 0.0;
            return Ok(Zero {
                x: b,
                fx: fb,
                evaluations,
                refinement: if converged {
                    Refinement::Converged
                } else {
                    Refinement::IterationLimit
                },
                residual: residual(fb),
            });
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            // Interpolation: secant or inverse quadratic.
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b);
        evaluations += 1;
        if !fb.is_finite() {
            return Err(NumericsError::NonFiniteValue { x: b });
        }
    }
}

/// Find a zero of `f` in `[a, b]` (evaluates both ends).
pub fn brent<F: FnMut(f64) -> f64>(mut f: F, a: f64, b: f64, opts: BrentOptions) -> Result<Zero, NumericsError> {
    let fa = f(a);
    let fb = f(b);
    brent_with(f, a, b, fa, fb, opts).map(|z| Zero {
        evaluations: z.evaluations + 2,
        ..z
    })
}

/// What a scan found in a sign-change cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Crossing {
    /// A genuine zero (its [`Zero::refinement`] may be [`Refinement::IterationLimit`]).
    Zero(Zero),
    /// A sign change through a pole (|f| grows without bound as the bracket shrinks), or a
    /// jump of f: the bracket was lost ([`Refinement::BracketLost`]).
    Pole {
        /// Where the sign changes (Brent's point in the bracket).
        x: f64,
        /// |f(x)| / max(|f(a)|, |f(b)|) over the refined bracket (≥ the pole ratio / 1).
        residual: f64,
    },
}

/// Options for [`scan`].
#[derive(Debug, Clone, Copy)]
pub struct ScanOptions {
    /// Brent options for the refinement of each bracket.
    pub brent: BrentOptions,
    /// How many times a suspicious cell (a local minimum of |f| without sign change) is halved
    /// while looking for a hidden pair of zeros. 0 disables the refinement.
    pub refine_depth: usize,
    /// A sign-change cell is a pole, not a zero, when |f| at the converged point exceeds this
    /// fraction of min(|f(a)|, |f(b)|).
    pub pole_ratio: f64,
}

impl Default for ScanOptions {
    fn default() -> Self {
        Self {
            brent: BrentOptions::default(),
            refine_depth: 6,
            pole_ratio: 1.0,
        }
    }
}

/// Scan `f` on the sorted `grid`, refine every sign change with Brent's method, and look for
/// pairs of zeros hidden inside a grid cell: where |f| has a local minimum at a grid point
/// without a sign change on either side, the two neighbouring cells are subdivided
/// (`refine_depth` times) and any sign changes found are refined as well.
///
/// Returns the crossings in increasing x. Poles (sign changes with growing |f|) are reported as
/// [`Crossing::Pole`] so the caller can decide; use [`zeros`] to keep only zeros. A refinement
/// that runs out of iterations is kept as a zero marked [`Refinement::IterationLimit`] (the
/// caller flags it), not an error.
pub fn scan<F: Fn(f64) -> f64>(f: F, grid: &[f64], opts: ScanOptions) -> Result<Vec<Crossing>, NumericsError> {
    let vals: Vec<f64> = grid.iter().map(|&x| f(x)).collect();
    scan_values(f, grid, &vals, opts)
}

/// [`scan`] with the values of `f` on the grid already computed (`vals[k] = f(grid[k])`), for
/// callers that evaluate several functions from one expensive intermediate per grid point.
pub fn scan_values<F: Fn(f64) -> f64>(
    f: F,
    grid: &[f64],
    vals: &[f64],
    opts: ScanOptions,
) -> Result<Vec<Crossing>, NumericsError> {
    assert_eq!(grid.len(), vals.len(), "scan_values: one value per grid point");
    for (x, v) in grid.iter().zip(vals) {
        if !v.is_finite() {
            return Err(NumericsError::NonFiniteValue { x: *x });
        }
    }
    let mut out = Vec::new();
    // The sign-change cells, in order.
    let mut cells: Vec<(f64, f64, f64, f64)> = (0..grid.len().saturating_sub(1))
        .filter(|&k| vals[k] * vals[k + 1] < 0.0)
        .map(|k| (grid[k], grid[k + 1], vals[k], vals[k + 1]))
        .collect();
    // Exact zeros on grid points.
    for (k, v) in vals.iter().enumerate() {
        if *v == 0.0 {
            out.push(Crossing::Zero(Zero {
                x: grid[k],
                fx: 0.0,
                evaluations: 0,
                refinement: Refinement::Converged,
                residual: 0.0,
            }));
        }
    }
    // Suspicious minima of |f|: subdivide the two adjacent cells.
    let mut extra: Vec<(f64, f64, f64, f64)> = Vec::new();
    if opts.refine_depth > 0 {
        for k in 1..grid.len().saturating_sub(1) {
            let (l, m, r) = (vals[k - 1], vals[k], vals[k + 1]);
            let same_sign = l.signum() == m.signum() && m.signum() == r.signum();
            if same_sign && m.abs() < l.abs() && m.abs() < r.abs() {
                subdivide(&f, grid[k - 1], grid[k + 1], l, r, opts.refine_depth, &mut extra);
            }
        }
    }
    cells.extend(extra);
    for (a, b, fa, fb) in cells {
        let z = brent_status(&f, a, b, fa, fb, opts.brent)?;
        if z.fx.abs() > opts.pole_ratio * fa.abs().min(fb.abs()) {
            out.push(Crossing::Pole {
                x: z.x,
                residual: z.residual,
            });
        } else {
            out.push(Crossing::Zero(z));
        }
    }
    out.sort_by(|p, q| x_of(p).total_cmp(&x_of(q)));
    out.dedup_by(|p, q| (x_of(p) - x_of(q)).abs() <= 4.0 * f64::EPSILON * x_of(p).abs().max(1e-300));
    Ok(out)
}

fn x_of(c: &Crossing) -> f64 {
    match c {
        Crossing::Zero(z) => z.x,
        Crossing::Pole { x, .. } => *x,
    }
}

/// Recursively look for sign changes in `[a, b]` (where f(a), f(b) share a sign); every
/// sign-change sub-cell found is pushed to `out`.
fn subdivide<F: Fn(f64) -> f64>(
    f: &F,
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    depth: usize,
    out: &mut Vec<(f64, f64, f64, f64)>,
) {
    const PARTS: usize = 4;
    let mut xs = [0.0; PARTS + 1];
    let mut fs = [0.0; PARTS + 1];
    for k in 0..=PARTS {
        xs[k] = a + (b - a) * k as f64 / PARTS as f64;
        fs[k] = if k == 0 {
            fa
        } else if k == PARTS {
            fb
        } else {
            f(xs[k])
        };
    }
    let mut found = false;
    for k in 0..PARTS {
        if fs[k] * fs[k + 1] < 0.0 {
            out.push((xs[k], xs[k + 1], fs[k], fs[k + 1]));
            found = true;
        }
    }
    if found || depth <= 1 {
        return;
    }
    // Continue around the smallest |f| sample.
    let k = (1..PARTS)
        .min_by(|&i, &j| fs[i].abs().total_cmp(&fs[j].abs()))
        .unwrap_or(1);
    if fs[k].abs() < fs[k - 1].abs() && fs[k].abs() < fs[k + 1].abs() {
        subdivide(f, xs[k - 1], xs[k + 1], fs[k - 1], fs[k + 1], depth - 1, out);
    }
}

/// Only the genuine zeros of a scan.
pub fn zeros(crossings: &[Crossing]) -> Vec<f64> {
    crossings
        .iter()
        .filter_map(|c| match c {
            Crossing::Zero(z) => Some(z.x),
            Crossing::Pole { .. } => None,
        })
        .collect()
}

/// `n` equally spaced points from `a` to `b` inclusive.
pub fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    match n {
        0 => vec![],
        1 => vec![a],
        _ => (0..n).map(|k| a + (b - a) * k as f64 / (n - 1) as f64).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_cube_root_of_two_to_round_off() {
        let z = brent(|x| x * x * x - 2.0, 0.0, 3.0, BrentOptions::default()).unwrap();
        assert!((z.x - 2f64.cbrt()).abs() < 4.0 * f64::EPSILON * 2f64.cbrt());
        assert!(z.evaluations < 20, "{} evaluations", z.evaluations);
    }

    #[test]
    fn brent_rejects_non_bracket_and_nan() {
        assert!(matches!(
            brent(|x| x * x + 1.0, -1.0, 1.0, BrentOptions::default()),
            Err(NumericsError::NoBracket { .. })
        ));
        assert!(matches!(
            brent(
                |x| if x > 0.5 { f64::NAN } else { x - 0.7 },
                0.0,
                1.0,
                BrentOptions::default()
            ),
            Err(NumericsError::NonFiniteValue { .. })
        ));
    }

    #[test]
    fn brent_handles_tiny_and_huge_scales() {
        let z = brent(|x| x - 3e-200, 0.0, 1e-199, BrentOptions::default()).unwrap();
        assert!((z.x / 3e-200 - 1.0).abs() < 1e-14);
        let z = brent(|x| x - 7e150, 0.0, 1e151, BrentOptions::default()).unwrap();
        assert!((z.x / 7e150 - 1.0).abs() < 1e-14);
    }

    #[test]
    fn scan_finds_all_sine_zeros() {
        let grid = linspace(0.5, 20.0, 60);
        let z = zeros(&scan(f64::sin, &grid, ScanOptions::default()).unwrap());
        let expected: Vec<f64> = (1..=6).map(|k| k as f64 * std::f64::consts::PI).collect();
        assert_eq!(z.len(), expected.len(), "{z:?}");
        for (a, b) in z.iter().zip(&expected) {
            assert!((a - b).abs() < 1e-13);
        }
    }

    #[test]
    fn scan_refinement_finds_a_close_pair_inside_one_cell() {
        // Zeros at 1.000 and 1.002: the coarse grid (step 0.1) shows no sign change.
        let f = |x: f64| (x - 1.0) * (x - 1.002) + 1e-9;
        let grid = linspace(0.05, 2.05, 21);
        let plain = ScanOptions {
            refine_depth: 0,
            ..Default::default()
        };
        assert!(zeros(&scan(f, &grid, plain).unwrap()).is_empty());
        let z = zeros(&scan(f, &grid, ScanOptions::default()).unwrap());
        assert_eq!(z.len(), 2, "{z:?}");
        assert!((z[0] - 1.0).abs() < 1e-5 && (z[1] - 1.002).abs() < 1e-5);
    }

    #[test]
    fn a_scan_keeps_an_unconverged_zero_marked_and_brent_refuses_it() {
        let starved = ScanOptions {
            brent: BrentOptions {
                max_iter: 1,
                ..Default::default()
            },
            ..Default::default()
        };
        let grid = linspace(0.5, 7.0, 5);
        let c = scan(f64::sin, &grid, starved).unwrap();
        let z: Vec<&Zero> = c
            .iter()
            .filter_map(|c| if let Crossing::Zero(z) = c { Some(z) } else { None })
            .collect();
        assert_eq!(z.len(), 2, "{c:?}");
        assert!(z
            .iter()
            .all(|z| z.refinement == Refinement::IterationLimit && z.residual > 1e-6));
        let good = scan(f64::sin, &grid, ScanOptions::default()).unwrap();
        for c in &good {
            let Crossing::Zero(z) = c else { panic!("{c:?}") };
            assert_eq!(z.refinement, Refinement::Converged);
            assert!(z.residual < 1e-14, "{z:?}");
        }
        assert!(matches!(
            brent(f64::sin, 2.0, 4.0, starved.brent),
            Err(NumericsError::BrentNotConverged { .. })
        ));
    }

    #[test]
    fn scan_marks_poles() {
        // tan has poles at pi/2 and zeros at pi.
        let grid = linspace(0.3, 4.0, 50);
        let c = scan(f64::tan, &grid, ScanOptions::default()).unwrap();
        let poles: Vec<f64> = c
            .iter()
            .filter_map(|c| {
                if let Crossing::Pole { x, .. } = c {
                    Some(*x)
                } else {
                    None
                }
            })
            .collect();
        assert_eq!(poles.len(), 1);
        assert!((poles[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-10);
        let z = zeros(&c);
        assert_eq!(z.len(), 1);
        assert!((z[0] - std::f64::consts::PI).abs() < 1e-13);
    }
}
