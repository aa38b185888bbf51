use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use tirevib::ring::{self, RingModel};

fn bench(c: &mut Criterion) {
    let p = tirevib::tyre::preset("ring-wrangler").unwrap().tyre.ring.unwrap();
    let ns: Vec<u32> = (1..=16).collect();
    let speeds: Vec<f64> = (0..41).map(|k| 5.0 * k as f64).collect();
    c.bench_function("ring inextensible+extensible, n=1..16 x 41 speeds", |b| {
        b.iter(|| ring::modes(black_box(&p), &ns, &speeds, RingModel::Both).unwrap())
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(std::time::Duration::from_secs(2));
    targets = bench
}
criterion_main!(benches);
