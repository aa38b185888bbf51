//! Rotating cylindrical shell with free edges (`shell-free-edges-rotating.txt`).

mod params;

pub use params::{EdgeConditions, ShellParams};
