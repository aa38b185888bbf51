//! Input validation shared by every model: the error type [`InputError`] (field, value, allowed
//! range), the range checks in [`validate`], and [`Named`], the stable lower-case names of the
//! option enums (the spelling used in tyre files, JSON and on the command line).
//!
//! This module is a leaf: models use it, it uses no model.

pub mod validate;

use thiserror::Error;

/// Invalid input.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum InputError {
    /// A value outside its allowed range.
    #[error("{field} = {v} is out of range: allowed {allowed}", v = Num(*value))]
    OutOfRange { field: String, value: f64, allowed: String },
    /// NaN or infinity.
    #[error("{field} = {v} is not a finite number", v = Num(*value))]
    NotFinite { field: String, value: f64 },
    /// The TOML could not be parsed or does not match the schema (unknown or missing keys,
    /// wrong types). `origin` is the file name or `preset NAME`.
    #[error("{origin}: {message}")]
    Parse { origin: String, message: String },
    /// No preset of that name.
    #[error("unknown preset '{name}'; available: {available}")]
    UnknownPreset { name: String, available: String },
    /// The tyre has no section for the requested model.
    #[error("{origin} has no [{section}] section (needed by this command)")]
    MissingSection { origin: String, section: String },
    /// A command-line value is invalid.
    #[error("{option} = {value:?} is invalid: {reason}")]
    BadOption {
        option: String,
        value: String,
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
        if plain.len() <= 16 {
            f.write_str(&plain)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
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
    }

    #[test]
    fn control_characters_are_escaped() {
        assert_eq!(escape_control("a\u{1b}[31mb\tc"), "a\\u{1b}[31mb\\tc");
        assert_eq!(escape_control("plain é"), "plain é");
    }
}
