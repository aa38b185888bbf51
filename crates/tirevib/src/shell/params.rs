//! Shell parameters (the `[shell]` section of a tyre file).

use crate::input::validate;
use crate::input::InputError;
use serde::{Deserialize, Serialize};

/// Which free-edge conditions to use when an axial pre-tension N_x,i is present.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EdgeConditions {
    /// Eqs (26)–(29) as printed (no N_x,i terms): reproduces the paper. A follower axial load.
    #[default]
    Paper,
    /// The energy's natural conditions with a dead axial load (ERRATA).
    Natural,
}

crate::input::named!(EdgeConditions { "paper" => Paper, "natural" => Natural });

/// Which thin-shell theory measures the bending strains.
///
/// Both share the membrane strains, the curvatures κ_x = −w_xx, κ_φ = (v_φ − w_φφ)/a², the
/// rotation, foundation, pressure and pre-tension terms and the edge forms; they differ only in
/// the twist. With ′ = a d/dx and u = U cos, v = V sin, w = W cos (Eqs 12–14) the twist
/// enters the bending energy as β(1−μ)/2 · t² with
///
/// * `Paper`: t = V′ + 2nW′ (the paper's Love-type operators (2)–(10) and edge conditions
///   (26)–(29)); t ≠ 0 for the rigid tilt U = −1, V = −ξ, W = ξ (n = 1), hence the paper's
///   2.33 Hz "tilt" of the example shell;
/// * `Sanders`: t = ½nU + (3/2)V′ + 2nW′, the Sanders–Koiter twist
///   2κ_xφ = (−2w_xφ + (3/2)v_x − u_φ/(2a))/a, which vanishes for every rigid-body motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Theory {
    /// The paper's Love-type form (default): reproduces the paper.
    #[default]
    Paper,
    /// Sanders–Koiter twist (beyond the paper): rigid-body motions carry no strain energy.
    Sanders,
}

crate::input::named!(Theory { "paper" => Paper, "sanders" => Sanders });

/// Rotating cylindrical shell with free edges on an elastic foundation (Table 2 of the paper
/// for the example shell).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ShellParams {
    /// Mean radius a \[m\].
    pub radius: f64,
    /// Thickness h \[m\].
    pub thickness: f64,
    /// Length L \[m\] (edges at x = ±L/2).
    pub length: f64,
    /// Poisson's ratio μ, in (−1, 0.5).
    pub poisson_ratio: f64,
    /// Density ρ \[kg/m³\].
    pub density: f64,
    /// Young's modulus E \[Pa\].
    pub youngs_modulus: f64,
    /// Radial foundation stiffness k_z \[N/m³\].
    #[serde(default)]
    pub foundation_radial: f64,
    /// Tangential foundation stiffness k_φ \[N/m³\].
    #[serde(default)]
    pub foundation_tangential: f64,
    /// Inflation pressure p0 \[Pa\].
    #[serde(default)]
    pub pressure: f64,
    /// Axial pre-tension N_x,i \[N/m\].
    #[serde(default)]
    pub axial_tension: f64,
    /// Free-edge conditions: "paper" (default) or "natural".
    #[serde(default)]
    pub edge_conditions: EdgeConditions,
    /// Shell theory of the bending strains: "paper" (default) or "sanders" (beyond the paper).
    #[serde(default)]
    pub theory: Theory,
}

impl ShellParams {
    /// A tyre-like test shell with every term non-zero (a = 0.3 m, h = 10 mm, L = 0.18 m,
    /// μ = 0.3, ρ = 1100 kg/m³, E = 0.15 GPa, k_z = 1 MN/m³, k_φ = 0.4 MN/m³, p0 = 2 bar,
    /// N_x,i = 30 kN/m): the problem on which the exact and the Rayleigh–Ritz solvers are
    /// cross-checked with every term of Eqs (1)–(11) active.
    pub fn tyre_like(edge_conditions: EdgeConditions) -> Self {
        Self {
            radius: 0.3,
            thickness: 0.01,
            length: 0.18,
            poisson_ratio: 0.3,
            density: 1100.0,
            youngs_modulus: 1.5e8,
            foundation_radial: 1.0e6,
            foundation_tangential: 4.0e5,
            pressure: 2.0e5,
            axial_tension: 3.0e4,
            edge_conditions,
            theory: Theory::Paper,
        }
    }

    /// The same shell with another shell theory.
    pub fn with_theory(self, theory: Theory) -> Self {
        Self { theory, ..self }
    }

    /// Check every field; the error names the field, its value and the allowed range.
    pub fn validate(&self) -> Result<(), InputError> {
        validate::positive("shell.radius", self.radius, "m")?;
        validate::positive("shell.thickness", self.thickness, "m")?;
        validate::positive("shell.length", self.length, "m")?;
        validate::open_interval("shell.poisson_ratio", self.poisson_ratio, -1.0, 0.5, "")?;
        validate::positive("shell.density", self.density, "kg/m^3")?;
        validate::positive("shell.youngs_modulus", self.youngs_modulus, "Pa")?;
        validate::non_negative("shell.foundation_radial", self.foundation_radial, "N/m^3")?;
        validate::non_negative("shell.foundation_tangential", self.foundation_tangential, "N/m^3")?;
        validate::non_negative("shell.pressure", self.pressure, "Pa")?;
        validate::finite("shell.axial_tension", self.axial_tension)?;
        // Physical bounds before the derived tension limit, so that an absurd modulus or
        // thickness is blamed on itself, not on the axial_tension the user never set.
        for (k, v) in [
            ("shell.radius", self.radius),
            ("shell.density", self.density),
            ("shell.youngs_modulus", self.youngs_modulus),
            ("shell.foundation_radial", self.foundation_radial),
            ("shell.foundation_tangential", self.foundation_tangential),
            ("shell.pressure", self.pressure),
            ("shell.axial_tension", self.axial_tension),
        ] {
            crate::input::fields::physical(k, v)?;
        }
        if self.thickness >= self.radius {
            return Err(InputError::out_of_range(
                "shell.thickness",
                self.thickness,
                format!("< shell.radius = {} m (thin shell)", self.radius),
            ));
        }
        crate::input::fields::ratio(
            "shell.thickness",
            self.thickness,
            "shell.radius",
            self.radius,
            1e-6,
            1.0,
        )?;
        crate::input::fields::ratio("shell.length", self.length, "shell.radius", self.radius, 1e-3, 1e3)?;
        // Axial compression beyond this makes the ODE's leading coefficients vanish.
        let k = self.youngs_modulus * self.thickness / (1.0 - self.poisson_ratio * self.poisson_ratio);
        let beta = self.thickness * self.thickness / (12.0 * self.radius * self.radius);
        let n_min = -0.5 * (1.0 - self.poisson_ratio) * (1.0 + beta) * k;
        if self.axial_tension <= n_min {
            return Err(InputError::out_of_range(
                "shell.axial_tension",
                self.axial_tension,
                format!("> {n_min:.6e} N/m (-(1-mu)(1+h^2/12a^2) E h/(2(1-mu^2)))"),
            ));
        }
        Ok(())
    }
}
