//! Resonance peaks of a transfer function |Y(f)|: location (refined by golden-section search),
//! height, and the half-power points where |Y| = peak/√2 (Brent), giving the loss factor
//! η ≈ Δf/f0 of Section 4.2.2.

use crate::numerics::bracket::{brent_status, BrentOptions};
use crate::numerics::diagnostics::{Refinement, TARGET_ACCURACY};
use serde::Serialize;

/// One resonance peak.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// Frequency of the maximum of |Y| \[Hz\].
    pub f_hz: f64,
    /// |Y| at the maximum (m/s/N for a mobility).
    pub height: f64,
    /// Lower half-power frequency \[Hz\], if |Y| falls below peak/√2 before the next minimum.
    pub f_lower_hz: Option<f64>,
    /// Upper half-power frequency \[Hz\], likewise.
    pub f_upper_hz: Option<f64>,
    /// f_upper − f_lower \[Hz\].
    pub bandwidth_hz: Option<f64>,
    /// Δf / f0.
    pub loss_factor: Option<f64>,
}

/// Relative width of the bracket at which the golden-section refinement of a peak stops.
pub const GOLDEN_REL_TOL: f64 = 1e-10;

/// How the search for the peaks may run: the iteration budget of the golden-section
/// refinement of each maximum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeakOptions {
    /// Golden-section steps per peak. The bracket of a grid maximum, two grid steps wide,
    /// shrinks by 0.618 per step to [`GOLDEN_REL_TOL`] of its frequency in at most 50 steps
    /// (the bracket is at most its upper end wide), so the default 100 is never reached by a
    /// working search.
    pub max_iter: usize,
}

impl Default for PeakOptions {
    fn default() -> Self {
        Self { max_iter: 100 }
    }
}

/// How the refinement of one peak ended (the raw measures of its warnings,
/// `belt::peaks_checked`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeakHealth {
    /// [`Refinement::IterationLimit`] when the golden-section budget ran out before the
    /// bracket shrank to [`GOLDEN_REL_TOL`] (the peak is then the best point of a wider
    /// bracket); [`Refinement::BracketLost`] when the refined maximum is more than
    /// [`TARGET_ACCURACY`] below the grid sample it started from (|Y| is not unimodal between
    /// the neighbouring grid points: two maxima within two grid steps, and the one reported
    /// may not be the highest).
    pub refinement: Refinement,
    /// The final relative width (b − a)/b of the golden-section bracket.
    pub bracket_width: f64,
    /// (sample − refined)/sample: how far the refined height fell below the grid maximum (≤ 0
    /// when the refinement worked).
    pub shortfall: f64,
    /// The half-power points whose Brent refinement ran out of iterations (left out of the
    /// row as before: `f_lower_hz`/`f_upper_hz` null).
    pub half_power_not_converged: usize,
}

/// The maximum of `g` on \[a, b\] by golden-section search, at most `max_iter` steps: (x,
/// g(x), whether the bracket shrank to [`GOLDEN_REL_TOL`], its final relative width).
fn golden_max<F: FnMut(f64) -> f64>(mut g: F, mut a: f64, mut b: f64, max_iter: usize) -> (f64, f64, bool, f64) {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let (mut gc, mut gd) = (g(c), g(d));
    let done = |a: f64, b: f64| (b - a) <= GOLDEN_REL_TOL * b.abs().max(1e-300);
    let mut steps = 0;
    while !done(a, b) && steps < max_iter {
        steps += 1;
        if gc > gd {
            b = d;
            d = c;
            gd = gc;
            c = b - r * (b - a);
            gc = g(c);
        } else {
            a = c;
            c = d;
            gc = gd;
            d = a + r * (b - a);
            gd = g(d);
        }
    }
    let width = (b - a) / b.abs().max(1e-300);
    if gc > gd {
        (c, gc, done(a, b), width)
    } else {
        (d, gd, done(a, b), width)
    }
}

/// Peaks of `mag(f)` (a modulus, ≥ 0) sampled on the increasing grid `f`; `vals` are the
/// samples. Interior grid maxima are refined on the continuous function.
pub fn find_peaks<F: FnMut(f64) -> f64>(mag: F, f: &[f64], vals: &[f64]) -> Vec<Peak> {
    find_peaks_checked(mag, f, vals, PeakOptions::default())
        .into_iter()
        .map(|(p, _)| p)
        .collect()
}

/// [`find_peaks`] with the options, and how each peak's refinement ended.
pub fn find_peaks_checked<F: FnMut(f64) -> f64>(
    mut mag: F,
    f: &[f64],
    vals: &[f64],
    options: PeakOptions,
) -> Vec<(Peak, PeakHealth)> {
    let mut out = Vec::new();
    let opts = BrentOptions {
        rel_tol: 1e-10,
        ..BrentOptions::default()
    };
    // A half-power point: its Brent zero (as before the diagnostics), or none when the
    // refinement ran out of iterations, counted.
    let half_power = |mag: &mut F, a: f64, b: f64, level: f64, nc: &mut usize| {
        let fa = mag(a) - level;
        let fb = mag(b) - level;
        match brent_status(|x| mag(x) - level, a, b, fa, fb, opts) {
            Ok(z) if z.refinement != Refinement::IterationLimit => Some(z.x),
            Ok(_) => {
                *nc += 1;
                None
            }
            Err(_) => None,
        }
    };
    for i in 1..f.len().saturating_sub(1) {
        if !(vals[i] > vals[i - 1] && vals[i] >= vals[i + 1]) {
            continue;
        }
        let (f0, h, shrank, width) = golden_max(&mut mag, f[i - 1], f[i + 1], options.max_iter);
        let level = h / 2f64.sqrt();
        let mut not_converged = 0usize;
        // Walk outwards on the grid to the first sample below the half-power level; stop at a
        // local minimum (overlapping peaks: no half-power point).
        let mut lower = None;
        let mut j = i;
        while j > 0 {
            if vals[j - 1] < level {
                lower = half_power(&mut mag, f[j - 1], f[j].min(f0), level, &mut not_converged);
                break;
            }
            if vals[j - 1] > vals[j] {
                break;
            }
            j -= 1;
        }
        let mut upper = None;
        let mut j = i;
        while j + 1 < f.len() {
            if vals[j + 1] < level {
                upper = half_power(&mut mag, f[j].max(f0), f[j + 1], level, &mut not_converged);
                break;
            }
            if vals[j + 1] > vals[j] {
                break;
            }
            j += 1;
        }
        let bw = lower.zip(upper).map(|(a, b)| b - a);
        let shortfall = (vals[i] - h) / vals[i];
        let refinement = if !shrank {
            Refinement::IterationLimit
        } else if shortfall.is_nan() || shortfall > TARGET_ACCURACY {
            Refinement::BracketLost
        } else {
            Refinement::Converged
        };
        out.push((
            Peak {
                f_hz: f0,
                height: h,
                f_lower_hz: lower,
                f_upper_hz: upper,
                bandwidth_hz: bw,
                loss_factor: bw.map(|b| b / f0),
            },
            PeakHealth {
                refinement,
                bracket_width: width,
                shortfall,
                half_power_not_converged: not_converged,
            },
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn oscillator_peak_and_loss_factor() {
        // Mobility of m ẍ + k(1 + iη) x = F: |Y| peaks at ω0 and Δf/f0 → η for small η.
        let (k, eta) = ((TAU * 80.0f64).powi(2), 0.04);
        let mag = |f: f64| {
            let w = TAU * f;
            (w / num_complex::Complex64::new(k - w * w, k * eta).norm()).abs()
        };
        let f: Vec<f64> = (1..=200).map(|i| i as f64).collect();
        let v: Vec<f64> = f.iter().map(|&x| mag(x)).collect();
        let p = find_peaks(mag, &f, &v);
        assert_eq!(p.len(), 1);
        assert!((p[0].f_hz - 80.0).abs() < 0.05, "{:?}", p[0]);
        assert!((p[0].loss_factor.unwrap() - eta).abs() < 2e-3, "{:?}", p[0]);
    }
}
