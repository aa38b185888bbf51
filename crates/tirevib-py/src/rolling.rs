//! `t.rolling`: the loaded rolling tyre with a contact patch (`rolling-contact-patch.txt`), as
//! `tirevib rolling …`.

use crate::args::{float, floats, int_in, ints, speeds_or_range};
use crate::tyre::Tyre;
use crate::work::{background, chunked};
use crate::{py_err, py_value, table, table_nodefault};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::f64::consts::PI;
use std::path::PathBuf;
use tirevib::diagnostics::Warning;
use tirevib::input::InputError;
use tirevib::rolling::{
    self, identify, quartic, special, RollingError, RollingParams, RollingSettings, ShapeSettings, Which,
};

/// The modes of one speed and their numerical-health warnings.
type SpeedModes = (Vec<rolling::RollingMode>, Vec<Warning>);

/// The rolling-tyre model of a tyre (its `[rolling]` section).
#[pyclass(module = "tirevib", frozen)]
pub struct Rolling {
    pub tyre: Tyre,
}

impl Rolling {
    fn params(&self) -> PyResult<&RollingParams> {
        self.tyre.tyre.rolling().map_err(py_err)
    }
}

#[pymethods]
impl Rolling {
    /// Natural frequencies of the loaded tyre (zeros of the spurious-free frequency function
    /// of Eqs 3.8–3.9) and of the unloaded ring, at each speed (`tirevib rolling modes`),
    /// space-fixed frame. Speeds in rad/s (`speeds_rad_s`) or as tread speeds r Ω in km/h
    /// (`speeds_kmh`); `which` is "loaded", "unloaded" or "both".
    ///
    /// Returns a `Table` ("modes") with columns `speed_rad_s, speed_kmh, f_hz, omega_rad_s,
    /// loaded, n, direction` (`n` NaN and `direction` None for loaded modes, as null in the
    /// CLI's JSON).
    #[pyo3(signature = (speeds_rad_s = None, fmax_hz = 200.0, which = "both", speeds_kmh = None))]
    fn modes<'py>(
        &self,
        py: Python<'py>,
        speeds_rad_s: Option<&Bound<'py, PyAny>>,
        fmax_hz: f64,
        which: &str,
        speeds_kmh: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let p = *self.params()?;
        let settings = RollingSettings::default().fmax_hz(fmax_hz).map_err(py_err)?;
        let which: Which = crate::args::choice("which", which)?;
        let settings = match (speeds_rad_s, speeds_kmh) {
            (Some(_), Some(_)) => {
                return Err(py_err(InputError::bad_option(
                    "speeds_kmh",
                    "given with speeds_rad_s",
                    "give speeds_rad_s or speeds_kmh, not both",
                )))
            }
            (_, Some(k)) => settings.speeds_kmh(&floats(k, "speeds_kmh")?, &p),
            (Some(s), None) => settings.speeds_rad_s(&floats(s, "speeds_rad_s")?),
            (None, None) => Ok(settings),
        }
        .map_err(py_err)?
        .which(which);
        // One speed per chunk, so Ctrl-C is seen between speeds.
        let per_speed = chunked(
            py,
            settings.get_speeds_rad_s(),
            1,
            |s| -> Result<Vec<SpeedModes>, RollingError> {
                Ok(vec![rolling::modes_checked(&p, &settings.clone().speeds_rad_s(s)?)?])
            },
            py_err,
        )?;
        let (mut rows, mut warnings) = (Vec::new(), Vec::new());
        for (r, w) in per_speed {
            rows.extend(r);
            warnings.extend(w);
        }
        let meta = tirevib::json_object! {
            "tyre": self.tyre.tyre.name, "fmax_hz": fmax_hz, "frame": "space-fixed (Eulerian alpha)",
            "warnings": warnings,
        }
        .map_err(py_err)?;
        table(py, "modes", &rows, Some(meta))
    }

    /// The special point of two double roots of the quartic (3.6) (`tirevib rolling
    /// special-point`): ω*, Ω*, p1, p3 of Eqs (3.10)–(3.13) and Eq (3.14)'s f1 and f, whether
    /// a mode exists there, the fourfold root and Remark 4's opposite pairs. A dict with the
    /// CLI's JSON fields, `warnings` among them (README "Numerical health").
    fn special_point<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let p = *self.params()?;
        let (s, pairs, four) = py
            .detach(|| -> Result<_, RollingError> {
                Ok((
                    special::special_point_checked(&p)?,
                    special::opposite_pairs(&p),
                    special::fourfold_root(&p),
                ))
            })
            .map_err(py_err)?;
        let (s, warnings) = s;
        let (al1, al2) = p.patch_edges();
        let pairs = pairs
            .iter()
            .map(|o| {
                tirevib::json_object! {
                    "omega_rad_s": o.omega, "f_hz": o.omega / (2.0 * PI), "p1": o.p1, "f": o.f,
                    "mode_exists": false,
                }
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(py_err)?;
        let v = tirevib::json_object! {
            "tyre": self.tyre.tyre.name,
            "omega_rad_s": s.omega,
            "f_hz": s.omega / (2.0 * PI),
            "speed_rad_s": s.speed,
            "speed_kmh": p.speed_kmh(s.speed),
            "p1": s.p1,
            "p3": s.p3,
            "x": s.x,
            "eq_3_14_f1": s.f1.re,
            "eq_3_14_f": s.f,
            "mode_exists": s.mode_exists(),
            "alpha1_rad": al1,
            "alpha2_rad": al2,
            "fourfold_root_omega_rad_s": four,
            "remark4_opposite_pairs": pairs,
            "warnings": warnings,
        }
        .map_err(py_err)?;
        py_value(py, &v)
    }

    /// Zeros of the discriminant D(ω) of the quartic, Eq (3.6), at one speed (`tirevib rolling
    /// discriminant`): a dict with `tyre, speed_rad_s, fmax_hz, zeros_hz,
    /// coefficients_d0_to_d10, warnings`.
    #[pyo3(signature = (speed_rad_s = 152.55, fmax_hz = 200.0))]
    fn discriminant<'py>(&self, py: Python<'py>, speed_rad_s: f64, fmax_hz: f64) -> PyResult<Bound<'py, PyAny>> {
        let p = *self.params()?;
        let settings = RollingSettings::default().fmax_hz(fmax_hz).map_err(py_err)?;
        let settings = settings
            .speeds_rad_s(&[float(speed_rad_s, "speed_rad_s")?])
            .map_err(|e| py_err(e.for_field("speed_rad_s")))?;
        let (zeros, warnings) = py
            .detach(|| rolling::discriminant_checked(&p, &settings))
            .map_err(py_err)?;
        let v = tirevib::json_object! {
            "tyre": self.tyre.tyre.name,
            "speed_rad_s": speed_rad_s,
            "fmax_hz": fmax_hz,
            "zeros_hz": zeros.iter().map(|w| w / (2.0 * PI)).collect::<Vec<_>>(),
            "coefficients_d0_to_d10": quartic::discriminant_coefficients(&p, speed_rad_s),
            "warnings": warnings,
        }
        .map_err(py_err)?;
        py_value(py, &v)
    }

    /// Campbell diagram (`tirevib rolling campbell`): loaded (zeros of the frequency function,
    /// Eqs 3.8–3.9) and unloaded branches tracked over
    /// `speeds_rad_s` (or `speed_range = (start, stop, count)`; default (0, 200, 401)), with the
    /// veering points in `meta["veering"]`. Returns a `Table` ("campbell") with columns
    /// `branch, loaded, speed_rad_s, speed_kmh, f_hz, n, direction`.
    #[pyo3(signature = (speeds_rad_s = None, fmax_hz = 200.0, speed_range = None))]
    fn campbell<'py>(
        &self,
        py: Python<'py>,
        speeds_rad_s: Option<&Bound<'py, PyAny>>,
        fmax_hz: f64,
        speed_range: Option<&Bound<'py, PyTuple>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let p = *self.params()?;
        let settings = RollingSettings::default().fmax_hz(fmax_hz).map_err(py_err)?;
        let speeds = speeds_or_range(speeds_rad_s, speed_range, "0:200:401")?;
        let field = if speeds_rad_s.is_some() {
            "speeds_rad_s"
        } else {
            "speed_range"
        };
        let settings = settings.speeds_rad_s(&speeds).map_err(|e| py_err(e.for_field(field)))?;
        if speeds.len() > 100_000 {
            return Err(py_err(InputError::bad_option(
                field,
                speeds.len().to_string(),
                "count must be at most 100000",
            )));
        }
        let c = background(py, move || rolling::campbell(&p, &settings))?.map_err(py_err)?;
        let meta = tirevib::json_object! {
            "tyre": self.tyre.tyre.name, "fmax_hz": fmax_hz, "veering": c.veering, "warnings": c.warnings
        }
        .map_err(py_err)?;
        table(py, "campbell", &c.points, Some(meta))
    }

    /// Mode shape X(α) and the tread displacements at one speed and frequency (`tirevib rolling
    /// shape`), Eqs (3.7)/(3.11), on `points` angles from −180° to 180°; `meta["bc_residual"]`
    /// says how close `f_hz` is to a natural frequency (≈ 1e-16…1e-10 at one).
    #[pyo3(signature = (speed_rad_s, f_hz, points = 361))]
    fn shape<'py>(&self, py: Python<'py>, speed_rad_s: f64, f_hz: f64, points: i64) -> PyResult<Bound<'py, PyAny>> {
        let p = *self.params()?;
        // The order of checks: points, speed_rad_s, f_hz.
        let points: usize = int_in("points", points, 2, rolling::MAX_POINTS as i64)?;
        let settings = ShapeSettings::new(float(speed_rad_s, "speed_rad_s")?, f_hz)
            .and_then(|s| s.points(points))
            .map_err(py_err)?;
        let (s, warnings) = py.detach(|| rolling::shape_checked(&p, &settings)).map_err(py_err)?;
        for w in &warnings {
            crate::shell::warn(py, &w.message)?;
        }
        let meta = tirevib::json_object! {
            "tyre": self.tyre.tyre.name, "speed_rad_s": speed_rad_s, "f_hz": f_hz,
            "bc_residual": s.bc_residual, "basis": s.basis, "radius_m": p.radius,
            "warnings": warnings,
        }
        .map_err(py_err)?;
        table_nodefault(py, "shape", &s.sample(points), Some(meta))
    }

    /// Identify a0, a1, a2 from measured unloaded non-rotating natural frequencies (Remark 1;
    /// `tirevib rolling identify`). `frequencies` is a CSV file (columns `n`, `f_hz`) or a
    /// mapping/table with `n` and `f_hz` sequences; `rho_r3` [kg m²] defaults to this tyre's
    /// ρ r³. Returns a dict with the CLI's JSON fields (`a0, a1, a2, rho_r3, a0_over_rho_r3,
    /// …, rms_hz, sensitivity_over_rho_r3`) and `residuals`, a `Table`.
    #[pyo3(signature = (frequencies, rho_r3 = None))]
    fn identify<'py>(
        &self,
        py: Python<'py>,
        frequencies: &Bound<'py, PyAny>,
        rho_r3: Option<f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let rho_r3 = match rho_r3 {
            Some(v) => {
                tirevib::input::validate::positive("rho_r3", v, "kg m^2").map_err(py_err)?;
                v
            }
            None => self.params()?.rho_r3(),
        };
        let data = measured(frequencies)?;
        let id = identify::identify(&data, rho_r3).map_err(py_err)?;
        let extra = tirevib::json_object! {
            "a0": id.a[0], "a1": id.a[1], "a2": id.a[2], "rho_r3": id.rho_r3,
            "a0_over_rho_r3": id.a_over_rho_r3[0], "a1_over_rho_r3": id.a_over_rho_r3[1],
            "a2_over_rho_r3": id.a_over_rho_r3[2], "rms_hz": id.rms_hz,
            "sensitivity_over_rho_r3": id.sensitivity, "warnings": id.warnings,
        }
        .map_err(py_err)?;
        let d = py_value(py, &extra)?.cast_into::<PyDict>()?;
        d.set_item("residuals", table_nodefault(py, "residuals", &id.residuals, None)?)?;
        Ok(d.into_any())
    }

    fn __repr__(&self) -> String {
        format!("<rolling model of {:?}>", self.tyre.tyre.name)
    }
}

/// Measured frequencies from a CSV path (parsed as the CLI does) or from `n`/`f_hz` sequences.
fn measured(obj: &Bound<'_, PyAny>) -> PyResult<Vec<identify::Measured>> {
    if let Ok(path) = obj.extract::<PathBuf>() {
        let text = std::fs::read_to_string(&path).map_err(|source| {
            py_err(tirevib::Error::Io {
                action: "cannot read frequencies file",
                path: path.clone(),
                source,
            })
        })?;
        return identify::parse_csv(&text, &path.display().to_string()).map_err(py_err);
    }
    let ns = ints(&obj.get_item("n")?, "frequencies.n")?;
    let fs = floats(&obj.get_item("f_hz")?, "frequencies.f_hz")?;
    if ns.len() != fs.len() {
        return Err(py_err(InputError::bad_option(
            "frequencies",
            format!("{} n, {} f_hz", ns.len(), fs.len()),
            "n and f_hz must have the same length",
        )));
    }
    // Through the CLI's CSV parser, so the checks and messages are the same.
    let mut text = String::from("n,f_hz\n");
    for (n, f) in ns.iter().zip(&fs) {
        text.push_str(&format!("{n},{f:?}\n"));
    }
    identify::parse_csv(&text, "frequencies").map_err(py_err)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Rolling>()
}
