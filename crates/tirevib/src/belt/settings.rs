//! Sweep options of the belt model: [`BeltSettings`] (speed, orders, frequency grid, force and
//! response, angles) for [`map`](super::map), [`mobility`](super::mobility),
//! [`peaks`](fn@super::peaks) and [`impulse`](super::impulse).
//!
//! Every builder method validates its argument; the error names the field as the method does
//! (`fmax_hz`, `df_hz`, `force_at_m`, …), and the command line renames it to its option
//! ([`InputError::for_options`]). Checks that need the tyre (positions on the belt) and the
//! step against the limit (whatever the order of the calls) are in [`BeltSettings::check`],
//! which every entry function runs.

use super::sweep::{frequency_grid, Probe};
use super::{BeltParams, Component};
use crate::input::{validate, InputError};

/// Largest Fourier order N of a sum or map.
pub const MAX_NMAX: u32 = 2000;
/// Largest |n| of a peak search.
pub const MAX_N: i64 = 2000;
/// Smallest frequency limit and step \[Hz\].
pub const MIN_HZ: f64 = 1e-6;
/// Largest frequency limit \[Hz\].
pub const MAX_FMAX_HZ: f64 = 1e6;
/// Most frequencies of a grid (f_max / Δf).
pub const MAX_FREQUENCIES: f64 = 1e6;
/// Largest rotation speed |Ω| \[rad/s\].
pub const MAX_SPEED_RAD_S: f64 = 1e4;
/// Largest |θ| \[deg\].
pub const MAX_THETA_DEG: f64 = 360.0;
/// Tolerance of the automatic choice of N for [`mobility`](super::mobility) (`tirevib belt
/// mobility` without `--nmax`): the largest change |Y_N − Y_{N/2}| at any frequency, relative to
/// the peak of |Y_N|, allowed at every angle θ (1 %).
pub const AUTO_NMAX_TOLERANCE: f64 = 0.01;
/// Largest N the automatic choice tries (36 doubled four times).
pub const AUTO_NMAX_CAP: u32 = 576;

/// The automatic choice of N of a θ sum ([`BeltSettings::auto_nmax`]): starting at the
/// settings' N, N is doubled until the truncation change max_f |Y_N − Y_{N/2}| / max_f |Y_N|
/// is at most `tolerance` at every angle, or N reaches `cap` (each doubling is limited to
/// `cap`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AutoNmax {
    /// Largest allowed truncation change, a fraction of the peak in [1e-6, 1].
    pub tolerance: f64,
    /// Largest N tried, in [1, [`MAX_NMAX`]] and ≥ the starting N.
    pub cap: u32,
}

/// The options of a belt response sweep. [`Default`] holds the command line's defaults: at
/// rest, N = 36, f = 1, 2, …, 1000 Hz, a radial force and response at the belt centre, the
/// angles θ = 0°, 45°, 90°, 180° and the order n = 0 for peaks.
///
/// ```
/// use tirevib::belt::{BeltSettings, Component};
/// let s = BeltSettings::default().fmax_hz(300.0)?.df_hz(2.0)?.force(Component::Circumferential);
/// assert_eq!(s.frequencies_hz().len(), 150);
/// assert!(BeltSettings::default().nmax(5000).is_err());
/// # Ok::<(), tirevib::input::InputError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct BeltSettings {
    speed_rad_s: f64,
    nmax: u32,
    fmax_hz: f64,
    df_hz: f64,
    force: Component,
    response: Option<Component>,
    force_at_m: f64,
    response_at_m: f64,
    theta_deg: Vec<f64>,
    n: Vec<i64>,
    auto_nmax: Option<AutoNmax>,
}

impl Default for BeltSettings {
    fn default() -> Self {
        Self {
            speed_rad_s: 0.0,
            nmax: 36,
            fmax_hz: 1000.0,
            df_hz: 1.0,
            force: Component::Radial,
            response: None,
            force_at_m: 0.0,
            response_at_m: 0.0,
            theta_deg: vec![0.0, 45.0, 90.0, 180.0],
            n: vec![0],
            auto_nmax: None,
        }
    }
}

const ON_THE_BELT: &str = "m (the belt is b = belt.width wide)";

impl BeltSettings {
    /// Rotation speed Ω \[rad/s\] in [−[`MAX_SPEED_RAD_S`], [`MAX_SPEED_RAD_S`]]; with Ω ≠ 0
    /// the frequencies are the rotating frame's and n runs over negative values too.
    pub fn speed_rad_s(mut self, speed: f64) -> Result<Self, InputError> {
        validate::each_in_range("speed_rad_s", &[speed], -MAX_SPEED_RAD_S, MAX_SPEED_RAD_S, "rad/s")?;
        self.speed_rad_s = speed;
        Ok(self)
    }

    /// Highest Fourier order N in [0, [`MAX_NMAX`]] (maps: n = 0…N at rest, −N…N when
    /// rotating; sums over n = −N…N).
    pub fn nmax(mut self, nmax: u32) -> Result<Self, InputError> {
        if nmax > MAX_NMAX {
            return Err(InputError::bad_option(
                "nmax",
                nmax.to_string(),
                format!("allowed range [0, {MAX_NMAX}]"),
            ));
        }
        self.nmax = nmax;
        Ok(self)
    }

    /// Choose N of [`mobility`](super::mobility) automatically ([`AutoNmax`]): start at the
    /// settings' N ([`nmax`](Self::nmax), default 36), double it until every angle's truncation
    /// change is at most `tolerance` (a fraction of the peak, in [1e-6, 1]) or N reaches `cap`
    /// (in [N, [`MAX_NMAX`]] with N the starting N; set [`nmax`](Self::nmax) first,
    /// [`check`](Self::check) checks again and that N ≥ 1). Without this call N is used as
    /// given. Maps, peaks and impulse responses use N as given.
    ///
    /// ```
    /// use tirevib::belt::BeltSettings;
    /// let e = BeltSettings::default().auto_nmax(0.01, 20).unwrap_err();
    /// assert_eq!(
    ///     e.to_string(),
    ///     r#"nmax_cap = "20" is invalid: allowed range [36, 2000] (at least the first N tried, 36)"#
    /// );
    /// assert!(BeltSettings::default().nmax(8)?.auto_nmax(0.01, 20).is_ok());
    /// # Ok::<(), tirevib::input::InputError>(())
    /// ```
    pub fn auto_nmax(mut self, tolerance: f64, cap: u32) -> Result<Self, InputError> {
        validate::each_in_range("nmax_tolerance", &[tolerance], 1e-6, 1.0, "(a fraction of the peak)")?;
        Self::check_cap(self.nmax, cap)?;
        self.auto_nmax = Some(AutoNmax { tolerance, cap });
        Ok(self)
    }

    /// The cap of the automatic choice lies in [max(1, start), [`MAX_NMAX`]].
    fn check_cap(start: u32, cap: u32) -> Result<(), InputError> {
        let lo = start.max(1);
        if (lo..=MAX_NMAX).contains(&cap) {
            return Ok(());
        }
        let why = if start > 1 {
            format!(" (at least the first N tried, {start})")
        } else {
            String::new()
        };
        Err(InputError::bad_option(
            "nmax_cap",
            cap.to_string(),
            format!("allowed range [{lo}, {MAX_NMAX}]{why}"),
        ))
    }

    /// Highest frequency \[Hz\] in [[`MIN_HZ`], [`MAX_FMAX_HZ`]].
    pub fn fmax_hz(mut self, fmax_hz: f64) -> Result<Self, InputError> {
        validate::each_in_range("fmax_hz", &[fmax_hz], MIN_HZ, MAX_FMAX_HZ, "Hz")?;
        self.fmax_hz = fmax_hz;
        Ok(self)
    }

    /// Frequency step Δf \[Hz\]: the grid is Δf, 2Δf, …, ≤ f_max. In [[`MIN_HZ`], f_max] (set
    /// f_max first; [`check`](Self::check) checks again) and at most [`MAX_FREQUENCIES`]
    /// frequencies.
    pub fn df_hz(mut self, df_hz: f64) -> Result<Self, InputError> {
        Self::check_step(self.fmax_hz, df_hz)?;
        self.df_hz = df_hz;
        Ok(self)
    }

    fn check_step(fmax_hz: f64, df_hz: f64) -> Result<(), InputError> {
        validate::each_in_range("df_hz", &[df_hz], MIN_HZ, fmax_hz, "Hz (and <= fmax_hz)")?;
        if fmax_hz / df_hz > MAX_FREQUENCIES {
            return Err(InputError::bad_option(
                "df_hz",
                df_hz.to_string(),
                "more than 1000000 frequencies: increase df_hz",
            ));
        }
        Ok(())
    }

    /// Direction of the point force at θ = 0.
    pub fn force(mut self, force: Component) -> Self {
        self.force = force;
        self
    }

    /// Direction of the response; `None` (the default) is the force's direction.
    pub fn response(mut self, response: Option<Component>) -> Self {
        self.response = response;
        self
    }

    /// Axial position of the force \[m from the belt centre\]; it must lie on the belt, which
    /// [`check`](Self::check) verifies once the tyre is known.
    pub fn force_at_m(mut self, l: f64) -> Self {
        self.force_at_m = l;
        self
    }

    /// Axial position of the response \[m from the belt centre\] (checked by
    /// [`check`](Self::check)).
    pub fn response_at_m(mut self, l: f64) -> Self {
        self.response_at_m = l;
        self
    }

    /// Angles θ between force and response \[deg\], each in [−360, 360]. At least one.
    pub fn theta_deg(mut self, theta_deg: &[f64]) -> Result<Self, InputError> {
        validate::non_empty("theta_deg", theta_deg)?;
        validate::each_in_range("theta_deg", theta_deg, -MAX_THETA_DEG, MAX_THETA_DEG, "deg")?;
        self.theta_deg = theta_deg.to_vec();
        Ok(self)
    }

    /// Fourier orders n of a peak search, each in [−[`MAX_N`], [`MAX_N`]]. At least one.
    pub fn n(mut self, n: &[i64]) -> Result<Self, InputError> {
        validate::non_empty("n", n)?;
        if let Some(bad) = n.iter().find(|n| n.abs() > MAX_N) {
            return Err(InputError::bad_option(
                "n",
                bad.to_string(),
                format!("allowed range [-{MAX_N}, {MAX_N}]"),
            ));
        }
        self.n = n.to_vec();
        Ok(self)
    }

    /// The checks that need the tyre: both positions on the belt, |l| ≤ b/2; the step
    /// against the limit; with [`auto_nmax`](Self::auto_nmax), a starting N ≥ 1 and a cap ≥ it.
    pub fn check(&self, belt: &BeltParams) -> Result<(), InputError> {
        Self::check_step(self.fmax_hz, self.df_hz)?;
        if let Some(a) = self.auto_nmax {
            if self.nmax < 1 {
                return Err(InputError::bad_option(
                    "nmax",
                    self.nmax.to_string(),
                    "the automatic choice of N starts at N >= 1",
                ));
            }
            Self::check_cap(self.nmax, a.cap)?;
        }
        let half = 0.5 * belt.width;
        validate::each_in_range("force_at_m", &[self.force_at_m], -half, half, ON_THE_BELT)?;
        validate::each_in_range("response_at_m", &[self.response_at_m], -half, half, ON_THE_BELT)
    }

    /// The speed Ω \[rad/s\].
    pub fn get_speed_rad_s(&self) -> f64 {
        self.speed_rad_s
    }

    /// The highest order N (with [`auto_nmax`](Self::auto_nmax), the first N tried).
    pub fn get_nmax(&self) -> u32 {
        self.nmax
    }

    /// The automatic choice of N, if any ([`auto_nmax`](Self::auto_nmax)).
    pub fn get_auto_nmax(&self) -> Option<AutoNmax> {
        self.auto_nmax
    }

    /// The frequency limit \[Hz\].
    pub fn get_fmax_hz(&self) -> f64 {
        self.fmax_hz
    }

    /// The frequency step \[Hz\].
    pub fn get_df_hz(&self) -> f64 {
        self.df_hz
    }

    /// The force direction.
    pub fn get_force(&self) -> Component {
        self.force
    }

    /// The response direction (the force's unless set).
    pub fn get_response(&self) -> Component {
        self.response.unwrap_or(self.force)
    }

    /// The force position \[m\].
    pub fn get_force_at_m(&self) -> f64 {
        self.force_at_m
    }

    /// The response position \[m\].
    pub fn get_response_at_m(&self) -> f64 {
        self.response_at_m
    }

    /// The angles θ \[deg\].
    pub fn get_theta_deg(&self) -> &[f64] {
        &self.theta_deg
    }

    /// The orders of a peak search.
    pub fn get_n(&self) -> &[i64] {
        &self.n
    }

    /// The frequency grid Δf, 2Δf, …, ≤ f_max \[Hz\].
    pub fn frequencies_hz(&self) -> Vec<f64> {
        frequency_grid(self.fmax_hz, self.df_hz)
    }

    /// The force and the response as a [`Probe`].
    pub fn probe(&self) -> Probe {
        Probe {
            force: self.force,
            force_at: self.force_at_m,
            response: self.get_response(),
            response_at: self.response_at_m,
        }
    }
}
