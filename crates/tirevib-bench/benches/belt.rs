//! Belt + sidewall model: one coupled solve, the kernels it is made of (as far as they are
//! public: the coefficients, the quartic in λ² and its closed-form roots, a null vector, the
//! eight modes, the sidewall condensation; the three 4×4 solves and the exponentials are
//! crate-private and counted with callgrind instead, README "Performance, issue 16 round 2"),
//! and the full frequency–wavenumber map n = 0..36 × 1..1000 Hz at 1 Hz (37 000 coupled
//! solves).

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::time::Duration;
use tirevib::belt::sweep::{frequency_grid, map, Probe};
use tirevib::belt::{solve, BeltModel, Component, FrequencyContext};

fn model() -> BeltModel {
    let t = tirevib::tyre::preset("wrangler-fig13").unwrap().tyre;
    BeltModel::new(t.belt.as_ref().unwrap(), t.sidewall.as_ref().unwrap(), 0.0).unwrap()
}

fn bench(c: &mut Criterion) {
    let m = model();
    let probe = Probe {
        force: Component::Radial,
        force_at: 0.0,
        response: Component::Radial,
        response_at: 0.0,
    };
    let w = std::f64::consts::TAU * 450.0;
    let ctx = FrequencyContext::new(&m, w).unwrap();
    let mut g = c.benchmark_group("belt");
    g.sample_size(20)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(500));
    g.bench_function("coupled_solve_n12_450hz", |b| {
        b.iter(|| {
            solve(&m, &ctx, black_box(12), Component::Radial, 0.0)
                .unwrap()
                .displacement(Component::Radial, 0.0)
        })
    });
    g.bench_function("coefficients_n12_450hz", |b| {
        b.iter(|| m.coefficients(black_box(12.0), black_box(w)))
    });
    let cf = m.coefficients(12.0, w);
    g.bench_function("belt_modes_n12_450hz", |b| {
        b.iter(|| tirevib::belt::modes::modes(black_box(&cf)).unwrap())
    });
    let q = tirevib::belt::modes::characteristic_quartic(&cf);
    g.bench_function("characteristic_quartic", |b| {
        b.iter(|| tirevib::belt::modes::characteristic_quartic(black_box(&cf)))
    });
    // The closed-form quartic (Ferrari, Newton polish, backward-error check) on the balanced
    // quartic in λ²; includes `characteristic_quartic` (timed above), whose time is to be
    // subtracted for the roots alone.
    g.bench_function("closed_form_quartic_roots", |b| {
        b.iter(|| tirevib::belt::modes::characteristic_roots(black_box(&cf)).unwrap())
    });
    g.bench_function("null_vector", |b| {
        b.iter(|| tirevib::belt::modes::null_vector(black_box(&cf), black_box(q[0])))
    });
    g.bench_function("sidewall_condensation_450hz", |b| {
        b.iter(|| FrequencyContext::new(&m, black_box(w)).unwrap())
    });
    let ns: Vec<i64> = (0..=36).collect();
    let f = frequency_grid(1000.0, 1.0);
    g.sample_size(10).measurement_time(Duration::from_secs(6));
    g.bench_function("map_n0-36_1-1000hz_37000_solves", |b| {
        b.iter(|| map(&m, &probe, &ns, black_box(&f), None).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
