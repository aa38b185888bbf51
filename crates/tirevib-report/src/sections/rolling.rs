//! The rolling-tyre section: the special point of two double roots, the discriminant and its
//! zeros, loaded natural frequencies, and the Campbell diagram loaded vs unloaded.

use super::{svg_figure, table};
use crate::html::{Block, Section};
use crate::plot::{self, Corner, Dash, Hue, LinePlot, Series};
use crate::{fmt_num, Built, Ctx, InputRow};
use serde::Serialize;
use std::f64::consts::TAU;
use tirevib::rolling::{frequency, quartic, special, RollingParams, RollingSettings};
use tirevib::tyre::Tyre;

const LINE: (u32, u32) = (780, 500);
/// Upper frequency of every rolling figure \[Hz\].
const F_MAX_HZ: f64 = 200.0;
/// Upper speed of the sweeps \[rad/s\].
const SPEED_MAX: f64 = 200.0;

fn inputs(p: &RollingParams) -> Vec<InputRow> {
    let row = InputRow::new;
    vec![
        row(
            "rolling.a0",
            "a0",
            p.a0,
            "N m",
            "ODE (3.4), quartic (3.6), special point (3.10)",
        ),
        row(
            "rolling.a1",
            "a1",
            p.a1,
            "N m",
            "ODE (3.4), quartic (3.6), special point (3.10)",
        ),
        row(
            "rolling.a2",
            "a2",
            p.a2,
            "N m",
            "ODE (3.4), quartic (3.6), special point (3.10)",
        ),
        row("rolling.radius", "r", p.radius, "m", "m = ρr³ in (3.4); tyre speed rΩ"),
        row(
            "rolling.linear_density",
            "ρ",
            p.linear_density,
            "kg/m",
            "m = ρr³ in (3.4)",
        ),
        row(
            "rolling.contact_angle",
            "Δα",
            p.contact_angle,
            "rad",
            "patch edges α1, α2 of (3.5); free arc 2π − Δα",
        ),
        row("derived", "m = ρr³", p.rho_r3(), "kg m²", "(3.4), (3.6)"),
    ]
}

#[derive(Debug, Clone, Serialize)]
struct DiscriminantPoint {
    f_hz: f64,
    d: f64,
}

#[derive(Debug, Clone, Serialize)]
struct ZeroPoint {
    speed_rad_s: f64,
    f_hz: f64,
}

#[derive(Debug, Clone, Serialize)]
struct NaturalRow {
    speed_rad_s: f64,
    speed_kmh: f64,
    index: usize,
    f_hz: f64,
}

/// Build the rolling section, or `None` when the tyre has no `[rolling]`.
pub fn build(tyre: &Tyre, ctx: &mut Ctx) -> crate::Result<Option<Built>> {
    let Some(p) = &tyre.rolling else {
        return Ok(None);
    };
    let mut blocks = vec![Block::Text(
        "In-plane vibration of a loaded tyre rolling at speed Ω about its steady state: the clamped-clamped \
         gyroscopic free arc of ODE (3.4) with X = X′ = 0 at the contact-patch edges (3.5). Natural frequencies \
         are the zeros of the spurious-free characteristic function (transfer-matrix minor), not of the paper's \
         f (3.9), which also vanishes at the discriminant zeros."
            .into(),
    )];
    let sp = special::special_point_checked(p).ok().map(|(sp, warnings)| {
        ctx.warn(
            "rolling_special_point",
            "tirevib rolling special-point".into(),
            &warnings,
        );
        sp
    });
    if let Some(sp) = &sp {
        let row = sp.row(p);
        let data = ctx.data(
            "rolling_special_point",
            "special_point",
            std::slice::from_ref(&row),
            None,
        )?;
        blocks.push(table(
            "Special point of two double roots (3.10)–(3.14)",
            &[
                "ω*/2π [Hz]",
                "Ω* [rad/s]",
                "rΩ* [km/h]",
                "p1",
                "p3",
                "|f1(x)| (3.14)",
                "mode exists",
            ],
            vec![vec![
                fmt_num(row.f_hz),
                fmt_num(row.speed_rad_s),
                fmt_num(row.speed_kmh),
                format!("{} {:+}i", fmt_num(sp.p1.re), fmt_num(sp.p1.im)),
                format!("{} {:+}i", fmt_num(sp.p3.re), fmt_num(sp.p3.im)),
                fmt_num(row.f1_abs),
                row.mode_exists.to_string(),
            ]],
            data,
        ));
    }
    blocks.push(natural_table(p, sp.map(|s| s.speed), ctx)?);
    let d_speed = sp.map(|s| s.speed).unwrap_or(0.0);
    blocks.push(discriminant_figure(p, d_speed, ctx)?);
    blocks.push(zeros_figure(p, sp, ctx)?);
    blocks.push(campbell_figure(p, ctx)?);
    Ok(Some(Built {
        section: Section {
            id: format!("{}-rolling", ctx.dir()),
            title: "Loaded rolling tyre with contact patch".into(),
            blocks,
        },
        inputs: inputs(p),
    }))
}

fn natural_table(p: &RollingParams, special: Option<f64>, ctx: &mut Ctx) -> crate::Result<Block> {
    let mut speeds = vec![0.0];
    if let Some(s) = special {
        speeds.push(s);
    }
    let mut rows = Vec::new();
    for &s in &speeds {
        let (roots, warnings) = frequency::natural_frequencies_checked(p, s, TAU * F_MAX_HZ)?;
        ctx.warn(
            "rolling_natural_frequencies",
            format!("tirevib rolling modes --which loaded --speeds {s} --fmax {F_MAX_HZ}"),
            &warnings,
        );
        for (i, w) in roots.into_iter().enumerate() {
            rows.push(NaturalRow {
                speed_rad_s: s,
                speed_kmh: p.speed_kmh(s),
                index: i + 1,
                f_hz: w / TAU,
            });
        }
    }
    let data = ctx.data("rolling_natural_frequencies", "modes", &rows, None)?;
    Ok(table(
        &format!("Loaded natural frequencies below {F_MAX_HZ} Hz"),
        &["Ω [rad/s]", "rΩ [km/h]", "#", "f [Hz]"],
        rows.iter()
            .map(|r| {
                vec![
                    fmt_num(r.speed_rad_s),
                    fmt_num(r.speed_kmh),
                    r.index.to_string(),
                    fmt_num(r.f_hz),
                ]
            })
            .collect(),
        data,
    ))
}

/// Isolated points: drawn as markers only (each point is its own run).
fn markers(label: &str, pts: &[(f64, f64)], colour: usize) -> Series {
    Series {
        label: Some(label.to_string()),
        points: pts.iter().flat_map(|&q| [q, (f64::NAN, f64::NAN)]).collect(),
        hue: Hue::Palette(colour),
        dash: Dash::Solid,
        markers: true,
    }
}

/// The zeros of the discriminant below `F_MAX_HZ` at `speed` [rad/s], in Hz, with their warnings
/// recorded under `quantity` and the equivalent `tirevib rolling discriminant` command.
fn discriminant_zeros_hz(p: &RollingParams, speed: f64, quantity: &str, ctx: &mut Ctx) -> crate::Result<Vec<f64>> {
    let (zeros, warnings) =
        quartic::discriminant_zeros_checked(p, speed, TAU * F_MAX_HZ).map_err(tirevib::rolling::RollingError::from)?;
    ctx.warn(
        quantity,
        format!("tirevib rolling discriminant --speed {speed} --fmax {F_MAX_HZ}"),
        &warnings,
    );
    Ok(zeros.into_iter().map(|w| w / TAU).collect())
}

fn discriminant_figure(p: &RollingParams, speed: f64, ctx: &mut Ctx) -> crate::Result<Block> {
    let n = 801;
    let pts: Vec<DiscriminantPoint> = (0..n)
        .map(|k| {
            let f = F_MAX_HZ * k as f64 / (n - 1) as f64;
            DiscriminantPoint {
                f_hz: f,
                d: quartic::discriminant(p, TAU * f, speed),
            }
        })
        .collect();
    // asinh scaling around the median magnitude keeps the sign and shows every zero.
    let mut mags: Vec<f64> = pts.iter().map(|q| q.d.abs()).filter(|v| *v > 0.0).collect();
    mags.sort_by(f64::total_cmp);
    let scale = mags.get(mags.len() / 2).copied().unwrap_or(1.0).max(f64::MIN_POSITIVE) * 1e-3;
    let zeros: Vec<(f64, f64)> = discriminant_zeros_hz(p, speed, "rolling_discriminant", ctx)?
        .into_iter()
        .map(|f| (f, 0.0))
        .collect();
    let plot = LinePlot {
        title: format!("Discriminant D(ω) of the quartic (3.6) at Ω = {} rad/s", fmt_num(speed)),
        x_label: "frequency ω/2π [Hz]".into(),
        y_label: format!("asinh(D / {:.3e})", scale),
        series: vec![
            Series::line(
                "D (closed form, D4 corrected)",
                pts.iter().map(|q| (q.f_hz, (q.d / scale).asinh())).collect(),
                0,
            ),
            markers("zeros: two roots coincide", &zeros, 3),
        ],
        x_range: Some((0.0, F_MAX_HZ)),
        y_range: None,
        legend: Corner::UpperRight,
    };
    let data = ctx.data(
        "rolling_discriminant",
        "discriminant",
        &pts,
        Some(
            tirevib::json_object! { "speed_rad_s": speed, "zeros_hz": zeros.iter().map(|z| z.0).collect::<Vec<_>>() }?,
        ),
    )?;
    svg_figure(
        ctx,
        "rolling_discriminant",
        &plot::line_svg(&plot, LINE)?,
        "The discriminant D(ω, Ω) of the characteristic quartic: where it vanishes two roots p coincide and the \
         paper's frequency function (3.9) has a spurious zero. Shown on an asinh scale so that the sign and every \
         zero stay visible.",
        data,
    )
}

fn zeros_figure(p: &RollingParams, sp: Option<special::SpecialPoint>, ctx: &mut Ctx) -> crate::Result<Block> {
    let mut pts = Vec::new();
    for k in 0..=100 {
        let s = SPEED_MAX * k as f64 / 100.0;
        for f_hz in discriminant_zeros_hz(p, s, "rolling_discriminant_zeros", ctx)? {
            pts.push(ZeroPoint { speed_rad_s: s, f_hz });
        }
    }
    let mut series = vec![markers(
        "discriminant zeros",
        &pts.iter().map(|q| (q.speed_rad_s, q.f_hz)).collect::<Vec<_>>(),
        0,
    )];
    if let Some(sp) = sp {
        series.push(Series {
            label: Some(format!(
                "special point Ω* = {} rad/s, {} Hz",
                fmt_num(sp.speed),
                fmt_num(sp.omega / TAU)
            )),
            points: vec![(sp.speed, sp.omega / TAU)],
            hue: Hue::Palette(3),
            dash: Dash::Solid,
            markers: true,
        });
    }
    let plot = LinePlot {
        title: "Discriminant zeros versus speed".into(),
        x_label: "speed Ω [rad/s]".into(),
        y_label: "frequency [Hz]".into(),
        series,
        x_range: Some((0.0, SPEED_MAX)),
        y_range: None,
        legend: Corner::UpperLeft,
    };
    let data = ctx.data("rolling_discriminant_zeros", "zeros", &pts, None)?;
    svg_figure(
        ctx,
        "rolling_discriminant_zeros",
        &plot::line_svg(&plot, LINE)?,
        "Frequencies at which two roots of (3.6) coincide, versus speed; at the special point two pairs coincide \
         at once (two double roots, (3.10)).",
        data,
    )
}

fn campbell_figure(p: &RollingParams, ctx: &mut Ctx) -> crate::Result<Block> {
    let speeds: Vec<f64> = (0..=80).map(|k| SPEED_MAX * k as f64 / 80.0).collect();
    let settings = RollingSettings::default().speeds_rad_s(&speeds)?.fmax_hz(F_MAX_HZ)?;
    let c = tirevib::rolling::campbell(p, &settings)?;
    ctx.warn(
        "rolling_campbell",
        format!("tirevib rolling campbell --speed-range 0:{SPEED_MAX}:81 --fmax {F_MAX_HZ}"),
        &c.warnings,
    );
    let mut names: Vec<(String, bool)> = Vec::new();
    for q in &c.points {
        if !names.iter().any(|(n, _)| n == &q.branch) {
            names.push((q.branch.clone(), q.loaded));
        }
    }
    let mut series = Vec::new();
    let (mut first_loaded, mut first_unloaded) = (true, true);
    let mut k_loaded = 0;
    for (name, loaded) in &names {
        let pts: Vec<(f64, f64)> = c
            .points
            .iter()
            .filter(|q| &q.branch == name)
            .map(|q| (q.speed_rad_s, q.f_hz))
            .collect();
        let label = if *loaded && first_loaded {
            first_loaded = false;
            Some("loaded (tracked branches)".to_string())
        } else if !*loaded && first_unloaded {
            first_unloaded = false;
            Some("unloaded (forward and backward per n)".to_string())
        } else {
            None
        };
        series.push(Series {
            label,
            points: pts,
            hue: if *loaded { Hue::Palette(k_loaded) } else { Hue::Grey },
            dash: if *loaded { Dash::Solid } else { Dash::Dashed },
            markers: false,
        });
        if *loaded {
            k_loaded += 1;
        }
    }
    let plot = LinePlot {
        title: "Campbell diagram: loaded vs unloaded tyre".into(),
        x_label: "speed Ω [rad/s]".into(),
        y_label: "frequency [Hz]".into(),
        series,
        x_range: Some((0.0, SPEED_MAX)),
        y_range: None,
        legend: Corner::UpperRight,
    };
    let data = ctx.data(
        "rolling_campbell",
        "campbell",
        &c.points,
        Some(tirevib::json_object! { "veering": c.veering }?),
    )?;
    svg_figure(
        ctx,
        "rolling_campbell",
        &plot::line_svg(&plot, LINE)?,
        "Natural frequencies versus speed. Unloaded (dashed grey): each n splits into forward and backward waves. \
         Loaded (solid, tracked by order): the contact patch breaks the symmetry, the splitting disappears and the \
         branches veer instead of crossing (veering points in the JSON).",
        data,
    )
}
