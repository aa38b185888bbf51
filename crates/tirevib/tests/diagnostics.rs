//! Numerical health (issue 13): every model's result carries its warnings; the presets give
//! none, and genuinely untrustworthy cases are flagged.

use crate::support::bisect;
use tirevib::diagnostics::{pivot_ratio_limit, WarningKind, TARGET_ACCURACY};
use tirevib::{belt, ring, rolling, shell, tyre};

fn kinds(w: &[tirevib::diagnostics::Warning]) -> Vec<WarningKind> {
    w.iter().map(|w| w.kind).collect()
}

#[test]
fn ring_presets_give_no_warnings() {
    for name in ["ring-wrangler", "ring-nafems-steel"] {
        let p = ring::RingParams::from_tyre(&tyre::preset(name).unwrap().tyre).unwrap();
        let settings = ring::RingSettings::default()
            .speeds_rad_s(&[0.0, 50.0, 100.0, -100.0])
            .unwrap()
            .n(1..=12)
            .unwrap();
        let res = ring::modes(&p, &settings).unwrap();
        assert!(!res.modes.is_empty());
        assert!(res.warnings.is_empty(), "{name}: {:?}", res.warnings);
    }
}

#[test]
fn ring_near_its_critical_speed_is_flagged() {
    let p = ring::RingParams::from_tyre(&tyre::preset("ring-wrangler").unwrap().tyre).unwrap();
    let oc = ring::inextensible::critical_speed(&p, 2).unwrap();
    // p̄² = A − BΩ² keeps about 1e-12 of A: p̄ has lost about 12 − 4 digits to cancellation.
    let speed = oc * (1.0 - 1e-12);
    let settings = ring::RingSettings::default()
        .speeds_rad_s(&[speed])
        .unwrap()
        .n([2])
        .unwrap()
        .model(ring::RingModel::Inextensible);
    let res = ring::modes(&p, &settings).unwrap();
    assert_eq!(res.modes.len(), 2, "{:?}", res.unstable);
    assert_eq!(
        kinds(&res.warnings),
        [WarningKind::NearCritical; 2],
        "{:?}",
        res.warnings
    );
    for w in &res.warnings {
        assert_eq!((w.n, w.speed_rad_s), (Some(2), Some(speed)));
        assert!(w.value > TARGET_ACCURACY && w.limit == TARGET_ACCURACY, "{w:?}");
        assert!(w.message.contains("near a critical speed"), "{}", w.message);
    }
    // Far from it, nothing.
    let settings = settings.speeds_rad_s(&[0.5 * oc]).unwrap();
    assert!(ring::modes(&p, &settings).unwrap().warnings.is_empty());
}

#[test]
fn shell_preset_gives_no_warnings() {
    let p = shell::ShellParams::from_tyre(&tyre::preset("shell-example").unwrap().tyre).unwrap();
    let settings = shell::ShellSettings::default()
        .n(0..=12)
        .unwrap()
        .speeds_rad_s(&[0.0, 100.0, -300.0])
        .unwrap()
        .fmax_hz(1200.0)
        .unwrap();
    let (modes, warnings) = shell::modes_checked(&p, &settings).unwrap();
    assert!(modes.len() > 300, "{}", modes.len());
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(modes, shell::modes(&p, &settings).unwrap());
    let settings = settings
        .speeds_rad_s(&[0.0, 50.0, 100.0])
        .unwrap()
        .fmax_hz(400.0)
        .unwrap();
    let (pts, warnings) = shell::campbell_checked(&p, &settings).unwrap();
    assert!(!pts.is_empty() && warnings.is_empty(), "{warnings:?}");
}

#[test]
fn rolling_preset_gives_no_warnings() {
    let p = rolling::RollingParams::from_tyre(&tyre::preset("input-i").unwrap().tyre).unwrap();
    let speeds: Vec<f64> = (0..=40).map(|k| 5.0 * k as f64).collect();
    let settings = rolling::RollingSettings::default()
        .speeds_rad_s(&speeds)
        .unwrap()
        .fmax_hz(200.0)
        .unwrap();
    let c = rolling::campbell(&p, &settings).unwrap();
    assert!(!c.points.is_empty());
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    let (modes, warnings) = rolling::modes_checked(&p, &settings).unwrap();
    assert!(!modes.is_empty() && warnings.is_empty(), "{warnings:?}");
}

#[test]
fn belt_presets_give_no_warnings() {
    for name in ["wrangler-fig9", "wrangler-fig13"] {
        let tyre = belt::BeltTyre::from_tyre(&tyre::preset(name).unwrap().tyre).unwrap();
        let settings = belt::BeltSettings::default()
            .nmax(12)
            .unwrap()
            .fmax_hz(300.0)
            .unwrap()
            .df_hz(1.0)
            .unwrap();
        let m = belt::map(&tyre, &settings, None).unwrap();
        assert!(m.warnings.is_empty(), "{name}: {:?}", m.warnings);
        let y = belt::mobility(&tyre, &settings.theta_deg(&[0.0, 90.0]).unwrap(), None).unwrap();
        assert!(y.warnings.is_empty(), "{name}: {:?}", y.warnings);
    }
}

/// Without damping the coupled edge system of order n is singular at each natural frequency of
/// that order: on one (located as a zero of 1/Y), the belt's map flags the solve.
#[test]
fn undamped_belt_on_a_resonance_is_ill_conditioned() {
    let t = belt::BeltTyre::from_tyre(&tyre::preset("wrangler-fig13").unwrap().tyre).unwrap();
    let (mut b, mut s) = (t.belt, t.sidewall);
    (b.eta_a, b.eta_b, s.eta_as, s.eta_bs, s.eta_theta) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let tyre = belt::BeltTyre::new(b, s).unwrap();
    let model = tyre.model(0.0).unwrap();
    let n = 2;
    let solve = |f: f64| {
        let ctx = belt::FrequencyContext::new(&model, std::f64::consts::TAU * f).unwrap();
        belt::solve(&model, &ctx, n, belt::Component::Radial, 0.0).unwrap()
    };
    let inv_y = |f: f64| (1.0 / solve(f).displacement(belt::Component::Radial, 0.0)).re;
    // The n = 2 resonance of the undamped wrangler-fig13 belt lies in (109.8, 109.9) Hz.
    let z = bisect(inv_y, 109.8, 109.9).expect("a sign change of 1/Y in (109.8, 109.9) Hz");
    assert!(
        solve(z).pivot_ratio() < pivot_ratio_limit(8),
        "{}",
        solve(z).pivot_ratio()
    );
    // Beside it the same solve is well conditioned.
    assert!(solve(100.0).pivot_ratio() > 1e-4);
    let settings = belt::BeltSettings::default()
        .nmax(3)
        .unwrap()
        .fmax_hz(z)
        .unwrap()
        .df_hz(z)
        .unwrap();
    let m = belt::map(&tyre, &settings, None).unwrap();
    assert_eq!(m.f_hz, [z]);
    assert_eq!(kinds(&m.warnings), [WarningKind::IllConditioned], "{:?}", m.warnings);
    let w = &m.warnings[0];
    assert_eq!((w.n, w.f_hz), (Some(n), Some(z)));
    assert!(w.value < w.limit && w.limit == pivot_ratio_limit(8), "{w:?}");
    // The mobility at θ sums the same solves: the same warning.
    let y = belt::mobility(&tyre, &settings.theta_deg(&[0.0]).unwrap(), None).unwrap();
    assert_eq!(kinds(&y.warnings), [WarningKind::IllConditioned]);
}
