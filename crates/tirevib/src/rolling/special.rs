//! Multiple roots: the special point of two double roots (Section 3.1, Eqs 3.10–3.14) and the
//! degenerate cases of Remarks 3 and 4.
//!
//! Two double roots p1 = p2, p3 = p4 require (3.10), whose solution is
//! ω*² = (a0 − a2)/m, Ω*² = a0(3a0 − a1 − a2)/(m(a0 − a2)) (m = ρr³) and
//! p1,3 = (i/2)[√(3 − s) ± √(7 − s)], s = (a1 + a2)/a0 (the form with mΩω/a0 holds with the
//! sign making p1 + p3 = −imΩω/a0). With the confluent basis (3.11) the determinant of (3.12) is
//! (3.14): f = e^{(p1+p3)(α1+α2+2π)} f1(x), f1(x) = x² + 2 − 2cosh x, x = (p3 − p1)(Δα − 2π).
//! f1 vanishes only at x = 0, so no mode exists at the special point.
//!
//! Remark 3 (fourfold root): p = 0 needs Ω = 0 and a2 = −a1 (then ω² = −a2/m); p = ±1 needs
//! a1 + a2 = 7a0 and an imaginary Ω = ±2a0ωi/(a0 − a2) (ERRATA), so it is never a real speed.
//! Remark 4 (p3 = −p1): Ω = 0, mω² = a1 + 2a0 ± 2√(a0(a0 + a1 + a2)),
//! p1² = 1 ± √(a0(a0 + a1 + a2))/a0; f = f1(2p1(Δα − 2π)) ≠ 0 since p1 ≠ 0: no mode either.

use super::{quartic, RollingError, RollingParams};
use crate::numerics::diagnostics::{cancellation_error, finite_or_max, Warning, WarningKind, TARGET_ACCURACY};
use crate::numerics::{linalg, C64};
use std::f64::consts::PI;

/// The special point of two double roots.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpecialPoint {
    /// ω* \[rad/s\].
    pub omega: f64,
    /// Ω* \[rad/s\].
    pub speed: f64,
    /// p1 = p2.
    pub p1: C64,
    /// p3 = p4.
    pub p3: C64,
    /// x = (p3 − p1)(Δα − 2π).
    pub x: C64,
    /// f1(x) = x² + 2 − 2cosh x (Eq 3.14).
    pub f1: C64,
    /// The full determinant of (3.12), f = e^{(p1+p3)(α1+α2+2π)} f1(x), for the patch edges
    /// of [`RollingParams::patch_edges`].
    pub f: C64,
}

/// The special point as one flat row (the table/CSV form of `tirevib rolling special-point`
/// and the report's data file).
#[derive(Debug, Clone, serde::Serialize)]
pub struct SpecialPointRow {
    /// ω* of the special point (Eq 3.10) \[rad/s\].
    pub omega_rad_s: f64,
    /// ω*/2π \[Hz\].
    pub f_hz: f64,
    /// Ω* of the special point (Eq 3.10) \[rad/s\].
    pub speed_rad_s: f64,
    /// Road speed Ω* r \[km/h\].
    pub speed_kmh: f64,
    /// Re p1 of the double root p1 = p2.
    pub p1_re: f64,
    /// Im p1.
    pub p1_im: f64,
    /// Re p3 of the double root p3 = p4.
    pub p3_re: f64,
    /// Im p3.
    pub p3_im: f64,
    /// Re f1(x) of Eq (3.14).
    pub eq_3_14_f1: f64,
    /// |f1(x)|.
    pub f1_abs: f64,
    /// Whether Eq (3.14) holds there, so that the special point is a natural frequency.
    pub mode_exists: bool,
}

impl SpecialPoint {
    /// The flat row; `params` gives the radius for the speed in km/h.
    pub fn row(&self, params: &RollingParams) -> SpecialPointRow {
        SpecialPointRow {
            omega_rad_s: self.omega,
            f_hz: self.omega / std::f64::consts::TAU,
            speed_rad_s: self.speed,
            speed_kmh: params.speed_kmh(self.speed),
            p1_re: self.p1.re,
            p1_im: self.p1.im,
            p3_re: self.p3.re,
            p3_im: self.p3.im,
            eq_3_14_f1: self.f1.re,
            f1_abs: self.f1.norm(),
            mode_exists: self.mode_exists(),
        }
    }

    /// Whether a mode exists there: only if f1(x) = 0, i.e. x = 0 (a fourfold root).
    pub fn mode_exists(&self) -> bool {
        self.f1.norm() <= 1e-12 * (1.0 + self.x.norm_sqr())
    }
}

/// f1(x) = x² + 2 − 2cosh x.
pub fn f1(x: C64) -> C64 {
    x * x + 2.0 - 2.0 * x.cosh()
}

/// The special point ω*, Ω*, p1, p3 and the value of (3.14); an error when ω*² or Ω*² is not
/// positive for these coefficients.
pub fn special_point(p: &RollingParams) -> Result<SpecialPoint, RollingError> {
    let m = p.rho_r3();
    let (a0, a1, a2) = (p.a0, p.a1, p.a2);
    let w2 = (a0 - a2) / m;
    let o2 = a0 * (3.0 * a0 - a1 - a2) / (m * (a0 - a2));
    if !(w2 > 0.0 && o2 > 0.0 && w2.is_finite() && o2.is_finite()) {
        return Err(RollingError::NoSpecialPoint {
            a0,
            a1,
            a2,
            omega_sq: w2,
            speed_sq: o2,
        });
    }
    let (omega, speed) = (w2.sqrt(), o2.sqrt());
    // p1,3 = (i/2)[−mΩω/a0 ± √((mΩω/a0)² + 4)], the first form of the paper.
    let b = m * speed * omega / a0;
    let root = (b * b + 4.0).sqrt();
    let p1 = C64::new(0.0, 0.5 * (-b + root));
    let p3 = C64::new(0.0, 0.5 * (-b - root));
    let x = (p3 - p1) * (p.contact_angle - 2.0 * PI);
    let (al1, al2) = p.patch_edges();
    let f1v = f1(x);
    Ok(SpecialPoint {
        omega,
        speed,
        p1,
        p3,
        x,
        f1: f1v,
        f: ((p1 + p3) * (al1 + al2 + 2.0 * PI)).exp() * f1v,
    })
}

/// The numerical health of the special point (a closed form: nothing is iterated).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpecialHealth {
    /// Estimated relative error of ω* from the cancellation in a0 − a2 (half that of ω*²).
    pub omega_error: f64,
    /// Estimated relative error of Ω* from the cancellation in a0 − a2 and 3a0 − a1 − a2.
    pub speed_error: f64,
    /// The largest relative residual of the double-root conditions Q(p) = Q′(p) = 0 of the
    /// quartic (3.6) at (ω*, Ω*) for p = p1 and p = p3: |Q(p)|/Σ|c_k||p|^k and
    /// |Q′(p)|/Σk|c_k||p|^(k−1) (about ε when the two double roots are exact).
    pub residual: f64,
    /// Estimated relative error of f1(x) = x² + 2 − 2cosh x (Eq 3.14), which cancels as
    /// −x⁴/12 for small x (a contact angle near 2π): it decides `mode_exists`.
    pub f1_error: f64,
}

/// The health of the special point `s` of `p` (see [`SpecialHealth`]).
pub fn special_health(p: &RollingParams, s: &SpecialPoint) -> SpecialHealth {
    let (a0, a1, a2) = (p.a0, p.a1, p.a2);
    let e_w2 = cancellation_error(a0.abs() + a2.abs(), a0 - a2);
    let e_o2 = e_w2 + cancellation_error(3.0 * a0.abs() + a1.abs() + a2.abs(), 3.0 * a0 - a1 - a2);
    let c = quartic::coefficients(p, s.omega, s.speed);
    let mut residual = 0.0f64;
    for z in [s.p1, s.p3] {
        let (mut q, mut qs, mut d, mut ds) = (C64::new(0.0, 0.0), 0.0, C64::new(0.0, 0.0), 0.0);
        for (k, ck) in c.iter().enumerate() {
            q += ck * z.powi(k as i32);
            qs += ck.norm() * z.norm().powi(k as i32);
            if k > 0 {
                d += ck * k as f64 * z.powi(k as i32 - 1);
                ds += ck.norm() * k as f64 * z.norm().powi(k as i32 - 1);
            }
        }
        residual = residual.max(q.norm() / qs).max(d.norm() / ds);
    }
    let x = s.x;
    let f1_error = cancellation_error(x.norm_sqr() + 2.0 + 2.0 * x.cosh().norm(), s.f1.norm());
    SpecialHealth {
        omega_error: 0.5 * e_w2,
        speed_error: 0.5 * e_o2,
        residual,
        f1_error,
    }
}

/// [`special_point`] and the warnings of its numerical health (`tirevib rolling
/// special-point`). Eq (3.10) is a closed form, so no root is refined; what can go wrong:
/// - `cancellation`: ω* or Ω* has an estimated relative error above [`TARGET_ACCURACY`]
///   (a0 ≈ a2, or 3a0 ≈ a1 + a2);
/// - `residual`: the double-root conditions of (3.6) at (ω*, Ω*) hold only to more than
///   [`TARGET_ACCURACY`] ([`SpecialHealth::residual`]);
/// - `cancellation` of Eq (3.14): f1(x) has an estimated relative error above
///   [`TARGET_ACCURACY`] (x small: a contact angle near 2π), so `eq_3_14_f1` and
///   `mode_exists` are uncertain.
pub fn special_point_checked(p: &RollingParams) -> Result<(SpecialPoint, Vec<Warning>), RollingError> {
    let s = special_point(p)?;
    let w = special_warnings(&s, special_health(p, &s));
    Ok((s, w))
}

/// The warnings of [`special_point_checked`] for the special point `s` of health `h`.
fn special_warnings(s: &SpecialPoint, h: SpecialHealth) -> Vec<Warning> {
    let f_hz = s.omega / (2.0 * PI);
    let mut w = Vec::new();
    // f64::max drops a NaN; as f64::MAX it is the worst and raises the warning.
    let worst = finite_or_max(h.omega_error).max(finite_or_max(h.speed_error));
    w.extend(Warning::above(WarningKind::Cancellation, worst, TARGET_ACCURACY, || {
        format!(
            "rolling special point: omega* = {} rad/s and Omega* = {} rad/s cancel in a0 - a2 or 3a0 - a1 - a2 (estimated relative error {:.1e} of omega*, {:.1e} of Omega*; limit {TARGET_ACCURACY:e})",
            s.omega, s.speed, h.omega_error, h.speed_error
        )
    }));
    w.extend(Warning::above(WarningKind::Residual, h.residual, TARGET_ACCURACY, || {
        format!(
            "rolling special point: p1 and p3 are double roots of the quartic (3.6) at omega*, Omega* only to a relative residual of {:.1e} (limit {TARGET_ACCURACY:e})",
            h.residual
        )
    }));
    w.extend(Warning::above(WarningKind::Cancellation, h.f1_error, TARGET_ACCURACY, || {
        format!(
            "rolling special point: f1(x) = x^2 + 2 - 2 cosh x of Eq (3.14) cancels at |x| = {:.2e} (estimated relative error {:.1e}, limit {TARGET_ACCURACY:e}): eq_3_14_f1 and mode_exists are uncertain",
            s.x.norm(),
            h.f1_error
        )
    }));
    w.into_iter().map(|w| w.at(None, Some(s.speed), Some(f_hz))).collect()
}

/// The 4×4 matrix of (3.12) for the confluent basis (3.11)
/// (G1 + G2 α) e^{p1 α} + (G3 + G4 α) e^{p3 α}, rows in the order of (3.5).
pub fn double_pair_matrix(p1: C64, p3: C64, alpha1: f64, alpha2: f64) -> [[C64; 4]; 4] {
    let a = alpha1 + 2.0 * PI;
    let row = |al: f64, deriv: bool| -> [C64; 4] {
        let (e1, e3) = ((p1 * al).exp(), (p3 * al).exp());
        if deriv {
            [p1 * e1, (p1 * al + 1.0) * e1, p3 * e3, (p3 * al + 1.0) * e3]
        } else {
            [e1, e1 * al, e3, e3 * al]
        }
    };
    [row(a, false), row(alpha2, false), row(a, true), row(alpha2, true)]
}

/// The coefficients G1…G4 of (3.13) with G5* = 1.
pub fn double_pair_coefficients(p1: C64, p3: C64, alpha1: f64, alpha2: f64) -> [C64; 4] {
    let a = alpha1 + 2.0 * PI;
    let y = alpha2 - alpha1 - 2.0 * PI;
    let (e1, e3) = ((p1 * y).exp(), (p3 * y).exp());
    let d = (p3 - p1) * y;
    let (s1, s3) = ((-p1 * a).exp(), (-p3 * a).exp());
    [
        s1 * (-alpha2 * e1 + (alpha2 - d * a) * e3),
        s1 * (e1 - (1.0 - d) * e3),
        s3 * (-alpha2 * e3 + (alpha2 + d * a) * e1),
        s3 * (e3 - (1.0 + d) * e1),
    ]
}

/// Determinant of [`double_pair_matrix`] (to compare with Eq 3.14).
pub fn double_pair_determinant(p1: C64, p3: C64, alpha1: f64, alpha2: f64) -> C64 {
    let m = double_pair_matrix(p1, p3, alpha1, alpha2);
    linalg::det(&linalg::mat_from_fn(4, 4, |i, j| m[i][j]))
}

/// Remark 3: the fourfold root p = 0 (Ω = 0, a2 = −a1, ω² = −a2/m) when the coefficients
/// allow it (|a1 + a2| ≤ 1e-12 max|a|), with its ω.
pub fn fourfold_root(p: &RollingParams) -> Option<f64> {
    let scale = p.a0.abs().max(p.a1.abs()).max(p.a2.abs());
    let w2 = -p.a2 / p.rho_r3();
    ((p.a1 + p.a2).abs() <= 1e-12 * scale && w2 > 0.0).then(|| w2.sqrt())
}

/// One degenerate point of Remark 4 (p3 = −p1 at Ω = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OppositePair {
    /// ω \[rad/s\].
    pub omega: f64,
    /// p1 (p3 = −p1; both double).
    pub p1: C64,
    /// f = f1(2 p1 (Δα − 2π)), never zero for p1 ≠ 0.
    pub f: C64,
}

/// Remark 4: the (up to two) real positive ω at Ω = 0 with two double roots p1, −p1.
pub fn opposite_pairs(p: &RollingParams) -> Vec<OppositePair> {
    let m = p.rho_r3();
    let (a0, a1, a2) = (p.a0, p.a1, p.a2);
    let disc = a0 * (a0 + a1 + a2);
    if disc < 0.0 {
        return Vec::new();
    }
    let mut out = Vec::new();
    for sign in [-1.0, 1.0] {
        let w2 = (a1 + 2.0 * a0 + sign * 2.0 * disc.sqrt()) / m;
        if w2 > 0.0 {
            let p1 = C64::new((m * w2 - a1) / (2.0 * a0), 0.0).sqrt();
            out.push(OppositePair {
                omega: w2.sqrt(),
                p1,
                f: f1(2.0 * p1 * (p.contact_angle - 2.0 * PI)),
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rolling::{frequency, input_i, quartic};

    #[test]
    fn paper_special_point_of_input_i() {
        let p = input_i();
        let s = special_point(&p).unwrap();
        assert_eq!(format!("{:.5}", s.speed), "152.55168"); // printed 152.55167…
        assert!((s.speed - 152.55167).abs() < 1e-5, "{}", s.speed);
        assert!(
            (p.speed_kmh(s.speed) - 174.03705).abs() < 1e-5,
            "{}",
            p.speed_kmh(s.speed)
        );
        assert!(
            (s.omega / (2.0 * PI) - 92.019909).abs() < 1e-6,
            "{}",
            s.omega / (2.0 * PI)
        );
        // Eq (3.14): f1 = −235.7, no mode.
        assert!((s.f1.re + 235.7).abs() < 0.05 && s.f1.im.abs() < 1e-9, "{}", s.f1);
        assert!(!s.mode_exists());
        // The second closed form of p1,3.
        let q = (p.a1 + p.a2) / p.a0;
        assert!((s.p1.im - 0.5 * ((3.0 - q).sqrt() + (7.0 - q).sqrt())).abs() < 1e-12);
        assert!((s.p3.im - 0.5 * ((3.0 - q).sqrt() - (7.0 - q).sqrt())).abs() < 1e-12);
    }

    #[test]
    fn special_point_really_has_two_double_roots() {
        let p = input_i();
        let s = special_point(&p).unwrap();
        let c = quartic::coefficients(&p, s.omega, s.speed);
        // a0 (p − p1)²(p − p3)² reproduces (3.6).
        let prod = crate::numerics::poly::from_roots(&[s.p1, s.p1, s.p3, s.p3]);
        for k in 0..5 {
            assert!((prod[k] * p.a0 - c[k]).norm() < 1e-9 * p.a1.abs(), "{k}");
        }
        let terms: f64 = quartic::discriminant_coefficients(&p, s.speed)
            .iter()
            .enumerate()
            .map(|(k, d)| (d * s.omega.powi(2 * k as i32)).abs())
            .sum();
        assert!(quartic::discriminant(&p, s.omega, s.speed).abs() < 1e-12 * terms);
    }

    #[test]
    fn eq_3_14_is_the_determinant_of_3_12_and_3_13_solves_three_rows() {
        let p = input_i();
        let s = special_point(&p).unwrap();
        let (a1, a2) = p.patch_edges();
        let det = double_pair_determinant(s.p1, s.p3, a1, a2);
        assert!((det - s.f).norm() < 1e-9 * s.f.norm(), "{det} vs {}", s.f);
        let m = double_pair_matrix(s.p1, s.p3, a1, a2);
        let g = double_pair_coefficients(s.p1, s.p3, a1, a2);
        let rows: Vec<C64> = (0..4).map(|i| (0..4).map(|j| m[i][j] * g[j]).sum()).collect();
        let gn = g.iter().map(|z| z.norm()).fold(0.0, f64::max);
        for (i, r) in rows.iter().take(3).enumerate() {
            assert!(r.norm() < 1e-12 * gn, "row {i}: {r}");
        }
        // Fourth row: the paper says f e^{−(2p1+2p3)(α1+2π)}; with (3.13) as printed it is
        // minus that (a sign of the arbitrary G5*, harmless for the zero set; noted in ERRATA).
        let want = -s.f * (-(2.0 * s.p1 + 2.0 * s.p3) * (a1 + 2.0 * PI)).exp();
        assert!((rows[3] - want).norm() < 1e-9 * want.norm(), "{} vs {want}", rows[3]);
    }

    #[test]
    fn the_spurious_free_function_is_nonzero_at_the_special_point() {
        // F is the minor of the transfer matrix, valid at multiple roots: the confluent form
        // gives f = −e^{Σp α2}(p3 − p1)⁴ M, so F ≠ 0 agrees with f1 ≠ 0.
        let p = input_i();
        let s = special_point(&p).unwrap();
        let v = frequency::char_value(&p, s.omega, s.speed).unwrap();
        assert!(v.from_transfer_matrix);
        let m = frequency::transfer_minor(&p, s.omega, s.speed);
        let (_, a2) = p.patch_edges();
        let want = -((2.0 * (s.p1 + s.p3)) * a2).exp() * (s.p3 - s.p1).powi(4) * m;
        assert!((want - s.f).norm() < 1e-6 * s.f.norm(), "{want} vs {}", s.f);
        assert!(v.value.abs() > 1e-3 * frequency::char_value(&p, s.omega * 1.05, s.speed).unwrap().value.abs());
    }

    #[test]
    fn special_point_warnings_fire_only_when_deserved() {
        let p = input_i();
        let (_, w) = special_point_checked(&p).unwrap();
        assert!(w.is_empty(), "{w:?}");
        let h = special_health(&p, &special_point(&p).unwrap());
        assert!(
            h.residual < 1e-12 && h.omega_error < 1e-14 && h.f1_error < 1e-14,
            "{h:?}"
        );
        // a2 within 1e-11 of a0 (both negative), on the side where a0 − a2 > 0: ω*² = (a0 − a2)/m
        // keeps about 5 digits. On the other side, and at a2 = a0, there is no special point: a
        // typed error that names the coefficients.
        let mut q = p;
        for a2 in [q.a0 * (1.0 - 1e-11), q.a0] {
            q.a2 = a2;
            let e = special_point_checked(&q).unwrap_err();
            assert!(
                matches!(e, RollingError::NoSpecialPoint { omega_sq, .. } if omega_sq <= 0.0),
                "{e}"
            );
            assert!(
                e.to_string().contains("a0 = -8045.37") && e.to_string().contains("(a0 - a2)"),
                "{e}"
            );
        }
        q.a2 = q.a0 * (1.0 + 1e-11);
        let (_, w) = special_point_checked(&q).unwrap();
        assert_eq!(w.len(), 1, "{w:?}");
        assert_eq!(w[0].kind, WarningKind::Cancellation);
        assert!(w[0].message.contains("a0 - a2"), "{}", w[0].message);
        assert!(w[0].value > 1e-6 && w[0].speed_rad_s.is_some() && w[0].f_hz.is_some());
        // ω* moved by a relative 1e-5 (as a wrong closed form would): p1 and p3 are no longer
        // double roots there; 1e-9 is within the limit.
        let s = special_point(&p).unwrap();
        for (e, flagged) in [(1e-5, true), (1e-9, false)] {
            let moved = SpecialPoint {
                omega: s.omega * (1.0 + e),
                ..s
            };
            let h = special_health(&p, &moved);
            let w = special_warnings(&moved, h);
            assert_eq!(w.len(), usize::from(flagged), "{e}: {h:?} {w:?}");
            assert!(
                w.iter()
                    .all(|w| w.kind == WarningKind::Residual && w.value == h.residual),
                "{w:?}"
            );
        }
        // An error estimate that is NaN (one of two) is the worst, not dropped by max.
        let healthy = special_health(&p, &s);
        for h in [
            SpecialHealth {
                omega_error: f64::NAN,
                ..healthy
            },
            SpecialHealth {
                speed_error: f64::NAN,
                ..healthy
            },
        ] {
            let w = special_warnings(&s, h);
            assert_eq!(w.len(), 1, "{h:?} {w:?}");
            assert_eq!((w[0].kind, w[0].value), (WarningKind::Cancellation, f64::MAX));
        }
        // A contact angle 1e-3 short of 2 pi: x is small and f1(x) ~ -x^4/12 cancels.
        let mut q = p;
        q.contact_angle = 2.0 * PI - 1e-3;
        let (s, w) = special_point_checked(&q).unwrap();
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(w[0].message.contains("Eq (3.14)"), "{} ({})", w[0].message, s.x);
    }

    #[test]
    fn remarks_3_and_4() {
        let p = input_i();
        assert_eq!(fourfold_root(&p), None); // a2 ≠ −a1 for Input I
        let mut q = p;
        q.a2 = -q.a1;
        let w = fourfold_root(&q).unwrap();
        let r = quartic::roots(&q, w, 0.0).unwrap();
        assert!(r.iter().all(|z| z.norm() < 1e-3), "{r:?}");
        let pairs = opposite_pairs(&p);
        for op in &pairs {
            let c = quartic::coefficients(&p, op.omega, 0.0);
            let prod = crate::numerics::poly::from_roots(&[op.p1, op.p1, -op.p1, -op.p1]);
            for k in 0..5 {
                assert!((prod[k] * p.a0 - c[k]).norm() < 1e-8 * p.a1.abs(), "{k}");
            }
            assert!(op.f.norm() > 1.0);
        }
    }
}
