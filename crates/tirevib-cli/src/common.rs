//! Pieces shared by every subcommand: choosing the tyre, output options, list parsers.

use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::Args;
use std::path::PathBuf;
use tirevib::diagnostics::Warning;
use tirevib::input::Named;
use tirevib::output::Format;
use tirevib::tyre::{preset, InputError, Tyre};

/// Default of `--max-work`: work units a command may need (see [`check_work`]).
pub const DEFAULT_MAX_WORK: f64 = 1e7;

/// Work units of one output row (formatting and memory cost more than one evaluation).
pub const ROW_COST: f64 = 10.0;

static MAX_WORK: std::sync::OnceLock<f64> = std::sync::OnceLock::new();

/// Set the work limit of this process (from `--max-work`).
pub fn set_max_work(limit: f64) -> Result<(), InputError> {
    if !(limit.is_finite() && limit > 0.0) {
        return Err(InputError::bad_option(
            "--max-work",
            tirevib::input::Num(limit).to_string(),
            "must be a finite number > 0",
        ));
    }
    let _ = MAX_WORK.set(limit);
    Ok(())
}

/// Refuse, before starting, a request that needs more than `--max-work` work units: model
/// evaluations (solves, characteristic-function evaluations, root sets) plus [`ROW_COST`] per
/// output row. `unit` says what is counted, `narrow` which options to narrow.
pub fn check_work(needed: f64, unit: &str, narrow: &str) -> Result<(), InputError> {
    let limit = *MAX_WORK.get().unwrap_or(&DEFAULT_MAX_WORK);
    if needed <= limit {
        return Ok(());
    }
    Err(InputError::TooMuchWork {
        needed,
        limit,
        unit: format!("work units ({unit})"),
        how: "raise it with --max-work".into(),
        narrow: format!("or narrow {narrow}"),
    })
}

/// `--tire FILE | --preset NAME`.
#[derive(Debug, Clone, Args)]
pub struct TyreArgs {
    /// Tyre description file (TOML).
    #[arg(long, value_name = "FILE", conflicts_with = "preset")]
    pub tire: Option<PathBuf>,
    /// Built-in preset (see `tirevib presets`).
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
}

impl TyreArgs {
    /// The selected tyre, or the given default preset when neither option is present.
    pub fn load(&self, default_preset: &str) -> crate::Result<Tyre> {
        match (&self.tire, &self.preset) {
            (Some(path), _) => Ok(Tyre::from_file(path)?),
            (None, Some(name)) => Ok(preset(name)?.tyre),
            (None, None) => Ok(preset(default_preset)?.tyre),
        }
    }
}

/// The value parser of an option whose values are a library enum's names ([`Named`]).
pub fn choice<T: Named + Send + Sync>() -> impl TypedValueParser<Value = T> {
    PossibleValuesParser::new(T::VARIANTS.iter().map(|(name, _)| *name))
        .map(|name| T::from_name(&name).expect("clap accepted only the listed names"))
}

/// Print `text` to stdout, or write it atomically to `out`.
pub fn emit(text: &str, out: Option<&std::path::Path>) -> crate::Result<()> {
    Ok(tirevib::output::emit(text, out)?)
}

/// The text of a file the user named; `action` says what it is for the error message
/// ("cannot read frequencies file").
pub fn read_file(path: &std::path::Path, action: &'static str) -> crate::Result<String> {
    std::fs::read_to_string(path).map_err(|source| {
        tirevib::Error::Io {
            action,
            path: path.to_path_buf(),
            source,
        }
        .into()
    })
}

/// The JSON extras `extra` (an object) with the result's `warnings` added as the top-level
/// array (empty when the result is trustworthy; always present, README "Numerical health").
pub fn with_warnings(mut extra: serde_json::Value, warnings: &[Warning]) -> crate::Result<serde_json::Value> {
    extra["warnings"] = tirevib::output::value("warnings", warnings)?;
    Ok(extra)
}

/// Each warning as one line `warning: …` on stderr (in every format; after the output is
/// written, so that a failed command prints only its error).
pub fn print_warnings(warnings: &[Warning]) {
    for w in warnings {
        eprintln!("warning: {}", tirevib::input::one_line(&w.message));
    }
}

/// Render rows (an empty list keeps its CSV/table header), write them to stdout or `out`, and
/// when the list is empty say why on stderr (`note: no modes: …`).
pub fn emit_rows<T: serde::Serialize + Default>(
    rows: &[T],
    key: &str,
    extra: Option<serde_json::Value>,
    format: Format,
    out: Option<&std::path::Path>,
    why_empty: impl FnOnce() -> String,
) -> crate::Result<()> {
    let text = tirevib::output::render_rows_or_header(rows, key, extra, format)?;
    emit(&text, out)?;
    if rows.is_empty() {
        eprintln!("note: no {}: {}", key.replace('_', " "), why_empty());
    }
    Ok(())
}

/// `--format` and `--out`.
#[derive(Debug, Clone, Args)]
pub struct OutputArgs {
    /// Output format.
    #[arg(long, value_parser = choice::<Format>(), default_value_t = Format::Table)]
    pub format: Format,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long, value_name = "PATH")]
    pub out: Option<PathBuf>,
}

/// Parse a list of integers: `2..8` (inclusive), `2,3,5`, or a mix `0,2..4,9`.
pub fn parse_int_list(option: &str, text: &str) -> Result<Vec<i64>, InputError> {
    let bad = |why: &str| InputError::bad_option(option, text, why);
    let mut out = Vec::new();
    for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        if let Some((a, b)) = part.split_once("..") {
            let a: i64 = a
                .trim()
                .parse()
                .map_err(|_| bad("expected integers like 2..8 or 2,3,5"))?;
            let b: i64 = b
                .trim()
                .trim_start_matches('=')
                .parse()
                .map_err(|_| bad("expected integers like 2..8 or 2,3,5"))?;
            if b < a {
                return Err(bad("range end is below its start"));
            }
            if b - a > 100_000 {
                return Err(bad("range has more than 100000 values"));
            }
            out.extend(a..=b);
        } else {
            out.push(part.parse().map_err(|_| bad("expected integers like 2..8 or 2,3,5"))?);
        }
    }
    if out.is_empty() {
        return Err(bad("empty list"));
    }
    Ok(out)
}

/// Parse a comma-separated list of finite numbers.
pub fn parse_f64_list(option: &str, text: &str) -> Result<Vec<f64>, InputError> {
    let out: Vec<f64> = text
        .split(',')
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .map(|p| p.parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect::<Option<Vec<_>>>()
        .ok_or_else(|| InputError::bad_option(option, text, "expected finite numbers like 0,50,100"))?;
    if out.is_empty() {
        return Err(InputError::bad_option(option, text, "empty list"));
    }
    Ok(out)
}

/// Parse `start:stop:count` into `count` equally spaced values (inclusive ends).
pub fn parse_range(option: &str, text: &str) -> Result<Vec<f64>, InputError> {
    let bad = |why: &str| InputError::bad_option(option, text, why);
    let parts: Vec<&str> = text.split(':').collect();
    if parts.len() != 3 {
        return Err(bad("expected start:stop:count, e.g. 0:200:41"));
    }
    let a: f64 = parts[0].trim().parse().map_err(|_| bad("start is not a number"))?;
    let b: f64 = parts[1].trim().parse().map_err(|_| bad("stop is not a number"))?;
    let n: usize = parts[2]
        .trim()
        .parse()
        .map_err(|_| bad("count is not a whole number"))?;
    if !(a.is_finite() && b.is_finite()) || b < a {
        return Err(bad("need finite start <= stop"));
    }
    if !(2..=1_000_000).contains(&n) {
        return Err(bad("count must be in [2, 1000000]"));
    }
    Ok(tirevib::linspace(a, b, n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn int_lists_and_ranges() {
        assert_eq!(parse_int_list("--n", "2..5").unwrap(), vec![2, 3, 4, 5]);
        assert_eq!(parse_int_list("--n", "0,2..3,9").unwrap(), vec![0, 2, 3, 9]);
        assert_eq!(parse_int_list("--n", "1..=2").unwrap(), vec![1, 2]);
        assert!(parse_int_list("--n", "5..2").unwrap_err().to_string().contains("--n"));
        assert!(parse_int_list("--n", "a").is_err());
    }

    #[test]
    fn float_lists_and_linear_ranges() {
        assert_eq!(parse_f64_list("--speeds", "0, 50,100").unwrap(), vec![0.0, 50.0, 100.0]);
        assert!(parse_f64_list("--speeds", "0,nan").is_err());
        let r = parse_range("--speed-range", "0:200:41").unwrap();
        assert_eq!(r.len(), 41);
        assert_eq!(r[40], 200.0);
        assert!((r[1] - 5.0).abs() < 1e-12);
        assert!(parse_range("--speed-range", "0:200").is_err());
    }
}
