//! Result rows kept in memory instead of (or beside no) CSV: what a library caller such as the Python
//! package reads after the run. The values are the ones the CSV writer would format, so a table and
//! the CLI's CSV of the same run hold the same numbers bit for bit.

use crate::output::Row;

/// Every recorded row of a run, row-major.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// Communication points t_k of the rows (s).
    pub times: Vec<f64>,
    /// `numbers[r * columns + j]`: column j of row r (Integers and Booleans exactly as f64, 0 for a
    /// String column).
    pub numbers: Vec<f64>,
    /// The String columns' texts, row-major over the String columns only.
    pub texts: Vec<String>,
    pub columns: usize,
}

impl Table {
    /// The most values reserved up front (64 MiB of f64).
    pub const RESERVED: usize = 1 << 23;

    /// A table of `columns` columns with room for `rows` rows (reserved up front: no allocation
    /// while stepping unless a run records more rows than announced, or has String columns).
    pub fn with_capacity(columns: usize, rows: usize) -> Table {
        Table {
            times: Vec::with_capacity(rows),
            numbers: Vec::with_capacity(rows.saturating_mul(columns)),
            texts: Vec::new(),
            columns,
        }
    }

    /// Appends the row recorded at `time`.
    pub fn push(&mut self, time: f64, row: &Row) {
        self.times.push(time);
        self.numbers.extend_from_slice(&row.numbers);
        self.texts.extend(row.texts().iter().cloned());
    }

    pub fn rows(&self) -> usize {
        self.times.len()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_appended_row_major() {
        let mut table = Table::with_capacity(2, 2);
        let mut row = Row::with_capacity(2);
        for (t, x) in [(0.0, 1.5), (0.1, -2.0)] {
            row.clear();
            row.push_number(x);
            row.push_text(&format!("at {t}"));
            table.push(t, &row);
        }
        assert_eq!(table.rows(), 2);
        assert_eq!(table.times, [0.0, 0.1]);
        assert_eq!(table.numbers, [1.5, 0.0, -2.0, 0.0]);
        assert_eq!(table.texts, ["at 0", "at 0.1"]);
    }
}
