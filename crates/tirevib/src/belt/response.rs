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

#![allow(clippy::needless_range_loop)] // index-heavy small dense numerics

use super::junction::{edge_rows, load_jump, Component};
use super::model::BeltModel;
use super::modes::{modes, Modes};
use super::sidewall::{junction_stiffness, sidewall_stiffness, M2};
use super::BeltError;
use crate::numerics::small::{self, Mat};
use crate::numerics::{NumericsError, C64};

/// What depends on the frequency only: ω and the sidewall junction stiffness.
#[derive(Debug, Clone, Copy)]
pub struct FrequencyContext {
    pub omega: f64,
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

/// Complex exponentials of one solve, remembered by their argument. The ± pairs of exponents
/// (s_{k+4} = −s_k) at mirrored positions give bit-identical arguments — e^{s_k(−b)} at the
/// edge l = −b/2 is e^{s_{k+4} b} at l = +b/2, and with the load or the response at l = 0 the
/// particular and homogeneous parts share theirs — so a solve needs about a third of the
/// exponentials it evaluates, and every value is exactly the one `exp` returns.
#[derive(Debug, Clone, Copy)]
struct ExpMemo {
    len: usize,
    arg: [C64; EXP_MEMO],
    val: [C64; EXP_MEMO],
}

/// Distinct arguments of one solve: at most 8 (particular) + 16 (homogeneous) at the edges.
const EXP_MEMO: usize = 24;

impl ExpMemo {
    fn new() -> Self {
        let z = C64::new(0.0, 0.0);
        Self {
            len: 0,
            arg: [z; EXP_MEMO],
            val: [z; EXP_MEMO],
        }
    }

    fn find(&self, z: C64) -> Option<C64> {
        let (re, im) = (z.re.to_bits(), z.im.to_bits());
        (0..self.len)
            .find(|&i| self.arg[i].re.to_bits() == re && self.arg[i].im.to_bits() == im)
            .map(|i| self.val[i])
    }

    /// e^z, remembered.
    fn exp(&mut self, z: C64) -> C64 {
        if let Some(v) = self.find(z) {
            return v;
        }
        let v = z.exp();
        if self.len < EXP_MEMO {
            self.arg[self.len] = z;
            self.val[self.len] = v;
            self.len += 1;
        }
        v
    }

    /// e^z from the memo if it is there (a solved [`Solution`] no longer records).
    fn get(&self, z: C64) -> C64 {
        self.find(z).unwrap_or_else(|| z.exp())
    }
}

/// The solved response to a unit point force: evaluates ĝ(n, l, ω) anywhere on the belt.
#[derive(Debug, Clone, Copy)]
pub struct Solution {
    modes: Modes,
    q: [C64; 8],
    h: [C64; 8],
    l_d: f64,
    half: f64,
    memo: ExpMemo,
}

impl Solution {
    /// Coefficients c_j of the particular solution at l: ĝ_p(l) = Σ_j c_j φ_j (zero for the
    /// modes that do not appear on that side of the load).
    fn particular_coefficients(&self, l: f64, exp: &mut impl FnMut(C64) -> C64) -> [C64; 8] {
        let mut c = [C64::new(0.0, 0.0); 8];
        let above = l >= self.l_d;
        for j in 0..8 {
            let growing = self.modes.s[j].re >= 0.0;
            if above == growing {
                continue;
            }
            let sign = if above { 1.0 } else { -1.0 };
            c[j] = self.q[j] * exp(self.modes.s[j] * (l - self.l_d)) * sign;
        }
        c
    }

    fn particular_with(&self, l: f64, exp: &mut impl FnMut(C64) -> C64) -> [C64; 8] {
        let c = self.particular_coefficients(l, exp);
        let mut g = [C64::new(0.0, 0.0); 8];
        for j in 0..8 {
            if self.skipped(l, j) {
                continue;
            }
            for (gi, pi) in g.iter_mut().zip(self.modes.phi[j].iter()) {
                *gi += c[j] * pi;
            }
        }
        g
    }

    /// Mode j does not enter the particular solution at l.
    fn skipped(&self, l: f64, j: usize) -> bool {
        (l >= self.l_d) == (self.modes.s[j].re >= 0.0)
    }

    fn homogeneous_argument(&self, j: usize, l: f64) -> C64 {
        let s = self.modes.s[j];
        let l_ref = if s.re >= 0.0 { self.half } else { -self.half };
        s * (l - l_ref)
    }

    /// The state ĝ = (û, û′, v̂, v̂′, ŵ, ŵ′, ŵ″, ŵ‴) at position l (m from the belt centre).
    /// At l = l_d the displacements are continuous; derivatives are taken from l > l_d.
    pub fn state(&self, l: f64) -> [C64; 8] {
        let mut exp = |z: C64| self.memo.get(z);
        let mut g = self.particular_with(l, &mut exp);
        for j in 0..8 {
            let c = self.h[j] * exp(self.homogeneous_argument(j, l));
            for (gi, pi) in g.iter_mut().zip(self.modes.phi[j].iter()) {
                *gi += c * pi;
            }
        }
        g
    }

    /// One displacement component at l: the receptance ĝ (m/N, transform of Eq 25). The same
    /// sums as [`Self::state`], for one component only.
    pub fn displacement(&self, dir: Component, l: f64) -> C64 {
        let i = dir.index();
        let mut exp = |z: C64| self.memo.get(z);
        let c = self.particular_coefficients(l, &mut exp);
        let mut g = C64::new(0.0, 0.0);
        for j in 0..8 {
            if !self.skipped(l, j) {
                g += c[j] * self.modes.phi[j][i];
            }
        }
        for j in 0..8 {
            g += self.h[j] * exp(self.homogeneous_argument(j, l)) * self.modes.phi[j][i];
        }
        g
    }
}

/// The amplitudes q of Φ q = Δĝ (the particular solution's jump at the load).
///
/// The mirrored modes k and k + 4 (exponents ±s_k, one null vector, [`super::modes`]) have
/// equal even components (û′, v̂, ŵ, ŵ″: rows 1, 2, 4, 6 of Eq 27) and opposite odd ones (û,
/// v̂′, ŵ′, ŵ‴), so with α_k = q_k + q_{k+4} and β_k = q_k − q_{k+4} the 8×8 system splits into
/// E α = Δĝ_even and O β = Δĝ_odd, two 4×4 systems — of which a point load needs one: its jump
/// is odd for a radial or circumferential force and even for an axial one.
fn particular_amplitudes(md: &Modes, d: &[C64; 8]) -> Result<[C64; 8], NumericsError> {
    const EVEN: [usize; 4] = [1, 2, 4, 6];
    const ODD: [usize; 4] = [0, 3, 5, 7];
    let zero = C64::new(0.0, 0.0);
    let half = |rows: [usize; 4]| -> Result<[C64; 4], NumericsError> {
        let rhs: [C64; 4] = rows.map(|i| d[i]);
        if rhs.iter().all(|z| *z == zero) {
            return Ok([zero; 4]);
        }
        let a: Mat<4> = std::array::from_fn(|r| std::array::from_fn(|k| md.phi[k][rows[r]]));
        small::solve(a, rhs)
    };
    let (alpha, beta) = (half(EVEN)?, half(ODD)?);
    Ok(std::array::from_fn(|j| {
        if j < 4 {
            0.5 * (alpha[j] + beta[j])
        } else {
            0.5 * (alpha[j - 4] - beta[j - 4])
        }
    }))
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
    let q = particular_amplitudes(&md, &load_jump(&c, &model.belt, force)).map_err(err)?;
    let half = 0.5 * model.belt.width;
    let mut sol = Solution {
        modes: md,
        q,
        h: [C64::new(0.0, 0.0); 8],
        l_d,
        half,
        memo: ExpMemo::new(),
    };
    let mut memo = ExpMemo::new();
    let mut a: Mat<8> = [[C64::new(0.0, 0.0); 8]; 8];
    let mut rhs = [C64::new(0.0, 0.0); 8];
    let zero = C64::new(0.0, 0.0);
    for (e, eps) in [-1.0f64, 1.0].into_iter().enumerate() {
        let l = eps * half;
        let rows = edge_rows(&model.belt, &c, nf, &ctx.k, model.sidewall.k_theta, eps);
        let gp = sol.particular_with(l, &mut |z| memo.exp(z));
        let f: [C64; 8] = std::array::from_fn(|j| memo.exp(sol.homogeneous_argument(j, l)));
        for (r, row) in rows.iter().enumerate() {
            let i = 4 * e + r;
            // The edge rows are sparse: a zero entry adds an exact zero to the sums, skip it.
            let mut nz = [0usize; 8];
            let mut m = 0;
            for k in 0..8 {
                if row[k] != zero {
                    nz[m] = k;
                    m += 1;
                }
            }
            let nz = &nz[..m];
            for j in 0..8 {
                let mut cphi = zero;
                for &k in nz {
                    cphi += row[k] * md.phi[j][k];
                }
                a[i][j] = cphi * f[j];
            }
            let mut t = zero;
            for &k in nz {
                t += row[k] * gp[k];
            }
            rhs[i] = -t;
        }
    }
    sol.h = small::solve(a, rhs).map_err(err)?;
    sol.memo = memo;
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
