//! Every numeric field of a tyre file with its unit, its basic rule (sign, interval) and its
//! **physical bounds**: magnitudes many orders of magnitude beyond any tyre (or any solid),
//! where the models stop meaning anything and the numerics overflow. The basic rules are
//! checked by each section's `validate` (messages unchanged); the physical bounds by
//! [`physical`], called from the same `validate` functions. The README's table of input
//! fields is [`markdown_table`] (a test fails if they differ).

use super::{InputError, Num};

/// One field of a tyre file.
#[derive(Debug, Clone, Copy)]
pub struct Field {
    /// `section.key`.
    pub key: &'static str,
    /// SI unit (`-` for none).
    pub unit: &'static str,
    /// The basic rule as the error message states it (`> 0`, `in (-1, 0.5)`, `any`).
    pub rule: &'static str,
    /// Smallest allowed |value| when the value is not zero (physical bound), if any.
    pub min_abs: Option<f64>,
    /// Largest allowed |value| (physical bound), if any.
    pub max_abs: Option<f64>,
}

const fn f(
    key: &'static str,
    unit: &'static str,
    rule: &'static str,
    min_abs: Option<f64>,
    max_abs: Option<f64>,
) -> Field {
    Field {
        key,
        unit,
        rule,
        min_abs,
        max_abs,
    }
}

/// Sizes of a structure [m]: from a micrometre (below it a continuum model of a tyre means
/// nothing, and the closed forms and scans overflow) to 100 m.
const SIZE: (f64, f64) = (1e-6, 100.0);
/// Density range of solids and foams [kg/m³].
const DENSITY: (f64, f64) = (1e-2, 1e5);
/// Elastic moduli [Pa]: from the softest gels to beyond diamond.
const MODULUS: (f64, f64) = (1e3, 1e13);
/// Pressures and foundation stiffnesses per area [Pa, N/m³].
const PRESSURE: f64 = 1e8;
const FOUNDATION: f64 = 1e13;
/// Membrane stiffnesses [N/m] and bending stiffnesses [N m].
const MEMBRANE: f64 = 1e12;
const BENDING: f64 = 1e9;

/// Every numeric field, in tyre-file order.
pub const FIELDS: &[Field] = &[
    f("ring.radius", "m", "> 0", Some(SIZE.0), Some(SIZE.1)),
    f(
        "ring.thickness",
        "m",
        "> 0, < ring.radius, >= 1e-6 ring.radius",
        None,
        None,
    ),
    f("ring.density", "kg/m^3", "> 0", Some(DENSITY.0), Some(DENSITY.1)),
    f("ring.youngs_modulus", "Pa", "> 0", Some(MODULUS.0), Some(MODULUS.1)),
    f("ring.pressure", "Pa", ">= 0", None, Some(PRESSURE)),
    f("ring.foundation_stiffness", "N/m^3", ">= 0", None, Some(FOUNDATION)),
    f("shell.radius", "m", "> 0", Some(SIZE.0), Some(SIZE.1)),
    f(
        "shell.thickness",
        "m",
        "> 0, < shell.radius, >= 1e-6 shell.radius",
        None,
        None,
    ),
    f("shell.length", "m", "> 0, in [1e-3, 1e3] shell.radius", None, None),
    f("shell.poisson_ratio", "-", "in (-1, 0.5)", None, None),
    f("shell.density", "kg/m^3", "> 0", Some(DENSITY.0), Some(DENSITY.1)),
    f("shell.youngs_modulus", "Pa", "> 0", Some(MODULUS.0), Some(MODULUS.1)),
    f("shell.foundation_radial", "N/m^3", ">= 0", None, Some(FOUNDATION)),
    f("shell.foundation_tangential", "N/m^3", ">= 0", None, Some(FOUNDATION)),
    f("shell.pressure", "Pa", ">= 0", None, Some(PRESSURE)),
    f(
        "shell.axial_tension",
        "N/m",
        "> -(1-mu)(1+h^2/12a^2) E h/(2(1-mu^2))",
        None,
        Some(MEMBRANE),
    ),
    f("belt.width", "m", "> 0", Some(SIZE.0), Some(SIZE.1)),
    f("belt.radius", "m", "> 0", Some(SIZE.0), Some(SIZE.1)),
    f("belt.mass_per_area", "kg/m^2", "> 0", Some(1e-6), Some(1e6)),
    f("belt.pressure", "Pa", ">= 0", None, Some(PRESSURE)),
    f("belt.a11", "N/m", "> 0", Some(1.0), Some(MEMBRANE)),
    f("belt.a22", "N/m", "> 0", Some(1.0), Some(MEMBRANE)),
    f("belt.a12", "N/m", "any", None, Some(MEMBRANE)),
    f("belt.g12", "N/m", "> 0", Some(1.0), Some(MEMBRANE)),
    f("belt.b11", "N m", "> 0", Some(1e-9), Some(BENDING)),
    f("belt.b22", "N m", "> 0", Some(1e-9), Some(BENDING)),
    f("belt.b12", "N m", "any", None, Some(BENDING)),
    f("belt.h12", "N m", ">= 0", None, Some(BENDING)),
    f("belt.eta_a", "-", "in [0, 10]", None, None),
    f("belt.eta_b", "-", "in [0, 10]", None, None),
    f("belt.circumferential_tension", "N/m", ">= 0", None, Some(MEMBRANE)),
    f("sidewall.radius", "m", "> 0", Some(SIZE.0), Some(SIZE.1)),
    f("sidewall.height", "m", "> 0", Some(SIZE.0), Some(SIZE.1)),
    f("sidewall.rim_offset", "m", "any", None, Some(SIZE.1)),
    f("sidewall.mass_per_length", "kg/m", ">= 0", None, Some(1e6)),
    f("sidewall.mass_scale", "-", ">= 0", None, Some(1e3)),
    f(
        "sidewall.extensional_stiffness",
        "N/m",
        "> 0",
        Some(1.0),
        Some(MEMBRANE),
    ),
    f("sidewall.eta_as", "-", "in [0, 10]", None, None),
    f("sidewall.eta_bs", "-", "in [0, 10]", None, None),
    f("sidewall.k_theta", "N/m^2", ">= 0", None, Some(FOUNDATION)),
    f("sidewall.eta_theta", "-", "in [0, 10]", None, None),
    f("rolling.a0", "N m", "nonzero", Some(1e-6), Some(1e10)),
    f("rolling.a1", "N m", "any", None, Some(1e10)),
    f("rolling.a2", "N m", "any", None, Some(1e10)),
    f("rolling.radius", "m", "> 0", Some(SIZE.0), Some(SIZE.1)),
    f("rolling.linear_density", "kg/m", "> 0", Some(1e-6), Some(1e6)),
    f("rolling.contact_angle", "rad", "in [0, 2 pi)", None, None),
];

/// The entry of `key`.
pub fn field(key: &str) -> Option<&'static Field> {
    FIELDS.iter().find(|f| f.key == key)
}

/// Check the physical bounds of `key` (after its basic rule): |value| within
/// [`Field::min_abs`] (for nonzero values) and [`Field::max_abs`].
pub fn physical(key: &str, value: f64) -> Result<(), InputError> {
    let Some(fl) = field(key) else {
        return Ok(());
    };
    let unit = if fl.unit == "-" { "" } else { fl.unit };
    let bound = |what: String| {
        InputError::out_of_range(
            key,
            value,
            format!("{what} {unit} (physical bound: far beyond any tyre, where the model means nothing)"),
        )
    };
    if let Some(max) = fl.max_abs {
        if value.abs() > max {
            return Err(bound(format!("|x| <= {}", Num(max))));
        }
    }
    if let Some(min) = fl.min_abs {
        if value != 0.0 && value.abs() < min {
            return Err(bound(format!("|x| >= {}", Num(min))));
        }
    }
    Ok(())
}

/// A ratio rule between two fields (h/a, L/a): `key` = `value` must lie in
/// [`lo`·`of_value`, `hi`·`of_value`].
pub fn ratio(key: &str, value: f64, of: &str, of_value: f64, lo: f64, hi: f64) -> Result<(), InputError> {
    let r = value / of_value;
    if (lo..=hi).contains(&r) {
        return Ok(());
    }
    let unit = field(key).map(|f| f.unit).unwrap_or("");
    Err(InputError::out_of_range(
        key,
        value,
        format!(
            "in [{}, {}] x {of} = [{}, {}] {unit} (the model's ratio rule)",
            Num(lo),
            Num(hi),
            Num(lo * of_value),
            Num(hi * of_value)
        ),
    ))
}

/// The README's table of input fields, generated from [`FIELDS`].
pub fn markdown_table() -> String {
    let mut s = String::from("| field | unit | allowed | physical bounds of \\|x\\| |\n|---|---|---|---|\n");
    for fl in FIELDS {
        let phys = match (fl.min_abs, fl.max_abs) {
            (Some(lo), Some(hi)) => format!("{} … {}", Num(lo), Num(hi)),
            (None, Some(hi)) => format!("≤ {}", Num(hi)),
            (Some(lo), None) => format!("≥ {}", Num(lo)),
            (None, None) => "–".into(),
        };
        s.push_str(&format!("| `{}` | {} | {} | {} |\n", fl.key, fl.unit, fl.rule, phys));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn physical_bounds_name_the_field_and_the_bound() {
        let e = physical("ring.pressure", 1e78).unwrap_err().to_string();
        assert!(
            e.starts_with("ring.pressure = 1e78 is out of range: allowed |x| <= 1e8 Pa"),
            "{e}"
        );
        let e = physical("shell.youngs_modulus", 5e-324).unwrap_err().to_string();
        assert!(
            e.starts_with("shell.youngs_modulus = 5e-324 is out of range: allowed |x| >= 1000 Pa"),
            "{e}"
        );
        assert!(physical("rolling.a1", -1e308).is_err());
        assert!(physical("ring.pressure", 2.2e5).is_ok());
        assert!(physical("belt.a12", 0.0).is_ok());
        let e = ratio("shell.length", 1e-308, "shell.radius", 0.1, 1e-3, 1e3)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("shell.length = 1e-308") && e.contains("[0.0001, 100] m"),
            "{e}"
        );
    }

    #[test]
    fn every_key_is_listed_once() {
        for (i, a) in FIELDS.iter().enumerate() {
            assert!(FIELDS[i + 1..].iter().all(|b| b.key != a.key), "{} twice", a.key);
        }
    }
}
