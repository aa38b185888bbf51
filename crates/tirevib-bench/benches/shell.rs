//! Free-edge shell: the full exact spectrum n = 0..16 up to 1.5 kHz at one speed (forward and
//! backward), and a 41-speed Campbell diagram.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::time::Duration;
use tirevib::shell::{spectrum, ShellSettings};

fn benches(c: &mut Criterion) {
    let p = tirevib::tyre::preset("shell-example").unwrap().tyre.shell.unwrap();
    let ns: Vec<u32> = (0..=16).collect();
    let mut g = c.benchmark_group("shell");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    g.bench_function("spectrum_n0-16_1500Hz_100rad_s", |b| {
        b.iter(|| spectrum(black_box(&p), &ns, 100.0, 1500.0).unwrap())
    });
    g.bench_function("spectrum_n0-16_1500Hz_at_rest", |b| {
        b.iter(|| spectrum(black_box(&p), &ns, 0.0, 1500.0).unwrap())
    });
    let speeds: Vec<f64> = (0..41).map(|k| 5.0 * k as f64).collect();
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    let settings = ShellSettings::default()
        .speeds_rad_s(&speeds)
        .and_then(|s| s.n(ns.iter().copied()))
        .and_then(|s| s.fmax_hz(1500.0))
        .unwrap();
    g.bench_function("campbell_41_speeds_n0-16_1500Hz", |b| {
        b.iter(|| tirevib::shell::campbell(black_box(&p), &settings).unwrap())
    });
    g.finish();
}

criterion_group!(shell_benches, benches);
criterion_main!(shell_benches);
