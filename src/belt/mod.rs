//! Belt + sidewall shell model (`belt-sidewall-shell.txt`).

mod params;

pub use params::{BeltParams, SidewallForm, SidewallParams};
