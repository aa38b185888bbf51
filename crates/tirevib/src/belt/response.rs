//! The coupled forced response for one (n, ω): Eqs (54)–(71), 24 conditions on 24 unknowns,
//! solved in condensed form.
//!
//! 1. The sidewalls (8 unknowns d^±, 4 rim conditions, 4 displacement-continuity conditions)
//!    are condensed exactly into the 2×2 junction stiffness K(ω) ([`super::sidewall`]).
//! 2. The load jump (Eq 57, 8 conditions) is satisfied by a particular solution, the
//!    strip's free-field Green's function
//!    `ĝ_p(l) = Σ_{Re s_j<0} q_j φ_j e^{s_j (l − l_d)}` for l > l_d and
//!    `ĝ_p(l) = −Σ_{Re s_j≥0} q_j φ_j e^{s_j (l − l_d)}` for l < l_d, with Φ q = Δĝ,
//!    which decays away from the load.
//! 3. The homogeneous part `ĝ_h(l) = Σ_j h_j φ_j e^{s_j (l − l_j)}`, l_j = +b/2 for Re s_j ≥ 0
//!    and −b/2 otherwise (every exponential has modulus ≤ 1 on the belt), takes the eight
//!    edge conditions ([`super::junction`]): an 8×8 system.
//!
//! This is algebraically the paper's 24×24 system (c^± = h + (particular), d^± eliminated),
//! but never forms an exponential larger than one, so it stays accurate at any n and ω.
//!
//! **Near-zero exponents.** A pair ±s with |s| b below [`REGULAR_PAIR`] (n = 0 as ω → 0,
//! where the axial and circumferential strip modes become rigid translations, or a wave at
//! its cut-on) makes e^{±sl} nearly equal and the 8×8 systems singular. Such a pair is
//! replaced by the regular combinations `C(ξ) = cosh(sξ) E + s sinh(sξ) O` and
//! `S(ξ) = (sinh(sξ)/s) E + cosh(sξ) O` of its even and odd parts (φ(±s) = E ± sO), which
//! tend to E and ξE + O as s → 0; its homogeneous part is referenced to the belt centre and
//! its particular part is one-sided (l > l_d). So every f > 0 is solved.

#![allow(clippy::needless_range_loop)] // index-heavy small dense numerics

use super::junction::{edge_rows, load_jump, Component};
use super::model::BeltModel;
use super::modes::{modes, Modes};
use super::sidewall::{junction_stiffness, sidewall_stiffness, M2};
use super::BeltError;
use crate::numerics::small::{self, Mat};
use crate::numerics::C64;

/// What depends on the frequency only: ω and the sidewall junction stiffness.
#[derive(Debug, Clone, Copy)]
pub struct FrequencyContext {
    /// Angular frequency ω \[rad/s\].
    pub omega: f64,
    /// The sidewall junction stiffness K = T K_s T in belt axes at ω (Eqs 60–64).
    pub k: M2,
}

impl FrequencyContext {
    /// Condense the sidewalls at angular frequency `omega` \[rad/s\].
    pub fn new(model: &BeltModel, omega: f64) -> Result<Self, BeltError> {
        let k_s = sidewall_stiffness(&model.sidewall, omega).map_err(|source| BeltError::Solve {
            n: 0,
            f_hz: omega / std::f64::consts::TAU,
            source,
        })?;
        Ok(Self {
            omega,
            k: junction_stiffness(&model.sidewall, &k_s),
        })
    }
}

/// Below this |s| b a pair of exponents ±s is represented by its regular combinations
/// (module docs). Far below where the exponential form loses accuracy (|s| b ≈ 1e-4 costs it
/// ≈ 1e-11 relative) and far above where it fails (≈ 1e-6).
pub const REGULAR_PAIR: f64 = 1e-4;

/// The solved response to a unit point force: evaluates ĝ(n, l, ω) anywhere on the belt.
#[derive(Debug, Clone, Copy)]
pub struct Solution {
    modes: Modes,
    /// Pairs k (modes k and k + 4) in the regular form.
    regular: [bool; 4],
    q: [C64; 8],
    h: [C64; 8],
    l_d: f64,
    half: f64,
}

/// sinh(z)/z, by its series near 0.
fn sinhc(z: C64) -> C64 {
    if z.norm() < 1e-3 {
        let z2 = z * z;
        1.0 + z2 / 6.0 * (1.0 + z2 / 20.0)
    } else {
        z.sinh() / z
    }
}

impl Solution {
    /// The regular pair k at ξ: (C(ξ), S(ξ)) of the module docs.
    fn regular_basis(&self, k: usize, xi: f64) -> ([C64; 8], [C64; 8]) {
        let s = self.modes.s[k];
        let (p, m) = (&self.modes.phi[k], &self.modes.phi[k + 4]);
        let z = s * xi;
        let (ch, sh) = (z.cosh(), sinhc(z) * xi);
        let x = s * s;
        let mut c = [C64::new(0.0, 0.0); 8];
        let mut d = [C64::new(0.0, 0.0); 8];
        for i in 0..8 {
            // φ(±s) = E ± s O: E and s O are the even and odd parts, each exact.
            let e = 0.5 * (p[i] + m[i]);
            let so = 0.5 * (p[i] - m[i]);
            let o = if s.norm() > 0.0 { so / s } else { C64::new(0.0, 0.0) };
            c[i] = ch * e + x * sh * o;
            d[i] = sh * e + ch * o;
        }
        (c, d)
    }

    /// Column j of the jump matrix (the state each unknown q_j adds at l = l_d).
    fn jump_column(&self, j: usize) -> [C64; 8] {
        if self.regular[j % 4] {
            let (c, d) = self.regular_basis(j % 4, 0.0);
            if j < 4 {
                c
            } else {
                d
            }
        } else {
            self.modes.phi[j]
        }
    }

    fn particular(&self, l: f64) -> [C64; 8] {
        self.particular_on(l, l >= self.l_d)
    }

    /// The particular part at l on the side `above` (l > l_d) or below the load; at the left
    /// edge it is always taken below, so that a load at l_d = −b/2 acts on the belt (as at the
    /// right edge, where it is taken above).
    fn particular_on(&self, l: f64, above: bool) -> [C64; 8] {
        let mut g = [C64::new(0.0, 0.0); 8];
        for j in 0..8 {
            if self.regular[j % 4] {
                continue;
            }
            let growing = self.modes.s[j].re >= 0.0;
            if above == growing {
                continue;
            }
            let sign = if above { 1.0 } else { -1.0 };
            let c = self.q[j] * (self.modes.s[j] * (l - self.l_d)).exp() * sign;
            for (gi, pi) in g.iter_mut().zip(self.modes.phi[j].iter()) {
                *gi += c * pi;
            }
        }
        if above {
            for k in (0..4).filter(|&k| self.regular[k]) {
                let (c, d) = self.regular_basis(k, l - self.l_d);
                for i in 0..8 {
                    g[i] += self.q[k] * c[i] + self.q[k + 4] * d[i];
                }
            }
        }
        g
    }

    /// The factor e^{s_j (l − l_j)} of an exponential homogeneous mode (|·| ≤ 1 on the belt).
    fn homogeneous_factor(&self, j: usize, l: f64) -> C64 {
        let s = self.modes.s[j];
        let l_ref = if s.re >= 0.0 { self.half } else { -self.half };
        (s * (l - l_ref)).exp()
    }

    /// The state ĝ = (û, û′, v̂, v̂′, ŵ, ŵ′, ŵ″, ŵ‴) at position l (m from the belt centre).
    /// At l = l_d the displacements are continuous; derivatives are taken from l > l_d.
    pub fn state(&self, l: f64) -> [C64; 8] {
        let mut g = self.particular(l);
        for j in 0..8 {
            if self.regular[j % 4] {
                continue;
            }
            let c = self.h[j] * self.homogeneous_factor(j, l);
            for (gi, pi) in g.iter_mut().zip(self.modes.phi[j].iter()) {
                *gi += c * pi;
            }
        }
        for k in (0..4).filter(|&k| self.regular[k]) {
            let (c, d) = self.regular_basis(k, l);
            for i in 0..8 {
                g[i] += self.h[k] * c[i] + self.h[k + 4] * d[i];
            }
        }
        g
    }

    /// One displacement component at l: the receptance ĝ (m/N, transform of Eq 25).
    pub fn displacement(&self, dir: Component, l: f64) -> C64 {
        self.state(l)[dir.index()]
    }
}

/// Check that a position lies on the belt.
pub fn check_position(model: &BeltModel, what: &'static str, l: f64) -> Result<(), BeltError> {
    let half = 0.5 * model.belt.width;
    if !(l.is_finite() && l.abs() <= half * (1.0 + 1e-12)) {
        return Err(BeltError::Position {
            what,
            value: l,
            half_width: half,
        });
    }
    Ok(())
}

/// Solve for wave number `n` at the frequency of `ctx`, for a unit point force in direction
/// `force` at l = `l_d` (θ = 0).
pub fn solve(
    model: &BeltModel,
    ctx: &FrequencyContext,
    n: i64,
    force: Component,
    l_d: f64,
) -> Result<Solution, BeltError> {
    check_position(model, "force position", l_d)?;
    let nf = n as f64;
    let err = |source| BeltError::Solve {
        n,
        f_hz: ctx.omega / std::f64::consts::TAU,
        source,
    };
    let c = model.coefficients(nf, ctx.omega);
    let md = modes(&c).map_err(err)?;
    let half = 0.5 * model.belt.width;
    let regular = std::array::from_fn(|k| md.s[k].norm() * model.belt.width < REGULAR_PAIR);
    let mut sol = Solution {
        modes: md,
        regular,
        q: [C64::new(0.0, 0.0); 8],
        h: [C64::new(0.0, 0.0); 8],
        l_d,
        half,
    };
    let mut phi_t: Mat<8> = [[C64::new(0.0, 0.0); 8]; 8];
    for j in 0..8 {
        let col = sol.jump_column(j);
        for i in 0..8 {
            phi_t[i][j] = col[i];
        }
    }
    sol.q = small::solve(phi_t, load_jump(&c, &model.belt, force)).map_err(err)?;
    let mut a: Mat<8> = [[C64::new(0.0, 0.0); 8]; 8];
    let mut rhs = [C64::new(0.0, 0.0); 8];
    for (e, eps) in [-1.0f64, 1.0].into_iter().enumerate() {
        let l = eps * half;
        let rows = edge_rows(&model.belt, &c, nf, &ctx.k, model.sidewall.k_theta, eps);
        let gp = sol.particular_on(l, eps > 0.0);
        let f: [C64; 8] = std::array::from_fn(|j| sol.homogeneous_factor(j, l));
        let reg: [([C64; 8], [C64; 8]); 4] = std::array::from_fn(|k| {
            if sol.regular[k] {
                sol.regular_basis(k, l)
            } else {
                Default::default()
            }
        });
        for (r, row) in rows.iter().enumerate() {
            let i = 4 * e + r;
            for j in 0..8 {
                a[i][j] = if sol.regular[j % 4] {
                    let col = if j < 4 { &reg[j].0 } else { &reg[j - 4].1 };
                    (0..8).map(|k| row[k] * col[k]).sum()
                } else {
                    let cphi: C64 = (0..8).map(|k| row[k] * md.phi[j][k]).sum();
                    cphi * f[j]
                };
            }
            rhs[i] = -(0..8).map(|k| row[k] * gp[k]).sum::<C64>();
        }
    }
    sol.h = small::solve(a, rhs).map_err(err)?;
    Ok(sol)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::belt::test_support::fig13;
    use crate::belt::transfer::transfer_state;
    use crate::belt::SidewallForm;
    use std::f64::consts::TAU;

    fn rel(a: C64, b: C64) -> f64 {
        (a - b).norm() / a.norm().max(b.norm())
    }

    #[test]
    fn modal_solution_matches_transfer_matrices() {
        let (b, mut s) = fig13();
        let mut worst = 0.0f64;
        for form in [SidewallForm::Paper, SidewallForm::Consistent] {
            s.form = form;
            for speed in [0.0, 50.0] {
                let m = BeltModel::new(&b, &s, speed).unwrap();
                for f in [20.0, 87.0, 250.0] {
                    let ctx = FrequencyContext::new(&m, TAU * f).unwrap();
                    for n in [0i64, 1, -2, 5, 12] {
                        for force in [Component::Radial, Component::Circumferential, Component::Axial] {
                            for (ld, lr) in [(0.0, 0.0), (0.06, -0.03), (-0.02, 0.09)] {
                                let sol = solve(&m, &ctx, n, force, ld).unwrap();
                                let g = sol.state(lr);
                                let t = transfer_state(&m, TAU * f, n, force, ld, lr).unwrap();
                                let scale = [0, 2, 4].iter().map(|&i| g[i].norm()).fold(0.0, f64::max);
                                for i in [0, 2, 4] {
                                    let e = (g[i] - t[i]).norm() / scale;
                                    worst = worst.max(e);
                                    assert!(
                                        e < 1e-8,
                                        "{form:?} Ω={speed} f={f} n={n} {force:?} ld={ld} lr={lr} i={i}: {} vs {}",
                                        g[i],
                                        t[i]
                                    );
                                }
                            }
                        }
                    }
                }
            }
        }
        eprintln!("worst relative difference modal vs transfer: {worst:e}");
    }

    /// Every f > 0 is solved: 1e-6 Hz to 2 Hz, where n = 0 has a pair of near-zero exponents
    /// (issue 17: the direct solve was singular below ≈ 0.34 Hz), agrees with the independent
    /// transfer-matrix formulation, for both sidewall forms, at rest and rotating.
    #[test]
    fn low_frequencies_match_transfer_matrices() {
        let (b, mut s) = fig13();
        let mut worst = 0.0f64;
        let mut regular_used = false;
        for form in [SidewallForm::Paper, SidewallForm::Consistent] {
            s.form = form;
            for speed in [0.0, 30.0] {
                let m = BeltModel::new(&b, &s, speed).unwrap();
                for f in [
                    1e-6, 1e-4, 1e-3, 0.01, 0.02, 0.05, 0.1, 0.2, 0.21, 0.3, 0.33, 0.5, 1.0, 2.0,
                ] {
                    let ctx = FrequencyContext::new(&m, TAU * f).unwrap();
                    for n in [0i64, 1, -1, 2, 5] {
                        for force in [Component::Radial, Component::Circumferential, Component::Axial] {
                            for (ld, lr) in [(0.0, 0.0), (0.03, -0.05), (-0.1005, 0.1005)] {
                                let sol = solve(&m, &ctx, n, force, ld)
                                    .unwrap_or_else(|e| panic!("{form:?} Ω={speed} f={f} n={n} {force:?}: {e}"));
                                regular_used |= sol.regular.iter().any(|&r| r);
                                let g = sol.state(lr);
                                let t = transfer_state(&m, TAU * f, n, force, ld, lr).unwrap();
                                let scale = [0, 2, 4].iter().map(|&i| t[i].norm()).fold(0.0, f64::max);
                                for i in [0, 2, 4] {
                                    let e = (g[i] - t[i]).norm() / scale;
                                    worst = worst.max(e);
                                    assert!(
                                        e < 1e-8,
                                        "{form:?} Ω={speed} f={f} n={n} {force:?} ld={ld} lr={lr} i={i}: {} vs {}",
                                        g[i],
                                        t[i]
                                    );
                                }
                            }
                        }
                    }
                }
            }
        }
        assert!(regular_used, "the regular pair form was never exercised");
        eprintln!("worst relative difference modal vs transfer below 2 Hz: {worst:e}");
    }

    #[test]
    fn consistent_form_is_reciprocal_paper_form_is_not() {
        let (b, mut s) = fig13();
        let (l1, l2) = (0.0, 0.06);
        let mut paper_worst = 0.0f64;
        for form in [SidewallForm::Consistent, SidewallForm::Paper] {
            s.form = form;
            let m = BeltModel::new(&b, &s, 0.0).unwrap();
            for f in [40.0, 87.0, 200.0, 450.0, 800.0] {
                let ctx = FrequencyContext::new(&m, TAU * f).unwrap();
                for n in [0i64, 1, 3, 8] {
                    let a = solve(&m, &ctx, n, Component::Radial, l1)
                        .unwrap()
                        .displacement(Component::Radial, l2);
                    let bb = solve(&m, &ctx, n, Component::Radial, l2)
                        .unwrap()
                        .displacement(Component::Radial, l1);
                    match form {
                        SidewallForm::Consistent => assert!(rel(a, bb) < 1e-8, "f={f} n={n}: {a} vs {bb}"),
                        SidewallForm::Paper => paper_worst = paper_worst.max(rel(a, bb)),
                    }
                    // Cross-direction reciprocity: radial response to an axial force equals the
                    // axial response to a radial force at mirrored n.
                    if form == SidewallForm::Consistent {
                        let ra = solve(&m, &ctx, n, Component::Axial, l1)
                            .unwrap()
                            .displacement(Component::Radial, l2);
                        let ar = solve(&m, &ctx, -n, Component::Radial, l2)
                            .unwrap()
                            .displacement(Component::Axial, l1);
                        assert!(rel(ra, ar) < 1e-8, "axial/radial f={f} n={n}: {ra} vs {ar}");
                    }
                }
            }
        }
        eprintln!("paper form: worst reciprocity defect {paper_worst:e}");
        assert!(
            paper_worst > 1e-3,
            "paper form unexpectedly reciprocal: {paper_worst:e}"
        );
    }

    #[test]
    fn symmetric_in_n_at_rest_and_mirror_with_rotation() {
        let (b, s) = fig13();
        let m0 = BeltModel::new(&b, &s, 0.0).unwrap();
        let mp = BeltModel::new(&b, &s, 60.0).unwrap();
        let mm = BeltModel::new(&b, &s, -60.0).unwrap();
        for f in [30.0, 150.0, 600.0] {
            let w = TAU * f;
            let (c0, cp, cm) = (
                FrequencyContext::new(&m0, w).unwrap(),
                FrequencyContext::new(&mp, w).unwrap(),
                FrequencyContext::new(&mm, w).unwrap(),
            );
            for n in [1i64, 4, 15] {
                for (fd, rd) in [
                    (Component::Radial, Component::Radial),
                    (Component::Radial, Component::Circumferential),
                    (Component::Circumferential, Component::Circumferential),
                ] {
                    let par = fd.parity() * rd.parity();
                    let a = solve(&m0, &c0, n, fd, 0.03).unwrap().displacement(rd, -0.05);
                    let bb = solve(&m0, &c0, -n, fd, 0.03).unwrap().displacement(rd, -0.05);
                    assert!(rel(a, bb * par) < 1e-10, "rest f={f} n={n}: {a} vs {bb}");
                    let a = solve(&mp, &cp, n, fd, 0.03).unwrap().displacement(rd, -0.05);
                    let bb = solve(&mm, &cm, -n, fd, 0.03).unwrap().displacement(rd, -0.05);
                    assert!(rel(a, bb * par) < 1e-10, "rotating f={f} n={n}: {a} vs {bb}");
                    let c = solve(&mp, &cp, -n, fd, 0.03).unwrap().displacement(rd, -0.05);
                    assert!(rel(a, c * par) > 1e-6, "rotation should split ±n at f={f} n={n}");
                }
            }
        }
    }
}
