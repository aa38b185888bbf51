//! Sweep options of the rolling model: [`RollingSettings`] (speeds, f_max, which tyre states)
//! for [`modes`](super::modes), [`campbell`](fn@super::campbell) and the discriminant, and
//! [`ShapeSettings`] for [`shape`](fn@super::shape).
//!
//! Every builder method validates its argument; the error names the field as the method does
//! (`speeds_rad_s`, `fmax_hz`, …), and the command line renames it to its option
//! ([`InputError::for_field`]).

use super::RollingParams;
use crate::input::{validate, InputError};
use serde::Serialize;
use std::f64::consts::PI;

/// Largest f_max (and shape frequency) accepted \[Hz\]: the exponentials of the free arc stay
/// far from overflow.
pub const MAX_FMAX_HZ: f64 = 5000.0;
/// Largest rotation speed |Ω| accepted \[rad/s\].
pub const MAX_SPEED_RAD_S: f64 = 2000.0;

/// Which tyre states [`modes`](super::modes) reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Which {
    /// With the contact patch: zeros of the spurious-free frequency function (Eqs 3.8–3.9).
    Loaded,
    /// The free ring X = e^{inα} (the quadratic of [`unloaded`](super::unloaded)).
    Unloaded,
    /// Both, loaded first at each speed.
    Both,
}

crate::input::named!(Which { "loaded" => Loaded, "unloaded" => Unloaded, "both" => Both });

/// The check of a frequency limit in (0, [`MAX_FMAX_HZ`]] Hz.
fn check_hz(field: &str, f_hz: f64) -> Result<f64, InputError> {
    if f_hz > 0.0 && f_hz <= MAX_FMAX_HZ {
        Ok(f_hz)
    } else {
        Err(InputError::bad_option(
            field,
            f_hz.to_string(),
            format!("allowed range (0, {MAX_FMAX_HZ}] Hz"),
        ))
    }
}

/// Speeds, frequency limit and tyre states of a rolling sweep. [`Default`] holds the command
/// line's defaults: Ω = 0, 151, 154 rad/s, f_max = 200 Hz, loaded and unloaded.
///
/// ```
/// use tirevib::rolling::{RollingSettings, Which};
/// let s = RollingSettings::default().speeds_rad_s(&[0.0, 150.0])?.fmax_hz(120.0)?.which(Which::Loaded);
/// assert_eq!(s.get_fmax_hz(), 120.0);
/// assert!(RollingSettings::default().fmax_hz(-5.0).is_err());
/// # Ok::<(), tirevib::input::InputError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RollingSettings {
    speeds_rad_s: Vec<f64>,
    fmax_hz: f64,
    which: Which,
}

impl Default for RollingSettings {
    fn default() -> Self {
        Self {
            speeds_rad_s: vec![0.0, 151.0, 154.0],
            fmax_hz: 200.0,
            which: Which::Both,
        }
    }
}

impl RollingSettings {
    /// Rotation speeds Ω \[rad/s\], each in [−[`MAX_SPEED_RAD_S`], [`MAX_SPEED_RAD_S`]]. At
    /// least one.
    pub fn speeds_rad_s(mut self, speeds: &[f64]) -> Result<Self, InputError> {
        validate::non_empty("speeds_rad_s", speeds)?;
        validate::each_in_range("speeds_rad_s", speeds, -MAX_SPEED_RAD_S, MAX_SPEED_RAD_S, "rad/s")?;
        self.speeds_rad_s = speeds.to_vec();
        Ok(self)
    }

    /// Speeds given as tread speeds r Ω \[km/h\] of the tyre `params` (the limit is
    /// [`MAX_SPEED_RAD_S`] as a tread speed); stored as Ω = v / (3.6 r) \[rad/s\].
    pub fn speeds_kmh(self, speeds_kmh: &[f64], params: &RollingParams) -> Result<Self, InputError> {
        validate::non_empty("speeds_kmh", speeds_kmh)?;
        let lim = params.speed_kmh(MAX_SPEED_RAD_S);
        validate::each_in_range("speeds_kmh", speeds_kmh, -lim, lim, "km/h")?;
        let speeds: Vec<f64> = speeds_kmh.iter().map(|v| v / 3.6 / params.radius).collect();
        self.speeds_rad_s(&speeds)
    }

    /// Highest frequency searched \[Hz\], in (0, [`MAX_FMAX_HZ`]].
    pub fn fmax_hz(mut self, fmax_hz: f64) -> Result<Self, InputError> {
        self.fmax_hz = check_hz("fmax_hz", fmax_hz)?;
        Ok(self)
    }

    /// Which tyre states [`modes`](super::modes) reports.
    pub fn which(mut self, which: Which) -> Self {
        self.which = which;
        self
    }

    /// The speeds Ω \[rad/s\].
    pub fn get_speeds_rad_s(&self) -> &[f64] {
        &self.speeds_rad_s
    }

    /// The frequency limit \[Hz\].
    pub fn get_fmax_hz(&self) -> f64 {
        self.fmax_hz
    }

    /// The frequency limit as an angular frequency 2π f_max \[rad/s\].
    pub fn get_omega_max_rad_s(&self) -> f64 {
        2.0 * PI * self.fmax_hz
    }

    /// The tyre states of [`modes`](super::modes).
    pub fn get_which(&self) -> Which {
        self.which
    }
}

/// Most angles of a shape.
pub const MAX_POINTS: usize = 1_000_000;

/// One mode shape: speed, frequency and the number of angles from −180° to 180°.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeSettings {
    speed_rad_s: f64,
    f_hz: f64,
    points: usize,
}

impl ShapeSettings {
    /// The shape at speed Ω \[rad/s\] (in [−[`MAX_SPEED_RAD_S`], [`MAX_SPEED_RAD_S`]]) and
    /// frequency f \[Hz\] (in (0, [`MAX_FMAX_HZ`]]; a natural frequency from
    /// [`modes`](super::modes), or any value: then the shape is the best approximate solution),
    /// on 361 angles.
    pub fn new(speed_rad_s: f64, f_hz: f64) -> Result<Self, InputError> {
        validate::each_in_range(
            "speed_rad_s",
            &[speed_rad_s],
            -MAX_SPEED_RAD_S,
            MAX_SPEED_RAD_S,
            "rad/s",
        )?;
        Ok(Self {
            speed_rad_s,
            f_hz: check_hz("f_hz", f_hz)?,
            points: 361,
        })
    }

    /// Number of angles α from −180° to 180°, in [2, [`MAX_POINTS`]].
    pub fn points(mut self, points: usize) -> Result<Self, InputError> {
        self.points = validate::count_in_range("points", points, 2, MAX_POINTS)?;
        Ok(self)
    }

    /// The speed Ω \[rad/s\].
    pub fn get_speed_rad_s(&self) -> f64 {
        self.speed_rad_s
    }

    /// The frequency f \[Hz\].
    pub fn get_f_hz(&self) -> f64 {
        self.f_hz
    }

    /// The number of angles.
    pub fn get_points(&self) -> usize {
        self.points
    }
}
