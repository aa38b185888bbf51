//! Rows of a result (the library's plain-data row structs, the same ones the command line
//! renders as JSON/CSV) turned into columns: one numpy array per field, in the struct's field
//! order, under the field's JSON name.
//!
//! A small serde serializer collects each field's value as a [`Cell`]; a column of numbers
//! becomes `float64` (or `int64` when every value is an integer), booleans `bool`, strings a
//! numpy unicode array. A numeric column with missing values (`Option` fields such as the
//! rolling modes' `n`) becomes `float64` with NaN where the JSON has `null` (results are never
//! NaN otherwise, so `to_dicts()` turns NaN back into `None`); other columns with missing or
//! nested values are object arrays.

use numpy::{PyArray1, PyFixedUnicode};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde::ser::{self, Impossible, Serialize};

/// One field value of one row.
#[derive(Debug, Clone)]
enum Cell {
    /// A field the row struct skips when serialising (`skip_serializing_if`): the JSON row has
    /// no such key. In the columns it is missing like `Null`.
    Absent,
    Null,
    Bool(bool),
    Int(i64),
    Float(f64),
    Str(String),
    /// A nested value (list, map, struct), kept as JSON.
    Json(serde_json::Value),
}

/// Columns in field order.
#[derive(Debug, Default)]
pub struct Columns {
    names: Vec<&'static str>,
    cells: Vec<Vec<Cell>>,
    rows: usize,
}

#[derive(Debug)]
struct Unsupported(String);

impl std::fmt::Display for Unsupported {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for Unsupported {}
impl ser::Error for Unsupported {
    fn custom<T: std::fmt::Display>(msg: T) -> Self {
        Unsupported(msg.to_string())
    }
}

impl Columns {
    /// Collect `rows` (each a struct with named fields). `empty` gives the column names of an
    /// empty result (the row type's `Default`), so an empty table still has its columns.
    pub fn from_rows<T: Serialize>(rows: &[T], empty: Option<&T>) -> Result<Columns, String> {
        let mut cols = Columns::default();
        for r in rows {
            r.serialize(RowSer { cols: &mut cols }).map_err(|e| e.0)?;
            cols.rows += 1;
        }
        if rows.is_empty() {
            if let Some(e) = empty {
                e.serialize(RowSer { cols: &mut cols }).map_err(|e| e.0)?;
                for c in &mut cols.cells {
                    c.clear();
                }
            }
        }
        Ok(cols)
    }

    /// A dict {name: numpy array} in field order.
    pub fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, cells) in self.names.iter().zip(&self.cells) {
            d.set_item(*name, column(py, cells)?)?;
        }
        Ok(d)
    }

    /// For each column with skipped fields, a boolean numpy array: true where the JSON row has
    /// no such key.
    pub fn absent<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, cells) in self.names.iter().zip(&self.cells) {
            if cells.iter().any(|c| matches!(c, Cell::Absent)) {
                let mask: Vec<bool> = cells.iter().map(|c| matches!(c, Cell::Absent)).collect();
                d.set_item(*name, PyArray1::from_vec(py, mask))?;
            }
        }
        Ok(d)
    }
}

fn column<'py>(py: Python<'py>, cells: &[Cell]) -> PyResult<Bound<'py, PyAny>> {
    let all = |f: fn(&Cell) -> bool| cells.iter().all(f);
    if all(|c| matches!(c, Cell::Int(_))) && !cells.is_empty() {
        let v: Vec<i64> = cells
            .iter()
            .map(|c| if let Cell::Int(i) = c { *i } else { 0 })
            .collect();
        return Ok(PyArray1::from_vec(py, v).into_any());
    }
    let missing = |c: &Cell| matches!(c, Cell::Null | Cell::Absent);
    if all(|c| matches!(c, Cell::Int(_) | Cell::Float(_) | Cell::Null | Cell::Absent)) && !cells.iter().all(missing) {
        let v: Vec<f64> = cells
            .iter()
            .map(|c| match c {
                Cell::Int(i) => *i as f64,
                Cell::Float(x) => *x,
                _ => f64::NAN,
            })
            .collect();
        return Ok(PyArray1::from_vec(py, v).into_any());
    }
    if cells.is_empty() {
        return Ok(PyArray1::<f64>::zeros(py, 0, false).into_any());
    }
    if all(|c| matches!(c, Cell::Bool(_))) {
        let v: Vec<bool> = cells.iter().map(|c| matches!(c, Cell::Bool(true))).collect();
        return Ok(PyArray1::from_vec(py, v).into_any());
    }
    if all(|c| matches!(c, Cell::Str(_))) {
        let longest = cells
            .iter()
            .map(|c| if let Cell::Str(s) = c { s.chars().count() } else { 0 })
            .max()
            .unwrap_or(0);
        // Labels (`"forward"`, `"antisymmetric"`) fit a fixed-width unicode dtype built here
        // without a Python call; long texts go through numpy.array.
        match longest {
            0..=8 => return Ok(unicode::<8>(py, cells).into_any()),
            9..=16 => return Ok(unicode::<16>(py, cells).into_any()),
            17..=32 => return Ok(unicode::<32>(py, cells).into_any()),
            _ => {}
        }
    }
    let items = PyList::empty(py);
    for c in cells {
        items.append(cell(py, c)?)?;
    }
    let np = py.import("numpy")?;
    if all(|c| matches!(c, Cell::Str(_))) {
        return np.call_method1("array", (items,));
    }
    let kwargs = PyDict::new(py);
    kwargs.set_item("dtype", "object")?;
    let out = np.call_method("empty", (cells.len(),), Some(&kwargs))?;
    for (i, item) in items.iter().enumerate() {
        out.set_item(i, item)?;
    }
    Ok(out)
}

/// A numpy `<U{N}` array of strings of at most N characters.
fn unicode<'py, const N: usize>(py: Python<'py>, cells: &[Cell]) -> Bound<'py, PyArray1<PyFixedUnicode<N>>> {
    let v: Vec<PyFixedUnicode<N>> = cells
        .iter()
        .map(|c| {
            let mut a = [0u32; N];
            if let Cell::Str(s) = c {
                for (slot, ch) in a.iter_mut().zip(s.chars()) {
                    *slot = ch as u32;
                }
            }
            PyFixedUnicode(a)
        })
        .collect();
    PyArray1::from_vec(py, v)
}

fn cell<'py>(py: Python<'py>, c: &Cell) -> PyResult<Bound<'py, PyAny>> {
    Ok(match c {
        Cell::Null | Cell::Absent => py.None().into_bound(py),
        Cell::Bool(b) => pyo3::types::PyBool::new(py, *b).to_owned().into_any(),
        Cell::Int(i) => i.into_pyobject(py)?.into_any(),
        Cell::Float(x) => x.into_pyobject(py)?.into_any(),
        Cell::Str(s) => s.into_pyobject(py)?.into_any(),
        Cell::Json(v) => crate::py_value(py, v)?,
    })
}

/// Serializes one row (a struct) into the columns.
struct RowSer<'a> {
    cols: &'a mut Columns,
}

struct FieldSer<'a> {
    cols: &'a mut Columns,
    index: usize,
}

impl<'a> ser::Serializer for RowSer<'a> {
    type Ok = ();
    type Error = Unsupported;
    type SerializeSeq = Impossible<(), Unsupported>;
    type SerializeTuple = Impossible<(), Unsupported>;
    type SerializeTupleStruct = Impossible<(), Unsupported>;
    type SerializeTupleVariant = Impossible<(), Unsupported>;
    type SerializeMap = Impossible<(), Unsupported>;
    type SerializeStruct = FieldSer<'a>;
    type SerializeStructVariant = Impossible<(), Unsupported>;

    fn serialize_struct(self, _name: &'static str, _len: usize) -> Result<FieldSer<'a>, Unsupported> {
        Ok(FieldSer {
            cols: self.cols,
            index: 0,
        })
    }

    fn serialize_bool(self, _: bool) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_i8(self, _: i8) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_i16(self, _: i16) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_i32(self, _: i32) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_i64(self, _: i64) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_u8(self, _: u8) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_u16(self, _: u16) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_u32(self, _: u32) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_u64(self, _: u64) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_f32(self, _: f32) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_f64(self, _: f64) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_char(self, _: char) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_str(self, _: &str) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_none(self) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_some<T: ?Sized + Serialize>(self, _: &T) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_unit(self) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(self, _: &'static str, _: &T) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<(), Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Self::SerializeTupleStruct, Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, Unsupported> {
        Err(Unsupported("a result row must be a struct".into()))
    }
}

impl ser::SerializeStruct for FieldSer<'_> {
    type Ok = ();
    type Error = Unsupported;

    fn serialize_field<T: ?Sized + Serialize>(&mut self, key: &'static str, value: &T) -> Result<(), Unsupported> {
        let c = match value.serialize(CellSer) {
            Ok(c) => c,
            Err(_) => Cell::Json(serde_json::to_value(value).map_err(|e| Unsupported(e.to_string()))?),
        };
        self.push(key, c)
    }

    fn skip_field(&mut self, key: &'static str) -> Result<(), Unsupported> {
        self.push(key, Cell::Absent)
    }

    fn end(self) -> Result<(), Unsupported> {
        Ok(())
    }
}

impl FieldSer<'_> {
    fn push(&mut self, key: &'static str, c: Cell) -> Result<(), Unsupported> {
        let cols = &mut *self.cols;
        if cols.rows == 0 {
            cols.names.push(key);
            cols.cells.push(Vec::new());
        }
        let i = self.index;
        if cols.names.get(i) != Some(&key) {
            return Err(Unsupported(format!(
                "row {} has field {key} where {:?} was expected",
                cols.rows,
                cols.names.get(i)
            )));
        }
        cols.cells[i].push(c);
        self.index += 1;
        Ok(())
    }
}

/// Serializes one scalar field value.
struct CellSer;

impl ser::Serializer for CellSer {
    type Ok = Cell;
    type Error = Unsupported;
    type SerializeSeq = Impossible<Cell, Unsupported>;
    type SerializeTuple = Impossible<Cell, Unsupported>;
    type SerializeTupleStruct = Impossible<Cell, Unsupported>;
    type SerializeTupleVariant = Impossible<Cell, Unsupported>;
    type SerializeMap = Impossible<Cell, Unsupported>;
    type SerializeStruct = Impossible<Cell, Unsupported>;
    type SerializeStructVariant = Impossible<Cell, Unsupported>;

    fn serialize_bool(self, v: bool) -> Result<Cell, Unsupported> {
        Ok(Cell::Bool(v))
    }
    fn serialize_i8(self, v: i8) -> Result<Cell, Unsupported> {
        Ok(Cell::Int(v.into()))
    }
    fn serialize_i16(self, v: i16) -> Result<Cell, Unsupported> {
        Ok(Cell::Int(v.into()))
    }
    fn serialize_i32(self, v: i32) -> Result<Cell, Unsupported> {
        Ok(Cell::Int(v.into()))
    }
    fn serialize_i64(self, v: i64) -> Result<Cell, Unsupported> {
        Ok(Cell::Int(v))
    }
    fn serialize_u8(self, v: u8) -> Result<Cell, Unsupported> {
        Ok(Cell::Int(v.into()))
    }
    fn serialize_u16(self, v: u16) -> Result<Cell, Unsupported> {
        Ok(Cell::Int(v.into()))
    }
    fn serialize_u32(self, v: u32) -> Result<Cell, Unsupported> {
        Ok(Cell::Int(v.into()))
    }
    fn serialize_u64(self, v: u64) -> Result<Cell, Unsupported> {
        i64::try_from(v)
            .map(Cell::Int)
            .map_err(|_| Unsupported("integer above i64".into()))
    }
    fn serialize_f32(self, v: f32) -> Result<Cell, Unsupported> {
        Ok(Cell::Float(v.into()))
    }
    fn serialize_f64(self, v: f64) -> Result<Cell, Unsupported> {
        Ok(Cell::Float(v))
    }
    fn serialize_char(self, v: char) -> Result<Cell, Unsupported> {
        Ok(Cell::Str(v.to_string()))
    }
    fn serialize_str(self, v: &str) -> Result<Cell, Unsupported> {
        Ok(Cell::Str(v.to_string()))
    }
    fn serialize_none(self) -> Result<Cell, Unsupported> {
        Ok(Cell::Null)
    }
    fn serialize_some<T: ?Sized + Serialize>(self, value: &T) -> Result<Cell, Unsupported> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<Cell, Unsupported> {
        Ok(Cell::Null)
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, variant: &'static str) -> Result<Cell, Unsupported> {
        Ok(Cell::Str(variant.to_string()))
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(self, _: &'static str, value: &T) -> Result<Cell, Unsupported> {
        value.serialize(self)
    }

    fn serialize_bytes(self, _: &[u8]) -> Result<Cell, Unsupported> {
        Err(Unsupported("not a scalar".into()))
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<Cell, Unsupported> {
        Err(Unsupported("not a scalar".into()))
    }
    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<Cell, Unsupported> {
        Err(Unsupported("not a scalar".into()))
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, Unsupported> {
        Err(Unsupported("not a scalar".into()))
    }
    fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, Unsupported> {
        Err(Unsupported("not a scalar".into()))
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Self::SerializeTupleStruct, Unsupported> {
        Err(Unsupported("not a scalar".into()))
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, Unsupported> {
        Err(Unsupported("not a scalar".into()))
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, Unsupported> {
        Err(Unsupported("not a scalar".into()))
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self::SerializeStruct, Unsupported> {
        Err(Unsupported("not a scalar".into()))
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, Unsupported> {
        Err(Unsupported("not a scalar".into()))
    }
}
