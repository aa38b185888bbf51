//! Small dense complex linear algebra through `faer`.
//!
//! Matrices are `faer::Mat<C64>`. These wrappers turn faer's results into the crate's error
//! type and add the few derived quantities the models need (null vectors with a conditioning
//! measure). Hot loops may call faer
//! directly with preallocated buffers.

use super::{NumericsError, C64};
use faer::Mat;

/// Build an `n × m` matrix from a row-major closure.
pub fn mat_from_fn(n: usize, m: usize, f: impl Fn(usize, usize) -> C64) -> Mat<C64> {
    Mat::from_fn(n, m, f)
}

#[cfg(test)]
/// Solve `A x = b` (LU with partial pivoting). Returns an error if the result is not finite
/// (A singular to working precision).
pub fn solve(a: &Mat<C64>, b: &[C64]) -> Result<Vec<C64>, NumericsError> {
    use faer::linalg::solvers::Solve;
    let n = a.nrows();
    let rhs = Mat::from_fn(n, 1, |i, _| b[i]);
    let x = a.partial_piv_lu().solve(&rhs);
    let out: Vec<C64> = (0..n).map(|i| x[(i, 0)]).collect();
    if out.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
        Ok(out)
    } else {
        Err(NumericsError::Singular { n })
    }
}

/// Determinant.
pub fn det(a: &Mat<C64>) -> C64 {
    a.determinant()
}

/// A unit null vector of a (nearly) singular square matrix, from the SVD: the right singular
/// vector of the smallest singular value. Also returns σ_min / σ_max, which is ~ε for an exact
/// null space and measures how singular the matrix really is.
pub fn null_vector(a: &Mat<C64>) -> Result<(Vec<C64>, f64), NumericsError> {
    null_vector_with_gap(a).map(|(v, cond, _)| (v, cond))
}

/// [`null_vector`] and σ_{n−1}/σ_max, the second-smallest singular value relative to the
/// largest: small when the null space is (nearly) two-dimensional, so that the null vector is
/// not determined (1 for a 1×1 matrix, 0 for a zero matrix).
pub fn null_vector_with_gap(a: &Mat<C64>) -> Result<(Vec<C64>, f64, f64), NumericsError> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::svd::{self, ComputeSvdVectors};
    let (m, n) = a.shape();
    // faer's `Mat::svd` without the left singular vectors, which are not needed here.
    let par = faer::get_global_parallelism();
    let mut s = faer::diag::Diag::<C64>::zeros(m.min(n));
    let mut v = Mat::<C64>::zeros(n, n);
    let scratch = svd::svd_scratch::<C64>(
        m,
        n,
        ComputeSvdVectors::No,
        ComputeSvdVectors::Full,
        par,
        Default::default(),
    );
    svd::svd(
        a.as_ref(),
        s.as_mut(),
        None,
        Some(v.as_mut()),
        par,
        MemStack::new(&mut MemBuffer::new(scratch)),
        Default::default(),
    )
    .map_err(|_| NumericsError::EigenFailed { n })?;
    let s = s.column_vector();
    let smax = s[0].re;
    let smin = s[n - 1].re;
    let snext = if n >= 2 { s[n - 2].re } else { smax };
    let out = (0..n).map(|i| v[(i, n - 1)]).collect();
    let rel = |x: f64| if smax > 0.0 { x / smax } else { 0.0 };
    Ok((out, rel(smin), rel(snext)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> C64 {
        C64::new(re, im)
    }

    #[test]
    fn solve_and_det_of_a_known_system() {
        let a = mat_from_fn(3, 3, |i, j| match (i, j) {
            (0, 0) => c(2.0, 0.0),
            (0, 1) => c(0.0, 1.0),
            (1, 1) => c(3.0, -1.0),
            (2, 0) => c(1.0, 0.0),
            (2, 2) => c(4.0, 0.0),
            _ => c(0.0, 0.0),
        });
        let x = [c(1.0, 1.0), c(-2.0, 0.5), c(0.0, 3.0)];
        let b: Vec<C64> = (0..3).map(|i| (0..3).map(|j| a[(i, j)] * x[j]).sum()).collect();
        let got = solve(&a, &b).unwrap();
        for (g, e) in got.iter().zip(&x) {
            assert!((g - e).norm() < 1e-13);
        }
        // det by cofactor expansion along row 0: 2*(3-i)*4 - i*(0*4 - 0*1) = 24 - 8i
        assert!((det(&a) - c(24.0, -8.0)).norm() < 1e-12);
    }

    #[test]
    fn null_vector_of_rank_deficient_matrix() {
        // Rows: r0, r1, r0 + 2 r1  => null vector orthogonal to r0, r1.
        let r0 = [c(1.0, 0.0), c(2.0, 1.0), c(0.0, -1.0)];
        let r1 = [c(0.0, 1.0), c(1.0, 0.0), c(3.0, 0.0)];
        let a = mat_from_fn(3, 3, |i, j| match i {
            0 => r0[j],
            1 => r1[j],
            _ => r0[j] + r1[j] * 2.0,
        });
        let (v, cond) = null_vector(&a).unwrap();
        assert!(cond < 1e-14);
        for i in 0..3 {
            let r: C64 = (0..3).map(|j| a[(i, j)] * v[j]).sum();
            assert!(r.norm() < 1e-13);
        }
        let nrm: f64 = v.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
        assert!((nrm - 1.0).abs() < 1e-14);
    }

    /// Without the left singular vectors, the right ones and the singular values are those of
    /// faer's full `Mat::svd`, bit for bit (the shell's mode shapes rely on it staying so).
    #[test]
    fn null_vector_and_gap_are_those_of_the_full_svd() {
        for k in 0..4 {
            let a = mat_from_fn(4, 4, |i, j| {
                let t = (1 + i + 4 * j + 16 * k) as f64;
                c((0.7 * t).sin(), (1.3 * t).cos()) * if k == 3 && i == 3 { 1e-9 } else { 1.0 }
            });
            let (v, cond, gap) = null_vector_with_gap(&a).unwrap();
            let svd = a.svd().unwrap();
            let s = svd.S().column_vector();
            let bits = |z: C64| (z.re.to_bits(), z.im.to_bits());
            assert_eq!(
                v.iter().map(|&z| bits(z)).collect::<Vec<_>>(),
                (0..4).map(|i| bits(svd.V()[(i, 3)])).collect::<Vec<_>>()
            );
            assert_eq!(cond.to_bits(), (s[3].re / s[0].re).to_bits());
            assert_eq!(gap.to_bits(), (s[2].re / s[0].re).to_bits());
        }
    }
}
