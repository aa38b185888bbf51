//! Exponential of a small dense complex matrix, and the second additive compound of a matrix.
//!
//! * [`expm`] — scaling and squaring with a Taylor polynomial: the matrix is scaled by 2^{-s}
//!   so that its 1-norm is at most 1/2, the degree-18 Taylor polynomial is summed (truncation
//!   error below 0.5^19/19! ≈ 2·10^{-23} relative), and the result is squared s times.
//!   For the 4×4 and 6×6 matrices of the ODE models this is accurate to a few ulps of the
//!   largest entry and needs no eigenvalues, so it stays valid at multiple eigenvalues.
//! * [`compound2`] — the second additive compound A^{\[2\]} of an N×N matrix, of size
//!   N(N−1)/2: if Y' = A Y then every 2×2 minor of Y obeys m' = A^{\[2\]} m, hence
//!   C₂(e^{A t}) = e^{A^{\[2\]} t}. Computing a 2×2 minor of e^{A t} as an entry of
//!   e^{A^{\[2\]} t} avoids the cancellation of forming the minor from exponentially large
//!   entries (the compound-matrix method of stiff boundary-value problems).

use super::C64;

/// Row-major `N × N` complex matrix.
pub type Mat<const N: usize> = [[C64; N]; N];

fn zero<const N: usize>() -> Mat<N> {
    [[C64::new(0.0, 0.0); N]; N]
}

/// The identity matrix.
pub fn identity<const N: usize>() -> Mat<N> {
    let mut m = zero::<N>();
    for (k, row) in m.iter_mut().enumerate() {
        row[k] = C64::new(1.0, 0.0);
    }
    m
}

/// Matrix product `a b`.
pub fn matmul<const N: usize>(a: &Mat<N>, b: &Mat<N>) -> Mat<N> {
    let mut c = zero::<N>();
    for i in 0..N {
        for k in 0..N {
            let aik = a[i][k];
            if aik == C64::new(0.0, 0.0) {
                continue;
            }
            for j in 0..N {
                c[i][j] += aik * b[k][j];
            }
        }
    }
    c
}

fn norm1<const N: usize>(a: &Mat<N>) -> f64 {
    (0..N)
        .map(|j| (0..N).map(|i| a[i][j].norm()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// e^{A}: scaling and squaring with a degree-18 Taylor polynomial (see the module docs).
/// Non-finite input gives non-finite output (callers check).
pub fn expm<const N: usize>(a: &Mat<N>) -> Mat<N> {
    const DEGREE: usize = 18;
    let nrm = norm1(a);
    let s = if nrm > 0.5 && nrm.is_finite() {
        (nrm / 0.5).log2().ceil() as i32
    } else {
        0
    };
    let scale = 0.5f64.powi(s);
    let mut x = *a;
    for row in x.iter_mut() {
        for v in row.iter_mut() {
            *v *= scale;
        }
    }
    // Horner: I + X(I + X/2 (I + X/3 (…))).
    let mut e = identity::<N>();
    for k in (1..=DEGREE).rev() {
        let mut t = matmul(&x, &e);
        let inv = 1.0 / k as f64;
        for (i, row) in t.iter_mut().enumerate() {
            for v in row.iter_mut() {
                *v *= inv;
            }
            row[i] += C64::new(1.0, 0.0);
        }
        e = t;
    }
    for _ in 0..s {
        e = matmul(&e, &e);
    }
    e
}

/// Index of the pair `(i, j)`, `i < j`, in the lexicographic order of the pairs of `0..n`.
pub fn pair_index(n: usize, i: usize, j: usize) -> usize {
    debug_assert!(i < j && j < n);
    i * n - i * (i + 1) / 2 + (j - i - 1)
}

/// The second additive compound A^{\[2\]} of a 4×4 matrix (a 6×6 matrix on the pairs
/// (0,1), (0,2), (0,3), (1,2), (1,3), (2,3)): column (k,l) is (A e_k) ∧ e_l + e_k ∧ (A e_l).
pub fn compound2(a: &Mat<4>) -> Mat<6> {
    const N: usize = 4;
    let mut c = zero::<6>();
    // e_m ∧ e_n as (sign, pair index), or None when m = n.
    let wedge = |m: usize, n: usize| -> Option<(f64, usize)> {
        use std::cmp::Ordering::*;
        match m.cmp(&n) {
            Less => Some((1.0, pair_index(N, m, n))),
            Greater => Some((-1.0, pair_index(N, n, m))),
            Equal => None,
        }
    };
    for k in 0..N {
        for l in k + 1..N {
            let col = pair_index(N, k, l);
            for (m, am) in a.iter().enumerate() {
                if let Some((s, row)) = wedge(m, l) {
                    c[row][col] += am[k] * s;
                }
                if let Some((s, row)) = wedge(k, m) {
                    c[row][col] += am[l] * s;
                }
            }
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> C64 {
        C64::new(re, im)
    }

    #[test]
    fn exponential_of_a_diagonalisable_matrix() {
        // A = P diag(λ) P⁻¹ with P = [[1, 1], [0, 1]].
        let (l1, l2) = (c(3.0, 2.0), c(-7.0, 0.5));
        let a: Mat<2> = [[l1, l2 - l1], [c(0.0, 0.0), l2]];
        let e = expm(&a);
        let (e1, e2) = (l1.exp(), l2.exp());
        let want = [[e1, e2 - e1], [c(0.0, 0.0), e2]];
        for i in 0..2 {
            for j in 0..2 {
                assert!((e[i][j] - want[i][j]).norm() <= 1e-13 * e1.norm(), "{i}{j}");
            }
        }
    }

    #[test]
    fn exponential_of_a_jordan_block() {
        // e^{t [[λ, 1], [0, λ]]} = e^{λt} [[1, t], [0, 1]]: valid at a double eigenvalue.
        let l = c(-1.5, 4.0);
        let t = 2.5;
        let a: Mat<2> = [[l * t, c(t, 0.0)], [c(0.0, 0.0), l * t]];
        let e = expm(&a);
        let el = (l * t).exp();
        assert!((e[0][0] - el).norm() < 1e-14);
        assert!((e[0][1] - el * t).norm() < 1e-14);
        assert!(e[1][0].norm() < 1e-16);
    }

    #[test]
    fn compound_exponential_gives_the_minors() {
        let a: Mat<4> = std::array::from_fn(|i| {
            std::array::from_fn(|j| c((i * 4 + j) as f64 * 0.1 - 0.7, (j as f64 - i as f64) * 0.3))
        });
        let e = expm(&a);
        let e2 = expm(&compound2(&a));
        for i in 0..4 {
            for j in i + 1..4 {
                for k in 0..4 {
                    for l in k + 1..4 {
                        let minor = e[i][k] * e[j][l] - e[i][l] * e[j][k];
                        let got = e2[pair_index(4, i, j)][pair_index(4, k, l)];
                        assert!((minor - got).norm() < 1e-12 * (1.0 + minor.norm()), "{i}{j},{k}{l}");
                    }
                }
            }
        }
    }
}
