//! `tirevib._native`: the compiled part of the Python package `tirevib` (PyO3).
//!
//! Every call goes through the same library functions, row structs and validation as the
//! command line, so a Python result equals the CLI's JSON field for field (same names, same
//! numbers). Results are built here as plain Python objects: tables of numpy columns
//! (module `columns`), complex grids as numpy arrays, and the CLI's JSON extras as dicts. The
//! user-facing classes (`Table`, `Result`) and the study/plot helpers are pure Python in
//! `python/tirevib/`.
//!
//! Long computations release the GIL (`Python::detach`) and run in chunks with a signal check
//! between chunks, so Ctrl-C interrupts them (module `work`).

mod args;
mod belt;
mod columns;
mod report;
mod ring;
mod rolling;
mod shell;
mod tyre;
mod work;

use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyDict;
use serde::Serialize;
use tirevib::input::one_line;

pyo3::create_exception!(
    _native,
    NumericalError,
    PyRuntimeError,
    "A root finder or solver failed, or a result is not finite (the CLI's exit status 3)."
);

/// A library error as a Python exception: invalid input is `ValueError` (the CLI's one-line
/// message: field, value, allowed range), a numerical failure `tirevib.NumericalError`, a file
/// problem `OSError`.
pub(crate) fn py_err(e: impl Into<tirevib::Error>) -> PyErr {
    let e: tirevib::Error = e.into();
    let text = one_line(&e.to_string());
    match e.kind() {
        tirevib::ErrorKind::Input => PyValueError::new_err(text),
        tirevib::ErrorKind::Numerical => NumericalError::new_err(text),
        tirevib::ErrorKind::Io => PyOSError::new_err(text),
    }
}

/// The report crate's errors.
pub(crate) fn report_err(e: tirevib_report::Error) -> PyErr {
    match e {
        tirevib_report::Error::Model(m) => py_err(m),
        tirevib_report::Error::Plot { .. } => PyOSError::new_err(one_line(&e.to_string())),
        other => PyValueError::new_err(one_line(&other.to_string())),
    }
}

/// A JSON value as Python objects (dict, list, str, float, int, bool, None).
pub(crate) fn py_value<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    pythonize::pythonize(py, v).map_err(|e| PyRuntimeError::new_err(e.to_string()))
}

/// Any serialisable value (checked to be finite, as the CLI does) as Python objects.
pub(crate) fn py_object<'py, T: Serialize + ?Sized>(py: Python<'py>, key: &str, v: &T) -> PyResult<Bound<'py, PyAny>> {
    let value = tirevib::output::value(key, v).map_err(py_err)?;
    py_value(py, &value)
}

/// `tirevib._table.Table(key, columns, meta)` from rows of a library row struct: the rows are
/// the JSON array `key` of the CLI's output and `meta` its other top-level fields.
pub(crate) fn table<'py, T: Serialize + Default>(
    py: Python<'py>,
    key: &str,
    rows: &[T],
    meta: Option<serde_json::Value>,
) -> PyResult<Bound<'py, PyAny>> {
    tirevib::output::ensure_finite(rows).map_err(py_err)?;
    let cols = columns::Columns::from_rows(rows, Some(&T::default())).map_err(PyRuntimeError::new_err)?;
    table_from(py, key, &cols, meta)
}

/// Like [`table`] for row types without `Default` (never empty, or no column names needed).
pub(crate) fn table_nodefault<'py, T: Serialize>(
    py: Python<'py>,
    key: &str,
    rows: &[T],
    meta: Option<serde_json::Value>,
) -> PyResult<Bound<'py, PyAny>> {
    tirevib::output::ensure_finite(rows).map_err(py_err)?;
    let cols = columns::Columns::from_rows(rows, None).map_err(PyRuntimeError::new_err)?;
    table_from(py, key, &cols, meta)
}

fn table_from<'py>(
    py: Python<'py>,
    key: &str,
    cols: &columns::Columns,
    meta: Option<serde_json::Value>,
) -> PyResult<Bound<'py, PyAny>> {
    static TABLE: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
    let cls = TABLE.get_or_try_init(py, || -> PyResult<Py<PyAny>> {
        Ok(py.import("tirevib._table")?.getattr("Table")?.unbind())
    })?;
    let meta = match meta {
        Some(v) => py_value(py, &v)?,
        None => PyDict::new(py).into_any(),
    };
    cls.bind(py).call1((key, cols.to_dict(py)?, meta, cols.absent(py)?))
}

/// `tirevib._table.Result(fields)`: a JSON object of the CLI (maps, mobilities, impulse
/// responses) with its arrays as numpy arrays.
pub(crate) fn result<'py>(py: Python<'py>, fields: Bound<'py, PyDict>) -> PyResult<Bound<'py, PyAny>> {
    static RESULT: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
    let cls = RESULT.get_or_try_init(py, || -> PyResult<Py<PyAny>> {
        Ok(py.import("tirevib._table")?.getattr("Result")?.unbind())
    })?;
    cls.bind(py).call1((fields,))
}

/// Names of the built-in presets, sorted (`tirevib presets`).
#[pyfunction]
fn presets() -> Vec<&'static str> {
    tirevib::tyre::preset_names()
}

/// The version of the Rust library this package was built from.
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

/// Benchmark helper: the median wall time [s] of `repeats` calls of a library function with
/// no Python in between, for comparing with the Python call (`benchmarks/bench.py`).
/// `what` is `"ring_modes"` (one wave number at one speed, inextensible) or `"belt_map"` (the
/// full map n = 0..nmax × df..fmax, the sweep the CLI runs).
#[pyfunction]
#[pyo3(signature = (what, tyre, repeats = 5, nmax = 36, fmax_hz = 1000.0, df_hz = 1.0))]
fn _rust_seconds(
    py: Python<'_>,
    what: &str,
    tyre: &tyre::Tyre,
    repeats: usize,
    nmax: u32,
    fmax_hz: f64,
    df_hz: f64,
) -> PyResult<f64> {
    let t = tyre.tyre.clone();
    let mut times = py
        .detach(|| -> Result<Vec<f64>, tirevib::Error> {
            let mut times = Vec::with_capacity(repeats);
            for _ in 0..repeats.max(1) {
                let start = std::time::Instant::now();
                match what {
                    "ring_modes" => {
                        let p = t.ring()?;
                        let settings = tirevib::ring::RingSettings::default()
                            .n([2])?
                            .speeds_rad_s(&[0.0])?
                            .model(tirevib::ring::RingModel::Inextensible);
                        std::hint::black_box(tirevib::ring::modes(p, &settings)?);
                    }
                    _ => {
                        let (b, s) = t.belt()?;
                        let model = tirevib::belt::BeltModel::new(b, s, 0.0)?;
                        let probe = tirevib::belt::sweep::Probe {
                            force: tirevib::belt::Component::Radial,
                            force_at: 0.0,
                            response: tirevib::belt::Component::Radial,
                            response_at: 0.0,
                        };
                        let ns: Vec<i64> = (0..=nmax as i64).collect();
                        let f = tirevib::belt::sweep::frequency_grid(fmax_hz, df_hz);
                        std::hint::black_box(tirevib::belt::sweep::map(&model, &probe, &ns, &f, None)?);
                    }
                }
                times.push(start.elapsed().as_secs_f64());
            }
            Ok(times)
        })
        .map_err(py_err)?;
    times.sort_by(f64::total_cmp);
    Ok(times[times.len() / 2])
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("NumericalError", m.py().get_type::<NumericalError>())?;
    m.add_function(wrap_pyfunction!(presets, m)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    m.add_function(wrap_pyfunction!(_rust_seconds, m)?)?;
    tyre::register(m)?;
    ring::register(m)?;
    shell::register(m)?;
    belt::register(m)?;
    rolling::register(m)?;
    report::register(m)?;
    Ok(())
}
