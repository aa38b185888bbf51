//! Resonance peaks of a transfer function |Y(f)|: location (refined by golden-section search),
//! height, and the half-power points where |Y| = peak/√2 (Brent), giving the loss factor
//! η ≈ Δf/f0 of Section 4.2.2.

use crate::numerics::bracket::{brent, BrentOptions};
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

fn golden_max<F: FnMut(f64) -> f64>(mut g: F, mut a: f64, mut b: f64) -> (f64, f64) {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let (mut gc, mut gd) = (g(c), g(d));
    while (b - a) > 1e-10 * b.abs().max(1e-300) {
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
    if gc > gd {
        (c, gc)
    } else {
        (d, gd)
    }
}

/// Peaks of `mag(f)` (a modulus, ≥ 0) sampled on the increasing grid `f`; `vals` are the
/// samples. Interior grid maxima are refined on the continuous function.
pub fn find_peaks<F: FnMut(f64) -> f64>(mut mag: F, f: &[f64], vals: &[f64]) -> Vec<Peak> {
    let mut out = Vec::new();
    let opts = BrentOptions {
        rel_tol: 1e-10,
        ..BrentOptions::default()
    };
    for i in 1..f.len().saturating_sub(1) {
        if !(vals[i] > vals[i - 1] && vals[i] >= vals[i + 1]) {
            continue;
        }
        let (f0, h) = golden_max(&mut mag, f[i - 1], f[i + 1]);
        let level = h / 2f64.sqrt();
        // Walk outwards on the grid to the first sample below the half-power level; stop at a
        // local minimum (overlapping peaks: no half-power point).
        let mut lower = None;
        let mut j = i;
        while j > 0 {
            if vals[j - 1] < level {
                lower = brent(|x| mag(x) - level, f[j - 1], f[j].min(f0), opts)
                    .ok()
                    .map(|z| z.x);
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
                upper = brent(|x| mag(x) - level, f[j].max(f0), f[j + 1], opts)
                    .ok()
                    .map(|z| z.x);
                break;
            }
            if vals[j + 1] > vals[j] {
                break;
            }
            j += 1;
        }
        let bw = lower.zip(upper).map(|(a, b)| b - a);
        out.push(Peak {
            f_hz: f0,
            height: h,
            f_lower_hz: lower,
            f_upper_hz: upper,
            bandwidth_hz: bw,
            loss_factor: bw.map(|b| b / f0),
        });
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
