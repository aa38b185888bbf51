//! The ring section: natural frequencies at rest and at speed, critical speeds, Campbell
//! diagrams in the rotating and fixed frames with the engine-order lines ω = nΩ, the
//! inextensible/extensible comparison, polar mode shapes and the node precession map.

use super::{png_figure, svg_figure, table};
use crate::html::{Block, Section};
use crate::plot::{self, ColourMap, Corner, Dash, Hue, LinePlot, PolarPanel, Series};
use crate::{fmt_num, Built, Ctx, InputRow};
use serde::Serialize;
use std::f64::consts::PI;
use tirevib::ring::{self, inextensible, RingModel, RingParams, RingSettings, ShapeSettings};
use tirevib::tyre::Tyre;

/// Wave numbers of the Campbell diagrams.
const CAMPBELL_N: std::ops::RangeInclusive<u32> = 2..=6;
/// Wave numbers of the frequency tables.
const TABLE_N: std::ops::RangeInclusive<u32> = 1..=8;
/// Speeds of the Campbell diagrams.
const SPEEDS: usize = 121;
const LINE: (u32, u32) = (780, 500);

fn inputs(p: &RingParams) -> Vec<InputRow> {
    let row = InputRow::new;
    vec![
        row(
            "ring.radius",
            "a",
            p.radius,
            "m",
            "K, H of Eq (26); c_E = E/(ρa²) in Eqs (18)–(19)",
        ),
        row("ring.thickness", "h", p.thickness, "m", "K, H of Eq (26)"),
        row(
            "ring.density",
            "ρ",
            p.density,
            "kg/m³",
            "K, H of Eq (26); Eqs (18)–(19)",
        ),
        row(
            "ring.youngs_modulus",
            "E",
            p.youngs_modulus,
            "Pa",
            "K of Eq (26); c_E in Eqs (18)–(19)",
        ),
        row("ring.pressure", "p0", p.pressure, "Pa", "H of Eq (26); Eqs (18)–(19)"),
        row(
            "ring.foundation_stiffness",
            "k",
            p.foundation_stiffness,
            "N/m³",
            "H of Eq (26); Eq (18)",
        ),
        row(
            "derived",
            "K = Eh²/(12ρa⁴)",
            p.bending_coefficient(),
            "1/s²",
            "Eqs (28), (30), (40)",
        ),
        row(
            "derived",
            "H = p0/(ρha) + k/(ρh)",
            p.support_coefficient(),
            "1/s²",
            "Eqs (28), (30), (40)",
        ),
    ]
}

/// Natural frequencies at rest of both models, one row per wave number.
#[derive(Debug, Clone, Serialize)]
struct RestRow {
    n: u32,
    inextensible_hz: f64,
    extensible_bending_hz: f64,
    extensional_hz: f64,
}

/// One point of a polar mode-shape figure.
#[derive(Debug, Clone, Serialize)]
struct PolarPoint {
    n: u32,
    phi_deg: f64,
    w: f64,
    v: f64,
}

/// Build the ring section, or `None` when the tyre has no `[ring]`.
pub fn build(tyre: &Tyre, ctx: &mut Ctx) -> crate::Result<Option<Built>> {
    let Some(p) = &tyre.ring else {
        return Ok(None);
    };
    let mut blocks = vec![Block::Text(
        "Tielking's rotating ring on an elastic foundation with inflation pressure. Inextensible model: \
         p = 2Ωs/(s²+1) ± p̄ with p̄² of Eq (40) (ERRATA: squared denominator of the Ω² term); \
         extensible model: the quartic det M(p) = 0 of Eqs (18)–(19). Waves w = A sin(sθ + pt) on the tyre; \
         a fixed observer sees |p − sΩ|. Forward = in the sense of rotation."
            .into(),
    )];
    blocks.push(rest_table(p, ctx)?);
    blocks.push(critical_table(p, ctx)?);
    // Within the settings' range (only a tiny, stiff ring would reach it).
    let omega_max = campbell_speed_limit(p).min(ring::MAX_SPEED_RAD_S);
    let speeds = tirevib::linspace(0.0, omega_max, SPEEDS);
    let (table_speed, rows) = speed_table(p, omega_max, ctx)?;
    blocks.push(table(
        &format!(
            "Inextensible ring at Ω = {} rad/s (a·Ω = {} km/h)",
            fmt_num(table_speed),
            fmt_num(table_speed * p.radius * 3.6)
        ),
        &[
            "n",
            "direction (tyre)",
            "f rotating [Hz]",
            "f fixed [Hz]",
            "direction (space)",
        ],
        rows.0,
        rows.1,
    ));
    blocks.extend(campbell(p, &speeds, ctx)?);
    blocks.push(models_figure(p, ctx)?);
    blocks.push(polar_figure(p, ctx)?);
    blocks.push(precession_map(p, omega_max, ctx)?);
    Ok(Some(Built {
        section: Section {
            id: format!("{}-ring", ctx.dir()),
            title: "Rotating ring (Tielking 1965)".into(),
            blocks,
        },
        inputs: inputs(p),
    }))
}

/// Upper speed of the Campbell diagrams: 1.25 × the lowest standing-wave speed of n = 2..6,
/// but below the lowest instability speed (p̄ = 0), where the inextensible model stops.
fn campbell_speed_limit(p: &RingParams) -> f64 {
    let standing = CAMPBELL_N
        .filter_map(|s| inextensible::standing_wave_speed(p, s))
        .fold(f64::INFINITY, f64::min);
    let unstable = CAMPBELL_N
        .filter_map(|s| inextensible::critical_speed(p, s))
        .fold(f64::INFINITY, f64::min);
    (1.25 * standing).min(0.999 * unstable)
}

fn rest_table(p: &RingParams, ctx: &mut Ctx) -> crate::Result<Block> {
    let mut rows = Vec::new();
    for s in TABLE_N {
        let i = ring::inextensible_modes(p, s, 0.0)?;
        let e = ring::extensible_modes(p, s, 0.0)?;
        rows.push(RestRow {
            n: s,
            inextensible_hz: i[0].f_rotating_hz,
            extensible_bending_hz: e[0].f_rotating_hz,
            extensional_hz: e[2].f_rotating_hz,
        });
    }
    let data = ctx.data(
        "ring_rest",
        "modes",
        &rows,
        Some(tirevib::json_object! { "speed_rad_s": 0.0 }?),
    )?;
    Ok(table(
        "Natural frequencies at rest (forward and backward coincide)",
        &[
            "n",
            "inextensible [Hz], Eq (40)",
            "extensible, bending [Hz]",
            "extensible, extensional [Hz]",
        ],
        rows.iter()
            .map(|r| {
                vec![
                    r.n.to_string(),
                    fmt_num(r.inextensible_hz),
                    fmt_num(r.extensible_bending_hz),
                    fmt_num(r.extensional_hz),
                ]
            })
            .collect(),
        data,
    ))
}

fn critical_table(p: &RingParams, ctx: &mut Ctx) -> crate::Result<Block> {
    let (rows, warnings) = ring::critical_speeds_checked(p, &RingSettings::default().n(2..=8)?);
    ctx.warn(
        "ring_critical_speeds",
        "tirevib ring critical-speeds --n 2..8".into(),
        &warnings,
    );
    let data = ctx.data("ring_critical_speeds", "critical_speeds", &rows, None)?;
    Ok(table(
        "Critical speeds: standing wave in space (backward wave at zero fixed-frame frequency) and p̄ = 0",
        &[
            "n",
            "f at rest [Hz]",
            "standing wave [rad/s]",
            "standing wave a·Ω [km/h]",
            "p̄ = 0 [rad/s]",
        ],
        rows.iter()
            .map(|r| {
                vec![
                    r.n.to_string(),
                    fmt_num(r.f0_hz),
                    opt_num(r.standing_wave_rad_s),
                    opt_num(r.standing_wave_kmh),
                    opt_num(r.instability_rad_s),
                ]
            })
            .collect(),
        data,
    ))
}

/// A speed that may not exist (the ring with the spin tension has no critical speed).
fn opt_num(v: Option<f64>) -> String {
    v.map_or_else(|| "none".into(), fmt_num)
}

/// The inextensible modes at a representative speed (half the Campbell range, rounded).
#[allow(clippy::type_complexity)]
fn speed_table(
    p: &RingParams,
    omega_max: f64,
    ctx: &mut Ctx,
) -> crate::Result<(f64, (Vec<Vec<String>>, Vec<(String, String)>))> {
    let speed = (omega_max / 2.0 / 10.0).round().max(1.0) * 10.0;
    let settings = RingSettings::default()
        .n(TABLE_N)?
        .speeds_rad_s(&[speed])?
        .model(RingModel::Inextensible);
    let res = ring::modes(p, &settings)?;
    ctx.warn(
        "ring_modes_at_speed",
        format!(
            "tirevib ring modes --model inextensible --n {}..{} --speeds {speed}",
            TABLE_N.start(),
            TABLE_N.end()
        ),
        &res.warnings,
    );
    let data = ctx.data(
        "ring_modes_at_speed",
        "modes",
        &res.modes,
        Some(tirevib::json_object! { "unstable": res.unstable }?),
    )?;
    let rows = res
        .modes
        .iter()
        .map(|m| {
            vec![
                m.n.to_string(),
                m.direction.to_string(),
                fmt_num(m.f_rotating_hz),
                fmt_num(m.f_fixed_hz),
                m.direction_fixed.to_string(),
            ]
        })
        .collect();
    Ok((speed, (rows, data)))
}

fn campbell(p: &RingParams, speeds: &[f64], ctx: &mut Ctx) -> crate::Result<Vec<Block>> {
    let settings = RingSettings::default().n(CAMPBELL_N)?.speeds_rad_s(speeds)?;
    let c = ring::campbell(p, &settings)?;
    // No CLI command draws the Campbell diagram: `ring modes` at the warning's speed gives it.
    for w in &c.warnings {
        let speed = w.speed_rad_s.unwrap_or(0.0);
        let n =
            w.n.map_or(format!("{}..{}", CAMPBELL_N.start(), CAMPBELL_N.end()), |n| {
                n.to_string()
            });
        ctx.warn(
            "ring_campbell",
            format!("tirevib ring modes --n {n} --speeds {speed}"),
            std::slice::from_ref(w),
        );
    }
    let pts = c.points;
    // (n, forward, backward) curves in the rotating and the fixed frame; the points come two per
    // stable (n, speed), in the settings' order, and an unstable speed has none (a gap).
    let mut rot: Vec<Series> = Vec::new();
    let mut fix: Vec<Series> = Vec::new();
    let mut next = pts.iter().peekable();
    for (k, s) in CAMPBELL_N.enumerate() {
        let mut fwd = (Vec::new(), Vec::new());
        let mut bwd = (Vec::new(), Vec::new());
        for &om in speeds {
            match next.next_if(|q| q.n == s && q.speed_rad_s == om) {
                Some(plus) => {
                    let minus = next.next().expect("two points per stable speed");
                    // p₊ (backward on the tyre), then p₋ (forward).
                    bwd.0.push((om, plus.f_rotating_hz));
                    bwd.1.push((om, plus.f_fixed_hz));
                    fwd.0.push((om, minus.f_rotating_hz));
                    fwd.1.push((om, minus.f_fixed_hz));
                }
                None => {
                    for c in [&mut fwd.0, &mut fwd.1, &mut bwd.0, &mut bwd.1] {
                        c.push((f64::NAN, f64::NAN));
                    }
                }
            }
        }
        rot.push(Series::line(format!("n = {s} forward"), fwd.0, k));
        rot.push(Series::line(format!("n = {s} backward"), bwd.0, k).dashed(Dash::Dashed));
        fix.push(Series::line(format!("n = {s} forward"), fwd.1, k));
        fix.push(Series::line(format!("n = {s} backward"), bwd.1, k).dashed(Dash::Dashed));
    }
    let om_max = speeds.last().copied().unwrap_or(1.0);
    for (k, s) in CAMPBELL_N.enumerate() {
        rot.push(Series {
            label: (k == 0).then(|| format!("ω = nΩ, n = {}…{}", CAMPBELL_N.start(), CAMPBELL_N.end())),
            points: vec![(0.0, 0.0), (om_max, s as f64 * om_max / (2.0 * PI))],
            hue: Hue::Grey,
            dash: Dash::Dotted,
            markers: false,
        });
    }
    let data = ctx.data(
        "ring_campbell",
        "campbell",
        &pts,
        Some(tirevib::json_object! { "model": "inextensible" }?),
    )?;
    let rotating = LinePlot {
        title: "Campbell diagram, rotating frame (inextensible ring)".into(),
        x_label: "speed Ω [rad/s]".into(),
        y_label: "frequency on the tyre |p|/2π [Hz]".into(),
        series: rot,
        x_range: Some((0.0, om_max)),
        y_range: None,
        legend: Corner::LowerRight,
    };
    let fixed = LinePlot {
        title: "Campbell diagram, fixed frame (inextensible ring)".into(),
        x_label: "speed Ω [rad/s]".into(),
        y_label: "frequency in space |p − nΩ|/2π [Hz]".into(),
        series: fix,
        x_range: Some((0.0, om_max)),
        y_range: None,
        legend: Corner::UpperLeft,
    };
    Ok(vec![
        svg_figure(
            ctx,
            "ring_campbell_rotating",
            &plot::line_svg(&rotating, LINE)?,
            "Campbell diagram on the tyre: solid = forward, dashed = backward wave. Where the backward branch n \
             meets the engine-order line ω = nΩ of the same n the wave stands still in space (critical speed).",
            data.clone(),
        )?,
        svg_figure(
            ctx,
            "ring_campbell_fixed",
            &plot::line_svg(&fixed, LINE)?,
            "Campbell diagram in space (fixed observer): the backward wave's frequency falls to zero at the \
             standing-wave speed and the wave turns forward in space beyond it.",
            data,
        )?,
    ])
}

fn models_figure(p: &RingParams, ctx: &mut Ctx) -> crate::Result<Block> {
    let res = ring::modes(p, &RingSettings::default().n(1..=12)?.speeds_rad_s(&[0.0])?)?;
    ctx.warn(
        "ring_models_at_rest",
        "tirevib ring modes --n 1..12 --speeds 0".into(),
        &res.warnings,
    );
    let pick = |model: &str| -> Vec<(f64, f64)> {
        let mut v: Vec<(f64, f64)> = res
            .modes
            .iter()
            .filter(|m| m.model == model && m.branch == "bending" && m.p_rad_s >= 0.0)
            .map(|m| (m.n as f64, m.f_rotating_hz))
            .collect();
        v.dedup_by(|a, b| a.0 == b.0);
        v
    };
    let plot = LinePlot {
        title: "Ring natural frequencies at rest: inextensible vs extensible".into(),
        x_label: "wave number n".into(),
        y_label: "frequency [Hz]".into(),
        series: vec![
            Series::line("inextensible, Eq (40)", pick("inextensible"), 0).with_markers(),
            Series::line("extensible bending, Eqs (18)–(19)", pick("extensible"), 1)
                .dashed(Dash::Dashed)
                .with_markers(),
        ],
        x_range: None,
        y_range: None,
        legend: Corner::LowerRight,
    };
    let data = ctx.data("ring_models_at_rest", "modes", &res.modes, None)?;
    svg_figure(
        ctx,
        "ring_models_at_rest",
        &plot::line_svg(&plot, LINE)?,
        "Bending frequencies at rest of the inextensible closed form and the extensible quartic: the \
         inextensible approximation is close for n ≥ 2; n = 1 is the rigid translation on the foundation.",
        data,
    )
}

fn polar_figure(p: &RingParams, ctx: &mut Ctx) -> crate::Result<Block> {
    let points = 181;
    let amp = 0.12;
    let mut rows = Vec::new();
    let mut panels = Vec::new();
    for s in 2..=5u32 {
        let shape = ring::shape(p, &ShapeSettings::default().n(s).points(points)?)?;
        let f = inextensible::pbar(p, s, 0.0)? / (2.0 * PI);
        let samples: Vec<(f64, f64, f64)> = shape.iter().map(|q| (q.phi_deg.to_radians(), q.w, q.v)).collect();
        rows.extend(shape.iter().map(|q| PolarPoint {
            n: s,
            phi_deg: q.phi_deg,
            w: q.w,
            v: q.v,
        }));
        panels.push(PolarPanel::deformed_ring(
            format!("n = {s}, {} Hz", fmt_num(f)),
            &samples,
            amp,
            s as usize - 2,
        ));
    }
    let svg = plot::polar_svg(
        "Ring mode shapes at rest (Eq 39 at t = 0, radial and tangential)",
        &panels,
        (1000, 300),
    )?;
    let data = ctx.data(
        "ring_mode_shapes",
        "shapes",
        &rows,
        Some(tirevib::json_object! { "speed_rad_s": 0.0, "time_s": 0.0, "drawing_scale": amp }?),
    )?;
    svg_figure(
        ctx,
        "ring_mode_shapes",
        &svg,
        "Polar deformed-ring views of the inextensible modes n = 2…5 (unit peak radial displacement drawn at 12 % \
         of the radius; dotted: undeformed ring).",
        data,
    )
}

/// w(φ, t) of the standing wave Eq (39) for n = 2 at half the Campbell speed range: the nodes
/// drift at Ω' = Ω (s²−1)/(s²+1) (Eq 41).
fn precession_map(p: &RingParams, omega_max: f64, ctx: &mut Ctx) -> crate::Result<Block> {
    let s = 2u32;
    let omega = (omega_max / 2.0 / 10.0).round().max(1.0) * 10.0;
    let pbar = inextensible::pbar(p, s, omega)?;
    let node = inextensible::node_speed_ratio(s) * omega;
    // Long enough for the nodes to travel a quarter wavelength, at least four periods of p̄.
    let t_end = (0.5 * PI / s as f64 / node.max(1e-9))
        .max(4.0 * 2.0 * PI / pbar)
        .min(200.0 * 2.0 * PI / pbar);
    let (nx, ny) = (180usize, 160usize);
    let phis: Vec<f64> = (0..nx).map(|i| 360.0 * (i as f64 + 0.5) / nx as f64).collect();
    let ts: Vec<f64> = (0..ny).map(|j| t_end * (j as f64 + 0.5) / ny as f64).collect();
    let mut values = Vec::with_capacity(nx * ny);
    for &t in &ts {
        for &phi in &phis {
            values.push(inextensible::standing_wave(p, s, omega, 0.5, phi.to_radians(), t)?);
        }
    }
    // Node lines: sin(s(φ − Ω't)) = 0  =>  φ = kπ/s + Ω't.
    let overlays: Vec<Series> = (0..=2 * s)
        .map(|k| Series {
            label: (k == 0).then(|| "nodes φ = kπ/n + Ω′t, Eq (41)".to_string()),
            points: (0..=50)
                .map(|q| {
                    let t = t_end * q as f64 / 50.0;
                    ((k as f64 * PI / s as f64 + node * t).to_degrees(), t)
                })
                .collect(),
            hue: Hue::White,
            dash: Dash::Dashed,
            markers: false,
        })
        .collect();
    let map = ColourMap {
        title: format!("Standing wave n = {s} at Ω = {} rad/s, Eq (39)", fmt_num(omega)),
        x_label: "angle in space φ [deg]".into(),
        y_label: "time t [s]".into(),
        z_label: "radial displacement w (unit peak)".into(),
        x_range: (0.0, 360.0),
        y_range: (0.0, t_end),
        nx,
        ny,
        values,
        z_range: Some((-1.0, 1.0)),
        overlays,
    };
    let png = plot::colour_map_png(&map, (820, 520))?;
    let data = ctx.grid("ring_precession_map", ["phi_deg", "t_s", "w"], &phis, &ts, &map.values)?;
    png_figure(
        ctx,
        "ring_precession_map",
        &png,
        &format!(
            "Node precession: w(φ, t) of the n = {s} standing wave seen from the road. The nodes (dashed) turn at \
             Ω′ = {} rad/s = (n²−1)/(n²+1)·Ω, slower than the tyre (Eq 41).",
            fmt_num(node)
        ),
        data,
    )
}
