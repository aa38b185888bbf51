//! Identification: fit tyre-file parameters to measured natural frequencies and mobilities
//! (issue 11; the belt paper's Section 4 as a tool).
//!
//! * [`csv`] — readers of measured mobilities and natural frequencies;
//! * [`uff`] — the reader of measured mobilities from Universal Files (datasets 58 with the
//!   geometry of 2411/15 and the coordinate systems of 2420/18);
//! * [`fourier`] — θ × f grids and their Fourier components (mirror + DFT, Section 3.3);
//! * [`params`] — the fittable tyre-file fields and their scaling;
//! * [`fit`](mod@fit) — the driver around the bounded Levenberg–Marquardt solver
//!   (`numerics::lsq`) with standard errors and correlations;
//! * [`belt`] — the belt + sidewall fit to measured mobilities: the paper's Section 4.2
//!   stages and a global fit on log-magnitude and phase;
//! * [`compare`] — what `identify belt --report` draws: measured Fourier components and
//!   mobilities next to the start and the fitted model's;
//! * [`synthetic`] — synthetic measurements: model mobilities on a measurement grid with
//!   seeded relative complex noise (tests, examples, trying the fit without a rig);
//! * [`frequencies`] — ring (K, H of Tielking's Eq 26), shell and rolling fits to natural
//!   frequencies.
//!
//! This module sits in the aggregation layer: it uses the models, `tyre` and `input`; no
//! model uses it.

pub mod belt;
pub mod compare;
pub mod csv;
pub mod fit;
pub mod fourier;
pub mod frequencies;
pub mod params;
pub mod synthetic;
pub mod uff;

pub use fit::{fit, Fitted, FittedParam};
pub use frequencies::{fit_frequencies, FrequencyFit, FrequencyModel};
