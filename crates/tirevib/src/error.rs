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
    /// The finite-element reference data or their comparison with a model.
    #[error(transparent)]
    Fe(#[from] crate::fe_reference::FeError),
    /// Reading or writing a file.
    #[error("{action} {path}: {source}", path = path.display())]
    Io {
        /// What failed, as the message starts (`cannot write`, `cannot read tyre file`).
        action: &'static str,
        /// The file or directory.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// A result could not be rendered (a serialisation failure).
    #[error("output: {0}")]
    Output(#[source] crate::output::OutputError),
    /// A result holds NaN or infinity (a numerical failure): nothing is written. `path` names
    /// the quantity (`modes[3].f_fixed_hz`).
    #[error("the result {path} is not a finite number (NaN or infinity): the model cannot compute it for these inputs; nothing was written")]
    NonFinite {
        /// The quantity's path in the result (`modes[3].f_fixed_hz`).
        path: String,
    },
}

impl From<crate::output::OutputError> for Error {
    /// Non-finite results, file-system and UFF failures keep their own variants (and
    /// messages); the rest is [`Error::Output`].
    fn from(e: crate::output::OutputError) -> Self {
        use crate::output::OutputError as O;
        match e {
            O::NonFinite { path } => Error::NonFinite { path },
            O::Io { action, path, source } => Error::Io { action, path, source },
            O::Uff(u) => Error::Uff(u),
            other => Error::Output(other),
        }
    }
}

/// The class of a failure, for exit codes: the user's input, the numerics, or a file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// Invalid input: tyre file, preset, option value, a request beyond the work limit.
    Input,
    /// A numerical kernel or a model computation failed, or a result is not finite.
    Numerical,
    /// Reading or writing a file failed.
    Io,
}

impl Error {
    /// Which class of failure this is.
    pub fn kind(&self) -> ErrorKind {
        use crate::belt::BeltError;
        use crate::rolling::RollingError;
        use crate::shell::ShellError;
        match self {
            Error::Input(_) => ErrorKind::Input,
            Error::Io { .. } => ErrorKind::Io,
            Error::Uff(crate::output::uff::UffError::NonFiniteField { .. }) => ErrorKind::Numerical,
            Error::Uff(_) | Error::Output(_) => ErrorKind::Input,
            Error::Ring(crate::ring::RingError::Input(_)) => ErrorKind::Input,
            Error::Ring(crate::ring::RingError::WaveNumber { .. }) => ErrorKind::Input,
            Error::Numerics(_) | Error::NonFinite { .. } | Error::Ring(_) => ErrorKind::Numerical,
            Error::Rolling(e) => match e {
                RollingError::TooFewFrequencies { .. }
                | RollingError::BadFrequency { .. }
                | RollingError::NoSpecialPoint { .. }
                | RollingError::Input(_) => ErrorKind::Input,
                _ => ErrorKind::Numerical,
            },
            Error::Belt(e) => match e {
                BeltError::Solve { .. } => ErrorKind::Numerical,
                _ => ErrorKind::Input,
            },
            Error::Shell(e) => match e {
                ShellError::Numerics(_) | ShellError::Verify { .. } | ShellError::VerifyFailed { .. } => {
                    ErrorKind::Numerical
                }
                _ => ErrorKind::Input,
            },
            Error::Fe(e) => match e {
                crate::fe_reference::FeError::Ring(r) => Error::from(r.clone()).kind(),
                crate::fe_reference::FeError::Shell(s) => Error::from(s.clone()).kind(),
                _ => ErrorKind::Numerical,
            },
        }
    }
}

/// Shorthand for results with the crate's error type.
pub type Result<T, E = Error> = std::result::Result<T, E>;
