//! Belt edge conditions with the sidewalls condensed: Eqs (60)–(70) and (71) become four rows
//! acting on the belt state ĝ at each edge l = ε b/2 (ε = ±1).
//!
//! With the sidewall junction stiffness K (belt axes, [`super::sidewall::junction_stiffness`]),
//! the displacement continuity (62) and force continuity (65) give
//!
//! ```text
//! F_u ĝ + ε K11 û + K12 ŵ = 0,          (axial force, Eq 63)
//! F_w ĝ + K21 û + ε K22 ŵ = 0,          (radial force, Eq 64 multiplied by ε)
//! ```
//!
//! and Eqs (69) (circumferential spring k_θ) and (70) (no moment) complete the four rows.
//! F_u and F_w are Eqs (66)–(67).

use super::model::{BeltConstants, Coefficients};
use super::sidewall::M2;
use crate::numerics::C64;
use serde::{Deserialize, Serialize};

/// Component (direction) of a point force or of a response displacement.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Component {
    /// û, along the axis (l).
    Axial,
    /// v̂, along the circumference (θ).
    Circumferential,
    /// ŵ, normal to the belt.
    Radial,
}

crate::input::named!(Component { "axial" => Axial, "circumferential" => Circumferential, "radial" => Radial });

impl Component {
    /// Index of the displacement in ĝ (Eq 27).
    pub fn index(self) -> usize {
        match self {
            Component::Axial => 0,
            Component::Circumferential => 2,
            Component::Radial => 4,
        }
    }

    /// Parity under the mirror θ → −θ (v̂ changes sign).
    pub fn parity(self) -> f64 {
        match self {
            Component::Circumferential => -1.0,
            _ => 1.0,
        }
    }
}

/// The jump Δĝ = ĝ(l_d⁺) − ĝ(l_d⁻) of a unit point force, from B Δĝ = −e_k/R (Eq 57):
/// axial Δû′ = −1/(R a11); circumferential Δv̂′ = −1/(R B34) with Δŵ‴ = B54 Δv̂′/b11
/// (B54 = −A37); radial Δŵ‴ = 1/(R b11).
pub fn load_jump(c: &Coefficients, belt: &BeltConstants, dir: Component) -> [C64; 8] {
    let z = C64::new(0.0, 0.0);
    let r = belt.radius;
    let mut d = [z; 8];
    match dir {
        Component::Axial => d[1] = -1.0 / (r * c.b12),
        Component::Circumferential => {
            d[3] = -1.0 / (r * c.b34);
            d[7] = -c.a37 * d[3] / belt.b11;
        }
        Component::Radial => d[7] = 1.0 / (r * belt.b11),
    }
    d
}

/// The four edge rows at l = ε b/2 (ε = `eps`, ±1) for wave number `n`; `k` is the
/// sidewall junction stiffness, `k_theta` the damped circumferential spring.
pub fn edge_rows(belt: &BeltConstants, c: &Coefficients, n: f64, k: &M2, k_theta: C64, eps: f64) -> [[C64; 8]; 4] {
    let z = C64::new(0.0, 0.0);
    let i = C64::new(0.0, 1.0);
    let r = belt.radius;
    let (r2, r3) = (r * r, r * r * r);
    let n2 = n * n;
    let p = belt.pressure;
    let fu = [
        eps * k[0][0],
        belt.a11,
        i * n * belt.a12 / r,
        z,
        belt.a12 / r - 0.5 * p + k[0][1],
        z,
        z,
        z,
    ];
    let fw = [
        n2 * belt.h12 / (4.0 * r3) + 0.5 * p + k[1][0],
        z,
        z,
        i * n * (4.0 * belt.b12 + 3.0 * belt.h12) / (4.0 * r2),
        eps * k[1][1],
        n2 * (belt.b12 + belt.h12) / r2 + belt.si,
        z,
        -belt.b11,
    ];
    let fv = [
        i * n * (belt.g12 / r - 3.0 * belt.h12 / (16.0 * r3)),
        z,
        eps * k_theta,
        c.b34,
        z,
        -i * n * 3.0 * belt.h12 / (4.0 * r2),
        z,
        z,
    ];
    let rw = [z, z, -i * n * belt.b12 / r2, z, -n2 * belt.b12 / r2, z, belt.b11, z];
    [fu, fw, fv, rw]
}
