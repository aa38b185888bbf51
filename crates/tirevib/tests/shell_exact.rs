//! Exact free-edge shell solver: the paper's values, closed-form limits, invariants.

use proptest::prelude::*;
use std::f64::consts::PI;
use tirevib::shell::characteristic;
use tirevib::shell::{spectrum, Direction, EdgeConditions, Kind, ModeShape, Parity, ShellMode, ShellParams};
use tirevib::shell::{Coeffs, Freq};

fn example() -> ShellParams {
    tirevib::tyre::preset("shell-example").unwrap().tyre.shell.unwrap()
}

fn find(modes: &[ShellMode], n: u32, m: i32, dir: Direction) -> &ShellMode {
    modes
        .iter()
        .find(|x| x.n == n && x.m == m && x.direction == dir && x.kind != Kind::InPlane)
        .unwrap_or_else(|| panic!("no mode n={n} m={m} {dir:?}"))
}

#[test]
fn paper_love_n9_and_rayleigh_n16_at_rest() {
    let modes = spectrum(&example(), &[9, 16], 0.0, 1500.0).unwrap();
    let love = find(&modes, 9, 0, Direction::Standing);
    assert_eq!(love.parity, Parity::Antisymmetric);
    // The paper scanned at 0.1 Hz and reports the lower end of the bracket.
    assert_eq!((love.f_hz * 10.0).floor() / 10.0, 455.1, "{}", love.f_hz);
    assert_eq!(love.root_type, 3);
    let rayleigh = find(&modes, 16, -1, Direction::Standing);
    assert_eq!(rayleigh.parity, Parity::Symmetric);
    assert_eq!((rayleigh.f_hz * 10.0).floor() / 10.0, 1437.5, "{}", rayleigh.f_hz);
    assert_eq!(rayleigh.root_type, 3);
    assert_eq!(love.kind, Kind::Bending);
}

#[test]
fn love_modes_n2_to_8_are_root_type_1() {
    // ERRATA: contrary to the paper's remark, these Love modes are of type 1.
    let modes = spectrum(&example(), &[2, 3, 4, 5, 6, 7, 8], 0.0, 500.0).unwrap();
    for n in 2..=8 {
        assert_eq!(find(&modes, n, 0, Direction::Standing).root_type, 1, "n = {n}");
    }
}

#[test]
fn rigid_modes_at_rest_and_the_spurious_alpha_zero_point() {
    let modes = spectrum(&example(), &[0, 1, 2, 3], 0.0, 1600.0).unwrap();
    let rigid: Vec<(u32, Parity)> = modes
        .iter()
        .filter(|m| m.kind == Kind::Rigid)
        .map(|m| (m.n, m.parity))
        .collect();
    // n = 0: rotation about the axis (symmetric) and axial translation (antisymmetric);
    // n = 1: translation (symmetric, the double root at ω = 0).
    assert_eq!(
        rigid,
        vec![
            (0, Parity::Symmetric),
            (0, Parity::Antisymmetric),
            (1, Parity::Symmetric)
        ]
    );
    // No mode at the α = 0 points f = n c_T/(2πa) (≈ 520.3 n Hz, ERRATA).
    let p = example();
    let ct = (p.youngs_modulus / (2.0 * p.density * (1.0 + p.poisson_ratio))).sqrt();
    for n in 1..=3u32 {
        let fs = n as f64 * ct / (2.0 * PI * p.radius);
        assert!((fs / n as f64 - 520.3).abs() < 0.05);
        for m in modes.iter().filter(|m| m.n == n) {
            assert!((m.f_hz - fs).abs() > 1e-3, "mode at the spurious point: {m:?}");
        }
        // F is finite, real and of one sign across the spurious point.
        let c = Coeffs::new(&p, 0.0);
        for parity in [Parity::Symmetric, Parity::Antisymmetric] {
            let vals: Vec<f64> = (-4..=4)
                .map(|k| {
                    let w = 2.0 * PI * fs * (1.0 + k as f64 * 1e-7) / c.omega_c;
                    characteristic(&c, n, parity, Freq::real(&c, w)).unwrap().0.re
                })
                .collect();
            assert!(
                vals.iter().all(|v| v.is_finite() && v.signum() == vals[0].signum()),
                "{vals:?}"
            );
        }
    }
}

#[test]
fn rest_gives_identical_forward_and_backward_frequencies() {
    // A vanishing speed takes the general (non-even) scan over ±ω.
    let p = example();
    let rest = spectrum(&p, &[2, 5, 9], 0.0, 1000.0).unwrap();
    let tiny = spectrum(&p, &[2, 5, 9], 1e-9, 1000.0).unwrap();
    for dir in [Direction::Forward, Direction::Backward] {
        let mut a: Vec<f64> = rest.iter().filter(|m| m.kind != Kind::Rigid).map(|m| m.f_hz).collect();
        let mut b: Vec<f64> = tiny
            .iter()
            .filter(|m| m.direction == dir && m.kind != Kind::Rigid)
            .map(|m| m.f_hz)
            .collect();
        a.sort_by(f64::total_cmp);
        b.sort_by(f64::total_cmp);
        assert_eq!(a.len(), b.len(), "{dir:?}");
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() <= 1e-8 * x, "{x} {y}");
        }
    }
}

fn long_shell() -> ShellParams {
    ShellParams {
        length: 2.0,
        ..example()
    }
}

fn ring_inextensional_hz(p: &ShellParams, n: u32) -> f64 {
    let mu = p.poisson_ratio;
    let d = p.youngs_modulus * p.thickness.powi(3) / (12.0 * (1.0 - mu * mu));
    let nn = n as f64;
    let w2 = d / (p.density * p.thickness * p.radius.powi(4)) * nn * nn * (nn * nn - 1.0).powi(2) / (nn * nn + 1.0);
    w2.sqrt() / (2.0 * PI)
}

#[test]
fn long_shell_rayleigh_branch_matches_the_inextensional_ring() {
    // L = 20 a: the free-edge zones are a small part of the length.
    let p = long_shell();
    let modes = spectrum(&p, &[2, 3, 4, 5], 0.0, 200.0).unwrap();
    for n in 2..=5 {
        let f = find(&modes, n, -1, Direction::Standing).f_hz;
        let ring = ring_inextensional_hz(&p, n);
        assert!((f / ring - 1.0).abs() < 0.01, "n={n}: shell {f} ring {ring}");
    }
}

#[test]
fn small_speed_split_matches_bryan() {
    // Rotating frame: ω_backward − |ω_forward| = 2 · 2nΩ/(n²+1) for the inextensional ring.
    let p = long_shell();
    let speed = 1.0;
    let modes = spectrum(&p, &[2, 3, 4, 5], speed, 200.0).unwrap();
    for n in 2..=5u32 {
        let f = find(&modes, n, -1, Direction::Forward).omega_rad_s;
        let b = find(&modes, n, -1, Direction::Backward).omega_rad_s;
        assert!(f < 0.0 && b > 0.0);
        let nn = n as f64;
        let bryan = 2.0 * nn * speed / (nn * nn + 1.0);
        let half_split = (b + f) / 2.0;
        assert!(
            (half_split / bryan - 1.0).abs() < 2e-3,
            "n={n}: {half_split} vs {bryan}"
        );
    }
}

#[test]
fn radial_foundation_shifts_every_radial_n0_mode_by_kz_over_rho_h() {
    // With μ = 0 the n = 0 problem splits into u-only, v-only and w-only parts; k_z adds
    // k_z/(ρh) to ω² of every w mode and leaves the others unchanged.
    let base = ShellParams {
        poisson_ratio: 0.0,
        ..example()
    };
    let kz = 2.0e7;
    let stiff = ShellParams {
        foundation_radial: kz,
        ..base
    };
    let shift = kz / (base.density * base.thickness) / (4.0 * PI * PI);
    let a = spectrum(&base, &[0], 0.0, 1400.0).unwrap();
    let b = spectrum(&stiff, &[0], 0.0, 1400.0).unwrap();
    let mut radial = 0;
    for m in &b {
        let f2 = m.f_hz * m.f_hz;
        let same = a.iter().any(|x| (x.f_hz - m.f_hz).abs() <= 1e-9 * m.f_hz.max(1.0));
        let shifted = f2 > shift
            && a.iter()
                .any(|x| ((x.f_hz * x.f_hz + shift).sqrt() - m.f_hz).abs() <= 1e-8 * m.f_hz);
        assert!(same ^ shifted, "mode {m:?}");
        if shifted {
            radial += 1;
            assert!(m.w_share > 0.999, "{m:?}");
        }
    }
    assert!(radial >= 3, "{radial}");
    // For μ ≠ 0 no frequency drops and none rises by more than k_z/ρh in ω².
    let c = ShellParams {
        foundation_radial: kz,
        ..example()
    };
    let a = spectrum(&example(), &[0], 0.0, 1000.0).unwrap();
    let b = spectrum(&c, &[0], 0.0, 1400.0).unwrap();
    for parity in [Parity::Symmetric, Parity::Antisymmetric] {
        let fa: Vec<f64> = a.iter().filter(|m| m.parity == parity).map(|m| m.f_hz).collect();
        let fb: Vec<f64> = b.iter().filter(|m| m.parity == parity).map(|m| m.f_hz).collect();
        for (k, x) in fa.iter().enumerate() {
            assert!(
                fb[k] >= x - 1e-9 && fb[k] * fb[k] <= x * x + shift * (1.0 + 1e-9),
                "{x} {}",
                fb[k]
            );
        }
    }
}

#[test]
fn n0_torsion_modes_match_the_closed_form_with_every_term() {
    // n = 0 at rest: v decouples, k22(α) = 0 with V′ = 0 at the edges ⇒ V = cos(jπ(x/L + 1/2)),
    // λ = κ_φ + a p0/K + ((1−μ)(1+β)/2 + n_x)(jπa/L)² (hoop tension, k_φ and N_x,i included).
    for ec in [EdgeConditions::Paper, EdgeConditions::Natural] {
        let p = ShellParams {
            foundation_tangential: 4.0e6,
            foundation_radial: 1.0e6,
            pressure: 1.0e5,
            axial_tension: 2.0e3,
            edge_conditions: ec,
            theory: Default::default(),
            ..example()
        };
        let mu = p.poisson_ratio;
        let k = p.youngs_modulus * p.thickness / (1.0 - mu * mu);
        let beta = p.thickness.powi(2) / (12.0 * p.radius.powi(2));
        let wc = (k / (p.density * p.thickness)).sqrt() / p.radius;
        let modes = spectrum(&p, &[0], 0.0, 1500.0).unwrap();
        for j in 0..6 {
            let q = j as f64 * PI * p.radius / p.length;
            let lam = p.foundation_tangential * p.radius.powi(2) / k
                + p.radius * p.pressure / k
                + ((1.0 - mu) * (1.0 + beta) / 2.0 + p.axial_tension / k) * q * q;
            let f = lam.sqrt() * wc / (2.0 * PI);
            if f > 1500.0 {
                break;
            }
            let parity = if j % 2 == 0 {
                Parity::Symmetric
            } else {
                Parity::Antisymmetric
            };
            let hit = modes
                .iter()
                .find(|m| m.parity == parity && (m.f_hz - f).abs() <= 1e-9 * f)
                .unwrap_or_else(|| panic!("{ec:?}: torsion j={j} at {f} Hz missing"));
            assert_eq!(hit.kind, Kind::InPlane);
        }
        // The lowest torsion mode is held by k_φ and p0: not at 0 Hz, not rigid.
        assert!(modes
            .iter()
            .all(|m| m.kind != Kind::Rigid || m.parity == Parity::Antisymmetric));
    }
}

#[test]
fn natural_edge_conditions_are_self_adjoint_and_paper_ones_are_not() {
    // Modes of a self-adjoint problem are mass-orthogonal: ∫(U_i U_j + V_i V_j + W_i W_j) = 0.
    let overlap = |ec: EdgeConditions| -> f64 {
        let p = ShellParams {
            axial_tension: 3.0e4,
            edge_conditions: ec,
            theory: Default::default(),
            ..example()
        };
        let modes = spectrum(&p, &[3], 0.0, 1200.0).unwrap();
        let sym: Vec<&ShellMode> = modes.iter().filter(|m| m.parity == Parity::Symmetric).collect();
        let shapes: Vec<Vec<[f64; 3]>> = sym
            .iter()
            .map(|m| {
                ModeShape::new(&p, 3, m.parity, 0.0, m.omega_rad_s)
                    .unwrap()
                    .sample(2001)
                    .iter()
                    .map(|s| [s.u, s.v, s.w])
                    .collect()
            })
            .collect();
        let dot = |a: &[[f64; 3]], b: &[[f64; 3]]| -> f64 {
            a.iter()
                .zip(b)
                .enumerate()
                .map(|(k, (x, y))| {
                    let w = if k == 0 || k == a.len() - 1 { 0.5 } else { 1.0 };
                    w * (x[0] * y[0] + x[1] * y[1] + x[2] * y[2])
                })
                .sum()
        };
        let mut worst = 0.0f64;
        for i in 0..shapes.len() {
            for j in 0..i {
                let c =
                    dot(&shapes[i], &shapes[j]) / (dot(&shapes[i], &shapes[i]) * dot(&shapes[j], &shapes[j])).sqrt();
                worst = worst.max(c.abs());
            }
        }
        worst
    };
    let natural = overlap(EdgeConditions::Natural);
    let paper = overlap(EdgeConditions::Paper);
    assert!(natural < 1e-5, "natural: {natural}");
    assert!(paper > 1e-3, "paper: {paper}");
}

#[test]
fn rotating_n1_translation_is_rigid_in_the_fixed_frame() {
    let speed = 100.0;
    let modes = spectrum(&example(), &[1], speed, 1500.0).unwrap();
    let rigid: Vec<&ShellMode> = modes.iter().filter(|m| m.kind == Kind::Rigid).collect();
    assert_eq!(rigid.len(), 1, "{rigid:?}");
    assert!((rigid[0].omega_rad_s - speed).abs() < 1e-6 * speed, "{:?}", rigid[0]);
    assert_eq!(rigid[0].f_fixed_hz, 0.0);
}

#[test]
fn reversing_the_spin_mirrors_the_spectrum() {
    // Ω → −Ω with ω → −ω (and φ → −φ) maps the equations onto themselves: the same modes with
    // the same labels, the signed frequency negated. Every term present, both edge forms.
    for edge in [EdgeConditions::Paper, EdgeConditions::Natural] {
        let mut p = example();
        p.foundation_radial = 2.0e6;
        p.foundation_tangential = 5.0e5;
        p.pressure = 2.0e5;
        p.axial_tension = 800.0;
        p.edge_conditions = edge;
        let ns: Vec<u32> = (0..=6).collect();
        let plus = spectrum(&p, &ns, 120.0, 1200.0).unwrap();
        let minus = spectrum(&p, &ns, -120.0, 1200.0).unwrap();
        assert_eq!(plus.len(), minus.len(), "{edge:?}");
        assert!(plus.len() > 50, "{}", plus.len());
        for (a, b) in plus.iter().zip(&minus) {
            let same = (a.n, a.m, a.parity, a.direction, a.kind, a.root_type)
                == (b.n, b.m, b.parity, b.direction, b.kind, b.root_type);
            assert!(same, "{edge:?}: {a:?} vs {b:?}");
            // Standing (n = 0) modes are listed with ω ≥ 0 at either spin.
            let mirrored = if a.direction == Direction::Standing {
                b.omega_rad_s
            } else {
                -b.omega_rad_s
            };
            assert!(
                (a.omega_rad_s - mirrored).abs() <= 1e-9 * a.omega_rad_s.abs().max(1.0),
                "{a:?} vs {b:?}"
            );
            assert!(
                (a.f_fixed_hz - b.f_fixed_hz).abs() <= 1e-9 * a.f_fixed_hz.max(1.0),
                "{a:?} vs {b:?}"
            );
        }
    }
}

fn arb_shell() -> impl Strategy<Value = (ShellParams, f64)> {
    (
        0.05f64..0.4,
        0.003f64..0.03,
        0.5f64..3.0,
        0.2f64..0.49,
        0.0f64..1.0e6,
        0.0f64..2.0e5,
        0.0f64..2.0e4,
        0.0f64..150.0,
        any::<bool>(),
    )
        .prop_map(|(a, h_over_a, l_over_a, mu, kz, p0, nx, speed, natural)| {
            (
                ShellParams {
                    radius: a,
                    thickness: h_over_a * a,
                    length: l_over_a * a,
                    poisson_ratio: mu,
                    density: 1200.0,
                    youngs_modulus: 0.5e9,
                    foundation_radial: kz,
                    foundation_tangential: 0.0,
                    pressure: p0,
                    axial_tension: nx,
                    edge_conditions: if natural {
                        EdgeConditions::Natural
                    } else {
                        EdgeConditions::Paper
                    },
                    theory: Default::default(),
                },
                speed,
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    #[test]
    fn characteristic_function_is_real_to_round_off((p, speed) in arb_shell(), n in 0u32..12, w in -1.5f64..1.5) {
        let c = Coeffs::new(&p, speed);
        for parity in [Parity::Symmetric, Parity::Antisymmetric] {
            let (v, _) = characteristic(&c, n, parity, Freq::real(&c, w + 1e-3)).unwrap();
            prop_assert!(v.im.abs() <= 1e-9 * v.norm(), "{v}");
        }
    }

    #[test]
    fn mode_shapes_satisfy_the_free_edge_conditions((p, speed) in arb_shell(), n in 0u32..10) {
        let modes = spectrum(&p, &[n], speed, 800.0).unwrap();
        for m in modes.iter().filter(|m| m.kind != Kind::Rigid) {
            let s = ModeShape::new(&p, m.n, m.parity, speed, m.omega_rad_s).unwrap();
            let r = s.edge_residual();
            prop_assert!(r <= 1e-8, "{m:?}: residual {r}");
        }
    }
}

#[test]
fn long_and_thick_shells_do_not_overflow() {
    // α L/2a reaches several hundred: unscaled cosh/sinh would overflow to infinity.
    for (l_over_a, h_over_a) in [(400.0, 0.02), (40.0, 0.2)] {
        let p = ShellParams {
            length: l_over_a * 0.1,
            thickness: h_over_a * 0.1,
            ..example()
        };
        let modes = spectrum(&p, &[3, 12], 50.0, 600.0).unwrap();
        assert!(!modes.is_empty());
        for m in modes.iter().filter(|m| m.kind != Kind::Rigid).take(12) {
            assert!(m.f_hz.is_finite() && m.f_fixed_hz.is_finite());
            let s = ModeShape::new(&p, m.n, m.parity, 50.0, m.omega_rad_s).unwrap();
            assert!(s.edge_residual() <= 1e-8, "{m:?}: {}", s.edge_residual());
            assert!(s
                .sample(11)
                .iter()
                .all(|q| q.u.is_finite() && q.v.is_finite() && q.w.is_finite()));
        }
    }
}

#[test]
fn settings_check_their_ranges_and_entry_functions_follow_them() {
    use tirevib::shell::{self, ShapeSettings, ShellSettings};
    let e = ShellSettings::default().fmax_hz(0.0).unwrap_err();
    assert_eq!(
        e.to_string(),
        r#"fmax_hz = "0" is invalid: allowed range [0.001, 1e6] Hz"#
    );
    assert_eq!(
        ShellSettings::default().n([201]).unwrap_err().to_string(),
        r#"n = "201" is invalid: allowed range [0, 200]"#
    );
    assert!(ShellSettings::default().speeds_rad_s(&[2e4]).is_err());
    assert!(ShapeSettings::default().points(1).is_err());
    assert!(ShapeSettings::default().phi_points(10_001).is_err());
    let p = *tirevib::tyre::preset("shell-example").unwrap().tyre.shell().unwrap();
    // modes = the spectrum per speed, concatenated.
    let s = ShellSettings::default()
        .n([2, 9])
        .unwrap()
        .speeds_rad_s(&[0.0, 100.0])
        .unwrap()
        .fmax_hz(600.0)
        .unwrap();
    let all = shell::modes(&p, &s).unwrap();
    let mut direct = shell::spectrum(&p, &[2, 9], 0.0, 600.0).unwrap();
    direct.extend(shell::spectrum(&p, &[2, 9], 100.0, 600.0).unwrap());
    assert_eq!(all, direct);
    // The Love mode n = 9, m = 0 of Table 2 by its name, and a request with no such mode.
    let (mode, shape) = shell::mode_shape(&p, &ShapeSettings::default()).unwrap();
    assert_eq!((mode.n, mode.m), (9, 0));
    assert!((mode.f_hz - 455.16).abs() < 0.01, "{}", mode.f_hz);
    assert_eq!(shape.sample(11).len(), 11);
    let none = ShapeSettings::default().m(40).fmax_hz(500.0).unwrap();
    assert!(matches!(
        shell::find_mode(&p, &none),
        Err(shell::ShellError::NoSuchMode { .. })
    ));
}
