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
//! 3. The homogeneous part `ĝ_h(l) = Σ_j h_j φ_j e^{s_j (l − l_j)}`, l_j = +b/2 for the
//!    modes j < 4 (Re s_j ≥ 0) and −b/2 for their mirrors (every exponential has modulus ≤ 1
//!    on the belt), takes the eight edge conditions ([`super::junction`]): an 8×8 system,
//!    solved as two 4×4 systems (below).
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
//!
//! **Even and odd parts.** The modes k and k + 4 (exponents ±s_k) share one null vector
//! ([`super::modes`]): their even components (û′, v̂, ŵ, ŵ″, [`EVEN`]) are equal and their odd
//! ones (û, v̂′, ŵ′, ŵ‴, [`ODD`]) opposite, φ(±s) = E ± sO. Every state is therefore written
//! pair by pair as e_k E_k + o_k D_k, with D_k = sO for an exponential pair and O for a
//! regular one: an exponential pair's amplitudes a, b (modes k, k + 4) give e = a + b,
//! o = a − b, a regular pair's C and S amplitudes give e = cosh·a + (sinh/s)·b,
//! o = s sinh·a + cosh·b. The jump Φ q = Δĝ splits into two 4×4 systems (even rows for the e,
//! odd rows for the o), of which a point load needs one (its jump is odd for a radial or
//! circumferential force, even for an axial one); each edge row acts on E_k and D_k through
//! its even and its odd entries (most of them zero). Exponentials are remembered by argument
//! (`ExpMemo`): mirrored exponents at mirrored positions give bit-identical arguments.
//!
//! **Mirror symmetry of the edges.** Both sidewalls are the same, and the belt equations are
//! invariant under l → −l with the odd components negated (P = diag(±1), −1 at [`ODD`]): the
//! edge rows at −b/2 are those at +b/2 applied to P ĝ, up to the sign of each row
//! ([`super::junction::edge_rows`]: axial force and moment rows keep their sign, the radial
//! and the circumferential force rows change it). P maps mode k, e^{s_k (l − b/2)}, onto mode
//! k + 4, e^{−s_k (l + b/2)}, and a regular pair's C onto C and S onto −S. So with R the
//! rows at +b/2, X_k = R φ_k and Y_k = R φ_{k+4} e^{−s_k b}, the right edge reads
//! Σ h_k X_k + h_{k+4} Y_k = −R ĝ_p(b/2) and the mirrored left edge
//! Σ h_k Y_k + h_{k+4} X_k = −R P ĝ_p(−b/2): their sum and difference are two 4×4 systems,
//! for h_k + h_{k+4} (columns X_k + Y_k) and h_k − h_{k+4} (columns X_k − Y_k); a regular
//! pair gives the columns R C(b/2) for 2h_k and R S(b/2) for 2h_{k+4}. This is exact (no
//! approximation), and it needs the edge rows of one edge only.

#![allow(clippy::needless_range_loop)] // index-heavy small dense numerics

use super::junction::{edge_rows, load_jump, Component};
use super::model::BeltModel;
use super::modes::modes;
use super::sidewall::{junction_stiffness, sidewall_stiffness, M2};
use super::BeltError;
use crate::numerics::small::{self, Mat};
use crate::numerics::{NumericsError, C64, ZERO};

const ONE: C64 = C64::new(1.0, 0.0);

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

/// The components of ĝ = (û, û′, v̂, v̂′, ŵ, ŵ′, ŵ″, ŵ‴) that are equal for the modes ±s of a
/// pair (rows 1, 2, 4, 6 of Eq 27) …
pub const EVEN: [usize; 4] = [1, 2, 4, 6];
/// … and those that are opposite.
pub const ODD: [usize; 4] = [0, 3, 5, 7];

/// Complex exponentials of the two modes of one pair, remembered by their argument. The ±
/// exponents of a pair (s_{k+4} = −s_k) at mirrored positions give bit-identical arguments —
/// the particular parts at the two edges for a load at l = 0, and the homogeneous part at a
/// response at l = 0 with them — so a solve evaluates about half of the exponentials it
/// uses, and every value is exactly the one `exp` returns. One memo per pair keeps each
/// search to the few arguments of that pair.
#[derive(Debug, Clone, Copy)]
struct ExpMemo {
    len: usize,
    arg: [C64; EXP_MEMO],
    val: [C64; EXP_MEMO],
}

/// Distinct arguments of one pair in one solve: two particular factors at the edges, the
/// homogeneous factor at the far edge, and those of one evaluation point.
const EXP_MEMO: usize = 6;

impl ExpMemo {
    fn new() -> Self {
        Self {
            len: 0,
            arg: [ZERO; EXP_MEMO],
            val: [ZERO; EXP_MEMO],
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

/// How the amplitudes (a, b) of the two members of pair k (modes k and k + 4, or the C and S
/// combinations of a regular pair) enter the state at one position: as e E_k + o D_k with
/// e = even·(a, b) and o = odd·(a, b) (module docs).
#[derive(Debug, Clone, Copy, Default)]
struct Pair {
    even: [C64; 2],
    odd: [C64; 2],
}

impl Pair {
    /// Two exponential modes with factors `p` (exponent +s) and `m` (−s): φ(±s) = E ± D.
    fn exponential(p: C64, m: C64) -> Self {
        Self {
            even: [p, m],
            odd: [p, -m],
        }
    }

    /// (e, o) for the amplitudes (a, b).
    fn weights(&self, a: C64, b: C64) -> (C64, C64) {
        (self.even[0] * a + self.even[1] * b, self.odd[0] * a + self.odd[1] * b)
    }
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

/// The solved response to a unit point force: evaluates ĝ(n, l, ω) anywhere on the belt.
#[derive(Debug, Clone, Copy)]
pub struct Solution {
    /// Exponents s_j (s_{k+4} = −s_k).
    s: [C64; 8],
    /// Pairs k (modes k and k + 4) in the regular form.
    regular: [bool; 4],
    /// E_k at the [`EVEN`] components.
    even: [[C64; 4]; 4],
    /// D_k at the [`ODD`] components: sO of an exponential pair, O of a regular one.
    odd: [[C64; 4]; 4],
    q: [C64; 8],
    h: [C64; 8],
    l_d: f64,
    half: f64,
    /// The exponentials of the solve, pair by pair.
    memo: [ExpMemo; 4],
    /// Pivot ratio of the edge system (see [`Solution::pivot_ratio`]).
    pivots: f64,
}

impl Solution {
    /// Pivot ratio of the coupled 8×8 edge system of this solve: the smaller of the ratios
    /// min|u_kk| / max|u_kk| of the row-equilibrated LUs of its symmetric and antisymmetric
    /// 4×4 parts (module docs; `numerics::small::solve_multi_pivots`), an estimate of its
    /// inverse condition number, compared with
    /// [`pivot_ratio_limit`](crate::numerics::diagnostics::pivot_ratio_limit)`(8)`.
    pub fn pivot_ratio(&self) -> f64 {
        self.pivots
    }

    /// The regular pair k at ξ: the C and S combinations of the module docs.
    fn regular_pair(&self, k: usize, xi: f64) -> Pair {
        let s = self.s[k];
        let z = s * xi;
        let (ch, sh) = (z.cosh(), sinhc(z) * xi);
        Pair {
            even: [ch, sh],
            odd: [s * s * sh, ch],
        }
    }

    /// The particular part at l on the side `above` (l > l_d) or below the load, pair by
    /// pair (the amplitudes are q); at the left edge it is always taken below, so that a load
    /// at l_d = −b/2 acts on the belt (as at the right edge, where it is taken above).
    fn particular_pairs(&self, l: f64, above: bool, exp: &mut impl FnMut(usize, C64) -> C64) -> [Pair; 4] {
        std::array::from_fn(|k| {
            if self.regular[k] {
                if above {
                    self.regular_pair(k, l - self.l_d)
                } else {
                    Pair::default()
                }
            } else {
                let p = self.particular_factor(k, l, above, exp);
                Pair::exponential(p, self.particular_factor(k + 4, l, above, exp))
            }
        })
    }

    /// The factor ±e^{s_j (l − l_d)} of an exponential mode in the particular part at l on the
    /// side `above` (zero for a mode that does not appear on that side).
    fn particular_factor(&self, j: usize, l: f64, above: bool, exp: &mut impl FnMut(usize, C64) -> C64) -> C64 {
        let growing = self.s[j].re >= 0.0;
        if above == growing {
            ZERO
        } else if above {
            exp(j % 4, self.s[j] * (l - self.l_d))
        } else {
            -exp(j % 4, self.s[j] * (l - self.l_d))
        }
    }

    /// The factor e^{s_j (l − l_j)} of an exponential homogeneous mode (|·| ≤ 1 on the belt):
    /// l_j = +b/2 for the modes j < 4 (Re s_j ≥ 0), −b/2 for their mirrors.
    fn homogeneous_factor(&self, j: usize, l: f64, exp: &mut impl FnMut(usize, C64) -> C64) -> C64 {
        let l_ref = if j < 4 { self.half } else { -self.half };
        exp(j % 4, self.s[j] * (l - l_ref))
    }

    /// The homogeneous part at l, pair by pair (the amplitudes are h).
    fn homogeneous_pairs(&self, l: f64, exp: &mut impl FnMut(usize, C64) -> C64) -> [Pair; 4] {
        std::array::from_fn(|k| {
            if self.regular[k] {
                self.regular_pair(k, l)
            } else {
                let p = self.homogeneous_factor(k, l, exp);
                Pair::exponential(p, self.homogeneous_factor(k + 4, l, exp))
            }
        })
    }

    /// The state at l as (e_k, o_k) of every pair (module docs).
    fn weights(&self, l: f64) -> [(C64, C64); 4] {
        let mut exp = |k: usize, z: C64| self.memo[k].get(z);
        let p = self.particular_pairs(l, l >= self.l_d, &mut exp);
        let hp = self.homogeneous_pairs(l, &mut exp);
        std::array::from_fn(|k| {
            let (pe, po) = p[k].weights(self.q[k], self.q[k + 4]);
            let (he, ho) = hp[k].weights(self.h[k], self.h[k + 4]);
            (pe + he, po + ho)
        })
    }

    /// Component i of the state with pair weights `w`.
    fn component(&self, w: &[(C64, C64); 4], i: usize) -> C64 {
        match (EVEN.iter().position(|&e| e == i), ODD.iter().position(|&o| o == i)) {
            (Some(m), _) => (0..4).map(|k| w[k].0 * self.even[k][m]).sum(),
            (None, Some(m)) => (0..4).map(|k| w[k].1 * self.odd[k][m]).sum(),
            (None, None) => unreachable!("state component {i}"),
        }
    }

    /// The state ĝ = (û, û′, v̂, v̂′, ŵ, ŵ′, ŵ″, ŵ‴) at position l (m from the belt centre).
    /// At l = l_d the displacements are continuous; derivatives are taken from l > l_d.
    pub fn state(&self, l: f64) -> [C64; 8] {
        let w = self.weights(l);
        std::array::from_fn(|i| self.component(&w, i))
    }

    /// One displacement component at l: the receptance ĝ (m/N, transform of Eq 25).
    pub fn displacement(&self, dir: Component, l: f64) -> C64 {
        self.component(&self.weights(l), dir.index())
    }
}

/// The amplitudes q of the particular solution from its jump Δĝ at the load: the even rows
/// give the e_k and the odd rows the o_k of the jump (module docs), two 4×4 systems of which a
/// point load needs one. An exponential pair's jump is q_k φ_k + q_{k+4} φ_{k+4} (e = q_k +
/// q_{k+4}, o = q_k − q_{k+4}), a regular pair's q_k C(0) + q_{k+4} S(0) = q_k E + q_{k+4} O.
fn particular_amplitudes(sol: &Solution, d: &[C64; 8]) -> Result<[C64; 8], NumericsError> {
    let half = |rows: [usize; 4], basis: &[[C64; 4]; 4]| -> Result<[C64; 4], NumericsError> {
        let rhs: [C64; 4] = rows.map(|i| d[i]);
        if rhs.iter().all(|z| *z == ZERO) {
            return Ok([ZERO; 4]);
        }
        let a: Mat<4> = std::array::from_fn(|r| std::array::from_fn(|k| basis[k][r]));
        small::solve(a, rhs)
    };
    let (e, o) = (half(EVEN, &sol.even)?, half(ODD, &sol.odd)?);
    let mut q = [ZERO; 8];
    for k in 0..4 {
        if sol.regular[k] {
            (q[k], q[k + 4]) = (e[k], o[k]);
        } else {
            (q[k], q[k + 4]) = (0.5 * (e[k] + o[k]), 0.5 * (e[k] - o[k]));
        }
    }
    Ok(q)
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
    let regular: [bool; 4] = std::array::from_fn(|k| md.s[k].norm() * model.belt.width < REGULAR_PAIR);
    let mut sol = Solution {
        s: md.s,
        regular,
        // φ_k = E + D at the even and the odd components (φ_{k+4} = E − D).
        even: std::array::from_fn(|k| EVEN.map(|i| md.phi[k][i])),
        odd: std::array::from_fn(|k| {
            let s = md.s[k];
            ODD.map(|i| {
                let so = md.phi[k][i];
                match (regular[k], s == ZERO) {
                    (false, _) => so,
                    (true, false) => so / s,
                    (true, true) => ZERO,
                }
            })
        }),
        q: [ZERO; 8],
        h: [ZERO; 8],
        l_d,
        half,
        memo: [ExpMemo::new(); 4],
        pivots: 1.0,
    };
    sol.q = particular_amplitudes(&sol, &load_jump(&c, &model.belt, force)).map_err(err)?;
    let mut memo = [ExpMemo::new(); 4];
    // The edge rows at l = +b/2; those at −b/2 are their mirror (module docs), so the state
    // there enters with its odd parts negated.
    let rows = edge_rows(&model.belt, &c, nf, &ctx.k, model.sidewall.k_theta, 1.0);
    let above = sol.particular_pairs(half, true, &mut |k, z| memo[k].exp(z));
    let below = sol.particular_pairs(-half, false, &mut |k, z| memo[k].exp(z));
    let pa: [(C64, C64); 4] = std::array::from_fn(|k| above[k].weights(sol.q[k], sol.q[k + 4]));
    let pb: [(C64, C64); 4] = std::array::from_fn(|k| below[k].weights(sol.q[k], sol.q[k + 4]));
    // The homogeneous pairs at l = +b/2: mode k has the factor 1 there and mode k + 4 the
    // factor e^{−s_k b}; a regular pair is C(b/2), S(b/2).
    let hp: [Pair; 4] = std::array::from_fn(|k| {
        if sol.regular[k] {
            sol.regular_pair(k, half)
        } else {
            Pair::exponential(ONE, sol.homogeneous_factor(k + 4, half, &mut |j, z| memo[j].exp(z)))
        }
    });
    let mut sym: Mat<4> = [[ZERO; 4]; 4];
    let mut anti: Mat<4> = [[ZERO; 4]; 4];
    let (mut rhs_sym, mut rhs_anti) = ([ZERO; 4], [ZERO; 4]);
    for (r, row) in rows.iter().enumerate() {
        // The edge rows are sparse: a zero entry adds an exact zero to the sums, skip it.
        let nonzero = |idx: [usize; 4]| {
            let mut nz = [(0usize, ZERO); 4];
            let mut m = 0;
            for (p, &c) in idx.iter().enumerate() {
                if row[c] != ZERO {
                    nz[m] = (p, row[c]);
                    m += 1;
                }
            }
            (nz, m)
        };
        let ((ne, me), (no, mo)) = (nonzero(EVEN), nonzero(ODD));
        let (mut t_right, mut t_left) = (ZERO, ZERO);
        for k in 0..4 {
            // The row applied to E_k and to D_k.
            let re: C64 = ne[..me].iter().map(|&(p, v)| v * sol.even[k][p]).sum();
            let ro: C64 = no[..mo].iter().map(|&(p, v)| v * sol.odd[k][p]).sum();
            let first = hp[k].even[0] * re + hp[k].odd[0] * ro;
            let second = hp[k].even[1] * re + hp[k].odd[1] * ro;
            (sym[r][k], anti[r][k]) = if sol.regular[k] {
                (first, second)
            } else {
                (first + second, first - second)
            };
            t_right += pa[k].0 * re + pa[k].1 * ro;
            t_left += pb[k].0 * re - pb[k].1 * ro;
        }
        rhs_sym[r] = -(t_right + t_left);
        rhs_anti[r] = -(t_right - t_left);
    }
    let (u, pivots_sym) = small::solve_pivots(sym, rhs_sym).map_err(err)?;
    let (v, pivots_anti) = small::solve_pivots(anti, rhs_anti).map_err(err)?;
    for k in 0..4 {
        (sol.h[k], sol.h[k + 4]) = if sol.regular[k] {
            (0.5 * u[k], 0.5 * v[k])
        } else {
            (0.5 * (u[k] + v[k]), 0.5 * (u[k] - v[k]))
        };
    }
    sol.pivots = pivots_sym.min(pivots_anti);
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
