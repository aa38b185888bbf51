//! Sweeps over frequency and wave number: frequency–wavenumber maps, transfer mobilities in θ
//! (inverse DFT over n), impulse responses (inverse FFT over frequency).
//!
//! All values are mobilities iω ĝ(n, l, ω) in m/s/N, ĝ the transform of Eq (25) (no 1/2π), so
//! the mobility at angle θ is `(1/2π) Σ_{n=−N..N} iω ĝ(n) e^{inθ}`. The sidewall junction
//! stiffness is computed once per frequency and shared by all n; frequencies run in parallel
//! (rayon).

use super::junction::Component;
use super::response::{check_position, solve, FrequencyContext};
use super::{BeltError, BeltModel};
use crate::input::validate::count_in_range;
use crate::numerics::diagnostics::{pivot_ratio_limit, Warning, WarningKind};
use crate::numerics::C64;
use crate::progress::Progress;
use rayon::prelude::*;
use rustfft::FftPlanner;
use std::f64::consts::{PI, TAU};

/// A force (direction, axial position) and a response (direction, axial position).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Probe {
    /// Direction of the point force.
    pub force: Component,
    /// Axial position l of the force \[m\] (|l| ≤ b/2).
    pub force_at: f64,
    /// Direction of the response.
    pub response: Component,
    /// Axial position l of the response \[m\] (|l| ≤ b/2).
    pub response_at: f64,
}

impl Probe {
    /// Check both positions against the belt width.
    pub fn check(&self, model: &BeltModel) -> Result<(), BeltError> {
        check_position(model, "force position", self.force_at)?;
        check_position(model, "response position", self.response_at)
    }
}

/// The frequencies df, 2 df, …, ≤ fmax \[Hz\] (f = 0 is excluded: the mobility is 0 there).
pub fn frequency_grid(fmax: f64, df: f64) -> Vec<f64> {
    let k = (fmax / df + 1e-9).floor() as usize;
    (1..=k).map(|i| i as f64 * df).collect()
}

/// Mobilities iω ĝ(n, l_r, ω) for every n of `ns` at one frequency, with the pivot ratio of
/// each solve.
fn column(model: &BeltModel, probe: &Probe, ns: &[i64], f_hz: f64) -> Result<Vec<(C64, f64)>, BeltError> {
    let w = TAU * f_hz;
    let ctx = FrequencyContext::new(model, w)?;
    let iw = C64::new(0.0, w);
    ns.iter()
        .map(|&n| {
            let sol = solve(model, &ctx, n, probe.force, probe.force_at)?;
            Ok((
                iw * sol.displacement(probe.response, probe.response_at),
                sol.pivot_ratio(),
            ))
        })
        .collect()
}

/// The frequency–wavenumber map: `map[i][k]` = iω ĝ(ns\[i\], l_r, 2π f\[k\]) in m/s/N.
pub fn map(
    model: &BeltModel,
    probe: &Probe,
    ns: &[i64],
    f_hz: &[f64],
    progress: Option<&dyn Progress>,
) -> Result<Vec<Vec<C64>>, BeltError> {
    Ok(map_checked(model, probe, ns, f_hz, progress)?.0)
}

/// [`map`] and the warnings of its numerical health: one per order n whose coupled 8×8 edge
/// system is ill-conditioned at some frequency — pivot ratio below
/// [`pivot_ratio_limit`]`(8)` (see [`diagnostics`](crate::numerics::diagnostics)) — with the
/// number of such frequencies and the worst one. Empty when every solve is well conditioned.
pub fn map_checked(
    model: &BeltModel,
    probe: &Probe,
    ns: &[i64],
    f_hz: &[f64],
    progress: Option<&dyn Progress>,
) -> Result<(Vec<Vec<C64>>, Vec<Warning>), BeltError> {
    let (values, pivots) = map_with_pivots(model, probe, ns, f_hz, progress)?;
    let warnings = pivot_warnings(model, ns, f_hz, &pivots);
    Ok((values, warnings))
}

/// [`map`] and the pivot ratio of every solve behind it: `(values, pivots)`, both
/// `[i][k]` for ns\[i\], f\[k\] (the raw measure of [`map_checked`]'s warnings, for callers
/// that sweep the frequencies in blocks and build the warnings of the whole grid with
/// [`pivot_warnings`]).
#[allow(clippy::type_complexity)]
pub fn map_with_pivots(
    model: &BeltModel,
    probe: &Probe,
    ns: &[i64],
    f_hz: &[f64],
    progress: Option<&dyn Progress>,
) -> Result<(Vec<Vec<C64>>, Vec<Vec<f64>>), BeltError> {
    probe.check(model)?;
    if let Some(p) = progress {
        p.start(f_hz.len());
    }
    let cols = f_hz
        .par_iter()
        .map(|&f| {
            let c = column(model, probe, ns, f);
            if let Some(p) = progress {
                p.advance(1);
            }
            c
        })
        .collect::<Result<Vec<Vec<(C64, f64)>>, BeltError>>()?;
    let values = (0..ns.len()).map(|i| cols.iter().map(|c| c[i].0).collect()).collect();
    let pivots = (0..ns.len()).map(|i| cols.iter().map(|c| c[i].1).collect()).collect();
    Ok((values, pivots))
}

/// The warnings of a map's solves from their pivot ratios `pivots[i][k]` (orders `ns`,
/// frequencies `f_hz`, as [`map_with_pivots`] returns them): one per order n whose coupled
/// 8×8 edge system is ill-conditioned at some frequency — pivot ratio below
/// [`pivot_ratio_limit`]`(8)` — with the number of such frequencies and the worst one.
pub fn pivot_warnings(model: &BeltModel, ns: &[i64], f_hz: &[f64], pivots: &[Vec<f64>]) -> Vec<Warning> {
    let limit = pivot_ratio_limit(8);
    let mut warnings = Vec::new();
    for (&n, row) in ns.iter().zip(pivots) {
        let mut bad = 0usize;
        let mut worst = (f64::INFINITY, 0.0);
        for (&r, &f) in row.iter().zip(f_hz) {
            if r < limit {
                bad += 1;
                if r < worst.0 {
                    worst = (r, f);
                }
            }
        }
        if bad > 0 {
            let (r, f) = worst;
            warnings.push(
                Warning::new(
                    WarningKind::IllConditioned,
                    format!(
                        "belt n = {n}: the coupled 8x8 edge system is ill-conditioned at {bad} of {} frequencies (pivot ratio {r:.1e} at {f} Hz, limit {limit:.1e}): the mobility there may have fewer than 6 significant digits",
                        f_hz.len()
                    ),
                    r,
                    limit,
                )
                .at(Some(n), Some(model.belt.speed), Some(f)),
            );
        }
    }
    warnings
}

/// Wave numbers of a θ synthesis: −N..N. At rest ĝ(−n) = ±ĝ(n) (sign = product of the
/// force and response parities, − for one circumferential component), so only 0..N is solved.
pub fn synthesis_orders(model: &BeltModel, nmax: u32) -> Vec<i64> {
    let n = nmax as i64;
    if model.belt.speed == 0.0 {
        (0..=n).collect()
    } else {
        (-n..=n).collect()
    }
}

/// Transfer mobilities in θ with their truncation estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct ThetaMobility {
    /// `mobility[j][k]` at θ_j, f_k, m/s/N, summed over n = −N..N.
    pub mobility: Vec<Vec<C64>>,
    /// The same with the sum truncated at N/2 (rounded down), for the truncation effect.
    pub mobility_half: Vec<Vec<C64>>,
}

/// Transfer mobility at the angles `theta_rad` by the inverse DFT over n = −N..N.
pub fn theta_mobility(
    model: &BeltModel,
    probe: &Probe,
    nmax: u32,
    theta_rad: &[f64],
    f_hz: &[f64],
    progress: Option<&dyn Progress>,
) -> Result<ThetaMobility, BeltError> {
    Ok(theta_mobility_checked(model, probe, nmax, theta_rad, f_hz, progress)?.0)
}

/// [`theta_mobility`] and the warnings of the solves behind it (as [`map_checked`]).
pub fn theta_mobility_checked(
    model: &BeltModel,
    probe: &Probe,
    nmax: u32,
    theta_rad: &[f64],
    f_hz: &[f64],
    progress: Option<&dyn Progress>,
) -> Result<(ThetaMobility, Vec<Warning>), BeltError> {
    let ns = synthesis_orders(model, nmax);
    let (m, warnings) = map_checked(model, probe, &ns, f_hz, progress)?;
    Ok((synthesise(model, probe, &ns, &m, nmax, theta_rad, f_hz.len()), warnings))
}

/// [`theta_mobility`] and the pivot ratios of its solves, `pivots[i][k]` for the orders
/// [`synthesis_orders`]`(model, nmax)` and the frequencies `f_hz` (for [`pivot_warnings`]).
pub fn theta_mobility_with_pivots(
    model: &BeltModel,
    probe: &Probe,
    nmax: u32,
    theta_rad: &[f64],
    f_hz: &[f64],
    progress: Option<&dyn Progress>,
) -> Result<(ThetaMobility, Vec<Vec<f64>>), BeltError> {
    let ns = synthesis_orders(model, nmax);
    let (m, pivots) = map_with_pivots(model, probe, &ns, f_hz, progress)?;
    Ok((synthesise(model, probe, &ns, &m, nmax, theta_rad, f_hz.len()), pivots))
}

/// [`theta_mobility`] from a map already solved: `m[i][k]` = iω ĝ(n_i, l_r, 2π f_k) for the
/// orders n_i of [`synthesis_orders`]`(model, nmax)`, in that order, all rows on the same
/// frequencies (as [`map`] returns them for those orders). For a caller that needs the map
/// itself too and would otherwise solve it twice (the report's wavenumber map and θ
/// mobilities). The values are exactly those of [`theta_mobility`] on the same frequencies.
pub fn theta_mobility_of_map(
    model: &BeltModel,
    probe: &Probe,
    nmax: u32,
    theta_rad: &[f64],
    m: &[Vec<C64>],
) -> Result<ThetaMobility, BeltError> {
    let ns = synthesis_orders(model, nmax);
    count_in_range("map rows", m.len(), ns.len(), ns.len())?;
    let nf = m.first().map_or(0, Vec::len);
    for row in m {
        count_in_range("map row length", row.len(), nf, nf)?;
    }
    Ok(synthesise(model, probe, &ns, m, nmax, theta_rad, nf))
}

/// The θ sums of [`theta_mobility`] from the map rows `m[i]` of the orders `ns` (those of
/// `synthesis_orders(model, nmax)`, in that order) on `nf` frequencies. The phasors e^{±inθ}
/// are computed once per angle and order, not per frequency (the same values).
pub(crate) fn synthesise(
    model: &BeltModel,
    probe: &Probe,
    ns: &[i64],
    m: &[Vec<C64>],
    nmax: u32,
    theta_rad: &[f64],
    nf: usize,
) -> ThetaMobility {
    let parity = probe.force.parity() * probe.response.parity();
    let at_rest = model.belt.speed == 0.0;
    let half = (nmax / 2) as i64;
    // (e^{inθ}, e^{−inθ}) of every order at one angle.
    let phasors = |theta: f64| -> Vec<(C64, C64)> {
        ns.iter()
            .map(|&n| {
                (
                    C64::from_polar(1.0, n as f64 * theta),
                    C64::from_polar(1.0, -(n as f64) * theta),
                )
            })
            .collect()
    };
    let synth = |limit: i64, e: &[(C64, C64)], k: usize| -> C64 {
        let mut s = C64::new(0.0, 0.0);
        for (i, &n) in ns.iter().enumerate() {
            if n.abs() > limit {
                continue;
            }
            let y = m[i][k];
            s += y * e[i].0;
            if at_rest && n != 0 {
                s += y * parity * e[i].1;
            }
        }
        s / TAU
    };
    let e: Vec<Vec<(C64, C64)>> = theta_rad.iter().map(|&t| phasors(t)).collect();
    let full = e
        .iter()
        .map(|e| (0..nf).map(|k| synth(nmax as i64, e, k)).collect())
        .collect();
    let halfm = e.iter().map(|e| (0..nf).map(|k| synth(half, e, k)).collect()).collect();
    ThetaMobility {
        mobility: full,
        mobility_half: halfm,
    }
}

/// Largest change |Y_N − Y_{N/2}| over the frequencies, relative to max |Y_N|.
pub fn truncation_change(full: &[C64], half: &[C64]) -> f64 {
    let peak = full.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let d = full.iter().zip(half).map(|(a, b)| (a - b).norm()).fold(0.0, f64::max);
    if peak > 0.0 {
        d / peak
    } else {
        0.0
    }
}

/// Velocity impulse response from mobilities at f = df, 2df, …, K df (K = `y.len()`), by the
/// inverse FFT of the Hermitian spectrum of length 2K (Y(0) = 0; the Nyquist bin keeps its
/// real part): `v(t_m) = df Σ_k Y_k e^{2πi f_k t_m}`, t_m = m / (2K df). Returns (t, v).
pub fn impulse_response(y: &[C64], df: f64) -> (Vec<f64>, Vec<f64>) {
    let k = y.len();
    let n = 2 * k;
    let mut buf = vec![C64::new(0.0, 0.0); n];
    for (i, &v) in y.iter().enumerate() {
        let idx = i + 1;
        if idx == k {
            buf[idx] = C64::new(v.re, 0.0);
        } else {
            buf[idx] = v;
            buf[n - idx] = v.conj();
        }
    }
    FftPlanner::new().plan_fft_inverse(n).process(&mut buf);
    let dt = 1.0 / (n as f64 * df);
    (
        (0..n).map(|m| m as f64 * dt).collect(),
        buf.iter().map(|z| z.re * df).collect(),
    )
}

/// Degrees to radians, for the CLI's θ lists.
pub fn deg(theta_deg: f64) -> f64 {
    theta_deg * PI / 180.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::belt::Component;

    #[test]
    fn impulse_of_a_single_oscillator_mobility() {
        // Y = iω / (k − mω² + i c ω): v(t) = (1/m) e^{−ζω0 t}(cos ω_d t − ζ/√(1−ζ²) sin ω_d t).
        let (m, k, c) = (1.0, (TAU * 50.0f64).powi(2), 2.0 * 0.02 * TAU * 50.0);
        let df = 0.25;
        let fs = frequency_grid(2000.0, df);
        let y: Vec<C64> = fs
            .iter()
            .map(|f| {
                let w = TAU * f;
                C64::new(0.0, w) / C64::new(k - m * w * w, c * w)
            })
            .collect();
        let (t, v) = impulse_response(&y, df);
        let w0 = (k / m).sqrt();
        let z = c / (2.0 * m * w0);
        let wd = w0 * (1.0 - z * z).sqrt();
        for idx in [40usize, 400, 1000] {
            let tt = t[idx];
            let exact = (-z * w0 * tt).exp() * ((wd * tt).cos() - z / (1.0 - z * z).sqrt() * (wd * tt).sin()) / m;
            // The spectrum stops at 2 kHz: the 1/(mω) tail beyond it leaves ~1/(m ω_max t) ripple.
            assert!((v[idx] - exact).abs() < 1e-2, "t={tt}: {} vs {exact}", v[idx]);
        }
    }

    /// The at-rest shortcut ĝ(−n) = ±ĝ(n) agrees with the explicit −N..N sum (taken at a
    /// vanishing speed), for an even and an odd direction pair.
    #[test]
    fn rest_symmetry_shortcut_matches_full_sum() {
        let (b, s) = crate::belt::test_support::fig13();
        let rest = BeltModel::new(&b, &s, 0.0).unwrap();
        let tiny = BeltModel::new(&b, &s, 1e-9).unwrap();
        let f = [35.0, 240.0];
        let th = [0.3, 2.0];
        for (fd, rd) in [
            (Component::Radial, Component::Radial),
            (Component::Radial, Component::Circumferential),
        ] {
            let p = Probe {
                force: fd,
                force_at: 0.02,
                response: rd,
                response_at: -0.04,
            };
            let a = theta_mobility(&rest, &p, 5, &th, &f, None).unwrap();
            let c = theta_mobility(&tiny, &p, 5, &th, &f, None).unwrap();
            for j in 0..2 {
                for k in 0..2 {
                    let (x, y) = (a.mobility[j][k], c.mobility[j][k]);
                    assert!((x - y).norm() < 1e-7 * x.norm(), "{fd:?}/{rd:?}: {x} vs {y}");
                }
            }
        }
    }

    #[test]
    fn theta_mobility_of_a_solved_map_is_theta_mobility() {
        let (b, s) = crate::belt::test_support::fig13();
        let p = Probe {
            force: Component::Radial,
            force_at: 0.02,
            response: Component::Circumferential,
            response_at: -0.04,
        };
        let (f, th) = ([35.0, 240.0, 410.0], [0.0, 0.3, 2.0]);
        for speed in [0.0, 20.0] {
            let model = BeltModel::new(&b, &s, speed).unwrap();
            let m = map(&model, &p, &synthesis_orders(&model, 6), &f, None).unwrap();
            let direct = theta_mobility(&model, &p, 6, &th, &f, None).unwrap();
            assert_eq!(theta_mobility_of_map(&model, &p, 6, &th, &m).unwrap(), direct);
            // A map of other orders, or with rows of unequal length, is refused.
            let err = theta_mobility_of_map(&model, &p, 5, &th, &m).unwrap_err().to_string();
            assert!(err.contains("map rows"), "{err}");
            let mut short = m.clone();
            short[1].pop();
            let err = theta_mobility_of_map(&model, &p, 6, &th, &short)
                .unwrap_err()
                .to_string();
            assert!(err.contains("map row length"), "{err}");
        }
    }

    #[test]
    fn grid_excludes_zero_and_includes_fmax() {
        let g = frequency_grid(1000.0, 1.0);
        assert_eq!(g.len(), 1000);
        assert_eq!(g[0], 1.0);
        assert_eq!(g[999], 1000.0);
    }
}
