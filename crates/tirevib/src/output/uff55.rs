//! Universal File Format (UFF) mode shapes, ASCII: node geometry as dataset 2411 ("nodes,
//! double precision") followed by the mode as dataset 55 ("data at nodes", normal-mode
//! analysis, a 3-DOF translation vector per node, real or complex), so that modal tools can
//! draw and animate the ring and shell mode shapes.
//!
//! ## Coordinate system
//!
//! Global Cartesian, metres: **X** is the tyre's axis (the shell's axial coordinate x, edges at
//! ±L/2; the ring lies in the plane X = 0); **Y** and **Z** span the wheel plane, the angle φ is
//! measured from +Y towards +Z, so a point of radius r at angle φ is (x, r cos φ, r sin φ) and a
//! positive speed Ω turns the tyre towards +φ (right-handed about +X). The radial displacement w
//! (outwards), the tangential v (towards +φ) and the axial u (towards +X) are rotated into
//!
//! ```text
//! u_X = u,   u_Y = w cos φ − v sin φ,   u_Z = w sin φ + v cos φ.
//! ```
//!
//! The ring's angles are space-fixed (`ring shape`); the shell's are the co-rotating φ, fixed to
//! the shell (`shell shape`), whose frequency is the co-rotating one.
//!
//! ## Record layout (fixed width)
//!
//! ```text
//! dataset 2411, nodes (double precision)
//! "    -1"  "  2411"                          dataset delimiter and number (I6)
//! record 1   4I10         node label, export coordinate system 1, displacement coordinate
//!                         system 1 (both the global Cartesian system), colour 11
//! record 2   1P3D25.16    X, Y, Z [m] (17 significant digits: coordinates round-trip exactly)
//!            records 1-2 repeated for each node
//! "    -1"
//!
//! dataset 55, data at nodes
//! "    -1"  "    55"                          dataset delimiter and number (I6)
//! records 1-5  80A1       ID lines: description (n, m, direction, speed), source (command,
//!                         tyre), date "DD-MMM-YY HH:MM:SS", meaning of the values,
//!                         "MODE <number> FREQUENCY <f> HZ"
//! record 6   6I10         model type 1 (structural), analysis type 2 (normal mode), data
//!                         characteristic 2 (3 DOF global translation vector), specific data
//!                         type 8 (displacement), data type 2 (real) or 5 (complex), 3 values
//!                         per node
//! record 7   8I10         2 integers and 4 reals follow: 2, 4, load case 1, mode number
//! record 8   6E13.5       frequency [Hz], modal mass 0 (not computed), viscous and hysteretic
//!                         damping ratios 0 (the models are undamped)
//! record 9   I10          node label
//! record 10  6E13.5       real: u_X, u_Y, u_Z; complex: Re u_X, Im u_X, Re u_Y, Im u_Y,
//!                         Re u_Z, Im u_Z
//!            records 9-10 repeated for each node, in the order of dataset 2411
//! "    -1"
//! ```
//!
//! Readers of dataset 55 (pyuff among them) cut records 8 and 10 into 13-column fields. An
//! E13.5 field holds 6 significant digits; each value is written instead as the closest of the
//! texts that fit 12 columns after one blank — fixed point (`  0.1234567891`, ` -.1234567891`,
//! `  12.34567891`) or exponent form (` -1.23456E-05`) — which every Fortran `E13.5` read, C's
//! `strtod` and Python's `float` accept ([`field13`]). Mode shapes are normalised to a unit
//! peak, so their values keep an absolute error ≤ 5e-11 (|value| < 1) and ≤ 5e-10 (|value|
//! < 10); any value keeps at least 6 significant digits.
//!
//! A complex vector ψ means the displacement Re[ψ e^{i 2π f t}] with the frequency f ≥ 0 of
//! record 8 (how modal tools animate a complex mode); a real vector ψ means ψ cos(2π f t).
//! Every number is checked to be finite before anything is written.

use super::uff::{e_format, id_line, UffError};
use crate::numerics::C64;
use std::f64::consts::PI;

/// One node of the geometry (dataset 2411).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Node {
    /// Node label, ≥ 1.
    pub id: i32,
    /// Position (X, Y, Z) \[m\] in the global Cartesian system of the module docs; with
    /// [`dataset2411_in`] the coordinates in that system ((r \[m\], θ \[deg\], z \[m\]) in a
    /// cylindrical one).
    pub xyz: [f64; 3],
}

/// A coordinate system of dataset 2420, given in the global Cartesian system.
#[derive(Debug, Clone, PartialEq)]
pub struct CoordinateSystem {
    /// Label, ≥ 2 (0 and 1 are the global system).
    pub label: i32,
    /// Cylindrical (r, θ \[deg\], z about the local Z axis, θ from the local X towards the
    /// local Y axis) or Cartesian.
    pub cylindrical: bool,
    /// Name (up to 40 characters).
    pub name: String,
    /// The unit vectors of the local X, Y and Z axes (orthonormal, right-handed).
    pub axes: [[f64; 3]; 3],
    /// The origin \[m\].
    pub origin: [f64; 3],
}

/// Dataset 2420 (coordinate systems) of one part as text, with its delimiters:
///
/// ```text
/// record 1   I10          part UID 1
/// record 2   40A1         part name
/// record 3   3I10         label, type (0 Cartesian, 1 cylindrical), colour 1
/// record 4   40A1         name
/// records 5-8 1P3D25.16   the local X, Y, Z axes and the origin, in global coordinates
/// ```
pub fn dataset2420(part: &str, cs: &CoordinateSystem) -> Result<String, UffError> {
    if cs.label < 2 {
        return Err(UffError::OutOfRange {
            dataset: 2420,
            field: "coordinate system label".into(),
            value: cs.label.to_string(),
            allowed: "labels are integers >= 2 (0 and 1 are the global system)",
        });
    }
    let rows = [cs.axes[0], cs.axes[1], cs.axes[2], cs.origin];
    for (r, row) in rows.iter().enumerate() {
        for (c, &v) in row.iter().enumerate() {
            if !v.is_finite() {
                return Err(non_finite(2420, format!("matrix row {} column {}", r + 1, c + 1), v));
            }
        }
    }
    let name40 = |s: &str| id_line(s).chars().take(40).collect::<String>();
    let mut o = String::from("    -1\n  2420\n");
    o.push_str(&format!("{:10}\n{:<40}\n", 1, name40(part)));
    o.push_str(&format!(
        "{:10}{:10}{:10}\n{:<40}\n",
        cs.label,
        i32::from(cs.cylindrical),
        1,
        name40(&cs.name)
    ));
    for row in rows {
        for v in row {
            o.push_str(&e_format(v, 25, 16).replace('E', "D"));
        }
        o.push('\n');
    }
    o.push_str("    -1\n");
    Ok(o)
}

/// The displacement vector (u_X, u_Y, u_Z) at each node, in the order of the nodes.
#[derive(Debug, Clone, PartialEq)]
pub enum NodeValues {
    /// A real shape ψ: the displacement is ψ cos(2π f t) (data type 2).
    Real(Vec<[f64; 3]>),
    /// A complex shape ψ: the displacement is Re[ψ e^{i 2π f t}] (data type 5).
    Complex(Vec<[C64; 3]>),
}

impl NodeValues {
    /// Number of nodes with a value.
    pub fn len(&self) -> usize {
        match self {
            NodeValues::Real(v) => v.len(),
            NodeValues::Complex(v) => v.len(),
        }
    }

    /// No values at all.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A mode at nodes: the geometry and the displacement vector of each node.
#[derive(Debug, Clone, PartialEq)]
pub struct NodalMode {
    /// The nodes (labels 1, 2, …).
    pub nodes: Vec<Node>,
    /// One displacement vector per node, in the same order.
    pub values: NodeValues,
}

/// The header of a dataset 55 of one normal mode.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode55 {
    /// ID line 1: what the mode is (wave numbers, direction, speed).
    pub description: String,
    /// ID line 2: where it comes from (command, tyre, model).
    pub source: String,
    /// ID line 3: creation date/time "DD-MMM-YY HH:MM:SS" ([`super::uff::uff_date_now`]).
    pub date: String,
    /// ID line 4: what the values mean (frame, real or complex convention).
    pub meaning: String,
    /// Mode number of record 7, ≥ 1.
    pub mode_number: i32,
    /// Frequency of record 8 \[Hz\], finite and ≥ 0.
    pub f_hz: f64,
}

/// `value` as the closest text that fits 13 columns with a leading blank (a 13-column numeric
/// field of record 8 or 10): fixed point with as many decimals as fit (`"0."` shortened to
/// `"."` for negative values below 1), or the exponent form, whichever is nearer to `value`.
/// `value` must be finite.
pub fn field13(value: f64) -> String {
    let parse = |s: &str| s.trim().parse::<f64>().unwrap_or(f64::INFINITY);
    let mut best: Option<(f64, String)> = None;
    let mut consider = |s: String| {
        let err = (parse(&s) - value).abs();
        if s.len() <= 12 && best.as_ref().is_none_or(|(e, _)| err < *e) {
            best = Some((err, s));
        }
    };
    // Fixed point: the most decimals that fit (10 at most: 12 columns minus "0." or "-.").
    if value.abs() < 1e11 {
        if let Some(s) = (0..=10usize).rev().map(|d| fixed(value, d)).find(|s| s.len() <= 12) {
            consider(s);
        }
    }
    // Exponent form: 6 decimals fit 12 columns without a sign, 5 with one (2-digit exponent).
    if let Some(s) = (0..=6usize)
        .rev()
        .map(|d| e_format(value, 0, d))
        .find(|s| s.len() <= 12)
    {
        consider(s);
    }
    let text = best.map_or_else(|| e_format(value, 12, 5), |(_, s)| s);
    format!("{text:>13}")
}

/// `value` with `decimals` decimals, `-0.x` shortened to `-.x`.
fn fixed(value: f64, decimals: usize) -> String {
    let s = format!("{value:.decimals$}");
    match s.strip_prefix("-0.") {
        Some(rest) => format!("-.{rest}"),
        None => s,
    }
}

fn non_finite(dataset: u32, field: String, value: f64) -> UffError {
    UffError::NonFiniteField { dataset, field, value }
}

/// Dataset 2411 (nodes, double precision) as text, with its delimiters, every node in the
/// global Cartesian system 1. Labels must be ≥ 1 and distinct, coordinates finite.
pub fn dataset2411(nodes: &[Node]) -> Result<String, UffError> {
    dataset2411_in(nodes, 1)
}

/// Dataset 2411 with coordinate system `cs` (a 2420 of the same file, or 1 = global) as every
/// node's export and displacement system: the coordinates are in `cs`, and so are the
/// directions 1, 2, 3 of datasets 58 and 55 at the node.
pub fn dataset2411_in(nodes: &[Node], cs: i32) -> Result<String, UffError> {
    if nodes.is_empty() {
        return Err(UffError::OutOfRange {
            dataset: 2411,
            field: "number of nodes".into(),
            value: "0".into(),
            allowed: "at least 1 node",
        });
    }
    let mut seen = std::collections::HashSet::with_capacity(nodes.len());
    for n in nodes {
        if n.id < 1 {
            return Err(UffError::OutOfRange {
                dataset: 2411,
                field: "node id".into(),
                value: n.id.to_string(),
                allowed: "node labels are integers >= 1",
            });
        }
        if !seen.insert(n.id) {
            return Err(UffError::DuplicateNode { id: n.id });
        }
        for (axis, v) in ["X", "Y", "Z"].iter().zip(n.xyz) {
            if !v.is_finite() {
                return Err(non_finite(2411, format!("{axis} of node {}", n.id), v));
            }
        }
    }
    let mut o = String::with_capacity(16 + nodes.len() * 118);
    o.push_str("    -1\n  2411\n");
    for n in nodes {
        o.push_str(&format!("{:10}{:10}{:10}{:10}\n", n.id, cs, cs, 11));
        for v in n.xyz {
            o.push_str(&e_format(v, 25, 16).replace('E', "D"));
        }
        o.push('\n');
    }
    o.push_str("    -1\n");
    Ok(o)
}

/// Dataset 55 (data at nodes, normal mode, 3 DOF per node) of `mode` as text, with its
/// delimiters. The values must be finite and as many as the nodes; the frequency finite and
/// ≥ 0, the mode number ≥ 1.
pub fn dataset55(header: &Mode55, mode: &NodalMode) -> Result<String, UffError> {
    if mode.nodes.len() != mode.values.len() {
        return Err(UffError::NodeCountMismatch {
            nodes: mode.nodes.len(),
            values: mode.values.len(),
        });
    }
    if !header.f_hz.is_finite() {
        return Err(non_finite(55, "f_hz".into(), header.f_hz));
    }
    if header.f_hz < 0.0 {
        return Err(UffError::OutOfRange {
            dataset: 55,
            field: "f_hz".into(),
            value: header.f_hz.to_string(),
            allowed: "a frequency >= 0 Hz",
        });
    }
    if header.mode_number < 1 {
        return Err(UffError::OutOfRange {
            dataset: 55,
            field: "mode_number".into(),
            value: header.mode_number.to_string(),
            allowed: "mode numbers are integers >= 1",
        });
    }
    const AXES: [&str; 3] = ["u_X", "u_Y", "u_Z"];
    let check = |node: i32, k: usize, part: &str, v: f64| {
        if v.is_finite() {
            Ok(())
        } else {
            Err(non_finite(55, format!("{part}{} of node {node}", AXES[k]), v))
        }
    };
    match &mode.values {
        NodeValues::Real(vals) => {
            for (n, v) in mode.nodes.iter().zip(vals) {
                for (k, &x) in v.iter().enumerate() {
                    check(n.id, k, "", x)?;
                }
            }
        }
        NodeValues::Complex(vals) => {
            for (n, v) in mode.nodes.iter().zip(vals) {
                for (k, z) in v.iter().enumerate() {
                    check(n.id, k, "Re ", z.re)?;
                    check(n.id, k, "Im ", z.im)?;
                }
            }
        }
    }
    let data_type = match mode.values {
        NodeValues::Real(_) => 2,
        NodeValues::Complex(_) => 5,
    };
    let mut o = String::with_capacity(600 + mode.nodes.len() * 90);
    o.push_str("    -1\n    55\n");
    let id5 = format!(
        "MODE {:>10} FREQUENCY {} HZ",
        header.mode_number,
        field13(header.f_hz).trim()
    );
    for l in [
        header.description.as_str(),
        header.source.as_str(),
        header.date.as_str(),
        header.meaning.as_str(),
        id5.as_str(),
    ] {
        o.push_str(&format!("{:<80}\n", id_line(l)));
    }
    o.push_str(&format!("{:10}{:10}{:10}{:10}{:10}{:10}\n", 1, 2, 2, 8, data_type, 3));
    o.push_str(&format!("{:10}{:10}{:10}{:10}\n", 2, 4, 1, header.mode_number));
    for v in [header.f_hz, 0.0, 0.0, 0.0] {
        o.push_str(&field13(v));
    }
    o.push('\n');
    match &mode.values {
        NodeValues::Real(vals) => {
            for (n, v) in mode.nodes.iter().zip(vals) {
                o.push_str(&format!("{:10}\n", n.id));
                for &x in v {
                    o.push_str(&field13(x));
                }
                o.push('\n');
            }
        }
        NodeValues::Complex(vals) => {
            for (n, v) in mode.nodes.iter().zip(vals) {
                o.push_str(&format!("{:10}\n", n.id));
                for z in v {
                    o.push_str(&field13(z.re));
                    o.push_str(&field13(z.im));
                }
                o.push('\n');
            }
        }
    }
    o.push_str("    -1\n");
    Ok(o)
}

/// The geometry (dataset 2411) followed by the mode (dataset 55): the text of a `.uff` file.
pub fn mode_file(header: &Mode55, mode: &NodalMode) -> Result<String, UffError> {
    let mut text = dataset2411(&mode.nodes)?;
    text.push_str(&dataset55(header, mode)?);
    Ok(text)
}

/// (u, v, w) at angle φ into (u_X, u_Y, u_Z) (module docs); works for complex amplitudes too.
fn to_cartesian<T>(u: T, v: T, w: T, phi: f64) -> [T; 3]
where
    T: Copy + std::ops::Mul<f64, Output = T> + std::ops::Add<Output = T> + std::ops::Sub<Output = T>,
{
    let (s, c) = phi.sin_cos();
    [u, w * c - v * s, w * s + v * c]
}

fn check_radius(radius_m: f64) -> Result<(), UffError> {
    if !radius_m.is_finite() {
        return Err(non_finite(2411, "radius_m".into(), radius_m));
    }
    if radius_m <= 0.0 {
        return Err(UffError::OutOfRange {
            dataset: 2411,
            field: "radius_m".into(),
            value: radius_m.to_string(),
            allowed: "a radius > 0 m",
        });
    }
    Ok(())
}

/// The ring's snapshot (`ring shape`) as a real mode on a circle of radius `radius_m` in the
/// plane X = 0: node k + 1 at the k-th angle, (0, R cos φ, R sin φ), with (u_X, u_Y, u_Z) =
/// (0, w cos φ − v sin φ, w sin φ + v cos φ). A last point at 360° after a first at 0° repeats
/// that node and is left out.
pub fn ring_mode(radius_m: f64, shape: &[crate::ring::ShapePoint]) -> Result<NodalMode, UffError> {
    check_radius(radius_m)?;
    let closes = shape.len() >= 2 && shape[0].phi_deg == 0.0 && (shape[shape.len() - 1].phi_deg - 360.0).abs() <= 1e-9;
    let pts = if closes { &shape[..shape.len() - 1] } else { shape };
    let mut nodes = Vec::with_capacity(pts.len());
    let mut values = Vec::with_capacity(pts.len());
    for (k, p) in pts.iter().enumerate() {
        let phi = p.phi_deg.to_radians();
        let xyz = to_cartesian(0.0, 0.0, radius_m, phi);
        nodes.push(Node { id: k as i32 + 1, xyz });
        values.push(to_cartesian(0.0, p.v, p.w, phi));
    }
    Ok(NodalMode {
        nodes,
        values: NodeValues::Real(values),
    })
}

/// The shell mode of wave number `n` at the signed co-rotating angular frequency
/// `omega_rad_s`, sampled at the axial points `shape` (U, V, W(x) of `shell shape`), as a
/// complex mode on the cylinder of radius `radius_m`: at each axial point, in order, the
/// `phi_points − 1` co-rotating angles φ_k = 2πk/(phi_points − 1), k = 0 … phi_points − 2 (the
/// angles of `shell shape --field`; 2π repeats φ = 0), node (x, a cos φ, a sin φ).
///
/// The field of `shell shape --field`, u, v, w = (U cos, V sin, W cos)(nφ + ωt), is
/// Re[(U, −iV, W) e^{inφ} e^{iωt}]; with f = |ω|/2π the vector written is
/// ψ = (U, −iV, W) e^{inφ} rotated into (u_X, u_Y, u_Z), and its conjugate when ω < 0, so that
/// the field is Re[ψ e^{i2πft}] at every time t.
pub fn shell_mode(
    radius_m: f64,
    n: u32,
    omega_rad_s: f64,
    shape: &[crate::shell::ShapePoint],
    phi_points: usize,
) -> Result<NodalMode, UffError> {
    check_radius(radius_m)?;
    if !omega_rad_s.is_finite() {
        return Err(non_finite(55, "omega_rad_s".into(), omega_rad_s));
    }
    if phi_points < 2 {
        return Err(UffError::OutOfRange {
            dataset: 2411,
            field: "phi_points".into(),
            value: phi_points.to_string(),
            allowed: "at least 2 angles from 0 to 2 pi (both ends)",
        });
    }
    let nphi = phi_points - 1;
    let mut nodes = Vec::with_capacity(shape.len() * nphi);
    let mut values = Vec::with_capacity(shape.len() * nphi);
    for p in shape {
        for k in 0..nphi {
            // The angle of `ModeShape::field`.
            let phi = 2.0 * PI * k as f64 / (phi_points - 1) as f64;
            let e = C64::from_polar(1.0, n as f64 * phi);
            let (u, v, w) = (e * p.u, e * C64::new(0.0, -p.v), e * p.w);
            let mut psi = to_cartesian(u, v, w, phi);
            if omega_rad_s < 0.0 {
                psi = psi.map(|z| z.conj());
            }
            let id = i32::try_from(nodes.len() + 1).map_err(|_| UffError::OutOfRange {
                dataset: 2411,
                field: "number of nodes".into(),
                value: (nodes.len() + 1).to_string(),
                allowed: "at most 2147483647 nodes",
            })?;
            nodes.push(Node {
                id,
                xyz: to_cartesian(p.x_m, 0.0, radius_m, phi),
            });
            values.push(psi);
        }
    }
    Ok(NodalMode {
        nodes,
        values: NodeValues::Complex(values),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header() -> Mode55 {
        Mode55 {
            description: "shell mode n = 9, m = 0".into(),
            source: "tirevib shell shape".into(),
            date: "13-DEC-26 01:45:24".into(),
            meaning: "complex".into(),
            mode_number: 1,
            f_hz: 123.456789012345,
        }
    }

    #[test]
    fn thirteen_column_fields_are_the_closest_text_that_fits() {
        // Precision promised in the module docs, over many magnitudes and signs.
        let mut x = 0.7311_f64;
        for i in 0..20_000 {
            x = (x * 3.987_654_321 + 0.123_456_7).fract();
            let mag = 10f64.powi((i % 40) - 20);
            let v = if i % 2 == 0 { x * mag } else { -x * mag };
            let f = field13(v);
            assert_eq!(f.len(), 13, "{v}: {f:?}");
            assert!(f.starts_with(' '), "{v}: {f:?}");
            let back: f64 = f.trim().parse().unwrap();
            let err = (back - v).abs();
            assert!(err <= 5.000001e-6 * v.abs(), "{v}: {f:?} keeps < 6 digits");
            if v.abs() < 1.0 {
                assert!(err <= 5.0001e-11, "{v}: {f:?} error {err}");
            } else if v.abs() < 10.0 {
                assert!(err <= 5.0001e-10, "{v}: {f:?} error {err}");
            }
        }
    }

    #[test]
    fn known_fields() {
        assert_eq!(field13(0.123456789012), " 0.1234567890");
        assert_eq!(field13(-0.123456789012), " -.1234567890");
        assert_eq!(field13(-1.5), " -1.500000000");
        assert_eq!(field13(123.456789012345), " 123.45678901");
        assert_eq!(field13(0.0), " 0.0000000000");
        assert_eq!(field13(-2.5e-7), " -.0000002500");
        assert_eq!(field13(-2.53e-9), " -2.53000E-09");
        assert_eq!(field13(3.8830774083e-22), " 3.883077E-22");
        assert_eq!(field13(6.02214076e23), " 6.022141E+23");
        assert!(field13(1e-300).trim().parse::<f64>().unwrap().abs() < 1e-299);
    }

    #[test]
    fn dataset_2411_records() {
        let nodes = [
            Node {
                id: 1,
                xyz: [0.0, 0.346, 0.0],
            },
            Node {
                id: 2,
                xyz: [-0.1, 0.0, -1.0 / 3.0],
            },
        ];
        let t = dataset2411(&nodes).unwrap();
        let lines: Vec<&str> = t.lines().collect();
        assert_eq!(lines[0], "    -1");
        assert_eq!(lines[1], "  2411");
        assert_eq!(lines[2], "         1         1         1        11");
        assert_eq!(lines[3].len(), 75);
        let xyz: Vec<f64> = (0..3)
            .map(|k| lines[5][25 * k..25 * (k + 1)].trim().replace('D', "E").parse().unwrap())
            .collect();
        assert_eq!(xyz, vec![-0.1, 0.0, -1.0 / 3.0], "{}", lines[5]);
        assert_eq!(&lines[5][50..75], "  -3.3333333333333331D-01");
        assert_eq!(lines.len(), 2 + 2 * 2 + 1);
        assert_eq!(*lines.last().unwrap(), "    -1");

        let bad = [Node {
            id: 7,
            xyz: [0.0, f64::NAN, 0.0],
        }];
        let e = dataset2411(&bad).unwrap_err();
        assert!(matches!(&e, UffError::NonFiniteField { dataset: 2411, field, .. } if field == "Y of node 7"));
        assert!(
            e.to_string().contains("Y of node 7 = NaN is not a finite number"),
            "{e}"
        );
        let twice = [nodes[0], nodes[0]];
        assert_eq!(dataset2411(&twice).unwrap_err(), UffError::DuplicateNode { id: 1 });
        let zero = [Node { id: 0, xyz: [0.0; 3] }];
        assert!(matches!(dataset2411(&zero), Err(UffError::OutOfRange { .. })));
        assert!(matches!(dataset2411(&[]), Err(UffError::OutOfRange { .. })));
    }

    #[test]
    fn dataset_2420_refuses_the_global_labels_and_non_finite_axes() {
        let mut cs = CoordinateSystem {
            label: 1,
            cylindrical: true,
            name: "tyre".into(),
            axes: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            origin: [0.0; 3],
        };
        assert!(matches!(
            dataset2420("p", &cs),
            Err(UffError::OutOfRange { dataset: 2420, .. })
        ));
        cs.label = 5;
        cs.origin[1] = f64::NAN;
        let e = dataset2420("p", &cs).unwrap_err();
        assert!(e.to_string().contains("matrix row 4 column 2 = NaN"), "{e}");
        cs.origin[1] = 0.0;
        let t = dataset2420("p", &cs).unwrap();
        assert_eq!(t.lines().nth(4), Some("         5         1         1"));
    }

    fn two_nodes() -> Vec<Node> {
        vec![
            Node {
                id: 1,
                xyz: [0.0, 1.0, 0.0],
            },
            Node {
                id: 2,
                xyz: [0.0, 0.0, 1.0],
            },
        ]
    }

    #[test]
    fn dataset_55_records_real_and_complex() {
        let real = NodalMode {
            nodes: two_nodes(),
            values: NodeValues::Real(vec![[0.0, 1.0, -0.25], [0.5, -1.0e-6, 0.75]]),
        };
        let t = dataset55(&header(), &real).unwrap();
        let l: Vec<&str> = t.lines().collect();
        assert_eq!((l[0], l[1]), ("    -1", "    55"));
        for (k, line) in l.iter().enumerate().take(7).skip(2) {
            assert_eq!(line.len(), 80, "ID line {k}");
        }
        assert!(l[2].starts_with("shell mode n = 9, m = 0"));
        assert!(
            l[6].starts_with("MODE          1 FREQUENCY 123.45678901 HZ"),
            "{}",
            l[6]
        );
        assert_eq!(l[7], "         1         2         2         8         2         3");
        assert_eq!(l[8], "         2         4         1         1");
        assert_eq!(l[9].len(), 52);
        assert_eq!(&l[9][0..13], " 123.45678901");
        assert_eq!(&l[9][13..26], " 0.0000000000");
        assert_eq!(l[10], "         1");
        assert_eq!(l[11], " 0.0000000000 1.0000000000 -.2500000000");
        assert_eq!(l[12], "         2");
        assert_eq!(&l[13][13..26], " -.0000010000");
        assert_eq!(l.len(), 15);
        assert_eq!(l[14], "    -1");

        let complex = NodalMode {
            nodes: two_nodes(),
            values: NodeValues::Complex(vec![
                [C64::new(0.5, -0.5), C64::new(1.0, 0.0), C64::new(0.0, 0.25)],
                [C64::new(0.0, 0.0); 3],
            ]),
        };
        let t = dataset55(&header(), &complex).unwrap();
        let l: Vec<&str> = t.lines().collect();
        assert_eq!(&l[7][40..50], "         5", "complex data type");
        assert_eq!(l[11].len(), 78);
        let v: Vec<f64> = (0..6)
            .map(|k| l[11][13 * k..13 * (k + 1)].trim().parse().unwrap())
            .collect();
        assert_eq!(v, vec![0.5, -0.5, 1.0, 0.0, 0.0, 0.25]);
    }

    #[test]
    fn dataset_55_refuses_bad_input_naming_the_field() {
        let mut m = NodalMode {
            nodes: two_nodes(),
            values: NodeValues::Complex(vec![[C64::new(0.0, 0.0); 3], [C64::new(0.0, f64::NAN); 3]]),
        };
        let e = dataset55(&header(), &m).unwrap_err();
        assert!(e.to_string().contains("Im u_X of node 2 = NaN"), "{e}");
        m.values = NodeValues::Real(vec![[0.0; 3]]);
        assert_eq!(
            dataset55(&header(), &m).unwrap_err(),
            UffError::NodeCountMismatch { nodes: 2, values: 1 }
        );
        m.values = NodeValues::Real(vec![[0.0; 3], [0.0, 0.0, f64::INFINITY]]);
        assert!(dataset55(&header(), &m)
            .unwrap_err()
            .to_string()
            .contains("u_Z of node 2 = inf"));
        m.values = NodeValues::Real(vec![[0.0; 3]; 2]);
        let mut h = header();
        h.f_hz = f64::NAN;
        assert!(dataset55(&h, &m).unwrap_err().to_string().contains("f_hz = NaN"));
        h.f_hz = -1.0;
        assert!(matches!(dataset55(&h, &m), Err(UffError::OutOfRange { .. })));
        h.f_hz = 1.0;
        h.mode_number = 0;
        assert!(matches!(dataset55(&h, &m), Err(UffError::OutOfRange { .. })));
    }

    #[test]
    fn ring_geometry_and_rotation() {
        let pts: Vec<crate::ring::ShapePoint> = (0..5)
            .map(|k| crate::ring::ShapePoint {
                phi_deg: 90.0 * k as f64,
                w: 1.0,
                v: 0.5,
            })
            .collect();
        let m = ring_mode(0.3, &pts).unwrap();
        assert_eq!(m.nodes.len(), 4, "360 deg repeats 0 deg");
        let NodeValues::Real(v) = &m.values else { panic!() };
        // At 90°: radial is +Z, tangential (towards +phi) is −Y.
        let close = |a: [f64; 3], b: [f64; 3]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-15);
        assert!(close(m.nodes[1].xyz, [0.0, 0.0, 0.3]), "{:?}", m.nodes[1]);
        assert!(close(v[1], [0.0, -0.5, 1.0]), "{:?}", v[1]);
        assert!(close(v[0], [0.0, 1.0, 0.5]));
        assert!(matches!(
            ring_mode(f64::NAN, &pts),
            Err(UffError::NonFiniteField { .. })
        ));
        assert!(matches!(ring_mode(0.0, &pts), Err(UffError::OutOfRange { .. })));
    }

    #[test]
    fn shell_complex_mode_reproduces_the_field_at_any_time() {
        let pts = [
            crate::shell::ShapePoint {
                x_m: -0.1,
                u: 0.2,
                v: -0.4,
                w: 1.0,
            },
            crate::shell::ShapePoint {
                x_m: 0.1,
                u: -0.3,
                v: 0.1,
                w: 0.7,
            },
        ];
        let (n, nphi) = (3u32, 13usize);
        for omega in [250.0, -250.0] {
            let m = shell_mode(0.3, n, omega, &pts, nphi).unwrap();
            assert_eq!(m.nodes.len(), 2 * 12);
            let NodeValues::Complex(v) = &m.values else { panic!() };
            let f = omega.abs() / (2.0 * PI);
            for t in [0.0, 1.3e-3, 7.7e-3] {
                for (i, p) in pts.iter().enumerate() {
                    for k in 0..nphi - 1 {
                        let phi = 2.0 * PI * k as f64 / (nphi - 1) as f64;
                        let arg = n as f64 * phi + omega * t;
                        let (u, vv, w) = (p.u * arg.cos(), p.v * arg.sin(), p.w * arg.cos());
                        let want = to_cartesian(u, vv, w, phi);
                        let node = &m.nodes[i * (nphi - 1) + k];
                        assert_eq!(node.xyz[0], p.x_m);
                        assert!((node.xyz[1] - 0.3 * phi.cos()).abs() < 1e-15);
                        let psi = v[i * (nphi - 1) + k];
                        let rot = C64::from_polar(1.0, 2.0 * PI * f * t);
                        for d in 0..3 {
                            let got = (psi[d] * rot).re;
                            assert!(
                                (got - want[d]).abs() < 1e-12,
                                "omega {omega} t {t} node {i},{k} dof {d}"
                            );
                        }
                    }
                }
            }
        }
        assert!(matches!(
            shell_mode(0.3, 3, 1.0, &pts, 1),
            Err(UffError::OutOfRange { .. })
        ));
    }
}
