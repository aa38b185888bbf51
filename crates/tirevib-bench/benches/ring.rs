use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use tirevib::ring::{self, RingSettings};

fn bench(c: &mut Criterion) {
    let p = tirevib::tyre::preset("ring-wrangler").unwrap().tyre.ring.unwrap();
    let speeds: Vec<f64> = (0..41).map(|k| 5.0 * k as f64).collect();
    let settings = RingSettings::default()
        .n(1..=16)
        .unwrap()
        .speeds_rad_s(&speeds)
        .unwrap();
    c.bench_function("ring inextensible+extensible, n=1..16 x 41 speeds", |b| {
        b.iter(|| ring::modes(black_box(&p), &settings).unwrap())
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(std::time::Duration::from_secs(2));
    targets = bench
}
criterion_main!(benches);
