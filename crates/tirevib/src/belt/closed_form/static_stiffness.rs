//! Static stiffness of a symmetric membrane sidewall (Section 2.2.2, Eqs 43–48).
//!
//! The sidewall is a circular arc of radius R_s from the rim (φ = −φ_s) to the belt
//! (φ = +φ_s), with rim displacements zero. ψ = φ + φ_s runs from 0 at the rim to 2φ_s at the
//! belt. `stretch` is the mean sidewall strain p_i R_s / a_s (the paper's small term; 0 for an
//! inextensible sidewall, which is how the paper evaluates its numbers).
//!
//! Errata (see the module docs): Eq (48) as printed, F/δ = p_i cot φ_s, lacks a factor 1/2;
//! the static solution with v_0 = −δ/(2 sin φ_s), w_0 = 0 and the boundary forces (41)–(42)
//! give F/δ = (p_i/2) cot φ_s, which is the stated 1.9×10⁵ Pa for p_i = 2.2×10⁵ Pa,
//! φ_s = 30°. The unit tests evaluate the junction forces from the shapes and Eqs (41)–(42)
//! directly, an independent check of both closed forms.

/// A symmetric sidewall in the static limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SymmetricSidewall {
    /// Sidewall angle φ_s \[rad\], in (0, π/2).
    pub phi_s: f64,
    /// Mean sidewall strain p_i R_s / a_s (0 = inextensible).
    pub stretch: f64,
}

/// Static displacements per unit junction displacement δ at ψ = φ + φ_s, and their
/// φ-derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticShape {
    /// Tangential (azimuthal, along the arc) displacement v_s / δ.
    pub v: f64,
    /// Normal (radial, of the arc) displacement w_s / δ.
    pub w: f64,
    /// dv_s/dφ / δ.
    pub dv: f64,
    /// dw_s/dφ / δ.
    pub dw: f64,
}

impl StaticShape {
    /// Squared displacement magnitude d_s² = v_s² + w_s² (per δ²), the d_s of Eq (94).
    pub fn magnitude_squared(&self) -> f64 {
        self.v * self.v + self.w * self.w
    }
}

impl SymmetricSidewall {
    /// The factor (1 − p_i R_s/a_s) of Eqs (43)–(47).
    fn k(&self) -> f64 {
        1.0 - self.stretch
    }

    /// sin φ_s − (1 − p_iR_s/a_s) φ_s cos φ_s, the denominator of Eqs (45)–(47).
    fn denominator(&self) -> f64 {
        let p = self.phi_s;
        p.sin() - self.k() * p * p.cos()
    }

    /// The estimated relative error of the denominator sin φ_s − (1 − p_iR_s/a_s) φ_s cos φ_s
    /// of Eqs (45)–(47) from cancellation
    /// ([`cancellation_error`](crate::numerics::diagnostics::cancellation_error)): the two
    /// terms agree to O(φ_s²) as φ_s → 0 (the denominator is ≈ φ_s³/3 there), so a flat
    /// sidewall loses digits in the radial stiffness and the static shapes.
    pub fn denominator_cancellation(&self) -> f64 {
        let p = self.phi_s;
        crate::numerics::diagnostics::cancellation_error(
            p.sin().abs() + (self.k() * p * p.cos()).abs(),
            self.denominator(),
        )
    }

    /// Eqs (43)–(44) with the constants v_0, w_0 of a unit displacement.
    fn shape(&self, v0: f64, w0: f64, psi: f64) -> StaticShape {
        let k = self.k();
        let (s, c) = psi.sin_cos();
        StaticShape {
            v: v0 * (1.0 - c) + w0 * s - w0 * k * psi,
            w: w0 * (1.0 - c) - v0 * s,
            dv: v0 * s + w0 * c - w0 * k,
            dw: w0 * s - v0 * c,
        }
    }

    /// The shape for a vertical (radial, in the tyre) junction displacement δ, Eqs (43)–(46):
    /// v_0 = (δ/2)(1 − p_iR_s/a_s)φ_s / D, w_0 = (δ/2)/D, D = sin φ_s − (1 − p_iR_s/a_s)φ_s cos φ_s.
    pub fn vertical_shape(&self, psi: f64) -> StaticShape {
        let w0 = 0.5 / self.denominator();
        self.shape(self.k() * self.phi_s * w0, w0, psi)
    }

    /// The shape for a horizontal (axial) junction displacement δ: v_0 = −δ/(2 sin φ_s)
    /// (the printed "−δ/2 sin φ_s", ERRATA), w_0 = 0.
    pub fn horizontal_shape(&self, psi: f64) -> StaticShape {
        self.shape(-0.5 / self.phi_s.sin(), 0.0, psi)
    }

    /// Eq (47): the radial static stiffness per unit length of junction [Pa = N/m per m],
    /// F/δ = (p_i/2) [cos φ_s + (1 − p_iR_s/a_s)φ_s sin φ_s] / [sin φ_s − (1 − p_iR_s/a_s)φ_s cos φ_s].
    pub fn radial_stiffness(&self, pressure: f64) -> f64 {
        let p = self.phi_s;
        0.5 * pressure * (p.cos() + self.k() * p * p.sin()) / self.denominator()
    }

    /// Eq (48) corrected (ERRATA): the axial static stiffness F/δ = (p_i/2) cot φ_s \[Pa\].
    pub fn axial_stiffness(&self, pressure: f64) -> f64 {
        0.5 * pressure / self.phi_s.tan()
    }

    /// Eq (48) as printed, p_i cot φ_s \[Pa\] — twice the correct value; kept to show the
    /// erratum.
    pub fn axial_stiffness_as_printed(&self, pressure: f64) -> f64 {
        pressure / self.phi_s.tan()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Junction forces per δ from the boundary forces (41)–(42) of a shape at the belt end,
    /// with t_s = p_i R_s and a_s/R_s = p_i/stretch: (vertical, horizontal) =
    /// ((f_vs − t_s) cos φ_s + f_ws sin φ_s, −(f_vs − t_s) sin φ_s + f_ws cos φ_s).
    fn junction_forces(sw: &SymmetricSidewall, p: f64, sh: &StaticShape) -> (f64, f64) {
        let f_v = p / sw.stretch * (sh.dv + sh.w) - 0.5 * p * sh.w;
        let f_w = p * (sh.dw - sh.v) + 0.5 * p * sh.v;
        let (s, c) = sw.phi_s.sin_cos();
        (f_v * c + f_w * s, -f_v * s + f_w * c)
    }

    #[test]
    fn paper_values_2_7e6_and_1_9e5() {
        let sw = SymmetricSidewall {
            phi_s: 30f64.to_radians(),
            stretch: 0.0,
        };
        let kr = sw.radial_stiffness(2.2e5);
        assert!((kr - 2.665e6).abs() < 1e3, "Eq 47: {kr}");
        assert_eq!((kr / 1e5).round() / 10.0, 2.7);
        let ka = sw.axial_stiffness(2.2e5);
        assert!((ka - 1.9053e5).abs() < 10.0, "Eq 48 corrected: {ka}");
        assert_eq!((ka / 1e4).round() / 10.0, 1.9);
        // As printed: twice that, 3.8e5, not the stated value.
        assert!((sw.axial_stiffness_as_printed(2.2e5) / ka - 2.0).abs() < 1e-15);
    }

    #[test]
    fn shapes_meet_the_junction_displacements_and_the_rim() {
        for deg in [10.0, 30.0, 33.2, 60.0] {
            for stretch in [0.0, 1e-3, 0.05] {
                let sw = SymmetricSidewall {
                    phi_s: f64::to_radians(deg),
                    stretch,
                };
                let (s, c) = sw.phi_s.sin_cos();
                let rim = sw.vertical_shape(0.0);
                assert!(rim.v.abs() < 1e-15 && rim.w.abs() < 1e-15);
                let top = sw.vertical_shape(2.0 * sw.phi_s);
                assert!(
                    (top.v - c).abs() < 1e-12 && (top.w - s).abs() < 1e-12,
                    "{deg} {stretch}"
                );
                let top = sw.horizontal_shape(2.0 * sw.phi_s);
                assert!((top.v + s).abs() < 1e-12 && (top.w - c).abs() < 1e-12);
                // Eqs (39)-(40) statically: (a_s/R_s^2)(v'' + w') = 0 and
                // -(a_s/R_s^2)(v' + w) + (p_i/R_s)(w'' + w) = 0, i.e. v' + w = stretch (w'' + w).
                let h = 1e-4;
                for psi in [0.1, 0.4, 0.7] {
                    let f = |x: f64| sw.vertical_shape(x);
                    let (a, m, b) = (f(psi - h), f(psi), f(psi + h));
                    let w2 = (a.w - 2.0 * m.w + b.w) / (h * h);
                    let v2 = (a.v - 2.0 * m.v + b.v) / (h * h);
                    assert!((v2 + m.dw).abs() < 1e-5 * (1.0 + m.dw.abs()), "{v2} {}", m.dw);
                    assert!((m.dv + m.w - stretch * (w2 + m.w)).abs() < 1e-5 * (1.0 + m.w.abs()));
                }
            }
        }
    }

    #[test]
    fn eq47_and_corrected_eq48_match_the_forces_of_eqs_41_42() {
        let p = 2.2e5;
        for deg in [15.0, 30.0, 33.2, 45.0] {
            for stretch in [1e-4, 2.2e5 * 0.095 / 2.9e6, 0.1] {
                let sw = SymmetricSidewall {
                    phi_s: f64::to_radians(deg),
                    stretch,
                };
                let top = 2.0 * sw.phi_s;
                let (fv, _) = junction_forces(&sw, p, &sw.vertical_shape(top));
                let kr = sw.radial_stiffness(p);
                assert!((fv - kr).abs() < 1e-9 * kr, "{deg} {stretch}: {fv} vs {kr}");
                let (_, fh) = junction_forces(&sw, p, &sw.horizontal_shape(top));
                let ka = sw.axial_stiffness(p);
                assert!((fh - ka).abs() < 1e-9 * ka, "{deg}: {fh} vs {ka}");
                assert!((fh - sw.axial_stiffness_as_printed(p)).abs() > 0.4 * ka);
            }
        }
    }

    #[test]
    fn stretch_raises_the_denominator_and_lowers_the_stiffness() {
        let a = SymmetricSidewall {
            phi_s: 0.5,
            stretch: 0.0,
        }
        .radial_stiffness(2e5);
        let b = SymmetricSidewall {
            phi_s: 0.5,
            stretch: 0.01,
        }
        .radial_stiffness(2e5);
        assert!(b < a && b > 0.0);
    }

    proptest::proptest! {
        #[test]
        fn prop_eq47_and_eq48_match_the_boundary_forces(deg in 2.0f64..85.0, stretch in 1e-4f64..0.2, p in 1e4f64..1e6) {
            let sw = SymmetricSidewall { phi_s: deg.to_radians(), stretch };
            let top = 2.0 * sw.phi_s;
            let (fv, _) = junction_forces(&sw, p, &sw.vertical_shape(top));
            let (_, fh) = junction_forces(&sw, p, &sw.horizontal_shape(top));
            let kr = sw.radial_stiffness(p);
            proptest::prop_assert!(kr > 0.0);
            proptest::prop_assert!((fv - kr).abs() < 1e-7 * kr, "{} vs {}", fv, kr);
            proptest::prop_assert!((fh - sw.axial_stiffness(p)).abs() < 1e-9 * sw.axial_stiffness(p));
        }
    }
}
