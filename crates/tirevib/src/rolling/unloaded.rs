//! The unloaded tyre (no contact patch) from the same ODE (3.4): X = e^{inα} on the whole
//! circle, n ∈ ℤ. Substituting p = in into (3.6) gives a quadratic in ω,
//!
//! `m(n² + 1) ω² + 2mΩ n(n² − 1) ω + (a0 n⁴ − a1 n² + a2) = 0`,  m = ρr³,
//!
//! so at Ω = 0, ω_n² = (−a0 n⁴ + a1 n² − a2)/(m(n² + 1)) (Remark 1: linear in a0, a1, a2), and
//! the rotation splits the pair by 2Ωn(n² − 1)/(n² + 1): n = 0 and n = 1 do not split. The
//! frequencies are Eulerian (space-fixed frame, α = φ + Ωt − π/2); the same split follows from
//! Tielking's inextensible ring, p − sΩ with p = 2Ωs/(s² + 1) ± p̄.
//!
//! Directions: e^{i(ωt + nα)} with ω > 0, n > 0 travels towards −α. The material moves towards
//! +α for Ω > 0, so that wave is *backward* and the root ω < 0 (rewritten e^{i(|ω|t − nα)}) is
//! *forward*; for Ω < 0 the names swap; at Ω = 0 "forward" means travelling towards +α. n = 0
//! (X = const, a rigid rotation of the tread) is a standing mode.

use super::RollingParams;
pub use crate::labels::Direction;

/// One unloaded mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnloadedMode {
    /// Circumferential wave number n ≥ 0.
    pub n: u32,
    /// Forward or backward relative to the rolling direction.
    pub direction: Direction,
    /// Angular frequency \[rad/s\], > 0.
    pub omega: f64,
}

/// The two signed roots ω of the quadratic for wave number n (ascending); for n = 0 the
/// quadratic is m ω² + a2 = 0.
pub fn roots(p: &RollingParams, n: u32, speed: f64) -> [f64; 2] {
    let m = p.rho_r3();
    let nf = n as f64;
    let n2 = nf * nf;
    let qa = m * (n2 + 1.0);
    let qb = 2.0 * m * speed * nf * (n2 - 1.0);
    let qc = p.a0 * n2 * n2 - p.a1 * n2 + p.a2;
    let disc = (qb * qb - 4.0 * qa * qc).max(0.0);
    // Stable form: q = −(b + sign(b)√disc)/2, roots q/a and c/q.
    let q = -0.5 * (qb + if qb >= 0.0 { disc.sqrt() } else { -disc.sqrt() });
    let (x1, x2) = if q != 0.0 { (q / qa, qc / q) } else { (0.0, 0.0) };
    if x1 <= x2 {
        [x1, x2]
    } else {
        [x2, x1]
    }
}

/// All unloaded modes with 0 < ω ≤ ω_max at speed Ω, for n = 0, 1, 2, … (the lower frequency of
/// each n grows without bound, so the list is finite).
pub fn modes(p: &RollingParams, speed: f64, omega_max: f64) -> Vec<UnloadedMode> {
    let mut out = Vec::new();
    for n in 0..=100_000u32 {
        let [lo, hi] = roots(p, n, speed);
        if n == 0 {
            if hi > 0.0 && hi <= omega_max {
                out.push(UnloadedMode {
                    n,
                    direction: Direction::Standing,
                    omega: hi,
                });
            }
            continue;
        }
        // hi > 0 travels towards −α, lo < 0 towards +α.
        let towards_plus = |plus: bool| Direction::of_travel(plus, speed);
        let mut any = false;
        for (w, plus) in [(hi, false), (-lo, true)] {
            if w > 0.0 && w <= omega_max {
                out.push(UnloadedMode {
                    n,
                    direction: towards_plus(plus),
                    omega: w,
                });
                any = true;
            }
        }
        if !any && hi.min(-lo) > omega_max && n >= 2 {
            break;
        }
    }
    out.sort_by(|a, b| a.omega.total_cmp(&b.omega));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rolling::input_i;

    #[test]
    fn roots_satisfy_the_quartic_with_p_equal_i_n() {
        let p = input_i();
        for n in 0..8 {
            for &speed in &[0.0, 100.0, -150.0] {
                for w in roots(&p, n, speed) {
                    let c = crate::rolling::quartic::coefficients(&p, w, speed);
                    let v = crate::numerics::poly::eval(&c, crate::numerics::C64::new(0.0, n as f64));
                    assert!(
                        v.norm() < 1e-9 * p.a1.abs() * (1.0 + (n as f64).powi(4)),
                        "{n} {speed}: {v}"
                    );
                }
            }
        }
    }

    #[test]
    fn n0_and_n1_do_not_split_with_speed_higher_n_do() {
        let p = input_i();
        for n in [0u32, 1] {
            let r0 = roots(&p, n, 0.0);
            let r = roots(&p, n, 180.0);
            assert!((r[1] - r0[1]).abs() < 1e-9 * r0[1]);
            assert!((r[0] + r[1]).abs() < 1e-9 * r0[1]);
        }
        for n in 2..6u32 {
            let r = roots(&p, n, 100.0);
            let nf = n as f64;
            let split = -(r[0] + r[1]);
            assert!((split - 2.0 * 100.0 * nf * (nf * nf - 1.0) / (nf * nf + 1.0)).abs() < 1e-9 * split);
        }
    }

    #[test]
    fn directions_follow_the_rotation() {
        let p = input_i();
        let m = modes(&p, 100.0, 2.0 * std::f64::consts::PI * 200.0);
        let n3: Vec<_> = m.iter().filter(|x| x.n == 3).collect();
        assert_eq!(n3.len(), 2);
        let fw = n3.iter().find(|x| x.direction == Direction::Forward).unwrap();
        let bw = n3.iter().find(|x| x.direction == Direction::Backward).unwrap();
        assert!(fw.omega > bw.omega); // in the fixed frame the forward wave is the faster one
        let mr = modes(&p, -100.0, 2.0 * std::f64::consts::PI * 200.0);
        let fw2 = mr
            .iter()
            .find(|x| x.n == 3 && x.direction == Direction::Forward)
            .unwrap();
        assert!((fw2.omega - fw.omega).abs() < 1e-9 * fw.omega);
    }
}
