//! `tirevib belt …`

use clap::Subcommand;

#[derive(Debug, Subcommand)]
pub enum BeltCommand {
    /// Closed-form estimates of the paper, each with its equation number.
    ClosedForm(super::belt_closed::ClosedFormArgs),
}

pub fn run(cmd: &BeltCommand) -> crate::Result<()> {
    match cmd {
        BeltCommand::ClosedForm(a) => super::belt_closed::run(a),
    }
}
