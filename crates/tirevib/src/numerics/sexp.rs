//! Scaled complex exponentials.
//!
//! `e^{z}` is kept as `mantissa · e^{ln_scale}` with `|mantissa| = 1` and `ln_scale = Re z`,
//! so products and ratios of exponentials with huge real parts never overflow or underflow.
//! Models that assemble boundary or junction determinants from terms `e^{α x}` scale each
//! column by its largest exponential ([`ScaledExp::relative_to`]); the determinant then
//! changes by a known non-zero factor that is carried as a logarithm.

use super::C64;
use std::ops::Mul;

/// `mantissa · e^{ln_scale}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScaledExp {
    /// Unit-modulus phase factor (or any finite complex number after multiplications).
    pub mantissa: C64,
    /// Natural logarithm of the magnitude scale.
    pub ln_scale: f64,
}

impl ScaledExp {
    /// `e^{z}` without evaluating `e^{Re z}`.
    #[inline]
    pub fn exp(z: C64) -> Self {
        let (s, c) = z.im.sin_cos();
        Self {
            mantissa: C64::new(c, s),
            ln_scale: z.re,
        }
    }

    /// A plain complex number as a scaled value.
    #[inline]
    pub fn from_value(v: C64) -> Self {
        Self {
            mantissa: v,
            ln_scale: 0.0,
        }
    }

    /// The value itself (may overflow to infinity or underflow to zero).
    #[inline]
    pub fn value(self) -> C64 {
        self.mantissa * self.ln_scale.exp()
    }

    /// The value divided by `e^{ln_ref}`: finite whenever `ln_scale − ln_ref` is moderate.
    #[inline]
    pub fn relative_to(self, ln_ref: f64) -> C64 {
        self.mantissa * (self.ln_scale - ln_ref).exp()
    }

    /// Natural logarithm of the magnitude.
    #[inline]
    pub fn ln_abs(self) -> f64 {
        self.ln_scale + self.mantissa.norm().ln()
    }
}

impl Mul for ScaledExp {
    type Output = ScaledExp;
    #[inline]
    fn mul(self, o: ScaledExp) -> ScaledExp {
        ScaledExp {
            mantissa: self.mantissa * o.mantissa,
            ln_scale: self.ln_scale + o.ln_scale,
        }
    }
}

/// `e^{α (x − x_ref)}` where `x_ref` is chosen per root as the end of `[x0, x1]` at which the
/// exponential is largest, so the result has modulus ≤ 1 on the whole interval. Returns the value
/// and the chosen reference point. This is the standard way to write a general solution
/// `Σ C_k e^{α_k x}` on a finite interval without overflow: the unknown `C_k` absorb the factor
/// `e^{α_k x_ref}`.
#[inline]
pub fn decaying_exp(alpha: C64, x: f64, x0: f64, x1: f64) -> (C64, f64) {
    let x_ref = if alpha.re >= 0.0 { x1 } else { x0 };
    ((alpha * (x - x_ref)).exp(), x_ref)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_exponents_do_not_overflow() {
        let a = ScaledExp::exp(C64::new(800.0, 1.0));
        let b = ScaledExp::exp(C64::new(-795.0, 2.0));
        assert!(a.value().re.is_infinite());
        let p = a * b;
        let expected = C64::new(5.0, 3.0).exp();
        assert!((p.value() - expected).norm() < 1e-12 * expected.norm());
        assert!((a.relative_to(800.0) - C64::new(0.0, 1.0).exp()).norm() < 1e-15);
        assert!((a.ln_abs() - 800.0).abs() < 1e-12);
    }

    #[test]
    fn decaying_exp_is_bounded_on_the_interval() {
        for &alpha in &[C64::new(500.0, 3.0), C64::new(-500.0, 3.0), C64::new(0.0, 40.0)] {
            for k in 0..=10 {
                let x = -0.1 + 0.02 * k as f64;
                let (v, _) = decaying_exp(alpha, x, -0.1, 0.1);
                assert!(v.norm() <= 1.0 + 1e-15, "{alpha} {x} {v}");
            }
        }
        let (v, xr) = decaying_exp(C64::new(2.0, 0.0), 0.0, -1.0, 1.0);
        assert_eq!(xr, 1.0);
        assert!((v.re - (-2.0f64).exp()).abs() < 1e-15);
    }
}
