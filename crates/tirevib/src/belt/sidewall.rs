//! Membrane sidewall, Eqs (39)–(53) with the rim condition (71), condensed to a 2×2 dynamic
//! stiffness at the belt junction.
//!
//! The sidewall does not depend on the wave number n (it is a set of radial strips decoupled
//! in θ), so its junction stiffness is computed once per frequency and shared by every n.
//!
//! Equations, with α = a_s/R_s², τ = t_s/R_s², q = M_s ω² − α + p_i/R_s, ′ = d/dφ:
//!
//! ```text
//! m v_s + α v_s″ + κ w_s′ = 0,
//! −κ v_s′ + q w_s + τ w_s″ = 0,
//! ```
//!
//! * [`SidewallForm::Paper`]: Eqs (39)–(40) as printed, m = M_s ω², κ = α (they were simplified
//!   with t_s = p_i R_s, while the boundary forces (41)–(42) keep the damped t_s);
//! * [`SidewallForm::Consistent`]: the Euler–Lagrange equations of the same energy with a
//!   general (complex) t_s: Δ = (t_s − p_i R_s)/R_s², m = M_s ω² − Δ, κ = α + Δ. Both coincide
//!   when t_s = p_i R_s (η_bs = 0). Only the consistent form is reciprocal.
//!
//! Boundary forces at the belt end (Eqs 41–42, perturbation part): f_vs − t_s =
//! (a_s/R_s)(v_s′ + w_s) − p_i w_s/2 and f_ws = (t_s/R_s)(w_s′ − v_s) + p_i v_s/2.
//!
//! The solution uses the four exponents σ = ±√y (y from a quadratic) with scaled exponentials
//! (every exponential has modulus ≤ 1 on the arc); where the exponents nearly coincide
//! (ω → 0, massless sidewall) it falls back to the transfer matrix e^{S (φ_b + φ_r)}.

#![allow(clippy::needless_range_loop)] // index-heavy small dense numerics

use super::model::SidewallConstants;
use super::SidewallForm;
use crate::numerics::small::{self, Mat};
use crate::numerics::{NumericsError, C64};

/// 2×2 matrices.
pub type M2 = [[C64; 2]; 2];

struct Ode {
    alpha: C64,
    tau: C64,
    kappa: C64,
    m: C64,
    q: C64,
}

fn ode(sw: &SidewallConstants, w: f64) -> Ode {
    let r2 = sw.radius * sw.radius;
    let alpha = sw.a_s / r2;
    let tau = sw.t_s / r2;
    let delta = match sw.form {
        SidewallForm::Paper => C64::new(0.0, 0.0),
        SidewallForm::Consistent => (sw.t_s - sw.pressure * sw.radius) / r2,
    };
    let mw2 = sw.mass * w * w;
    Ode {
        alpha,
        tau,
        kappa: alpha + delta,
        m: mw2 - delta,
        q: mw2 - alpha + sw.pressure / sw.radius,
    }
}

/// The first-order form g_s′ = S g_s, g_s = (v_s, v_s′, w_s, w_s′).
pub fn state_matrix(sw: &SidewallConstants, w: f64) -> Mat<4> {
    let o = ode(sw, w);
    let z = C64::new(0.0, 0.0);
    let one = C64::new(1.0, 0.0);
    [
        [z, one, z, z],
        [-o.m / o.alpha, z, z, -o.kappa / o.alpha],
        [z, z, z, one],
        [z, o.kappa / o.tau, -o.q / o.tau, z],
    ]
}

/// Perturbation forces (f_vs − t_s, f_ws) at the belt end from the state there.
fn forces(sw: &SidewallConstants, g: &[C64; 4]) -> [C64; 2] {
    let p = sw.pressure;
    [
        sw.a_s / sw.radius * (g[1] + g[2]) - 0.5 * p * g[2],
        sw.t_s / sw.radius * (g[3] - g[0]) + 0.5 * p * g[0],
    ]
}

/// Sidewall stiffness K_s: (f_vs − t_s, f_ws) = K_s (v_s, w_s) at φ = φ_b, rim fixed.
pub fn sidewall_stiffness(sw: &SidewallConstants, w: f64) -> Result<M2, NumericsError> {
    match modal_stiffness(sw, w) {
        Some(k) => Ok(k),
        None => transfer_stiffness(sw, w),
    }
}

/// Modal solution with scaled exponentials; `None` when the exponents (nearly) coincide.
fn modal_stiffness(sw: &SidewallConstants, w: f64) -> Option<M2> {
    let o = ode(sw, w);
    let a2 = o.alpha * o.tau;
    let a1 = o.alpha * o.q + o.m * o.tau + o.kappa * o.kappa;
    let a0 = o.m * o.q;
    let disc = (a1 * a1 - 4.0 * a2 * a0).sqrt();
    let big = if (-a1 + disc).norm() > (-a1 - disc).norm() {
        (-a1 + disc) / (2.0 * a2)
    } else {
        (-a1 - disc) / (2.0 * a2)
    };
    let small_root = a0 / (a2 * big);
    let ys = [big, small_root];
    let ymax = big.norm().max(small_root.norm());
    if !(ymax.is_finite()) || small_root.norm() < 1e-10 * ymax || (big - small_root).norm() < 1e-6 * ymax {
        return None;
    }
    let (phi_b, phi_r) = (sw.angles.phi_b, -sw.angles.phi_r);
    let mut sig = [C64::new(0.0, 0.0); 4];
    let mut psi = [[C64::new(0.0, 0.0); 4]; 4];
    for (k, y) in ys.iter().enumerate() {
        let s = y.sqrt();
        for (j, sj) in [(k, s), (k + 2, -s)] {
            let c1 = [o.kappa * sj, -(o.m + o.alpha * *y)];
            let c2 = [o.q + o.tau * *y, o.kappa * sj];
            let n1 = c1[0].norm_sqr() + c1[1].norm_sqr();
            let n2 = c2[0].norm_sqr() + c2[1].norm_sqr();
            let [v, ww] = if n1 >= n2 { c1 } else { c2 };
            sig[j] = sj;
            psi[j] = [v, sj * v, ww, sj * ww];
        }
    }
    let e = |j: usize, phi: f64| {
        let r = if sig[j].re >= 0.0 { phi_b } else { phi_r };
        (sig[j] * (phi - r)).exp()
    };
    let mut a: Mat<4> = [[C64::new(0.0, 0.0); 4]; 4];
    for j in 0..4 {
        let (er, eb) = (e(j, phi_r), e(j, phi_b));
        a[0][j] = psi[j][0] * er;
        a[1][j] = psi[j][2] * er;
        a[2][j] = psi[j][0] * eb;
        a[3][j] = psi[j][2] * eb;
    }
    let one = C64::new(1.0, 0.0);
    let z = C64::new(0.0, 0.0);
    let mut rhs = [[z, z, one, z], [z, z, z, one]];
    small::solve_multi(&mut a, &mut rhs).ok()?;
    let mut k = [[z; 2]; 2];
    for (col, d) in rhs.iter().enumerate() {
        let mut g = [z; 4];
        for j in 0..4 {
            let ej = e(j, phi_b) * d[j];
            for i in 0..4 {
                g[i] += psi[j][i] * ej;
            }
        }
        let f = forces(sw, &g);
        k[0][col] = f[0];
        k[1][col] = f[1];
    }
    k.iter()
        .flatten()
        .all(|z| z.re.is_finite() && z.im.is_finite())
        .then_some(k)
}

/// The same stiffness from the transfer matrix e^{S (φ_b + φ_r)} (an independent route, used
/// as a fallback and in the cross-checks).
pub fn transfer_stiffness(sw: &SidewallConstants, w: f64) -> Result<M2, NumericsError> {
    let s = state_matrix(sw, w);
    let len = sw.angles.phi_b + sw.angles.phi_r;
    let sl: Mat<4> = std::array::from_fn(|i| std::array::from_fn(|j| s[i][j] * len));
    let e = small::expm(&sl);
    // g(φ_b) = E g(−φ_r), g(−φ_r) = (0, a, 0, b).
    let d: Mat<2> = [[e[0][1], e[0][3]], [e[2][1], e[2][3]]];
    let z = C64::new(0.0, 0.0);
    let one = C64::new(1.0, 0.0);
    let mut rhs = [[one, z], [z, one]];
    let mut dd = d;
    small::solve_multi(&mut dd, &mut rhs)?;
    let mut k = [[z; 2]; 2];
    for (col, ab) in rhs.iter().enumerate() {
        let g: [C64; 4] = std::array::from_fn(|i| e[i][1] * ab[0] + e[i][3] * ab[1]);
        let f = forces(sw, &g);
        k[0][col] = f[0];
        k[1][col] = f[1];
    }
    Ok(k)
}

/// The junction stiffness in belt axes, K = T K_s T with the rotation
/// T = [[−sin φ_b, cos φ_b], [cos φ_b, sin φ_b]] of Eqs (60)–(64) (T = T⁻¹): the forces
/// the sidewall adds to Eqs (63)–(64) are K (±u, w).
pub fn junction_stiffness(sw: &SidewallConstants, k_s: &M2) -> M2 {
    let (sn, cs) = sw.angles.phi_b.sin_cos();
    let t = [[-sn, cs], [cs, sn]];
    let mut tk = [[C64::new(0.0, 0.0); 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            tk[i][j] = t[i][0] * k_s[0][j] + t[i][1] * k_s[1][j];
        }
    }
    let mut out = [[C64::new(0.0, 0.0); 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            out[i][j] = tk[i][0] * t[0][j] + tk[i][1] * t[1][j];
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::belt::model::BeltModel;
    use crate::belt::test_support::fig13;

    #[test]
    fn modal_and_transfer_matrix_stiffness_agree() {
        let (b, mut s) = fig13();
        for form in [SidewallForm::Paper, SidewallForm::Consistent] {
            s.form = form;
            let m = BeltModel::new(&b, &s, 0.0).unwrap();
            for f in [1.0, 50.0, 255.0, 600.0, 1000.0] {
                let w = 2.0 * std::f64::consts::PI * f;
                let a = modal_stiffness(&m.sidewall, w).unwrap();
                let t = transfer_stiffness(&m.sidewall, w).unwrap();
                let scale = a.iter().flatten().map(|z| z.norm()).fold(0.0, f64::max);
                for i in 0..2 {
                    for j in 0..2 {
                        assert!(
                            (a[i][j] - t[i][j]).norm() < 1e-8 * scale,
                            "{form:?} f={f}: {a:?} vs {t:?}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn consistent_form_is_symmetric_paper_form_is_not() {
        let (b, mut s) = fig13();
        let w = 2.0 * std::f64::consts::PI * 120.0;
        s.form = SidewallForm::Consistent;
        let k = sidewall_stiffness(&BeltModel::new(&b, &s, 0.0).unwrap().sidewall, w).unwrap();
        assert!((k[0][1] - k[1][0]).norm() < 1e-9 * k[0][1].norm(), "{k:?}");
        s.form = SidewallForm::Paper;
        let k = sidewall_stiffness(&BeltModel::new(&b, &s, 0.0).unwrap().sidewall, w).unwrap();
        assert!((k[0][1] - k[1][0]).norm() > 1e-3 * k[0][1].norm(), "{k:?}");
        // Without damping of t_s the two forms coincide.
        s.eta_bs = 0.0;
        let kp = sidewall_stiffness(&BeltModel::new(&b, &s, 0.0).unwrap().sidewall, w).unwrap();
        s.form = SidewallForm::Consistent;
        let kc = sidewall_stiffness(&BeltModel::new(&b, &s, 0.0).unwrap().sidewall, w).unwrap();
        assert!((kp[0][1] - kc[0][1]).norm() < 1e-12 * kp[0][1].norm());
    }

    #[test]
    fn low_frequency_limit_matches_eq_47_radial_stiffness() {
        // Static symmetric sidewall (φ_b = φ_r) without damping: the radial stiffness of
        // Eq (47) is the (w, w) entry of K in belt axes.
        let (b, mut s) = fig13();
        s.rim_offset = 0.0;
        s.eta_as = 0.0;
        s.eta_bs = 0.0;
        let m = BeltModel::new(&b, &s, 0.0).unwrap();
        let k = junction_stiffness(&m.sidewall, &sidewall_stiffness(&m.sidewall, 1e-3).unwrap());
        let phi = m.sidewall.angles.phi_b;
        let p = 2.2e5;
        let c = 1.0 - p * 0.095 / 2.9e6;
        let eq47 = p / 2.0 * (phi.cos() + c * phi * phi.sin()) / (phi.sin() - c * phi * phi.cos());
        assert!((k[1][1].re - eq47).abs() < 1e-6 * eq47, "{} vs {eq47}", k[1][1]);
        // Eq (48) with the missing 1/2: (p_i/2) cot φ_s.
        let eq48 = p / 2.0 / phi.tan();
        assert!((k[0][0].re - eq48).abs() < 1e-6 * eq48, "{} vs {eq48}", k[0][0]);
    }
}
