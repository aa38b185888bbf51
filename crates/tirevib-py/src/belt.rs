//! `t.belt`: the orthotropic rotating belt with membrane sidewalls (`belt-sidewall-shell.txt`),
//! as `tirevib belt …`.

use crate::args::{choice, float, floats, int_in, ints};
use crate::tyre::Tyre;
use crate::work::{background, chunked};
use crate::{py_err, py_object, result, table, table_nodefault};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use tirevib::belt::closed_form::{report_checked, ReportOptions, ThicknessTable};
use tirevib::belt::sweep::{self, deg, impulse_response, truncation_change, Probe};
use tirevib::belt::{self, BeltError, BeltModel, BeltSettings, BeltTyre, Component};
use tirevib::diagnostics::Warning;
use tirevib::input::InputError;
use tirevib::C64;

/// Statement of the transform convention (the CLI's JSON field `convention`).
const CONVENTION: &str = "mobility = i*omega*g(n, l, omega), g the transform of Eq (25) without 1/(2 pi): the response at angle theta is (1/2 pi) sum_n mobility(n) exp(i n theta); e^{+i omega t}; m/s/N";

/// Solves per chunk of a sweep: a chunk is a block of frequencies (every n at each), large
/// enough that the GIL round trip and the signal check are negligible, small enough that
/// Ctrl-C answers within a fraction of a second.
const SOLVES_PER_CHUNK: usize = 16384;

/// The full and the N/2-truncated mobilities at every angle, and the pivot ratio of every
/// order's solve, at one frequency.
type Column2 = (Vec<C64>, Vec<C64>, Vec<f64>);

/// The belt + sidewall model of a tyre (its `[belt]` and `[sidewall]` sections).
#[pyclass(module = "tirevib", frozen)]
pub struct Belt {
    pub tyre: Tyre,
}

/// The model, probe and frequency grid of one response call (the CLI's `setup`), with the
/// tyre and the checked settings for the library's entry functions.
struct Setup {
    tyre: BeltTyre,
    settings: BeltSettings,
    model: BeltModel,
    probe: Probe,
    f_hz: Vec<f64>,
    speed: f64,
}

/// The response options shared by map, mobility, peaks and impulse.
struct Options<'a> {
    nmax: u32,
    fmax_hz: f64,
    df_hz: f64,
    speed_rad_s: f64,
    force: &'a str,
    response: Option<&'a str>,
    force_at_m: f64,
    response_at_m: f64,
}

impl Belt {
    fn setup(&self, o: &Options) -> PyResult<Setup> {
        let tyre = BeltTyre::from_tyre(&self.tyre.tyre).map_err(py_err)?;
        // The library's checks, in the order of the CLI; non-finite numbers first.
        let settings = BeltSettings::default().nmax(o.nmax).map_err(py_err)?;
        let settings = settings.fmax_hz(float(o.fmax_hz, "fmax_hz")?).map_err(py_err)?;
        let settings = settings.df_hz(float(o.df_hz, "df_hz")?).map_err(py_err)?;
        let settings = settings
            .speed_rad_s(float(o.speed_rad_s, "speed_rad_s")?)
            .map_err(py_err)?
            .force_at_m(float(o.force_at_m, "force_at_m")?)
            .response_at_m(float(o.response_at_m, "response_at_m")?);
        settings.check(&tyre.belt).map_err(py_err)?;
        let force: Component = choice("force", o.force)?;
        let response = o.response.map(|r| choice::<Component>("response", r)).transpose()?;
        let settings = settings.force(force).response(response);
        let model = tyre.model(o.speed_rad_s).map_err(py_err)?;
        Ok(Setup {
            tyre,
            model,
            probe: settings.probe(),
            f_hz: settings.frequencies_hz(),
            settings,
            speed: o.speed_rad_s,
        })
    }

    /// The CLI's JSON fields common to the response commands.
    fn meta<'py>(&self, py: Python<'py>, s: &Setup) -> PyResult<Bound<'py, PyDict>> {
        let v = tirevib::json_object! {
            "tyre": self.tyre.tyre.name,
            "force": s.probe.force,
            "response": s.probe.response,
            "force_at_m": s.probe.force_at,
            "response_at_m": s.probe.response_at,
            "speed_rad_s": s.speed,
            "sidewall_form": s.model.sidewall.form,
            "convention": CONVENTION,
        }
        .map_err(py_err)?;
        Ok(crate::py_value(py, &v)?.cast_into::<PyDict>()?)
    }

    /// `sweep::map` over blocks of frequencies with the GIL released; `rows[i][k]` for ns[i],
    /// f_hz[k], and the warnings of the whole grid (`sweep::pivot_warnings`, as the CLI's).
    fn map_chunked(py: Python<'_>, s: &Setup, ns: &[i64]) -> PyResult<(Vec<Vec<C64>>, Vec<Warning>)> {
        let chunk = (SOLVES_PER_CHUNK / ns.len().max(1)).max(16);
        let cols = chunked(
            py,
            &s.f_hz,
            chunk,
            |f| -> Result<Vec<Vec<(C64, f64)>>, BeltError> {
                let (m, pivots) = sweep::map_with_pivots(&s.model, &s.probe, ns, f, None)?;
                // Transpose to one column (all n) per frequency, so chunks concatenate.
                Ok((0..f.len())
                    .map(|k| m.iter().zip(&pivots).map(|(row, r)| (row[k], r[k])).collect())
                    .collect())
            },
            py_err,
        )?;
        let pivots: Vec<Vec<f64>> = (0..ns.len()).map(|i| cols.iter().map(|c| c[i].1).collect()).collect();
        let warnings = sweep::pivot_warnings(&s.model, ns, &s.f_hz, &pivots);
        Ok((
            (0..ns.len()).map(|i| cols.iter().map(|c| c[i].0).collect()).collect(),
            warnings,
        ))
    }

    /// `sweep::theta_mobility` over blocks of frequencies with the GIL released, and the
    /// warnings of its solves over the whole grid (`sweep::pivot_warnings`, as the CLI's).
    fn theta_chunked(
        py: Python<'_>,
        s: &Setup,
        nmax: u32,
        theta_rad: &[f64],
    ) -> PyResult<(sweep::ThetaMobility, Vec<Warning>)> {
        let solves = nmax as usize * 2 + 1;
        let chunk = (SOLVES_PER_CHUNK / solves).max(16);
        let cols = chunked(
            py,
            &s.f_hz,
            chunk,
            |f| -> Result<Vec<Column2>, BeltError> {
                let (r, pivots) = sweep::theta_mobility_with_pivots(&s.model, &s.probe, nmax, theta_rad, f, None)?;
                Ok((0..f.len())
                    .map(|k| {
                        (
                            r.mobility.iter().map(|row| row[k]).collect(),
                            r.mobility_half.iter().map(|row| row[k]).collect(),
                            pivots.iter().map(|row| row[k]).collect(),
                        )
                    })
                    .collect())
            },
            py_err,
        )?;
        let rows = |half: bool| -> Vec<Vec<C64>> {
            (0..theta_rad.len())
                .map(|j| cols.iter().map(|c| if half { c.1[j] } else { c.0[j] }).collect())
                .collect()
        };
        let ns = sweep::synthesis_orders(&s.model, nmax);
        let pivots: Vec<Vec<f64>> = (0..ns.len()).map(|i| cols.iter().map(|c| c.2[i]).collect()).collect();
        let warnings = sweep::pivot_warnings(&s.model, &ns, &s.f_hz, &pivots);
        Ok((
            sweep::ThetaMobility {
                mobility: rows(false),
                mobility_half: rows(true),
            },
            warnings,
        ))
    }

    fn angles(theta_deg: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
        let t = floats(theta_deg, "theta_deg")?;
        BeltSettings::default().theta_deg(&t).map_err(py_err)?;
        Ok(t)
    }

    /// The mobility at the angles with N chosen by the library (`tirevib belt mobility`
    /// without `--nmax`: [`belt::mobility`] with [`BeltSettings::auto_nmax`], starting at
    /// N = 36), on a worker thread while the caller checks signals; its notes as Python
    /// warnings, as the CLI prints them on stderr (`nmax` for `--nmax`, …).
    fn auto_mobility(
        py: Python<'_>,
        s: &Setup,
        theta_deg: &[f64],
        tolerance: Option<f64>,
        cap: Option<i64>,
    ) -> PyResult<belt::ThetaMobility> {
        let start = s.settings.get_nmax();
        let tolerance = float(tolerance.unwrap_or(belt::AUTO_NMAX_TOLERANCE), "nmax_tolerance")?;
        let cap: u32 = match cap {
            Some(c) => int_in("nmax_cap", c, i64::from(start.max(1)), i64::from(belt::MAX_NMAX))?,
            None => belt::AUTO_NMAX_CAP,
        };
        let settings = s
            .settings
            .clone()
            .theta_deg(theta_deg)
            .and_then(|x| x.auto_nmax(tolerance, cap))
            .map_err(py_err)?;
        settings.check(&s.tyre.belt).map_err(py_err)?;
        let tyre = s.tyre;
        let r = background(py, move || belt::mobility(&tyre, &settings, None))?.map_err(py_err)?;
        let nmax = r.nmax;
        if let Some(note) = r.nmax_selection.note(nmax) {
            crate::shell::warn(py, &note)?;
        }
        for (t, ch) in theta_deg.iter().zip(&r.truncation_change) {
            if *ch > 0.05 {
                crate::shell::warn(
                    py,
                    &format!(
                        "theta = {t} deg: truncating the sum at N = {} instead of {} changes the mobility by up to {:.1} % of its peak; raise nmax to check convergence",
                        nmax / 2,
                        nmax,
                        100.0 * ch
                    ),
                )?;
            }
        }
        Ok(r)
    }
}

/// `nmax` as given, or `None` for the automatic choice; `nmax_tolerance` and `nmax_cap` only
/// steer the automatic choice, so they are refused with a given `nmax` (as `--nmax` with
/// `--nmax-tolerance`/`--nmax-cap` in the CLI).
fn given_nmax(nmax: Option<i64>, tolerance: Option<f64>, cap: Option<i64>) -> PyResult<Option<u32>> {
    let Some(n) = nmax else {
        return Ok(None);
    };
    let n: u32 = int_in("nmax", n, 0, i64::from(belt::MAX_NMAX))?;
    let given = [
        ("nmax_tolerance", tolerance.map(|t| tirevib::input::Num(t).to_string())),
        ("nmax_cap", cap.map(|c| c.to_string())),
    ];
    if let Some((k, v)) = given.into_iter().find_map(|(k, v)| v.map(|v| (k, v))) {
        return Err(py_err(InputError::bad_option(
            k,
            v,
            format!("it steers the automatic choice of N and cannot be used with nmax = {n} (leave nmax = None to choose N)"),
        )));
    }
    Ok(Some(n))
}

/// The CLI's JSON fields of how N was chosen (`nmax_selection`, and for `auto`
/// `nmax_tolerance`, `nmax_cap`, `nmax_converged`, `nmax_tried`).
fn nmax_selection<'py>(py: Python<'py>, d: &Bound<'py, PyDict>, sel: &belt::NmaxSelection) -> PyResult<()> {
    match sel {
        belt::NmaxSelection::Given => d.set_item("nmax_selection", "given"),
        belt::NmaxSelection::Auto {
            tolerance,
            cap,
            converged,
            tried,
        } => {
            d.set_item("nmax_selection", "auto")?;
            d.set_item("nmax_tolerance", *tolerance)?;
            d.set_item("nmax_cap", *cap)?;
            d.set_item("nmax_converged", *converged)?;
            let tried =
                serde_json::to_value(tried).map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
            d.set_item("nmax_tried", crate::py_value(py, &tried)?)
        }
    }
}

/// A (rows × columns) complex numpy array.
fn complex_grid<'py>(py: Python<'py>, rows: &[Vec<C64>], cols: usize) -> PyResult<Bound<'py, PyAny>> {
    tirevib::output::ensure_finite(rows).map_err(py_err)?;
    let flat: Vec<C64> = rows.iter().flatten().copied().collect();
    Ok(PyArray1::from_vec(py, flat).reshape([rows.len(), cols])?.into_any())
}

/// The rows of a grid, for [`complex_grid`].
fn grid_rows(g: &tirevib::grid::Grid<C64>) -> Vec<Vec<C64>> {
    g.rows().map(<[C64]>::to_vec).collect()
}

/// A (rows × columns) real numpy array.
fn real_grid<'py>(py: Python<'py>, rows: &[Vec<f64>], cols: usize) -> PyResult<Bound<'py, PyAny>> {
    tirevib::output::ensure_finite(rows).map_err(py_err)?;
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    Ok(PyArray1::from_vec(py, flat).reshape([rows.len(), cols])?.into_any())
}

macro_rules! options {
    ($nmax:ident, $fmax_hz:ident, $df_hz:ident, $speed_rad_s:ident, $force:ident, $response:ident, $force_at_m:ident, $response_at_m:ident) => {
        Options {
            nmax: $nmax,
            fmax_hz: $fmax_hz,
            df_hz: $df_hz,
            speed_rad_s: $speed_rad_s,
            force: $force,
            response: $response,
            force_at_m: $force_at_m,
            response_at_m: $response_at_m,
        }
    };
}

#[pymethods]
impl Belt {
    /// Frequency–wavenumber map of the mobility iω ĝ(n, l_r, ω) [m/s/N] (`tirevib belt map`):
    /// the response of Eqs (29)–(33) and (74) with the sidewall junction stiffness of
    /// Eqs (39)–(70), for n = 0..nmax at rest (−nmax..nmax when rotating) and f = df, 2 df, …,
    /// ≤ fmax (rotating frame).
    ///
    /// Returns a `Result` with `n` (int64), `f_hz`, `mobility` (complex128, shape
    /// (len(n), len(f_hz))) and the CLI's JSON fields `tyre, force, response, force_at_m,
    /// response_at_m, speed_rad_s, sidewall_form, convention`.
    #[pyo3(signature = (nmax = 36, fmax_hz = 1000.0, df_hz = 1.0, speed_rad_s = 0.0, force = "radial", response = None, force_at_m = 0.0, response_at_m = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn map<'py>(
        &self,
        py: Python<'py>,
        nmax: i64,
        fmax_hz: f64,
        df_hz: f64,
        speed_rad_s: f64,
        force: &str,
        response: Option<&str>,
        force_at_m: f64,
        response_at_m: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let nmax: u32 = int_in("nmax", nmax, 0, i64::from(belt::MAX_NMAX))?;
        let s = self.setup(&options!(
            nmax,
            fmax_hz,
            df_hz,
            speed_rad_s,
            force,
            response,
            force_at_m,
            response_at_m
        ))?;
        let n = nmax as i64;
        let ns: Vec<i64> = if s.model.belt.speed == 0.0 {
            (0..=n).collect()
        } else {
            (-n..=n).collect()
        };
        let (m, warnings) = Belt::map_chunked(py, &s, &ns)?;
        let d = self.meta(py, &s)?;
        d.set_item("mobility", complex_grid(py, &m, s.f_hz.len())?)?;
        d.set_item("warnings", py_object(py, "warnings", &warnings)?)?;
        d.set_item("f_hz", PyArray1::from_slice(py, &s.f_hz))?;
        d.set_item("n", PyArray1::from_vec(py, ns))?;
        result(py, d)
    }

    /// Transfer mobility at angles θ [deg] between force and response (`tirevib belt
    /// mobility`): (1/2π) Σ_{n=−N..N} iω ĝ(n) e^{inθ} [m/s/N], the inverse of the transform
    /// of Eq (25) with ĝ(n) from Eqs (29)–(33) as in `map`. N = nmax as given (`--nmax`), or
    /// with nmax=None chosen as the CLI chooses it without `--nmax`: 36 doubled until
    /// truncating the sum at N/2 changes the mobility by at most `nmax_tolerance` (0.01) of
    /// its peak at every angle, at most N = `nmax_cap` (576); `nmax_tolerance` and `nmax_cap`
    /// are refused with a given nmax.
    ///
    /// Returns a `Result` with `theta_deg`, `f_hz`, `mobility` (complex128, shape
    /// (len(theta_deg), len(f_hz))), `nmax`, `nmax_selection` ("given" or "auto"; "auto" adds
    /// `nmax_tolerance`, `nmax_cap`, `nmax_converged`, `nmax_tried`), `truncation` (the change
    /// when the sum stops at N/2) and the CLI's JSON fields.
    #[pyo3(signature = (theta_deg = None, nmax = None, fmax_hz = 1000.0, df_hz = 1.0, speed_rad_s = 0.0, force = "radial", response = None, force_at_m = 0.0, response_at_m = 0.0, nmax_tolerance = None, nmax_cap = None))]
    #[allow(clippy::too_many_arguments)]
    fn mobility<'py>(
        &self,
        py: Python<'py>,
        theta_deg: Option<&Bound<'py, PyAny>>,
        nmax: Option<i64>,
        fmax_hz: f64,
        df_hz: f64,
        speed_rad_s: f64,
        force: &str,
        response: Option<&str>,
        force_at_m: f64,
        response_at_m: f64,
        nmax_tolerance: Option<f64>,
        nmax_cap: Option<i64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let given = given_nmax(nmax, nmax_tolerance, nmax_cap)?;
        let nmax = given.unwrap_or(BeltSettings::default().get_nmax());
        let s = self.setup(&options!(
            nmax,
            fmax_hz,
            df_hz,
            speed_rad_s,
            force,
            response,
            force_at_m,
            response_at_m
        ))?;
        let th = match theta_deg {
            Some(t) => Belt::angles(t)?,
            None => vec![0.0, 45.0, 90.0, 180.0],
        };
        if given.is_none() {
            let r = Belt::auto_mobility(py, &s, &th, nmax_tolerance, nmax_cap)?;
            let d = self.meta(py, &s)?;
            d.set_item("f_hz", PyArray1::from_slice(py, &s.f_hz))?;
            d.set_item("theta_deg", PyArray1::from_slice(py, &th))?;
            d.set_item("mobility", complex_grid(py, &grid_rows(&r.mobility), s.f_hz.len())?)?;
            d.set_item("nmax", r.nmax)?;
            nmax_selection(py, &d, &r.nmax_selection)?;
            let truncation = tirevib::json_object! {
                "compared_nmax": r.nmax / 2,
                "max_relative_change": r.truncation_change,
                "meaning": "max over f of |Y_N - Y_{N/2}| / max over f of |Y_N|, per theta",
            }
            .map_err(py_err)?;
            d.set_item("truncation", crate::py_value(py, &truncation)?)?;
            d.set_item("warnings", py_object(py, "warnings", &r.warnings)?)?;
            return result(py, d);
        }
        let rad: Vec<f64> = th.iter().map(|&t| deg(t)).collect();
        let (r, warnings) = Belt::theta_chunked(py, &s, nmax, &rad)?;
        let change: Vec<f64> = r
            .mobility
            .iter()
            .zip(&r.mobility_half)
            .map(|(f, h)| truncation_change(f, h))
            .collect();
        for (t, ch) in th.iter().zip(&change) {
            if *ch > 0.05 {
                crate::shell::warn(
                    py,
                    &format!(
                        "theta = {t} deg: truncating the sum at N = {} instead of {} changes the mobility by up to {:.1} % of its peak; raise nmax to check convergence",
                        nmax / 2,
                        nmax,
                        100.0 * ch
                    ),
                )?;
            }
        }
        let d = self.meta(py, &s)?;
        d.set_item("f_hz", PyArray1::from_slice(py, &s.f_hz))?;
        d.set_item("theta_deg", PyArray1::from_slice(py, &th))?;
        d.set_item("mobility", complex_grid(py, &r.mobility, s.f_hz.len())?)?;
        d.set_item("nmax", nmax)?;
        // N as given, as `tirevib belt mobility --nmax N`.
        d.set_item("nmax_selection", "given")?;
        let truncation = tirevib::json_object! {
            "compared_nmax": nmax / 2,
            "max_relative_change": change,
            "meaning": "max over f of |Y_N - Y_{N/2}| / max over f of |Y_N|, per theta",
        }
        .map_err(py_err)?;
        d.set_item("truncation", crate::py_value(py, &truncation)?)?;
        d.set_item("warnings", py_object(py, "warnings", &warnings)?)?;
        result(py, d)
    }

    /// The transfer mobilities of `mobility(...)` written as a Universal File to `path`
    /// (atomically; the file of `tirevib belt mobility --format uff58`): the geometry in a
    /// cylindrical system about the tyre axis (datasets 2420, 2411: node 1 the forcing point,
    /// node k + 1 the k-th angle) and one dataset 58 per angle with the directions radial 1,
    /// circumferential 2, axial 3. nmax=None chooses N as `mobility` does (with its notes as
    /// warnings).
    #[pyo3(signature = (path, theta_deg = None, nmax = None, fmax_hz = 1000.0, df_hz = 1.0, speed_rad_s = 0.0, force = "radial", response = None, force_at_m = 0.0, response_at_m = 0.0, nmax_tolerance = None, nmax_cap = None))]
    #[allow(clippy::too_many_arguments)]
    fn mobility_uff58(
        &self,
        py: Python<'_>,
        path: PathBuf,
        theta_deg: Option<&Bound<'_, PyAny>>,
        nmax: Option<i64>,
        fmax_hz: f64,
        df_hz: f64,
        speed_rad_s: f64,
        force: &str,
        response: Option<&str>,
        force_at_m: f64,
        response_at_m: f64,
        nmax_tolerance: Option<f64>,
        nmax_cap: Option<i64>,
    ) -> PyResult<()> {
        let given = given_nmax(nmax, nmax_tolerance, nmax_cap)?;
        let nmax = given.unwrap_or(BeltSettings::default().get_nmax());
        let s = self.setup(&options!(
            nmax,
            fmax_hz,
            df_hz,
            speed_rad_s,
            force,
            response,
            force_at_m,
            response_at_m
        ))?;
        let th = match theta_deg {
            Some(t) => Belt::angles(t)?,
            None => vec![0.0, 45.0, 90.0, 180.0],
        };
        let mobility = match given {
            Some(nmax) => {
                let rad: Vec<f64> = th.iter().map(|&t| deg(t)).collect();
                Belt::theta_chunked(py, &s, nmax, &rad)?.0.mobility
            }
            None => grid_rows(&Belt::auto_mobility(py, &s, &th, nmax_tolerance, nmax_cap)?.mobility),
        };
        let text = tirevib::output::uff::belt_mobility_file(
            s.tyre.belt.radius,
            &s.probe,
            &th,
            &s.f_hz,
            &mobility,
            &tirevib::output::uff::uff_date_now(),
        )
        .map_err(py_err)?;
        tirevib::output::write_atomic(&path, text.as_bytes()).map_err(py_err)
    }

    /// Resonance peaks of the Fourier components `n` (`tirevib belt peaks`): frequency,
    /// height, half-power band and loss factor (Section 4.2.2), refined between grid points.
    /// Returns a `Table` ("peaks") with columns `n, f_hz, height, f_lower_hz, f_upper_hz,
    /// bandwidth_hz, loss_factor` (NaN where the CLI's JSON has null).
    #[pyo3(signature = (n = None, nmax = 36, fmax_hz = 1000.0, df_hz = 1.0, speed_rad_s = 0.0, force = "radial", response = None, force_at_m = 0.0, response_at_m = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn peaks<'py>(
        &self,
        py: Python<'py>,
        n: Option<&Bound<'py, PyAny>>,
        nmax: i64,
        fmax_hz: f64,
        df_hz: f64,
        speed_rad_s: f64,
        force: &str,
        response: Option<&str>,
        force_at_m: f64,
        response_at_m: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let nmax: u32 = int_in("nmax", nmax, 0, i64::from(belt::MAX_NMAX))?;
        let s = self.setup(&options!(
            nmax,
            fmax_hz,
            df_hz,
            speed_rad_s,
            force,
            response,
            force_at_m,
            response_at_m
        ))?;
        let ns = match n {
            Some(n) => ints(n, "n")?,
            None => vec![0],
        };
        BeltSettings::default().n(&ns).map_err(py_err)?;
        let (m, _) = Belt::map_chunked(py, &s, &ns)?;
        // A failure inside the refinement is NaN, refused by the finiteness check.
        let (rows, warnings) =
            py.detach(|| belt::peaks_of_map_checked(&s.model, &s.probe, &ns, &s.f_hz, &m, Default::default()));
        let meta = tirevib::json_object! {
            "tyre": self.tyre.tyre.name,
            "force": s.probe.force,
            "response": s.probe.response,
            "force_at_m": s.probe.force_at,
            "response_at_m": s.probe.response_at,
            "speed_rad_s": s.speed,
            "sidewall_form": s.model.sidewall.form,
            "convention": CONVENTION,
            "f_hz_grid_step": df_hz,
            "warnings": warnings,
        }
        .map_err(py_err)?;
        table(py, "peaks", &rows, Some(meta))
    }

    /// Velocity impulse response at angles θ [deg] (`tirevib belt impulse`): the inverse FFT
    /// of the transfer mobility (the θ synthesis of `mobility` from the solution of Eqs 29–33)
    /// over f = df..fmax. Returns a `Result` with `t_s`, `theta_deg`,
    /// `velocity` (shape (len(theta_deg), len(t_s)), m/s per N s), `nmax`, `units` and the
    /// CLI's JSON fields.
    #[pyo3(signature = (theta_deg = None, nmax = 36, fmax_hz = 1000.0, df_hz = 1.0, speed_rad_s = 0.0, force = "radial", response = None, force_at_m = 0.0, response_at_m = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn impulse<'py>(
        &self,
        py: Python<'py>,
        theta_deg: Option<&Bound<'py, PyAny>>,
        nmax: i64,
        fmax_hz: f64,
        df_hz: f64,
        speed_rad_s: f64,
        force: &str,
        response: Option<&str>,
        force_at_m: f64,
        response_at_m: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let nmax: u32 = int_in("nmax", nmax, 0, i64::from(belt::MAX_NMAX))?;
        let s = self.setup(&options!(
            nmax,
            fmax_hz,
            df_hz,
            speed_rad_s,
            force,
            response,
            force_at_m,
            response_at_m
        ))?;
        let th = match theta_deg {
            Some(t) => Belt::angles(t)?,
            None => vec![0.0],
        };
        let rad: Vec<f64> = th.iter().map(|&t| deg(t)).collect();
        let (r, warnings) = Belt::theta_chunked(py, &s, nmax, &rad)?;
        let (t_s, vel) = py.detach(|| {
            let mut t_s = Vec::new();
            let mut vel = Vec::new();
            for y in &r.mobility {
                let (t, v) = impulse_response(y, df_hz);
                t_s = t;
                vel.push(v);
            }
            (t_s, vel)
        });
        let d = self.meta(py, &s)?;
        d.set_item("t_s", PyArray1::from_slice(py, &t_s))?;
        d.set_item("theta_deg", PyArray1::from_slice(py, &th))?;
        d.set_item("velocity", real_grid(py, &vel, t_s.len())?)?;
        d.set_item("nmax", nmax)?;
        d.set_item("units", "m/s per N s (velocity response to a unit impulse)")?;
        d.set_item("warnings", py_object(py, "warnings", &warnings)?)?;
        result(py, d)
    }

    /// Every closed form of Section 4 of the paper for this tyre, each with its equation
    /// number (`tirevib belt closed-form`), and the inversions of measurements: a rigid-rotation
    /// frequency → k_θ (Eqs 85, 86), a sidewall arc length → R_s, φ_b, φ_r (Eq 72), a peak
    /// (f, Δf) → loss factor (Sec 4.2.2), a breathing frequency → a22 (Eq 93).
    ///
    /// Returns a `Table` ("quantities") with columns `key, name, equation, value, unit, note`;
    /// `meta["inputs"]` echoes the inputs as the CLI's JSON. `t.belt.closed_form().value_of(key)`
    /// picks one quantity (e.g. `"bounce_hz"`).
    #[pyo3(signature = (phi_s_deg = None, rotation_frequency_hz = None, arc_length_m = None, bandwidth_hz = None, breathing_frequency_hz = None, bending_n = None, thickness_csv = None))]
    #[allow(clippy::too_many_arguments)]
    fn closed_form<'py>(
        &self,
        py: Python<'py>,
        phi_s_deg: Option<f64>,
        rotation_frequency_hz: Option<f64>,
        arc_length_m: Option<f64>,
        bandwidth_hz: Option<(f64, f64)>,
        breathing_frequency_hz: Option<f64>,
        bending_n: Option<&Bound<'py, PyAny>>,
        thickness_csv: Option<PathBuf>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let t = &*self.tyre.tyre;
        let (belt, sidewall) = t.belt().map_err(py_err)?;
        let phi_s = match phi_s_deg {
            Some(d) if d.is_finite() && d > 0.0 && d < 90.0 => Some(d.to_radians()),
            Some(d) => {
                return Err(py_err(InputError::bad_option(
                    "phi_s_deg",
                    d.to_string(),
                    "must be in (0, 90) deg",
                )))
            }
            None => None,
        };
        let positive = |field: &str, v: Option<f64>, unit: &str| -> PyResult<Option<f64>> {
            match v {
                Some(x) if !(x.is_finite() && x > 0.0) => Err(py_err(InputError::bad_option(
                    field,
                    x.to_string(),
                    format!("must be a finite number > 0 {unit}"),
                ))),
                _ => Ok(v),
            }
        };
        if let Some((f, df)) = bandwidth_hz {
            float(f, "bandwidth_hz")?;
            float(df, "bandwidth_hz")?;
        }
        let bending_orders: Vec<u32> = match bending_n {
            Some(b) => ints(b, "bending_n")?
                .into_iter()
                .map(|n| {
                    u32::try_from(n).ok().filter(|&n| n <= 10_000).ok_or_else(|| {
                        py_err(InputError::bad_option(
                            "bending_n",
                            n.to_string(),
                            "orders must be in [0, 10000]",
                        ))
                    })
                })
                .collect::<PyResult<_>>()?,
            None => vec![12, 18, 24, 30, 36],
        };
        let thickness = match &thickness_csv {
            Some(p) => {
                let text = std::fs::read_to_string(p).map_err(|source| {
                    py_err(tirevib::Error::Io {
                        action: "cannot read thickness table",
                        path: p.clone(),
                        source,
                    })
                })?;
                ThicknessTable::from_csv(&text, &p.display().to_string()).map_err(py_err)?
            }
            None => ThicknessTable::wrangler_table2(),
        };
        let opts = ReportOptions {
            phi_s,
            rotation_frequency: positive("rotation_frequency_hz", rotation_frequency_hz, "Hz")?,
            arc_length: positive("arc_length_m", arc_length_m, "m")?,
            bandwidth: bandwidth_hz,
            breathing_frequency: positive("breathing_frequency_hz", breathing_frequency_hz, "Hz")?,
            bending_orders,
            thickness,
        };
        let (rows, warnings) = report_checked(belt, sidewall, &opts).map_err(py_err)?;
        let inputs = tirevib::json_object! {
            "tyre": t.name,
            "origin": t.origin,
            "belt": belt,
            "sidewall": sidewall,
            "phi_s_deg": phi_s_deg,
            "rotation_frequency_hz": rotation_frequency_hz,
            "arc_length_m": arc_length_m,
            "bandwidth_hz": opts.bandwidth.map(|(f, df)| [f, df]),
            "breathing_frequency_hz": breathing_frequency_hz,
            "bending_n": opts.bending_orders,
            "thickness_table": opts.thickness.origin,
        }
        .map_err(py_err)?;
        let meta = tirevib::json_object! { "inputs": inputs, "warnings": warnings }.map_err(py_err)?;
        table_nodefault(py, "quantities", &rows, Some(meta))
    }

    /// The belt and sidewall parameters as dicts (the tyre file's `[belt]` and `[sidewall]`).
    fn params<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let (b, s) = self.tyre.tyre.belt().map_err(py_err)?;
        Ok((py_object(py, "belt", b)?, py_object(py, "sidewall", s)?))
    }

    fn __repr__(&self) -> String {
        format!("<belt model of {:?}>", self.tyre.tyre.name)
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Belt>()
}
