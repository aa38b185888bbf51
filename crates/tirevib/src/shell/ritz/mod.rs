//! Independent discretised solver of the rotating free-edge shell: Rayleigh–Ritz with
//! integrated Legendre polynomials in x, for one circumferential number n at a time.
//!
//! It shares nothing with the exact solver (no characteristic roots α, no null vectors, no
//! boundary determinant): the same model is written as an energy functional
//! ([`energy`], whose Euler–Lagrange equations and natural edge conditions are checked
//! against Eqs (2)–(10) and (26)–(29) in its tests), discretised ([`discretise`]), and the
//! gyroscopic quadratic eigenproblem
//!
//! ```text
//! (K − ω̄² M − ω̄ G) q = 0
//! ```
//!
//! is linearised to a 2N standard eigenproblem (M Cholesky-factored) and solved with faer.
//! Each eigenvalue is then refined on the quadratic problem itself and its backward error
//! reported. ω is signed, in the co-rotating frame, with the paper's substitution
//! `cos(nφ + ωt)` (Eqs 12–14): for n > 0 and Ω > 0, ω < 0 are the forward modes.
//!
//! Completeness: the discretisation's spurious high eigenvalues are filtered by convergence,
//! not by frequency: the spectrum is computed at two polynomial degrees (`order` and
//! `order + step`); every eigenvalue up to 1.1·fmax must agree between them to `tol`
//! (relative), otherwise both degrees are raised until they do (up to `max_order`). The modes
//! reported are those of the higher degree.
//!
//! Edge conditions: `Natural` is the plain energy (dead axial load, self-adjoint);
//! `Paper` adds the non-symmetric follower boundary term when N_x,i ≠ 0, so that the weak
//! form's natural conditions are exactly Eqs (26)–(29) as printed. Then eigenvalues can be
//! complex; they are reported with their imaginary part, never dropped.
//!
//! Multiple eigenvalues: a rigid-body motion is a defective double zero of the quadratic
//! problem (ω² only), and a rotating shell without foundation has the n = 1 translation fixed
//! in space as a defective double eigenvalue at ω = +Ω (Q ∝ (ω − Ω)² on that motion). The
//! linearisation splits such a pair by O(√ε); the pair is recognised (yᵀQ′(ω)x ≈ 0 at its
//! mean, or refinement onto ω = 0) and listed once with `multiplicity` 2. `rigid` means no
//! strain energy with ω = 0 or ω = nΩ (at rest in the rotating or the fixed frame).
//!
//! Finding (not in ERRATA): in this Love-type model the n = 1 tilt (rigid rotation about a
//! transverse axis, U = 1, V = ξ, W = −ξ) satisfies Eqs (2)–(10) but not Eq (29), which
//! leaves T_xφ = βK/a; it is therefore a low elastic mode (2.326 Hz for the example shell at
//! rest), not a rigid one. The rigid motions are the n = 0 axial translation and torsion
//! (the latter only when p0 = k_φ = 0) and the n = 1 translation (k_z = k_φ = 0).

pub mod discretise;
pub mod energy;

use crate::input::InputError;
pub use crate::labels::Parity;
use crate::numerics::C64;
use crate::shell::ShellParams;
use discretise::{assemble, System};
use energy::Nondim;
use faer::linalg::solvers::Solve;
use faer::{Mat, Side};
use rayon::prelude::*;
use serde::Serialize;
use std::f64::consts::PI;
use thiserror::Error;

/// Discretisation options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RitzOptions {
    /// Starting polynomial degree of U, V and W (≥ 6).
    pub order: usize,
    /// Degree increment of the convergence check (≥ 2).
    pub step: usize,
    /// Largest degree tried before giving up.
    pub max_order: usize,
    /// Relative agreement required between the two degrees.
    pub tol: f64,
}

impl Default for RitzOptions {
    fn default() -> Self {
        RitzOptions {
            order: 24,
            step: 6,
            max_order: 120,
            tol: 1e-9,
        }
    }
}

/// One converged mode of the discretised shell.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RitzMode {
    /// Circumferential number n.
    pub n: u32,
    /// Signed angular frequency in the co-rotating frame \[rad/s\] (real part).
    pub omega_rad_s: f64,
    /// Imaginary part of ω \[rad/s\]; 0 except for complex eigenvalues of the non-self-adjoint
    /// (paper, N_x,i ≠ 0) problem or an unstable shell.
    pub omega_im_rad_s: f64,
    /// |ω|/2π in Hz (rotating frame).
    pub f_hz: f64,
    /// |ω − nΩ|/2π in Hz (space-fixed frame, φ_fixed = φ + Ωt).
    pub f_fixed_hz: f64,
    /// Parity class (symmetric: W and V even in x, U odd).
    pub parity: Parity,
    /// Rigid-body motion: no strain energy, at ω = 0 or (rotating) at ω = nΩ, fixed in space.
    pub rigid: bool,
    /// Algebraic multiplicity: a defective multiple eigenvalue (a rigid-body zero, or the
    /// space-fixed n = 1 translation at ω = Ω when rotating) is listed once, with its
    /// multiplicity (2 for a Jordan pair).
    pub multiplicity: u32,
    /// Share of the kinetic energy (∫ρh|·|²) in the axial displacement U.
    pub mass_share_u: f64,
    /// Share in the tangential displacement V.
    pub mass_share_v: f64,
    /// Share in the radial displacement W (≈ 1 for bending modes).
    pub mass_share_w: f64,
    /// Backward error ‖Q(ω)x‖/(‖Q(ω)‖‖x‖) of the refined eigenpair of the discrete problem.
    pub residual: f64,
    /// Relative change of ω between the two polynomial degrees (convergence estimate).
    pub rel_change: f64,
    /// Polynomial degree of the reported value.
    pub order: usize,
}

/// Failures of the independent shell solver.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RitzError {
    /// Invalid shell parameters or arguments.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The eigen solver failed.
    #[error("shell ritz: eigen solver failed for n = {n} at degree {order}")]
    Eigen {
        /// Circumferential wave number n.
        n: u32,
        /// Polynomial degree of the basis.
        order: usize,
    },
    /// The mass matrix is not positive definite (cannot happen for valid input).
    #[error("shell ritz: mass matrix not positive definite for n = {n} at degree {order}")]
    Mass {
        /// Circumferential wave number n.
        n: u32,
        /// Polynomial degree of the basis.
        order: usize,
    },
    /// No two degrees up to `max_order` agree on every mode below 1.1·fmax.
    #[error("shell ritz: n = {n} not converged up to degree {max_order}: mode near {f_hz:.6} Hz changes by {rel_change:e} (tolerance {tol:e})")]
    NotConverged {
        /// Circumferential wave number n.
        n: u32,
        /// The highest polynomial degree tried.
        max_order: usize,
        /// The mode that still moved \[Hz\].
        f_hz: f64,
        /// Its relative change between the last two degrees.
        rel_change: f64,
        /// The relative tolerance.
        tol: f64,
    },
}

/// Nondimensional |ω̄| below which an eigenvalue is a rigid-body zero.
/// Absolute half-width (ω̄ = ω/ω_c) within which two eigenvalues are tried as the split pair
/// of one defective eigenvalue (merged only if the midpoint is an eigenvalue to round-off).
const DEFECTIVE_WINDOW: f64 = 1e-3;
const RIGID: f64 = 1e-6;
/// Strain energy / ∫|q|² (units of ω̄²) below which a space-fixed mode is rigid.
const RIGID_STRAIN: f64 = 1e-12;
/// |ω̄| below which a linearised eigenvalue may be a rigid-body zero split by round-off.
const ROUNDOFF_ZERO: f64 = 1e-2;
/// The convergence check covers |ω| ≤ CHECK_MARGIN · ω_max.
const CHECK_MARGIN: f64 = 1.1;

fn check_inputs(p: &ShellParams, speed: f64, fmax: f64, o: &RitzOptions) -> Result<(), RitzError> {
    p.validate()?;
    crate::input::validate::finite("speed_rad_s", speed)?;
    crate::input::validate::positive("fmax_hz", fmax, "Hz")?;
    if o.order < 6 || o.step < 2 || o.max_order < o.order + o.step {
        return Err(InputError::BadOption {
            option: "ritz options".into(),
            value: format!("order {}, step {}, max_order {}", o.order, o.step, o.max_order),
            reason: "need order >= 6, step >= 2, max_order >= order + step".into(),
        }
        .into());
    }
    crate::input::validate::open_interval("ritz tol", o.tol, 0.0, 1.0, "")?;
    Ok(())
}

/// Every mode of circumferential number `n` with |f| ≤ `fmax_hz` at rotation speed
/// `speed_rad_s` (both signs of ω, both parities), sorted by signed ω. Rigid-body motions
/// (ω = 0) are listed once with `rigid = true` and their `multiplicity`.
pub fn spectrum(
    p: &ShellParams,
    n: u32,
    speed_rad_s: f64,
    fmax_hz: f64,
    opts: &RitzOptions,
) -> Result<Vec<RitzMode>, RitzError> {
    check_inputs(p, speed_rad_s, fmax_hz, opts)?;
    let nd = Nondim::new(p, speed_rad_s);
    let wmax = 2.0 * PI * fmax_hz / nd.omega_scale;
    let mut out = Vec::new();
    for parity in [Parity::Symmetric, Parity::Antisymmetric] {
        out.extend(parity_spectrum(&nd, n, parity, wmax, opts)?);
    }
    out.sort_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s));
    Ok(out)
}

/// [`spectrum`] for several circumferential numbers, in parallel over n (rayon; faer runs
/// sequentially inside). Modes sorted by n, then signed ω.
pub fn spectra(
    p: &ShellParams,
    ns: &[u32],
    speed_rad_s: f64,
    fmax_hz: f64,
    opts: &RitzOptions,
) -> Result<Vec<RitzMode>, RitzError> {
    let per_n: Vec<Vec<RitzMode>> = ns
        .par_iter()
        .map(|&n| spectrum(p, n, speed_rad_s, fmax_hz, opts))
        .collect::<Result<_, _>>()?;
    Ok(per_n.into_iter().flatten().collect())
}

/// The eigenvalues at one fixed polynomial degree, without the convergence check: signed
/// ω \[rad/s\] (real parts) of one parity class with |ω| ≤ 2π·fmax,
/// sorted. For convergence studies; [`spectrum`] is the verified entry point.
pub fn omegas_at_order(
    p: &ShellParams,
    n: u32,
    speed_rad_s: f64,
    fmax_hz: f64,
    order: usize,
    parity: Parity,
) -> Result<Vec<f64>, RitzError> {
    let opts = RitzOptions {
        order,
        max_order: order.max(6) + 2,
        step: 2,
        ..Default::default()
    };
    check_inputs(p, speed_rad_s, fmax_hz, &opts)?;
    let nd = Nondim::new(p, speed_rad_s);
    let wmax = 2.0 * PI * fmax_hz / nd.omega_scale;
    let mut w: Vec<f64> = solve_class(&nd, n, order, parity, wmax)?
        .iter()
        .map(|e| e.w.re * nd.omega_scale)
        .collect();
    w.sort_by(f64::total_cmp);
    Ok(w)
}

/// A refined eigenvalue ω̄ of one class: value, backward error, algebraic multiplicity.
#[derive(Debug, Clone, Copy)]
struct Eig {
    w: C64,
    residual: f64,
    multiplicity: u32,
    /// Kinetic-energy (mass) shares of U, V, W in the eigenvector.
    shares: [f64; 3],
    /// Strain energy / (∫|q|²) of the eigenvector (nondimensional, units of ω̄²).
    strain: f64,
}

/// Eigenvalues ω̄ (nondimensional) of one parity class at one degree, with |ω̄| ≤ `wcheck`,
/// each refined on the quadratic problem. Defective multiple eigenvalues (rigid-body zeros;
/// the space-fixed n = 1 translation at ω = Ω when rotating), which the linearisation splits
/// into a cluster of width O(√ε), refine back onto one value and are merged.
fn solve_class(nd: &Nondim, n: u32, order: usize, parity: Parity, wcheck: f64) -> Result<Vec<Eig>, RitzError> {
    let sys = assemble(nd, n, order, parity);
    let raw = linearised_eigenvalues(&sys, n, order)?;
    let mut raw: Vec<C64> = raw.into_iter().filter(|z| z.norm() <= wcheck).collect();
    raw.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    let mut eigs: Vec<Eig> = Vec::with_capacity(raw.len());
    let mut used = vec![false; raw.len()];
    for i in 0..raw.len() {
        if used[i] {
            continue;
        }
        let z = raw[i];
        // A defective double eigenvalue is split by the linearisation into a pair of width
        // O(√ε) (relative 1e-4 to 1e-3 here, but up to 0.45 of ω = Ω for the space-fixed n = 1
        // translation at Ω = 1 rad/s, hence the absolute floor of the search window); its mean
        // is accurate to O(ε) and there
        // yᵀQ′(ω)x vanishes (for a simple eigenvalue it is 1/condition number).
        // Two close but distinct eigenvalues also make yᵀQ′x small at their midpoint, so a
        // pair is merged only if the midpoint itself is an eigenvalue to round-off (backward
        // error below MERGE_RESIDUAL); otherwise both are refined as simple eigenvalues.
        let window = (1e-2 * z.norm()).max(DEFECTIVE_WINDOW);
        if let Some(j) = (i + 1..raw.len()).find(|&j| !used[j] && (raw[j] - z).norm() <= window) {
            let zc = (z + raw[j]) * 0.5;
            let (_, residual, shares, strain) = refine_steps(&sys, zc, 0);
            // Not a rigid-body zero split into ±O(√ε) (those are refined one by one below).
            let off_zero = zc.norm() > (raw[j] - z).norm();
            if off_zero && residual < MERGE_RESIDUAL && is_defective(&sys, zc) {
                used[j] = true;
                eigs.push(Eig {
                    w: zc,
                    residual,
                    multiplicity: 2,
                    shares,
                    strain,
                });
                continue;
            }
        }
        // Keep the refinement unless it left this eigenvalue's neighbourhood (half the gap
        // to the nearest other linearised eigenvalue: the companion form's absolute error,
        // ~ε‖C‖, can be large relative to a small eigenvalue), or it resolved a rigid-body
        // zero (a Jordan pair at ω = 0, split into ±O(√ε)).
        let (w, residual, shares, strain) = refine_steps(&sys, z, 4);
        let gap = raw
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != i)
            .map(|(_, r)| (r - z).norm())
            .fold(f64::INFINITY, f64::min);
        let keep = (w - z).norm() < 0.5 * gap || (w.norm() < RIGID && z.norm() < ROUNDOFF_ZERO);
        eigs.push(Eig {
            w: if keep { w } else { z },
            residual,
            multiplicity: 1,
            shares,
            strain,
        });
    }
    eigs.sort_by(|a, b| a.w.re.total_cmp(&b.w.re));
    let mut merged: Vec<Eig> = Vec::with_capacity(eigs.len());
    for e in eigs {
        match merged.iter_mut().find(|m| same(m.w, e.w)) {
            Some(m) => {
                m.multiplicity += e.multiplicity;
                m.residual = m.residual.max(e.residual);
            }
            None => merged.push(e),
        }
    }
    Ok(merged)
}

/// Largest backward error at the midpoint of a split pair for it to be one defective double
/// eigenvalue (the accuracy every reported eigenvalue meets).
const MERGE_RESIDUAL: f64 = 1e-10;

/// Two refined eigenvalues that are one (multiple) eigenvalue.
fn same(a: C64, b: C64) -> bool {
    (a.norm() < RIGID && b.norm() < RIGID) || (a - b).norm() <= 1e-9 * a.norm().max(b.norm())
}

fn parity_spectrum(
    nd: &Nondim,
    n: u32,
    parity: Parity,
    wmax: f64,
    o: &RitzOptions,
) -> Result<Vec<RitzMode>, RitzError> {
    let wcheck = CHECK_MARGIN * wmax;
    let mut lo_order = o.order;
    let mut lo = solve_class(nd, n, lo_order, parity, wcheck)?;
    loop {
        let hi_order = lo_order + o.step;
        let hi = solve_class(nd, n, hi_order, parity, wcheck)?;
        let worst = worst_mismatch(&lo, &hi, wcheck);
        if worst.is_none_or(|(_, r)| r <= o.tol) {
            return Ok(modes(nd, n, parity, wmax, &lo, &hi, hi_order));
        }
        if hi_order + o.step > o.max_order {
            let (w, r) = worst.unwrap_or((C64::new(0.0, 0.0), 0.0));
            return Err(RitzError::NotConverged {
                n,
                max_order: hi_order,
                f_hz: w.norm() * nd.omega_scale / (2.0 * PI),
                rel_change: r,
                tol: o.tol,
            });
        }
        lo_order = hi_order;
        lo = hi;
    }
}

/// Relative distance of ω̄ to its nearest neighbour in `other` (0 between rigid zeros).
fn nearest(z: C64, other: &[Eig]) -> f64 {
    if z.norm() < RIGID && other.iter().any(|e| e.w.norm() < RIGID) {
        return 0.0;
    }
    let d = other.iter().map(|e| (e.w - z).norm()).fold(f64::INFINITY, f64::min);
    d / z.norm().max(RIGID)
}

/// The worst relative disagreement, both ways, over eigenvalues well inside the check range
/// (those within the last 2 % of the range may have a partner just outside it).
fn worst_mismatch(lo: &[Eig], hi: &[Eig], wcheck: f64) -> Option<(C64, f64)> {
    let inner = 0.98 * wcheck;
    let a = lo
        .iter()
        .filter(|e| e.w.norm() <= inner)
        .map(|e| (e.w, nearest(e.w, hi)));
    let b = hi
        .iter()
        .filter(|e| e.w.norm() <= inner)
        .map(|e| (e.w, nearest(e.w, lo)));
    a.chain(b).max_by(|x, y| x.1.total_cmp(&y.1))
}

fn modes(nd: &Nondim, n: u32, parity: Parity, wmax: f64, lo: &[Eig], hi: &[Eig], order: usize) -> Vec<RitzMode> {
    hi.iter()
        .filter(|e| e.w.norm() <= wmax)
        .map(|e| {
            // Rigid: no strain energy, and at rest in one frame (ω = 0, or ω = nΩ: a motion
            // fixed in space such as the n = 1 translation of a rotating shell).
            let at_rest = e.w.norm() < RIGID;
            let fixed = n as f64 * nd.speed;
            let space_fixed = fixed != 0.0 && (e.w - fixed).norm() <= 1e-6 * fixed.abs();
            let rigid = at_rest || (space_fixed && e.strain < RIGID_STRAIN);
            let w = if at_rest {
                C64::new(0.0, 0.0)
            } else {
                e.w * nd.omega_scale
            };
            RitzMode {
                n,
                omega_rad_s: w.re,
                omega_im_rad_s: w.im,
                f_hz: w.norm() / (2.0 * PI),
                f_fixed_hz: (w - n as f64 * nd.speed * nd.omega_scale).norm() / (2.0 * PI),
                parity,
                rigid,
                multiplicity: e.multiplicity,
                mass_share_u: e.shares[0],
                mass_share_v: e.shares[1],
                mass_share_w: e.shares[2],
                residual: e.residual,
                rel_change: nearest(e.w, lo),
                order,
            }
        })
        .collect()
}

/// All eigenvalues ω̄ of K − ω̄²M − ω̄G from the balanced companion form
/// C = [\[0, sI\], [M⁻¹K/s, −M⁻¹G]], s = √‖M⁻¹K‖ (z = [q; ω̄q/s]).
fn linearised_eigenvalues(sys: &System, n: u32, order: usize) -> Result<Vec<C64>, RitzError> {
    let nb = sys.k.nrows();
    let llt = sys.m.llt(Side::Lower).map_err(|_| RitzError::Mass { n, order })?;
    let mk = llt.solve(&sys.k);
    let mg = llt.solve(&sys.g);
    let s = mk.norm_max().sqrt().max(1.0);
    let c = Mat::<f64>::from_fn(2 * nb, 2 * nb, |i, j| match (i < nb, j < nb) {
        (true, true) => 0.0,
        (true, false) => {
            if j - nb == i {
                s
            } else {
                0.0
            }
        }
        (false, true) => mk[(i - nb, j)] / s,
        (false, false) => -mg[(i - nb, j - nb)],
    });
    c.eigenvalues().map_err(|_| RitzError::Eigen { n, order })
}

/// A fixed start vector with no structure (so it is not orthogonal to any eigenvector).
fn start_vector(nb: usize) -> Mat<C64> {
    Mat::<C64>::from_fn(nb, 1, |i, _| {
        let t = i as f64;
        C64::new((1.3 * t + 0.7).sin() + 0.5 * (2.1 * t + 0.3).cos(), 0.0)
    })
}

/// x ← x/‖x‖, then M x.
fn mass_times_unit(m: &Mat<f64>, x: &Mat<C64>) -> Mat<C64> {
    let s = 1.0 / x.norm_l2();
    Mat::<C64>::from_fn(x.nrows(), 1, |i, _| {
        (0..x.nrows()).map(|j| x[(j, 0)] * (m[(i, j)] * s)).sum()
    })
}

/// Refine ω̄ on the quadratic problem by two-sided Rayleigh-functional iteration: right and
/// left vectors x, y by inverse iteration with Q(ω̄) and Q(ω̄)ᵀ, then the root of
/// yᵀQ(ω)x = 0 nearest ω̄. Returns the refined ω̄, the backward error of (ω̄, x) and the
/// mass shares of x.
fn refine_steps(sys: &System, mut w: C64, steps: usize) -> (C64, f64, [f64; 3], f64) {
    let b = start_vector(sys.k.nrows());
    let lu = sys.q_of(w).partial_piv_lu();
    let mut x = lu.solve(&b);
    let mut y = lu.solve_transpose(&b);
    for _ in 0..steps {
        if !all_finite(&x) || !all_finite(&y) {
            break; // Q exactly singular: w is already an eigenvalue.
        }
        let (kk, mm, gg) = (form(&y, &sys.k, &x), form(&y, &sys.m, &x), form(&y, &sys.g, &x));
        // mm ω² + gg ω − kk = 0
        if mm.norm() == 0.0 {
            break;
        }
        let disc = (gg * gg + 4.0 * mm * kk).sqrt();
        let r1 = (-gg + disc) / (2.0 * mm);
        let r2 = (-gg - disc) / (2.0 * mm);
        let next = if (r1 - w).norm() <= (r2 - w).norm() { r1 } else { r2 };
        if !(next.re.is_finite() && next.im.is_finite()) {
            break;
        }
        // The iteration converges cubically: a change this small means w is already at
        // round-off, and x (from the previous w) is its eigenvector to working accuracy.
        let done = (next - w).norm() <= 1e-13 * w.norm().max(1e-300);
        w = next;
        if done {
            break;
        }
        let lu = sys.q_of(w).partial_piv_lu();
        let (xn, yn) = (
            lu.solve(mass_times_unit(&sys.m, &x)),
            lu.solve_transpose(mass_times_unit(&sys.m, &y)),
        );
        if !all_finite(&xn) || !all_finite(&yn) {
            break;
        }
        (x, y) = (xn, yn);
    }
    let q = sys.q_of(w);
    let r = &q * &x;
    let (xn, qn) = (x.norm_l2(), q.norm_l2());
    let residual = if xn > 0.0 && qn > 0.0 && xn.is_finite() {
        r.norm_l2() / (qn * xn)
    } else {
        0.0
    };
    let (shares, strain) = energies(sys, &x);
    (w, residual, shares, strain)
}

/// Shares of xᴴMx carried by U, V and W, and the strain energy xᴴK_εx / xᴴMx.
fn energies(sys: &System, x: &Mat<C64>) -> ([f64; 3], f64) {
    let mut e = [0.0; 3];
    let mut strain = 0.0;
    for i in 0..x.nrows() {
        for j in 0..x.nrows() {
            let xx = x[(i, 0)].conj() * x[(j, 0)];
            if sys.field[i] == sys.field[j] {
                e[sys.field[i]] += (xx * sys.m[(i, j)]).re;
            }
            strain += (xx * sys.strain[(i, j)]).re;
        }
    }
    let t: f64 = e.iter().sum();
    if t > 0.0 && t.is_finite() {
        (e.map(|v| v / t), strain / t)
    } else {
        ([0.0; 3], 0.0)
    }
}

/// yᵀ A x.
fn form(y: &Mat<C64>, a: &Mat<f64>, x: &Mat<C64>) -> C64 {
    let nb = a.nrows();
    let mut acc = C64::new(0.0, 0.0);
    for i in 0..nb {
        let mut r = C64::new(0.0, 0.0);
        for j in 0..nb {
            r += x[(j, 0)] * a[(i, j)];
        }
        acc += y[(i, 0)] * r;
    }
    acc
}

/// Whether ω̄ is a defective (Jordan) eigenvalue: with the right and left null vectors x, y
/// of Q(ω̄) from inverse iteration, yᵀQ′(ω̄)x = yᵀ(−2ω̄M − G)x vanishes relative to
/// ‖y‖‖x‖(2|ω̄|‖M‖ + ‖G‖) (it is the reciprocal condition number of a simple eigenvalue).
fn is_defective(sys: &System, w: C64) -> bool {
    let nb = sys.k.nrows();
    let start = start_vector(nb);
    let lu = sys.q_of(w).partial_piv_lu();
    let x = lu.solve(&start);
    let y = lu.solve_transpose(&start);
    if !all_finite(&x) || !all_finite(&y) {
        return false;
    }
    let d = -(form(&y, &sys.m, &x) * (2.0 * w)) - form(&y, &sys.g, &x);
    let nx: f64 = x.norm_l2();
    let ny: f64 = y.norm_l2();
    let scale = nx * ny * (2.0 * w.norm() * sys.m.norm_l2() + sys.g.norm_l2());
    d.norm() <= 1e-6 * scale
}

fn all_finite(x: &Mat<C64>) -> bool {
    (0..x.nrows()).all(|i| x[(i, 0)].re.is_finite() && x[(i, 0)].im.is_finite())
}
