//! Property tests of the coupled belt + sidewall solver (consistent sidewall form).

use num_complex::Complex64 as C64;
use proptest::prelude::*;
use std::f64::consts::TAU;
use tirevib::belt::{solve, BeltModel, Component, FrequencyContext, SidewallForm};

fn model(speed: f64) -> BeltModel {
    let t = tirevib::tyre::preset("wrangler-fig13").unwrap().tyre;
    let mut s = t.sidewall.unwrap();
    s.form = SidewallForm::Consistent;
    BeltModel::new(t.belt.as_ref().unwrap(), &s, speed).unwrap()
}

fn rel(a: C64, b: C64) -> f64 {
    (a - b).norm() / a.norm().max(b.norm())
}

fn dir(k: u8) -> Component {
    [Component::Axial, Component::Circumferential, Component::Radial][k as usize % 3]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Maxwell–Betti at rest: the response in direction j at l2 to a force in direction k at l1
    /// equals the response in k at l1 to a force in j at l2 for the mirrored order −n
    /// (G_jk(θ) = G_kj(−θ) in the θ domain).
    #[test]
    fn reciprocity_of_any_direction_pair(f in 5.0f64..900.0, n in -20i64..=20, l1 in -0.1f64..0.1, l2 in -0.1f64..0.1, j in 0u8..3, k in 0u8..3) {
        let m = model(0.0);
        let ctx = FrequencyContext::new(&m, TAU * f).unwrap();
        let (dj, dk) = (dir(j), dir(k));
        let a = solve(&m, &ctx, n, dk, l1).unwrap().displacement(dj, l2);
        let b = solve(&m, &ctx, -n, dj, l2).unwrap().displacement(dk, l1);
        let scale = solve(&m, &ctx, n, dk, l1).unwrap().displacement(dk, l1).norm()
            .max(solve(&m, &ctx, n, dj, l2).unwrap().displacement(dj, l2).norm());
        prop_assert!((a - b).norm() <= 1e-8 * scale.max(a.norm()), "f={} n={} {:?}@{} -> {:?}@{}: {} vs {}", f, n, dk, l1, dj, l2, a, b);
    }

    /// Ω → −Ω with n → −n leaves any response unchanged up to the parity sign.
    #[test]
    fn speed_reversal_mirrors_n(f in 5.0f64..900.0, n in -20i64..=20, speed in 1.0f64..120.0, l1 in -0.1f64..0.1, l2 in -0.1f64..0.1) {
        let (mp, mm) = (model(speed), model(-speed));
        let (cp, cm) = (FrequencyContext::new(&mp, TAU * f).unwrap(), FrequencyContext::new(&mm, TAU * f).unwrap());
        let a = solve(&mp, &cp, n, Component::Radial, l1).unwrap().displacement(Component::Radial, l2);
        let b = solve(&mm, &cm, -n, Component::Radial, l1).unwrap().displacement(Component::Radial, l2);
        prop_assert!(rel(a, b) < 1e-9, "{} vs {}", a, b);
    }
}
