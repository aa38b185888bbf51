//! Sweep options of the shell model: [`ShellSettings`] (speeds, wave numbers, f_max) for
//! [`modes`](super::modes), [`verified_modes`](super::verified_modes) and
//! [`campbell`](fn@super::campbell), and [`ShapeSettings`] (which mode, how it is sampled) for
//! [`find_mode`](super::find_mode) and [`mode_shape`](super::mode_shape).
//!
//! Every builder method validates its argument; the error names the field as the method does
//! (`speeds_rad_s`, `n`, `fmax_hz`, …), and the command line renames it to its option
//! ([`InputError::for_field`]).

use super::{Direction, MAX_N};
use crate::input::{validate, InputError};

/// Largest rotation speed |Ω| a shell sweep accepts \[rad/s\].
pub const MAX_SPEED_RAD_S: f64 = 1e4;
/// Smallest f_max \[Hz\].
pub const MIN_FMAX_HZ: f64 = 1e-3;
/// Largest f_max \[Hz\].
pub const MAX_FMAX_HZ: f64 = 1e6;
/// Largest |t| of a field snapshot \[s\].
pub const MAX_TIME_S: f64 = 1e6;
/// Most axial points of a shape.
pub const MAX_POINTS: usize = 100_000;
/// Most angles of a field.
pub const MAX_PHI_POINTS: usize = 10_000;

fn check_speeds(field: &str, speeds: &[f64]) -> Result<(), InputError> {
    validate::each_in_range(field, speeds, -MAX_SPEED_RAD_S, MAX_SPEED_RAD_S, "rad/s")
}

fn check_fmax(fmax_hz: f64) -> Result<f64, InputError> {
    validate::each_in_range("fmax_hz", &[fmax_hz], MIN_FMAX_HZ, MAX_FMAX_HZ, "Hz")?;
    Ok(fmax_hz)
}

/// Speeds, wave numbers and frequency limit of a shell sweep. [`Default`] holds the command
/// line's defaults of `shell modes`: Ω = 0, n = 0…16, f_max = 1500 Hz.
///
/// ```
/// use tirevib::shell::ShellSettings;
/// let s = ShellSettings::default().speeds_rad_s(&[0.0, 100.0])?.n(2..=4)?.fmax_hz(800.0)?;
/// assert_eq!(s.get_n(), &[2, 3, 4]);
/// assert!(ShellSettings::default().n([201]).is_err());
/// # Ok::<(), tirevib::input::InputError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ShellSettings {
    speeds_rad_s: Vec<f64>,
    n: Vec<u32>,
    fmax_hz: f64,
}

impl Default for ShellSettings {
    fn default() -> Self {
        Self {
            speeds_rad_s: vec![0.0],
            n: (0..=16).collect(),
            fmax_hz: 1500.0,
        }
    }
}

impl ShellSettings {
    /// Rotation speeds Ω \[rad/s\], each in [−[`MAX_SPEED_RAD_S`], [`MAX_SPEED_RAD_S`]]. At
    /// least one.
    pub fn speeds_rad_s(mut self, speeds: &[f64]) -> Result<Self, InputError> {
        validate::non_empty("speeds_rad_s", speeds)?;
        check_speeds("speeds_rad_s", speeds)?;
        self.speeds_rad_s = speeds.to_vec();
        Ok(self)
    }

    /// Circumferential wave numbers n, each in [0, [`MAX_N`]], in the order given. At least
    /// one.
    pub fn n<I>(mut self, n: I) -> Result<Self, InputError>
    where
        I: IntoIterator,
        I::Item: Into<i64>,
    {
        let n = validate::wave_numbers("n", n, 0, MAX_N)?;
        validate::non_empty("n", &n)?;
        self.n = n;
        Ok(self)
    }

    /// Highest rotating-frame frequency searched \[Hz\], in [[`MIN_FMAX_HZ`], [`MAX_FMAX_HZ`]].
    pub fn fmax_hz(mut self, fmax_hz: f64) -> Result<Self, InputError> {
        self.fmax_hz = check_fmax(fmax_hz)?;
        Ok(self)
    }

    /// The speeds Ω \[rad/s\].
    pub fn get_speeds_rad_s(&self) -> &[f64] {
        &self.speeds_rad_s
    }

    /// The wave numbers n.
    pub fn get_n(&self) -> &[u32] {
        &self.n
    }

    /// The frequency limit \[Hz\].
    pub fn get_fmax_hz(&self) -> f64 {
        self.fmax_hz
    }
}

/// Which mode to find, and how to sample it. [`Default`] holds the command line's defaults
/// of `shell shape`: n = 9, m = 0 (the lowest antisymmetric, Love mode), Ω = 0, the default
/// direction, the bending family, f_max = 3000 Hz, 101 axial points, 73 angles, t = 0.
///
/// A mode is named by (n, m, direction, family): the parity follows from m (odd m symmetric,
/// even m antisymmetric, as the axial index of [`ShellMode`](super::ShellMode)).
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeSettings {
    n: u32,
    m: i32,
    speed_rad_s: f64,
    direction: Option<Direction>,
    in_plane: bool,
    fmax_hz: f64,
    points: usize,
    phi_points: usize,
    time_s: f64,
}

impl Default for ShapeSettings {
    fn default() -> Self {
        Self {
            n: 9,
            m: 0,
            speed_rad_s: 0.0,
            direction: None,
            in_plane: false,
            fmax_hz: 3000.0,
            points: 101,
            phi_points: 73,
            time_s: 0.0,
        }
    }
}

impl ShapeSettings {
    /// Circumferential wave number n in [0, [`MAX_N`]].
    pub fn n(mut self, n: u32) -> Result<Self, InputError> {
        self.n = validate::wave_numbers("n", [n], 0, MAX_N)?[0];
        Ok(self)
    }

    /// Axial index m (−1, 1, 3, … symmetric; 0, 2, 4, … antisymmetric).
    pub fn m(mut self, m: i32) -> Self {
        self.m = m;
        self
    }

    /// Rotation speed Ω \[rad/s\] in [−[`MAX_SPEED_RAD_S`], [`MAX_SPEED_RAD_S`]].
    pub fn speed_rad_s(mut self, speed: f64) -> Result<Self, InputError> {
        check_speeds("speed_rad_s", &[speed])?;
        self.speed_rad_s = speed;
        Ok(self)
    }

    /// Direction of travel; `None` (the default) is standing at Ω = 0 or n = 0, backward
    /// otherwise.
    pub fn direction(mut self, direction: Option<Direction>) -> Self {
        self.direction = direction;
        self
    }

    /// Count m in the in-plane family instead of the bending family.
    pub fn in_plane(mut self, in_plane: bool) -> Self {
        self.in_plane = in_plane;
        self
    }

    /// Search range for the mode \[Hz\], in [[`MIN_FMAX_HZ`], [`MAX_FMAX_HZ`]].
    pub fn fmax_hz(mut self, fmax_hz: f64) -> Result<Self, InputError> {
        self.fmax_hz = check_fmax(fmax_hz)?;
        Ok(self)
    }

    /// Axial points from −L/2 to L/2, in [2, [`MAX_POINTS`]].
    pub fn points(mut self, points: usize) -> Result<Self, InputError> {
        self.points = validate::count_in_range("points", points, 2, MAX_POINTS)?;
        Ok(self)
    }

    /// Angles from 0 to 2π of a field, in [2, [`MAX_PHI_POINTS`]].
    pub fn phi_points(mut self, phi_points: usize) -> Result<Self, InputError> {
        self.phi_points = validate::count_in_range("phi_points", phi_points, 2, MAX_PHI_POINTS)?;
        Ok(self)
    }

    /// Time t \[s\] of a field snapshot, in [−[`MAX_TIME_S`], [`MAX_TIME_S`]].
    pub fn time_s(mut self, time_s: f64) -> Result<Self, InputError> {
        validate::each_in_range("time_s", &[time_s], -MAX_TIME_S, MAX_TIME_S, "s")?;
        self.time_s = time_s;
        Ok(self)
    }

    /// The wave number n.
    pub fn get_n(&self) -> u32 {
        self.n
    }

    /// The axial index m.
    pub fn get_m(&self) -> i32 {
        self.m
    }

    /// The speed Ω \[rad/s\].
    pub fn get_speed_rad_s(&self) -> f64 {
        self.speed_rad_s
    }

    /// The requested direction (`None`: the default).
    pub fn get_direction(&self) -> Option<Direction> {
        self.direction
    }

    /// Whether m counts the in-plane family.
    pub fn get_in_plane(&self) -> bool {
        self.in_plane
    }

    /// The search range \[Hz\].
    pub fn get_fmax_hz(&self) -> f64 {
        self.fmax_hz
    }

    /// The number of axial points.
    pub fn get_points(&self) -> usize {
        self.points
    }

    /// The number of angles of a field.
    pub fn get_phi_points(&self) -> usize {
        self.phi_points
    }

    /// The time of a field snapshot \[s\].
    pub fn get_time_s(&self) -> f64 {
        self.time_s
    }
}
