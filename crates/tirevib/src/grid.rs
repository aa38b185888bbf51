//! [`Grid`]: a dense 2-D array stored row-major with its shape — the result type of maps
//! (wave number × frequency), mobilities (angle × frequency) and impulse responses
//! (angle × time). Row i is one key (n, θ), column j one frequency or time.
//!
//! It serialises as an array of rows (`[[…], […]]`), the layout of the JSON outputs; a row is a
//! plain slice, so it hands over to numpy or faer without copying element by element.

use serde::{Serialize, Serializer};
use std::ops::Index;

/// A dense `rows × cols` array, row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid<T> {
    rows: usize,
    cols: usize,
    data: Vec<T>,
}

impl<T> Grid<T> {
    /// A grid from its row-major data. Panics if `data.len() != rows * cols` (a programming
    /// error, not an input error).
    pub fn new(rows: usize, cols: usize, data: Vec<T>) -> Self {
        assert_eq!(data.len(), rows * cols, "grid data does not match its shape");
        Self { rows, cols, data }
    }

    /// A grid from equally long rows. Panics if the rows differ in length.
    pub fn from_rows(rows: Vec<Vec<T>>) -> Self {
        let cols = rows.first().map_or(0, Vec::len);
        let n = rows.len();
        let mut data = Vec::with_capacity(n * cols);
        for r in rows {
            assert_eq!(r.len(), cols, "grid rows differ in length");
            data.extend(r);
        }
        Self { rows: n, cols, data }
    }

    /// (rows, columns).
    pub fn shape(&self) -> (usize, usize) {
        (self.rows, self.cols)
    }

    /// Number of rows.
    pub fn nrows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn ncols(&self) -> usize {
        self.cols
    }

    /// Row `i` as a slice.
    pub fn row(&self, i: usize) -> &[T] {
        &self.data[i * self.cols..(i + 1) * self.cols]
    }

    /// The rows in order.
    pub fn rows(&self) -> impl ExactSizeIterator<Item = &[T]> + '_ {
        (0..self.rows).map(move |i| self.row(i))
    }

    /// The element in row `i`, column `j`, if inside the grid.
    pub fn get(&self, i: usize, j: usize) -> Option<&T> {
        (i < self.rows && j < self.cols).then(|| &self.data[i * self.cols + j])
    }

    /// All elements, row-major.
    pub fn as_slice(&self) -> &[T] {
        &self.data
    }

    /// The row-major data, consuming the grid.
    pub fn into_vec(self) -> Vec<T> {
        self.data
    }
}

impl<T> Index<(usize, usize)> for Grid<T> {
    type Output = T;
    fn index(&self, (i, j): (usize, usize)) -> &T {
        assert!(
            i < self.rows && j < self.cols,
            "grid index ({i}, {j}) out of {:?}",
            self.shape()
        );
        &self.data[i * self.cols + j]
    }
}

impl<T: Serialize> Serialize for Grid<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.rows())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn row_major_layout_and_nested_json() {
        let g = Grid::from_rows(vec![vec![1.0, 2.0, 3.0], vec![4.0, 5.0, 6.0]]);
        assert_eq!(g.shape(), (2, 3));
        assert_eq!(g[(1, 0)], 4.0);
        assert_eq!(g.row(0), &[1.0, 2.0, 3.0]);
        assert_eq!(g.get(2, 0), None);
        assert_eq!(serde_json::to_string(&g).unwrap(), "[[1.0,2.0,3.0],[4.0,5.0,6.0]]");
        assert_eq!(g.clone().into_vec(), vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        let e: Grid<f64> = Grid::from_rows(vec![]);
        assert_eq!(e.shape(), (0, 0));
    }
}
