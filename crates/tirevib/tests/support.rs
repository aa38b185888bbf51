//! Helpers shared by the integration tests, independent of the library's own numerics.

/// A zero of `f` in [a, b] by bisection, refined until the midpoint is an endpoint (full
/// double precision), or `None` without a sign change.
pub fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> Option<f64> {
    let mut fa = f(a);
    if fa == 0.0 {
        return Some(a);
    }
    if fa.signum() == f(b).signum() {
        return None;
    }
    loop {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            return Some(m);
        }
        let fm = f(m);
        if fm == 0.0 {
            return Some(m);
        }
        if fm.signum() == fa.signum() {
            (a, fa) = (m, fm);
        } else {
            b = m;
        }
    }
}

/// The most significant digits of any number in `text` (`378.5` has 4, `6.455e10` 4,
/// `0.0200` 3, `380` 3): the digits of the mantissa without leading zeros.
pub fn max_significant_digits(text: &str) -> usize {
    let mut most = 0;
    let mut digits = String::new();
    let mut in_exponent = false;
    for c in text.chars().chain([' ']) {
        match c {
            '0'..='9' if !in_exponent => digits.push(c),
            '0'..='9' | '-' if in_exponent => {}
            '.' if !in_exponent => {}
            'e' if !digits.is_empty() && !in_exponent => in_exponent = true,
            _ => {
                most = most.max(digits.trim_start_matches('0').len());
                digits.clear();
                in_exponent = false;
            }
        }
    }
    most
}
