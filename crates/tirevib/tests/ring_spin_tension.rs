//! The ring with the spin's hoop tension (`[ring] spin_tension = true`, beyond the paper): the
//! closed form against its derivation, the extensible ring's limit, the shell model's ring
//! limit, and the critical speeds that disappear.

use std::f64::consts::PI;
use tirevib::ring::{self, extensible, inextensible, Direction, RingModel, RingParams, RingSettings};
use tirevib::shell::{self, EdgeConditions, Parity, ShellParams};

/// The settings of one ring sweep.
fn settings<const K: usize>(n: [u32; K], speeds: &[f64], model: RingModel) -> RingSettings {
    RingSettings::default()
        .n(n)
        .unwrap()
        .speeds_rad_s(speeds)
        .unwrap()
        .model(model)
}

/// The ring of issue 14 (a = 0.3 m, h = b = 0.01 m, E = 0.5 GPa, ρ = 1100 kg/m³, k = 1e6 N/m³).
fn issue_ring() -> RingParams {
    RingParams::new(0.3, 0.01, 1100.0, 0.5e9, 0.0, 1.0e6).unwrap()
}

fn wrangler() -> RingParams {
    tirevib::tyre::preset("ring-wrangler").unwrap().tyre.ring.unwrap()
}

#[test]
fn pbar_gains_the_tension_term_and_eq28_and_eq30_agree() {
    for base in [issue_ring(), wrangler()] {
        let p = base.with_spin_tension(true);
        for s in 1..=10u32 {
            let s2 = (s * s) as f64;
            for om in [0.0, 35.0, 100.0, -170.0, 2000.0] {
                // The derivation's result: Eq (40) + Ω²(s²−1)²/(s²+1), i.e. A + Ω²s²(s²−1)²/(s²+1)².
                let paper = inextensible::pbar_squared(&base, s, om);
                let with = inextensible::pbar_squared(&p, s, om);
                let added = om * om * (s2 - 1.0).powi(2) / (s2 + 1.0);
                assert!(
                    (with - paper - added).abs() <= 1e-12 * with.abs().max(1.0),
                    "s={s} Ω={om}"
                );
                let closed =
                    inextensible::pbar_squared(&base, s, 0.0) + om * om * s2 * (s2 - 1.0).powi(2) / (s2 + 1.0).powi(2);
                assert!((with - closed).abs() <= 1e-12 * with.abs().max(1.0));
                let eq30 = inextensible::pbar_squared_eq30(&p, s, om);
                assert!((with - eq30).abs() <= 1e-12 * with.abs().max(1.0), "s={s} Ω={om}");
                // Both roots satisfy Eq (28) with its +Ω²(s²−1)² term.
                let r = inextensible::roots(&p, s, om).unwrap();
                let scale = r[0].abs().max(r[1].abs()).powi(2) * (s2 + 1.0) + om * om * (s2 + 1.0).powi(2);
                for root in r {
                    let res = inextensible::eq28_residual(&p, s, om, root);
                    assert!(res.abs() <= 1e-12 * scale, "s={s} Ω={om}: residual {res}");
                }
            }
        }
    }
}

#[test]
fn paper_form_is_unchanged_by_the_new_option_when_off() {
    let p = wrangler();
    assert!(!p.spin_tension);
    let q = p.with_spin_tension(false);
    for s in 2..=8 {
        assert_eq!(
            inextensible::pbar_squared(&p, s, 80.0),
            inextensible::pbar_squared(&q, s, 80.0)
        );
        assert_eq!(extensible::quartic(&p, s, 80.0), extensible::quartic(&q, s, 80.0));
    }
}

/// The extensible ring with the tension tends to the inextensible one with the tension as E h
/// grows at fixed E h³ and ρh (as the paper's pair does; README).
#[test]
fn extensible_ring_with_tension_tends_to_the_inextensible_one() {
    let base = issue_ring().with_spin_tension(true);
    for om in [0.0, 50.0, 100.0, 300.0] {
        for s in 2..=8u32 {
            let exact = inextensible::roots(&base, s, om).unwrap();
            let mut prev = f64::INFINITY;
            for lambda in [1.0f64, 10.0, 100.0, 1000.0, 10000.0] {
                let mut p = base;
                p.youngs_modulus = base.youngs_modulus * lambda.powf(1.5);
                p.thickness = base.thickness / lambda.sqrt();
                p.density = base.density * lambda.sqrt();
                let r = extensible::roots(&p, s, om).unwrap();
                let mut bend = [r[0].p, r[1].p];
                bend.sort_by(|a, b| b.total_cmp(a));
                let err = (bend[0] - exact[0]).abs().max((bend[1] - exact[1]).abs()) / exact[0].abs();
                assert!(err < prev || err < 1e-12, "s={s} Ω={om} λ={lambda}: {err} !< {prev}");
                prev = err;
            }
            assert!(prev < 1e-5, "s = {s}, Ω = {om}: relative gap {prev} at λ = 1e4");
        }
    }
    // Without the tension on one side the gap stays large at speed: the limit is specific.
    let paper = issue_ring();
    let (a, b) = (
        inextensible::roots(&paper, 2, 100.0).unwrap(),
        inextensible::roots(&base, 2, 100.0).unwrap(),
    );
    assert!((a[1] - b[1]).abs() > 0.1 * b[1].abs());
}

/// The extensible matrix with the tension is still a Hermitian gyroscopic system and its roots
/// are null vectors of it.
#[test]
fn extensible_roots_with_tension_are_null_vectors() {
    let p = issue_ring().with_spin_tension(true);
    for s in 1..=8u32 {
        let r = extensible::roots(&p, s, 100.0).unwrap();
        for root in r {
            let m = extensible::matrix(&p, s, 100.0, root.p);
            assert_eq!(m[0][1], m[1][0].conj());
            let scale = m[0][0].norm() + m[0][1].norm() + m[1][1].norm();
            for row in m {
                let res = row[0] * root.w + row[1] * root.v;
                assert!(res.norm() <= 1e-8 * scale, "s={s}: residual {}", res.norm());
            }
        }
    }
}

/// The shell model carries the hoop tension of Eq (11) in the same energy form. With μ = 0 its
/// x-uniform modes (U = 0, V and W constant along x) satisfy the free-edge conditions exactly,
/// so they are ring modes of the extensible ring with the spin tension; the only difference is
/// the shell's curvature change n²W + nV against the ring's (n² − 1)W, which vanishes for
/// inextensional motion. The paper's ring misses them by far more.
#[test]
fn shell_ring_limit_agrees_with_the_ring_with_spin_tension() {
    let ring_p = issue_ring().with_spin_tension(true);
    let paper = issue_ring();
    let shell_p = ShellParams {
        radius: 0.3,
        thickness: 0.01,
        length: 0.05,
        poisson_ratio: 0.0,
        density: 1100.0,
        youngs_modulus: 0.5e9,
        foundation_radial: 1.0e6,
        foundation_tangential: 0.0,
        pressure: 0.0,
        axial_tension: 0.0,
        edge_conditions: EdgeConditions::Paper,
        theory: Default::default(),
    };
    let om = 100.0;
    let modes = shell::spectrum(&shell_p, &[2, 3, 4, 5, 6, 7, 8], om, 400.0).unwrap();
    let (mut worst, mut worst_paper) = (0.0f64, f64::INFINITY);
    for s in 2..=8u32 {
        let ring = ring::modes(&ring_p, &settings([s], &[om], RingModel::Extensible)).unwrap();
        let ring_paper = ring::modes(&paper, &settings([s], &[om], RingModel::Extensible)).unwrap();
        for dir in [Direction::Forward, Direction::Backward] {
            let pick = |rows: &ring::RingModes| {
                rows.modes
                    .iter()
                    .find(|m| m.branch == "bending" && m.direction == dir)
                    .unwrap()
                    .f_rotating_hz
            };
            let (fr, fp) = (pick(&ring), pick(&ring_paper));
            // One Direction for every model (tirevib::labels).
            let sdir = dir;
            let fs = modes
                .iter()
                .filter(|m| m.n == s && m.direction == sdir && m.parity == Parity::Symmetric)
                .map(|m| m.f_hz)
                .min_by(|a, b| (a - fr).abs().total_cmp(&(b - fr).abs()))
                .unwrap();
            worst = worst.max((fs - fr).abs() / fs);
            worst_paper = worst_paper.min((fs - fp).abs() / fs);
        }
    }
    // Measured: 2.6e-4 (the curvature difference), paper ring ≥ 8 % off.
    assert!(worst < 1e-3, "shell vs ring with spin tension: {worst}");
    assert!(worst_paper > 0.05, "shell vs paper ring: {worst_paper}");
    eprintln!("shell ring limit: {worst:e} (spin tension), {worst_paper:e} (paper, closest)");
}

#[test]
fn critical_speeds_disappear_with_the_spin_tension() {
    for base in [issue_ring(), wrangler()] {
        let p = base.with_spin_tension(true);
        let rows = ring::critical_speeds(&p, &RingSettings::default().n([1, 2, 3, 8]).unwrap());
        assert_eq!(rows.iter().map(|r| r.n).collect::<Vec<_>>(), vec![2, 3, 8]);
        for r in &rows {
            assert!(r.instability_rad_s.is_none() && r.standing_wave_rad_s.is_none() && r.standing_wave_kmh.is_none());
            assert_eq!(r.note, Some(ring::NO_CRITICAL_SPEED));
            assert!(r.f0_hz > 0.0);
        }
        // The paper's form has both at every s ≥ 2 and no note.
        for r in ring::critical_speeds(&base, &RingSettings::default().n([2, 3, 8]).unwrap()) {
            assert!(r.instability_rad_s.is_some() && r.standing_wave_rad_s.is_some() && r.note.is_none());
        }
        // Far beyond the paper's critical speed every mode is real, and the backward wave
        // still runs backward in space (f_fixed > 0 from p̄ > sΩ(s²−1)/(s²+1)).
        let c = inextensible::critical_speed(&base, 2).unwrap();
        let res = ring::modes(&p, &settings([2, 3, 4], &[3.0 * c], RingModel::Both)).unwrap();
        assert!(res.unstable.is_empty(), "{:?}", res.unstable);
        for m in res.modes.iter().filter(|m| m.model == "inextensible") {
            assert!(m.f_fixed_hz > 0.0 && m.direction_fixed == m.direction, "{m:?}");
        }
    }
}

/// The issue's numbers: n = 2 forward at 100 rad/s is 34.99 Hz in CalculiX (rotating frame);
/// with the tension the ring is within 1 %, the paper's form 14 % low.
#[test]
fn issue_ring_n2_forward_at_100_rad_s() {
    let f = |p: &RingParams, model| {
        ring::modes(p, &settings([2], &[100.0], model))
            .unwrap()
            .modes
            .into_iter()
            .find(|m| m.branch == "bending" && m.direction == Direction::Forward)
            .unwrap()
            .f_rotating_hz
    };
    let with = issue_ring().with_spin_tension(true);
    for model in [RingModel::Inextensible, RingModel::Extensible] {
        assert!((f(&with, model) / 34.99 - 1.0).abs() < 0.01, "{}", f(&with, model));
        assert!(f(&issue_ring(), model) / 34.99 - 1.0 < -0.12);
    }
    // The rotating-frame shift and node speed are unchanged.
    let r = inextensible::roots(&with, 2, 100.0).unwrap();
    assert!(((r[0] + r[1]) / 2.0 - inextensible::rotating_shift(2, 100.0)).abs() < 1e-9);
    assert!((r[0] - r[1]) / (4.0 * PI) > 0.0);
}
