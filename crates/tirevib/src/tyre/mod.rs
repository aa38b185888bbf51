//! Tyre description files and built-in presets.
//!
//! A tyre file is TOML. It holds a `name`, an optional `description`, and any subset of model
//! sections (`[ring]`, and the sections of the other models). Unknown keys anywhere are errors,
//! as are missing required keys; every numeric value is validated with its field name, value
//! and allowed range.

mod presets;

pub use crate::input::InputError;
pub use presets::{preset, preset_names, Preset};

use crate::belt::{BeltParams, SidewallParams};
use crate::ring::RingParams;
use crate::rolling::RollingParams;
use crate::shell::ShellParams;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A tyre description: a name and the parameter sections of the models it supports.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Tyre {
    /// Display name.
    pub name: String,
    /// Free text: where the data come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// Rotating ring (Tielking 1965).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ring: Option<RingParams>,
    /// Rotating free-edge shell.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shell: Option<ShellParams>,
    /// Belt of the belt + sidewall model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub belt: Option<BeltParams>,
    /// Sidewalls of the belt + sidewall model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sidewall: Option<SidewallParams>,
    /// Loaded rolling tyre with contact patch.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rolling: Option<RollingParams>,
    /// Where the tyre came from (file path or `preset NAME`); not part of the file.
    #[serde(skip)]
    pub origin: String,
}

impl Tyre {
    /// Parse and validate a tyre from TOML text. `source` names it in error messages.
    pub fn from_toml(text: &str, source: &str) -> Result<Self, InputError> {
        let mut tyre: Tyre = toml::from_str(text).map_err(|e| toml_error(&e, text, source))?;
        tyre.origin = source.to_string();
        tyre.validate()?;
        Ok(tyre)
    }

    /// Validate a tyre given as an already-parsed TOML table (a tyre file's structure built in
    /// code, e.g. from a Python dict): as [`Tyre::from_toml`], but there is no text, so an error
    /// names `source` without a line and column.
    pub fn from_table(table: toml::Table, source: &str) -> Result<Self, InputError> {
        let mut tyre: Tyre = toml::Value::Table(table)
            .try_into()
            .map_err(|e: toml::de::Error| InputError::Parse {
                origin: source.to_string(),
                message: crate::input::one_line(e.message()),
            })?;
        tyre.origin = source.to_string();
        tyre.validate()?;
        Ok(tyre)
    }

    /// Read, parse and validate a tyre file.
    pub fn from_file(path: &Path) -> crate::Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|source| crate::Error::Io {
            action: "cannot read tyre file",
            path: path.to_path_buf(),
            source,
        })?;
        Ok(Self::from_toml(&text, &path.display().to_string())?)
    }

    /// Validate every section present.
    pub fn validate(&self) -> Result<(), InputError> {
        if let Some(r) = &self.ring {
            r.validate()?;
        }
        if let Some(s) = &self.shell {
            s.validate()?;
        }
        if let Some(b) = &self.belt {
            b.validate()?;
        }
        if let Some(s) = &self.sidewall {
            s.validate()?;
        }
        if let Some(r) = &self.rolling {
            r.validate()?;
        }
        Ok(())
    }

    /// The section a command needs, or a clear error naming the tyre and the section.
    pub fn require<'a, T>(&'a self, section: &str, value: &'a Option<T>) -> Result<&'a T, InputError> {
        value.as_ref().ok_or_else(|| InputError::MissingSection {
            origin: self.origin.clone(),
            section: section.to_string(),
        })
    }

    /// The ring section.
    pub fn ring(&self) -> Result<&RingParams, InputError> {
        self.require("ring", &self.ring)
    }

    /// The shell section.
    pub fn shell(&self) -> Result<&ShellParams, InputError> {
        self.require("shell", &self.shell)
    }

    /// The belt and sidewall sections (the belt model needs both).
    pub fn belt(&self) -> Result<(&BeltParams, &SidewallParams), InputError> {
        Ok((
            self.require("belt", &self.belt)?,
            self.require("sidewall", &self.sidewall)?,
        ))
    }

    /// The rolling section.
    pub fn rolling(&self) -> Result<&RollingParams, InputError> {
        self.require("rolling", &self.rolling)
    }
}

impl RingParams {
    /// The `[ring]` section of a tyre (validated when the tyre was read), or an error naming the
    /// tyre and the missing section.
    pub fn from_tyre(tyre: &Tyre) -> Result<Self, InputError> {
        tyre.ring().copied()
    }
}

impl RollingParams {
    /// The `[rolling]` section of a tyre (validated when the tyre was read), or an error naming
    /// the tyre and the missing section.
    pub fn from_tyre(tyre: &Tyre) -> Result<Self, InputError> {
        tyre.rolling().copied()
    }
}

impl ShellParams {
    /// The `[shell]` section of a tyre (validated when the tyre was read), or an error naming
    /// the tyre and the missing section.
    pub fn from_tyre(tyre: &Tyre) -> Result<Self, InputError> {
        tyre.shell().copied()
    }
}

impl crate::belt::BeltTyre {
    /// The `[belt]` and `[sidewall]` sections of a tyre (validated when the tyre was read), or
    /// an error naming the tyre and the missing section.
    pub fn from_tyre(tyre: &Tyre) -> Result<Self, InputError> {
        let (belt, sidewall) = tyre.belt()?;
        Ok(Self {
            belt: *belt,
            sidewall: *sidewall,
        })
    }
}

/// toml's messages span several lines (with a caret under the offending text); fold them so
/// the command line can print one line.
/// A TOML error as one clean line: `SOURCE:LINE:COLUMN: message (key `k`)`, without the
/// parser's source snippet; the key is named when the message does not already name it.
fn toml_error(e: &toml::de::Error, text: &str, source: &str) -> InputError {
    let message = crate::input::one_line(e.message());
    let Some(span) = e.span() else {
        return InputError::Parse {
            origin: source.to_string(),
            message,
        };
    };
    let start = span.start.min(text.len());
    let before = &text[..start];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = text[line_start..start].chars().count() + 1;
    let line_text = text[line_start..].lines().next().unwrap_or("");
    let key = line_text
        .split_once('=')
        .map(|(k, _)| k.trim().trim_matches('"'))
        .filter(|k| !k.is_empty() && !k.starts_with('[') && !k.starts_with('#'));
    let message = match key {
        Some(k) if !message.contains(&format!("`{k}`")) => format!("{message} (key `{k}`)"),
        _ => message,
    };
    InputError::Parse {
        origin: format!("{source}:{line}:{column}"),
        message,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"
name = "t"
[ring]
radius = 0.3
thickness = 0.01
density = 1100.0
youngs_modulus = 0.5e9
pressure = 2.0e5
foundation_stiffness = 2.0e6
"#;

    #[test]
    fn parses_a_ring_tyre() {
        let t = Tyre::from_toml(GOOD, "test").unwrap();
        assert_eq!(t.ring().unwrap().radius, 0.3);
    }

    #[test]
    fn unknown_key_is_an_error_naming_the_key() {
        let e = Tyre::from_toml(&GOOD.replace("pressure", "presure"), "f.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("f.toml") && e.contains("presure"), "{e}");
        assert!(!e.contains('\n'));
    }

    #[test]
    fn a_table_validates_as_its_text_does_and_its_errors_have_no_line() {
        let table: toml::Table = toml::from_str(GOOD).unwrap();
        assert_eq!(
            Tyre::from_table(table.clone(), "t").unwrap().ring,
            Tyre::from_toml(GOOD, "t").unwrap().ring
        );
        let mut bad = table;
        bad["ring"].as_table_mut().unwrap().remove("radius");
        let e = Tyre::from_table(bad, "<dict>").unwrap_err().to_string();
        assert!(e.starts_with("<dict>: ") && e.contains("missing field `radius`"), "{e}");
    }

    #[test]
    fn toml_errors_give_file_line_column_and_key_without_the_snippet() {
        let text = GOOD.replace("pressure", "presure");
        let line = text.lines().position(|l| l.starts_with("presure")).unwrap() + 1;
        let e = Tyre::from_toml(&text, "f.toml").unwrap_err().to_string();
        assert!(
            e.starts_with(&format!("f.toml:{line}:1: unknown field `presure`, expected one of")),
            "{e}"
        );
        assert!(!e.contains(" | ") && !e.contains("TOML parse error"), "{e}");
        // A wrong type: the message names the key the parser's message leaves out.
        let text = GOOD.replace("density = 1100.0", "density = \"heavy\"");
        let line = text.lines().position(|l| l.starts_with("density")).unwrap() + 1;
        let e = Tyre::from_toml(&text, "f.toml").unwrap_err().to_string();
        assert!(
            e.starts_with(&format!("f.toml:{line}:11: ")) && e.ends_with("(key `density`)"),
            "{e}"
        );
    }

    #[test]
    fn missing_key_is_an_error_naming_the_key() {
        let e = Tyre::from_toml(&GOOD.replace("density = 1100.0\n", ""), "f.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("density"), "{e}");
    }

    #[test]
    fn bad_value_names_field_value_and_range() {
        let e = Tyre::from_toml(&GOOD.replace("radius = 0.3", "radius = -0.3"), "f")
            .unwrap_err()
            .to_string();
        assert!(e.contains("ring.radius = -0.3") && e.contains("> 0"), "{e}");
        let e = Tyre::from_toml(&GOOD.replace("radius = 0.3", "radius = nan"), "f")
            .unwrap_err()
            .to_string();
        assert!(e.contains("ring.radius") && e.contains("not a finite"), "{e}");
    }

    #[test]
    fn poisson_ratio_outside_its_range_is_rejected() {
        let shell = "name = \"s\"\n[shell]\nradius = 0.1\nthickness = 0.002\nlength = 0.2\npoisson_ratio = 0.6\ndensity = 1452.0\nyoungs_modulus = 0.45e9\n";
        let e = Tyre::from_toml(shell, "s.toml").unwrap_err().to_string();
        assert_eq!(e, "shell.poisson_ratio = 0.6 is out of range: allowed in (-1, 0.5)");
        let ok = shell.replace("0.6", "0.45");
        assert!(Tyre::from_toml(&ok, "s.toml").unwrap().shell().is_ok());
    }

    #[test]
    fn missing_section_is_reported() {
        let t = Tyre::from_toml("name = \"x\"\n", "x.toml").unwrap();
        let e = t.ring().unwrap_err().to_string();
        assert_eq!(e, "x.toml has no [ring] section (needed by this command)");
    }
}
