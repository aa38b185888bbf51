//! Fixed workloads of the three speed-critical kernels, for instruction counting with
//! `valgrind --tool=callgrind` (`.ci/instructions`, README "Instruction counts").
//!
//! ```text
//! cargo run --release -p tirevib --example instructions -- KERNEL [setup]
//! ```
//!
//! KERNEL is `belt` (coupled belt solves: n = 0..36 at 25 frequencies 20, 60, …, 980 Hz,
//! `wrangler-fig13`, radial force and response at l = 0 — 925 solves), `shell` (the one-speed
//! spectrum of `shell-example`, n = 0..16 to 1.5 kHz at 100 rad/s) or `rolling` (the Campbell
//! diagram of `input-i`, 41 speeds 0..200 rad/s below 200 Hz). With `setup` only the inputs
//! are prepared, so that the kernel's count is the difference of the two runs. Prints the
//! number of work units (solves, spectra, diagrams) and a checksum of the result. Everything
//! runs on one rayon thread: the count of a parallel run depends on the scheduling.

use tirevib::belt::sweep::{map, Probe};
use tirevib::belt::{BeltModel, Component};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let kernel = args.first().map(String::as_str).unwrap_or("");
    let setup_only = args.get(1).is_some_and(|a| a == "setup");
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build_global()
        .expect("one-thread rayon pool");
    let (units, checksum) = match kernel {
        "belt" => belt(setup_only),
        "shell" => shell(setup_only),
        "rolling" => rolling(setup_only),
        _ => {
            eprintln!("usage: instructions belt|shell|rolling [setup]");
            std::process::exit(2);
        }
    };
    println!("{kernel}: {units} units, checksum {checksum:.12e}");
}

fn belt(setup_only: bool) -> (usize, f64) {
    let t = tirevib::tyre::preset("wrangler-fig13").expect("preset").tyre;
    let m = BeltModel::new(
        t.belt.as_ref().expect("belt"),
        t.sidewall.as_ref().expect("sidewall"),
        0.0,
    )
    .expect("belt model");
    let probe = Probe {
        force: Component::Radial,
        force_at: 0.0,
        response: Component::Radial,
        response_at: 0.0,
    };
    let ns: Vec<i64> = (0..=36).collect();
    let f: Vec<f64> = (0..25).map(|k| 20.0 + 40.0 * k as f64).collect();
    if setup_only {
        return (0, 0.0);
    }
    let y = map(&m, &probe, &ns, &f, None).expect("belt map");
    let sum = y.iter().flatten().map(|z| z.norm()).sum::<f64>();
    (ns.len() * f.len(), sum)
}

fn shell(setup_only: bool) -> (usize, f64) {
    let p = tirevib::tyre::preset("shell-example")
        .expect("preset")
        .tyre
        .shell
        .expect("shell");
    let ns: Vec<u32> = (0..=16).collect();
    if setup_only {
        return (0, 0.0);
    }
    let modes = tirevib::shell::spectrum(&p, &ns, 100.0, 1500.0).expect("shell spectrum");
    (1, modes.iter().map(|m| m.f_hz).sum())
}

fn rolling(setup_only: bool) -> (usize, f64) {
    let p = tirevib::tyre::preset("input-i")
        .expect("preset")
        .tyre
        .rolling
        .expect("rolling");
    let speeds = tirevib::linspace(0.0, 200.0, 41);
    let settings = tirevib::rolling::RollingSettings::default()
        .speeds_rad_s(&speeds)
        .and_then(|s| s.fmax_hz(200.0))
        .expect("rolling settings");
    if setup_only {
        return (0, 0.0);
    }
    let c = tirevib::rolling::campbell(&p, &settings).expect("rolling campbell");
    (1, c.points.iter().map(|q| q.f_hz).sum())
}
