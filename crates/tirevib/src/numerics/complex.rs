//! Cheap complex kernels for inner loops.
//!
//! `num_complex` computes `sqrt` through polar form (`hypot`, `atan2`, `sin_cos`) and `norm`
//! through `hypot`; in the characteristic functions, evaluated hundreds of thousands of times
//! per Campbell diagram, those calls dominated the profile. The algebraic forms below give the
//! same principal values to round-off for the moderate magnitudes the models produce, and fall
//! back to `num_complex` when squaring would overflow or underflow.

use super::C64;

/// Range of `x² + y²` outside which it may have overflowed or underflowed.
const SQ_MAX: f64 = 1e300;
const SQ_MIN: f64 = 1e-300;

/// Principal square root (Re ≥ 0; on the negative real axis the sign of Im z is kept), equal
/// to `z.sqrt()` to round-off.
#[inline]
pub fn sqrt(z: C64) -> C64 {
    if z.re == 0.0 && z.im == 0.0 {
        return C64::new(0.0, z.im);
    }
    let r2 = z.re * z.re + z.im * z.im;
    if !(SQ_MIN..=SQ_MAX).contains(&r2) {
        return z.sqrt();
    }
    let t = (0.5 * (z.re.abs() + r2.sqrt())).sqrt();
    if z.re >= 0.0 {
        C64::new(t, z.im / (2.0 * t))
    } else {
        C64::new(z.im.abs() / (2.0 * t), t.copysign(z.im))
    }
}

/// Ordering of the moduli |a| and |b|, from the squared moduli when those are representable
/// (no `hypot`), otherwise from `norm`.
#[inline]
pub fn modulus_cmp(a: C64, b: C64) -> std::cmp::Ordering {
    let (ra, rb) = (a.norm_sqr(), b.norm_sqr());
    // A zero square is exact only for z = 0 (not when squaring underflowed).
    let safe = |z: C64, r: f64| (z.re == 0.0 && z.im == 0.0) || (SQ_MIN..=SQ_MAX).contains(&r);
    if safe(a, ra) && safe(b, rb) {
        ra.total_cmp(&rb)
    } else {
        a.norm().total_cmp(&b.norm())
    }
}

/// |a| < |b| (see [`modulus_cmp`]).
#[inline]
pub fn modulus_lt(a: C64, b: C64) -> bool {
    modulus_cmp(a, b) == std::cmp::Ordering::Less
}

/// |z| from the squared modulus when that is representable (no `hypot`), otherwise `norm`;
/// equal to `z.norm()` to round-off.
#[inline]
pub fn modulus(z: C64) -> f64 {
    let r = z.norm_sqr();
    if (SQ_MIN..=SQ_MAX).contains(&r) {
        r.sqrt()
    } else {
        z.norm()
    }
}

/// |Re z| + |Im z|: within a factor √2 of |z|, for tolerances and scales.
#[inline]
pub fn abs1(z: C64) -> f64 {
    z.re.abs() + z.im.abs()
}

/// e^{z} and e^{−z}, each divided by e^{t}, from one `sin_cos` and two real exponentials.
#[inline]
pub fn exp_pair_scaled(z: C64, t: f64) -> (C64, C64) {
    let (s, c) = z.im.sin_cos();
    let ep = (z.re - t).exp();
    let em = (-z.re - t).exp();
    (C64::new(ep * c, ep * s), C64::new(em * c, -em * s))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn sqrt_matches_num_complex_on_axes_and_extremes() {
        for z in [
            C64::new(4.0, 0.0),
            C64::new(-4.0, 0.0),
            C64::new(-4.0, -0.0),
            C64::new(0.0, 2.0),
            C64::new(0.0, -2.0),
            C64::new(0.0, 0.0),
            C64::new(1e200, 3e199),
            C64::new(-1e-200, 1e-201),
        ] {
            let (a, b) = (sqrt(z), z.sqrt());
            assert!((a - b).norm() <= 4.0 * f64::EPSILON * b.norm(), "{z}: {a} vs {b}");
            assert_eq!(a.im.is_sign_negative(), b.im.is_sign_negative(), "{z}");
        }
    }

    #[test]
    fn modulus_matches_norm_also_where_squaring_under_or_overflows() {
        for z in [
            C64::new(3.0, -4.0),
            C64::new(0.0, 0.0),
            C64::new(-0.0, 1e-200),
            C64::new(1e-170, 2e-170),
            C64::new(1e200, -3e199),
            C64::new(-2.5e-9, 7.0e3),
        ] {
            let (a, b) = (modulus(z), z.norm());
            assert!((a - b).abs() <= 2.0 * f64::EPSILON * b, "{z}: {a} vs {b}");
        }
        assert!(modulus_lt(C64::new(1e-170, 0.0), C64::new(2e-170, 0.0)));
    }

    proptest! {
        #[test]
        fn sqrt_is_the_principal_root(re in -1e6f64..1e6, im in -1e6f64..1e6) {
            let z = C64::new(re, im);
            let r = sqrt(z);
            prop_assert!(r.re >= 0.0);
            prop_assert!((r * r - z).norm() <= 8.0 * f64::EPSILON * z.norm());
            prop_assert!((r - z.sqrt()).norm() <= 4.0 * f64::EPSILON * r.norm());
        }

        #[test]
        fn exp_pair_matches_two_complex_exponentials(re in -30f64..30.0, im in -50f64..50.0, t in 0f64..30.0) {
            let z = C64::new(re, im);
            let (p, m) = exp_pair_scaled(z, t);
            let (ep, em) = ((z - t).exp(), (-z - t).exp());
            prop_assert!((p - ep).norm() <= 1e-14 * ep.norm().max(1e-300));
            prop_assert!((m - em).norm() <= 1e-14 * em.norm().max(1e-300));
        }
    }
}
