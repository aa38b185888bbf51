//! A parameter study in a loop: the equivalent ring of the Wrangler (`ring-wrangler`) at
//! inflation pressures from 1.0 to 3.0 bar. For each pressure: the inextensible ring's
//! frequencies at rest for n = 2…5 (Eq 40) and the critical speed of n = 2; one CSV line per
//! pressure on standard output.
//!
//! ```sh
//! cargo run --release -p tirevib --example parameter_study
//! ```

use tirevib::ring::{self, RingModel, RingParams, RingSettings};
use tirevib::tyre;

fn main() -> Result<(), tirevib::Error> {
    let base = RingParams::from_tyre(&tyre::preset("ring-wrangler")?.tyre)?;
    let settings = RingSettings::default()
        .speeds_rad_s(&[0.0])?
        .n(2..=5)?
        .model(RingModel::Inextensible);
    println!("pressure_pa,f2_hz,f3_hz,f4_hz,f5_hz,critical_speed_n2_rad_s");
    for k in 0..=8 {
        let pressure = 1.0e5 + 0.25e5 * k as f64;
        // A struct update keeps every other field; validate() checks the new value.
        let params = RingParams { pressure, ..base };
        params.validate()?;
        let modes = ring::modes(&params, &settings)?.modes;
        // At rest each n has two equal roots; keep one per n.
        let f: Vec<String> = modes
            .iter()
            .step_by(2)
            .map(|m| format!("{:.4}", m.f_rotating_hz))
            .collect();
        let critical = ring::critical_speeds(&params, &settings)[0].instability_rad_s;
        println!(
            "{pressure},{},{}",
            f.join(","),
            critical.map_or("none".into(), |c| format!("{c:.3}"))
        );
    }
    Ok(())
}
