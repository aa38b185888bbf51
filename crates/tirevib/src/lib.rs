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
//! Shared pieces: [`numerics`] (polynomial roots, Brent and grid scans, scaled exponentials,
//! small complex linear algebra), [`tyre`] (TOML tyre files and built-in presets),
//! [`output`] (tables, CSV, JSON, atomic writes).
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

pub mod belt;
pub mod error;
pub mod fe_reference;
pub mod grid;
pub mod identify;
pub mod input;
pub mod labels;
pub mod numerics;
pub mod output;
pub mod progress;
pub mod ring;
pub mod rolling;
pub mod shell;
pub mod tyre;

pub use error::{Error, ErrorKind, Result};
