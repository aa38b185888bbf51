//! Rolling-tyre parameters (the `[rolling]` section of a tyre file).

use crate::input::validate;
use crate::input::InputError;
use serde::{Deserialize, Serialize};

/// Loaded rolling tyre with a contact patch (`rolling-contact-patch.txt`).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RollingParams {
    /// Stiffness coefficient a0 \[N m\].
    pub a0: f64,
    /// Stiffness coefficient a1 \[N m\].
    pub a1: f64,
    /// Stiffness coefficient a2 \[N m\].
    pub a2: f64,
    /// Tyre radius r \[m\].
    pub radius: f64,
    /// Linear density ρ \[kg/m\].
    pub linear_density: f64,
    /// Contact-patch angle Δα = α2 − α1 \[rad\], in [0, 2π).
    pub contact_angle: f64,
}

impl RollingParams {
    /// Check every field; the error names the field, its value and the allowed range.
    pub fn validate(&self) -> Result<(), InputError> {
        validate::finite("rolling.a0", self.a0)?;
        if self.a0 == 0.0 {
            // (3.4) is of fourth order only with a0 ≠ 0.
            return Err(InputError::out_of_range("rolling.a0", self.a0, "nonzero (N m)"));
        }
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
        for (k, v) in [
            ("rolling.a0", self.a0),
            ("rolling.a1", self.a1),
            ("rolling.a2", self.a2),
            ("rolling.radius", self.radius),
            ("rolling.linear_density", self.linear_density),
        ] {
            crate::input::fields::physical(k, v)?;
        }
        Ok(())
    }

    /// ρr³ [kg m²]: the inertia coefficient of the ODE (3.4).
    pub fn rho_r3(&self) -> f64 {
        self.linear_density * self.radius.powi(3)
    }

    /// Angular length of the free arc, L = 2π − Δα \[rad\].
    pub fn free_arc(&self) -> f64 {
        2.0 * std::f64::consts::PI - self.contact_angle
    }

    /// The patch edges (α1, α2) used for outputs: the patch is centred at α = −π
    /// (α1 + α2 = −2π), the placement for which the paper's f is real or imaginary at Ω = 0
    /// (ERRATA). Results other than the phase of f do not depend on this choice.
    pub fn patch_edges(&self) -> (f64, f64) {
        let pi = std::f64::consts::PI;
        (-pi - 0.5 * self.contact_angle, -pi + 0.5 * self.contact_angle)
    }

    /// Tread speed r Ω in km/h for Ω in rad/s.
    pub fn speed_kmh(&self, speed_rad_s: f64) -> f64 {
        self.radius * speed_rad_s * 3.6
    }
}
