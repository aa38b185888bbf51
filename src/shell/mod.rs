//! Rotating cylindrical shell with free edges (`shell-free-edges-rotating.txt`).

mod params;
pub mod ritz;

pub use params::{EdgeConditions, ShellParams};
