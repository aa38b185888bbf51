//! Measured mobilities from a Universal File (UFF, ASCII) as a test system exports them:
//! FRFs as datasets **58**, the node geometry as datasets **2411** (double precision) or **15**
//! (single precision), coordinate systems as datasets **2420** or **18**; dataset **164**
//! (units) is checked to be SI; every other dataset is skipped. The result is exactly the
//! [`MobilityPoint`] list that [`read_mobility_csv`](super::csv::read_mobility_csv) gives for
//! the same values, so the rest of the identification does not know where the data came from.
//!
//! ## Recognising a UFF
//!
//! [`is_uff`]: the file name ends in `.uff`, `.unv` or `.uf` (any case), or its first non-blank
//! line is the delimiter `    -1` and the next one starts with a dataset number (I6).
//!
//! ## Geometry
//!
//! A node's coordinates are given in its *definition* coordinate system (CS), its directions
//! (the codes ±1, ±2, ±3 of the dataset 58) in its *displacement* CS. CS 0 — and CS 1 when no
//! dataset 2420/18 defines it — is the global Cartesian system; every other CS a node names
//! must be defined by a dataset 2420 (rows 1–3 of its matrix: the unit vectors of the local X,
//! Y, Z axes in global coordinates, row 4: the origin; a point (x, y, z) of the CS is at
//! origin + x·row1 + y·row2 + z·row3) or 18 (origin, a point on +X, a point in the XZ plane,
//! given in its reference CS). A Cartesian CS holds (x, y, z), a cylindrical one (r, θ \[deg\],
//! z) with the displacement directions 1 = r, 2 = θ, 3 = z at the node; spherical systems are
//! refused.
//!
//! The tyre frame (axis, θ = 0, and l = 0 at the belt centre, which is the origin):
//! - **cylindrical**: when every node of the FRFs is defined in the same cylindrical CS, that
//!   CS is the tyre frame: its z is the tyre axis (l = z), its θ the tyre angle;
//! - **Cartesian** (all nodes in Cartesian systems): the tyre axis is the global X (the default,
//!   as the 2411 files of `ring shape`/`shell shape --format uff55` write), Y or Z
//!   ([`TyreAxis`]), the angle measured from the next axis towards the one after (X: from +Y
//!   towards +Z; Y: from +Z towards +X; Z: from +X towards +Y), l along the axis.
//!
//! A node's radius from the tyre axis must be within ±15 % of the start tyre's `belt.radius`
//! (when it is given) and within ±5 % of the median radius of the FRFs' nodes; its l within the
//! belt's width. **Angles are measured from the reference node**: θ = φ_response −
//! φ_reference in [0°, 360°), so the force need not be at φ = 0; the force's l is
//! `force_l_m`. θ is rounded to 1e-6° (1e-3° when a coordinate or CS of the node or its
//! reference comes from a single-precision dataset 15 or 18, whose E13.5 fields hold 6 digits),
//! l to 1e-9 m, so that equal angles compare equal.
//!
//! ## Directions
//!
//! Each direction (the code's axis of the displacement CS at the node, with its sign) must lie
//! along the local radial (outwards), circumferential (towards +θ) or axial (+l) direction of
//! the node within 1°; its sign multiplies the value (a response in −radial and a force in
//! +radial give −Y). Rotations (±4..±6) and scalars (0) are refused.
//!
//! ## Ordinates
//!
//! Function type 4 (FRF), complex data (ordinate data type 5 single or 6 double precision),
//! abscissa evenly (spacing 1: minimum + k·increment) or unevenly spaced (spacing 0: one
//! abscissa per value) in Hz (abscissa specific data type 18, or 0/1 unspecified), the
//! denominator an excitation force (13), the numerator displacement (8, receptance: × iω),
//! velocity (11, mobility) or acceleration (12, accelerance: ÷ iω). A value at 0 Hz (the DC
//! line of many exports) is skipped; negative frequencies are refused. Binary datasets (58b)
//! are refused.
//!
//! Every error is one line naming the dataset (number and line of its header), the node and
//! the field.

use super::csv::MobilityPoint;
use crate::belt::Component;
use crate::input::{InputError, Num};
use crate::numerics::C64;
use std::collections::HashMap;
use std::f64::consts::TAU;

/// Which global Cartesian axis is the tyre axis (Cartesian geometry).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TyreAxis {
    /// X: θ from +Y towards +Z (the convention of tirevib's own 2411 files).
    #[default]
    X,
    /// Y: θ from +Z towards +X.
    Y,
    /// Z: θ from +X towards +Y.
    Z,
}

crate::input::named!(TyreAxis { "x" => X, "y" => Y, "z" => Z });

/// How to read the geometry, and the belt it must lie on.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct UffOptions {
    /// The tyre axis of Cartesian geometry; `None` = X. Refused (`Some`) when the nodes are in a
    /// cylindrical system, whose z is the axis.
    pub axis: Option<TyreAxis>,
    /// The start tyre's belt radius \[m\]: nodes must lie within ±15 % of it.
    pub belt_radius_m: Option<f64>,
    /// The start tyre's belt width \[m\]: |l| must not exceed half of it.
    pub belt_width_m: Option<f64>,
}

/// Tolerance of the node radii against `belt.radius` (relative).
pub const BELT_RADIUS_TOL: f64 = 0.15;
/// Tolerance of each node radius against the median radius of the FRFs' nodes (relative).
pub const RADIUS_SPREAD_TOL: f64 = 0.05;
/// Largest angle between a direction and the local radial, circumferential or axial one \[deg\].
pub const DIRECTION_TOL_DEG: f64 = 1.0;

/// Whether a measured file is a UFF: by its name (`.uff`, `.unv`, `.uf`) or its content (the
/// first non-blank line is `    -1` and the next starts with a dataset number).
pub fn is_uff(name: &str, text: &str) -> bool {
    let lower = name.to_ascii_lowercase();
    if [".uff", ".unv", ".uf"].iter().any(|e| lower.ends_with(e)) {
        return true;
    }
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    match (lines.next(), lines.next()) {
        (Some(a), Some(b)) => is_delimiter(a) && cols(b, 0, 6).trim().parse::<u32>().is_ok(),
        _ => false,
    }
}

fn is_delimiter(line: &str) -> bool {
    let t = line.trim_end();
    t.len() <= 6 && t.trim() == "-1"
}

/// Columns a..b of a record (0-based, clipped to the line).
fn cols(line: &str, a: usize, b: usize) -> &str {
    let n = line.len();
    line.get(a.min(n)..b.min(n)).unwrap_or("\u{fffd}")
}

/// A Fortran real (E or D exponent).
fn real(s: &str) -> Option<f64> {
    let t = s.trim();
    if t.is_empty() {
        return None;
    }
    t.replace(['D', 'd'], "E").parse::<f64>().ok().filter(|v| v.is_finite())
}

/// One dataset: its number, header line (1-based) and body lines.
struct Block<'a> {
    number: u32,
    line: usize,
    body: Vec<&'a str>,
}

impl Block<'_> {
    fn name(&self) -> String {
        format!("dataset {} at line {}", self.number, self.line)
    }

    /// The first body line of each item of `size` records after `skip` leading records, or an
    /// error saying the records do not divide into items (`what`: what one item needs).
    fn items(&self, skip: usize, size: usize, what: &str) -> Result<std::iter::StepBy<std::ops::Range<usize>>, String> {
        let n = self.body.len().saturating_sub(skip);
        if n % size != 0 {
            return Err(format!("{}: {n} records{what}", self.name()));
        }
        Ok((skip..skip + n).step_by(size))
    }

    /// Body line `k` (0-based) or an error saying the record is missing.
    fn rec(&self, k: usize, what: &str) -> Result<&str, String> {
        self.body
            .get(k)
            .copied()
            .ok_or_else(|| format!("{}: {what} is missing (the dataset ends early)", self.name()))
    }

    /// Line number of body line `k`.
    fn line_of(&self, k: usize) -> usize {
        self.line + 1 + k
    }

    fn int(&self, k: usize, a: usize, b: usize, field: &str) -> Result<i64, String> {
        let line = self.rec(k, field)?;
        let s = cols(line, a, b).trim();
        s.parse::<i64>().map_err(|_| {
            format!(
                "{}: line {}: {field} = {s:?} (columns {}-{}) is not an integer",
                self.name(),
                self.line_of(k),
                a + 1,
                b
            )
        })
    }

    fn float(&self, k: usize, a: usize, b: usize, field: &str) -> Result<f64, String> {
        let line = self.rec(k, field)?;
        let s = cols(line, a, b);
        real(s).ok_or_else(|| {
            format!(
                "{}: line {}: {field} = {:?} (columns {}-{}) is not a finite number",
                self.name(),
                self.line_of(k),
                s.trim(),
                a + 1,
                b
            )
        })
    }
}

fn blocks(text: &str) -> Result<Vec<Block<'_>>, String> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        if lines[i].trim().is_empty() {
            i += 1;
            continue;
        }
        if !is_delimiter(lines[i]) {
            return Err(format!(
                "line {}: {:?} is outside a dataset (expected the delimiter \"    -1\")",
                i + 1,
                lines[i].chars().take(40).collect::<String>()
            ));
        }
        let Some(&header) = lines.get(i + 1) else {
            return Err(format!("line {}: a delimiter \"    -1\" ends the file", i + 1));
        };
        let number: u32 = cols(header, 0, 6).trim().parse().map_err(|_| {
            format!(
                "line {}: {:?} is not a dataset number (I6 after the delimiter)",
                i + 2,
                header.chars().take(20).collect::<String>()
            )
        })?;
        if header.get(6..7).is_some_and(|c| c.eq_ignore_ascii_case("b")) {
            return Err(format!(
                "dataset {number} at line {}: binary dataset {number}b is not supported; export ASCII dataset {number}",
                i + 2
            ));
        }
        let start = i + 1;
        let mut j = i + 2;
        while j < lines.len() && !is_delimiter(lines[j]) {
            j += 1;
        }
        if j == lines.len() {
            return Err(format!(
                "dataset {number} at line {} is not closed by the delimiter \"    -1\"",
                start + 1
            ));
        }
        out.push(Block {
            number,
            line: start + 1,
            body: lines[i + 2..j].to_vec(),
        });
        i = j + 1;
    }
    Ok(out)
}

type V3 = [f64; 3];

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn scale(s: f64, a: V3) -> V3 {
    [s * a[0], s * a[1], s * a[2]]
}
fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn unit(a: V3) -> Option<V3> {
    let n = dot(a, a).sqrt();
    (n > 0.0 && n.is_finite()).then(|| scale(1.0 / n, a))
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum CsKind {
    Cartesian,
    Cylindrical,
}

impl CsKind {
    fn name(self) -> &'static str {
        match self {
            CsKind::Cartesian => "Cartesian",
            CsKind::Cylindrical => "cylindrical",
        }
    }
}

/// A coordinate system in global terms.
#[derive(Debug, Clone, Copy)]
struct Cs {
    kind: CsKind,
    /// Unit vectors of the local X, Y, Z axes.
    axes: [V3; 3],
    origin: V3,
    single: bool,
    from: usize,
}

const GLOBAL: Cs = Cs {
    kind: CsKind::Cartesian,
    axes: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    origin: [0.0; 3],
    single: false,
    from: 0,
};

impl Cs {
    /// Global position of local coordinates `c` (x, y, z or r, θ \[deg\], z).
    fn position(&self, c: V3) -> V3 {
        let local = match self.kind {
            CsKind::Cartesian => c,
            CsKind::Cylindrical => {
                let t = c[1].to_radians();
                [c[0] * t.cos(), c[0] * t.sin(), c[2]]
            }
        };
        add(
            self.origin,
            add(
                scale(local[0], self.axes[0]),
                add(scale(local[1], self.axes[1]), scale(local[2], self.axes[2])),
            ),
        )
    }

    /// The global unit vectors of directions 1, 2, 3 at the global point `p`, or `None` on the
    /// axis of a cylindrical system.
    fn directions_at(&self, p: V3) -> Option<[V3; 3]> {
        match self.kind {
            CsKind::Cartesian => Some(self.axes),
            CsKind::Cylindrical => {
                let q = sub(p, self.origin);
                let (x, y) = (dot(q, self.axes[0]), dot(q, self.axes[1]));
                let r = x.hypot(y);
                if r <= 1e-12 * dot(q, q).sqrt().max(1e-3) {
                    return None;
                }
                let (c, s) = (x / r, y / r);
                Some([
                    add(scale(c, self.axes[0]), scale(s, self.axes[1])),
                    add(scale(-s, self.axes[0]), scale(c, self.axes[1])),
                    self.axes[2],
                ])
            }
        }
    }
}

#[derive(Debug, Clone, Copy)]
struct Node {
    def_cs: i64,
    disp_cs: i64,
    xyz: V3,
    single: bool,
    dataset: u32,
    line: usize,
}

/// The coordinate system `label` (0 and an undefined 1 are the global system).
fn cs_of(systems: &HashMap<i64, Cs>, label: i64) -> Option<Cs> {
    match systems.get(&label) {
        Some(c) => Some(*c),
        None if label == 0 || label == 1 => Some(GLOBAL),
        None => None,
    }
}

/// Orthonormal, right-handed axes, or what is wrong with them.
fn check_axes(axes: [V3; 3]) -> Result<(), String> {
    for (i, a) in axes.iter().enumerate() {
        if (dot(*a, *a).sqrt() - 1.0).abs() > 1e-6 {
            return Err(format!("row {} is not a unit vector", i + 1));
        }
    }
    for (i, j) in [(0, 1), (0, 2), (1, 2)] {
        if dot(axes[i], axes[j]).abs() > 1e-6 {
            return Err(format!("rows {} and {} are not orthogonal", i + 1, j + 1));
        }
    }
    if dot(cross(axes[0], axes[1]), axes[2]) < 0.0 {
        return Err("the axes are left-handed".into());
    }
    Ok(())
}

fn cs_kind(b: &Block, k: usize, code: i64, label: i64) -> Result<CsKind, String> {
    match code {
        0 => Ok(CsKind::Cartesian),
        1 => Ok(CsKind::Cylindrical),
        2 => Err(format!(
            "{}: line {}: coordinate system {label} is spherical (type 2), which is not supported; give the nodes in a Cartesian or cylindrical system",
            b.name(),
            b.line_of(k)
        )),
        c => Err(format!(
            "{}: line {}: coordinate system {label} has type {c}; need 0 (Cartesian) or 1 (cylindrical)",
            b.name(),
            b.line_of(k)
        )),
    }
}

fn read2420(b: &Block, systems: &mut HashMap<i64, Cs>) -> Result<(), String> {
    // Records 1-2: part UID and name; then 6 records per system.
    for k in b.items(
        2,
        6,
        " after the part name; each coordinate system needs 6 (label/type/colour, name, 4 matrix rows)",
    )? {
        let label = b.int(k, 0, 10, "coordinate system label")?;
        let code = b.int(k, 10, 20, "coordinate system type")?;
        let kind = cs_kind(b, k, code, label)?;
        let mut rows = [[0.0; 3]; 4];
        for (r, row) in rows.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v = b.float(
                    k + 2 + r,
                    25 * c,
                    25 * (c + 1),
                    &format!("matrix row {} column {}", r + 1, c + 1),
                )?;
            }
        }
        let axes = [rows[0], rows[1], rows[2]];
        check_axes(axes).map_err(|e| {
            format!(
                "{}: line {}: coordinate system {label}: {e} (rows 1-3 must be the unit vectors of its X, Y, Z axes, right-handed)",
                b.name(),
                b.line_of(k + 2)
            )
        })?;
        insert_cs(
            systems,
            label,
            Cs {
                kind,
                axes,
                origin: rows[3],
                single: false,
                from: b.line,
            },
            b,
        )?;
    }
    Ok(())
}

fn insert_cs(systems: &mut HashMap<i64, Cs>, label: i64, cs: Cs, b: &Block) -> Result<(), String> {
    if label == 0 {
        return Err(format!(
            "{}: coordinate system 0 is the global system and cannot be redefined",
            b.name()
        ));
    }
    if let Some(prev) = systems.insert(label, cs) {
        return Err(format!(
            "{}: coordinate system {label} is defined twice (also by the dataset at line {})",
            b.name(),
            prev.from
        ));
    }
    Ok(())
}

fn read18(b: &Block, systems: &mut HashMap<i64, Cs>) -> Result<(), String> {
    for k in b.items(
        0,
        4,
        "; each coordinate system needs 4 (numbers, name, origin and X point, XZ point)",
    )? {
        let label = b.int(k, 0, 10, "coordinate system number")?;
        let code = b.int(k, 10, 20, "coordinate system type")?;
        let kind = cs_kind(b, k, code, label)?;
        let reference = b.int(k, 20, 30, "reference coordinate system")?;
        let method = b.int(k, 40, 50, "method of definition")?;
        if method != 1 {
            return Err(format!(
                "{}: line {}: coordinate system {label}: method of definition {method}; only 1 (origin, point on +X, point in the XZ plane) is supported",
                b.name(),
                b.line_of(k)
            ));
        }
        let mut p = [[0.0; 3]; 3];
        for (i, pt) in p.iter_mut().enumerate() {
            for (c, v) in pt.iter_mut().enumerate() {
                let (rk, col) = if i < 2 { (k + 2, 3 * i + c) } else { (k + 3, c) };
                *v = b.float(
                    rk,
                    13 * col,
                    13 * (col + 1),
                    &format!("point {} coordinate {}", i + 1, c + 1),
                )?;
            }
        }
        let refcs = cs_of(systems, reference)
            .filter(|c| c.kind == CsKind::Cartesian)
            .ok_or_else(|| {
                format!(
                    "{}: line {}: coordinate system {label} refers to coordinate system {reference}, which is not a Cartesian system defined before it",
                    b.name(),
                    b.line_of(k)
                )
            })?;
        let [o, px, pxz] = p.map(|q| refcs.position(q));
        let bad = || {
            format!(
                "{}: line {}: coordinate system {label}: the origin, the point on +X and the point in the XZ plane do not span a plane",
                b.name(),
                b.line_of(k + 2)
            )
        };
        let ex = unit(sub(px, o)).ok_or_else(bad)?;
        let v = sub(pxz, o);
        let ez = unit(sub(v, scale(dot(v, ex), ex))).ok_or_else(bad)?;
        let ey = cross(ez, ex);
        insert_cs(
            systems,
            label,
            Cs {
                kind,
                axes: [ex, ey, ez],
                origin: o,
                single: true,
                from: b.line,
            },
            b,
        )?;
    }
    Ok(())
}

fn insert_node(nodes: &mut HashMap<i64, Node>, label: i64, node: Node, b: &Block) -> Result<(), String> {
    if let Some(prev) = nodes.insert(label, node) {
        return Err(format!(
            "{}: line {}: node {label} is defined twice (also by dataset {} at line {})",
            b.name(),
            node.line,
            prev.dataset,
            prev.line
        ));
    }
    Ok(())
}

fn read2411(b: &Block, nodes: &mut HashMap<i64, Node>) -> Result<(), String> {
    for k in b.items(0, 2, "; each node needs 2 (label and systems, coordinates)")? {
        let label = b.int(k, 0, 10, "node label")?;
        let def_cs = b.int(k, 10, 20, &format!("export coordinate system of node {label}"))?;
        let disp_cs = b.int(k, 20, 30, &format!("displacement coordinate system of node {label}"))?;
        let mut xyz = [0.0; 3];
        for (c, v) in xyz.iter_mut().enumerate() {
            *v = b.float(
                k + 1,
                25 * c,
                25 * (c + 1),
                &format!("coordinate {} of node {label}", c + 1),
            )?;
        }
        let node = Node {
            def_cs,
            disp_cs,
            xyz,
            single: false,
            dataset: 2411,
            line: b.line_of(k),
        };
        insert_node(nodes, label, node, b)?;
    }
    Ok(())
}

fn read15(b: &Block, nodes: &mut HashMap<i64, Node>) -> Result<(), String> {
    for k in 0..b.body.len() {
        let label = b.int(k, 0, 10, "node label")?;
        let def_cs = b.int(k, 10, 20, &format!("definition coordinate system of node {label}"))?;
        let disp_cs = b.int(k, 20, 30, &format!("displacement coordinate system of node {label}"))?;
        let mut xyz = [0.0; 3];
        for (c, v) in xyz.iter_mut().enumerate() {
            *v = b.float(
                k,
                40 + 13 * c,
                53 + 13 * c,
                &format!("coordinate {} of node {label}", c + 1),
            )?;
        }
        let node = Node {
            def_cs,
            disp_cs,
            xyz,
            single: true,
            dataset: 15,
            line: b.line_of(k),
        };
        insert_node(nodes, label, node, b)?;
    }
    Ok(())
}

fn read164(b: &Block) -> Result<(), String> {
    let rec = b.rec(1, "record 2 (unit factors)")?;
    let f: Vec<Option<f64>> = rec.split_whitespace().map(real).collect();
    let (length, force) = match (f.first(), f.get(1)) {
        (Some(Some(l)), Some(Some(fo))) => (*l, *fo),
        _ => {
            return Err(format!(
                "{}: line {}: record 2 does not hold the length and force factors",
                b.name(),
                b.line_of(1)
            ))
        }
    };
    let units = cols(b.rec(0, "record 1 (units)")?, 10, 30).trim().to_string();
    if (length - 1.0).abs() > 1e-6 || (force - 1.0).abs() > 1e-6 {
        return Err(format!(
            "{}: the file's units ({units}) are not SI: length factor {}, force factor {} (need 1 and 1: coordinates in m, FRFs in m/N, m/s/N or m/s²/N)",
            b.name(),
            Num(length),
            Num(force)
        ));
    }
    Ok(())
}

/// One dataset 58, parsed.
struct Frf {
    line: usize,
    rsp: (i64, i64),
    reference: (i64, i64),
    f_hz: Vec<f64>,
    /// Converted to mobility, before the direction signs.
    y: Vec<C64>,
}

fn read58(b: &Block) -> Result<Frf, String> {
    let func = b.int(5, 0, 5, "function type (record 6)")?;
    if func != 4 {
        let what = match func {
            0 => "general or unknown",
            1 => "time response",
            2 => "auto spectrum",
            3 => "cross spectrum",
            5 => "transmissibility",
            6 => "coherence",
            7 => "auto correlation",
            8 => "cross correlation",
            9 => "power spectral density",
            10 => "energy spectral density",
            11 => "probability density function",
            12 => "spectrum",
            _ => "not an FRF",
        };
        return Err(format!(
            "{}: function type {func} ({what}) is not a frequency response function (4)",
            b.name()
        ));
    }
    let rsp = (
        b.int(5, 41, 51, "response node")?,
        b.int(5, 51, 55, "response direction")?,
    );
    let reference = (
        b.int(5, 66, 76, "reference node")?,
        b.int(5, 76, 80, "reference direction")?,
    );
    let data_type = b.int(6, 0, 10, "ordinate data type (record 7)")?;
    let n = b.int(6, 10, 20, "number of data values (record 7)")?;
    let even = b.int(6, 20, 30, "abscissa spacing (record 7)")?;
    let who = format!(
        "{} (response node {} direction {}, reference node {} direction {})",
        b.name(),
        rsp.0,
        rsp.1,
        reference.0,
        reference.1
    );
    let single = match data_type {
        5 => true,
        6 => false,
        2 | 4 => {
            return Err(format!(
                "{who}: ordinate data type {data_type} is real-only; an FRF needs complex values (5 single or 6 double precision)"
            ))
        }
        t => return Err(format!("{who}: ordinate data type {t} is unknown; need 5 or 6 (complex)")),
    };
    if !(even == 0 || even == 1) {
        return Err(format!(
            "{who}: abscissa spacing {even} is neither 1 (even) nor 0 (uneven)"
        ));
    }
    if !(1..=100_000_000).contains(&n) {
        return Err(format!(
            "{who}: number of data values {n} (record 7) must be in [1, 100000000]"
        ));
    }
    let n = n as usize;
    let spec = |k: usize, what: &str| b.int(k, 0, 10, what);
    let abscissa = spec(7, "abscissa specific data type (record 8)")?;
    if !matches!(abscissa, 0 | 1 | 18) {
        let what = match abscissa {
            17 => " (time)",
            19 => " (rpm)",
            20 => " (order)",
            _ => "",
        };
        return Err(format!(
            "{who}: abscissa specific data type {abscissa}{what} is not frequency (18, or 0/1 unspecified)"
        ));
    }
    let numerator = spec(8, "ordinate specific data type (record 9)")?;
    let denominator = spec(9, "ordinate denominator specific data type (record 10)")?;
    if denominator != 13 {
        return Err(format!(
            "{who}: ordinate denominator specific data type {denominator} is not excitation force (13)"
        ));
    }
    // Fields per line, restarting at each line (the formats of record 12).
    let widths: &[usize] = match (single, even == 1) {
        (true, _) => &[13],
        (false, true) => &[20],
        (false, false) => &[13, 20, 20],
    };
    let per_point = if even == 1 { 2 } else { 3 };
    let mut values = Vec::new();
    for (k, line) in b.body.iter().enumerate().skip(11) {
        let line = line.trim_end();
        let mut pos = 0;
        let mut w = 0;
        while pos < line.len() {
            let width = widths[w % widths.len()];
            let s = cols(line, pos, pos + width);
            if s.trim().is_empty() && cols(line, pos, line.len()).trim().is_empty() {
                break;
            }
            let v = real(s).ok_or_else(|| {
                format!(
                    "{who}: line {}: value {:?} (columns {}-{}) is not a finite number",
                    b.line_of(k),
                    s.trim(),
                    pos + 1,
                    pos + width
                )
            })?;
            values.push(v);
            pos += width;
            w += 1;
        }
    }
    if values.len() != per_point * n {
        return Err(format!(
            "{who}: {} numbers in the data records; record 7 announces {n} {} values ({} numbers)",
            values.len(),
            if even == 1 { "evenly spaced" } else { "unevenly spaced" },
            per_point * n
        ));
    }
    let (f_hz, raw): (Vec<f64>, Vec<C64>) = if even == 1 {
        let start = b.float(6, 30, 43, "abscissa minimum (record 7)")?;
        let step = b.float(6, 43, 56, "abscissa increment (record 7)")?;
        if n > 1 && step <= 0.0 {
            return Err(format!("{who}: abscissa increment {} Hz must be > 0", Num(step)));
        }
        let last = start + (n - 1) as f64 * step;
        if !last.is_finite() {
            return Err(format!(
                "{who}: the last frequency, abscissa minimum {} Hz + {} increments of {} Hz, overflows (beyond 1.8e308)",
                Num(start),
                n - 1,
                Num(step)
            ));
        }
        values
            .chunks(2)
            .enumerate()
            .map(|(k, c)| (start + k as f64 * step, C64::new(c[0], c[1])))
            .unzip()
    } else {
        values.chunks(3).map(|c| (c[0], C64::new(c[1], c[2]))).unzip()
    };
    let (mut fs, mut ys) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for (f, h) in f_hz.into_iter().zip(raw) {
        if f < 0.0 {
            return Err(format!("{who}: frequency {} Hz is negative", Num(f)));
        }
        if f == 0.0 {
            continue;
        }
        let iw = C64::new(0.0, TAU * f);
        let y = match numerator {
            8 => h * iw,
            11 => h,
            12 => h / iw,
            t => {
                let what = match t {
                    0 => " (unknown)",
                    1 => " (general)",
                    9 => " (reaction force)",
                    13 => " (excitation force)",
                    15 => " (pressure)",
                    _ => "",
                };
                return Err(format!(
                    "{who}: ordinate specific data type {t}{what} is not displacement (8), velocity (11) or acceleration (12)"
                ));
            }
        };
        if !(y.re.is_finite() && y.im.is_finite()) {
            return Err(format!(
                "{who}: the mobility at {} Hz (value re {}, im {}) overflows: beyond 1.8e308 m/s/N",
                Num(f),
                Num(h.re),
                Num(h.im)
            ));
        }
        fs.push(f);
        ys.push(y);
    }
    if fs.is_empty() {
        return Err(format!("{who}: no frequency above 0 Hz"));
    }
    Ok(Frf {
        line: b.line,
        rsp,
        reference,
        f_hz: fs,
        y: ys,
    })
}

/// The tyre frame: origin, axis and the two axes of the wheel plane (θ from `b` towards `c`).
#[derive(Debug, Clone, Copy)]
struct Frame {
    origin: V3,
    a: V3,
    b: V3,
    c: V3,
}

/// A node in the tyre frame.
#[derive(Debug, Clone, Copy)]
struct Placed {
    r: f64,
    phi_deg: f64,
    l: f64,
    /// Global unit vectors of directions 1..3.
    dirs: [V3; 3],
    /// Local radial, circumferential, axial unit vectors.
    local: [V3; 3],
    single: bool,
}

/// Read measured mobilities from the UFF `text` (`origin` names the file in messages).
pub fn read_mobility_uff(text: &str, origin: &str, opts: &UffOptions) -> Result<Vec<MobilityPoint>, InputError> {
    read(text, opts).map_err(|message| InputError::Parse {
        origin: origin.to_string(),
        message,
    })
}

fn read(text: &str, opts: &UffOptions) -> Result<Vec<MobilityPoint>, String> {
    let blocks = blocks(text)?;
    let mut systems: HashMap<i64, Cs> = HashMap::new();
    let mut nodes: HashMap<i64, Node> = HashMap::new();
    let mut frfs = Vec::new();
    for b in &blocks {
        match b.number {
            15 => read15(b, &mut nodes)?,
            18 => read18(b, &mut systems)?,
            164 => read164(b)?,
            2411 => read2411(b, &mut nodes)?,
            2420 => read2420(b, &mut systems)?,
            58 => frfs.push(read58(b)?),
            _ => {}
        }
    }
    if frfs.is_empty() {
        let found: Vec<String> = blocks.iter().map(|b| b.number.to_string()).collect();
        return Err(format!(
            "no dataset 58 (FRF) in the file (datasets found: {})",
            if found.is_empty() {
                "none".into()
            } else {
                found.join(", ")
            }
        ));
    }
    if nodes.is_empty() {
        return Err(
            "no node geometry: the FRFs (dataset 58) need datasets 2411 or 15 with their nodes (tirevib belt mobility --format uff58 writes none: use its --format csv, see the README)".into(),
        );
    }
    // The nodes of the FRFs, in order of appearance.
    let mut used: Vec<i64> = Vec::new();
    for f in &frfs {
        for (node, role) in [(f.rsp.0, "response"), (f.reference.0, "reference")] {
            if !nodes.contains_key(&node) {
                return Err(format!(
                    "dataset 58 at line {}: {role} node {node} has no geometry (no dataset 2411 or 15 defines it)",
                    f.line
                ));
            }
            if !used.contains(&node) {
                used.push(node);
            }
        }
    }
    let lookup = |label: i64, cs: i64, what: &str| -> Result<Cs, String> {
        let n = nodes[&label];
        cs_of(&systems, cs).ok_or_else(|| {
            format!(
                "dataset {} at line {}: node {label}: {what} coordinate system {cs} is not defined (no dataset 2420 or 18 defines it)",
                n.dataset, n.line
            )
        })
    };
    // The tyre frame.
    let first = used[0];
    let first_def = lookup(first, nodes[&first].def_cs, "definition")?;
    let cylindrical = first_def.kind == CsKind::Cylindrical;
    for &u in &used {
        let n = nodes[&u];
        let cs = lookup(u, n.def_cs, "definition")?;
        let same = if cylindrical {
            n.def_cs == nodes[&first].def_cs
        } else {
            cs.kind == CsKind::Cartesian
        };
        if !same {
            return Err(format!(
                "dataset {} at line {}: node {u} is defined in {} coordinate system {} but node {first} in {} system {}: give every node of the FRFs in one cylindrical system (its z is the tyre axis) or all in Cartesian systems",
                n.dataset,
                n.line,
                cs.kind.name(),
                n.def_cs,
                first_def.kind.name(),
                nodes[&first].def_cs
            ));
        }
    }
    let frame = if cylindrical {
        if let Some(ax) = opts.axis {
            return Err(format!(
                "--uff-axis {ax} applies to Cartesian geometry; the nodes are in cylindrical coordinate system {}, whose z is the tyre axis",
                nodes[&first].def_cs
            ));
        }
        Frame {
            origin: first_def.origin,
            a: first_def.axes[2],
            b: first_def.axes[0],
            c: first_def.axes[1],
        }
    } else {
        let [x, y, z] = GLOBAL.axes;
        let (a, b, c) = match opts.axis.unwrap_or_default() {
            TyreAxis::X => (x, y, z),
            TyreAxis::Y => (y, z, x),
            TyreAxis::Z => (z, x, y),
        };
        Frame {
            origin: [0.0; 3],
            a,
            b,
            c,
        }
    };
    let axis_hint = if cylindrical {
        String::new()
    } else {
        format!(" — is the tyre axis {}? (--uff-axis)", opts.axis.unwrap_or_default())
    };
    // Place the nodes.
    let mut placed: HashMap<i64, Placed> = HashMap::new();
    for &u in &used {
        let n = nodes[&u];
        let def = lookup(u, n.def_cs, "definition")?;
        let disp = lookup(u, n.disp_cs, "displacement")?;
        let p = def.position(n.xyz);
        let q = sub(p, frame.origin);
        let (x, y) = (dot(q, frame.b), dot(q, frame.c));
        let r = x.hypot(y);
        let at = format!("dataset {} at line {}: node {u}", n.dataset, n.line);
        if r <= 1e-9 {
            return Err(format!(
                "{at} lies on the tyre axis (radius {} m): its angle is undefined{axis_hint}",
                Num(r)
            ));
        }
        let dirs = disp.directions_at(p).ok_or_else(|| {
            format!(
                "{at} lies on the axis of its cylindrical displacement coordinate system {}: its directions are undefined",
                n.disp_cs
            )
        })?;
        let phi = y.atan2(x);
        let (cph, sph) = (phi.cos(), phi.sin());
        let local = [
            add(scale(cph, frame.b), scale(sph, frame.c)),
            add(scale(-sph, frame.b), scale(cph, frame.c)),
            frame.a,
        ];
        placed.insert(
            u,
            Placed {
                r,
                phi_deg: phi.to_degrees().rem_euclid(360.0),
                l: dot(q, frame.a),
                dirs,
                local,
                single: n.single || def.single || disp.single,
            },
        );
    }
    // Radii and axial positions.
    for &u in &used {
        let (n, pl) = (nodes[&u], placed[&u]);
        let at = format!("dataset {} at line {}: node {u}", n.dataset, n.line);
        if let Some(rb) = opts.belt_radius_m {
            if (pl.r / rb - 1.0).abs() > BELT_RADIUS_TOL {
                let hint = if pl.r > 100.0 * rb {
                    " — millimetres? the coordinates must be in metres".to_string()
                } else {
                    axis_hint.clone()
                };
                return Err(format!(
                    "{at}: radius {} m from the tyre axis is off the belt: the start tyre's belt.radius is {} m (allowed ±{} %){hint}",
                    Num(pl.r),
                    Num(rb),
                    Num(100.0 * BELT_RADIUS_TOL)
                ));
            }
        }
        if let Some(w) = opts.belt_width_m {
            if pl.l.abs() > 0.5 * w * (1.0 + 1e-9) {
                return Err(format!(
                    "{at}: axial position l = {} m is off the belt: allowed [-{}, {}] m (belt.width = {} m; l = 0 is the origin, the belt centre){axis_hint}",
                    Num(pl.l),
                    Num(0.5 * w),
                    Num(0.5 * w),
                    Num(w)
                ));
            }
        }
    }
    let mut radii: Vec<f64> = used.iter().map(|u| placed[u].r).collect();
    radii.sort_by(f64::total_cmp);
    let median = radii[(radii.len() - 1) / 2];
    for &u in &used {
        let (n, pl) = (nodes[&u], placed[&u]);
        if (pl.r / median - 1.0).abs() > RADIUS_SPREAD_TOL {
            return Err(format!(
                "dataset {} at line {}: node {u}: radius {} m from the tyre axis differs from the median radius {} m of the FRFs' nodes by more than {} %: is it on the belt?{axis_hint}",
                n.dataset,
                n.line,
                Num(pl.r),
                Num(median),
                Num(100.0 * RADIUS_SPREAD_TOL)
            ));
        }
    }
    // The points.
    let component = |f: &Frf, (node, code): (i64, i64), role: &str| -> Result<(Component, f64), String> {
        let pl = placed[&node];
        let k = code.unsigned_abs() as usize;
        if code == 0 || k > 6 {
            return Err(format!(
                "dataset 58 at line {}: {role} direction {code} of node {node} is {}; need ±1, ±2 or ±3 (translations)",
                f.line,
                if code == 0 {
                    "a scalar point"
                } else {
                    "not a direction code"
                }
            ));
        }
        if k > 3 {
            return Err(format!(
                "dataset 58 at line {}: {role} direction {code} of node {node} is a rotation; need ±1, ±2 or ±3 (translations)",
                f.line
            ));
        }
        let d = scale(code.signum() as f64, pl.dirs[k - 1]);
        let comps = [Component::Radial, Component::Circumferential, Component::Axial];
        let (best, c) = (0..3)
            .map(|i| (i, dot(d, pl.local[i])))
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .expect("three components");
        let off = c.abs().min(1.0).acos().to_degrees();
        if off > DIRECTION_TOL_DEG {
            return Err(format!(
                "dataset 58 at line {}: {role} direction {code:+} of node {node} (displacement coordinate system {}) is not along the radial, circumferential or axial direction at its angle {} deg: the nearest, {}, is {} deg off (allowed {} deg); give the directions in a cylindrical or a local Cartesian displacement system (datasets 2420, 18)",
                f.line,
                nodes[&node].disp_cs,
                Num((pl.phi_deg * 1e3).round() / 1e3),
                comps[best],
                Num((off * 1e3).round() / 1e3),
                Num(DIRECTION_TOL_DEG)
            ));
        }
        Ok((comps[best], c.signum()))
    };
    let mut out = Vec::new();
    struct Seen {
        key: (Component, f64, Component, f64, f64),
        line: usize,
        rsp: i64,
        reference: i64,
    }
    let mut seen: Vec<Seen> = Vec::new();
    for f in &frfs {
        let (rp, fp) = (placed[&f.rsp.0], placed[&f.reference.0]);
        let (response, sr) = component(f, f.rsp, "response")?;
        let (force, sf) = component(f, f.reference, "reference")?;
        let res = if rp.single || fp.single { 1e3 } else { 1e6 };
        let mut theta = ((rp.phi_deg - fp.phi_deg).rem_euclid(360.0) * res).round() / res;
        if theta >= 360.0 {
            theta = 0.0;
        }
        let round_l = |l: f64| (l * 1e9).round() / 1e9;
        let (l_m, force_l_m) = (round_l(rp.l), round_l(fp.l));
        let key = (response, theta, force, l_m, force_l_m);
        if let Some(prev) = seen.iter().find(|s| s.key == key) {
            return Err(format!(
                "dataset 58 at line {} (response node {} direction {}, reference node {} direction {}) duplicates the FRF of dataset 58 at line {} (response node {}, reference node {}): both are the {response} response at theta = {} deg, l = {} m to the {force} force at l = {} m",
                f.line,
                f.rsp.0,
                f.rsp.1,
                f.reference.0,
                f.reference.1,
                prev.line,
                prev.rsp,
                prev.reference,
                Num(theta),
                Num(l_m),
                Num(force_l_m)
            ));
        }
        seen.push(Seen {
            key,
            line: f.line,
            rsp: f.rsp.0,
            reference: f.reference.0,
        });
        let sign = sr * sf;
        for (&f_hz, &y) in f.f_hz.iter().zip(&f.y) {
            out.push(MobilityPoint {
                line: f.line,
                f_hz,
                theta_deg: theta,
                l_m,
                force,
                force_l_m,
                response,
                y: y * sign,
            });
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2411 node record pair.
    fn node2411(label: i64, def: i64, disp: i64, xyz: V3) -> String {
        format!(
            "{label:10}{def:10}{disp:10}{:10}\n{:25.16e}{:25.16e}{:25.16e}\n",
            11, xyz[0], xyz[1], xyz[2]
        )
    }

    /// A dataset 58 with double-precision complex mobility, evenly spaced.
    fn frf58(rsp: (i64, i64), reference: (i64, i64), f0: f64, df: f64, y: &[C64], num: i64) -> String {
        let mut s = String::from("    -1\n    58\nid1\nid2\nid3\nid4\nid5\n");
        s += &format!(
            "{:5}{:10}{:5}{:10} {:<10}{:10}{:4} {:<10}{:10}{:4}\n",
            4, 1, 0, 0, "NONE", rsp.0, rsp.1, "NONE", reference.0, reference.1
        );
        s += &format!("{:10}{:10}{:10}{:13.5e}{:13.5e}{:13.5e}\n", 6, y.len(), 1, f0, df, 0.0);
        for t in [18, num, 13, 0] {
            s += &format!("{t:10}{:5}{:5}{:5} {:<20} {:<20}\n", 0, 0, 0, "NONE", "NONE");
        }
        let flat: Vec<f64> = y.iter().flat_map(|v| [v.re, v.im]).collect();
        for c in flat.chunks(4) {
            for v in c {
                s += &format!("{v:20.11e}");
            }
            s += "\n";
        }
        s + "    -1\n"
    }

    fn geometry(nodes: &[(i64, V3)]) -> String {
        let mut s = String::from("    -1\n  2411\n");
        for (k, p) in nodes {
            s += &node2411(*k, 0, 0, *p);
        }
        s + "    -1\n"
    }

    #[test]
    fn damaged_files_fail_without_panicking() {
        let y = [C64::new(1.0, 2.0), C64::new(3.0, -1.0), C64::new(-1.0, 0.5)];
        let text = geometry(&[(1, [0.0, 0.3, 0.0]), (2, [0.0, 0.0, 0.3])]) + &frf58((2, 3), (1, 2), 10.0, 5.0, &y, 11);
        assert_eq!(read(&text, &UffOptions::default()).unwrap().len(), 3);
        let lines: Vec<&str> = text.lines().collect();
        for k in 0..lines.len() {
            let mut l = lines.clone();
            l.remove(k);
            let _ = read(&l.join("\n"), &UffOptions::default());
        }
        for (i, _) in text.char_indices() {
            for c in ["x", "-", "9", " ", "é", "\n"] {
                let mut t = text.clone();
                t.replace_range(i..i + 1, c);
                let _ = read(&t, &UffOptions::default());
            }
        }
    }

    #[test]
    fn overflowing_frequencies_and_mobilities_are_errors() {
        let g = geometry(&[(1, [0.0, 0.3, 0.0])]);
        let y = [C64::new(1.0, 2.0), C64::new(3.0, -1.0), C64::new(-1.0, 0.5)];
        let e = read(
            &(g.clone() + &frf58((1, 2), (1, 2), 1e308, 1e308, &y, 11)),
            &UffOptions::default(),
        )
        .unwrap_err();
        assert!(e.contains("the last frequency") && e.contains("overflows"), "{e}");
        let big = [C64::new(1e300, 0.0)];
        let e = read(
            &(g + &frf58((1, 2), (1, 2), 1e10, 1.0, &big, 8)),
            &UffOptions::default(),
        )
        .unwrap_err();
        assert!(
            e.contains("the mobility at 1e10 Hz (value re 1e300, im 0) overflows"),
            "{e}"
        );
    }

    #[test]
    fn detection_by_name_or_content() {
        assert!(is_uff("a.UNV", ""));
        assert!(is_uff("m.dat", "\n    -1\n  2411\n"));
        assert!(!is_uff("m.csv", "f_hz,theta_deg\n1,2\n"));
        assert!(!is_uff("m.csv", "    -1\nx\n"));
    }

    #[test]
    fn cartesian_nodes_at_quarter_angles_with_signs() {
        let r = 0.3;
        let g = geometry(&[(1, [0.0, r, 0.0]), (2, [0.01, 0.0, r]), (3, [0.0, -r, 0.0])]);
        let y = [C64::new(1.0, 2.0), C64::new(3.0, -1.0)];
        let text = g
            + &frf58((1, 2), (1, 2), 10.0, 5.0, &y, 11)
            + &frf58((2, 3), (1, -2), 10.0, 5.0, &y, 11)
            + &frf58((3, -2), (1, 2), 0.0, 5.0, &y, 8);
        let p = read(&text, &UffOptions::default()).unwrap();
        assert_eq!(p.len(), 5);
        assert_eq!(
            (p[0].theta_deg, p[0].response, p[0].force),
            (0.0, Component::Radial, Component::Radial)
        );
        assert_eq!((p[0].f_hz, p[1].f_hz), (10.0, 15.0));
        assert_eq!(p[0].y, y[0]);
        // Node 2 at 90°: +Z is radial; the force in −Y at node 1 is −radial.
        assert_eq!(
            (p[2].theta_deg, p[2].l_m, p[2].response),
            (90.0, 0.01, Component::Radial)
        );
        assert_eq!(p[2].y, -y[0]);
        // Receptance at 0 Hz (skipped) and 5 Hz; −Y at 180° is +radial.
        assert_eq!(p[4].f_hz, 5.0);
        assert_eq!(p[4].theta_deg, 180.0);
        assert!((p[4].y - y[1] * C64::new(0.0, TAU * 5.0)).norm() < 1e-15);
        // A circumferential direction: −Y at 90° is +circumferential.
        let g = geometry(&[(1, [0.0, r, 0.0]), (2, [0.0, 0.0, r])]);
        let p = read(
            &(g + &frf58((2, -2), (1, 2), 10.0, 5.0, &y, 11)),
            &UffOptions::default(),
        )
        .unwrap();
        assert_eq!((p[0].response, p[0].y), (Component::Circumferential, y[0]));
    }

    #[test]
    fn rejections_name_the_dataset_node_and_field() {
        let r = 0.3;
        let y = [C64::new(1.0, 2.0), C64::new(3.0, -1.0)];
        let s45 = r * std::f64::consts::FRAC_1_SQRT_2;
        let g = geometry(&[(1, [0.0, r, 0.0]), (2, [0.0, s45, s45]), (3, [0.0, 0.36, 0.0])]);
        let e = read(
            &(g.clone() + &frf58((2, 3), (1, 2), 10.0, 5.0, &y, 11)),
            &UffOptions::default(),
        )
        .unwrap_err();
        assert!(e.contains("direction +3 of node 2") && e.contains("45 deg off"), "{e}");
        let e = read(
            &(g.clone() + &frf58((3, 2), (1, 2), 10.0, 5.0, &y, 11)),
            &UffOptions::default(),
        )
        .unwrap_err();
        assert!(e.contains("node 3: radius 0.36 m") && e.contains("median"), "{e}");
        let e = read(
            &(g.clone() + &frf58((7, 2), (1, 2), 10.0, 5.0, &y, 11)),
            &UffOptions::default(),
        )
        .unwrap_err();
        assert!(e.contains("response node 7 has no geometry"), "{e}");
        let opts = UffOptions {
            belt_radius_m: Some(0.2),
            ..Default::default()
        };
        let e = read(&(g.clone() + &frf58((1, 2), (1, 2), 10.0, 5.0, &y, 11)), &opts).unwrap_err();
        assert!(
            e.contains("node 1: radius 0.3 m") && e.contains("belt.radius is 0.2 m"),
            "{e}"
        );
        let e = read(
            &(g.clone() + &frf58((1, 2), (1, 2), 10.0, 5.0, &y, 1)),
            &UffOptions::default(),
        )
        .unwrap_err();
        assert!(e.contains("ordinate specific data type 1 (general)"), "{e}");
        let e = read(&frf58((1, 2), (1, 2), 10.0, 5.0, &y, 11), &UffOptions::default()).unwrap_err();
        assert!(e.contains("no node geometry"), "{e}");
        let two = frf58((1, 2), (1, 2), 10.0, 5.0, &y, 11);
        let e = read(
            &(g.clone() + &two + &two.replace("   1   2\n", "   1  -2\n")),
            &UffOptions::default(),
        )
        .unwrap_err();
        assert!(e.contains("duplicates the FRF of dataset 58 at line"), "{e}");
        let e = read(&(g.clone() + "    -1\n    58\nid\n    -1\n"), &UffOptions::default()).unwrap_err();
        assert!(e.contains("function type (record 6) is missing"), "{e}");
        let e = read(&(g + "    -1\n    58\n"), &UffOptions::default()).unwrap_err();
        assert!(e.contains("is not closed"), "{e}");
        assert!(!e.contains('\n'));
    }
}
