//! Writing results: tables, CSV, JSON, atomically.
//!
//! Every computing command renders its result in one of the [`Format`]s. Row-shaped results
//! (lists of modes) go through [`render_rows`]: the same flat row struct gives the CSV columns,
//! the table columns and the elements of the JSON array, so the three always agree. Every
//! result is checked for NaN/infinity before anything is written ([`finite::check`]), and
//! files are written to a temporary file in the target directory and renamed into place
//! ([`write_atomic`]), so an interrupted run never leaves half a file.

pub mod finite;
pub mod uff;

use serde::Serialize;
use std::io::Write;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Why a result could not be rendered or written. Every cause is kept as the error's source.
#[derive(Debug, Error)]
pub enum OutputError {
    /// A NaN or infinity in the result (the path names the offending value).
    #[error("{0}")]
    NonFinite(#[from] finite::NonFinite),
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

type Result<T, E = OutputError> = std::result::Result<T, E>;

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
}

crate::input::named!(Format { "table" => Table, "csv" => Csv, "json" => Json, "uff58" => Uff58 });

/// Fail if any number in `value` is NaN or infinite.
pub fn ensure_finite<T: Serialize + ?Sized>(value: &T) -> Result<()> {
    Ok(finite::check(value)?)
}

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
    }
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

/// Write `bytes` to `path` atomically: a temporary file in the same directory, flushed and
/// synced, then renamed over the target. Parent directories are created.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let io = |action: &'static str| {
        move |source| OutputError::Io {
            action,
            path: path.to_path_buf(),
            source,
        }
    };
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    std::fs::create_dir_all(&dir).map_err(io("cannot create directory for"))?;
    let file_name = path
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let tmp = dir.join(format!(".{file_name}.tmp-{}", std::process::id()));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(io("cannot write"))
}

/// A JSON value as pretty-printed text with a final newline, refused if it holds a NaN or an
/// infinity (serde_json would write `null`).
pub fn render_json(value: &serde_json::Value) -> Result<String> {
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
    fn atomic_write_replaces_whole_file_and_leaves_no_temp() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("sub/out.csv");
        write_atomic(&p, b"first").unwrap();
        write_atomic(&p, b"second").unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "second");
        let names: Vec<_> = std::fs::read_dir(p.parent().unwrap())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1, "{names:?}");
    }
}
