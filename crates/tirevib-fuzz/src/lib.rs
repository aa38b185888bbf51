//! The bodies of tirevib's fuzz targets (issue 13): one function per target, taking the
//! fuzzer's bytes. The libFuzzer targets in `fuzz/fuzz_targets/` (run by `cargo fuzz`) call
//! them, and this crate's tests replay the committed corpus `fuzz/corpus/TARGET/` and a short
//! seeded mutation run through them, so CI checks every corpus entry without building the
//! instrumented binaries.
//!
//! Each target panics (a fuzzer finding) when tirevib breaks its contract for the input:
//! - a panic or abort inside tirevib (also `capacity overflow`, index out of range);
//! - an error whose message is empty or spans several lines (the command line prints one);
//! - a result holding NaN or infinity (`output::finite::check`);
//! - a valid tyre that does not survive a round trip through its TOML text;
//! - measured values read from a file that are NaN or infinite.
//!
//! Hangs and memory blow-ups are caught by the runner: libFuzzer's `-timeout` and
//! `-rss_limit_mb`/`-malloc_limit_mb`, and the watchdog of the corpus replay test.
//!
//! The model targets start from a built-in preset and overwrite its numbers with values over
//! many orders of magnitude (and NaN, infinities, subnormals, the physical bounds and their
//! neighbours), so most inputs are tyres that pass validation with extreme values. Settings
//! (wave numbers, speeds, f_max) stay inside the command line's option ranges, and the work of
//! a request is bounded like `--max-work` does, with smaller limits ([`SHELL_WORK_LIMIT`],
//! [`ROLLING_FMAX_HZ`], a few belt solves) so that one input takes milliseconds.

pub mod bytes;
pub mod harness;

use bytes::Bytes;
use serde::Serialize;
use std::fmt::Display;
use tirevib::belt::{self, sweep::Probe, BeltModel, Component, SidewallForm};
use tirevib::identify::uff::{self, UffOptions};
use tirevib::input::{fields, Named};
use tirevib::ring::{self, RingModel, RingSettings};
use tirevib::rolling::{self, frequency, special, unloaded};
use tirevib::shell::{self, EdgeConditions, ModeShape, ShellSettings};
use tirevib::tyre::{self, Tyre};

/// Scan points of one shell input (wave numbers × speeds × grid points, the units of
/// `--max-work`; the command line allows 1e7): one input takes a few milliseconds at most.
pub const SHELL_WORK_LIMIT: f64 = 3000.0;

/// Highest f_max of the rolling target \[Hz\] (the command line allows 5000): at most 803
/// frequency-function evaluations per input.
pub const ROLLING_FMAX_HZ: f64 = 400.0;

/// The body of a target.
pub type Target = fn(&[u8]);

/// Every target: its name (the folder of its corpus) and its body.
pub const TARGETS: &[(&str, Target)] = &[
    ("tyre_toml", tyre_toml),
    ("ring", ring),
    ("shell", shell),
    ("belt", belt),
    ("rolling", rolling),
    ("identify_csv", identify_csv),
    ("uff", uff),
];

/// The target of this name.
pub fn target(name: &str) -> Option<Target> {
    TARGETS.iter().find(|(n, _)| *n == name).map(|(_, f)| *f)
}

static TRACE: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Print what each target decodes from its input (tyre file, settings, calls) on stderr: for
/// triaging a finding (`cargo run --release -p tirevib-fuzz --example decode -- TARGET FILE`).
pub fn set_trace(on: bool) {
    TRACE.store(on, std::sync::atomic::Ordering::Relaxed);
}

macro_rules! trace {
    ($($t:tt)*) => {
        if TRACE.load(std::sync::atomic::Ordering::Relaxed) {
            eprintln!($($t)*);
        }
    };
}

/// An error must say something, on one line.
fn one_line(what: &str, e: &impl Display) {
    let m = e.to_string();
    assert!(!m.trim().is_empty(), "{what}: empty error message");
    // (The command line also escapes control characters such as a carriage return echoed from
    // the input; line breaks the library folds itself.)
    assert!(!m.contains('\n'), "{what}: error message of several lines: {m:?}");
}

/// A result must hold finite numbers only.
fn finite<T: Serialize + ?Sized + std::fmt::Debug>(what: &str, v: &T) {
    if let Err(e) = tirevib::output::finite::check(v) {
        panic!("{what}: {e} in a result: {v:?}");
    }
}

/// A model call ends in a finite result or a one-line error.
fn outcome<T: Serialize + std::fmt::Debug, E: Display>(what: &str, r: Result<T, E>) -> Option<T> {
    match r {
        Ok(v) => {
            trace!("{what}: ok");
            finite(what, &v);
            Some(v)
        }
        Err(e) => {
            trace!("{what}: error: {e}");
            one_line(what, &e);
            None
        }
    }
}

/// Tyre files: arbitrary text through the TOML parser and validation. A tyre that passes
/// must write itself back to TOML and parse again to the same tyre.
pub fn tyre_toml(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match Tyre::from_toml(text, "fuzz.toml") {
        Err(e) => one_line("Tyre::from_toml", &e),
        Ok(t) => {
            t.validate().expect("a parsed tyre is valid");
            let again = toml::to_string(&t).expect("a valid tyre serialises to TOML");
            let back = Tyre::from_toml(&again, "fuzz.toml")
                .unwrap_or_else(|e| panic!("a valid tyre written back does not parse: {e}\n{again}"));
            assert_eq!(back, t, "round trip through TOML changed the tyre:\n{again}");
        }
    }
}

/// A preset with every number, flag and name of its sections replaced from the bytes, written
/// as TOML and read back with validation (as `--tire FILE` does).
pub fn mutated_preset(name: &str, b: &mut Bytes) -> Result<Tyre, tyre::InputError> {
    let t = tyre::preset(name).expect("built-in preset").tyre;
    let mut table = toml::Table::try_from(&t).expect("a preset serialises");
    // Sorted, so the meaning of the bytes does not depend on the map's order.
    let mut sections: Vec<String> = table.keys().cloned().collect();
    sections.sort();
    for sec in &sections {
        let Some(toml::Value::Table(section)) = table.get_mut(sec) else {
            continue;
        };
        let mut keys: Vec<String> = section.keys().cloned().collect();
        keys.sort();
        for key in &keys {
            let val = section.get_mut(key).expect("listed key");
            match val {
                toml::Value::Float(x) => {
                    let f = fields::field(&format!("{sec}.{key}"));
                    *x = b.field_value(*x, f.and_then(|f| f.min_abs), f.and_then(|f| f.max_abs));
                }
                toml::Value::Boolean(x) if b.u8() >= 192 => *x = !*x,
                toml::Value::String(s) if b.u8() >= 192 => {
                    let mut names: Vec<&str> = match key.as_str() {
                        "edge_conditions" => names_of::<EdgeConditions>(),
                        "form" => names_of::<SidewallForm>(),
                        _ => vec![],
                    };
                    names.push("bogus");
                    *s = b.pick(&names).to_string();
                }
                _ => {}
            }
        }
        // Optional fields the preset leaves out (the belt's circumferential tension).
        for f in fields::FIELDS {
            let Some((s, key)) = f.key.split_once('.') else {
                continue;
            };
            if s == sec.as_str() && !section.contains_key(key) && b.u8() >= 192 {
                let x = b.field_value(0.0, f.min_abs, f.max_abs);
                section.insert(key.into(), toml::Value::Float(x));
            }
        }
    }
    // A flag absent from the preset (written only when true).
    if let Some(toml::Value::Table(r)) = table.get_mut("ring") {
        if !r.contains_key("spin_tension") && b.u8() >= 192 {
            r.insert("spin_tension".into(), toml::Value::Boolean(true));
        }
    }
    let text = toml::to_string(&table).expect("a table serialises");
    trace!("tyre file:\n{text}");
    Tyre::from_toml(&text, "fuzz.toml")
}

fn names_of<T: Named>() -> Vec<&'static str> {
    T::VARIANTS.iter().map(|(n, _)| *n).collect()
}

/// The tyre of a model target, or `None` when validation refused it (with a one-line error).
fn model_tyre(presets: &[&str], b: &mut Bytes) -> Option<Tyre> {
    let name = b.pick(presets);
    match mutated_preset(name, b) {
        Ok(t) => Some(t),
        Err(e) => {
            trace!("tyre validation: {e}");
            one_line("tyre validation", &e);
            None
        }
    }
}

/// The ring: `ring::modes` (both models), `critical_speeds` and `shape`, as
/// `tirevib ring modes / critical-speeds / shape`.
pub fn ring(data: &[u8]) {
    let mut b = Bytes::new(data);
    let Some(t) = model_tyre(&["ring-wrangler", "ring-nafems-steel"], &mut b) else {
        return;
    };
    let p = *t.ring().expect("ring preset");
    let ns: Vec<u32> = (0..1 + b.below(4)).map(|_| b.wave_number(40, 10_000)).collect();
    let speeds: Vec<f64> = (0..1 + b.below(3)).map(|_| b.symmetric(1e5)).collect();
    let model = b.pick(&[RingModel::Both, RingModel::Inextensible, RingModel::Extensible]);
    trace!("ring::modes ns = {ns:?} speeds = {speeds:?} model = {model:?}");
    let settings = RingSettings::default()
        .n(ns.iter().copied())
        .and_then(|s| s.speeds_rad_s(&speeds));
    if let Some(settings) = checked("RingSettings", settings) {
        let settings = settings.model(model);
        outcome("ring::modes", ring::modes(&p, &settings));
        finite("ring::critical_speeds", &ring::critical_speeds(&p, &settings));
    }
    let time = b.symmetric(1e6);
    let points = b.below(200);
    trace!(
        "ring::shape s = {} speed = {} t = {time} points = {points}",
        ns[0],
        speeds[0]
    );
    let shape = ring::ShapeSettings::default()
        .n(ns[0])
        .speed_rad_s(speeds[0])
        .and_then(|s| s.time_s(time))
        .and_then(|s| s.points(points));
    if let Some(shape) = checked("ring::ShapeSettings", shape) {
        outcome("ring::shape", ring::shape(&p, &shape));
    }
}

/// Settings refused by their builder: a one-line input error.
fn checked<T>(what: &str, r: Result<T, tirevib::input::InputError>) -> Option<T> {
    match r {
        Ok(v) => Some(v),
        Err(e) => {
            trace!("{what}: error: {e}");
            one_line(what, &e);
            None
        }
    }
}

/// The free-edge shell: `shell::spectrum` at one speed or `shell::campbell` over two, and the
/// shape of the first mode found, as `tirevib shell modes / campbell / shape`.
pub fn shell(data: &[u8]) {
    let mut b = Bytes::new(data);
    let Some(t) = model_tyre(&["shell-example"], &mut b) else {
        return;
    };
    let p = *t.shell().expect("shell preset");
    let ns: Vec<u32> = (0..1 + b.below(3)).map(|_| b.wave_number(24, 400)).collect();
    let speeds: Vec<f64> = (0..1 + b.below(2)).map(|_| b.symmetric(1e4)).collect();
    let fmax = b.log_range(1e-3, 1e6);
    let work: f64 = speeds.iter().map(|&s| shell::scan_points(&p, s, fmax)).sum::<f64>() * ns.len() as f64;
    trace!("shell ns = {ns:?} speeds = {speeds:?} fmax = {fmax} Hz: {work} scan points");
    // (NaN when a parameter makes the grid meaningless: the library refuses that itself.)
    if work.is_nan() || work > SHELL_WORK_LIMIT {
        return;
    }
    let modes = if speeds.len() == 2 {
        let settings = ShellSettings::default()
            .n(ns.iter().copied())
            .and_then(|s| s.speeds_rad_s(&speeds))
            .and_then(|s| s.fmax_hz(fmax));
        if let Some(settings) = checked("ShellSettings", settings) {
            outcome("shell::campbell", shell::campbell(&p, &settings));
        }
        outcome("shell::spectrum", shell::spectrum(&p, &ns, speeds[1], fmax))
    } else {
        outcome("shell::spectrum", shell::spectrum(&p, &ns, speeds[0], fmax))
    };
    if let Some(m) = modes.and_then(|m| m.first().cloned()) {
        if let Some(shape) = outcome(
            "shell::ModeShape::new",
            ModeShape::new(&p, m.n, m.parity, m.speed_rad_s, m.omega_rad_s).map(Wrap),
        ) {
            let points = 1 + b.below(64);
            finite("ModeShape::sample", &shape.0.sample(points));
            finite("ModeShape::edge_residual", &shape.0.edge_residual());
            let e = shape.0.energy_shares();
            finite(
                "ModeShape::energy_shares",
                &(e.kinetic, e.bending, e.strain_per_kinetic),
            );
        }
    }
}

/// A result without `Serialize` passed through [`outcome`] (its parts are checked apart).
#[derive(Debug)]
struct Wrap<T>(T);

impl<T> Serialize for Wrap<T> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_unit()
    }
}

/// The belt + sidewall model: a small frequency–wavenumber map (`belt::sweep::map`) for a
/// force and response anywhere on the belt, and the closed forms, as `tirevib belt map` and
/// `tirevib belt closed-form` (see there for what is checked of the closed forms).
pub fn belt(data: &[u8]) {
    let mut b = Bytes::new(data);
    let presets = ["wrangler-fig13", "wrangler-fig9", "wrangler-fig10", "wrangler-fig12"];
    let Some(t) = model_tyre(&presets, &mut b) else {
        return;
    };
    let (bp, sw) = t.belt().expect("belt preset");
    let (bp, sw) = (*bp, *sw);
    let speed = b.symmetric(1e4);
    let Some(model) = outcome("BeltModel::new", BeltModel::new(&bp, &sw, speed).map(Wrap)) else {
        return;
    };
    let half = 0.5 * bp.width;
    let comps = [Component::Radial, Component::Circumferential, Component::Axial];
    let probe = Probe {
        force: b.pick(&comps),
        force_at: half * (2.0 * b.unit() - 1.0),
        response: b.pick(&comps),
        response_at: half * (2.0 * b.unit() - 1.0),
    };
    let ns: Vec<i64> = (0..1 + b.below(4))
        .map(|_| {
            let n = b.wave_number(30, 2000) as i64;
            if b.u8() < 128 {
                -n
            } else {
                n
            }
        })
        .collect();
    let fmax = b.log_range(1e-6, 1e6);
    let count = 1 + b.below(6);
    let f_hz = belt::sweep::frequency_grid(fmax, fmax / count as f64);
    trace!("belt speed = {speed} {probe:?} ns = {ns:?} f = {f_hz:?} Hz");
    outcome("belt::sweep::map", belt::sweep::map(&model.0, &probe, &ns, &f_hz, None));
    // The closed forms are a table of formulas, some without a value outside their domain
    // (Eq 85 once the azimuthal stiffness G = g12 + 9 h12/16R^2 + s_i <= 0): the output refuses
    // such a table with an error naming the quantity (`tirevib belt closed-form`, exit 3). That
    // refusal is the contract checked here.
    match belt::closed_form::report(&bp, &sw, &belt::closed_form::ReportOptions::default()) {
        Err(e) => one_line("belt::closed_form::report", &e),
        Ok(q) => {
            if let Err(e) = tirevib::output::ensure_finite(&q) {
                trace!("belt::closed_form::report refused: {e}");
                one_line("belt::closed_form::report refused", &e);
            }
        }
    }
}

/// The loaded rolling tyre, as `tirevib rolling modes / shape / special-point / discriminant`:
/// one scan over 0..f_max chosen by the input (the loaded natural frequencies and the shape of
/// the first, the unloaded ones, or the discriminant's zeros with their warnings), then the
/// special point with its warnings.
pub fn rolling(data: &[u8]) {
    let mut b = Bytes::new(data);
    let Some(t) = model_tyre(&["input-i"], &mut b) else {
        return;
    };
    let p = *t.rolling().expect("rolling preset");
    let speed = b.symmetric(2000.0);
    // One frequency-function evaluation per 0.5 Hz (the command line's estimate).
    let fmax = b.log_range(1e-3, ROLLING_FMAX_HZ);
    let om_max = std::f64::consts::TAU * fmax;
    // One of the three scans over 0..fmax per input (each is a full scan of its own), then the
    // special point, which does not depend on the speed or fmax.
    let scan = b.below(3);
    trace!("rolling speed = {speed} rad/s fmax = {fmax} Hz scan {scan}");
    match scan {
        0 => {
            if let Some(ws) = outcome(
                "rolling::natural_frequencies",
                frequency::natural_frequencies(&p, speed, om_max),
            ) {
                if let Some(&w) = ws.first() {
                    if let Some(s) = outcome(
                        "rolling::mode_shape",
                        rolling::shape::mode_shape(&p, w, speed).map(Wrap),
                    ) {
                        finite("Shape::bc_residual", &s.0.bc_residual);
                        finite("Shape::sample", &s.0.sample(1 + b.below(64)));
                    }
                }
            }
        }
        1 => {
            let un: Vec<f64> = unloaded::modes(&p, speed, om_max).iter().map(|m| m.omega).collect();
            finite("rolling::unloaded::modes", &un);
        }
        _ => {
            outcome(
                "rolling::discriminant_zeros_checked",
                rolling::quartic::discriminant_zeros_checked(&p, speed, om_max),
            );
        }
    }
    if let Some(sp) = outcome(
        "rolling::special_point_checked",
        special::special_point_checked(&p).map(|(s, w)| (Wrap(s), w)),
    ) {
        finite("SpecialPoint::row", &sp.0 .0.row(&p));
    }
}

/// The CSV of measured frequencies of `tirevib rolling identify` and the identification from
/// it (Remark 1), with the preset's ρr³.
pub fn identify_csv(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match rolling::identify::parse_csv(text, "fuzz.csv") {
        Err(e) => one_line("identify::parse_csv", &e),
        Ok(rows) => {
            let p = *tyre::preset("input-i")
                .expect("preset")
                .tyre
                .rolling()
                .expect("rolling");
            if let Some(id) = outcome(
                "rolling::identify",
                rolling::identify::identify(&rows, p.rho_r3()).map(Wrap),
            ) {
                finite("Identified", &(id.0.a, id.0.rms_hz, id.0.sensitivity, &id.0.residuals));
            }
        }
    }
}

/// A measured file as `tirevib identify belt --measured FILE.uff` reads it: the bytes as text
/// (invalid UTF-8 replaced, as the command line does), the content test `is_uff`, then
/// `read_mobility_uff` without a start tyre and, when that reads, again with the belt radius
/// and width of the command's default preset (which add the range checks of the nodes).
pub fn uff(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    trace!("is_uff: {}", uff::is_uff("fuzz.dat", &text));
    let read = |opts: &UffOptions| {
        let r = uff::read_mobility_uff(&text, "fuzz.uff", opts).map(|points| {
            let values: Vec<[f64; 6]> = points
                .iter()
                .map(|p| [p.f_hz, p.theta_deg, p.l_m, p.force_l_m, p.y.re, p.y.im])
                .collect();
            trace!("{} points", values.len());
            values
        });
        outcome("identify::uff::read_mobility_uff", r)
    };
    if read(&UffOptions::default()).is_some() {
        let start = tyre::preset("wrangler-fig13").expect("preset").tyre;
        let (belt, _) = start.belt().expect("belt preset");
        read(&UffOptions {
            axis: None,
            belt_radius_m: Some(belt.radius),
            belt_width_m: Some(belt.width),
        });
    }
}
