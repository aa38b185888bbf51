//! Closed forms of the belt paper: the full `belt closed-form` report, the n = 0
//! circumferential forced response (Eq 77), and the identification inversions.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::time::Duration;
use tirevib::belt::closed_form::{radius_from_arc_length, report, AzimuthalBelt, AzimuthalResponse, ReportOptions};

fn bench(c: &mut Criterion) {
    let t = tirevib::tyre::preset("wrangler-fig13").unwrap().tyre;
    let (b, s) = t.belt().unwrap();
    let opts = ReportOptions {
        rotation_frequency: Some(53.5),
        arc_length: Some(0.110),
        bandwidth: Some((53.5, 2.14)),
        breathing_frequency: Some(376.0),
        ..Default::default()
    };
    let mut g = c.benchmark_group("belt_closed_form");
    g.sample_size(30)
        .measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500));
    g.bench_function("report_all_flags", |bch| {
        bch.iter(|| report(black_box(b), black_box(s), &opts).unwrap())
    });
    let resp = AzimuthalResponse::new(b, s, 11_103.7);
    g.bench_function("n0_circumferential_response_1000_freqs", |bch| {
        bch.iter(|| {
            (1..=1000)
                .map(|f| {
                    resp.displacement(black_box(std::f64::consts::TAU * f as f64), 0.0, 0.0)
                        .norm()
                })
                .sum::<f64>()
        })
    });
    let az = AzimuthalBelt::new(b, s, 11_103.7);
    g.bench_function("eq85_rotation_frequency", |bch| {
        bch.iter(|| black_box(az).symmetric_mode(0))
    });
    g.bench_function("r_s_from_arc_length", |bch| {
        bch.iter(|| radius_from_arc_length(black_box(0.110), 0.104, 0.002).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
