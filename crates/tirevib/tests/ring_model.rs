//! The ring model against the paper (Tielking 1965), closed-form limits and invariants.

use proptest::prelude::*;
use std::f64::consts::PI;
use tirevib::ring::{self, extensible, inextensible, Direction, RingModel, RingParams, RingSettings};

/// The settings of one ring sweep.
fn settings<const K: usize>(n: [u32; K], speeds: &[f64], model: RingModel) -> RingSettings {
    RingSettings::default()
        .n(n)
        .unwrap()
        .speeds_rad_s(speeds)
        .unwrap()
        .model(model)
}

fn wrangler() -> RingParams {
    tirevib::tyre::preset("ring-wrangler").unwrap().tyre.ring.unwrap()
}

fn nafems() -> RingParams {
    tirevib::tyre::preset("ring-nafems-steel").unwrap().tyre.ring.unwrap()
}

#[test]
fn table_one_node_speed_ratios() {
    // Printed digits of Table I.
    let printed = [(2, 0.6, 1), (3, 0.8, 1), (4, 0.882, 3), (5, 0.923, 3)];
    for (s, v, digits) in printed {
        let r = inextensible::node_speed_ratio(s);
        let rounded = (r * 10f64.powi(digits)).round() / 10f64.powi(digits);
        assert_eq!(rounded, v, "s = {s}: {r}");
    }
    // Exact fractions (ERRATA): 3/5, 4/5, 15/17, 12/13.
    for (s, num, den) in [(2, 3.0, 5.0), (3, 4.0, 5.0), (4, 15.0, 17.0), (5, 12.0, 13.0)] {
        assert!((inextensible::node_speed_ratio(s) - num / den).abs() < 1e-12);
    }
}

#[test]
fn node_speed_is_independent_of_foundation_and_pressure() {
    // Eq (41): neither k nor p0 enters. The mode rows carry the same ratio for any support.
    let mut p = wrangler();
    let a = ring::inextensible_modes(&p, 3, 80.0).unwrap();
    p.foundation_stiffness *= 3.0;
    p.pressure *= 0.1;
    let b = ring::inextensible_modes(&p, 3, 80.0).unwrap();
    assert_eq!(a[0].node_speed_ratio, b[0].node_speed_ratio);
    assert!((a[0].standing_hz - b[0].standing_hz).abs() > 1.0);
}

#[test]
fn frequencies_satisfy_eq_28_to_round_off() {
    let p = wrangler();
    for s in 1..=10 {
        for &om in &[0.0, 25.0, 100.0, -60.0] {
            let [pp, pm] = inextensible::roots(&p, s, om).unwrap();
            let scale = pp.abs().max(pm.abs()).powi(2) * ((s * s) as f64 + 1.0);
            for root in [pp, pm] {
                let r = inextensible::eq28_residual(&p, s, om, root);
                assert!(r.abs() <= 1e-12 * scale, "s={s} Ω={om} p={root} residual {r}");
            }
        }
    }
}

#[test]
fn eq30_and_eq40_agree() {
    // ERRATA: Eq (29)'s first term is 4Ω²s²/(s²+1)² and Eq (40)'s rotation term has (s²+1)².
    let p = wrangler();
    for s in 1..=8 {
        for &om in &[0.0, 10.0, 150.0] {
            let a = inextensible::pbar_squared(&p, s, om);
            let b = inextensible::pbar_squared_eq30(&p, s, om);
            assert!((a - b).abs() <= 1e-12 * a.abs().max(1.0), "s={s}: {a} vs {b}");
        }
    }
}

#[test]
fn classical_inextensional_ring_at_rest() {
    // No foundation, no pressure, Ω = 0: p² = EI/(ρA a⁴) s²(s²−1)²/(s²+1).
    let p = nafems();
    let k = p.bending_coefficient();
    for s in 2..=10u32 {
        let sf = s as f64;
        let exact = (k * sf * sf * (sf * sf - 1.0).powi(2) / (sf * sf + 1.0)).sqrt();
        let got = inextensible::pbar(&p, s, 0.0).unwrap();
        assert!((got - exact).abs() <= 1e-14 * exact);
    }
    // s = 1 is the rigid translation: zero without foundation and pressure.
    assert_eq!(inextensible::pbar(&p, 1, 0.0).unwrap(), 0.0);
}

#[test]
fn nafems_free_ring_frequencies() {
    // Steel ring, E = 200 GPa, ρ = 8000, R = 1 m, d = 0.1 m (h = d√12/4): 53.38, 150.99, 289.51 Hz.
    let p = nafems();
    for (s, f) in [(2, 53.38), (3, 150.99), (4, 289.51)] {
        let got = inextensible::pbar(&p, s, 0.0).unwrap() / (2.0 * PI);
        assert!((got - f).abs() < 0.005, "s = {s}: {got} Hz");
    }
}

#[test]
fn forward_and_backward_waves() {
    let p = wrangler();
    let om = 100.0;
    for s in 2..=6u32 {
        let [b, f] = ring::inextensible_modes(&p, s, om).unwrap();
        assert_eq!(b.direction, Direction::Backward);
        assert_eq!(f.direction, Direction::Forward);
        // Rotating frame: backward higher by 2 × 2Ωs/(s²+1).
        let shift = inextensible::rotating_shift(s, om) / (2.0 * PI);
        assert!((b.f_rotating_hz - f.f_rotating_hz - 2.0 * shift).abs() < 1e-9);
        // Fixed frame (Eqs 33–34): forward higher, split 2 s Ω (s²−1)/(s²+1).
        let split = 2.0 * s as f64 * om * inextensible::node_speed_ratio(s) / (2.0 * PI);
        assert!((f.f_fixed_hz - b.f_fixed_hz - split).abs() < 1e-9);
        assert_eq!(f.direction_fixed, Direction::Forward);
        // Both share p̄.
        assert_eq!(b.standing_hz, f.standing_hz);
    }
    // At rest the pair is degenerate.
    let [b, f] = ring::inextensible_modes(&p, 3, 0.0).unwrap();
    assert!((b.f_rotating_hz - f.f_rotating_hz).abs() < 1e-12);
    assert_eq!(b.f_fixed_hz, b.f_rotating_hz);
}

#[test]
fn standing_wave_eq_39_is_the_sum_of_eq_34_waves() {
    let p = wrangler();
    let (s, om, a) = (3u32, 70.0, 0.4);
    let pb = inextensible::pbar(&p, s, om).unwrap();
    let sf = s as f64;
    let r = (sf * sf - 1.0) / (sf * sf + 1.0);
    for k in 0..20 {
        let (phi, t) = (0.31 * k as f64, 0.0013 * k as f64);
        let w1 = a * (sf * phi - r * sf * om * t + pb * t).sin();
        let w2 = a * (sf * phi - r * sf * om * t - pb * t).sin();
        let w = inextensible::standing_wave(&p, s, om, a, phi, t).unwrap();
        assert!((w - (w1 + w2)).abs() < 1e-12);
    }
}

#[test]
fn critical_speed_is_where_pbar_vanishes() {
    let p = wrangler();
    for s in 2..=8 {
        let c = inextensible::critical_speed(&p, s).unwrap();
        assert!(inextensible::pbar_squared(&p, s, c).abs() < 1e-9 * inextensible::pbar_squared(&p, s, 0.0));
        assert!(inextensible::pbar(&p, s, 0.999 * c).is_ok());
        let e = inextensible::pbar(&p, s, 1.001 * c).unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("critical speed") && msg.contains("imaginary"), "{msg}");
        // The standing-wave speed (backward wave fixed in space) comes first.
        let w = inextensible::standing_wave_speed(&p, s).unwrap();
        assert!(w < c);
        let [bw, _] = inextensible::roots(&p, s, w).unwrap();
        assert!((bw - s as f64 * w).abs() < 1e-9 * bw.abs());
    }
    assert!(inextensible::critical_speed(&p, 1).is_none());
}

#[test]
fn modes_list_unstable_speeds_instead_of_nan() {
    let p = wrangler();
    let c = inextensible::critical_speed(&p, 2).unwrap();
    let res = ring::modes(&p, &settings([2, 3], &[0.0, 1.5 * c], RingModel::Inextensible)).unwrap();
    assert!(res
        .modes
        .iter()
        .all(|m| m.f_rotating_hz.is_finite() && m.f_fixed_hz.is_finite()));
    assert!(res.unstable.iter().any(|u| u.n == 2 && u.speed_rad_s == 1.5 * c));
}

#[test]
fn extensible_ring_tends_to_the_inextensible_one() {
    // Raise the membrane stiffness E h by λ at fixed bending stiffness E h³ and mass ρh:
    // h → h/√λ, E → λ^{3/2} E, ρ → √λ ρ. Then K and H are unchanged and E/(ρa²) grows by λ.
    let base = wrangler();
    for &om in &[0.0, 120.0] {
        for s in 2..=6u32 {
            let exact = inextensible::roots(&base, s, om).unwrap();
            let mut prev = f64::INFINITY;
            for lambda in [1.0f64, 10.0, 100.0, 1000.0, 10000.0] {
                let mut p = base;
                p.youngs_modulus = base.youngs_modulus * lambda.powf(1.5);
                p.thickness = base.thickness / lambda.sqrt();
                p.density = base.density * lambda.sqrt(); // keep ρh (mass per area) fixed
                assert!(
                    (p.bending_coefficient() - base.bending_coefficient()).abs() < 1e-9 * base.bending_coefficient()
                );
                assert!(
                    (p.support_coefficient() - base.support_coefficient()).abs() < 1e-9 * base.support_coefficient()
                );
                let r = extensible::roots(&p, s, om).unwrap();
                let mut bend = [r[0].p, r[1].p];
                bend.sort_by(|a, b| b.total_cmp(a));
                let err = (bend[0] - exact[0]).abs().max((bend[1] - exact[1]).abs()) / exact[0].abs();
                assert!(err < prev || err < 1e-12, "s={s} Ω={om} λ={lambda}: {err} !< {prev}");
                prev = err;
            }
            assert!(prev < 1e-4, "s = {s}, Ω = {om}: relative gap {prev} at λ = 1e4");
        }
    }
}

#[test]
fn extensible_roots_are_null_vectors_of_the_2x2_matrix() {
    let p = wrangler();
    for s in 1..=6u32 {
        let r = extensible::roots(&p, s, 90.0).unwrap();
        for root in r {
            let m = extensible::matrix(&p, s, 90.0, root.p);
            let scale = m[0][0].norm() + m[0][1].norm() + m[1][1].norm();
            for row in m {
                let res = row[0] * root.w + row[1] * root.v;
                assert!(res.norm() <= 1e-8 * scale, "s={s} p={} residual {}", root.p, res.norm());
            }
        }
        // Bending pair nearly inextensible, extensional pair not.
        assert!(r[0].strain_ratio < 0.05 && r[1].strain_ratio < 0.05);
        assert!(r[2].strain_ratio > 0.3 && r[3].strain_ratio > 0.3);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Ω → −Ω mirrors the wave pair: p₊(−Ω) = −p₋(Ω).
    #[test]
    fn speed_reversal_mirrors_the_pair(s in 1u32..12, om in 0.0f64..150.0, kf in 0.0f64..5e7, p0 in 0.0f64..4e5) {
        let mut p = wrangler();
        p.foundation_stiffness = kf;
        p.pressure = p0;
        if let (Ok(a), Ok(b)) = (inextensible::roots(&p, s, om), inextensible::roots(&p, s, -om)) {
            prop_assert!((a[0] + b[1]).abs() <= 1e-9 * a[0].abs().max(1.0));
            prop_assert!((a[1] + b[0]).abs() <= 1e-9 * a[0].abs().max(1.0));
        }
    }

    /// Ω → −Ω keeps each wave's labels: the forward wave (travelling with the spin) has the same
    /// rotating and fixed frequencies and the same directions at either spin.
    #[test]
    fn speed_reversal_keeps_directions(s in 1u32..12, om in 1.0f64..150.0, kf in 0.0f64..5e7) {
        let mut p = wrangler();
        p.foundation_stiffness = kf;
        let mut both = Vec::new();
        if let (Ok(a), Ok(b)) = (ring::inextensible_modes(&p, s, om), ring::inextensible_modes(&p, s, -om)) {
            both.push((a.to_vec(), b.to_vec()));
        }
        if let (Ok(a), Ok(b)) = (ring::extensible_modes(&p, s, om), ring::extensible_modes(&p, s, -om)) {
            both.push((a.to_vec(), b.to_vec()));
        }
        for (plus, minus) in both {
            for a in &plus {
                let twin = minus.iter().find(|b| {
                    b.branch == a.branch
                        && b.direction == a.direction
                        && (b.f_rotating_hz - a.f_rotating_hz).abs() <= 1e-9 * a.f_rotating_hz.max(1.0)
                });
                prop_assert!(twin.is_some(), "{:?} has no twin in {:?}", a, minus);
                let b = twin.unwrap();
                prop_assert_eq!(b.direction_fixed, a.direction_fixed);
                prop_assert!((b.f_fixed_hz - a.f_fixed_hz).abs() <= 1e-9 * a.f_fixed_hz.max(1.0));
                prop_assert!((b.p_rad_s + a.p_rad_s).abs() <= 1e-9 * a.p_rad_s.abs().max(1.0));
            }
        }
    }

    /// The quartic's bending pair brackets the same centre as the inextensible one for stiff rings.
    #[test]
    fn extensible_quartic_roots_are_roots(s in 1u32..10, om in -150.0f64..150.0) {
        let p = wrangler();
        let q = extensible::quartic(&p, s, om);
        let r = extensible::roots(&p, s, om).unwrap();
        for root in r {
            let x = root.p;
            let v = q[0] + x * (q[1] + x * (q[2] + x * (q[3] + x * q[4])));
            let scale = q[0].abs() + (q[1] * x).abs() + (q[2] * x * x).abs() + x.powi(4);
            prop_assert!(v.abs() <= 1e-9 * scale);
        }
    }
}

#[test]
fn settings_check_their_ranges_and_name_the_field() {
    let e = RingSettings::default().speeds_rad_s(&[0.0, 2e5]).unwrap_err();
    assert_eq!(
        e.to_string(),
        r#"speeds_rad_s = "200000" is invalid: allowed range [-100000, 100000] rad/s"#
    );
    assert_eq!(
        e.for_field("--speeds").to_string(),
        r#"--speeds = "200000" is invalid: allowed range [-100000, 100000] rad/s"#
    );
    let e = RingSettings::default().n([2, 0]).unwrap_err().to_string();
    assert_eq!(e, r#"n = "0" is invalid: allowed range [1, 10000]"#);
    assert!(RingSettings::default().n([-3i64]).is_err());
    assert!(RingSettings::default().n(Vec::<u32>::new()).is_err());
    assert!(RingSettings::default().speeds_rad_s(&[f64::NAN]).is_err());
    let e = ring::ShapeSettings::default().points(1).unwrap_err().to_string();
    assert_eq!(e, r#"points = "1" is invalid: allowed range [2, 1000000]"#);
    assert!(ring::ShapeSettings::default().time_s(2e6).is_err());
    let d = RingSettings::default();
    assert_eq!(
        (d.get_n(), d.get_speeds_rad_s(), d.get_model()),
        (&[2, 3, 4, 5, 6, 7, 8][..], &[0.0, 50.0, 100.0][..], RingModel::Both)
    );
}

#[test]
fn campbell_points_are_the_inextensible_modes_with_gaps_beyond_the_critical_speed() {
    let p = wrangler();
    let c = inextensible::critical_speed(&p, 2).unwrap();
    let speeds = [0.0, 0.5 * c, 1.5 * c];
    let res = ring::campbell(&p, &settings([2, 3], &speeds, RingModel::Both)).unwrap();
    let modes = ring::modes(&p, &settings([2, 3], &speeds, RingModel::Inextensible)).unwrap();
    assert_eq!(res.points.len(), modes.modes.len());
    for (q, m) in res.points.iter().zip(&modes.modes) {
        assert_eq!(
            (q.n, q.speed_rad_s, q.direction, q.direction_fixed),
            (m.n, m.speed_rad_s, m.direction, m.direction_fixed)
        );
        assert_eq!((q.f_rotating_hz, q.f_fixed_hz), (m.f_rotating_hz, m.f_fixed_hz));
    }
    assert!(res.unstable.iter().any(|u| u.n == 2 && u.speed_rad_s == 1.5 * c));
    assert!(!res.points.iter().any(|q| q.n == 2 && q.speed_rad_s == 1.5 * c));
    assert_eq!(res.unstable, modes.unstable);
}
