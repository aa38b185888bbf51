//! `t.ring`: the rotating ring on an elastic foundation (Tielking 1965,
//! `ring-inextensible-rotating.txt`), as `tirevib ring …`.

use crate::args::{float, floats, int_in, ints};
use crate::tyre::Tyre;
use crate::{py_err, table, table_nodefault};
use pyo3::prelude::*;
use tirevib::ring::{self, RingModel, RingSettings, ShapeSettings};

/// The ring model of a tyre (its `[ring]` section).
#[pyclass(module = "tirevib", frozen)]
pub struct Ring {
    pub tyre: Tyre,
}

impl Ring {
    /// The ring section, with the spin tension switched on by `spin_tension=True` (a tyre
    /// file's `spin_tension = true` stays on without it), as the CLI's `--spin-tension`.
    fn params(&self, spin_tension: bool) -> PyResult<ring::RingParams> {
        let p = *self.tyre.tyre.ring().map_err(py_err)?;
        Ok(if spin_tension { p.with_spin_tension(true) } else { p })
    }
}

/// The CLI's JSON extras with `spin_tension: true` added when the tension is on.
fn with_spin_flag(p: &ring::RingParams, mut extra: serde_json::Value) -> serde_json::Value {
    if p.spin_tension {
        extra["spin_tension"] = serde_json::Value::Bool(true);
    }
    extra
}

#[pymethods]
impl Ring {
    /// Natural frequencies (`tirevib ring modes`): for every wave number `n` (s ≥ 1) and speed
    /// Ω [rad/s] the inextensible ring's two waves p = 2Ωs/(s²+1) ± p̄ (Eqs 25–41) and/or the
    /// extensible ring's four roots of the quartic of Eqs (18)–(19).
    ///
    /// Returns a `Table` ("modes") with columns `model, branch, n, speed_rad_s, direction,
    /// f_rotating_hz, f_fixed_hz, direction_fixed, standing_hz, node_speed_ratio, p_rad_s`;
    /// `meta["unstable"]` lists the (model, n, speed) without a real frequency, `meta["warnings"]`
    /// the numerical-health warnings (as the CLI JSON's `warnings`). `spin_tension=True`
    /// adds the hoop tension ρha²Ω² of the spin (beyond the paper; `--spin-tension`).
    #[pyo3(signature = (speeds_rad_s = None, n = None, model = "both", spin_tension = false))]
    fn modes<'py>(
        &self,
        py: Python<'py>,
        speeds_rad_s: Option<&Bound<'py, PyAny>>,
        n: Option<&Bound<'py, PyAny>>,
        model: &str,
        spin_tension: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let p = self.params(spin_tension)?;
        let mut settings = RingSettings::default();
        if let Some(n) = n {
            settings = settings.n(ints(n, "n")?).map_err(py_err)?;
        }
        if let Some(s) = speeds_rad_s {
            settings = settings.speeds_rad_s(&floats(s, "speeds_rad_s")?).map_err(py_err)?;
        }
        let model: RingModel = crate::args::choice("model", model)?;
        let res = ring::modes(&p, &settings.model(model)).map_err(py_err)?;
        let meta =
            tirevib::json_object! { "tyre": self.tyre.tyre.name, "unstable": res.unstable, "warnings": res.warnings }
                .map_err(py_err)?;
        table_nodefault(py, "modes", &res.modes, Some(with_spin_flag(&p, meta)))
    }

    /// Critical speeds per wave number s ≥ 2 (`tirevib ring critical-speeds`): the speed at
    /// which p̄ = 0 (Eq 36) and the speed at which the backward wave stands still in space
    /// (`note` says why a speed is missing, e.g. with the spin tension).
    #[pyo3(signature = (n = None, spin_tension = false))]
    fn critical_speeds<'py>(
        &self,
        py: Python<'py>,
        n: Option<&Bound<'py, PyAny>>,
        spin_tension: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let p = self.params(spin_tension)?;
        let mut settings = RingSettings::default();
        if let Some(n) = n {
            settings = settings.n(ints(n, "n")?).map_err(py_err)?;
        }
        let (rows, warnings) = ring::critical_speeds_checked(&p, &settings);
        let meta = tirevib::json_object! { "tyre": self.tyre.tyre.name, "warnings": warnings }.map_err(py_err)?;
        table(py, "critical_speeds", &rows, Some(with_spin_flag(&p, meta)))
    }

    /// The standing wave of Eq (39) at time `time_s` (`tirevib ring shape`): columns
    /// `phi_deg, w, v` on `points` angles from 0° to 360°.
    #[pyo3(signature = (n = 2, speed_rad_s = 0.0, time_s = 0.0, points = 361, spin_tension = false))]
    fn shape<'py>(
        &self,
        py: Python<'py>,
        n: i64,
        speed_rad_s: f64,
        time_s: f64,
        points: i64,
        spin_tension: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let p = self.params(spin_tension)?;
        // s >= 1 (Eq 39).
        let n: u32 = int_in("n", n, 1, i64::from(ring::MAX_N))?;
        let points: usize = int_in("points", points, 2, ring::MAX_POINTS as i64)?;
        let (speed_rad_s, time_s) = (float(speed_rad_s, "speed_rad_s")?, float(time_s, "time_s")?);
        let settings = ShapeSettings::default()
            .n(n)
            .points(points)
            .and_then(|s| s.speed_rad_s(speed_rad_s))
            .and_then(|s| s.time_s(time_s))
            .map_err(py_err)?;
        let pts = py.detach(|| ring::shape(&p, &settings)).map_err(py_err)?;
        table_nodefault(py, "shape", &pts, None)
    }

    fn __repr__(&self) -> String {
        format!("<ring model of {:?}>", self.tyre.tyre.name)
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Ring>()
}
