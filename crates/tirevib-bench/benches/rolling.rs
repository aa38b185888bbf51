use criterion::{criterion_group, criterion_main, Criterion};
use std::f64::consts::PI;
use std::hint::black_box;
use tirevib::rolling::{frequency, RollingSettings};

fn bench(c: &mut Criterion) {
    let p = tirevib::tyre::preset("input-i").unwrap().tyre.rolling.unwrap();
    let om = 2.0 * PI * 200.0;
    c.bench_function("rolling: all loaded natural frequencies < 200 Hz at 151 rad/s", |b| {
        b.iter(|| frequency::natural_frequencies(black_box(&p), 151.0, om).unwrap())
    });
    let speeds = tirevib::linspace(0.0, 200.0, 401);
    let settings = RollingSettings::default()
        .speeds_rad_s(&speeds)
        .and_then(|s| s.fmax_hz(200.0))
        .unwrap();
    c.bench_function(
        "rolling: Campbell diagram, 401 speeds 0-200 rad/s, < 200 Hz (rayon)",
        |b| b.iter(|| tirevib::rolling::campbell(black_box(&p), &settings).unwrap()),
    );
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
