//! Variable names: uniqueness, and the character rules of the two naming conventions.
//!
//! For `structured`, fmpy parses each name with this Lark grammar (start symbol `name`, no whitespace
//! skipping):
//!
//! ```text
//! name         : identifier | "der(" identifier ("," unsignedinteger)? ")"
//! identifier   : bname arrayindices? ("." bname arrayindices?)*
//! bname        : nondigit (nondigit|digit)* | qname
//! qname        : "'" ( qchar | escape )+ "'"
//! arrayindices : "[" unsignedinteger ("," unsignedinteger)* "]"
//! ```
//!
//! Lark turns the grammar's escape literals into characters, so what fmpy accepts inside a `qname`
//! (measured with fmpy 0.3.32 over every ASCII character and every backslash pair) is: the printable
//! ASCII characters except `'` and `` ` ``, plus TAB, LF, FF and CR, plus the pair `\'`. A backslash on
//! its own is a character, so `'a\'` is a complete quoted name. Everything else (other control
//! characters, DEL, any non-ASCII character) is rejected.

use std::collections::HashSet;

use super::{Problem, Rule};
use crate::{ModelDescription, NamingConvention};

pub(super) fn check(md: &ModelDescription, out: &mut Vec<Problem>) {
    let mut seen = HashSet::new();
    for v in &md.model_variables {
        if !seen.insert(v.name.as_str()) {
            out.push(Problem::new(
                Rule::NameNotUnique,
                Some(&v.name),
                format!("the variable name \"{}\" is not unique", v.name),
            ));
        }
    }
    let structured = md.variable_naming_convention == Some(NamingConvention::Structured);
    for v in &md.model_variables {
        if structured {
            if !is_structured_name(&v.name) {
                out.push(Problem::new(
                    Rule::NameNotStructured,
                    Some(&v.name),
                    format!(
                        "\"{}\" is not a legal variable name for naming convention \"structured\"",
                        v.name
                    ),
                ));
            }
        } else {
            check_flat(&v.name, out);
        }
    }
}

fn check_flat(name: &str, out: &mut Vec<Problem>) {
    for (c, what) in [
        ('\r', "carriage return (U+000D)"),
        ('\n', "line feed (U+000A)"),
        ('\t', "tab (U+0009)"),
    ] {
        if name.contains(c) {
            out.push(Problem::new(
                Rule::NameIllegalCharacter,
                Some(name),
                format!("the name contains an illegal {what} character"),
            ));
        }
    }
}

/// Whether fmpy's structured-name grammar accepts `name` (see the module documentation).
fn is_structured_name(name: &str) -> bool {
    let s = name.as_bytes();
    if identifier_ends(s, 0).contains(&s.len()) {
        return true;
    }
    let Some(inner) = s.strip_prefix(b"der(") else {
        return false;
    };
    identifier_ends(inner, 0).into_iter().any(|e| {
        let rest = inner.get(e..).unwrap_or_default();
        rest == b")"
            || rest
                .strip_prefix(b",")
                .and_then(|r| r.strip_suffix(b")"))
                .is_some_and(|n| !n.is_empty() && n.iter().all(u8::is_ascii_digit))
    })
}

/// Every position at which an `identifier` starting at `i` can end (the grammar is ambiguous only
/// through `\'` in quoted names).
fn identifier_ends(s: &[u8], i: usize) -> Vec<usize> {
    let mut ends = Vec::new();
    for e in bname_ends(s, i) {
        let e = array_indices_end(s, e).unwrap_or(e);
        ends.push(e);
        if s.get(e) == Some(&b'.') {
            ends.extend(identifier_ends(s, e + 1));
        }
    }
    ends
}

fn bname_ends(s: &[u8], i: usize) -> Vec<usize> {
    match s.get(i) {
        Some(b'\'') => qname_ends(s, i),
        Some(c) if c.is_ascii_alphabetic() || *c == b'_' => {
            let len = s
                .get(i..)
                .unwrap_or_default()
                .iter()
                .take_while(|c| c.is_ascii_alphanumeric() || **c == b'_')
                .count();
            vec![i + len]
        }
        _ => Vec::new(),
    }
}

/// Ends of a quoted name opening at `s[i] == '\''`: after any later `'` that closes a non-empty body.
/// A `'` directly after a backslash may also continue the body (the escape `\'`).
fn qname_ends(s: &[u8], i: usize) -> Vec<usize> {
    let mut ends = Vec::new();
    let mut k = i + 1;
    while let Some(&c) = s.get(k) {
        if c == b'\'' {
            if k > i + 1 {
                ends.push(k + 1);
            }
            let escaped = k > i + 1 && s.get(k - 1) == Some(&b'\\');
            if !escaped {
                break;
            }
        } else if !is_qchar(c) {
            break;
        }
        k += 1;
    }
    ends
}

fn is_qchar(c: u8) -> bool {
    matches!(c, b'\t' | b'\n' | 0x0c | b'\r')
        || ((0x20..=0x7e).contains(&c) && c != b'\'' && c != b'`')
}

/// End of `"[" digits ("," digits)* "]"` at `i`, if one starts there.
fn array_indices_end(s: &[u8], i: usize) -> Option<usize> {
    if s.get(i) != Some(&b'[') {
        return None;
    }
    let mut k = i + 1;
    loop {
        let n = s
            .get(k..)?
            .iter()
            .take_while(|c| c.is_ascii_digit())
            .count();
        if n == 0 {
            return None;
        }
        k += n;
        match s.get(k)? {
            b',' => k += 1,
            b']' => return Some(k + 1),
            _ => return None,
        }
    }
}
