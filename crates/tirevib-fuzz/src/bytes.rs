//! Reading structured values out of the fuzzer's bytes. Every read succeeds: past the end of
//! the input it returns zeros, so the empty input is the unchanged preset with the first
//! choice of every setting, and any prefix of an input is itself a meaningful input.

/// A cursor over the fuzzer's bytes.
#[derive(Debug, Clone)]
pub struct Bytes<'a> {
    data: &'a [u8],
}

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Self { data }
    }

    /// The next byte, 0 past the end.
    pub fn u8(&mut self) -> u8 {
        match self.data.split_first() {
            Some((&b, rest)) => {
                self.data = rest;
                b
            }
            None => 0,
        }
    }

    pub fn u16(&mut self) -> u16 {
        u16::from_le_bytes([self.u8(), self.u8()])
    }

    pub fn u64(&mut self) -> u64 {
        let mut b = [0u8; 8];
        for x in &mut b {
            *x = self.u8();
        }
        u64::from_le_bytes(b)
    }

    /// A number in [0, 1].
    pub fn unit(&mut self) -> f64 {
        self.u16() as f64 / u16::MAX as f64
    }

    /// An index below `n` (0 when `n` is 0).
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            self.u16() as usize % n
        }
    }

    /// One of `items` (which must not be empty).
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }

    /// A value of a tyre-file field whose preset value is `base` and whose physical bounds of
    /// |x| are `min_abs`, `max_abs`: mostly `base` unchanged; else any bit pattern (NaN,
    /// infinities, subnormals), a special value (zero, extremes, the bounds and their
    /// neighbours), or `base` scaled by 10^e with e in [-20, 20], sometimes negated.
    pub fn field_value(&mut self, base: f64, min_abs: Option<f64>, max_abs: Option<f64>) -> f64 {
        let tag = self.u8();
        match tag {
            0..=95 => base,
            96..=111 => f64::from_bits(self.u64()),
            112..=127 => {
                let mut special = vec![
                    0.0,
                    -0.0,
                    5e-324,
                    f64::MIN_POSITIVE,
                    1e-300,
                    1e300,
                    f64::MAX,
                    -f64::MAX,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::NAN,
                    -base,
                    base * (1.0 + f64::EPSILON),
                ];
                for b in [min_abs, max_abs].into_iter().flatten() {
                    special.extend([b, -b, next_up(b), next_down(b)]);
                }
                self.pick(&special)
            }
            _ => {
                let e = ((tag - 128) as f64 + self.unit()) / 128.0 * 40.0 - 20.0;
                let magnitude = if base != 0.0 { base.abs() } else { 1.0 };
                let sign = if self.u8() < 32 { -1.0 } else { 1.0 };
                sign * base.signum() * magnitude * 10f64.powf(e)
            }
        }
    }

    /// A finite setting in [-limit, limit] (a speed, a time): zero, uniform, log-uniform over
    /// 1e-6 … limit with either sign, or one of the ends.
    pub fn symmetric(&mut self, limit: f64) -> f64 {
        let tag = self.u8();
        let v = match tag {
            0..=63 => 0.0,
            64..=127 => limit * (2.0 * self.unit() - 1.0),
            128..=223 => {
                let hi = limit.log10();
                let e = -6.0 + (hi + 6.0) * self.unit();
                10f64.powf(e)
            }
            _ => limit,
        };
        let v = if tag % 2 == 1 { -v } else { v };
        v.clamp(-limit, limit)
    }

    /// A finite setting in [lo, hi] (0 < lo < hi), log-uniform, sometimes one of the ends.
    pub fn log_range(&mut self, lo: f64, hi: f64) -> f64 {
        match self.u8() {
            0..=7 => lo,
            8..=15 => hi,
            _ => {
                let (a, b) = (lo.log10(), hi.log10());
                10f64.powf(a + (b - a) * self.unit()).clamp(lo, hi)
            }
        }
    }

    /// A wave number: mostly in 0..small, sometimes anywhere in 0..=large.
    pub fn wave_number(&mut self, small: u32, large: u32) -> u32 {
        if self.u8() < 240 {
            self.u8() as u32 % small.max(1)
        } else {
            self.u16() as u32 % (large + 1)
        }
    }
}

fn next_up(x: f64) -> f64 {
    if x.is_finite() {
        f64::from_bits(x.to_bits() + 1)
    } else {
        x
    }
}

fn next_down(x: f64) -> f64 {
    if x.is_finite() && x > 0.0 {
        f64::from_bits(x.to_bits() - 1)
    } else {
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_past_the_end_are_zero_and_the_empty_input_keeps_the_base() {
        let mut b = Bytes::new(&[]);
        assert_eq!(b.u64(), 0);
        assert_eq!(b.field_value(2.5, None, Some(10.0)), 2.5);
        assert_eq!(b.symmetric(100.0), 0.0);
        assert_eq!(b.pick(&[7, 8, 9]), 7);
    }

    #[test]
    fn settings_stay_in_their_ranges() {
        let data: Vec<u8> = (0..4096u32).map(|i| ((i * 2654435761u32) >> 13) as u8).collect();
        let mut b = Bytes::new(&data);
        for _ in 0..500 {
            let s = b.symmetric(1e4);
            assert!(s.is_finite() && s.abs() <= 1e4, "{s}");
            let f = b.log_range(1e-3, 1e6);
            assert!((1e-3..=1e6).contains(&f), "{f}");
            assert!(b.wave_number(40, 200) <= 200);
        }
    }

    #[test]
    fn bounds_neighbours_are_just_outside_and_inside() {
        assert!(next_up(1e8) > 1e8 && next_down(1e8) < 1e8);
        assert_eq!(next_down(0.0), 0.0);
    }
}
