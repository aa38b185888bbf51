//! Keyword arguments: Python numbers, sequences and names into the library's values, with the
//! command line's range checks and messages (the field is the keyword's name, which is the
//! CLI JSON name: `speeds_rad_s = "200000" is invalid: allowed range [-100000, 100000] rad/s`).

use crate::py_err;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyFloat, PyInt, PyList, PyString, PyTuple};
use tirevib::input::{InputError, Named, Num};

/// A number or an iterable of numbers (list, tuple, range, numpy array), all finite.
pub fn floats(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<Vec<f64>> {
    let bad = |why: &str| py_err(InputError::bad_option(field, repr(obj), why));
    // Scalars are checked by type first: a failed `extract` builds an exception (slow).
    let scalar = obj.is_instance_of::<PyFloat>() || (obj.is_instance_of::<PyInt>() && !obj.is_instance_of::<PyBool>());
    let values: Vec<f64> = if scalar {
        vec![obj.extract::<f64>()?]
    } else if obj.is_instance_of::<PyString>() {
        return Err(bad("expected a number or a sequence of numbers"));
    } else {
        let mut out = Vec::new();
        for item in obj
            .try_iter()
            .map_err(|_| bad("expected a number or a sequence of numbers"))?
        {
            out.push(item?.extract::<f64>().map_err(|_| bad("expected finite numbers"))?);
        }
        out
    };
    if values.is_empty() {
        return Err(bad("empty list"));
    }
    if let Some(v) = values.iter().find(|v| !v.is_finite()) {
        return Err(py_err(InputError::bad_option(
            field,
            Num(*v).to_string(),
            "expected finite numbers",
        )));
    }
    Ok(values)
}

/// One finite number.
pub fn float(x: f64, field: &str) -> PyResult<f64> {
    if !x.is_finite() {
        return Err(py_err(InputError::bad_option(
            field,
            Num(x).to_string(),
            "expected a finite number",
        )));
    }
    Ok(x)
}

/// An integer or an iterable of integers (list, tuple, range, numpy integer array).
pub fn ints(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<Vec<i64>> {
    let bad = |why: &str| py_err(InputError::bad_option(field, repr(obj), why));
    let values: Vec<i64> = if obj.is_instance_of::<PyBool>() {
        return Err(bad("expected an integer or a sequence of integers"));
    } else if obj.is_instance_of::<PyInt>() {
        vec![obj.extract::<i64>().map_err(|_| bad("integer out of range"))?]
    } else if !(obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>())
        && obj.hasattr("__index__").unwrap_or(false)
        && !obj.hasattr("__len__").unwrap_or(false)
    {
        // numpy integer scalars
        vec![obj.extract::<i64>().map_err(|_| bad("integer out of range"))?]
    } else {
        let mut out = Vec::new();
        for item in obj
            .try_iter()
            .map_err(|_| bad("expected an integer or a sequence of integers like range(2, 9)"))?
        {
            out.push(
                item?
                    .extract::<i64>()
                    .map_err(|_| bad("expected integers like range(2, 9) or [2, 3, 5]"))?,
            );
        }
        out
    };
    if values.is_empty() {
        return Err(bad("empty list"));
    }
    Ok(values)
}

/// An integer keyword in `[lo, hi]` as the library's integer type. Keywords are taken as Python
/// ints (`i64`), so a negative count is a `ValueError` naming the field instead of pyo3's
/// `OverflowError`; the library's settings check the same range again.
pub fn int_in<T: TryFrom<i64>>(field: &str, v: i64, lo: i64, hi: i64) -> PyResult<T> {
    let bad = || {
        py_err(InputError::bad_option(
            field,
            v.to_string(),
            format!("allowed range [{lo}, {hi}]"),
        ))
    };
    if !(lo..=hi).contains(&v) {
        return Err(bad());
    }
    T::try_from(v).map_err(|_| bad())
}

/// A library enum by its name (`"radial"`, `"both"`).
pub fn choice<T: Named>(field: &str, name: &str) -> PyResult<T> {
    T::from_name(name).ok_or_else(|| {
        let names: Vec<&str> = T::VARIANTS.iter().map(|(n, _)| *n).collect();
        py_err(InputError::bad_option(
            field,
            name,
            format!("expected one of {}", names.join(", ")),
        ))
    })
}

/// Speeds from `speeds_rad_s` (any list) or `speed_range = (start, stop, count)` (the CLI's
/// `--speed-range start:stop:count`, the same equally spaced values).
pub fn speeds_or_range(
    speeds: Option<&Bound<'_, PyAny>>,
    range: Option<&Bound<'_, PyTuple>>,
    default: &str,
) -> PyResult<Vec<f64>> {
    match (speeds, range) {
        (Some(_), Some(_)) => Err(py_err(InputError::bad_option(
            "speed_range",
            "given with speeds_rad_s",
            "give speeds_rad_s or speed_range, not both",
        ))),
        (Some(s), None) => floats(s, "speeds_rad_s"),
        (None, Some(r)) => {
            let text = repr(r.as_any());
            let bad = |why: &str| py_err(InputError::bad_option("speed_range", text.clone(), why));
            let (a, b, n): (f64, f64, usize) = r
                .extract()
                .map_err(|_| bad("expected (start, stop, count), e.g. (0, 200, 41)"))?;
            if !(a.is_finite() && b.is_finite()) || b < a {
                return Err(bad("need finite start <= stop"));
            }
            if !(2..=1_000_000).contains(&n) {
                return Err(bad("count must be in [2, 1000000]"));
            }
            Ok(tirevib::linspace(a, b, n))
        }
        (None, None) => {
            let (a, rest) = default.split_once(':').expect("default range");
            let (b, n) = rest.split_once(':').expect("default range");
            Ok(tirevib::linspace(
                a.parse().expect("default range"),
                b.parse().expect("default range"),
                n.parse().expect("default range"),
            ))
        }
    }
}

/// `repr(obj)`, shortened for messages.
pub fn repr(obj: &Bound<'_, PyAny>) -> String {
    let r = obj.repr().map(|s| s.to_string()).unwrap_or_else(|_| "?".into());
    if r.chars().count() > 60 {
        format!("{}…", r.chars().take(60).collect::<String>())
    } else {
        r
    }
}
