//! `tirevib.Tyre`: a validated tyre (the TOML tyre file of the command line) and its models.

use crate::args::repr;
use crate::{py_err, py_object};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyType};
use std::path::PathBuf;
use std::sync::Arc;
use tirevib::input::InputError;
use tirevib::tyre::{self, Tyre as LibTyre};

/// A tyre: a name, a description and the parameter sections of the models it has
/// (`[ring]`, `[shell]`, `[belt]` + `[sidewall]`, `[rolling]`), validated exactly as a tyre file
/// of the command line (unknown or missing keys and out-of-range values raise `ValueError`
/// naming the field, its value and the allowed range).
///
/// Build one with `Tyre.preset(name)`, `Tyre.from_toml(path)`, `Tyre.from_toml_text(text)` or
/// `Tyre.from_dict(d)`; `t.with_values({"ring.youngs_modulus": 1.1e9})` returns a modified copy.
/// The models are `t.ring`, `t.shell`, `t.belt`, `t.rolling`.
#[pyclass(module = "tirevib", frozen, name = "Tyre")]
#[derive(Clone)]
pub struct Tyre {
    pub tyre: Arc<LibTyre>,
}

impl Tyre {
    fn new(tyre: LibTyre) -> Self {
        Tyre { tyre: Arc::new(tyre) }
    }

    /// The tyre as a TOML table (the tyre file's content).
    fn table(&self) -> PyResult<toml::Table> {
        toml::Table::try_from(&*self.tyre).map_err(|e| PyValueError::new_err(e.to_string()))
    }
}

#[pymethods]
impl Tyre {
    /// A built-in preset by name (see `tirevib.presets()`; `tirevib presets`).
    #[classmethod]
    fn preset(_cls: &Bound<'_, PyType>, name: &str) -> PyResult<Tyre> {
        Ok(Tyre::new(tyre::preset(name).map_err(py_err)?.tyre))
    }

    /// Read and validate a TOML tyre file (the CLI's `--tire FILE`).
    #[classmethod]
    fn from_toml(_cls: &Bound<'_, PyType>, path: PathBuf) -> PyResult<Tyre> {
        Ok(Tyre::new(LibTyre::from_file(&path).map_err(py_err)?))
    }

    /// Parse and validate tyre-file text; `source` names it in error messages.
    #[classmethod]
    #[pyo3(signature = (text, source = "<text>"))]
    fn from_toml_text(_cls: &Bound<'_, PyType>, text: &str, source: &str) -> PyResult<Tyre> {
        Ok(Tyre::new(LibTyre::from_toml(text, source).map_err(py_err)?))
    }

    /// A tyre from a dict with the tyre file's structure:
    /// `{"name": "...", "ring": {"radius": 0.3, ...}, ...}`.
    #[classmethod]
    #[pyo3(signature = (d, source = "<dict>"))]
    fn from_dict(_cls: &Bound<'_, PyType>, d: &Bound<'_, PyDict>, source: &str) -> PyResult<Tyre> {
        let table: toml::Table = pythonize::depythonize(d.as_any()).map_err(|e| {
            py_err(InputError::Parse {
                origin: source.to_string(),
                message: e.to_string(),
            })
        })?;
        Ok(Tyre::new(LibTyre::from_table(table, source).map_err(py_err)?))
    }

    /// A copy with some values replaced: keys are `"section.key"` as in the tyre file
    /// (`"ring.youngs_modulus"`, `"sidewall.radius"`) or `"name"`/`"description"`. The result is
    /// validated like a tyre file.
    fn with_values(&self, values: &Bound<'_, PyDict>) -> PyResult<Tyre> {
        let mut table = self.table()?;
        for (k, v) in values.iter() {
            let key: String = k.extract()?;
            let value: toml::Value = pythonize::depythonize(&v).map_err(|_| {
                py_err(InputError::bad_option(
                    &key,
                    repr(&v),
                    "expected a number, string or boolean",
                ))
            })?;
            set_key(&mut table, &key, value, &self.tyre.origin)?;
        }
        Ok(Tyre::new(
            LibTyre::from_table(table, &self.tyre.origin).map_err(py_err)?,
        ))
    }

    /// The value of `"section.key"` (or `"name"`).
    fn get<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Bound<'py, PyAny>> {
        let table = self.table()?;
        let v = match key.split_once('.') {
            Some((s, k)) => table.get(s).and_then(|t| t.get(k)),
            None => table.get(key),
        };
        let v = v.ok_or_else(|| {
            py_err(InputError::MissingSection {
                origin: self.tyre.origin.clone(),
                section: key.to_string(),
            })
        })?;
        pythonize::pythonize(py, v).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// Display name.
    #[getter]
    fn name(&self) -> &str {
        &self.tyre.name
    }

    /// Free text: where the data come from.
    #[getter]
    fn description(&self) -> Option<&str> {
        self.tyre.description.as_deref()
    }

    /// Where the tyre came from (`preset NAME`, a file path, `<dict>`).
    #[getter]
    fn origin(&self) -> &str {
        &self.tyre.origin
    }

    /// The model sections present, in tyre-file order.
    #[getter]
    fn sections(&self) -> Vec<&'static str> {
        let t = &*self.tyre;
        [
            ("ring", t.ring.is_some()),
            ("shell", t.shell.is_some()),
            ("belt", t.belt.is_some()),
            ("sidewall", t.sidewall.is_some()),
            ("rolling", t.rolling.is_some()),
        ]
        .into_iter()
        .filter_map(|(n, present)| present.then_some(n))
        .collect()
    }

    /// The tyre as a dict with the tyre file's structure (every key, defaults filled in).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py_object(py, "tyre", &*self.tyre)
    }

    /// The tyre as tyre-file text (TOML); `Tyre.from_toml_text` reads it back exactly.
    fn to_toml(&self) -> PyResult<String> {
        toml::to_string(&*self.tyre).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// The rotating ring (Tielking 1965): `modes`, `critical_speeds`, `shape`.
    #[getter]
    fn ring(&self) -> crate::ring::Ring {
        crate::ring::Ring { tyre: self.clone() }
    }

    /// The rotating free-edge shell: `modes`, `shape`, `campbell`.
    #[getter]
    fn shell(&self) -> crate::shell::Shell {
        crate::shell::Shell { tyre: self.clone() }
    }

    /// The belt + sidewall model: `map`, `mobility`, `peaks`, `impulse`, `closed_form`.
    #[getter]
    fn belt(&self) -> crate::belt::Belt {
        crate::belt::Belt { tyre: self.clone() }
    }

    /// The loaded rolling tyre: `modes`, `special_point`, `discriminant`, `campbell`, `shape`,
    /// `identify`.
    #[getter]
    fn rolling(&self) -> crate::rolling::Rolling {
        crate::rolling::Rolling { tyre: self.clone() }
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String, String))> {
        let this = slf.get();
        let ctor = slf.get_type().getattr("from_toml_text")?;
        Ok((ctor, (this.to_toml()?, this.tyre.origin.clone())))
    }

    fn __repr__(&self) -> String {
        format!(
            "Tyre({:?}, sections={:?}, origin={:?})",
            self.tyre.name,
            self.sections(),
            self.tyre.origin
        )
    }

    /// Tyres are equal when their names, descriptions and sections are (not their origins).
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Tyre>().is_ok_and(|o| {
            let o = &*o.get().tyre;
            LibTyre {
                origin: o.origin.clone(),
                ..(*self.tyre).clone()
            } == *o
        })
    }
}

fn set_key(table: &mut toml::Table, key: &str, value: toml::Value, origin: &str) -> PyResult<()> {
    match key.split_once('.') {
        Some((section, k)) => match table.get_mut(section).and_then(|s| s.as_table_mut()) {
            Some(s) => {
                s.insert(k.to_string(), value);
                Ok(())
            }
            None => Err(py_err(InputError::MissingSection {
                origin: origin.to_string(),
                section: section.to_string(),
            })),
        },
        None => {
            table.insert(key.to_string(), value);
            Ok(())
        }
    }
}

/// The TOML text of a built-in preset (`tirevib presets --show NAME`).
#[pyfunction]
fn preset_toml(name: &str) -> PyResult<&'static str> {
    Ok(tyre::preset(name).map_err(py_err)?.toml)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Tyre>()?;
    m.add_function(wrap_pyfunction!(preset_toml, m)?)?;
    Ok(())
}
