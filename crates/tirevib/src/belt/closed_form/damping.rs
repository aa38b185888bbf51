//! Loss factors from half-power bandwidths (Section 4.2.2).
//!
//! The paper uses Δf/f_0 = η. For a single resonance with hysteretic damping,
//! |H|² = 1/[(k − mω²)² + η²k²], the peak is at ω_0² = k/m and the half-power points are at
//! ω² = ω_0²(1 ± η), so Δf/f_0 = √(1 + η) − √(1 − η) = η + η³/8 + …; inverted exactly,
//! η = r √(1 − r²/4) with r = Δf/f_0 (r ≤ √2, i.e. η ≤ 1). Both are offered.

use crate::input::InputError;
use std::f64::consts::SQRT_2;

/// Check a (peak frequency, half-power bandwidth) pair and return r = Δf/f_0.
fn bandwidth_ratio(f0: f64, df: f64) -> Result<f64, InputError> {
    if !(f0.is_finite() && f0 > 0.0) {
        return Err(InputError::out_of_range("peak frequency f_0", f0, "> 0 Hz"));
    }
    if !(df.is_finite() && df > 0.0 && df <= SQRT_2 * f0) {
        return Err(InputError::out_of_range(
            "half-power bandwidth df",
            df,
            format!("in (0, sqrt(2) f_0] = (0, {:.6}] Hz", SQRT_2 * f0),
        ));
    }
    Ok(df / f0)
}

/// Section 4.2.2: η = Δf/f_0.
pub fn loss_factor(f0: f64, df: f64) -> Result<f64, InputError> {
    bandwidth_ratio(f0, df)
}

/// The exact inversion for one hysteretically damped resonance: η = r √(1 − r²/4),
/// r = Δf/f_0.
pub fn loss_factor_hysteretic(f0: f64, df: f64) -> Result<f64, InputError> {
    let r = bandwidth_ratio(f0, df)?;
    Ok(r * (1.0 - 0.25 * r * r).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::bracket::{brent, BrentOptions};

    /// Half-power bandwidth \[Hz\] of 1/|k(1 + iη) − mω²| found numerically.
    fn measured_bandwidth(f0: f64, eta: f64) -> f64 {
        let w0 = std::f64::consts::TAU * f0;
        let (m, k) = (1.3, 1.3 * w0 * w0);
        let mag = |w: f64| 1.0 / ((k - m * w * w).powi(2) + (eta * k).powi(2)).sqrt();
        let half = mag(w0) / SQRT_2;
        let g = |w: f64| mag(w) - half;
        let lo = brent(g, 1e-9 * w0, w0, BrentOptions::default()).unwrap().x;
        let hi = brent(g, w0, 10.0 * w0, BrentOptions::default()).unwrap().x;
        (hi - lo) / std::f64::consts::TAU
    }

    #[test]
    fn round_trip_through_a_simulated_resonance() {
        for eta in [0.001, 0.04, 0.075, 0.3, 0.9] {
            let f0 = 53.5;
            let df = measured_bandwidth(f0, eta);
            let exact = loss_factor_hysteretic(f0, df).unwrap();
            assert!((exact - eta).abs() < 1e-9 * eta.max(0.01), "{eta}: {exact}");
            let approx = loss_factor(f0, df).unwrap();
            let third_order = (approx - eta - eta.powi(3) / 8.0).abs();
            assert!(eta > 0.5 || third_order < 0.05 * eta.powi(3) + 1e-12, "{eta}: {approx}");
            assert!(approx > eta);
        }
        // The paper's example: a 2.14 Hz wide peak at 53.5 Hz means eta = 0.04.
        assert!((loss_factor(53.5, 2.14).unwrap() - 0.04).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_bandwidths() {
        let e = loss_factor(53.5, 0.0).unwrap_err().to_string();
        assert!(e.contains("bandwidth") && e.contains('0'), "{e}");
        assert!(loss_factor(0.0, 1.0)
            .unwrap_err()
            .to_string()
            .contains("peak frequency"));
        assert!(loss_factor_hysteretic(10.0, 15.0).is_err());
        assert!((loss_factor_hysteretic(10.0, 10.0 * SQRT_2).unwrap() - 1.0).abs() < 1e-12);
    }

    proptest::proptest! {
        #[test]
        fn prop_bandwidth_round_trip(eta in 1e-3f64..0.95, f0 in 1.0f64..5000.0) {
            let r = (1.0 + eta).sqrt() - (1.0 - eta).sqrt();
            let back = loss_factor_hysteretic(f0, r * f0).unwrap();
            proptest::prop_assert!((back - eta).abs() < 1e-12, "{} vs {}", back, eta);
        }
    }
}
