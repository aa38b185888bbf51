//! Loaded rolling tyre with a contact patch (`rolling-contact-patch.txt`).

mod params;

pub use params::RollingParams;
