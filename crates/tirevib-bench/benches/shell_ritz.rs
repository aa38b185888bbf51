//! The independent Rayleigh–Ritz shell solver: the complete spectrum n = 0..16 up to 1.5 kHz
//! (both parities, forward and backward, convergence-checked) at one speed.
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use tirevib::shell::ritz::{spectra, spectrum, RitzOptions};

fn bench(c: &mut Criterion) {
    // Table 2 of the paper.
    let p = tirevib::tyre::preset("shell-example").unwrap().tyre.shell.unwrap();
    let ns: Vec<u32> = (0..=16).collect();
    let o = RitzOptions::default();
    c.bench_function("shell ritz spectrum n=9 up to 1.5 kHz at 200 rad/s", |b| {
        b.iter(|| spectrum(black_box(&p), 9, 200.0, 1500.0, &o).unwrap())
    });
    c.bench_function("shell ritz spectra n=0..16 up to 1.5 kHz at 200 rad/s", |b| {
        b.iter(|| spectra(black_box(&p), &ns, 200.0, 1500.0, &o).unwrap())
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(5));
    targets = bench
}
criterion_main!(benches);
