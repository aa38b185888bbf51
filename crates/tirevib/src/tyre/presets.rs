//! Built-in presets: every `presets/*.toml` file of the source tree, embedded at build time.

use super::{InputError, Tyre};

include!(concat!(env!("OUT_DIR"), "/presets.rs"));

/// A built-in preset: its name, TOML text and parsed tyre.
#[derive(Debug, Clone)]
pub struct Preset {
    /// The preset's name (the file stem of `presets/<name>.toml`).
    pub name: &'static str,
    /// The TOML text of the preset file.
    pub toml: &'static str,
    /// The parsed and validated tyre (origin `preset NAME`).
    pub tyre: Tyre,
}

/// Names of all built-in presets, sorted.
pub fn preset_names() -> Vec<&'static str> {
    PRESETS.iter().map(|(n, _)| *n).collect()
}

/// Load a preset by name.
pub fn preset(name: &str) -> Result<Preset, InputError> {
    let (name, toml) = PRESETS
        .iter()
        .find(|(n, _)| *n == name)
        .ok_or_else(|| InputError::UnknownPreset {
            name: name.to_string(),
            available: preset_names().join(", "),
        })?;
    Ok(Preset {
        name,
        toml,
        tyre: Tyre::from_toml(toml, &format!("preset {name}"))?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_parses_and_validates() {
        assert!(!PRESETS.is_empty());
        for name in preset_names() {
            let p = preset(name).unwrap_or_else(|e| panic!("preset {name}: {e}"));
            assert!(p.tyre.description.is_some(), "preset {name} needs a description");
        }
    }

    #[test]
    fn unknown_preset_lists_the_available_ones() {
        let e = preset("nope").unwrap_err().to_string();
        assert!(
            e.contains("unknown preset 'nope'") && e.contains("ring-wrangler"),
            "{e}"
        );
    }
}
