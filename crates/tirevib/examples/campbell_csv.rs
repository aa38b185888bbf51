//! A Campbell diagram to CSV: the free-edge shell of Table 2 (`shell-example`), wave numbers
//! n = 2…6, speeds 0…200 rad/s, branches tracked by the MAC of their mode shapes, written as
//! the CSV of `tirevib shell campbell` to the file named on the command line (atomically) or
//! to standard output.
//!
//! ```sh
//! cargo run --release -p tirevib --example campbell_csv -- campbell.csv
//! ```

use tirevib::output::{render_rows, write_atomic, Format};
use tirevib::shell::{self, ShellParams, ShellSettings};
use tirevib::tyre;

fn main() -> Result<(), tirevib::Error> {
    let params = ShellParams::from_tyre(&tyre::preset("shell-example")?.tyre)?;
    let speeds: Vec<f64> = (0..=20).map(|k| 10.0 * k as f64).collect();
    let settings = ShellSettings::default()
        .n(2..=6)?
        .speeds_rad_s(&speeds)?
        .fmax_hz(1000.0)?;
    let points = shell::campbell(&params, &settings)?;
    let csv = render_rows(&points, "branches", None, Format::Csv)?;
    match std::env::args().nth(1) {
        Some(path) => write_atomic(std::path::Path::new(&path), csv.as_bytes())?,
        None => print!("{csv}"),
    }
    let branches = points.iter().map(|p| p.branch).max().map_or(0, |b| b + 1);
    eprintln!("{} points on {branches} branches", points.len());
    Ok(())
}
