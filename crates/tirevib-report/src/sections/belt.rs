//! The belt + sidewall section: every closed form of the paper (with its equation), the
//! flat-plate bending branch Eq (75), and the closed-form n = 0 circumferential mobility
//! (Eq 77 with the sidewall condition 68) as Bode plot and UFF58 file.

use super::png_figure;
use super::{svg_figure, table};
use crate::html::{Block, Section};
use crate::plot::{self, Bode, ColourMap, Corner, Dash, Hue, LinePlot, Series};
use crate::{fmt_num, Built, Ctx, FrfCurve, InputRow};
use serde::Serialize;
use std::f64::consts::TAU;
use tirevib::belt::closed_form::{self, bending_branch_frequency, AzimuthalResponse, ReportOptions, SidewallAngles};
use tirevib::belt::sweep::{self, Probe};
use tirevib::belt::{BeltModel, Component};
use tirevib::belt::{BeltParams, SidewallParams};
use tirevib::output::uff::Ordinate;
use tirevib::tyre::Tyre;
use tirevib::C64;

const LINE: (u32, u32) = (780, 500);

fn inputs(b: &BeltParams, s: &SidewallParams) -> Vec<InputRow> {
    let row = InputRow::new;
    let mut v = vec![
        row(
            "belt.width",
            "b",
            b.width,
            "m",
            "edges l = ±b/2; Eqs (60)–(70); Eq (86)",
        ),
        row(
            "belt.radius",
            "R",
            b.radius,
            "m",
            "Eqs (18)–(24); Eq (75); t_i = p_iR + MΩ²R²",
        ),
        row(
            "belt.mass_per_area",
            "M",
            b.mass_per_area,
            "kg/m²",
            "Eqs (18)–(24); Eqs (75), (86), (93)",
        ),
        row(
            "belt.pressure",
            "p_i",
            b.pressure,
            "Pa",
            "t_i, t_s = p_iR_s, s_i = p_iR_s sin φ_b (Eq 73); Eqs (47), (48)",
        ),
        row(
            "belt.a11",
            "a11",
            b.a11,
            "N/m",
            "membrane stiffness, Eqs (18)–(24), (93)",
        ),
        row(
            "belt.a22",
            "a22",
            b.a22,
            "N/m",
            "membrane stiffness, Eqs (18)–(24), (93)",
        ),
        row(
            "belt.a12",
            "a12",
            b.a12,
            "N/m",
            "membrane stiffness, Eqs (18)–(24), (93)",
        ),
        row(
            "belt.g12",
            "g12",
            b.g12,
            "N/m",
            "shear stiffness, Eqs (18)–(24), (77), (85)",
        ),
        row("belt.b11", "b11", b.b11, "N m", "bending stiffness, Eqs (18)–(24)"),
        row(
            "belt.b22",
            "b22",
            b.b22,
            "N m",
            "bending stiffness, Eqs (18)–(24), (75)",
        ),
        row("belt.b12", "b12", b.b12, "N m", "bending stiffness, Eqs (18)–(24)"),
        row(
            "belt.h12",
            "h12",
            b.h12,
            "N m",
            "twisting stiffness, Eqs (18)–(24), (77)",
        ),
        row(
            "belt.eta_a",
            "η_a",
            b.eta_a,
            "",
            "loss factor of a11, a22, a12, g12 (Eq 74)",
        ),
        row(
            "belt.eta_b",
            "η_b",
            b.eta_b,
            "",
            "loss factor of b11, b22, b12, h12, t_i, s_i (Eq 74)",
        ),
    ];
    if let Some(t) = b.circumferential_tension {
        v.push(row(
            "belt.circumferential_tension",
            "t_i",
            t,
            "N/m",
            "Eqs (18)–(24), (75)",
        ));
    }
    v.extend([
        row(
            "sidewall.radius",
            "R_s",
            s.radius,
            "m",
            "Eq (72) geometry; Eq (73) tensions; Eqs (39)–(53)",
        ),
        row("sidewall.height", "H_s", s.height, "m", "Eq (72)"),
        row("sidewall.rim_offset", "d_r", s.rim_offset, "m", "Eq (72)"),
        row(
            "sidewall.mass_per_length",
            "M_s l_s",
            s.mass_per_length,
            "kg/m",
            "sidewall mass per area (Sec 4.1.2); Eq (93)",
        ),
        row(
            "sidewall.mass_scale",
            "",
            s.mass_scale,
            "",
            "factor on the sidewall mass (Sec 4.2.5)",
        ),
        row(
            "sidewall.extensional_stiffness",
            "a_s",
            s.extensional_stiffness,
            "N/m",
            "Eqs (39)–(42), (47)",
        ),
        row("sidewall.eta_as", "η_as", s.eta_as, "", "loss factor of a_s (Eq 74)"),
        row("sidewall.eta_bs", "η_bs", s.eta_bs, "", "loss factor of t_s (Eq 74)"),
        row(
            "sidewall.k_theta",
            "k_θ",
            s.k_theta,
            "N/m²",
            "Eq (68) rim condition; Eqs (85), (86)",
        ),
        row(
            "sidewall.eta_theta",
            "η_θ",
            s.eta_theta,
            "",
            "loss factor of k_θ (Eq 74)",
        ),
    ]);
    v
}

/// One point of the flat-plate bending branch.
#[derive(Debug, Clone, Serialize)]
struct BranchPoint {
    n: u32,
    f_hz: f64,
}

/// Build the belt section, or `None` when the tyre lacks `[belt]` or `[sidewall]`.
pub fn build(tyre: &Tyre, ctx: &mut Ctx) -> crate::Result<Option<Built>> {
    let (Some(b), Some(s)) = (&tyre.belt, &tyre.sidewall) else {
        return Ok(None);
    };
    let mut blocks = vec![Block::Text(
        "Belt + sidewall shell model (orthotropic belt, membrane sidewalls). Closed forms of the paper, \
         evaluated for the tyre at rest; each row names its equation. ERRATA: Eq (48) lacks a factor 1/2 \
         (both forms listed), Eq (93)'s stated values need the p_i terms dropped (both variants listed)."
            .into(),
    )];
    let (rows, warnings) = closed_form::report_checked(b, s, &ReportOptions::default())?;
    ctx.warn("belt_closed_forms", "tirevib belt closed-form".into(), &warnings);
    let data = ctx.data(
        "belt_closed_forms",
        "quantities",
        &rows,
        Some(tirevib::json_object! { "tyre": tyre.name }?),
    )?;
    blocks.push(table(
        "Closed forms (tyre at rest)",
        &["quantity", "equation", "value", "unit", "note"],
        rows.iter()
            .map(|q| {
                vec![
                    q.name.clone(),
                    q.equation.clone(),
                    fmt_num(q.value),
                    q.unit.clone(),
                    q.note.clone(),
                ]
            })
            .collect(),
        data,
    ));
    blocks.push(bending_branch(b, ctx)?);
    let model = BeltModel::new(b, s, 0.0)?;
    let solved = Solved::new(&model)?;
    blocks.push(wavenumber_map(&model, &solved, b, ctx)?);
    blocks.push(theta_mobilities(tyre, &model, &solved, ctx)?);
    blocks.push(azimuthal_mobility(tyre, b, s, ctx)?);
    Ok(Some(Built {
        section: Section {
            id: format!("{}-belt", ctx.dir()),
            title: "Belt + sidewall shell".into(),
            blocks,
        },
        inputs: inputs(b, s),
    }))
}

/// t_i at rest: the given value or p_i R.
fn tension(b: &BeltParams) -> f64 {
    b.circumferential_tension.unwrap_or(b.pressure * b.radius)
}

fn bending_branch(b: &BeltParams, ctx: &mut Ctx) -> crate::Result<Block> {
    let t_i = tension(b);
    let pts: Vec<BranchPoint> = (0..=60)
        .map(|n| BranchPoint {
            n,
            f_hz: bending_branch_frequency(b.mass_per_area, b.b22, t_i, b.radius, n),
        })
        .collect();
    let plot = LinePlot {
        title: "Flat-plate bending branch, Eq (75)".into(),
        x_label: "circumferential order n".into(),
        y_label: "frequency [Hz]".into(),
        series: vec![Series::line(
            format!("f = √([b22 (n/R)⁴ + t_i (n/R)²]/M)/2π, t_i = {} N/m", fmt_num(t_i)),
            pts.iter().map(|p| (f64::from(p.n), p.f_hz)).collect(),
            0,
        )],
        x_range: None,
        y_range: None,
        legend: Corner::UpperLeft,
    };
    let data = ctx.data(
        "belt_bending_branch",
        "branch",
        &pts,
        Some(tirevib::json_object! { "t_i": t_i }?),
    )?;
    svg_figure(
        ctx,
        "belt_bending_branch",
        &plot::line_svg(&plot, LINE)?,
        "Eq (75): the bending-wave branch of a flat tensioned plate with the belt's b22, t_i and M, the \
         asymptote of the belt's frequency–wavenumber map at high order.",
        data,
    )
}

fn azimuthal_mobility(tyre: &Tyre, b: &BeltParams, s: &SidewallParams, ctx: &mut Ctx) -> crate::Result<Block> {
    let ang = SidewallAngles::from_radius(s.radius, s.height, s.rim_offset)?;
    let s_i = closed_form::axial_tension(b.pressure, s.radius, ang.phi_b);
    let resp = AzimuthalResponse::new(b, s, s_i);
    let f: Vec<f64> = (0..=598).map(|k| 1.0 + 0.5 * k as f64).collect();
    let mobility = |l: f64| -> Vec<C64> {
        f.iter()
            .map(|&fz| {
                let w = TAU * fz;
                C64::new(0.0, w) * resp.displacement(w, l, 0.0)
            })
            .collect()
    };
    let l_t = 0.25 * b.width;
    let curves = vec![
        FrfCurve {
            label: "n = 0 circumferential point mobility, l = l_d = 0".into(),
            theta_deg: 0.0,
            response_at_m: 0.0,
            response: Component::Circumferential,
            ordinate: Ordinate::Mobility,
            frequencies_hz: f.clone(),
            values: mobility(0.0),
        },
        FrfCurve {
            label: format!("n = 0 circumferential transfer mobility, l = {} m", fmt_num(l_t)),
            theta_deg: 0.0,
            response_at_m: l_t,
            response: Component::Circumferential,
            ordinate: Ordinate::Mobility,
            frequencies_hz: f.clone(),
            values: mobility(l_t),
        },
    ];
    let data = ctx.frf(
        "belt_azimuthal_mobility",
        &tyre.name,
        b.radius,
        (Component::Circumferential, 0.0),
        &curves,
    )?;
    let bode = Bode {
        title: "n = 0 circumferential mobility iω v̂ (Eq 77, sidewall condition Eq 68)".into(),
        magnitude_label: "|Y| [dB re 1 m/(N s)]".into(),
        curves: curves
            .iter()
            .map(|c| (c.label.clone(), c.frequencies_hz.clone(), c.values.clone()))
            .collect(),
    };
    svg_figure(
        ctx,
        "belt_azimuthal_mobility",
        &plot::bode_svg(&bode, (780, 640))?,
        "Closed-form axisymmetric (n = 0) circumferential mobility of the belt at rest for a circumferential \
         impulse at the belt centre, with the loss factors of Eq (74): the first peak is the rigid rotation on \
         the sidewalls (Eq 86), the next ones the symmetric modes of Eq (85). v̂ is the transform of Eq (25) \
         (no 1/2π). The UFF58 file holds both curves with their geometry (node 1 = forcing point, nodes 2, 3 = \
         the response points at l = 0 and l_t; direction 2 = circumferential).",
        data,
    )
}

/// A radial point force at the belt centre, radial response at the belt centre.
const RADIAL_CENTRE: Probe = Probe {
    force: Component::Radial,
    force_at: 0.0,
    response: Component::Radial,
    response_at: 0.0,
};
/// Highest order of the map and of the θ synthesis.
const NMAX: u32 = 48;
/// Highest frequency of the map and the mobilities \[Hz\].
const FMAX: f64 = 400.0;

/// Step of the θ mobilities' frequencies \[Hz\].
const DF_MOBILITY: f64 = 1.0;
/// Step of the wavenumber map's frequencies \[Hz\], a multiple of [`DF_MOBILITY`].
const DF_MAP: f64 = 2.0;

/// The solves behind the wavenumber map and the θ mobilities, done once: the orders of the θ
/// synthesis ([`sweep::synthesis_orders`]: n = 0…NMAX at rest, the map's orders) on the
/// mobilities' frequencies, of which the map's are every other one.
struct Solved {
    ns: Vec<i64>,
    f_hz: Vec<f64>,
    values: Vec<Vec<C64>>,
    pivots: Vec<Vec<f64>>,
}

impl Solved {
    fn new(model: &BeltModel) -> crate::Result<Self> {
        let ns = sweep::synthesis_orders(model, NMAX);
        let f_hz = sweep::frequency_grid(FMAX, DF_MOBILITY);
        let (values, pivots) = sweep::map_with_pivots(model, &RADIAL_CENTRE, &ns, &f_hz, None)?;
        Ok(Solved {
            ns,
            f_hz,
            values,
            pivots,
        })
    }

    /// The map (values and pivot ratios) of the orders `ns` on the frequencies `f_hz`, all of
    /// which were solved (the same numbers as solving them on their own: every solve depends
    /// only on its own n and f).
    #[allow(clippy::type_complexity)]
    fn select(&self, ns: &[i64], f_hz: &[f64]) -> (Vec<Vec<C64>>, Vec<Vec<f64>>) {
        let cols: Vec<usize> = f_hz
            .iter()
            .filter_map(|f| self.f_hz.iter().position(|g| g == f))
            .collect();
        let rows: Vec<usize> = ns.iter().filter_map(|n| self.ns.iter().position(|m| m == n)).collect();
        let pick = |grid: &[Vec<C64>]| -> Vec<Vec<C64>> {
            rows.iter()
                .map(|&i| cols.iter().map(|&k| grid[i][k]).collect())
                .collect()
        };
        let pivots = rows
            .iter()
            .map(|&i| cols.iter().map(|&k| self.pivots[i][k]).collect())
            .collect();
        (pick(&self.values), pivots)
    }
}

fn wavenumber_map(model: &BeltModel, solved: &Solved, b: &BeltParams, ctx: &mut Ctx) -> crate::Result<Block> {
    let df = DF_MAP;
    let f = sweep::frequency_grid(FMAX, df);
    let ns: Vec<i64> = (0..=i64::from(NMAX)).collect();
    let (m, pivots) = solved.select(&ns, &f);
    ctx.warn(
        "belt_wavenumber_map",
        format!("tirevib belt map --nmax {NMAX} --fmax {FMAX} --df {df}"),
        &sweep::pivot_warnings(model, &ns, &f, &pivots),
    );
    // Rows = n, columns = f: log10 |Y|.
    let values: Vec<f64> = m.iter().flat_map(|row| row.iter().map(|y| y.norm().log10())).collect();
    let t_i = tension(b);
    let branch: Vec<(f64, f64)> = (0..=NMAX)
        .map(|n| {
            (
                bending_branch_frequency(b.mass_per_area, b.b22, t_i, b.radius, n),
                f64::from(n),
            )
        })
        .collect();
    // Shown: the orders up to 3 above the first n whose flat-plate bending frequency, Eq (75),
    // lies above the top of the sweep (above it no branch propagates: no ridges, only a smooth
    // stiffness-controlled field). The CSV/JSON keep all n = 0…NMAX.
    let n_show = branch
        .iter()
        .position(|&(fb, _)| fb > FMAX)
        .map_or(NMAX as usize, |k| (k + 3).min(NMAX as usize));
    let shown = f.len() * (n_show + 1);
    let map = ColourMap {
        title: "Frequency–wavenumber map: log10 |iω ŵ(n, 0, ω)| (radial point force at l = 0)".into(),
        x_label: "frequency [Hz]".into(),
        y_label: "circumferential order n".into(),
        z_label: "log10 |Y| [m/(N s)]".into(),
        x_range: (f[0] - 0.5 * df, FMAX + 0.5 * df),
        y_range: (-0.5, n_show as f64 + 0.5),
        nx: f.len(),
        ny: n_show + 1,
        values: values[..shown].to_vec(),
        z_range: None,
        overlays: vec![Series {
            label: Some("flat-plate bending branch, Eq (75)".into()),
            points: branch,
            hue: Hue::White,
            dash: Dash::Dashed,
            markers: false,
        }],
    };
    let png = plot::colour_map_png(&map, (860, 560))?;
    let nsf: Vec<f64> = ns.iter().map(|&n| n as f64).collect();
    let data = ctx.grid(
        "belt_wavenumber_map",
        ["f_hz", "n", "log10_mobility"],
        &f,
        &nsf,
        &values,
    )?;
    png_figure(
        ctx,
        "belt_wavenumber_map",
        &png,
        &format!(
            "Frequency–wavenumber map of the radial point mobility at the belt centre (like Fig. 7 of the paper): \
         bright ridges are the dispersion branches of the belt on its sidewalls; dashed: the flat-plate bending \
         branch of Eq (75). Shown up to n = {n_show}, three orders above the bending branch at {FMAX} Hz (no \
         branch propagates above it); the CSV and JSON hold n = 0…{NMAX}."
        ),
        data,
    )
}

fn theta_mobilities(tyre: &Tyre, model: &BeltModel, solved: &Solved, ctx: &mut Ctx) -> crate::Result<Block> {
    let f = &solved.f_hz;
    let angles = [0.0, 45.0, 90.0, 180.0];
    let th: Vec<f64> = angles.iter().map(|&a| sweep::deg(a)).collect();
    let y = sweep::theta_mobility_of_map(model, &RADIAL_CENTRE, NMAX, &th, &solved.values)?;
    ctx.warn(
        "belt_mobility",
        format!("tirevib belt mobility --nmax {NMAX} --fmax {FMAX} --df {DF_MOBILITY} --theta 0,45,90,180"),
        &sweep::pivot_warnings(model, &solved.ns, f, &solved.pivots),
    );
    let curves: Vec<FrfCurve> = angles
        .iter()
        .zip(&y.mobility)
        .enumerate()
        .map(|(k, (a, vals))| FrfCurve {
            label: if k == 0 {
                "radial point mobility, theta = 0 deg".into()
            } else {
                format!("radial transfer mobility, theta = {a} deg")
            },
            theta_deg: *a,
            response_at_m: RADIAL_CENTRE.response_at,
            response: RADIAL_CENTRE.response,
            ordinate: Ordinate::Mobility,
            frequencies_hz: f.clone(),
            values: vals.clone(),
        })
        .collect();
    let truncation: Vec<f64> = y
        .mobility
        .iter()
        .zip(&y.mobility_half)
        .map(|(a, h)| sweep::truncation_change(a, h))
        .collect();
    let data = ctx.frf(
        "belt_mobility",
        &tyre.name,
        model.belt.radius,
        (RADIAL_CENTRE.force, RADIAL_CENTRE.force_at),
        &curves,
    )?;
    let bode = Bode {
        title: "Radial point and transfer mobilities at θ = 0°, 45°, 90°, 180° (l = 0)".into(),
        magnitude_label: "|Y| [dB re 1 m/(N s)]".into(),
        curves: curves
            .iter()
            .zip(angles)
            .map(|(c, a)| (format!("θ = {a}°"), c.frequencies_hz.clone(), c.values.clone()))
            .collect(),
    };
    svg_figure(
        ctx,
        "belt_mobility",
        &plot::bode_svg(&bode, (780, 640))?,
        &format!(
            "Radial mobilities of the belt + sidewall model at rest for a radial point force at θ = 0, l = 0, by \
             the inverse DFT over n = −{NMAX}…{NMAX}. Truncation effect (largest change when N is halved, relative \
             to the peak): {}. The UFF58 file holds the four FRFs with their geometry, as `tirevib belt mobility \
             --format uff58` writes them (node 1 = forcing point, nodes 2–5 = 0°, 45°, 90°, 180°; direction 1 = \
             radial).",
            angles
                .iter()
                .zip(&truncation)
                .map(|(a, t)| format!("{a}°: {}", fmt_num(*t)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        data,
    )
}
