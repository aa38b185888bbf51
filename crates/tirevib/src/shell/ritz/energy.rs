//! The nondimensional shell and its energy functional.
//!
//! Coordinates ξ = x/a (′ = d/dξ), edges at ξ = ±ℓ, ℓ = L/(2a). Every equation of motion is
//! divided by K/a², K = Eh/(1−μ²). With β = h²/(12a²) = D/(Ka²), n_x = N_x,i/K,
//! n_φ = N_φ,i/K = (ρha²Ω² + a p0)/K, k̄_z = k_z a²/K, k̄_φ = k_φ a²/K, Ω̄ = Ω a √(ρh/K) and
//! ω̄ = ω a √(ρh/K), the substitution u = U cos(nφ+ωt), v = V sin(nφ+ωt), w = W cos(nφ+ωt)
//! (Eqs 12–14) turns Eqs (1)–(11) into (K − ω̄² M − ω̄ G) q = 0 with the symmetric bilinear
//! forms of the energy
//!
//! ```text
//! 2Π = ∫ { U′² + e² + 2μ U′e + (1−μ)/2 (V′ − nU)²                       membrane, e = nV + W
//!        + β [ W″² + κ² − 2μ W″κ + (1−μ)/2 (V′ + 2nW′)² ]                 bending, κ = n²W + nV
//!        + n_x (U′² + V′² + W′²) + n_φ [ n²U² + e² + (V + nW)² ]           pre-stress
//!        + (k̄_φ − Ω̄²) V² + (k̄_z − Ω̄²) W² } dξ                             foundation, centrifugal
//! M: ∫ (U² + V² + W²) dξ,     G: 2Ω̄ ∫ (V̂W + ŴV) dξ                        inertia, Coriolis
//! ```
//!
//! Its Euler–Lagrange equations are the paper's operators (2)–(10) with the Eq (6) fix, and
//! its natural edge conditions (boundary terms of δΠ at ξ = ±ℓ) are
//!
//! ```text
//! Û : (1+n_x) U′ + μ(W + nV)                                = N_x      (Eq 26 + n_x U′)
//! V̂ : (1−μ)/2 [(1+β)V′ − nU + 2βnW′] + n_x V′              ∝ T_xφ     (Eq 29 + n_x V′)
//! Ŵ′: β [W″ − μ(n²W + nV)]                                  ∝ M_x      (Eq 27)
//! Ŵ : −β [W‴ − (2−μ)n²W′ − nV′] + n_x W′                    ∝ V_xz     (Eq 28 + n_x W′)
//! ```
//!
//! With n_x = 0 these are exactly Eqs (26)–(29); with n_x ≠ 0 they are the ERRATA's
//! dead-load ("natural") conditions. The printed ("paper") conditions lack the three n_x terms:
//! in weak form they add the non-symmetric boundary term −n_x [ÛU′ + V̂V′ + ŴW′]_{−ℓ}^{ℓ}
//! to the stiffness (a follower edge load). The unit tests check all of this against a direct
//! transcription of Eqs (2)–(10) and (26)–(29).
//!
//! `theory = "sanders"` replaces the twist V′ + 2nW′ by the Sanders–Koiter twist
//! ½nU + (3/2)V′ + 2nW′, which vanishes for the rigid tilt U = −1, V = −ξ, W = ξ (n = 1); the
//! rest of the functional, and hence the treatment of the edges, is unchanged.

use crate::shell::{EdgeConditions, ShellParams, Theory};

/// Components of the local "strain" vector s = (U, U′, V, V′, W, W′, W″).
pub const NS: usize = 7;
pub(crate) const IU: usize = 0;
pub(crate) const IU1: usize = 1;
pub(crate) const IV: usize = 2;
pub(crate) const IV1: usize = 3;
pub(crate) const IW: usize = 4;
pub(crate) const IW1: usize = 5;
pub(crate) const IW2: usize = 6;

/// Nondimensional groups of one shell at one speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nondim {
    /// ℓ = L/(2a).
    pub half_length: f64,
    /// μ.
    pub mu: f64,
    /// β = h²/(12a²).
    pub beta: f64,
    /// n_x = N_x,i/K.
    pub nx: f64,
    /// n_φ = (ρha²Ω² + a p0)/K.
    pub nphi: f64,
    /// k̄_z = k_z a²/K.
    pub kz: f64,
    /// k̄_φ = k_φ a²/K.
    pub kphi: f64,
    /// Ω̄ = Ω a √(ρh/K).
    pub speed: f64,
    /// ω = ω̄ · `omega_scale` \[rad/s\], `omega_scale` = √(K/(ρh))/a.
    pub omega_scale: f64,
    /// Edge-condition form.
    pub edges: EdgeConditions,
    /// Shell theory (the twist measure).
    pub theory: Theory,
}

impl Nondim {
    /// The groups for `p` at rotation speed Ω = `speed_rad_s`.
    pub fn new(p: &ShellParams, speed_rad_s: f64) -> Self {
        let a = p.radius;
        let h = p.thickness;
        let mu = p.poisson_ratio;
        let k = p.youngs_modulus * h / (1.0 - mu * mu);
        let rho_h = p.density * h;
        let n_phi = rho_h * a * a * speed_rad_s * speed_rad_s + a * p.pressure;
        Nondim {
            half_length: p.length / (2.0 * a),
            mu,
            beta: h * h / (12.0 * a * a),
            nx: p.axial_tension / k,
            nphi: n_phi / k,
            kz: p.foundation_radial * a * a / k,
            kphi: p.foundation_tangential * a * a / k,
            speed: speed_rad_s * a * (rho_h / k).sqrt(),
            omega_scale: (k / rho_h).sqrt() / a,
            edges: p.edge_conditions,
            theory: p.theory,
        }
    }

    /// The symmetric matrix D (NS × NS) of the energy density: 2Π = ∫ sᵀ D s dξ.
    pub fn energy_matrix(&self, n: u32) -> [[f64; NS]; NS] {
        self.matrix(n, true)
    }

    /// The elastic (membrane + bending) part of D only: the strain energy.
    pub fn strain_matrix(&self, n: u32) -> [[f64; NS]; NS] {
        self.matrix(n, false)
    }

    fn matrix(&self, n: u32, with_loads: bool) -> [[f64; NS]; NS] {
        let nf = n as f64;
        let (mu, b) = (self.mu, self.beta);
        let mut d = [[0.0; NS]; NS];
        // c (a·s)(b·s) added symmetrically.
        let mut add = |c: f64, x: &[(usize, f64)], y: &[(usize, f64)]| {
            for &(i, xi) in x {
                for &(j, yj) in y {
                    d[i][j] += 0.5 * c * xi * yj;
                    d[j][i] += 0.5 * c * xi * yj;
                }
            }
        };
        let u1 = [(IU1, 1.0)];
        let e = [(IV, nf), (IW, 1.0)];
        let shear = [(IV1, 1.0), (IU, -nf)];
        let w2 = [(IW2, 1.0)];
        let kappa = [(IW, nf * nf), (IV, nf)];
        let paper_twist = [(IV1, 1.0), (IW1, 2.0 * nf)];
        let sanders_twist = [(IU, 0.5 * nf), (IV1, 1.5), (IW1, 2.0 * nf)];
        let twist: &[(usize, f64)] = match self.theory {
            Theory::Paper => &paper_twist,
            Theory::Sanders => &sanders_twist,
        };
        // membrane
        add(1.0, &u1, &u1);
        add(1.0, &e, &e);
        add(2.0 * mu, &u1, &e);
        add(0.5 * (1.0 - mu), &shear, &shear);
        // bending
        add(b, &w2, &w2);
        add(b, &kappa, &kappa);
        add(-2.0 * b * mu, &w2, &kappa);
        add(0.5 * b * (1.0 - mu), twist, twist);
        if !with_loads {
            return d;
        }
        // pre-stress
        for i in [IU1, IV1, IW1] {
            add(self.nx, &[(i, 1.0)], &[(i, 1.0)]);
        }
        let hoop2 = [(IV, 1.0), (IW, nf)];
        add(self.nphi * nf * nf, &[(IU, 1.0)], &[(IU, 1.0)]);
        add(self.nphi, &e, &e);
        add(self.nphi, &hoop2, &hoop2);
        // foundation and centrifugal softening
        let om2 = self.speed * self.speed;
        add(self.kphi - om2, &[(IV, 1.0)], &[(IV, 1.0)]);
        add(self.kz - om2, &[(IW, 1.0)], &[(IW, 1.0)]);
        d
    }

    /// Coefficient of the non-symmetric follower-load boundary term (zero for the natural
    /// form or without pre-tension).
    pub fn follower(&self) -> f64 {
        match self.edges {
            EdgeConditions::Paper => self.nx,
            EdgeConditions::Natural => 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    //! The energy is checked against an independent transcription of the paper: Green's
    //! identity  2Π(q, q̂) = ∫ q̂·L q dξ + \[boundary terms\]  must hold for arbitrary
    //! polynomial fields, with L read from Eqs (2)–(10) and the boundary terms from
    //! Eqs (26)–(29) (plus the ERRATA's n_x terms for the natural form).
    use super::*;
    use crate::numerics::legendre::{eval_series, gauss_legendre, legendre_table};

    /// Derivatives d^k/dξ^k (k = 0..4) of U, V, W at ξ from Legendre series in t = ξ/ℓ.
    struct Fields {
        u: Vec<f64>,
        v: Vec<f64>,
        w: Vec<f64>,
        l: f64,
    }

    impl Fields {
        fn at(&self, xi: f64) -> [[f64; 5]; 3] {
            let t = xi / self.l;
            let deg = self.u.len().max(self.v.len()).max(self.w.len());
            let tab = legendre_table(deg + 1, t);
            let mut out = [[0.0; 5]; 3];
            for (o, c) in out.iter_mut().zip([&self.u, &self.v, &self.w]) {
                for (k, ok) in o.iter_mut().enumerate().take(4) {
                    *ok = eval_series(c, &tab, k) / self.l.powi(k as i32);
                }
                o[4] = fourth(c, t) / self.l.powi(4);
            }
            out
        }
    }

    /// Fourth derivative of a Legendre series: P_j'''' from the derivative recurrence.
    fn fourth(c: &[f64], t: f64) -> f64 {
        let jmax = c.len() + 1;
        let tab = legendre_table(jmax, t);
        let mut p4 = vec![0.0; jmax + 1];
        for j in 1..jmax {
            p4[j + 1] = p4[j - 1] + (2 * j + 1) as f64 * tab[3][j];
        }
        c.iter().zip(&p4).map(|(a, b)| a * b).sum()
    }

    /// The dimensional operators (2)–(10) of Eq (1) applied to u = U cos, v = V sin,
    /// w = W cos (Eqs 12–14) at ω = 0, divided by K/a²; derivatives here are d/dx = (1/a)d/dξ
    /// and d/dφ acting on cos → −n sin, sin → n cos. Returned: coefficients of cos, sin, cos.
    fn strong(p: &ShellParams, speed: f64, n: u32, f: &[[f64; 5]; 3]) -> [f64; 3] {
        let a = p.radius;
        let h = p.thickness;
        let mu = p.poisson_ratio;
        let e = p.youngs_modulus;
        let kk = e * h / (1.0 - mu * mu);
        let dd = e * h.powi(3) / (12.0 * (1.0 - mu * mu));
        let rho_h = p.density * h;
        let nphi = rho_h * a * a * speed * speed + a * p.pressure;
        let nx = p.axial_tension;
        let (kz, kphi) = (p.foundation_radial, p.foundation_tangential);
        let nf = n as f64;
        // d^k/dx^k of the amplitude functions.
        let dx = |field: usize, k: usize| f[field][k] / a.powi(k as i32);
        let (u, v, w) = (0, 1, 2);
        // x-equation (cos): L_xu u + L_xv v + L_xw w − ρhΩ²·0
        let lxu = ((mu - 1.0) * kk - 2.0 * nphi) / (2.0 * a * a) * (-nf * nf) * dx(u, 0) - (kk + nx) * dx(u, 2);
        let lxv = -kk * (1.0 + mu) / (2.0 * a) * nf * dx(v, 1); // ∂x∂φ sin = n cos ∂x
        let lxw = -mu * kk / a * dx(w, 1);
        // φ-equation (sin)
        let lpu = -kk * (1.0 + mu) / (2.0 * a) * (-nf) * dx(u, 1); // ∂x∂φ cos = −n sin ∂x
        let lpv = ((mu - 1.0) * (kk * a * a + dd) - 2.0 * nx * a * a) / (2.0 * a * a) * dx(v, 2)
            - ((kk + nphi) * a * a + dd) / a.powi(4) * (-nf * nf) * dx(v, 0)
            + (kphi * a * a + nphi) / (a * a) * dx(v, 0)
            - rho_h * speed * speed * dx(v, 0);
        // D/a⁴ ∂φ³ cos = D/a⁴ n³ sin; −[(K+2Nφ)∂φ − D ∂x²∂φ]/a² cos = [(K+2Nφ) n − D n ∂x²]/a² sin
        let lpw =
            dd / a.powi(4) * nf.powi(3) * dx(w, 0) + ((kk + 2.0 * nphi) * nf * dx(w, 0) - dd * nf * dx(w, 2)) / (a * a);
        // z-equation (cos)
        let lzu = mu * kk / a * dx(u, 1);
        // [(K+2Nφ)∂φ − D∂x²∂φ]/a² sin = [(K+2Nφ)n − Dn∂x²]/a² cos; −D/a⁴ ∂φ³ sin = +D n³/a⁴ cos
        let lzv =
            ((kk + 2.0 * nphi) * nf * dx(v, 0) - dd * nf * dx(v, 2)) / (a * a) + dd / a.powi(4) * nf.powi(3) * dx(v, 0);
        let lzw = dd / a.powi(4) * nf.powi(4) * dx(w, 0)
            + (dd * (2.0 * (-nf * nf) * dx(w, 2) + a * a * dx(w, 4))
                - nphi * (-nf * nf) * dx(w, 0)
                - a * a * nx * dx(w, 2)
                + (kk + a * a * kz + nphi) * dx(w, 0))
                / (a * a)
            - rho_h * speed * speed * dx(w, 0);
        let s = a * a / kk;
        [(lxu + lxv + lxw) * s, (lpu + lpv + lpw) * s, (lzu + lzv + lzw) * s]
    }

    /// Eqs (26)–(29) (nondimensional, each scaled to the energy's boundary term), plus the
    /// ERRATA n_x terms when `natural`: returns the resultants (B_U, B_V, B_M, B_S).
    fn edge(p: &ShellParams, n: u32, f: &[[f64; 5]; 3], natural: bool) -> [f64; 4] {
        let a = p.radius;
        let h = p.thickness;
        let mu = p.poisson_ratio;
        let kk = p.youngs_modulus * h / (1.0 - mu * mu);
        let nx = if natural { p.axial_tension / kk } else { 0.0 };
        let beta = h * h / (12.0 * a * a);
        let nf = n as f64;
        let dx = |field: usize, k: usize| f[field][k] / a.powi(k as i32);
        let (u, v, w) = (0, 1, 2);
        // (26) a u_x + μ w + μ v_φ, v_φ = n V cos
        let b26 = a * dx(u, 1) + mu * dx(w, 0) + mu * nf * dx(v, 0);
        // (27) a² w_xx + μ(w_φφ − v_φ)
        let b27 = a * a * dx(w, 2) + mu * (-nf * nf * dx(w, 0) - nf * dx(v, 0));
        // (28) (2−μ) w_xφφ − v_xφ + a² w_xxx (cos coefficient)
        let b28 = (2.0 - mu) * (-nf * nf) * dx(w, 1) - nf * dx(v, 1) + a * a * dx(w, 3);
        // (29) −2h² w_xφ + (12a²+h²) v_x + 12a u_φ (sin coefficient; w_xφ → −n W_x, u_φ → −n U)
        let b29 = -2.0 * h * h * (-nf * dx(w, 1)) + (12.0 * a * a + h * h) * dx(v, 1) + 12.0 * a * (-nf * dx(u, 0));
        [
            b26 + nx * f[u][1],
            b29 * (1.0 - mu) / (24.0 * a * a) * a + nx * f[v][1],
            beta * b27,
            -beta * a * b28 + nx * f[w][1],
        ]
    }

    fn bilinear(d: &[[f64; NS]; NS], s: &[f64; NS], r: &[f64; NS]) -> f64 {
        (0..NS)
            .map(|i| (0..NS).map(|j| s[i] * d[i][j] * r[j]).sum::<f64>())
            .sum()
    }

    fn svec(f: &[[f64; 5]; 3]) -> [f64; NS] {
        [f[0][0], f[0][1], f[1][0], f[1][1], f[2][0], f[2][1], f[2][2]]
    }

    /// |2Π(q, q̂) − ∫q̂·Lq − boundary| relative to ∫|2Π density|.
    fn green_defect(p: &ShellParams, speed: f64, n: u32) -> f64 {
        let nd = Nondim::new(p, speed);
        let l = nd.half_length;
        let q = Fields {
            u: vec![0.3, -0.7, 0.2, 0.5, -0.1, 0.05],
            v: vec![-0.4, 0.1, 0.6, -0.3, 0.2],
            w: vec![0.8, 0.3, -0.5, 0.25, 0.4, -0.2, 0.1],
            l,
        };
        let qh = Fields {
            u: vec![0.1, 0.9, -0.3, 0.2, 0.4],
            v: vec![0.5, -0.6, 0.3, 0.1, -0.2, 0.3],
            w: vec![-0.2, 0.7, 0.4, -0.3, 0.1, 0.2],
            l,
        };
        let d = nd.energy_matrix(n);
        let (x, wq) = gauss_legendre(16);
        let mut lhs = 0.0;
        let mut vol = 0.0;
        let mut scale = 0.0;
        for (t, w) in x.iter().zip(&wq) {
            let xi = l * t;
            let (fq, fh) = (q.at(xi), qh.at(xi));
            let b = bilinear(&d, &svec(&fq), &svec(&fh));
            lhs += w * l * b;
            let r = strong(p, speed, n, &fq);
            let term = fh[0][0] * r[0] + fh[1][0] * r[1] + fh[2][0] * r[2];
            vol += w * l * term;
            scale += w * l * b.abs();
        }
        let natural = p.edge_conditions == EdgeConditions::Natural;
        let mut bnd = 0.0;
        for (sign, xi) in [(1.0, l), (-1.0, -l)] {
            let (fq, fh) = (q.at(xi), qh.at(xi));
            let b = edge(p, n, &fq, natural);
            bnd += sign * (fh[0][0] * b[0] + fh[1][0] * b[1] + fh[2][1] * b[2] + fh[2][0] * b[3]);
        }
        (lhs - vol - bnd).abs() / scale
    }

    fn tyre_like(edges: EdgeConditions) -> ShellParams {
        ShellParams::tyre_like(edges)
    }

    #[test]
    fn energy_reproduces_paper_operators_and_edge_conditions() {
        // With N_x,i = 0 the printed conditions (26)–(29) are the natural ones.
        let mut p = tyre_like(EdgeConditions::Paper);
        p.axial_tension = 0.0;
        for n in [0, 1, 2, 5, 11] {
            let e = green_defect(&p, 150.0, n);
            assert!(e < 1e-12, "n = {n}: defect {e:e}");
        }
        // With N_x,i ≠ 0 the natural conditions carry the ERRATA's n_x terms.
        let p = tyre_like(EdgeConditions::Natural);
        for n in [0, 1, 3, 8] {
            let e = green_defect(&p, 80.0, n);
            assert!(e < 1e-12, "n = {n}: defect {e:e}");
        }
    }

    #[test]
    fn printed_edge_conditions_are_not_natural_with_pretension() {
        // The same identity fails if the n_x terms are dropped: the paper form is a
        // different (follower-load) problem when N_x,i ≠ 0.
        let p = tyre_like(EdgeConditions::Paper);
        let e = green_defect(&p, 0.0, 3);
        assert!(e > 1e-3, "defect {e:e}");
    }
}
