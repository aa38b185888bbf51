//! The effective sidewall mass ratio of Appendix B (Eqs 94–95).
//!
//! The uniform sidewall with the same kinetic energy as the measured, non-uniform one in the
//! static radial deflection shape has the mass density ratio
//! (φ_b + φ_r) ∫ h_s r_s d_s² dφ / (∫ h_s r_s dφ · ∫ d_s² dφ)   (Eq 94; ERRATA: the printed
//! denominator is garbled), with r_s = R − R_s(sin φ_b − sin φ) (Eq 95) and d_s² = v_s² + w_s²
//! from the symmetric static solution, Eqs (43)–(46). As in the paper the sidewall is taken
//! symmetric (φ_r = φ_b = φ_s; the paper uses R_s = 95 mm, φ_s = 33.2°, with p_iR_s/a_s
//! neglected), the thickness table is placed on the arc by ψ = φ + φ_s = 2φ_s (l − l_0)/(l_N − l_0),
//! and the integrals are evaluated by Simpson's rule on the table's own (irregular) grid. The
//! ratio depends only on the shape of h_s(l), so the table's units are free.
//!
//! Reproduction: the paper states 0.92; this procedure gives 0.9147 for Table 2 with
//! R_s = 95 mm, φ_s = 33.2° (0.9129 with the trapezoidal rule instead of Simpson's), and 0.9196
//! if the term p_iR_s/a_s (0.0072 for a_s = 2.9×10⁶ N/m) is kept. The report gives both.

use super::static_stiffness::SymmetricSidewall;
use crate::input::InputError;
use crate::numerics::quad::simpson;

/// A sidewall thickness table: arc length from the rim end to the belt end, and thickness,
/// in any one length unit.
#[derive(Debug, Clone, PartialEq)]
pub struct ThicknessTable {
    /// Arc lengths, strictly increasing.
    pub arc_length: Vec<f64>,
    /// Thicknesses (≥ 0, not all zero).
    pub thickness: Vec<f64>,
    /// Where the table came from (file name, or the paper's Table 2).
    pub origin: String,
}

/// Table 2 of the paper, shipped as `data/wrangler-sidewall-thickness.csv`.
const TABLE2: &str = include_str!("../../../data/wrangler-sidewall-thickness.csv");

impl ThicknessTable {
    /// The paper's Table 2 (Goodyear Wrangler, millimetres).
    pub fn wrangler_table2() -> Self {
        Self::from_csv(TABLE2, "Table 2 (belt-sidewall-shell.txt)").expect("Table 2 is a valid table")
    }

    /// Parse a two-column CSV: arc length, thickness. Blank lines and lines starting with `#`
    /// are skipped; a first line that is not numeric is a header. Errors name `origin`, the
    /// line and the offending value.
    pub fn from_csv(text: &str, origin: &str) -> Result<Self, InputError> {
        let bad =
            |line: usize, value: &str, why: &str| InputError::bad_option(&format!("{origin} line {line}"), value, why);
        let mut arc_length = Vec::new();
        let mut thickness = Vec::new();
        let mut seen_row = false;
        for (i, raw) in text.lines().enumerate() {
            let line = raw.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            let parsed: Option<Vec<f64>> = cells.iter().map(|c| c.parse::<f64>().ok()).collect();
            let Some(nums) = parsed else {
                if !seen_row {
                    seen_row = true; // header
                    continue;
                }
                return Err(bad(i + 1, line, "expected two numbers: arc length, thickness"));
            };
            seen_row = true;
            if nums.len() != 2 {
                return Err(bad(i + 1, line, "expected two columns: arc length, thickness"));
            }
            let (l, h) = (nums[0], nums[1]);
            if !l.is_finite() || arc_length.last().is_some_and(|&p| l <= p) {
                return Err(bad(
                    i + 1,
                    cells[0],
                    "arc lengths must be finite and strictly increasing",
                ));
            }
            if !(h.is_finite() && h >= 0.0) {
                return Err(bad(i + 1, cells[1], "thickness must be finite and >= 0"));
            }
            arc_length.push(l);
            thickness.push(h);
        }
        if arc_length.len() < 3 {
            return Err(InputError::bad_option(
                origin,
                format!("{} rows", arc_length.len()),
                "need at least 3 rows",
            ));
        }
        if thickness.iter().all(|&h| h == 0.0) {
            return Err(InputError::bad_option(
                origin,
                "all zero",
                "thickness must not be zero everywhere",
            ));
        }
        Ok(Self {
            arc_length,
            thickness,
            origin: origin.to_string(),
        })
    }
}

/// Eq (94) by Simpson's rule on the table's grid, for belt radius `belt_radius` = R \[m\],
/// sidewall radius `r_s` \[m\] and the symmetric sidewall `sidewall` (φ_s, p_iR_s/a_s).
pub fn effective_mass_ratio(table: &ThicknessTable, belt_radius: f64, r_s: f64, sidewall: &SymmetricSidewall) -> f64 {
    let phi_s = sidewall.phi_s;
    let l0 = table.arc_length[0];
    let span = table.arc_length[table.arc_length.len() - 1] - l0;
    let n = table.arc_length.len();
    let (mut phi, mut hr, mut hrd, mut d2) = (
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
    );
    for (&l, &h) in table.arc_length.iter().zip(&table.thickness) {
        let psi = 2.0 * phi_s * (l - l0) / span;
        let p = psi - phi_s;
        let r = belt_radius - r_s * (phi_s.sin() - p.sin()); // Eq (95)
        let d = sidewall.vertical_shape(psi).magnitude_squared();
        phi.push(p);
        hr.push(h * r);
        hrd.push(h * r * d);
        d2.push(d);
    }
    // The grid is strictly increasing with at least three points (checked on parsing).
    let int = |y: &[f64]| simpson(&phi, y).unwrap_or(f64::NAN);
    2.0 * phi_s * int(&hrd) / (int(&hr) * int(&d2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_ratio_0_92_from_table2() {
        let t = ThicknessTable::wrangler_table2();
        assert_eq!(t.arc_length.len(), 13);
        assert_eq!((t.arc_length[12], t.thickness[0], t.thickness[6]), (110.0, 15.0, 6.0));
        let sw = SymmetricSidewall {
            phi_s: 33.2f64.to_radians(),
            stretch: 0.0,
        };
        let r = effective_mass_ratio(&t, 0.346, 0.095, &sw);
        // The paper states 0.92; the procedure as described gives 0.9147 (0.9129 with the
        // trapezoidal rule, 0.920 if p_i R_s/a_s = 0.0072 of the Fig. 13 set is kept).
        assert!((r - 0.92).abs() < 0.006, "ratio {r}");
        assert!((r - 0.91467).abs() < 5e-5, "ratio {r}");
        let ext = SymmetricSidewall {
            stretch: 2.2e5 * 0.095 / 2.9e6,
            ..sw
        };
        let r_ext = effective_mass_ratio(&t, 0.346, 0.095, &ext);
        assert!((r_ext - 0.9196).abs() < 5e-4, "ratio {r_ext}");
    }

    #[test]
    fn uniform_thickness_gives_one_when_r_s_is_negligible() {
        // Eq (94) is exactly 1 for uniform h_s r_s; r_s varies by R_s/R only.
        let l: Vec<f64> = (0..=20).map(|i| i as f64 * 5.5).collect();
        let t = ThicknessTable {
            thickness: vec![7.0; l.len()],
            arc_length: l,
            origin: "u".into(),
        };
        let sw = SymmetricSidewall {
            phi_s: 0.58,
            stretch: 0.0,
        };
        let r = effective_mass_ratio(&t, 1e9, 0.095, &sw);
        assert!((r - 1.0).abs() < 1e-9, "{r}");
        let r = effective_mass_ratio(&t, 0.346, 0.095, &sw);
        assert!((r - 1.0).abs() < 0.02, "{r}");
        // Scaling the thickness or the arc-length unit changes nothing.
        let t2 = ThicknessTable::wrangler_table2();
        let scaled = ThicknessTable {
            arc_length: t2.arc_length.iter().map(|x| x * 1e-3).collect(),
            thickness: t2.thickness.iter().map(|x| x * 1e-3).collect(),
            origin: "m".into(),
        };
        let a = effective_mass_ratio(&t2, 0.346, 0.095, &sw);
        let b = effective_mass_ratio(&scaled, 0.346, 0.095, &sw);
        assert!((a - b).abs() < 1e-14);
    }

    #[test]
    fn csv_parsing_and_errors() {
        let t = ThicknessTable::from_csv("l,h\n0,1\n# c\n\n1, 2\n3,1\n", "f.csv").unwrap();
        assert_eq!(t.arc_length, vec![0.0, 1.0, 3.0]);
        let e = ThicknessTable::from_csv("0,1\n2,1\n1,1\n", "f.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("f.csv line 3") && e.contains("increasing"), "{e}");
        let e = ThicknessTable::from_csv("0,1\n1,-1\n2,1\n", "f.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 2") && e.contains("-1"), "{e}");
        assert!(ThicknessTable::from_csv("0,1\n1,1\n", "f.csv")
            .unwrap_err()
            .to_string()
            .contains("3 rows"));
        assert!(ThicknessTable::from_csv("0,1,2\n1,1\n2,1\n", "f.csv").is_err());
        assert!(ThicknessTable::from_csv("0,1\nx,1\n2,1\n", "f.csv").is_err());
        assert!(ThicknessTable::from_csv("0,0\n1,0\n2,0\n", "f.csv").is_err());
    }
}
