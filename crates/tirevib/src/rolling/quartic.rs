//! The characteristic quartic (3.6) and its discriminant.
//!
//! With m = ρr³, X = G e^{pα} in (3.4) gives
//! `a0 p⁴ + 2imΩω p³ + (a1 − mω²) p² + 2imΩω p + (a2 + mω²) = 0`.
//! For real ω the substitution p = iq makes it a real quartic in q, so the roots come in
//! pairs p, −p̄ (the real parts are ± pairs and Σp = −2imΩω/a0 is imaginary).
//!
//! The discriminant D = a0⁶ Π_{i<j}(p_i − p_j)² is the paper's polynomial of degree 5 in ω²
//! and 3 in Ω², with the D4 typo fixed (−4a0a1³, not −4a0³a1³); [`discriminant`] evaluates the
//! closed form, [`discriminant_from_roots`] the product, and the tests check one against the
//! other.

use super::RollingParams;
use crate::numerics::complex::modulus;
use crate::numerics::diagnostics::{Warning, WarningKind, TARGET_ACCURACY};
use crate::numerics::{poly, NumericsError, C64};

/// Ascending coefficients of (3.6) at angular frequency ω and speed Ω (rad/s).
pub fn coefficients(p: &RollingParams, omega: f64, speed: f64) -> [C64; 5] {
    let m = p.rho_r3();
    let g = C64::new(0.0, 2.0 * m * speed * omega);
    [
        C64::new(p.a2 + m * omega * omega, 0.0),
        g,
        C64::new(p.a1 - m * omega * omega, 0.0),
        g,
        C64::new(p.a0, 0.0),
    ]
}

/// The four roots p_j of (3.6), in no particular order.
pub fn roots(p: &RollingParams, omega: f64, speed: f64) -> Result<[C64; 4], NumericsError> {
    poly::quartic_roots(&coefficients(p, omega, speed))
}

/// The roots of (3.6) refined from nearby roots `guess` (for example those at a neighbouring
/// frequency) by simultaneous Aberth–Ehrlich steps; `None` when the iteration does not settle
/// within a few steps or two roots come closer than 10⁻⁶ of their size (then use [`roots`]).
/// About three times cheaper than a cold start; the roots' order follows `guess`. Moduli by
/// `numerics::complex::modulus` (from the squares, no `hypot`: it was half the cost).
pub fn roots_near(p: &RollingParams, omega: f64, speed: f64, guess: &[C64; 4]) -> Option<[C64; 4]> {
    let c = coefficients(p, omega, speed);
    let lead = c[4];
    let c: [C64; 5] = std::array::from_fn(|k| c[k] / lead);
    let mut z = *guess;
    let size = 1.0 + z.iter().map(|&x| modulus(x)).fold(0.0, f64::max);
    for _ in 0..8 {
        let mut biggest = 0.0f64;
        for i in 0..4 {
            let (v, dv) = poly::eval_with_derivative(&c, z[i]);
            if modulus(dv) == 0.0 {
                return None;
            }
            let w = v / dv;
            let mut sum = C64::new(0.0, 0.0);
            for j in 0..4 {
                if j != i {
                    let d = z[i] - z[j];
                    if modulus(d) < 1e-6 * size {
                        return None;
                    }
                    sum += 1.0 / d;
                }
            }
            let step = w / (1.0 - w * sum);
            z[i] -= step;
            biggest = biggest.max(modulus(step));
        }
        if !biggest.is_finite() {
            return None;
        }
        if biggest <= 1e-14 * size {
            return Some(z);
        }
    }
    None
}

/// The coefficients D0, D2, …, D10 of D(ω, Ω) = Σ D_{2k}(Ω) ω^{2k} (the paper's closed form,
/// D4 corrected).
pub fn discriminant_coefficients(p: &RollingParams, speed: f64) -> [f64; 6] {
    let (a0, a1, a2) = (p.a0, p.a1, p.a2);
    let m = p.rho_r3();
    let o2 = speed * speed;
    let o4 = o2 * o2;
    let o6 = o4 * o2;
    let d10 = -16.0 * m.powi(5) * (m * o2 - a0);
    let d8 = 16.0
        * m.powi(4)
        * (-44.0 * m * m * o4 + m * (3.0 * a1 + 55.0 * a0 - a2) * o2 + a0 * a2 - 8.0 * a0 * a0 - 4.0 * a0 * a1);
    let d6 = -16.0
        * m.powi(3)
        * (-16.0 * m.powi(3) * o6
            + m * m * (24.0 * a0 + 72.0 * a2 - 16.0 * a1) * o4
            + m * (73.0 * a0 * a1 - 92.0 * a0 * a2 - 3.0 * a1 * a2 + 3.0 * a1 * a1 - 84.0 * a0 * a0) * o2
            - 6.0 * a0 * a1 * a1
            - 16.0 * a0.powi(3)
            + 16.0 * a0 * a0 * a2
            - 16.0 * a0 * a0 * a1
            + 4.0 * a0 * a1 * a2);
    let d4 = 16.0
        * m
        * m
        * (m * m
            * (a1 * a1 - 6.0 * a0 * a2 + 18.0 * a1 * a2 - 27.0 * a0 * a0 + 18.0 * a0 * a1 - 27.0 * a2 * a2)
            * o4
            + m * (36.0 * a0 * a2 * a2 - 3.0 * a1 * a1 * a2 + a1.powi(3) - 36.0 * a0 * a0 * a1
                + 17.0 * a0 * a1 * a1
                - 112.0 * a0 * a1 * a2
                + 132.0 * a0 * a0 * a2)
                * o2
            + 48.0 * a0.powi(3) * a2
            - 4.0 * a0 * a1.powi(3) // the paper prints −4a0³a1³ (dimensionally impossible)
            - 8.0 * a0 * a0 * a2 * a2
            + 6.0 * a0 * a1 * a1 * a2
            + 32.0 * a0 * a0 * a1 * a2
            - 8.0 * a0 * a0 * a1 * a1);
    let d2 = 16.0
        * m
        * (m * (a1.powi(3) * a2 + a0 * a1.powi(3) + 20.0 * a0 * a1 * a1 * a2
            - 36.0 * a0 * a1 * a2 * a2
            - 36.0 * a0 * a0 * a1 * a2
            + 48.0 * a0 * a0 * a2 * a2)
            * o2
            - 4.0 * a0 * a1.powi(3) * a2
            + a0 * a1.powi(4)
            + 16.0 * a0 * a0 * a1 * a2 * a2
            - 16.0 * a0 * a0 * a1 * a1 * a2
            + 48.0 * a0.powi(3) * a2 * a2);
    let d0 = 16.0 * a0 * a2 * (a1 * a1 - 4.0 * a0 * a2).powi(2);
    [d0, d2, d4, d6, d8, d10]
}

/// D(ω, Ω) from the closed form.
pub fn discriminant(p: &RollingParams, omega: f64, speed: f64) -> f64 {
    let w = omega * omega;
    discriminant_coefficients(p, speed)
        .iter()
        .rev()
        .fold(0.0, |acc, &d| acc * w + d)
}

/// a0⁶ Π_{i<j} (p_i − p_j)² from the roots.
pub fn discriminant_from_roots(a0: f64, r: &[C64; 4]) -> C64 {
    let mut prod = C64::new(a0.powi(6), 0.0);
    for i in 0..4 {
        for j in i + 1..4 {
            let d = r[i] - r[j];
            prod *= d * d;
        }
    }
    prod
}

/// The positive zeros ω (rad/s, ascending, at most `omega_max`) of D(·, Ω): the frequencies at
/// which two roots of (3.6) coincide. D is a quintic in ω²; its roots are computed in the
/// scaled variable w̃ = mω²/|a0| and the real positive ones kept (a double real root splits
/// into a pair with |Im w̃| ~ √ε, hence the tolerance).
pub fn discriminant_zeros(p: &RollingParams, speed: f64, omega_max: f64) -> Result<Vec<f64>, NumericsError> {
    let s = p.a0.abs().max(p.a1.abs()).max(p.a2.abs()) / p.rho_r3();
    let d = discriminant_coefficients(p, speed);
    let c: [C64; 6] = std::array::from_fn(|k| C64::new(d[k] * s.powi(k as i32), 0.0));
    let scale = c.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let c: [C64; 6] = std::array::from_fn(|k| c[k] / scale);
    let mut out: Vec<f64> = poly::roots(&c)?
        .into_iter()
        .filter(|w| w.re > 0.0 && w.im.abs() <= 1e-6 * w.norm())
        .map(|w| (w.re * s).sqrt())
        .filter(|&om| om <= omega_max)
        .collect();
    out.sort_by(f64::total_cmp);
    // A double zero of D (e.g. at Ω = 0, where D = 16a0c0(c2² − 4a0c0)²) comes out as two
    // close real values or a pair with tiny imaginary parts. Two close values are merged when D
    // does not change sign between them beyond its rounding level.
    let mut merged: Vec<f64> = Vec::with_capacity(out.len());
    for w in out {
        if let Some(&last) = merged.last() {
            if w - last <= 1e-4 * w && is_double(p, speed, last, w) {
                *merged.last_mut().unwrap_or(&mut 0.0) = 0.5 * (last + w);
                continue;
            }
        }
        merged.push(w);
    }
    Ok(merged)
}

/// The numerical health of one zero ω of D at a speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZeroHealth {
    /// Estimated relative error of ω from the rounding of D's terms: with w = ω², T = Σ|D_k|w^k,
    /// the smallest relative step δ at which a Taylor term of D exceeds the rounding εT,
    /// min over k = 1, 2, 3 of (k! εT/|w^k D⁽ᵏ⁾(w)|)^(1/k) (a simple, double or triple zero),
    /// halved for ω = √w. Large where D is flat: a multiple or nearly multiple zero.
    pub error: f64,
    /// min |p_i − p_j| / (1 + max |p_i|) over the roots of (3.6) at (ω, Ω): 0 at an exact zero of
    /// D (two roots coincide).
    pub separation: f64,
    /// The relative distance |δω|/ω from ω to the frequency where the closest pair of roots
    /// coincides, implied by their distance s = |p_i − p_j|. Two roots coinciding at (p*, ω*)
    /// (Q = ∂Q/∂p = 0) split at ω* + δω as Q_ω δω + ½Q_pp δp² = 0, so s = 2|δp| =
    /// 2√(2|Q_ω δω/Q_pp|) and |δω| = s²|Q_pp|/(8|Q_ω|) (Q_ω = ∂Q/∂ω, Q_pp = ∂²Q/∂p², taken at the
    /// pair's midpoint): a residual of the double-root condition moves the roots by its square
    /// root, and a separation is judged by its square. A zero of D located to 1e-14 gives about
    /// 1e-14; a double zero of D, which its rounding locates only to about √ε (1e-8), gives
    /// about 1e-8 from separations near 1e-3.
    pub offset: f64,
}

/// The health of the zero `omega` of D at `speed` (see [`ZeroHealth`]).
pub fn zero_health(p: &RollingParams, speed: f64, omega: f64) -> Result<ZeroHealth, NumericsError> {
    let d = discriminant_coefficients(p, speed);
    let w = omega * omega;
    // T and the scaled derivatives w^k D^(k)(w)/k! for k = 1, 2, 3.
    let mut terms = 0.0;
    let mut derivs = [0.0f64; 3];
    for (j, &c) in d.iter().enumerate() {
        let cw = c * w.powi(j as i32);
        terms += cw.abs();
        for (k, dk) in derivs.iter_mut().enumerate() {
            *dk += binomial(j, k + 1) * cw;
        }
    }
    let eps_t = f64::EPSILON * terms;
    let error = derivs
        .iter()
        .enumerate()
        .map(|(k, dk)| (eps_t / dk.abs()).powf(1.0 / (k + 1) as f64))
        .fold(f64::INFINITY, f64::min);
    let r = roots(p, omega, speed)?;
    let size = 1.0 + r.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let (i, j) = (0..4)
        .flat_map(|i| (i + 1..4).map(move |j| (i, j)))
        .min_by(|&(a, b), &(c, e)| (r[a] - r[b]).norm().total_cmp(&(r[c] - r[e]).norm()))
        .unwrap_or((0, 1));
    let gap = (r[i] - r[j]).norm();
    let offset = if gap == 0.0 {
        0.0
    } else {
        let (q_omega, q_pp) = pair_derivatives(p, omega, speed, 0.5 * (r[i] + r[j]));
        gap * gap * q_pp.norm() / (8.0 * omega * q_omega.norm())
    };
    Ok(ZeroHealth {
        error: 0.5 * error,
        separation: gap / size,
        offset,
    })
}

/// The binomial coefficient C(j, k) as a float (0 for k > j).
fn binomial(j: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |acc, i| acc * j.saturating_sub(i) as f64 / (i + 1) as f64)
}

/// ∂Q/∂ω and ∂²Q/∂p² of the quartic (3.6) at the root `z`.
fn pair_derivatives(p: &RollingParams, omega: f64, speed: f64, z: C64) -> (C64, C64) {
    let m = p.rho_r3();
    // Q = a0 p⁴ + 2imΩω (p³ + p) + (a1 − mω²) p² + a2 + mω².
    let z2 = z * z;
    let q_omega = C64::new(0.0, 2.0 * m * speed) * (z2 * z + z) + 2.0 * m * omega * (1.0 - z2);
    let c = coefficients(p, omega, speed);
    let q_pp = 12.0 * c[4] * z2 + 6.0 * c[3] * z + 2.0 * c[2];
    (q_omega, q_pp)
}

/// [`discriminant_zeros`] and the warnings of their numerical health (`tirevib rolling
/// discriminant`). The zeros are the real positive roots of a quintic in ω² (no bracketing,
/// so no refinement status); per zero:
/// - `ill-conditioned`: its estimated relative error ([`ZeroHealth::error`]) is above
///   [`TARGET_ACCURACY`]: D is flat there (a double or triple zero, or two zeros about to meet
///   or to leave the real axis), so ω has fewer than six significant digits and the zero may
///   be one, two or none;
/// - `residual`: the closest pair of roots of (3.6) there is further apart than a frequency
///   error of [`TARGET_ACCURACY`] explains ([`ZeroHealth::offset`] above it): the zero is not a
///   multiple-root frequency to six digits.
pub fn discriminant_zeros_checked(
    p: &RollingParams,
    speed: f64,
    omega_max: f64,
) -> Result<(Vec<f64>, Vec<Warning>), NumericsError> {
    let zeros = discriminant_zeros(p, speed, omega_max)?;
    let mut warnings = Vec::new();
    for &om in &zeros {
        warnings.extend(zero_warnings(zero_health(p, speed, om)?, speed, om));
    }
    Ok((zeros, warnings))
}

fn zero_warnings(h: ZeroHealth, speed: f64, omega: f64) -> Vec<Warning> {
    let f_hz = omega / std::f64::consts::TAU;
    let mut out = Vec::new();
    out.extend(Warning::above(WarningKind::IllConditioned, h.error, TARGET_ACCURACY, || {
        format!(
            "rolling discriminant: the zero at {f_hz} Hz ({speed} rad/s) is ill-conditioned: D is flat there (estimated relative error {:.1e} from the rounding of its terms, limit {TARGET_ACCURACY:e}); it may be a double zero, two zeros or none",
            h.error
        )
    }));
    out.extend(Warning::above(WarningKind::Residual, h.offset, TARGET_ACCURACY, || {
        format!(
            "rolling discriminant: the zero at {f_hz} Hz ({speed} rad/s) is not a frequency where two roots of the quartic (3.6) coincide: the closest pair ({:.1e} apart relative to 1 + max|p|) meets {:.1e} (relative) away in frequency, limit {TARGET_ACCURACY:e}",
            h.separation, h.offset
        )
    }));
    out.into_iter().map(|w| w.at(None, Some(speed), Some(f_hz))).collect()
}

/// Whether two close zeros w1 < w2 of D are one double zero: the sign of D between them equals
/// the sign outside, or D there is at its rounding level.
fn is_double(p: &RollingParams, speed: f64, w1: f64, w2: f64) -> bool {
    let d = discriminant_coefficients(p, speed);
    let terms = |om: f64| -> f64 {
        d.iter()
            .enumerate()
            .map(|(k, c)| (c * om.powi(2 * k as i32)).abs())
            .sum()
    };
    let mid = 0.5 * (w1 + w2);
    let gap = (w2 - w1).max(1e-9 * w2);
    let (dm, dl) = (discriminant(p, mid, speed), discriminant(p, w1 - 2.0 * gap, speed));
    dm.abs() <= 1e-14 * terms(mid) || dm.signum() == dl.signum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rolling::input_i;

    #[test]
    fn closed_form_discriminant_matches_the_root_product() {
        let p = input_i();
        for &speed in &[0.0, 37.0, 152.55, 190.0, -80.0] {
            for &f in &[3.0, 50.0, 92.0, 106.5, 180.0, 400.0] {
                let om = 2.0 * std::f64::consts::PI * f;
                let closed = discriminant(&p, om, speed);
                let prod = discriminant_from_roots(p.a0, &roots(&p, om, speed).unwrap());
                // Size of the individual terms, for a relative comparison.
                let terms: f64 = discriminant_coefficients(&p, speed)
                    .iter()
                    .enumerate()
                    .map(|(k, d)| (d * om.powi(2 * k as i32)).abs())
                    .sum();
                assert!(prod.im.abs() <= 1e-9 * terms, "{speed} {f}: {prod}");
                assert!(
                    (closed - prod.re).abs() <= 1e-9 * terms,
                    "{speed} {f}: {closed} vs {prod}"
                );
            }
        }
    }

    #[test]
    fn paper_d4_typo_would_break_the_identity() {
        // With the printed −4a0³a1³ the closed form disagrees with the root product by orders
        // of magnitude: the correction is necessary, not cosmetic.
        let p = input_i();
        let (om, speed) = (2.0 * std::f64::consts::PI * 92.0, 152.55);
        let m = p.rho_r3();
        let printed_extra = 16.0 * m * m * (-4.0 * p.a0.powi(3) * p.a1.powi(3) + 4.0 * p.a0 * p.a1.powi(3));
        let good = discriminant(&p, om, speed);
        let bad = good + printed_extra * om.powi(4);
        let prod = discriminant_from_roots(p.a0, &roots(&p, om, speed).unwrap()).re;
        assert!((bad - prod).abs() > 1e6 * (good - prod).abs().max(1.0));
    }

    #[test]
    fn paper_discriminant_zeros() {
        let p = input_i();
        let hz = |v: Vec<f64>| {
            v.into_iter()
                .map(|w| w / (2.0 * std::f64::consts::PI))
                .collect::<Vec<_>>()
        };
        let om_max = 2.0 * std::f64::consts::PI * 200.0;
        // Fig. 3: a zero between 106 and 107 Hz at 152.55 rad/s, and the near-double pair at 92.
        let z = hz(discriminant_zeros(&p, 152.55, om_max).unwrap());
        assert!(z.iter().any(|&f| (106.0..107.0).contains(&f)), "{z:?}");
        assert_eq!(z.iter().filter(|&&f| (91.9..92.1).contains(&f)).count(), 2, "{z:?}");
        // Fig. 4b: ≈ 91.79 and 91.96 Hz at 154 rad/s.
        let z = hz(discriminant_zeros(&p, 154.0, om_max).unwrap());
        assert!(z.iter().any(|&f| (f - 91.79).abs() < 0.005), "{z:?}");
        assert!(z.iter().any(|&f| (f - 91.96).abs() < 0.005), "{z:?}");
        // Every reported zero is a zero of the root product (two roots coincide).
        for &f in &z {
            let om = 2.0 * std::f64::consts::PI * f;
            let r = roots(&p, om, 154.0).unwrap();
            let size = r.iter().map(|x| x.norm()).fold(0.0, f64::max);
            let gap = (0..4)
                .flat_map(|i| (i + 1..4).map(move |j| (i, j)))
                .map(|(i, j)| (r[i] - r[j]).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(gap < 1e-5 * size, "{f}: {gap}");
        }
        // At Ω = 0 the double zeros are reported once.
        let z0 = hz(discriminant_zeros(&p, 0.0, om_max).unwrap());
        for w in z0.windows(2) {
            assert!(w[1] - w[0] > 1e-3, "{z0:?}");
        }
    }

    #[test]
    fn discriminant_warnings_fire_only_on_doubtful_zeros() {
        let p = input_i();
        let om_max = 2.0 * std::f64::consts::PI * 400.0;
        for speed in [0.0, 37.0, 100.0, 152.55, 154.0, 190.0, -80.0] {
            let (z, w) = discriminant_zeros_checked(&p, speed, om_max).unwrap();
            assert!(!z.is_empty() && w.is_empty(), "{speed}: {w:?}");
        }
        // Ω = 0: D = 16a0c0(c2² − 4a0c0)² has a double zero near 99 Hz, which the rounding of D
        // locates only to about √ε: the closest pair is 1.4e-3 apart, an offset of about 3e-8
        // in frequency (separations are judged by their square).
        let (z, _) = discriminant_zeros_checked(&p, 0.0, om_max).unwrap();
        let h = zero_health(&p, 0.0, z[1]).unwrap();
        assert!(
            h.separation > 1e-3 && h.offset < 1e-7 && h.error < TARGET_ACCURACY,
            "{h:?}"
        );
        // Off a zero by a relative 1e-5 (and 1e-7): the offset measures it, and only the first is
        // flagged, as a residual.
        let (z, _) = discriminant_zeros_checked(&p, 154.0, om_max).unwrap();
        for (e, flagged) in [(1e-5, true), (1e-7, false)] {
            let h = zero_health(&p, 154.0, (1.0 + e) * z[0]).unwrap();
            assert!((h.offset / e - 1.0).abs() < 0.05, "{e}: {h:?}");
            let w = zero_warnings(h, 154.0, (1.0 + e) * z[0]);
            assert_eq!(w.len(), usize::from(flagged), "{e}: {w:?}");
            assert!(
                w.iter().all(|w| w.kind == WarningKind::Residual && w.value == h.offset),
                "{w:?}"
            );
        }
        // Remark 3's fourfold root p = 0 (a2 = −a1, Ω = 0): D = 16a0 c0³ (c0 − 4a0)² with
        // c0 = mω² − a1 has a triple zero at mω² = a1, which the rounding locates only to about
        // ε^(1/3): flagged; its double zero at mω² = a1 + 4a0 is not.
        let mut q = p;
        q.a2 = -q.a1;
        let m = q.rho_r3();
        let (triple, double) = ((q.a1 / m).sqrt(), ((q.a1 + 4.0 * q.a0) / m).sqrt());
        let (z, w) = discriminant_zeros_checked(&q, 0.0, om_max).unwrap();
        assert_eq!(z.len(), 2, "{z:?}");
        assert!(
            (z[0] / double - 1.0).abs() < 1e-6 && (z[1] / triple - 1.0).abs() < 1e-4,
            "{z:?}"
        );
        let at = |om: f64| w.iter().filter(move |x| x.f_hz == Some(om / std::f64::consts::TAU));
        assert_eq!(at(z[0]).count(), 0, "{w:?}");
        assert!(at(z[1]).any(|w| w.kind == WarningKind::IllConditioned), "{w:?}");
        let h = zero_health(&q, 0.0, triple).unwrap();
        assert!(h.error > TARGET_ACCURACY && h.error < 1e-3, "{h:?}");
    }

    #[test]
    fn warm_started_roots_match_cold_ones() {
        let p = input_i();
        let g = roots(&p, 700.0, 120.0).unwrap();
        let warm = roots_near(&p, 703.0, 120.0, &g).unwrap();
        let cold = roots(&p, 703.0, 120.0).unwrap();
        assert!(poly::max_matching_distance(&cold, &warm) < 1e-12 * 10.0);
        // A double root is refused.
        let s = crate::rolling::special::special_point(&p).unwrap();
        let g = roots(&p, s.omega * 1.001, s.speed).unwrap();
        assert!(roots_near(&p, s.omega, s.speed, &g).is_none());
    }

    #[test]
    fn roots_come_in_pairs_p_and_minus_conjugate() {
        let p = input_i();
        let r = roots(&p, 700.0, 120.0).unwrap();
        for z in r {
            let mirror = -z.conj();
            let d = r.iter().map(|w| (*w - mirror).norm()).fold(f64::INFINITY, f64::min);
            assert!(d < 1e-10 * (1.0 + z.norm()), "{z}");
        }
    }
}
