//! The library's integration tests, compiled as one binary (one link of the library and its
//! dependencies instead of one per file; each file is a module and keeps its path).

mod architecture;
mod belt_invariants;
mod belt_paper;
mod diagnostics;
mod fe_ring;
mod fe_shell;
mod fe_shell_foundation;
mod fe_shell_thickness;
mod identify_belt;
mod input_fields;
mod random_tyres;
mod ring_model;
mod ring_spin_tension;
mod rolling_model;
mod shell_completeness;
mod shell_exact;
mod shell_ritz;
mod shell_sanders;
mod support;
