//! Rayleigh–Ritz discretisation with integrated Legendre polynomials.
//!
//! On t = ξ/ℓ ∈ [−1, 1], U and V use {1, ∫p̂_0, ∫p̂_1, …} and W uses
//! {1, t, ∬p̂_0, ∬p̂_1, …} up to polynomial degree `order` (p̂_j = √((2j+1)/2) P_j, the
//! orthonormal Legendre polynomials), so the highest derivative of each field in the energy is
//! orthonormal and the stiffness stays well scaled. No function is constrained at the edges:
//! free edges are natural conditions. Every basis function has a pure parity, so the
//! symmetric class (W, V even, U odd) and the antisymmetric class (W, V odd, U even) are
//! assembled separately. Integrals by Gauss–Legendre quadrature, exact for these polynomials.

use super::energy::{Nondim, IU, IU1, IV, IV1, IW, IW1, IW2, NS};
use crate::labels::Parity;
use crate::numerics::legendre::{antiderivative, eval_series, gauss_legendre, legendre_table};
use crate::numerics::C64;
use faer::Mat;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Field {
    U,
    V,
    W,
}

/// One basis function: its field and its Legendre coefficients in t.
struct Shape {
    field: Field,
    coef: Vec<f64>,
}

/// The basis of one parity class up to polynomial degree `order` (≥ 3).
fn basis(order: usize, parity: Parity) -> Vec<Shape> {
    let even_wv = parity == Parity::Symmetric;
    let mut out = Vec::new();
    let unit = |j: usize| {
        let mut c = vec![0.0; j + 1];
        c[j] = ((2 * j + 1) as f64 / 2.0).sqrt();
        c
    };
    for field in [Field::U, Field::V, Field::W] {
        let want_even = match field {
            Field::U => !even_wv,
            _ => even_wv,
        };
        for k in 0..=order {
            if (k % 2 == 0) != want_even {
                continue;
            }
            let coef = match (field, k) {
                (_, 0) => vec![1.0],
                (Field::W, 1) => vec![0.0, 1.0],
                (Field::W, _) => antiderivative(&antiderivative(&unit(k - 2))),
                (_, _) => antiderivative(&unit(k - 1)),
            };
            out.push(Shape { field, coef });
        }
    }
    out
}

/// Local vectors s = (U, U′, V, V′, W, W′, W″) (′ = d/dξ) of every basis function at t.
fn strain_vectors(shapes: &[Shape], order: usize, t: f64, half_length: f64) -> Vec<[f64; NS]> {
    let tab = legendre_table(order + 1, t);
    let l = half_length;
    shapes
        .iter()
        .map(|s| {
            let mut v = [0.0; NS];
            let f0 = eval_series(&s.coef, &tab, 0);
            let f1 = eval_series(&s.coef, &tab, 1) / l;
            match s.field {
                Field::U => {
                    v[IU] = f0;
                    v[IU1] = f1;
                }
                Field::V => {
                    v[IV] = f0;
                    v[IV1] = f1;
                }
                Field::W => {
                    v[IW] = f0;
                    v[IW1] = f1;
                    v[IW2] = eval_series(&s.coef, &tab, 2) / (l * l);
                }
            }
            v
        })
        .collect()
}

/// Stiffness K, mass M and gyroscopic G of one parity class: K q − ω̄² M q − ω̄ G q = 0.
pub struct System {
    /// Stiffness K.
    pub k: Mat<f64>,
    /// Mass M.
    pub m: Mat<f64>,
    /// Gyroscopic G (from the spin).
    pub g: Mat<f64>,
    /// The strain-energy part of K (no pre-stress, foundation or centrifugal terms).
    pub strain: Mat<f64>,
    /// Field of each unknown: 0 = U, 1 = V, 2 = W (M has no coupling between fields).
    pub field: Vec<usize>,
}

impl System {
    /// Q(ω̄) = K − ω̄²M − ω̄G.
    pub fn q_of(&self, w: C64) -> Mat<C64> {
        let nb = self.k.nrows();
        Mat::<C64>::from_fn(nb, nb, |i, j| {
            C64::from(self.k[(i, j)]) - w * w * self.m[(i, j)] - w * self.g[(i, j)]
        })
    }
}

/// Assemble the Ritz matrices of circumferential number `n`, degree `order`, one parity.
pub fn assemble(nd: &Nondim, n: u32, order: usize, parity: Parity) -> System {
    let shapes = basis(order, parity);
    let nb = shapes.len();
    let d = nd.energy_matrix(n);
    let de = nd.strain_matrix(n);
    let l = nd.half_length;
    let (x, w) = gauss_legendre(order + 3);
    let mut k = Mat::<f64>::zeros(nb, nb);
    let mut m = Mat::<f64>::zeros(nb, nb);
    let mut g = Mat::<f64>::zeros(nb, nb);
    let mut strain = Mat::<f64>::zeros(nb, nb);
    let two_speed = 2.0 * nd.speed;
    let mut ds = vec![[0.0; NS]; nb];
    let mut des = vec![[0.0; NS]; nb];
    let apply = |dm: &[[f64; NS]; NS], s: &[[f64; NS]], out: &mut [[f64; NS]]| {
        for (o, sj) in out.iter_mut().zip(s) {
            for (r, drow) in o.iter_mut().zip(dm) {
                *r = drow.iter().zip(sj).map(|(a, b)| a * b).sum();
            }
        }
    };
    for (t, wq) in x.iter().zip(&w) {
        let s = strain_vectors(&shapes, order, *t, l);
        let wl = wq * l;
        apply(&d, &s, &mut ds);
        apply(&de, &s, &mut des);
        for i in 0..nb {
            let si = &s[i];
            for j in 0..nb {
                let sj = &s[j];
                let kij: f64 = si.iter().zip(&ds[j]).map(|(a, b)| a * b).sum();
                k[(i, j)] += wl * kij;
                strain[(i, j)] += wl * si.iter().zip(&des[j]).map(|(a, b)| a * b).sum::<f64>();
                m[(i, j)] += wl * (si[IU] * sj[IU] + si[IV] * sj[IV] + si[IW] * sj[IW]);
                g[(i, j)] += wl * two_speed * (si[IV] * sj[IW] + si[IW] * sj[IV]);
            }
        }
    }
    let c = nd.follower();
    if c != 0.0 {
        // Paper form with N_x,i ≠ 0: −n_x [Û U′ + V̂ V′ + Ŵ W′] at ξ = ±ℓ (row = test).
        for (sign, t) in [(1.0, 1.0), (-1.0, -1.0)] {
            let s = strain_vectors(&shapes, order, t, l);
            for i in 0..nb {
                for j in 0..nb {
                    let b = s[i][IU] * s[j][IU1] + s[i][IV] * s[j][IV1] + s[i][IW] * s[j][IW1];
                    k[(i, j)] -= sign * c * b;
                }
            }
        }
    }
    let field = shapes
        .iter()
        .map(|s| match s.field {
            Field::U => 0,
            Field::V => 1,
            Field::W => 2,
        })
        .collect();
    System { k, m, g, strain, field }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shell::{EdgeConditions, ShellParams};

    #[test]
    fn basis_has_pure_parity_and_full_degree() {
        for parity in [Parity::Symmetric, Parity::Antisymmetric] {
            let shapes = basis(9, parity);
            // Degree 0..=9 per field = 10 functions, half in each class (5 each).
            assert_eq!(shapes.len(), 15);
            for s in &shapes {
                let t = 0.37;
                let a = eval_series(&s.coef, &legendre_table(s.coef.len(), t), 0);
                let b = eval_series(&s.coef, &legendre_table(s.coef.len(), -t), 0);
                let even = !matches!(
                    (s.field, parity),
                    (Field::U, Parity::Symmetric) | (Field::W | Field::V, Parity::Antisymmetric)
                );
                if even {
                    assert!((a - b).abs() < 1e-14 * a.abs().max(1.0));
                } else {
                    assert!((a + b).abs() < 1e-14 * a.abs().max(1.0));
                }
            }
        }
    }

    #[test]
    fn matrices_are_symmetric_unless_follower_load() {
        let mut p = ShellParams {
            radius: 0.1,
            thickness: 0.002,
            length: 0.2,
            poisson_ratio: 0.45,
            density: 1452.0,
            youngs_modulus: 0.45e9,
            foundation_radial: 1e5,
            foundation_tangential: 1e4,
            pressure: 1e4,
            axial_tension: 500.0,
            edge_conditions: EdgeConditions::Natural,
            theory: Default::default(),
        };
        let asym = |m: &Mat<f64>| {
            let mut a: f64 = 0.0;
            let mut s: f64 = 0.0;
            for i in 0..m.nrows() {
                for j in 0..m.ncols() {
                    a = a.max((m[(i, j)] - m[(j, i)]).abs());
                    s = s.max(m[(i, j)].abs());
                }
            }
            a / s
        };
        let sys = assemble(&Nondim::new(&p, 100.0), 3, 12, Parity::Symmetric);
        assert!(asym(&sys.k) < 1e-14 && asym(&sys.m) < 1e-14 && asym(&sys.g) < 1e-14);
        p.edge_conditions = EdgeConditions::Paper;
        let sys = assemble(&Nondim::new(&p, 100.0), 3, 12, Parity::Symmetric);
        assert!(asym(&sys.k) > 1e-8);
    }
}
