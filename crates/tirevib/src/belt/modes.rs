//! The eight eigen-solutions of A ĝ + B ĝ′ = 0 (Eqs 26–38) without a generalized
//! eigenproblem.
//!
//! With ĝ ∝ e^{s l} (s = −λ of Eq 38) the three equations in (û, v̂, ŵ) read P(s)·(û, v̂, ŵ) = 0:
//!
//! ```text
//! | A11 + a11 s²   A14 s           A16 s                 |
//! | A14 s          A33 + B34 s²    A35 + A37 s²          |
//! | −A16 s         −A35 − A37 s²   A55 + A57 s² − b11 s⁴ |
//! ```
//!
//! Writing û = s Ũ removes every odd power of s: the matrix P̃(x) acting on (Ũ, v̂, ŵ) depends on
//! x = s² only (divide the first row by s, multiply the first column by s), so
//! det(A − λB) ∝ det P̃(x) is a **quartic in x = λ²** for any n, Ω and damping (the equations
//! are invariant under l → −l with u → −u). Its four roots x_k give the eight exponents
//! s = ±√x_k, and both signs share the null vector (Ũ, V, W) of P̃(x_k), taken as the cross
//! product of the best-conditioned pair of (normalised) rows. The eigenvector in the paper's
//! ordering (Eq 27) is `(sŨ, xŨ, V, sV, W, sW, xW, sxW)`.
//!
//! Ordering: modes 0–3 have s_k = √x_k with Re s ≥ 0 (growing towards +l), modes 4–7 are their
//! mirrors −s_k (decaying towards +l).

#![allow(clippy::needless_range_loop)] // index-heavy small dense numerics

use super::model::Coefficients;
use crate::numerics::complex::modulus;
use crate::numerics::{quartic, NumericsError, C64};

/// Exponents and eigenvectors: column j of Φ is `phi[j]`, with ĝ ∝ `phi[j]` e^{s\[j\] l}.
#[derive(Debug, Clone, Copy)]
pub struct Modes {
    /// The eight exponents s_j \[1/m\] (±s_k pairs, roots of the quartic in λ² = s²).
    pub s: [C64; 8],
    /// The eigenvectors: `phi[j]` is the state vector (û, û′, v̂, v̂′, ŵ, ŵ′, ŵ″, ŵ‴) of mode j, the paper's ordering of Eq (27).
    pub phi: [[C64; 8]; 8],
}

type P5 = [C64; 5];

/// The product of polynomials of degrees ≤ `da` and ≤ `db` (ascending coefficients,
/// da + db ≤ 4). The zero coefficients beyond the degrees are left out, so each product
/// coefficient is the same sum, in the same order, as over all five.
fn pmul(a: &P5, da: usize, b: &P5, db: usize) -> P5 {
    let mut c = [C64::new(0.0, 0.0); 5];
    for i in 0..=da {
        for j in 0..=db {
            c[i + j] += a[i] * b[j];
        }
    }
    c
}

fn psub(a: &P5, b: &P5) -> P5 {
    std::array::from_fn(|k| a[k] - b[k])
}

fn padd(a: &P5, b: &P5) -> P5 {
    std::array::from_fn(|k| a[k] + b[k])
}

fn lin(c0: C64, c1: C64) -> P5 {
    let z = C64::new(0.0, 0.0);
    [c0, c1, z, z, z]
}

/// The 3×3 matrix P̃(x) as polynomials in x (ascending coefficients).
fn ptilde(c: &Coefficients) -> [[P5; 3]; 3] {
    let z = C64::new(0.0, 0.0);
    [
        [lin(c.a11c, c.b12), lin(c.a14, z), lin(c.a16, z)],
        [lin(z, c.a14), lin(c.a33, c.b34), lin(c.a35, c.a37)],
        [lin(z, -c.a16), lin(-c.a35, -c.a37), [c.a55, c.a57, c.b58, z, z]],
    ]
}

/// Ascending coefficients of det P̃(x), a quartic. The entries of P̃ are linear in x except
/// the last (quadratic), and the first row's off-diagonal entries are constant.
pub fn characteristic_quartic(c: &Coefficients) -> P5 {
    let p = ptilde(c);
    let m0 = psub(&pmul(&p[1][1], 1, &p[2][2], 2), &pmul(&p[1][2], 1, &p[2][1], 1));
    let m1 = psub(&pmul(&p[1][0], 1, &p[2][2], 2), &pmul(&p[1][2], 1, &p[2][0], 1));
    let m2 = psub(&pmul(&p[1][0], 1, &p[2][1], 1), &pmul(&p[1][1], 1, &p[2][0], 1));
    padd(
        &psub(&pmul(&p[0][0], 1, &m0, 3), &pmul(&p[0][1], 0, &m1, 3)),
        &pmul(&p[0][2], 0, &m2, 2),
    )
}

fn cross(a: &[C64; 3], b: &[C64; 3]) -> [C64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm3(a: &[C64; 3]) -> f64 {
    (a[0].norm_sqr() + a[1].norm_sqr() + a[2].norm_sqr()).sqrt()
}

/// Below this size of the best cross product of term-scaled rows the null vector is chosen by
/// the residual of the unscaled matrix (see [`null_vector`]).
const NEAR_RANK_ONE: f64 = 1e-8;

/// Null vector (Ũ, V, W) of P̃(x), normalised to unit largest modulus: the cross product of the
/// best-conditioned pair of term-scaled rows, or, where P̃ is near rank one (every scaled
/// cross product below 1e-8), the candidate with the smallest unscaled residual.
pub fn null_vector(c: &Coefficients, x: C64) -> [C64; 3] {
    null_vector_of(&ptilde(c), x)
}

fn null_vector_of(p: &[[P5; 3]; 3], x: C64) -> [C64; 3] {
    let xa = x.norm();
    let mut rows = [[C64::new(0.0, 0.0); 3]; 3];
    let mut unscaled = rows;
    for (i, row) in rows.iter_mut().enumerate() {
        // Scale each row by the size of its terms (not of its value: a row that vanishes to
        // rounding at this root must stay negligible). Entries are of degree ≤ 2 in x.
        let mut nr = 0.0f64;
        for (j, e) in row.iter_mut().enumerate() {
            let q = &p[i][j];
            *e = q[0] + x * (q[1] + x * q[2]);
            unscaled[i][j] = *e;
            nr += q[0].l1_norm() + q[1].l1_norm() * xa + q[2].l1_norm() * xa * xa;
        }
        if nr > 0.0 {
            let inv = 1.0 / nr;
            for e in row.iter_mut() {
                *e *= inv;
            }
        }
    }
    let cands = [
        cross(&rows[0], &rows[1]),
        cross(&rows[0], &rows[2]),
        cross(&rows[1], &rows[2]),
    ];
    let norms = cands.map(|v| norm3(&v));
    let mut k = if norms[0] >= norms[1] && norms[0] >= norms[2] {
        0
    } else if norms[1] >= norms[2] {
        1
    } else {
        2
    };
    if norms[k] < NEAR_RANK_ONE {
        // The term-scaled rows are nearly parallel: P̃ is close to rank one, as at n = 0 for
        // ω → 0 and x → 0, where the axial and the circumferential direction are both nearly
        // null and the scaled cross products are rounding noise. The candidate with the
        // smallest residual of the unscaled matrix is the null vector.
        let residual = |v: &[C64; 3]| -> f64 {
            let n = v.iter().map(|z| z.l1_norm()).sum::<f64>();
            if n == 0.0 {
                return f64::INFINITY;
            }
            unscaled
                .iter()
                .map(|r| (r[0] * v[0] + r[1] * v[1] + r[2] * v[2]).l1_norm())
                .sum::<f64>()
                / n
        };
        let res = cands.map(|v| residual(&v));
        k = (0..3).min_by(|&a, &b| res[a].total_cmp(&res[b])).unwrap_or(k);
    }
    let best = cands[k];
    let m = best.iter().fold(0.0f64, |m, z| m.max(z.l1_norm()));
    if m > 0.0 {
        let inv = 1.0 / m;
        best.map(|z| z * inv)
    } else {
        best
    }
}

/// The four roots x_k = s_k² of the characteristic quartic ([`characteristic_quartic`]),
/// balanced: x = σ X with σ the geometric mean of the root moduli, so that the coefficients
/// in X are of comparable size whatever the units; then `numerics::quartic` (Ferrari,
/// Newton-polished and verified).
pub fn characteristic_roots(c: &Coefficients) -> Result<[C64; 4], NumericsError> {
    let q = characteristic_quartic(c);
    // σ = (|q0| / |q4|)^{1/4} by square roots (no hypot or powf).
    let sigma = (modulus(q[0]) / modulus(q[4])).sqrt().sqrt();
    let sigma = if sigma.is_finite() && sigma > 0.0 { sigma } else { 1.0 };
    let qs: P5 = std::array::from_fn(|k| q[k] * sigma.powi(k as i32));
    Ok(quartic::quartic_roots(&qs)?.map(|x| x * sigma))
}

/// The eight eigen-solutions at the given coefficients.
pub fn modes(c: &Coefficients) -> Result<Modes, NumericsError> {
    let xs = characteristic_roots(c)?;
    let mut s = [C64::new(0.0, 0.0); 8];
    let mut phi = [[C64::new(0.0, 0.0); 8]; 8];
    let p = ptilde(c);
    for (k, &x) in xs.iter().enumerate() {
        let [u, v, w] = null_vector_of(&p, x);
        let sk = crate::numerics::complex::sqrt(x);
        for (j, sj) in [(k, sk), (k + 4, -sk)] {
            s[j] = sj;
            phi[j] = [sj * u, x * u, v, sj * v, w, sj * w, x * w, sj * x * w];
        }
    }
    Ok(Modes { s, phi })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::belt::model::BeltModel;
    use crate::belt::test_support::fig13;

    /// Each mode satisfies (A + sB) φ = 0 with the full 8×8 matrices of Eqs (28)–(33).
    #[test]
    fn eigenpairs_satisfy_the_state_space_form() {
        let (b, sw) = fig13();
        for speed in [0.0, 60.0] {
            let m = BeltModel::new(&b, &sw, speed).unwrap();
            for n in [0.0, 1.0, -3.0, 12.0] {
                for f in [10.0, 87.0, 540.0, 1000.0] {
                    let c = m.coefficients(n, 2.0 * std::f64::consts::PI * f);
                    let md = modes(&c).unwrap();
                    let (a, bm) = crate::belt::transfer::state_matrices(&c);
                    for j in 0..8 {
                        let phi = md.phi[j];
                        let scale: f64 = (0..8)
                            .map(|i| {
                                (0..8)
                                    .map(|k| (a[i][k] * phi[k]).norm() + (bm[i][k] * md.s[j] * phi[k]).norm())
                                    .sum::<f64>()
                            })
                            .fold(0.0, f64::max);
                        for i in 0..8 {
                            // A g + B g' = 0 with g' = s g: (A + s B) φ = 0.
                            let r: C64 = (0..8).map(|k| (a[i][k] + md.s[j] * bm[i][k]) * phi[k]).sum();
                            assert!(r.norm() < 1e-9 * scale, "n={n} f={f} j={j} row {i}: {r} vs {scale}");
                        }
                    }
                }
            }
        }
    }
}
