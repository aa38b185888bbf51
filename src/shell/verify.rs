//! Run-time verification of the exact spectrum against the independent Rayleigh–Ritz solver
//! ([`super::ritz`]): the two lists of real natural frequencies must match one to one.

use super::ritz::{self, RitzOptions};
use super::{Direction, Parity, ShellError, ShellMode, ShellParams};
use serde::Serialize;
use std::f64::consts::PI;

/// Relative agreement required (of max(|ω|, 2π rad/s)).
pub const VERIFY_TOL: f64 = 1e-5;

/// Outcome of a verification.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Verification {
    /// Modes compared (signed ω; a standing mode counts for ±ω).
    pub compared: usize,
    /// Largest relative difference found.
    pub max_rel_diff: f64,
    /// Ritz eigenvalues with a non-zero imaginary part (complex, not natural frequencies).
    pub complex_ritz: usize,
    /// Mismatches as text ("n=3 symmetric: exact [..] ritz [..]"); empty when verified.
    pub mismatches: Vec<String>,
}

/// Compare `modes` (the exact spectrum at `speed` for the wave numbers `ns`) with Ritz.
pub fn verify(
    p: &ShellParams,
    modes: &[ShellMode],
    ns: &[u32],
    speed: f64,
    fmax_hz: f64,
) -> Result<Verification, ShellError> {
    let wmax = 2.0 * PI * fmax_hz;
    let inside = |w: &f64| w.abs() < wmax * (1.0 - 1e-6);
    let mut out = Verification {
        compared: 0,
        max_rel_diff: 0.0,
        complex_ritz: 0,
        mismatches: Vec::new(),
    };
    for &n in ns {
        let r = ritz::spectrum(p, n, speed, fmax_hz, &RitzOptions::default())
            .map_err(|e| ShellError::Verify { message: e.to_string() })?;
        for parity in [Parity::Symmetric, Parity::Antisymmetric] {
            let sym = parity == Parity::Symmetric;
            let mut rw: Vec<f64> = Vec::new();
            for m in r.iter().filter(|m| m.symmetric == sym) {
                if m.omega_im_rad_s.abs() > 1e-6 * m.omega_rad_s.abs().max(1.0) {
                    out.complex_ritz += 1;
                } else if inside(&m.omega_rad_s) {
                    rw.push(m.omega_rad_s);
                }
            }
            let mut ew: Vec<f64> = Vec::new();
            for m in modes
                .iter()
                .filter(|m| m.n == n && m.parity == parity && m.speed_rad_s == speed)
            {
                ew.push(m.omega_rad_s);
                if m.direction == Direction::Standing && m.omega_rad_s != 0.0 {
                    ew.push(-m.omega_rad_s);
                }
            }
            ew.retain(inside);
            rw.sort_by(f64::total_cmp);
            ew.sort_by(f64::total_cmp);
            let ok = ew.len() == rw.len()
                && ew.iter().zip(&rw).all(|(a, b)| {
                    let d = (a - b).abs() / a.abs().max(2.0 * PI);
                    out.max_rel_diff = out.max_rel_diff.max(d);
                    d <= VERIFY_TOL
                });
            if ok {
                out.compared += ew.len();
            } else {
                let hz = |v: &[f64]| {
                    v.iter()
                        .map(|w| format!("{:.4}", w / (2.0 * PI)))
                        .collect::<Vec<_>>()
                        .join(" ")
                };
                out.mismatches.push(format!(
                    "n={n} {parity} at {speed} rad/s: exact [{}] Hz, ritz [{}] Hz (signed)",
                    hz(&ew),
                    hz(&rw)
                ));
            }
        }
    }
    Ok(out)
}
