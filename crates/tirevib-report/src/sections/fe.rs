//! Beyond the papers: the ring with and without the spin tension, and the shell in the paper's
//! theory and in Sanders–Koiter's, against the CalculiX reference frequencies embedded in the
//! library (`tirevib::fe_reference`, cases `ring` and `shell`).

use super::{svg_figure, table};
use crate::html::{Block, Section};
use crate::plot::{self, Corner, Dash, LinePlot, Series};
use crate::{fmt_num, Ctx};
use tirevib::fe_reference::{self, RingComparison, ShellComparison};

/// Directory and anchor prefix of the part.
pub const DIR: &str = "fe";
/// Wave numbers of the ring comparison.
const RING_N: std::ops::RangeInclusive<u32> = 2..=8;
/// Upper frequency of the shell comparison (the bending modes the tests check).
const SHELL_FMAX_HZ: f64 = 700.0;
const LINE: (u32, u32) = (780, 500);

/// `value [Hz] (±x.xx %)` against `fe`.
fn with_error(value: f64, fe: f64) -> String {
    format!("{} ({:+.2} %)", fmt_num(value), 100.0 * (value / fe - 1.0))
}

/// The part's only section.
pub fn build(ctx: &mut Ctx) -> crate::Result<Section> {
    let ring_case = fe_reference::case("ring")?;
    let shell_case = fe_reference::case("shell")?;
    let mut blocks = vec![Block::Text(format!(
        "Two limits of the published models, measured against CalculiX 2.20 (fe/tirevib_fe.py; the \
         labelled frequency tables are fixtures of the test suite, both meshes shown). Ring ({}): \
         Tielking's Eq (40) keeps the centrifugal softening of the spin but not the hoop tension \
         ρha²Ω² it creates; `[ring] spin_tension = true` (--spin-tension) adds it. Shell ({}): the \
         paper's Love-type twist measure is not zero for rigid rotations, which stiffens the Love \
         modes of low n; `[shell] theory = \"sanders\"` (--theory sanders) uses Sanders–Koiter. The \
         paper forms stay the defaults. Errors are (model − FE)/FE against the finer mesh; \
         frequencies of the ring in the rotating frame.",
        ring_case.description.unwrap_or_default(),
        shell_case.description.unwrap_or_default()
    ))];
    let ring = fe_reference::ring_comparison("ring", &RING_N.collect::<Vec<_>>())?;
    blocks.push(ring_table(&ring, ctx)?);
    blocks.push(ring_figure(&ring, ctx)?);
    let shell = fe_reference::shell_comparison("shell", 0, SHELL_FMAX_HZ)?;
    blocks.push(shell_table(&shell, ctx)?);
    blocks.push(shell_figure(&shell, ctx)?);
    Ok(Section {
        id: format!("{DIR}-comparison"),
        title: "Beyond the papers: against finite elements".into(),
        blocks,
    })
}

fn ring_table(rows: &[RingComparison], ctx: &mut Ctx) -> crate::Result<Block> {
    let data = ctx.data("fe_ring", "modes", rows, None)?;
    Ok(table(
        "Ring against FE: bending modes n = 2..8 at 0, 50 and 100 rad/s [Hz] (error against the fine mesh)",
        &[
            "n",
            "Ω [rad/s]",
            "wave",
            "FE fine",
            "FE coarse",
            "paper, inextensible (Eq 40)",
            "paper, extensible (Eqs 18–19)",
            "spin tension, inextensible",
            "spin tension, extensible",
        ],
        rows.iter()
            .map(|r| {
                vec![
                    r.n.to_string(),
                    fmt_num(r.speed_rad_s),
                    r.direction.clone(),
                    fmt_num(r.fe_hz),
                    fmt_num(r.fe_coarse_hz),
                    with_error(r.paper_inextensible_hz, r.fe_hz),
                    with_error(r.paper_extensible_hz, r.fe_hz),
                    with_error(r.tension_inextensible_hz, r.fe_hz),
                    with_error(r.tension_extensible_hz, r.fe_hz),
                ]
            })
            .collect(),
        data,
    ))
}

fn ring_figure(rows: &[RingComparison], ctx: &mut Ctx) -> crate::Result<Block> {
    let top = rows.iter().map(|r| r.speed_rad_s).fold(0.0, f64::max);
    let curve = |dir: &str, column: usize| -> Vec<(f64, f64)> {
        rows.iter()
            .filter(|r| r.speed_rad_s == top && r.direction == dir)
            .map(|r| (r.n as f64, 100.0 * r.errors()[column]))
            .collect()
    };
    let mut series = Vec::new();
    for (column, label, colour) in [
        (0, "paper, inextensible", 0),
        (1, "paper, extensible", 1),
        (2, "spin tension, inextensible", 2),
        (3, "spin tension, extensible", 3),
    ] {
        series.push(Series::line(format!("{label}, forward"), curve("forward", column), colour).with_markers());
        series.push(
            Series::line(format!("{label}, backward"), curve("backward", column), colour)
                .dashed(Dash::Dashed)
                .with_markers(),
        );
    }
    series.push(Series::reference(vec![
        (*RING_N.start() as f64, 0.0),
        (*RING_N.end() as f64, 0.0),
    ]));
    let plot = LinePlot {
        title: format!("Ring at Ω = {} rad/s: model error against FE", fmt_num(top)),
        x_label: "wave number n".into(),
        y_label: "(model − FE)/FE [%]".into(),
        series,
        x_range: None,
        y_range: None,
        legend: Corner::LowerRight,
    };
    let data = ctx.data("fe_ring_errors", "modes", rows, None)?;
    svg_figure(
        ctx,
        "fe_ring_errors",
        &plot::line_svg(&plot, LINE)?,
        &format!(
            "The ring's bending modes at {} rad/s against CalculiX (C3D20R, centrifugal pre-stress and \
             Coriolis): without the spin tension both ring models (whose curves nearly coincide) are far \
             below FE; with it they are within 1 % at every n (solid: forward waves, dashed: backward).",
            fmt_num(top)
        ),
        data,
    )
}

fn family(axial_nodes: u32) -> String {
    match axial_nodes {
        0 => "Rayleigh (0 axial nodes)".into(),
        1 => "Love (1 axial node)".into(),
        k => format!("{k} axial nodes"),
    }
}

fn shell_table(rows: &[ShellComparison], ctx: &mut Ctx) -> crate::Result<Block> {
    let data = ctx.data("fe_shell", "modes", rows, None)?;
    Ok(table(
        &format!(
            "Example shell at rest against FE: every bending mode up to {} Hz [Hz] (error against the fine mesh)",
            fmt_num(SHELL_FMAX_HZ)
        ),
        &[
            "n",
            "parity",
            "axial nodes (m)",
            "FE fine",
            "FE coarse",
            "paper theory",
            "Sanders–Koiter",
        ],
        rows.iter()
            .map(|r| {
                vec![
                    r.n.to_string(),
                    r.parity.clone(),
                    format!("{} ({})", r.axial_nodes, r.m),
                    fmt_num(r.fe_hz),
                    fmt_num(r.fe_coarse_hz),
                    with_error(r.paper_hz, r.fe_hz),
                    with_error(r.sanders_hz, r.fe_hz),
                ]
            })
            .collect(),
        data,
    ))
}

fn shell_figure(rows: &[ShellComparison], ctx: &mut Ctx) -> crate::Result<Block> {
    let mut families: Vec<u32> = rows.iter().map(|r| r.axial_nodes).filter(|&k| k <= 2).collect();
    families.sort_unstable();
    families.dedup();
    let mut series = Vec::new();
    for (colour, &k) in families.iter().enumerate() {
        let mut pts: Vec<&ShellComparison> = rows.iter().filter(|r| r.axial_nodes == k).collect();
        pts.sort_by_key(|r| r.n);
        let curve = |column: usize| pts.iter().map(|r| (r.n as f64, 100.0 * r.errors()[column])).collect();
        series.push(Series::line(format!("paper, {}", family(k)), curve(0), colour).with_markers());
        series.push(
            Series::line(format!("Sanders, {}", family(k)), curve(1), colour)
                .dashed(Dash::Dashed)
                .with_markers(),
        );
    }
    let n_max = rows.iter().map(|r| r.n).max().unwrap_or(1) as f64;
    series.push(Series::reference(vec![(1.0, 0.0), (n_max, 0.0)]));
    let plot = LinePlot {
        title: "Example shell at rest: model error against FE".into(),
        x_label: "wave number n".into(),
        y_label: "(model − FE)/FE [%]".into(),
        series,
        x_range: None,
        y_range: None,
        legend: Corner::UpperRight,
    };
    let data = ctx.data("fe_shell_errors", "modes", rows, None)?;
    svg_figure(
        ctx,
        "fe_shell_errors",
        &plot::line_svg(&plot, LINE)?,
        "The example shell's bending modes at rest against CalculiX (S8R): the paper's theory is 8 % too \
         stiff at the n = 2 Love mode and 2 % at n = 3; Sanders–Koiter is within 1.2 % everywhere \
         (solid: paper, dashed: Sanders; the ≈ 1 % left at high n is transverse shear, absent from \
         both thin-shell theories). The table above lists every family.",
        data,
    )
}
