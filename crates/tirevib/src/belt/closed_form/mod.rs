//! Closed-form estimates of the belt paper (`belt-sidewall-shell.txt`) and parameter
//! identification from measurements — each function documents its equation.
//!
//! | file | equations |
//! |---|---|
//! | [`geometry`] | Eq (72) sidewall angles from R_s, H_s, d_r; l_s = R_s(φ_b + φ_r) and R_s from a measured l_s (Appendix B); t_s = p_iR_s, s_i = p_iR_s sin φ_b (Eq 73); t_i = p_iR + MΩ²R² |
//! | [`static_stiffness`] | Eqs (43)–(46) static shapes, Eq (47) radial stiffness, Eq (48) axial stiffness (corrected and as printed) |
//! | [`azimuthal`] | Eq (77) n = 0 circumferential forced response, Eq (84) κ_v, Eq (85) symmetric modes and k_θ from a measured frequency, Eq (86) rigid-rotation limit |
//! | [`breathing`] | Eq (93) breathing frequency (p_i terms kept or dropped, with or without sidewall mass), a22 from a measured breathing frequency, Eq (75) flat-plate bending branch |
//! | [`effective_mass`] | Eqs (94)–(95) effective sidewall mass ratio from a thickness table (Table 2 shipped) |
//! | [`damping`] | Section 4.2.2 loss factor from a half-power bandwidth |
//! | [`report`](fn@report) | every quantity above for a tyre, as rows for `tirevib belt closed-form` |
//!
//! Conventions: SI units, angles in radians inside (degrees in the report), frequencies in Hz
//! at the interface and rad/s inside. All closed forms are for the tyre at rest (Ω = 0) and,
//! except the forced response [`azimuthal::AzimuthalResponse`], undamped.
//!
//! Errata handled here (see `ERRATA.md` and the README):
//! - Eq (48) lacks a factor 1/2: F/δ = (p_i/2) cot φ_s (1.9×10⁵ Pa for p_i = 2.2×10⁵ Pa,
//!   φ_s = 30°); verified in the tests from the shapes (43)–(46) and the forces (41)–(42). The
//!   printed form is reported next to it.
//! - "v_0 = −δ/2 sin φ_s" means v_0 = −δ/(2 sin φ_s).
//! - Eq (47) as printed gives 2.67×10⁶ Pa (stated 2.7×10⁶) with p_iR_s/a_s neglected.
//! - Eq (93): the stated 373 Hz and 314 Hz need the p_i terms dropped; both variants are given.
//! - Eq (94): the denominator is ∫h_s r_s dφ · ∫d_s² dφ.

pub mod azimuthal;
pub mod breathing;
pub mod damping;
pub mod effective_mass;
pub mod geometry;
pub mod report;
pub mod static_stiffness;

pub use azimuthal::{AzimuthalBelt, AzimuthalResponse};
pub use breathing::{bending_branch_frequency, BreathingBelt, PressureTerms};
pub use effective_mass::{effective_mass_ratio, ThicknessTable};
pub use geometry::{axial_tension, radius_from_arc_length, sidewall_tension, SidewallAngles};
pub use report::{report, report_checked, Quantity, ReportOptions};
pub use static_stiffness::{StaticShape, SymmetricSidewall};
