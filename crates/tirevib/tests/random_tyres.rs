//! Property tests over random valid tyres (issue 13): every number of a preset scaled by a
//! random factor in [1/2, 2] (signs kept; the rolling patch angle in (0.05, 1) rad), kept when
//! the tyre passes validation. The invariants were checked before on the presets only:
//! - no NaN or infinity in any result (`output::finite::check`);
//! - belt (consistent sidewall form): Maxwell–Betti reciprocity between any two directions at
//!   rest, ĝ(−n) = ±ĝ(n) at Ω = 0 (sign = the force and response parities), and Ω → −Ω with
//!   n → −n;
//! - shell: Ω → −Ω mirrors the spectrum (same labels, ω negated), mode shapes meet the free-edge
//!   conditions;
//! - ring: Ω → −Ω mirrors both models' roots with the labels kept;
//! - rolling: the spectrum is even in the speed and every mode shape meets the boundary
//!   conditions at its natural frequency.

use num_complex::Complex64 as C64;
use proptest::prelude::*;
use std::f64::consts::TAU;
use tirevib::belt::{solve, BeltModel, Component, FrequencyContext, SidewallForm};
use tirevib::labels::Direction;
use tirevib::output::finite;
use tirevib::ring::{self, RingModel, RingSettings};
use tirevib::rolling::{frequency, shape};
use tirevib::shell::{spectrum, Kind, ModeShape};
use tirevib::tyre::{preset, Tyre};

/// The preset with its numbers scaled by 2^(u_k), u_k in [-1, 1], validated.
fn scaled(name: &str, u: &[f64]) -> Option<Tyre> {
    let t = preset(name).unwrap().tyre;
    let mut table = toml::Table::try_from(&t).unwrap();
    let mut k = 0;
    let mut sections: Vec<String> = table.keys().cloned().collect();
    sections.sort();
    for sec in sections {
        let Some(toml::Value::Table(s)) = table.get_mut(&sec) else {
            continue;
        };
        let mut keys: Vec<String> = s.keys().cloned().collect();
        keys.sort();
        for key in keys {
            if let Some(toml::Value::Float(x)) = s.get_mut(&key) {
                *x *= 2f64.powf(u[k % u.len()]);
                k += 1;
            }
        }
    }
    Tyre::from_toml(&toml::to_string(&table).unwrap(), name).ok()
}

fn factors(n: usize) -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(-1.0f64..1.0, n)
}

fn rel(a: C64, b: C64) -> f64 {
    (a - b).norm() / a.norm().max(b.norm()).max(1e-300)
}

fn comp(k: u8) -> Component {
    [Component::Axial, Component::Circumferential, Component::Radial][k as usize % 3]
}

fn assert_finite<T: serde::Serialize + ?Sized>(what: &str, v: &T) -> Result<(), TestCaseError> {
    prop_assert!(finite::check(v).is_ok(), "{what}: {:?}", finite::check(v).err());
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn belt_reciprocity_symmetry_in_n_and_spin_reversal(
        u in factors(27), f in 5.0f64..800.0, n in -15i64..=15, speed in 1.0f64..100.0,
        x1 in -1.0f64..1.0, x2 in -1.0f64..1.0, j in 0u8..3, k in 0u8..3,
    ) {
        let t = scaled("wrangler-fig13", &u);
        prop_assume!(t.is_some());
        let t = t.unwrap();
        let (b, mut s) = (t.belt.unwrap(), t.sidewall.unwrap());
        s.form = SidewallForm::Consistent;
        let (l1, l2) = (0.49 * b.width * x1, 0.49 * b.width * x2);
        let (dj, dk) = (comp(j), comp(k));
        // The consistent form has its own rule (sidewall radius at least half the chord).
        let m0 = BeltModel::new(&b, &s, 0.0);
        prop_assume!(m0.is_ok());
        let m0 = m0.unwrap();
        let c0 = FrequencyContext::new(&m0, TAU * f).unwrap();
        let g = |n: i64, force: Component, at: f64, resp: Component, to: f64| -> C64 {
            solve(&m0, &c0, n, force, at).unwrap().displacement(resp, to)
        };
        // Maxwell–Betti: G_jk(n; l2, l1) = G_kj(−n; l1, l2).
        let (a, bb) = (g(n, dk, l1, dj, l2), g(-n, dj, l2, dk, l1));
        let scale = g(n, dk, l1, dk, l1).norm().max(g(n, dj, l2, dj, l2).norm()).max(a.norm());
        assert_finite("belt response", &[a, bb])?;
        prop_assert!((a - bb).norm() <= 1e-8 * scale, "reciprocity f={f} n={n}: {a} vs {bb}");
        // At rest ĝ(−n) = ±ĝ(n).
        let par = dk.parity() * dj.parity();
        let c = g(-n, dk, l1, dj, l2);
        prop_assert!((a - c * par).norm() <= 1e-9 * scale, "n -> -n at rest f={f} n={n}: {a} vs {c}");
        // Ω → −Ω with n → −n.
        let (mp, mm) = (BeltModel::new(&b, &s, speed).unwrap(), BeltModel::new(&b, &s, -speed).unwrap());
        let (cp, cm) = (FrequencyContext::new(&mp, TAU * f).unwrap(), FrequencyContext::new(&mm, TAU * f).unwrap());
        let p = solve(&mp, &cp, n, dk, l1).unwrap().displacement(dj, l2);
        let q = solve(&mm, &cm, -n, dk, l1).unwrap().displacement(dj, l2);
        assert_finite("rotating belt response", &[p, q])?;
        prop_assert!(rel(p, q * par) < 1e-9, "spin reversal f={f} n={n}: {p} vs {q}");
    }

    #[test]
    fn ring_outputs_are_finite_and_mirror_under_spin_reversal(u in factors(6), speed in 0.0f64..150.0, spin in any::<bool>()) {
        let t = scaled(if u[0] > 0.0 { "ring-wrangler" } else { "ring-nafems-steel" }, &u);
        prop_assume!(t.is_some());
        let p = t.unwrap().ring.unwrap().with_spin_tension(spin);
        let ns: Vec<u32> = (1..=10).collect();
        let settings = |v: f64| RingSettings::default().n(ns.iter().copied()).unwrap().speeds_rad_s(&[v]).unwrap().model(RingModel::Both);
        let plus = ring::modes(&p, &settings(speed)).unwrap();
        let minus = ring::modes(&p, &settings(-speed)).unwrap();
        assert_finite("ring modes", &plus)?;
        assert_finite("ring critical speeds", &ring::critical_speeds(&p, &settings(speed)))?;
        prop_assert_eq!(plus.modes.len(), minus.modes.len());
        prop_assert_eq!(plus.unstable.len(), minus.unstable.len());
        // The same waves, p → −p, the labels relative to the spin kept.
        let key = |m: &ring::RingMode, sign: f64| (m.model, m.branch, m.n, m.direction, m.direction_fixed, sign * m.p_rad_s, m.f_fixed_hz);
        let mut a: Vec<_> = plus.modes.iter().map(|m| key(m, 1.0)).collect();
        let mut b: Vec<_> = minus.modes.iter().map(|m| key(m, -1.0)).collect();
        type Key<'a> = (&'a str, &'a str, u32, Direction, Direction, f64, f64);
        let by = |x: &Key, y: &Key| {
            (x.0, x.1, x.2).cmp(&(y.0, y.1, y.2)).then(x.5.total_cmp(&y.5))
        };
        a.sort_by(by);
        b.sort_by(by);
        for (i, (x, y)) in a.iter().zip(&b).enumerate() {
            prop_assert!((x.0, x.1, x.2) == (y.0, y.1, y.2), "{x:?} vs {y:?}");
            // A double root (s = 1 without foundation: the rigid translation at p = Ω) is
            // computed to sqrt(ε) of the polynomial's root size, a simple one to 1e-9.
            let same = || a.iter().enumerate().filter(|(_, z)| (z.0, z.2) == (x.0, x.2));
            let size = same().fold(1.0f64, |m, (_, z)| m.max(z.5.abs()));
            let double = same().any(|(j, z)| j != i && (z.5 - x.5).abs() <= 1e-6 * size);
            let tol = if double { 1e-7 * size } else { 1e-9 * x.5.abs().max(1.0) };
            prop_assert!((x.5 - y.5).abs() <= tol, "{x:?} vs {y:?}");
            // A wave standing still in the fixed frame (p = nΩ to round-off) has no fixed-frame
            // direction to keep.
            let still = x.6.abs() * TAU <= 1e-9 * size;
            if speed > 0.0 {
                prop_assert!(x.3 == y.3 && (still || x.4 == y.4), "labels {x:?} vs {y:?}");
            }
        }
    }

    #[test]
    fn rolling_spectrum_is_even_in_speed_and_shapes_meet_the_boundary_conditions(
        u in factors(6), speed in 1.0f64..150.0,
    ) {
        let t = scaled("input-i", &u);
        prop_assume!(t.is_some());
        let mut p = t.unwrap().rolling.unwrap();
        p.contact_angle = p.contact_angle.clamp(0.05, 1.0);
        let om = TAU * 200.0;
        let a = frequency::natural_frequencies(&p, speed, om).unwrap();
        let b = frequency::natural_frequencies(&p, -speed, om).unwrap();
        assert_finite("rolling frequencies", &a)?;
        prop_assert_eq!(a.len(), b.len(), "{:?} vs {:?}", a, b);
        for (x, y) in a.iter().zip(&b) {
            prop_assert!((x - y).abs() <= 1e-8 * x, "{x} vs {y}");
        }
        for &w in a.iter().take(4) {
            let s = shape::mode_shape(&p, w, speed).unwrap();
            prop_assert!(s.bc_residual <= 1e-8, "omega {w}: residual {}", s.bc_residual);
            assert_finite("rolling shape", &s.sample(33))?;
        }
    }
}

proptest! {
    // The shell's exact spectrum costs tens of milliseconds per wave number and speed.
    #![proptest_config(ProptestConfig::with_cases(6))]

    #[test]
    fn shell_spectrum_mirrors_under_spin_reversal_and_shapes_meet_the_edge_conditions(
        u in factors(10), speed in 10.0f64..150.0, n in 0u32..6,
    ) {
        let t = scaled("shell-example", &u);
        prop_assume!(t.is_some());
        let mut p = t.unwrap().shell.unwrap();
        // The preset has no foundation, pressure or pre-tension: give them random sizes too.
        p.foundation_radial = 1e6 * (1.0 + u[0]);
        p.foundation_tangential = 2e5 * (1.0 + u[1]);
        p.pressure = 1e5 * (1.0 + u[2]);
        prop_assume!(p.validate().is_ok());
        let plus = spectrum(&p, &[n], speed, 1000.0).unwrap();
        let minus = spectrum(&p, &[n], -speed, 1000.0).unwrap();
        assert_finite("shell spectrum", &plus)?;
        prop_assert_eq!(plus.len(), minus.len());
        for (a, b) in plus.iter().zip(&minus) {
            prop_assert!((a.n, a.m, a.parity, a.direction, a.kind) == (b.n, b.m, b.parity, b.direction, b.kind), "{a:?} vs {b:?}");
            let mirrored = if a.direction == Direction::Standing { b.omega_rad_s } else { -b.omega_rad_s };
            prop_assert!((a.omega_rad_s - mirrored).abs() <= 1e-9 * a.omega_rad_s.abs().max(1.0), "{a:?} vs {b:?}");
        }
        for m in plus.iter().filter(|m| m.kind != Kind::Rigid).take(6) {
            let s = ModeShape::new(&p, m.n, m.parity, speed, m.omega_rad_s).unwrap();
            prop_assert!(s.edge_residual() <= 1e-8, "{m:?}: residual {}", s.edge_residual());
            assert_finite("shell shape", &s.sample(21))?;
        }
    }
}
