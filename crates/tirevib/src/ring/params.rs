//! Ring parameters (the `[ring]` section of a tyre file).

use crate::input::validate;
use crate::input::InputError;
use serde::{Deserialize, Serialize};

/// Parameters of the rotating ring on an elastic foundation (Tielking 1965), per unit width.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RingParams {
    /// Mean radius a \[m\].
    pub radius: f64,
    /// Wall thickness h \[m\] (bending enters as E h³/12 per unit width).
    pub thickness: f64,
    /// Density ρ \[kg/m³\].
    pub density: f64,
    /// Young's modulus E \[Pa\].
    pub youngs_modulus: f64,
    /// Inflation pressure p0 \[Pa\] (≥ 0).
    pub pressure: f64,
    /// Foundation modulus k [N/m³]: pressure per unit radial deflection (≥ 0).
    pub foundation_stiffness: f64,
    /// Include the hoop tension N = ρha²Ω² that the spin creates (not in the paper, whose
    /// Eq (40) keeps only the centrifugal softening; see [`crate::ring`]). Default `false`:
    /// the paper's form. Written to a tyre file only when `true`.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub spin_tension: bool,
}

impl RingParams {
    /// Build and validate.
    pub fn new(
        radius: f64,
        thickness: f64,
        density: f64,
        youngs_modulus: f64,
        pressure: f64,
        foundation_stiffness: f64,
    ) -> Result<Self, InputError> {
        let p = Self {
            radius,
            thickness,
            density,
            youngs_modulus,
            pressure,
            foundation_stiffness,
            spin_tension: false,
        };
        p.validate()?;
        Ok(p)
    }

    /// The same ring with the spin tension switched on or off.
    pub fn with_spin_tension(self, spin_tension: bool) -> Self {
        Self { spin_tension, ..self }
    }

    /// Check every field; the error names the field, its value and the allowed range.
    pub fn validate(&self) -> Result<(), InputError> {
        validate::positive("ring.radius", self.radius, "m")?;
        validate::positive("ring.thickness", self.thickness, "m")?;
        validate::positive("ring.density", self.density, "kg/m^3")?;
        validate::positive("ring.youngs_modulus", self.youngs_modulus, "Pa")?;
        validate::non_negative("ring.pressure", self.pressure, "Pa")?;
        validate::non_negative("ring.foundation_stiffness", self.foundation_stiffness, "N/m^3")?;
        for (k, v) in [
            ("ring.radius", self.radius),
            ("ring.density", self.density),
            ("ring.youngs_modulus", self.youngs_modulus),
            ("ring.pressure", self.pressure),
            ("ring.foundation_stiffness", self.foundation_stiffness),
        ] {
            crate::input::fields::physical(k, v)?;
        }
        if self.thickness >= self.radius {
            return Err(InputError::out_of_range(
                "ring.thickness",
                self.thickness,
                format!("< ring.radius = {} m (thin ring)", self.radius),
            ));
        }
        crate::input::fields::ratio("ring.thickness", self.thickness, "ring.radius", self.radius, 1e-6, 1.0)?;
        Ok(())
    }

    /// K = E h² / (12 ρ a⁴) \[1/s²\], Eq (26).
    pub fn bending_coefficient(&self) -> f64 {
        self.youngs_modulus * self.thickness.powi(2) / (12.0 * self.density * self.radius.powi(4))
    }

    /// H = p0/(ρ h a) + k/(ρ h) \[1/s²\], Eq (26).
    pub fn support_coefficient(&self) -> f64 {
        self.pressure_coefficient() + self.foundation_coefficient()
    }

    /// p0/(ρ h a) [1/s²]: the pressure (hoop tension) part of H.
    pub fn pressure_coefficient(&self) -> f64 {
        self.pressure / (self.density * self.thickness * self.radius)
    }

    /// k/(ρ h) [1/s²]: the foundation part of H.
    pub fn foundation_coefficient(&self) -> f64 {
        self.foundation_stiffness / (self.density * self.thickness)
    }

    /// T/(ρ h a² Ω²) (dimensionless) of the spin tension T = ρha²Ω²: 1 when
    /// the spin tension is included and 0 for the paper's form.
    pub fn spin_tension_factor(&self) -> f64 {
        if self.spin_tension {
            1.0
        } else {
            0.0
        }
    }

    /// E/(ρ a²) [1/s²]: the extensional coefficient of Eqs (18)–(19).
    pub fn extensional_coefficient(&self) -> f64 {
        self.youngs_modulus / (self.density * self.radius.powi(2))
    }
}
