//! Complex polynomial roots.
//!
//! Coefficients are given in **ascending** order: `c[0] + c[1] x + … + c[d] x^d`.
//! Roots come from the Aberth–Ehrlich iteration of the `aberth` crate and are then polished
//! by two Newton steps on the original polynomial (which restores full accuracy for simple
//! roots; a root of multiplicity m is accurate to about ε^{1/m} relative, as for any method
//! working from coefficients).

use super::{NumericsError, C64};

/// Maximum Aberth iterations; convergence is typically reached in 10–20.
const MAX_ITER: u32 = 200;

/// Evaluate a polynomial and its derivative at `x` (Horner), ascending coefficients.
#[inline]
pub fn eval_with_derivative(c: &[C64], x: C64) -> (C64, C64) {
    let mut p = C64::new(0.0, 0.0);
    let mut dp = C64::new(0.0, 0.0);
    for &ck in c.iter().rev() {
        dp = dp * x + p;
        p = p * x + ck;
    }
    (p, dp)
}

/// Evaluate a polynomial at `x` (Horner), ascending coefficients.
#[inline]
pub fn eval(c: &[C64], x: C64) -> C64 {
    c.iter().rev().fold(C64::new(0.0, 0.0), |p, &ck| p * x + ck)
}

/// All `N − 1` complex roots of a polynomial with `N` ascending coefficients.
///
/// The variable is first rescaled, x = σ y with σ = max_j (|c_j| / |c_d|)^{1/(d−j)} (a bound
/// on the root magnitudes), so that polynomials whose roots are all large or all small (for
/// example a quartic in a frequency of 10⁴ rad/s) are as well conditioned as ones with roots
/// near 1. The roots are returned in no particular order.
pub fn roots<const N: usize>(c: &[C64; N]) -> Result<Vec<C64>, NumericsError> {
    for (index, ck) in c.iter().enumerate() {
        if !(ck.re.is_finite() && ck.im.is_finite()) {
            return Err(NumericsError::NonFiniteCoefficient { index });
        }
    }
    let d = N - 1;
    let lead = c[d].norm();
    if lead == 0.0 {
        return Err(NumericsError::DegenerateLeading {
            degree: d,
            leading: 0.0,
        });
    }
    let (sigma, monic) = match direct_scaling(c) {
        Some(sm) => sm,
        None => log_scaling(c)?,
    };
    let sol = aberth::aberth(&monic, MAX_ITER, 1e-15);
    let mut out: Vec<C64> = sol.roots.iter().copied().collect();
    match sol.stop_reason {
        aberth::StopReason::Converged(_) => {}
        aberth::StopReason::MaxIteration(it) | aberth::StopReason::Failed(it) => {
            if out.iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
                return Err(NumericsError::RootsNotConverged {
                    degree: d,
                    iterations: it,
                });
            }
            // Multiple roots make Aberth stall at ~ε^{1/m}; the values are still the best
            // available from the coefficients.
        }
    }
    for z in out.iter_mut() {
        polish(&monic, z);
        *z *= sigma;
        if !(z.re.is_finite() && z.im.is_finite()) {
            return Err(NumericsError::RootsOutOfRange {
                degree: d,
                ln_bound: sigma.ln(),
            });
        }
    }
    Ok(out)
}

/// σ = max_j (|c_j|/|c_d|)^{1/(d−j)} bounds the root magnitudes (Fujiwara-type): unlike a
/// σ from the lowest coefficient alone it keeps the scaled leading coefficient the largest
/// when one root is near 0 (c_0 → 0), instead of reporting a false degenerate leading term.
/// Returns σ and the scaled monic coefficients (c_k σ^k)/(c_d σ^d), or `None` when that
/// direct computation overflows or underflows (then [`log_scaling`] is used).
fn direct_scaling<const N: usize>(c: &[C64; N]) -> Option<(f64, [C64; N])> {
    let d = N - 1;
    let lead = c[d].norm();
    let mut sigma = 0.0f64;
    for (j, cj) in c.iter().enumerate().take(d) {
        let v = (cj.norm() / lead).powf(1.0 / (d - j) as f64);
        if !v.is_finite() {
            return None;
        }
        if v > 0.0 {
            sigma = sigma.max(v);
        }
    }
    let sigma = if sigma > 0.0 { sigma } else { 1.0 };
    let mut scaled: [C64; N] = *c;
    let mut pw = 1.0;
    for z in scaled.iter_mut() {
        *z *= pw;
        pw *= sigma;
    }
    let l = scaled[d];
    let monic: [C64; N] = std::array::from_fn(|k| scaled[k] / l);
    // By the choice of σ every |m_k| ≤ 1; anything else means overflow or underflow.
    let sane = monic
        .iter()
        .all(|z| z.re.is_finite() && z.im.is_finite() && z.norm() <= 1.0 + 1e-9);
    sane.then_some((sigma, monic))
}

/// The same scaling computed in logarithms, so that coefficients spanning 1e-308..1e308
/// neither overflow nor underflow: every scaled monic coefficient is at most 1 in magnitude,
/// which is what keeps the `aberth` crate's initial-guess search (a loop without an iteration
/// bound, which ran forever on NaN coefficients) finite. Fails when σ itself is beyond
/// floating point.
fn log_scaling<const N: usize>(c: &[C64; N]) -> Result<(f64, [C64; N]), NumericsError> {
    let d = N - 1;
    let lead = c[d].norm();
    let ln_lead = lead.ln();
    let ln_sigma = (0..d)
        .filter(|&j| c[j].norm() > 0.0)
        .map(|j| (c[j].norm().ln() - ln_lead) / (d - j) as f64)
        .fold(f64::NEG_INFINITY, f64::max);
    let ln_sigma = if ln_sigma.is_finite() { ln_sigma } else { 0.0 };
    let sigma = ln_sigma.exp();
    if !(sigma.is_finite() && sigma > 0.0) {
        return Err(NumericsError::RootsOutOfRange {
            degree: d,
            ln_bound: ln_sigma,
        });
    }
    let unit = c[d] / lead;
    let monic: [C64; N] = std::array::from_fn(|k| {
        let ck = c[k].norm();
        if k == d {
            C64::new(1.0, 0.0)
        } else if ck == 0.0 {
            C64::new(0.0, 0.0)
        } else {
            let mag = (ck.ln() - ln_lead + (k as f64 - d as f64) * ln_sigma).exp();
            (c[k] / ck) / unit * mag
        }
    });
    Ok((sigma, monic))
}

/// Two guarded Newton steps: a step is kept only if it reduces |p|.
fn polish(c: &[C64], z: &mut C64) {
    for _ in 0..2 {
        let (p, dp) = eval_with_derivative(c, *z);
        if dp.norm() == 0.0 || p.norm() == 0.0 {
            return;
        }
        let trial = *z - p / dp;
        if eval(c, trial).norm() < p.norm() {
            *z = trial;
        } else {
            return;
        }
    }
}

/// The four roots of `c0 + c1 x + c2 x² + c3 x³ + c4 x⁴`.
pub fn quartic_roots(c: &[C64; 5]) -> Result<[C64; 4], NumericsError> {
    let r = roots(c)?;
    Ok([r[0], r[1], r[2], r[3]])
}

#[cfg(test)]
/// Ascending coefficients of Π (x − r_k) for the given roots (used to build test polynomials
/// and to form Vandermonde-type products).
pub fn from_roots(r: &[C64]) -> Vec<C64> {
    let mut c = vec![C64::new(1.0, 0.0)];
    for &rk in r {
        let mut next = vec![C64::new(0.0, 0.0); c.len() + 1];
        for (k, &ck) in c.iter().enumerate() {
            next[k + 1] += ck;
            next[k] -= ck * rk;
        }
        c = next;
    }
    c
}

#[cfg(test)]
/// Pair each expected root with its nearest computed root (greedy) and return the largest
/// distance. Useful for tests and for tracking roots between nearby parameters.
pub fn max_matching_distance(expected: &[C64], got: &[C64]) -> f64 {
    let mut used = vec![false; got.len()];
    let mut worst = 0.0f64;
    for e in expected {
        let (k, d) = got
            .iter()
            .enumerate()
            .filter(|(k, _)| !used[*k])
            .map(|(k, g)| (k, (g - e).norm()))
            .fold((usize::MAX, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
        if k == usize::MAX {
            return f64::INFINITY;
        }
        used[k] = true;
        worst = worst.max(d);
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> C64 {
        C64::new(re, im)
    }

    #[test]
    fn quartic_known_complex_roots() {
        let r = [c(1.0, 2.0), c(-3.0, 0.5), c(0.25, -1.0), c(7.0, 0.0)];
        let p = from_roots(&r);
        let got = quartic_roots(&[p[0], p[1], p[2], p[3], p[4]]).unwrap();
        assert!(max_matching_distance(&r, &got) < 1e-12);
    }

    #[test]
    fn repeated_roots_reach_their_conditioning_limit() {
        // (x-2)^2 (x+1)^2: a double root is determined to ~sqrt(eps) from coefficients.
        let r = [c(2.0, 0.0), c(2.0, 0.0), c(-1.0, 0.0), c(-1.0, 0.0)];
        let p = from_roots(&r);
        let got = quartic_roots(&[p[0], p[1], p[2], p[3], p[4]]).unwrap();
        assert!(max_matching_distance(&r, &got) < 1e-6, "{got:?}");
        // A fourfold root: accuracy ~ eps^(1/4).
        let r4 = [c(1.5, -0.5); 4];
        let p4 = from_roots(&r4);
        let got4 = quartic_roots(&[p4[0], p4[1], p4[2], p4[3], p4[4]]).unwrap();
        assert!(max_matching_distance(&r4, &got4) < 1e-3, "{got4:?}");
    }

    #[test]
    fn biquadratic_symmetric_roots() {
        // x^4 - 5x^2 + 4 = (x^2-1)(x^2-4)
        let got = quartic_roots(&[c(4.0, 0.0), c(0.0, 0.0), c(-5.0, 0.0), c(0.0, 0.0), c(1.0, 0.0)]).unwrap();
        let r = [c(1.0, 0.0), c(-1.0, 0.0), c(2.0, 0.0), c(-2.0, 0.0)];
        assert!(max_matching_distance(&r, &got) < 1e-13);
    }

    #[test]
    fn widely_scaled_roots() {
        // Roots of size 1e4..1e5 (frequencies in rad/s): coefficients span 1e0..1e18.
        let r = [c(6.6e3, 0.0), c(-6.7e3, 0.0), c(9.0e2, 0.0), c(-8.2e2, 0.0)];
        let p = from_roots(&r);
        let got = quartic_roots(&[p[0], p[1], p[2], p[3], p[4]]).unwrap();
        for e in &r {
            let nearest = got.iter().map(|g| (g - e).norm()).fold(f64::INFINITY, f64::min);
            assert!(nearest <= 1e-12 * e.norm(), "{e}: {nearest}");
        }
        // Tiny roots, and a root at zero.
        let r = [c(1e-6, 1e-6), c(-2e-6, 0.0), c(0.0, 0.0), c(3e-6, -1e-6)];
        let p = from_roots(&r);
        let got = quartic_roots(&[p[0], p[1], p[2], p[3], p[4]]).unwrap();
        assert!(max_matching_distance(&r, &got) < 1e-18, "{got:?}");
    }

    #[test]
    fn a_root_near_zero_is_not_a_degenerate_leading_term() {
        let r = [c(1e-30, 0.0), c(1.0, 0.0), c(-2.0, 0.0), c(3.0, 1.0)];
        let p = from_roots(&r);
        let got = quartic_roots(&[p[0], p[1], p[2], p[3], p[4]]).unwrap();
        assert!(max_matching_distance(&r, &got) < 1e-12, "{got:?}");
    }

    #[test]
    fn degenerate_and_nonfinite_are_errors() {
        let z = c(0.0, 0.0);
        assert!(matches!(
            quartic_roots(&[c(1.0, 0.0), c(1.0, 0.0), z, z, z]),
            Err(NumericsError::DegenerateLeading { degree: 4, .. })
        ));
        assert!(matches!(
            quartic_roots(&[c(f64::NAN, 0.0), z, z, z, c(1.0, 0.0)]),
            Err(NumericsError::NonFiniteCoefficient { index: 0 })
        ));
    }

    #[test]
    fn extreme_coefficients_end_quickly_in_roots_or_an_error() {
        // These spans made the aberth crate's initial-guess loop run forever (issue 17): the
        // old scaling overflowed and the loop searched for a radius with NaN coefficients.
        let cases: [[f64; 5]; 6] = [
            [1e-300, 0.0, 1.0, 0.0, 1e-300],
            [1.0, 1e308, -1e308, 1.0, 1e-308],
            [5e-324, 4e127, 1.0, 3.0, 2.0],
            [1e308, 1e308, 1e308, 1e308, 1e308],
            [-1e308, 0.0, 1e-308, 0.0, 1.0],
            [1.0, 0.0, 0.0, 0.0, 5e-324],
        ];
        for k in cases {
            let c = k.map(|v| C64::new(v, 0.0));
            match quartic_roots(&c) {
                Ok(r) => {
                    for z in r {
                        assert!(z.re.is_finite() && z.im.is_finite(), "{k:?}: {r:?}");
                    }
                }
                Err(e) => assert!(
                    matches!(
                        e,
                        NumericsError::RootsOutOfRange { .. } | NumericsError::RootsNotConverged { .. }
                    ),
                    "{k:?}: {e}"
                ),
            }
        }
        // Accurate roots for huge but consistent coefficients (1 … 4e280): roots ±1e70, ±2e70.
        let r = [c(1e70, 0.0), c(-1e70, 0.0), c(2e70, 0.0), c(-2e70, 0.0)];
        let p: Vec<C64> = from_roots(&r.map(|z| z / 1e70))
            .iter()
            .enumerate()
            .map(|(k, z)| z * 1e70f64.powi(4 - k as i32))
            .collect();
        let got = quartic_roots(&[p[0], p[1], p[2], p[3], p[4]]).unwrap();
        assert!(max_matching_distance(&r, &got) < 1e58, "{got:?}");
    }

    #[test]
    fn eval_matches_derivative_by_finite_difference() {
        let p = [c(1.0, 1.0), c(-2.0, 0.5), c(0.0, 3.0), c(4.0, 0.0)];
        let x = c(0.3, -0.7);
        let (v, d) = eval_with_derivative(&p, x);
        assert!((v - eval(&p, x)).norm() < 1e-14);
        let h = 1e-6;
        let fd = (eval(&p, x + h) - eval(&p, x - h)) / (2.0 * h);
        assert!((fd - d).norm() < 1e-8);
    }
}
