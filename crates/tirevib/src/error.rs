//! The crate's error type. Each model has its own small error enum (for example
//! [`crate::ring::RingError`]); they and the input/numerics errors convert into [`Error`](enum@Error), which
//! the command line prints as one line.

use crate::input::InputError;
use crate::numerics::NumericsError;
use std::path::PathBuf;
use thiserror::Error;

/// Any failure of a tirevib computation or command.
#[derive(Debug, Error)]
pub enum Error {
    /// Invalid input: a tyre file, a preset name or a command-line value.
    #[error(transparent)]
    Input(#[from] InputError),
    /// A numerical kernel failed.
    #[error("numerical failure: {0}")]
    Numerics(#[from] NumericsError),
    /// The ring model.
    #[error(transparent)]
    Ring(#[from] crate::ring::RingError),
    /// A UFF file could not be written.
    #[error(transparent)]
    Uff(#[from] crate::output::uff::UffError),
    /// The rolling-tyre model.
    #[error(transparent)]
    Rolling(#[from] crate::rolling::RollingError),
    /// The belt + sidewall model.
    #[error(transparent)]
    Belt(#[from] crate::belt::BeltError),
    /// The free-edge shell model.
    #[error(transparent)]
    Shell(#[from] crate::shell::ShellError),
    /// Reading or writing a file.
    #[error("{action} {path}: {source}", path = path.display())]
    Io {
        action: &'static str,
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A result could not be rendered (serialisation failure or a non-finite number).
    #[error("output: {0}")]
    Output(#[source] crate::output::OutputError),
}

impl From<crate::output::OutputError> for Error {
    /// File-system and UFF failures keep their own variants (and messages); the rest is
    /// [`Error::Output`].
    fn from(e: crate::output::OutputError) -> Self {
        use crate::output::OutputError as O;
        match e {
            O::Io { action, path, source } => Error::Io { action, path, source },
            O::Uff(u) => Error::Uff(u),
            other => Error::Output(other),
        }
    }
}

/// Shorthand for results with the crate's error type.
pub type Result<T, E = Error> = std::result::Result<T, E>;
