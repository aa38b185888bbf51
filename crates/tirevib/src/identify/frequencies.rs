//! Fits to measured natural frequencies: the ring (Tielking's K and H, Eq 26, through the
//! chosen tyre-file fields), the free-edge shell (labelled (n, m, parity) modes) and the
//! unloaded rolling tyre (a0, a1, a2; started from the linear solution of Remark 1).
//!
//! The residual of a measured frequency is relative, `(f_model − f_measured)/f_measured`, so
//! the standard errors are those of a relative frequency scatter equal to the fit's RMS. At a
//! speed Ω ≠ 0 (or when no direction is given) a measured frequency is compared with the
//! nearest model frequency of its label.

use super::csv::FrequencyPoint;
use super::fit::{fit, Fitted, FittedParam};
use super::params::FitParam;
use crate::input::{InputError, Num};
use crate::labels::{Direction, Frame, Parity};
use crate::numerics::lsq::LsqOptions;
use crate::ring::{self, RingModel};
use crate::tyre::Tyre;
use serde::Serialize;
use std::f64::consts::TAU;

/// One measured frequency against the start and the fitted model: a row of `residuals`.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct FrequencyResidual {
    /// Circumferential wave number.
    pub n: u32,
    /// Shell only: the axial index and parity of the mode (absent for ring and rolling).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub m: Option<i32>,
    /// Shell only: the parity of the mode, from `m`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub parity: Option<Parity>,
    /// Speed Ω \[rad/s\].
    pub speed_rad_s: f64,
    /// The measured frequency \[Hz\] (in the fit's frame).
    pub f_measured_hz: f64,
    /// The start tyre's model frequency nearest to it \[Hz\].
    pub f_start_hz: f64,
    /// The fitted tyre's model frequency nearest to it \[Hz\].
    pub f_fitted_hz: f64,
    /// f_measured − f_fitted \[Hz\].
    pub residual_hz: f64,
}

/// A quantity derived from the fitted fields (ring: K, H, E·h³, p0/a + k) with its standard
/// error by linear propagation of the covariance.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct Derived {
    /// The quantity (`K`, `H`, `E_h3`, `p0_over_a_plus_k`).
    pub name: String,
    /// Its SI unit (`1/s^2`, `N m`, `N/m^3`).
    pub unit: String,
    /// Its value at the fitted tyre (in `unit`).
    pub value: f64,
    /// One standard error (in `unit`).
    pub std_error: f64,
}

/// The result of a frequency fit.
#[derive(Debug, Clone)]
pub struct FrequencyFit {
    /// The fit: fitted tyre, parameters, covariance.
    pub fitted: Fitted,
    /// One row per measured frequency.
    pub residuals: Vec<FrequencyResidual>,
    /// Quantities derived from the fitted fields (ring only; empty otherwise).
    pub derived: Vec<Derived>,
    /// RMS of the relative frequency residuals at the start (dimensionless).
    pub start_rms_rel: f64,
    /// RMS of the relative frequency residuals at the solution (dimensionless).
    pub rms_rel: f64,
}

impl FrequencyFit {
    /// The fitted parameters (of [`Fitted::params`]).
    pub fn params(&self) -> &[FittedParam] {
        &self.fitted.params
    }
}

/// Which model a frequency fit uses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrequencyModel {
    /// Tielking's ring, inextensible or extensible; frequencies in the given frame.
    Ring {
        /// Which ring model (`Both` uses the inextensible one).
        model: RingModel,
        /// The frame of the measured frequencies.
        frame: Frame,
    },
    /// The free-edge shell; frequencies in the given frame.
    Shell {
        /// The frame of the measured frequencies.
        frame: Frame,
    },
    /// The unloaded rolling tyre (space-fixed frequencies).
    Rolling,
}

fn row_error(p: &FrequencyPoint, origin: &str, why: String) -> InputError {
    InputError::Parse {
        origin: origin.to_string(),
        message: format!("line {}: {why}", p.line),
    }
}

/// The model frequency \[Hz\] nearest to each measured one, or the first row without a partner.
pub fn predict(
    tyre: &Tyre,
    model: FrequencyModel,
    data: &[FrequencyPoint],
    origin: &str,
) -> Result<Vec<f64>, InputError> {
    let nearest = |cands: &[f64], p: &FrequencyPoint| -> Option<f64> {
        cands
            .iter()
            .copied()
            .filter(|f| f.is_finite())
            .min_by(|a, b| (a - p.f_hz).abs().total_cmp(&(b - p.f_hz).abs()))
    };
    match model {
        FrequencyModel::Ring { model, frame } => {
            let rp = *tyre.ring()?;
            data.iter()
                .map(|p| {
                    if p.n < 2 {
                        return Err(row_error(
                            p,
                            origin,
                            format!("n = {} : the ring model needs n >= 2", p.n),
                        ));
                    }
                    let modes: Vec<ring::RingMode> = match model {
                        RingModel::Extensible => ring::extensible_modes(&rp, p.n, p.speed_rad_s)
                            .map(|m| m.to_vec())
                            .map_err(|e| row_error(p, origin, e.to_string()))?,
                        _ => ring::inextensible_modes(&rp, p.n, p.speed_rad_s)
                            .map(|m| m.to_vec())
                            .map_err(|e| row_error(p, origin, e.to_string()))?,
                    };
                    let cands: Vec<f64> = modes
                        .iter()
                        .filter(|m| p.direction.is_none_or(|d| m.direction == d || p.speed_rad_s == 0.0))
                        .map(|m| match frame {
                            Frame::Rotating => m.f_rotating_hz,
                            Frame::Fixed => m.f_fixed_hz,
                        })
                        .collect();
                    nearest(&cands, p).ok_or_else(|| row_error(p, origin, "no ring mode of this direction".into()))
                })
                .collect()
        }
        FrequencyModel::Rolling => {
            let rp = *tyre.rolling()?;
            data.iter()
                .map(|p| {
                    let r = crate::rolling::unloaded::roots(&rp, p.n, p.speed_rad_s);
                    let cands: Vec<f64> = r.iter().filter(|w| **w != 0.0).map(|w| w.abs() / TAU).collect();
                    nearest(&cands, p).ok_or_else(|| row_error(p, origin, format!("n = {}: no unloaded mode", p.n)))
                })
                .collect()
        }
        FrequencyModel::Shell { frame } => {
            let sp = *tyre.shell()?;
            let mut speeds: Vec<f64> = data.iter().map(|p| p.speed_rad_s).collect();
            speeds.sort_by(f64::total_cmp);
            speeds.dedup();
            let mut out = vec![0.0; data.len()];
            for &speed in &speeds {
                let rows: Vec<usize> = (0..data.len()).filter(|&i| data[i].speed_rad_s == speed).collect();
                let mut ns: Vec<u32> = rows.iter().map(|&i| data[i].n).collect();
                ns.sort_unstable();
                ns.dedup();
                let fmax = rows.iter().map(|&i| data[i].f_hz).fold(0.0, f64::max) * 1.5 + 50.0;
                let modes = crate::shell::spectrum(&sp, &ns, speed, fmax).map_err(|e| InputError::Parse {
                    origin: origin.to_string(),
                    message: format!("shell spectrum at {} rad/s: {e}", Num(speed)),
                })?;
                for &i in &rows {
                    let p = &data[i];
                    let m = p.m.unwrap_or(0);
                    let cands: Vec<f64> = modes
                        .iter()
                        .filter(|s| {
                            s.n == p.n
                                && s.m == m
                                && s.parity == Parity::of_axial_index(m)
                                && (s.kind == crate::shell::Kind::InPlane) == p.in_plane
                                && p.direction
                                    .is_none_or(|d| s.direction == d || s.direction == Direction::Standing)
                        })
                        .map(|s| match frame {
                            Frame::Rotating => s.f_hz,
                            Frame::Fixed => s.f_fixed_hz,
                        })
                        .collect();
                    out[i] = nearest(&cands, p).ok_or_else(|| {
                        row_error(
                            p,
                            origin,
                            format!(
                                "no {} shell mode n = {}, m = {} ({}) below {} Hz for this tyre",
                                if p.in_plane { "in-plane" } else { "bending" },
                                p.n,
                                m,
                                Parity::of_axial_index(m),
                                Num(fmax.round())
                            ),
                        )
                    })?;
                }
            }
            Ok(out)
        }
    }
}

/// Fit `params` of `start` to the measured frequencies `data` with `model`.
pub fn fit_frequencies(
    start: &Tyre,
    params: &[FitParam],
    data: &[FrequencyPoint],
    model: FrequencyModel,
    origin: &str,
) -> Result<FrequencyFit, InputError> {
    if data.len() < params.len() {
        return Err(InputError::Parse {
            origin: origin.to_string(),
            message: format!(
                "{} measured frequencies cannot determine {} parameters",
                data.len(),
                params.len()
            ),
        });
    }
    let f_start = predict(start, model, data, origin)?;
    let residuals = |t: &Tyre| -> Option<Vec<f64>> {
        let f = predict(t, model, data, origin).ok()?;
        Some(f.iter().zip(data).map(|(fm, p)| (fm - p.f_hz) / p.f_hz).collect())
    };
    let fitted = fit(start, params, residuals, LsqOptions::default())?;
    let f_fit = predict(&fitted.tyre, model, data, origin)?;
    let shell = matches!(model, FrequencyModel::Shell { .. });
    let rows: Vec<FrequencyResidual> = data
        .iter()
        .enumerate()
        .map(|(i, p)| FrequencyResidual {
            n: p.n,
            m: if shell { p.m } else { None },
            parity: if shell { p.m.map(Parity::of_axial_index) } else { None },
            speed_rad_s: p.speed_rad_s,
            f_measured_hz: p.f_hz,
            f_start_hz: f_start[i],
            f_fitted_hz: f_fit[i],
            residual_hz: p.f_hz - f_fit[i],
        })
        .collect();
    let rel = |f: &[f64]| {
        (f.iter()
            .zip(data)
            .map(|(a, p)| ((a - p.f_hz) / p.f_hz).powi(2))
            .sum::<f64>()
            / data.len() as f64)
            .sqrt()
    };
    let derived = if let FrequencyModel::Ring { .. } = model {
        ring_derived(&fitted)?
    } else {
        Vec::new()
    };
    Ok(FrequencyFit {
        start_rms_rel: rel(&f_start),
        rms_rel: rel(&f_fit),
        fitted,
        residuals: rows,
        derived,
    })
}

/// K, H (Eq 26), E·h³ = 12 ρh a⁴ K and p0/a + k = ρh H of the fitted ring, with standard
/// errors propagated from the covariance of the fitted fields.
fn ring_derived(f: &Fitted) -> Result<Vec<Derived>, InputError> {
    type Q = (&'static str, &'static str, fn(&ring::RingParams) -> f64);
    let quantities: [Q; 4] = [
        ("K", "1/s^2", |p| p.bending_coefficient()),
        ("H", "1/s^2", |p| p.support_coefficient()),
        ("E_h3", "N m", |p| p.youngs_modulus * p.thickness.powi(3)),
        ("p0_over_a_plus_k", "N/m^3", |p| {
            p.pressure / p.radius + p.foundation_stiffness
        }),
    ];
    let names: Vec<&str> = f.params.iter().map(|p| p.name.as_str()).collect();
    let values: Vec<f64> = f.params.iter().map(|p| p.fitted).collect();
    let base = *f.tyre.ring()?;
    let mut out = Vec::new();
    for (name, unit, q) in quantities {
        let v0 = q(&base);
        let mut grad = vec![0.0; values.len()];
        for j in 0..values.len() {
            let h = 1e-6 * values[j].abs().max(1e-300);
            let mut v = values.clone();
            v[j] += h;
            let t = super::params::set(&f.tyre, &names, &v)?;
            grad[j] = (q(t.ring()?) - v0) / h;
        }
        let var: f64 = (0..values.len())
            .flat_map(|i| (0..values.len()).map(move |j| (i, j)))
            .map(|(i, j)| grad[i] * f.covariance[i][j] * grad[j])
            .sum();
        out.push(Derived {
            name: name.to_string(),
            unit: unit.to_string(),
            value: v0,
            std_error: var.max(0.0).sqrt(),
        });
    }
    Ok(out)
}

/// The default `--fit` list of each model.
pub fn default_fit(model: FrequencyModel) -> &'static str {
    match model {
        FrequencyModel::Ring { .. } => "ring.youngs_modulus,ring.foundation_stiffness",
        FrequencyModel::Shell { .. } => "shell.youngs_modulus",
        FrequencyModel::Rolling => "rolling.a0,rolling.a1,rolling.a2",
    }
}

/// Rolling: the start tyre with a0, a1, a2 from the linear least squares of Remark 1
/// ([`crate::rolling::identify`]) when every measured speed is zero, else `start` itself.
pub fn rolling_linear_start(start: &Tyre, data: &[FrequencyPoint]) -> Result<Tyre, crate::Error> {
    if data.iter().any(|p| p.speed_rad_s != 0.0) {
        return Ok(start.clone());
    }
    let rp = start.rolling()?;
    let meas: Vec<crate::rolling::identify::Measured> = data
        .iter()
        .map(|p| crate::rolling::identify::Measured { n: p.n, f_hz: p.f_hz })
        .collect();
    let id = crate::rolling::identify::identify(&meas, rp.rho_r3())?;
    Ok(super::params::set(
        start,
        &["rolling.a0", "rolling.a1", "rolling.a2"],
        &id.a,
    )?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::identify::params::{parse_list, set};

    fn points(rows: &[(u32, Option<i32>, f64)]) -> Vec<FrequencyPoint> {
        rows.iter()
            .enumerate()
            .map(|(i, &(n, m, f))| FrequencyPoint {
                line: i + 2,
                n,
                f_hz: f,
                speed_rad_s: 0.0,
                m,
                direction: None,
                in_plane: false,
            })
            .collect()
    }

    /// Ring: frequencies of a tyre with E and k changed by +15 % / −12 % are fitted back from
    /// the preset; K and H follow Eq 26.
    #[test]
    fn ring_recovers_e_and_k() {
        let start = crate::tyre::preset("ring-wrangler").unwrap().tyre;
        let r = start.ring().unwrap();
        let truth = set(
            &start,
            &["ring.youngs_modulus", "ring.foundation_stiffness"],
            &[r.youngs_modulus * 1.15, r.foundation_stiffness * 0.88],
        )
        .unwrap();
        let model = FrequencyModel::Ring {
            model: RingModel::Inextensible,
            frame: Frame::Rotating,
        };
        let mut data = points(&(2..=8).map(|n| (n, None, 1.0)).collect::<Vec<_>>());
        let f = predict(&truth, model, &data, "t").unwrap();
        for (p, f) in data.iter_mut().zip(f) {
            p.f_hz = f;
        }
        let params = parse_list(&start, default_fit(model)).unwrap();
        let fit = fit_frequencies(&start, &params, &data, model, "t").unwrap();
        let tr = truth.ring().unwrap();
        assert!((fit.params()[0].fitted / tr.youngs_modulus - 1.0).abs() < 1e-7);
        assert!((fit.params()[1].fitted / tr.foundation_stiffness - 1.0).abs() < 1e-7);
        assert!(fit.rms_rel < 1e-9 && fit.start_rms_rel > 1e-2);
        let k = &fit.derived[0];
        assert!((k.value / tr.bending_coefficient() - 1.0).abs() < 1e-7, "{k:?}");
        assert!((fit.derived[1].value / tr.support_coefficient() - 1.0).abs() < 1e-7);
        // Both pressure and foundation: only their combination p0/a + k is determined.
        let both = parse_list(&start, "ring.pressure,ring.foundation_stiffness").unwrap();
        let e = fit_frequencies(&start, &both, &data, model, "t")
            .unwrap_err()
            .to_string();
        assert!(e.contains("do not determine"), "{e}");
    }

    /// Shell: E of the example shell changed by 12 % is recovered from five labelled modes.
    #[test]
    fn shell_recovers_youngs_modulus() {
        let start = crate::tyre::preset("shell-example").unwrap().tyre;
        let e0 = start.shell().unwrap().youngs_modulus;
        let truth = set(&start, &["shell.youngs_modulus"], &[e0 * 1.12]).unwrap();
        let model = FrequencyModel::Shell { frame: Frame::Rotating };
        let mut data = points(&[
            (2, Some(-1), 500.0),
            (3, Some(0), 500.0),
            (5, Some(0), 500.0),
            (9, Some(0), 500.0),
            (4, Some(1), 500.0),
        ]);
        let f = predict(&truth, model, &data, "t").unwrap();
        for (p, f) in data.iter_mut().zip(f) {
            p.f_hz = f;
        }
        let params = parse_list(&start, "shell.youngs_modulus").unwrap();
        let fit = fit_frequencies(&start, &params, &data, model, "t").unwrap();
        assert!(
            (fit.params()[0].fitted / (e0 * 1.12) - 1.0).abs() < 1e-6,
            "{:?}",
            fit.params()
        );
        // A label the shell does not have is an error naming the line.
        let bad = points(&[(2, Some(40), 100.0)]);
        let e = predict(&start, model, &bad, "f.csv").unwrap_err().to_string();
        assert!(
            e.contains("f.csv") && e.contains("line 2") && e.contains("m = 40"),
            "{e}"
        );
    }

    /// Rolling: the linear start of Remark 1 is already the answer for exact data; the LM keeps
    /// it and gives standard errors of the scattered data.
    #[test]
    fn rolling_from_linear_start() {
        let start = crate::tyre::preset("input-i").unwrap().tyre;
        let rp = *start.rolling().unwrap();
        let truth = set(
            &start,
            &["rolling.a0", "rolling.a1", "rolling.a2"],
            &[rp.a0 * 1.2, rp.a1 * 0.85, rp.a2 * 1.1],
        )
        .unwrap();
        let model = FrequencyModel::Rolling;
        let mut data = points(&(0..=6).map(|n| (n, None, 1.0)).collect::<Vec<_>>());
        let f = predict(&truth, model, &data, "t").unwrap();
        for (p, f) in data.iter_mut().zip(f) {
            p.f_hz = f;
        }
        let lin = rolling_linear_start(&start, &data).unwrap();
        let params = parse_list(&lin, default_fit(model)).unwrap();
        let fit = fit_frequencies(&lin, &params, &data, model, "t").unwrap();
        let tr = truth.rolling().unwrap();
        for (p, t) in fit.params().iter().zip([tr.a0, tr.a1, tr.a2]) {
            assert!((p.fitted - t).abs() < 1e-6 * t.abs(), "{p:?} vs {t}");
        }
    }
}
