//! Legendre polynomials on [−1, 1]: values and derivatives by recurrence, Gauss–Legendre
//! quadrature, and antiderivatives of Legendre series (for integrated-Legendre Ritz bases).

use std::f64::consts::PI;

/// `P_j^{(d)}(t)` for `j = 0..=jmax` and `d = 0..=3`, indexed `[d][j]`.
///
/// Recurrences: `(j+1) P_{j+1} = (2j+1) t P_j − j P_{j−1}` and, for the derivatives,
/// `P_{j+1}^{(d)} = P_{j−1}^{(d)} + (2j+1) P_j^{(d−1)}`.
pub fn legendre_table(jmax: usize, t: f64) -> [Vec<f64>; 4] {
    let mut tab = [
        vec![0.0; jmax + 1],
        vec![0.0; jmax + 1],
        vec![0.0; jmax + 1],
        vec![0.0; jmax + 1],
    ];
    tab[0][0] = 1.0;
    if jmax >= 1 {
        tab[0][1] = t;
        tab[1][1] = 1.0;
    }
    for j in 1..jmax {
        let jf = j as f64;
        tab[0][j + 1] = ((2.0 * jf + 1.0) * t * tab[0][j] - jf * tab[0][j - 1]) / (jf + 1.0);
        for d in 1..4 {
            tab[d][j + 1] = tab[d][j - 1] + (2.0 * jf + 1.0) * tab[d - 1][j];
        }
    }
    tab
}

/// Gauss–Legendre nodes and weights with `m` points (exact for polynomials of degree
/// ≤ 2m − 1). Nodes by Newton's method from the Tricomi estimate, ascending.
pub fn gauss_legendre(m: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; m];
    let mut w = vec![0.0; m];
    let mf = m as f64;
    for i in 0..m {
        let mut t = (PI * (i as f64 + 0.75) / (mf + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (p, d) = legendre_and_derivative(m, t);
            dp = d;
            let dt = p / d;
            t -= dt;
            if dt.abs() <= 1e-16 * t.abs().max(1.0) {
                let (_, d) = legendre_and_derivative(m, t);
                dp = d;
                break;
            }
        }
        // cos of an increasing angle decreases: store ascending.
        x[m - 1 - i] = t;
        w[m - 1 - i] = 2.0 / ((1.0 - t * t) * dp * dp);
    }
    (x, w)
}

/// `P_m(t)` and `P_m'(t)`.
fn legendre_and_derivative(m: usize, t: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, t);
    if m == 0 {
        return (1.0, 0.0);
    }
    for j in 1..m {
        let jf = j as f64;
        let p2 = ((2.0 * jf + 1.0) * t * p1 - jf * p0) / (jf + 1.0);
        p0 = p1;
        p1 = p2;
    }
    let mf = m as f64;
    (p1, mf * (t * p1 - p0) / (t * t - 1.0))
}

/// Antiderivative of a Legendre series `Σ c_j P_j`, as a Legendre series one degree higher,
/// with `∫P_0 = P_1` and `∫P_j = (P_{j+1} − P_{j−1})/(2j+1)` (j ≥ 1). Each term keeps a pure
/// parity (opposite to P_j's), and for j ≥ 1 it vanishes at t = ±1.
pub fn antiderivative(c: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; c.len() + 1];
    for (j, &cj) in c.iter().enumerate() {
        if j == 0 {
            out[1] += cj;
        } else {
            let s = cj / (2 * j + 1) as f64;
            out[j + 1] += s;
            out[j - 1] -= s;
        }
    }
    out
}

/// Value of the `d`-th derivative of a Legendre series from a [`legendre_table`].
pub fn eval_series(c: &[f64], tab: &[Vec<f64>; 4], d: usize) -> f64 {
    c.iter().zip(&tab[d]).map(|(a, b)| a * b).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        for m in [1usize, 2, 5, 17, 60] {
            let (x, w) = gauss_legendre(m);
            assert!(x.windows(2).all(|p| p[0] < p[1]));
            for k in 0..2 * m {
                let q: f64 = x.iter().zip(&w).map(|(t, wi)| wi * t.powi(k as i32)).sum();
                let exact = if k % 2 == 1 { 0.0 } else { 2.0 / (k as f64 + 1.0) };
                assert!((q - exact).abs() < 1e-14, "m={m} k={k}: {q} vs {exact}");
            }
        }
    }

    #[test]
    fn table_matches_closed_forms() {
        let t = 0.37;
        let tab = legendre_table(4, t);
        // P_3 = (5t³ − 3t)/2, P_4 = (35t⁴ − 30t² + 3)/8.
        assert!((tab[0][3] - (5.0 * t.powi(3) - 3.0 * t) / 2.0).abs() < 1e-15);
        assert!((tab[1][3] - (15.0 * t * t - 3.0) / 2.0).abs() < 1e-14);
        assert!((tab[2][3] - 15.0 * t).abs() < 1e-13);
        assert!((tab[3][3] - 15.0).abs() < 1e-13);
        assert!((tab[0][4] - (35.0 * t.powi(4) - 30.0 * t * t + 3.0) / 8.0).abs() < 1e-15);
        assert!((tab[3][4] - 105.0 * t).abs() < 1e-12);
        // Endpoint values P_j(1) = 1, P_j'(1) = j(j+1)/2.
        let one = legendre_table(10, 1.0);
        for (j, (p, dp)) in one[0].iter().zip(&one[1]).enumerate() {
            assert!((p - 1.0).abs() < 1e-14);
            assert!((dp - (j * (j + 1)) as f64 / 2.0).abs() < 1e-11);
        }
    }

    #[test]
    fn antiderivative_differentiates_back() {
        let c = [0.3, -1.2, 0.7, 2.0, -0.4];
        let a = antiderivative(&c);
        for t in [-0.9, -0.2, 0.4, 1.0] {
            let tab = legendre_table(a.len() - 1, t);
            let d = eval_series(&a, &tab, 1);
            let f = eval_series(&c, &tab, 0);
            assert!((d - f).abs() < 1e-13, "{d} vs {f}");
        }
    }
}
