//! A belt mobility sweep: the Goodyear Wrangler of Fig. 13 (`wrangler-fig13`), a radial point
//! force at the belt centre, the radial transfer mobility at θ = 0°, 30°, 90° and 180° from
//! 2 to 400 Hz, summed over n = −36…36 (Eq 25's inverse). Prints, per angle, the largest
//! |Y| and its frequency, and how much truncating the sum at N/2 changes it.
//!
//! ```sh
//! cargo run --release -p tirevib --example belt_mobility
//! ```

use tirevib::belt::{self, BeltSettings, BeltTyre, Component};
use tirevib::tyre;

fn main() -> Result<(), tirevib::Error> {
    let tyre = BeltTyre::from_tyre(&tyre::preset("wrangler-fig13")?.tyre)?;
    let settings = BeltSettings::default()
        .fmax_hz(400.0)?
        .df_hz(2.0)?
        .force(Component::Radial)
        .theta_deg(&[0.0, 30.0, 90.0, 180.0])?;
    let y = belt::mobility(&tyre, &settings, None)?;
    for (i, theta) in y.theta_deg.iter().enumerate() {
        let row = y.mobility.row(i);
        let (k, peak) = row
            .iter()
            .enumerate()
            .map(|(k, z)| (k, z.norm()))
            .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
        println!(
            "theta = {theta:5.1} deg: max |Y| = {peak:.3e} m/s/N at {:.0} Hz (truncation N/2 changes it by {:.2} %)",
            y.f_hz[k],
            100.0 * y.truncation_change[i]
        );
    }
    Ok(())
}
