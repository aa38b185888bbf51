//! An independent second formulation of the coupled response, for cross-checks: the explicit
//! 8×8 matrices A and B of Eqs (28)–(33) (as corrected in ERRATA), the transfer matrix
//! e^{−B⁻¹A Δl} along the belt (scaling and squaring), and the sidewall stiffness from its own
//! transfer matrix. No eigen-solution is used. Accurate while the growth e^{|s| b} stays
//! moderate (a few hundred Hz for the paper's tyre); the production solver is
//! [`super::response`].

#![allow(clippy::needless_range_loop)] // index-heavy small dense numerics

use super::junction::{edge_rows, load_jump, Component};
use super::model::{BeltModel, Coefficients};
use super::sidewall::{junction_stiffness, transfer_stiffness};
use super::BeltError;
use crate::numerics::small::{self, Mat};
use crate::numerics::C64;

/// A and B of A ĝ + B ĝ′ = 0 (Eq 26) for ĝ of Eq (27).
pub fn state_matrices(c: &Coefficients) -> (Mat<8>, Mat<8>) {
    let z = C64::new(0.0, 0.0);
    let one = C64::new(1.0, 0.0);
    let mut a = [[z; 8]; 8];
    let mut b = [[z; 8]; 8];
    a[0][0] = c.a11c;
    a[0][3] = c.a14;
    a[0][5] = c.a16;
    a[2][1] = c.a14;
    a[2][2] = c.a33;
    a[2][4] = c.a35;
    a[2][6] = c.a37;
    a[4][1] = -c.a16;
    a[4][2] = -c.a35;
    a[4][4] = c.a55;
    a[4][6] = c.a57;
    for (i, j) in [(1, 1), (3, 3), (5, 5), (6, 6), (7, 7)] {
        a[i][j] = one;
    }
    b[0][1] = c.b12;
    b[2][3] = c.b34;
    b[4][3] = -c.a37;
    b[4][7] = c.b58;
    for (i, j) in [(1, 0), (3, 2), (5, 4), (6, 5), (7, 6)] {
        b[i][j] = -one;
    }
    (a, b)
}

/// The state ĝ at `l_r` by transfer matrices, for a unit force in direction `force` at `l_d`.
pub fn transfer_state(
    model: &BeltModel,
    omega: f64,
    n: i64,
    force: Component,
    l_d: f64,
    l_r: f64,
) -> Result<[C64; 8], BeltError> {
    let err = |source| BeltError::Solve {
        n,
        f_hz: omega / std::f64::consts::TAU,
        source,
    };
    let nf = n as f64;
    let c = model.coefficients(nf, omega);
    let (a, b) = state_matrices(&c);
    let mut binv = b;
    let mut cols: [[C64; 8]; 8] = small::identity::<8>();
    small::solve_multi(&mut binv, &mut cols).map_err(err)?;
    // cols[k] is column k of B⁻¹.
    let mut m: Mat<8> = [[C64::new(0.0, 0.0); 8]; 8];
    for i in 0..8 {
        for j in 0..8 {
            m[i][j] = -(0..8).map(|k| cols[k][i] * a[k][j]).sum::<C64>();
        }
    }
    // Balance: g̃ = D g with D = diag(1, L, 1, L, 1, L, L², L³).
    let kb = (c.a55 / c.b58)
        .norm()
        .powf(0.25)
        .max((c.a57 / c.b58).norm().sqrt())
        .max(1.0 / model.belt.width);
    let len = 1.0 / kb;
    let d = [1.0, len, 1.0, len, 1.0, len, len * len, len * len * len];
    let mt: Mat<8> = std::array::from_fn(|i| std::array::from_fn(|j| m[i][j] * d[i] / d[j]));
    let prop = |dl: f64| -> Mat<8> {
        let x: Mat<8> = std::array::from_fn(|i| std::array::from_fn(|j| mt[i][j] * dl));
        small::expm(&x)
    };
    let half = 0.5 * model.belt.width;
    let e1 = prop(l_d + half);
    let e2 = prop(half - l_d);
    let k = junction_stiffness(
        &model.sidewall,
        &transfer_stiffness(&model.sidewall, omega).map_err(err)?,
    );
    let kt = model.sidewall.k_theta;
    let jump = load_jump(&c, &model.belt, force);
    let jt: [C64; 8] = std::array::from_fn(|i| jump[i] * d[i]);
    // Edge rows act on g = D⁻¹ g̃.
    let scale_rows = |rows: [[C64; 8]; 4]| -> [[C64; 8]; 4] { rows.map(|r| std::array::from_fn(|j| r[j] / d[j])) };
    let rm = scale_rows(edge_rows(&model.belt, &c, nf, &k, kt, -1.0));
    let rp = scale_rows(edge_rows(&model.belt, &c, nf, &k, kt, 1.0));
    let e21 = small::matmul(&e2, &e1);
    let e2j = small::matvec(&e2, &jt);
    let mut sys: Mat<8> = [[C64::new(0.0, 0.0); 8]; 8];
    let mut rhs = [C64::new(0.0, 0.0); 8];
    for r in 0..4 {
        sys[r] = rm[r];
        for j in 0..8 {
            sys[4 + r][j] = (0..8).map(|k| rp[r][k] * e21[k][j]).sum();
        }
        rhs[4 + r] = -(0..8).map(|k| rp[r][k] * e2j[k]).sum::<C64>();
    }
    let g0 = small::solve(sys, rhs).map_err(err)?;
    let gt = if l_r < l_d {
        small::matvec(&prop(l_r + half), &g0)
    } else {
        let gd: [C64; 8] = std::array::from_fn(|i| small::matvec(&e1, &g0)[i] + jt[i]);
        small::matvec(&prop(l_r - l_d), &gd)
    };
    Ok(std::array::from_fn(|i| gt[i] / d[i]))
}
