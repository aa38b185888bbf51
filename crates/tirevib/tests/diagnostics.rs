//! Numerical health (issue 13): every model's result carries its warnings; the presets give
//! none, and genuinely untrustworthy cases are flagged.

use crate::support::{bisect, max_significant_digits};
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

fn wrangler(name: &str) -> belt::BeltTyre {
    belt::BeltTyre::from_tyre(&tyre::preset(name).unwrap().tyre).unwrap()
}

fn peak_settings(ns: &[i64], fmax: f64, df: f64) -> belt::BeltSettings {
    belt::BeltSettings::default()
        .n(ns)
        .unwrap()
        .fmax_hz(fmax)
        .unwrap()
        .df_hz(df)
        .unwrap()
}

#[test]
fn belt_peaks_of_the_presets_give_no_warnings() {
    for name in ["wrangler-fig9", "wrangler-fig13"] {
        let (rows, warnings) = belt::peaks_checked(&wrangler(name), &peak_settings(&[0, 1, 2, 3], 450.0, 2.0)).unwrap();
        assert!(rows.len() >= 4, "{name}: {rows:?}");
        assert!(warnings.is_empty(), "{name}: {warnings:?}");
        assert_eq!(
            rows,
            belt::peaks(&wrangler(name), &peak_settings(&[0, 1, 2, 3], 450.0, 2.0)).unwrap()
        );
    }
}

/// Three golden-section steps cannot shrink a bracket of two grid steps to 1e-10 of the
/// frequency: every peak is flagged, with the bracket width it reached.
#[test]
fn a_peak_search_out_of_iterations_is_flagged() {
    use belt::peaks::{PeakOptions, GOLDEN_REL_TOL};
    let t = wrangler("wrangler-fig13");
    let settings = peak_settings(&[0, 1], 450.0, 2.0);
    let model = t.model(0.0).unwrap();
    let probe = settings.probe();
    let f = settings.frequencies_hz();
    let map = belt::sweep::map(&model, &probe, &[0, 1], &f, None).unwrap();
    let (rows, warnings) = belt::peaks_of_map_checked(&model, &probe, &[0, 1], &f, &map, PeakOptions { max_iter: 3 });
    assert!(!rows.is_empty());
    assert_eq!(
        kinds(&warnings),
        vec![WarningKind::NotConverged; rows.len()],
        "{warnings:?}"
    );
    for (w, r) in warnings.iter().zip(&rows) {
        assert_eq!((w.n, w.f_hz), (Some(r.n), Some(r.f_hz)));
        assert!(w.value > GOLDEN_REL_TOL && w.limit == GOLDEN_REL_TOL, "{w:?}");
    }
    // The default budget converges on the same map.
    let (_, ok) = belt::peaks_of_map_checked(&model, &probe, &[0, 1], &f, &map, PeakOptions::default());
    assert!(ok.is_empty(), "{ok:?}");
}

/// A narrow peak that the grid hits exactly at 10 Hz beside a broad one at 10.7 Hz: the
/// golden-section search on [9, 11] follows the broad one and ends below the sample it
/// started from.
#[test]
fn a_peak_lost_between_grid_points_is_flagged() {
    use belt::peaks::{find_peaks_checked, PeakOptions};
    use tirevib::diagnostics::Refinement;
    let lorentz = |f: f64, f0: f64, w: f64| 1.0 / (1.0 + ((f - f0) / w).powi(2));
    let mag = |f: f64| lorentz(f, 10.0, 1e-3) + 0.5 * lorentz(f, 10.7, 0.2);
    let f: Vec<f64> = (1..=20).map(f64::from).collect();
    let v: Vec<f64> = f.iter().map(|&x| mag(x)).collect();
    let p = find_peaks_checked(mag, &f, &v, PeakOptions::default());
    assert_eq!(p.len(), 1, "{p:?}");
    let (peak, health) = p[0];
    assert_eq!(health.refinement, Refinement::BracketLost, "{peak:?} {health:?}");
    assert!(
        health.shortfall > 0.4 && (peak.f_hz - 10.7).abs() < 0.05,
        "{peak:?} {health:?}"
    );
    // A single peak refines to its maximum.
    let one = |f: f64| lorentz(f, 10.3, 0.5);
    let v: Vec<f64> = f.iter().map(|&x| one(x)).collect();
    let p = find_peaks_checked(one, &f, &v, PeakOptions::default());
    assert_eq!(p[0].1.refinement, Refinement::Converged, "{p:?}");
    assert!((p[0].0.f_hz - 10.3).abs() < 1e-6);
}

/// Without damping |Y| has a pole at the n = 2 resonance: the refined peak sits on it and its
/// coupled system is flagged.
#[test]
fn an_undamped_peak_is_ill_conditioned() {
    let t = wrangler("wrangler-fig13");
    let (mut b, mut s) = (t.belt, t.sidewall);
    (b.eta_a, b.eta_b, s.eta_as, s.eta_bs, s.eta_theta) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let undamped = belt::BeltTyre::new(b, s).unwrap();
    let (rows, warnings) = belt::peaks_checked(&undamped, &peak_settings(&[2], 120.0, 0.5)).unwrap();
    let at = rows
        .iter()
        .position(|r| (109.8..109.9).contains(&r.f_hz))
        .unwrap_or_else(|| panic!("no peak near 109.85 Hz: {rows:?}"));
    let w: Vec<_> = warnings
        .iter()
        .filter(|w| w.kind == WarningKind::IllConditioned)
        .collect();
    assert!(
        w.iter()
            .any(|w| w.f_hz == Some(rows[at].f_hz) && w.value < pivot_ratio_limit(8)),
        "{warnings:?}"
    );
}

#[test]
fn ring_campbell_and_critical_speeds_are_checked() {
    let p = ring::RingParams::from_tyre(&tyre::preset("ring-wrangler").unwrap().tyre).unwrap();
    let settings = ring::RingSettings::default()
        .n(2..=6)
        .unwrap()
        .speeds_rad_s(&[0.0, 25.0, 50.0, 100.0])
        .unwrap();
    let c = ring::campbell(&p, &settings).unwrap();
    assert!(!c.points.is_empty() && c.warnings.is_empty(), "{:?}", c.warnings);
    let oc = ring::inextensible::critical_speed(&p, 2).unwrap();
    let near = settings.n([2]).unwrap().speeds_rad_s(&[oc * (1.0 - 1e-12)]).unwrap();
    let c = ring::campbell(&p, &near).unwrap();
    assert_eq!(c.points.len(), 2);
    assert_eq!(kinds(&c.warnings), [WarningKind::NearCritical; 2], "{:?}", c.warnings);
    // The same measure as the modes.
    let m = ring::modes(&p, &near.model(ring::RingModel::Inextensible)).unwrap();
    assert_eq!(c.warnings, m.warnings);

    for name in ["ring-wrangler", "ring-nafems-steel"] {
        let p = ring::RingParams::from_tyre(&tyre::preset(name).unwrap().tyre).unwrap();
        let s = ring::RingSettings::default().n(2..=40).unwrap();
        let (rows, warnings) = ring::critical_speeds_checked(&p, &s);
        assert_eq!(rows, ring::critical_speeds(&p, &s));
        assert!(warnings.is_empty(), "{name}: {warnings:?}");
        for r in &rows {
            for (w, standing) in [(r.instability_rad_s, false), (r.standing_wave_rad_s, true)] {
                let w = w.unwrap();
                assert!(ring::critical_speed_correction(&p, r.n, w, standing) < 1e-13);
                // A speed 1e-5 off is not a critical speed: its Newton correction says so.
                let c = ring::critical_speed_correction(&p, r.n, w * (1.0 + 1e-5), standing);
                assert!(
                    (c / 1e-5 - 1.0).abs() < 1e-3 && c > TARGET_ACCURACY,
                    "{name} n = {}: {c}",
                    r.n
                );
            }
        }
    }
}

#[test]
fn shell_shapes_carry_the_warnings_of_their_mode() {
    let p = shell::ShellParams::from_tyre(&tyre::preset("shell-example").unwrap().tyre).unwrap();
    for (n, m, speed) in [(9, 0, 0.0), (16, -1, 0.0), (4, 0, 50.0)] {
        let s = shell::ShapeSettings::default()
            .n(n)
            .unwrap()
            .m(m)
            .speed_rad_s(speed)
            .unwrap();
        let (mode, shape, warnings) = shell::mode_shape_checked(&p, &s).unwrap();
        assert!(warnings.is_empty(), "n = {n}: {warnings:?}");
        assert!(shape.edge_residual() <= tirevib::diagnostics::MAX_EDGE_RESIDUAL);
        assert_eq!(mode, shell::mode_shape(&p, &s).unwrap().0);
    }
    // Sanders' theory: the n = 1 rigid translation at 100 rad/s is a double mode at Ω/2π, its
    // shape is not determined.
    let sanders = p.with_theory(shell::Theory::Sanders);
    let s = shell::ShapeSettings::default()
        .n(1)
        .unwrap()
        .m(0)
        .speed_rad_s(100.0)
        .unwrap()
        .fmax_hz(600.0)
        .unwrap()
        .in_plane(true);
    let (mode, _, warnings) = shell::mode_shape_checked(&sanders, &s).unwrap();
    assert_eq!(kinds(&warnings), [WarningKind::IllConditioned], "{warnings:?}");
    assert_eq!(warnings[0].f_hz, Some(mode.f_hz));
    assert!((mode.f_hz - 100.0 / std::f64::consts::TAU).abs() < 1e-9);
}

#[test]
fn rolling_shapes_off_a_natural_frequency_are_flagged() {
    let p = rolling::RollingParams::from_tyre(&tyre::preset("input-i").unwrap().tyre).unwrap();
    let w = rolling::frequency::natural_frequencies(&p, 100.0, std::f64::consts::TAU * 150.0).unwrap();
    assert!(w.len() >= 2);
    for &om in &w {
        let s = rolling::ShapeSettings::new(100.0, om / std::f64::consts::TAU).unwrap();
        let (shape, warnings) = rolling::shape_checked(&p, &s).unwrap();
        assert!(warnings.is_empty(), "{om}: {} {warnings:?}", shape.bc_residual);
    }
    let s = rolling::ShapeSettings::new(100.0, 50.0).unwrap();
    let (shape, warnings) = rolling::shape_checked(&p, &s).unwrap();
    assert_eq!(kinds(&warnings), [WarningKind::Residual]);
    let w = &warnings[0];
    assert_eq!(
        (w.value, w.limit),
        (shape.bc_residual, tirevib::diagnostics::MAX_SHAPE_RESIDUAL)
    );
    assert_eq!((w.speed_rad_s, w.f_hz), (Some(100.0), Some(50.0)));
}

#[test]
fn belt_closed_forms_flag_cancellation() {
    use belt::closed_form::{report, report_checked, ReportOptions};
    for name in ["wrangler-fig9", "wrangler-fig10", "wrangler-fig12", "wrangler-fig13"] {
        let t = wrangler(name);
        let (rows, warnings) = report_checked(&t.belt, &t.sidewall, &ReportOptions::default()).unwrap();
        assert_eq!(rows, report(&t.belt, &t.sidewall, &ReportOptions::default()).unwrap());
        assert!(warnings.is_empty(), "{name}: {warnings:?}");
    }
    let t = wrangler("wrangler-fig13");
    // A nearly flat sidewall: sin φ − φ cos φ ≈ φ³/3 keeps 3e-11 of its terms.
    let flat = ReportOptions {
        phi_s: Some(1e-5),
        ..Default::default()
    };
    let (_, warnings) = report_checked(&t.belt, &t.sidewall, &flat).unwrap();
    let keys: Vec<&str> = warnings
        .iter()
        .map(|w| w.message.split(' ').nth(3).unwrap_or(""))
        .collect();
    // With p_i R_s/a_s kept the denominator is ≈ (p_i R_s/a_s) φ: nothing cancels there.
    assert_eq!(
        keys,
        ["radial_stiffness_inextensible", "effective_mass_ratio"],
        "{warnings:?}"
    );
    assert!(warnings
        .iter()
        .all(|w| w.kind == WarningKind::Cancellation && w.value > w.limit));
    // a22 that the coupling term of Eq 93 (p_i terms dropped) nearly cancels: 1e-10 of it left.
    let mut b = t.belt;
    b.a22 = b.a12 * b.a12 / b.a11 * (1.0 + 1e-10);
    let (rows, warnings) = report_checked(&b, &t.sidewall, &ReportOptions::default()).unwrap();
    let flagged: Vec<&str> = warnings
        .iter()
        .map(|w| w.message.split(' ').nth(3).unwrap_or(""))
        .collect();
    assert_eq!(
        flagged,
        [
            "breathing_eq93_no_pi",
            "breathing_eq93_no_pi_sidewall_mass",
            "breathing_combination"
        ],
        "{warnings:?}"
    );
    assert!(rows.iter().any(|r| r.key == "breathing_eq93_no_pi" && r.value > 0.0));
}

fn ring_frequencies(p: &ring::RingParams) -> String {
    let s = ring::RingSettings::default()
        .n(2..=6)
        .unwrap()
        .speeds_rad_s(&[0.0])
        .unwrap()
        .model(ring::RingModel::Inextensible);
    let mut csv = String::from("n,f_hz\n");
    for m in ring::modes(p, &s).unwrap().modes.iter().step_by(2) {
        csv.push_str(&format!("{},{}\n", m.n, m.f_rotating_hz));
    }
    csv
}

/// A fit whose optimum lies beyond a bound: frequencies of a ring with a softer foundation
/// than the start tyre's, fitted by the pressure alone, which would have to be negative.
#[test]
fn identify_flags_a_parameter_at_its_bound() {
    use tirevib::identify::{csv::read_frequency_csv, fit_frequencies, params::parse_list, FrequencyModel};
    let start = tyre::preset("ring-wrangler").unwrap().tyre;
    let model = FrequencyModel::Ring {
        model: ring::RingModel::Inextensible,
        frame: tirevib::labels::Frame::Rotating,
    };
    let p0 = *start.ring().unwrap();
    // The start tyre's own frequencies: a clean fit of both support terms' sum.
    let data = read_frequency_csv(&ring_frequencies(&p0), "own", false).unwrap();
    let params = parse_list(&start, "ring.pressure").unwrap();
    let fit = fit_frequencies(&start, &params, &data, model, "own").unwrap();
    assert!(fit.fitted.warnings.is_empty(), "{:?}", fit.fitted.warnings);
    // A ring with half the foundation and no pressure.
    let soft = ring::RingParams::new(
        p0.radius,
        p0.thickness,
        p0.density,
        p0.youngs_modulus,
        0.0,
        0.5 * p0.foundation_stiffness,
    )
    .unwrap();
    let data = read_frequency_csv(&ring_frequencies(&soft), "soft", false).unwrap();
    let fit = fit_frequencies(&start, &params, &data, model, "soft").unwrap();
    assert!(fit.params()[0].at_bound, "{:?}", fit.params());
    assert_eq!(
        kinds(&fit.fitted.warnings),
        [WarningKind::IllDetermined],
        "{:?}",
        fit.fitted.warnings
    );
    assert!(fit.fitted.warnings[0].message.contains("ring.pressure"));
}

#[test]
fn fit_warnings_flag_iterations_and_correlation() {
    use tirevib::identify::fit::fit_warnings;
    use tirevib::identify::FittedParam;
    let param = |name: &str| FittedParam {
        name: name.into(),
        unit: "Pa".into(),
        start: 1.0,
        fitted: 2.0,
        std_error: 0.1,
        at_bound: false,
    };
    let params = [param("a"), param("b")];
    let bounds = [(0.0, 10.0); 2];
    let corr = |r: f64| vec![vec![1.0, r], vec![r, 1.0]];
    assert!(fit_warnings(&params, &bounds, &corr(0.98), "cost", 12, 100).is_empty());
    let w = fit_warnings(&params, &bounds, &corr(-0.995), "cost", 12, 100);
    assert_eq!(kinds(&w), [WarningKind::IllDetermined]);
    assert_eq!((w[0].value, w[0].limit), (0.995, tirevib::diagnostics::MAX_CORRELATION));
    let w = fit_warnings(&params, &bounds, &corr(0.0), "iterations", 100, 100);
    assert_eq!(kinds(&w), [WarningKind::NotConverged]);
    // At a bound: the message shows four significant digits, the fields the full values.
    let mut at = param("ring.youngs_modulus");
    (at.fitted, at.at_bound) = (64550000000.000046, true);
    let w = fit_warnings(&[at], &[(6.455e8, 6.455e10)], &[vec![1.0]], "cost", 12, 100);
    assert_eq!(kinds(&w), [WarningKind::IllDetermined]);
    assert_eq!((w[0].value, w[0].limit), (64550000000.000046, 6.455e10));
    assert!(
        w[0].message
            .contains("ring.youngs_modulus = 6.455e10 Pa ended at the bound 6.455e10 of its range"),
        "{}",
        w[0].message
    );
    assert!(max_significant_digits(&w[0].message) <= 4, "{}", w[0].message);
}

#[test]
fn rolling_identify_flags_collinear_wave_numbers_and_no_frequency() {
    use rolling::identify::{identify, Measured};
    let p = rolling::RollingParams::from_tyre(&tyre::preset("input-i").unwrap().tyre).unwrap();
    let un: Vec<Measured> = (2..=6)
        .map(|n| Measured {
            n,
            f_hz: rolling::unloaded::modes(&p, 0.0, std::f64::consts::TAU * 2000.0)
                .into_iter()
                .find(|m| m.n == n)
                .map(|m| m.omega.abs() / std::f64::consts::TAU)
                .unwrap(),
        })
        .collect();
    let id = identify(&un, p.rho_r3()).unwrap();
    assert!(id.warnings.is_empty(), "{:?}", id.warnings);
    // Wave numbers 1000, 1001, 1002: the three columns n⁴, n², 1 (weighted) are nearly
    // parallel, a0, a1, a2 barely separable.
    let far: Vec<Measured> = (1000..=1002)
        .map(|n| Measured {
            n,
            f_hz: 1.0 + n as f64 * 1e-3,
        })
        .collect();
    let id = identify(&far, p.rho_r3()).unwrap();
    assert!(
        id.warnings.iter().any(|w| w.kind == WarningKind::IllConditioned),
        "{:?}",
        id.warnings
    );
}
