//! A result CSV as the master (or fmpy) writes it: a header of quoted or bare names, then one row of
//! numbers per communication point. Read by column.

use std::collections::HashMap;
use std::path::Path;

/// The recorded columns, by name and in the file's order. Equal tables: the same names in the same
/// order and the same values, bit for bit.
#[derive(Debug, Default, PartialEq)]
pub struct Table {
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
    index: HashMap<String, usize>,
}

/// The names of a header: bare, or quoted (a quoted name may hold commas, `"W[1,2]"`, and doubled
/// quotes).
fn header_names(header: &str) -> Vec<String> {
    let (mut names, mut name, mut quoted) = (Vec::new(), String::new(), false);
    let mut chars = header.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                name.push('"');
                chars.next();
            }
            '"' => quoted = !quoted,
            ',' if !quoted => names.push(std::mem::take(&mut name)),
            c => name.push(c),
        }
    }
    names.push(name);
    names
}

impl Table {
    /// Reads a table of numbers: a cell that is not a number fails the test, naming it.
    pub fn read(path: &Path) -> Table {
        Self::parse(path, |cell, at| {
            cell.parse()
                .unwrap_or_else(|e| panic!("{at}: {cell:?} is not a number: {e}"))
        })
    }

    /// Reads a table whose cells may be text (String variables): those read as NaN.
    pub fn read_text_as_nan(path: &Path) -> Table {
        Self::parse(path, |cell, _| cell.parse().unwrap_or(f64::NAN))
    }

    fn parse(path: &Path, number: impl Fn(&str, &str) -> f64) -> Table {
        let text =
            std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut lines = text.lines().enumerate().filter(|(_, l)| !l.is_empty());
        let (_, header) = lines
            .next()
            .unwrap_or_else(|| panic!("{}: empty", path.display()));
        let names = header_names(header);
        let mut columns = vec![Vec::new(); names.len()];
        for (n, line) in lines {
            let at = format!("{}:{}", path.display(), n + 1);
            let cells: Vec<&str> = line.split(',').collect();
            assert_eq!(cells.len(), names.len(), "{at}: cells in the row and names");
            for (column, cell) in columns.iter_mut().zip(cells) {
                column.push(number(cell, &at));
            }
        }
        let index = names
            .iter()
            .enumerate()
            .map(|(j, n)| (n.clone(), j))
            .collect();
        Table {
            names,
            columns,
            index,
        }
    }

    /// The column names, in the file's order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Rows after the header.
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The column `name` (the test fails if there is none).
    pub fn col(&self, name: &str) -> &[f64] {
        match self.index.get(name) {
            Some(j) => &self.columns[*j],
            None => panic!("no column {name} in {:?}", self.names),
        }
    }

    /// The largest |self - other| over the rows of column `name` (both tables must have it; rows
    /// past the shorter table's end are not compared).
    pub fn max_difference(&self, other: &Table, name: &str) -> f64 {
        self.col(name)
            .iter()
            .zip(other.col(name))
            .map(|(p, q)| (p - q).abs())
            .fold(0.0, f64::max)
    }

    /// Every row, in order (for comparing two tables value by value).
    pub fn rows(&self) -> Vec<Vec<f64>> {
        (0..self.len())
            .map(|i| self.columns.iter().map(|c| c[i]).collect())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::header_names;

    #[test]
    fn quoted_names_keep_their_commas() {
        assert_eq!(
            header_names(r#""time",x,"W[1,2]","a ""b""""#),
            ["time", "x", "W[1,2]", "a \"b\""]
        );
    }
}
