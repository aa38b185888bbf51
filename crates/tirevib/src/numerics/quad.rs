//! Quadrature of tabulated data: composite Simpson's rule on an irregular grid.
//!
//! Measured tables (for example a sidewall thickness against arc length) are rarely equally
//! spaced. [`simpson`] integrates the interpolating parabola through each consecutive pair of
//! intervals `[x_{2k}, x_{2k+1}, x_{2k+2}]` exactly (the classical rule when the two intervals
//! are equal); with an odd number of intervals the last one is integrated with the parabola
//! through the last three points. The rule is exact for quadratics on any grid (and for cubics
//! on an equally spaced grid with an even number of intervals).

/// Why a table cannot be integrated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum QuadError {
    /// `x` and `y` differ in length or have fewer than two points.
    #[error("need at least two points and as many ordinates as abscissae (got {nx} and {ny})")]
    BadLength {
        /// Number of abscissae.
        nx: usize,
        /// Number of ordinates.
        ny: usize,
    },
    /// The abscissae are not strictly increasing.
    #[error("abscissae must be strictly increasing (x[{index}] = {value} does not exceed the previous one)")]
    NotIncreasing {
        /// Index of the offending abscissa.
        index: usize,
        /// Its value.
        value: f64,
    },
}

/// ∫ y dx over `[x_0, x_last]` by composite Simpson's rule on the (irregular) grid `x`.
/// Two points fall back to the trapezoidal rule.
pub fn simpson(x: &[f64], y: &[f64]) -> Result<f64, QuadError> {
    if x.len() != y.len() || x.len() < 2 {
        return Err(QuadError::BadLength {
            nx: x.len(),
            ny: y.len(),
        });
    }
    if let Some(i) = (1..x.len()).find(|&i| x[i].partial_cmp(&x[i - 1]) != Some(std::cmp::Ordering::Greater)) {
        return Err(QuadError::NotIncreasing { index: i, value: x[i] });
    }
    if x.len() == 2 {
        return Ok(0.5 * (x[1] - x[0]) * (y[0] + y[1]));
    }
    let intervals = x.len() - 1;
    let mut sum = 0.0;
    let mut i = 0;
    while i + 2 <= intervals {
        sum += pair(x[i], x[i + 1], x[i + 2], y[i], y[i + 1], y[i + 2]);
        i += 2;
    }
    if i < intervals {
        // One interval left, [x_{n-2}, x_{n-1}]: integrate the parabola through the last
        // three points over it only.
        let n = x.len();
        sum += last_interval(x[n - 3], x[n - 2], x[n - 1], y[n - 3], y[n - 2], y[n - 1]);
    }
    Ok(sum)
}

/// ∫_{x0}^{x2} of the parabola through three points.
fn pair(x0: f64, x1: f64, x2: f64, y0: f64, y1: f64, y2: f64) -> f64 {
    let h0 = x1 - x0;
    let h1 = x2 - x1;
    let h = h0 + h1;
    h / 6.0 * ((2.0 - h1 / h0) * y0 + h * h / (h0 * h1) * y1 + (2.0 - h0 / h1) * y2)
}

/// ∫_{x1}^{x2} of the parabola through three points.
fn last_interval(x0: f64, x1: f64, x2: f64, y0: f64, y1: f64, y2: f64) -> f64 {
    // Lagrange basis integrated over [x1, x2], with s = x − x1, d = x2 − x1, e = x1 − x0.
    let d = x2 - x1;
    let e = x1 - x0;
    // L0 = (x − x1)(x − x2)/((x0 − x1)(x0 − x2)) = s(s − d)/(e (e + d))
    let i0 = (d * d * d / 3.0 - d * d * d / 2.0) / (e * (e + d));
    // L1 = (x − x0)(x − x2)/((x1 − x0)(x1 − x2)) = (s + e)(s − d)/(−e d)
    let i1 = (d * d * d / 3.0 + (e - d) * d * d / 2.0 - e * d * d) / (-e * d);
    // L2 = (x − x0)(x − x1)/((x2 − x0)(x2 − x1)) = (s + e) s/((e + d) d)
    let i2 = (d * d * d / 3.0 + e * d * d / 2.0) / ((e + d) * d);
    i0 * y0 + i1 * y1 + i2 * y2
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid() -> Vec<f64> {
        vec![
            0.0, 5.0, 15.0, 25.0, 35.0, 45.0, 55.0, 65.0, 75.0, 85.0, 95.0, 105.0, 110.0,
        ]
    }

    #[test]
    fn exact_for_quadratics_on_irregular_grids() {
        let q = |x: f64| 3.0 - 2.0 * x + 0.25 * x * x;
        let exact = |x: f64| 3.0 * x - x * x + x * x * x / 12.0;
        for x in [
            grid(),
            grid()[..12].to_vec(),
            vec![0.0, 0.3, 1.7, 2.0],
            vec![1.0, 1.5, 4.0],
        ] {
            let y: Vec<f64> = x.iter().map(|&v| q(v)).collect();
            let got = simpson(&x, &y).unwrap();
            let want = exact(*x.last().unwrap()) - exact(x[0]);
            assert!((got - want).abs() <= 1e-12 * want.abs().max(1.0), "{got} vs {want}");
        }
    }

    #[test]
    fn exact_for_cubics_on_even_uniform_grids_and_converges_for_sine() {
        let x: Vec<f64> = (0..=8).map(|i| i as f64 * 0.25).collect();
        let y: Vec<f64> = x.iter().map(|&v| v * v * v - v).collect();
        assert!((simpson(&x, &y).unwrap() - (4.0 - 2.0)).abs() < 1e-13);
        let err = |n: usize| {
            let x: Vec<f64> = (0..=n).map(|i| i as f64 * std::f64::consts::PI / n as f64).collect();
            let y: Vec<f64> = x.iter().map(|v| v.sin()).collect();
            (simpson(&x, &y).unwrap() - 2.0).abs()
        };
        // Fourth order: halving h divides the error by ~16.
        let ratio = err(16) / err(32);
        assert!((14.0..18.0).contains(&ratio), "ratio {ratio}");
    }

    #[test]
    fn rejects_bad_tables() {
        assert!(matches!(simpson(&[0.0], &[1.0]), Err(QuadError::BadLength { .. })));
        assert!(matches!(simpson(&[0.0, 1.0], &[1.0]), Err(QuadError::BadLength { .. })));
        assert_eq!(
            simpson(&[0.0, 1.0, 1.0], &[1.0, 1.0, 1.0]),
            Err(QuadError::NotIncreasing { index: 2, value: 1.0 })
        );
        assert_eq!(simpson(&[0.0, 2.0], &[1.0, 3.0]).unwrap(), 4.0);
    }

    proptest::proptest! {
        #[test]
        fn prop_exact_for_random_quadratics(
            steps in proptest::collection::vec(0.01f64..3.0, 2..30), a in -5.0f64..5.0, b in -5.0f64..5.0, c in -5.0f64..5.0,
        ) {
            let mut x = vec![-1.0];
            for s in &steps {
                x.push(x[x.len() - 1] + s);
            }
            let y: Vec<f64> = x.iter().map(|&t| a + b * t + c * t * t).collect();
            let prim = |t: f64| a * t + b * t * t / 2.0 + c * t * t * t / 3.0;
            let want = prim(x[x.len() - 1]) - prim(x[0]);
            let got = simpson(&x, &y).unwrap();
            let scale = (a.abs() + b.abs() + c.abs()) * (1.0 + x[x.len() - 1].powi(3));
            proptest::prop_assert!((got - want).abs() < 1e-11 * scale, "{} vs {}", got, want);
        }
    }
}
