//! Campbell diagrams: natural frequencies against speed, each branch tracked by mode-shape
//! correlation (MAC between successive speeds), not by sorting, so branches keep their identity
//! through crossings and veering.

use super::spectrum::campbell_spectra;
use super::{Direction, Kind, Parity, ShellError, ShellMode, ShellParams};
use crate::numerics::diagnostics::Warning;
use crate::numerics::mac::{greedy_pairs, mac};
use rayon::prelude::*;
use serde::Serialize;

/// Samples along the length used for the MAC.
const MAC_POINTS: usize = 41;
/// Smallest MAC accepted as "the same mode" between successive speeds.
const MIN_MAC: f64 = 0.5;

/// One point of a tracked branch.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct CampbellPoint {
    /// Branch number (0, 1, …): the same value is the same physical mode at every speed.
    pub branch: usize,
    /// Circumferential wave number n.
    pub n: u32,
    /// m of the mode at this speed (from the ordering at this speed).
    pub m: i32,
    /// m of the branch at its first speed.
    pub branch_m: i32,
    /// Symmetric or antisymmetric about the mid-plane.
    pub parity: Parity,
    /// Forward or backward relative to the spin.
    pub direction: Direction,
    /// Bending, or in-plane (axial or circumferential) dominated.
    pub kind: Kind,
    /// Rotation speed Ω \[rad/s\].
    pub speed_rad_s: f64,
    /// Rotating-frame frequency |ω|/2π \[Hz\].
    pub f_hz: f64,
    /// Space-fixed frequency |ω − nΩ|/2π \[Hz\].
    pub f_fixed_hz: f64,
    /// Signed co-rotating angular frequency ω \[rad/s\] of Eqs (12)–(14).
    pub omega_rad_s: f64,
    /// Root type 1–8 of Table 1 (0: a combination not in the table).
    pub root_type: u8,
    /// MAC with the branch's previous point (1 at its first point).
    pub mac: f64,
}

/// An all-zero row (its column names give the header of an empty table).
impl Default for CampbellPoint {
    fn default() -> Self {
        let m = ShellMode::default();
        CampbellPoint {
            branch: 0,
            n: 0,
            m: 0,
            branch_m: 0,
            parity: m.parity,
            direction: m.direction,
            kind: m.kind,
            speed_rad_s: 0.0,
            f_hz: 0.0,
            f_fixed_hz: 0.0,
            omega_rad_s: 0.0,
            root_type: 0,
            mac: 0.0,
        }
    }
}

struct Entry {
    mode: ShellMode,
    sig: Vec<f64>,
}

/// Track every branch over `speeds` (rad/s, ascending); with the warnings of the spectra at
/// every speed (see [`spectrum_checked`](super::spectrum_checked)). At Ω = 0 each standing
/// mode with n ≥ 1 starts both a forward and a backward branch.
pub fn campbell_checked(
    p: &ShellParams,
    ns: &[u32],
    speeds: &[f64],
    fmax_hz: f64,
) -> Result<(Vec<CampbellPoint>, Vec<Warning>), ShellError> {
    campbell_with(p, ns, speeds, fmax_hz, true)
}

/// [`campbell_checked`], with the continuation of the roots from speed to speed switched off
/// when `continued` is false (see [`campbell_spectra`]).
fn campbell_with(
    p: &ShellParams,
    ns: &[u32],
    speeds: &[f64],
    fmax_hz: f64,
    continued: bool,
) -> Result<(Vec<CampbellPoint>, Vec<Warning>), ShellError> {
    let sense = speeds
        .iter()
        .copied()
        .fold(0.0f64, |a, b| if b.abs() > a.abs() { b } else { a });
    let sense = if sense < 0.0 { -1.0 } else { 1.0 };
    type Speed = (Vec<Entry>, Vec<Warning>);
    let per_speed: Vec<Speed> = campbell_spectra(p, ns, speeds, fmax_hz, continued)?
        .into_par_iter()
        .zip(speeds.par_iter())
        .map(|((modes, warnings), &speed)| {
            let mut out = Vec::new();
            for (mode, shape) in modes {
                let sig: Vec<f64> = shape.sample(MAC_POINTS).iter().flat_map(|s| [s.u, s.v, s.w]).collect();
                if mode.direction == Direction::Standing && mode.n > 0 && speed == 0.0 {
                    // Split into the two travelling waves that separate as Ω grows.
                    for (dir, sign) in [(Direction::Forward, -sense), (Direction::Backward, sense)] {
                        let mut m = mode.clone();
                        m.direction = dir;
                        m.omega_rad_s = sign * mode.omega_rad_s.abs();
                        out.push(Entry {
                            mode: m,
                            sig: sig.clone(),
                        });
                    }
                } else {
                    out.push(Entry { mode, sig });
                }
            }
            (out, warnings)
        })
        .collect();
    let mut points: Vec<CampbellPoint> = Vec::new();
    // Alive branches: (branch id, index into `points` of its last point, signature).
    let mut alive: Vec<(usize, usize, Vec<f64>)> = Vec::new();
    let mut next_id = 0;
    let mut warnings = Vec::new();
    for (entries, w) in per_speed {
        warnings.extend(w);
        let group = |m: &ShellMode| (m.n, m.parity, m.direction);
        let scores: Vec<Vec<f64>> = alive
            .iter()
            .map(|(_, last, sig)| {
                let prev = &points[*last];
                entries
                    .iter()
                    .map(|e| {
                        if (prev.n, prev.parity, prev.direction) == group(&e.mode) {
                            mac(sig, &e.sig)
                        } else {
                            -1.0
                        }
                    })
                    .collect()
            })
            .collect();
        let pairs = greedy_pairs(&scores, MIN_MAC);
        let mut taken = vec![None; entries.len()];
        for &(i, j, s) in &pairs {
            taken[j] = Some((alive[i].0, points[alive[i].1].branch_m, s));
        }
        let mut new_alive = Vec::new();
        for (j, e) in entries.into_iter().enumerate() {
            let (branch, branch_m, score) = taken[j].unwrap_or_else(|| {
                next_id += 1;
                (next_id - 1, e.mode.m, 1.0)
            });
            points.push(CampbellPoint {
                branch,
                n: e.mode.n,
                m: e.mode.m,
                branch_m,
                parity: e.mode.parity,
                direction: e.mode.direction,
                kind: e.mode.kind,
                speed_rad_s: e.mode.speed_rad_s,
                f_hz: e.mode.f_hz,
                f_fixed_hz: e.mode.f_fixed_hz,
                omega_rad_s: e.mode.omega_rad_s,
                root_type: e.mode.root_type,
                mac: score,
            });
            new_alive.push((branch, points.len() - 1, e.sig));
        }
        alive = new_alive;
    }
    points.sort_by(|a, b| a.branch.cmp(&b.branch).then(a.speed_rad_s.total_cmp(&b.speed_rad_s)));
    Ok((points, warnings))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shell::EdgeConditions;

    /// The Campbell diagram with the roots continued from speed to speed equals the one
    /// scanned on the full grid at every speed: the same rows and labels, and every number to
    /// 1e-12 (f_fixed relative to f, the MAC absolutely).
    fn continued_equals_full(p: &ShellParams, ns: &[u32], speeds: &[f64], fmax: f64) {
        let (a, wa) = campbell_with(p, ns, speeds, fmax, false).unwrap();
        let (b, wb) = campbell_with(p, ns, speeds, fmax, true).unwrap();
        assert_eq!(wa, wb);
        assert_eq!(a.len(), b.len());
        let close = |x: f64, y: f64, scale: f64| (x - y).abs() <= 1e-12 * scale;
        for (x, y) in a.iter().zip(&b) {
            let labels = |q: &CampbellPoint| {
                (
                    q.branch,
                    q.n,
                    q.m,
                    q.branch_m,
                    q.parity,
                    q.direction,
                    q.kind,
                    q.root_type,
                )
            };
            assert_eq!(labels(x), labels(y), "{x:?}\n{y:?}");
            assert_eq!(x.speed_rad_s, y.speed_rad_s);
            let f = x.f_hz.abs().max(1e-300);
            assert!(close(x.f_hz, y.f_hz, f), "{x:?}\n{y:?}");
            assert!(close(x.omega_rad_s, y.omega_rad_s, x.omega_rad_s.abs()), "{x:?}\n{y:?}");
            assert!(close(x.f_fixed_hz, y.f_fixed_hz, f), "{x:?}\n{y:?}");
            assert!(close(x.mac, y.mac, 1.0), "{x:?}\n{y:?}");
        }
    }

    /// The example shell (crossings of branches of different n and parity, the n = 1 tilt
    /// near 2 Hz) over the benchmark's 41 speeds.
    #[test]
    fn continuation_matches_the_full_scan_for_the_example_shell() {
        let p = *crate::tyre::preset("shell-example").unwrap().tyre.shell().unwrap();
        let speeds: Vec<f64> = (0..41).map(|k| 5.0 * k as f64).collect();
        continued_equals_full(&p, &(0..=16).collect::<Vec<_>>(), &speeds, 1500.0);
    }

    /// The tyre-like shell with every term (natural edges: self-adjoint, so continued), and
    /// the same shell with the paper's edges (N_x,i ≠ 0: not self-adjoint, always scanned).
    #[test]
    fn continuation_matches_the_full_scan_for_the_tyre_like_shell() {
        let speeds: Vec<f64> = (0..31).map(|k| 5.0 * k as f64).collect();
        for edges in [EdgeConditions::Natural, EdgeConditions::Paper] {
            continued_equals_full(
                &ShellParams::tyre_like(edges),
                &(0..=8).collect::<Vec<_>>(),
                &speeds,
                1000.0,
            );
        }
    }

    /// A close pair that veers (3.4 Hz apart near 1497 Hz at 162.8 rad/s, n = 1): the speeds
    /// where both roots fall in one coarse cell are scanned on the full grid.
    #[test]
    fn continuation_matches_the_full_scan_through_a_close_pair() {
        let p = super::super::spectrum::continuation_tests::close_pair_shell();
        let speeds: Vec<f64> = (0..41).map(|k| 150.0 + 0.75 * k as f64).collect();
        continued_equals_full(&p, &[1], &speeds, 1600.0);
    }
}
