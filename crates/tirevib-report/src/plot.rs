//! Figures drawn with plotters: line plots (Campbell diagrams are line plots with
//! forward/backward styles and engine-order lines), Bode plots, colour maps with a colour bar
//! (PNG) and polar deformed-ring views.
//!
//! Line figures are SVG; dense colour maps are PNG (a 37 000-cell SVG is ~3 MB). Text is laid
//! out with DejaVu Sans, which ships with the crate (`assets/fonts/`) and is registered with
//! plotters as `sans-serif`, so the PNGs render identically on a machine without system fonts.

use super::Error;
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
    /// Corner of the legend box.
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
    fn position(self) -> SeriesLabelPosition {
        match self {
            Corner::UpperRight => SeriesLabelPosition::UpperRight,
            Corner::LowerRight => SeriesLabelPosition::LowerRight,
            Corner::UpperLeft => SeriesLabelPosition::UpperLeft,
            Corner::LowerLeft => SeriesLabelPosition::LowerLeft,
        }
    }
}

/// Bode plot: magnitude (dB) and phase (deg) of several complex curves against frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct Bode {
    pub title: String,
    /// Magnitude axis label, e.g. "|Y| [dB re 1 m/(N s)]".
    pub magnitude_label: String,
    /// (label, frequencies \[Hz\], complex values).
    pub curves: Vec<(String, Vec<f64>, Vec<tirevib::numerics::C64>)>,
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
        Hue::Grey => RGBColor(150, 150, 150),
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
    for s in series {
        let c = colour(s.hue);
        let style = match s.dash {
            Dash::Dotted => c.stroke_width(1),
            _ => c.stroke_width(2),
        };
        let mut first = true;
        for run in runs(&s.points) {
            let anno = match s.dash {
                Dash::Solid => chart
                    .draw_series(LineSeries::new(run.clone(), style))
                    .map_err(|x| e(x.to_string()))?,
                Dash::Dashed => chart
                    .draw_series(DashedLineSeries::new(run.clone(), 7, 5, style))
                    .map_err(|x| e(x.to_string()))?,
                Dash::Dotted => chart
                    .draw_series(DashedLineSeries::new(run.clone(), 2, 3, style))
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
                // Isolated points (marker-only series) get larger markers.
                let r = if run.len() == 1 { 4 } else { 2 };
                chart
                    .draw_series(run.iter().map(|&p| Circle::new(p, r, c.filled())))
                    .map_err(|x| e(x.to_string()))?;
            }
        }
    }
    Ok(())
}

/// Legend sample of a line: three segments, contiguous for solid lines, separated otherwise.
fn legend_segments(dash: Dash) -> [(i32, i32); 3] {
    match dash {
        Dash::Solid => [(0, 8), (8, 16), (16, 24)],
        _ => [(0, 6), (10, 16), (20, 24)],
    }
}

fn has_labels(series: &[Series]) -> bool {
    series.iter().any(|s| s.label.is_some() && !runs(&s.points).is_empty())
}

/// Draw a line plot into a drawing area.
fn line_on<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, p: &LinePlot) -> Result<(), Error> {
    let e = err(&p.title);
    let xr = p
        .x_range
        .unwrap_or_else(|| data_range(p.series.iter().flat_map(|s| s.points.iter().map(|q| q.0))));
    let yr = p
        .y_range
        .unwrap_or_else(|| data_range(p.series.iter().flat_map(|s| s.points.iter().map(|q| q.1))));
    let mut chart = ChartBuilder::on(area)
        .caption(&p.title, (FONT, 18))
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(|x| e(x.to_string()))?;
    chart
        .configure_mesh()
        .x_desc(&p.x_label)
        .y_desc(&p.y_label)
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 14))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()
        .map_err(|x| e(x.to_string()))?;
    draw_clipped(&mut chart, &p.series, (xr, yr), p.legend.position(), &p.title)
}

/// Draw `series` clipped to the ranges (plotters draws outside the plotting area otherwise
/// when x/y ranges are given), with a legend at `legend` when any series has a label.
fn draw_clipped<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    series: &[Series],
    (xr, yr): ((f64, f64), (f64, f64)),
    legend: SeriesLabelPosition,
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
    if has_labels(&clipped) {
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

/// Points outside the ranges become breaks (NaN), so no line leaves the plotting area.
fn clip(points: &[(f64, f64)], xr: (f64, f64), yr: (f64, f64)) -> Vec<(f64, f64)> {
    points
        .iter()
        .map(|&(x, y)| {
            if (xr.0..=xr.1).contains(&x) && (yr.0..=yr.1).contains(&y) {
                (x, y)
            } else {
                (f64::NAN, f64::NAN)
            }
        })
        .collect()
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
    svg_of(size, &p.title, |root| line_on(root, p))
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
            line_on(area, p)?;
        }
        Ok(())
    })
}

/// A Bode plot (magnitude in dB above, phase in degrees below) as SVG.
pub fn bode_svg(b: &Bode, size: (u32, u32)) -> Result<String, Error> {
    let mag = LinePlot {
        title: b.title.clone(),
        x_label: "frequency [Hz]".into(),
        y_label: b.magnitude_label.clone(),
        series: b
            .curves
            .iter()
            .enumerate()
            .map(|(i, (l, f, y))| {
                Series::line(
                    l.clone(),
                    f.iter().zip(y).map(|(&f, y)| (f, 20.0 * y.norm().log10())).collect(),
                    i,
                )
            })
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
                ..Series::line(
                    "",
                    f.iter().zip(y).map(|(&f, y)| (f, y.arg().to_degrees())).collect(),
                    i,
                )
            })
            .collect(),
        x_range: None,
        y_range: Some((-185.0, 185.0)),
        legend: Corner::UpperRight,
    };
    svg_of(size, &b.title, |root| {
        let (top, bottom) = root.split_vertically(size.1 * 62 / 100);
        line_on(&top, &mag)?;
        line_on(&bottom, &phase)
    })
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
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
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
        chart
            .configure_mesh()
            .disable_mesh()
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
            SeriesLabelPosition::UpperLeft,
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

/// Encode an RGB8 buffer as PNG.
fn encode_png(rgb: &[u8], w: u32, h: u32) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Best);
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
        use tirevib::numerics::C64;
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
