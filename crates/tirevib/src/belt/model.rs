//! The assembled model: complex (damped) constants of the belt and the sidewalls at one
//! rotation speed, and the coefficients of Eqs (29)–(33) for one (n, ω).

use super::closed_form::geometry::{axial_tension, circumferential_tension, sidewall_tension};
use super::closed_form::SidewallAngles;
use super::{BeltError, BeltParams, SidewallForm, SidewallParams};
use crate::numerics::C64;

/// Belt constants with their loss factors applied (Eq 74).
#[derive(Debug, Clone, Copy)]
pub struct BeltConstants {
    /// Belt width b \[m\].
    pub width: f64,
    /// Belt radius R \[m\].
    pub radius: f64,
    /// Mass per unit area M \[kg/m²\].
    pub mass: f64,
    /// Inflation pressure p_i \[Pa\].
    pub pressure: f64,
    /// Rotation speed Ω \[rad/s\].
    pub speed: f64,
    /// a11 (1 + i η_a): the axial membrane stiffness \[N/m\] with its loss factor (Eq 74).
    pub a11: C64,
    /// a22 (1 + i η_a): the circumferential membrane stiffness \[N/m\] with its loss factor (Eq 74).
    pub a22: C64,
    /// a12 (1 + i η_a): the membrane coupling stiffness \[N/m\] with its loss factor (Eq 74).
    pub a12: C64,
    /// g12 (1 + i η_a): the membrane shear stiffness \[N/m\] with its loss factor (Eq 74).
    pub g12: C64,
    /// b11 (1 + i η_b): the axial bending stiffness \[N m\] with its loss factor (Eq 74).
    pub b11: C64,
    /// b22 (1 + i η_b): the circumferential bending stiffness \[N m\] with its loss factor (Eq 74).
    pub b22: C64,
    /// b12 (1 + i η_b): the bending coupling stiffness \[N m\] with its loss factor (Eq 74).
    pub b12: C64,
    /// h12 (1 + i η_b): the twisting stiffness \[N m\] with its loss factor (Eq 74).
    pub h12: C64,
    /// Circumferential tension t_i (damped by η_b).
    pub ti: C64,
    /// Axial tension s_i = p_i R_s sin φ_b (Eq 73, damped by η_b).
    pub si: C64,
}

/// Sidewall constants with their loss factors applied.
#[derive(Debug, Clone, Copy)]
pub struct SidewallConstants {
    /// Sidewall radius of curvature R_s \[m\].
    pub radius: f64,
    /// The sidewall arc's angles φ_r, φ_b (Eq 72).
    pub angles: SidewallAngles,
    /// Mass per unit area M_s = mass_scale · (M_s l_s) / l_s.
    pub mass: f64,
    /// Inflation pressure p_i \[Pa\].
    pub pressure: f64,
    /// a_s (1 + i η_as).
    pub a_s: C64,
    /// t_s = p_i R_s (1 + i η_bs).
    pub t_s: C64,
    /// k_θ (1 + i η_θ).
    pub k_theta: C64,
    /// Which sidewall equations: the paper's or the reciprocal re-derivation.
    pub form: SidewallForm,
}

/// Belt + sidewalls at one rotation speed.
#[derive(Debug, Clone, Copy)]
pub struct BeltModel {
    /// The belt's damped constants.
    pub belt: BeltConstants,
    /// The sidewalls' damped constants.
    pub sidewall: SidewallConstants,
}

/// The non-trivial entries of A and B (Eqs 29–33, ERRATA) for one (n, ω).
#[derive(Debug, Clone, Copy)]
pub struct Coefficients {
    /// The constant part of A11, M ω² − n²/R² (g12 + h12/(16R²) + t_i) (Eqs 29–33, ERRATA).
    pub a11c: C64,
    /// A14 of the first-order system (Eqs 29–33, ERRATA).
    pub a14: C64,
    /// A16 of the first-order system (Eqs 29–33, ERRATA).
    pub a16: C64,
    /// A33 of the first-order system (Eqs 29–33, ERRATA).
    pub a33: C64,
    /// A35 of the first-order system (Eqs 29–33, ERRATA).
    pub a35: C64,
    /// A37 of the first-order system (Eqs 29–33, ERRATA).
    pub a37: C64,
    /// A55 of the first-order system (Eqs 29–33, ERRATA).
    pub a55: C64,
    /// A57 of the first-order system (Eqs 29–33, ERRATA).
    pub a57: C64,
    /// B12 = a11.
    pub b12: C64,
    /// B34 = g12 + 9 h12/(16 R²) + s_i.
    pub b34: C64,
    /// B58 = −b11.
    pub b58: C64,
}

fn damped(v: f64, eta: f64) -> C64 {
    C64::new(v, v * eta)
}

impl BeltModel {
    /// Build the model at rotation speed `speed` \[rad/s\]. The parameters must have been
    /// validated; the sidewall arc must exist (Eq 72).
    pub fn new(b: &BeltParams, s: &SidewallParams, speed: f64) -> Result<Self, BeltError> {
        if !speed.is_finite() {
            return Err(BeltError::Speed { speed });
        }
        let angles = SidewallAngles::from_radius(s.radius, s.height, s.rim_offset)?;
        let r = b.radius;
        let ti = b
            .circumferential_tension
            .unwrap_or_else(|| circumferential_tension(b.pressure, r, b.mass_per_area, speed));
        let si = axial_tension(b.pressure, s.radius, angles.phi_b);
        let l_s = angles.arc_length(s.radius);
        let belt = BeltConstants {
            width: b.width,
            radius: r,
            mass: b.mass_per_area,
            pressure: b.pressure,
            speed,
            a11: damped(b.a11, b.eta_a),
            a22: damped(b.a22, b.eta_a),
            a12: damped(b.a12, b.eta_a),
            g12: damped(b.g12, b.eta_a),
            b11: damped(b.b11, b.eta_b),
            b22: damped(b.b22, b.eta_b),
            b12: damped(b.b12, b.eta_b),
            h12: damped(b.h12, b.eta_b),
            ti: damped(ti, b.eta_b),
            si: damped(si, b.eta_b),
        };
        let sidewall = SidewallConstants {
            radius: s.radius,
            angles,
            mass: s.mass_scale * s.mass_per_length / l_s,
            pressure: b.pressure,
            a_s: damped(s.extensional_stiffness, s.eta_as),
            t_s: damped(sidewall_tension(b.pressure, s.radius), s.eta_bs),
            k_theta: damped(s.k_theta, s.eta_theta),
            form: s.form,
        };
        Ok(Self { belt, sidewall })
    }

    /// The coefficients of A and B at wave number `n` and angular frequency `w` \[rad/s\].
    pub fn coefficients(&self, n: f64, w: f64) -> Coefficients {
        let c = &self.belt;
        let r = c.radius;
        let (r2, r3, r4) = (r * r, r * r * r, r * r * r * r);
        let i = C64::new(0.0, 1.0);
        let mw2 = c.mass * w * w;
        let n2 = n * n;
        Coefficients {
            a11c: mw2 - n2 / r2 * (c.g12 + c.h12 / (16.0 * r2) + c.ti),
            a14: i * n / r * (c.a12 + c.g12 - 3.0 * c.h12 / (16.0 * r2)),
            a16: c.a12 / r - c.pressure - n2 * c.h12 / (4.0 * r3),
            a33: mw2 - n2 / r2 * (c.a22 + c.b22 / r2),
            a35: -2.0 * i * c.mass * c.speed * w
                + i * n / r2 * (c.a22 + c.ti - c.pressure * r)
                + i * n * n2 / r4 * c.b22,
            a37: -i * n / r2 * (c.b12 + 0.75 * c.h12),
            a55: mw2 - c.a22 / r2 + c.pressure / r + c.mass * c.speed * c.speed - n2 / r2 * c.ti - n2 * n2 / r4 * c.b22,
            a57: n2 / r2 * (2.0 * c.b12 + c.h12) + c.si,
            b12: c.a11,
            b34: c.g12 + 9.0 * c.h12 / (16.0 * r2) + c.si,
            b58: -c.b11,
        }
    }
}
