//! A serde serializer that writes nothing and fails on the first NaN or infinity, naming the
//! path of the offending value (`modes[3].f_fixed_hz`). Every result passes through it before
//! it is written, so no file ever receives a silent NaN (serde_json would turn it into `null`).
//!
//! The walk keeps no path: a finite result allocates nothing. When a non-finite number is
//! found, each enclosing sequence element or struct field adds its segment to the error on the
//! way out, and [`check`] formats the path from them.

use serde::ser::{self, Serialize};
use std::fmt;

/// The path of the first non-finite number.
#[derive(Debug)]
pub struct NonFinite(pub String);

impl fmt::Display for NonFinite {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "non-finite number at {}", self.0)
    }
}
impl std::error::Error for NonFinite {}

/// Check that every floating-point number in `value` is finite.
pub fn check<T: Serialize + ?Sized>(value: &T) -> Result<(), NonFinite> {
    value.serialize(Checker).map_err(Failure::into_non_finite)
}

/// One step of the path: a struct field or the position in a sequence, tuple or map.
#[derive(Debug)]
enum Segment {
    Key(&'static str),
    Index(usize),
}

/// The error of the walk.
#[derive(Debug)]
enum Failure {
    /// A non-finite number; its path from the innermost segment outwards.
    At(Vec<Segment>),
    /// A `Serialize` implementation failed with this message.
    Custom(String),
}

impl Failure {
    fn into_non_finite(self) -> NonFinite {
        match self {
            Failure::At(segments) => {
                let mut s = String::new();
                for seg in segments.iter().rev() {
                    match seg {
                        Segment::Index(i) => s.push_str(&format!("[{i}]")),
                        Segment::Key(k) => {
                            if !s.is_empty() {
                                s.push('.');
                            }
                            s.push_str(k);
                        }
                    }
                }
                NonFinite(if s.is_empty() { "<value>".into() } else { s })
            }
            Failure::Custom(msg) => NonFinite(msg),
        }
    }

    fn within(self, seg: Segment) -> Failure {
        match self {
            Failure::At(mut segments) => {
                segments.push(seg);
                Failure::At(segments)
            }
            custom => custom,
        }
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::At(_) => f.write_str("non-finite number"),
            Failure::Custom(msg) => f.write_str(msg),
        }
    }
}
impl std::error::Error for Failure {}
impl ser::Error for Failure {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        Failure::Custom(msg.to_string())
    }
}

struct Checker;

fn float(v: f64) -> R {
    if v.is_finite() {
        Ok(())
    } else {
        Err(Failure::At(Vec::new()))
    }
}

type R = Result<(), Failure>;

macro_rules! ok_scalars {
    ($($m:ident: $t:ty),*) => { $(fn $m(self, _v: $t) -> R { Ok(()) })* };
}

impl ser::Serializer for Checker {
    type Ok = ();
    type Error = Failure;
    type SerializeSeq = Seq;
    type SerializeTuple = Seq;
    type SerializeTupleStruct = Seq;
    type SerializeTupleVariant = Seq;
    type SerializeMap = Seq;
    type SerializeStruct = Seq;
    type SerializeStructVariant = Seq;

    ok_scalars!(serialize_bool: bool, serialize_i8: i8, serialize_i16: i16, serialize_i32: i32,
        serialize_i64: i64, serialize_u8: u8, serialize_u16: u16, serialize_u32: u32,
        serialize_u64: u64, serialize_char: char, serialize_str: &str, serialize_bytes: &[u8]);
    fn serialize_f32(self, v: f32) -> R {
        float(v as f64)
    }
    fn serialize_f64(self, v: f64) -> R {
        float(v)
    }
    fn serialize_none(self) -> R {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> R {
        v.serialize(self)
    }
    fn serialize_unit(self) -> R {
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> R {
        Ok(())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> R {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(self, _: &'static str, v: &T) -> R {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(self, _: &'static str, _: u32, _: &'static str, v: &T) -> R {
        v.serialize(self)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Seq, Failure> {
        Ok(Seq { index: 0 })
    }
    fn serialize_tuple(self, _: usize) -> Result<Seq, Failure> {
        Ok(Seq { index: 0 })
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Seq, Failure> {
        Ok(Seq { index: 0 })
    }
    fn serialize_tuple_variant(self, _: &'static str, _: u32, _: &'static str, _: usize) -> Result<Seq, Failure> {
        Ok(Seq { index: 0 })
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Seq, Failure> {
        Ok(Seq { index: 0 })
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Seq, Failure> {
        Ok(Seq { index: 0 })
    }
    fn serialize_struct_variant(self, _: &'static str, _: u32, _: &'static str, _: usize) -> Result<Seq, Failure> {
        Ok(Seq { index: 0 })
    }
}

/// Compound state: counts elements so the path can name `[k]`.
struct Seq {
    index: usize,
}

impl Seq {
    fn element<T: Serialize + ?Sized>(&mut self, v: &T, seg: impl FnOnce(usize) -> Segment) -> R {
        let index = self.index;
        self.index += 1;
        v.serialize(Checker).map_err(|e| e.within(seg(index)))
    }
    fn indexed<T: Serialize + ?Sized>(&mut self, v: &T) -> R {
        self.element(v, Segment::Index)
    }
}

macro_rules! seq_like {
    ($tr:ident, $m:ident) => {
        impl ser::$tr for Seq {
            type Ok = ();
            type Error = Failure;
            fn $m<T: Serialize + ?Sized>(&mut self, v: &T) -> R {
                self.indexed(v)
            }
            fn end(self) -> R {
                Ok(())
            }
        }
    };
}
seq_like!(SerializeSeq, serialize_element);
seq_like!(SerializeTuple, serialize_element);
seq_like!(SerializeTupleStruct, serialize_field);
seq_like!(SerializeTupleVariant, serialize_field);

impl ser::SerializeMap for Seq {
    type Ok = ();
    type Error = Failure;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, _k: &T) -> R {
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> R {
        self.indexed(v)
    }
    fn end(self) -> R {
        Ok(())
    }
}

macro_rules! struct_like {
    ($tr:ident) => {
        impl ser::$tr for Seq {
            type Ok = ();
            type Error = Failure;
            fn serialize_field<T: Serialize + ?Sized>(&mut self, key: &'static str, v: &T) -> R {
                self.element(v, |_| Segment::Key(key))
            }
            fn end(self) -> R {
                Ok(())
            }
        }
    };
}
struct_like!(SerializeStruct);
struct_like!(SerializeStructVariant);

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Serialize;

    #[derive(Serialize)]
    struct Row {
        n: i32,
        f_hz: f64,
        z: Option<[f64; 2]>,
    }

    #[test]
    fn finds_the_path_of_a_nan() {
        let rows = vec![
            Row {
                n: 1,
                f_hz: 1.0,
                z: None,
            },
            Row {
                n: 2,
                f_hz: 2.0,
                z: Some([0.0, f64::INFINITY]),
            },
        ];
        assert_eq!(check(&rows).unwrap_err().to_string(), "non-finite number at [1].z[1]");
        assert!(check(&rows[..1]).is_ok());
        #[derive(Serialize)]
        struct Top {
            modes: Vec<Row>,
        }
        let t = Top {
            modes: vec![Row {
                n: 0,
                f_hz: f64::NAN,
                z: None,
            }],
        };
        assert_eq!(check(&t).unwrap_err().0, "modes[0].f_hz");
    }

    #[test]
    fn names_a_nan_deep_in_nested_sequences() {
        #[derive(Serialize)]
        struct Map {
            tyre: &'static str,
            mobility: Vec<Vec<(f64, f64)>>,
            rows: Vec<Row>,
        }
        let mut mobility = vec![vec![(1.0, -1.0); 40]; 7];
        let rows = vec![Row {
            n: 0,
            f_hz: 1.0,
            z: Some([1.0, 2.0]),
        }];
        assert!(check(&Map {
            tyre: "t",
            mobility: mobility.clone(),
            rows: vec![],
        })
        .is_ok());
        mobility[5][31].1 = f64::NAN;
        let e = check(&Map {
            tyre: "t",
            mobility,
            rows,
        })
        .unwrap_err();
        assert_eq!(e.0, "mobility[5][31][1]");
        assert_eq!(e.to_string(), "non-finite number at mobility[5][31][1]");
        let mut deep = vec![vec![vec![vec![0.0_f32; 2]; 3]; 4]; 2];
        deep[1][3][2][0] = f32::NEG_INFINITY;
        assert_eq!(check(&deep).unwrap_err().0, "[1][3][2][0]");
        let by_key: std::collections::BTreeMap<&str, Vec<f64>> = [("a", vec![1.0]), ("b", vec![2.0, f64::NAN])].into();
        assert_eq!(check(&by_key).unwrap_err().0, "[1][1]");
        assert_eq!(check(&f64::INFINITY).unwrap_err().0, "<value>");
    }

    #[test]
    fn a_failing_serialize_keeps_its_message() {
        struct Refuses;
        impl Serialize for Refuses {
            fn serialize<S: serde::Serializer>(&self, _: S) -> Result<S::Ok, S::Error> {
                Err(serde::ser::Error::custom("cannot serialise this"))
            }
        }
        assert_eq!(check(&vec![Refuses]).unwrap_err().0, "cannot serialise this");
    }
}
