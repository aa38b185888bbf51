//! The tyre-file fields a fit may adjust, named as in the tyre file (`belt.a22`,
//! `sidewall.k_theta`, `ring.youngs_modulus`), and their mapping to the solver's internal
//! coordinates.
//!
//! Every numeric field of [`crate::input::fields::FIELDS`] can be fitted. A field whose start
//! value is positive and whose rule keeps it non-negative (`> 0`, `>= 0`, `in [0, 10]`) is
//! fitted in its logarithm (it stays positive; steps are relative) within a factor
//! [`LOG_RANGE`] of its start; any other field (`belt.a12`, `rolling.a1`, or a field starting at
//! zero) is fitted linearly in units of max(|start|, 1 unit). Both are clipped to the field's
//! own rule and physical bounds. Values are read and written through the tyre's serde form,
//! so the list cannot drift from the tyre file's schema.

use crate::input::fields::{field, Field, FIELDS};
use crate::input::{InputError, Num};
use crate::tyre::Tyre;

/// A log-scaled parameter stays within start/LOG_RANGE … start·LOG_RANGE.
pub const LOG_RANGE: f64 = 10.0;

/// One fitted parameter.
#[derive(Debug, Clone)]
pub struct FitParam {
    /// `section.key`.
    pub name: &'static str,
    /// SI unit of the field, as in [`crate::input::fields::FIELDS`] (`-` for none).
    pub unit: &'static str,
    /// Start value (from the start tyre or a stage).
    pub start: f64,
    /// Fitted in ln(value) (else linearly in units of `scale`).
    pub log: bool,
    /// Unit of the linear coordinate.
    pub scale: f64,
    /// Lower bound of the value (in `unit`).
    pub lo: f64,
    /// Upper bound of the value (in `unit`).
    pub hi: f64,
}

impl FitParam {
    /// The parameter `name` of the tyre file, starting at its value in `tyre`.
    pub fn new(tyre: &Tyre, name: &str) -> Result<Self, InputError> {
        let fl: &'static Field = field(name).ok_or_else(|| {
            InputError::bad_option(
                "--fit",
                name,
                format!("not a numeric tyre-file field; fittable: {}", fittable_names(name)),
            )
        })?;
        let start = get(tyre, fl.key)?;
        let (rule_lo, rule_hi) = rule_bounds(fl);
        let max = fl.max_abs.unwrap_or(f64::INFINITY);
        let lo = rule_lo.max(-max);
        let hi = rule_hi.min(max);
        let log = start > 0.0 && rule_lo >= 0.0;
        let (lo, hi) = if log {
            let min = fl.min_abs.unwrap_or(0.0);
            (
                (start / LOG_RANGE).max(lo).max(min).max(f64::MIN_POSITIVE),
                (start * LOG_RANGE).min(hi),
            )
        } else {
            (lo, hi)
        };
        Ok(FitParam {
            name: fl.key,
            unit: fl.unit,
            start,
            log,
            scale: start.abs().max(1.0),
            lo,
            hi,
        })
    }

    /// Internal coordinate of a value.
    pub fn to_internal(&self, v: f64) -> f64 {
        if self.log {
            v.ln()
        } else {
            v / self.scale
        }
    }

    /// Value of an internal coordinate.
    pub fn to_value(&self, x: f64) -> f64 {
        if self.log {
            x.exp()
        } else {
            x * self.scale
        }
    }

    /// d value / d internal at value `v` (maps standard errors).
    pub fn derivative(&self, v: f64) -> f64 {
        if self.log {
            v
        } else {
            self.scale
        }
    }

    /// Internal bounds.
    pub fn internal_bounds(&self) -> (f64, f64) {
        if self.log {
            (self.lo.ln(), self.hi.ln())
        } else {
            (self.lo / self.scale, self.hi / self.scale)
        }
    }
}

/// The interval a field's basic rule allows (open ends approximated by the closed ones; the
/// tyre's own validation rejects the exact end points).
fn rule_bounds(fl: &Field) -> (f64, f64) {
    let rule = fl.rule;
    if rule.starts_with("> 0") || rule.starts_with(">= 0") {
        (0.0, f64::INFINITY)
    } else if rule.starts_with("in [0, 10]") {
        (0.0, 10.0)
    } else if rule.starts_with("in (-1, 0.5)") {
        (-0.999, 0.499)
    } else if rule.starts_with("in [0, 2 pi)") {
        (0.0, 2.0 * std::f64::consts::PI * (1.0 - 1e-12))
    } else {
        (f64::NEG_INFINITY, f64::INFINITY)
    }
}

fn fittable_names(name: &str) -> String {
    let section = name.split('.').next().unwrap_or("");
    let same: Vec<&str> = FIELDS
        .iter()
        .map(|f| f.key)
        .filter(|k| k.split('.').next() == Some(section))
        .collect();
    if same.is_empty() {
        "the fields of the tyre file (see `tirevib presets --show NAME`)".into()
    } else {
        same.join(", ")
    }
}

/// Split a `section.key` name.
fn split(name: &str) -> (&str, &str) {
    name.split_once('.').unwrap_or((name, ""))
}

/// The value of field `name` in `tyre` (a missing optional field that defaults from others,
/// such as `belt.circumferential_tension`, reads as its derived value where the model has
/// one, else as an error naming it).
pub fn get(tyre: &Tyre, name: &str) -> Result<f64, InputError> {
    let v = serde_json::to_value(tyre).map_err(|e| InputError::Parse {
        origin: tyre.origin.clone(),
        message: e.to_string(),
    })?;
    let (s, k) = split(name);
    if v.get(s).is_none_or(|x| x.is_null()) {
        return Err(InputError::MissingSection {
            origin: tyre.origin.clone(),
            section: s.to_string(),
        });
    }
    match v[s].get(k).and_then(|x| x.as_f64()) {
        Some(x) => Ok(x),
        None if name == "belt.circumferential_tension" => {
            let b = tyre.belt()?.0;
            Ok(b.pressure * b.radius)
        }
        None => Err(InputError::bad_option("--fit", name, "this tyre file does not set it")),
    }
}

/// `tyre` with the fields `names` set to `values`, validated (an invalid combination is an
/// error naming the field and its range).
pub fn set(tyre: &Tyre, names: &[&str], values: &[f64]) -> Result<Tyre, InputError> {
    let mut v = serde_json::to_value(tyre).map_err(|e| InputError::Parse {
        origin: tyre.origin.clone(),
        message: e.to_string(),
    })?;
    for (name, &x) in names.iter().zip(values) {
        if !x.is_finite() {
            return Err(InputError::NotFinite {
                field: name.to_string(),
                value: x,
            });
        }
        let (s, k) = split(name);
        v[s][k] = serde_json::Value::from(x);
    }
    let mut out: Tyre = serde_json::from_value(v).map_err(|e| InputError::Parse {
        origin: tyre.origin.clone(),
        message: e.to_string(),
    })?;
    out.origin = tyre.origin.clone();
    out.validate()?;
    Ok(out)
}

/// The tyre as a complete tyre file (TOML) that every command accepts.
pub fn to_toml(tyre: &Tyre) -> Result<String, InputError> {
    toml::to_string(tyre).map_err(|e| InputError::Parse {
        origin: tyre.origin.clone(),
        message: format!("cannot write the fitted tyre: {e}"),
    })
}

/// Parse a `--fit` list (comma-separated field names; duplicates refused).
pub fn parse_list(tyre: &Tyre, list: &str) -> Result<Vec<FitParam>, InputError> {
    let mut out: Vec<FitParam> = Vec::new();
    for name in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        if out.iter().any(|p| p.name == name) {
            return Err(InputError::bad_option("--fit", list, format!("{name} is listed twice")));
        }
        out.push(FitParam::new(tyre, name)?);
    }
    if out.is_empty() {
        return Err(InputError::bad_option("--fit", list, "empty list"));
    }
    Ok(out)
}

/// Message helper: a value with its unit.
pub fn show(v: f64, unit: &str) -> String {
    if unit == "-" {
        Num(v).to_string()
    } else {
        format!("{} {unit}", Num(v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn get_set_round_trip_and_file() {
        let t = crate::tyre::preset("wrangler-fig13").unwrap().tyre;
        assert_eq!(get(&t, "belt.a22").unwrap(), 20e6);
        let t2 = set(&t, &["belt.a22", "sidewall.k_theta"], &[21e6, 3e5]).unwrap();
        assert_eq!(get(&t2, "belt.a22").unwrap(), 21e6);
        assert_eq!(get(&t2, "sidewall.k_theta").unwrap(), 3e5);
        let back = Tyre::from_toml(&to_toml(&t2).unwrap(), "fitted.toml").unwrap();
        assert_eq!(back.belt, t2.belt);
        assert_eq!(back.sidewall, t2.sidewall);
        let e = set(&t, &["belt.a22"], &[-1.0]).unwrap_err().to_string();
        assert!(e.contains("belt.a22"), "{e}");
    }

    #[test]
    fn names_and_scaling() {
        let t = crate::tyre::preset("wrangler-fig13").unwrap().tyre;
        let p = parse_list(&t, "belt.a22, belt.a12").unwrap();
        assert!(p[0].log && !p[1].log);
        assert!((p[0].to_value(p[0].to_internal(20e6)) - 20e6).abs() < 1e-6);
        assert_eq!((p[0].lo, p[0].hi), (2e6, 2e8));
        let e = parse_list(&t, "belt.a99").unwrap_err().to_string();
        assert!(e.contains("belt.a99") && e.contains("belt.a22"), "{e}");
        assert!(parse_list(&t, "belt.a22,belt.a22").is_err());
        let e = parse_list(&t, "ring.radius").unwrap_err().to_string();
        assert!(e.contains("[ring]"), "{e}");
    }
}
