//! `t.shell`: the rotating cylindrical shell with free edges
//! (`shell-free-edges-rotating.txt`), as `tirevib shell …`.

use crate::args::{choice, float, floats, int_in, ints, speeds_or_range};
use crate::tyre::Tyre;
use crate::work::{background, chunked};
use crate::{py_err, table, table_nodefault};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use tirevib::input::InputError;
use tirevib::shell::{
    self, Direction, EdgeConditions, ShapeSettings, ShellError, ShellMode, ShellParams, ShellSettings, Theory,
};

/// The spectrum at one speed and its verification (with `verify=True`).
/// The modes of one speed, their verification (with `verify`) and their numerical-health
/// warnings.
type SpeedModes = (
    Vec<ShellMode>,
    Option<shell::Verification>,
    Vec<tirevib::diagnostics::Warning>,
);

/// The free-edge shell model of a tyre (its `[shell]` section).
#[pyclass(module = "tirevib", frozen)]
pub struct Shell {
    pub tyre: Tyre,
}

/// `warnings.warn(text)`.
pub(crate) fn warn(py: Python<'_>, text: &str) -> PyResult<()> {
    let category = py.get_type::<pyo3::exceptions::PyUserWarning>();
    PyErr::warn(py, &category, &std::ffi::CString::new(text).unwrap_or_default(), 1)
}

impl Shell {
    /// The shell parameters, with `edge_conditions` and `theory` overriding the tyre file's.
    fn params(&self, edge_conditions: Option<&str>, theory: Option<&str>) -> PyResult<ShellParams> {
        let mut p = *self.tyre.tyre.shell().map_err(py_err)?;
        if let Some(e) = edge_conditions {
            p.edge_conditions = choice::<EdgeConditions>("edge_conditions", e)?;
        }
        if let Some(t) = theory {
            p.theory = choice::<Theory>("theory", t)?;
        }
        Ok(p)
    }

    /// `theory: "sanders"` in the metadata when that theory is used (as the CLI's JSON).
    fn theory_flag(p: &ShellParams, mut meta: serde_json::Value) -> serde_json::Value {
        if p.theory == Theory::Sanders {
            meta["theory"] = serde_json::Value::String("sanders".into());
        }
        meta
    }

    /// The printed edge conditions with N_x,i ≠ 0 are not self-adjoint (the CLI's note).
    fn note_non_self_adjoint(py: Python<'_>, p: &ShellParams) -> PyResult<()> {
        if p.edge_conditions == EdgeConditions::Paper && p.axial_tension != 0.0 {
            warn(
                py,
                &format!(
                    "edge_conditions = \"paper\" with axial_tension = {} N/m is not self-adjoint; only real natural \
                     frequencies are listed — use modes(verify=True) to find complex eigenvalues (flutter)",
                    p.axial_tension
                ),
            )?;
        }
        Ok(())
    }
}

/// The default settings with the wave numbers `n` (when given).
fn shell_ns(n: Option<&Bound<'_, PyAny>>) -> PyResult<ShellSettings> {
    match n {
        Some(n) => ShellSettings::default().n(ints(n, "n")?).map_err(py_err),
        None => Ok(ShellSettings::default()),
    }
}

#[pymethods]
impl Shell {
    /// Exact natural frequencies (`tirevib shell modes`): zeros of the spurious-free
    /// characteristic function F(ω) = det B / det Y₀ (Eqs 26–35) per wave number `n` and
    /// parity, forward and backward, below `fmax_hz` (rotating frame).
    ///
    /// `speed_rad_s` (one speed or a list; `speeds_rad_s` is the same) in rad/s;
    /// `edge_conditions` ("paper" or "natural") and `theory` ("paper" or "sanders", the CLI's
    /// `--theory`) override the tyre file's; `verify=True`
    /// cross-checks with the Rayleigh–Ritz solver as `--verify` (`meta["verify"]`).
    /// Returns a `Table` ("modes") with columns `n, m, parity, speed_rad_s, direction, f_hz,
    /// f_fixed_hz, omega_rad_s, root_type, kind, bending_share, w_share`.
    #[pyo3(signature = (speed_rad_s = None, n = None, fmax_hz = 1500.0, edge_conditions = None, verify = false, speeds_rad_s = None, theory = None))]
    #[allow(clippy::too_many_arguments)]
    fn modes<'py>(
        &self,
        py: Python<'py>,
        speed_rad_s: Option<&Bound<'py, PyAny>>,
        n: Option<&Bound<'py, PyAny>>,
        fmax_hz: f64,
        edge_conditions: Option<&str>,
        verify: bool,
        speeds_rad_s: Option<&Bound<'py, PyAny>>,
        theory: Option<&str>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let p = self.params(edge_conditions, theory)?;
        let settings = shell_ns(n)?;
        let speeds = match (speed_rad_s, speeds_rad_s) {
            (Some(_), Some(_)) => {
                return Err(py_err(InputError::bad_option(
                    "speeds_rad_s",
                    "given with speed_rad_s",
                    "give speed_rad_s or speeds_rad_s, not both",
                )))
            }
            (Some(s), None) => floats(s, "speed_rad_s")?,
            (None, Some(s)) => floats(s, "speeds_rad_s")?,
            (None, None) => vec![0.0],
        };
        let field = if speeds_rad_s.is_some() {
            "speeds_rad_s"
        } else {
            "speed_rad_s"
        };
        let settings = settings
            .speeds_rad_s(&speeds)
            .map_err(|e| py_err(e.for_field(field)))?
            .fmax_hz(float(fmax_hz, "fmax_hz")?)
            .map_err(py_err)?;
        if !verify {
            Shell::note_non_self_adjoint(py, &p)?;
        }
        let per_speed = chunked(
            py,
            &speeds,
            1,
            |s| -> Result<Vec<SpeedModes>, ShellError> {
                // One speed per chunk, so Ctrl-C is seen between speeds; a failed verification
                // is an error (ShellError::VerifyFailed), as `--verify`.
                let one = settings.clone().speeds_rad_s(s)?;
                Ok(vec![if verify {
                    let r = shell::verified_modes(&p, &one)?;
                    (r.modes, r.checks.into_iter().next().map(|c| c.verification), r.warnings)
                } else {
                    let (m, w) = shell::modes_checked(&p, &one)?;
                    (m, None, w)
                }])
            },
            py_err,
        )?;
        let mut modes = Vec::new();
        let mut checks = Vec::new();
        let mut warnings = Vec::new();
        for (&s, (m, v, w)) in speeds.iter().zip(per_speed) {
            warnings.extend(w);
            if let Some(v) = v {
                for r in &v.recovered {
                    warn(py, &format!(
                        "n={} {} mode at {:.6} Hz was missed by the scan and recovered from the Ritz bracket at {:.6} Hz",
                        r.n, r.parity, r.f_hz, r.ritz_hz
                    ))?;
                }
                for cm in &v.complex_modes {
                    warn(py, &format!(
                        "n={} {} has a complex eigenvalue pair {:.6} ± {:.6}i rad/s ({:.4} Hz, growth rate {:.4} 1/s; flutter, or divergence if the real part is 0): the paper's edge conditions are not self-adjoint with axial_tension != 0",
                        cm.n, cm.parity, cm.omega_rad_s, cm.omega_im_rad_s, cm.f_hz, cm.omega_im_rad_s
                    ))?;
                }
                checks.push(tirevib::json_object! { "speed_rad_s": s, "verification": v }.map_err(py_err)?);
            }
            modes.extend(m);
        }
        let mut meta = tirevib::json_object! {
            "tyre": self.tyre.tyre.name,
            "edge_conditions": p.edge_conditions,
            "fmax_hz": fmax_hz,
            "warnings": warnings,
        }
        .map_err(py_err)?;
        meta = Shell::theory_flag(&p, meta);
        if verify {
            meta["verify"] = serde_json::Value::Array(checks);
        }
        table(py, "modes", &modes, Some(meta))
    }

    /// One mode shape (`tirevib shell shape`): the mode (n, m, parity from m, direction) found
    /// in the spectrum at `speed_rad_s` below `fmax_hz`, sampled as U, V, W(x) of Eqs (12)–(14)
    /// on `points` axial points (columns `x_m, u, v, w`), or with `field=True` the field
    /// u, v, w(x, φ, t) on `points` × `phi_points` at time `time_s`. `meta["mode"]` is the mode.
    #[pyo3(signature = (n = 9, m = 0, speed_rad_s = 0.0, direction = None, in_plane = false, fmax_hz = 3000.0, points = 101, field = false, phi_points = 73, time_s = 0.0, edge_conditions = None, theory = None))]
    #[allow(clippy::too_many_arguments)]
    fn shape<'py>(
        &self,
        py: Python<'py>,
        n: i64,
        m: i64,
        speed_rad_s: f64,
        direction: Option<&str>,
        in_plane: bool,
        fmax_hz: f64,
        points: i64,
        field: bool,
        phi_points: i64,
        time_s: f64,
        edge_conditions: Option<&str>,
        theory: Option<&str>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let p = self.params(edge_conditions, theory)?;
        let n: u32 = int_in("n", n, 0, i64::from(shell::MAX_N))?;
        // m = -1, 1, 3, ... symmetric; 0, 2, 4, ... antisymmetric.
        let m: i32 = int_in("m", m, -1, i64::from(i32::MAX))?;
        let points: usize = int_in("points", points, 2, shell::MAX_POINTS as i64)?;
        let phi_points: usize = int_in("phi_points", phi_points, 2, shell::MAX_PHI_POINTS as i64)?;
        let settings = ShapeSettings::default().n(n).map_err(py_err)?.m(m);
        let settings = settings
            .speed_rad_s(float(speed_rad_s, "speed_rad_s")?)
            .map_err(py_err)?
            .time_s(float(time_s, "time_s")?)
            .map_err(py_err)?
            .fmax_hz(float(fmax_hz, "fmax_hz")?)
            .and_then(|s| s.points(points))
            .and_then(|s| s.phi_points(phi_points))
            .map_err(py_err)?;
        let direction = direction.map(|d| choice::<Direction>("direction", d)).transpose()?;
        let settings = settings.direction(direction).in_plane(in_plane);
        let (mode, rows, warnings) = py
            .detach(|| -> Result<_, ShellError> {
                let (mode, shape, warnings) = shell::mode_shape_checked(&p, &settings)?;
                let rows = if field {
                    Samples::Field(shape.field(points, phi_points, time_s, speed_rad_s))
                } else {
                    Samples::Axial(shape.sample(points))
                };
                Ok((mode, rows, warnings))
            })
            .map_err(py_err)?;
        let meta = Shell::theory_flag(
            &p,
            tirevib::json_object! { "tyre": self.tyre.tyre.name, "mode": mode, "warnings": warnings }
                .map_err(py_err)?,
        );
        match rows {
            Samples::Axial(s) => table_nodefault(py, "shape", &s, Some(meta)),
            Samples::Field(f) => table_nodefault(py, "field", &f, Some(meta)),
        }
    }

    /// Campbell diagram (`tirevib shell campbell`): the exact natural frequencies (zeros of
    /// F(ω), Eqs 26–35, as `modes`) over `speeds_rad_s`
    /// (or `speed_range = (start, stop, count)`, the CLI's `--speed-range`; default
    /// (0, 200, 41)), each branch tracked by the MAC of its mode shapes between successive
    /// speeds. Returns a `Table` ("branches") with columns `branch, n, m, branch_m, parity,
    /// direction, kind, speed_rad_s, f_hz, f_fixed_hz, omega_rad_s, root_type, mac`.
    #[pyo3(signature = (speeds_rad_s = None, n = None, fmax_hz = 1500.0, speed_range = None, edge_conditions = None, theory = None))]
    #[allow(clippy::too_many_arguments)]
    fn campbell<'py>(
        &self,
        py: Python<'py>,
        speeds_rad_s: Option<&Bound<'py, PyAny>>,
        n: Option<&Bound<'py, PyAny>>,
        fmax_hz: f64,
        speed_range: Option<&Bound<'py, PyTuple>>,
        edge_conditions: Option<&str>,
        theory: Option<&str>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let p = self.params(edge_conditions, theory)?;
        let settings = shell_ns(n)?;
        let speeds = speeds_or_range(speeds_rad_s, speed_range, "0:200:41")?;
        let field = if speeds_rad_s.is_some() {
            "speeds_rad_s"
        } else {
            "speed_range"
        };
        let settings = settings
            .speeds_rad_s(&speeds)
            .map_err(|e| py_err(e.for_field(field)))?
            .fmax_hz(float(fmax_hz, "fmax_hz")?)
            .map_err(py_err)?;
        Shell::note_non_self_adjoint(py, &p)?;
        let (pts, warnings) = background(py, move || shell::campbell_checked(&p, &settings))?.map_err(py_err)?;
        let meta = Shell::theory_flag(
            &p,
            tirevib::json_object! { "tyre": self.tyre.tyre.name, "edge_conditions": p.edge_conditions, "warnings": warnings }
                .map_err(py_err)?,
        );
        table(py, "branches", &pts, Some(meta))
    }

    fn __repr__(&self) -> String {
        format!("<shell model of {:?}>", self.tyre.tyre.name)
    }
}

/// A sampled mode shape: U, V, W(x) or the field u, v, w(x, φ, t).
enum Samples {
    Axial(Vec<shell::ShapePoint>),
    Field(Vec<shell::FieldPoint>),
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Shell>()
}
