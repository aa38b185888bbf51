//! Figures drawn with plotters: line plots (Campbell diagrams are line plots with
//! forward/backward styles and engine-order lines), Bode plots, colour maps with a colour bar
//! (PNG) and polar deformed-ring views.
//!
//! Line figures are SVG; dense colour maps are PNG (a 37 000-cell SVG is ~3 MB). Text is laid
//! out with DejaVu Sans, which ships with the crate (`assets/fonts/`) and is registered with
//! plotters as `sans-serif`, so the PNGs render identically on a machine without system fonts.

use super::Error;
use crate::bitmap_text::GoodText;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::colors::colormaps::ViridisRGB;
use plotters::style::FontStyle;
use std::f64::consts::TAU;
use std::sync::Once;

/// The embedded DejaVu Sans font.
pub static FONT_BYTES: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");
const FONT: &str = "sans-serif";

static REGISTER: Once = Once::new();

/// Register the embedded font with plotters (idempotent).
pub fn register_font() {
    REGISTER.call_once(|| {
        // The bytes are the crate's own font file: parsing cannot fail unless the asset is corrupt,
        // which the plot tests would catch immediately (text drawing would error).
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, FONT_BYTES);
    });
}

/// Line style of a series.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    Solid,
    Dashed,
    /// Thin dotted reference line (engine orders, flat-plate branch, …).
    Dotted,
}

/// Colour of a series: an index into the qualitative palette, or grey for reference lines.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Hue {
    Palette(usize),
    Grey,
    White,
}

/// One curve of a line plot. `points` may contain breaks: consecutive runs are separated by
/// NaN points (used where a branch stops existing, e.g. beyond a critical speed).
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub label: Option<String>,
    pub points: Vec<(f64, f64)>,
    pub hue: Hue,
    pub dash: Dash,
    /// Draw a small circle at every point as well.
    pub markers: bool,
}

impl Series {
    /// A solid, labelled line.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>, colour: usize) -> Self {
        Series {
            label: Some(label.into()),
            points,
            hue: Hue::Palette(colour),
            dash: Dash::Solid,
            markers: false,
        }
    }

    /// The same with another dash style.
    pub fn dashed(mut self, dash: Dash) -> Self {
        self.dash = dash;
        self
    }

    /// The same with markers.
    pub fn with_markers(mut self) -> Self {
        self.markers = true;
        self
    }

    /// An unlabelled thin grey dotted reference line (a zero line, an asymptote).
    pub fn reference(points: Vec<(f64, f64)>) -> Self {
        Series {
            label: None,
            points,
            hue: Hue::Grey,
            dash: Dash::Dotted,
            markers: false,
        }
    }
}

/// A line plot on linear axes.
#[derive(Debug, Clone, PartialEq)]
pub struct LinePlot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Axis ranges; `None` = from the data (with a small margin).
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
    /// Where the legend goes: it is drawn in a column right of the plotting area (never over
    /// the data), next to the upper or the lower corner.
    pub legend: Corner,
}

/// A corner of the plotting area.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Corner {
    #[default]
    UpperRight,
    LowerRight,
    UpperLeft,
    LowerLeft,
}

impl Corner {
    /// The legend column right of the plot is aligned with the plot's bottom for the lower
    /// corners, with its top otherwise.
    fn is_lower(self) -> bool {
        matches!(self, Corner::LowerRight | Corner::LowerLeft)
    }
}

/// Bode plot: magnitude (dB) and phase (deg) of several complex curves against frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct Bode {
    pub title: String,
    /// Magnitude axis label, e.g. "|Y| [dB re 1 m/(N s)]".
    pub magnitude_label: String,
    /// (label, frequencies \[Hz\], complex values).
    pub curves: Vec<(String, Vec<f64>, Vec<tirevib::C64>)>,
}

/// A colour map of `values` (row-major, `ny` rows of `nx` cells) over the rectangle
/// `x_range × y_range`, with a colour bar and optional overlay lines.
#[derive(Debug, Clone, PartialEq)]
pub struct ColourMap {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub z_label: String,
    pub x_range: (f64, f64),
    pub y_range: (f64, f64),
    pub nx: usize,
    pub ny: usize,
    pub values: Vec<f64>,
    /// Colour limits; `None` = data minimum and maximum.
    pub z_range: Option<(f64, f64)>,
    pub overlays: Vec<Series>,
}

/// One panel of a polar view: curves given as (φ \[rad\], r) pairs.
#[derive(Debug, Clone, PartialEq)]
pub struct PolarPanel {
    pub title: String,
    pub curves: Vec<Series>,
}

impl PolarPanel {
    /// A deformed ring drawn over the dotted undeformed unit circle: each sample (φ \[rad\], w, v)
    /// puts the material point at (1 + a w) e_r + a v e_φ, drawn with palette colour `hue`.
    pub fn deformed_ring(title: String, samples: &[(f64, f64, f64)], a: f64, hue: usize) -> Self {
        let deformed = samples
            .iter()
            .map(|&(phi, w, v)| {
                let x = (1.0 + a * w) * phi.cos() - a * v * phi.sin();
                let y = (1.0 + a * w) * phi.sin() + a * v * phi.cos();
                (y.atan2(x), x.hypot(y))
            })
            .collect();
        let circle = (0..=120).map(|k| (TAU * k as f64 / 120.0, 1.0)).collect();
        PolarPanel {
            title,
            curves: vec![
                Series {
                    label: None,
                    points: circle,
                    hue: Hue::Grey,
                    dash: Dash::Dotted,
                    markers: false,
                },
                Series {
                    label: None,
                    ..Series::line("", deformed, hue)
                },
            ],
        }
    }
}

/// Qualitative palette (Tableau 10).
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

fn colour(h: Hue) -> RGBColor {
    match h {
        Hue::Palette(i) => PALETTE[i % PALETTE.len()],
        Hue::Grey => RGBColor(95, 95, 95),
        Hue::White => RGBColor(255, 255, 255),
    }
}

fn err(figure: &str) -> impl Fn(String) -> Error + '_ {
    move |message| Error::Plot {
        figure: figure.to_string(),
        message,
    }
}

/// Finite runs of a point list (NaN or infinite points split a series).
fn runs(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for &(x, y) in points {
        if x.is_finite() && y.is_finite() {
            out.last_mut().expect("non-empty").push((x, y));
        } else if !out.last().expect("non-empty").is_empty() {
            out.push(Vec::new());
        }
    }
    out.retain(|r| !r.is_empty());
    out
}

/// Data range of the finite points with 3 % margins; a degenerate range is widened.
fn data_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo <= 1e-12 * (hi.abs() + lo.abs()).max(1e-300) {
        let d = if lo == 0.0 { 1.0 } else { 0.05 * lo.abs() };
        return (lo - d, hi + d);
    }
    let m = 0.03 * (hi - lo);
    (lo - m, hi + m)
}

type Chart<'a, DB> =
    ChartContext<'a, DB, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>;

/// Draw series on a chart; labelled series get a legend entry.
fn draw_series<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    series: &[Series],
    name: &str,
) -> Result<(), Error> {
    let e = err(name);
    // Single-point marker series (special points) last, so nothing hides them.
    let lone = |s: &Series| s.markers && runs(&s.points).iter().map(Vec::len).sum::<usize>() == 1;
    let ordered = series
        .iter()
        .filter(|s| !lone(s))
        .chain(series.iter().filter(|s| lone(s)));
    for s in ordered {
        let c = colour(s.hue);
        let style = c.stroke_width(2);
        let mut first = true;
        let all = runs(&s.points);
        let single = all.len() == 1 && all[0].len() == 1;
        for run in all {
            let anno = match s.dash {
                Dash::Solid => chart
                    .draw_series(LineSeries::new(run.clone(), style))
                    .map_err(|x| e(x.to_string()))?,
                Dash::Dashed => chart
                    .draw_series(DashedLineSeries::new(run.clone(), 7, 5, style))
                    .map_err(|x| e(x.to_string()))?,
                Dash::Dotted => chart
                    .draw_series(DashedLineSeries::new(run.clone(), 2, 4, style))
                    .map_err(|x| e(x.to_string()))?,
            };
            if first {
                if let Some(label) = &s.label {
                    let seg = legend_segments(s.dash);
                    let st = c.stroke_width(2);
                    anno.label(label.clone()).legend(move |(x, y)| {
                        EmptyElement::at((x, y))
                            + PathElement::new(vec![(seg[0].0, 0), (seg[0].1, 0)], st)
                            + PathElement::new(vec![(seg[1].0, 0), (seg[1].1, 0)], st)
                            + PathElement::new(vec![(seg[2].0, 0), (seg[2].1, 0)], st)
                    });
                }
                first = false;
            }
            if s.markers {
                if single {
                    // A series of one point (a special point) stands out on top of the others.
                    chart
                        .draw_series(run.iter().map(|&p| Circle::new(p, 7, BLACK.filled())))
                        .map_err(|x| e(x.to_string()))?;
                    chart
                        .draw_series(run.iter().map(|&p| Circle::new(p, 5, c.filled())))
                        .map_err(|x| e(x.to_string()))?;
                } else {
                    // Isolated points (marker-only series) get larger markers.
                    let r = if run.len() == 1 { 3 } else { 2 };
                    chart
                        .draw_series(run.iter().map(|&p| Circle::new(p, r, c.filled())))
                        .map_err(|x| e(x.to_string()))?;
                }
            }
        }
    }
    Ok(())
}

/// Legend sample of a line: three segments, contiguous for solid lines, dashes for dashed
/// lines, dots for dotted ones.
fn legend_segments(dash: Dash) -> [(i32, i32); 3] {
    match dash {
        Dash::Solid => [(0, 8), (8, 16), (16, 24)],
        Dash::Dashed => [(0, 6), (10, 16), (20, 24)],
        Dash::Dotted => [(2, 4), (11, 13), (20, 22)],
    }
}

fn has_labels(series: &[Series]) -> bool {
    series.iter().any(|s| s.label.is_some() && !runs(&s.points).is_empty())
}

/// The series that set the axis ranges: the data, not the dotted reference lines (engine
/// orders, …), which are clipped to the data's ranges instead; all series if every one is a
/// reference line.
fn ranging(series: &[Series]) -> Vec<&Series> {
    let data: Vec<&Series> = series.iter().filter(|s| s.dash != Dash::Dotted).collect();
    if data.is_empty() {
        series.iter().collect()
    } else {
        data
    }
}

/// Whether every finite value is an integer and there are at least two of them: such an axis
/// (circumferential order n, engine order) gets integer ticks only.
fn integer_valued(values: impl Iterator<Item = f64>) -> bool {
    let mut distinct = (f64::NAN, false);
    for v in values.filter(|v| v.is_finite()) {
        if (v - v.round()).abs() > 1e-9 {
            return false;
        }
        if distinct.0.is_nan() {
            distinct.0 = v;
        } else if v != distinct.0 {
            distinct.1 = true;
        }
    }
    distinct.1
}

/// A tick label: as few digits as the value needs ("2", "0.5", "-40", "1.5e-5"), never "2.0".
pub fn tick_label(v: f64) -> String {
    let a = v.abs();
    if a < 1e-12 {
        return "0".into();
    }
    if !(1e-3..1e6).contains(&a) {
        let t = format!("{v:.3e}");
        let (m, e) = t.split_once('e').unwrap_or((&t, "0"));
        let m = if m.contains('.') {
            m.trim_end_matches('0').trim_end_matches('.')
        } else {
            m
        };
        return format!("{m}e{e}");
    }
    let digits = (6 - a.log10().floor() as i32 - 1).clamp(0, 9) as usize;
    let t = format!("{v:.digits$}");
    let t = if t.contains('.') {
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        t
    };
    if t == "-0" {
        "0".into()
    } else {
        t
    }
}

/// Ticks of an integer axis: integers only (plotters picks 1-2-5 steps of at most `n` labels).
fn integer_tick(v: f64) -> String {
    if (v - v.round()).abs() < 1e-6 {
        tick_label(v.round())
    } else {
        String::new()
    }
}

/// Width in pixels of the legend column a line plot needs on its right (0 without labels).
fn legend_width<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, series: &[Series]) -> u32 {
    let font = TextStyle::from((FONT, LEGEND_FONT).into_font());
    let widest = series
        .iter()
        .filter(|s| s.label.is_some() && !runs(&s.points).is_empty())
        .filter_map(|s| area.estimate_text_size(s.label.as_deref().unwrap_or(""), &font).ok())
        .map(|(w, _)| w)
        .max();
    match widest {
        Some(w) => (w + 48).min(area.dim_in_pixel().0 * 2 / 5),
        None => 0,
    }
}

const LEGEND_FONT: u32 = 12;

/// The legend, outside the plotting area: one row per labelled series (line sample in its
/// colour and dash, a marker if it has markers, the label), top-aligned with the plot.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    series: &[Series],
    lower: bool,
    name: &str,
) -> Result<(), Error> {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let e = err(name);
    let labelled: Vec<&Series> = series
        .iter()
        .filter(|s| s.label.is_some() && !runs(&s.points).is_empty())
        .collect();
    let (_, h) = area.dim_in_pixel();
    let row = (LEGEND_FONT as i32 + 6).min(((h as i32 - 60) / labelled.len().max(1) as i32).max(10));
    let style = TextStyle::from((FONT, LEGEND_FONT).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
    let top = if lower {
        (h as i32 - 56 - row * labelled.len() as i32).max(16)
    } else {
        16
    };
    for (k, s) in labelled.iter().enumerate() {
        let y = top + row * k as i32;
        let c = colour(s.hue);
        for (a, b) in legend_segments(s.dash) {
            area.draw(&PathElement::new(vec![(6 + a, y), (6 + b, y)], c.stroke_width(2)))
                .map_err(|x| e(x.to_string()))?;
        }
        if s.markers {
            area.draw(&Circle::new((18, y), 3, c.filled()))
                .map_err(|x| e(x.to_string()))?;
        }
        area.draw(&Text::new(s.label.clone().unwrap_or_default(), (36, y), style.clone()))
            .map_err(|x| e(x.to_string()))?;
    }
    Ok(())
}

/// Draw a line plot into a drawing area, its legend in a column `legend_w` pixels wide on the
/// right (none when 0): legends never cover data.
fn line_on<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, p: &LinePlot, legend_w: u32) -> Result<(), Error> {
    let e = err(&p.title);
    let data = ranging(&p.series);
    let xr = p
        .x_range
        .unwrap_or_else(|| data_range(data.iter().flat_map(|s| s.points.iter().map(|q| q.0))));
    let yr = p
        .y_range
        .unwrap_or_else(|| data_range(data.iter().flat_map(|s| s.points.iter().map(|q| q.1))));
    let int_x = integer_valued(data.iter().flat_map(|s| s.points.iter().map(|q| q.0)));
    let int_y = integer_valued(data.iter().flat_map(|s| s.points.iter().map(|q| q.1)));
    // The title is centred over the whole figure width (legend column included), so a long
    // title is not cut at the left edge when the legend column narrows the plot.
    let area = &area.titled(&p.title, (FONT, 18)).map_err(|x| e(x.to_string()))?;
    let (w, _) = area.dim_in_pixel();
    let (plot_area, legend_area) = if legend_w > 0 {
        let (a, b) = area.split_horizontally(w.saturating_sub(legend_w));
        (a, Some(b))
    } else {
        (area.clone(), None)
    };
    let mut chart = ChartBuilder::on(&plot_area)
        .margin(12)
        .margin_top(8)
        .margin_right(if legend_w > 0 { 8 } else { 24 })
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(|x| e(x.to_string()))?;
    let span = |r: (f64, f64)| ((r.1 - r.0).abs().floor() as usize + 1).clamp(2, 10);
    let fx = |v: &f64| if int_x { integer_tick(*v) } else { tick_label(*v) };
    let fy = |v: &f64| if int_y { integer_tick(*v) } else { tick_label(*v) };
    chart
        .configure_mesh()
        .x_labels(if int_x { span(xr) } else { 10 })
        .y_labels(if int_y { span(yr) } else { 10 })
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .x_desc(&p.x_label)
        .y_desc(&p.y_label)
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 14))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()
        .map_err(|x| e(x.to_string()))?;
    draw_clipped(&mut chart, &p.series, (xr, yr), None, &p.title)?;
    if let Some(l) = legend_area {
        draw_legend(&l, &p.series, p.legend.is_lower(), &p.title)?;
    }
    Ok(())
}

/// Draw `series` clipped to the ranges (plotters draws outside the plotting area otherwise
/// when x/y ranges are given), with a legend inside at `legend` (if given) when any series has
/// a label.
fn draw_clipped<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    series: &[Series],
    (xr, yr): ((f64, f64), (f64, f64)),
    legend: Option<SeriesLabelPosition>,
    name: &str,
) -> Result<(), Error> {
    let clipped: Vec<Series> = series
        .iter()
        .map(|s| Series {
            points: clip(&s.points, xr, yr),
            ..s.clone()
        })
        .collect();
    draw_series(chart, &clipped, name)?;
    if let (true, Some(legend)) = (has_labels(&clipped), legend) {
        chart
            .configure_series_labels()
            .label_font((FONT, 12))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(180, 180, 180))
            .position(legend)
            .draw()
            .map_err(|x| err(name)(x.to_string()))?;
    }
    Ok(())
}

/// The parts of a polyline inside the ranges: every segment is cut at the border (so a
/// reference line from (0, 0) to far above the plot still shows where it crosses it), with
/// breaks (NaN) where the line leaves; isolated points outside are dropped.
fn clip(points: &[(f64, f64)], xr: (f64, f64), yr: (f64, f64)) -> Vec<(f64, f64)> {
    let inside = |(x, y): (f64, f64)| (xr.0..=xr.1).contains(&x) && (yr.0..=yr.1).contains(&y);
    let brk = (f64::NAN, f64::NAN);
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(points.len());
    let push = |out: &mut Vec<(f64, f64)>, p: (f64, f64)| {
        if out.last() != Some(&p) {
            out.push(p);
        }
    };
    for (k, &p) in points.iter().enumerate() {
        let finite = p.0.is_finite() && p.1.is_finite();
        let prev = k
            .checked_sub(1)
            .map(|j| points[j])
            .filter(|q| q.0.is_finite() && q.1.is_finite());
        match (prev, finite) {
            (Some(q), true) => {
                // Liang–Barsky: the parameter interval of the segment q→p inside the box.
                let (dx, dy) = (p.0 - q.0, p.1 - q.1);
                let (mut t0, mut t1) = (0.0f64, 1.0f64);
                let mut visible = true;
                for (pk, qk) in [(-dx, q.0 - xr.0), (dx, xr.1 - q.0), (-dy, q.1 - yr.0), (dy, yr.1 - q.1)] {
                    if pk == 0.0 {
                        if qk < 0.0 {
                            visible = false;
                        }
                    } else {
                        let t = qk / pk;
                        if pk < 0.0 {
                            t0 = t0.max(t);
                        } else {
                            t1 = t1.min(t);
                        }
                    }
                }
                if visible && t0 <= t1 {
                    let a = (q.0 + t0 * dx, q.1 + t0 * dy);
                    let b = (q.0 + t1 * dx, q.1 + t1 * dy);
                    if t0 > 0.0 && out.last().is_some_and(|l| l.0.is_finite()) {
                        out.push(brk);
                    }
                    push(&mut out, a);
                    push(&mut out, b);
                    if t1 < 1.0 {
                        out.push(brk);
                    }
                } else if out.last().is_some_and(|l| l.0.is_finite()) {
                    out.push(brk);
                }
            }
            (None, true) => {
                if out.last().is_some_and(|l| l.0.is_finite()) {
                    out.push(brk);
                }
                if inside(p) {
                    out.push(p);
                }
            }
            (_, false) => out.push(brk),
        }
    }
    out
}

fn svg_of(
    size: (u32, u32),
    name: &str,
    draw: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> Result<(), Error>,
) -> Result<String, Error> {
    register_font();
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
        root.fill(&WHITE).map_err(|x| err(name)(x.to_string()))?;
        draw(&root)?;
        root.present().map_err(|x| err(name)(x.to_string()))?;
    }
    Ok(embed_font(&out))
}

/// Family name under which the embedded font is declared inside every SVG.
const SVG_FONT_FAMILY: &str = "TirevibSans";

/// Make an SVG render with the crate's own font on any machine: declare DejaVu Sans, cut down
/// to the glyphs of this SVG's text ([`crate::font`]), as an `@font-face` with a `data:` URI
/// (an SVG shown as an image may not load other files) and point every text element at it,
/// with the generic sans-serif only as a fallback.
fn embed_font(svg: &str) -> String {
    use base64::Engine;
    // Entities svg_texts does not decode stand for these characters.
    let used = svg_texts(svg).concat() + "\"'";
    let face = match crate::font::subset_woff(FONT_BYTES, &used) {
        Some(woff) => format!(
            "<defs><style>@font-face{{font-family:'{SVG_FONT_FAMILY}';src:url(data:font/woff;base64,{}) format('woff');}}</style></defs>",
            base64::engine::general_purpose::STANDARD.encode(woff)
        ),
        // Not reached with the crate's own font (tested); the whole font is the safe fallback.
        None => format!(
            "<defs><style>@font-face{{font-family:'{SVG_FONT_FAMILY}';src:url(data:font/ttf;base64,{}) format('truetype');}}</style></defs>",
            base64::engine::general_purpose::STANDARD.encode(FONT_BYTES)
        ),
    };
    let text = svg.replace(
        "font-family=\"sans-serif\"",
        &format!("font-family=\"{SVG_FONT_FAMILY}, sans-serif\""),
    );
    match text
        .find("<svg")
        .and_then(|start| text[start..].find('>').map(|end| start + end + 1))
    {
        Some(at) => format!("{}{}{}", &text[..at], face, &text[at..]),
        None => text,
    }
}

/// A line plot as SVG.
pub fn line_svg(p: &LinePlot, size: (u32, u32)) -> Result<String, Error> {
    svg_of(size, &p.title, |root| line_on(root, p, legend_width(root, &p.series)))
}

/// Several line plots side by side (or stacked) in one SVG.
pub fn panels_svg(
    panels: &[LinePlot],
    rows: usize,
    cols: usize,
    size: (u32, u32),
    name: &str,
) -> Result<String, Error> {
    svg_of(size, name, |root| {
        for (area, p) in root.split_evenly((rows, cols)).iter().zip(panels) {
            line_on(area, p, legend_width(area, &p.series))?;
        }
        Ok(())
    })
}

/// A Bode plot (magnitude in dB above, phase in degrees below) as SVG.
pub fn bode_svg(b: &Bode, size: (u32, u32)) -> Result<String, Error> {
    let db: Vec<Vec<(f64, f64)>> = b
        .curves
        .iter()
        .map(|(_, f, y)| f.iter().zip(y).map(|(&f, y)| (f, 20.0 * y.norm().log10())).collect())
        .collect();
    // A curve that coincides with an earlier one (same frequencies, within 0.5 dB everywhere)
    // is drawn dashed over it, so both stay visible.
    let coincides = |i: usize| {
        (0..i).any(|j| {
            db[i].len() == db[j].len()
                && db[i]
                    .iter()
                    .zip(&db[j])
                    .all(|(a, b)| a.0 == b.0 && (a.1 - b.1).abs() <= 0.5 || !(a.1.is_finite() && b.1.is_finite()))
        })
    };
    let dashes: Vec<Dash> = (0..db.len())
        .map(|i| if coincides(i) { Dash::Dashed } else { Dash::Solid })
        .collect();
    let mag = LinePlot {
        title: b.title.clone(),
        x_label: "frequency [Hz]".into(),
        y_label: b.magnitude_label.clone(),
        series: b
            .curves
            .iter()
            .enumerate()
            .map(|(i, (l, _, _))| Series::line(l.clone(), db[i].clone(), i).dashed(dashes[i]))
            .collect(),
        x_range: None,
        y_range: None,
        legend: Corner::UpperRight,
    };
    let phase = LinePlot {
        title: "phase".into(),
        x_label: "frequency [Hz]".into(),
        y_label: "phase [deg]".into(),
        series: b
            .curves
            .iter()
            .enumerate()
            .map(|(i, (_, f, y))| Series {
                label: None,
                ..Series::line("", wrapped_phase(f, y), i).dashed(dashes[i])
            })
            .collect(),
        x_range: None,
        y_range: Some((-185.0, 185.0)),
        legend: Corner::UpperRight,
    };
    svg_of(size, &b.title, |root| {
        let (top, bottom) = root.split_vertically(size.1 * 62 / 100);
        // Both panels keep the same legend column, so their frequency axes line up.
        let lw = legend_width(&top, &mag.series);
        line_on(&top, &mag, lw)?;
        line_on(&bottom, &phase, lw)
    })
}

/// Phase in degrees within ±180°, with a break (NaN point) where it wraps, so no vertical
/// stroke joins +180° to −180°.
fn wrapped_phase(f: &[f64], y: &[tirevib::C64]) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(f.len() + 8);
    let mut last: Option<f64> = None;
    for (&f, y) in f.iter().zip(y) {
        let ph = y.arg().to_degrees();
        if let Some(l) = last {
            if (ph - l).abs() > 180.0 {
                out.push((f64::NAN, f64::NAN));
            }
        }
        out.push((f, ph));
        last = Some(ph);
    }
    out
}

/// Polar deformed-ring views, one panel per entry, as SVG. Each panel has equal axes.
pub fn polar_svg(title: &str, panels: &[PolarPanel], size: (u32, u32)) -> Result<String, Error> {
    let rmax = panels
        .iter()
        .flat_map(|p| p.curves.iter().flat_map(|c| c.points.iter().map(|q| q.1.abs())))
        .filter(|r| r.is_finite())
        .fold(1.0f64, f64::max)
        * 1.08;
    svg_of(size, title, |root| {
        let e = err(title);
        let root = root.titled(title, (FONT, 18)).map_err(|x| e(x.to_string()))?;
        for (area, p) in root.split_evenly((1, panels.len().max(1))).iter().zip(panels) {
            let mut chart = ChartBuilder::on(area)
                .caption(&p.title, (FONT, 14))
                .margin(8)
                .build_cartesian_2d(-rmax..rmax, -rmax..rmax)
                .map_err(|x| e(x.to_string()))?;
            let xy: Vec<Series> = p
                .curves
                .iter()
                .map(|c| Series {
                    points: c
                        .points
                        .iter()
                        .map(|&(phi, r)| (r * phi.cos(), r * phi.sin()))
                        .collect(),
                    ..c.clone()
                })
                .collect();
            draw_series(&mut chart, &xy, title)?;
            if has_labels(&xy) {
                chart
                    .configure_series_labels()
                    .label_font((FONT, 11))
                    .background_style(WHITE.mix(0.85))
                    .position(SeriesLabelPosition::LowerRight)
                    .draw()
                    .map_err(|x| e(x.to_string()))?;
            }
        }
        Ok(())
    })
}

/// A colour map with a colour bar as PNG bytes.
pub fn colour_map_png(m: &ColourMap, size: (u32, u32)) -> Result<Vec<u8>, Error> {
    register_font();
    let e = err(&m.title);
    if m.nx == 0 || m.ny == 0 || m.values.len() != m.nx * m.ny {
        return Err(e(format!(
            "colour map needs nx*ny = {}*{} values, got {}",
            m.nx,
            m.ny,
            m.values.len()
        )));
    }
    let (zlo, zhi) = m.z_range.unwrap_or_else(|| {
        let r = data_range(m.values.iter().copied());
        // data_range adds margins; colours use the exact extremes.
        let lo = m
            .values
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(f64::INFINITY, f64::min);
        let hi = m
            .values
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(f64::NEG_INFINITY, f64::max);
        if lo.is_finite() && hi > lo {
            (lo, hi)
        } else {
            r
        }
    });
    let (w, h) = size;
    let mut buf = vec![255u8; (w * h * 3) as usize];
    {
        let root = GoodText::new(BitMapBackend::with_buffer(&mut buf, (w, h))).into_drawing_area();
        root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
        let (main, bar) = root.split_horizontally(w.saturating_sub(110));
        let (x0, x1) = m.x_range;
        let (y0, y1) = m.y_range;
        let mut chart = ChartBuilder::on(&main)
            .caption(&m.title, (FONT, 18))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(64)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|x| e(x.to_string()))?;
        let dx = (x1 - x0) / m.nx as f64;
        let dy = (y1 - y0) / m.ny as f64;
        chart
            .draw_series((0..m.ny).flat_map(|j| {
                (0..m.nx).map(move |i| {
                    let v = m.values[j * m.nx + i];
                    let c = if v.is_finite() {
                        ViridisRGB::get_color_normalized(v.clamp(zlo, zhi), zlo, zhi)
                    } else {
                        RGBColor(255, 255, 255)
                    };
                    let xa = x0 + i as f64 * dx;
                    let ya = y0 + j as f64 * dy;
                    Rectangle::new([(xa, ya), (xa + dx, ya + dy)], c.filled())
                })
            }))
            .map_err(|x| e(x.to_string()))?;
        // Rows centred on integers one apart (circumferential orders): integer ticks only.
        let int_y =
            m.ny > 1 && ((y1 - y0) / m.ny as f64 - 1.0).abs() < 1e-9 && (y0 + 0.5 - (y0 + 0.5).round()).abs() < 1e-9;
        let span = ((y1 - y0).abs().floor() as usize).clamp(2, 10);
        let fy = |v: &f64| if int_y { integer_tick(*v) } else { tick_label(*v) };
        chart
            .configure_mesh()
            .disable_mesh()
            .y_labels(if int_y { span } else { 10 })
            .x_label_formatter(&|v| tick_label(*v))
            .y_label_formatter(&fy)
            .x_desc(&m.x_label)
            .y_desc(&m.y_label)
            .label_style((FONT, 13))
            .axis_desc_style((FONT, 14))
            .draw()
            .map_err(|x| e(x.to_string()))?;
        let ranges = ((x0.min(x1), x0.max(x1)), (y0.min(y1), y0.max(y1)));
        draw_clipped(
            &mut chart,
            &m.overlays,
            ranges,
            Some(SeriesLabelPosition::UpperLeft),
            &m.title,
        )?;
        // Colour bar.
        let mut cb = ChartBuilder::on(&bar)
            .margin_top(40)
            .margin_bottom(56)
            .margin_right(8)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..1.0, zlo..zhi)
            .map_err(|x| e(x.to_string()))?;
        let steps = 200;
        let dz = (zhi - zlo) / steps as f64;
        cb.draw_series((0..steps).map(|k| {
            let z = zlo + k as f64 * dz;
            Rectangle::new(
                [(0.0, z), (1.0, z + dz)],
                ViridisRGB::get_color_normalized(z + 0.5 * dz, zlo, zhi).filled(),
            )
        }))
        .map_err(|x| e(x.to_string()))?;
        cb.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_label_formatter(&|v| tick_label(*v))
            .y_desc(&m.z_label)
            .label_style((FONT, 12))
            .axis_desc_style((FONT, 13))
            .draw()
            .map_err(|x| e(x.to_string()))?;
        root.present().map_err(|x| e(x.to_string()))?;
    }
    encode_png(&buf, w, h).map_err(e)
}

/// The text contents of an SVG's `<text>` elements, trimmed (for checking figures).
pub fn svg_texts(svg: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(i) = rest.find("<text") {
        rest = &rest[i..];
        let (Some(a), Some(b)) = (rest.find('>'), rest.find("</text>")) else {
            break;
        };
        if a < b {
            out.push(
                rest[a + 1..b]
                    .trim()
                    .replace("&lt;", "<")
                    .replace("&gt;", ">")
                    .replace("&amp;", "&"),
            );
        }
        rest = &rest[b + 7..];
    }
    out
}

/// Encode an RGB8 buffer as PNG: adaptive filters and the fast deflate (`fdeflate`). The best
/// deflate level made the five PNGs of the default report 187 KB instead of 290 KB, but cost a
/// quarter of the whole report's instructions; the pixels are the same.
fn encode_png(rgb: &[u8], w: u32, h: u32) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Fast);
        enc.set_filter(png::FilterType::Paeth);
        enc.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
        let mut writer = enc.write_header().map_err(|x| x.to_string())?;
        writer.write_image_data(rgb).map_err(|x| x.to_string())?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sine(k: f64) -> Vec<(f64, f64)> {
        (0..50).map(|i| (i as f64, (k * i as f64 * 0.1).sin())).collect()
    }

    #[test]
    fn svg_text_uses_the_embedded_font() {
        let p = LinePlot {
            title: "t".into(),
            x_label: "x [s]".into(),
            y_label: "y [m]".into(),
            series: vec![Series::line("a", vec![(0.0, 0.0), (1.0, 1.0)], 0)],
            x_range: None,
            y_range: None,
            legend: Corner::UpperLeft,
        };
        let svg = line_svg(&p, (300, 200)).unwrap();
        assert!(svg.contains("@font-face{font-family:'TirevibSans';src:url(data:font/woff;base64,"));
        assert!(svg.len() < 100_000, "subset font: {} bytes", svg.len());
        assert!(!svg.contains("font-family=\"sans-serif\""));
        assert!(svg.contains("font-family=\"TirevibSans, sans-serif\""));
        assert!(svg.find("<defs>").unwrap() < svg.find("<text").unwrap());
    }

    #[test]
    fn line_svg_has_labels_and_one_legend_entry_per_series() {
        let p = LinePlot {
            title: "test plot".into(),
            x_label: "speed [rad/s]".into(),
            y_label: "frequency [Hz]".into(),
            series: vec![
                Series::line("alpha", sine(1.0), 0),
                Series::line("beta", sine(2.0), 1).dashed(Dash::Dashed),
                Series::line("gamma", sine(3.0), 2).dashed(Dash::Dotted).with_markers(),
            ],
            x_range: None,
            y_range: None,
            legend: Corner::LowerLeft,
        };
        let svg = line_svg(&p, (640, 400)).unwrap();
        let texts = svg_texts(&svg);
        for t in ["test plot", "speed [rad/s]", "frequency [Hz]", "alpha", "beta", "gamma"] {
            assert_eq!(texts.iter().filter(|x| *x == t).count(), 1, "{t} in {texts:?}");
        }
        assert!(svg.matches("<polyline").count() >= 3);
        assert!(svg.matches("<circle").count() >= 50);
    }

    #[test]
    fn tick_labels_are_short_and_integer_axes_get_integer_ticks() {
        assert_eq!(tick_label(2.0), "2");
        assert_eq!(tick_label(200.0), "200");
        assert_eq!(tick_label(-40.0), "-40");
        assert_eq!(tick_label(0.5), "0.5");
        assert_eq!(tick_label(0.30000000000000004), "0.3");
        assert_eq!(tick_label(-1e-17), "0");
        assert_eq!(tick_label(1.5e-5), "1.5e-5");
        assert_eq!(integer_tick(0.5), "");
        assert_eq!(integer_tick(3.0000000001), "3");
        assert!(integer_valued([1.0, 2.0, f64::NAN, 8.0].into_iter()));
        assert!(!integer_valued([1.0, 1.5].into_iter()) && !integer_valued([3.0, 3.0].into_iter()));
        // A plot over n = 1…8: every numeric tick label is an integer, none ends in ".0".
        let p = LinePlot {
            title: "t".into(),
            x_label: "circumferential order n".into(),
            y_label: "f [Hz]".into(),
            series: vec![Series::line(
                "f",
                (1..=8).map(|n| (n as f64, 10.0 * n as f64 + 0.25)).collect(),
                0,
            )],
            x_range: None,
            y_range: None,
            legend: Corner::UpperLeft,
        };
        let texts = svg_texts(&line_svg(&p, (640, 400)).unwrap());
        let numbers: Vec<&String> = texts.iter().filter(|t| t.parse::<f64>().is_ok()).collect();
        assert!(numbers.len() >= 8, "{texts:?}");
        assert!(numbers.iter().all(|t| !t.ends_with(".0")), "{numbers:?}");
        for n in 1..=8 {
            assert!(texts.contains(&n.to_string()), "tick {n} in {texts:?}");
        }
    }

    #[test]
    fn clipping_cuts_segments_at_the_border() {
        // A reference line from the origin through a window that excludes both ends.
        let c = clip(&[(0.0, 0.0), (10.0, 10.0)], (0.0, 10.0), (4.0, 6.0));
        let r = runs(&c);
        assert_eq!(r.len(), 1);
        assert!(
            (r[0][0].0 - 4.0).abs() < 1e-12 && (r[0][0].1 - 4.0).abs() < 1e-12,
            "{c:?}"
        );
        assert!(
            (r[0][1].0 - 6.0).abs() < 1e-12 && (r[0][1].1 - 6.0).abs() < 1e-12,
            "{c:?}"
        );
        // Leaving and re-entering gives two runs; points outside alone are dropped.
        let c = clip(&[(0.0, 0.0), (1.0, 5.0), (2.0, 0.0)], (0.0, 2.0), (0.0, 1.0));
        assert_eq!(runs(&c).len(), 2, "{c:?}");
        assert!(runs(&clip(&[(5.0, 5.0)], (0.0, 1.0), (0.0, 1.0))).is_empty());
    }

    #[test]
    fn legends_sit_right_of_the_plotting_area() {
        let p = LinePlot {
            title: "t".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            series: vec![Series::line("a long legend label", sine(1.0), 0)],
            x_range: None,
            y_range: None,
            legend: Corner::UpperRight,
        };
        let svg = line_svg(&p, (640, 400)).unwrap();
        // The label's x position is right of every point of the data polyline.
        let at = svg.find("a long legend label").unwrap();
        let tag = &svg[svg[..at].rfind("<text").unwrap()..at];
        let x: f64 = tag
            .split("x=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        let line = svg.split("<polyline").nth(1).unwrap();
        let pts = line.split("points=\"").nth(1).unwrap().split('"').next().unwrap();
        let max_x = pts
            .split_whitespace()
            .filter_map(|p| p.split(',').next()?.parse::<f64>().ok())
            .fold(0.0f64, f64::max);
        assert!(x > max_x, "legend at x = {x}, data up to {max_x}");
    }

    #[test]
    fn breaks_split_a_series_into_runs() {
        let pts = vec![
            (0.0, 1.0),
            (1.0, 2.0),
            (f64::NAN, f64::NAN),
            (3.0, 1.0),
            (4.0, f64::INFINITY),
        ];
        assert_eq!(runs(&pts), vec![vec![(0.0, 1.0), (1.0, 2.0)], vec![(3.0, 1.0)]]);
        assert_eq!(data_range([2.0, 2.0].into_iter()), (1.9, 2.1));
    }

    #[test]
    fn colour_map_is_a_png_of_the_requested_size() {
        let (nx, ny) = (60, 40);
        let values: Vec<f64> = (0..nx * ny).map(|k| (k % nx) as f64 + (k / nx) as f64).collect();
        let m = ColourMap {
            title: "map".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            z_label: "z".into(),
            x_range: (0.0, 1.0),
            y_range: (0.0, 2.0),
            nx,
            ny,
            values,
            z_range: None,
            overlays: vec![Series::line("overlay", vec![(0.0, 0.0), (1.0, 2.0)], 3)],
        };
        let png = colour_map_png(&m, (500, 300)).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let dec = png::Decoder::new(std::io::Cursor::new(png));
        let r = dec.read_info().unwrap();
        assert_eq!((r.info().width, r.info().height), (500, 300));
        let bad = ColourMap { nx: 7, ..m };
        assert!(colour_map_png(&bad, (500, 300)).is_err());
    }

    #[test]
    fn bode_and_polar_render() {
        use tirevib::C64;
        let f: Vec<f64> = (1..100).map(f64::from).collect();
        let y: Vec<C64> = f
            .iter()
            .map(|&f| C64::new(0.0, f) / C64::new(2500.0 - f * f, 5.0 * f))
            .collect();
        let b = Bode {
            title: "mobility".into(),
            magnitude_label: "|Y| [dB]".into(),
            curves: vec![("point".into(), f.clone(), y.clone()), ("transfer".into(), f, y)],
        };
        let svg = bode_svg(&b, (640, 520)).unwrap();
        let texts = svg_texts(&svg);
        for t in ["phase [deg]", "|Y| [dB]", "point", "transfer", "mobility"] {
            assert!(texts.iter().any(|x| x == t), "{t} in {texts:?}");
        }
        let ring: Vec<(f64, f64)> = (0..=72)
            .map(|k| {
                let a = k as f64 * 5f64.to_radians();
                (a, 1.0 + 0.1 * (2.0 * a).cos())
            })
            .collect();
        let svg = polar_svg(
            "ring",
            &[PolarPanel {
                title: "n = 2".into(),
                curves: vec![Series::line("deformed", ring, 0)],
            }],
            (300, 300),
        )
        .unwrap();
        assert!(svg.contains("n = 2") && svg.contains("<polyline"));
    }
}
