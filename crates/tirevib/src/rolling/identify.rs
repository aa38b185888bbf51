//! Identification of a0, a1, a2 (Remark 1) from measured natural frequencies of the unloaded,
//! non-rotating tyre.
//!
//! At Ω = 0 the unloaded frequencies satisfy (see [`super::unloaded`])
//! `−n⁴ a0 + n² a1 − a2 = m (n² + 1) ω_n²`, m = ρr³: linear in (a0, a1, a2). The frequencies
//! alone fix only the ratios a_i/m (the equation is homogeneous in a0, a1, a2, m), so
//! ã_i = a_i/m are identified by linear least squares and a_i = m ã_i with m = ρr³ from the
//! tyre file (or given). Each row is divided by (n² + 1) ω_n², so the residuals are relative
//! and a relative error ε_i in ω_i perturbs the right-hand side by exactly 2ε_i + ε_i²; hence
//! |δã_k| ≤ (2ε + ε²) Σ_i |A⁺_{ki}| for |ε_i| ≤ ε ([`Identified::sensitivity`]), a rigorous bound.
//! The least-squares problem is solved by modified Gram–Schmidt QR with
//! re-orthogonalisation (three columns) on column-scaled data.

use super::RollingError;
use crate::numerics::diagnostics::{lsq_ratio_limit, Warning, WarningKind};
use serde::Serialize;
use std::f64::consts::PI;

/// One measured natural frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measured {
    /// Circumferential wave number n ≥ 0.
    pub n: u32,
    /// Frequency \[Hz\].
    pub f_hz: f64,
}

/// Fit quality for one measurement: a row of `tirevib rolling identify`.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct Residual {
    /// Wave number n of the measurement.
    pub n: u32,
    /// Measured natural frequency \[Hz\].
    pub f_measured_hz: f64,
    /// Natural frequency of the fitted unloaded tyre \[Hz\].
    pub f_fitted_hz: f64,
    /// f_measured − f_fitted \[Hz\].
    pub residual_hz: f64,
}

/// The identified coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct Identified {
    /// a0, a1, a2 \[N m\] for the given ρr³.
    pub a: [f64; 3],
    /// a_i/(ρr³) \[1/s²\], independent of ρr³.
    pub a_over_rho_r3: [f64; 3],
    /// ρr³ used \[kg m²\].
    pub rho_r3: f64,
    /// One row per measurement.
    pub residuals: Vec<Residual>,
    /// RMS of the frequency residuals \[Hz\].
    pub rms_hz: f64,
    /// Σ_i |A⁺_{ki}| for k = 0, 1, 2 (in units of a_i/m): |δ(a_k/m)| ≤ (2ε + ε²) × this when
    /// every frequency has a relative error of at most ε.
    pub sensitivity: [f64; 3],
    /// The warnings of the fit's numerical health: the least-squares matrix (column-scaled)
    /// is ill-conditioned — min R_jj / max R_jj of its QR factor below
    /// [`lsq_ratio_limit`]`(3)` (`ill-conditioned`: wave numbers too close together to
    /// separate a0, a1, a2) — or the fitted coefficients give no real frequency for a measured
    /// wave number (`residual`: its `f_fitted_hz` is written as 0).
    pub warnings: Vec<Warning>,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Least squares for a0, a1, a2 from unloaded non-rotating frequencies (at least three
/// distinct wave numbers, all frequencies > 0).
pub fn identify(data: &[Measured], rho_r3: f64) -> Result<Identified, RollingError> {
    let mut ns: Vec<u32> = data.iter().map(|d| d.n).collect();
    ns.sort_unstable();
    ns.dedup();
    if ns.len() < 3 {
        return Err(RollingError::TooFewFrequencies { distinct_n: ns.len() });
    }
    for d in data {
        if !(d.f_hz > 0.0 && d.f_hz.is_finite()) {
            return Err(RollingError::BadFrequency { n: d.n, f_hz: d.f_hz });
        }
    }
    let rows = data.len();
    // Weighted columns: row i / ((n²+1) ω²), unknown ã = (a0, a1, a2)/m.
    let mut cols: Vec<Vec<f64>> = vec![vec![0.0; rows]; 3];
    let rhs = vec![1.0; rows];
    for (i, d) in data.iter().enumerate() {
        let n2 = (d.n as f64).powi(2);
        let om = 2.0 * PI * d.f_hz;
        let w = (n2 + 1.0) * om * om;
        cols[0][i] = -n2 * n2 / w;
        cols[1][i] = n2 / w;
        cols[2][i] = -1.0 / w;
    }
    let scale: Vec<f64> = cols.iter().map(|c| dot(c, c).sqrt()).collect();
    let mut q: Vec<Vec<f64>> = cols
        .iter()
        .zip(&scale)
        .map(|(c, s)| c.iter().map(|x| x / s).collect())
        .collect();
    let mut r = [[0.0f64; 3]; 3];
    for j in 0..3 {
        for _pass in 0..2 {
            for k in 0..j {
                let h = dot(&q[k], &q[j]);
                r[k][j] += h;
                let qk = q[k].clone();
                for (x, y) in q[j].iter_mut().zip(&qk) {
                    *x -= h * y;
                }
            }
        }
        let nrm = dot(&q[j], &q[j]).sqrt();
        if nrm <= 1e-12 {
            return Err(RollingError::TooFewFrequencies {
                distinct_n: ns.len().min(2),
            });
        }
        r[j][j] = nrm;
        for x in q[j].iter_mut() {
            *x /= nrm;
        }
    }
    // A⁺ = diag(1/scale) R⁻¹ Qᵀ, row by row; solution = A⁺ rhs.
    let mut pinv = vec![vec![0.0; rows]; 3];
    for i in 0..rows {
        let qt = [q[0][i], q[1][i], q[2][i]];
        let mut y = [0.0; 3];
        for k in (0..3).rev() {
            let mut s = qt[k];
            for l in k + 1..3 {
                s -= r[k][l] * y[l];
            }
            y[k] = s / r[k][k];
        }
        for k in 0..3 {
            pinv[k][i] = y[k] / scale[k];
        }
    }
    let at: [f64; 3] = std::array::from_fn(|k| dot(&pinv[k], &rhs));
    let sensitivity: [f64; 3] = std::array::from_fn(|k| pinv[k].iter().map(|x| x.abs()).sum());
    let mut residuals = Vec::with_capacity(rows);
    for d in data {
        let n2 = (d.n as f64).powi(2);
        let w2 = (-at[0] * n2 * n2 + at[1] * n2 - at[2]) / (n2 + 1.0);
        let fit = if w2 > 0.0 { w2.sqrt() / (2.0 * PI) } else { 0.0 };
        residuals.push(Residual {
            n: d.n,
            f_measured_hz: d.f_hz,
            f_fitted_hz: fit,
            residual_hz: d.f_hz - fit,
        });
    }
    let rms_hz = (residuals.iter().map(|r| r.residual_hz.powi(2)).sum::<f64>() / rows as f64).sqrt();
    let mut warnings = Vec::new();
    let diag = [r[0][0], r[1][1], r[2][2]];
    let ratio = diag.iter().copied().fold(f64::INFINITY, f64::min) / diag.iter().copied().fold(0.0, f64::max);
    let limit = lsq_ratio_limit(3);
    warnings.extend(Warning::below(WarningKind::IllConditioned, ratio, limit, || {
        format!(
            "rolling identify: the least-squares problem for a0, a1, a2 is ill-conditioned (min/max R_jj {ratio:.1e}, limit {limit:.1e}): the measured wave numbers hardly separate the coefficients, which may have fewer than 6 significant digits"
        )
    }));
    for (res, d) in residuals.iter().zip(data) {
        if res.f_fitted_hz == 0.0 {
            let n2 = (d.n as f64).powi(2);
            let w2 = (-at[0] * n2 * n2 + at[1] * n2 - at[2]) / (n2 + 1.0);
            warnings.push(
                Warning::new(
                    WarningKind::Residual,
                    format!(
                        "rolling identify n = {}: the fitted coefficients give omega^2 = {w2:.4e} rad^2/s^2 <= 0, no real frequency for the measured {} Hz (f_fitted_hz written as 0)",
                        d.n, d.f_hz
                    ),
                    w2,
                    0.0,
                )
                .at(Some(i64::from(d.n)), Some(0.0), Some(d.f_hz)),
            );
        }
    }
    Ok(Identified {
        warnings,
        a: at.map(|x| x * rho_r3),
        a_over_rho_r3: at,
        rho_r3,
        residuals,
        rms_hz,
        sensitivity,
    })
}

/// Parse the CSV of measured frequencies: a header line with the columns `n` and `f_hz` (any
/// order; other columns are ignored), then one row per mode.
pub fn parse_csv(text: &str, origin: &str) -> Result<Vec<Measured>, crate::input::InputError> {
    let bad = |msg: String| crate::input::InputError::Parse {
        origin: origin.to_string(),
        message: msg,
    };
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = rdr.headers().map_err(|e| bad(e.to_string()))?.clone();
    let col = |name: &str| {
        headers
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| bad(format!("missing column '{name}' (need columns n,f_hz)")))
    };
    let (cn, cf) = (col("n")?, col("f_hz")?);
    let mut out = Vec::new();
    for (k, rec) in rdr.records().enumerate() {
        let line = k + 2;
        let rec = rec.map_err(|e| bad(format!("line {line}: {e}")))?;
        let n: u32 = rec
            .get(cn)
            .and_then(|s| s.parse().ok())
            .filter(|&n: &u32| n <= 10_000)
            .ok_or_else(|| {
                bad(format!(
                    "line {line}: n = {:?} is not a whole number in [0, 10000]",
                    rec.get(cn).unwrap_or("")
                ))
            })?;
        let f: f64 = rec
            .get(cf)
            .and_then(|s| s.parse().ok())
            .filter(|f: &f64| f.is_finite() && *f > 0.0)
            .ok_or_else(|| {
                bad(format!(
                    "line {line}: f_hz = {:?} is not a positive number",
                    rec.get(cf).unwrap_or("")
                ))
            })?;
        out.push(Measured { n, f_hz: f });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rolling::{input_i, unloaded};

    fn synthetic(p: &crate::rolling::RollingParams, ns: &[u32]) -> Vec<Measured> {
        ns.iter()
            .map(|&n| Measured {
                n,
                f_hz: unloaded::roots(p, n, 0.0)[1] / (2.0 * PI),
            })
            .collect()
    }

    #[test]
    fn noise_free_frequencies_give_the_coefficients_back() {
        let p = input_i();
        let d = synthetic(&p, &[0, 1, 2, 3, 4, 5, 6]);
        let id = identify(&d, p.rho_r3()).unwrap();
        for (got, want) in id.a.iter().zip([p.a0, p.a1, p.a2]) {
            assert!((got - want).abs() < 1e-9 * want.abs(), "{got} vs {want}");
        }
        assert!(id.rms_hz < 1e-9);
        // Exactly determined case.
        let id3 = identify(&synthetic(&p, &[0, 2, 5]), p.rho_r3()).unwrap();
        assert!((id3.a[0] - p.a0).abs() < 1e-8 * p.a0.abs());
    }

    #[test]
    fn noisy_frequencies_stay_within_the_stated_bound() {
        let p = input_i();
        let eps = 1e-3;
        let mut d = synthetic(&p, &[0, 1, 2, 3, 4, 5, 6, 7, 8]);
        // Deterministic ±ε pattern (worst-ish signs).
        for (k, m) in d.iter_mut().enumerate() {
            let e = if k % 3 == 0 { eps } else { -eps * 0.7 };
            m.f_hz *= 1.0 + e;
        }
        let id = identify(&d, p.rho_r3()).unwrap();
        let m = p.rho_r3();
        for k in 0..3 {
            let want = [p.a0, p.a1, p.a2][k];
            let bound = (2.0 * eps + eps * eps) * id.sensitivity[k] * m;
            let err = (id.a[k] - want).abs();
            assert!(err <= bound * (1.0 + 1e-9), "a{k}: error {err} > bound {bound}");
            assert!(err > 0.0);
        }
        assert!(id.rms_hz > 0.0 && id.rms_hz < 0.2);
    }

    #[test]
    fn too_few_wave_numbers_and_bad_csv_are_errors() {
        let p = input_i();
        let d = synthetic(&p, &[2, 2, 3]);
        assert!(matches!(
            identify(&d, p.rho_r3()),
            Err(RollingError::TooFewFrequencies { distinct_n: 2 })
        ));
        let e = parse_csv("n,f_hz\n2,abc\n", "m.csv").unwrap_err().to_string();
        assert!(e.contains("m.csv") && e.contains("line 2") && e.contains("f_hz"), "{e}");
        let e = parse_csv("mode,f\n2,100\n", "m.csv").unwrap_err().to_string();
        assert!(e.contains("missing column 'n'"), "{e}");
        let ok = parse_csv("f_hz, n, note\n99.1, 0, x\n101.5,1,y\n", "m.csv").unwrap();
        assert_eq!(ok, vec![Measured { n: 0, f_hz: 99.1 }, Measured { n: 1, f_hz: 101.5 }]);
    }
}
