//! Campbell diagram: loaded and unloaded natural frequencies versus speed, with branch tracking.
//!
//! Loaded frequencies are computed per speed in parallel (rayon) and then tracked: the loci of
//! the loaded tyre veer instead of crossing (the contact breaks the circular symmetry, so the
//! rotation couples neighbouring modes), hence branches keep their order, and tracking is an
//! order-preserving assignment: the sorted frequencies at a speed are matched to the sorted
//! predictions (linear extrapolation of the last two points) with the index offset that
//! minimises the total mismatch, so branches entering at f_max (frequencies fall with speed)
//! or leaving at 0 are handled. Loaded branches are named `L1`, `L2`, … in order of
//! appearance. Unloaded branches are exact by construction (`n2-forward`, …): they split with
//! speed (except n = 0, 1) where the loaded ones do not (the splitting disappears under load).
//! Veering points are the interior local minima of the gap between order-neighbouring loaded
//! branches.

use super::unloaded::{self, Direction};
use super::{frequency, RollingError, RollingParams};
use crate::numerics::diagnostics::Warning;
use rayon::prelude::*;
use serde::Serialize;
use std::f64::consts::PI;

/// One point of a branch: a row of `tirevib rolling campbell`.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct CampbellPoint {
    /// Branch name: `L1`, `L2`, … (loaded, in order of frequency) or `nN-DIRECTION` (unloaded).
    pub branch: String,
    /// Whether the branch is of the loaded tyre (with the contact patch).
    pub loaded: bool,
    /// Rolling speed Ω \[rad/s\].
    pub speed_rad_s: f64,
    /// Road speed Ω r \[km/h\].
    pub speed_kmh: f64,
    /// Natural frequency \[Hz\].
    pub f_hz: f64,
    /// Wave number (unloaded branches only).
    pub n: Option<u32>,
    /// Direction (unloaded branches only).
    pub direction: Option<Direction>,
}

/// A local minimum of the gap between two neighbouring loaded branches.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Veering {
    /// The lower branch.
    pub lower: String,
    /// The upper branch.
    pub upper: String,
    /// Speed of the smallest gap \[rad/s\].
    pub speed_rad_s: f64,
    /// The smallest gap between the two branches \[Hz\].
    pub gap_hz: f64,
    /// Mean frequency of the two branches there \[Hz\].
    pub f_mean_hz: f64,
}

/// The diagram.
#[derive(Debug, Clone, PartialEq)]
pub struct Campbell {
    /// Every point of every branch.
    pub points: Vec<CampbellPoint>,
    /// The veering points between neighbouring loaded branches.
    pub veering: Vec<Veering>,
    /// The warnings of the loaded natural frequencies' numerical health at every speed (see
    /// [`natural_frequencies_checked`](super::frequency::natural_frequencies_checked)): empty
    /// when all are trustworthy.
    pub warnings: Vec<Warning>,
}

struct Branch {
    name: String,
    /// (speed index, ω).
    pts: Vec<(usize, f64)>,
}

impl Branch {
    fn predict(&self, k: usize, speeds: &[f64]) -> f64 {
        let n = self.pts.len();
        let (k1, w1) = self.pts[n - 1];
        if n < 2 || k1 + 1 != k {
            return w1;
        }
        let (k0, w0) = self.pts[n - 2];
        let ds = speeds[k1] - speeds[k0];
        if ds == 0.0 {
            return w1;
        }
        w1 + (w1 - w0) * (speeds[k] - speeds[k1]) / ds
    }
}

/// Order-preserving tracking of sorted frequency lists (see the module docs). Returns the
/// branches and, for each list entry, the index of its branch.
fn track(speeds: &[f64], lists: &[Vec<f64>]) -> (Vec<Branch>, Vec<Vec<usize>>) {
    let mut labels: Vec<Vec<usize>> = Vec::with_capacity(lists.len());
    let mut branches: Vec<Branch> = Vec::new();
    let mut active: Vec<usize> = Vec::new(); // indices into branches, in frequency order
    for (k, ws) in lists.iter().enumerate() {
        let preds: Vec<f64> = active.iter().map(|&b| branches[b].predict(k, speeds)).collect();
        let (na, nc) = (preds.len() as i64, ws.len() as i64);
        // current index = active index + offset
        let mut best = (f64::INFINITY, 0i64);
        for off in -na.min(4)..=nc.min(4) {
            let mut cost = 0.0;
            let mut matched = 0;
            for (i, pr) in preds.iter().enumerate() {
                let j = i as i64 + off;
                if (0..nc).contains(&j) {
                    cost += (ws[j as usize] - pr).abs();
                    matched += 1;
                }
            }
            // Unmatched branches cost their distance to the nearest end of the range.
            let unmatched = (na - matched) as f64;
            let cost = cost + unmatched * ws.last().copied().unwrap_or(0.0) * 0.05;
            if cost < best.0 {
                best = (cost, off);
            }
        }
        let off = best.1;
        let mut next = vec![usize::MAX; ws.len()];
        for (i, &b) in active.iter().enumerate() {
            let j = i as i64 + off;
            if (0..nc).contains(&j) {
                next[j as usize] = b;
            }
        }
        for (j, slot) in next.iter_mut().enumerate() {
            if *slot == usize::MAX {
                branches.push(Branch {
                    name: format!("L{}", branches.len() + 1),
                    pts: Vec::new(),
                });
                *slot = branches.len() - 1;
            }
            branches[*slot].pts.push((k, ws[j]));
        }
        labels.push(next.clone());
        active = next;
    }
    (branches, labels)
}

/// Campbell diagram over `speeds` (rad/s, ascending) up to ω_max (rad/s).
pub fn campbell(p: &RollingParams, speeds: &[f64], omega_max: f64) -> Result<Campbell, RollingError> {
    let checked: Vec<(Vec<f64>, Vec<Warning>)> = speeds
        .par_iter()
        .map(|&s| frequency::natural_frequencies_checked(p, s, omega_max))
        .collect::<Result<_, _>>()?;
    let (lists, warnings): (Vec<Vec<f64>>, Vec<Vec<Warning>>) = checked.into_iter().unzip();
    let warnings = warnings.concat();
    let (branches, labels) = track(speeds, &lists);
    let hz = |w: f64| w / (2.0 * PI);
    let mut points = Vec::new();
    for b in &branches {
        for &(k, w) in &b.pts {
            points.push(CampbellPoint {
                branch: b.name.clone(),
                loaded: true,
                speed_rad_s: speeds[k],
                speed_kmh: p.speed_kmh(speeds[k]),
                f_hz: hz(w),
                n: None,
                direction: None,
            });
        }
    }
    // Veering: local minima of the gap between order neighbours present at three consecutive
    // speeds.
    let mut veering = Vec::new();
    for k in 1..lists.len().saturating_sub(1) {
        let gap = |kk: usize, i: usize| lists[kk].get(i + 1).zip(lists[kk].get(i)).map(|(a, b)| a - b);
        for i in 0..lists[k].len().saturating_sub(1) {
            let name = |kk: usize, idx: usize| labels[kk].get(idx).copied();
            let (lo, hi) = (name(k, i), name(k, i + 1));
            let same = |kk: usize| name(kk, i) == lo && name(kk, i + 1) == hi;
            if let (Some(g0), Some(g1), Some(g2), Some(lo), Some(hi)) =
                (gap(k - 1, i), gap(k, i), gap(k + 1, i), lo, hi)
            {
                if g1 < g0 && g1 < g2 && same(k - 1) && same(k + 1) {
                    veering.push(Veering {
                        lower: branches[lo].name.clone(),
                        upper: branches[hi].name.clone(),
                        speed_rad_s: speeds[k],
                        gap_hz: hz(g1),
                        f_mean_hz: hz(0.5 * (lists[k][i] + lists[k][i + 1])),
                    });
                }
            }
        }
    }
    // Unloaded branches.
    let mut unl: Vec<CampbellPoint> = Vec::new();
    for &s in speeds {
        for m in unloaded::modes(p, s, omega_max) {
            let dir = match m.direction {
                Direction::Forward => "forward",
                Direction::Backward => "backward",
                Direction::Standing => "standing",
            };
            unl.push(CampbellPoint {
                branch: format!("n{}-{dir}", m.n),
                loaded: false,
                speed_rad_s: s,
                speed_kmh: p.speed_kmh(s),
                f_hz: hz(m.omega),
                n: Some(m.n),
                direction: Some(m.direction),
            });
        }
    }
    unl.sort_by(|a, b| {
        (a.n, a.branch.as_str(), a.speed_rad_s)
            .partial_cmp(&(b.n, b.branch.as_str(), b.speed_rad_s))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    points.extend(unl);
    Ok(Campbell {
        points,
        veering,
        warnings,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rolling::input_i;

    #[test]
    fn tracking_keeps_order_and_adds_entering_branches() {
        let speeds = [0.0, 1.0, 2.0, 3.0];
        let lists = vec![
            vec![10.0, 20.0],
            vec![9.5, 19.0],
            vec![9.0, 18.0, 29.9],
            vec![8.5, 17.0, 29.0],
        ];
        let (b, labels) = track(&speeds, &lists);
        assert_eq!(b.len(), 3);
        assert_eq!(labels[3], vec![0, 1, 2]);
        assert_eq!(
            b[0].pts.iter().map(|p| p.1).collect::<Vec<_>>(),
            vec![10.0, 9.5, 9.0, 8.5]
        );
        assert_eq!(b[2].pts.len(), 2);
        // A branch leaving at the bottom.
        let lists = vec![vec![1.0, 20.0], vec![0.5, 19.0], vec![18.0]];
        let (b, _) = track(&speeds[..3], &lists);
        assert_eq!(b.len(), 2);
        assert_eq!(b[1].pts.len(), 3);
    }

    #[test]
    fn loaded_branches_are_continuous_and_unloaded_split() {
        let p = input_i();
        let speeds = crate::numerics::bracket::linspace(0.0, 200.0, 41);
        let c = campbell(&p, &speeds, 2.0 * PI * 200.0).unwrap();
        let l1: Vec<&CampbellPoint> = c.points.iter().filter(|q| q.branch == "L1").collect();
        assert_eq!(l1.len(), 41);
        for w in l1.windows(2) {
            assert!((w[1].f_hz - w[0].f_hz).abs() < 3.0, "{w:?}");
        }
        // Unloaded n = 2 splits; n = 1 does not.
        let at = |b: &str, s: f64| {
            c.points
                .iter()
                .find(|q| q.branch == b && q.speed_rad_s == s)
                .map(|q| q.f_hz)
        };
        let (f2f, f2b) = (at("n2-forward", 200.0).unwrap(), at("n2-backward", 200.0).unwrap());
        assert!(f2f - f2b > 10.0);
        let (f1f, f1b) = (at("n1-forward", 200.0).unwrap(), at("n1-backward", 200.0).unwrap());
        assert!((f1f - f1b).abs() < 1e-9);
    }
}
