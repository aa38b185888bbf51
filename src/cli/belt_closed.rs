//! `tirevib belt closed-form`

use super::common::{OutputArgs, TyreArgs};
use clap::Args;

#[derive(Debug, Args)]
pub struct ClosedFormArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Sidewall angle φ_s [deg] for the symmetric-sidewall formulas (Eqs 43–48); default
    /// (φ_b + φ_r)/2.
    #[arg(long = "phi-s", value_name = "DEG")]
    pub phi_s: Option<f64>,
    /// A measured rigid-rotation (n = 0 circumferential) frequency [Hz]: prints the implied k_θ.
    #[arg(long, value_name = "HZ")]
    pub rotation_frequency: Option<f64>,
    #[command(flatten)]
    pub output: OutputArgs,
}

pub fn run(a: &ClosedFormArgs) -> crate::Result<()> {
    let _ = a;
    Err(crate::Error::Output("belt closed-form: being implemented".into()))
}
