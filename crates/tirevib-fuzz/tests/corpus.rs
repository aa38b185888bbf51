//! Replays the committed fuzz corpus (`fuzz/corpus/TARGET/`) and the inputs of fixed findings
//! (`fuzz/regressions/TARGET/`) through every target, each under a watchdog, and then a short
//! seeded mutation run of the corpus (the CI fuzz; `TIREVIB_FUZZ_SEED` and
//! `TIREVIB_FUZZ_RUNS` change the seed and the number of mutated inputs per target).

use tirevib_fuzz::harness::{inputs, run_guarded, Rng};
use tirevib_fuzz::TARGETS;

fn failures_of(target: &str, f: fn(&[u8]), cases: Vec<(String, Vec<u8>)>) -> Vec<String> {
    let mut bad = Vec::new();
    for (name, data) in cases {
        if let Err(e) = run_guarded(f, data.clone()) {
            bad.push(format!(
                "{target} {name} ({} bytes {:02x?}): {e}",
                data.len(),
                &data[..data.len().min(64)]
            ));
        }
    }
    bad
}

#[test]
fn every_corpus_and_regression_input_ends_cleanly() {
    let mut bad = Vec::new();
    for &(target, f) in TARGETS {
        let corpus = inputs("corpus", target);
        assert!(corpus.len() >= 5, "fuzz/corpus/{target} has {} inputs", corpus.len());
        let mut cases: Vec<(String, Vec<u8>)> = corpus.into_iter().map(|(p, d)| (p.display().to_string(), d)).collect();
        cases.extend(
            inputs("regressions", target)
                .into_iter()
                .map(|(p, d)| (p.display().to_string(), d)),
        );
        bad.extend(failures_of(target, f, cases));
    }
    assert!(bad.is_empty(), "{} failing inputs:\n{}", bad.len(), bad.join("\n"));
}

#[test]
fn seeded_mutations_of_the_corpus_end_cleanly() {
    let seed: u64 = std::env::var("TIREVIB_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20261220);
    let runs: usize = std::env::var("TIREVIB_FUZZ_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(300);
    let mut bad = Vec::new();
    for &(target, f) in TARGETS {
        let corpus: Vec<Vec<u8>> = inputs("corpus", target).into_iter().map(|(_, d)| d).collect();
        assert!(!corpus.is_empty(), "fuzz/corpus/{target} is empty");
        let salt = target.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, c| {
            (h ^ c as u64).wrapping_mul(0x100_0000_01b3)
        });
        let mut rng = Rng::new(seed ^ salt);
        let cases = (0..runs)
            .map(|k| {
                let a = &corpus[rng.below(corpus.len())];
                let b = &corpus[rng.below(corpus.len())];
                (format!("seed {seed} run {k}"), rng.mutate(a, b))
            })
            .collect();
        bad.extend(failures_of(target, f, cases));
    }
    assert!(bad.is_empty(), "{} failing inputs:\n{}", bad.len(), bad.join("\n"));
}
