//! Campbell diagrams: natural frequencies against speed, each branch tracked by mode-shape
//! correlation (MAC between successive speeds), not by sorting, so branches keep their identity
//! through crossings and veering.

use super::spectrum::spectrum_checked_with_shapes;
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
    let sense = speeds
        .iter()
        .copied()
        .fold(0.0f64, |a, b| if b.abs() > a.abs() { b } else { a });
    let sense = if sense < 0.0 { -1.0 } else { 1.0 };
    type Speed = (Vec<Entry>, Vec<Warning>);
    let per_speed: Vec<Result<Speed, ShellError>> = speeds
        .par_iter()
        .map(|&speed| {
            let (modes, warnings) = spectrum_checked_with_shapes(p, ns, speed, fmax_hz)?;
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
            Ok((out, warnings))
        })
        .collect();
    let mut points: Vec<CampbellPoint> = Vec::new();
    // Alive branches: (branch id, index into `points` of its last point, signature).
    let mut alive: Vec<(usize, usize, Vec<f64>)> = Vec::new();
    let mut next_id = 0;
    let mut warnings = Vec::new();
    for step in per_speed {
        let (entries, w) = step?;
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
