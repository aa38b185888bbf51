//! Closed-form roots of a complex quartic (Ferrari, with Cardano for the resolvent cubic),
//! polished by guarded Newton steps on the original polynomial.
//!
//! About 10× faster than the iterative [`super::poly::quartic_roots`] for the per-(n, ω)
//! quartics of the semi-analytical models. The closed form gives every root to an absolute
//! accuracy of about ε × (largest root); the Newton steps then restore full relative accuracy
//! of simple roots, also of roots many orders of magnitude smaller than the largest.
//!
//! The result is verified: the polynomial rebuilt from the roots must reproduce every
//! coefficient to 1e-10 of the size of its terms ([`backward_error`]). When two roots are
//! many orders smaller than the other two (the belt at n = 0 below ≈ 0.34 Hz: 1e-9 against
//! 3e3) the closed form can lose them entirely and Newton's few steps do not recover them;
//! the quartic is then split into two quadratics (c2 + c3 x + c4 x² for the large pair,
//! c0 + c1 x + c2 x² for the small one) and polished, and if that does not verify either, the
//! iterative solver [`super::poly::quartic_roots`] runs. The best result within 1e-6 is
//! returned; beyond that the roots are an error.
//!
//! Square roots are algebraic and moduli come from their squares ([`super::complex`]): no
//! `hypot`, and no `atan2` or `sin_cos` of a polar form except in the one cube root.

use super::complex::{modulus, modulus_cmp, modulus_lt, sqrt};
use super::{poly, NumericsError, C64, ZERO};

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

/// Backward error of computed roots `r` of the quartic `c`: the largest difference between a
/// coefficient of `c` and the same coefficient of c4 Π (x − r_k), relative to the size of its
/// terms (|c4| times the elementary symmetric function of the root moduli). About 1e-16 for
/// roots that are exact for a nearby polynomial; of order one when a root is lost.
pub fn backward_error(c: &[C64; 5], r: &[C64; 4]) -> f64 {
    // (The two recurrences in separate loops: fused, LLVM emitted a `vmovq` register form
    // that valgrind 3.19 cannot decode, README "Speed".)
    let mut e = [ZERO; 5];
    e[0] = C64::new(1.0, 0.0);
    for (d, &rk) in r.iter().enumerate() {
        for j in (1..=d + 1).rev() {
            e[j] = e[j - 1] - rk * e[j];
        }
        e[0] = -rk * e[0];
    }
    let mut m = [1.0f64, 0.0, 0.0, 0.0, 0.0];
    for (d, a) in r.map(modulus).into_iter().enumerate() {
        for j in (1..=d + 1).rev() {
            m[j] = m[j - 1] + a * m[j];
        }
        m[0] *= a;
    }
    // e: ascending coefficients of Π (x − r_k); m: the same with every r_k replaced by |r_k|.
    let lead = modulus(c[4]);
    let mut worst = 0.0f64;
    for k in 0..5 {
        let diff = modulus(c[4] * e[k] - c[k]);
        let size = lead * m[k];
        let rel = if diff == 0.0 { 0.0 } else { diff / size };
        worst = worst.max(if rel.is_nan() { f64::INFINITY } else { rel });
    }
    worst
}

/// The four roots of `c0 + c1 x + c2 x² + c3 x³ + c4 x⁴` (ascending coefficients), by the
/// closed form, verified, with two fallbacks (module docs): the split into two quadratics
/// for a pair of roots far below the other two, then the iterative solver.
pub fn quartic_roots(c: &[C64; 5]) -> Result<[C64; 4], NumericsError> {
    for (index, z) in c.iter().enumerate() {
        if !(z.re.is_finite() && z.im.is_finite()) {
            return Err(NumericsError::NonFiniteCoefficient { index });
        }
    }
    let scale = c.iter().map(|&z| modulus(z)).fold(0.0f64, f64::max);
    let leading = modulus(c[4]) / scale.max(f64::MIN_POSITIVE);
    if c[4] == ZERO {
        return Err(NumericsError::DegenerateLeading { degree: 4, leading });
    }
    const ACCEPT: f64 = 1e-10;
    let mut best: Option<([C64; 4], f64)> = None;
    let mut consider = |r: [C64; 4]| -> bool {
        let e = backward_error(c, &r);
        if !matches!(best, Some((_, b)) if b <= e) {
            best = Some((r, e));
        }
        e <= ACCEPT
    };
    // The closed form needs a leading coefficient that is not negligible after dividing by it.
    if leading >= 1e-14 {
        if let Some(r) = closed_form(c) {
            if consider(r) {
                return Ok(r);
            }
        }
    }
    if let Some(r) = split(c) {
        if consider(r) {
            return Ok(r);
        }
    }
    if let Ok(r) = poly::quartic_roots(c) {
        if consider(r) {
            return Ok(r);
        }
    }
    match best {
        Some((r, e)) if e <= 1e-6 => Ok(r),
        _ if leading < 1e-14 => Err(NumericsError::DegenerateLeading { degree: 4, leading }),
        _ => Err(NumericsError::RootsNotConverged {
            degree: 4,
            iterations: 0,
        }),
    }
}

/// Guarded Newton steps on the full polynomial: a step is kept only if it reduces |p|.
fn polish(c: &[C64; 5], z: &mut C64, steps: usize) {
    for _ in 0..steps {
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

/// Two widely separated pairs: the large roots from c2 + c3 x + c4 x², the small ones from
/// c0 + c1 x + c2 x² (each exact up to the ratio of the pairs' sizes), then Newton on the
/// quartic. `None` when c2 vanishes or a root is not finite.
fn split(c: &[C64; 5]) -> Option<[C64; 4]> {
    if c[2] == ZERO {
        return None;
    }
    let [b1, b2] = quadratic(c[3] / c[4], c[2] / c[4]);
    let [s1, s2] = quadratic(c[1] / c[2], c[0] / c[2]);
    let mut r = [b1, b2, s1, s2];
    for z in r.iter_mut() {
        polish(c, z, 8);
    }
    r.iter().all(|z| z.re.is_finite() && z.im.is_finite()).then_some(r)
}

/// Ferrari's roots, Newton-polished; `None` when they are not finite.
fn closed_form(c: &[C64; 5]) -> Option<[C64; 4]> {
    let inv = 1.0 / c[4];
    let (a, b, cc, d) = (c[3] * inv, c[2] * inv, c[1] * inv, c[0] * inv);
    let a2 = a * a;
    let p = b - 0.375 * a2;
    let q = cc - 0.5 * a * b + 0.125 * a2 * a;
    let r = d - 0.25 * a * cc + a2 * b / 16.0 - 3.0 * a2 * a2 / 256.0;
    let shift = -0.25 * a;
    let qa = modulus(q);
    let pscale = modulus(p).max(modulus(r).sqrt()).max(qa.powf(2.0 / 3.0));
    let mut roots = if qa <= 1e-14 * pscale.powf(1.5) {
        // Biquadratic: y² = z, z² + p z + r = 0.
        let [z1, z2] = quadratic(p, r);
        let (r1, r2) = (sqrt(z1), sqrt(z2));
        [r1 + shift, -r1 + shift, r2 + shift, -r2 + shift]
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
        polish(c, z, 3);
    }
    roots
        .iter()
        .all(|z| z.re.is_finite() && z.im.is_finite())
        .then_some(roots)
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
    fn roots_eleven_orders_below_the_largest_are_not_lost() {
        // The belt's n = 0 quartic at 0.01 Hz (balanced): two roots ≈ 1e-8, two ≈ 3e3. The
        // closed form alone loses the small pair (this is what made the belt fail below
        // 0.34 Hz); the verified result keeps full relative accuracy.
        let r = [
            C64::new(-8.517e-9, 8.515e-10),
            C64::new(-4.109e-8, 4.039e-9),
            C64::new(378.118, 2758.956),
            C64::new(444.380, -2758.956),
        ];
        let c = poly::from_roots(&r);
        let c: [C64; 5] = std::array::from_fn(|k| c[k] * C64::new(-3.4e14, -9.5e13));
        let ferrari = closed_form(&c).unwrap();
        assert!(backward_error(&c, &ferrari) > 1e-6, "{ferrari:?}");
        check(r, 1e-10);
        assert!(backward_error(&c, &quartic_roots(&c).unwrap()) < 1e-12);
    }

    #[test]
    fn backward_error_sees_a_lost_root() {
        let r = [
            C64::new(1e-6, 0.0),
            C64::new(-5e-6, 1e-7),
            C64::new(2.0, 3.0),
            C64::new(-1.0, 0.5),
        ];
        let c = poly::from_roots(&r);
        let c: [C64; 5] = std::array::from_fn(|k| c[k]);
        assert!(backward_error(&c, &r) < 1e-15);
        // The second small root replaced by a copy of the first: coefficient c0 is wrong by
        // a factor 5.
        let lost = [r[0], r[0], r[2], r[3]];
        assert!(backward_error(&c, &lost) > 0.5);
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
