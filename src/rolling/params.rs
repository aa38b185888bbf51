//! Rolling-tyre parameters (the `[rolling]` section of a tyre file).

use crate::tyre::validate;
use crate::tyre::InputError;
use serde::{Deserialize, Serialize};

/// Loaded rolling tyre with a contact patch (`rolling-contact-patch.txt`).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RollingParams {
    /// Stiffness coefficient a0 [N m].
    pub a0: f64,
    /// Stiffness coefficient a1 [N m].
    pub a1: f64,
    /// Stiffness coefficient a2 [N m].
    pub a2: f64,
    /// Tyre radius r [m].
    pub radius: f64,
    /// Linear density ρ [kg/m].
    pub linear_density: f64,
    /// Contact-patch angle Δα = α2 − α1 [rad], in [0, 2π).
    pub contact_angle: f64,
}

impl RollingParams {
    /// Check every field; the error names the field, its value and the allowed range.
    pub fn validate(&self) -> Result<(), InputError> {
        validate::finite("rolling.a0", self.a0)?;
        validate::finite("rolling.a1", self.a1)?;
        validate::finite("rolling.a2", self.a2)?;
        validate::positive("rolling.radius", self.radius, "m")?;
        validate::positive("rolling.linear_density", self.linear_density, "kg/m")?;
        if !(self.contact_angle >= 0.0 && self.contact_angle < 2.0 * std::f64::consts::PI) {
            return Err(InputError::out_of_range(
                "rolling.contact_angle",
                self.contact_angle,
                "in [0, 2 pi) rad",
            ));
        }
        Ok(())
    }
}
