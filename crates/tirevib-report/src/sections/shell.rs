//! The shell section: natural frequencies at rest, the tracked Campbell diagram, and mode
//! shapes (unrolled W(x, φ) colour maps and polar views of the edge ring).

use super::{png_figure, svg_figure, table};
use crate::html::{Block, Section};
use crate::plot::{self, ColourMap, Corner, Dash, Hue, LinePlot, PolarPanel, Series};
use crate::{fmt_num, Built, Ctx, InputRow};
use serde::Serialize;
use std::f64::consts::TAU;
use tirevib::shell::{self, Direction, Kind, ModeShape, ShellMode, ShellParams};
use tirevib::tyre::Tyre;

const LINE: (u32, u32) = (780, 500);
const F_MAX_HZ: f64 = 600.0;
const NS: std::ops::RangeInclusive<u32> = 0..=6;

fn inputs(p: &ShellParams) -> Vec<InputRow> {
    let row = InputRow::new;
    vec![
        row("shell.radius", "a", p.radius, "m", "Eqs (1)–(11), (15)"),
        row(
            "shell.thickness",
            "h",
            p.thickness,
            "m",
            "Eqs (1)–(11): membrane and bending stiffness",
        ),
        row(
            "shell.length",
            "L",
            p.length,
            "m",
            "free edges at x = ±L/2, Eqs (26)–(29)",
        ),
        row(
            "shell.poisson_ratio",
            "μ",
            p.poisson_ratio,
            "",
            "Eqs (1)–(11), (26)–(29)",
        ),
        row(
            "shell.density",
            "ρ",
            p.density,
            "kg/m³",
            "Eqs (1)–(11); N_φ,i = ρha²Ω² + a p0",
        ),
        row("shell.youngs_modulus", "E", p.youngs_modulus, "Pa", "Eqs (1)–(11)"),
        row(
            "shell.foundation_radial",
            "k_z",
            p.foundation_radial,
            "N/m³",
            "elastic foundation, Eqs (1)–(11)",
        ),
        row(
            "shell.foundation_tangential",
            "k_φ",
            p.foundation_tangential,
            "N/m³",
            "elastic foundation, Eqs (1)–(11)",
        ),
        row(
            "shell.pressure",
            "p0",
            p.pressure,
            "Pa",
            "hoop tension N_φ,i = ρha²Ω² + a p0",
        ),
        row(
            "shell.axial_tension",
            "N_x,i",
            p.axial_tension,
            "N/m",
            "axial pre-tension, Eqs (1)–(11), edge conditions",
        ),
    ]
}

/// One sample of a polar edge view.
#[derive(Debug, Clone, Serialize)]
struct EdgePoint {
    n: u32,
    m: i32,
    phi_deg: f64,
    w: f64,
    v: f64,
}

/// Build the shell section, or `None` when the tyre has no `[shell]`.
pub fn build(tyre: &Tyre, ctx: &mut Ctx) -> crate::Result<Option<Built>> {
    let Some(p) = &tyre.shell else {
        return Ok(None);
    };
    let ns: Vec<u32> = NS.collect();
    let (modes, warnings) = shell::spectrum_checked(p, &ns, 0.0, F_MAX_HZ)?;
    ctx.warn(
        "shell_modes",
        format!(
            "tirevib shell modes --speeds 0 --n {}..{} --fmax {F_MAX_HZ}",
            NS.start(),
            NS.end()
        ),
        &warnings,
    );
    let data = ctx.data(
        "shell_modes",
        "modes",
        &modes,
        Some(tirevib::json_object! { "speed_rad_s": 0.0 }?),
    )?;
    let mut blocks = vec![
        Block::Text(
            "Rotating cylindrical shell with free edges on an elastic foundation, solved exactly: the 3×3 system of \
             Eq (15), its eight roots and the free-edge conditions (26)–(29), split into symmetric and \
             antisymmetric problems; m = −1 is the lowest symmetric (Rayleigh) mode, m = 0 the lowest \
             antisymmetric (Love) mode."
                .into(),
        ),
        table(
            &format!("Natural frequencies at rest below {F_MAX_HZ} Hz"),
            &["n", "m", "parity", "kind", "f [Hz]", "root type", "bending share"],
            modes
                .iter()
                .map(|m| {
                    vec![
                        m.n.to_string(),
                        m.m.to_string(),
                        json_name(&m.parity),
                        json_name(&m.kind),
                        fmt_num(m.f_hz),
                        m.root_type.to_string(),
                        fmt_num(m.bending_share),
                    ]
                })
                .collect(),
            data,
        ),
    ];
    blocks.push(campbell_figure(p, ctx)?);
    blocks.extend(shape_figures(p, &modes, ctx)?);
    Ok(Some(Built {
        section: Section {
            id: format!("{}-shell", ctx.dir()),
            title: "Rotating free-edge shell".into(),
            blocks,
        },
        inputs: inputs(p),
    }))
}

/// The serde name of a unit enum ("symmetric", "in-plane", …).
fn json_name<T: Serialize>(v: &T) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|j| j.as_str().map(String::from))
        .unwrap_or_default()
}

fn campbell_figure(p: &ShellParams, ctx: &mut Ctx) -> crate::Result<Block> {
    let speeds: Vec<f64> = (0..=20).map(|k| 10.0 * k as f64).collect();
    let ns: Vec<u32> = (1..=5).collect();
    let settings = shell::ShellSettings::default()
        .n(ns.iter().copied())?
        .speeds_rad_s(&speeds)?
        .fmax_hz(F_MAX_HZ)?;
    let (pts, warnings) = shell::campbell_checked(p, &settings)?;
    ctx.warn(
        "shell_campbell",
        format!("tirevib shell campbell --speed-range 0:200:21 --n 1..5 --fmax {F_MAX_HZ}"),
        &warnings,
    );
    let om = speeds.last().copied().unwrap_or(1.0);
    // One panel per axial family (the branch's m at rest), so that each shows at most five
    // colours (n = 1…5), each with its forward (solid) and backward (dashed) branch.
    let mut families: Vec<i32> = pts.iter().map(|q| q.branch_m).collect();
    families.sort_unstable();
    families.dedup();
    let mut panels = Vec::new();
    for &fam in &families {
        let mut branches: Vec<usize> = pts.iter().filter(|q| q.branch_m == fam).map(|q| q.branch).collect();
        branches.sort_unstable();
        branches.dedup();
        let mut labelled: Vec<(u32, Direction)> = Vec::new();
        let mut series = Vec::new();
        for b in branches {
            let bp: Vec<&shell::CampbellPoint> = pts.iter().filter(|q| q.branch == b).collect();
            let (n, dir) = (bp[0].n, bp.last().map(|q| q.direction).unwrap_or(Direction::Standing));
            let label = (!labelled.contains(&(n, dir))).then(|| {
                labelled.push((n, dir));
                format!("n = {n} {}", json_name(&dir))
            });
            series.push(Series {
                label,
                points: bp.iter().map(|q| (q.speed_rad_s, q.f_hz)).collect(),
                hue: Hue::Palette(n as usize - 1),
                dash: if dir == Direction::Backward {
                    Dash::Dashed
                } else {
                    Dash::Solid
                },
                markers: false,
            });
        }
        // Engine-order lines only where they reach the family's frequencies (they start at 0 Hz):
        // a legend entry without a visible line would mislead.
        let f_min = pts
            .iter()
            .filter(|q| q.branch_m == fam)
            .map(|q| q.f_hz)
            .fold(f64::INFINITY, f64::min);
        let orders: Vec<u32> = ns.iter().copied().filter(|&n| n as f64 * om / TAU >= f_min).collect();
        let label = match orders.as_slice() {
            [a] => format!("ω = nΩ, n = {a}"),
            [a, .., b] => format!("ω = nΩ, n = {a}…{b}"),
            [] => String::new(),
        };
        for (k, &n) in orders.iter().enumerate() {
            series.push(Series {
                label: (k == 0).then(|| label.clone()),
                points: vec![(0.0, 0.0), (om, n as f64 * om / TAU)],
                hue: Hue::Grey,
                dash: Dash::Dotted,
                markers: false,
            });
        }
        panels.push(LinePlot {
            title: format!("axial family m = {fam}"),
            x_label: "speed Ω [rad/s]".into(),
            y_label: "frequency |ω|/2π [Hz]".into(),
            series,
            x_range: Some((0.0, om)),
            y_range: None,
            legend: Corner::UpperRight,
        });
    }
    let cols = if panels.len() > 1 { 2 } else { 1 };
    let rows = panels.len().div_ceil(cols).max(1);
    let size = (if cols == 2 { 1240 } else { LINE.0 }, 380 * rows as u32);
    let data = ctx.data("shell_campbell", "campbell", &pts, None)?;
    svg_figure(
        ctx,
        "shell_campbell",
        &plot::panels_svg(&panels, rows, cols, size, "shell Campbell diagram")?,
        &format!(
            "Campbell diagram of the shell (rotating frame): natural frequencies versus speed for n = 1…5 below \
             {F_MAX_HZ} Hz, one panel per axial family m (the branch's m at rest), each branch tracked through \
             crossings and veering by mode-shape correlation (MAC); solid = forward, dashed = backward; dotted: \
             the engine-order lines ω = nΩ in the panels whose frequencies they reach."
        ),
        data,
    )
}

fn shape_figures(p: &ShellParams, modes: &[ShellMode], ctx: &mut Ctx) -> crate::Result<Vec<Block>> {
    // The lowest bending mode of n = 2, 3, 4.
    let picks: Vec<&ShellMode> = (2..=4u32)
        .filter_map(|n| modes.iter().find(|m| m.n == n && m.kind == Kind::Bending))
        .collect();
    let mut blocks = Vec::new();
    let mut panels = Vec::new();
    let mut edge_rows = Vec::new();
    for (k, m) in picks.iter().enumerate() {
        let shape = ModeShape::new(p, m.n, m.parity, 0.0, m.omega_rad_s)?;
        let (nx, nphi) = (41usize, 145usize);
        let field = shape.field(nx, nphi, 0.0, 0.0);
        let peak = field
            .iter()
            .map(|q| q.w.abs())
            .fold(0.0f64, f64::max)
            .max(f64::MIN_POSITIVE);
        let xs: Vec<f64> = field.iter().step_by(nphi).map(|q| q.x_m).collect();
        let phis: Vec<f64> = field[..nphi].iter().map(|q| q.phi_rad.to_degrees()).collect();
        let values: Vec<f64> = field.iter().map(|q| q.w / peak).collect();
        let dphi = 360.0 / (nphi - 1) as f64;
        let dx = if xs.len() > 1 { xs[1] - xs[0] } else { p.length };
        let map = ColourMap {
            title: format!("W(x, φ) of n = {}, m = {}, {} Hz (unrolled)", m.n, m.m, fmt_num(m.f_hz)),
            x_label: "angle φ [deg]".into(),
            y_label: "axial position x [m]".into(),
            z_label: "radial displacement w (unit peak)".into(),
            x_range: (-0.5 * dphi, 360.0 + 0.5 * dphi),
            y_range: (xs[0] - 0.5 * dx, xs[xs.len() - 1] + 0.5 * dx),
            nx: nphi,
            ny: xs.len(),
            values: values.clone(),
            z_range: Some((-1.0, 1.0)),
            overlays: Vec::new(),
        };
        let name = format!("shell_shape_n{}_m{}", m.n, m.m);
        let data = ctx.grid(&name, ["phi_deg", "x_m", "w"], &phis, &xs, &values)?;
        blocks.push(png_figure(
            ctx,
            &name,
            &plot::colour_map_png(&map, (620, 360))?,
            &format!(
                "Unrolled mode shape: radial displacement W(x) cos(nφ) of the lowest bending mode n = {}, m = {} \
                 ({} Hz) over the whole surface.",
                m.n,
                m.m,
                fmt_num(m.f_hz)
            ),
            data,
        )?);
        // Polar view of the edge ring x = L/2.
        let edge = shape.at(0.5 * p.length);
        let amp = 0.12 / edge.w.abs().max(edge.v.abs()).max(f64::MIN_POSITIVE);
        let samples: Vec<(f64, f64, f64)> = (0..=180)
            .map(|j| {
                let phi = TAU * j as f64 / 180.0;
                let (s, c) = (m.n as f64 * phi).sin_cos();
                let (w, v) = (edge.w * c, edge.v * s);
                edge_rows.push(EdgePoint {
                    n: m.n,
                    m: m.m,
                    phi_deg: phi.to_degrees(),
                    w,
                    v,
                });
                (phi, w, v)
            })
            .collect();
        panels.push(PolarPanel::deformed_ring(
            format!("n = {}, m = {}, {} Hz", m.n, m.m, fmt_num(m.f_hz)),
            &samples,
            amp,
            k,
        ));
    }
    if !panels.is_empty() {
        let svg = plot::polar_svg("Shell edge ring x = L/2 (radial and tangential)", &panels, (900, 320))?;
        let data = ctx.data("shell_edge_shapes", "shapes", &edge_rows, None)?;
        blocks.push(svg_figure(
            ctx,
            "shell_edge_shapes",
            &svg,
            "Polar deformed views of the free edge x = L/2 for the same modes (peak displacement drawn at 12 % of the \
             radius; dotted: undeformed).",
            data,
        )?);
    }
    Ok(blocks)
}
