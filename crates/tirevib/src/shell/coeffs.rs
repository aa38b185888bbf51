//! Nondimensional coefficients of the shell equations and the 3×3 matrix of Eq (15).
//!
//! Lengths are scaled by a (ξ = x/a, ′ = d/dξ), stiffnesses by K = Eh/(1−μ²), frequencies by
//! ω_c = √(K/ρh)/a. With u = U e^{αξ} cos(nφ+ωt), v = V e^{αξ} sin(nφ+ωt),
//! w = W e^{αξ} cos(nφ+ωt) (Eqs 12–14) the operators (2)–(10), multiplied by a²/K, give the
//! matrix below; the x-row is negated so that the matrix is symmetric (ERRATA). Negating a row
//! does not change the null vector, so (U, V, W) keep their physical signs.
//!
//! ## Sanders–Koiter twist (`theory = "sanders"`)
//! The paper's operators are the Euler–Lagrange equations of an energy whose twist term is
//! β(1−μ)/2 (V′ + 2nW′)² (see [`crate::shell::ritz`]). The Sanders–Koiter twist
//! 2κ_xφ a = −2w_xφ + (3/2)v_x − u_φ/(2a) gives β(1−μ)/2 (½nU + (3/2)V′ + 2nW′)². For a
//! quadratic term c(Σ_j a_j f_j^{(k_j)})² the Euler–Lagrange row of field i carries
//! c a_i a_j (−1)^{k_i} α^{k_i+k_j} on field j (x-row negated here), so with c = β(1−μ)/2 the
//! Sanders matrix is the paper's plus
//!
//! ```text
//! k11: − c n²/4        k12: − (3/4) c n α      k13: − c n² α
//! k22: − (5/4) c α²    k23: − c n α²           k33: unchanged
//! ```
//!
//! and the edge resultants (natural conditions of the same energy) become
//! V_xz: W‴ − (2−μ)n²W′ − ((3−μ)/2) nV′ − ((1−μ)/2) n²U and
//! T_xφ: n(1 − 3β/4)U − (1 + 9β/4)V′ − 3βnW′ (N_x and M_x unchanged; the n_x terms of the
//! natural form are the same in both theories). The rigid tilt U = −1, V = −ξ, W = ξ (n = 1)
//! satisfies all of them at rest.

use super::params::{EdgeConditions, ShellParams, Theory};
use crate::numerics::C64;

/// The nondimensional groups of one shell at one speed.
#[derive(Debug, Clone, Copy)]
pub struct Coeffs {
    /// Poisson's ratio μ.
    pub mu: f64,
    /// β = h²/(12a²) = D/(K a²).
    pub beta: f64,
    /// n_φ = N_φ,i/K with N_φ,i = ρha²Ω² + a p0 (Eq 11).
    pub n_phi: f64,
    /// n_x = N_x,i/K.
    pub n_x: f64,
    /// κ_z = k_z a²/K.
    pub kz: f64,
    /// κ_φ = k_φ a²/K.
    pub kphi: f64,
    /// ō = Ω/ω_c.
    pub o: f64,
    /// Half length in units of a: ℓ = L/(2a).
    pub half_len: f64,
    /// ω_c = √(K/ρh)/a \[rad/s\].
    pub omega_c: f64,
    /// Extra edge-condition coefficients (0 for the paper's form): e1 on U′ in N_x (added to
    /// 1), e3 on W′ in V_xz, e4 on V′ in T_xφ.
    pub e1: f64,
    /// e3 on W′ in V_xz (see `e1`).
    pub e3: f64,
    /// e4 on V′ in T_xφ (see `e1`).
    pub e4: f64,
    /// Sanders–Koiter twist instead of the paper's (module documentation).
    pub sanders: bool,
}

impl Coeffs {
    /// Groups of `p` at rotation speed `speed` \[rad/s\].
    pub fn new(p: &ShellParams, speed: f64) -> Self {
        let mu = p.poisson_ratio;
        let a = p.radius;
        let h = p.thickness;
        let k = p.youngs_modulus * h / (1.0 - mu * mu);
        let rho_h = p.density * h;
        let omega_c = (k / rho_h).sqrt() / a;
        let beta = h * h / (12.0 * a * a);
        let n_x = p.axial_tension / k;
        let (e1, e3, e4) = match p.edge_conditions {
            EdgeConditions::Paper => (0.0, 0.0, 0.0),
            EdgeConditions::Natural => (n_x, n_x / beta, 2.0 * n_x / (1.0 - mu)),
        };
        Coeffs {
            mu,
            beta,
            n_phi: (rho_h * a * a * speed * speed + a * p.pressure) / k,
            n_x,
            kz: p.foundation_radial * a * a / k,
            kphi: p.foundation_tangential * a * a / k,
            o: speed / omega_c,
            half_len: p.length / (2.0 * a),
            omega_c,
            e1,
            e3,
            e4,
            sanders: p.theory == Theory::Sanders,
        }
    }
}

/// The frequency in the form the matrix needs: λ = w̄² and g = ō·w̄ (w̄ = ω/ω_c). Complex so
/// that λ < 0 (imaginary ω) can be evaluated for the even problems (Ω = 0, or n = 0), where
/// the characteristic function depends on λ only and stays real.
#[derive(Debug, Clone, Copy)]
pub struct Freq {
    /// λ = w̄² (w̄ = ω/ω_c).
    pub lambda: C64,
    /// g = ō·w̄ (the gyroscopic factor, ō = Ω/ω_c).
    pub g: C64,
}

impl Freq {
    /// Real signed w̄.
    pub fn real(c: &Coeffs, wbar: f64) -> Self {
        Freq {
            lambda: C64::new(wbar * wbar, 0.0),
            g: C64::new(c.o * wbar, 0.0),
        }
    }

    /// Complex w̄ (a complex eigenvalue of the non-self-adjoint paper form): λ = w̄², g = ō w̄.
    pub fn complex(c: &Coeffs, wbar: C64) -> Self {
        Freq {
            lambda: wbar * wbar,
            g: wbar * c.o,
        }
    }

    /// From λ (possibly negative): w̄ = √λ (principal), g = ō w̄.
    pub fn from_lambda(c: &Coeffs, lambda: f64) -> Self {
        let w = C64::new(lambda, 0.0).sqrt();
        Freq {
            lambda: C64::new(lambda, 0.0),
            g: w * c.o,
        }
    }
}

/// Entries of the symmetric matrix as polynomials in s = α², except k12 = c12·α, k13 = μ·α.
#[derive(Debug, Clone, Copy)]
pub struct MatrixPoly {
    /// k11 = k11\[0\] + k11\[1\] s.
    pub k11: [C64; 2],
    /// k12 = c12 α.
    pub c12: f64,
    /// k13 = c13 α.
    pub c13: f64,
    /// k22 = k22\[0\] + k22\[1\] s.
    pub k22: [C64; 2],
    /// k23 = k23\[0\] + k23\[1\] s.
    pub k23: [C64; 2],
    /// k33 = k33\[0\] + k33\[1\] s + k33\[2\] s².
    pub k33: [C64; 3],
}

impl MatrixPoly {
    /// The matrix of Eq (15) (x-row negated) for wave number n at frequency `f`.
    pub fn new(c: &Coeffs, n: u32, f: Freq) -> Self {
        let nn = n as f64;
        let n2 = nn * nn;
        let (mu, b) = (c.mu, c.beta);
        let np = c.n_phi - c.o * c.o; // a p0 / K: the hoop tension from pressure only
                                      // Complex ± real is written as such (scalar operations; README "Speed": valgrind 3.19).
        let re = |x: f64| C64::new(x, 0.0);
        let mut m = MatrixPoly {
            k11: [f.lambda - ((1.0 - mu) / 2.0 + c.n_phi) * n2, re(1.0 + c.n_x)],
            c12: (1.0 + mu) / 2.0 * nn,
            c13: mu,
            k22: [
                -f.lambda + ((1.0 + c.n_phi + b) * n2 + c.kphi + np),
                re(-((1.0 - mu) * (1.0 + b) / 2.0 + c.n_x)),
            ],
            k23: [f.g * -2.0 + (b * nn * n2 + (1.0 + 2.0 * c.n_phi) * nn), re(-b * nn)],
            k33: [
                -f.lambda + (b * n2 * n2 + c.n_phi * n2 + 1.0 + c.kz + np),
                re(-(2.0 * b * n2 + c.n_x)),
                re(b),
            ],
        };
        if c.sanders {
            // The Sanders–Koiter twist (module documentation), c = β(1−μ)/2.
            let ct = 0.5 * b * (1.0 - mu);
            m.k11[0] -= 0.25 * ct * n2;
            m.c12 -= 0.75 * ct * nn;
            m.c13 -= ct * n2;
            m.k22[1] -= 1.25 * ct;
            m.k23[1] -= ct * nn;
        }
        m
    }

    /// Coefficients (ascending powers of s) of det M = A0 + A2 s + … + A8 s⁴ (Eq 16).
    pub fn determinant_poly(&self) -> [C64; 5] {
        let k11 = pad(&self.k11);
        let k22 = pad(&self.k22);
        let k23 = pad(&self.k23);
        let k33 = pad(&self.k33);
        // det = k11 (k22 k33 − k23²) − k12² k33 + 2 k12 k13 k23 − k13² k22, with k12² = c12² s,
        // k12 k13 = c12 c13 s, k13² = c13² s.
        let minor = sub(&mul::<1, 2>(&k22, &k33), &mul::<1, 1>(&k23, &k23));
        let d = mul::<1, 3>(&k11, &minor);
        let (c12, c13) = (self.c12, self.c13);
        let rest = add(
            &add(&scale(&k33, -c12 * c12), &scale(&k23, 2.0 * c12 * c13)),
            &scale(&k22, -c13 * c13),
        );
        // `rest` multiplies s: shift by one power.
        std::array::from_fn(|k| d[k] + if k > 0 { rest[k - 1] } else { C64::new(0.0, 0.0) })
    }

    /// The 3×3 matrix at one root α (row-major).
    pub fn at(&self, alpha: C64) -> [[C64; 3]; 3] {
        let s = alpha * alpha;
        let k11 = self.k11[0] + self.k11[1] * s;
        let k12 = alpha * self.c12;
        let k13 = alpha * self.c13;
        let k22 = self.k22[0] + self.k22[1] * s;
        let k23 = self.k23[0] + self.k23[1] * s;
        let k33 = self.k33[0] + (self.k33[1] + self.k33[2] * s) * s;
        [[k11, k12, k13], [k12, k22, k23], [k13, k23, k33]]
    }
}

/// A null vector (U, V, W) of a singular symmetric 3×3 matrix: the column of the adjugate with
/// the largest norm (any nonzero column is a null vector when the rank is 2). Choosing the
/// largest avoids the spurious zeros of a fixed pair of rows (ERRATA); the characteristic
/// function does not depend on this choice (see `charfn`).
pub fn null_vector(m: &[[C64; 3]; 3]) -> [C64; 3] {
    let [[k11, k12, k13], [_, k22, k23], [_, _, k33]] = *m;
    let c11 = k22 * k33 - k23 * k23;
    let c12 = k13 * k23 - k12 * k33;
    let c13 = k12 * k23 - k13 * k22;
    let c22 = k11 * k33 - k13 * k13;
    let c23 = k12 * k13 - k11 * k23;
    let c33 = k11 * k22 - k12 * k12;
    let cols = [[c11, c12, c13], [c12, c22, c23], [c13, c23, c33]];
    let norm = |v: &[C64; 3]| v.iter().map(|z| z.norm_sqr()).sum::<f64>();
    let best = cols
        .iter()
        .max_by(|a, b| norm(a).total_cmp(&norm(b)))
        .copied()
        .unwrap_or(cols[2]);
    let nrm = norm(&best).sqrt();
    if nrm > 0.0 {
        best.map(|z| z / nrm)
    } else {
        best
    }
}

/// Polynomials in s of degree ≤ 4, ascending powers.
type Poly = [C64; 5];

fn pad<const N: usize>(p: &[C64; N]) -> Poly {
    std::array::from_fn(|k| if k < N { p[k] } else { C64::new(0.0, 0.0) })
}

/// Product of polynomials of degrees ≤ DA and ≤ DB (DA + DB ≤ 4): only the terms that can be
/// nonzero, each coefficient summed in order of the power of `a`.
#[inline]
fn mul<const DA: usize, const DB: usize>(a: &Poly, b: &Poly) -> Poly {
    let mut out = [C64::new(0.0, 0.0); 5];
    for i in 0..=DA {
        for j in 0..=DB {
            out[i + j] += a[i] * b[j];
        }
    }
    out
}

fn sub(a: &Poly, b: &Poly) -> Poly {
    std::array::from_fn(|k| a[k] - b[k])
}

fn add(a: &Poly, b: &Poly) -> Poly {
    std::array::from_fn(|k| a[k] + b[k])
}

fn scale(a: &Poly, f: f64) -> Poly {
    a.map(|z| z * f)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn det3(m: &[[C64; 3]; 3]) -> C64 {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    }

    fn shell() -> ShellParams {
        ShellParams {
            radius: 0.3,
            thickness: 0.01,
            length: 0.2,
            poisson_ratio: 0.3,
            density: 1100.0,
            youngs_modulus: 1.5e8,
            foundation_radial: 1e6,
            foundation_tangential: 4e5,
            pressure: 2e5,
            axial_tension: 3e4,
            edge_conditions: EdgeConditions::Natural,
            theory: Default::default(),
        }
    }

    #[test]
    fn quartic_in_s_is_the_determinant_of_the_matrix() {
        let c = Coeffs::new(&shell(), 120.0);
        for n in [0u32, 1, 4, 11] {
            let m = MatrixPoly::new(&c, n, Freq::real(&c, -0.37));
            let p = m.determinant_poly();
            for alpha in [C64::new(0.7, 0.2), C64::new(-2.0, 3.0), C64::new(0.0, 5.0)] {
                let s = alpha * alpha;
                let from_poly = crate::numerics::poly::eval(&p, s);
                let direct = det3(&m.at(alpha));
                assert!(
                    (from_poly - direct).norm() <= 1e-12 * direct.norm().max(1.0),
                    "n={n}: {from_poly} {direct}"
                );
            }
        }
    }

    #[test]
    fn matrix_is_symmetric_and_null_vector_is_a_null_vector() {
        let c = Coeffs::new(&shell(), 80.0);
        let m = MatrixPoly::new(&c, 3, Freq::real(&c, 0.2));
        let p = m.determinant_poly();
        let s = crate::numerics::poly::quartic_roots(&p).unwrap();
        for sr in s {
            let k = m.at(sr.sqrt());
            for (i, row) in k.iter().enumerate() {
                for (j, z) in row.iter().enumerate() {
                    assert_eq!(*z, k[j][i]);
                }
            }
            let v = null_vector(&k);
            let scale: f64 = k.iter().flatten().map(|z| z.norm()).fold(0.0, f64::max);
            for row in &k {
                let r: C64 = (0..3).map(|j| row[j] * v[j]).sum();
                assert!(r.norm() <= 1e-9 * scale, "{r}");
            }
        }
    }
}
