//! Every closed-form quantity of the paper for one tyre, as flat rows (the output of
//! `tirevib belt closed-form`).

use super::azimuthal::{rigid_rotation_frequency, rigid_rotation_k_theta, AzimuthalBelt};
use super::breathing::{bending_branch_frequency, BreathingBelt, PressureTerms};
use super::damping::{loss_factor, loss_factor_hysteretic};
use super::effective_mass::{effective_mass_ratio, ThicknessTable};
use super::geometry::{
    axial_tension, circumferential_tension, radius_from_arc_length, sidewall_tension, SidewallAngles,
};
use super::static_stiffness::SymmetricSidewall;
use crate::belt::{BeltParams, SidewallParams};
use crate::input::InputError;
use crate::numerics::diagnostics::{Warning, WarningKind, TARGET_ACCURACY};
use serde::Serialize;

/// One closed-form result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Quantity {
    /// Stable identifier (snake case), e.g. `k_theta_eq85`.
    pub key: String,
    /// What it is.
    pub name: String,
    /// Where it comes from in the paper, e.g. `Eq 85` or `Sec 4.2.2`.
    pub equation: String,
    /// The value, in `unit`.
    pub value: f64,
    /// Unit (`deg` for angles, `Hz` for frequencies, `1` for ratios).
    pub unit: String,
    /// How it was evaluated (inputs, variant, erratum).
    pub note: String,
}

/// Optional inputs: the symmetric-sidewall angle and the user's measurements to invert.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportOptions {
    /// φ_s \[rad\] for Eqs (43)–(48) and (94); default (φ_b + φ_r)/2.
    pub phi_s: Option<f64>,
    /// A measured rigid-rotation (n = 0 circumferential) frequency \[Hz\] → k_θ (Eqs 85, 86).
    pub rotation_frequency: Option<f64>,
    /// A measured sidewall arc length \[m\] → R_s, φ_b, φ_r (Eq 72, Appendix B).
    pub arc_length: Option<f64>,
    /// A resonance (f_0, Δf) \[Hz\] → loss factor (Section 4.2.2).
    pub bandwidth: Option<(f64, f64)>,
    /// A measured breathing (n = 0 radial) frequency \[Hz\] → a22 (Eq 93, Section 4.2.4).
    pub breathing_frequency: Option<f64>,
    /// Circumferential orders for the flat-plate bending branch (Eq 75).
    pub bending_orders: Vec<u32>,
    /// Sidewall thickness table for Eq (94).
    pub thickness: ThicknessTable,
}

impl Default for ReportOptions {
    fn default() -> Self {
        Self {
            phi_s: None,
            rotation_frequency: None,
            arc_length: None,
            bandwidth: None,
            breathing_frequency: None,
            bending_orders: vec![12, 18, 24, 30, 36],
            thickness: ThicknessTable::wrangler_table2(),
        }
    }
}

struct Rows(Vec<Quantity>);

impl Rows {
    fn push(&mut self, key: &str, name: &str, equation: &str, value: f64, unit: &str, note: impl Into<String>) {
        self.0.push(Quantity {
            key: key.to_string(),
            name: name.to_string(),
            equation: equation.to_string(),
            value,
            unit: unit.to_string(),
            note: note.into(),
        });
    }
}

/// [`report`] and the warnings of its numerical health: every row whose formula cancels —
/// estimated relative error ([`cancellation_error`](crate::numerics::diagnostics::cancellation_error)) above [`TARGET_ACCURACY`], kind
/// `cancellation` — namely Eq (93)'s stiffness (the breathing rows, a22 − a12²/a11) and the
/// denominator sin φ_s − (1 − p_iR_s/a_s) φ_s cos φ_s of the radial stiffness (Eq 47) and of
/// the static shapes behind the effective mass (Eqs 94–95), which cancels for a flat sidewall
/// (φ_s → 0). A frequency ∝ √stiffness carries half the stiffness's relative error. The
/// formulas' domains are errors of [`report`] itself (an arc length no sidewall has, a
/// bandwidth beyond 2 f_0, a non-positive Eq 93 stiffness), so only cancellation can pass
/// silently.
pub fn report_checked(
    belt: &BeltParams,
    sw: &SidewallParams,
    opts: &ReportOptions,
) -> Result<(Vec<Quantity>, Vec<Warning>), InputError> {
    let rows = report(belt, sw, opts)?;
    let limit = TARGET_ACCURACY;
    let ang = SidewallAngles::from_radius(sw.radius, sw.height, sw.rim_offset)?;
    let phi_s = opts.phi_s.unwrap_or_else(|| ang.phi_s());
    let stretch = belt.pressure * sw.radius / sw.extensional_stiffness;
    let ext = SymmetricSidewall { phi_s, stretch };
    let inext = SymmetricSidewall { phi_s, stretch: 0.0 };
    let br = BreathingBelt {
        radius: belt.radius,
        mass_per_area: belt.mass_per_area,
        pressure: belt.pressure,
        a11: belt.a11,
        a12: belt.a12,
        a22: belt.a22,
    };
    let (kept, dropped) = (
        br.stiffness_cancellation(PressureTerms::Kept),
        br.stiffness_cancellation(PressureTerms::Dropped),
    );
    let measures = [
        (
            "radial_stiffness",
            ext.denominator_cancellation(),
            "its denominator sin phi_s - (1 - p_i R_s/a_s) phi_s cos phi_s",
        ),
        (
            "radial_stiffness_inextensible",
            inext.denominator_cancellation(),
            "its denominator sin phi_s - phi_s cos phi_s",
        ),
        (
            "effective_mass_ratio",
            inext.denominator_cancellation(),
            "the denominator of its static shape",
        ),
        (
            "effective_mass_ratio_extensible",
            ext.denominator_cancellation(),
            "the denominator of its static shape",
        ),
        ("breathing_eq93", 0.5 * kept, "Eq 93's stiffness"),
        ("breathing_eq93_sidewall_mass", 0.5 * kept, "Eq 93's stiffness"),
        ("breathing_eq93_no_pi", 0.5 * dropped, "Eq 93's stiffness"),
        ("breathing_eq93_no_pi_sidewall_mass", 0.5 * dropped, "Eq 93's stiffness"),
        (
            "breathing_combination",
            br.combination_cancellation(),
            "a22 - a12^2/a11",
        ),
    ];
    let mut warnings = Vec::new();
    for (key, err, what) in measures {
        warnings.extend(Warning::above(WarningKind::Cancellation, err, limit, || {
            let value = rows.iter().find(|r| r.key == key).map_or(f64::NAN, |r| r.value);
            format!(
                "belt closed form {key} = {value}: {what} cancels (estimated relative error {err:.1e}, limit {limit:.0e}); fewer than 6 significant digits"
            )
        }));
    }
    Ok((rows, warnings))
}

/// Evaluate every closed form for the tyre at rest. Errors name the field or measurement
/// and the allowed range.
pub fn report(belt: &BeltParams, sw: &SidewallParams, opts: &ReportOptions) -> Result<Vec<Quantity>, InputError> {
    let mut q = Rows(Vec::new());
    let p = belt.pressure;
    let r_s = sw.radius;

    // Geometry and mass (Eq 72, Section 4.1.2).
    let ang = SidewallAngles::from_radius(r_s, sw.height, sw.rim_offset)?;
    let geo = format!("R_s = {r_s} m, H_s = {} m, d_r = {} m", sw.height, sw.rim_offset);
    q.push(
        "phi_b",
        "sidewall belt-end angle phi_b",
        "Eq 72",
        ang.phi_b.to_degrees(),
        "deg",
        geo.clone(),
    );
    q.push(
        "phi_r",
        "sidewall rim-end angle phi_r",
        "Eq 72",
        ang.phi_r.to_degrees(),
        "deg",
        geo,
    );
    let (phi_s, phi_note) = match opts.phi_s {
        Some(v) => (v, "given (--phi-s)"),
        None => (ang.phi_s(), "(phi_b + phi_r)/2"),
    };
    q.push(
        "phi_s",
        "symmetric-sidewall angle phi_s",
        "Eqs 43-48",
        phi_s.to_degrees(),
        "deg",
        phi_note,
    );
    let l_s = ang.arc_length(r_s);
    q.push(
        "arc_length",
        "sidewall arc length l_s = R_s (phi_b + phi_r)",
        "Sec 4.1.2",
        l_s,
        "m",
        "",
    );
    let ms_l = sw.mass_per_length * sw.mass_scale;
    q.push(
        "sidewall_mass_per_area",
        "sidewall mass per area M_s = M_s l_s x scale / l_s",
        "Sec 4.1.2",
        ms_l / l_s,
        "kg/m^2",
        format!("M_s l_s = {} kg/m, mass_scale = {}", sw.mass_per_length, sw.mass_scale),
    );

    // Mean tensions (Section 2.1.4, Eq 73).
    let (t_i, t_note) = match belt.circumferential_tension {
        Some(t) => (t, "belt.circumferential_tension"),
        None => (
            circumferential_tension(p, belt.radius, belt.mass_per_area, 0.0),
            "p_i R (at rest)",
        ),
    };
    q.push(
        "t_i",
        "belt circumferential tension t_i",
        "Sec 2.1.4",
        t_i,
        "N/m",
        t_note,
    );
    q.push(
        "t_s",
        "sidewall tension t_s = p_i R_s",
        "Eq 73",
        sidewall_tension(p, r_s),
        "N/m",
        "",
    );
    let s_i = axial_tension(p, r_s, ang.phi_b);
    q.push(
        "s_i",
        "belt axial tension s_i = p_i R_s sin phi_b",
        "Eq 73",
        s_i,
        "N/m",
        "",
    );
    let stretch = p * r_s / sw.extensional_stiffness;
    q.push(
        "sidewall_strain",
        "mean sidewall strain p_i R_s / a_s",
        "Eq 47",
        stretch,
        "1",
        "",
    );

    // Static stiffnesses (Eqs 47, 48).
    let ext = SymmetricSidewall { phi_s, stretch };
    let inext = SymmetricSidewall { phi_s, stretch: 0.0 };
    q.push(
        "radial_stiffness",
        "sidewall static radial stiffness F/delta",
        "Eq 47",
        ext.radial_stiffness(p),
        "Pa",
        "with p_i R_s / a_s",
    );
    q.push(
        "radial_stiffness_inextensible",
        "sidewall static radial stiffness F/delta, inextensible",
        "Eq 47",
        inext.radial_stiffness(p),
        "Pa",
        "p_i R_s / a_s neglected, as the paper evaluates it",
    );
    q.push(
        "axial_stiffness",
        "sidewall static axial stiffness F/delta = (p_i/2) cot phi_s",
        "Eq 48 (corrected)",
        ext.axial_stiffness(p),
        "Pa",
        "ERRATA: printed form lacks 1/2",
    );
    q.push(
        "axial_stiffness_as_printed",
        "Eq 48 as printed, p_i cot phi_s",
        "Eq 48 (printed)",
        ext.axial_stiffness_as_printed(p),
        "Pa",
        "wrong by a factor 2; for comparison only",
    );

    // Azimuthal modes (Eqs 84-86).
    let az = AzimuthalBelt::new(belt, sw, s_i);
    q.push(
        "azimuthal_stiffness",
        "G = g12 + 9 h12/(16 R^2) + s_i",
        "Eq 84",
        az.stiffness,
        "N/m",
        "",
    );
    let f85 = az.symmetric_mode(0);
    q.push(
        "rotation_frequency_eq85",
        "rigid-rotation (first symmetric azimuthal) frequency",
        "Eq 85",
        f85,
        "Hz",
        format!("k_theta = {} N/m^2", sw.k_theta),
    );
    q.push(
        "rotation_mode_edge_ratio",
        "rigid-rotation mode shape v(b/2)/v(0) = cos(kappa_v b/2)",
        "Eq 83",
        az.symmetric_mode_shape(f85, 0.5 * belt.width),
        "1",
        "1 = rigid",
    );
    q.push(
        "rotation_frequency_eq86",
        "rigid-rotation frequency, rigid-body limit",
        "Eq 86",
        rigid_rotation_frequency(belt.mass_per_area, belt.width, sw.k_theta),
        "Hz",
        "M omega^2 = 2 k_theta / b",
    );
    q.push(
        "azimuthal_antisymmetric_1",
        "first antisymmetric azimuthal mode",
        "Eq 85 (antisym.)",
        az.antisymmetric_mode(0),
        "Hz",
        "G kappa cot(kappa b/2) = -k_theta",
    );
    q.push(
        "azimuthal_symmetric_2",
        "second symmetric azimuthal mode",
        "Eq 85",
        az.symmetric_mode(1),
        "Hz",
        "",
    );
    if let Some(f) = opts.rotation_frequency {
        let note = format!("from the measured {f} Hz");
        q.push(
            "kappa_v",
            "azimuthal wavenumber kappa_v at the measured frequency",
            "Eq 84",
            az.wavenumber(std::f64::consts::TAU * f),
            "1/m",
            note.clone(),
        );
        q.push(
            "k_theta_eq85",
            "k_theta implied by the rigid-rotation frequency",
            "Eq 85",
            az.k_theta_for_frequency(f)?,
            "N/m^2",
            note.clone(),
        );
        q.push(
            "k_theta_eq86",
            "k_theta implied, rigid-body limit",
            "Eq 86",
            rigid_rotation_k_theta(belt.mass_per_area, belt.width, f),
            "N/m^2",
            note,
        );
    }

    // Breathing (Eq 93) and bending branch (Eq 75).
    let br = BreathingBelt {
        radius: belt.radius,
        mass_per_area: belt.mass_per_area,
        pressure: p,
        a11: belt.a11,
        a12: belt.a12,
        a22: belt.a22,
    };
    let added = 2.0 * ms_l / belt.width;
    q.push(
        "sidewall_added_mass",
        "smeared sidewall mass 2 M_s l_s / b",
        "App A.3",
        added,
        "kg/m^2",
        format!("mass_scale = {}", sw.mass_scale),
    );
    for (key, name, terms, m, note) in [
        (
            "breathing_eq93",
            "breathing frequency, sidewall impedance neglected",
            PressureTerms::Kept,
            0.0,
            "z_r = 0",
        ),
        (
            "breathing_eq93_sidewall_mass",
            "breathing frequency, full sidewall mass added",
            PressureTerms::Kept,
            added,
            "2 z_r/b = -2 M_s l_s omega^2/b",
        ),
        (
            "breathing_eq93_no_pi",
            "breathing frequency, p_i terms dropped",
            PressureTerms::Dropped,
            0.0,
            "z_r = 0; the paper's 373 Hz (Fig. 9 set)",
        ),
        (
            "breathing_eq93_no_pi_sidewall_mass",
            "breathing frequency, p_i terms dropped, full sidewall mass",
            PressureTerms::Dropped,
            added,
            "the paper's 314 Hz (Fig. 9 set)",
        ),
    ] {
        q.push(key, name, "Eq 93", br.frequency(terms, m)?, "Hz", note);
    }
    q.push(
        "breathing_combination",
        "a22 - a12^2/a11",
        "Sec 4.2.6",
        br.breathing_combination(),
        "N/m",
        "held fixed to keep the breathing frequency",
    );
    if let Some(f) = opts.breathing_frequency {
        q.push(
            "a22_from_breathing",
            "a22 implied by the breathing frequency",
            "Eq 93",
            br.a22_for_frequency(f),
            "N/m",
            format!("from the measured {f} Hz; a11, a12 held; z_r = 0"),
        );
    }
    for &n in &opts.bending_orders {
        q.push(
            &format!("bending_branch_n{n}"),
            &format!("flat-plate bending branch, n = {n}"),
            "Eq 75",
            bending_branch_frequency(belt.mass_per_area, belt.b22, t_i, belt.radius, n),
            "Hz",
            format!("b22 = {} N m, t_i = {t_i} N/m", belt.b22),
        );
    }

    // Effective sidewall mass (Eqs 94-95).
    q.push(
        "effective_mass_ratio",
        "effective sidewall mass ratio",
        "Eqs 94-95",
        effective_mass_ratio(&opts.thickness, belt.radius, r_s, &inext),
        "1",
        format!(
            "{}; symmetric sidewall at phi_s, p_i R_s/a_s neglected (as the paper), Simpson's rule",
            opts.thickness.origin
        ),
    );
    q.push(
        "effective_mass_ratio_extensible",
        "effective sidewall mass ratio, p_i R_s/a_s kept",
        "Eqs 94-95",
        effective_mass_ratio(&opts.thickness, belt.radius, r_s, &ext),
        "1",
        format!(
            "{}; static shape with p_i R_s/a_s = {stretch:.5}",
            opts.thickness.origin
        ),
    );

    // Identification from measured arc length and bandwidth.
    if let Some(l) = opts.arc_length {
        let r = radius_from_arc_length(l, sw.height, sw.rim_offset)?;
        let a = SidewallAngles::from_radius(r, sw.height, sw.rim_offset)?;
        let note = format!("from the measured l_s = {l} m");
        q.push(
            "r_s_from_arc_length",
            "sidewall radius R_s implied by the arc length",
            "Eq 72 + l_s",
            r,
            "m",
            note.clone(),
        );
        q.push(
            "phi_b_from_arc_length",
            "phi_b for that R_s",
            "Eq 72",
            a.phi_b.to_degrees(),
            "deg",
            note.clone(),
        );
        q.push(
            "phi_r_from_arc_length",
            "phi_r for that R_s",
            "Eq 72",
            a.phi_r.to_degrees(),
            "deg",
            note,
        );
    }
    if let Some((f0, df)) = opts.bandwidth {
        let note = format!("f_0 = {f0} Hz, df = {df} Hz");
        q.push(
            "loss_factor",
            "loss factor eta = df/f_0",
            "Sec 4.2.2",
            loss_factor(f0, df)?,
            "1",
            note.clone(),
        );
        q.push(
            "loss_factor_hysteretic",
            "loss factor, exact for one hysteretic resonance",
            "Sec 4.2.2",
            loss_factor_hysteretic(f0, df)?,
            "1",
            note + "; eta = r sqrt(1 - r^2/4)",
        );
    }
    Ok(q.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value(rows: &[Quantity], key: &str) -> f64 {
        rows.iter()
            .find(|r| r.key == key)
            .unwrap_or_else(|| panic!("no {key}"))
            .value
    }

    #[test]
    fn fig9_preset_report_has_the_paper_numbers() {
        let t = crate::tyre::preset("wrangler-fig9").unwrap().tyre;
        let (b, s) = t.belt().unwrap();
        let opts = ReportOptions {
            phi_s: Some(30f64.to_radians()),
            rotation_frequency: Some(53.5),
            ..Default::default()
        };
        let rows = report(b, s, &opts).unwrap();
        assert_eq!(value(&rows, "breathing_eq93_no_pi").round(), 373.0);
        assert_eq!(value(&rows, "breathing_eq93_no_pi_sidewall_mass").round(), 314.0);
        assert_eq!((value(&rows, "radial_stiffness_inextensible") / 1e5).round(), 27.0);
        assert_eq!((value(&rows, "axial_stiffness") / 1e4).round(), 19.0);
        assert_eq!((value(&rows, "k_theta_eq86") / 1e4).round(), 22.0);
        assert!((value(&rows, "phi_s") - 30.0).abs() < 1e-12);
        // Keys are unique.
        let mut keys: Vec<&str> = rows.iter().map(|r| r.key.as_str()).collect();
        keys.sort_unstable();
        let n = keys.len();
        keys.dedup();
        assert_eq!(keys.len(), n);
    }

    #[test]
    fn identification_rows_appear_only_when_asked() {
        let t = crate::tyre::preset("wrangler-fig13").unwrap().tyre;
        let (b, s) = t.belt().unwrap();
        let rows = report(b, s, &ReportOptions::default()).unwrap();
        assert!(rows
            .iter()
            .all(|r| !r.key.contains("from_") && r.key != "k_theta_eq85" && r.key != "loss_factor"));
        assert!((value(&rows, "effective_mass_ratio") - 0.92).abs() < 0.006);
        assert_eq!((value(&rows, "effective_mass_ratio_extensible") * 100.0).round(), 92.0);
        let opts = ReportOptions {
            arc_length: Some(0.110),
            bandwidth: Some((53.5, 2.14)),
            breathing_frequency: Some(376.0),
            ..Default::default()
        };
        let rows = report(b, s, &opts).unwrap();
        assert!((value(&rows, "r_s_from_arc_length") - 0.0955).abs() < 5e-5);
        assert!((value(&rows, "loss_factor") - 0.04).abs() < 1e-12);
        assert!(value(&rows, "a22_from_breathing") > 0.0);
        let bad = ReportOptions {
            arc_length: Some(0.5),
            ..Default::default()
        };
        assert!(report(b, s, &bad).unwrap_err().to_string().contains("arc length"));
    }
}
