//! Mode shapes U(x), V(x), W(x) (Eqs 30–32, 35 in their general form), the full field
//! u, v, w(x, φ, t), energy shares, and the free-edge residuals of a shape.

use super::charfn::{boundary_matrix, column_from, edge_resultants, RootSet, Scaling};
use super::coeffs::{Coeffs, Freq};
use super::{Parity, ShellError, ShellParams};
use crate::numerics::{linalg, C64, ZERO};
use serde::Serialize;

/// Points used for normalisation and energy quadrature along the length (odd: the middle one is
/// ξ = 0).
const QUAD_POINTS: usize = 51;
/// Points along the length at which the force level of a mode is taken (see
/// [`ModeShape::edge_residual`]).
const FORCE_POINTS: usize = 11;

/// A mode shape: Σ_r C_r (U_r, V_r, W_r)(ξ) over the four root pairs of one parity.
#[derive(Debug, Clone)]
pub struct ModeShape {
    c: Coeffs,
    n: u32,
    parity: Parity,
    roots: RootSet,
    /// The per-root factors of the scaled hyperbolics (computed once, used at every ξ).
    scaling: [Scaling; 4],
    coef: [C64; 4],
    radius: f64,
    /// Energy shares, from the same quadrature samples as the normalisation.
    energy: EnergyShares,
    /// Signed co-rotating angular frequency ω \[rad/s\].
    pub omega_rad_s: f64,
    /// σ_min/σ_max of the boundary matrix (~1e-16 at an exact natural frequency).
    pub boundary_conditioning: f64,
    /// σ₃/σ₁ of the row-equilibrated boundary matrix: the second-smallest singular value. Of
    /// order one at a simple natural frequency; at the round-off level when two modes of one
    /// parity share the frequency (the shape is then not determined, see
    /// [`diagnostics::MIN_NULL_GAP`](crate::numerics::diagnostics::MIN_NULL_GAP)).
    pub null_space_gap: f64,
}

/// One sample of a mode shape (amplitudes of cos, sin, cos(nφ + ωt) in Eqs 12–14).
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct ShapePoint {
    /// Axial position x \[m\], edges at ±L/2.
    pub x_m: f64,
    /// Axial amplitude U(x) (of cos(nφ + ωt)).
    pub u: f64,
    /// Tangential amplitude V(x) (of sin(nφ + ωt)).
    pub v: f64,
    /// Radial amplitude W(x) (of cos(nφ + ωt)).
    pub w: f64,
}

/// One point of the full field u, v, w(x, φ, t).
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct FieldPoint {
    /// Axial position x \[m\], edges at ±L/2.
    pub x_m: f64,
    /// Angle φ \[rad\] in the co-rotating frame (fixed to the shell).
    pub phi_rad: f64,
    /// Angle in the space-fixed frame, φ + Ωt \[rad\].
    pub phi_fixed_rad: f64,
    /// Time t \[s\].
    pub t_s: f64,
    /// Axial displacement u = U(x) cos(nφ + ωt), the shape's normalisation.
    pub u: f64,
    /// Tangential displacement v = V(x) sin(nφ + ωt).
    pub v: f64,
    /// Radial displacement w = W(x) cos(nφ + ωt).
    pub w: f64,
}

/// Strain/kinetic energy ratio (units of ω_c²) below which a shape has no strain energy (the
/// strain energy is round-off): rigid motions and the n = 0 torsion V = const held only by the
/// foundation.
pub(crate) const STRAIN_FREE: f64 = 1e-9;

/// Energy shares of a shape (time and circumference averaged, per unit ρh).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnergyShares {
    /// Kinetic shares of u, v, w (sum 1).
    pub kinetic: [f64; 3],
    /// Bending strain energy / (bending + membrane) (Love strain measures); 0 for a shape
    /// without strain energy (strain/kinetic below 1e-9 ω_c²), whose share would be a ratio
    /// of round-off.
    pub bending: f64,
    /// (membrane + bending strain energy)/kinetic energy, in units of ω_c²: ~0 for rigid motion.
    pub strain_per_kinetic: f64,
}

impl ModeShape {
    /// The shape of the mode of wave number `n` and `parity` at the signed co-rotating angular
    /// frequency `omega_rad_s` (a natural frequency found by [`super::spectrum`]).
    pub fn new(
        p: &ShellParams,
        n: u32,
        parity: Parity,
        speed_rad_s: f64,
        omega_rad_s: f64,
    ) -> Result<Self, ShellError> {
        p.validate()?;
        let c = Coeffs::new(p, speed_rad_s);
        let roots = Self::roots_at(&c, n, omega_rad_s, None)?;
        Self::from_roots(p.radius, c, n, parity, omega_rad_s, roots)
    }

    /// The root set the shape at ω = `omega_rad_s` is built from: at ω itself, except that a
    /// rigid mode at ω = 0 is evaluated just above 0, where the root set is regular; with
    /// `guess` (the roots of a nearby frequency) as Newton's starting point
    /// ([`RootSet::with_guess`]).
    pub(crate) fn roots_at(
        c: &Coeffs,
        n: u32,
        omega_rad_s: f64,
        guess: Option<&[C64; 4]>,
    ) -> Result<RootSet, ShellError> {
        let wbar = omega_rad_s / c.omega_c;
        let wbar = if wbar.abs() < 1e-6 {
            1e-6_f64.copysign(wbar)
        } else {
            wbar
        };
        RootSet::with_guess(c, n, Freq::real(c, wbar), guess)
    }

    /// [`ModeShape::new`] from the groups `c` of the shell (radius `radius` \[m\]) at its
    /// speed and the root set [`ModeShape::roots_at`] gives (a caller that needs the root set
    /// too computes it once).
    pub(crate) fn from_roots(
        radius: f64,
        c: Coeffs,
        n: u32,
        parity: Parity,
        omega_rad_s: f64,
        roots: RootSet,
    ) -> Result<Self, ShellError> {
        let b = boundary_matrix(&c, n, parity, &roots);
        // Equilibrate the rows (the conditions have very different magnitudes, W‴ ~ α³ W)
        // so that the null vector satisfies each condition to relative precision.
        // A row that vanishes identically (a decoupled condition) is left at the global scale
        // so that its round-off is not amplified.
        let row_abs = b.map(|r| r.iter().map(|z| z.norm()).fold(0.0, f64::max));
        let floor = 1e-6 * row_abs.iter().copied().fold(0.0, f64::max);
        let row_max = row_abs.map(|m| if m.max(floor) > 0.0 { 1.0 / m.max(floor) } else { 1.0 });
        let m: [[C64; 4]; 4] = std::array::from_fn(|i| b[i].map(|z| z * row_max[i]));
        let (v, cond, gap) = linalg::null_vector_with_gap4(&m)?;
        let scaling = roots.alpha.map(|a| Scaling::new(a, c.half_len));
        // The states of the null vector's combination at the quadrature points ξ ≥ 0 serve the
        // normalisation and the energy shares (those at −ξ are the same up to signs,
        // [`mirror_signs`]; the shares are ratios, so the scale of the combination drops out).
        let hyperbolics: [_; 4] =
            std::array::from_fn(|r| half_grid_hyperbolics(roots.alpha[r], &scaling[r], c.half_len));
        let raw: [C64; 4] = std::array::from_fn(|j| v[j]);
        let states: [[C64; 8]; HALF + 1] = std::array::from_fn(|j| {
            let cols: [[C64; 8]; 4] =
                std::array::from_fn(|r| column_from(hyperbolics[r][j], roots.alpha[r], &roots.vec[r], parity));
            combine(&raw, &cols)
        });
        let coef = normalised(raw, &states, mirror_signs(parity));
        Ok(ModeShape {
            c,
            n,
            parity,
            roots,
            scaling,
            coef,
            radius,
            energy: energy_shares(&c, n, &states),
            omega_rad_s,
            boundary_conditioning: cond,
            null_space_gap: gap,
        })
    }

    fn grid(&self, npts: usize) -> impl Iterator<Item = f64> {
        grid(self.c.half_len, npts)
    }

    /// The four root-pair columns (U, U′, V, V′, W, W′, W″, W‴) at ξ, before the
    /// coefficients C_r.
    fn columns(&self, xi: f64) -> [[C64; 8]; 4] {
        columns(&self.roots, &self.scaling, self.parity, xi)
    }

    /// State (U, U′, V, V′, W, W′, W″, W‴) at ξ = x/a (′ = a d/dx), complex.
    pub fn state(&self, xi: f64) -> [C64; 8] {
        combine(&self.coef, &self.columns(xi))
    }

    /// U, V, W at x \[m\] (real parts after normalisation).
    pub fn at(&self, x_m: f64) -> ShapePoint {
        let st = self.state(x_m / self.radius);
        ShapePoint {
            x_m,
            u: st[0].re,
            v: st[2].re,
            w: st[4].re,
        }
    }

    /// `npts` equally spaced samples from −L/2 to L/2. The shape is evaluated at the points
    /// x ≥ 0 of the grid; each point x < 0 takes the values of its mirror image, U with the
    /// opposite sign for a symmetric mode, V and W for an antisymmetric one.
    pub fn sample(&self, npts: usize) -> Vec<ShapePoint> {
        let xs: Vec<f64> = self.grid(npts.max(2)).map(|xi| xi * self.radius).collect();
        let below = xs.len() / 2;
        let upper: Vec<[C64; 8]> = xs[below..].iter().map(|&x| self.state(x / self.radius)).collect();
        let signs = mirror_signs(self.parity);
        let point = |x_m: f64, st: &[C64; 8], sign: [f64; 8]| ShapePoint {
            x_m,
            u: st[0].re * sign[0],
            v: st[2].re * sign[2],
            w: st[4].re * sign[4],
        };
        let last = xs.len() - 1;
        xs.iter()
            .enumerate()
            .map(|(k, &x)| match k.checked_sub(below) {
                Some(j) => point(x, &upper[j], [1.0; 8]),
                None => point(x, &upper[last - k - below], signs),
            })
            .collect()
    }

    /// The field u, v, w(x, φ, t) = (U cos, V sin, W cos)(nφ + ωt) on a grid of `nx` axial
    /// positions × `nphi` angles (co-rotating φ from 0 to 2π) at time t.
    pub fn field(&self, nx: usize, nphi: usize, t_s: f64, speed_rad_s: f64) -> Vec<FieldPoint> {
        let nphi = nphi.max(2);
        let shape = self.sample(nx);
        let mut out = Vec::with_capacity(shape.len() * nphi);
        for s in &shape {
            for k in 0..nphi {
                let phi = 2.0 * std::f64::consts::PI * k as f64 / (nphi - 1) as f64;
                let arg = self.n as f64 * phi + self.omega_rad_s * t_s;
                let (sn, cs) = arg.sin_cos();
                out.push(FieldPoint {
                    x_m: s.x_m,
                    phi_rad: phi,
                    phi_fixed_rad: phi + speed_rad_s * t_s,
                    t_s,
                    u: s.u * cs,
                    v: s.v * sn,
                    w: s.w * cs,
                });
            }
        }
        out
    }

    /// Largest relative residual of the four free-edge conditions at x = ±L/2.
    ///
    /// Each residual |R_k| is divided by the size of what cancels in it: the larger of the sum
    /// of the magnitudes of its terms and the sum of the magnitudes of the four root-pair
    /// contributions C_r R_k(column r). The root-pair sum matters where a condition has a
    /// single term: at n = 0 the shear condition is W‴ = 0, whose term measure is |W‴| itself,
    /// while the pairs it cancels between are of size |α|³|W|.
    ///
    /// A condition can be small for the mode as a whole (the shear force of a torsion mode, or
    /// T_xφ of a torsion-free n = 0 mode, which vanishes identically), and at a free edge every
    /// resultant is small. Its size is therefore at least 1e-3 of the force level of the mode:
    /// the largest term of any of the four resultants anywhere along the length, compared in
    /// physical units — the nondimensional rows N_x, M_x, V_xz, T_xφ are forces per length in
    /// units of K/a times 1, β, β and (1 − μ)/2 (M_x taken per radius) — and at least the
    /// membrane force K|u|/a of the displacement amplitude, for modes whose resultants all
    /// vanish.
    pub fn edge_residual(&self) -> f64 {
        let l = self.c.half_len;
        let weight = [1.0, self.c.beta, self.c.beta, 0.5 * (1.0 - self.c.mu)];
        let abs_c = Coeffs {
            mu: self.c.mu.abs(),
            e3: self.c.e3.abs(),
            e4: self.c.e4.abs(),
            e1: self.c.e1.abs(),
            ..self.c
        };
        // The force level of the mode: the largest weighted term of the four resultants along
        // the length (they all vanish at a free edge). Where every resultant vanishes
        // identically (the α = 0 torsion mode V = const at n = 0), the membrane force K|u|/a of
        // the displacement amplitude sets the scale.
        // The term magnitudes are the same at ±ξ (the components are even or odd in ξ), so the
        // points ξ ≥ 0 of the grid serve.
        let mut largest_force = 0.0f64;
        for xi in self.grid(FORCE_POINTS).skip(FORCE_POINTS / 2) {
            let st = self.state(xi);
            let terms = term_magnitudes(&abs_c, self.n, &st.map(|z| C64::new(z.norm(), 0.0)));
            let amplitude = [st[0], st[2], st[4]].iter().map(|z| z.norm()).fold(0.0, f64::max);
            largest_force = (0..4)
                .map(|k| weight[k] * terms[k])
                .fold(largest_force.max(amplitude), f64::max);
        }
        // The edge ξ = ℓ serves for both: at −ℓ every resultant and every root-pair term is the
        // same up to its sign (each resultant combines components of one parity in ξ, and the
        // columns at −ℓ are those at ℓ up to the signs of [`mirror_signs`], exactly).
        let cols = self.columns(l);
        let st = combine(&self.coef, &cols);
        let r = edge_resultants(&self.c, self.n, &st);
        let mut pairs = [0.0f64; 4];
        for (col, &ck) in cols.iter().zip(&self.coef) {
            let col = col.map(|z| z * ck);
            for (acc, z) in pairs.iter_mut().zip(edge_resultants(&self.c, self.n, &col)) {
                *acc += z.norm();
            }
        }
        let terms = term_magnitudes(&abs_c, self.n, &st.map(|z| C64::new(z.norm(), 0.0)));
        let mut worst = 0.0f64;
        for k in 0..4 {
            let s = terms[k].max(pairs[k]).max(1e-3 * largest_force / weight[k]);
            if s > 0.0 {
                worst = worst.max(r[k].norm() / s);
            }
        }
        worst
    }

    /// Kinetic and strain energy shares by quadrature over the length.
    pub fn energy_shares(&self) -> EnergyShares {
        self.energy
    }
}

/// `npts` equally spaced ξ from −ℓ to ℓ.
fn grid(l: f64, npts: usize) -> impl Iterator<Item = f64> {
    (0..npts).map(move |k| -l + 2.0 * l * k as f64 / (npts - 1) as f64)
}

/// Intervals of the half ξ ≥ 0 of the quadrature grid: its points are ξ_j = jℓ/HALF,
/// j = 0..=HALF, the half of [`QUAD_POINTS`] equally spaced points over [−ℓ, ℓ].
const HALF: usize = QUAD_POINTS / 2;

/// The scaled hyperbolics (cosh, sinh)(αξ)/cosh(Re α ℓ) of root α ([`Scaling::cosh_sinh`], with
/// its factors `scaling`) at the points ξ_j = jℓ/[`HALF`] of the half quadrature grid, by
/// recurrence: with
/// q = e^{−αh} (h = ℓ/HALF, |q| ≤ 1 as Re α ≥ 0), e^{αξ_j − t} = e^{i Im α ℓ} q^{HALF−j} from the
/// edge inwards and e^{−αξ_j − t} = e^{−t} q^j from the middle outwards (t = Re α ℓ): both
/// shrink along their recurrence, so nothing overflows, and one complex product per point
/// replaces a pair of exponentials and a `sin_cos`. The relative error grows by a few ulps
/// per step (below 1e-14 over the 25 steps; tested).
fn half_grid_hyperbolics(alpha: C64, scaling: &Scaling, l: f64) -> [(C64, C64); HALF + 1] {
    let q = (-alpha * (l / HALF as f64)).exp();
    let (s, c) = (alpha.im * l).sin_cos();
    let mut up = [ZERO; HALF + 1];
    up[HALF] = C64::new(c, s);
    for j in (0..HALF).rev() {
        up[j] = up[j + 1] * q;
    }
    let mut down = C64::new((-scaling.t()).exp(), 0.0);
    std::array::from_fn(|j| {
        if j > 0 {
            down *= q;
        }
        scaling.from_exponentials(up[j], down)
    })
}

/// The signs that take the state (U, U′, V, V′, W, W′, W″, W‴) at ξ to the state at −ξ: a mode
/// of one parity has W, V even and U odd in ξ (symmetric) or the opposite (antisymmetric), and
/// each derivative flips the parity. Exact in floating point: the scaled hyperbolics at −ξ are
/// those at ξ with the two exponentials swapped ([`Scaling::cosh_sinh`]).
fn mirror_signs(parity: Parity) -> [f64; 8] {
    let s = [-1.0, 1.0, 1.0, -1.0, 1.0, -1.0, 1.0, -1.0];
    match parity {
        Parity::Symmetric => s,
        Parity::Antisymmetric => s.map(|x| -x),
    }
}

/// The four root-pair columns at ξ (see [`ModeShape::state`]).
fn columns(roots: &RootSet, scaling: &[Scaling; 4], parity: Parity, xi: f64) -> [[C64; 8]; 4] {
    std::array::from_fn(|r| {
        let a = roots.alpha[r];
        column_from(scaling[r].cosh_sinh(a, xi), a, &roots.vec[r], parity)
    })
}

/// The state Σ_r C_r column_r.
fn combine(coef: &[C64; 4], cols: &[[C64; 8]; 4]) -> [C64; 8] {
    let mut out = [ZERO; 8];
    for r in 0..4 {
        for k in 0..8 {
            out[k] += coef[r] * cols[r][k];
        }
    }
    out
}

/// The coefficients scaled so that max_x √(U²+V²+W²) = 1 over the quadrature points and the
/// largest component is real and positive. `states` holds the states of `coef` at the points ξ ≥ 0
/// ([`HALF`]) and `signs` take a state to −ξ ([`mirror_signs`]); the points are visited
/// from ξ = −ℓ upwards, and the first component of the largest modulus is the one made real, so
/// a tie between ±ξ goes to −ξ.
fn normalised(coef: [C64; 4], states: &[[C64; 8]], signs: [f64; 8]) -> [C64; 4] {
    let (mut best, mut best_sq) = (C64::new(0.0, 0.0), 0.0f64);
    let mut max_norm = 0.0f64;
    // Values at +ξ have the moduli of those at −ξ, seen before them: they cannot win.
    for st in states.iter().rev() {
        let nrm = (st[0].norm_sqr() + st[2].norm_sqr() + st[4].norm_sqr()).sqrt();
        max_norm = max_norm.max(nrm);
        for k in [0, 2, 4] {
            let z = st[k] * signs[k];
            // Compared by squared modulus (the states are normalised null-vector combinations,
            // far from overflow and underflow).
            let z_sq = z.norm_sqr();
            if z_sq > best_sq {
                (best, best_sq) = (z, z_sq);
            }
        }
    }
    let best_norm = best.norm();
    if max_norm > 0.0 && best_norm > 0.0 {
        let f = best.conj() / best_norm / max_norm;
        coef.map(|z| z * f)
    } else {
        coef
    }
}

/// Kinetic and strain energy shares by trapezoidal quadrature over the [`QUAD_POINTS`] equally
/// spaced ξ in [−ℓ, ℓ], from the states `states` of a shape (at any scale: the shares are
/// ratios) at the points ξ ≥ 0 ([`HALF`]):
/// every integrand is a sum of squared moduli of even or odd functions of ξ, so even, and the
/// points −ξ count by doubling the weights of ξ > 0.
fn energy_shares(c: &Coeffs, n: u32, states: &[[C64; 8]]) -> EnergyShares {
    let (mu, b, nn) = (c.mu, c.beta, n as f64);
    let (mut t, mut em, mut eb) = ([0.0f64; 3], 0.0f64, 0.0f64);
    for (k, s) in states.iter().enumerate() {
        // ξ = 0 once; 0 < ξ < ℓ twice; ξ = ±ℓ with the trapezoid's end weight ½, twice.
        let wgt = if k == 0 || k == states.len() - 1 { 1.0 } else { 2.0 };
        let (u, du, v, dv, w, dw, ddw) = (s[0], s[1], s[2], s[3], s[4], s[5], s[6]);
        t[0] += wgt * u.norm_sqr();
        t[1] += wgt * v.norm_sqr();
        t[2] += wgt * w.norm_sqr();
        let (ex, ep, g) = (du, v * nn + w, dv - u * nn);
        em += wgt * (ex.norm_sqr() + ep.norm_sqr() + 2.0 * mu * (ex * ep.conj()).re + 0.5 * (1.0 - mu) * g.norm_sqr());
        // Twist: Love's for the paper form (a diagnostic), Sanders–Koiter's for `sanders`.
        let tau = if c.sanders {
            dv * 0.75 + dw * nn + u * (0.25 * nn)
        } else {
            dv + dw * nn
        };
        let (kx, kp) = (ddw, -(w * nn * nn + v * nn));
        eb += wgt
            * b
            * (kx.norm_sqr() + kp.norm_sqr() + 2.0 * mu * (kx * kp.conj()).re + 2.0 * (1.0 - mu) * tau.norm_sqr());
    }
    let tt = t.iter().sum::<f64>().max(f64::MIN_POSITIVE);
    let strain = em + eb;
    let strain_per_kinetic = strain / tt;
    EnergyShares {
        kinetic: t.map(|x| x / tt),
        bending: if strain_per_kinetic >= STRAIN_FREE {
            eb / strain
        } else {
            0.0
        },
        strain_per_kinetic,
    }
}

/// Magnitudes Σ|term| of the four edge resultants (the same formula as
/// [`edge_resultants`] with every term taken in absolute value).
fn term_magnitudes(c: &Coeffs, n: u32, st: &[C64; 8]) -> [f64; 4] {
    let nn = n as f64;
    let a = |k: usize| st[k].re;
    if c.sanders {
        let b = c.beta;
        return [
            a(1) * (1.0 + c.e1) + a(2) * c.mu * nn + a(4) * c.mu,
            a(6) + a(4) * c.mu * nn * nn + a(2) * c.mu * nn,
            a(7) + a(5) * ((2.0 - c.mu).abs() * nn * nn + c.e3)
                + a(3) * 0.5 * (3.0 - c.mu).abs() * nn
                + a(0) * 0.5 * (1.0 - c.mu).abs() * nn * nn,
            a(0) * nn * (1.0 - 0.75 * b).abs() + a(3) * (1.0 + 2.25 * b + c.e4) + a(5) * 3.0 * b * nn,
        ];
    }
    [
        a(1) * (1.0 + c.e1) + a(2) * c.mu * nn + a(4) * c.mu,
        a(6) + a(4) * c.mu * nn * nn + a(2) * c.mu * nn,
        a(7) + a(5) * ((2.0 - c.mu).abs() * nn * nn + c.e3) + a(3) * nn,
        a(0) * nn + a(3) * (1.0 + c.beta + c.e4) + a(5) * 2.0 * c.beta * nn,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shell::{spectrum, EdgeConditions, Kind};

    /// The hyperbolics of the half quadrature grid by recurrence agree with the direct scaled
    /// form at every point to 1e-14 of the largest value, for oscillating, growing,
    /// near-real and overflowing roots.
    #[test]
    fn recurrent_hyperbolics_match_the_direct_form() {
        for (re, im, l) in super::super::charfn::TEST_ROOTS {
            let alpha = C64::new(re, im);
            let scaling = Scaling::new(alpha, l);
            let rec = half_grid_hyperbolics(alpha, &scaling, l);
            let direct: Vec<(C64, C64)> = (0..=HALF)
                .map(|j| scaling.cosh_sinh(alpha, l * j as f64 / HALF as f64))
                .collect();
            let big = direct.iter().map(|(c, s)| c.norm().max(s.norm())).fold(0.0, f64::max);
            for (j, ((c1, s1), (c2, s2))) in rec.iter().zip(&direct).enumerate() {
                assert!(
                    (c1 - c2).norm() <= 1e-14 * big && (s1 - s2).norm() <= 1e-14 * big,
                    "{alpha} {l} point {j}: {c1} {s1} vs {c2} {s2}"
                );
            }
        }
    }

    /// The residual measure is not blind: a shape 1e-7 away from the null vector of B (one
    /// root-pair coefficient perturbed) fails the 1e-8 bound that the exact shapes meet with
    /// a wide margin, for bending and in-plane modes, n = 0 (torsion and axisymmetric) and
    /// n ≥ 1.
    #[test]
    fn edge_residual_detects_a_perturbed_shape() {
        let p = ShellParams::tyre_like(EdgeConditions::Natural);
        for (n, speed) in [(0u32, 0.0), (0, 80.0), (3, 80.0), (9, 0.0)] {
            let modes = spectrum(&p, &[n], speed, 900.0).unwrap();
            let modes: Vec<_> = modes.iter().filter(|m| m.kind != Kind::Rigid).collect();
            assert!(modes.len() >= 3, "n={n}: {modes:?}");
            for m in modes {
                let mut s = ModeShape::new(&p, n, m.parity, speed, m.omega_rad_s).unwrap();
                assert!(s.edge_residual() <= 1e-10, "{m:?}: {}", s.edge_residual());
                let big = (0..4)
                    .max_by(|&i, &j| s.coef[i].norm().total_cmp(&s.coef[j].norm()))
                    .unwrap();
                let small = (big + 1) % 4;
                s.coef[small] += s.coef[big] * 1e-7;
                assert!(s.edge_residual() > 1e-8, "{m:?}: perturbed {}", s.edge_residual());
            }
        }
    }

    /// The mirror images: `sample` (which evaluates the points x ≥ 0 and mirrors the others by
    /// the parity's signs), the half-grid normalisation and the one-edge residual agree with
    /// direct evaluation at every point, for both parities, n = 0, 3 and 9, at rest and
    /// rotating, with an odd and an even number of points.
    #[test]
    fn mirrored_samples_and_residuals_match_direct_evaluation() {
        let p = ShellParams::tyre_like(EdgeConditions::Natural);
        let mut seen = [false; 2];
        for (n, speed) in [(0u32, 0.0), (3, 80.0), (9, 0.0)] {
            for m in spectrum(&p, &[n], speed, 900.0).unwrap() {
                let s = ModeShape::new(&p, n, m.parity, speed, m.omega_rad_s).unwrap();
                seen[m.parity as usize] = true;
                for npts in [2, 4, 11, 41] {
                    let samples = s.sample(npts);
                    let amp = samples
                        .iter()
                        .map(|q| q.u.abs().max(q.v.abs()).max(q.w.abs()))
                        .fold(0.0, f64::max);
                    for q in &samples {
                        let d = s.at(q.x_m);
                        for (a, b) in [(q.u, d.u), (q.v, d.v), (q.w, d.w)] {
                            assert!(
                                (a - b).abs() <= 1e-12 * amp,
                                "{m:?} npts {npts} x {}: {a} vs {b}",
                                q.x_m
                            );
                        }
                    }
                }
                // The normalisation over the half grid gives max √(U²+V²+W²) = 1 on the full grid.
                let top = grid(s.c.half_len, QUAD_POINTS)
                    .map(|xi| {
                        let st = s.state(xi);
                        (st[0].norm_sqr() + st[2].norm_sqr() + st[4].norm_sqr()).sqrt()
                    })
                    .fold(0.0, f64::max);
                assert!((top - 1.0).abs() < 1e-12, "{m:?}: {top}");
                // The residual at −ℓ is the one at ℓ.
                let at_edge = |xi: f64| edge_resultants(&s.c, n, &s.state(xi)).map(|z| z.norm());
                let (lo, hi) = (at_edge(-s.c.half_len), at_edge(s.c.half_len));
                for k in 0..4 {
                    assert!(
                        (lo[k] - hi[k]).abs() <= 1e-12 * lo[k].max(hi[k]).max(1e-300),
                        "{m:?}: {lo:?} vs {hi:?}"
                    );
                }
            }
        }
        assert_eq!(seen, [true, true]);
    }
}
