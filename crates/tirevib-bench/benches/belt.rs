//! Belt + sidewall model: one coupled solve, the kernels it is made of (the floor: quartic in
//! λ², null vectors, the 4×4 solves, the exponentials, the sidewall condensation), and the
//! full frequency–wavenumber map n = 0..36 × 1..1000 Hz at 1 Hz (37 000 coupled solves).

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::time::Duration;
use tirevib::belt::kernels::{quartic_roots, solve_pivots};
use tirevib::belt::modes::{characteristic_quartic, characteristic_roots, modes, null_vector};
use tirevib::belt::sweep::{frequency_grid, map, Probe};
use tirevib::belt::{solve, BeltModel, Component, FrequencyContext};
use tirevib::C64;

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
    // The kernels of that solve, alone.
    g.bench_function("coefficients_n12_450hz", |b| {
        b.iter(|| m.coefficients(black_box(12.0), black_box(w)))
    });
    let cf = m.coefficients(12.0, w);
    g.bench_function("belt_modes_n12_450hz", |b| b.iter(|| modes(black_box(&cf)).unwrap()));
    let q = characteristic_quartic(&cf);
    g.bench_function("characteristic_quartic", |b| {
        b.iter(|| characteristic_quartic(black_box(&cf)))
    });
    g.bench_function("closed_form_quartic_roots", |b| {
        b.iter(|| quartic_roots(black_box(&q)).unwrap())
    });
    g.bench_function("characteristic_roots_balanced", |b| {
        b.iter(|| characteristic_roots(black_box(&cf)).unwrap())
    });
    let x = characteristic_roots(&cf).unwrap();
    g.bench_function("null_vector", |b| {
        b.iter(|| null_vector(black_box(&cf), black_box(x[0])))
    });
    // A 4×4 system of the solve: the particular amplitudes' even rows (E_k at û′, v̂, ŵ, ŵ″);
    // a solve has three of this size (particular, symmetric and antisymmetric edge parts).
    let md = modes(&cf).unwrap();
    let a: [[C64; 4]; 4] = std::array::from_fn(|r| std::array::from_fn(|k| md.phi[k][[1, 2, 4, 6][r]]));
    let mut rhs = [C64::new(0.0, 0.0); 4];
    rhs[3] = C64::new(1.0, 0.0);
    g.bench_function("solve_4x4", |b| {
        b.iter(|| solve_pivots(black_box(a), black_box(rhs)).unwrap())
    });
    // The exponentials of a solve with the load and the response at l = 0: e^{−s_k b} and
    // e^{−s_k b/2} of the four pairs.
    let width = m.belt.width;
    g.bench_function("exponentials_8", |b| {
        b.iter(|| {
            let s = black_box(&md.s);
            let mut acc = C64::new(0.0, 0.0);
            for k in 0..4 {
                acc += (s[k + 4] * width).exp() + (s[k + 4] * (0.5 * width)).exp();
            }
            acc
        })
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
