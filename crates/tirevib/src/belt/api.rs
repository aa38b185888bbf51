//! The entry functions of the belt model: a tyre ([`BeltTyre`]) and its settings
//! ([`BeltSettings`]) in, plain data out ([`MobilityMap`], [`ThetaMobility`], [`PeakRow`],
//! [`ImpulseResponse`]), the rows and grids of `tirevib belt map | mobility | peaks | impulse`.

use super::peaks::{find_peaks_checked, Peak, PeakOptions, GOLDEN_REL_TOL};
use super::sweep::{self, deg, impulse_response, truncation_change, Probe};
use super::{solve, BeltError, BeltModel, BeltParams, BeltSettings, FrequencyContext, SidewallParams, MAX_NMAX};
use crate::grid::Grid;
use crate::input::InputError;
use crate::numerics::diagnostics::{pivot_ratio_limit, Refinement, Warning, WarningKind, TARGET_ACCURACY};
use crate::numerics::C64;
use crate::progress::Progress;
use serde::Serialize;
use std::f64::consts::TAU;

/// The belt and its sidewalls: the two tyre-file sections the belt model needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeltTyre {
    /// The `[belt]` section (Table 1 of the paper).
    pub belt: BeltParams,
    /// The `[sidewall]` section.
    pub sidewall: SidewallParams,
}

impl BeltTyre {
    /// Both sections, validated; the error names the field, its value and the allowed range.
    pub fn new(belt: BeltParams, sidewall: SidewallParams) -> Result<Self, InputError> {
        belt.validate()?;
        sidewall.validate()?;
        Ok(Self { belt, sidewall })
    }

    /// The model at rotation speed Ω \[rad/s\]: damped constants (Eq 74) and the sidewall
    /// arc (Eq 72).
    pub fn model(&self, speed_rad_s: f64) -> Result<BeltModel, BeltError> {
        BeltModel::new(&self.belt, &self.sidewall, speed_rad_s)
    }

    /// The settings checked against this tyre, and the model at their speed.
    fn setup(&self, settings: &BeltSettings) -> Result<BeltModel, BeltError> {
        settings.check(&self.belt)?;
        self.model(settings.get_speed_rad_s())
    }
}

/// The Fourier orders of a map or a θ synthesis up to N: n = 0…N at rest (ĝ(−n) = ±ĝ(n)),
/// −N…N when rotating.
pub fn orders(model: &BeltModel, nmax: u32) -> Vec<i64> {
    let n = nmax as i64;
    if model.belt.speed == 0.0 {
        (0..=n).collect()
    } else {
        (-n..=n).collect()
    }
}

/// The mobility iω ĝ(n, l_r, ω) \[m/s/N\] of one Fourier order n at one frequency f \[Hz\]
/// (one coupled solve, Section 2): the response to the probe's force.
pub fn point_mobility(model: &BeltModel, probe: &Probe, n: i64, f_hz: f64) -> Result<C64, BeltError> {
    let w = TAU * f_hz;
    let ctx = FrequencyContext::new(model, w)?;
    let sol = solve(model, &ctx, n, probe.force, probe.force_at)?;
    Ok(C64::new(0.0, w) * sol.displacement(probe.response, probe.response_at))
}

/// A frequency–wavenumber map: `mobility[(i, k)]` = iω ĝ(n\[i\], l_r, 2π f\[k\]) \[m/s/N\].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MobilityMap {
    /// The orders n (rows).
    pub n: Vec<i64>,
    /// The frequencies \[Hz\] (columns).
    pub f_hz: Vec<f64>,
    /// The mobility, n × f.
    pub mobility: Grid<C64>,
    /// The warnings of the solves' numerical health ([`sweep::map_checked`]): empty when
    /// every coupled system was well conditioned. Not part of the map's own JSON; the CLI
    /// writes it as the top-level `warnings`.
    #[serde(skip)]
    pub warnings: Vec<Warning>,
}

/// The frequency–wavenumber map of the mobility iω ĝ(n, l, ω) (`tirevib belt map`), the
/// transform of Eq (25) without 1/2π, for the orders of [`orders`] up to the settings' N.
pub fn map(
    tyre: &BeltTyre,
    settings: &BeltSettings,
    progress: Option<&dyn Progress>,
) -> Result<MobilityMap, BeltError> {
    let model = tyre.setup(settings)?;
    let n = orders(&model, settings.get_nmax());
    let f_hz = settings.frequencies_hz();
    let (m, warnings) = sweep::map_checked(&model, &settings.probe(), &n, &f_hz, progress)?;
    Ok(MobilityMap {
        n,
        f_hz,
        mobility: Grid::from_rows(m),
        warnings,
    })
}

/// Transfer mobilities at the angles θ with their truncation estimate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ThetaMobility {
    /// The angles θ \[deg\] (rows).
    pub theta_deg: Vec<f64>,
    /// The frequencies \[Hz\] (columns).
    pub f_hz: Vec<f64>,
    /// The mobility at θ \[m/s/N\], (1/2π) Σ_{n=−N..N} iω ĝ(n) e^{inθ}, θ × f.
    pub mobility: Grid<C64>,
    /// The same with the sum truncated at N/2 (rounded down).
    pub mobility_half: Grid<C64>,
    /// Per angle, max over f of |Y_N − Y_{N/2}| / max over f of |Y_N|.
    pub truncation_change: Vec<f64>,
    /// The warnings of the solves' numerical health ([`sweep::theta_mobility_checked`]): empty
    /// when every coupled system was well conditioned (serialised by the CLI as the top-level
    /// `warnings`, not here).
    #[serde(skip)]
    pub warnings: Vec<Warning>,
    /// The N of the sums.
    pub nmax: u32,
    /// How N was chosen.
    pub nmax_selection: NmaxSelection,
}

/// How the N of [`mobility`] was chosen.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "lowercase", tag = "selection")]
pub enum NmaxSelection {
    /// The settings' N, as given.
    Given,
    /// By doubling ([`BeltSettings::auto_nmax`]).
    Auto {
        /// The tolerance on the truncation change (a fraction of the peak).
        tolerance: f64,
        /// The largest N that could be tried.
        cap: u32,
        /// Whether the chosen N meets the tolerance at every angle (false: the cap was reached
        /// first).
        converged: bool,
        /// Each N tried, with its largest truncation change over the angles.
        tried: Vec<(u32, f64)>,
    },
}

impl NmaxSelection {
    /// The note on an automatic choice of N (`None` for N as given), as the command line prints
    /// it on stderr and the Python package warns: the N chosen and its truncation change, or
    /// that the cap missed the tolerance. Options are named as the settings (`nmax`,
    /// `nmax_cap`, `nmax_tolerance`; the command line renames them to its options).
    pub fn note(&self, nmax: u32) -> Option<String> {
        let NmaxSelection::Auto {
            tolerance,
            cap,
            converged,
            tried,
        } = self
        else {
            return None;
        };
        let worst = tried.last().map_or(0.0, |t| t.1);
        let tolerance = percent(*tolerance);
        Some(if *converged {
            format!(
                "N = {nmax} chosen automatically: truncating the sum at N = {} instead changes the mobility by at most {:.2} % of its peak at every theta (tolerance {tolerance} %; give nmax to fix N)",
                nmax / 2,
                100.0 * worst,
            )
        } else {
            format!(
                "N = {nmax} (the automatic choice's cap {cap}) does not meet the tolerance of {tolerance} %: truncating the sum at N = {} changes the mobility by up to {:.1} % of its peak; raise nmax_cap (up to {MAX_NMAX}) or nmax_tolerance",
                nmax / 2,
                100.0 * worst,
            )
        })
    }
}

/// A fraction as a percentage with the digits it needs (0.01 → "1", 1e-6 → "0.0001").
fn percent(fraction: f64) -> String {
    let t = format!("{:.10}", 100.0 * fraction);
    t.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The transfer mobility at the settings' angles θ (`tirevib belt mobility`): the inverse DFT
/// over n = −N…N of the map (Eq 25's inverse).
pub fn mobility(
    tyre: &BeltTyre,
    settings: &BeltSettings,
    progress: Option<&dyn Progress>,
) -> Result<ThetaMobility, BeltError> {
    let model = tyre.setup(settings)?;
    let f_hz = settings.frequencies_hz();
    let theta_deg = settings.get_theta_deg().to_vec();
    let rad: Vec<f64> = theta_deg.iter().map(|&t| deg(t)).collect();
    let probe = settings.probe();
    let changes = |r: &sweep::ThetaMobility| -> Vec<f64> {
        r.mobility
            .iter()
            .zip(&r.mobility_half)
            .map(|(f, h)| truncation_change(f, h))
            .collect()
    };
    let finish = |r: sweep::ThetaMobility, truncation_change, warnings, nmax, nmax_selection| ThetaMobility {
        theta_deg: theta_deg.clone(),
        f_hz: f_hz.clone(),
        mobility: Grid::from_rows(r.mobility),
        mobility_half: Grid::from_rows(r.mobility_half),
        truncation_change,
        warnings,
        nmax,
        nmax_selection,
    };
    let Some(auto) = settings.get_auto_nmax() else {
        let nmax = settings.get_nmax();
        let (r, warnings) = sweep::theta_mobility_checked(&model, &probe, nmax, &rad, &f_hz, progress)?;
        let ch = changes(&r);
        return Ok(finish(r, ch, warnings, nmax, NmaxSelection::Given));
    };
    // Doubling N: the orders of the previous sums are kept, only the new ones are solved; each
    // (n, f) solve is independent, so the sums equal those of N given (bit for bit).
    let mut rows: std::collections::BTreeMap<i64, Vec<C64>> = std::collections::BTreeMap::new();
    let mut nmax = settings.get_nmax();
    let mut tried = Vec::new();
    let mut warnings = Vec::new();
    loop {
        let ns = sweep::synthesis_orders(&model, nmax);
        let new: Vec<i64> = ns.iter().copied().filter(|n| !rows.contains_key(n)).collect();
        let (new_rows, new_warnings) = sweep::map_checked(&model, &probe, &new, &f_hz, progress)?;
        for (n, row) in new.iter().zip(new_rows) {
            rows.insert(*n, row);
        }
        warnings.extend(new_warnings);
        let m: Vec<Vec<C64>> = ns.iter().map(|n| rows[n].clone()).collect();
        let r = sweep::synthesise(&model, &probe, &ns, &m, nmax, &rad, f_hz.len());
        let ch = changes(&r);
        let worst = ch.iter().copied().fold(0.0, f64::max);
        tried.push((nmax, worst));
        let converged = worst <= auto.tolerance;
        if converged || nmax >= auto.cap {
            let selection = NmaxSelection::Auto {
                tolerance: auto.tolerance,
                cap: auto.cap,
                converged,
                tried,
            };
            return Ok(finish(r, ch, warnings, nmax, selection));
        }
        nmax = nmax.saturating_mul(2).min(auto.cap);
    }
}

/// One resonance peak of one Fourier order: a row of `tirevib belt peaks`.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct PeakRow {
    /// The Fourier order n.
    pub n: i64,
    /// Frequency of the maximum of |Y| \[Hz\].
    pub f_hz: f64,
    /// |Y| at the maximum \[m/s/N\].
    pub height: f64,
    /// Lower half-power frequency \[Hz\].
    pub f_lower_hz: Option<f64>,
    /// Upper half-power frequency \[Hz\].
    pub f_upper_hz: Option<f64>,
    /// f_upper − f_lower \[Hz\].
    pub bandwidth_hz: Option<f64>,
    /// Δf / f0, the half-power loss factor of Section 4.2.2.
    pub loss_factor: Option<f64>,
}

impl PeakRow {
    /// The row of a peak of order n.
    pub fn new(n: i64, p: Peak) -> Self {
        Self {
            n,
            f_hz: p.f_hz,
            height: p.height,
            f_lower_hz: p.f_lower_hz,
            f_upper_hz: p.f_upper_hz,
            bandwidth_hz: p.bandwidth_hz,
            loss_factor: p.loss_factor,
        }
    }
}

/// The peaks of |Y(n, f)| given the map `map[i][k]` of the orders `ns` on `f_hz`: each local
/// maximum refined by golden-section search on [`point_mobility`] and its half-power points.
/// A failed solve inside the refinement is NaN in the row (refused by the output check).
pub fn peaks_of_map(model: &BeltModel, probe: &Probe, ns: &[i64], f_hz: &[f64], map: &[Vec<C64>]) -> Vec<PeakRow> {
    peaks_of_map_checked(model, probe, ns, f_hz, map, PeakOptions::default()).0
}

/// [`peaks_of_map`] with the search options, and the warnings of each peak's numerical
/// health: the golden-section refinement stopped at its iteration limit (`not-converged`), the
/// refined maximum fell more than [`TARGET_ACCURACY`] below the grid sample it started from
/// (`bracket-lost`: two maxima within two grid steps), a half-power point's Brent refinement
/// stopped at its limit (`not-converged`), or the coupled 8×8 edge system at the peak
/// frequency has a pivot ratio below [`pivot_ratio_limit`]`(8)` (`ill-conditioned`: an
/// undamped resonance, where |Y| has a pole and the height means nothing).
pub fn peaks_of_map_checked(
    model: &BeltModel,
    probe: &Probe,
    ns: &[i64],
    f_hz: &[f64],
    map: &[Vec<C64>],
    options: PeakOptions,
) -> (Vec<PeakRow>, Vec<Warning>) {
    let mut rows = Vec::new();
    let mut warnings = Vec::new();
    let speed = Some(model.belt.speed);
    for (&n, y) in ns.iter().zip(map) {
        let v: Vec<f64> = y.iter().map(|z| z.norm()).collect();
        let mag = |f: f64| point_mobility(model, probe, n, f).map(|z| z.norm()).unwrap_or(f64::NAN);
        for (p, health) in find_peaks_checked(mag, f_hz, &v, options) {
            let at = |w: Warning| w.at(Some(n), speed, Some(p.f_hz));
            let what = format!("belt peak n = {n} at {} Hz", p.f_hz);
            match health.refinement {
                Refinement::Converged => {}
                Refinement::IterationLimit => warnings.push(at(Warning::new(
                    WarningKind::NotConverged,
                    format!(
                        "{what}: the golden-section refinement stopped at its iteration limit ({}) with the bracket {:.1e} of the frequency wide (tolerance {GOLDEN_REL_TOL:.0e})",
                        options.max_iter, health.bracket_width
                    ),
                    health.bracket_width,
                    GOLDEN_REL_TOL,
                ))),
                Refinement::BracketLost => warnings.push(at(Warning::new(
                    WarningKind::BracketLost,
                    format!(
                        "{what}: the refined maximum is {:.1e} below the grid sample it started from (limit {TARGET_ACCURACY:.0e}): |Y| has two maxima within two grid steps, the peak reported may not be the highest; lower --df",
                        health.shortfall
                    ),
                    health.shortfall,
                    TARGET_ACCURACY,
                ))),
            }
            if health.half_power_not_converged > 0 {
                warnings.push(at(Warning::new(
                    WarningKind::NotConverged,
                    format!(
                        "{what}: the refinement of {} half-power point(s) stopped at its iteration limit; left out (bandwidth and loss factor missing)",
                        health.half_power_not_converged
                    ),
                    health.half_power_not_converged as f64,
                    0.0,
                )));
            }
            let limit = pivot_ratio_limit(8);
            let ratio = peak_pivot_ratio(model, probe, n, p.f_hz);
            warnings.extend(
                Warning::below(WarningKind::IllConditioned, ratio, limit, || {
                    format!(
                        "{what}: the coupled 8x8 edge system at the peak is ill-conditioned (pivot ratio {ratio:.1e}, limit {limit:.1e}): the height and the half-power band may have fewer than 6 significant digits (an undamped resonance?)"
                    )
                })
                .map(at),
            );
            rows.push(PeakRow::new(n, p));
        }
    }
    (rows, warnings)
}

/// The pivot ratio of the coupled solve of order n at f \[Hz\] (NaN when the solve fails:
/// flagged as ill-conditioned).
fn peak_pivot_ratio(model: &BeltModel, probe: &Probe, n: i64, f_hz: f64) -> f64 {
    FrequencyContext::new(model, TAU * f_hz)
        .and_then(|ctx| solve(model, &ctx, n, probe.force, probe.force_at))
        .map(|sol| sol.pivot_ratio())
        .unwrap_or(f64::NAN)
}

/// The resonance peaks of the settings' orders n (`tirevib belt peaks`): location, height,
/// half-power band and loss factor of each local maximum of |Y(n, f)| on the grid.
pub fn peaks(tyre: &BeltTyre, settings: &BeltSettings) -> Result<Vec<PeakRow>, BeltError> {
    Ok(peaks_checked(tyre, settings)?.0)
}

/// [`peaks`] and the warnings of each peak's numerical health ([`peaks_of_map_checked`]).
pub fn peaks_checked(tyre: &BeltTyre, settings: &BeltSettings) -> Result<(Vec<PeakRow>, Vec<Warning>), BeltError> {
    let model = tyre.setup(settings)?;
    let (probe, ns, f_hz) = (settings.probe(), settings.get_n(), settings.frequencies_hz());
    let m = sweep::map(&model, &probe, ns, &f_hz, None)?;
    Ok(peaks_of_map_checked(
        &model,
        &probe,
        ns,
        &f_hz,
        &m,
        PeakOptions::default(),
    ))
}

/// Velocity impulse responses at the angles θ.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ImpulseResponse {
    /// The angles θ \[deg\] (rows).
    pub theta_deg: Vec<f64>,
    /// The times t \[s\] (columns), 0, Δt, …, with Δt = 1/(2 K Δf).
    pub t_s: Vec<f64>,
    /// The velocity per unit impulse \[m/s per N s\], θ × t.
    pub velocity: Grid<f64>,
}

/// The velocity impulse response at the settings' angles θ (`tirevib belt impulse`): the
/// inverse FFT of the transfer mobility over f = Δf…f_max (see
/// [`sweep::impulse_response`]).
pub fn impulse(
    tyre: &BeltTyre,
    settings: &BeltSettings,
    progress: Option<&dyn Progress>,
) -> Result<ImpulseResponse, BeltError> {
    Ok(impulse_of(&mobility(tyre, settings, progress)?, settings.get_df_hz()))
}

/// The impulse responses of transfer mobilities computed on the grid Δf, 2Δf, … (`df_hz`).
pub fn impulse_of(mobility: &ThetaMobility, df_hz: f64) -> ImpulseResponse {
    let mut t_s = Vec::new();
    let mut rows = Vec::new();
    for y in mobility.mobility.rows() {
        let (t, v) = impulse_response(y, df_hz);
        t_s = t;
        rows.push(v);
    }
    ImpulseResponse {
        theta_deg: mobility.theta_deg.clone(),
        t_s,
        velocity: Grid::from_rows(rows),
    }
}
