//! Natural frequencies: coarse sign-change scan of the real characteristic function, Brent
//! refinement, explicit rigid-mode test at ω = 0, labels.

use super::charfn::{characteristic, characteristic_with_guess, characteristics_of, RootSet, PARITIES};
use super::coeffs::{Coeffs, Freq};
use super::shape::{ModeShape, STRAIN_FREE};
use super::{Direction, Kind, Parity, ShellError, ShellMode, ShellParams};
use crate::numerics::bracket::{self, BrentOptions, Crossing, ScanOptions};
use crate::numerics::diagnostics::{self, Refinement, Warning, WarningKind};
use crate::numerics::C64;
use rayon::prelude::*;
use std::cell::Cell;
use std::f64::consts::PI;

/// Grid points per unit of w̄ = ω/ω_c for a shell with L ≤ 2a (at least [`MIN_GRID`] per
/// scanned interval); see [`grid_per_unit`].
const GRID_PER_UNIT: f64 = 150.0;
/// Cap of the density factor L/2a of longer shells.
const MAX_LENGTH_FACTOR: f64 = 100.0;

/// Grid density of the scan. The axial modes of one n crowd together near the bottom of each
/// branch as the shell gets longer, so the grid is refined by L/2a (capped at
/// [`MAX_LENGTH_FACTOR`]). Checked against the Ritz solver: with the short-shell density a
/// shell of L = 20a lost 28 of 443 modes at rest (n = 1..12, 500 Hz), with this one none, and
/// none for L = 6a and 10a (at rest and at 100 rad/s). At L = 40a the Ritz solver itself did
/// not converge (degree 120), so `--verify` reports that rather than a check.
fn grid_per_unit(c: &Coeffs) -> f64 {
    GRID_PER_UNIT * c.half_len.clamp(1.0, MAX_LENGTH_FACTOR)
}

const MIN_GRID: usize = 64;
/// Largest scan grid of one wave number (points per parity); a larger one means parameters
/// far outside any shell (or an f_max far above the model's range) and is refused before
/// anything is allocated.
pub const MAX_SCAN_POINTS: f64 = 2.0e6;

/// Grid points of the scan of one wave number at one speed (both signs of ω when rotating),
/// computed in floating point so that no size overflows: the work unit of the shell's budget.
pub fn scan_points(p: &ShellParams, speed_rad_s: f64, fmax_hz: f64) -> f64 {
    let c = Coeffs::new(p, speed_rad_s);
    let wmax = 2.0 * PI * fmax_hz / c.omega_c;
    let npts = (wmax * grid_per_unit(&c)).max(MIN_GRID as f64);
    if is_even(&c, 1) {
        npts + 2.0
    } else {
        2.0 * npts + 4.0
    }
}

/// The scan size of one wave number, refused beyond [`MAX_SCAN_POINTS`] with the numbers.
fn checked_points(c: &Coeffs, wmax: f64) -> Result<usize, ShellError> {
    let npts = (wmax * grid_per_unit(c)).max(MIN_GRID as f64);
    // NaN (a degenerate ω_c) is refused too.
    if npts.is_nan() || npts > MAX_SCAN_POINTS {
        return Err(crate::input::InputError::TooMuchWork {
            needed: npts,
            limit: MAX_SCAN_POINTS,
            unit: format!(
                "scan points per wave number (f_max is {:e} times the shell's frequency unit omega_c = sqrt(K/(rho h))/a = {:e} rad/s)",
                wmax, c.omega_c
            ),
            how: "a fixed limit of the shell scan".into(),
            narrow: "lower --fmax, or check shell.radius, shell.youngs_modulus, shell.thickness and shell.density".into(),
        }
        .into());
    }
    Ok(npts as usize)
}
/// |w̄| below which a zero is a rigid-body mode at ω = 0 (≈ 1e-5 ω_c).
const RIGID_WBAR: f64 = 1e-5;

/// A natural frequency before labelling: signed w̄, parity, whether it is a rigid double zero
/// (at ω = 0, or at ω = nΩ when rotating), how its refinement went (the residual ratio of F
/// over its bracket, and the number of cells of the scan that found it), and the roots s_r of
/// the scan point nearest to it (Newton's starting point for the roots of its shape).
#[derive(Debug, Clone, Copy)]
struct Root {
    wbar: f64,
    parity: Parity,
    at_zero: bool,
    refinement: Refinement,
    residual: f64,
    cells: usize,
    guess: Option<[C64; 4]>,
}

impl Root {
    /// A root found without refinement (a rigid double zero, or one located by `zeros_near`).
    fn exact(wbar: f64, parity: Parity, at_zero: bool) -> Self {
        Root {
            wbar,
            parity,
            at_zero,
            refinement: Refinement::Converged,
            residual: 0.0,
            cells: 1,
            guess: None,
        }
    }

    /// The root with the roots s_r of a nearby scan point as the shape's starting point.
    fn near(self, guess: Option<[C64; 4]>) -> Self {
        Root { guess, ..self }
    }
}

/// The roots s_r of the quartic at the points t of a scan grid (`None` where they failed):
/// the starting points of Newton's method for the refinements of the scan's sign changes and
/// for the mode shapes at its zeros, instead of the general root finder.
struct GridRoots {
    t: Vec<f64>,
    s: Vec<Option<[C64; 4]>>,
}

impl GridRoots {
    /// The grid point nearest to t (of two equally near, the lower) and its roots, if they
    /// did not fail.
    fn near(&self, t: f64) -> Option<(f64, [C64; 4])> {
        let k = self.t.partition_point(|&x| x < t);
        let pick = match (k.checked_sub(1), self.t.get(k)) {
            (Some(a), Some(&b)) => {
                if t - self.t[a] <= b - t {
                    a
                } else {
                    k
                }
            }
            (Some(a), None) => a,
            (None, Some(_)) => k,
            (None, None) => return None,
        };
        self.s[pick].map(|s| (self.t[pick], s))
    }

    /// The roots of the grid point nearest to t ([`GridRoots::near`]) alone.
    fn roots_near(&self, t: f64) -> Option<[C64; 4]> {
        self.near(t).map(|(_, s)| s)
    }
}

/// Sign changes of F (which has no poles) that did not refine to a zero: (signed w̄, parity,
/// residual ratio).
type Lost = Vec<(f64, Parity, f64)>;

/// Is the problem even in ω (Ω = 0, or n = 0 where the Coriolis coupling only flips V)?
/// Then F depends on λ = w̄² only and each mode is a standing wave listed once.
fn is_even(c: &Coeffs, n: u32) -> bool {
    c.o == 0.0 || n == 0
}

/// Scan options of the spectrum and of [`zeros_near`].
fn scan_options() -> ScanOptions {
    ScanOptions {
        // Converge to round-off: mode shapes are built at these frequencies, and the edge
        // residual of near-torsion n = 0 modes is sensitive to ω at the 1e-15 level. The
        // absolute floor (1e-17 in w̄) is below the relative tolerance 4ε|w̄| wherever
        // |w̄| > 0.01, so a root's digits do not depend on the bracket it was refined from or on
        // the round-off of F. (With the floor 1e-14 used until 2026-12-24, the roots below a few
        // hertz of the example shell moved by up to 5e-12 relative when F's arithmetic changed.)
        brent: BrentOptions {
            rel_tol: 2.0 * f64::EPSILON,
            abs_tol: 1e-17,
            max_iter: 200,
        },
        ..ScanOptions::default()
    }
}

/// The trial frequency at scan abscissa t: t = w̄, except for the even problems, which scan
/// the signed variable t with λ = t|t| — a sign change across t = 0 is then a zero at λ = 0
/// (rigid-body mode: a double zero in ω, invisible to an ω scan).
fn scan_freq(c: &Coeffs, n: u32, t: f64) -> Freq {
    if is_even(c, n) {
        Freq::from_lambda(c, t * t.abs())
    } else {
        Freq::real(c, t)
    }
}

/// What the scan of one wave number found: the roots in |w̄| ≤ w̄max, the sign changes that
/// were not zeros (F has no poles, so each is a lost bracket), and every zero of F on the
/// scan's range per parity (signed w̄, also those past w̄max; the even problems' standing
/// roots as ±w̄; not the rigid double zeros): the predictions of the next speed of a Campbell
/// diagram.
struct Scanned {
    roots: Vec<Root>,
    lost: Lost,
    found: [Vec<f64>; 2],
}

/// Signed w̄ of every zero of wave number n, both parities, in |w̄| ≤ wmax, and the sign
/// changes that were not zeros (F has no poles, so each is a lost bracket).
///
/// Both parities are scanned on one grid: the roots and null vectors at a grid point are
/// computed once and serve both characteristic functions.
fn roots_of(c: &Coeffs, n: u32, wmax: f64) -> Result<Scanned, ShellError> {
    roots_with(c, n, wmax, scan_options())
}

/// [`roots_of`] with the scan's options (tests shrink the iteration budget).
fn roots_with(c: &Coeffs, n: u32, wmax: f64, opts: ScanOptions) -> Result<Scanned, ShellError> {
    let grid = scan_grid(c, n, wmax)?;
    let (vals, roots) = grid_values(c, n, &grid);
    let grid = GridRoots { t: grid, s: roots };
    let crossings = crossings(c, n, &grid, &vals, opts)?;
    Ok(collect(c, n, wmax, crossings, &grid))
}

/// The scan grid of wave number n: [`checked_points`] per unit of the range, which runs two
/// cells past ±wmax, so that a close pair of zeros just inside the range still shows as a
/// local minimum of |F| at an interior grid point (the hidden-pair test); zeros beyond wmax
/// are dropped by [`collect`].
fn scan_grid(c: &Coeffs, n: u32, wmax: f64) -> Result<Vec<f64>, ShellError> {
    let npts = checked_points(c, wmax)?;
    let reach = wmax * (1.0 + 2.0 / npts as f64);
    Ok(if is_even(c, n) {
        bracket::linspace(RIGID_WBAR, reach, npts + 2)
    } else {
        // An even number of points keeps ω = 0 off the grid.
        bracket::linspace(-reach, reach, 2 * npts + 4)
    })
}

/// F of both parities at the grid points (NaN where the roots fail, which the scan reports),
/// the quartic's roots continued by Newton's method from the previous points: the guesses
/// extrapolate the roots of the last three points by the parabola through them (the grid is
/// equally spaced in t), or of the last two by a line, so that Newton's method starts about
/// h³ instead of h from the roots. After a point where the general root finder ran (the
/// roots in another order) or the roots failed, the history restarts there. With the roots
/// s_r of every point (`None` where they failed).
fn grid_values(c: &Coeffs, n: u32, grid: &[f64]) -> ([Vec<f64>; 2], Vec<Option<[C64; 4]>>) {
    let mut vals = [Vec::with_capacity(grid.len()), Vec::with_capacity(grid.len())];
    let mut roots = Vec::with_capacity(grid.len());
    // The roots of the last points, newest first, in one consistent order.
    let mut hist: Vec<[C64; 4]> = Vec::with_capacity(4);
    for &t in grid {
        let guess: Option<[C64; 4]> = match hist[..] {
            [] => None,
            [a] => Some(a),
            [a, b] => Some(std::array::from_fn(|k| a[k] * 2.0 - b[k])),
            [a, b, c, ..] => Some(std::array::from_fn(|k| (a[k] - b[k]) * 3.0 + c[k])),
        };
        match RootSet::continued(c, n, scan_freq(c, n, t), guess.as_ref()) {
            Ok((r, polished)) => {
                for (v, f) in vals.iter_mut().zip(characteristics_of(c, n, &r)) {
                    v.push(f.re);
                }
                if !polished {
                    hist.clear();
                }
                hist.insert(0, r.s);
                hist.truncate(3);
                roots.push(Some(r.s));
            }
            Err(_) => {
                hist.clear();
                vals.iter_mut().for_each(|v| v.push(f64::NAN));
                roots.push(None);
            }
        }
    }
    (vals, roots)
}

/// The crossings of F of both parities on the grid ([`bracket::scan_values`]: sign changes
/// refined by Brent's method, hidden pairs).
fn crossings(
    c: &Coeffs,
    n: u32,
    grid: &GridRoots,
    vals: &[Vec<f64>; 2],
    opts: ScanOptions,
) -> Result<[Vec<Crossing>; 2], ShellError> {
    let mut out = [Vec::new(), Vec::new()];
    for ((out, vals), parity) in out.iter_mut().zip(vals).zip(PARITIES) {
        let last = Cell::new(None);
        let f = |t: f64| continued(c, n, parity, t, &last, Some(grid));
        *out = bracket::scan_values(f, &grid.t, vals, opts)?;
    }
    Ok(out)
}

/// The roots of wave number n from the crossings of a scan on `grid`, with the rigid double
/// zeros added.
fn collect(c: &Coeffs, n: u32, wmax: f64, crossings: [Vec<Crossing>; 2], grid: &GridRoots) -> Scanned {
    let cells = grid.t.len().saturating_sub(1);
    let even = is_even(c, n);
    let mut out = Vec::new();
    let mut lost = Vec::new();
    let mut found = [Vec::new(), Vec::new()];
    for ((crossings, parity), found) in crossings.into_iter().zip(PARITIES).zip(found.iter_mut()) {
        let last = Cell::new(None);
        let f = |t: f64| continued(c, n, parity, t, &last, Some(grid));
        if even {
            let (fm, fp) = (f(-RIGID_WBAR), f(RIGID_WBAR));
            if fm.is_finite() && fp.is_finite() && fm * fp < 0.0 {
                out.push(Root::exact(0.0, parity, true).near(grid.roots_near(RIGID_WBAR)));
            }
        }
        let first = out.len();
        for cr in crossings {
            match cr {
                Crossing::Zero(z) => {
                    found.push(z.x);
                    if even {
                        found.push(-z.x);
                    }
                    if z.x.abs() <= wmax {
                        out.push(Root {
                            wbar: z.x,
                            parity,
                            at_zero: false,
                            refinement: z.refinement,
                            residual: z.residual,
                            cells,
                            guess: grid.roots_near(z.x),
                        });
                    }
                }
                Crossing::Pole { x, residual } if x.abs() <= wmax => lost.push((x, parity, residual)),
                _ => {}
            }
        }
        found.sort_by(f64::total_cmp);
        // A motion fixed in space (ω = nΩ, e.g. the n = 1 rigid translation) is a double zero
        // at any speed: F ∝ (ω − nΩ)² without a sign change. Detect it by its quadratic growth.
        let t0 = n as f64 * c.o;
        if !even && t0.abs() <= wmax && out[first..].iter().all(|r| (r.wbar - t0).abs() > 1e-6 * t0.abs()) {
            let (f1, f2, f3) = (f(t0 * (1.0 + 1e-4)), f(t0 * (1.0 + 1e-3)), f(t0 * (1.0 - 1e-4)));
            if f1 != 0.0 && (80.0..120.0).contains(&(f2 / f1)) && (0.8..1.2).contains(&(f3 / f1)) {
                out.push(Root::exact(t0, parity, true).near(grid.roots_near(t0)));
            }
        }
    }
    Scanned {
        roots: out,
        lost,
        found,
    }
}

/// Grid cells of the scan per cell of the coarse grid of a continued scan ([`roots_predicted`]).
const COARSE: usize = 4;
/// Coarse cells below ±w̄max that a continued scan keeps at the full density (with the two
/// cells past it), where roots enter and leave the range.
const BAND: usize = 2;

/// |w̄| below which a continued scan keeps the full grid. Chosen when Brent's absolute floor
/// was 5e-15 in w̄ (more than 1e-13 of a root there), so that a root refined from another
/// bracket could differ from the full scan's by more than 1e-12 relative (the n = 1 tilt at
/// 2 Hz did); the floor is now 1e-17 ([`scan_options`]), and the band is kept.
const LOW_WBAR: f64 = 0.05;

/// The coarse grid of a continued scan: every [`COARSE`]-th point of the scan grid, and every
/// point within [`BAND`] coarse cells of the range's ends or with |w̄| < [`LOW_WBAR`]; with,
/// per cell, whether it is a coarse one.
fn coarse_grid(fine: &[f64], wmax: f64) -> (Vec<f64>, Vec<bool>) {
    let h = if fine.len() > 1 { fine[1] - fine[0] } else { 0.0 };
    let band = wmax - (BAND * COARSE) as f64 * h;
    let mut grid = Vec::with_capacity(fine.len() / COARSE + 4 * BAND * COARSE);
    let mut coarse = Vec::with_capacity(grid.capacity());
    let mut last = 0;
    for (i, &x) in fine.iter().enumerate() {
        if i == 0 || i % COARSE == 0 || x.abs() >= band || x.abs() < LOW_WBAR || i + 1 == fine.len() {
            if i > 0 {
                coarse.push(i - last > 1);
            }
            grid.push(x);
            last = i;
        }
    }
    (grid, coarse)
}

/// The roots of wave number n at one speed of a Campbell diagram, from the roots `predicted`
/// (per parity, signed w̄, sorted) of the previous speeds: F is evaluated on the coarse grid
/// ([`coarse_grid`]), and the scan is accepted only if every coarse cell holds as many
/// predicted roots as it has sign changes (one or none, so a cell with two predicted roots is
/// refused), no exact zero sits on a grid point, and the hidden-pair test finds nothing in
/// the coarse cells; then its sign changes are refined as the full scan's are. `None` when the
/// check fails: the caller scans on the full grid ([`roots_of`]), the safety net.
fn roots_predicted(c: &Coeffs, n: u32, wmax: f64, predicted: &[Vec<f64>; 2]) -> Result<Option<Scanned>, ShellError> {
    let fine = scan_grid(c, n, wmax)?;
    let (grid, coarse) = coarse_grid(&fine, wmax);
    let (vals, roots) = grid_values(c, n, &grid);
    let counts = |p: &[f64], a: f64, b: f64| p.partition_point(|&x| x < b) - p.partition_point(|&x| x < a);
    for (vals, predicted) in vals.iter().zip(predicted) {
        if vals.iter().any(|v| !v.is_finite() || *v == 0.0) {
            return Ok(None);
        }
        for k in (0..coarse.len()).filter(|&k| coarse[k]) {
            let sign_change = usize::from(vals[k] * vals[k + 1] < 0.0);
            if counts(predicted, grid[k], grid[k + 1]) != sign_change {
                return Ok(None);
            }
        }
    }
    let grid = GridRoots { t: grid, s: roots };
    let crossings = crossings(c, n, &grid, &vals, scan_options())?;
    for (crossings, vals) in crossings.iter().zip(&vals) {
        let changes = (0..coarse.len())
            .filter(|&k| coarse[k] && vals[k] * vals[k + 1] < 0.0)
            .count();
        let mut zeros = 0;
        for cr in crossings {
            match cr {
                Crossing::Pole { .. } => return Ok(None),
                Crossing::Zero(z) => {
                    let k = grid.t.partition_point(|&x| x <= z.x).saturating_sub(1);
                    zeros += usize::from(coarse.get(k).copied().unwrap_or(false));
                }
            }
        }
        if zeros != changes {
            return Ok(None);
        }
    }
    Ok(Some(collect(c, n, wmax, crossings, &grid)))
}

/// The roots of the next speed predicted from those found at the previous speeds (`prev`,
/// oldest first, at most two used): by the secant through a root's last two values where the
/// two lists pair it unambiguously (each the other's nearest), else its last value. Sorted;
/// for the even problems the scan variable t ≥ 0 only.
fn predict(prev: &[(f64, [Vec<f64>; 2])], speed: f64, even: bool) -> [Vec<f64>; 2] {
    let nearest = |list: &[f64], x: f64| {
        list.iter()
            .copied()
            .min_by(|a, b| (a - x).abs().total_cmp(&(b - x).abs()))
    };
    let mut out = [Vec::new(), Vec::new()];
    let Some((s1, last)) = prev.last() else {
        return out;
    };
    let before = prev.len().checked_sub(2).map(|k| &prev[k]);
    for (p, out) in out.iter_mut().enumerate() {
        for &r1 in &last[p] {
            let secant = before.and_then(|(s2, older)| {
                let r2 = nearest(&older[p], r1)?;
                let back = nearest(&last[p], r2)?;
                let x = r1 + (r1 - r2) * (speed - s1) / (s1 - s2);
                (back == r1 && x.is_finite()).then_some(x)
            });
            let x = secant.unwrap_or(r1);
            if !even || x > 0.0 {
                out.push(x);
            }
        }
        out.sort_by(f64::total_cmp);
    }
    out
}

/// F at scan abscissa t, with Newton's guesses the roots of whichever is nearer to t: the
/// previous evaluation (`last`: its t and roots) or the nearest point of the scan `grid`
/// (NaN on failure, which the scan reports).
fn continued(
    c: &Coeffs,
    n: u32,
    parity: Parity,
    t: f64,
    last: &Cell<Option<(f64, [C64; 4])>>,
    grid: Option<&GridRoots>,
) -> f64 {
    let guess = match (last.get(), grid.and_then(|g| g.near(t))) {
        (Some(l), Some(g)) if (t - g.0).abs() < (t - l.0).abs() => Some(g.1),
        (l, g) => l.or(g).map(|(_, s)| s),
    };
    match characteristic_with_guess(c, n, parity, scan_freq(c, n, t), guess.as_ref()) {
        Ok((v, r)) => {
            last.set(Some((t, r.s)));
            v.re
        }
        Err(_) => f64::NAN,
    }
}

/// Zeros of F for (n, parity) within `cells` cells of the spectrum's scan grid of w̄₀
/// (w̄ = ω/ω_c), on a local grid [`LOCAL_GRID`] times finer, with the same refinement of
/// hidden pairs: recovers a mode the scan missed, given an estimate w̄₀ of it (a Ritz
/// eigenvalue). For the even problems only |w̄| matters and the zeros are returned as w̄ ≥ 0.
pub(crate) fn zeros_near(c: &Coeffs, n: u32, parity: Parity, wbar0: f64, cells: f64) -> Result<Vec<f64>, ShellError> {
    let half_width = cells / grid_per_unit(c);
    let center = if is_even(c, n) { wbar0.abs() } else { wbar0 };
    let (lo, hi) = (center - half_width, center + half_width);
    let lo = if is_even(c, n) { lo.max(RIGID_WBAR) } else { lo };
    if hi <= lo {
        return Ok(Vec::new());
    }
    let last = Cell::new(None);
    let f = |t: f64| continued(c, n, parity, t, &last, None);
    let npts = ((hi - lo) * grid_per_unit(c) * LOCAL_GRID as f64) as usize;
    let grid = bracket::linspace(lo, hi, npts.clamp(MIN_GRID, 100_000));
    Ok(bracket::zeros(&bracket::scan(f, &grid, scan_options())?))
}

/// A complex zero of F for (n, parity) — F is an entire function of ω — by the secant method
/// from the estimate w̄₀ (a complex Ritz eigenvalue), to round-off. `None` if the iteration
/// does not settle (steps below 1e-10 |w̄|) within 1e-3 relative of w̄₀.
pub(crate) fn complex_zero_near(c: &Coeffs, n: u32, parity: Parity, wbar0: C64) -> Option<C64> {
    let f = |w: C64| characteristic(c, n, parity, Freq::complex(c, w)).ok().map(|(v, _)| v);
    let (mut w0, mut w1) = (wbar0, wbar0 * (1.0 + 1e-7));
    let (mut f0, mut f1) = (f(w0)?, f(w1)?);
    let mut step = (w1 - w0).norm();
    for _ in 0..60 {
        let den = f1 - f0;
        // An exact zero, or two equal values in the round-off noise of F: settled.
        if f1.norm_sqr() == 0.0 || den.norm_sqr() == 0.0 {
            break;
        }
        let w2 = w1 - f1 * (w1 - w0) / den;
        step = (w2 - w1).norm();
        (w0, f0) = (w1, f1);
        w1 = w2;
        f1 = f(w1)?;
        // Past 1e-13 the steps only wander in the noise of F.
        if step <= 1e-13 * w1.norm() {
            break;
        }
    }
    let settled = step <= 1e-10 * w1.norm() || f1.norm_sqr() == 0.0;
    (settled && (w1 - wbar0).norm() <= 1e-3 * wbar0.norm()).then_some(w1)
}

/// Refinement factor of [`zeros_near`] over the spectrum's grid.
const LOCAL_GRID: usize = 64;

/// The labelled mode (except m) at a zero w̄ of F for (n, parity) found by [`zeros_near`].
pub(crate) fn mode_at(
    p: &ShellParams,
    c: &Coeffs,
    n: u32,
    parity: Parity,
    wbar: f64,
    speed: f64,
) -> Result<ShellMode, ShellError> {
    Ok(describe(p, c, n, Root::exact(wbar, parity, false), speed)?.0)
}

/// Label m and sort a spectrum of one speed (see [`spectrum`]).
pub(crate) fn label_and_sort(modes: &mut [ShellMode]) {
    label_m(modes);
    modes.sort_by(spectrum_order);
}

/// The order of a spectrum: by n, direction, parity, then frequency.
fn spectrum_order(a: &ShellMode, b: &ShellMode) -> std::cmp::Ordering {
    (a.n, a.direction as u8, a.parity as u8)
        .cmp(&(b.n, b.direction as u8, b.parity as u8))
        .then(a.f_hz.total_cmp(&b.f_hz))
}

/// Validate inputs common to the spectrum functions.
pub(crate) fn check_inputs(p: &ShellParams, ns: &[u32], speed: f64, fmax_hz: f64) -> Result<(), ShellError> {
    p.validate()?;
    if !(fmax_hz.is_finite() && fmax_hz > 0.0 && fmax_hz <= 1e6) {
        return Err(ShellError::Fmax { fmax_hz });
    }
    if !speed.is_finite() {
        return Err(ShellError::Speed { speed_rad_s: speed });
    }
    if let Some(&n) = ns.iter().find(|&&n| n > super::MAX_N) {
        return Err(ShellError::WaveNumber { n });
    }
    Ok(())
}

/// Every natural frequency with rotating-frame f ≤ `fmax_hz` for the wave numbers `ns` at
/// speed Ω = `speed_rad_s`: forward and backward (each standing mode once at Ω = 0), labelled.
pub fn spectrum(p: &ShellParams, ns: &[u32], speed_rad_s: f64, fmax_hz: f64) -> Result<Vec<ShellMode>, ShellError> {
    Ok(spectrum_with_shapes(p, ns, speed_rad_s, fmax_hz)?
        .into_iter()
        .map(|(m, _)| m)
        .collect())
}

/// [`spectrum`] with the warnings of its numerical health (see
/// [`diagnostics`]): per found root its refinement and the
/// residual ratio of F, the relative residual of the free-edge conditions of its mode shape
/// ([`ModeShape::edge_residual`]) and the second-smallest singular value of the boundary
/// matrix ([`ModeShape::null_space_gap`]); and every sign change of F that was not a zero (F has
/// no poles). Empty for a healthy spectrum.
pub fn spectrum_checked(
    p: &ShellParams,
    ns: &[u32],
    speed_rad_s: f64,
    fmax_hz: f64,
) -> Result<(Vec<ShellMode>, Vec<Warning>), ShellError> {
    let (modes, warnings) = spectrum_checked_with_shapes(p, ns, speed_rad_s, fmax_hz)?;
    Ok((modes.into_iter().map(|(m, _)| m).collect(), warnings))
}

/// [`spectrum`] with the mode shape of every mode.
pub(crate) fn spectrum_with_shapes(
    p: &ShellParams,
    ns: &[u32],
    speed_rad_s: f64,
    fmax_hz: f64,
) -> Result<Vec<(ShellMode, ModeShape)>, ShellError> {
    Ok(shapes(p, ns, speed_rad_s, fmax_hz, false)?.0)
}

/// Modes with their shapes, and the warnings of their numerical health.
pub(crate) type CheckedShapes = (Vec<(ShellMode, ModeShape)>, Vec<Warning>);

/// [`spectrum_checked`] with the mode shape of every mode.
pub(crate) fn spectrum_checked_with_shapes(
    p: &ShellParams,
    ns: &[u32],
    speed_rad_s: f64,
    fmax_hz: f64,
) -> Result<CheckedShapes, ShellError> {
    shapes(p, ns, speed_rad_s, fmax_hz, true)
}

/// The modes with their shapes, and with `warn` the warnings of their numerical health (without,
/// none: the edge residuals of the shapes are not computed, the modes are the same).
fn shapes(
    p: &ShellParams,
    ns: &[u32],
    speed_rad_s: f64,
    fmax_hz: f64,
    warn: bool,
) -> Result<CheckedShapes, ShellError> {
    check_inputs(p, ns, speed_rad_s, fmax_hz)?;
    let c = Coeffs::new(p, speed_rad_s);
    let wmax = 2.0 * PI * fmax_hz / c.omega_c;
    let per_job: Vec<Result<CheckedShapes, ShellError>> = ns
        .par_iter()
        .map(|&n| described(p, &c, n, speed_rad_s, roots_of(&c, n, wmax)?, warn))
        .collect();
    assemble(per_job)
}

/// The spectra of a Campbell diagram: at each of `speeds`, the modes with their shapes and the
/// warnings, as [`spectrum_checked_with_shapes`] gives them (the same roots to Brent's
/// tolerance, 2ε relative), with the work of neighbouring speeds shared when `continued`: per
/// wave number, each speed's roots are predicted from the previous two speeds' ([`predict`])
/// and confirmed by a scan on a coarse grid ([`roots_predicted`]); where that check fails, and
/// for the paper form with N_x,i ≠ 0 (not self-adjoint: real roots can meet and leave the real
/// axis), the speed is scanned on the full grid. Without `continued` every speed is scanned
/// on the full grid (the tests compare the two). The first error in the order speed, then
/// wave number.
pub(crate) fn campbell_spectra(
    p: &ShellParams,
    ns: &[u32],
    speeds: &[f64],
    fmax_hz: f64,
    continued: bool,
) -> Result<Vec<CheckedShapes>, ShellError> {
    let self_adjoint = !(p.edge_conditions == super::EdgeConditions::Paper && p.axial_tension != 0.0);
    let per_n: Vec<Vec<Result<CheckedShapes, ShellError>>> = ns
        .par_iter()
        .map(|&n| {
            // The roots found at the last two speeds: (speed, per parity signed w̄).
            let mut prev: Vec<(f64, [Vec<f64>; 2])> = Vec::new();
            let mut out = Vec::with_capacity(speeds.len());
            for &speed in speeds {
                let r = campbell_step(p, n, speed, fmax_hz, continued && self_adjoint, &mut prev);
                if r.is_err() {
                    prev.clear();
                }
                out.push(r);
            }
            out
        })
        .collect();
    let mut per_n: Vec<_> = per_n.into_iter().map(Vec::into_iter).collect();
    let mut out = Vec::with_capacity(speeds.len());
    for &speed in speeds {
        check_inputs(p, ns, speed, fmax_hz)?;
        let per_job: Vec<_> = per_n.iter_mut().filter_map(Iterator::next).collect();
        out.push(assemble(per_job)?);
    }
    Ok(out)
}

/// One speed of wave number n in [`campbell_spectra`]: the roots predicted from `prev`
/// (the roots of the last two speeds, oldest first) if `continued`, else or where the coarse
/// check fails scanned on the full grid; `prev` then gets this speed's roots.
fn campbell_step(
    p: &ShellParams,
    n: u32,
    speed: f64,
    fmax_hz: f64,
    continued: bool,
    prev: &mut Vec<(f64, [Vec<f64>; 2])>,
) -> Result<CheckedShapes, ShellError> {
    check_inputs(p, &[n], speed, fmax_hz)?;
    let c = Coeffs::new(p, speed);
    let wmax = 2.0 * PI * fmax_hz / c.omega_c;
    let guessed = if continued && !prev.is_empty() {
        roots_predicted(&c, n, wmax, &predict(prev, speed, is_even(&c, n)))?
    } else {
        None
    };
    let scanned = match guessed {
        Some(s) => s,
        None => roots_of(&c, n, wmax)?,
    };
    prev.push((speed, scanned.found.clone()));
    if prev.len() > 2 {
        prev.remove(0);
    }
    described(p, &c, n, speed, scanned, true)
}

/// The modes of wave number n (before the labels m) with their shapes from the roots of its
/// scan, and with `warn` the warnings.
fn described(
    p: &ShellParams,
    c: &Coeffs,
    n: u32,
    speed_rad_s: f64,
    scanned: Scanned,
    warn: bool,
) -> Result<CheckedShapes, ShellError> {
    let mut modes = Vec::with_capacity(scanned.roots.len());
    let mut warnings = Vec::new();
    for r in &scanned.roots {
        let (m, s) = describe(p, c, n, *r, speed_rad_s)?;
        if warn {
            warnings.extend(root_warnings(&m, &s, r));
        }
        modes.push((m, s));
    }
    for (wbar, parity, residual) in scanned.lost.into_iter().filter(|_| warn) {
        let f_hz = (wbar * c.omega_c).abs() / (2.0 * PI);
        warnings.push(
            Warning::new(
                WarningKind::BracketLost,
                format!(
                    "shell n = {n} {parity} at {speed_rad_s} rad/s: a sign change of F near {f_hz:.6} Hz did not refine to a zero (|F| {residual:.1e} of its size over the bracket; F has no poles), a mode may be missing there"
                ),
                residual,
                1.0,
            )
            .at(Some(n as i64), Some(speed_rad_s), Some(f_hz)),
        );
    }
    Ok((modes, warnings))
}

/// The spectrum of one speed from its wave numbers' modes (in the order of the wave numbers):
/// the first error, or the modes labelled m and sorted, and the warnings.
fn assemble(per_job: Vec<Result<CheckedShapes, ShellError>>) -> Result<CheckedShapes, ShellError> {
    let mut all = Vec::new();
    let mut warnings = Vec::new();
    for r in per_job {
        let (m, w) = r?;
        all.extend(m);
        warnings.extend(w);
    }
    let (mut modes, shapes): (Vec<ShellMode>, Vec<ModeShape>) = all.into_iter().unzip();
    label_m(&mut modes);
    let mut out: Vec<(ShellMode, ModeShape)> = modes.into_iter().zip(shapes).collect();
    out.sort_by(|(a, _), (b, _)| spectrum_order(a, b));
    Ok((out, warnings))
}

/// The warnings of one found mode (before its label m is known): the refinement and residual
/// ratio of F at the root, the edge residual of its shape and the null-space gap of its
/// boundary matrix. Rigid double zeros are located exactly and their shape is taken just
/// beside them, so only the refinement applies to them.
fn root_warnings(m: &ShellMode, s: &ModeShape, r: &Root) -> Vec<Warning> {
    let what = format!(
        "shell n = {} {} {} {:.6} Hz at {} rad/s",
        m.n, m.parity, m.direction, m.f_hz, m.speed_rad_s
    );
    let mut out = diagnostics::root_warnings(&what, r.refinement, r.residual, r.cells);
    if !r.at_zero {
        let e = s.edge_residual();
        out.extend(Warning::above(
            WarningKind::Residual,
            e,
            diagnostics::MAX_EDGE_RESIDUAL,
            || {
                format!(
                    "{what}: the free-edge conditions hold only to {e:.1e} relative (limit {:.0e})",
                    diagnostics::MAX_EDGE_RESIDUAL
                )
            },
        ));
        // Below the limit, or NaN (an SVD of non-finite entries): flagged either way.
        let gap = s.null_space_gap;
        out.extend(Warning::below(
            WarningKind::IllConditioned,
            gap,
            diagnostics::MIN_NULL_GAP,
            || {
                format!(
                    "{what}: the boundary matrix has a two-dimensional null space (sigma3/sigma1 = {gap:.1e}, limit {:.1e}): two modes share this frequency, the shape and the labels m and kind are not determined",
                    diagnostics::MIN_NULL_GAP
                )
            },
        ));
    }
    out.into_iter()
        .map(|w| w.at(Some(m.n as i64), Some(m.speed_rad_s), Some(m.f_hz)))
        .collect()
}

/// Build the labelled mode (except m) from a root.
fn describe(p: &ShellParams, c: &Coeffs, n: u32, r: Root, speed: f64) -> Result<(ShellMode, ModeShape), ShellError> {
    let omega = r.wbar * c.omega_c;
    let even = is_even(c, n);
    let direction = if even || omega == 0.0 {
        Direction::Standing
    } else if omega * speed < 0.0 {
        Direction::Forward
    } else {
        Direction::Backward
    };
    // The shape's root set serves the root type too (the shape takes it at ω/ω_c, which is
    // w̄ to an ulp), except for the rigid double zeros: they sit on a degenerate root set
    // (α = 0) and are classified just beside them.
    let roots = ModeShape::roots_at(c, n, omega, r.guess.as_ref())?;
    let root_type = if r.at_zero {
        RootSet::with_guess(c, n, Freq::real(c, r.wbar + RIGID_WBAR), r.guess.as_ref())?.root_type()
    } else {
        roots.root_type()
    };
    let shape = ModeShape::from_roots(p.radius, *c, n, r.parity, omega, roots)?;
    let e = shape.energy_shares();
    let f_fixed = (omega - n as f64 * speed).abs() / (2.0 * PI);
    // Rigid: no restoring force at all (zero strain energy and zero space-fixed frequency; a
    // torsion mode held only by k_φ has no strain energy but a finite frequency).
    let rigid = r.at_zero || (e.strain_per_kinetic < STRAIN_FREE && f_fixed * 2.0 * PI < 1e-6 * c.omega_c);
    let kind = if rigid {
        Kind::Rigid
    } else if in_plane(n, &e) {
        Kind::InPlane
    } else {
        Kind::Bending
    };
    let mode = ShellMode {
        n,
        m: 0,
        parity: r.parity,
        speed_rad_s: speed,
        direction,
        f_hz: omega.abs() / (2.0 * PI),
        f_fixed_hz: if rigid { 0.0 } else { f_fixed },
        omega_rad_s: omega,
        root_type,
        kind,
        bending_share: e.bending,
        w_share: e.kinetic[2],
    };
    Ok((mode, shape))
}

/// In-plane (longitudinal/torsional) if the in-plane kinetic energy not accounted for by the
/// inextensional relation |V| = |W|/n of bending modes exceeds the radial kinetic energy.
fn in_plane(n: u32, e: &super::EnergyShares) -> bool {
    let [tu, tv, tw] = e.kinetic;
    let locked = if n == 0 { 0.0 } else { tw / (n as f64 * n as f64) };
    tu + (tv - locked).max(0.0) > tw
}

/// Whether a mode counts in the bending family (Rayleigh/Love branches) for the m numbering.
fn bending_family(m: &ShellMode) -> bool {
    match m.kind {
        Kind::Bending => true,
        Kind::InPlane => false,
        Kind::Rigid => m.w_share >= 0.25,
    }
}

/// Axial index m: within each (n, parity, direction, family) in order of |ω|, symmetric modes
/// get −1, 1, 3, … and antisymmetric 0, 2, 4, … (the paper's convention, m + 1 axial nodes of
/// W for the bending family). In-plane modes are numbered the same way in their own family, so
/// the bending labels do not shift where an in-plane branch crosses.
fn label_m(modes: &mut [ShellMode]) {
    let mut idx: Vec<usize> = (0..modes.len()).collect();
    idx.sort_by(|&i, &j| {
        let (a, b) = (&modes[i], &modes[j]);
        (a.n, a.parity as u8, a.direction as u8, bending_family(a))
            .cmp(&(b.n, b.parity as u8, b.direction as u8, bending_family(b)))
            .then(a.f_hz.total_cmp(&b.f_hz))
    });
    let mut k = 0;
    let mut prev: Option<(u32, u8, u8, bool)> = None;
    for &i in &idx {
        let key = (
            modes[i].n,
            modes[i].parity as u8,
            modes[i].direction as u8,
            bending_family(&modes[i]),
        );
        if prev != Some(key) {
            k = 0;
            prev = Some(key);
        }
        let base = match modes[i].parity {
            Parity::Symmetric => -1,
            Parity::Antisymmetric => 0,
        };
        modes[i].m = base + 2 * k;
        k += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn example() -> ShellParams {
        *crate::tyre::preset("shell-example").unwrap().tyre.shell().unwrap()
    }

    /// The modes without strain energy report a bending share of exactly 0 (the rigid modes of
    /// the example shell at rest and rotating, and the n = 0 torsion V = const of the tyre-like
    /// shell, held by its tangential foundation and the pressure at √((k_φ + p₀/a)/ρh)/2π ≈
    /// 49.56 Hz), while every other mode keeps a share in (0, 1). The torsion mode sits on
    /// α = 0 (s = 0 to round-off): its root type counts that root as s < 0, type 8, not 1.
    #[test]
    fn strain_free_modes_have_a_zero_bending_share_and_a_fixed_root_type() {
        for speed in [0.0, 100.0] {
            let modes = spectrum(&example(), &(0..=4).collect::<Vec<_>>(), speed, 1500.0).unwrap();
            let rigid: Vec<_> = modes.iter().filter(|m| m.kind == Kind::Rigid).collect();
            assert_eq!(rigid.len(), 3, "{speed}: {rigid:?}");
            assert!(rigid.iter().all(|m| m.bending_share == 0.0), "{rigid:?}");
            let others = modes.iter().filter(|m| m.kind != Kind::Rigid);
            assert!(others.clone().count() > 40);
            assert!(others.clone().all(|m| m.bending_share > 0.0 && m.bending_share < 1.0));
        }
        let p = ShellParams::tyre_like(super::super::EdgeConditions::Natural);
        let torsion = spectrum(&p, &[0], 0.0, 60.0)
            .unwrap()
            .into_iter()
            .find(|m| m.kind != Kind::Rigid)
            .unwrap();
        let stiffness = p.foundation_tangential + p.pressure / p.radius;
        let expected = (stiffness / (p.density * p.thickness)).sqrt() / (2.0 * PI);
        assert!(
            (torsion.f_hz - expected).abs() < 1e-9 * expected,
            "{torsion:?} vs {expected}"
        );
        assert_eq!(torsion.bending_share, 0.0, "{torsion:?}");
        assert_eq!(torsion.root_type, 8, "{torsion:?}");
    }

    /// A refinement stopped by a tiny iteration budget keeps its roots, marked, and every one
    /// of them is flagged; with the normal budget none is.
    #[test]
    fn a_starved_refinement_is_flagged() {
        let p = example();
        let c = Coeffs::new(&p, 100.0);
        let wmax = 2.0 * PI * 800.0 / c.omega_c;
        let mut starved = scan_options();
        starved.brent.max_iter = 1;
        for n in [2, 6] {
            let Scanned { roots: good, lost, .. } = roots_of(&c, n, wmax).unwrap();
            assert!(lost.is_empty());
            assert!(good.iter().all(|r| r.refinement == Refinement::Converged));
            let bad = roots_with(&c, n, wmax, starved).unwrap().roots;
            assert_eq!(bad.len(), good.len(), "n = {n}");
            let mut flagged = 0;
            for r in bad.iter().filter(|r| !r.at_zero) {
                assert_eq!(r.refinement, Refinement::IterationLimit, "n = {n}: {r:?}");
                let (m, s) = describe(&p, &c, n, *r, 100.0).unwrap();
                let w = root_warnings(&m, &s, r);
                assert!(w.iter().any(|w| w.kind == WarningKind::NotConverged), "{w:?}");
                // Stopped a cell's width away from the root, the shape misses its edge
                // conditions too.
                assert!(w.iter().any(|w| w.kind == WarningKind::Residual), "{w:?}");
                flagged += 1;
            }
            assert!(flagged > 0);
        }
    }

    /// The example shell at rest and an n = 4 root of it below 600 Hz (not a rigid double zero).
    fn an_n4_root_at_rest() -> (ShellParams, Coeffs, Root) {
        let p = example();
        let c = Coeffs::new(&p, 0.0);
        let roots = roots_of(&c, 4, 2.0 * PI * 600.0 / c.omega_c).unwrap().roots;
        let r = *roots.iter().find(|r| !r.at_zero).unwrap();
        (p, c, r)
    }

    /// A frequency 1e-7 off a natural frequency (converged as far as the scan knows) fails the
    /// edge conditions and is flagged; the exact one is not.
    #[test]
    fn an_inexact_root_fails_the_edge_residual() {
        let (p, c, r) = an_n4_root_at_rest();
        let (m, s) = describe(&p, &c, 4, r, 0.0).unwrap();
        assert!(root_warnings(&m, &s, &r).is_empty());
        let off = Root {
            wbar: r.wbar * (1.0 + 1e-7),
            ..r
        };
        let (m, s) = describe(&p, &c, 4, off, 0.0).unwrap();
        let w = root_warnings(&m, &s, &off);
        assert_eq!(
            w.iter().map(|w| w.kind).collect::<Vec<_>>(),
            [WarningKind::Residual],
            "{w:?}"
        );
        assert_eq!(w[0].n, Some(4));
    }

    /// A null-space gap below the limit is flagged as ill-conditioned, and so is a NaN one (an
    /// SVD of non-finite entries), with a finite value in the warning.
    #[test]
    fn a_small_or_nan_null_space_gap_is_flagged() {
        let (p, c, r) = an_n4_root_at_rest();
        let (m, mut s) = describe(&p, &c, 4, r, 0.0).unwrap();
        assert!(s.null_space_gap >= diagnostics::MIN_NULL_GAP);
        for gap in [0.5 * diagnostics::MIN_NULL_GAP, f64::NAN] {
            s.null_space_gap = gap;
            let w = root_warnings(&m, &s, &r);
            assert_eq!(
                w.iter().map(|w| w.kind).collect::<Vec<_>>(),
                [WarningKind::IllConditioned],
                "{gap}: {w:?}"
            );
            assert!(w[0].value.is_finite() && w[0].message.contains("two-dimensional null space"));
        }
    }
}

#[cfg(test)]
pub(super) mod continuation_tests {
    use super::*;
    use crate::shell::EdgeConditions;

    fn example() -> ShellParams {
        *crate::tyre::preset("shell-example").unwrap().tyre.shell().unwrap()
    }

    /// A shell with a pair of n = 1 zeros 3.4 Hz apart near 1497 Hz at 162.8 rad/s, closer
    /// than a scan cell (also in `tests/shell_completeness.rs`, which cannot reach this).
    pub(in crate::shell) fn close_pair_shell() -> ShellParams {
        ShellParams {
            radius: 0.09456860605890538,
            thickness: 0.002490781270718103,
            length: 0.09977329776654065,
            poisson_ratio: 0.4623954549932364,
            density: 1200.0,
            youngs_modulus: 0.5e9,
            foundation_radial: 231828.53562448814,
            foundation_tangential: 32271.09721685738,
            pressure: 169081.70810222,
            axial_tension: 47.07418560378818,
            edge_conditions: EdgeConditions::Natural,
            theory: Default::default(),
        }
    }

    /// The roots of one wave number as (parity, signed w̄), sorted.
    fn signed(roots: &[Root]) -> Vec<(u8, f64)> {
        let mut v: Vec<(u8, f64)> = roots.iter().map(|r| (r.parity as u8, r.wbar)).collect();
        v.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
        v
    }

    fn scanned_at(p: &ShellParams, n: u32, speed: f64, fmax: f64) -> (Coeffs, f64, Scanned) {
        let c = Coeffs::new(p, speed);
        let wmax = 2.0 * PI * fmax / c.omega_c;
        let s = roots_of(&c, n, wmax).unwrap();
        (c, wmax, s)
    }

    /// Predicted from the two previous speeds, the coarse scan is accepted for most wave
    /// numbers of the example shell, and its roots are the full scan's to 1e-12.
    #[test]
    fn a_continued_scan_finds_the_full_scans_roots() {
        let p = example();
        let mut accepted = 0;
        for n in 0..=16 {
            let prev: Vec<(f64, [Vec<f64>; 2])> = [90.0, 95.0]
                .iter()
                .map(|&s| (s, scanned_at(&p, n, s, 1500.0).2.found))
                .collect();
            let (c, wmax, full) = scanned_at(&p, n, 100.0, 1500.0);
            let Some(cont) = roots_predicted(&c, n, wmax, &predict(&prev, 100.0, is_even(&c, n))).unwrap() else {
                continue;
            };
            accepted += 1;
            let (a, b) = (signed(&full.roots), signed(&cont.roots));
            assert_eq!(a.len(), b.len(), "n = {n}: {a:?} {b:?}");
            for (x, y) in a.iter().zip(&b) {
                assert_eq!(x.0, y.0, "n = {n}");
                assert!((x.1 - y.1).abs() <= 1e-12 * x.1.abs(), "n = {n}: {x:?} {y:?}");
            }
            assert_eq!(full.found.map(|f| f.len()), cont.found.map(|f| f.len()), "n = {n}");
        }
        assert!(accepted >= 14, "accepted {accepted} of 17");
    }

    /// The safety net: a close pair of zeros (3.4 Hz apart, a scan cell is 8.2 Hz) has no sign
    /// change across the coarse cell that holds it. Predicted (two roots in one coarse cell),
    /// the check refuses the coarse scan; with one predicted root missing it refuses it too;
    /// the full scan then runs. Without the check both would be accepted.
    #[test]
    fn the_coarse_check_refuses_a_close_pair_and_a_missing_prediction() {
        let p = close_pair_shell();
        let speed = 162.83244629700346;
        let fmax = 1600.0;
        let (c, wmax, full) = scanned_at(&p, 1, speed, fmax);
        let pair: Vec<f64> = full
            .roots
            .iter()
            .filter(|r| r.parity == Parity::Symmetric)
            .map(|r| r.wbar * c.omega_c / (2.0 * PI))
            .filter(|f| (f - 1497.0).abs() < 5.0)
            .collect();
        assert_eq!(pair.len(), 2, "{pair:?}");
        let fine = scan_grid(&c, 1, wmax).unwrap();
        let (grid, _) = coarse_grid(&fine, wmax);
        let (vals, _) = grid_values(&c, 1, &grid);
        let [lo, hi] = [pair[0], pair[1]].map(|f| f * 2.0 * PI / c.omega_c);
        let k = grid.partition_point(|&x| x <= lo) - 1;
        assert!(
            grid[k + 1] > hi && vals[0][k] * vals[0][k + 1] > 0.0,
            "{:?}",
            &grid[k..k + 2]
        );
        // Predicted exactly (the full scan's roots), the cell holds two predicted roots: refused.
        assert!(roots_predicted(&c, 1, wmax, &full.found).unwrap().is_none());
        // A root of the other parity left out of the prediction: refused.
        let mut missing = full.found.clone();
        missing[1].remove(missing[1].len() / 2);
        assert!(roots_predicted(&c, 1, wmax, &missing).unwrap().is_none());
    }
}
