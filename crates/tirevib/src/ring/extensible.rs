//! The extensible rotating ring: the coupled Eqs (18)–(19) (with ERRATA's sign fixes:
//! `+kw/(ρh)` in Eq 18) for harmonic motion.
//!
//! With `w = W e^{i(sθ+pt)}`, `v = aψ = V e^{i(sθ+pt)}` (dynamic part only; the steady
//! terms `Ω²a` and `p0/(ρh)` balance the prestress), the equations become `M(p) [W V]ᵀ = 0`:
//!
//! ```text
//! M11 = −p² − Ω² + K(s²−1)² + c_E − P + k/(ρh)      M12 = i (s(c_E − P) − 2Ωp)
//! M21 = −i (s(c_E − P) − 2Ωp)                       M22 = −p² − Ω² + c_E s²
//! ```
//!
//! with K = Eh²/(12ρa⁴), c_E = E/(ρa²), P = p0/(ρha). M is Hermitian for real p (a gyroscopic
//! system), and det M = 0 is a real quartic in p:
//! `p⁴ − (2Ω² + G + C) p² + 4ΩD p + Ω⁴ − (G + C)Ω² + GC − D² = 0`, G = M11 + p² + Ω²,
//! C = c_E s², D = s(c_E − P). Its four roots form two pairs: the bending branch (nearly
//! inextensible, `W + isV ≈ 0`) and the extensional branch. As c_E → ∞ the bending pair tends to
//! Eq (28) of the inextensible model.
//!
//! With the spin tension ([`RingParams::spin_tension`]; derivation in [`crate::ring`]) the
//! energy gains (T/2a)∫[(w + v′)² + (w′ − v)²]dθ with T = ρha²Ω², i.e. Ω² [[s²+1, 2is],
//! [−2is, s²+1]] in M: G and C grow by Ω²(s²+1) and D by 2sΩ². The bending pair then tends to
//! the inextensible ring with the spin tension.

use super::{RingError, RingParams};
use crate::numerics::{poly, C64};

/// Coefficients (ascending) of the quartic det M(p) for wave number `s` at speed `omega`.
pub fn quartic(p: &RingParams, s: u32, omega: f64) -> [f64; 5] {
    let (g, c, d) = gcd(p, s, omega);
    let o2 = omega * omega;
    [
        o2 * o2 - (g + c) * o2 + g * c - d * d,
        4.0 * omega * d,
        -(2.0 * o2 + g + c),
        0.0,
        1.0,
    ]
}

/// G, C, D of the quartic (see the module documentation) at speed `omega`.
fn gcd(p: &RingParams, s: u32, omega: f64) -> (f64, f64, f64) {
    let s = s as f64;
    let ce = p.extensional_coefficient();
    let pp = p.pressure_coefficient();
    let g = p.bending_coefficient() * (s * s - 1.0).powi(2) + ce - pp + p.foundation_coefficient();
    let (c, d) = (ce * s * s, s * (ce - pp));
    if p.spin_tension {
        // T/(ρha²) = Ω²: the geometric stiffness of the hoop tension of the spin.
        let t = omega * omega;
        (g + t * (s * s + 1.0), c + t * (s * s + 1.0), d + 2.0 * s * t)
    } else {
        (g, c, d)
    }
}

/// The 2×2 matrix M(p) (rows: radial Eq 18, tangential Eq 19 × a).
pub fn matrix(p: &RingParams, s: u32, omega: f64, freq: f64) -> [[C64; 2]; 2] {
    let (g, c, d) = gcd(p, s, omega);
    let x = -freq * freq - omega * omega;
    let off = d - 2.0 * omega * freq;
    [
        [C64::new(x + g, 0.0), C64::new(0.0, off)],
        [C64::new(0.0, -off), C64::new(x + c, 0.0)],
    ]
}

/// A root of the extensible ring's quartic with its mode shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtensibleRoot {
    /// Signed frequency p \[rad/s\] of `e^{i(sθ + pt)}`.
    pub p: f64,
    /// Radial amplitude W (normalised so max(|W|, |V|) = 1).
    pub w: C64,
    /// Tangential amplitude V.
    pub v: C64,
    /// Extensional strain measure |W + isV| / (|W| + s|V|) ∈ [0, 1]: ≈ 0 for bending.
    pub strain_ratio: f64,
}

/// The four roots, sorted by strain ratio (the first two are the bending branch).
pub fn roots(p: &RingParams, s: u32, omega: f64) -> Result<[ExtensibleRoot; 4], RingError> {
    super::inextensible::check_s(s)?;
    let q = quartic(p, s, omega);
    // poly::roots rescales the variable by a bound on the root size, so the quartic's
    // coefficients (spanning ~30 orders of magnitude for tyre-like rings) are passed as they are.
    let r = poly::quartic_roots(&q.map(|v| C64::new(v, 0.0)))?;
    let size = r.iter().fold(0.0f64, |m, z| m.max(z.norm()));
    let mut out = Vec::with_capacity(4);
    for z in r {
        // Real roots of a real quartic come back with round-off imaginary parts.
        if z.im.abs() > 1e-7 * size {
            return Err(RingError::ComplexFrequency {
                s,
                speed_rad_s: omega,
                growth_rate: z.im.abs(),
            });
        }
        out.push(shape(p, s, omega, z.re));
    }
    out.sort_by(|a, b| a.strain_ratio.total_cmp(&b.strain_ratio).then(a.p.total_cmp(&b.p)));
    Ok([out[0], out[1], out[2], out[3]])
}

/// Null vector of M(p) taken from the row of larger norm.
fn shape(p: &RingParams, s: u32, omega: f64, freq: f64) -> ExtensibleRoot {
    let m = matrix(p, s, omega, freq);
    let r0 = m[0][0].norm() + m[0][1].norm();
    let r1 = m[1][0].norm() + m[1][1].norm();
    let (w, v) = if r0 >= r1 {
        (m[0][1], -m[0][0])
    } else {
        (m[1][1], -m[1][0])
    };
    let nrm = w.norm().max(v.norm());
    let (w, v) = (w / nrm, v / nrm);
    let sf = s as f64;
    let strain = (w + C64::new(0.0, sf) * v).norm() / (w.norm() + sf * v.norm());
    ExtensibleRoot {
        p: freq,
        w,
        v,
        strain_ratio: strain,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Wrangler equivalent ring (presets/ring-wrangler.toml): its quartic's coefficients span
    /// ~30 orders of magnitude at n ≥ 4; the balanced solve must still find four real roots that
    /// zero the determinant, with the bending pair next to the inextensible p̄.
    #[test]
    fn badly_scaled_quartics_of_a_tyre_ring_are_solved() {
        let p = RingParams::new(0.346, 3.0984e-3, 6196.8, 6.455e9, 2.2e5, 1.904e7).unwrap();
        for s in 1..=16u32 {
            for omega in [0.0, 100.0] {
                let r = roots(&p, s, omega).unwrap();
                let q = quartic(&p, s, omega);
                for z in &r {
                    let val: f64 = (0..5).map(|k| q[k] * z.p.powi(k as i32)).sum();
                    let size: f64 = (0..5).map(|k| (q[k] * z.p.powi(k as i32)).abs()).sum();
                    assert!(
                        val.abs() <= 1e-9 * size,
                        "s={s} Ω={omega}: residual {val:e} of {size:e}"
                    );
                }
                if s >= 2 {
                    let pb = crate::ring::inextensible::pbar(&p, s, omega).unwrap();
                    let half = (r[0].p - r[1].p).abs() / 2.0;
                    assert!((half - pb).abs() < 1e-2 * pb, "s={s} Ω={omega}: {half} vs p̄ {pb}");
                }
            }
        }
    }
}
