//! Belt + sidewall shell model (`belt-sidewall-shell.txt`).

pub mod closed_form;
mod params;

pub use params::{BeltParams, SidewallForm, SidewallParams};
