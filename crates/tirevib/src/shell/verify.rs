//! Run-time verification of the exact spectrum against the independent Rayleigh–Ritz solver
//! ([`super::ritz`]), with recovery of missed modes.
//!
//! For each (n, parity) the real Ritz eigenvalues are matched to the exact natural frequencies.
//! A Ritz eigenvalue without an exact partner is used as a bracket: the exact characteristic
//! function is scanned on a grid 64 times finer than the spectrum's, two scan cells either
//! side of it, and a zero found there within [`VERIFY_TOL`] is added to the spectrum as a
//! recovered mode. Afterwards the two lists must match one to one.
//!
//! Complex Ritz eigenvalues (the paper form with N_x,i ≠ 0 is not self-adjoint) seed the
//! secant method on the exact characteristic function in complex ω, which gives the complex
//! eigenvalues exactly ([`ComplexMode`]).

use super::coeffs::Coeffs;
use super::ritz::{self, RitzOptions};
use super::spectrum::{complex_zero_near, label_and_sort, mode_at, zeros_near};
use super::{Direction, Parity, ShellError, ShellMode, ShellParams};
use crate::numerics::C64;
use serde::Serialize;
use std::f64::consts::PI;

/// Relative agreement required (of max(|ω|, 2π rad/s)).
pub const VERIFY_TOL: f64 = 1e-5;

/// Half-width of the recovery search around a Ritz eigenvalue, in cells of the spectrum's
/// scan grid.
const RECOVERY_CELLS: f64 = 2.0;

/// A mode the scan missed and the Ritz bracket recovered.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Recovered {
    /// Circumferential wave number n.
    pub n: u32,
    /// Symmetric or antisymmetric about the mid-plane.
    pub parity: Parity,
    /// Signed co-rotating ω of the exact zero \[rad/s\].
    pub omega_rad_s: f64,
    /// Rotating-frame frequency of the exact zero \[Hz\].
    pub f_hz: f64,
    /// The Ritz eigenvalue that bracketed it [Hz, signed like ω].
    pub ritz_hz: f64,
}

/// A complex eigenvalue ω = ω_r ± iω_i (a conjugate pair) of the non-self-adjoint paper
/// form (N_x,i ≠ 0 with `edge_conditions = "paper"`): a zero of the exact characteristic
/// function, found from the Ritz estimate. With the e^{+iωt} convention the member with
/// Im ω < 0 grows as e^{ω_i t}: the paper's edge conditions predict flutter there (or
/// divergence, a static instability, when ω_r = 0 — seen at rest).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ComplexMode {
    /// Circumferential wave number n.
    pub n: u32,
    /// Symmetric or antisymmetric about the mid-plane.
    pub parity: Parity,
    /// Real part ω_r of the exact zero \[rad/s\] (signed like a real ω).
    pub omega_rad_s: f64,
    /// |Im ω| of the exact zero [rad/s]: the growth rate of the unstable member.
    pub omega_im_rad_s: f64,
    /// |ω_r|/2π \[Hz\].
    pub f_hz: f64,
    /// The Ritz eigenvalue that seeded it (real part, |imaginary part|) \[rad/s\].
    pub ritz_omega_rad_s: f64,
    /// |Imaginary part| of the seed \[rad/s\].
    pub ritz_omega_im_rad_s: f64,
}

/// Outcome of a verification.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Verification {
    /// Modes compared (signed ω; a standing mode counts for ±ω).
    pub compared: usize,
    /// Largest relative difference found.
    pub max_rel_diff: f64,
    /// Ritz eigenvalues with a non-zero imaginary part (complex, not natural frequencies).
    pub complex_ritz: usize,
    /// The complex eigenvalues refined on the exact characteristic function, one per conjugate
    /// pair (Ritz eigenvalues whose refinement did not converge are listed in `mismatches`).
    pub complex_modes: Vec<ComplexMode>,
    /// Modes added to the spectrum from Ritz brackets (empty when the scan missed none).
    pub recovered: Vec<Recovered>,
    /// Mismatches as text ("n=3 symmetric: exact \[..\] ritz \[..\]"); empty when verified.
    pub mismatches: Vec<String>,
}

/// Compare `modes` (the exact spectrum at the one speed `speed` for the wave numbers `ns`, as
/// returned by [`super::spectrum`]) with Ritz, add the modes recovered from Ritz brackets to `modes`
/// (relabelled and re-sorted), and report what still differs.
pub fn verify(
    p: &ShellParams,
    modes: &mut Vec<ShellMode>,
    ns: &[u32],
    speed: f64,
    fmax_hz: f64,
) -> Result<Verification, ShellError> {
    if let Some(m) = modes.iter().find(|m| m.speed_rad_s != speed) {
        return Err(ShellError::Verify {
            message: format!(
                "the modes to verify must all be at {speed} rad/s (found one at {} rad/s)",
                m.speed_rad_s
            ),
        });
    }
    let c = Coeffs::new(p, speed);
    let wmax = 2.0 * PI * fmax_hz;
    let inside = |w: &f64| w.abs() < wmax * (1.0 - 1e-6);
    let rel = |a: f64, b: f64| (a - b).abs() / a.abs().max(2.0 * PI);
    let mut out = Verification {
        compared: 0,
        max_rel_diff: 0.0,
        complex_ritz: 0,
        complex_modes: Vec::new(),
        recovered: Vec::new(),
        mismatches: Vec::new(),
    };
    for &n in ns {
        let r = ritz::spectrum(p, n, speed, fmax_hz, &RitzOptions::default())
            .map_err(|e| ShellError::Verify { message: e.to_string() })?;
        for parity in [Parity::Symmetric, Parity::Antisymmetric] {
            let mut rw: Vec<f64> = Vec::new();
            for m in r.iter().filter(|m| m.parity == parity) {
                if m.omega_im_rad_s.abs() > 1e-6 * m.omega_rad_s.abs().max(1.0) {
                    out.complex_ritz += 1;
                    // One refinement per conjugate pair (and per ±ω_r of an even problem).
                    let seen = |cm: &ComplexMode| {
                        cm.n == n
                            && cm.parity == parity
                            && rel(cm.ritz_omega_rad_s.abs(), m.omega_rad_s.abs()) <= 1e-9
                            && rel(cm.ritz_omega_im_rad_s, m.omega_im_rad_s.abs()) <= 1e-9
                    };
                    if m.omega_im_rad_s > 0.0 || out.complex_modes.iter().any(seen) {
                        continue;
                    }
                    let w0 = C64::new(m.omega_rad_s, m.omega_im_rad_s) / c.omega_c;
                    match complex_zero_near(&c, n, parity, w0) {
                        Some(w) => out.complex_modes.push(ComplexMode {
                            n,
                            parity,
                            omega_rad_s: w.re * c.omega_c,
                            omega_im_rad_s: w.im.abs() * c.omega_c,
                            f_hz: w.re.abs() * c.omega_c / (2.0 * PI),
                            ritz_omega_rad_s: m.omega_rad_s,
                            ritz_omega_im_rad_s: m.omega_im_rad_s.abs(),
                        }),
                        None => out.mismatches.push(format!(
                            "n={n} {parity} at {speed} rad/s: the complex Ritz eigenvalue {:.4}{:+.4}i Hz has no exact zero nearby",
                            m.omega_rad_s / (2.0 * PI),
                            m.omega_im_rad_s / (2.0 * PI)
                        )),
                    }
                } else if inside(&m.omega_rad_s) {
                    rw.push(m.omega_rad_s);
                }
            }
            let signed = |m: &ShellMode| {
                let mut w = vec![m.omega_rad_s];
                if m.direction == Direction::Standing && m.omega_rad_s != 0.0 {
                    w.push(-m.omega_rad_s);
                }
                w
            };
            let mut ew: Vec<f64> = modes
                .iter()
                .filter(|m| m.n == n && m.parity == parity)
                .flat_map(signed)
                .collect();
            // Recover: a Ritz eigenvalue with no exact zero within the tolerance brackets one.
            for &wr in &rw {
                if ew.iter().any(|&we| rel(wr, we) <= VERIFY_TOL) {
                    continue;
                }
                // The search is centred on wr (on |wr| for the even problems, whose zeros come
                // back as ω ≥ 0 and stand for ±ω), so ±w is the distance to use.
                let dist = |w: f64| rel(w, wr).min(rel(-w, wr));
                let found = zeros_near(&c, n, parity, wr / c.omega_c, RECOVERY_CELLS)?
                    .into_iter()
                    .map(|t| t * c.omega_c)
                    .filter(|&w| ew.iter().all(|&we| rel(w, we) > 1e-9))
                    .min_by(|a, b| dist(*a).total_cmp(&dist(*b)));
                if let Some(w) = found.filter(|&w| dist(w) <= VERIFY_TOL) {
                    let mode = mode_at(p, &c, n, parity, w / c.omega_c, speed)?;
                    ew.extend(signed(&mode));
                    out.recovered.push(Recovered {
                        n,
                        parity,
                        omega_rad_s: mode.omega_rad_s,
                        f_hz: mode.f_hz,
                        ritz_hz: wr / (2.0 * PI),
                    });
                    modes.push(mode);
                }
            }
            ew.retain(inside);
            rw.sort_by(f64::total_cmp);
            ew.sort_by(f64::total_cmp);
            let ok = ew.len() == rw.len()
                && ew.iter().zip(&rw).all(|(a, b)| {
                    let d = rel(*a, *b);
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
    if !out.recovered.is_empty() {
        label_and_sort(modes);
    }
    Ok(out)
}
