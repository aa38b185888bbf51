//! Running targets outside libFuzzer: under a watchdog (a hang fails instead of blocking the
//! test run), with panics caught and reported with the input's name, and a small seeded
//! mutator for the short fuzz run of CI.

use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

/// An input still running after this is a hang (a detector, not a timing requirement: one
/// input takes milliseconds).
pub const WATCHDOG: Duration = Duration::from_secs(60);

/// Run `target` on `data` on its own thread; `Err` with the panic message, or with "hang" when
/// it has not ended after [`WATCHDOG`].
pub fn run_guarded(target: fn(&[u8]), data: Vec<u8>) -> Result<(), String> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let r = std::panic::catch_unwind(|| target(&data));
        let _ = tx.send(r.map_err(|p| {
            p.downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "panic".into())
        }));
    });
    match rx.recv_timeout(WATCHDOG) {
        Ok(r) => r,
        Err(_) => Err(format!("hang: no result after {WATCHDOG:?}")),
    }
}

/// The repository's `fuzz/` folder.
pub fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz")
}

/// The files of `fuzz/SUB/TARGET/` (sorted; none when the folder is absent).
pub fn inputs(sub: &str, target: &str) -> Vec<(PathBuf, Vec<u8>)> {
    let dir = fuzz_dir().join(sub).join(target);
    let mut out: Vec<(PathBuf, Vec<u8>)> = match std::fs::read_dir(&dir) {
        Ok(rd) => rd
            .filter_map(|e| e.ok())
            .map(|e| e.path())
            .filter(|p| p.is_file())
            .map(|p| {
                let d = std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
                (p, d)
            })
            .collect(),
        Err(_) => Vec::new(),
    };
    out.sort();
    out
}

/// xorshift64*: a small deterministic generator for the seeded mutation run.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed.max(1))
    }

    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }

    /// `seed` mutated 1–8 times in the ways libFuzzer mutates: flip a bit, set a byte,
    /// insert or erase bytes, copy a piece within the input, splice with `other`.
    pub fn mutate(&mut self, seed: &[u8], other: &[u8]) -> Vec<u8> {
        let mut v = seed.to_vec();
        for _ in 0..1 + self.below(8) {
            match self.below(6) {
                0 if !v.is_empty() => {
                    let i = self.below(v.len());
                    v[i] ^= 1 << self.below(8);
                }
                1 if !v.is_empty() => {
                    let i = self.below(v.len());
                    v[i] = self.next_u64() as u8;
                }
                2 => {
                    let i = self.below(v.len() + 1);
                    let k = 1 + self.below(8);
                    for _ in 0..k {
                        v.insert(i, self.next_u64() as u8);
                    }
                }
                3 if !v.is_empty() => {
                    let i = self.below(v.len());
                    let k = (1 + self.below(8)).min(v.len() - i);
                    v.drain(i..i + k);
                }
                4 if v.len() > 1 => {
                    let from = self.below(v.len());
                    let to = self.below(v.len());
                    let k = (1 + self.below(16)).min(v.len() - from).min(v.len() - to);
                    let piece: Vec<u8> = v[from..from + k].to_vec();
                    v[to..to + k].copy_from_slice(&piece);
                }
                _ if !other.is_empty() => {
                    let cut = self.below(v.len() + 1);
                    let from = self.below(other.len());
                    v.truncate(cut);
                    v.extend_from_slice(&other[from..]);
                }
                _ => v.push(self.next_u64() as u8),
            }
        }
        v.truncate(4096);
        v
    }
}
