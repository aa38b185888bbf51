//! The labels every model attaches to its modes: travel [`Direction`], axial [`Parity`] and the
//! reference [`Frame`] of a frequency. One definition for all models, so a forward wave of the
//! ring, the shell and the rolling tyre is the same value.
//!
//! This module is a leaf: models use it, it uses no model. Each label serialises as its
//! lower-case name (`"forward"`, `"symmetric"`, `"rotating"`), the spelling of the JSON and CSV
//! outputs and of the command-line options ([`Named`](crate::input::Named)).

use serde::{Deserialize, Serialize};

/// Travel direction of a wave **relative to the sense of rotation** (crate conventions):
/// a forward wave travels with the spin, a backward wave against it. With Ω = 0 (and for the
/// axisymmetric wave number n = 0) a mode is a standing wave.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// Travels in the sense of rotation (towards +θ for Ω > 0, towards −θ for Ω < 0).
    Forward,
    /// Travels against the rotation.
    Backward,
    /// A standing wave (at rest, or n = 0): forward and backward coincide.
    Standing,
}

crate::input::named!(Direction { "forward" => Forward, "backward" => Backward, "standing" => Standing });

impl Direction {
    /// The direction of a wave that travels towards **+θ** (`towards_plus`) or −θ on a tyre
    /// spinning at `speed_rad_s`: forward when it moves with the spin. At Ω = 0 "forward" means
    /// towards +θ (the sense a positive speed would turn).
    pub fn of_travel(towards_plus: bool, speed_rad_s: f64) -> Self {
        if towards_plus == (speed_rad_s >= 0.0) {
            Direction::Forward
        } else {
            Direction::Backward
        }
    }
}

/// Symmetry of a mode about the mid-plane x = 0 of a shell of finite length.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Parity {
    /// W and V even in x, U odd.
    Symmetric,
    /// W and V odd in x, U even.
    Antisymmetric,
}

crate::input::named!(Parity { "symmetric" => Symmetric, "antisymmetric" => Antisymmetric });

impl Parity {
    /// Both parities, symmetric first (the order of every listing).
    pub const BOTH: [Parity; 2] = [Parity::Symmetric, Parity::Antisymmetric];

    /// `Symmetric` when `symmetric` is true, else `Antisymmetric`.
    pub fn from_symmetric(symmetric: bool) -> Self {
        if symmetric {
            Parity::Symmetric
        } else {
            Parity::Antisymmetric
        }
    }

    /// Whether this is the symmetric class.
    pub fn is_symmetric(self) -> bool {
        self == Parity::Symmetric
    }

    /// The parity of the axial index m in the shell's numbering: odd m (−1, 1, 3, …) is
    /// symmetric, even m (0, 2, 4, …) antisymmetric.
    pub fn of_axial_index(m: i32) -> Self {
        if m.rem_euclid(2) == 1 {
            Parity::Symmetric
        } else {
            Parity::Antisymmetric
        }
    }
}

/// The frame a frequency is measured in (θ = φ − Ωt): a component e^{i(ωt + nθ)} at ω on the
/// tyre is at |ω − nΩ| in the space-fixed frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Frame {
    /// Co-rotating with the tyre (θ): what a sensor on the tread sees.
    Rotating,
    /// Fixed in space (φ): what a sensor on the road or the axle sees.
    Fixed,
}

crate::input::named!(Frame { "rotating" => Rotating, "fixed" => Fixed });

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::Named;

    #[test]
    fn names_are_the_output_spelling() {
        assert_eq!(Direction::Standing.to_string(), "standing");
        assert_eq!(serde_json::to_string(&Direction::Forward).unwrap(), "\"forward\"");
        assert_eq!(Parity::from_name("antisymmetric"), Some(Parity::Antisymmetric));
        assert_eq!(serde_json::to_string(&Frame::Fixed).unwrap(), "\"fixed\"");
    }

    #[test]
    fn travel_is_relative_to_the_spin() {
        assert_eq!(Direction::of_travel(true, 10.0), Direction::Forward);
        assert_eq!(Direction::of_travel(false, 10.0), Direction::Backward);
        assert_eq!(Direction::of_travel(true, -10.0), Direction::Backward);
        assert_eq!(Direction::of_travel(false, -10.0), Direction::Forward);
        assert_eq!(Direction::of_travel(true, 0.0), Direction::Forward);
    }

    #[test]
    fn axial_index_parity() {
        assert_eq!(Parity::of_axial_index(-1), Parity::Symmetric);
        assert_eq!(Parity::of_axial_index(0), Parity::Antisymmetric);
        assert_eq!(Parity::of_axial_index(3), Parity::Symmetric);
    }
}
