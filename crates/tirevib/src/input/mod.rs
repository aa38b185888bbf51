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
    #[error("{field} = {value} is out of range: allowed {allowed}")]
    OutOfRange { field: String, value: f64, allowed: String },
    /// NaN or infinity.
    #[error("{field} = {value} is not a finite number")]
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
