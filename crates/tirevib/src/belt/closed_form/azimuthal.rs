//! Axisymmetric (n = 0) azimuthal motion of the belt at rest (Appendix A.2, Eqs 77 and
//! 80–86): the symmetric modes of Eq (85), the rigid-rotation limit Eq (86), their inversions
//! for k_θ (Section 4.2.1), and the closed-form forced response of Eq (77) to a circumferential
//! point impulse.
//!
//! At n = 0 and Ω = 0 the circumferential displacement decouples from u and w (Eq 77):
//! G v̂″ + Mω² v̂ = 0 with G = g12 + 9h12/(16R²) + s_i, and the sidewall condition
//! f_v = G v̂′ = ∓k_θ v̂ at l = ±b/2 (Eq 68). (When the tyre rotates, the Coriolis term
//! −2iMΩω of A35 couples v and w even at n = 0, and these closed forms no longer apply.)

use crate::belt::{BeltParams, SidewallParams};
use crate::input::InputError;
use crate::numerics::bracket::{brent, BrentOptions};
use crate::numerics::C64;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// The azimuthal wave stiffness G = g12 + 9h12/(16R²) + s_i \[N/m\] of Eqs (77), (80), (84).
pub fn wave_stiffness(g12: f64, h12: f64, radius: f64, s_i: f64) -> f64 {
    g12 + 9.0 * h12 / (16.0 * radius * radius) + s_i
}

/// Eq (86): the rigid-rotation frequency f = √(2k_θ/(M b))/2π \[Hz\].
pub fn rigid_rotation_frequency(mass_per_area: f64, width: f64, k_theta: f64) -> f64 {
    (2.0 * k_theta / (mass_per_area * width)).sqrt() / TAU
}

/// Eq (86) inverted: k_θ = M ω² b/2 \[N/m²\] for a measured rigid-rotation frequency \[Hz\].
pub fn rigid_rotation_k_theta(mass_per_area: f64, width: f64, f_hz: f64) -> f64 {
    let w = TAU * f_hz;
    0.5 * mass_per_area * w * w * width
}

/// The undamped n = 0 azimuthal problem: M, b, G and k_θ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AzimuthalBelt {
    /// Belt mass per area M \[kg/m²\].
    pub mass_per_area: f64,
    /// Belt width b \[m\].
    pub width: f64,
    /// G = g12 + 9h12/(16R²) + s_i \[N/m\].
    pub stiffness: f64,
    /// Sidewall circumferential stiffness k_θ \[N/m²\].
    pub k_theta: f64,
}

impl AzimuthalBelt {
    /// From the tyre sections and the axial tension s_i (Eq 73); loss factors ignored.
    pub fn new(belt: &BeltParams, sidewall: &SidewallParams, s_i: f64) -> Self {
        Self {
            mass_per_area: belt.mass_per_area,
            width: belt.width,
            stiffness: wave_stiffness(belt.g12, belt.h12, belt.radius, s_i),
            k_theta: sidewall.k_theta,
        }
    }

    /// Shear wave speed √(G/M) \[m/s\].
    fn speed(&self) -> f64 {
        (self.stiffness / self.mass_per_area).sqrt()
    }

    /// Eq (84): κ_v = ω √(M/G) \[1/m\] for ω in rad/s.
    pub fn wavenumber(&self, omega: f64) -> f64 {
        omega / self.speed()
    }

    /// Eq (83): the symmetric mode shape v̂(l)/V̂ = cos κ_v l at the frequency `f_hz` of a
    /// symmetric mode.
    pub fn symmetric_mode_shape(&self, f_hz: f64, l: f64) -> f64 {
        (self.wavenumber(TAU * f_hz) * l).cos()
    }

    /// Frequency \[Hz\] at which κ_v b/2 = x.
    fn frequency_at(&self, x: f64) -> f64 {
        2.0 * x / self.width * self.speed() / TAU
    }

    /// The frequency \[Hz\] at which κ_v b/2 = π/2, above which no first symmetric mode can
    /// lie (Eq 85 with k_θ → ∞).
    pub fn first_mode_limit(&self) -> f64 {
        self.frequency_at(FRAC_PI_2)
    }

    /// Eq (85): the `index`-th symmetric azimuthal mode \[Hz\] (0 = the near-rigid rotation),
    /// the root of G κ_v tan(κ_v b/2) = k_θ with κ_v b/2 in [index·π, index·π + π/2).
    /// Solved as G κ_v sin x − k_θ cos x = 0 (no poles) by Brent's method.
    pub fn symmetric_mode(&self, index: u32) -> f64 {
        let lo = PI * f64::from(index);
        self.root(lo, lo + FRAC_PI_2, |x, g| g * x.sin() - self.k_theta * x.cos())
    }

    /// The `index`-th antisymmetric azimuthal mode \[Hz\], v̂ ∝ sin κ_v l (derived like
    /// Eq 85): G κ_v cot(κ_v b/2) = −k_θ, κ_v b/2 in (index·π + π/2, (index + 1)π].
    pub fn antisymmetric_mode(&self, index: u32) -> f64 {
        let lo = PI * f64::from(index) + FRAC_PI_2;
        self.root(lo, lo + FRAC_PI_2, |x, g| g * x.cos() + self.k_theta * x.sin())
    }

    /// Zero of h(x, Gκ) on \[lo, hi\]; the end values always have opposite signs (or vanish).
    fn root(&self, lo: f64, hi: f64, h: impl Fn(f64, f64) -> f64) -> f64 {
        let f = |x: f64| h(x, self.stiffness * 2.0 * x / self.width);
        let (fa, fb) = (f(lo), f(hi));
        let x = if fa == 0.0 {
            lo
        } else if fb == 0.0 {
            hi
        } else {
            // The bracket is guaranteed by construction (see the mode functions); Brent
            // cannot fail on a continuous function with a sign change.
            brent(f, lo, hi, BrentOptions::default()).map_or(0.5 * (lo + hi), |z| z.x)
        };
        self.frequency_at(x)
    }

    /// Parameter identification (Section 4.2.1): the k_θ \[N/m²\] for which the first symmetric
    /// mode (Eq 85) lies at the measured frequency `f_hz`: κ_v from Eq (84), then
    /// k_θ = G κ_v tan(κ_v b/2). Needs 0 < f < [`Self::first_mode_limit`].
    pub fn k_theta_for_frequency(&self, f_hz: f64) -> Result<f64, InputError> {
        let limit = self.first_mode_limit();
        if !(f_hz.is_finite() && f_hz > 0.0 && f_hz < limit) {
            return Err(InputError::out_of_range(
                "rigid-rotation frequency",
                f_hz,
                format!("in (0, {limit:.1}) Hz (kappa_v b/2 < pi/2, Eq 85)"),
            ));
        }
        let kappa = self.wavenumber(TAU * f_hz);
        Ok(self.stiffness * kappa * (0.5 * kappa * self.width).tan())
    }
}

/// The damped n = 0 circumferential response of the belt at rest (Eq 77 with the sidewall
/// condition 68), to the circumferential impulse R⁻¹δ(θ)δ(l − l_d)δ(t) of Eq (56) (k = 3).
///
/// v̂ is the transform of Eq (25) (no 1/2π), so the mobility is iω v̂ and the belt's mean
/// rotation is v̂/2π. Loss factors enter as in Eq (74): g12(1 + iη_a),
/// h12 and s_i (1 + iη_b), k_θ(1 + iη_θ).
///
/// With a = l + b/2, c = b/2 − l and κ² = Mω²/G,
/// v_L = G cos κa + k_θ sin(κa)/κ and v_R = G cos κc + k_θ sin(κc)/κ satisfy the left and right
/// sidewall conditions, and
/// v̂(l) = −v_L(min(l, l_d)) v_R(max(l, l_d)) / (R G W), W = (G²κ² − k_θ²) sin(κb)/κ − 2Gk_θ cos κb,
/// which makes G v̂′ jump by −1/R at l_d. Every function is even in κ, so no branch choice
/// matters; W = 0 gives Eq (85) and its antisymmetric counterpart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AzimuthalResponse {
    mass_per_area: f64,
    width: f64,
    radius: f64,
    stiffness: C64,
    k_theta: C64,
}

impl AzimuthalResponse {
    /// From the tyre sections and the (undamped) axial tension s_i (Eq 73).
    pub fn new(belt: &BeltParams, sidewall: &SidewallParams, s_i: f64) -> Self {
        let r = belt.radius;
        let eta_b = C64::new(1.0, belt.eta_b);
        Self {
            mass_per_area: belt.mass_per_area,
            width: belt.width,
            radius: r,
            stiffness: belt.g12 * C64::new(1.0, belt.eta_a) + (9.0 * belt.h12 / (16.0 * r * r) + s_i) * eta_b,
            k_theta: sidewall.k_theta * C64::new(1.0, sidewall.eta_theta),
        }
    }

    /// v̂(n = 0, l, ω) \[m/N\] at the response position `l` for the
    /// impulse at `l_d` (both in [−b/2, b/2], metres from the belt centre), ω in rad/s.
    pub fn displacement(&self, omega: f64, l: f64, l_d: f64) -> C64 {
        let (g, k, b) = (self.stiffness, self.k_theta, self.width);
        let q = self.mass_per_area * omega * omega / g; // κ²
        let kappa = q.sqrt();
        let side = |x: f64| {
            let (c, s) = cos_sinc(kappa, x);
            g * c + k * s
        };
        let (lo, hi) = if l <= l_d { (l, l_d) } else { (l_d, l) };
        let (cb, sb) = cos_sinc(kappa, b);
        let w = (g * g * q - k * k) * sb - 2.0 * g * k * cb;
        -side(lo + 0.5 * b) * side(0.5 * b - hi) / (self.radius * g * w)
    }
}

/// (cos κx, sin(κx)/κ): even in κ (so either square root of κ² will do), evaluated with a
/// series for small |κx| so that ω → 0 is exact.
fn cos_sinc(kappa: C64, x: f64) -> (C64, C64) {
    let z = kappa * x;
    let z2 = z * z;
    let sinc = if z.norm() < 1e-3 {
        1.0 - z2 / 6.0 + z2 * z2 / 120.0
    } else {
        z.sin() / z
    };
    (z.cos(), sinc * x)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fig13() -> (BeltParams, SidewallParams, f64) {
        let t = crate::tyre::preset("wrangler-fig13").unwrap().tyre;
        let (b, s) = t.belt().unwrap();
        let a = crate::belt::closed_form::SidewallAngles::from_radius(s.radius, s.height, s.rim_offset).unwrap();
        let s_i = crate::belt::closed_form::axial_tension(b.pressure, s.radius, a.phi_b);
        (*b, *s, s_i)
    }

    #[test]
    fn k_theta_2_2e5_from_53_5_hz() {
        let (b, s, s_i) = fig13();
        // Eq (86), the rigid-body limit the paper quotes.
        let k86 = rigid_rotation_k_theta(b.mass_per_area, b.width, 53.5);
        assert!((k86 - 2.18e5).abs() < 0.01e5, "{k86}");
        assert_eq!((k86 / 1e4).round() / 10.0, 2.2);
        // Eq (85) with the fitted g12, h12, s_i: "close to the rigid-body limit".
        let az = AzimuthalBelt::new(&b, &s, s_i);
        let k85 = az.k_theta_for_frequency(53.5).unwrap();
        assert!(k85 > k86 && (k85 / k86 - 1.0) < 2e-3, "{k85} vs {k86}");
        assert_eq!((k85 / 1e4).round() / 10.0, 2.2);
    }

    #[test]
    fn eq85_round_trips_and_tends_to_eq86() {
        let (b, s, s_i) = fig13();
        let az = AzimuthalBelt::new(&b, &s, s_i);
        let f0 = az.symmetric_mode(0);
        let f86 = rigid_rotation_frequency(b.mass_per_area, b.width, s.k_theta);
        assert!(f0 < f86 && f86 - f0 < 0.1, "{f0} {f86}");
        assert!((f0 - 53.5).abs() < 1.0, "{f0}");
        for f in [1.0, 53.5, 300.0, 1000.0, 0.99 * az.first_mode_limit()] {
            let k = az.k_theta_for_frequency(f).unwrap();
            let back = AzimuthalBelt { k_theta: k, ..az }.symmetric_mode(0);
            assert!((back - f).abs() < 1e-10 * f, "{f}: {back}");
            let k86 = rigid_rotation_k_theta(b.mass_per_area, b.width, f);
            assert!((rigid_rotation_frequency(b.mass_per_area, b.width, k86) - f).abs() < 1e-12 * f);
        }
        assert!(az.k_theta_for_frequency(az.first_mode_limit()).is_err());
        assert!(az
            .k_theta_for_frequency(0.0)
            .unwrap_err()
            .to_string()
            .contains("frequency"));
        // Mode ordering: S0 < A0 < S1 < A1, each in its own branch of kappa b/2.
        // Eq (83): near-rigid rotation, the edges move almost as much as the centre.
        let edge = az.symmetric_mode_shape(f0, 0.5 * b.width);
        assert!(edge < 1.0 && edge > 0.998, "{edge}");
        let edge1 = az.symmetric_mode_shape(az.symmetric_mode(1), 0.5 * b.width);
        assert!(edge1 < 0.0, "second symmetric mode has a nodal pair: {edge1}");
        let modes = [
            az.symmetric_mode(0),
            az.antisymmetric_mode(0),
            az.symmetric_mode(1),
            az.antisymmetric_mode(1),
        ];
        assert!(modes.windows(2).all(|w| w[0] < w[1]), "{modes:?}");
        // k_theta = 0: free rotation at 0 Hz, free-free shear modes at kappa b = m pi.
        let free = AzimuthalBelt { k_theta: 0.0, ..az };
        assert_eq!(free.symmetric_mode(0), 0.0);
        let c = (az.stiffness / az.mass_per_area).sqrt();
        assert!((free.antisymmetric_mode(0) - c / (2.0 * b.width)).abs() < 1e-9);
        assert!((free.symmetric_mode(1) - c / b.width).abs() < 1e-9);
    }

    #[test]
    fn forced_response_solves_eq77_with_the_sidewall_conditions() {
        let (b, s, s_i) = fig13();
        let resp = AzimuthalResponse::new(&b, &s, s_i);
        let (g, k, m) = (resp.stiffness, resp.k_theta, b.mass_per_area);
        let half = 0.5 * b.width;
        for f in [5.0, 53.5, 200.0, 2500.0] {
            let om = TAU * f;
            let ld = 0.03;
            let v = |l: f64| resp.displacement(om, l, ld);
            let h = 1e-4;
            // ODE away from the load.
            for l in [-0.08, -0.01, 0.06] {
                let h2 = 1e-3;
                let d2 = (v(l + h2) - 2.0 * v(l) + v(l - h2)) / (h2 * h2);
                let res = (g * d2 + m * om * om * v(l)).norm();
                assert!(
                    res < 1e-4 * (m * om * om * v(l)).norm().max((g * d2).norm()),
                    "{f} {l}: {res}"
                );
            }
            // Sidewall conditions G v' = ∓k v at l = ±b/2 (one-sided differences).
            let dr = (3.0 * v(half) - 4.0 * v(half - h) + v(half - 2.0 * h)) / (2.0 * h);
            assert!((g * dr + k * v(half)).norm() < 1e-5 * (k * v(half)).norm(), "{f}");
            let dl = (-3.0 * v(-half) + 4.0 * v(-half + h) - v(-half + 2.0 * h)) / (2.0 * h);
            assert!((g * dl - k * v(-half)).norm() < 1e-5 * (k * v(-half)).norm(), "{f}");
            // Jump G [v'] = -1/R at the load.
            let right = (-3.0 * v(ld) + 4.0 * v(ld + h) - v(ld + 2.0 * h)) / (2.0 * h);
            let left = (3.0 * v(ld) - 4.0 * v(ld - h) + v(ld - 2.0 * h)) / (2.0 * h);
            let jump = g * (right - left);
            assert!((jump + 1.0 / b.radius).norm() < 1e-4 / b.radius, "{f}: {jump}");
            // Reciprocity and mirror symmetry.
            let (a, c) = (resp.displacement(om, -0.07, ld), resp.displacement(om, ld, -0.07));
            assert!((a - c).norm() <= 1e-14 * a.norm());
            let mirrored = resp.displacement(om, 0.07, -ld);
            assert!((a - mirrored).norm() <= 1e-12 * a.norm());
        }
    }

    #[test]
    fn forced_response_static_limit_and_resonance() {
        let (mut b, mut s, s_i) = fig13();
        // Static, stiff belt: rigid rotation against two springs, v̂ = 1/(2 R k_theta).
        let stiff = BeltParams {
            g12: 1e15,
            eta_a: 0.0,
            eta_b: 0.0,
            ..b
        };
        let s0 = SidewallParams { eta_theta: 0.0, ..s };
        let v = AzimuthalResponse::new(&stiff, &s0, s_i).displacement(0.0, 0.02, -0.05);
        let want = 1.0 / (2.0 * b.radius * s.k_theta);
        assert!((v.re - want).abs() < 1e-8 * want && v.im == 0.0, "{v} vs {want}");
        // Undamped: W vanishes at the Eq 85 frequency; the response there is huge.
        b.eta_a = 0.0;
        b.eta_b = 0.0;
        s.eta_theta = 0.0;
        let az = AzimuthalBelt::new(&b, &s, s_i);
        let resp = AzimuthalResponse::new(&b, &s, s_i);
        let f0 = az.symmetric_mode(0);
        let near = resp.displacement(TAU * f0 * (1.0 + 1e-9), 0.0, 0.0).norm();
        let off = resp.displacement(TAU * f0 * 1.1, 0.0, 0.0).norm();
        assert!(near > 1e6 * off, "{near} {off}");
    }

    proptest::proptest! {
        #[test]
        fn prop_eq85_inversion_and_reciprocity(
            m in 5.0f64..40.0, b in 0.1f64..0.4, g in 1e5f64..5e7, k in 1e3f64..1e7,
            l in -0.5f64..0.5, ld in -0.5f64..0.5, f in 1.0f64..2000.0,
        ) {
            let az = AzimuthalBelt { mass_per_area: m, width: b, stiffness: g, k_theta: k };
            let f0 = az.symmetric_mode(0);
            let back = az.k_theta_for_frequency(f0).unwrap();
            proptest::prop_assert!((back - k).abs() < 1e-8 * k, "{} vs {}", back, k);
            proptest::prop_assert!(f0 <= rigid_rotation_frequency(m, b, k) * (1.0 + 1e-12));
            let resp = AzimuthalResponse {
                mass_per_area: m, width: b, radius: 0.3,
                stiffness: C64::new(g, 0.075 * g), k_theta: C64::new(k, 0.04 * k),
            };
            let om = TAU * f;
            let (x, y) = (l * b, ld * b);
            let u = resp.displacement(om, x, y);
            let v = resp.displacement(om, y, x);
            proptest::prop_assert!((u - v).norm() <= 1e-13 * u.norm());
            let w = resp.displacement(om, -x, -y);
            proptest::prop_assert!((u - w).norm() <= 1e-10 * u.norm());
        }
    }
}
