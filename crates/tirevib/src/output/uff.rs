//! Universal File Format (UFF) dataset 58, ASCII: "function at nodal DOF", here always an FRF
//! (function type 4) with a complex double-precision ordinate (data type 6) over an evenly
//! spaced abscissa in Hz.
//!
//! Record layout (fixed width; the reader of pyuff slices by column):
//!
//! ```text
//! "    -1"  "    58"                                    dataset delimiter and number (I6)
//! records 1-5   80A1                                    ID lines (description, -, date, -, -)
//! record 6      2(I5,I10),2(1X,10A1,I10,I4)             function type 4, id, version, load case,
//!                                                        response entity/node/direction, reference …
//! record 7      3I10,3E13.5                              data type 6, points, spacing 1 (even),
//!                                                        abscissa minimum, increment, z value
//! records 8-11  I10,3I5,2(1X,20A1)                       abscissa / ordinate / denominator / z axis:
//!                                                        specific data type, length, force and
//!                                                        temperature exponents, label, unit
//! record 12     4E20.12                                  re, im, re, im, …
//! "    -1"
//! ```
//!
//! Directions: 1 = +X, 2 = +Y, 3 = +Z of the node's displacement coordinate system (the global
//! Cartesian one unless a dataset 2411 says otherwise), negative for the opposite sense. The
//! abscissa is stored as minimum and increment in E13.5 (six significant digits), so the writer
//! refuses grids whose start or step are not exactly representable there instead of silently
//! shifting the frequencies.
//!
//! ## Belt mobility files ([`belt_mobility_file`], `tirevib belt mobility --format uff58`; [`belt_frf_file`], the report's belt files)
//!
//! The FRFs come with their geometry, as a test system exports them and as
//! `tirevib identify belt --measured` reads them back:
//!
//! ```text
//! dataset 2420   coordinate system 2 "tyre", cylindrical: local Z = global X (the tyre axis,
//!                as in the mode-shape files of `uff55`), local X = global Y, local Y = global
//!                Z (θ from +Y towards +Z), origin at the belt centre
//! dataset 2411   node 1: the force point (r = belt radius, θ = 0, z = force position l);
//!                node k + 1: the k-th response angle (r, θ_k [deg], z = response position l);
//!                every node in system 2 (coordinates and directions)
//! dataset 58     one per angle: response node k + 1, reference node 1
//! ```
//!
//! Directions are those of the cylindrical system at the node, a right-handed frame:
//! 1 = radial (outwards), 2 = circumferential (towards +θ), 3 = axial (towards +l)
//! ([`belt_direction`]).

use super::uff55::{dataset2411_in, dataset2420, CoordinateSystem, Node};
use crate::belt::{sweep::Probe, Component};
use crate::numerics::C64;
use thiserror::Error;

/// Why a UFF58 dataset cannot be written.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum UffError {
    /// Fewer than two frequencies.
    #[error("UFF58 needs at least 2 frequencies, got {count}")]
    TooFewPoints {
        /// Number of frequencies given.
        count: usize,
    },
    /// Frequencies and values differ in number.
    #[error("UFF58: {frequencies} frequencies but {values} values")]
    LengthMismatch {
        /// Number of frequencies.
        frequencies: usize,
        /// Number of values.
        values: usize,
    },
    /// The abscissa is not evenly spaced.
    #[error("UFF58 abscissa must be evenly spaced: frequency {index} is {found} Hz, expected {expected} Hz")]
    Uneven {
        /// Index of the first frequency off the even grid.
        index: usize,
        /// Its value \[Hz\].
        found: f64,
        /// The even grid's value there \[Hz\].
        expected: f64,
    },
    /// Start or step does not fit the E13.5 field exactly.
    #[error("UFF58 stores the abscissa {what} in an E13.5 field (6 significant digits): {value} Hz cannot be written exactly; choose a frequency grid whose start and step have at most 6 significant digits")]
    NotRepresentable {
        /// `start` or `step`.
        what: &'static str,
        /// Its value \[Hz\].
        value: f64,
    },
    /// NaN or infinity in the data.
    #[error("UFF58: non-finite value at index {index}")]
    NonFinite {
        /// Index of the first non-finite value.
        index: usize,
    },
    /// NaN or infinity in a field of a dataset 2411, 2420 or 55 (node geometry, coordinate
    /// systems or data at nodes).
    #[error("UFF{dataset}: {field} = {value} is not a finite number; nothing was written")]
    NonFiniteField {
        /// The dataset number (2411, 2420 or 55).
        dataset: u32,
        /// The field, with the node it belongs to (`"x of node 3"`, `"f_hz"`).
        field: String,
        /// The offending value.
        value: f64,
    },
    /// A value of a dataset 2411, 2420 or 55 outside its allowed range.
    #[error("UFF{dataset}: {field} = {value} is invalid: {allowed}")]
    OutOfRange {
        /// The dataset number (2411, 2420 or 55).
        dataset: u32,
        /// The field (`"radius_m"`, `"node id"`).
        field: String,
        /// The value as text.
        value: String,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// The data at nodes do not match the geometry one to one.
    #[error("UFF55: {nodes} nodes but {values} nodal values")]
    NodeCountMismatch {
        /// Number of nodes.
        nodes: usize,
        /// Number of nodal values.
        values: usize,
    },
    /// A belt mobility file with a different number of angles and FRFs.
    #[error("UFF58: {angles} angles but {frfs} FRFs")]
    AngleCountMismatch {
        /// Number of angles.
        angles: usize,
        /// Number of FRFs.
        frfs: usize,
    },
    /// Two nodes have the same number.
    #[error("UFF2411: node number {id} is used twice")]
    DuplicateNode {
        /// The repeated node number.
        id: i32,
    },
}

/// What the ordinate is (the denominator is always force).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ordinate {
    /// Velocity / force, m/s/N (specific data type 11 over 13).
    Mobility,
    /// Displacement / force, m/N (specific data type 8 over 13).
    Receptance,
}

/// One FRF to be written as a dataset 58.
#[derive(Debug, Clone, PartialEq)]
pub struct Frf58<'a> {
    /// ID line 1: what the function is.
    pub description: String,
    /// ID line 2: further description (tyre, model).
    pub id2: String,
    /// ID line 3: creation date/time "DD-MMM-YY HH:MM:SS" (use [`uff_date_now`]).
    pub date: String,
    /// Function identification number.
    pub function_id: i32,
    /// Response node number.
    pub response_node: i32,
    /// 1..3 = +X, +Y, +Z; negative for the opposite sense.
    pub response_direction: i32,
    /// Reference (force) node number.
    pub reference_node: i32,
    /// Reference (force) direction, coded as `response_direction`.
    pub reference_direction: i32,
    /// What the ordinate is: mobility or receptance.
    pub ordinate: Ordinate,
    /// Frequencies \[Hz\], evenly spaced.
    pub frequencies_hz: &'a [f64],
    /// The FRF at each frequency \[m/s/N\] (mobility) or \[m/N\] (receptance).
    pub values: &'a [C64],
}

/// `value` in the Fortran/C `E` form with `decimals` digits after the point, right-aligned in
/// `width` characters: `-1.23456E+02`.
pub fn e_format(value: f64, width: usize, decimals: usize) -> String {
    let s = format!("{value:.decimals$e}");
    let (mant, exp) = s.split_once('e').unwrap_or((&s, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    let sign = if exp < 0 { '-' } else { '+' };
    format!("{:>width$}", format!("{mant}E{sign}{:02}", exp.abs()))
}

/// Printable ASCII only, at most 80 characters (UFF ID lines are 80A1).
pub(crate) fn id_line(s: &str) -> String {
    let t: String = s
        .chars()
        .map(|c| if c.is_ascii_graphic() || c == ' ' { c } else { '?' })
        .take(80)
        .collect();
    if t.trim().is_empty() {
        "NONE".into()
    } else {
        t
    }
}

/// Entity name field (10A1).
fn entity(s: &str) -> String {
    format!("{:<10}", id_line(s).chars().take(10).collect::<String>())
}

/// Start and step of an evenly spaced grid, checked against the E13.5 field.
pub fn even_grid(f: &[f64]) -> Result<(f64, f64), UffError> {
    if f.len() < 2 {
        return Err(UffError::TooFewPoints { count: f.len() });
    }
    let n = f.len();
    let start = f[0];
    let step = (f[n - 1] - f[0]) / (n - 1) as f64;
    let scale = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for (i, &v) in f.iter().enumerate() {
        let expected = start + i as f64 * step;
        if !v.is_finite() || (v - expected).abs() > 1e-10 * scale {
            return Err(UffError::Uneven {
                index: i,
                found: v,
                expected,
            });
        }
    }
    let fit = |what: &'static str, v: f64| -> Result<f64, UffError> {
        let w: f64 = e_format(v, 13, 5).trim().parse().unwrap_or(f64::NAN);
        if (w - v).abs() <= 1e-12 * v.abs().max(1e-300) || (v == 0.0 && w == 0.0) {
            Ok(w)
        } else {
            Err(UffError::NotRepresentable { what, value: v })
        }
    };
    if step <= 0.0 {
        return Err(UffError::Uneven {
            index: 1,
            found: f[1],
            expected: f[0],
        });
    }
    Ok((fit("start", start)?, fit("step", step)?))
}

/// One dataset 58 as text (with its delimiters).
pub fn dataset58(frf: &Frf58) -> Result<String, UffError> {
    if frf.frequencies_hz.len() != frf.values.len() {
        return Err(UffError::LengthMismatch {
            frequencies: frf.frequencies_hz.len(),
            values: frf.values.len(),
        });
    }
    let (start, step) = even_grid(frf.frequencies_hz)?;
    if let Some(index) = frf.values.iter().position(|v| !(v.re.is_finite() && v.im.is_finite())) {
        return Err(UffError::NonFinite { index });
    }
    let mut o = String::new();
    o.push_str("    -1\n    58\n");
    for l in [
        frf.description.as_str(),
        frf.id2.as_str(),
        frf.date.as_str(),
        "NONE",
        "NONE",
    ] {
        o.push_str(&format!("{:<80}\n", id_line(l)));
    }
    o.push_str(&format!(
        "{:5}{:10}{:5}{:10} {}{:10}{:4} {}{:10}{:4}\n",
        4,
        frf.function_id,
        1,
        0,
        entity("NONE"),
        frf.response_node,
        frf.response_direction,
        entity("NONE"),
        frf.reference_node,
        frf.reference_direction
    ));
    o.push_str(&format!(
        "{:10}{:10}{:10}{}{}{}\n",
        6,
        frf.values.len(),
        1,
        e_format(start, 13, 5),
        e_format(step, 13, 5),
        e_format(0.0, 13, 5)
    ));
    let axis = |kind: i32, len: i32, force: i32, label: &str, unit: &str| {
        format!("{kind:10}{len:5}{force:5}{:5} {label:<20} {unit:<20}\n", 0)
    };
    o.push_str(&axis(18, 0, 0, "Frequency", "Hz"));
    match frf.ordinate {
        Ordinate::Mobility => o.push_str(&axis(11, 1, 0, "Velocity", "m/s")),
        Ordinate::Receptance => o.push_str(&axis(8, 1, 0, "Displacement", "m")),
    }
    o.push_str(&axis(13, 0, 1, "Force", "N"));
    o.push_str(&axis(0, 0, 0, "NONE", "NONE"));
    let flat: Vec<f64> = frf.values.iter().flat_map(|v| [v.re, v.im]).collect();
    for chunk in flat.chunks(4) {
        for v in chunk {
            o.push_str(&e_format(*v, 20, 12));
        }
        o.push('\n');
    }
    o.push_str("    -1\n");
    Ok(o)
}

/// The direction code of a belt force or response direction in the tyre's cylindrical
/// coordinate system (module docs): radial 1, circumferential 2, axial 3.
pub fn belt_direction(c: Component) -> i32 {
    match c {
        Component::Radial => 1,
        Component::Circumferential => 2,
        Component::Axial => 3,
    }
}

/// The label of the tyre's cylindrical coordinate system in a belt mobility file.
const TYRE_CS: i32 = 2;

/// One FRF of a belt file ([`belt_frf_file`]): the response point on the belt and its
/// direction, with the values.
#[derive(Debug, Clone, PartialEq)]
pub struct BeltFrf<'a> {
    /// ID line 1: what the function is.
    pub description: String,
    /// Angle θ of the response point from the force \[deg\].
    pub theta_deg: f64,
    /// Axial position l of the response point \[m\].
    pub response_at_m: f64,
    /// Direction of the response.
    pub response: Component,
    /// What the ordinate is: mobility or receptance.
    pub ordinate: Ordinate,
    /// Frequencies \[Hz\], evenly spaced.
    pub frequencies_hz: &'a [f64],
    /// The FRF at each frequency.
    pub values: &'a [C64],
}

/// FRFs of a point force in direction `force` at the axial position `force_at_m` (θ = 0) on a
/// belt of radius `belt_radius_m`, as one Universal File with their geometry (module docs):
/// datasets 2420 and 2411 (node 1 the force point, node k + 1 the response point of the k-th
/// FRF) and one dataset 58 per FRF, with `id2` in ID line 2 and the creation `date` in ID
/// line 3.
pub fn belt_frf_file(
    belt_radius_m: f64,
    force: Component,
    force_at_m: f64,
    frfs: &[BeltFrf],
    id2: &str,
    date: &str,
) -> Result<String, UffError> {
    let tyre = CoordinateSystem {
        label: TYRE_CS,
        cylindrical: true,
        name: "tyre".into(),
        axes: [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]],
        origin: [0.0; 3],
    };
    let mut nodes = vec![Node {
        id: 1,
        xyz: [belt_radius_m, 0.0, force_at_m],
    }];
    nodes.extend(frfs.iter().enumerate().map(|(k, frf)| Node {
        id: k as i32 + 2,
        xyz: [belt_radius_m, frf.theta_deg, frf.response_at_m],
    }));
    let mut text = dataset2420("tyre", &tyre)?;
    text.push_str(&dataset2411_in(&nodes, TYRE_CS)?);
    for (k, frf) in frfs.iter().enumerate() {
        text.push_str(&dataset58(&Frf58 {
            description: frf.description.clone(),
            id2: id2.into(),
            date: date.into(),
            function_id: k as i32 + 1,
            response_node: k as i32 + 2,
            response_direction: belt_direction(frf.response),
            reference_node: 1,
            reference_direction: belt_direction(force),
            ordinate: frf.ordinate,
            frequencies_hz: frf.frequencies_hz,
            values: frf.values,
        })?);
    }
    Ok(text)
}

/// The transfer mobilities `rows` (one per angle of `theta_deg`, over `f_hz`) of `probe` on a
/// belt of radius `belt_radius_m` as one Universal File: the geometry (datasets 2420 and
/// 2411) and one dataset 58 per angle (module docs, [`belt_frf_file`]), with the creation
/// `date` in ID line 3.
pub fn belt_mobility_file<R: AsRef<[C64]>>(
    belt_radius_m: f64,
    probe: &Probe,
    theta_deg: &[f64],
    f_hz: &[f64],
    rows: &[R],
    date: &str,
) -> Result<String, UffError> {
    if rows.len() != theta_deg.len() {
        return Err(UffError::AngleCountMismatch {
            angles: theta_deg.len(),
            frfs: rows.len(),
        });
    }
    let frfs: Vec<BeltFrf> = theta_deg
        .iter()
        .zip(rows)
        .map(|(t, y)| BeltFrf {
            description: format!(
                "{:?} mobility at theta = {t} deg, l = {} m, force {:?} at l = {} m",
                probe.response, probe.response_at, probe.force, probe.force_at
            ),
            theta_deg: *t,
            response_at_m: probe.response_at,
            response: probe.response,
            ordinate: Ordinate::Mobility,
            frequencies_hz: f_hz,
            values: y.as_ref(),
        })
        .collect();
    belt_frf_file(
        belt_radius_m,
        probe.force,
        probe.force_at,
        &frfs,
        "tirevib belt mobility",
        date,
    )
}

/// Several datasets 58 in one file, written atomically.
pub fn write58(path: &std::path::Path, frfs: &[Frf58]) -> Result<(), super::OutputError> {
    let mut text = String::new();
    for f in frfs {
        text.push_str(&dataset58(f)?);
    }
    super::write_atomic(path, text.as_bytes())
}

/// The current UTC date and time as UFF's "DD-MMM-YY HH:MM:SS".
pub fn uff_date_now() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    uff_date(secs)
}

/// Seconds since 1970-01-01 UTC as "DD-MMM-YY HH:MM:SS".
pub fn uff_date(secs: u64) -> String {
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    // Civil date from days since the epoch (H. Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    const MONTHS: [&str; 12] = [
        "JAN", "FEB", "MAR", "APR", "MAY", "JUN", "JUL", "AUG", "SEP", "OCT", "NOV", "DEC",
    ];
    format!(
        "{:02}-{}-{:02} {:02}:{:02}:{:02}",
        d,
        MONTHS[(m - 1) as usize],
        y.rem_euclid(100),
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sdof(f: &[f64]) -> Vec<C64> {
        f.iter()
            .map(|&f| {
                let w = 2.0 * std::f64::consts::PI * f;
                C64::new(0.0, w) / C64::new(4.0e5 - 10.0 * w * w, 30.0 * w)
            })
            .collect()
    }

    /// A belt mobility file holds the geometry in the tyre's cylindrical system and reads back
    /// (`identify::uff`) as the same points: angles from the force node, positions, the
    /// right-handed direction codes and the values to the 13 digits of E20.12.
    #[test]
    fn belt_mobility_files_carry_their_geometry_and_read_back() {
        use crate::identify::uff::{read_mobility_uff, UffOptions};
        let f: Vec<f64> = (1..=6).map(|k| 20.0 * k as f64).collect();
        let theta = [10.0, 90.0, 200.0];
        let rows: Vec<Vec<C64>> = theta
            .iter()
            .map(|t| {
                sdof(&f)
                    .into_iter()
                    .map(|y| y * C64::from_polar(1.0, t / 50.0))
                    .collect()
            })
            .collect();
        for (force, response) in [
            (Component::Radial, Component::Circumferential),
            (Component::Axial, Component::Radial),
        ] {
            let probe = Probe {
                force,
                force_at: 0.02,
                response,
                response_at: -0.03,
            };
            let text = belt_mobility_file(0.3, &probe, &theta, &f, &rows, &uff_date(0)).unwrap();
            let lines: Vec<&str> = text.lines().collect();
            assert_eq!((lines[1], lines[4]), ("  2420", "         2         1         1"));
            assert_eq!(&lines[6][25..50], "   1.0000000000000000D+00", "local X = global Y");
            assert_eq!(&lines[7][50..75], "   1.0000000000000000D+00", "local Y = global Z");
            assert_eq!(&lines[8][..25], "   1.0000000000000000D+00", "local Z = global X");
            assert_eq!(lines[12], "  2411");
            assert_eq!(lines[13], "         1         2         2        11");
            assert_eq!(lines[19], "         4         2         2        11");
            let node4: Vec<f64> = (0..3)
                .map(|k| {
                    lines[20][25 * k..25 * (k + 1)]
                        .trim()
                        .replace('D', "E")
                        .parse()
                        .unwrap()
                })
                .collect();
            assert_eq!(node4, [0.3, 200.0, -0.03]);
            let r6: Vec<&str> = lines.iter().filter(|l| l.starts_with("    4")).copied().collect();
            assert_eq!(r6.len(), 3);
            assert_eq!(
                r6[2][41..55].split_whitespace().collect::<Vec<_>>(),
                ["4", &belt_direction(response).to_string()]
            );
            assert_eq!(
                r6[2][66..80].split_whitespace().collect::<Vec<_>>(),
                ["1", &belt_direction(force).to_string()]
            );
            let opts = UffOptions {
                axis: None,
                belt_radius_m: Some(0.3),
                belt_width_m: Some(0.2),
            };
            let points = read_mobility_uff(&text, "m.uff", &opts).unwrap();
            assert_eq!(points.len(), 3 * 6);
            for (p, (j, k)) in points.iter().zip((0..3).flat_map(|j| (0..6).map(move |k| (j, k)))) {
                assert_eq!((p.theta_deg, p.l_m, p.force_l_m, p.f_hz), (theta[j], -0.03, 0.02, f[k]));
                assert_eq!((p.force, p.response), (force, response));
                let y = rows[j][k];
                assert!((p.y - y).norm() <= 1e-12 * y.norm(), "{} vs {y}", p.y);
            }
        }
        let two = [rows[0].clone(), rows[1].clone()];
        let probe = Probe {
            force: Component::Radial,
            force_at: 0.0,
            response: Component::Radial,
            response_at: 0.0,
        };
        assert_eq!(
            belt_mobility_file(0.3, &probe, &theta, &f, &two, "").unwrap_err(),
            UffError::AngleCountMismatch { angles: 3, frfs: 2 }
        );
    }

    #[test]
    fn fortran_e_format() {
        assert_eq!(e_format(123.456, 13, 5), "  1.23456E+02");
        assert_eq!(e_format(-0.000123456789, 20, 12), " -1.234567890000E-04");
        assert_eq!(e_format(0.0, 13, 5), "  0.00000E+00");
        assert_eq!(e_format(-1e-300, 13, 5), "-1.00000E-300");
        assert_eq!(e_format(-1.5e100, 20, 12), "-1.500000000000E+100");
    }

    #[test]
    fn records_have_the_fixed_widths_of_the_format() {
        let f: Vec<f64> = (0..7).map(|k| 10.0 + 0.5 * k as f64).collect();
        let v = sdof(&f);
        let frf = Frf58 {
            description: "point mobility 0°".into(),
            id2: "test".into(),
            date: uff_date(0),
            function_id: 3,
            response_node: 1,
            response_direction: 3,
            reference_node: 1,
            reference_direction: -3,
            ordinate: Ordinate::Mobility,
            frequencies_hz: &f,
            values: &v,
        };
        let t = dataset58(&frf).unwrap();
        let lines: Vec<&str> = t.lines().collect();
        assert_eq!(lines[0], "    -1");
        assert_eq!(lines[1], "    58");
        assert_eq!(lines[2].trim_end(), "point mobility 0?");
        assert_eq!(lines[4].trim_end(), "01-JAN-70 00:00:00");
        let r6 = lines[7];
        assert_eq!(&r6[0..5], "    4");
        assert_eq!(r6[5..15].trim(), "3");
        assert_eq!(r6[41..51].trim(), "1");
        assert_eq!(r6[51..55].trim(), "3");
        assert_eq!(r6[76..80].trim(), "-3");
        let r7 = lines[8];
        assert_eq!(
            (r7[0..10].trim(), r7[10..20].trim(), r7[20..30].trim()),
            ("6", "7", "1")
        );
        assert_eq!(r7[30..43].trim().parse::<f64>().unwrap(), 10.0);
        assert_eq!(r7[43..56].trim().parse::<f64>().unwrap(), 0.5);
        assert_eq!(&lines[10][0..20], "        11    1    0");
        assert_eq!(&lines[11][0..20], "        13    0    1");
        // 14 numbers: three full lines of 4 and one of 2, each field 20 wide.
        assert_eq!(lines.len(), 13 + 4 + 1);
        assert_eq!(lines[13].len(), 80);
        assert_eq!(lines[16].len(), 40);
        let im0: f64 = lines[13][20..40].trim().parse().unwrap();
        assert!((im0 - v[0].im).abs() <= 1e-12 * v[0].im.abs());
        assert_eq!(*lines.last().unwrap(), "    -1");
    }

    #[test]
    fn grids_that_e13_5_cannot_hold_are_refused() {
        assert_eq!(even_grid(&[1.0, 1.5, 2.0]).unwrap(), (1.0, 0.5));
        let e = even_grid(&[0.0, 1.0 / 3.0, 2.0 / 3.0]).unwrap_err();
        assert!(matches!(e, UffError::NotRepresentable { what: "step", .. }), "{e}");
        assert!(matches!(
            even_grid(&[0.0, 1.0, 3.0]),
            Err(UffError::Uneven { index: 1, .. })
        ));
        assert!(matches!(even_grid(&[1.0]), Err(UffError::TooFewPoints { count: 1 })));
        let v = [C64::new(f64::NAN, 0.0), C64::new(0.0, 0.0)];
        let frf = Frf58 {
            description: String::new(),
            id2: String::new(),
            date: String::new(),
            function_id: 1,
            response_node: 1,
            response_direction: 3,
            reference_node: 1,
            reference_direction: 3,
            ordinate: Ordinate::Receptance,
            frequencies_hz: &[1.0, 2.0],
            values: &v,
        };
        assert_eq!(dataset58(&frf).unwrap_err(), UffError::NonFinite { index: 0 });
    }

    #[test]
    fn dates() {
        assert_eq!(uff_date(0), "01-JAN-70 00:00:00");
        // 2026-12-13 01:45:24 UTC.
        assert_eq!(uff_date(1_797_126_324), "13-DEC-26 01:45:24");
        assert_eq!(uff_date(951_782_400), "29-FEB-00 00:00:00");
    }
}
