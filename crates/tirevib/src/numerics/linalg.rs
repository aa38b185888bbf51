//! Small dense complex linear algebra through `faer`, and one fixed-size routine of our own.
//!
//! Matrices are `faer::Mat<C64>`. These wrappers turn faer's results into the crate's error
//! type and add the few derived quantities the models need (null vectors with a conditioning
//! measure). Hot loops may call faer
//! directly with preallocated buffers. The null vector of a 4×4 matrix (one per shell mode
//! shape) is [`null_vector_with_gap4`], a one-sided Jacobi SVD on stack arrays: faer's general
//! SVD sets up its workspace per call and costs three times as much at that size.

use super::{NumericsError, C64, ZERO};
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

/// Sweeps of [`null_vector_with_gap4`] before it gives up (4×4 matrices need about six).
const JACOBI_SWEEPS: usize = 40;

/// [`null_vector_with_gap`] of a 4×4 matrix (rows `a[i]`), by one-sided (Hestenes) Jacobi:
/// the columns of A V are made orthogonal by plane rotations, V accumulating them; the column
/// norms are then the singular values and V's columns the right singular vectors. Returns the
/// unit right singular vector of the smallest singular value, σ_min/σ_max and
/// σ_{n−1}/σ_max (0 for a zero matrix; NaN for non-finite entries, which no rotation touches).
///
/// Fixed-size and free of allocations: for the shell's 4×4 boundary matrices (one per mode
/// shape) about a third of the work of faer's general SVD, which is made for large matrices,
/// and as accurate (one-sided Jacobi determines even small singular values to high relative
/// accuracy); tested against it.
pub fn null_vector_with_gap4(a: &[[C64; 4]; 4]) -> Result<([C64; 4], f64, f64), NumericsError> {
    // col[j] is column j of A V, v[j] column j of V.
    let mut col: [[C64; 4]; 4] = std::array::from_fn(|j| std::array::from_fn(|i| a[i][j]));
    let mut v: [[C64; 4]; 4] =
        std::array::from_fn(|j| std::array::from_fn(|i| if i == j { C64::new(1.0, 0.0) } else { ZERO }));
    let norm2 = |x: &[C64; 4]| x.iter().map(|z| z.norm_sqr()).sum::<f64>();
    let mut converged = false;
    // The largest |γ|/√(αβ) of the last sweep (the columns' remaining non-orthogonality).
    let mut worst = 0.0f64;
    for _ in 0..JACOBI_SWEEPS {
        let mut rotated = false;
        worst = 0.0;
        for p in 0..3 {
            for q in p + 1..4 {
                let (alpha, beta) = (norm2(&col[p]), norm2(&col[q]));
                let gamma: C64 = (0..4).map(|i| col[p][i].conj() * col[q][i]).sum();
                let g = gamma.norm();
                // Orthogonal to working precision, or a column that is zero to working precision
                // (its squared norm underflows: orthogonal to every other), or non-finite: no
                // rotation.
                if alpha == 0.0 || beta == 0.0 || !(g > 4.0 * f64::EPSILON * (alpha * beta).sqrt()) {
                    continue;
                }
                // Column q times conj(γ)/|γ| makes the pair's inner product |γ|, real; then the
                // real rotation (c, s) with t = s/c the smaller root of t² + 2ζt − 1 = 0.
                let phase = (gamma / g).conj();
                let zeta = (beta - alpha) / (2.0 * g);
                let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                if t == 0.0 {
                    // A rotation below the resolution of the columns (|ζ| overflows).
                    continue;
                }
                worst = worst.max(g / (alpha * beta).sqrt());
                rotated = true;
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = c * t;
                for x in [&mut col, &mut v] {
                    for i in 0..4 {
                        let (xp, xq) = (x[p][i], x[q][i] * phase);
                        x[p][i] = xp * c - xq * s;
                        x[q][i] = xp * s + xq * c;
                    }
                }
            }
        }
        if !rotated {
            converged = true;
            break;
        }
    }
    // Rotations can go on in the round-off of the inner products (a pair whose |γ| stays
    // about 4ε √(αβ)); columns orthogonal to 1e-12 are converged for every use here.
    if !converged && !(worst <= 1e-12) {
        return Err(NumericsError::EigenFailed { n: 4 });
    }
    let sigma = col.map(|x| norm2(&x).sqrt());
    if sigma.iter().any(|x| !x.is_finite()) {
        return Ok((v[3], f64::NAN, f64::NAN));
    }
    let mut order = [0, 1, 2, 3];
    order.sort_by(|&i, &j| sigma[j].total_cmp(&sigma[i]));
    let (smax, snext, smin) = (sigma[order[0]], sigma[order[2]], sigma[order[3]]);
    let rel = |x: f64| if smax > 0.0 { x / smax } else { 0.0 };
    Ok((v[order[3]], rel(smin), rel(snext)))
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

    /// The 4×4 Jacobi form against faer's SVD: pseudo-random matrices, nearly singular ones
    /// (a column replaced by a combination of the others plus 1e-13 of noise), ones with a
    /// nearly two-dimensional null space, and the zero matrix. The null vectors agree up to
    /// their phase where the gap determines them, and the ratios of singular values agree.
    #[test]
    fn jacobi_null_vector_matches_faers_svd() {
        let mut next = crate::numerics::test_sequence(0x9e37_79b9_7f4a_7c15u64);
        for case in 0..300usize {
            let scale = 10f64.powi((case % 5) as i32 - 2);
            let mut a = [[c(0.0, 0.0); 4]; 4];
            for row in a.iter_mut() {
                for z in row.iter_mut() {
                    *z = c(next(), next()) * scale;
                }
            }
            // 0: generic; 1: column 3, 2: columns 2 and 3 a combination of columns 0 and 1 up
            // to 1e-13 (one, or two, nearly null directions).
            let deficient = case % 3;
            for k in 4 - deficient..4 {
                let w = [c(next(), next()), c(next(), next())];
                for row in a.iter_mut() {
                    row[k] = row[0] * w[0] + row[1] * w[1] + c(next(), next()) * (1e-13 * scale);
                }
            }
            let (v, cond, gap) = null_vector_with_gap4(&a).unwrap();
            let (vf, condf, gapf) = null_vector_with_gap(&mat_from_fn(4, 4, |i, j| a[i][j])).unwrap();
            assert!(
                (gap - gapf).abs() <= 1e-12 * gapf.max(1e-3),
                "case {case}: gap {gap} vs {gapf}"
            );
            assert!(
                (cond - condf).abs() <= 1e-12 * condf.max(1e-3),
                "case {case}: cond {cond} vs {condf}"
            );
            if gapf > 1e-6 {
                let overlap: C64 = (0..4).map(|i| v[i].conj() * vf[i]).sum();
                assert!((overlap.norm() - 1.0).abs() < 1e-12, "case {case}: {overlap}");
                // A null vector: |A v| is σ_min.
                let smax = (0..4)
                    .map(|i| (0..4).map(|j| a[i][j].norm_sqr()).sum::<f64>())
                    .sum::<f64>()
                    .sqrt();
                let av: f64 = (0..4)
                    .map(|i| (0..4).map(|j| a[i][j] * v[j]).sum::<C64>().norm_sqr())
                    .sum::<f64>()
                    .sqrt();
                assert!(av <= 1e-12 * smax + 2.0 * cond * smax, "case {case}: |Av| {av}");
            }
        }
        // A decoupled boundary matrix of the shell (n = 0, μ = 0) whose near-null combination
        // leaves entries of 1e-300: that column's squared norm underflows, it counts as zero
        // (before, the rotations went on without effect and the SVD failed).
        let z = c(0.0, 0.0);
        let decoupled = [
            [z, z, z, c(-1.9955173226016843e-255, -1.0)],
            [
                c(-1.0, 5.716564457991615e-301),
                z,
                c(0.7071067812279154, -7.76100442015482e-300),
                z,
            ],
            [
                c(-1.0, 6.039327123759985e-301),
                z,
                c(0.7071067812279154, -9.039079366906593e-300),
                z,
            ],
            [z, c(1.0, -6.13272359381566e-250), z, z],
        ];
        let (v, cond, gap) = null_vector_with_gap4(&decoupled).unwrap();
        let (vf, condf, gapf) = null_vector_with_gap(&mat_from_fn(4, 4, |i, j| decoupled[i][j])).unwrap();
        assert!(
            cond <= 1e-15 && condf <= 1e-15 && (gap - gapf).abs() <= 1e-12,
            "{cond} {gap} vs {condf} {gapf}"
        );
        let overlap: C64 = (0..4).map(|i| v[i].conj() * vf[i]).sum();
        assert!((overlap.norm() - 1.0).abs() < 1e-12, "{overlap}");
        let (v, cond, gap) = null_vector_with_gap4(&[[c(0.0, 0.0); 4]; 4]).unwrap();
        assert_eq!((cond, gap), (0.0, 0.0));
        assert!((v.iter().map(|z| z.norm_sqr()).sum::<f64>() - 1.0).abs() < 1e-15);
        let mut nan = [[c(1.0, 0.0); 4]; 4];
        nan[2][1] = c(f64::NAN, 0.0);
        let (_, cond, gap) = null_vector_with_gap4(&nan).unwrap();
        assert!(cond.is_nan() && gap.is_nan());
    }

    /// Without the left singular vectors, the right ones and the singular values are those of
    /// faer's full `Mat::svd`, bit for bit (the rolling model's mode shapes rely on it).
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
