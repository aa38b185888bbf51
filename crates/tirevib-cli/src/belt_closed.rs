//! `tirevib belt closed-form`: every closed form of the belt paper for one tyre, and the
//! inversions of the user's measurements (parameter identification).

use super::common::{parse_f64_list, parse_int_list, read_file, OutputArgs, TyreArgs};
use crate::common::{emit, print_warnings, with_warnings};
use clap::Args;
use std::path::PathBuf;
use tirevib::belt::closed_form::{report_checked, ReportOptions, ThicknessTable};
use tirevib::output::render_rows;
use tirevib::tyre::InputError;

/// Default preset of `belt closed-form`.
pub const DEFAULT_PRESET: &str = "wrangler-fig13";

#[derive(Debug, Args)]
pub struct ClosedFormArgs {
    #[command(flatten)]
    pub tyre: TyreArgs,
    /// Sidewall angle φ_s [deg] for the symmetric-sidewall formulas (Eqs 43–48, 94); default
    /// (φ_b + φ_r)/2.
    #[arg(long = "phi-s", value_name = "DEG")]
    pub phi_s: Option<f64>,
    /// A measured rigid-rotation (n = 0 circumferential) frequency [Hz]: prints the implied k_θ
    /// (Eqs 85 and 86).
    #[arg(long, value_name = "HZ")]
    pub rotation_frequency: Option<f64>,
    /// A measured sidewall arc length l_s [m]: prints the implied R_s, φ_b, φ_r (Eq 72).
    #[arg(long, value_name = "M")]
    pub arc_length: Option<f64>,
    /// A resonance peak `F_HZ,DF_HZ` (frequency, half-power bandwidth): prints the loss factor
    /// (Section 4.2.2).
    #[arg(long, value_name = "F_HZ,DF_HZ")]
    pub bandwidth: Option<String>,
    /// A measured breathing (n = 0 radial) frequency [Hz]: prints the implied a22 (Eq 93).
    #[arg(long, value_name = "HZ")]
    pub breathing_frequency: Option<f64>,
    /// Circumferential orders n for the flat-plate bending branch (Eq 75).
    #[arg(long, value_name = "LIST", default_value = "12,18,24,30,36")]
    pub bending_n: String,
    /// Sidewall thickness table for Eq (94): CSV of arc length (rim to belt), thickness, in one
    /// length unit; default the paper's Table 2.
    #[arg(long, value_name = "PATH")]
    pub thickness_csv: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

fn positive_option(option: &str, v: Option<f64>, unit: &str) -> Result<Option<f64>, InputError> {
    if let Some(x) = v {
        if !(x.is_finite() && x > 0.0) {
            return Err(InputError::bad_option(
                option,
                x.to_string(),
                format!("must be a finite number > 0 {unit}"),
            ));
        }
    }
    Ok(v)
}

fn options(a: &ClosedFormArgs) -> crate::Result<ReportOptions> {
    let phi_s = match a.phi_s {
        Some(d) if d.is_finite() && d > 0.0 && d < 90.0 => Some(d.to_radians()),
        Some(d) => return Err(InputError::bad_option("--phi-s", d.to_string(), "must be in (0, 90) deg").into()),
        None => None,
    };
    let bandwidth = match &a.bandwidth {
        Some(text) => match parse_f64_list("--bandwidth", text)?.as_slice() {
            &[f, df] => Some((f, df)),
            _ => return Err(InputError::bad_option("--bandwidth", text, "expected F_HZ,DF_HZ (two numbers)").into()),
        },
        None => None,
    };
    let bending_orders = parse_int_list("--bending-n", &a.bending_n)?
        .into_iter()
        .map(|n| {
            u32::try_from(n)
                .ok()
                .filter(|&n| n <= 10_000)
                .ok_or_else(|| InputError::bad_option("--bending-n", n.to_string(), "orders must be in [0, 10000]"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let thickness = match &a.thickness_csv {
        Some(p) => {
            let text = read_file(p, "cannot read thickness table")?;
            ThicknessTable::from_csv(&text, &p.display().to_string())?
        }
        None => ThicknessTable::wrangler_table2(),
    };
    Ok(ReportOptions {
        phi_s,
        rotation_frequency: positive_option("--rotation-frequency", a.rotation_frequency, "Hz")?,
        arc_length: positive_option("--arc-length", a.arc_length, "m")?,
        bandwidth,
        breathing_frequency: positive_option("--breathing-frequency", a.breathing_frequency, "Hz")?,
        bending_orders,
        thickness,
    })
}

pub fn run(a: &ClosedFormArgs) -> crate::Result<()> {
    let tyre = a.tyre.load(DEFAULT_PRESET)?;
    let (belt, sidewall) = tyre.belt()?;
    let opts = options(a)?;
    let (rows, warnings) = report_checked(belt, sidewall, &opts)?;
    let inputs = tirevib::json_object! {
        "tyre": tyre.name,
        "origin": tyre.origin,
        "belt": belt,
        "sidewall": sidewall,
        "phi_s_deg": a.phi_s,
        "rotation_frequency_hz": a.rotation_frequency,
        "arc_length_m": a.arc_length,
        "bandwidth_hz": opts.bandwidth.map(|(f, df)| [f, df]),
        "breathing_frequency_hz": a.breathing_frequency,
        "bending_n": opts.bending_orders,
        "thickness_table": opts.thickness.origin,
    }?;
    let text = render_rows(
        &rows,
        "quantities",
        Some(with_warnings(tirevib::json_object! { "inputs": inputs }?, &warnings)?),
        a.output.format,
    )?;
    emit(&text, a.output.out.as_deref())?;
    print_warnings(&warnings);
    Ok(())
}
