//! Natural frequencies: coarse sign-change scan of the real characteristic function, Brent
//! refinement, explicit rigid-mode test at ω = 0, labels.

use super::charfn::{characteristic_with_guess, RootSet};
use super::coeffs::{Coeffs, Freq};
use super::shape::ModeShape;
use super::{Direction, Kind, Parity, ShellError, ShellMode, ShellParams};
use crate::numerics::bracket::{self, BrentOptions, Crossing, ScanOptions};
use crate::numerics::C64;
use rayon::prelude::*;
use std::cell::Cell;
use std::f64::consts::PI;

/// Grid points per unit of w̄ = ω/ω_c (at least [`MIN_GRID`] per scanned interval).
const GRID_PER_UNIT: f64 = 150.0;
const MIN_GRID: usize = 64;
/// |w̄| below which a zero is a rigid-body mode at ω = 0 (≈ 1e-5 ω_c).
const RIGID_WBAR: f64 = 1e-5;
/// Strain/kinetic energy ratio (units of ω_c²) below which a mode is rigid.
const RIGID_STRAIN: f64 = 1e-9;

/// A natural frequency before labelling: signed w̄, parity, whether it is a rigid double zero
/// (at ω = 0, or at ω = nΩ when rotating).
#[derive(Debug, Clone, Copy)]
struct Root {
    wbar: f64,
    parity: Parity,
    at_zero: bool,
}

/// Is the problem even in ω (Ω = 0, or n = 0 where the Coriolis coupling only flips V)?
/// Then F depends on λ = w̄² only and each mode is a standing wave listed once.
fn is_even(c: &Coeffs, n: u32) -> bool {
    c.o == 0.0 || n == 0
}

/// Signed w̄ of every zero of one (n, parity) in |w̄| ≤ wmax.
fn roots_of(c: &Coeffs, n: u32, parity: Parity, wmax: f64) -> Result<Vec<Root>, ShellError> {
    let opts = ScanOptions {
        brent: BrentOptions {
            rel_tol: 1e-14,
            abs_tol: 1e-14,
            max_iter: 200,
        },
        ..ScanOptions::default()
    };
    let npts = ((wmax * GRID_PER_UNIT) as usize).max(MIN_GRID);
    let mut out = Vec::new();
    let last = Cell::new(None);
    if is_even(c, n) {
        // Scan the signed variable t with λ = t|t|; a sign change across t = 0 is a zero at
        // λ = 0 (rigid-body mode: a double zero in ω, invisible to an ω scan).
        let f = |t: f64| continued(c, n, parity, Freq::from_lambda(c, t * t.abs()), &last);
        let (fm, fp) = (f(-RIGID_WBAR), f(RIGID_WBAR));
        if fm.is_finite() && fp.is_finite() && fm * fp < 0.0 {
            out.push(Root {
                wbar: 0.0,
                parity,
                at_zero: true,
            });
        }
        let grid = bracket::linspace(RIGID_WBAR, wmax, npts);
        push_zeros(&f, &grid, opts, parity, &mut out)?;
    } else {
        let f = |t: f64| continued(c, n, parity, Freq::real(c, t), &last);
        // An even number of points keeps ω = 0 off the grid.
        let grid = bracket::linspace(-wmax, wmax, 2 * npts);
        push_zeros(&f, &grid, opts, parity, &mut out)?;
        // A motion fixed in space (ω = nΩ, e.g. the n = 1 rigid translation) is a double zero
        // at any speed: F ∝ (ω − nΩ)² without a sign change. Detect it by its quadratic growth.
        let t0 = n as f64 * c.o;
        if t0.abs() <= wmax && out.iter().all(|r| (r.wbar - t0).abs() > 1e-6 * t0.abs()) {
            let (f1, f2, f3) = (f(t0 * (1.0 + 1e-4)), f(t0 * (1.0 + 1e-3)), f(t0 * (1.0 - 1e-4)));
            if f1 != 0.0 && (80.0..120.0).contains(&(f2 / f1)) && (0.8..1.2).contains(&(f3 / f1)) {
                out.push(Root {
                    wbar: t0,
                    parity,
                    at_zero: true,
                });
            }
        }
    }
    Ok(out)
}

/// F at `f`, with the roots of the previous evaluation as Newton guesses (NaN on failure,
/// which the scan reports).
fn continued(c: &Coeffs, n: u32, parity: Parity, f: Freq, last: &Cell<Option<[C64; 4]>>) -> f64 {
    let guess = last.get();
    match characteristic_with_guess(c, n, parity, f, guess.as_ref()) {
        Ok((v, r)) => {
            last.set(Some(r.s));
            v.re
        }
        Err(_) => f64::NAN,
    }
}

fn push_zeros<F: Fn(f64) -> f64>(
    f: &F,
    grid: &[f64],
    opts: ScanOptions,
    parity: Parity,
    out: &mut Vec<Root>,
) -> Result<(), ShellError> {
    for cr in bracket::scan(f, grid, opts)? {
        if let Crossing::Zero(z) = cr {
            out.push(Root {
                wbar: z.x,
                parity,
                at_zero: false,
            });
        }
    }
    Ok(())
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

/// [`spectrum`] with the mode shape of every mode.
pub(crate) fn spectrum_with_shapes(
    p: &ShellParams,
    ns: &[u32],
    speed_rad_s: f64,
    fmax_hz: f64,
) -> Result<Vec<(ShellMode, ModeShape)>, ShellError> {
    check_inputs(p, ns, speed_rad_s, fmax_hz)?;
    faer::set_global_parallelism(faer::Par::Seq);
    let c = Coeffs::new(p, speed_rad_s);
    let wmax = 2.0 * PI * fmax_hz / c.omega_c;
    let jobs: Vec<(u32, Parity)> = ns
        .iter()
        .flat_map(|&n| [(n, Parity::Symmetric), (n, Parity::Antisymmetric)])
        .collect();
    let per_job: Vec<Result<Vec<(ShellMode, ModeShape)>, ShellError>> = jobs
        .par_iter()
        .map(|&(n, parity)| {
            let roots = roots_of(&c, n, parity, wmax)?;
            roots.iter().map(|r| describe(p, &c, n, *r, speed_rad_s)).collect()
        })
        .collect();
    let mut all = Vec::new();
    for r in per_job {
        all.extend(r?);
    }
    let (mut modes, shapes): (Vec<ShellMode>, Vec<ModeShape>) = all.into_iter().unzip();
    label_m(&mut modes);
    let mut out: Vec<(ShellMode, ModeShape)> = modes.into_iter().zip(shapes).collect();
    out.sort_by(|(a, _), (b, _)| {
        (a.n, a.direction as u8, a.parity as u8)
            .cmp(&(b.n, b.direction as u8, b.parity as u8))
            .then(a.f_hz.total_cmp(&b.f_hz))
    });
    Ok(out)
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
    // Rigid double zeros sit on a degenerate root set (α = 0): classify just beside them.
    let w_rt = if r.at_zero { r.wbar + RIGID_WBAR } else { r.wbar };
    let root_type = RootSet::new(c, n, Freq::real(c, w_rt))?.root_type();
    let shape = ModeShape::new(p, n, r.parity, speed, omega)?;
    let e = shape.energy_shares();
    let f_fixed = (omega - n as f64 * speed).abs() / (2.0 * PI);
    // Rigid: no restoring force at all (zero strain energy and zero space-fixed frequency; a
    // torsion mode held only by k_φ has no strain energy but a finite frequency).
    let rigid = r.at_zero || (e.strain_per_kinetic < RIGID_STRAIN && f_fixed * 2.0 * PI < 1e-6 * c.omega_c);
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
pub(crate) fn label_m(modes: &mut [ShellMode]) {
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
