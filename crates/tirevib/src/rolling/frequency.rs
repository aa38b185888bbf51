//! Frequency functions: the paper's f (3.9) and the spurious-free F.
//!
//! Let L = 2π − Δα be the free arc and Φ(s) = e^{As} the transfer matrix of (3.4) written as a
//! first-order system for (X, X′, X″, X‴). Starting from the clamped state (0, 0, c, d) at α2,
//! the state at α1 + 2π is Φ(L)(0, 0, c, d); the conditions (3.5) there require the 2×2 minor
//! M = Φ₀₂Φ₁₃ − Φ₀₃Φ₁₂ to vanish. M is an entire function of ω with only the true zeros.
//!
//! Relation to the paper: expanding the 4×4 determinant of (3.5) along its rows gives
//! `f = −e^{(Σp) α2} · V · M`, V = Π_{i<j}(p_j − p_i) (the Vandermonde product, V² = D/a0⁶), so f
//! also vanishes wherever two roots coincide. Dividing out V and the phase, and using
//! Σp = −2imΩω/a0,
//!
//! `F = M e^{imΩωL/a0} = [2cosh(s₂₃L/2)(p3−p2)(p4−p1) + 2cosh(s₁₂L/2)(p2−p1)(p4−p3)
//!      − 2cosh(s₁₃L/2)(p3−p1)(p4−p2)] / V`,  s₁₃ = p1+p3−p2−p4, s₂₃ = p2+p3−p1−p4,
//! s₁₂ = p1+p2−p3−p4.
//!
//! F is real for real ω: the ODE is invariant under X(α) → conj X(−α), which maps the clamped
//! arc onto itself: Φ(−L) = S conj(Φ(L)) S with S = diag(1, −1, 1, −1), and by Jacobi's
//! identity the same minor of Φ(L)⁻¹ is M / det Φ(L), so conj M = M e^{2imΩωL/a0}. F is returned multiplied by e^{−σ}, σ = (L/2) max|Re s|,
//! so that it never overflows (a positive factor: signs and zeros are unchanged).
//!
//! Near coinciding roots the root formula is a removable 0/0; when two roots are closer than
//! 10⁻³(1 + max|p|) F is computed instead from the compound-matrix exponential
//! e^{A^{\[2\]}L} (whose (01),(23) entry is exactly M; no eigenvalues involved), so multiple
//! roots, including the special point of two double roots, are handled.

use super::{quartic, RollingError, RollingParams};
use crate::numerics::bracket::{self, Crossing, ScanOptions};
use crate::numerics::diagnostics::{self, Warning, WarningKind};
use crate::numerics::expm::{compound2, expm, pair_index, Mat};
use crate::numerics::C64;

/// Relative root separation below which the compound-matrix form is used.
const COALESCENCE: f64 = 1e-3;

/// The value of the spurious-free frequency function at one (ω, Ω).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CharValue {
    /// F e^{−σ} (real part).
    pub value: f64,
    /// Imaginary part of F e^{−σ}: rounding only (F is real for real ω).
    pub imag: f64,
    /// σ: the true F is `value · e^{σ}`.
    pub log_scale: f64,
    /// Whether the compound-matrix exponential was used (roots closer than the threshold).
    pub from_transfer_matrix: bool,
}

/// The paper's frequency function (3.9) with the roots in the given order and the patch
/// starting at α1 (α2 = α1 + Δα). Vanishes at natural frequencies *and* at discriminant zeros.
pub fn paper_f(p: &RollingParams, r: &[C64; 4], alpha1: f64) -> C64 {
    let [p1, p2, p3, p4] = *r;
    let y = p.contact_angle - 2.0 * std::f64::consts::PI;
    let e = |s: C64| (s * y).exp();
    let bracket = (p3 - p1) * (p4 - p2) * (e(p2 + p4) + e(p1 + p3))
        - (p3 - p2) * (p4 - p1) * (e(p1 + p4) + e(p2 + p3))
        - (p2 - p1) * (p4 - p3) * (e(p3 + p4) + e(p1 + p2));
    ((p1 + p2 + p3 + p4) * (alpha1 + 2.0 * std::f64::consts::PI)).exp() * bracket
}

/// Π_{i<j}(p_j − p_i) in the given root order.
pub fn vandermonde(r: &[C64; 4]) -> C64 {
    let mut v = C64::new(1.0, 0.0);
    for i in 0..4 {
        for j in i + 1..4 {
            v *= r[j] - r[i];
        }
    }
    v
}

fn scale_exponent(r: &[C64; 4], half_l: f64) -> f64 {
    let [p1, p2, p3, p4] = *r;
    let s = [p1 + p3 - p2 - p4, p2 + p3 - p1 - p4, p1 + p2 - p3 - p4];
    half_l * s.iter().map(|z| z.re.abs()).fold(0.0, f64::max)
}

/// Companion matrix of (3.4) for the state (X, X′, X″, X‴).
pub fn companion(p: &RollingParams, omega: f64, speed: f64) -> Mat<4> {
    let c = quartic::coefficients(p, omega, speed);
    let z = C64::new(0.0, 0.0);
    let one = C64::new(1.0, 0.0);
    let a0 = p.a0;
    [
        [z, one, z, z],
        [z, z, one, z],
        [z, z, z, one],
        [-c[0] / a0, -c[1] / a0, -c[2] / a0, -c[3] / a0],
    ]
}

/// The 2×2 minor M of Φ(L) = e^{AL} from the compound-matrix exponential (module docs).
pub fn transfer_minor(p: &RollingParams, omega: f64, speed: f64) -> C64 {
    let l = p.free_arc();
    let mut a2 = compound2(&companion(p, omega, speed));
    for row in a2.iter_mut() {
        for v in row.iter_mut() {
            *v *= l;
        }
    }
    expm(&a2)[pair_index(4, 0, 1)][pair_index(4, 2, 3)]
}

/// The phase factor e^{imΩωL/a0} that makes M real.
pub fn realising_phase(p: &RollingParams, omega: f64, speed: f64) -> C64 {
    C64::from_polar(1.0, p.rho_r3() * speed * omega * p.free_arc() / p.a0)
}

/// F e^{−σ} from the roots (no fallback); for tests and for [`char_value`].
pub fn char_from_roots(p: &RollingParams, r: &[C64; 4]) -> (C64, f64) {
    let [p1, p2, p3, p4] = *r;
    let half_l = 0.5 * p.free_arc();
    let sigma = scale_exponent(r, half_l);
    let ch = |s: C64| (s * half_l - sigma).exp() + (-s * half_l - sigma).exp();
    let num = ch(p2 + p3 - p1 - p4) * (p3 - p2) * (p4 - p1) + ch(p1 + p2 - p3 - p4) * (p2 - p1) * (p4 - p3)
        - ch(p1 + p3 - p2 - p4) * (p3 - p1) * (p4 - p2);
    (num / vandermonde(r), sigma)
}

/// The spurious-free frequency function F at (ω, Ω), scaled by e^{−σ}.
pub fn char_value(p: &RollingParams, omega: f64, speed: f64) -> Result<CharValue, RollingError> {
    char_value_with(p, omega, speed, quartic::roots(p, omega, speed)?)
}

/// [`char_value`] with the roots already computed (see [`natural_frequencies`]).
fn char_value_with(p: &RollingParams, omega: f64, speed: f64, r: [C64; 4]) -> Result<CharValue, RollingError> {
    let size = 1.0 + r.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let mut gap = f64::INFINITY;
    for i in 0..4 {
        for j in i + 1..4 {
            gap = gap.min((r[i] - r[j]).norm());
        }
    }
    let (v, sigma, fallback) = if gap < COALESCENCE * size {
        let sigma = scale_exponent(&r, 0.5 * p.free_arc());
        let m = transfer_minor(p, omega, speed) * realising_phase(p, omega, speed);
        (m * (-sigma).exp(), sigma, true)
    } else {
        let (v, sigma) = char_from_roots(p, &r);
        (v, sigma, false)
    };
    if !(v.re.is_finite() && v.im.is_finite()) {
        return Err(RollingError::NonFinite { omega, speed });
    }
    Ok(CharValue {
        value: v.re,
        imag: v.im,
        log_scale: sigma,
        from_transfer_matrix: fallback,
    })
}

/// Grid step of the natural-frequency scan [rad/s]: 0.5 Hz, below the smallest spacing of
/// loaded natural frequencies of Input I (1.4 Hz, near 100 Hz); pairs closer than a cell are
/// caught by the scan's refinement of |F| minima (checked against a 0.02 Hz grid in the tests).
pub const SCAN_STEP: f64 = 2.0 * std::f64::consts::PI * 0.5;

/// All natural frequencies ω ∈ (0, ω_max] (rad/s, ascending) of the loaded tyre at speed Ω:
/// the zeros of F found by a grid scan plus Brent's method.
pub fn natural_frequencies(p: &RollingParams, speed: f64, omega_max: f64) -> Result<Vec<f64>, RollingError> {
    Ok(natural_frequencies_checked(p, speed, omega_max)?.0)
}

/// [`natural_frequencies`] and the warnings of their numerical health (see
/// [`diagnostics`]): per zero its refinement and the residual
/// ratio |F(ω*)| / max(|F|) over its bracketing cell against
/// [`root_residual_limit`](diagnostics::root_residual_limit) of the scan's cells, and every
/// sign change of F that did not refine to a zero (F is entire: a lost bracket).
pub fn natural_frequencies_checked(
    p: &RollingParams,
    speed: f64,
    omega_max: f64,
) -> Result<(Vec<f64>, Vec<Warning>), RollingError> {
    natural_frequencies_with(p, speed, omega_max, ScanOptions::default())
}

/// [`natural_frequencies_checked`] with the scan's options (tests shrink the iteration budget).
pub(crate) fn natural_frequencies_with(
    p: &RollingParams,
    speed: f64,
    omega_max: f64,
    opts: ScanOptions,
) -> Result<(Vec<f64>, Vec<Warning>), RollingError> {
    let n = ((omega_max / SCAN_STEP).ceil() as usize).max(8) + 1;
    // Two cells past ω_max, so that a close pair just below ω_max still shows as a minimum of
    // |F| at an interior grid point (the scan's hidden-pair test); zeros above are dropped.
    let step = omega_max / (n - 1) as f64;
    let grid = bracket::linspace(0.0, omega_max + 2.0 * step, n + 2);
    let err = std::cell::Cell::new(None);
    // Roots of the previous evaluation: the scan moves in small steps, so they are an excellent
    // starting point (quartic::roots_near), with a cold start whenever that is refused.
    let last: std::cell::Cell<Option<[C64; 4]>> = std::cell::Cell::new(None);
    let f = |om: f64| {
        let warm = last.get().and_then(|g| quartic::roots_near(p, om, speed, &g));
        let r = match warm {
            Some(r) => Ok(r),
            None => quartic::roots(p, om, speed).map_err(RollingError::from),
        };
        match r.and_then(|r| {
            last.set(Some(r));
            char_value_with(p, om, speed, r)
        }) {
            Ok(v) => v.value,
            Err(e) => {
                err.set(Some(e));
                f64::NAN
            }
        }
    };
    let crossings = bracket::scan(f, &grid, opts);
    if let Some(e) = err.take() {
        return Err(e);
    }
    let cells = grid.len() - 1;
    let hz = |om: f64| om / std::f64::consts::TAU;
    let (mut roots, mut warnings) = (Vec::new(), Vec::new());
    for c in crossings? {
        match c {
            Crossing::Zero(z) if z.x > 0.0 && z.x <= omega_max => {
                let what = format!("rolling: natural frequency {:.6} Hz at {speed} rad/s", hz(z.x));
                warnings.extend(
                    diagnostics::root_warnings(&what, z.refinement, z.residual, cells)
                        .into_iter()
                        .map(|w| w.at(None, Some(speed), Some(hz(z.x)))),
                );
                roots.push(z.x);
            }
            Crossing::Pole { x, residual } if x > 0.0 && x <= omega_max => warnings.push(
                Warning::new(
                    WarningKind::BracketLost,
                    format!(
                        "rolling: a sign change of F near {:.6} Hz at {speed} rad/s did not refine to a zero (|F| {residual:.1e} of its size over the bracket; F has no poles), a natural frequency may be missing there",
                        hz(x)
                    ),
                    residual,
                    1.0,
                )
                .at(None, Some(speed), Some(hz(x))),
            ),
            _ => {}
        }
    }
    Ok((roots, warnings))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rolling::input_i;
    use std::f64::consts::PI;

    /// Input I's natural frequencies are healthy with the normal scan; a starved refinement
    /// (one Brent step per bracket) keeps them, each flagged as not converged.
    #[test]
    fn a_starved_refinement_is_flagged() {
        let p = input_i();
        let om_max = 2.0 * PI * 200.0;
        let (good, w) = natural_frequencies_checked(&p, 100.0, om_max).unwrap();
        assert!(good.len() > 5 && w.is_empty(), "{w:?}");
        let mut opts = ScanOptions::default();
        opts.brent.max_iter = 1;
        let (bad, w) = natural_frequencies_with(&p, 100.0, om_max, opts).unwrap();
        assert_eq!(bad.len(), good.len());
        let not_converged = w.iter().filter(|w| w.kind == WarningKind::NotConverged).count();
        assert_eq!(not_converged, good.len(), "{w:?}");
        assert!(w.iter().all(|w| w.speed_rad_s == Some(100.0) && w.f_hz.is_some()));
    }

    #[test]
    fn root_formula_equals_transfer_minor() {
        let p = input_i();
        for &speed in &[0.0, 60.0, 151.0, -154.0] {
            for &f in &[10.0, 70.0, 95.0, 150.0, 199.0] {
                let om = 2.0 * PI * f;
                let r = quartic::roots(&p, om, speed).unwrap();
                let (fr, sigma) = char_from_roots(&p, &r);
                let m = transfer_minor(&p, om, speed) * realising_phase(&p, om, speed) * (-sigma).exp();
                assert!((fr - m).norm() < 1e-9 * (1.0 + m.norm()), "{speed} {f}: {fr} vs {m}");
                assert!(fr.im.abs() < 1e-9 * (1.0 + fr.norm()), "F not real: {fr}");
            }
        }
    }

    #[test]
    fn paper_f_is_minus_phase_times_vandermonde_times_minor() {
        // f = −e^{(Σp) α2} V M.
        let p = input_i();
        let (a1, a2) = p.patch_edges();
        let (om, speed) = (2.0 * PI * 80.0, 140.0);
        let r = quartic::roots(&p, om, speed).unwrap();
        let f = paper_f(&p, &r, a1);
        let sum: C64 = r.iter().sum();
        let want = -(sum * a2).exp() * vandermonde(&r) * transfer_minor(&p, om, speed);
        assert!((f - want).norm() < 1e-9 * want.norm(), "{f} vs {want}");
    }
}
