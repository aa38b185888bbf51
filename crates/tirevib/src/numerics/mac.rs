//! Modal assurance criterion and greedy mode pairing.

/// MAC(a, b) = (a·b)² / ((a·a)(b·b)) for real vectors: 1 for parallel shapes, 0 for
/// orthogonal ones, independent of scaling and sign. 0 if either vector is zero.
pub fn mac(a: &[f64], b: &[f64]) -> f64 {
    let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>();
    let (ab, aa, bb) = (dot(a, b), dot(a, a), dot(b, b));
    if aa == 0.0 || bb == 0.0 {
        0.0
    } else {
        ab * ab / (aa * bb)
    }
}

/// Pair rows with columns of a score matrix greedily by decreasing score, each row and column
/// used at most once, only pairs with score ≥ `min_score`. Returns (row, column, score).
pub fn greedy_pairs(scores: &[Vec<f64>], min_score: f64) -> Vec<(usize, usize, f64)> {
    let mut all: Vec<(usize, usize, f64)> = scores
        .iter()
        .enumerate()
        .flat_map(|(i, r)| r.iter().enumerate().map(move |(j, &s)| (i, j, s)))
        .filter(|p| p.2 >= min_score)
        .collect();
    all.sort_by(|p, q| q.2.total_cmp(&p.2));
    let nrow = scores.len();
    let ncol = scores.iter().map(Vec::len).max().unwrap_or(0);
    let (mut ru, mut cu) = (vec![false; nrow], vec![false; ncol]);
    let mut out = Vec::new();
    for (i, j, s) in all {
        if !ru[i] && !cu[j] {
            ru[i] = true;
            cu[j] = true;
            out.push((i, j, s));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mac_is_scale_and_sign_invariant() {
        let a = [1.0, 2.0, -1.0];
        let b = a.map(|x| -3.0 * x);
        assert!((mac(&a, &b) - 1.0).abs() < 1e-15);
        assert_eq!(mac(&[1.0, 0.0], &[0.0, 1.0]), 0.0);
        assert!((mac(&[1.0, 1.0], &[1.0, 0.0]) - 0.5).abs() < 1e-15);
        assert_eq!(mac(&[0.0, 0.0], &[1.0, 0.0]), 0.0);
    }

    #[test]
    fn greedy_pairs_take_best_first_and_respect_threshold() {
        let s = vec![vec![0.9, 0.95], vec![0.2, 0.8]];
        let p = greedy_pairs(&s, 0.5);
        assert_eq!(p, vec![(0, 1, 0.95)]);
        let s = vec![vec![0.9, 0.1], vec![0.2, 0.8]];
        assert_eq!(greedy_pairs(&s, 0.5), vec![(0, 0, 0.9), (1, 1, 0.8)]);
    }
}
