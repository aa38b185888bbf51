//! Belt and sidewall parameters (the `[belt]` and `[sidewall]` sections of a tyre file).

use crate::input::validate;
use crate::input::InputError;
use serde::{Deserialize, Serialize};

/// Orthotropic belt (Eqs 18–24 of `belt-sidewall-shell.txt`), values per unit area / length.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BeltParams {
    /// Belt width b \[m\] (edges at l = ±b/2).
    pub width: f64,
    /// Belt radius R \[m\].
    pub radius: f64,
    /// Mass per unit area M \[kg/m²\].
    pub mass_per_area: f64,
    /// Inflation pressure p_i \[Pa\].
    pub pressure: f64,
    /// Membrane stiffnesses \[N/m\].
    pub a11: f64,
    /// Circumferential membrane stiffness a22 \[N/m\] (Eq 13; a11 is the axial one).
    pub a22: f64,
    /// Membrane coupling stiffness a12 \[N/m\] (ν a11 for an isotropic belt, Eq 14).
    pub a12: f64,
    /// Membrane shear stiffness g12 \[N/m\] ((1 − ν)/2 a11 for an isotropic belt, Eq 14).
    pub g12: f64,
    /// Bending stiffnesses \[N m\].
    pub b11: f64,
    /// Circumferential bending stiffness b22 \[N m\] (Eq 13; b11 is the axial one).
    pub b22: f64,
    /// Bending coupling stiffness b12 \[N m\] (ν b11 for an isotropic belt, Eq 15).
    pub b12: f64,
    /// Twisting stiffness h12 \[N m\] (2(1 − ν) b11 for an isotropic belt, Eq 15).
    pub h12: f64,
    /// Loss factor of a11, a22, a12, g12.
    #[serde(default)]
    pub eta_a: f64,
    /// Loss factor of b11, b22, b12, h12, t_i, s_i.
    #[serde(default)]
    pub eta_b: f64,
    /// Mean circumferential tension t_i \[N/m\]; default p_i R + M Ω² R².
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub circumferential_tension: Option<f64>,
}

/// Which sidewall equations to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SidewallForm {
    /// Eqs (39)–(42) as printed (39–40 simplified with t_s = p_i R_s): reproduces the paper,
    /// not reciprocal once t_s is damped.
    Paper,
    /// Eqs (39)–(40) re-derived for a general complex t_s: reciprocal. The default for user files.
    #[default]
    Consistent,
}

crate::input::named!(SidewallForm { "paper" => Paper, "consistent" => Consistent });

/// Membrane sidewalls (Eqs 39–53).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SidewallParams {
    /// Sidewall radius of curvature R_s \[m\].
    pub radius: f64,
    /// Sidewall height H_s \[m\].
    pub height: f64,
    /// Rim displacement d_r \[m\].
    pub rim_offset: f64,
    /// Sidewall mass per unit belt circumference M_s l_s \[kg/m\].
    pub mass_per_length: f64,
    /// Scale factor on the sidewall mass (the paper uses 0.66).
    #[serde(default = "one")]
    pub mass_scale: f64,
    /// Extensional stiffness a_s \[N/m\].
    pub extensional_stiffness: f64,
    /// Loss factor of a_s.
    #[serde(default)]
    pub eta_as: f64,
    /// Loss factor of t_s.
    #[serde(default)]
    pub eta_bs: f64,
    /// Circumferential stiffness k_θ \[N/m²\].
    pub k_theta: f64,
    /// Loss factor of k_θ.
    #[serde(default)]
    pub eta_theta: f64,
    /// "paper" or "consistent" (default).
    #[serde(default)]
    pub form: SidewallForm,
}

fn one() -> f64 {
    1.0
}

impl BeltParams {
    /// Check every field; the error names the field, its value and the allowed range.
    pub fn validate(&self) -> Result<(), InputError> {
        validate::positive("belt.width", self.width, "m")?;
        validate::positive("belt.radius", self.radius, "m")?;
        validate::positive("belt.mass_per_area", self.mass_per_area, "kg/m^2")?;
        validate::non_negative("belt.pressure", self.pressure, "Pa")?;
        for (k, v) in [("belt.a11", self.a11), ("belt.a22", self.a22), ("belt.g12", self.g12)] {
            validate::positive(k, v, "N/m")?;
        }
        validate::finite("belt.a12", self.a12)?;
        for (k, v) in [("belt.b11", self.b11), ("belt.b22", self.b22)] {
            validate::positive(k, v, "N m")?;
        }
        validate::finite("belt.b12", self.b12)?;
        validate::non_negative("belt.h12", self.h12, "N m")?;
        validate::closed_interval("belt.eta_a", self.eta_a, 0.0, 10.0, "")?;
        validate::closed_interval("belt.eta_b", self.eta_b, 0.0, 10.0, "")?;
        if let Some(t) = self.circumferential_tension {
            validate::non_negative("belt.circumferential_tension", t, "N/m")?;
            crate::input::fields::physical("belt.circumferential_tension", t)?;
        }
        for (k, v) in [
            ("belt.width", self.width),
            ("belt.radius", self.radius),
            ("belt.mass_per_area", self.mass_per_area),
            ("belt.pressure", self.pressure),
            ("belt.a11", self.a11),
            ("belt.a22", self.a22),
            ("belt.a12", self.a12),
            ("belt.g12", self.g12),
            ("belt.b11", self.b11),
            ("belt.b22", self.b22),
            ("belt.b12", self.b12),
            ("belt.h12", self.h12),
        ] {
            crate::input::fields::physical(k, v)?;
        }
        Ok(())
    }
}

impl SidewallParams {
    /// Check every field; the error names the field, its value and the allowed range.
    pub fn validate(&self) -> Result<(), InputError> {
        validate::positive("sidewall.radius", self.radius, "m")?;
        validate::positive("sidewall.height", self.height, "m")?;
        validate::finite("sidewall.rim_offset", self.rim_offset)?;
        validate::non_negative("sidewall.mass_per_length", self.mass_per_length, "kg/m")?;
        validate::non_negative("sidewall.mass_scale", self.mass_scale, "")?;
        validate::positive("sidewall.extensional_stiffness", self.extensional_stiffness, "N/m")?;
        validate::closed_interval("sidewall.eta_as", self.eta_as, 0.0, 10.0, "")?;
        validate::closed_interval("sidewall.eta_bs", self.eta_bs, 0.0, 10.0, "")?;
        validate::non_negative("sidewall.k_theta", self.k_theta, "N/m^2")?;
        validate::closed_interval("sidewall.eta_theta", self.eta_theta, 0.0, 10.0, "")?;
        for (k, v) in [
            ("sidewall.radius", self.radius),
            ("sidewall.height", self.height),
            ("sidewall.rim_offset", self.rim_offset),
            ("sidewall.mass_per_length", self.mass_per_length),
            ("sidewall.mass_scale", self.mass_scale),
            ("sidewall.extensional_stiffness", self.extensional_stiffness),
            ("sidewall.k_theta", self.k_theta),
        ] {
            crate::input::fields::physical(k, v)?;
        }
        Ok(())
    }
}
