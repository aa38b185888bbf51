//! Input validation shared by every model: the error type [`InputError`] (field, value, allowed
//! range), the range checks in [`validate`], and [`Named`], the stable lower-case names of the
//! option enums (the spelling used in tyre files, JSON and on the command line).
//!
//! This module is a leaf: models use it, it uses no model.

pub mod fields;
pub mod validate;

use thiserror::Error;

/// Invalid input.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum InputError {
    /// A value outside its allowed range.
    #[error("{field} = {v} is out of range: allowed {allowed}", v = Num(*value))]
    OutOfRange {
        /// The field's name as in the tyre file (`section.key`), or the option or quantity.
        field: String,
        /// The value given.
        value: f64,
        /// The allowed range, with its unit (`<= 1e9 Pa`).
        allowed: String,
    },
    /// NaN or infinity.
    #[error("{field} = {v} is not a finite number", v = Num(*value))]
    NotFinite {
        /// The field's name as in the tyre file (`section.key`), or the option or quantity.
        field: String,
        /// The value given (NaN or ±infinity).
        value: f64,
    },
    /// The TOML could not be parsed or does not match the schema (unknown or missing keys,
    /// wrong types). `origin` is the file name or `preset NAME`.
    #[error("{origin}: {message}")]
    Parse {
        /// The file name or `preset NAME`.
        origin: String,
        /// What is wrong (the parser's message).
        message: String,
    },
    /// No preset of that name.
    #[error("unknown preset '{name}'; available: {available}")]
    UnknownPreset {
        /// The name asked for.
        name: String,
        /// The preset names, comma-separated.
        available: String,
    },
    /// The tyre has no section for the requested model.
    #[error("{origin} has no [{section}] section (needed by this command)")]
    MissingSection {
        /// The file name or `preset NAME`.
        origin: String,
        /// The missing section (`ring`, `shell`, `belt`, `sidewall` or `rolling`).
        section: String,
    },
    /// A request needs more work (or memory) than allowed; checked before anything starts.
    #[error("this request needs {n} {unit}; the limit is {l} ({how}); {narrow}", n = Approx(*needed), l = Approx(*limit))]
    TooMuchWork {
        /// The work (or memory) the request needs, in `unit`.
        needed: f64,
        /// The limit, in `unit`.
        limit: f64,
        /// What is counted (`work units (...)`, `scan points per wave number ...`).
        unit: String,
        /// Where the limit comes from (`raise it with --max-work`).
        how: String,
        /// How to make the request smaller.
        narrow: String,
    },
    /// A command-line value is invalid.
    #[error("{option} = {value:?} is invalid: {reason}")]
    BadOption {
        /// The option's name (`--df`), or the library's field name.
        option: String,
        /// The value given, as text.
        value: String,
        /// Why it is invalid.
        reason: String,
    },
}

impl InputError {
    /// An [`InputError::OutOfRange`].
    pub fn out_of_range(field: &str, value: f64, allowed: impl Into<String>) -> Self {
        InputError::OutOfRange {
            field: field.to_string(),
            value,
            allowed: allowed.into().trim_end().to_string(),
        }
    }

    /// The same error naming `name` instead of its field: the command line shows its option
    /// names (`speeds_rad_s` → `--speeds`), the Python package its keywords.
    pub fn for_field(self, name: &str) -> Self {
        match self {
            InputError::OutOfRange { value, allowed, .. } => InputError::OutOfRange {
                field: name.to_string(),
                value,
                allowed,
            },
            InputError::NotFinite { value, .. } => InputError::NotFinite {
                field: name.to_string(),
                value,
            },
            InputError::BadOption { value, reason, .. } => InputError::BadOption {
                option: name.to_string(),
                value,
                reason,
            },
            other => other,
        }
    }

    /// The same error with the library's field names replaced by `names` (pairs of library
    /// name and option name), in the field and in the explanation: the command line's
    /// `df_hz = "3" is invalid: allowed range [1e-6, 2] Hz (and <= fmax_hz)` becomes
    /// `--df = "3" is invalid: allowed range [1e-6, 2] Hz (and <= --fmax)`.
    pub fn for_options(self, names: &[(&str, &str)]) -> Self {
        let rename = |text: &str| {
            let mut out = text.to_string();
            for (lib, opt) in names {
                out = out.replace(lib, opt);
            }
            out
        };
        let field = match &self {
            InputError::OutOfRange { field, .. } | InputError::NotFinite { field, .. } => field.clone(),
            InputError::BadOption { option, .. } => option.clone(),
            _ => return self,
        };
        let Some((_, opt)) = names.iter().find(|(lib, _)| *lib == field) else {
            return self;
        };
        match self.for_field(opt) {
            InputError::OutOfRange { field, value, allowed } => InputError::OutOfRange {
                field,
                value,
                allowed: rename(&allowed),
            },
            InputError::BadOption { option, value, reason } => InputError::BadOption {
                option,
                value,
                reason: rename(&reason),
            },
            other => other,
        }
    }

    /// An [`InputError::BadOption`].
    pub fn bad_option(option: &str, value: impl Into<String>, reason: impl Into<String>) -> Self {
        InputError::BadOption {
            option: option.to_string(),
            value: value.into(),
            reason: reason.into(),
        }
    }
}

/// A number as messages show it: the shortest exact decimal when it is short (`0.3`,
/// `200000`), otherwise exponent form (`1e308`, `5e-324`), never hundreds of digits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let plain = self.0.to_string();
        let exp = format!("{:e}", self.0);
        let a = self.0.abs();
        let outside = a != 0.0 && !(1e-4..1e6).contains(&a);
        if plain.len() > 16 || (outside && exp.len() < plain.len()) {
            f.write_str(&exp)
        } else {
            f.write_str(&plain)
        }
    }
}

/// A count or size in three significant digits (`4.1e12`, `1e7`, `52000`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Approx(pub f64);

impl std::fmt::Display for Approx {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = self.0;
        if v.abs() < 1e6 && v == v.round() {
            return write!(f, "{v}");
        }
        f.write_str(&exponent_form(v, 2))
    }
}

/// A computed value as warnings show it: four significant digits, trailing zeros dropped
/// (`378.5`, `0.02`, `6.455e10`, `1.409e-12`); exponent form outside [1e-3, 1e6). The full
/// value belongs in a number field beside the message (`Warning::value`, `limit`, `f_hz`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sig(pub f64);

impl std::fmt::Display for Sig {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = self.0;
        let a = v.abs();
        if v == 0.0 || !v.is_finite() {
            return write!(f, "{v}");
        }
        if !(1e-3..1e6).contains(&a) {
            return f.write_str(&exponent_form(v, 3));
        }
        let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
        f.write_str(trim_zeros(&format!("{v:.decimals$}")))
    }
}

/// `v` as `mantissa e exponent` with `decimals` decimals of the mantissa, trailing zeros
/// dropped (`4.1e12`).
fn exponent_form(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$e}");
    let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
    format!("{}e{e}", trim_zeros(m))
}

/// A decimal without trailing zeros after its point (`2.50` → `2.5`, `3.0` → `3`).
fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

/// One line of text, as every error is printed: line breaks folded into spaces (blank lines
/// dropped, each line trimmed) and control characters escaped ([`escape_control`]).
pub fn one_line(text: &str) -> String {
    let folded: Vec<&str> = text.lines().map(str::trim).filter(|l| !l.is_empty()).collect();
    escape_control(&folded.join(" "))
}

/// `text` with control characters (other than none) escaped as `\u{1b}`, `\n`, `\t`, so
/// that echoed input cannot break a one-line message or drive a terminal.
pub fn escape_control(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// An enum whose variants have stable lower-case names: the spelling used in tyre files,
/// JSON output and command-line options.
pub trait Named: Sized + Copy + PartialEq + 'static {
    /// Every variant with its name, in documentation order.
    const VARIANTS: &'static [(&'static str, Self)];

    /// The variant's name.
    fn name(self) -> &'static str {
        Self::VARIANTS
            .iter()
            .find(|(_, v)| *v == self)
            .map(|(n, _)| *n)
            .expect("every variant is listed in VARIANTS")
    }

    /// The variant with this name, if any.
    fn from_name(name: &str) -> Option<Self> {
        Self::VARIANTS.iter().find(|(n, _)| *n == name).map(|(_, v)| *v)
    }
}

/// Implements [`Named`] (and `Display`) for an enum from a list of `"name" => Variant` pairs.
macro_rules! named {
    ($t:ty { $($name:literal => $v:ident),+ $(,)? }) => {
        impl $crate::input::Named for $t {
            const VARIANTS: &'static [(&'static str, Self)] = &[$(($name, <$t>::$v)),+];
        }
        impl std::fmt::Display for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str($crate::input::Named::name(*self))
            }
        }
    };
}
pub(crate) use named;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages_are_compact() {
        assert_eq!(Num(1e308).to_string(), "1e308");
        assert_eq!(Num(5e-324).to_string(), "5e-324");
        assert_eq!(Num(-0.3).to_string(), "-0.3");
        assert_eq!(Num(220000.0).to_string(), "220000");
        assert_eq!(Num(f64::NAN).to_string(), "NaN");
        let e = InputError::out_of_range("ring.pressure", 1e308, "<= 1e9 Pa").to_string();
        assert_eq!(e, "ring.pressure = 1e308 is out of range: allowed <= 1e9 Pa");
        assert_eq!(Num(1e13).to_string(), "1e13");
        assert_eq!(Num(1e-6).to_string(), "1e-6");
        assert_eq!(Num(1.5e8).to_string(), "1.5e8");
        assert_eq!(Num(123456789.0).to_string(), "123456789");
        assert_eq!(Approx(3.8552602903505774e11).to_string(), "3.86e11");
        assert_eq!(Approx(1e7).to_string(), "1e7");
        assert_eq!(Approx(52000.0).to_string(), "52000");
    }

    #[test]
    fn sig_keeps_four_significant_digits() {
        for (v, text) in [
            (378.49999999, "378.5"),
            (64550000000.000046, "6.455e10"),
            (1.40910e-12, "1.409e-12"),
            (0.02, "0.02"),
            (-0.0123456, "-0.01235"),
            (6.0, "6"),
            (999.96, "1000"),
            (123456.7, "123457"),
            (0.0, "0"),
        ] {
            assert_eq!(Sig(v).to_string(), text, "{v}");
        }
    }

    #[test]
    fn control_characters_are_escaped() {
        assert_eq!(escape_control("a\u{1b}[31mb\tc"), "a\\u{1b}[31mb\\tc");
        assert_eq!(escape_control("plain é"), "plain é");
    }
}
