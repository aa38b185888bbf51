//! Sidewall geometry, Eq (72): `H_s = R_s (sin φ_b + sin φ_r)`, `d_r = R_s (cos φ_b − cos φ_r)`.

use super::BeltError;

/// Sidewall arc angles [rad] from the arc radius, height and rim offset (Eq 72).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SidewallAngles {
    /// Belt-end angle φ_b.
    pub phi_b: f64,
    /// Rim-end angle φ_r.
    pub phi_r: f64,
}

impl SidewallAngles {
    /// Arc length l_s = R_s (φ_b + φ_r) for the given radius.
    pub fn arc_length(&self, radius: f64) -> f64 {
        radius * (self.phi_b + self.phi_r)
    }
}

/// Solve Eq (72) for (φ_b, φ_r). With S = H_s/R_s and D = d_r/R_s,
/// `sin φ_b + sin φ_r = 2 sin σ cos δ = S` and `cos φ_b − cos φ_r = −2 sin σ sin δ = D`, where
/// σ = (φ_b + φ_r)/2 and δ = (φ_b − φ_r)/2; hence `tan δ = −D/S` and
/// `sin σ = S / (2 cos δ)`. The shallow arc (σ < 90°) is returned. An arc exists only when
/// `√(H_s² + d_r²) ≤ 2 R_s`.
pub fn sidewall_angles(radius: f64, height: f64, rim_offset: f64) -> Result<SidewallAngles, BeltError> {
    let s = height / radius;
    let d = rim_offset / radius;
    let delta = (-d / s).atan();
    let sin_sigma = s / (2.0 * delta.cos());
    if !(sin_sigma.is_finite() && sin_sigma <= 1.0) {
        return Err(BeltError::NoSidewallArc {
            radius,
            height,
            rim_offset,
            minimum_radius: 0.5 * height.hypot(rim_offset),
        });
    }
    let sigma = sin_sigma.asin();
    Ok(SidewallAngles {
        phi_b: sigma + delta,
        phi_r: sigma - delta,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_eq_72_and_the_appendix_b_angles() {
        let g = sidewall_angles(0.095, 0.104, 0.002).unwrap();
        let h = 0.095 * (g.phi_b.sin() + g.phi_r.sin());
        let dr = 0.095 * (g.phi_b.cos() - g.phi_r.cos());
        assert!((h - 0.104).abs() < 1e-15 && (dr - 0.002).abs() < 1e-15);
        // Appendix B: R_s = 95.5 mm gives φ_r = 34.1°, φ_b = 31.9°.
        let g = sidewall_angles(0.0955, 0.104, 0.002).unwrap();
        assert!((g.phi_r.to_degrees() - 34.1).abs() < 0.05, "{}", g.phi_r.to_degrees());
        assert!((g.phi_b.to_degrees() - 31.9).abs() < 0.05, "{}", g.phi_b.to_degrees());
        assert!((g.arc_length(0.0955) - 0.110).abs() < 5e-4);
    }

    #[test]
    fn too_small_radius_has_no_arc() {
        let e = sidewall_angles(0.05, 0.104, 0.002).unwrap_err().to_string();
        assert!(e.contains("sidewall.radius = 0.05"), "{e}");
    }
}
