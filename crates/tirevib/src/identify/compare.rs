//! What `tirevib identify belt --report` shows, as plain data: the measured radial Fourier
//! components next to the start and the fitted model's, and measured mobilities at a few
//! angles next to both models. The report crate draws them; the numbers are the ones the fit
//! uses (the mirror + DFT of [`super::fourier::components`], the model of
//! [`super::belt::model_components`] and its θ synthesis).

use super::belt::{central_radial, model_components, model_mobilities, BeltData};
use super::fourier::{components, MeasuredSet};
use crate::numerics::C64;
use crate::tyre::Tyre;
use serde::Serialize;

/// Measured and model Fourier components of one radial/radial set: `x[n][k]` for
/// n = 0..=`nmax`, frequency k.
#[derive(Debug, Clone, PartialEq)]
pub struct ComponentComparison {
    /// The set (`radial force at l = 0 m, radial response at l = 0 m`).
    pub label: String,
    /// Frequencies \[Hz\].
    pub f_hz: Vec<f64>,
    /// Highest order shown: the smaller of the data's K (angles − 1) and the synthesis' N.
    pub nmax: u32,
    /// Measured ĝ(n) (the transform of the mobility, m/s/N).
    pub measured: Vec<Vec<C64>>,
    /// The start tyre's.
    pub start: Vec<Vec<C64>>,
    /// The fitted tyre's.
    pub fitted: Vec<Vec<C64>>,
}

/// One row of the components' data file.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ComponentRow {
    /// Circumferential order.
    pub n: u32,
    /// Frequency \[Hz\].
    pub f_hz: f64,
    /// Measured component, real and imaginary part.
    pub measured_re: f64,
    /// Measured, imaginary part.
    pub measured_im: f64,
    /// Start model, real part.
    pub start_re: f64,
    /// Start model, imaginary part.
    pub start_im: f64,
    /// Fitted model, real part.
    pub fitted_re: f64,
    /// Fitted model, imaginary part.
    pub fitted_im: f64,
}

impl ComponentComparison {
    /// The rows of the data file, n-major.
    pub fn rows(&self) -> Vec<ComponentRow> {
        let mut out = Vec::with_capacity(self.measured.len() * self.f_hz.len());
        for (n, ((m, s), f)) in self.measured.iter().zip(&self.start).zip(&self.fitted).enumerate() {
            for (k, &f_hz) in self.f_hz.iter().enumerate() {
                out.push(ComponentRow {
                    n: n as u32,
                    f_hz,
                    measured_re: m[k].re,
                    measured_im: m[k].im,
                    start_re: s[k].re,
                    start_im: s[k].im,
                    fitted_re: f[k].re,
                    fitted_im: f[k].im,
                });
            }
        }
        out
    }
}

/// Measured and model mobilities at one measured angle and position.
#[derive(Debug, Clone, PartialEq)]
pub struct MobilityComparison {
    /// The set.
    pub label: String,
    /// Response angle \[deg\].
    pub theta_deg: f64,
    /// Response position \[m\].
    pub l_m: f64,
    /// Frequencies \[Hz\].
    pub f_hz: Vec<f64>,
    /// Measured mobility \[m/s/N\].
    pub measured: Vec<C64>,
    /// The start tyre's.
    pub start: Vec<C64>,
    /// The fitted tyre's.
    pub fitted: Vec<C64>,
}

/// One row of the mobilities' data file.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct MobilityRow {
    /// Response angle \[deg\].
    pub theta_deg: f64,
    /// Response position \[m\].
    pub l_m: f64,
    /// Frequency \[Hz\].
    pub f_hz: f64,
    /// Measured mobility, real part \[m/s/N\].
    pub measured_re: f64,
    /// Measured, imaginary part.
    pub measured_im: f64,
    /// Start model, real part.
    pub start_re: f64,
    /// Start model, imaginary part.
    pub start_im: f64,
    /// Fitted model, real part.
    pub fitted_re: f64,
    /// Fitted model, imaginary part.
    pub fitted_im: f64,
}

/// The rows of the mobilities' data file, angle by angle.
pub fn mobility_rows(m: &[MobilityComparison]) -> Vec<MobilityRow> {
    m.iter()
        .flat_map(|c| {
            c.f_hz.iter().enumerate().map(move |(k, &f_hz)| MobilityRow {
                theta_deg: c.theta_deg,
                l_m: c.l_m,
                f_hz,
                measured_re: c.measured[k].re,
                measured_im: c.measured[k].im,
                start_re: c.start[k].re,
                start_im: c.start[k].im,
                fitted_re: c.fitted[k].re,
                fitted_im: c.fitted[k].im,
            })
        })
        .collect()
}

/// Everything the belt report draws besides the fit's own tables.
#[derive(Debug, Clone, PartialEq)]
pub struct BeltComparison {
    /// The components of the radial/radial set nearest the belt centre, or why there are none
    /// (no radial/radial data, or angles that are not uniform over 0…180°).
    pub components: Result<ComponentComparison, String>,
    /// Mobilities at up to four measured angles (those nearest 0°, 45°, 90°, 180°) of the same
    /// set (else of the first set).
    pub mobilities: Vec<MobilityComparison>,
}

/// The angles shown: the measured ones nearest 0°, 45°, 90° and 180°, each once, without
/// those where the set vanishes by symmetry.
fn shown_angles(s: &MeasuredSet) -> Vec<usize> {
    let structural = |t: f64| s.parity() < 0.0 && (t < 1e-9 || (t - 180.0).abs() < 1e-9);
    let mut out: Vec<usize> = Vec::new();
    for target in [0.0, 45.0, 90.0, 180.0] {
        let best = (0..s.theta_deg.len())
            .filter(|&j| !structural(s.theta_deg[j]))
            .min_by(|&a, &b| {
                (s.theta_deg[a] - target)
                    .abs()
                    .total_cmp(&(s.theta_deg[b] - target).abs())
            });
        if let Some(j) = best {
            if !out.contains(&j) {
                out.push(j);
            }
        }
    }
    out
}

/// The measured data against the `start` and `fitted` tyres (synthesis over n = −nmax..nmax).
pub fn compare(start: &Tyre, fitted: &Tyre, data: &BeltData, nmax: u32) -> Result<BeltComparison, crate::Error> {
    let centre = central_radial(data);
    let Some(set) = data.sets.get(centre.unwrap_or(0)) else {
        return Ok(BeltComparison {
            components: Err("no measured values".into()),
            mobilities: Vec::new(),
        });
    };
    let one = std::slice::from_ref(set);
    let components = match centre {
        None => Err("no radial force with radial response in the data".to_string()),
        Some(_) => match components(set, &data.origin) {
            Err(e) => Err(e.to_string()),
            Ok(meas) => {
                let n = nmax.min(meas.len() as u32 - 1);
                let model = |t: &Tyre| -> Result<Vec<Vec<C64>>, crate::Error> {
                    Ok(model_components(t, one, n)?.swap_remove(0))
                };
                Ok(ComponentComparison {
                    label: set.label(),
                    f_hz: set.f_hz.clone(),
                    nmax: n,
                    measured: meas[..=n as usize].to_vec(),
                    start: model(start)?,
                    fitted: model(fitted)?,
                })
            }
        },
    };
    let (ys, yf) = (
        model_mobilities(start, one, nmax)?.swap_remove(0),
        model_mobilities(fitted, one, nmax)?.swap_remove(0),
    );
    let mobilities = shown_angles(set)
        .into_iter()
        .map(|j| MobilityComparison {
            label: set.label(),
            theta_deg: set.theta_deg[j],
            l_m: set.l_m,
            f_hz: set.f_hz.clone(),
            measured: set.y[j].clone(),
            start: ys[j].clone(),
            fitted: yf[j].clone(),
        })
        .collect();
    Ok(BeltComparison { components, mobilities })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::identify::synthetic::{synthetic_mobilities, MeasurementGrid};

    #[test]
    fn the_comparison_holds_the_numbers_the_fit_uses() {
        let start = crate::tyre::preset("wrangler-fig13").unwrap().tyre;
        let truth = crate::identify::params::set(&start, &["belt.a22"], &[23e6]).unwrap();
        let theta: Vec<f64> = (0..=12).map(|j| 15.0 * j as f64).collect();
        let f: Vec<f64> = (1..=20).map(|k| 20.0 * k as f64).collect();
        let pts = synthetic_mobilities(&truth, &MeasurementGrid::radial(&[0.05, 0.0], &theta, &f, 10), 0.0, 1).unwrap();
        let data = BeltData::new(&pts, "m.csv", &start).unwrap();
        let c = compare(&start, &truth, &data, 10).unwrap();
        let comp = c.components.as_ref().unwrap();
        // The central set (l = 0), orders up to min(K = 12, N = 10).
        assert!(comp.label.contains("response at l = 0 m"), "{}", comp.label);
        assert_eq!((comp.nmax, comp.measured.len(), comp.start.len()), (10, 11, 11));
        // The fitted model is the truth: its components equal the measured DFT (no aliasing
        // for N = 10 < K).
        for n in 0..=10 {
            for k in 0..f.len() {
                let (m, t) = (comp.measured[n][k], comp.fitted[n][k]);
                assert!((m - t).norm() <= 1e-9 * m.norm().max(1e-12), "n {n} k {k}: {m} {t}");
            }
        }
        assert_eq!(comp.rows().len(), 11 * 20);
        let angles: Vec<f64> = c.mobilities.iter().map(|m| m.theta_deg).collect();
        assert_eq!(angles, vec![0.0, 45.0, 90.0, 180.0]);
        for m in &c.mobilities {
            assert!(m
                .measured
                .iter()
                .zip(&m.fitted)
                .all(|(a, b)| (a - b).norm() <= 1e-12 * a.norm()));
            assert_ne!(m.measured, m.start);
        }
        assert_eq!(mobility_rows(&c.mobilities).len(), 4 * 20);
        // Angles that are not uniform: no components, the reason instead; mobilities remain.
        let mut pts = pts;
        pts.retain(|p| p.theta_deg != 30.0);
        let data = BeltData::new(&pts, "m.csv", &start).unwrap();
        let c = compare(&start, &truth, &data, 10).unwrap();
        assert!(c.components.unwrap_err().contains("not uniform"));
        assert_eq!(c.mobilities.len(), 4);
    }
}
