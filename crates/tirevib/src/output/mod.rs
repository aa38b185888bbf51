//! Writing results: tables, CSV, JSON, atomically.
//!
//! Every computing command renders its result in one of the [`Format`]s. Row-shaped results
//! (lists of modes) go through [`render_rows`]: the same flat row struct gives the CSV columns,
//! the table columns and the elements of the JSON array, so the three always agree. Every
//! result is checked for NaN/infinity before anything is written ([`finite::check`]), and
//! files are written to a temporary file in the target directory and renamed into place
//! ([`write_atomic`]), so an interrupted run never leaves half a file. Frequency response
//! functions can also be written as UFF dataset 58 ([`uff`]), mode shapes with their geometry
//! as UFF datasets 2411 and 55 ([`uff55`]).

pub mod finite;
pub mod uff;
pub mod uff55;
pub mod write;

pub use write::write_atomic;

use serde::Serialize;
use std::io::Write;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Why a result could not be rendered or written. Every cause is kept as the error's source;
/// it converts into [`crate::Error`] with the same message.
#[derive(Debug, Error)]
pub enum OutputError {
    /// A result holds NaN or infinity (a numerical failure): nothing is written. `path` names
    /// the quantity (`modes[3].f_fixed_hz`).
    #[error("the result {path} is not a finite number (NaN or infinity): the model cannot compute it for these inputs; nothing was written")]
    NonFinite {
        /// The offending value's path in the result.
        path: String,
    },
    /// JSON serialisation failed.
    #[error("{0}")]
    Json(#[from] serde_json::Error),
    /// CSV serialisation failed.
    #[error("{0}")]
    Csv(#[from] csv::Error),
    /// The CSV text is not UTF-8.
    #[error("{0}")]
    Utf8(#[from] std::string::FromUtf8Error),
    /// `--format uff58` for a result that is not a frequency response function.
    #[error(
        "--format uff58 is only available for frequency response functions (tirevib belt mobility), not for {key}"
    )]
    Uff58Only {
        /// The result's JSON key (`modes`, `map`, …).
        key: String,
    },
    /// `--format uff55` for a result that is not a mode shape.
    #[error(
        "--format uff55 is only available for mode shapes (tirevib ring shape, tirevib shell shape), not for {key}"
    )]
    Uff55Only {
        /// The result's JSON key (`modes`, `map`, …).
        key: String,
    },
    /// A UFF dataset could not be built.
    #[error(transparent)]
    Uff(#[from] uff::UffError),
    /// Creating or writing a file failed.
    #[error("{action} {path}: {source}", path = path.display())]
    Io {
        /// What was being done ("cannot write").
        action: &'static str,
        /// The file or directory.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
}

/// Results of this module.
pub type Result<T, E = OutputError> = std::result::Result<T, E>;

/// Output formats of the computing commands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// Aligned, human-readable columns.
    Table,
    /// Comma-separated values with a header line.
    Csv,
    /// A JSON object (pretty-printed).
    Json,
    /// Universal File Format dataset 58 (FRF commands only: `tirevib belt mobility`).
    Uff58,
    /// Universal File Format datasets 2411 (nodes) and 55 (data at nodes): a mode shape with
    /// its geometry (`tirevib ring shape`, `tirevib shell shape`; see [`uff55`]).
    Uff55,
}

crate::input::named!(Format { "table" => Table, "csv" => Csv, "json" => Json, "uff58" => Uff58, "uff55" => Uff55 });

/// Fail if any number in `value` is NaN or infinite. Check typed values: a
/// `serde_json::Value` has already turned NaN into `null` (use [`value`] or
/// [`json_object!`](crate::json_object) to build JSON).
pub fn ensure_finite<T: Serialize + ?Sized>(value: &T) -> Result<()> {
    finite::check(value).map_err(|e| OutputError::NonFinite { path: e.0 })
}

/// `serde_json::to_value`, refusing NaN and infinity (which serde_json would turn into
/// `null`): the error names `key` and the path inside it (`p1[1]`).
pub fn value<T: Serialize + ?Sized>(key: &str, v: &T) -> Result<serde_json::Value> {
    finite::check(v).map_err(|e| OutputError::NonFinite {
        path: if e.0 == "<value>" {
            key.to_string()
        } else if e.0.starts_with('[') {
            format!("{key}{}", e.0)
        } else {
            format!("{key}.{}", e.0)
        },
    })?;
    Ok(serde_json::to_value(v)?)
}

/// A JSON object `{ "key": value, … }` whose values are checked to be finite (see
/// [`output::value`](crate::output::value)); evaluates to
/// `Result<serde_json::Value, tirevib::output::OutputError>`.
/// Use it instead of `serde_json::json!`, which writes NaN and infinity as `null`. Values may
/// be nested `json_object!{…}?` calls.
///
/// ```
/// let v = tirevib::json_object! { "tyre": "t", "f_hz": 12.5 }.unwrap();
/// assert_eq!(v["f_hz"], 12.5);
/// assert!(tirevib::json_object! { "f_hz": f64::NAN }.is_err());
/// ```
#[macro_export]
macro_rules! json_object {
    ($($key:literal : $value:expr),* $(,)?) => {
        (|| -> ::std::result::Result<$crate::output::JsonValue, $crate::output::OutputError> {
            #[allow(unused_mut)]
            let mut m = $crate::output::JsonMap::new();
            $( m.insert($key.to_string(), $crate::output::value($key, &$value)?); )*
            Ok($crate::output::JsonValue::Object(m))
        })()
    };
}

/// Re-exports for [`json_object!`](crate::json_object).
pub use serde_json::{Map as JsonMap, Value as JsonValue};

/// Render a list of flat rows. JSON is `{"<key>": [rows...], ...extra}`; `extra` adds
/// top-level fields (e.g. inputs or notes) to the JSON object only.
pub fn render_rows<T: Serialize>(
    rows: &[T],
    key: &str,
    extra: Option<serde_json::Value>,
    format: Format,
) -> Result<String> {
    ensure_finite(rows)?;
    match format {
        Format::Json => {
            let mut obj = serde_json::Map::new();
            obj.insert(key.to_string(), serde_json::to_value(rows)?);
            if let Some(serde_json::Value::Object(m)) = extra {
                obj.extend(m);
            }
            Ok(serde_json::to_string_pretty(&obj)? + "\n")
        }
        Format::Csv => csv_string(rows),
        Format::Table => table_string(rows),
        Format::Uff58 => Err(OutputError::Uff58Only { key: key.to_string() }),
        Format::Uff55 => Err(OutputError::Uff55Only { key: key.to_string() }),
    }
}

/// Like [`render_rows`], but an empty list still gives the CSV header (and the table's header
/// line): the column names are taken from `T::default()`. JSON gives an empty array.
pub fn render_rows_or_header<T: Serialize + Default>(
    rows: &[T],
    key: &str,
    extra: Option<serde_json::Value>,
    format: Format,
) -> Result<String> {
    if !rows.is_empty() || matches!(format, Format::Json | Format::Uff58 | Format::Uff55) {
        return render_rows(rows, key, extra, format);
    }
    let with_header = render_rows(&[T::default()], key, None, format)?;
    // Keep the header (CSV: one line; table: the header and its rule).
    let keep = if format == Format::Table { 2 } else { 1 };
    Ok(with_header.lines().take(keep).map(|l| format!("{l}\n")).collect())
}

/// CSV with a header line from the row struct's field names.
pub fn csv_string<T: Serialize>(rows: &[T]) -> Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r)?;
    }
    let bytes = w.into_inner().map_err(|e| csv::Error::from(e.into_error()))?;
    Ok(String::from_utf8(bytes)?)
}

/// Aligned columns: the CSV rendering, padded. Floats are shown with up to 6 significant
/// decimals for readability (CSV and JSON keep full precision).
pub fn table_string<T: Serialize>(rows: &[T]) -> Result<String> {
    let text = csv_string(rows)?;
    let mut rdr = csv::ReaderBuilder::new()
        .has_headers(false)
        .from_reader(text.as_bytes());
    let mut cells: Vec<Vec<String>> = Vec::new();
    for rec in rdr.records() {
        let rec = rec?;
        cells.push(rec.iter().map(pretty_cell).collect());
    }
    let ncol = cells.iter().map(Vec::len).max().unwrap_or(0);
    let widths: Vec<usize> = (0..ncol)
        .map(|j| {
            cells
                .iter()
                .filter_map(|r| r.get(j))
                .map(|s| s.chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    for (i, r) in cells.iter().enumerate() {
        let line: Vec<String> = r
            .iter()
            .enumerate()
            // Numbers right-aligned, text left-aligned.
            .map(|(j, s)| {
                if s.parse::<f64>().is_ok() {
                    format!("{s:>w$}", w = widths[j])
                } else {
                    format!("{s:<w$}", w = widths[j])
                }
            })
            .collect();
        out.push_str(line.join("  ").trim_end());
        out.push('\n');
        if i == 0 {
            out.push_str(&"-".repeat(widths.iter().sum::<usize>() + 2 * ncol.saturating_sub(1)));
            out.push('\n');
        }
    }
    Ok(out)
}

fn pretty_cell(s: &str) -> String {
    if s.contains('.') || s.contains('e') {
        if let Ok(v) = s.parse::<f64>() {
            let a = v.abs();
            return if a != 0.0 && !(1e-3..1e7).contains(&a) {
                format!("{v:.5e}")
            } else {
                let t = format!("{v:.6}");
                let t = t.trim_end_matches('0');
                t.trim_end_matches('.').to_string()
            };
        }
    }
    s.to_string()
}

/// A JSON value as pretty-printed text with a final newline (the layout of every JSON output).
/// Build the value with [`json_object!`](crate::json_object) so that NaN is refused.
pub fn pretty_json(value: &serde_json::Value) -> Result<String> {
    Ok(serde_json::to_string_pretty(value)? + "\n")
}

/// A typed value as pretty-printed JSON text with a final newline (the layout of
/// [`pretty_json`]), refusing NaN and infinity before anything is rendered (the error names the
/// path, `mobility[3][4][0]`). The value is serialised directly, without building a
/// `serde_json::Value` first, which costs a tenth of it for a large grid. A struct's fields are
/// written in declaration order (a `serde_json::Value` sorts them), so a struct standing for
/// one of the commands' JSON objects declares its fields in sorted order, and holds nested
/// structs as `serde_json::Value` ([`value`]), to give the same text.
pub fn json_string<T: Serialize + ?Sized>(value: &T) -> Result<String> {
    ensure_finite(value)?;
    Ok(serde_json::to_string_pretty(value)? + "\n")
}

/// Print to stdout, or write atomically to `out` when given.
pub fn emit(text: &str, out: Option<&Path>) -> Result<()> {
    match out {
        Some(p) => write_atomic(p, text.as_bytes()),
        None => {
            let mut so = std::io::stdout().lock();
            // A closed pipe (`| head`) is not an error worth reporting.
            let _ = so.write_all(text.as_bytes());
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Serialize)]
    struct Row {
        n: u32,
        f_hz: f64,
        direction: &'static str,
    }

    #[test]
    fn csv_table_and_json_agree() {
        let rows = [
            Row {
                n: 2,
                f_hz: 12.345678912,
                direction: "forward",
            },
            Row {
                n: 10,
                f_hz: 0.5,
                direction: "backward",
            },
        ];
        let csv = render_rows(&rows, "modes", None, Format::Csv).unwrap();
        assert_eq!(csv.lines().next().unwrap(), "n,f_hz,direction");
        assert!(csv.contains("12.345678912"));
        let t = render_rows(&rows, "modes", None, Format::Table).unwrap();
        assert!(t.contains("12.345679") && t.contains("backward"), "{t}");
        let j: serde_json::Value = serde_json::from_str(
            &render_rows(&rows, "modes", Some(serde_json::json!({"tyre": "x"})), Format::Json).unwrap(),
        )
        .unwrap();
        assert_eq!(j["modes"][1]["n"], 10);
        assert_eq!(j["tyre"], "x");
    }

    #[test]
    fn nan_is_refused_before_writing() {
        let rows = [Row {
            n: 2,
            f_hz: f64::NAN,
            direction: "forward",
        }];
        let e = render_rows(&rows, "modes", None, Format::Csv).unwrap_err().to_string();
        assert!(e.contains("[0].f_hz"), "{e}");
    }

    #[test]
    fn json_objects_refuse_non_finite_values_naming_the_key() {
        let p1 = [0.0, f64::NAN];
        let e = crate::json_object! { "tyre": "x", "p1": p1 }.unwrap_err().to_string();
        assert!(e.contains("the result p1[1] is not a finite number"), "{e}");
        #[derive(Serialize)]
        struct R {
            rms_hz: f64,
        }
        let e = crate::json_object! { "fit": R { rms_hz: f64::INFINITY } }
            .unwrap_err()
            .to_string();
        assert!(e.contains("fit.rms_hz"), "{e}");
        let v = crate::json_object! { "a": 1.5, "inner": crate::json_object! { "b": [1, 2] }? }.unwrap();
        assert_eq!(v, serde_json::json!({ "a": 1.5, "inner": { "b": [1, 2] } }));
    }

    #[test]
    fn typed_json_is_the_text_of_its_value_and_refuses_nan() {
        #[derive(Serialize)]
        struct Sorted<'a> {
            f_hz: &'a [f64],
            grid: &'a [[f64; 2]],
            n: Vec<i64>,
            tyre: &'a str,
            warnings: [u8; 0],
        }
        let grid = [[0.5, -1.25e-17], [3.0, 4.0]];
        let v = Sorted {
            f_hz: &[1.0, 2.0],
            grid: &grid,
            n: vec![-1, 2],
            tyre: "t",
            warnings: [],
        };
        let value =
            crate::json_object! { "tyre": "t", "n": [-1, 2], "f_hz": [1.0, 2.0], "grid": grid, "warnings": [0u8; 0] }
                .unwrap();
        assert_eq!(json_string(&v).unwrap(), pretty_json(&value).unwrap());
        let mut bad = grid;
        bad[1][0] = f64::NAN;
        let e = json_string(&Sorted { grid: &bad, ..v }).unwrap_err().to_string();
        assert!(e.contains("the result grid[1][0] is not a finite number"), "{e}");
    }

    #[derive(Serialize, Default)]
    struct Empty {
        n: u32,
        f_hz: f64,
    }

    #[test]
    fn an_empty_result_keeps_its_header() {
        let rows: [Empty; 0] = [];
        assert_eq!(
            render_rows_or_header(&rows, "modes", None, Format::Csv).unwrap(),
            "n,f_hz\n"
        );
        assert_eq!(
            render_rows_or_header(&rows, "modes", None, Format::Table).unwrap(),
            "n  f_hz\n-------\n"
        );
        let j = render_rows_or_header(&rows, "modes", None, Format::Json).unwrap();
        assert_eq!(
            serde_json::from_str::<serde_json::Value>(&j).unwrap()["modes"],
            serde_json::json!([])
        );
        let one = [Empty { n: 2, f_hz: 1.0 }];
        assert_eq!(
            render_rows_or_header(&one, "modes", None, Format::Csv).unwrap(),
            render_rows(&one, "modes", None, Format::Csv).unwrap()
        );
    }
}
