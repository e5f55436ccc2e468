//! A result row as the stepping thread hands it to the writer, and its CSV line. Eight bytes a
//! column: the stepping thread fills a row (every output of the closed loop, about 500 columns)
//! in about a microsecond, and the writer's core reads it back with few cache lines moved.

use super::number::{push_integer, push_real};
use model_description::BaseType;

/// One row's values in column order: a number per column (Integers and Booleans exactly as f64;
/// 0 for a String column) and, beside, the texts of the String columns in their order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Row {
    pub numbers: Vec<f64>,
    strings: Vec<String>,
    /// String columns filled so far; `strings` keeps the buffers of earlier rows.
    texts: usize,
}

impl Row {
    /// A row with room for `columns` values.
    pub fn with_capacity(columns: usize) -> Row {
        Row {
            numbers: Vec::with_capacity(columns),
            ..Row::default()
        }
    }

    /// Empties the row, keeping its room.
    pub fn clear(&mut self) {
        self.numbers.clear();
        self.texts = 0;
    }

    pub fn push_number(&mut self, x: f64) {
        self.numbers.push(x);
    }

    /// Several numeric columns at once.
    pub fn push_numbers(&mut self, x: &[f64]) {
        self.numbers.extend_from_slice(x);
    }

    /// A String column's value (its buffer reused: no allocation unless the text outgrows it).
    pub fn push_text(&mut self, text: &str) {
        self.numbers.push(0.0);
        match self.strings.get_mut(self.texts) {
            Some(s) => {
                s.clear();
                s.push_str(text);
            }
            None => self.strings.push(text.to_owned()),
        }
        self.texts += 1;
    }

    /// The texts of the String columns, in column order.
    pub fn texts(&self) -> &[String] {
        self.strings.get(..self.texts).unwrap_or_default()
    }

    /// The CSV line (newline included) of this row at `time`, the columns being of `kinds`: Reals
    /// in shortest round-trip form, Integers in decimal, Booleans as 0/1 (as fmpy writes them),
    /// Strings quoted with `"` doubled.
    pub fn write_line(&self, line: &mut Vec<u8>, time: f64, kinds: &[BaseType]) {
        line.clear();
        // Room for a row of 17-digit Reals at once, not a capacity check growing it value by value.
        line.reserve(24 * (self.numbers.len() + 1));
        push_real(line, time);
        let mut texts = self.texts().iter();
        for (x, kind) in self.numbers.iter().zip(kinds) {
            line.push(b',');
            match kind {
                BaseType::Real => push_real(line, *x),
                BaseType::Integer | BaseType::Enumeration => push_integer(line, *x as i32),
                BaseType::Boolean => line.push(if *x != 0.0 { b'1' } else { b'0' }),
                BaseType::String => push_quoted(line, texts.next().map_or("", String::as_str)),
            }
        }
        line.push(b'\n');
    }
}

/// `"text"` with every `"` doubled.
pub fn push_quoted(out: &mut Vec<u8>, text: &str) {
    out.push(b'"');
    for c in text.bytes() {
        if c == b'"' {
            out.push(b'"');
        }
        out.push(c);
    }
    out.push(b'"');
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_as_the_csv_writes_it() {
        let kinds = [
            BaseType::Real,
            BaseType::Integer,
            BaseType::Enumeration,
            BaseType::Boolean,
            BaseType::String,
            BaseType::Real,
        ];
        let mut row = Row::with_capacity(kinds.len());
        let mut line = Vec::new();
        let mut lines = String::new();
        for (text, x) in [("say \"hi\"", 0.1), ("", -2.5e-7)] {
            row.clear();
            for n in [1.0 / 3.0, -7.0, 3.0, 1.0] {
                row.push_number(n);
            }
            row.push_text(text);
            row.push_number(x);
            row.write_line(&mut line, 0.002, &kinds);
            lines.push_str(std::str::from_utf8(&line).unwrap());
        }
        assert_eq!(
            lines,
            "0.002,0.3333333333333333,-7,3,1,\"say \"\"hi\"\"\",0.1\n\
             0.002,0.3333333333333333,-7,3,1,\"\",-2.5e-7\n"
        );
        assert_eq!(row.texts(), [""]);
        assert_eq!(row.numbers.len(), kinds.len());
    }
}
