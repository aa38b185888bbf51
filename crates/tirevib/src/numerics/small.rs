//! Fixed-size dense complex linear algebra on stack arrays: row-equilibrated Gaussian
//! elimination with partial pivoting. The stack-matrix type, products and the matrix
//! exponential live in [`super::expm`] and are re-exported here.
//!
//! For the 4×4 and 8×8 systems assembled per (wave number, frequency) by the semi-analytical
//! models, stack arrays avoid every allocation and are several times faster than a general
//! dense library call. Rows are equilibrated (divided by their largest modulus) before
//! elimination, so systems whose rows mix quantities of very different scales (displacements,
//! forces, third derivatives) are solved to the accuracy their conditioning allows.

#![allow(clippy::needless_range_loop)] // index-heavy small dense numerics

pub use super::expm::{expm, Mat};
#[cfg(test)]
pub use super::expm::{identity, matmul};
use super::{NumericsError, C64};

/// Solve `a x = b` for `K` right-hand sides (`b[k]` is column k); `a` and `b` are overwritten
/// (`b` holds the solutions). Fails when a pivot vanishes to working precision.
pub fn solve_multi<const N: usize, const K: usize>(a: &mut Mat<N>, b: &mut [[C64; N]; K]) -> Result<(), NumericsError> {
    solve_multi_pivots(a, b).map(|_| ())
}

/// [`solve_multi`], returning the pivot ratio min|u_kk| / max|u_kk| of the row-equilibrated
/// elimination: a cheap estimate of the inverse condition number (compare it with
/// [`pivot_ratio_limit`](super::diagnostics::pivot_ratio_limit)).
pub fn solve_multi_pivots<const N: usize, const K: usize>(
    a: &mut Mat<N>,
    b: &mut [[C64; N]; K],
) -> Result<f64, NumericsError> {
    let (mut pmin, mut pmax) = (f64::INFINITY, 0.0f64);
    // Row equilibration.
    for i in 0..N {
        let s = a[i].iter().fold(0.0f64, |m, z| m.max(z.re.abs().max(z.im.abs())));
        if s == 0.0 || !s.is_finite() {
            return Err(NumericsError::Singular { n: N });
        }
        let inv = 1.0 / s;
        for z in a[i].iter_mut() {
            *z *= inv;
        }
        for col in b.iter_mut() {
            col[i] *= inv;
        }
    }
    for k in 0..N {
        let (mut p, mut best) = (k, 0.0f64);
        for (i, row) in a.iter().enumerate().skip(k) {
            let v = row[k].norm_sqr();
            if v > best {
                best = v;
                p = i;
            }
        }
        if best.sqrt() < 1e-300 || !best.is_finite() {
            return Err(NumericsError::Singular { n: N });
        }
        pmin = pmin.min(best);
        pmax = pmax.max(best);
        if p != k {
            a.swap(p, k);
            for col in b.iter_mut() {
                col.swap(p, k);
            }
        }
        let inv = 1.0 / a[k][k];
        // Slices instead of indices (no bounds checks in the inner loop); the operations and
        // their order are those of the textbook loops.
        let (top, bottom) = a.split_at_mut(k + 1);
        let pivot = &top[k][k + 1..];
        for (off, row) in bottom.iter_mut().enumerate() {
            let i = k + 1 + off;
            let f = row[k] * inv;
            if f == C64::new(0.0, 0.0) {
                continue;
            }
            for (x, &t) in row[k + 1..].iter_mut().zip(pivot) {
                *x -= f * t;
            }
            for col in b.iter_mut() {
                let t = col[k];
                if t != C64::new(0.0, 0.0) {
                    col[i] -= f * t;
                }
            }
        }
    }
    for col in b.iter_mut() {
        for i in (0..N).rev() {
            let mut s = col[i];
            for (&aij, &xj) in a[i][i + 1..].iter().zip(&col[i + 1..]) {
                s -= aij * xj;
            }
            col[i] = s / a[i][i];
        }
        if col.iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
            return Err(NumericsError::Singular { n: N });
        }
    }
    // The pivots were compared by |u_kk|²; N = 0 has no pivot (ratio 1).
    Ok(if pmax > 0.0 { (pmin / pmax).sqrt() } else { 1.0 })
}

/// Solve `a x = b` (one right-hand side); `a` is overwritten, the solution is returned.
pub fn solve<const N: usize>(a: Mat<N>, b: [C64; N]) -> Result<[C64; N], NumericsError> {
    solve_pivots(a, b).map(|(x, _)| x)
}

/// [`solve`] and the pivot ratio of [`solve_multi_pivots`].
pub fn solve_pivots<const N: usize>(mut a: Mat<N>, b: [C64; N]) -> Result<([C64; N], f64), NumericsError> {
    let mut bb = [b];
    let ratio = solve_multi_pivots(&mut a, &mut bb)?;
    Ok((bb[0], ratio))
}

#[cfg(test)]
/// `a · x`.
pub fn matvec<const N: usize>(a: &Mat<N>, x: &[C64; N]) -> [C64; N] {
    std::array::from_fn(|i| (0..N).map(|j| a[i][j] * x[j]).sum())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> C64 {
        C64::new(re, im)
    }

    #[test]
    fn solves_badly_row_scaled_system() {
        let a: Mat<3> = [
            [c(1e12, 0.0), c(2e12, 1e12), c(0.0, 3e12)],
            [c(1e-6, 1e-6), c(0.0, 0.0), c(2e-6, 0.0)],
            [c(0.0, 1.0), c(1.0, 0.0), c(1.0, 1.0)],
        ];
        let x = [c(1.0, -2.0), c(0.5, 0.25), c(-3.0, 1.0)];
        let b = matvec(&a, &x);
        let got = solve(a, b).unwrap();
        for k in 0..3 {
            assert!((got[k] - x[k]).norm() < 1e-12, "{got:?}");
        }
    }

    #[test]
    fn singular_is_reported() {
        let a: Mat<2> = [[c(1.0, 0.0), c(2.0, 0.0)], [c(2.0, 0.0), c(4.0, 0.0)]];
        assert!(solve(a, [c(1.0, 0.0), c(0.0, 0.0)]).is_err());
    }
}
