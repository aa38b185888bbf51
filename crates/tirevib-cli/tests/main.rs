//! The command line's integration tests, compiled as one binary (one link instead of one per
//! file; each file is a module and keeps its path). They run the `tirevib` binary that cargo
//! builds for them (`CARGO_BIN_EXE_tirevib`).

mod belt_cli;
mod belt_closed_form;
mod identify_cli;
mod identify_uff_pyuff;
mod output_safety;
mod readme_commands;
mod reliability;
mod report_browser;
mod report_cli;
mod report_uff_pyuff;
mod ring_cli;
mod ring_spin_tension_cli;
mod rolling_cli;
mod shell_cli;
mod warnings_cli;
