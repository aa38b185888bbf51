//! Measured mobilities arranged as θ × f grids per (force, force position, response, response
//! position), and their circumferential Fourier components as the belt paper's Section 3.3
//! obtains them: mirror the half circumference in θ and apply a discrete Fourier transform.
//!
//! With the transform of the belt model (Eq 25, no 1/2π; `g(θ) = (1/2π) Σ_n ĝ(n) e^{inθ}`),
//! angles θ_k = kΔ, k = 0..K, Δ = 180°/K over half the circumference, the mirror
//! g(−θ) = ± g(θ) (− when exactly one of force and response is circumferential) completes the
//! circle with N = 2K points and `ĝ(n) = Δ Σ_{j=0}^{N−1} g(θ_j) e^{−inθ_j}` for n = 0..K.
//! It is exact for responses with no components beyond |n| = K − 1 (no aliasing).

use super::csv::MobilityPoint;
use crate::belt::Component;
use crate::input::{InputError, Num};
use crate::numerics::C64;
use std::f64::consts::PI;

/// Tolerance on angles and positions when grouping \[deg, m\].
const ANGLE_TOL: f64 = 1e-6;
const POSITION_TOL: f64 = 1e-9;

/// One measured set: a complete θ × f grid for one force and one response.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredSet {
    /// Direction of the force.
    pub force: Component,
    /// Axial force position \[m\].
    pub force_l_m: f64,
    /// Direction of the response.
    pub response: Component,
    /// Axial response position \[m\].
    pub l_m: f64,
    /// Angles \[deg\], ascending.
    pub theta_deg: Vec<f64>,
    /// Frequencies \[Hz\], ascending.
    pub f_hz: Vec<f64>,
    /// `y[j][k]` at θ_j, f_k \[m/s/N\].
    pub y: Vec<Vec<C64>>,
}

impl MeasuredSet {
    /// Short label for messages: `radial force at l = 0 m, radial response at l = 0.03 m`.
    pub fn label(&self) -> String {
        format!(
            "{} force at l = {} m, {} response at l = {} m",
            self.force,
            Num(self.force_l_m),
            self.response,
            Num(self.l_m)
        )
    }

    /// The mirror sign of this combination.
    pub fn parity(&self) -> f64 {
        self.force.parity() * self.response.parity()
    }
}

fn err(origin: &str, message: String) -> InputError {
    InputError::Parse {
        origin: origin.to_string(),
        message,
    }
}

fn push_unique(v: &mut Vec<f64>, x: f64, tol: f64) {
    if !v.iter().any(|&y| (y - x).abs() <= tol * y.abs().max(1.0)) {
        v.push(x);
    }
}

fn index_of(v: &[f64], x: f64, tol: f64) -> usize {
    v.iter()
        .position(|&y| (y - x).abs() <= tol * y.abs().max(1.0))
        .unwrap_or(0)
}

/// Group measured points into complete grids; a missing (θ, f) cell or a repeated one is an
/// error naming it.
pub fn group(points: &[MobilityPoint], origin: &str) -> Result<Vec<MeasuredSet>, InputError> {
    let mut sets: Vec<(MeasuredSet, Vec<Vec<Option<usize>>>)> = Vec::new();
    let mut keys: Vec<(Component, f64, Component, f64)> = Vec::new();
    let same = |a: f64, b: f64| (a - b).abs() <= POSITION_TOL;
    let mut members: Vec<Vec<usize>> = Vec::new();
    for (i, p) in points.iter().enumerate() {
        let k = keys
            .iter()
            .position(|&(f, fl, r, l)| f == p.force && same(fl, p.force_l_m) && r == p.response && same(l, p.l_m));
        let k = match k {
            Some(k) => k,
            None => {
                keys.push((p.force, p.force_l_m, p.response, p.l_m));
                members.push(Vec::new());
                keys.len() - 1
            }
        };
        members[k].push(i);
    }
    for (k, idx) in members.iter().enumerate() {
        let (force, force_l_m, response, l_m) = keys[k];
        let mut th = Vec::new();
        let mut fs = Vec::new();
        for &i in idx {
            push_unique(&mut th, points[i].theta_deg, ANGLE_TOL);
            push_unique(&mut fs, points[i].f_hz, 1e-9);
        }
        th.sort_by(f64::total_cmp);
        fs.sort_by(f64::total_cmp);
        let mut cell: Vec<Vec<Option<usize>>> = vec![vec![None; fs.len()]; th.len()];
        for &i in idx {
            let (j, q) = (
                index_of(&th, points[i].theta_deg, ANGLE_TOL),
                index_of(&fs, points[i].f_hz, 1e-9),
            );
            if let Some(prev) = cell[j][q] {
                return Err(err(
                    origin,
                    format!(
                        "line {}: repeats line {} (theta_deg = {}, f_hz = {}, {} response at l_m = {})",
                        points[i].line,
                        points[prev].line,
                        Num(th[j]),
                        Num(fs[q]),
                        response,
                        Num(l_m)
                    ),
                ));
            }
            cell[j][q] = Some(i);
        }
        let set = MeasuredSet {
            force,
            force_l_m,
            response,
            l_m,
            theta_deg: th,
            f_hz: fs,
            y: Vec::new(),
        };
        sets.push((set, cell));
    }
    let mut out = Vec::new();
    for (mut set, cell) in sets {
        for (j, row) in cell.iter().enumerate() {
            for (q, c) in row.iter().enumerate() {
                if c.is_none() {
                    return Err(err(
                        origin,
                        format!(
                            "missing value at theta_deg = {}, f_hz = {} for the {} (every angle needs every frequency)",
                            Num(set.theta_deg[j]),
                            Num(set.f_hz[q]),
                            set.label()
                        ),
                    ));
                }
            }
        }
        set.y = cell
            .iter()
            .map(|row| row.iter().map(|c| points[c.unwrap_or(0)].y).collect())
            .collect();
        out.push(set);
    }
    Ok(out)
}

/// The step Δ \[deg\] of uniform angles 0, Δ, …, 180 over half the circumference, or an error
/// saying what is wrong (θ = 0 missing, 180 missing, a gap, an uneven step, radians).
pub fn half_circle_step(theta_deg: &[f64], what: &str) -> Result<f64, String> {
    let k = theta_deg.len();
    if k < 3 {
        return Err(format!(
            "theta_deg: {what} has {k} angle(s); the Fourier conversion needs uniform angles 0, Δ, …, 180 degrees over half the circumference (at least 3)"
        ));
    }
    let last = theta_deg[k - 1];
    if last <= PI + 1e-6 && last > 0.0 {
        return Err(format!(
            "theta_deg: {what} has angles up to {} — radians? give degrees from 0 to 180",
            Num(last)
        ));
    }
    if theta_deg[0].abs() > ANGLE_TOL {
        return Err(format!(
            "theta_deg: {what} starts at {} degrees; the angles must start at the force, 0 degrees",
            Num(theta_deg[0])
        ));
    }
    if (last - 180.0).abs() > ANGLE_TOL {
        return Err(format!(
            "theta_deg: {what} ends at {} degrees; the angles must cover half the circumference, 0 to 180 degrees",
            Num(last)
        ));
    }
    let step = 180.0 / (k - 1) as f64;
    let first = theta_deg[1] - theta_deg[0];
    for j in 1..k {
        let d = theta_deg[j] - theta_deg[j - 1];
        if (d - first).abs() > 1e-6 * first.max(1.0) {
            let ratio = d / first;
            let hint = if (ratio - ratio.round()).abs() < 1e-6 && ratio > 1.5 {
                format!(" — angle {} missing?", Num(theta_deg[j - 1] + first))
            } else {
                String::new()
            };
            return Err(format!(
                "theta_deg: {what} is not uniform: {} degrees follows {} (step {}, the first step is {}){hint}; the Fourier conversion needs equal steps from 0 to 180 degrees",
                Num(theta_deg[j]),
                Num(theta_deg[j - 1]),
                Num(d),
                Num(first)
            ));
        }
    }
    if (first - step).abs() > 1e-6 * step.max(1.0) {
        return Err(format!(
            "theta_deg: {what}: {k} angles from 0 to 180 need a step of {}",
            Num(step)
        ));
    }
    Ok(step)
}

/// Fourier components ĝ(n, l, f) for n = 0..K of one measured set (K + 1 angles over
/// 0..180°): `out[n][k]`.
pub fn components(set: &MeasuredSet, origin: &str) -> Result<Vec<Vec<C64>>, InputError> {
    let step = half_circle_step(&set.theta_deg, &set.label()).map_err(|m| err(origin, m))?;
    let kk = set.theta_deg.len() - 1;
    let nn = 2 * kk;
    let d = step.to_radians();
    let parity = set.parity();
    let nf = set.f_hz.len();
    // Full circle: j = 0..K from the data, j = K+1..N−1 mirrored from N − j.
    let full = |j: usize, q: usize| -> C64 {
        if j <= kk {
            set.y[j][q]
        } else {
            set.y[nn - j][q] * parity
        }
    };
    Ok((0..=kk)
        .map(|n| {
            (0..nf)
                .map(|q| {
                    let mut s = C64::new(0.0, 0.0);
                    for j in 0..nn {
                        s += full(j, q) * C64::from_polar(1.0, -((n * j) as f64) * d);
                    }
                    s * d
                })
                .collect()
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set_from(g: impl Fn(f64) -> C64, k: usize, parity_circ: bool) -> MeasuredSet {
        let th: Vec<f64> = (0..=k).map(|j| j as f64 * 180.0 / k as f64).collect();
        MeasuredSet {
            force: Component::Radial,
            force_l_m: 0.0,
            response: if parity_circ {
                Component::Circumferential
            } else {
                Component::Radial
            },
            l_m: 0.0,
            y: th.iter().map(|&t| vec![g(t.to_radians())]).collect(),
            theta_deg: th,
            f_hz: vec![100.0],
        }
    }

    /// g(θ) = (1/2π) Σ ĝ(n) e^{inθ} with ĝ(±n) known: the DFT returns ĝ(n) exactly.
    #[test]
    fn dft_inverts_the_synthesis() {
        let gh = [
            C64::new(2.0, 1.0),
            C64::new(-0.5, 0.3),
            C64::new(0.0, 0.0),
            C64::new(0.1, -0.2),
        ];
        // Even (radial/radial): ĝ(−n) = ĝ(n).
        let g = |t: f64| {
            let mut s = gh[0];
            for (n, c) in gh.iter().enumerate().skip(1) {
                s += c * 2.0 * (n as f64 * t).cos();
            }
            s / (2.0 * PI)
        };
        let set = set_from(g, 36, false);
        let c = components(&set, "m.csv").unwrap();
        assert_eq!(c.len(), 37);
        for n in 0..4 {
            assert!((c[n][0] - gh[n]).norm() < 1e-12, "n = {n}: {}", c[n][0]);
        }
        assert!(c[10][0].norm() < 1e-12);
        // Odd (one circumferential): ĝ(−n) = −ĝ(n), g = (1/2π) Σ ĝ(n) 2i sin nθ.
        let go =
            |t: f64| (gh[1] * C64::new(0.0, 2.0) * t.sin() + gh[3] * C64::new(0.0, 2.0) * (3.0 * t).sin()) / (2.0 * PI);
        let c = components(&set_from(go, 36, true), "m.csv").unwrap();
        assert!((c[1][0] - gh[1]).norm() < 1e-12 && (c[3][0] - gh[3]).norm() < 1e-12);
        assert!(c[0][0].norm() < 1e-12);
    }

    #[test]
    fn angle_errors_say_what_is_wrong() {
        let e = half_circle_step(&[0.0, 5.0, 10.0, 20.0, 180.0], "set").unwrap_err();
        assert!(
            e.contains("not uniform") && e.contains("20 degrees follows 10") && e.contains("angle 15 missing?"),
            "{e}"
        );
        let e = half_circle_step(&[0.0, 5.0, 10.0, 12.0, 180.0], "set").unwrap_err();
        assert!(
            e.contains("12 degrees follows 10 (step 2, the first step is 5)") && !e.contains("missing"),
            "{e}"
        );
        let e = half_circle_step(&[0.0, 5.0, 10.0], "set").unwrap_err();
        assert!(e.contains("ends at 10"), "{e}");
        let e = half_circle_step(&[5.0, 90.0, 180.0], "set").unwrap_err();
        assert!(e.contains("starts at 5"), "{e}");
        let e = half_circle_step(&[0.0, PI / 2.0, PI], "set").unwrap_err();
        assert!(e.contains("radians"), "{e}");
        assert_eq!(half_circle_step(&[0.0, 90.0, 180.0], "set").unwrap(), 90.0);
    }

    #[test]
    fn grouping_finds_missing_and_repeated_cells() {
        let p = |line, th, f, l| MobilityPoint {
            line,
            f_hz: f,
            theta_deg: th,
            l_m: l,
            force: Component::Radial,
            force_l_m: 0.0,
            response: Component::Radial,
            y: C64::new(1.0, 0.0),
        };
        let pts = vec![
            p(2, 0.0, 10.0, 0.0),
            p(3, 90.0, 10.0, 0.0),
            p(4, 0.0, 20.0, 0.0),
            p(5, 0.0, 10.0, 0.03),
        ];
        let e = group(&pts, "m.csv").unwrap_err().to_string();
        assert!(e.contains("missing value at theta_deg = 90, f_hz = 20"), "{e}");
        let pts = vec![p(2, 0.0, 10.0, 0.0), p(3, 0.0, 10.0, 0.0)];
        let e = group(&pts, "m.csv").unwrap_err().to_string();
        assert!(e.contains("line 3: repeats line 2"), "{e}");
        let pts = vec![p(2, 0.0, 10.0, 0.0), p(3, 0.0, 20.0, 0.0), p(4, 0.0, 10.0, 0.03)];
        let g = group(&pts, "m.csv").unwrap();
        assert_eq!(g.len(), 2);
        assert_eq!(g[0].f_hz, vec![10.0, 20.0]);
    }
}
