//! Field validation helpers. Every check names the field (as `section.key`), the offending
//! value and the allowed range, so the message can be shown to the user as it is.

use super::InputError;

/// `value` must be finite and `> 0`.
pub fn positive(field: &str, value: f64, unit: &str) -> Result<(), InputError> {
    finite(field, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(InputError::out_of_range(field, value, format!("> 0 {unit}")))
    }
}

/// `value` must be finite and `>= 0`.
pub fn non_negative(field: &str, value: f64, unit: &str) -> Result<(), InputError> {
    finite(field, value)?;
    if value >= 0.0 {
        Ok(())
    } else {
        Err(InputError::out_of_range(field, value, format!(">= 0 {unit}")))
    }
}

/// `value` must be finite and in the open interval `(lo, hi)`.
pub fn open_interval(field: &str, value: f64, lo: f64, hi: f64, unit: &str) -> Result<(), InputError> {
    finite(field, value)?;
    if value > lo && value < hi {
        Ok(())
    } else {
        Err(InputError::out_of_range(
            field,
            value,
            format!("in ({lo}, {hi}) {unit}"),
        ))
    }
}

/// `value` must be finite and in the closed interval `[lo, hi]`.
pub fn closed_interval(field: &str, value: f64, lo: f64, hi: f64, unit: &str) -> Result<(), InputError> {
    finite(field, value)?;
    if value >= lo && value <= hi {
        Ok(())
    } else {
        Err(InputError::out_of_range(
            field,
            value,
            format!("in [{lo}, {hi}] {unit}"),
        ))
    }
}

/// `value` must be finite (any sign).
pub fn finite(field: &str, value: f64) -> Result<(), InputError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(InputError::NotFinite {
            field: field.to_string(),
            value,
        })
    }
}

/// Every value of a sweep option must lie in `[lo, hi]` (the check of a settings builder; the
/// message is the command line's, `speeds_rad_s = "200000" is invalid: allowed range [-100000,
/// 100000] rad/s`, and [`InputError::for_field`] renames the field to an option name).
pub fn each_in_range(field: &str, values: &[f64], lo: f64, hi: f64, unit: &str) -> Result<(), InputError> {
    for &v in values {
        if !(lo..=hi).contains(&v) {
            return Err(InputError::bad_option(
                field,
                super::Num(v).to_string(),
                format!("allowed range [{}, {}] {unit}", super::Num(lo), super::Num(hi)),
            ));
        }
    }
    Ok(())
}

/// A count (points, samples) must lie in `[lo, hi]`.
pub fn count_in_range(field: &str, value: usize, lo: usize, hi: usize) -> Result<usize, InputError> {
    if (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(InputError::bad_option(
            field,
            value.to_string(),
            format!("allowed range [{lo}, {hi}]"),
        ))
    }
}

/// Wave numbers n must lie in `[lo, hi]`; any integer type converts (negative values are
/// reported, not wrapped).
pub fn wave_numbers<I>(field: &str, values: I, lo: u32, hi: u32) -> Result<Vec<u32>, InputError>
where
    I: IntoIterator,
    I::Item: Into<i64>,
{
    values
        .into_iter()
        .map(|n| {
            let n: i64 = n.into();
            u32::try_from(n)
                .ok()
                .filter(|n| (lo..=hi).contains(n))
                .ok_or_else(|| InputError::bad_option(field, n.to_string(), format!("allowed range [{lo}, {hi}]")))
        })
        .collect()
}

/// A list option must not be empty.
pub fn non_empty<T>(field: &str, values: &[T]) -> Result<(), InputError> {
    if values.is_empty() {
        Err(InputError::bad_option(field, "", "empty list"))
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_field_value_and_range() {
        let e = positive("ring.radius", -0.3, "m").unwrap_err().to_string();
        assert_eq!(e, "ring.radius = -0.3 is out of range: allowed > 0 m");
        let e = open_interval("shell.poisson_ratio", 0.7, -1.0, 0.5, "")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("shell.poisson_ratio = 0.7") && e.contains("(-1, 0.5)"),
            "{e}"
        );
        let e = non_negative("ring.pressure", f64::NAN, "Pa").unwrap_err().to_string();
        assert!(e.contains("ring.pressure") && e.contains("NaN"), "{e}");
        assert!(closed_interval("x", 1.0, 0.0, 1.0, "").is_ok());
    }
}
