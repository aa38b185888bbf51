//! Model-level checks of the rolling tyre: the second method (shooting), the spurious zeros
//! of the paper's f, limits and symmetries.

use crate::support::bisect;
use tirevib::rolling::{frequency, quartic, unloaded, RollingParams};
use tirevib::C64;

use std::f64::consts::PI;

fn input_i() -> RollingParams {
    *tirevib::tyre::preset("input-i").unwrap().tyre.rolling().unwrap()
}

const OM200: f64 = 2.0 * PI * 200.0;

/// Second method: classical RK4 shooting on (3.4) as a first-order system, from the clamped
/// state at α2 with the two initial vectors (0,0,1,0) and (0,0,0,1) over the free arc; the
/// frequency function is the 2×2 determinant of (X, X′) at α1 + 2π times the realising phase.
/// Uses neither the roots nor the matrix exponential.
fn shooting(p: &RollingParams, omega: f64, speed: f64) -> f64 {
    const STEPS: usize = 4000;
    let c = quartic::coefficients(p, omega, speed);
    let rhs = |y: [C64; 4]| -> [C64; 4] {
        let d4 = -(c[0] * y[0] + c[1] * y[1] + c[2] * y[2] + c[3] * y[3]) / p.a0;
        [y[1], y[2], y[3], d4]
    };
    let h = p.free_arc() / STEPS as f64;
    let step = |y: [C64; 4]| -> [C64; 4] {
        let add = |a: [C64; 4], b: [C64; 4], s: f64| -> [C64; 4] { std::array::from_fn(|i| a[i] + b[i] * s) };
        let k1 = rhs(y);
        let k2 = rhs(add(y, k1, h / 2.0));
        let k3 = rhs(add(y, k2, h / 2.0));
        let k4 = rhs(add(y, k3, h));
        std::array::from_fn(|i| y[i] + (k1[i] + k2[i] * 2.0 + k3[i] * 2.0 + k4[i]) * (h / 6.0))
    };
    let z = C64::new(0.0, 0.0);
    let one = C64::new(1.0, 0.0);
    let (mut u, mut v) = ([z, z, one, z], [z, z, z, one]);
    for _ in 0..STEPS {
        u = step(u);
        v = step(v);
    }
    let m = u[0] * v[1] - v[0] * u[1];
    (m * frequency::realising_phase(p, omega, speed)).re
}

#[test]
fn natural_frequencies_agree_with_rk4_shooting() {
    let p = input_i();
    for &speed in &[0.0, 151.0, 154.0] {
        let w = frequency::natural_frequencies(&p, speed, OM200).unwrap();
        assert!(w.len() >= 8, "{speed}: {w:?}");
        for &om in &w {
            let (a, b) = (om * (1.0 - 1e-5), om * (1.0 + 1e-5));
            let z = bisect(|x| shooting(&p, x, speed), a, b).unwrap_or_else(|| panic!("{speed} {om}: no sign change"));
            assert!((z - om).abs() <= 1e-6 * om, "{speed}: {z} vs {om}");
        }
    }
    // The shooting function has no other sign change below 200 Hz at 151 rad/s.
    let speed = 151.0;
    let w = frequency::natural_frequencies(&p, speed, OM200).unwrap();
    let grid = tirevib::linspace(1.0, OM200, 401);
    let vals: Vec<f64> = grid.iter().map(|&x| shooting(&p, x, speed)).collect();
    let changes = vals.windows(2).filter(|v| v[0] * v[1] < 0.0).count();
    assert_eq!(changes, w.len());
}

#[test]
fn scan_finds_every_zero_seen_on_a_fine_grid() {
    let p = input_i();
    // Multiples of 20 rad/s plus the closest veering of Input I (L1/L2, 0.03 Hz at 104 rad/s).
    for speed in (0..=10).map(|k| 20.0 * k as f64).chain([104.0, 104.5]) {
        let w = frequency::natural_frequencies(&p, speed, OM200).unwrap();
        let grid = tirevib::linspace(0.0, OM200, 10_001);
        let vals: Vec<f64> = grid
            .iter()
            .map(|&x| frequency::char_value(&p, x, speed).unwrap().value)
            .collect();
        let changes = vals.windows(2).filter(|v| v[0] * v[1] < 0.0).count();
        assert_eq!(changes, w.len(), "speed {speed}: {w:?}");
    }
}

#[test]
fn paper_f_has_the_discriminant_zeros_and_f_does_not() {
    let p = input_i();
    let (al1, _) = p.patch_edges();
    for &(speed, lo, hi) in &[(152.55, 106.0, 107.0), (154.0, 91.7, 91.85), (154.0, 91.9, 92.0)] {
        let zd = quartic::discriminant_zeros(&p, speed, OM200).unwrap();
        let wd = *zd.iter().find(|&&w| (lo..hi).contains(&(w / (2.0 * PI)))).unwrap();
        let nf = frequency::natural_frequencies(&p, speed, OM200).unwrap();
        assert!(
            nf.iter().all(|&w| (w - wd).abs() > 2.0 * PI * 0.05),
            "a true mode near {wd}"
        );
        let raw = |om: f64| frequency::paper_f(&p, &quartic::roots(&p, om, speed).unwrap(), al1).norm();
        let fr = |om: f64| frequency::char_value(&p, om, speed).unwrap().value.abs();
        let near = [wd - 2.0 * PI * 0.5, wd + 2.0 * PI * 0.5];
        let raw_ref = near.iter().map(|&x| raw(x)).fold(0.0, f64::max);
        let f_ref = near.iter().map(|&x| fr(x)).fold(0.0, f64::max);
        assert!(
            raw(wd) < 1e-3 * raw_ref,
            "{speed}: paper f at D zero {} vs {}",
            raw(wd),
            raw_ref
        );
        assert!(fr(wd) > 1e-2 * f_ref, "{speed}: F at D zero {} vs {}", fr(wd), f_ref);
    }
    // And at a true natural frequency both vanish.
    let w = frequency::natural_frequencies(&p, 154.0, OM200).unwrap()[0];
    let r = quartic::roots(&p, w, 154.0).unwrap();
    let r2 = quartic::roots(&p, w * 1.01, 154.0).unwrap();
    assert!(frequency::paper_f(&p, &r, al1).norm() < 1e-8 * frequency::paper_f(&p, &r2, al1).norm());
}

#[test]
fn patch_position_changes_only_the_phase_of_f() {
    let p = input_i();
    for &(f, speed) in &[(80.0, 151.0), (150.0, 40.0), (95.0, 0.0)] {
        let om = 2.0 * PI * f;
        let r = quartic::roots(&p, om, speed).unwrap();
        let sum: C64 = r.iter().sum();
        let f0 = frequency::paper_f(&p, &r, -PI - 0.15);
        for &al1 in &[0.0, 1.0, -2.5, 4.0] {
            let f1 = frequency::paper_f(&p, &r, al1);
            assert!((f1.norm() - f0.norm()).abs() < 1e-10 * f0.norm());
            let want = f0 * (sum * (al1 + PI + 0.15)).exp();
            assert!((f1 - want).norm() < 1e-10 * f0.norm());
        }
        // With the patch centred at −π (α1 + α2 = −2π) f is real or imaginary only at Ω = 0.
        if speed == 0.0 {
            assert!(f0.re.abs().min(f0.im.abs()) < 1e-10 * f0.norm(), "{f0}");
        }
    }
}

#[test]
fn spectrum_is_even_in_speed() {
    // α → −α maps (3.4) at Ω onto (3.4) at −Ω and the free arc onto itself.
    let p = input_i();
    for &s in &[37.0, 151.0] {
        let a = frequency::natural_frequencies(&p, s, OM200).unwrap();
        let b = frequency::natural_frequencies(&p, -s, OM200).unwrap();
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() < 1e-9 * x, "{x} {y}");
        }
    }
}

#[test]
fn vanishing_patch_is_a_ring_clamped_at_one_point_not_the_free_ring() {
    let p = input_i();
    let mut p0 = p;
    p0.contact_angle = 0.0;
    let mut pe = p;
    pe.contact_angle = 1e-7;
    let w0 = frequency::natural_frequencies(&p0, 0.0, OM200).unwrap();
    let we = frequency::natural_frequencies(&pe, 0.0, OM200).unwrap();
    assert_eq!(w0.len(), we.len());
    for (a, b) in w0.iter().zip(&we) {
        assert!((a - b).abs() < 1e-5 * a, "{a} {b}");
    }
    // The free ring's frequencies (X = e^{inα}) are not among them: X = X′ = 0 at one point
    // excludes every combination of cos nα, sin nα.
    let free = unloaded::modes(&p, 0.0, OM200);
    for m in &free {
        let d = w0.iter().map(|w| (w - m.omega).abs()).fold(f64::INFINITY, f64::min);
        assert!(d > 2.0 * PI * 0.05, "n = {}: {} Hz", m.n, m.omega / (2.0 * PI));
    }
    // At Ω = 0 the problem is a Rayleigh quotient, ω² = ∫(−a0|X″|² + a1|X′|² − a2|X|²) /
    // (m∫(|X′|² + |X|²)), positive for Input I's signs; the clamped functions are a subspace of
    // the periodic ones, so by min-max the k-th clamped ω is at least the k-th free ω
    // (free pairs n ≥ 1 counted twice).
    for (k, w) in w0.iter().enumerate() {
        if let Some(f) = free.get(k) {
            assert!(*w >= f.omega, "k = {k}: {w} < {}", f.omega);
        }
    }
    // A longer patch shortens the clamped arc (a subspace again, extending by zero): every
    // frequency rises.
    let w3 = frequency::natural_frequencies(&p, 0.0, OM200).unwrap();
    for (a, b) in w0.iter().zip(&w3) {
        assert!(b > a, "{a} {b}");
    }
}

#[test]
fn spurious_free_function_is_real_and_smooth_through_a_double_root() {
    let p = input_i();
    let sp = tirevib::rolling::special::special_point(&p).unwrap();
    // Across ω* at Ω*: the root formula and the transfer-matrix form agree on both sides.
    for k in -5..=5 {
        let om = sp.omega * (1.0 + k as f64 * 2e-4);
        let v = frequency::char_value(&p, om, sp.speed).unwrap();
        assert!(v.imag.abs() < 1e-8 * v.value.abs().max(1e-300), "{k}: {v:?}");
        let m = frequency::transfer_minor(&p, om, sp.speed) * frequency::realising_phase(&p, om, sp.speed);
        let m = m * (-v.log_scale).exp();
        assert!((m.re - v.value).abs() < 1e-7 * m.norm(), "{k}: {} vs {}", m.re, v.value);
    }
}

mod invariants {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

        /// For random frequencies and speeds: F is real, the root formula equals the
        /// compound-matrix minor, and the closed-form discriminant equals the root product.
        #[test]
        fn spurious_free_function_and_discriminant(f in 1.0f64..250.0, speed in -200.0f64..200.0) {
            let p = input_i();
            let om = 2.0 * PI * f;
            let v = frequency::char_value(&p, om, speed).unwrap();
            let m = frequency::transfer_minor(&p, om, speed) * frequency::realising_phase(&p, om, speed)
                * (-v.log_scale).exp();
            prop_assert!((m.re - v.value).abs() <= 1e-8 * m.norm().max(1e-300));
            prop_assert!(m.im.abs() <= 1e-8 * m.norm().max(1e-300));
            let r = quartic::roots(&p, om, speed).unwrap();
            let prod = quartic::discriminant_from_roots(p.a0, &r);
            let terms: f64 = quartic::discriminant_coefficients(&p, speed)
                .iter()
                .enumerate()
                .map(|(k, d)| (d * om.powi(2 * k as i32)).abs())
                .sum();
            prop_assert!((quartic::discriminant(&p, om, speed) - prod.re).abs() <= 1e-9 * terms);
        }
    }
}

#[test]
fn settings_check_their_ranges_and_modes_follow_them() {
    use tirevib::rolling::{self, RollingSettings, ShapeSettings, Which};
    let e = RollingSettings::default().fmax_hz(-5.0).unwrap_err();
    assert_eq!(
        e.to_string(),
        r#"fmax_hz = "-5" is invalid: allowed range (0, 5000] Hz"#
    );
    assert_eq!(
        e.for_field("--fmax").to_string(),
        r#"--fmax = "-5" is invalid: allowed range (0, 5000] Hz"#
    );
    let e = RollingSettings::default()
        .speeds_rad_s(&[3000.0])
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        r#"speeds_rad_s = "3000" is invalid: allowed range [-2000, 2000] rad/s"#
    );
    assert!(ShapeSettings::new(0.0, 0.0).is_err());
    assert!(ShapeSettings::new(0.0, 90.0).unwrap().points(1).is_err());
    let p = input_i();
    // km/h and rad/s give the same speeds; loaded rows are the zeros of F, unloaded the ring's.
    let kmh = RollingSettings::default()
        .speeds_kmh(&[p.speed_kmh(151.0)], &p)
        .unwrap();
    assert!((kmh.get_speeds_rad_s()[0] - 151.0).abs() < 1e-12);
    let s = RollingSettings::default()
        .speeds_rad_s(&[151.0])
        .unwrap()
        .fmax_hz(200.0)
        .unwrap();
    let both = rolling::modes(&p, &s).unwrap();
    let loaded = rolling::modes(&p, &s.clone().which(Which::Loaded)).unwrap();
    let unloaded = rolling::modes(&p, &s.clone().which(Which::Unloaded)).unwrap();
    assert_eq!(both.len(), loaded.len() + unloaded.len());
    let direct = frequency::natural_frequencies(&p, 151.0, OM200).unwrap();
    assert_eq!(loaded.iter().map(|m| m.omega_rad_s).collect::<Vec<_>>(), direct);
    assert!(unloaded
        .iter()
        .all(|m| !m.loaded && m.n.is_some() && m.direction.is_some()));
    assert!(!loaded.is_empty() && !unloaded.is_empty());
}
