//! Finite-element reference frequencies (CalculiX), embedded as data, and the comparison of the
//! models with them (issue 14: physics beyond the papers).
//!
//! Each case is a file `fe/cases/<name>.toml` of the repository: a tyre-file section (`[ring]`
//! or `[shell]`) with the model's parameters, and `[fe]` with the speeds, the number of modes
//! and two meshes. `fe/tirevib_fe.py` writes the CalculiX decks of a case (20-node bricks with a
//! centrifugal pre-stress step and `*COMPLEX FREQUENCY, CORIOLIS`), runs `ccx` and labels each
//! mode from its shape (n, parity, axial nodes, forward/backward, kind); the labelled tables
//! are `fe/results/<name>.csv`, both meshes in one file (the mesh-convergence evidence). All
//! frequencies are in the co-rotating frame (`f_rotating_hz` of the ring, `f_hz` of the
//! shell). Cases: `ring`, `shell` (the example shell at rest), `shell-foundation` (on a
//! foundation, 0–200 rad/s) and the thickness study [`THICKNESS_CASES`]. See the README's ring
//! and shell sections and "Finite-element checks" for the set-up and the agreement.

use crate::ring::{self, Direction, RingError, RingParams};
use crate::shell::{self, Kind, Parity, ShellError, ShellMode, ShellParams, Theory};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use thiserror::Error;

/// The embedded cases: (name, case file, result table).
const CASES: &[(&str, &str, &str)] = &[
    (
        "ring",
        include_str!("../../../fe/cases/ring.toml"),
        include_str!("../../../fe/results/ring.csv"),
    ),
    (
        "shell",
        include_str!("../../../fe/cases/shell.toml"),
        include_str!("../../../fe/results/shell.csv"),
    ),
    (
        "shell-foundation",
        include_str!("../../../fe/cases/shell-foundation.toml"),
        include_str!("../../../fe/results/shell-foundation.csv"),
    ),
    (
        "shell-thin",
        include_str!("../../../fe/cases/shell-thin.toml"),
        include_str!("../../../fe/results/shell-thin.csv"),
    ),
    (
        "shell-thick",
        include_str!("../../../fe/cases/shell-thick.toml"),
        include_str!("../../../fe/results/shell-thick.csv"),
    ),
    (
        "shell-thicker",
        include_str!("../../../fe/cases/shell-thicker.toml"),
        include_str!("../../../fe/results/shell-thicker.csv"),
    ),
];

/// The shell cases at rest of the thickness study, thinnest first: the example shell of Table 2
/// with h/a = 0.005, 0.02 (the example itself), 0.05 and 0.1.
pub const THICKNESS_CASES: &[&str] = &["shell-thin", "shell", "shell-thick", "shell-thicker"];

/// Failures of the reference data.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum FeError {
    /// No such case.
    #[error("unknown FE case '{name}'; available: {available}")]
    UnknownCase {
        /// The name asked for.
        name: String,
        /// The embedded case names, comma-separated.
        available: String,
    },
    /// A case file or result table does not parse.
    #[error("FE case '{case}': {message}")]
    Parse {
        /// The case name.
        case: String,
        /// The parser's or validator's message.
        message: String,
    },
    /// The case has no section for the requested model.
    #[error("FE case '{case}' has no [{section}] section")]
    MissingSection {
        /// The case name.
        case: String,
        /// The missing section (`ring` or `shell`).
        section: &'static str,
    },
    /// The FE table (or a model) has no mode where the comparison expects exactly one.
    #[error("FE case '{case}': {count} modes for {what} (expected one)")]
    Unmatched {
        /// The case name.
        case: String,
        /// The mode looked for (n, direction, speed and mesh or model).
        what: String,
        /// How many modes matched.
        count: usize,
    },
    /// The ring model failed.
    #[error(transparent)]
    Ring(#[from] RingError),
    /// The shell model failed.
    #[error(transparent)]
    Shell(#[from] ShellError),
}

/// The `[fe]` section of a case file.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct FeSetup {
    /// Axial width of a solid ring \[m\] (rings only; a shell has its own length).
    #[serde(default)]
    pub length: Option<f64>,
    /// Poisson's ratio of a solid ring (rings only).
    #[serde(default)]
    pub poisson_ratio: Option<f64>,
    /// Element type: `C3D20R` (20-node bricks, the default) or `S8R` (8-node shells, one
    /// element through the thickness).
    #[serde(default)]
    pub element: Option<String>,
    /// Speeds Ω \[rad/s\] of the result table.
    pub speeds: Vec<f64>,
    /// Number of modes requested from CalculiX per run.
    pub modes: u32,
    /// Mesh name → elements (around, through the thickness, along the axis).
    pub meshes: BTreeMap<String, [u32; 3]>,
}

/// A case: its name, description, model parameters and FE set-up.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct FeCase {
    /// Display name (`fe ring`); the case is looked up by its file stem.
    pub name: String,
    /// What the case tests, free text.
    #[serde(default)]
    pub description: Option<String>,
    /// The ring model's parameters (`[ring]`), for a ring case.
    #[serde(default)]
    pub ring: Option<RingParams>,
    /// The shell model's parameters (`[shell]`), for a shell case.
    #[serde(default)]
    pub shell: Option<ShellParams>,
    /// The FE set-up (`[fe]`).
    pub fe: FeSetup,
}

/// One mode of a result table, labelled from its FE shape by `fe/tirevib_fe.py`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
pub struct FeMode {
    /// The case name.
    pub case: String,
    /// Mesh name (see [`FeSetup::meshes`]).
    pub mesh: String,
    /// Speed Ω \[rad/s\].
    pub speed_rad_s: f64,
    /// Mode number in the CalculiX output.
    pub mode: u32,
    /// Rotating-frame frequency \[Hz\].
    pub f_hz: f64,
    /// Dominant circumferential wave number.
    pub n: u32,
    /// `symmetric` or `antisymmetric` (W even or odd in x).
    pub parity: String,
    /// Sign changes of the radial amplitude along x.
    pub axial_nodes: u32,
    /// `forward`, `backward` (relative to the spin) or `standing` (at rest, and n = 0).
    pub direction: String,
    /// `bending`, `in-plane` or `rigid` (as the shell model's `kind`).
    pub kind: String,
    /// Kinetic-energy share of u (axial) in the dominant harmonic (dimensionless).
    pub u_share: f64,
    /// Kinetic-energy share of v (circumferential) in the dominant harmonic (dimensionless).
    pub v_share: f64,
    /// Kinetic-energy share of w (radial) in the dominant harmonic (dimensionless).
    pub w_share: f64,
    /// Share of the kinetic energy in the dominant harmonic n.
    pub purity: f64,
    /// |A − B|/(A + B) of the e^{+inθ} and e^{−inθ} energies: 1 for a travelling wave.
    pub travelling: f64,
}

/// Names of the embedded cases.
pub fn case_names() -> Vec<&'static str> {
    CASES.iter().map(|c| c.0).collect()
}

fn entry(name: &str) -> Result<&'static (&'static str, &'static str, &'static str), FeError> {
    CASES.iter().find(|c| c.0 == name).ok_or_else(|| FeError::UnknownCase {
        name: name.to_string(),
        available: case_names().join(", "),
    })
}

/// The case file of `name`, parsed and validated.
pub fn case(name: &str) -> Result<FeCase, FeError> {
    let (_, text, _) = entry(name)?;
    let parse = |message: String| FeError::Parse {
        case: name.to_string(),
        message,
    };
    let c: FeCase = toml::from_str(text).map_err(|e| parse(e.to_string()))?;
    if let Some(r) = &c.ring {
        r.validate().map_err(|e| parse(e.to_string()))?;
    }
    if let Some(s) = &c.shell {
        s.validate().map_err(|e| parse(e.to_string()))?;
    }
    Ok(c)
}

/// Every mode of the result table of `name` (both meshes, every speed).
pub fn modes(name: &str) -> Result<Vec<FeMode>, FeError> {
    let (_, _, table) = entry(name)?;
    csv::Reader::from_reader(table.as_bytes())
        .deserialize()
        .collect::<Result<Vec<FeMode>, _>>()
        .map_err(|e| FeError::Parse {
            case: name.to_string(),
            message: e.to_string(),
        })
}

/// The mesh names of a case, coarsest first (by element count).
pub fn meshes(c: &FeCase) -> Vec<String> {
    let mut m: Vec<(&String, u64)> =
        c.fe.meshes
            .iter()
            .map(|(k, v)| (k, v.iter().map(|&x| x as u64).product()))
            .collect();
    m.sort_by_key(|(_, size)| *size);
    m.into_iter().map(|(k, _)| k.clone()).collect()
}

/// One ring mode: FE (both meshes) against the ring models, paper form and with the spin
/// tension. Frequencies in the rotating frame \[Hz\].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RingComparison {
    /// Circumferential wave number.
    pub n: u32,
    /// Speed Ω \[rad/s\].
    pub speed_rad_s: f64,
    /// `forward`, `backward` or `standing`.
    pub direction: String,
    /// FE, finest mesh.
    pub fe_hz: f64,
    /// FE, coarsest mesh.
    pub fe_coarse_hz: f64,
    /// Eq (40) as printed (inextensible).
    pub paper_inextensible_hz: f64,
    /// Eqs (18)–(19) as printed (extensible, bending branch).
    pub paper_extensible_hz: f64,
    /// Inextensible with the spin tension.
    pub tension_inextensible_hz: f64,
    /// Extensible with the spin tension.
    pub tension_extensible_hz: f64,
}

impl RingComparison {
    /// (model − FE)/FE of the four model columns: paper inextensible, paper extensible,
    /// tension inextensible, tension extensible.
    pub fn errors(&self) -> [f64; 4] {
        [
            self.paper_inextensible_hz,
            self.paper_extensible_hz,
            self.tension_inextensible_hz,
            self.tension_extensible_hz,
        ]
        .map(|f| f / self.fe_hz - 1.0)
    }
}

/// The in-plane bending modes n = `ns` of a ring case at every FE speed, against the models.
/// Each (speed, n, direction) must have exactly one symmetric bending mode in the FE table of
/// each mesh (the at-rest pair is one standing mode listed twice: the first is taken).
pub fn ring_comparison(name: &str, ns: &[u32]) -> Result<Vec<RingComparison>, FeError> {
    let c = case(name)?;
    let paper = c.ring.ok_or(FeError::MissingSection {
        case: name.to_string(),
        section: "ring",
    })?;
    let paper = paper.with_spin_tension(false);
    let tension = paper.with_spin_tension(true);
    let table = modes(name)?;
    let mesh_names = meshes(&c);
    let (coarse, fine) = (&mesh_names[0], &mesh_names[mesh_names.len() - 1]);
    let mut out = Vec::new();
    for &speed in &c.fe.speeds {
        for &n in ns {
            let settings = ring::RingSettings::default()
                .n([n])
                .and_then(|s| s.speeds_rad_s(&[speed]))
                .map_err(RingError::from)?;
            let model = |p: &RingParams| ring::modes(p, &settings);
            let (mp, mt) = (model(&paper)?, model(&tension)?);
            let dirs: &[&str] = if speed == 0.0 {
                &["standing"]
            } else {
                &["forward", "backward"]
            };
            for &dir in dirs {
                let fe = |mesh: &str| -> Result<f64, FeError> {
                    let hits: Vec<&FeMode> = table
                        .iter()
                        .filter(|m| {
                            m.mesh == mesh
                                && m.speed_rad_s == speed
                                && m.n == n
                                && m.direction == dir
                                && m.kind == "bending"
                                && m.parity == "symmetric"
                        })
                        .collect();
                    // At rest the cos/sin pair is degenerate: two equal rows.
                    let distinct = if speed == 0.0 {
                        hits.len().div_ceil(2)
                    } else {
                        hits.len()
                    };
                    if distinct != 1 {
                        return Err(FeError::Unmatched {
                            case: name.to_string(),
                            what: format!("n = {n}, {dir}, {speed} rad/s, mesh {mesh}"),
                            count: hits.len(),
                        });
                    }
                    Ok(hits[0].f_hz)
                };
                let want = if dir == "backward" {
                    Direction::Backward
                } else {
                    Direction::Forward
                };
                let pick = |res: &ring::RingModes, model: &str| -> Result<f64, FeError> {
                    res.modes
                        .iter()
                        .find(|m| m.model == model && m.branch == "bending" && (speed == 0.0 || m.direction == want))
                        .map(|m| m.f_rotating_hz)
                        .ok_or_else(|| FeError::Unmatched {
                            case: name.to_string(),
                            what: format!("the {model} ring model, n = {n}, {dir}, {speed} rad/s"),
                            count: 0,
                        })
                };
                out.push(RingComparison {
                    n,
                    speed_rad_s: speed,
                    direction: dir.to_string(),
                    fe_hz: fe(fine)?,
                    fe_coarse_hz: fe(coarse)?,
                    paper_inextensible_hz: pick(&mp, "inextensible")?,
                    paper_extensible_hz: pick(&mp, "extensible")?,
                    tension_inextensible_hz: pick(&mt, "inextensible")?,
                    tension_extensible_hz: pick(&mt, "extensible")?,
                });
            }
        }
    }
    Ok(out)
}

/// One bending mode of a shell case: FE (both meshes) against the shell in the paper's theory
/// and in Sanders–Koiter's. Frequencies \[Hz\], in the rotating frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShellComparison {
    /// Circumferential wave number.
    pub n: u32,
    /// Speed Ω \[rad/s\].
    pub speed_rad_s: f64,
    /// `forward`, `backward` (relative to the spin) or `standing` (at rest, and n = 0).
    pub direction: String,
    /// `symmetric` or `antisymmetric` about the mid-plane x = 0.
    pub parity: String,
    /// Nodes of the radial profile W(x) along the axis in FE.
    pub axial_nodes: u32,
    /// The model's axial index m = axial nodes − 1 (−1 Rayleigh, 0 Love, …).
    pub m: i32,
    /// FE, finest mesh.
    pub fe_hz: f64,
    /// FE, coarsest mesh.
    pub fe_coarse_hz: f64,
    /// The paper's shell theory (Love-type twist).
    pub paper_hz: f64,
    /// Sanders–Koiter theory.
    pub sanders_hz: f64,
}

impl ShellComparison {
    /// (model − FE)/FE of the paper's theory and of Sanders–Koiter's.
    pub fn errors(&self) -> [f64; 2] {
        [self.paper_hz, self.sanders_hz].map(|f| f / self.fe_hz - 1.0)
    }
}

/// Purity (share of the kinetic energy in one harmonic) below which an FE mode's label is not
/// trusted for a comparison.
pub const CLEAN_PURITY: f64 = 0.9;

/// Travelling share (|A − B|/(A + B) of the e^{±inθ} energies) below which the direction label
/// of a rotating FE mode with n ≥ 1 is not trusted for a comparison.
pub const CLEAN_TRAVELLING: f64 = 0.9;

/// The bending modes n ≥ `n_min` up to `fmax_hz` (rotating frame) of the shell case `name` at
/// every FE speed against both shell theories, one row per (speed, n, direction, parity, axial nodes),
/// in the FE table's order (by speed, then frequency). FE modes are those of the finest mesh
/// labelled `bending` with purity ≥ [`CLEAN_PURITY`] (the cos/sin pair of every n ≥ 1 at rest
/// is listed once) and, when rotating and n ≥ 1, travelling ≥ [`CLEAN_TRAVELLING`]; each must
/// have exactly one mode of the same n, direction, parity and m in each theory and a clean
/// counterpart in the coarsest mesh.
pub fn shell_comparison(name: &str, n_min: u32, fmax_hz: f64) -> Result<Vec<ShellComparison>, FeError> {
    let c = case(name)?;
    let paper = c.shell.ok_or(FeError::MissingSection {
        case: name.to_string(),
        section: "shell",
    })?;
    let sanders = paper.with_theory(Theory::Sanders);
    let table = modes(name)?;
    let mesh_names = meshes(&c);
    let (coarse, fine) = (&mesh_names[0], &mesh_names[mesh_names.len() - 1]);
    fn key(m: &FeMode) -> (u32, &str, &str, u32) {
        (m.n, &m.direction, &m.parity, m.axial_nodes)
    }
    let clean = |mesh: &str, speed: f64, fmax: f64| -> Vec<&FeMode> {
        let mut out: Vec<&FeMode> = Vec::new();
        for m in &table {
            let travelling = speed == 0.0 || m.n == 0 || m.travelling >= CLEAN_TRAVELLING;
            if m.mesh != mesh
                || m.n < n_min
                || m.speed_rad_s != speed
                || m.kind != "bending"
                || m.f_hz > fmax
                || m.purity < CLEAN_PURITY
                || !travelling
            {
                continue;
            }
            if !out.iter().any(|o| key(o) == key(m)) {
                out.push(m);
            }
        }
        out
    };
    let mut out = Vec::new();
    for &speed in &c.fe.speeds {
        let rows = clean(fine, speed, fmax_hz);
        // The coarse mesh's modes slightly above fmax_hz may be the fine mesh's below it.
        let coarse_rows = clean(coarse, speed, 1.1 * fmax_hz);
        let n_max = rows.iter().map(|m| m.n).max().unwrap_or(0);
        let ns: Vec<u32> = (0..=n_max).collect();
        let f_model = 1.25 * fmax_hz;
        let in_paper = shell::spectrum(&paper, &ns, speed, f_model)?;
        let in_sanders = shell::spectrum(&sanders, &ns, speed, f_model)?;
        for f in rows {
            let m = f.axial_nodes as i32 - 1;
            let parity = if f.parity == "symmetric" {
                Parity::Symmetric
            } else {
                Parity::Antisymmetric
            };
            let what = |theory: &str| {
                format!(
                    "the {theory} shell, n = {}, m = {m}, {}, {}, {speed} rad/s",
                    f.n, f.parity, f.direction
                )
            };
            let pick = |modes: &[ShellMode], theory: &str| -> Result<f64, FeError> {
                let hits: Vec<&ShellMode> = modes
                    .iter()
                    .filter(|x| {
                        x.n == f.n
                            && x.m == m
                            && x.parity == parity
                            && x.kind == Kind::Bending
                            && x.direction.to_string() == f.direction
                    })
                    .collect();
                match hits.as_slice() {
                    [one] => Ok(one.f_hz),
                    _ => Err(FeError::Unmatched {
                        case: name.to_string(),
                        what: what(theory),
                        count: hits.len(),
                    }),
                }
            };
            let fe_coarse_hz = coarse_rows
                .iter()
                .find(|c| key(c) == key(f))
                .map(|c| c.f_hz)
                .ok_or_else(|| FeError::Unmatched {
                    case: name.to_string(),
                    what: format!(
                        "n = {}, {}, {}, {} axial nodes, {speed} rad/s, mesh {coarse}",
                        f.n, f.direction, f.parity, f.axial_nodes
                    ),
                    count: 0,
                })?;
            out.push(ShellComparison {
                n: f.n,
                speed_rad_s: speed,
                direction: f.direction.clone(),
                parity: f.parity.clone(),
                axial_nodes: f.axial_nodes,
                m,
                fe_hz: f.f_hz,
                fe_coarse_hz,
                paper_hz: pick(&in_paper, "paper")?,
                sanders_hz: pick(&in_sanders, "Sanders")?,
            });
        }
    }
    Ok(out)
}

/// One bending mode (n, m) at rest of a case of the thickness study: FE against both theories.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ThicknessComparison {
    /// The case name.
    pub case: String,
    /// Thickness over mid-surface radius h/a.
    pub h_over_a: f64,
    /// Circumferential wave number.
    pub n: u32,
    /// The model's axial index (−1 Rayleigh, 0 Love, 1, …).
    pub m: i32,
    /// FE, finest mesh \[Hz\].
    pub fe_hz: f64,
    /// FE, coarsest mesh \[Hz\].
    pub fe_coarse_hz: f64,
    /// The paper's shell theory \[Hz\].
    pub paper_hz: f64,
    /// Sanders–Koiter theory \[Hz\].
    pub sanders_hz: f64,
}

impl ThicknessComparison {
    /// (model − FE)/FE of the paper's theory and of Sanders–Koiter's.
    pub fn errors(&self) -> [f64; 2] {
        [self.paper_hz, self.sanders_hz].map(|f| f / self.fe_hz - 1.0)
    }
}

/// The modes `pairs` (n, m) of every case of [`THICKNESS_CASES`] at rest, against both theories
/// (as [`shell_comparison`] of each case from the lowest n of `pairs` up to just above the highest
/// of these modes in FE), in
/// the order case, then `pairs`. Each pair must be in every case.
pub fn thickness_study(pairs: &[(u32, i32)]) -> Result<Vec<ThicknessComparison>, FeError> {
    let mut out = Vec::new();
    for &name in THICKNESS_CASES {
        let c = case(name)?;
        let shell = c.shell.ok_or(FeError::MissingSection {
            case: name.to_string(),
            section: "shell",
        })?;
        let wanted = |n: u32, axial_nodes: u32| pairs.contains(&(n, axial_nodes as i32 - 1));
        let fine = meshes(&c).pop().unwrap_or_default();
        let fmax = modes(name)?
            .iter()
            .filter(|m| m.mesh == fine && m.kind == "bending" && m.purity >= CLEAN_PURITY && wanted(m.n, m.axial_nodes))
            .map(|m| m.f_hz)
            .fold(0.0, f64::max);
        let n_min = pairs.iter().map(|p| p.0).min().unwrap_or(0);
        let rows = shell_comparison(name, n_min, 1.001 * fmax)?;
        for &(n, m) in pairs {
            let row = rows
                .iter()
                .find(|r| r.n == n && r.m == m)
                .ok_or_else(|| FeError::Unmatched {
                    case: name.to_string(),
                    what: format!("n = {n}, m = {m} at rest in FE"),
                    count: 0,
                })?;
            out.push(ThicknessComparison {
                case: name.to_string(),
                h_over_a: shell.thickness / shell.radius,
                n,
                m,
                fe_hz: row.fe_hz,
                fe_coarse_hz: row.fe_coarse_hz,
                paper_hz: row.paper_hz,
                sanders_hz: row.sanders_hz,
            });
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_cases_parse_and_unknown_names_are_errors() {
        for name in case_names() {
            let c = case(name).unwrap();
            assert_eq!(c.fe.meshes.len(), 2, "{name}: two meshes");
            let m = modes(name).unwrap();
            assert!(m.iter().all(|r| r.case == name && c.fe.meshes.contains_key(&r.mesh)));
            for mesh in c.fe.meshes.keys() {
                for &s in &c.fe.speeds {
                    assert!(
                        m.iter().any(|r| &r.mesh == mesh && r.speed_rad_s == s),
                        "{name} {mesh} {s}"
                    );
                }
            }
        }
        let e = case("nope").unwrap_err().to_string();
        assert!(e.contains("unknown FE case 'nope'") && e.contains("ring"), "{e}");
    }
}
