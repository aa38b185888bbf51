//! The command line's error type: every library and report error, printed as one line.

use thiserror::Error;

/// Any failure of a `tirevib` command.
#[derive(Debug, Error)]
pub enum Error {
    /// A model computation, a tyre file or writing a result.
    #[error(transparent)]
    Model(#[from] tirevib::Error),
    /// The HTML report.
    #[error(transparent)]
    Report(#[from] tirevib_report::Error),
}

impl Error {
    /// Which class of failure this is (for the exit status).
    pub fn kind(&self) -> tirevib::ErrorKind {
        match self {
            Error::Model(e) | Error::Report(tirevib_report::Error::Model(e)) => e.kind(),
            Error::Report(tirevib_report::Error::Plot { .. }) => tirevib::ErrorKind::Io,
            Error::Report(tirevib_report::Error::NothingToReport { .. } | tirevib_report::Error::NotAReport { .. }) => {
                tirevib::ErrorKind::Input
            }
        }
    }
}

/// Model errors convert through [`tirevib::Error`], so `?` works on every library call.
macro_rules! via_model_error {
    ($($t:ty),+) => {$(
        impl From<$t> for Error {
            fn from(e: $t) -> Self {
                Error::Model(e.into())
            }
        }
    )+};
}
via_model_error!(
    tirevib::tyre::InputError,
    tirevib::NumericsError,
    tirevib::ring::RingError,
    tirevib::shell::ShellError,
    tirevib::belt::BeltError,
    tirevib::rolling::RollingError,
    tirevib::output::uff::UffError,
    tirevib::output::OutputError
);

/// Shorthand for results of the command line.
pub type Result<T, E = Error> = std::result::Result<T, E>;
