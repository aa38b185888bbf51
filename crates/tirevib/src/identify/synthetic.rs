//! Synthetic measurements: the mobilities a tyre's model predicts on a measurement grid
//! (angles × axial positions × frequencies, one force), with optional relative complex noise,
//! as the measured points that [`super::belt::BeltData::new`] takes — what the synthetic
//! recovery tests, the paper-size example and anyone trying the fit without a rig need.
//!
//! The noise is multiplicative, `Y (1 + e)`, with e complex: a Gaussian magnitude of standard
//! deviation `noise` (Box–Muller) and a uniform phase, drawn from a fixed-seed 64-bit linear
//! congruential generator (Knuth's MMIX constants), so the same seed gives the same data on
//! every machine. E|e|² = noise², hence the RMS of ln(Y_model/Y_measured) of a perfect fit is
//! ≈ `noise`.

use super::belt::model_mobilities;
use super::csv::MobilityPoint;
use super::fourier::MeasuredSet;
use crate::belt::Component;
use crate::input::validate::{closed_interval, count_in_range, each_in_range, positive};
use crate::input::InputError;
use crate::numerics::C64;
use crate::tyre::Tyre;
use std::f64::consts::TAU;

/// The grid of a synthetic measurement: one force, one response direction, every response
/// position at every angle and frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasurementGrid {
    /// Direction of the force (at θ = 0).
    pub force: Component,
    /// Axial force position \[m\].
    pub force_l_m: f64,
    /// Direction of the response.
    pub response: Component,
    /// Axial response positions \[m\].
    pub positions_m: Vec<f64>,
    /// Response angles \[deg\] in [0, 360].
    pub theta_deg: Vec<f64>,
    /// Frequencies \[Hz\], > 0.
    pub f_hz: Vec<f64>,
    /// Highest wave number of the model's synthesis in θ (n = −nmax..nmax), 1..=200.
    pub nmax: u32,
}

impl MeasurementGrid {
    /// A radial force at θ = 0, l = 0 with radial responses (the paper's Section 3 test).
    pub fn radial(positions_m: &[f64], theta_deg: &[f64], f_hz: &[f64], nmax: u32) -> Self {
        MeasurementGrid {
            force: Component::Radial,
            force_l_m: 0.0,
            response: Component::Radial,
            positions_m: positions_m.to_vec(),
            theta_deg: theta_deg.to_vec(),
            f_hz: f_hz.to_vec(),
            nmax,
        }
    }
}

/// The deterministic generator of the noise (64-bit LCG, uniform in [0, 1)).
struct Lcg(u64);

impl Lcg {
    fn uniform(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// e = g·noise·e^{iφ}: g standard normal (Box–Muller), φ uniform.
    fn complex(&mut self, noise: f64) -> C64 {
        let (u1, u2) = (self.uniform().max(1e-300), self.uniform());
        let g = (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos();
        C64::from_polar(noise * g, TAU * self.uniform())
    }
}

/// The model mobilities of `tyre` on `grid` as measured points (position-major, then angle,
/// then frequency; `line` numbers from 2 as in a CSV with a header), each multiplied by
/// (1 + e) with relative complex noise of size `noise` (0 = exact; at most 1) from `seed`.
/// Errors name the grid field and its allowed range.
pub fn synthetic_mobilities(
    tyre: &Tyre,
    grid: &MeasurementGrid,
    noise: f64,
    seed: u64,
) -> Result<Vec<MobilityPoint>, crate::Error> {
    closed_interval("noise", noise, 0.0, 1.0, "")?;
    for (field, len) in [
        ("positions_m", grid.positions_m.len()),
        ("theta_deg", grid.theta_deg.len()),
        ("f_hz", grid.f_hz.len()),
    ] {
        if len == 0 {
            return Err(InputError::bad_option(field, "[]", "needs at least one value").into());
        }
    }
    let half = 0.5 * tyre.belt()?.0.width;
    each_in_range("positions_m", &grid.positions_m, -half, half, "m")?;
    closed_interval("force_l_m", grid.force_l_m, -half, half, "m")?;
    each_in_range("theta_deg", &grid.theta_deg, 0.0, 360.0, "deg")?;
    for &f in &grid.f_hz {
        positive("f_hz", f, "Hz")?;
    }
    count_in_range("nmax", grid.nmax as usize, 1, 200)?;
    let sets: Vec<MeasuredSet> = grid
        .positions_m
        .iter()
        .map(|&l| MeasuredSet {
            force: grid.force,
            force_l_m: grid.force_l_m,
            response: grid.response,
            l_m: l,
            theta_deg: grid.theta_deg.clone(),
            f_hz: grid.f_hz.clone(),
            y: Vec::new(),
        })
        .collect();
    let y = model_mobilities(tyre, &sets, grid.nmax)?;
    let mut rng = Lcg(seed);
    let mut out = Vec::with_capacity(sets.len() * grid.theta_deg.len() * grid.f_hz.len());
    for (s, ys) in sets.iter().zip(&y) {
        for (j, &theta_deg) in s.theta_deg.iter().enumerate() {
            for (k, &f_hz) in s.f_hz.iter().enumerate() {
                let e = if noise > 0.0 {
                    rng.complex(noise)
                } else {
                    C64::new(0.0, 0.0)
                };
                out.push(MobilityPoint {
                    line: out.len() + 2,
                    f_hz,
                    theta_deg,
                    l_m: s.l_m,
                    force: grid.force,
                    force_l_m: grid.force_l_m,
                    response: grid.response,
                    y: ys[j][k] * (1.0 + e),
                });
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tyre() -> Tyre {
        crate::tyre::preset("wrangler-fig13").unwrap().tyre
    }

    #[test]
    fn exact_points_are_the_model_and_noise_has_its_size() {
        let t = tyre();
        let theta: Vec<f64> = (0..=6).map(|j| 30.0 * j as f64).collect();
        let f: Vec<f64> = (1..=40).map(|k| 10.0 * k as f64).collect();
        let g = MeasurementGrid::radial(&[0.0, 0.05], &theta, &f, 12);
        let exact = synthetic_mobilities(&t, &g, 0.0, 1).unwrap();
        assert_eq!(exact.len(), 2 * 7 * 40);
        assert_eq!(
            (exact[0].line, exact[0].l_m, exact[0].theta_deg, exact[0].f_hz),
            (2, 0.0, 0.0, 10.0)
        );
        let p = &exact[7 * 40 + 3 * 40 + 5];
        assert_eq!((p.l_m, p.theta_deg, p.f_hz), (0.05, 90.0, 60.0));
        let s = MeasuredSet {
            force: Component::Radial,
            force_l_m: 0.0,
            response: Component::Radial,
            l_m: 0.05,
            theta_deg: vec![90.0],
            f_hz: vec![60.0],
            y: Vec::new(),
        };
        assert_eq!(model_mobilities(&t, &[s], 12).unwrap()[0][0][0], p.y);
        let noisy = synthetic_mobilities(&t, &g, 0.02, 7).unwrap();
        assert_eq!(noisy, synthetic_mobilities(&t, &g, 0.02, 7).unwrap());
        assert_ne!(noisy, synthetic_mobilities(&t, &g, 0.02, 8).unwrap());
        let ms: f64 = noisy
            .iter()
            .zip(&exact)
            .map(|(a, b)| (a.y / b.y - 1.0).norm_sqr())
            .sum::<f64>()
            / exact.len() as f64;
        assert!((ms.sqrt() / 0.02 - 1.0).abs() < 0.1, "{}", ms.sqrt());
    }

    #[test]
    fn bad_grids_name_the_field() {
        let t = tyre();
        let g = MeasurementGrid::radial(&[0.0], &[0.0, 90.0], &[10.0], 12);
        let e = synthetic_mobilities(&t, &g, -0.1, 1).unwrap_err().to_string();
        assert!(e.contains("noise = -0.1"), "{e}");
        let e = synthetic_mobilities(
            &t,
            &MeasurementGrid {
                positions_m: vec![0.5],
                ..g.clone()
            },
            0.0,
            1,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("positions_m") && e.contains("0.5"), "{e}");
        let e = synthetic_mobilities(
            &t,
            &MeasurementGrid {
                f_hz: vec![],
                ..g.clone()
            },
            0.0,
            1,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("f_hz"), "{e}");
        let e = synthetic_mobilities(&t, &MeasurementGrid { nmax: 0, ..g }, 0.0, 1)
            .unwrap_err()
            .to_string();
        assert!(e.contains("nmax"), "{e}");
    }
}
