//! # tirevib — analytical and semi-analytical tyre vibration models
//!
//! Four model families, each in its own module, sharing one numerics core:
//!
//! | module | model | paper |
//! |---|---|---|
//! | [`ring`] | rotating inextensible (and extensible) ring on an elastic foundation | `ring-inextensible-rotating.txt` (Tielking 1965) |
//! | [`rolling`] | loaded rolling tyre with a contact patch: spectrum versus speed, discriminant, multiple roots | `rolling-contact-patch.txt` |
//! | [`belt`] | orthotropic rotating belt + membrane sidewalls: forced response, maps, mobilities | `belt-sidewall-shell.txt` |
//! | [`shell`] | rotating cylindrical shell with free edges on an elastic foundation: exact spectrum, shapes, Campbell diagrams | `shell-free-edges-rotating.txt` |
//!
//! The HTML report with figures lives in the `tirevib-report` crate and the command line in
//! `tirevib-cli`; this crate depends on neither.
//!
//! Every model has one shape: a validated parameter struct (`XParams::from_tyre`), a settings
//! struct whose builder methods check ranges, entry functions `model::f(&params, &settings)`
//! and plain-data results that serialise to the command line's JSON. Complete programs are in
//! `crates/tirevib/examples/` (a Campbell diagram to CSV, a belt mobility sweep, a parameter
//! study).
//!
//! **Ring modes** (Tielking's Eqs 31, 40: forward and backward waves at speed):
//!
//! ```
//! use tirevib::{ring, tyre};
//! let params = ring::RingParams::from_tyre(&tyre::preset("ring-wrangler")?.tyre)?;
//! let settings = ring::RingSettings::default().speeds_rad_s(&[0.0, 50.0])?.n(2..=4)?;
//! let res = ring::modes(&params, &settings)?;
//! for m in res.modes.iter().filter(|m| m.model == "inextensible") {
//!     println!("n = {} {} {:.3} Hz", m.n, m.direction, m.f_rotating_hz);
//! }
//! assert!(res.unstable.is_empty());
//! # Ok::<(), tirevib::Error>(())
//! ```
//!
//! **Shell spectrum** (the exact zeros of F(ω), Eqs 26–35; Table 2's Love mode n = 9):
//!
//! ```
//! use tirevib::{shell, tyre};
//! let params = shell::ShellParams::from_tyre(&tyre::preset("shell-example")?.tyre)?;
//! let settings = shell::ShellSettings::default().n([9])?.fmax_hz(500.0)?;
//! let modes = shell::modes(&params, &settings)?;
//! let love = modes.iter().find(|m| m.m == 0 && m.kind == shell::Kind::Bending).expect("Love mode");
//! assert!((love.f_hz - 455.16).abs() < 0.01);
//! # Ok::<(), tirevib::Error>(())
//! ```
//!
//! **Belt mobility at one angle** (Eq 25's inverse over n = −N…N, radial force and response):
//!
//! ```
//! use tirevib::{belt, tyre};
//! let tyre = belt::BeltTyre::from_tyre(&tyre::preset("wrangler-fig13")?.tyre)?;
//! let settings = belt::BeltSettings::default().nmax(12)?.fmax_hz(150.0)?.df_hz(5.0)?.theta_deg(&[0.0])?;
//! let y = belt::mobility(&tyre, &settings, None)?;
//! assert_eq!(y.mobility.shape(), (1, 30)); // one angle, f = 5, 10, …, 150 Hz
//! let peak = y.mobility.row(0).iter().map(|z| z.norm()).fold(0.0, f64::max);
//! println!("max |Y(θ = 0)| = {peak:.3e} m/s/N");
//! # Ok::<(), tirevib::Error>(())
//! ```
//!
//! **Rolling special point** (two double roots, Eqs 3.10–3.14; the paper's Input I):
//!
//! ```
//! use tirevib::{rolling, tyre};
//! let params = rolling::RollingParams::from_tyre(&tyre::preset("input-i")?.tyre)?;
//! let s = rolling::special_point(&params)?;
//! let f_hz = s.omega / (2.0 * std::f64::consts::PI);
//! assert!((f_hz - 92.019909).abs() < 1e-5 && (s.speed - 152.55167).abs() < 1e-4);
//! # Ok::<(), tirevib::Error>(())
//! ```
//!
//! Shared pieces: [`tyre`] (TOML tyre files and built-in presets), [`output`] (tables, CSV,
//! JSON, UFF, atomic writes), [`input`] (validation and [`input::InputError`]), [`labels`],
//! [`grid`], [`progress`], [`identify`] (fitting to measurements) and [`fe_reference`]
//! (CalculiX cross-checks). The crate-private `numerics` (polynomial roots, Brent and grid
//! scans, small complex linear algebra, least squares) serves every model; of it only
//! [`C64`], [`NumericsError`] and [`linspace`] are public.
//!
//! ## What is public
//!
//! Each model module re-exports its parameters, settings, entry functions and result types;
//! the files behind them (the shell's `charfn`, `coeffs`, `campbell`, `shape`, `verify`; the
//! belt's `model`, `sidewall`, `junction`, `response`) are private. Submodules that stay
//! public hold a paper's equations a user may want on their own: [`ring::inextensible`] and
//! [`ring::extensible`] (closed forms), [`belt::modes`] (the wave solutions), [`belt::sweep`]
//! (maps and mobilities of one [`belt::BeltModel`]), [`belt::peaks`](mod@belt::peaks), [`belt::closed_form`]
//! (the paper's estimates), [`shell::ritz`] (the independent Rayleigh–Ritz method) and the
//! rolling tyre's [`rolling::frequency`], [`rolling::quartic`], [`rolling::special`],
//! [`rolling::shape`](mod@rolling::shape), [`rolling::unloaded`] and [`rolling::identify`].
//!
//! ## Conventions (stated once, used everywhere)
//!
//! * **Units**: SI throughout (m, kg, s, N, Pa). Frequencies shown to users are in **Hz**;
//!   internally every angular frequency and speed is in **rad/s**. Rotation speeds Ω are in
//!   rad/s on the command line too (the tread speed is a·Ω); Ω < 0 spins the other way.
//! * **Time convention**: harmonic quantities vary as **e^{+iωt}**. A Fourier component in the
//!   circumferential angle θ is e^{+inθ}, so a field ∝ e^{i(ωt + nθ)}; with ω > 0 it travels
//!   towards −θ when n > 0. Models that follow a paper's real form (the ring's
//!   `sin(sθ + pt)`) use the same sign structure.
//! * **Forward / backward**: relative to the sense of rotation: a *forward* wave travels with
//!   the spin (towards +θ for Ω > 0, towards −θ for Ω < 0). For Ω > 0, in the co-rotating
//!   frame the forward wave of a gyroscopic model appears at negative ω (a root p < 0 of
//!   `sin(sθ + pt)`), the backward one at ω > 0; for Ω < 0 the signs swap.
//! * **Frames**: θ is attached to the tyre (rotating frame), φ is fixed in space, θ = φ − Ωt.
//!   A component e^{i(ωt + nθ)} is e^{i((ω − nΩ)t + nφ)} in the fixed frame, so the fixed-frame
//!   frequency is |ω − nΩ|. Each result says which frame a frequency belongs to
//!   (`f_rotating_hz`, `f_fixed_hz`).
//! * **Receptance and mobility**: receptance = displacement / force (m/N); mobility =
//!   **iω × receptance** (m/s/N), consistent with e^{+iωt}.
//! * **Errors**: invalid input is rejected with the field name, its value and the allowed range
//!   ([`tyre::InputError`]); no result containing NaN or infinity is ever written
//!   ([`output::ensure_finite`]).
#![warn(missing_docs)]

pub mod belt;
mod error;
pub mod fe_reference;
pub mod grid;
pub mod identify;
pub mod input;
pub mod labels;
pub(crate) mod numerics;
pub mod output;
pub mod progress;
pub mod ring;
pub mod rolling;
pub mod shell;
pub mod tyre;

pub use error::{Error, ErrorKind, Result};
pub use numerics::bracket::linspace;
pub use numerics::diagnostics;
pub use numerics::{NumericsError, C64};
