//! Mode shapes X(α) and the tread displacements.
//!
//! The solution on the free arc [α2, α1 + 2π] is written in the basis of (3.7) — e^{p_j α} for
//! distinct roots — or, when roots coincide (closer than 10⁻⁶(1 + max|p|)), in the confluent
//! basis α^k e^{pα}, k < multiplicity, which is (3.11) for two double roots and covers a
//! single double root and the fourfold root of Remark 3. Each basis function is shifted to
//! the end of the arc where it is largest (e^{p(α − c)}, c = α1 + 2π if Re p > 0 else α2), so
//! that the 4×4 matrix of the boundary conditions (3.5) is well scaled; its null vector (SVD)
//! gives the coefficients G (up to G5*), and σ_min/σ_max measures how well (3.5) holds: ≈ ε at a
//! natural frequency, O(1) away from one (then the "shape" is the best approximate solution).
//! [`paper_coefficients`] gives the closed form (3.8) for comparison.
//!
//! Tread displacements (rolling frame, per unit amplitude; multiply by r for metres): the
//! tangential one is r V_vib = r X(α) e^{iωt}; the radial one follows from the inextensibility
//! of the cords, linearised about the circle: with the median-line point at
//! r(1 + u) e_r + r v e_t, |∂R/∂α|² = r²[(u′ − v)² + (1 + u + v′)²] = r² gives u = −v′, hence
//! r U_vib = −r X′(α) e^{iωt}. On the contact patch [α1, α2] both vanish (no slip: (3.5)).

use super::{quartic, RollingError, RollingParams};
use crate::numerics::{linalg, C64};
use serde::Serialize;
use std::f64::consts::PI;

/// Root separation below which roots are merged into one multiple root.
const MERGE: f64 = 1e-6;

/// One sample of a mode shape: a row of `tirevib rolling shape`.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct ShapePoint {
    /// α \[rad\], from −π to π (the patch, centred at α = ±π, is at both ends).
    pub alpha_rad: f64,
    /// α \[deg\].
    pub alpha_deg: f64,
    /// Whether α lies on the contact patch [α1, α2].
    pub contact: bool,
    /// Tangential X = V_vib (real and imaginary part), normalised so that max|X| = 1 and X is
    /// real there.
    pub v_re: f64,
    /// Imaginary part of X.
    pub v_im: f64,
    /// Radial U_vib = −X′.
    pub u_re: f64,
    /// Imaginary part of U_vib.
    pub u_im: f64,
}

/// A mode shape X(α) on the whole circle and how well it satisfies the boundary conditions.
#[derive(Debug, Clone, PartialEq)]
pub struct Shape {
    /// σ_min/σ_max of the boundary-condition matrix: ≈ 1e-16…1e-10 at a natural frequency.
    pub bc_residual: f64,
    /// "distinct" (3.7) or "confluent" (3.11-type) basis.
    pub basis: &'static str,
    /// The roots p_j of (3.6).
    pub roots: [C64; 4],
    fns: Vec<BasisFn>,
    coef: Vec<C64>,
    /// Free arc [α2, α1 + 2π].
    arc: (f64, f64),
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct BasisFn {
    p: C64,
    power: i32,
    centre: f64,
}

impl BasisFn {
    /// (φ(α), φ′(α)).
    fn eval(&self, alpha: f64) -> (C64, C64) {
        let s = alpha - self.centre;
        let e = (self.p * s).exp();
        let k = self.power;
        let sk = if k == 0 { 1.0 } else { s.powi(k) };
        let dsk = if k == 0 { 0.0 } else { k as f64 * s.powi(k - 1) };
        (e * sk, e * (self.p * sk + dsk))
    }
}

fn basis(r: &[C64; 4], a: f64, b: f64) -> (Vec<BasisFn>, bool) {
    let size = 1.0 + r.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let mut clusters: Vec<(C64, usize)> = Vec::new();
    for &z in r {
        match clusters.iter_mut().find(|(c, _)| (*c - z).norm() < MERGE * size) {
            Some((c, k)) => {
                *c = (*c * *k as f64 + z) / (*k as f64 + 1.0);
                *k += 1;
            }
            None => clusters.push((z, 1)),
        }
    }
    let confluent = clusters.len() < 4;
    let mut out = Vec::new();
    for (p, k) in clusters {
        let centre = if p.re > 0.0 { a } else { b };
        for power in 0..k as i32 {
            out.push(BasisFn { p, power, centre });
        }
    }
    (out, confluent)
}

/// The mode shape at (ω, Ω) (patch edges of [`RollingParams::patch_edges`]: the patch is
/// centred at α = ±π, the free arc at 0).
pub fn mode_shape(p: &RollingParams, omega: f64, speed: f64) -> Result<Shape, RollingError> {
    let (al1, al2) = p.patch_edges();
    let a = al1 + 2.0 * PI;
    let r = quartic::roots(p, omega, speed)?;
    let (fns, confluent) = basis(&r, a, al2);
    let rows = [(a, false), (al2, false), (a, true), (al2, true)];
    let m = linalg::mat_from_fn(4, 4, |i, j| {
        let (x, dx) = fns[j].eval(rows[i].0);
        if rows[i].1 {
            dx
        } else {
            x
        }
    });
    let (coef, bc_residual) = linalg::null_vector(&m)?;
    let mut shape = Shape {
        bc_residual,
        basis: if confluent { "confluent" } else { "distinct" },
        roots: r,
        fns,
        coef,
        arc: (al2, a),
    };
    // Normalise: max|X| = 1, real there (searched on a fine grid of the free arc).
    let peak = crate::numerics::bracket::linspace(al2, a, 1441)
        .into_iter()
        .map(|al| shape.eval(al).0)
        .max_by(|x, y| x.norm().total_cmp(&y.norm()))
        .unwrap_or(C64::new(1.0, 0.0));
    if peak.norm() > 0.0 && peak.norm().is_finite() {
        for g in shape.coef.iter_mut() {
            *g /= peak;
        }
    }
    Ok(shape)
}

impl Shape {
    /// (X(α), X′(α)); zero on the contact patch. α in [−π, π].
    pub fn eval(&self, alpha: f64) -> (C64, C64) {
        let zero = C64::new(0.0, 0.0);
        if alpha < self.arc.0 || alpha > self.arc.1 {
            return (zero, zero);
        }
        self.fns.iter().zip(&self.coef).fold((zero, zero), |(x, dx), (f, g)| {
            let (v, dv) = f.eval(alpha);
            (x + g * v, dx + g * dv)
        })
    }

    /// `points` samples over α ∈ [−π, π].
    pub fn sample(&self, points: usize) -> Vec<ShapePoint> {
        crate::numerics::bracket::linspace(-PI, PI, points)
            .into_iter()
            .map(|al| {
                let (x, dx) = self.eval(al);
                ShapePoint {
                    alpha_rad: al,
                    alpha_deg: al.to_degrees(),
                    contact: al < self.arc.0 || al > self.arc.1,
                    v_re: x.re,
                    v_im: x.im,
                    u_re: -dx.re,
                    u_im: -dx.im,
                }
            })
            .collect()
    }
}

/// The coefficients G1…G4 of (3.8) (G5* = 1) for the basis e^{p_j α} of (3.7).
pub fn paper_coefficients(p: &RollingParams, r: &[C64; 4], alpha1: f64) -> [C64; 4] {
    let [p1, p2, p3, p4] = *r;
    let a = alpha1 + 2.0 * PI;
    let y = p.contact_angle - 2.0 * PI;
    let e = |q: C64| (q * y).exp();
    [
        (-p1 * a).exp() * ((p4 - p3) * e(p2) - (p4 - p2) * e(p3) + (p3 - p2) * e(p4)),
        (-p2 * a).exp() * (-(p4 - p3) * e(p1) + (p4 - p1) * e(p3) - (p3 - p1) * e(p4)),
        (-p3 * a).exp() * ((p4 - p2) * e(p1) - (p4 - p1) * e(p2) + (p2 - p1) * e(p4)),
        (-p4 * a).exp() * (-(p3 - p2) * e(p1) + (p3 - p1) * e(p2) - (p2 - p1) * e(p3)),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rolling::{frequency, input_i};

    #[test]
    fn shape_at_a_natural_frequency_satisfies_the_conditions_and_matches_3_8() {
        let p = input_i();
        let speed = 151.0;
        let w = frequency::natural_frequencies(&p, speed, 2.0 * PI * 120.0).unwrap();
        let s = mode_shape(&p, w[1], speed).unwrap();
        assert_eq!(s.basis, "distinct");
        assert!(s.bc_residual < 1e-8, "{}", s.bc_residual);
        let (al1, al2) = p.patch_edges();
        for al in [al2, al1 + 2.0 * PI] {
            let (x, dx) = s.eval(al);
            assert!(x.norm() < 1e-8 && dx.norm() < 1e-7, "{al}: {x} {dx}");
        }
        let pts = s.sample(721);
        // (3.8): the same function up to a constant factor.
        let g = paper_coefficients(&p, &s.roots, al1);
        let x38 = |al: f64| -> C64 { (0..4).map(|j| g[j] * (s.roots[j] * al).exp()).sum() };
        let k = pts.iter().max_by(|a, b| a.v_re.abs().total_cmp(&b.v_re.abs())).unwrap();
        let ratio = x38(k.alpha_rad) / C64::new(k.v_re, k.v_im);
        for q in pts.iter().filter(|q| !q.contact).step_by(37) {
            let want = x38(q.alpha_rad) / ratio;
            assert!((want - C64::new(q.v_re, q.v_im)).norm() < 1e-6, "{q:?} vs {want}");
        }
        // (3.8) satisfies the first three conditions of (3.5) identically, also off resonance.
        let r = quartic::roots(&p, 600.0, speed).unwrap();
        let g = paper_coefficients(&p, &r, al1);
        let x = |al: f64, d: bool| -> C64 {
            (0..4)
                .map(|j| g[j] * if d { r[j] } else { C64::new(1.0, 0.0) } * (r[j] * al).exp())
                .sum()
        };
        let (a, b) = (al1 + 2.0 * PI, al1 + p.contact_angle);
        let gn = g.iter().map(|z| z.norm()).fold(0.0, f64::max);
        for v in [x(a, false), x(b, false), x(a, true)] {
            assert!(v.norm() < 1e-10 * gn, "{v}");
        }
        assert!(x(b, true).norm() > 1e-6 * gn);
    }

    #[test]
    fn at_zero_speed_shapes_are_symmetric_or_antisymmetric_about_the_arc_midpoint() {
        let p = input_i();
        let w = frequency::natural_frequencies(&p, 0.0, 2.0 * PI * 130.0).unwrap();
        for &om in &w {
            let pts = mode_shape(&p, om, 0.0).unwrap().sample(721);
            let n = pts.len();
            // Samples are symmetric about α = 0, the midpoint of the free arc.
            let mut sym = 0.0f64;
            let mut anti = 0.0f64;
            for k in 0..n {
                let (x, y) = (pts[k], pts[n - 1 - k]);
                sym = sym.max((x.v_re - y.v_re).abs().max((x.v_im - y.v_im).abs()));
                anti = anti.max((x.v_re + y.v_re).abs().max((x.v_im + y.v_im).abs()));
            }
            assert!(sym.min(anti) < 1e-6, "{om}: {sym} {anti}");
        }
    }

    #[test]
    fn confluent_basis_at_the_special_point_gives_no_mode() {
        let p = input_i();
        let sp = crate::rolling::special::special_point(&p).unwrap();
        let s = mode_shape(&p, sp.omega, sp.speed).unwrap();
        assert_eq!(s.basis, "confluent");
        assert!(s.bc_residual > 1e-4, "{}", s.bc_residual);
    }
}
