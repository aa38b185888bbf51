//! Belt + sidewall identification from measured mobilities (the belt paper's Section 4.2 as a
//! pipeline, then a global bounded Levenberg–Marquardt refinement).
//!
//! **Global fit.** Residuals are the complex logarithm of model over measured mobility,
//! `ln(Y_model/Y_measured)` = Δ ln|Y| + iΔ arg Y, at every measured angle, axial position and
//! frequency (real and imaginary parts as two residuals: log-magnitude in nepers and phase in
//! radians, the phase difference wrapped by the principal logarithm). The model mobility at θ is
//! the synthesis `(1/2π) Σ_{n=−N..N} iω ĝ(n) e^{inθ}` of `tirevib belt mobility` (tyre at rest,
//! ĝ(−n) = ±ĝ(n)); one coupled solve per (n, f) and force serves every response direction and
//! position. Cells that vanish by symmetry (one circumferential component at θ = 0 or 180°) are
//! left out.
//!
//! **Stages** (Section 4.2), each fitting a few parameters to one feature, in the paper's order:
//! 1. `circumferential_stiffness` (4.2.1): k_θ from the n = 0 circumferential peak by Eq (85)
//!    (rigid-rotation limit Eq 86), η_θ from its half-power width;
//! 2. `loss_factors` (4.2.2): η_a = η_b = η_as = η_bs = the median half-power bandwidth Δf/f0 of
//!    the radial n = 0 and n = 1 peaks;
//! 3. `bending_stiffness` (4.2.3): the bending-branch resonances of the radial components
//!    n = 9..15 (the lowest peak of each with both half-power points and at least half the
//!    component's maximum, so that ripples of measurement noise are not taken for peaks);
//!    b22 by least squares on Eq (75) through them ([`eq75_b22`]), kept as the start when it
//!    is closer than the current value, then b22 by the full model on those components near
//!    their peaks (Eq 75 leaves out the sidewalls' radial foundation, which at n ≈ 10 adds
//!    about as much stiffness as b22 does);
//! 4. `breathing` (4.2.4): a22 from the n = 0 breathing peak by Eq (93), then a22 and η_a by the
//!    full model on the n = 0 component near that peak;
//! 5. `sidewall_radius` (4.2.5): R_s and η_bs by the full model on the n = 1 component near the
//!    bounce peak;
//! 6. `sidewall_mass` (4.2.5): the sidewall mass scale on the n = 1 and 2 components;
//! 7. `anisotropy` (4.2.6): b11, a11, a12 on the n = 0 and 1 components.
//!
//! Stages 1–2 are closed forms on measured peaks; 3–4 start from a closed form and refine by
//! the full model; 5–7 are small least-squares fits on the Fourier components of the
//! radial/radial data (mirror + DFT of Section 3.3). A stage whose data are missing is skipped
//! with a note. A stage whose feature is poorly determined by the data — a peak within 1.5
//! frequency steps of the band's edge, a half-power bandwidth narrower than the frequency step,
//! a fit window with fewer than [`MIN_STAGE_FREQUENCIES`] frequencies, Eq (75) through a single
//! order — adds an `ill-determined` warning ([`BeltFit::warnings`]).

use super::csv::MobilityPoint;
use super::fit::{fit, Fitted};
use super::fourier::{components, group, MeasuredSet};
use super::params::{get, parse_list, set, FitParam};
use crate::belt::closed_form::{AzimuthalBelt, BreathingBelt};
use crate::belt::peaks::{find_peaks, Peak};
use crate::belt::{solve, BeltModel, Component, FrequencyContext};
use crate::input::{InputError, Num, Sig};
use crate::numerics::diagnostics::{Warning, WarningKind};
use crate::numerics::lsq::LsqOptions;
use crate::numerics::C64;
use crate::tyre::Tyre;
use rayon::prelude::*;
use serde::Serialize;
use std::f64::consts::TAU;

/// Measured mobilities, grouped into complete θ × f grids.
#[derive(Debug, Clone)]
pub struct BeltData {
    /// The complete θ × f grids, one per (force, force position, response, response position).
    pub sets: Vec<MeasuredSet>,
    /// The data file's name, for messages.
    pub origin: String,
}

fn err(origin: &str, message: String) -> InputError {
    InputError::Parse {
        origin: origin.to_string(),
        message,
    }
}

impl BeltData {
    /// Group and check measured points against the start tyre (positions on the belt, more
    /// than one frequency, a complete grid per set).
    pub fn new(points: &[MobilityPoint], origin: &str, tyre: &Tyre) -> Result<Self, InputError> {
        let half = 0.5 * tyre.belt()?.0.width;
        for p in points {
            for (what, l) in [("l_m", p.l_m), ("force_l_m", p.force_l_m)] {
                if l.abs() > half * (1.0 + 1e-12) {
                    let hint = if l.abs() > 1.0 {
                        " — millimetres? give metres"
                    } else {
                        ""
                    };
                    return Err(err(
                        origin,
                        format!(
                            "line {}: {what} = {} m is off the belt: allowed [-{}, {}] m (belt.width = {} m){hint}",
                            p.line,
                            Num(l),
                            Num(half),
                            Num(half),
                            Num(2.0 * half)
                        ),
                    ));
                }
            }
        }
        let sets = group(points, origin)?;
        for s in &sets {
            if s.f_hz.len() < 2 {
                return Err(err(
                    origin,
                    format!(
                        "the {} has a single frequency (f_hz = {}); a fit needs a frequency range",
                        s.label(),
                        Num(s.f_hz[0])
                    ),
                ));
            }
            for (j, row) in s.y.iter().enumerate() {
                let structural = s.parity() < 0.0 && (s.theta_deg[j] < 1e-9 || (s.theta_deg[j] - 180.0).abs() < 1e-9);
                if !structural && row.iter().any(|z| z.norm() == 0.0) {
                    return Err(err(
                        origin,
                        format!(
                            "the {} has a zero mobility at theta_deg = {} (no phase or log-magnitude to fit)",
                            s.label(),
                            Num(s.theta_deg[j])
                        ),
                    ));
                }
            }
        }
        Ok(BeltData {
            sets,
            origin: origin.to_string(),
        })
    }

    /// Number of measured values.
    pub fn len(&self) -> usize {
        self.sets.iter().map(|s| s.theta_deg.len() * s.f_hz.len()).sum()
    }

    /// Whether there are no measured values.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Whether any set has a circumferential force or response.
    pub fn has_circumferential(&self) -> bool {
        self.sets
            .iter()
            .any(|s| s.force == Component::Circumferential || s.response == Component::Circumferential)
    }
}

/// Sets sharing one force (direction, position) and one frequency grid: one solve per (n, f).
fn force_groups(sets: &[MeasuredSet]) -> Vec<Vec<usize>> {
    let mut out: Vec<Vec<usize>> = Vec::new();
    for (i, s) in sets.iter().enumerate() {
        match out.iter_mut().find(|g| {
            let t = &sets[g[0]];
            t.force == s.force && (t.force_l_m - s.force_l_m).abs() < 1e-12 && t.f_hz == s.f_hz
        }) {
            Some(g) => g.push(i),
            None => out.push(vec![i]),
        }
    }
    out
}

/// Model Fourier components iω ĝ(n, l, f) for n = 0..=nmax of every set: `out[set][n][k]`.
pub fn model_components(tyre: &Tyre, sets: &[MeasuredSet], nmax: u32) -> Result<Vec<Vec<Vec<C64>>>, crate::Error> {
    let (b, s) = tyre.belt()?;
    let model = BeltModel::new(b, s, 0.0)?;
    let mut out: Vec<Vec<Vec<C64>>> = sets
        .iter()
        .map(|st| vec![vec![C64::new(0.0, 0.0); st.f_hz.len()]; nmax as usize + 1])
        .collect();
    for g in force_groups(sets) {
        let first = &sets[g[0]];
        let cols: Vec<Vec<Vec<C64>>> = first
            .f_hz
            .par_iter()
            .map(|&f| -> Result<Vec<Vec<C64>>, crate::Error> {
                let w = TAU * f;
                let ctx = FrequencyContext::new(&model, w)?;
                let iw = C64::new(0.0, w);
                let mut per_set = vec![Vec::with_capacity(nmax as usize + 1); g.len()];
                for n in 0..=nmax as i64 {
                    let sol = solve(&model, &ctx, n, first.force, first.force_l_m)?;
                    for (q, &si) in g.iter().enumerate() {
                        per_set[q].push(iw * sol.displacement(sets[si].response, sets[si].l_m));
                    }
                }
                Ok(per_set)
            })
            .collect::<Result<_, _>>()?;
        for (q, &si) in g.iter().enumerate() {
            for (k, col) in cols.iter().enumerate() {
                for (n, v) in col[q].iter().enumerate() {
                    out[si][n][k] = *v;
                }
            }
        }
    }
    Ok(out)
}

/// Model mobilities at the measured angles of every set: `out[set][j][k]`.
pub fn model_mobilities(tyre: &Tyre, sets: &[MeasuredSet], nmax: u32) -> Result<Vec<Vec<Vec<C64>>>, crate::Error> {
    let comps = model_components(tyre, sets, nmax)?;
    Ok(sets
        .iter()
        .zip(&comps)
        .map(|(s, c)| synthesize(c, &s.theta_deg, s.parity()))
        .collect())
}

/// `(1/2π) Σ_{n=−N..N} ĝ(n) e^{inθ}` with ĝ(−n) = parity·ĝ(n), at angles in degrees.
pub fn synthesize(c: &[Vec<C64>], theta_deg: &[f64], parity: f64) -> Vec<Vec<C64>> {
    let nf = c.first().map_or(0, Vec::len);
    theta_deg
        .iter()
        .map(|&t| {
            let th = t.to_radians();
            let w: Vec<C64> = (0..c.len())
                .map(|n| {
                    if n == 0 {
                        C64::new(1.0, 0.0)
                    } else if parity > 0.0 {
                        C64::new(2.0 * (n as f64 * th).cos(), 0.0)
                    } else {
                        C64::new(0.0, 2.0 * (n as f64 * th).sin())
                    }
                })
                .collect();
            (0..nf)
                .map(|k| c.iter().zip(&w).map(|(cn, wn)| cn[k] * wn).sum::<C64>() / TAU)
                .collect()
        })
        .collect()
}

fn log_ratio(model: C64, meas: C64, out: &mut Vec<f64>) {
    let z = (model / meas).ln();
    out.push(z.re);
    out.push(z.im);
}

/// The global residuals ln(Y_model/Y_measured) (re, im) over every measured cell.
pub fn global_residuals(tyre: &Tyre, data: &BeltData, nmax: u32) -> Option<Vec<f64>> {
    let y = model_mobilities(tyre, &data.sets, nmax).ok()?;
    let mut out = Vec::with_capacity(2 * data.len());
    for (s, ys) in data.sets.iter().zip(&y) {
        for (j, row) in s.y.iter().enumerate() {
            if s.parity() < 0.0 && (s.theta_deg[j] < 1e-9 || (s.theta_deg[j] - 180.0).abs() < 1e-9) {
                continue;
            }
            for (k, &meas) in row.iter().enumerate() {
                log_ratio(ys[j][k], meas, &mut out);
            }
        }
    }
    out.iter().all(|v| v.is_finite()).then_some(out)
}

/// RMS of a residual vector (per complex cell: √(mean(Δln|Y|² + Δφ²)) over cells).
fn rms(r: &[f64]) -> f64 {
    if r.is_empty() {
        return 0.0;
    }
    (r.iter().map(|v| v * v).sum::<f64>() / (r.len() / 2).max(1) as f64).sqrt()
}

/// The Fourier components of one measured set: components[n][k] (order n, frequency k).
type Components = Vec<Vec<C64>>;

/// Measured Fourier components of the radial/radial sets: (set index, components[n][k]).
fn measured_radial_components(data: &BeltData) -> Result<Vec<(usize, Components)>, InputError> {
    let mut out = Vec::new();
    for (i, s) in data.sets.iter().enumerate() {
        if s.force == Component::Radial && s.response == Component::Radial {
            out.push((i, components(s, &data.origin)?));
        }
    }
    Ok(out)
}

/// Index of the radial/radial set nearest the belt centre (force and response), if any.
pub(crate) fn central_radial(data: &BeltData) -> Option<usize> {
    let key = |i: usize| data.sets[i].l_m.abs() + data.sets[i].force_l_m.abs();
    (0..data.sets.len())
        .filter(|&i| data.sets[i].force == Component::Radial && data.sets[i].response == Component::Radial)
        .min_by(|&a, &b| key(a).total_cmp(&key(b)))
}

fn peaks_of(f: &[f64], y: &[C64]) -> Vec<Peak> {
    let vals: Vec<f64> = y.iter().map(|z| z.norm()).collect();
    // Between samples, |Y| by linear interpolation of the complex values (measured data have
    // no continuous model).
    let mag = |x: f64| {
        let k = f.partition_point(|&v| v < x).clamp(1, f.len() - 1);
        let t = (x - f[k - 1]) / (f[k] - f[k - 1]);
        (y[k - 1] * (1.0 - t) + y[k] * t).norm()
    };
    find_peaks(mag, f, &vals)
}

/// A tyre-file value changed by a stage.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct StageChange {
    /// Tyre-file field (`belt.a22`).
    pub name: String,
    /// Value before the stage (tyre-file unit).
    pub before: f64,
    /// Value after the stage (tyre-file unit).
    pub after: f64,
}

/// One stage of the pipeline: what it matched and the global residual after it.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct StageReport {
    /// `circumferential_stiffness`, `loss_factors`, `bending_stiffness`, `breathing`,
    /// `sidewall_radius`, `sidewall_mass`, `anisotropy`, or `global`.
    pub stage: String,
    /// The feature matched (`n = 0 breathing peak at 376.0 Hz`) or why the stage was skipped.
    pub feature: String,
    /// Whether the stage was skipped (no data, or its fit failed; `feature` says why).
    pub skipped: bool,
    /// The tyre-file values the stage changed.
    pub changes: Vec<StageChange>,
    /// RMS of ln(Y_model/Y_measured) over all measured cells after this stage.
    pub residual_rms: f64,
}

/// Which pipeline `identify belt` runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stages {
    /// The paper's stages only.
    Paper,
    /// Only the global fit of the `--fit` list from the start tyre.
    Global,
    /// The stages, then the global fit.
    Both,
}

crate::input::named!(Stages { "paper" => Paper, "global" => Global, "both" => Both });

/// The result of `identify belt`.
#[derive(Debug, Clone)]
pub struct BeltFit {
    /// The identified tyre.
    pub tyre: Tyre,
    /// One report per stage run, in order (the global fit last).
    pub stages: Vec<StageReport>,
    /// The global fit (for `--stages paper`: the standard errors at the staged values, no step).
    pub global: Fitted,
    /// RMS of ln(Y_model/Y_measured) over all measured cells for the start tyre.
    pub start_residual_rms: f64,
    /// The same for the identified tyre.
    pub final_residual_rms: f64,
    /// The warnings of the stages (poorly determined features) followed by those of the
    /// global fit ([`Fitted::warnings`]).
    pub warnings: Vec<Warning>,
}

/// A stage's fit window needs at least this many measured frequencies.
pub const MIN_STAGE_FREQUENCIES: usize = 5;

/// b22 by least squares on Eq (75), M ω² = b22 k⁴ + t_i k² with k = n/R, through measured
/// bending-branch peaks (n, f \[Hz\]): b22 = Σ k⁴ (M ω² − t_i k²) / Σ k⁸; `None` without peaks
/// or when the peaks lie below the tension's branch (b22 ≤ 0).
pub fn eq75_b22(mass_per_area: f64, radius: f64, tension: f64, peaks: &[(u32, f64)]) -> Option<f64> {
    let (mut num, mut den) = (0.0, 0.0);
    for &(n, f_hz) in peaks {
        let k = f64::from(n) / radius;
        let w = TAU * f_hz;
        num += k.powi(4) * (mass_per_area * w * w - tension * k * k);
        den += k.powi(8);
    }
    (den > 0.0 && num > 0.0).then(|| num / den)
}

/// The default parameters of the global fit: the ones the stages set (k_θ, η_θ only with
/// circumferential data).
pub fn default_fit(data: &BeltData) -> String {
    let mut v = vec![
        "belt.a22",
        "belt.b22",
        "belt.b11",
        "sidewall.radius",
        "sidewall.mass_scale",
        "belt.eta_a",
        "belt.eta_b",
        "sidewall.eta_bs",
    ];
    if data.has_circumferential() {
        v.extend(["sidewall.k_theta", "sidewall.eta_theta"]);
    }
    v.join(",")
}

struct Pipeline<'a> {
    data: &'a BeltData,
    nmax: u32,
    tyre: Tyre,
    reports: Vec<StageReport>,
    warnings: Vec<Warning>,
}

impl Pipeline<'_> {
    fn residual(&self, t: &Tyre) -> f64 {
        global_residuals(t, self.data, self.nmax).map_or(f64::INFINITY, |r| rms(&r))
    }

    fn record(&mut self, stage: &str, feature: String, names: &[&str], new: Option<Tyre>) -> Result<(), InputError> {
        let skipped = new.is_none();
        let mut changes = Vec::new();
        if let Some(t) = new {
            for n in names {
                changes.push(StageChange {
                    name: n.to_string(),
                    before: get(&self.tyre, n)?,
                    after: get(&t, n)?,
                });
            }
            self.tyre = t;
        }
        let residual_rms = self.residual(&self.tyre);
        self.reports.push(StageReport {
            stage: stage.into(),
            feature,
            skipped,
            changes,
            residual_rms,
        });
        Ok(())
    }

    /// Record a fitted stage, or the stage skipped with the fit's error.
    fn record_fit(
        &mut self,
        stage: &str,
        feature: String,
        names: &[&str],
        t: Result<Tyre, InputError>,
    ) -> Result<(), InputError> {
        match t {
            Ok(t) => self.record(stage, feature, names, Some(t)),
            Err(e) => self.record(stage, format!("skipped: {feature}: {e}"), &[], None),
        }
    }

    fn warn(&mut self, stage: &str, message: String, value: f64, limit: f64, n: Option<i64>, f_hz: Option<f64>) {
        self.warnings.push(
            Warning::new(
                WarningKind::IllDetermined,
                format!("identify belt stage {stage}: {message}"),
                value,
                limit,
            )
            .at(n, None, f_hz),
        );
    }

    /// Warnings of a peak a stage uses: within 1.5 frequency steps of the band's edge (a
    /// maximum on the last inner grid point, which the refinement may move a little inwards,
    /// does not show where the peak is), or a half-power bandwidth narrower than the step.
    fn check_peak(&mut self, stage: &str, what: &str, n: Option<i64>, pk: &Peak, f: &[f64]) {
        let k = f.partition_point(|&v| v < pk.f_hz).clamp(1, f.len() - 1);
        let df = f[k] - f[k - 1];
        let (lo, hi) = (f[0], f[f.len() - 1]);
        let near = 1.5 * df;
        if pk.f_hz <= lo + near || pk.f_hz >= hi - near {
            let edge = if pk.f_hz <= lo + near { lo } else { hi };
            self.warn(
                stage,
                format!(
                    "the {what} at {} Hz lies within 1.5 frequency steps (step {} Hz) of the edge {} Hz of the measured band: its frequency and width are not determined",
                    Sig(pk.f_hz),
                    Sig(df),
                    Sig(edge)
                ),
                pk.f_hz,
                edge,
                n,
                Some(pk.f_hz),
            );
        }
        if let Some(bw) = pk.bandwidth_hz.filter(|&bw| bw < df) {
            self.warn(
                stage,
                format!(
                    "the {what} at {} Hz has a half-power bandwidth {} Hz narrower than the frequency step {} Hz: its loss factor is not resolved",
                    Sig(pk.f_hz),
                    Sig(bw),
                    Sig(df)
                ),
                bw,
                df,
                n,
                Some(pk.f_hz),
            );
        }
    }

    /// A small least-squares stage on Fourier components from `start`: parameters `names`,
    /// components `ns` of the radial/radial sets within the band [flo, fhi] Hz. A window with fewer
    /// than [`MIN_STAGE_FREQUENCIES`] frequencies adds a warning.
    fn component_fit(
        &mut self,
        stage: &str,
        start: &Tyre,
        comps: &[(usize, Vec<Vec<C64>>)],
        names: &str,
        ns: &[usize],
        (flo, fhi): (f64, f64),
    ) -> Result<Tyre, InputError> {
        let params: Vec<FitParam> = parse_list(start, names)?;
        let sets: Vec<MeasuredSet> = comps.iter().map(|(i, _)| self.data.sets[*i].clone()).collect();
        let inside = sets
            .first()
            .map_or(0, |s| s.f_hz.iter().filter(|&&fk| fk >= flo && fk <= fhi).count());
        if inside < MIN_STAGE_FREQUENCIES {
            self.warn(
                stage,
                format!(
                    "only {inside} measured frequencies within [{}, {}] Hz (fewer than {MIN_STAGE_FREQUENCIES}): the fit of {names} is poorly determined",
                    Sig(flo),
                    Sig(fhi)
                ),
                inside as f64,
                MIN_STAGE_FREQUENCIES as f64,
                None,
                None,
            );
        }
        let nmax = *ns.iter().max().unwrap_or(&0) as u32;
        let resid = |t: &Tyre| -> Option<Vec<f64>> {
            let mc = model_components(t, &sets, nmax).ok()?;
            let mut out = Vec::new();
            for (q, (_, meas)) in comps.iter().enumerate() {
                let f = &sets[q].f_hz;
                for &n in ns {
                    if n >= meas.len() {
                        continue;
                    }
                    for (k, &fk) in f.iter().enumerate() {
                        if fk >= flo && fk <= fhi && meas[n][k].norm() > 0.0 {
                            log_ratio(mc[q][n][k], meas[n][k], &mut out);
                        }
                    }
                }
            }
            out.iter().all(|v| v.is_finite()).then_some(out)
        };
        let opts = LsqOptions {
            max_iterations: 30,
            cost_tolerance: 1e-8,
            ..LsqOptions::default()
        };
        Ok(fit(start, &params, resid, opts)?.tyre)
    }
}

/// Run the pipeline on measured data from the start tyre. `fit_list` names the fields of the
/// global fit; `None` means [`default_fit`] plus every field a stage changed.
pub fn identify_belt(
    start: &Tyre,
    data: &BeltData,
    fit_list: Option<&str>,
    stages: Stages,
    nmax: u32,
) -> Result<BeltFit, crate::Error> {
    let mut p = Pipeline {
        data,
        nmax,
        tyre: start.clone(),
        reports: Vec::new(),
        warnings: Vec::new(),
    };
    let start_residual_rms = global_residuals(start, data, nmax).map(|r| rms(&r)).ok_or_else(|| {
        err(
            &data.origin,
            "the start tyre cannot be evaluated at the measured frequencies".into(),
        )
    })?;
    if stages != Stages::Global {
        run_stages(&mut p)?;
    }
    // The global fit; for `paper` no step is taken, only the standard errors at the staged
    // values are computed.
    // Without an explicit list the global fit refines every field the stages changed, plus
    // the default list.
    let list = match fit_list {
        Some(l) => l.to_string(),
        None => {
            let mut names: Vec<String> = default_fit(data).split(',').map(str::to_string).collect();
            for c in p.reports.iter().flat_map(|r| &r.changes) {
                if !names.contains(&c.name) {
                    names.push(c.name.clone());
                }
            }
            names.join(",")
        }
    };
    let params = parse_list(&p.tyre, &list)?;
    let opts = LsqOptions {
        max_iterations: if stages == Stages::Paper { 0 } else { 60 },
        cost_tolerance: 1e-9,
        ..LsqOptions::default()
    };
    let mut global = fit(&p.tyre, &params, |t: &Tyre| global_residuals(t, data, nmax), opts)?;
    for q in global.params.iter_mut() {
        q.start = get(start, &q.name)?;
    }
    if stages != Stages::Paper {
        let names: Vec<&str> = params.iter().map(|q| q.name).collect();
        let feature = format!("ln(Y_model/Y_measured) over {} measured values", data.len());
        p.record("global", feature, &names, Some(global.tyre.clone()))?;
    }
    let final_residual_rms = p.residual(&p.tyre);
    let mut warnings = p.warnings;
    warnings.extend(global.warnings.iter().cloned());
    Ok(BeltFit {
        tyre: p.tyre,
        stages: p.reports,
        global,
        start_residual_rms,
        final_residual_rms,
        warnings,
    })
}

fn run_stages(p: &mut Pipeline<'_>) -> Result<(), crate::Error> {
    let data = p.data;
    // 1. Circumferential stiffness (Eqs 85–86) from the n = 0 circumferential peak.
    let circ = data
        .sets
        .iter()
        .find(|s| s.force == Component::Circumferential && s.response == Component::Circumferential);
    match circ {
        Some(s) => {
            // n = 0 component when the angles allow, else the point mobility at θ = 0.
            let (y, what) = match components(s, &data.origin) {
                Ok(c) => (c[0].clone(), "n = 0 circumferential component"),
                Err(_) => (s.y[0].clone(), "circumferential point mobility"),
            };
            let pk = peaks_of(&s.f_hz, &y).into_iter().next();
            match pk {
                Some(pk) => {
                    p.check_peak("circumferential_stiffness", what, Some(0), &pk, &s.f_hz);
                    let (b, sw) = p.tyre.belt()?;
                    let model = BeltModel::new(b, sw, 0.0)?;
                    let az = AzimuthalBelt::new(b, sw, model.belt.si.re);
                    let k = az.k_theta_for_frequency(pk.f_hz)?;
                    let mut names = vec!["sidewall.k_theta"];
                    let mut vals = vec![k];
                    if let Some(eta) = pk.loss_factor {
                        names.push("sidewall.eta_theta");
                        vals.push(eta);
                    }
                    let t = set(&p.tyre, &names, &vals)?;
                    let feature = format!("lowest peak of the {what} at {:.2} Hz (Eq 85)", pk.f_hz);
                    p.record("circumferential_stiffness", feature, &names, Some(t))?;
                }
                None => p.record(
                    "circumferential_stiffness",
                    "skipped: no peak in the circumferential data".into(),
                    &[],
                    None,
                )?,
            }
        }
        None => p.record(
            "circumferential_stiffness",
            "skipped: no circumferential force with circumferential response in the data".into(),
            &[],
            None,
        )?,
    }
    let comps = measured_radial_components(data)?;
    let Some(c0) = central_radial(data).and_then(|i| comps.iter().position(|(j, _)| *j == i)) else {
        for st in [
            "loss_factors",
            "bending_stiffness",
            "breathing",
            "sidewall_radius",
            "sidewall_mass",
            "anisotropy",
        ] {
            p.record(
                st,
                "skipped: no radial force with radial response in the data".into(),
                &[],
                None,
            )?;
        }
        return Ok(());
    };
    let f = data.sets[comps[c0].0].f_hz.clone();
    let cc = &comps[c0].1;
    let kmax = cc.len() - 1;
    // 2. Loss factors: median half-power bandwidth of the n = 0, 1 peaks.
    let mut etas: Vec<f64> = Vec::new();
    for n in [0usize, 1] {
        for pk in peaks_of(&f, &cc[n]) {
            if let Some(e) = pk.loss_factor.filter(|e| *e > 0.0 && *e < 1.0) {
                p.check_peak("loss_factors", &format!("radial n = {n} peak"), Some(n as i64), &pk, &f);
                etas.push(e);
            }
        }
    }
    etas.sort_by(f64::total_cmp);
    let names = ["belt.eta_a", "belt.eta_b", "sidewall.eta_as", "sidewall.eta_bs"];
    if etas.is_empty() {
        p.record(
            "loss_factors",
            "skipped: no radial n = 0 or 1 peak with both half-power points".into(),
            &[],
            None,
        )?;
    } else {
        let eta = etas[etas.len() / 2];
        let t = set(&p.tyre, &names, &[eta; 4])?;
        let feature = format!(
            "median half-power bandwidth of {} radial n = 0, 1 peaks: {:.4}",
            etas.len(),
            eta
        );
        p.record("loss_factors", feature, &names, Some(t))?;
    }
    // 3. b22 from the bending branch, n = 9..15: the lowest resonance of each component (both
    // half-power points, at least half the component's maximum: measurement noise makes
    // ripples that are local maxima too), Eq (75) through them, then the full model.
    let (b, _) = p.tyre.belt()?;
    let (m, r) = (b.mass_per_area, b.radius);
    let ti = b.circumferential_tension.unwrap_or(b.pressure * r);
    let mut branch: Vec<(u32, Peak)> = Vec::new();
    for (n, comp) in cc.iter().enumerate().take(16).skip(9) {
        let pks = peaks_of(&f, comp);
        let top = pks.iter().map(|q| q.height).fold(0.0, f64::max);
        if let Some(pk) = pks
            .into_iter()
            .find(|q| q.loss_factor.is_some() && q.height >= 0.5 * top)
        {
            branch.push((n as u32, pk));
        }
    }
    let fmax = *f.last().unwrap_or(&0.0);
    if branch.is_empty() {
        p.record(
            "bending_stiffness",
            format!(
                "skipped: no resonance (both half-power points, at least half the component's maximum) in the radial n = 9..15 components (components up to n = {kmax}, f up to {} Hz)",
                Num(fmax)
            ),
            &[],
            None,
        )?;
    } else {
        for (n, pk) in &branch {
            p.check_peak(
                "bending_stiffness",
                &format!("radial n = {n} peak"),
                Some(i64::from(*n)),
                pk,
                &f,
            );
        }
        if branch.len() == 1 {
            let (n, pk) = &branch[0];
            p.warn(
                "bending_stiffness",
                format!("Eq (75) through a single order (n = {n}): b22 rests on one peak"),
                1.0,
                2.0,
                Some(i64::from(*n)),
                Some(pk.f_hz),
            );
        }
        let nf: Vec<(u32, f64)> = branch.iter().map(|(n, pk)| (*n, pk.f_hz)).collect();
        let eq75 = eq75_b22(m, r, ti, &nf);
        let mut from = p.tyre.clone();
        let mut kept = false;
        if let Some(v) = eq75 {
            if let Ok(t) = set(&p.tyre, &["belt.b22"], &[v]) {
                if p.residual(&t) < p.residual(&p.tyre) {
                    from = t;
                    kept = true;
                }
            }
        }
        let ns: Vec<usize> = branch.iter().map(|(n, _)| *n as usize).collect();
        let flo = 0.85 * branch.iter().map(|(_, pk)| pk.f_hz).fold(f64::INFINITY, f64::min);
        let fhi = 1.15 * branch.iter().map(|(_, pk)| pk.f_hz).fold(0.0, f64::max);
        let list: Vec<String> = branch.iter().map(|(n, pk)| format!("{n}: {:.1}", pk.f_hz)).collect();
        let eq = match eq75 {
            Some(v) => format!(
                "Eq (75) gives b22 = {v:.4} N m ({})",
                if kept {
                    "kept as the start"
                } else {
                    "not closer than the current value"
                }
            ),
            None => "Eq (75) gives no b22 > 0".to_string(),
        };
        let feature = format!(
            "bending-branch peaks n = {} Hz; {eq}; then the full model on these components within [{:.1}, {:.1}] Hz",
            list.join(", "),
            flo,
            fhi
        );
        let t = p.component_fit("bending_stiffness", &from, &comps, "belt.b22", &ns, (flo, fhi));
        p.record_fit("bending_stiffness", feature, &["belt.b22"], t)?;
    }
    // 4. Breathing: Eq (93), then the full model on n = 0 near the peak.
    let pk0 = peaks_of(&f, &cc[0])
        .into_iter()
        .max_by(|a, b| a.height.total_cmp(&b.height));
    match pk0 {
        Some(pk) => {
            p.check_peak("breathing", "n = 0 breathing peak", Some(0), &pk, &f);
            let (b, _) = p.tyre.belt()?;
            let bb = BreathingBelt {
                radius: b.radius,
                mass_per_area: b.mass_per_area,
                pressure: b.pressure,
                a11: b.a11,
                a12: b.a12,
                a22: b.a22,
            };
            let a22 = bb.a22_for_frequency(pk.f_hz);
            // Eq (93) neglects the sidewall impedance: keep its estimate only if the full model
            // is not already closer (the measured peak includes the sidewall mass).
            let eq93 = set(&p.tyre, &["belt.a22"], &[a22])?;
            let start = if p.residual(&eq93) < p.residual(&p.tyre) {
                eq93
            } else {
                p.tyre.clone()
            };
            let names = ["belt.a22", "belt.eta_a"];
            let fitted = p.component_fit(
                "breathing",
                &start,
                &comps,
                &names.join(","),
                &[0],
                (0.7 * pk.f_hz, 1.3 * pk.f_hz),
            );
            let t = fitted.unwrap_or(start);
            let feature = format!(
                "n = 0 breathing peak at {:.2} Hz (Eq 93: a22 = {:.4e} N/m, then the full model)",
                pk.f_hz, a22
            );
            p.record("breathing", feature, &names, Some(t))?;
        }
        None => p.record("breathing", "skipped: no n = 0 radial peak".into(), &[], None)?,
    }
    // 5. Sidewall radius (and η_bs) from the n = 1 bounce.
    let pk1 = peaks_of(&f, &cc[1]).into_iter().next();
    match pk1 {
        Some(pk) => {
            p.check_peak("sidewall_radius", "n = 1 bounce peak", Some(1), &pk, &f);
            let names = ["sidewall.radius", "sidewall.eta_bs"];
            let feature = format!("n = 1 bounce peak at {:.2} Hz", pk.f_hz);
            let from = p.tyre.clone();
            let t = p.component_fit(
                "sidewall_radius",
                &from,
                &comps,
                &names.join(","),
                &[1],
                (0.6 * pk.f_hz, 1.4 * pk.f_hz),
            );
            p.record_fit("sidewall_radius", feature, &names, t)?;
        }
        None => p.record("sidewall_radius", "skipped: no n = 1 radial peak".into(), &[], None)?,
    }
    // 6. Sidewall mass on n = 1, 2; 7. anisotropy on n = 0, 1.
    let from = p.tyre.clone();
    let t = p.component_fit(
        "sidewall_mass",
        &from,
        &comps,
        "sidewall.mass_scale",
        &[1, 2],
        (0.0, fmax),
    );
    p.record_fit(
        "sidewall_mass",
        "n = 1, 2 components, all frequencies".into(),
        &["sidewall.mass_scale"],
        t,
    )?;
    let names = ["belt.b11", "belt.a11", "belt.a12"];
    let from = p.tyre.clone();
    let t = p.component_fit("anisotropy", &from, &comps, &names.join(","), &[0, 1], (0.0, fmax));
    p.record_fit("anisotropy", "n = 0, 1 components, all frequencies".into(), &names, t)?;
    Ok(())
}
