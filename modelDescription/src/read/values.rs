//! Lexical forms of the XSD simple types used by FMI 2.0 attributes, and of its enumerations.
//!
//! Each parser takes the attribute value (entities already resolved) and returns the value or the
//! message `invalid <type> "<text>"`. XSD collapses whitespace around numbers and booleans, so it is trimmed.

use crate::{Causality, DependencyKind, Initial, NamingConvention, Variability};

fn invalid(kind: &str, text: &str) -> String {
    format!("invalid {kind} \"{text}\"")
}

/// `xs:unsignedInt` (value references, indices, counts).
pub(crate) fn unsigned(text: &str) -> Result<u32, String> {
    text.trim()
        .parse()
        .map_err(|_| invalid("unsigned integer", text))
}

/// `xs:int`.
pub(crate) fn integer(text: &str) -> Result<i32, String> {
    text.trim().parse().map_err(|_| invalid("integer", text))
}

/// `xs:boolean`: `true`, `false`, `1`, `0`.
pub(crate) fn boolean(text: &str) -> Result<bool, String> {
    match text.trim() {
        "true" | "1" => Ok(true),
        "false" | "0" => Ok(false),
        _ => Err(invalid("boolean", text)),
    }
}

/// `xs:double`: `INF`, `+INF`, `-INF`, `NaN`, or a decimal with optional exponent (`1`, `-.5`, `2.5E-3`).
///
/// Rust's own spellings (`inf`, `infinity`, `nan`) are not XSD and are rejected.
pub(crate) fn double(text: &str) -> Result<f64, String> {
    let t = text.trim();
    match t {
        "INF" | "+INF" => return Ok(f64::INFINITY),
        "-INF" => return Ok(f64::NEG_INFINITY),
        "NaN" => return Ok(f64::NAN),
        _ => {}
    }
    let lexical = t
        .bytes()
        .all(|c| c.is_ascii_digit() || b"+-.eE".contains(&c));
    let has_digit = t.bytes().any(|c| c.is_ascii_digit());
    match t.parse::<f64>() {
        Ok(x) if lexical && has_digit => Ok(x),
        _ => Err(invalid("double", text)),
    }
}

/// Whitespace-separated list of `xs:unsignedInt` (`dependencies`); an empty list is legal.
pub(crate) fn unsigned_list(text: &str) -> Result<Vec<u32>, String> {
    text.split_ascii_whitespace()
        .map(|item| item.parse().map_err(|_| invalid("unsigned integer", item)))
        .collect()
}

/// Whitespace-separated list of dependency kinds (`dependenciesKind`).
pub(crate) fn dependency_kind_list(text: &str) -> Result<Vec<DependencyKind>, String> {
    text.split_ascii_whitespace().map(dependency_kind).collect()
}

fn dependency_kind(text: &str) -> Result<DependencyKind, String> {
    match text {
        "dependent" => Ok(DependencyKind::Dependent),
        "constant" => Ok(DependencyKind::Constant),
        "fixed" => Ok(DependencyKind::Fixed),
        "tunable" => Ok(DependencyKind::Tunable),
        "discrete" => Ok(DependencyKind::Discrete),
        _ => Err(invalid("dependency kind", text)),
    }
}

pub(crate) fn causality(text: &str) -> Result<Causality, String> {
    Causality::from_xml_name(text.trim()).ok_or_else(|| invalid("causality", text))
}

pub(crate) fn variability(text: &str) -> Result<Variability, String> {
    Variability::from_xml_name(text.trim()).ok_or_else(|| invalid("variability", text))
}

pub(crate) fn initial(text: &str) -> Result<Initial, String> {
    Initial::from_xml_name(text.trim()).ok_or_else(|| invalid("initial", text))
}

pub(crate) fn naming_convention(text: &str) -> Result<NamingConvention, String> {
    match text.trim() {
        "flat" => Ok(NamingConvention::Flat),
        "structured" => Ok(NamingConvention::Structured),
        _ => Err(invalid("variable naming convention", text)),
    }
}

#[cfg(test)]
#[allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod tests {
    use super::*;

    #[test]
    fn doubles_in_xsd_form() {
        assert_eq!(double("INF"), Ok(f64::INFINITY));
        assert_eq!(double("-INF"), Ok(f64::NEG_INFINITY));
        assert!(double("NaN").is_ok_and(f64::is_nan));
        assert_eq!(double(" 2.5E-3 "), Ok(2.5e-3));
        assert_eq!(double("-.5"), Ok(-0.5));
        assert_eq!(double("1e300"), Ok(1e300));
        for bad in ["inf", "nan", "infinity", "", "1,5", "e5", "0x10", "1.0f"] {
            assert!(double(bad).is_err(), "{bad} accepted");
        }
    }

    #[test]
    fn booleans_and_integers() {
        assert_eq!(boolean("1"), Ok(true));
        assert_eq!(boolean("false"), Ok(false));
        assert!(boolean("True").is_err());
        assert_eq!(unsigned("42"), Ok(42));
        assert_eq!(
            unsigned("abc"),
            Err("invalid unsigned integer \"abc\"".into())
        );
        assert!(unsigned("-1").is_err());
        assert_eq!(integer("-7"), Ok(-7));
        assert_eq!(unsigned_list(""), Ok(vec![]));
        assert_eq!(unsigned_list(" 1  2 3 "), Ok(vec![1, 2, 3]));
    }
}
