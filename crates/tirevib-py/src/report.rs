//! `tirevib.report(...)`: the HTML report of every model (`tirevib report`).

use crate::tyre::Tyre;
use crate::work::background;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use tirevib_report::{self as rep, DEFAULT_PRESETS};

/// The folder name of a tyre in the report: the preset name, the file stem, or a slug of the
/// name (the CLI names presets and files the same way).
fn dir_name(t: &tirevib::tyre::Tyre) -> String {
    if let Some(p) = t.origin.strip_prefix("preset ") {
        return p.to_string();
    }
    let path = std::path::Path::new(&t.origin);
    match (path.extension(), path.file_stem()) {
        (Some(_), Some(stem)) => stem.to_string_lossy().into_owned(),
        _ => rep::slug(&t.name),
    }
}

/// Write the HTML report (figures, CSV/JSON and UFF58 files) of every model section of each
/// tyre to the folder `out` (`tirevib report`); `tyres` are `Tyre` objects or preset names,
/// default the paper presets ring-wrangler, shell-example, wrangler-fig13, input-i. The folder
/// is built hidden and renamed into place. Returns a dict: `index` (the path of index.html),
/// `tyres`, `sections`, `files`, `elapsed_s`.
#[pyfunction]
#[pyo3(signature = (tyres = None, out = PathBuf::from("report")), text_signature = "(tyres=None, out='report')")]
fn report<'py>(py: Python<'py>, tyres: Option<Vec<Bound<'py, PyAny>>>, out: PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let mut list = Vec::new();
    match tyres {
        Some(items) => {
            for item in items {
                let t = match item.cast::<Tyre>() {
                    Ok(t) => (*t.get().tyre).clone(),
                    Err(_) => {
                        let name: String = item.extract()?;
                        tirevib::tyre::preset(&name).map_err(crate::py_err)?.tyre
                    }
                };
                let dir = dir_name(&t);
                list.push((t, dir));
            }
        }
        None => {
            let available = tirevib::tyre::preset_names();
            for name in DEFAULT_PRESETS.iter().filter(|n| available.contains(n)) {
                list.push((
                    tirevib::tyre::preset(name).map_err(crate::py_err)?.tyre,
                    name.to_string(),
                ));
            }
        }
    }
    let s = background(py, move || rep::run(&list, &out, None))?.map_err(crate::report_err)?;
    let d = PyDict::new(py);
    d.set_item("index", s.index)?;
    d.set_item("tyres", s.tyres)?;
    d.set_item("sections", s.sections)?;
    d.set_item("files", s.files)?;
    d.set_item("elapsed_s", s.elapsed.as_secs_f64())?;
    Ok(d)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(report, m)?)
}
