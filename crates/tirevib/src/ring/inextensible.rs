//! The inextensible rotating ring, Eqs (25)–(41).
//!
//! With `w = A sin(sθ + pt)` in the rotating frame, Eq (28) gives
//! `p = 2Ωs/(s²+1) ± p̄`, with p̄² from Eq (30) (ERRATA: 4Ω²s²/(s²+1)² in the first term),
//! equivalently Eq (40):
//! `p̄² = K s²(s²−1)²/(s²+1) + H s²/(s²+1) − Ω² (s²−1)²/(s²+1)²` (ERRATA: squared denominator).
//!
//! With the spin tension ([`RingParams::spin_tension`], see the derivation in [`crate::ring`])
//! Eq (28) gains `+Ω²(s²−1)²` and p̄² gains `+Ω²(s²−1)²/(s²+1)`, so that
//! `p̄² = K s²(s²−1)²/(s²+1) + H s²/(s²+1) + Ω² s²(s²−1)²/(s²+1)²`: p̄ grows with the speed,
//! and neither critical speed exists.
//!
//! Both forms are `p̄² = A − B Ω²` with A = p̄²(Ω = 0) and the rotation coefficient
//! B = ((s²−1)/(s²+1))² (paper) or B = −s²((s²−1)/(s²+1))² (with the spin tension).

use super::{RingError, RingParams};

/// The rotation coefficient B of `p̄² = A − B Ω²`: ((s²−1)/(s²+1))² for the paper's Eq (40),
/// minus the spin-tension term (s²−1)²/(s²+1) when that is included.
pub fn rotation_coefficient(p: &RingParams, s: u32) -> f64 {
    let s2 = (s as f64).powi(2);
    ((s2 - 1.0) / (s2 + 1.0)).powi(2) - p.spin_tension_factor() * (s2 - 1.0).powi(2) / (s2 + 1.0)
}

/// p̄² of Eq (30)/(40) \[rad²/s²\] for wave number `s` at speed `omega` \[rad/s\] (with the
/// spin-tension term when [`RingParams::spin_tension`] is set).
pub fn pbar_squared(p: &RingParams, s: u32, omega: f64) -> f64 {
    let s2 = (s as f64).powi(2);
    let k = p.bending_coefficient();
    let h = p.support_coefficient();
    k * s2 * (s2 - 1.0).powi(2) / (s2 + 1.0) + h * s2 / (s2 + 1.0) - omega.powi(2) * rotation_coefficient(p, s)
}

/// p̄² written as Eq (30): `4Ω²s²/(s²+1)² + K s²(s²−1)²/(s²+1) + H s²/(s²+1) − Ω²`
/// (+ Ω²(s²−1)²/(s²+1) with the spin tension). Algebraically identical to [`pbar_squared`];
/// kept as an independent check of Eq (40).
pub fn pbar_squared_eq30(p: &RingParams, s: u32, omega: f64) -> f64 {
    let s2 = (s as f64).powi(2);
    4.0 * omega.powi(2) * s2 / (s2 + 1.0).powi(2)
        + p.bending_coefficient() * s2 * (s2 - 1.0).powi(2) / (s2 + 1.0)
        + p.support_coefficient() * s2 / (s2 + 1.0)
        - omega.powi(2)
        + p.spin_tension_factor() * omega.powi(2) * (s2 - 1.0).powi(2) / (s2 + 1.0)
}

/// The standing-wave frequency p̄ \[rad/s\], or an error when p̄² < 0 (the speed is above the
/// model's critical speed for this `s`).
pub fn pbar(p: &RingParams, s: u32, omega: f64) -> Result<f64, RingError> {
    check_s(s)?;
    let q = pbar_squared(p, s, omega);
    if q < 0.0 {
        return Err(RingError::Unstable {
            s,
            speed_rad_s: omega,
            critical_speed_rad_s: critical_speed(p, s).unwrap_or(f64::INFINITY),
            growth_rate: (-q).sqrt(),
        });
    }
    Ok(q.sqrt())
}

/// Node (and antinode) rotation ratio Ω'/Ω = (s²−1)/(s²+1) of Eq (41), Table I.
pub fn node_speed_ratio(s: u32) -> f64 {
    let s2 = (s as f64).powi(2);
    (s2 - 1.0) / (s2 + 1.0)
}

/// The rotating-frame frequency shift 2Ωs/(s²+1) of Eq (31).
pub fn rotating_shift(s: u32, omega: f64) -> f64 {
    let s = s as f64;
    2.0 * omega * s / (s * s + 1.0)
}

/// The two signed roots p of Eq (28) for `w = A sin(sθ + pt)`: `[p₊, p₋]` with
/// p± = 2Ωs/(s²+1) ± p̄ (rad/s).
pub fn roots(p: &RingParams, s: u32, omega: f64) -> Result<[f64; 2], RingError> {
    let pb = pbar(p, s, omega)?;
    let c = rotating_shift(s, omega);
    Ok([c + pb, c - pb])
}

/// Left side of Eq (28): `−p² − s²p² + 4Ωsp − Ω²(s²+1) − K(−s⁶ + 2s⁴ − s²) + H s²`
/// (`+ Ω²(s²−1)²` with the spin tension); zero at the natural frequencies.
pub fn eq28_residual(p: &RingParams, s: u32, omega: f64, freq: f64) -> f64 {
    let s = s as f64;
    let s2 = s * s;
    let k = p.bending_coefficient();
    let h = p.support_coefficient();
    -freq * freq - s2 * freq * freq + 4.0 * omega * s * freq
        - omega * omega * (s2 + 1.0)
        - k * (-s2 * s2 * s2 + 2.0 * s2 * s2 - s2)
        + h * s2
        + p.spin_tension_factor() * omega * omega * (s2 - 1.0).powi(2)
}

/// The speed Ω_c \[rad/s\] at which p̄ reaches zero for wave number `s`:
/// `Ω_c² = (s²+1) [K s²(s²−1)² + H s²] / (s²−1)²` (= A/B). `None` for s = 1 (p̄ does not
/// depend on Ω) and with the spin tension, where B = −s²((s²−1)/(s²+1))² < 0: p̄ grows with the
/// speed and never reaches zero.
pub fn critical_speed(p: &RingParams, s: u32) -> Option<f64> {
    if s < 2 || p.spin_tension {
        return None;
    }
    let s2 = (s as f64).powi(2);
    let num = (s2 + 1.0) * (p.bending_coefficient() * s2 * (s2 - 1.0).powi(2) + p.support_coefficient() * s2);
    Some((num / (s2 - 1.0).powi(2)).sqrt())
}

/// The speed \[rad/s\] at which the backward wave stands still in the space-fixed frame
/// (its fixed-frame frequency p̄ − sΩ(s²−1)/(s²+1) reaches zero): the classical critical
/// (standing-wave) speed of a rolling tyre for wave number `s`. `None` for s = 1, and with the
/// spin tension (see below).
pub fn standing_wave_speed(p: &RingParams, s: u32) -> Option<f64> {
    // p̄(Ω)² = A − B Ω² and the wave stands in space where p̄ = s r Ω, r = (s²−1)/(s²+1), i.e.
    // A = Ω² (B + s² r²). The paper's B = r² gives Ω² = A / (r² (1 + s²)). With the spin
    // tension B = −s² r², so B + s² r² = 0: p̄² − (s r Ω)² = A > 0 at every speed, and the
    // backward wave only approaches standing still as Ω → ∞.
    if s < 2 || p.spin_tension {
        return None;
    }
    let s2 = (s as f64).powi(2);
    let r = node_speed_ratio(s);
    let a = pbar_squared(p, s, 0.0);
    Some((a / (r * r * (1.0 + s2))).sqrt())
}

pub(crate) fn check_s(s: u32) -> Result<(), RingError> {
    if s == 0 {
        Err(RingError::WaveNumber { s })
    } else {
        Ok(())
    }
}

/// Radial displacement of the standing wave of Eq (39) in the space-fixed frame:
/// `w(φ, t) = 2A sin(s[φ − Ω' t]) cos(p̄ t)`.
pub fn standing_wave(p: &RingParams, s: u32, omega: f64, amplitude: f64, phi: f64, t: f64) -> Result<f64, RingError> {
    let pb = pbar(p, s, omega)?;
    let sf = s as f64;
    Ok(2.0 * amplitude * (sf * (phi - node_speed_ratio(s) * omega * t)).sin() * (pb * t).cos())
}
