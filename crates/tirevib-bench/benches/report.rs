use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use tirevib::output::uff::{dataset58, Frf58, Ordinate};
use tirevib::tyre::preset;
use tirevib::C64;

fn bench(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    for name in ["ring-wrangler", "wrangler-fig13"] {
        let tyre = preset(name).unwrap().tyre;
        let tyres = vec![(tyre, name.to_string())];
        c.bench_function(&format!("report section(s) of {name} (figures + files)"), |b| {
            b.iter(|| tirevib_report::run(black_box(&tyres), dir.path(), None).unwrap())
        });
    }
    let f: Vec<f64> = (0..1000).map(|k| 1.0 + 0.5 * k as f64).collect();
    let v: Vec<C64> = f.iter().map(|&x| C64::new(1.0 / x, -x.sqrt())).collect();
    let frf = Frf58 {
        description: "bench".into(),
        id2: "bench".into(),
        date: "13-DEC-26 00:00:00".into(),
        function_id: 1,
        response_node: 1,
        response_direction: 3,
        reference_node: 1,
        reference_direction: 3,
        ordinate: Ordinate::Mobility,
        frequencies_hz: &f,
        values: &v,
    };
    c.bench_function("UFF58 dataset, 1000 complex points", |b| {
        b.iter(|| dataset58(black_box(&frf)).unwrap())
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
