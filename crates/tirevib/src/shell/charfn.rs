//! The spurious-free real characteristic function of the free-edge shell.
//!
//! For a trial frequency the quartic det M(s) = 0 (Eq 16, s = α²) gives four roots s_r, i.e.
//! the eight α = ±√s_r of Table 1, whatever their type. Each pair ±α_r gives one symmetric
//! solution (W, V ∝ cosh αξ, U ∝ sinh αξ) and one antisymmetric solution (cosh ↔ sinh) with
//! the null vector (U, V, W)_r of M(α_r). The four free-edge conditions (26)–(29) at ξ = ℓ
//! applied to the four columns give the 4×4 boundary matrix B. Its determinant depends on the
//! arbitrary scaling of each null vector, vanishes where a null vector or a root degenerates
//! (α = 0 at f = n c_T/(2πa), coalescing roots) and is complex. Dividing by the determinant of
//! the same columns' initial data at ξ = 0, Y₀ (sym: U′, V, W, W″; antisym: U, V′, W′, W‴),
//! cancels every per-column factor exactly:
//!
//! F = det B / det Y₀ = det(B Φ(ℓ)) · Π_r 1/cosh(Re α_r ℓ),
//!
//! where Φ(ℓ) is the fundamental matrix of the ODE with unit initial data (the transfer matrix),
//! an entire, real function of ω. Each column of B is scaled by 1/cosh(Re α_r ℓ), so no
//! exponential overflows for long or thick shells, and this scaling is a positive factor. F is
//! therefore real (to round-off), smooth, has no poles, and vanishes exactly at the natural
//! frequencies of the given parity: no spurious zero at α = 0, none from degenerate null
//! vectors, and the n = 0 torsion/axisymmetric split is automatic (the columns decouple).

// Small fixed-size matrices read best with explicit indices.
#![allow(clippy::needless_range_loop)]

use super::coeffs::{null_vector, Coeffs, Freq, MatrixPoly};
use super::{Parity, ShellError};
use crate::numerics::{complex, poly, C64, ZERO};

/// Roots and null vectors at one trial frequency.
#[derive(Debug, Clone, Copy)]
pub struct RootSet {
    /// s_r = α_r², r = 1..4.
    pub s: [C64; 4],
    /// α_r = √s_r with Re α_r ≥ 0.
    pub alpha: [C64; 4],
    /// Unit null vectors (U, V, W) of M(α_r).
    pub vec: [[C64; 3]; 4],
}

impl RootSet {
    /// Solve the quartic and the null vectors for wave number n.
    pub fn new(c: &Coeffs, n: u32, f: Freq) -> Result<Self, ShellError> {
        Self::with_guess(c, n, f, None)
    }

    /// As [`RootSet::new`], starting Newton's method from the roots `guess` of a nearby
    /// frequency (a scan's previous point). The guesses are accepted only if they converge to
    /// four distinct roots, which are then the complete set; otherwise the general root finder
    /// runs. The characteristic function does not depend on the order of the roots.
    pub fn with_guess(c: &Coeffs, n: u32, f: Freq, guess: Option<&[C64; 4]>) -> Result<Self, ShellError> {
        Self::continued(c, n, f, guess).map(|(r, _)| r)
    }

    /// [`RootSet::with_guess`], and whether the guesses were accepted (`false`: the general
    /// root finder ran, and the roots are in its order, not the guesses').
    pub(crate) fn continued(c: &Coeffs, n: u32, f: Freq, guess: Option<&[C64; 4]>) -> Result<(Self, bool), ShellError> {
        let m = MatrixPoly::new(c, n, f);
        let p = m.determinant_poly();
        let (s, polished) = match guess.and_then(|g| polish_all(&p, g)) {
            Some(s) => (s, true),
            None => (poly::quartic_roots(&p)?, false),
        };
        let alpha = s.map(complex::sqrt);
        let vec = alpha.map(|a| null_vector(&m.at(a)));
        Ok((RootSet { s, alpha, vec }, polished))
    }

    /// Root type 1–8 of Table 1 (0 if the combination is not in the table). A root s = 0 to
    /// round-off (|s| ≤ 1e-10 of the largest |s_r|: the n = 0 torsion mode V = const held by
    /// the foundation sits exactly on it) counts as s < 0, an oscillating solution of zero wave
    /// number, whatever the sign its round-off takes.
    pub fn root_type(&self) -> u8 {
        let big = self.s.iter().map(|z| z.norm()).fold(0.0, f64::max);
        let (mut pos, mut neg, mut cplx) = (0, 0, 0);
        for z in &self.s {
            if z.norm() <= 1e-10 * big {
                neg += 1;
            } else if z.im.abs() <= 1e-7 * z.norm().max(1e-300) {
                if z.re >= 0.0 {
                    pos += 1;
                } else {
                    neg += 1;
                }
            } else {
                cplx += 1;
            }
        }
        match (pos, neg, cplx / 2) {
            (1, 1, 1) => 1,
            (0, 0, 2) => 2,
            (2, 0, 1) => 3,
            (4, 0, 0) => 4,
            (3, 1, 0) => 5,
            (2, 2, 0) => 6,
            (1, 3, 0) => 7,
            (0, 2, 1) => 8,
            _ => 0,
        }
    }
}

/// Newton's method on the quartic from four guesses; `None` unless all converge to distinct
/// roots. The four iterations are interleaved (one step of each unconverged root per sweep):
/// each root takes the same steps as it would alone, and the four independent chains overlap
/// in the processor.
///
/// A root has converged when its step is below 1e-14 of it, or when the quadratic convergence
/// of the last two steps δ₁, δ₂ predicts the next one, |δ₂|³/|δ₁|², below 1e-16 of it (and
/// δ₂ is below 1e-7 of it, deep in that regime): from guesses a grid step h³ away that saves
/// the last iteration, whose step is at the round-off level anyway.
fn polish_all(p: &[C64; 5], guess: &[C64; 4]) -> Option<[C64; 4]> {
    let mut out = *guess;
    let mut converged = [false; 4];
    // |δ₁|² of the step before (NaN before the first: no prediction from one step).
    let mut last_step = [f64::NAN; 4];
    for _ in 0..8 {
        for ((z, done), last) in out.iter_mut().zip(converged.iter_mut()).zip(last_step.iter_mut()) {
            if *done {
                continue;
            }
            let (v, d) = poly::eval_with_derivative(p, *z);
            if d.norm_sqr() == 0.0 {
                return None;
            }
            let step = v / d;
            *z -= step;
            let (s2, z2) = (step.norm_sqr(), z.norm_sqr().max(1e-300));
            *done = s2 <= 1e-28 * z2 || (s2 <= 1e-14 * z2 && s2 * s2 * s2 <= 1e-32 * z2 * *last * *last);
            *last = s2;
        }
        if converged.iter().all(|&d| d) {
            break;
        }
    }
    if !converged.iter().all(|&d| d) {
        return None;
    }
    for z in &out {
        // |·|₁ is within √2 of the modulus: ample for this acceptance test.
        let az = complex::abs1(*z);
        let scale: f64 = p.iter().rev().fold(0.0, |acc, c| acc * az + complex::abs1(*c));
        if complex::abs1(poly::eval(p, *z)) > 1e-11 * scale {
            return None;
        }
    }
    let big = out.iter().map(|z| z.norm_sqr()).fold(0.0, f64::max);
    for i in 0..4 {
        for j in 0..i {
            if (out[i] - out[j]).norm_sqr() <= 1e-12 * big {
                return None;
            }
        }
    }
    Some(out)
}

/// The scaled hyperbolics cosh(αξ)/cosh(Re α ℓ) and sinh(αξ)/cosh(Re α ℓ) of one root α
/// (|ξ| ≤ ℓ, Re α ≥ 0, no overflow): the factors that depend on the root only, not on ξ,
/// t = Re α ℓ and the denominator 1 + e^{−2t}, computed once (a shape evaluates them at many ξ).
#[derive(Debug, Clone, Copy)]
pub struct Scaling {
    t: f64,
    den: f64,
}

impl Scaling {
    /// The factors of root α for the half length ℓ.
    #[inline]
    pub fn new(alpha: C64, half_len: f64) -> Self {
        let t = alpha.re * half_len;
        Scaling {
            t,
            den: 1.0 + (-2.0 * t).exp(),
        }
    }

    /// (cosh(αξ), sinh(αξ))/cosh(Re α ℓ) at ξ for the root α these factors belong to.
    #[inline]
    pub fn cosh_sinh(&self, alpha: C64, xi: f64) -> (C64, C64) {
        let (ep, em) = complex::exp_pair_scaled(alpha * xi, self.t);
        self.from_exponentials(ep, em)
    }

    /// t = Re α ℓ.
    #[inline]
    pub fn t(&self) -> f64 {
        self.t
    }

    /// The scaled (cosh, sinh) from the scaled exponentials e^{αξ−t} and e^{−αξ−t}.
    #[inline]
    pub fn from_exponentials(&self, ep: C64, em: C64) -> (C64, C64) {
        ((ep + em) / self.den, (ep - em) / self.den)
    }
}

/// [`Scaling::cosh_sinh`] at the edge ξ = ℓ, where e^{αℓ−t} = e^{i Im α ℓ} and
/// e^{−αℓ−t} = e^{−2t} e^{−i Im α ℓ}: one real exponential (shared with the denominator)
/// instead of three. The same floating-point operations as the general form there
/// (Re(αℓ) − t is exactly 0), so the same values to the last bit.
#[inline]
pub fn edge_cosh_sinh(alpha: C64, half_len: f64) -> (C64, C64) {
    let t = alpha.re * half_len;
    let (s, c) = (alpha.im * half_len).sin_cos();
    let e2 = (-2.0 * t).exp();
    let den = 1.0 + e2;
    let (ep, em) = (C64::new(c, s), C64::new(e2 * c, -e2 * s));
    ((ep + em) / den, (ep - em) / den)
}

/// Roots α = re + i im and half lengths ℓ of the tests of the scaled hyperbolics: oscillating,
/// growing, near-imaginary, overflowing (Re α ℓ = 900), real, and large both ways.
#[cfg(test)]
pub(crate) const TEST_ROOTS: [(f64, f64, f64); 6] = [
    (3.0, 2.0, 0.3),
    (0.0, 7.5, 1.7),
    (1e-9, -4.0, 0.25),
    (900.0, 5.0, 1.0),
    (0.37, 0.0, 2.0),
    (40.0, -60.0, 1.0),
];

/// State (U, U′, V, V′, W, W′, W″, W‴) at ξ of the solution of one root pair, scaled by
/// 1/cosh(Re α ℓ), from the scaled hyperbolics (ch, sh) of α at ξ ([`Scaling::cosh_sinh`], or
/// [`edge_cosh_sinh`] at ξ = ℓ).
#[inline]
pub fn column_from((ch, sh): (C64, C64), alpha: C64, v: &[C64; 3], parity: Parity) -> [C64; 8] {
    let (even, odd) = match parity {
        Parity::Symmetric => (ch, sh),
        Parity::Antisymmetric => (sh, ch),
    };
    column_of(&ColumnFactors::new(alpha, v), even, odd)
}

/// The products of one root pair's null vector (U, V, W) and the powers of α that its state
/// columns take (U, Uα, V, Vα, W, Wα, Wα², Wα³), the same for both parities.
#[derive(Clone, Copy)]
struct ColumnFactors([C64; 8]);

impl ColumnFactors {
    #[inline(always)]
    fn new(alpha: C64, v: &[C64; 3]) -> Self {
        let [u, vv, w] = *v;
        let a2 = alpha * alpha;
        let wa2 = w * a2;
        ColumnFactors([u, u * alpha, vv, vv * alpha, w, w * alpha, wa2, wa2 * alpha])
    }
}

/// The state column from its factors and the hyperbolic that is even (odd) in ξ for the
/// parity: U odd, U′ even, V even, V′ odd, W even and its derivatives alternating.
#[inline(always)]
fn column_of(f: &ColumnFactors, even: C64, odd: C64) -> [C64; 8] {
    let f = f.0;
    [
        f[0] * odd,
        f[1] * even,
        f[2] * even,
        f[3] * odd,
        f[4] * even,
        f[5] * odd,
        f[6] * even,
        f[7] * odd,
    ]
}

/// The four free-edge resultants N_x, M_x, V_xz, T_xφ (Eqs 26–29, nondimensional; with the
/// natural-condition terms when selected) of a state.
#[inline]
pub fn edge_resultants(c: &Coeffs, n: u32, st: &[C64; 8]) -> [C64; 4] {
    let nn = n as f64;
    let mu = c.mu;
    if c.sanders {
        // Natural conditions of the Sanders–Koiter energy (see `coeffs`).
        let b = c.beta;
        return [
            st[1] * (1.0 + c.e1) + st[2] * (mu * nn) + st[4] * mu,
            st[6] - st[4] * (mu * nn * nn) - st[2] * (mu * nn),
            st[7]
                - st[5] * ((2.0 - mu) * nn * nn + c.e3)
                - st[3] * (0.5 * (3.0 - mu) * nn)
                - st[0] * (0.5 * (1.0 - mu) * nn * nn),
            st[0] * (nn * (1.0 - 0.75 * b)) - st[3] * (1.0 + 2.25 * b + c.e4) - st[5] * (3.0 * b * nn),
        ];
    }
    [
        st[1] * (1.0 + c.e1) + st[2] * (mu * nn) + st[4] * mu,
        st[6] - st[4] * (mu * nn * nn) - st[2] * (mu * nn),
        st[7] - st[5] * ((2.0 - mu) * nn * nn + c.e3) - st[3] * nn,
        st[0] * nn - st[3] * (1.0 + c.beta + c.e4) - st[5] * (2.0 * c.beta * nn),
    ]
}

/// The boundary matrix B (rows: conditions, columns: root pairs) at ξ = ℓ.
pub fn boundary_matrix(c: &Coeffs, n: u32, parity: Parity, r: &RootSet) -> [[C64; 4]; 4] {
    let mut b = [[ZERO; 4]; 4];
    for k in 0..4 {
        let st = column_from(edge_cosh_sinh(r.alpha[k], c.half_len), r.alpha[k], &r.vec[k], parity);
        let res = edge_resultants(c, n, &st);
        for i in 0..4 {
            b[i][k] = res[i];
        }
    }
    b
}

/// The boundary matrices of both parities, `[symmetric, antisymmetric]` (the hyperbolics at
/// the edge are computed once for both): each equal to [`boundary_matrix`] of its parity.
fn boundary_matrices(c: &Coeffs, n: u32, r: &RootSet) -> [[[C64; 4]; 4]; 2] {
    let mut b = [[[ZERO; 4]; 4]; 2];
    for k in 0..4 {
        let (ch, sh) = edge_cosh_sinh(r.alpha[k], c.half_len);
        // column_from of both parities with the factors formed once.
        let factors = ColumnFactors::new(r.alpha[k], &r.vec[k]);
        for (bp, st) in b
            .iter_mut()
            .zip([column_of(&factors, ch, sh), column_of(&factors, sh, ch)])
        {
            let res = edge_resultants(c, n, &st);
            for i in 0..4 {
                bp[i][k] = res[i];
            }
        }
    }
    b
}

/// The two parities in the order of [`characteristics_of`].
pub const PARITIES: [Parity; 2] = [Parity::Symmetric, Parity::Antisymmetric];

/// Initial data of the columns at ξ = 0 (unscaled).
fn initial_matrix(parity: Parity, r: &RootSet) -> [[C64; 4]; 4] {
    let mut y = [[ZERO; 4]; 4];
    for k in 0..4 {
        let a = r.alpha[k];
        let [u, v, w] = r.vec[k];
        let col = match parity {
            Parity::Symmetric => [u * a, v, w, w * a * a],
            Parity::Antisymmetric => [u, v * a, w * a, w * a * a * a],
        };
        for i in 0..4 {
            y[i][k] = col[i];
        }
    }
    y
}

/// F = det B / det Y₀ as a complex number (its imaginary part is round-off) and the roots.
pub fn characteristic(c: &Coeffs, n: u32, parity: Parity, f: Freq) -> Result<(C64, RootSet), ShellError> {
    characteristic_with_guess(c, n, parity, f, None)
}

/// [`characteristic`] with root guesses from a nearby frequency (see [`RootSet::with_guess`]).
pub fn characteristic_with_guess(
    c: &Coeffs,
    n: u32,
    parity: Parity,
    f: Freq,
    guess: Option<&[C64; 4]>,
) -> Result<(C64, RootSet), ShellError> {
    let r = RootSet::with_guess(c, n, f, guess)?;
    Ok((characteristic_of(c, n, parity, &r), r))
}

/// F of one parity from a root set (both parities share the roots and null vectors of one
/// trial frequency).
pub fn characteristic_of(c: &Coeffs, n: u32, parity: Parity, r: &RootSet) -> C64 {
    det4(boundary_matrix(c, n, parity, r)) / det4(initial_matrix(parity, r))
}

/// F of both parities, `[symmetric, antisymmetric]` ([`PARITIES`]), from one root set: each
/// equal to [`characteristic_of`] of its parity, with the edge hyperbolics shared.
pub fn characteristics_of(c: &Coeffs, n: u32, r: &RootSet) -> [C64; 2] {
    let [sym, anti] = boundary_matrices(c, n, r);
    [
        det4(sym) / det4(initial_matrix(PARITIES[0], r)),
        det4(anti) / det4(initial_matrix(PARITIES[1], r)),
    ]
}

/// Determinant of a 4×4 complex matrix (Gaussian elimination, partial pivoting; of equal
/// pivot candidates the last row).
pub fn det4(mut a: [[C64; 4]; 4]) -> C64 {
    let mut det = C64::new(1.0, 0.0);
    let nonzero = eliminate::<0>(&mut a, &mut det)
        && eliminate::<1>(&mut a, &mut det)
        && eliminate::<2>(&mut a, &mut det)
        && eliminate::<3>(&mut a, &mut det);
    if nonzero {
        det
    } else {
        ZERO
    }
}

/// Step K of [`det4`]: pivot in column K, multiply it into `det`, eliminate below it; `false`
/// if the column is zero from row K down (the determinant is 0). One step per constant K, so
/// every loop below has a fixed length and unrolls. Column K below the pivot and the columns
/// left of K are never read again: only the columns right of K are updated (and swapped).
#[inline(always)]
fn eliminate<const K: usize>(a: &mut [[C64; 4]; 4], det: &mut C64) -> bool {
    let mut p = K;
    let mut best = a[K][K].norm_sqr();
    for i in K + 1..4 {
        let m = a[i][K].norm_sqr();
        if m.total_cmp(&best).is_ge() {
            p = i;
            best = m;
        }
    }
    if best == 0.0 {
        return false;
    }
    if p != K {
        for j in K..4 {
            let t = a[p][j];
            a[p][j] = a[K][j];
            a[K][j] = t;
        }
        *det = -*det;
    }
    let pivot = a[K][K];
    *det *= pivot;
    for i in K + 1..4 {
        let f = a[i][K] / pivot;
        for j in K + 1..4 {
            let t = a[K][j];
            a[i][j] -= f * t;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// faer's determinant of the same matrix (the reference of the `det4` tests).
    fn faer_det(a: &[[C64; 4]; 4]) -> C64 {
        crate::numerics::linalg::det(&crate::numerics::linalg::mat_from_fn(4, 4, |i, j| a[i][j]))
    }

    #[test]
    fn det4_matches_a_known_value() {
        let c = |re: f64, im: f64| C64::new(re, im);
        let a = [
            [c(2.0, 0.0), c(0.0, 1.0), c(1.0, 0.0), c(0.0, 0.0)],
            [c(1.0, 0.0), c(3.0, 0.0), c(0.0, 0.0), c(1.0, -1.0)],
            [c(0.0, 0.0), c(1.0, 0.0), c(4.0, 0.0), c(0.0, 0.0)],
            [c(0.0, 2.0), c(0.0, 0.0), c(0.0, 0.0), c(1.0, 0.0)],
        ];
        let expected = faer_det(&a);
        assert!((det4(a) - expected).norm() < 1e-12 * expected.norm());
    }

    /// Against faer's determinant: pseudo-random matrices, a first column of four entries of
    /// equal modulus (tied pivot candidates), row permutations (the sign), and
    /// exactly 0 for a zero column and for two equal rows (a zero pivot after elimination).
    #[test]
    fn det4_matches_faer_with_ties_permutations_and_zero_pivots() {
        let c = |re: f64, im: f64| C64::new(re, im);
        let mut next = crate::numerics::test_sequence(0x2545_f491_4f6c_dd1du64);
        for case in 0..200 {
            let mut a = [[ZERO; 4]; 4];
            for row in a.iter_mut() {
                for z in row.iter_mut() {
                    *z = c(next(), next());
                }
            }
            if case % 2 == 0 {
                for (row, z) in a.iter_mut().zip([c(1.0, 0.0), c(0.0, 1.0), c(-1.0, 0.0), c(0.0, -1.0)]) {
                    row[0] = z;
                }
            }
            let expected = faer_det(&a);
            assert!((det4(a) - expected).norm() <= 1e-13 * expected.norm(), "case {case}");
            let mut swapped = a;
            swapped.swap(0, 3);
            assert!(
                (det4(swapped) + expected).norm() <= 1e-13 * expected.norm(),
                "case {case}"
            );
        }
        let mut a = [[c(1.0, 2.0), c(3.0, 0.0), c(0.0, 1.0), c(2.0, -1.0)]; 4];
        a[1] = [c(0.0, 1.0), c(1.0, 1.0), c(2.0, 0.0), c(1.0, 0.0)];
        a[2] = [c(4.0, 0.0), c(0.0, 0.0), c(1.0, 3.0), c(0.0, 2.0)];
        assert_eq!(det4(a), ZERO, "two equal rows");
        for row in a.iter_mut() {
            row[2] = ZERO;
        }
        assert_eq!(det4(a), ZERO, "a zero column");
    }

    /// Newton's stop by prediction needs two steps: from guesses 9e-8 off the roots ±1, ±i of
    /// s⁴ − 1, one step (below 1e-7 of the root, so inside the predicted regime) leaves an
    /// error of about 1.5 δ² = 1.2e-14; the second step brings each root to round-off.
    #[test]
    fn newtons_predicted_stop_needs_two_steps() {
        let one = C64::new(1.0, 0.0);
        let p = [-one, ZERO, ZERO, ZERO, one];
        let roots = [one, -one, C64::new(0.0, 1.0), C64::new(0.0, -1.0)];
        let guess = roots.map(|r| r * (1.0 + 9e-8));
        let found = polish_all(&p, &guess).expect("converges");
        for (f, r) in found.iter().zip(&roots) {
            assert!((f - r).norm() <= 1e-15, "{f} vs {r}");
        }
    }

    /// The boundary matrices of both parities (shared products) and F of both parities equal
    /// the one-parity forms to the last bit, for the tyre-like shell (every term) at rest and
    /// rotating, at n = 0, 3 and 9 and frequencies of several root types.
    #[test]
    fn both_parities_at_once_equal_each_parity_bit_for_bit() {
        let p = crate::shell::ShellParams::tyre_like(crate::shell::EdgeConditions::Natural);
        for speed in [0.0, 120.0] {
            let c = Coeffs::new(&p, speed);
            for n in [0u32, 3, 9] {
                for wbar in [0.013, 0.21, 0.77, 1.9] {
                    let r = RootSet::new(&c, n, Freq::real(&c, wbar)).unwrap();
                    let both = boundary_matrices(&c, n, &r);
                    let f = characteristics_of(&c, n, &r);
                    for (k, parity) in PARITIES.into_iter().enumerate() {
                        let one = boundary_matrix(&c, n, parity, &r);
                        let bits = |m: &[[C64; 4]; 4]| m.map(|row| row.map(|z| (z.re.to_bits(), z.im.to_bits())));
                        assert_eq!(bits(&both[k]), bits(&one), "n {n} w̄ {wbar} {parity}");
                        let g = characteristic_of(&c, n, parity, &r);
                        assert_eq!((f[k].re.to_bits(), f[k].im.to_bits()), (g.re.to_bits(), g.im.to_bits()));
                    }
                }
            }
        }
    }

    /// A root s = 0 to round-off counts as s < 0 whichever sign it has; a small but real
    /// positive root still counts as positive.
    #[test]
    fn a_zero_root_counts_as_negative_in_the_root_type() {
        let c = |re: f64, im: f64| C64::new(re, im);
        let set = |s0: C64| RootSet {
            s: [s0, c(-3.0, 0.0), c(1.0, 2.0), c(1.0, -2.0)],
            alpha: [ZERO; 4],
            vec: [[ZERO; 3]; 4],
        };
        assert_eq!(set(c(1e-18, 0.0)).root_type(), 8);
        assert_eq!(set(c(-1e-18, 1e-19)).root_type(), 8);
        assert_eq!(set(c(1e-6, 0.0)).root_type(), 1);
        assert_eq!(set(c(-1e-6, 0.0)).root_type(), 8);
    }

    #[test]
    fn scaled_hyperbolics_match_direct_values_and_stay_bounded() {
        let alpha = C64::new(3.0, 2.0);
        let (ch, sh) = Scaling::new(alpha, 1.0).cosh_sinh(alpha, 0.4);
        let s = 3.0f64.cosh();
        assert!((ch - (alpha * 0.4).cosh() / s).norm() < 1e-14);
        assert!((sh - (alpha * 0.4).sinh() / s).norm() < 1e-14);
        let big = C64::new(900.0, 5.0);
        let (ch, sh) = Scaling::new(big, 1.0).cosh_sinh(big, 1.0);
        assert!(ch.norm() <= 1.0 + 1e-12 && sh.norm() <= 1.0 + 1e-12);
    }

    /// The one-exponential edge form is the general form at ξ = ℓ to the last bit, for
    /// oscillating, growing and overflowing roots.
    #[test]
    fn edge_hyperbolics_equal_the_general_form_bit_for_bit() {
        for (re, im, l) in TEST_ROOTS {
            let alpha = C64::new(re, im);
            let (ch, sh) = Scaling::new(alpha, l).cosh_sinh(alpha, l);
            let (ce, se) = edge_cosh_sinh(alpha, l);
            for (a, b) in [(ch, ce), (sh, se)] {
                assert_eq!(
                    (a.re.to_bits(), a.im.to_bits()),
                    (b.re.to_bits(), b.im.to_bits()),
                    "{alpha} {l}"
                );
            }
        }
    }
}
