//! The axisymmetric radial ("breathing") estimate of Appendix A.3, Eq (93), and the
//! flat-plate bending branch, Eq (75).
//!
//! Eq (93): M ω² = a22/R² − p_i/R − (a12/R − p_i/2)²/a11 + 2z_r/b. The paper's two numbers for
//! the Fig. 9 set, 373 Hz (z_r = 0) and 314 Hz (all the sidewall mass added,
//! 2z_r/b = −2M_s l_s ω²/b), come out only with the small p_i terms dropped (ERRATA); with
//! them the values are 372.0 Hz and 313.4 Hz. Both variants are offered.

use crate::input::InputError;
use std::f64::consts::TAU;

/// Which form of Eq (93)'s stiffness to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PressureTerms {
    /// a22/R² − p_i/R − (a12/R − p_i/2)²/a11, as derived.
    Kept,
    /// a22/R² − a12²/(R² a11): the "negligible inflation pressure terms" dropped, which is how
    /// the paper's 373 Hz and 314 Hz come out.
    Dropped,
}

/// The belt data of Eq (93).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BreathingBelt {
    /// R \[m\].
    pub radius: f64,
    /// M \[kg/m²\].
    pub mass_per_area: f64,
    /// p_i \[Pa\].
    pub pressure: f64,
    /// a11, a12, a22 \[N/m\].
    pub a11: f64,
    /// Membrane coupling stiffness a12 \[N/m\].
    pub a12: f64,
    /// Circumferential membrane stiffness a22 \[N/m\].
    pub a22: f64,
}

impl BreathingBelt {
    /// The stiffness per area on the right of Eq (93) without the sidewall term \[N/m³\].
    pub fn stiffness(&self, terms: PressureTerms) -> f64 {
        let r = self.radius;
        match terms {
            PressureTerms::Kept => {
                let c = self.a12 / r - 0.5 * self.pressure;
                self.a22 / (r * r) - self.pressure / r - c * c / self.a11
            }
            PressureTerms::Dropped => (self.a22 - self.a12 * self.a12 / self.a11) / (r * r),
        }
    }

    /// The estimated relative error of [`stiffness`](Self::stiffness) from cancellation
    /// ([`cancellation_error`](crate::numerics::diagnostics::cancellation_error) of its terms):
    /// large when a22/R² nearly equals the pressure and coupling terms it is reduced by.
    pub fn stiffness_cancellation(&self, terms: PressureTerms) -> f64 {
        let r = self.radius;
        let sum_abs = match terms {
            PressureTerms::Kept => {
                let c = self.a12 / r - 0.5 * self.pressure;
                (self.a22 / (r * r)).abs() + (self.pressure / r).abs() + c * c / self.a11.abs()
            }
            PressureTerms::Dropped => (self.a22.abs() + self.a12 * self.a12 / self.a11.abs()) / (r * r),
        };
        crate::numerics::diagnostics::cancellation_error(sum_abs, self.stiffness(terms))
    }

    /// The estimated relative error of
    /// [`breathing_combination`](Self::breathing_combination) from cancellation.
    pub fn combination_cancellation(&self) -> f64 {
        crate::numerics::diagnostics::cancellation_error(
            self.a22.abs() + self.a12 * self.a12 / self.a11.abs(),
            self.breathing_combination(),
        )
    }

    /// Eq (93) \[Hz\] with the sidewalls represented as the added mass per belt area
    /// `added_mass` = −2z_r/(bω²) [kg/m²]: 0 for "sidewall impedance neglected",
    /// 2M_s l_s/b for "the full sidewall mass". Fails if the stiffness is not positive.
    pub fn frequency(&self, terms: PressureTerms, added_mass: f64) -> Result<f64, InputError> {
        let k = self.stiffness(terms);
        if k.is_nan() || k <= 0.0 {
            return Err(InputError::out_of_range(
                "belt.a22",
                self.a22,
                format!(
                    "large enough that a22/R^2 - p_i/R - (a12/R - p_i/2)^2/a11 > 0 (it is {k:.4e} N/m^3): no breathing estimate (Eq 93)"
                ),
            ));
        }
        Ok((k / (self.mass_per_area + added_mass)).sqrt() / TAU)
    }

    /// Parameter identification (Section 4.2.4): the a22 \[N/m\] that puts the Eq (93) estimate
    /// (pressure terms kept, sidewall impedance neglected) at the measured breathing frequency,
    /// a22 = R² [M ω² + p_i/R + (a12/R − p_i/2)²/a11], with a11 and a12 held.
    pub fn a22_for_frequency(&self, f_hz: f64) -> f64 {
        let r = self.radius;
        let w = TAU * f_hz;
        let c = self.a12 / r - 0.5 * self.pressure;
        r * r * (self.mass_per_area * w * w + self.pressure / r + c * c / self.a11)
    }

    /// The combination a22 − a12²/a11 \[N/m\] that the paper holds fixed to keep the breathing
    /// frequency (Sections 4.2.5–4.2.6: 12.4×10⁶ N/m for the Wrangler).
    pub fn breathing_combination(&self) -> f64 {
        self.a22 - self.a12 * self.a12 / self.a11
    }
}

/// Eq (75), the flat-plate bending branch: f = √([b22 (n/R)⁴ + t_i (n/R)²]/M)/2π \[Hz\].
pub fn bending_branch_frequency(mass_per_area: f64, b22: f64, t_i: f64, radius: f64, n: u32) -> f64 {
    let k = f64::from(n) / radius;
    let k2 = k * k;
    ((b22 * k2 * k2 + t_i * k2) / mass_per_area).sqrt() / TAU
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fig9() -> BreathingBelt {
        BreathingBelt {
            radius: 0.346,
            mass_per_area: 19.2,
            pressure: 2.2e5,
            a11: 15e6,
            a12: 6e6,
            a22: 15e6,
        }
    }

    #[test]
    fn paper_373_and_314_hz_with_pressure_terms_dropped() {
        let b = fig9();
        let side: f64 = 2.0 * 0.788 / 0.201;
        assert!((side - 7.8).abs() < 0.05, "2 M_s l_s / b = {side}");
        let f0 = b.frequency(PressureTerms::Dropped, 0.0).unwrap();
        let f1 = b.frequency(PressureTerms::Dropped, side).unwrap();
        assert_eq!(f0.round(), 373.0, "{f0}");
        assert_eq!(f1.round(), 314.0, "{f1}");
        // With the p_i terms the values are about 1 Hz lower.
        let g0 = b.frequency(PressureTerms::Kept, 0.0).unwrap();
        let g1 = b.frequency(PressureTerms::Kept, side).unwrap();
        assert!(g0 < f0 && f0 - g0 < 1.0 && g0.round() == 372.0, "{g0}");
        assert!(g1 < f1 && f1 - g1 < 1.0, "{g1}");
    }

    #[test]
    fn fig13_set_keeps_the_breathing_combination_12_4e6() {
        let b = BreathingBelt {
            a11: 2.9e6,
            a12: 4.7e6,
            a22: 20e6,
            ..fig9()
        };
        assert!((b.breathing_combination() / 1e6 - 12.4).abs() < 0.05);
        let b12 = BreathingBelt {
            a11: 14.8e6,
            a12: 5.9e6,
            a22: 14.8e6,
            ..fig9()
        };
        assert!((b12.breathing_combination() / 1e6 - 12.4).abs() < 0.05);
    }

    #[test]
    fn a22_identification_round_trips() {
        let b = fig9();
        for f in [200.0, 373.0, 376.0, 600.0] {
            let a22 = b.a22_for_frequency(f);
            let back = BreathingBelt { a22, ..b }.frequency(PressureTerms::Kept, 0.0).unwrap();
            assert!((back - f).abs() < 1e-10 * f, "{f}: {back}");
        }
        let soft = BreathingBelt { a22: 1e3, ..b };
        let e = soft.frequency(PressureTerms::Kept, 0.0).unwrap_err().to_string();
        assert!(e.contains("belt.a22"), "{e}");
    }

    #[test]
    fn bending_branch_eq75() {
        // Fig. 7 parameters: R = 0.346, M = 19.2, t_i = 76100, b22 = 16.
        let f = bending_branch_frequency(19.2, 16.0, 76_100.0, 0.346, 12);
        let k: f64 = 12.0 / 0.346;
        let want = ((16.0 * k.powi(4) + 76_100.0 * k * k) / 19.2).sqrt() / TAU;
        assert!((f - want).abs() < 1e-12 * want);
        assert_eq!(bending_branch_frequency(19.2, 16.0, 76_100.0, 0.346, 0), 0.0);
        // Tension-dominated at low n (string), bending-dominated at high n.
        let string = (76_100.0f64 / 19.2).sqrt() / 0.346 / TAU;
        assert!((bending_branch_frequency(19.2, 0.0, 76_100.0, 0.346, 3) - 3.0 * string).abs() < 1e-9);
    }
}
