//! Closed-form roots of a complex quartic (Ferrari, with Cardano for the resolvent cubic),
//! polished by guarded Newton steps on the original polynomial.
//!
//! About 10× faster than the iterative [`super::poly::quartic_roots`] for the per-(n, ω)
//! quartics of the semi-analytical models. The closed form gives every root to an absolute
//! accuracy of about ε × (largest root); the Newton steps then restore full relative accuracy
//! of simple roots, also of roots many orders of magnitude smaller than the largest. Square
//! roots are algebraic and moduli are compared squared ([`super::complex`]): `hypot`, `atan2`
//! and `sin_cos` of the polar forms had been a fifth of a belt solve.

use super::complex::{modulus_cmp, modulus_lt, sqrt};
use super::{poly, NumericsError, C64};

const ZERO: C64 = C64::new(0.0, 0.0);

fn cbrt(z: C64) -> C64 {
    if z == ZERO {
        z
    } else {
        C64::from_polar(z.norm().cbrt(), z.arg() / 3.0)
    }
}

/// The three roots of t³ + a t² + b t + c.
pub fn cubic_roots(a: C64, b: C64, c: C64) -> [C64; 3] {
    let third = 1.0 / 3.0;
    let p = b - a * a * third;
    let q = 2.0 * a * a * a / 27.0 - a * b * third + c;
    let disc = sqrt(q * q * 0.25 + p * p * p / 27.0);
    let s1 = -0.5 * q + disc;
    let s2 = -0.5 * q - disc;
    let s = cbrt(if !modulus_lt(s1, s2) { s1 } else { s2 });
    let w = C64::new(-0.5, 0.75f64.sqrt());
    let shift = -a * third;
    let mut out = [C64::new(0.0, 0.0); 3];
    let mut sk = s;
    for o in out.iter_mut() {
        *o = if sk == ZERO { shift } else { sk - p / (3.0 * sk) + shift };
        sk *= w;
    }
    out
}

fn quadratic(b: C64, c: C64) -> [C64; 2] {
    // y² + b y + c = 0, stable form.
    let d = sqrt(b * b - 4.0 * c);
    let big = if !modulus_lt(-b + d, -b - d) { -b + d } else { -b - d } * 0.5;
    if big == ZERO {
        [big, big]
    } else {
        [big, c / big]
    }
}

/// The four roots of `c0 + c1 x + c2 x² + c3 x³ + c4 x⁴` (ascending coefficients).
pub fn quartic_roots(c: &[C64; 5]) -> Result<[C64; 4], NumericsError> {
    let scale = c.iter().map(|z| z.norm()).fold(0.0f64, f64::max);
    for (index, z) in c.iter().enumerate() {
        if !(z.re.is_finite() && z.im.is_finite()) {
            return Err(NumericsError::NonFiniteCoefficient { index });
        }
    }
    if scale == 0.0 || c[4].norm() < 1e-14 * scale {
        return Err(NumericsError::DegenerateLeading {
            degree: 4,
            leading: c[4].norm() / scale.max(f64::MIN_POSITIVE),
        });
    }
    let inv = 1.0 / c[4];
    let (a, b, cc, d) = (c[3] * inv, c[2] * inv, c[1] * inv, c[0] * inv);
    let a2 = a * a;
    let p = b - 0.375 * a2;
    let q = cc - 0.5 * a * b + 0.125 * a2 * a;
    let r = d - 0.25 * a * cc + a2 * b / 16.0 - 3.0 * a2 * a2 / 256.0;
    let shift = -0.25 * a;
    let pscale = p.norm().max(r.norm().sqrt()).max(q.norm().powf(2.0 / 3.0));
    let mut roots = if q.norm() <= 1e-14 * pscale.powf(1.5) {
        // Biquadratic: y² = z, z² + p z + r = 0.
        let [z1, z2] = quadratic(p, r);
        [sqrt(z1) + shift, -sqrt(z1) + shift, sqrt(z2) + shift, -sqrt(z2) + shift]
    } else {
        // Resolvent 8m³ + 8p m² + (2p² − 8r) m − q² = 0; take the root of largest modulus.
        let ms = cubic_roots(p, 0.25 * p * p - r, -0.125 * q * q);
        let m = ms.iter().copied().max_by(|x, y| modulus_cmp(*x, *y)).unwrap_or(ms[0]);
        let alpha = sqrt(2.0 * m);
        let h = q / (2.0 * alpha);
        let [y1, y2] = quadratic(-alpha, 0.5 * p + m + h);
        let [y3, y4] = quadratic(alpha, 0.5 * p + m - h);
        [y1 + shift, y2 + shift, y3 + shift, y4 + shift]
    };
    for z in roots.iter_mut() {
        for _ in 0..3 {
            let (f, df) = poly::eval_with_derivative(c, *z);
            if df == ZERO || f == ZERO {
                break;
            }
            let t = *z - f / df;
            if modulus_lt(poly::eval(c, t), f) {
                *z = t;
            } else {
                break;
            }
        }
    }
    if roots.iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
        return Err(NumericsError::RootsNotConverged {
            degree: 4,
            iterations: 0,
        });
    }
    Ok(roots)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(r: [C64; 4], tol: f64) {
        let c = poly::from_roots(&r);
        let c: [C64; 5] = std::array::from_fn(|k| c[k] * C64::new(2.5, -1.0));
        let got = quartic_roots(&c).unwrap();
        for e in &r {
            let d = got.iter().map(|g| (g - e).norm()).fold(f64::INFINITY, f64::min);
            assert!(d <= tol * e.norm().max(1e-300), "root {e}: got {got:?}");
        }
    }

    #[test]
    fn widely_separated_complex_roots_to_full_relative_accuracy() {
        check(
            [
                C64::new(-0.0085, 0.00085),
                C64::new(-0.041, 0.004),
                C64::new(378.0, 2758.0),
                C64::new(444.0, -2758.0),
            ],
            1e-12,
        );
        check(
            [
                C64::new(1.0, 0.0),
                C64::new(-2.0, 0.5),
                C64::new(3.0, 3.0),
                C64::new(1e-4, -1e-4),
            ],
            1e-12,
        );
    }

    #[test]
    fn biquadratic_and_real_cases() {
        check(
            [
                C64::new(2.0, 0.0),
                C64::new(-2.0, 0.0),
                C64::new(0.0, 3.0),
                C64::new(0.0, -3.0),
            ],
            1e-13,
        );
        check(
            [
                C64::new(1.0, 0.0),
                C64::new(2.0, 0.0),
                C64::new(3.0, 0.0),
                C64::new(4.0, 0.0),
            ],
            1e-12,
        );
    }

    #[test]
    fn matches_the_iterative_solver_on_random_quartics() {
        let mut s = 12345u64;
        let mut rnd = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..200 {
            let c: [C64; 5] = std::array::from_fn(|_| C64::new(rnd(), rnd()));
            let a = quartic_roots(&c).unwrap();
            let b = poly::quartic_roots(&c).unwrap();
            let big = b.iter().map(|z| z.norm()).fold(1.0, f64::max);
            assert!(
                poly::max_matching_distance(&b, &a) < 1e-9 * big,
                "{c:?}: {a:?} vs {b:?}"
            );
        }
    }
}
