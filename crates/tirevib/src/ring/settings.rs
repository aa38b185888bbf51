//! Sweep options of the ring model: [`RingSettings`] (speeds, wave numbers, which model) for
//! [`modes`](super::modes), [`critical_speeds`](super::critical_speeds) and
//! [`campbell`](super::campbell), and [`ShapeSettings`] for [`shape`](super::shape).
//!
//! Every builder method validates its argument; the error names the field as the method does
//! (`speeds_rad_s`, `n`, `points`), and the command line renames it to its option
//! ([`InputError::for_field`]).

use super::RingModel;
use crate::input::{validate, InputError};

/// Largest rotation speed |Ω| a ring sweep accepts \[rad/s\] (a tread speed of 30 km/s at
/// a = 0.3 m: far beyond any tyre, where p̄² is hugely negative).
pub const MAX_SPEED_RAD_S: f64 = 1e5;
/// Largest wave number s a ring sweep accepts.
pub const MAX_N: u32 = 10_000;

/// Speeds, wave numbers and model of a ring sweep. [`Default`] holds the command line's
/// defaults: Ω = 0, 50, 100 rad/s, s = 2…8, both models.
///
/// ```
/// use tirevib::ring::{RingModel, RingSettings};
/// let s = RingSettings::default().speeds_rad_s(&[0.0, 25.0])?.n(2..=4)?.model(RingModel::Inextensible);
/// assert_eq!(s.get_n(), &[2, 3, 4]);
/// assert!(RingSettings::default().speeds_rad_s(&[2e5]).is_err());
/// # Ok::<(), tirevib::input::InputError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RingSettings {
    speeds_rad_s: Vec<f64>,
    n: Vec<u32>,
    model: RingModel,
}

impl Default for RingSettings {
    fn default() -> Self {
        Self {
            speeds_rad_s: vec![0.0, 50.0, 100.0],
            n: (2..=8).collect(),
            model: RingModel::Both,
        }
    }
}

impl RingSettings {
    /// Rotation speeds Ω \[rad/s\], each in [−[`MAX_SPEED_RAD_S`], [`MAX_SPEED_RAD_S`]]; a
    /// negative speed spins the ring the other way. At least one.
    pub fn speeds_rad_s(mut self, speeds: &[f64]) -> Result<Self, InputError> {
        validate::non_empty("speeds_rad_s", speeds)?;
        validate::each_in_range("speeds_rad_s", speeds, -MAX_SPEED_RAD_S, MAX_SPEED_RAD_S, "rad/s")?;
        self.speeds_rad_s = speeds.to_vec();
        Ok(self)
    }

    /// Circumferential wave numbers s (the paper's s, `n` in results), each in
    /// [1, [`MAX_N`]], in the order given. At least one.
    pub fn n<I>(mut self, n: I) -> Result<Self, InputError>
    where
        I: IntoIterator,
        I::Item: Into<i64>,
    {
        let n = validate::wave_numbers("n", n, 1, MAX_N)?;
        validate::non_empty("n", &n)?;
        self.n = n;
        Ok(self)
    }

    /// Which ring model [`modes`](super::modes) solves (the other entry functions use the
    /// inextensible model).
    pub fn model(mut self, model: RingModel) -> Self {
        self.model = model;
        self
    }

    /// The speeds Ω \[rad/s\].
    pub fn get_speeds_rad_s(&self) -> &[f64] {
        &self.speeds_rad_s
    }

    /// The wave numbers s.
    pub fn get_n(&self) -> &[u32] {
        &self.n
    }

    /// The model of [`modes`](super::modes).
    pub fn get_model(&self) -> RingModel {
        self.model
    }
}

/// Largest |t| of a shape snapshot \[s\].
pub const MAX_TIME_S: f64 = 1e6;
/// Most angles of a shape.
pub const MAX_POINTS: usize = 1_000_000;

/// One standing-wave snapshot of Eq (39): wave number, speed, time and the number of angles.
/// [`Default`] holds the command line's defaults: s = 2, Ω = 0, t = 0, 361 angles.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeSettings {
    n: u32,
    speed_rad_s: f64,
    time_s: f64,
    points: usize,
}

impl Default for ShapeSettings {
    fn default() -> Self {
        Self {
            n: 2,
            speed_rad_s: 0.0,
            time_s: 0.0,
            points: 361,
        }
    }
}

impl ShapeSettings {
    /// Wave number s (s ≥ 1; [`shape`](super::shape) refuses s = 0 with
    /// [`RingError::WaveNumber`](super::RingError::WaveNumber)).
    pub fn n(mut self, n: u32) -> Self {
        self.n = n;
        self
    }

    /// Rotation speed Ω \[rad/s\] in [−[`MAX_SPEED_RAD_S`], [`MAX_SPEED_RAD_S`]].
    pub fn speed_rad_s(mut self, speed: f64) -> Result<Self, InputError> {
        validate::each_in_range("speed_rad_s", &[speed], -MAX_SPEED_RAD_S, MAX_SPEED_RAD_S, "rad/s")?;
        self.speed_rad_s = speed;
        Ok(self)
    }

    /// Time t \[s\] of the snapshot, in [−[`MAX_TIME_S`], [`MAX_TIME_S`]].
    pub fn time_s(mut self, time: f64) -> Result<Self, InputError> {
        validate::each_in_range("time_s", &[time], -MAX_TIME_S, MAX_TIME_S, "s")?;
        self.time_s = time;
        Ok(self)
    }

    /// Number of angles φ from 0° to 360° (both ends included), in [2, [`MAX_POINTS`]].
    pub fn points(mut self, points: usize) -> Result<Self, InputError> {
        self.points = validate::count_in_range("points", points, 2, MAX_POINTS)?;
        Ok(self)
    }

    /// The wave number s.
    pub fn get_n(&self) -> u32 {
        self.n
    }

    /// The speed Ω \[rad/s\].
    pub fn get_speed_rad_s(&self) -> f64 {
        self.speed_rad_s
    }

    /// The time t \[s\].
    pub fn get_time_s(&self) -> f64 {
        self.time_s
    }

    /// The number of angles.
    pub fn get_points(&self) -> usize {
        self.points
    }
}
