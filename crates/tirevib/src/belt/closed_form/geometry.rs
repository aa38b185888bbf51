//! Sidewall geometry (Eq 72), the arc length l_s = R_s(φ_b + φ_r) (Section 4.1.2) and its
//! inversion for R_s (Appendix B), and the mean tensions (Eq 73 and Section 2.1.4).

use crate::input::InputError;
use crate::numerics::bracket::{brent, BrentOptions};
use std::f64::consts::FRAC_PI_2;

/// The sidewall arc's end angles (Fig. 4), in radians: the rim end is at φ = −φ_r, the belt
/// end at φ = φ_b.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SidewallAngles {
    /// Belt-end angle φ_b \[rad\].
    pub phi_b: f64,
    /// Rim-end angle φ_r \[rad\].
    pub phi_r: f64,
}

impl SidewallAngles {
    /// Eq (72) inverted: the angles of an arc of radius `r_s` \[m\] spanning the height `h_s`
    /// and the rim inwards displacement `d_r` \[m\],
    /// H_s = R_s (sin φ_b + sin φ_r), d_r = R_s (cos φ_b − cos φ_r).
    ///
    /// Sum-to-product: with the chord c = √(H_s² + d_r²), sin((φ_b + φ_r)/2) = c/(2R_s) and
    /// tan((φ_b − φ_r)/2) = −d_r/H_s. The minor arc ((φ_b + φ_r)/2 ≤ 90°) is returned, as the
    /// paper's sidewalls are (about 33°). Needs R_s ≥ c/2.
    pub fn from_radius(r_s: f64, h_s: f64, d_r: f64) -> Result<Self, InputError> {
        let c = chord(h_s, d_r);
        if !(r_s.is_finite() && r_s >= 0.5 * c) {
            return Err(InputError::out_of_range(
                "sidewall.radius",
                r_s,
                format!(">= half the chord sqrt(H_s^2 + d_r^2)/2 = {:.6} m", 0.5 * c),
            ));
        }
        let half_sum = (c / (2.0 * r_s)).min(1.0).asin();
        let half_diff = (-d_r).atan2(h_s);
        Ok(Self {
            phi_b: half_sum + half_diff,
            phi_r: half_sum - half_diff,
        })
    }

    /// The symmetric-sidewall angle φ_s = (φ_b + φ_r)/2 \[rad\] used by Eqs (43)–(48).
    pub fn phi_s(&self) -> f64 {
        0.5 * (self.phi_b + self.phi_r)
    }

    /// Eq (72) forward: (H_s, d_r) \[m\] for an arc of radius `r_s`.
    pub fn height_and_rim_offset(&self, r_s: f64) -> (f64, f64) {
        (
            r_s * (self.phi_b.sin() + self.phi_r.sin()),
            r_s * (self.phi_b.cos() - self.phi_r.cos()),
        )
    }

    /// Arc length l_s = R_s (φ_b + φ_r) \[m\] (Section 4.1.2).
    pub fn arc_length(&self, r_s: f64) -> f64 {
        r_s * (self.phi_b + self.phi_r)
    }
}

/// Chord from rim end to belt end, √(H_s² + d_r²) \[m\].
pub fn chord(h_s: f64, d_r: f64) -> f64 {
    h_s.hypot(d_r)
}

/// The admissible measured arc lengths for given H_s, d_r: (c, πc/2], from a flat sidewall
/// (R_s → ∞) to a half circle (R_s = c/2).
pub fn arc_length_range(h_s: f64, d_r: f64) -> (f64, f64) {
    let c = chord(h_s, d_r);
    (c, FRAC_PI_2 * c)
}

/// Parameter identification (Appendix B): the sidewall radius R_s \[m\] whose arc through the
/// measured H_s and d_r has the measured length `l_s` \[m\]; the angles follow from
/// [`SidewallAngles::from_radius`].
///
/// With σ = (φ_b + φ_r)/2 and the chord c, R_s = c/(2 sin σ) and l_s = 2R_sσ = c σ/sin σ,
/// which increases monotonically from c (σ → 0) to πc/2 (σ = 90°); σ is found by Brent's
/// method. The paper's l_s = 110 mm gives R_s = 95.5 mm, φ_r = 34.1°, φ_b = 31.9°.
pub fn radius_from_arc_length(l_s: f64, h_s: f64, d_r: f64) -> Result<f64, InputError> {
    let (lo, hi) = arc_length_range(h_s, d_r);
    let c = lo;
    if !(l_s.is_finite() && l_s > lo && l_s <= hi) {
        return Err(InputError::out_of_range(
            "arc length l_s",
            l_s,
            format!("in (chord, pi/2 chord] = ({lo:.6}, {hi:.6}] m for H_s = {h_s} m, d_r = {d_r} m"),
        ));
    }
    let target = l_s / c;
    // σ/sin σ − target, written with the series 1 + σ²/6 + 7σ⁴/360 near 0 for accuracy.
    let g = |s: f64| {
        let ratio = if s < 1e-4 {
            1.0 + s * s / 6.0 + 7.0 * s.powi(4) / 360.0
        } else {
            s / s.sin()
        };
        ratio - target
    };
    // Lower end: g(σ_lo) < 0 since σ/sin σ ≈ 1 + σ²/6 and target − 1 is resolvable.
    let s_lo = (6.0 * (target - 1.0)).sqrt() * 0.5;
    let sigma = if g(FRAC_PI_2) == 0.0 {
        FRAC_PI_2
    } else {
        brent(g, s_lo.min(FRAC_PI_2 * 0.5), FRAC_PI_2, BrentOptions::default())
            .map_err(|e| InputError::out_of_range("arc length l_s", l_s, format!("no sidewall radius found: {e}")))?
            .x
    };
    Ok(c / (2.0 * sigma.sin()))
}

/// Sidewall mean tension t_s = p_i R_s \[N/m\] (Section 2.2.1 and Eq 73).
pub fn sidewall_tension(pressure: f64, r_s: f64) -> f64 {
    pressure * r_s
}

/// Belt mean axial tension s_i = t_s sin φ_b = p_i R_s sin φ_b \[N/m\] (Eq 73).
pub fn axial_tension(pressure: f64, r_s: f64, phi_b: f64) -> f64 {
    pressure * r_s * phi_b.sin()
}

/// Belt mean circumferential tension t_i = p_i R + M Ω² R² \[N/m\] (Section 2.1.4; Ω in rad/s).
pub fn circumferential_tension(pressure: f64, radius: f64, mass_per_area: f64, omega: f64) -> f64 {
    pressure * radius + mass_per_area * omega * omega * radius * radius
}

#[cfg(test)]
mod tests {
    use super::*;

    const H: f64 = 0.104;
    const D: f64 = 0.002;

    #[test]
    fn paper_arc_length_gives_95_5_mm_and_the_angles() {
        let r = radius_from_arc_length(0.110, H, D).unwrap();
        assert!((r * 1e3 - 95.5).abs() < 0.05, "R_s = {} mm", r * 1e3);
        let a = SidewallAngles::from_radius(r, H, D).unwrap();
        assert!(
            (a.phi_r.to_degrees() - 34.1).abs() < 0.05,
            "phi_r {}",
            a.phi_r.to_degrees()
        );
        assert!(
            (a.phi_b.to_degrees() - 31.9).abs() < 0.05,
            "phi_b {}",
            a.phi_b.to_degrees()
        );
        assert!((a.arc_length(r) - 0.110).abs() < 1e-14);
    }

    #[test]
    fn angles_reproduce_eq72_and_paper_r_s() {
        for r in [0.0521, 0.08, 0.095, 0.104, 0.5, 10.0] {
            let a = SidewallAngles::from_radius(r, H, D).unwrap();
            let (h, d) = a.height_and_rim_offset(r);
            assert!((h - H).abs() < 1e-15 && (d - D).abs() < 1e-15, "{r}: {h} {d}");
        }
        // R_s = H_s = 0.104 m: "phi_r and phi_b are about 30 deg" (Section 4.2.4).
        let a = SidewallAngles::from_radius(0.104, H, D).unwrap();
        assert!((a.phi_s().to_degrees() - 30.0).abs() < 0.1);
        // R_s = 95 mm: phi_s = 33.2 deg (Appendix B).
        let a = SidewallAngles::from_radius(0.095, H, D).unwrap();
        assert!(
            (a.phi_s().to_degrees() - 33.2).abs() < 0.05,
            "{}",
            a.phi_s().to_degrees()
        );
        // Axial tension "approximately 11 kN/m" (Section 4.1.3).
        let s = axial_tension(2.2e5, 0.095, a.phi_b);
        assert!((s / 1e3 - 11.1).abs() < 0.1, "s_i = {s}");
        assert_eq!(sidewall_tension(2.2e5, 0.095), 2.2e5 * 0.095);
        assert!((circumferential_tension(2.2e5, 0.346, 19.2, 0.0) - 76_120.0).abs() < 1e-9);
    }

    #[test]
    fn rejects_impossible_geometry() {
        let e = SidewallAngles::from_radius(0.05, H, D).unwrap_err().to_string();
        assert!(e.contains("sidewall.radius") && e.contains("0.05"), "{e}");
        let e = radius_from_arc_length(0.1, H, D).unwrap_err().to_string();
        assert!(e.contains("arc length") && e.contains("0.1"), "{e}");
        assert!(radius_from_arc_length(0.2, H, D).is_err());
        assert!(radius_from_arc_length(f64::NAN, H, D).is_err());
    }

    #[test]
    fn arc_length_round_trip_over_the_whole_range() {
        let (lo, hi) = arc_length_range(H, D);
        for k in 1..=50 {
            let l = lo + (hi - lo) * (k as f64 / 50.0).powi(2);
            let r = radius_from_arc_length(l, H, D).unwrap();
            let back = SidewallAngles::from_radius(r, H, D).unwrap().arc_length(r);
            assert!((back - l).abs() < 1e-12 * l, "{l}: {back}");
        }
    }

    proptest::proptest! {
        #[test]
        fn prop_geometry_and_arc_length_round_trip(h in 0.02f64..0.3, d in -0.05f64..0.05, f in 1.0001f64..20.0) {
            let r = 0.5 * chord(h, d) * f;
            let a = SidewallAngles::from_radius(r, h, d).unwrap();
            let (hh, dd) = a.height_and_rim_offset(r);
            proptest::prop_assert!((hh - h).abs() < 1e-12 && (dd - d).abs() < 1e-12);
            let back = radius_from_arc_length(a.arc_length(r), h, d).unwrap();
            proptest::prop_assert!((back - r).abs() < 1e-8 * r * f, "{} vs {}", back, r);
        }
    }
}
