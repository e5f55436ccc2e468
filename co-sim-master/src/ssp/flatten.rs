//! Nested systems flattened at read time (SSP 1.0 Section 5.3.2, 5.3.5).
//!
//! Every `ssd:Connection` of every system is first written with full element paths ("Sub.Inner.Comp";
//! the system's own connectors as the path of the system itself, "" for the root). In those terms a
//! connector of a nested system S, input or output, is driven by exactly one connection: the one ending
//! at (S, connector), outside S for an input, inside S for an output. A connection ending at a
//! component is followed back through such connectors until it starts at a component (or at an input
//! of the root system); the transformations met on the way compose (end = f2 (f1 x + o1) + o2).

use crate::system::{Connection, Origin, Transformation};
use std::collections::HashMap;

/// One end of a connection: the full path of the element ("" = the root system) and the connector.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct End {
    pub element: String,
    pub connector: String,
}

/// A connection as written in some system, its ends as full paths.
#[derive(Clone, Debug, PartialEq)]
pub struct Raw {
    pub start: End,
    pub end: End,
    pub transformation: Option<Transformation>,
    pub suppress_unit_conversion: bool,
    pub origin: Origin,
}

/// The systems of the description: full path ("" = root) -> names of its declared connectors.
pub type Systems = HashMap<String, Vec<String>>;

/// Problems found while flattening, with where they were written.
pub type Problems = Vec<(Origin, String)>;

/// The flat connections: component to component, or from a root input ("" start) or to a root
/// output ("" end). Connections ending at a nested system's connector are consumed on the way. A
/// flat connection carries the origin of its last link (where the component input was written),
/// or for a root input that of its first (where the root connector was connected).
pub fn flatten(raw: &[Raw], systems: &Systems, problems: &mut Problems) -> Vec<Connection> {
    let mut by_end: HashMap<&End, Vec<&Raw>> = HashMap::new();
    for r in raw {
        by_end.entry(&r.end).or_default().push(r);
        for e in [&r.start, &r.end] {
            check_declared(e, systems, &r.origin, problems);
        }
    }
    let mut out = Vec::new();
    for r in raw {
        let nested_end = !r.end.element.is_empty() && systems.contains_key(&r.end.element);
        if nested_end {
            continue;
        }
        if let Some(c) = trace(r, &by_end, systems, raw.len(), problems) {
            out.push(c);
        }
    }
    out
}

/// A connector named on a system must be declared in that system's `ssd:Connectors`.
pub fn check_declared(e: &End, systems: &Systems, origin: &Origin, problems: &mut Problems) {
    if let Some(declared) = systems.get(&e.element) {
        if !declared.contains(&e.connector) {
            let which = if e.element.is_empty() {
                "the root system".to_owned()
            } else {
                format!("system {:?}", e.element)
            };
            problems.push((
                origin.clone(),
                format!("{which} has no connector {:?}", e.connector),
            ));
        }
    }
}

/// Follows `last` back to a component (or a root input); `None` after a problem.
fn trace(
    last: &Raw,
    by_end: &HashMap<&End, Vec<&Raw>>,
    systems: &Systems,
    limit: usize,
    problems: &mut Problems,
) -> Option<Connection> {
    let mut transformation = last.transformation.clone();
    let mut suppress = last.suppress_unit_conversion;
    let mut start = &last.start;
    // Where the chain's first connection was written: a root input is reported there.
    let mut first = &last.origin;
    let mut steps = 0;
    while !start.element.is_empty() && systems.contains_key(&start.element) {
        let drivers = by_end.get(start).map_or(&[][..], Vec::as_slice);
        let driver = match drivers {
            [d] => *d,
            [] => {
                problems.push((last.origin.clone(), format!(
                    "connector {:?} of system {:?} is dangling: no connection drives it (for an input, from the enclosing system; for an output, from inside {:?})",
                    start.connector, start.element, start.element
                )));
                return None;
            }
            many => {
                let lines: Vec<String> = many.iter().map(|d| d.origin.to_string()).collect();
                problems.push((
                    last.origin.clone(),
                    format!(
                        "connector {:?} of system {:?} is driven by {} connections ({})",
                        start.connector,
                        start.element,
                        many.len(),
                        lines.join(", ")
                    ),
                ));
                return None;
            }
        };
        steps += 1;
        if steps > limit {
            problems.push((
                last.origin.clone(),
                "the connections through system connectors form a cycle".into(),
            ));
            return None;
        }
        transformation = match compose(driver.transformation.clone(), transformation) {
            Ok(t) => t,
            Err(m) => {
                problems.push((last.origin.clone(), format!("{m} (at {})", driver.origin)));
                return None;
            }
        };
        suppress |= driver.suppress_unit_conversion;
        start = &driver.start;
        first = &driver.origin;
    }
    let origin = if start.element.is_empty() {
        first
    } else {
        &last.origin
    };
    Some(Connection {
        start_element: start.element.clone(),
        start_connector: start.connector.clone(),
        end_element: last.end.element.clone(),
        end_connector: last.end.connector.clone(),
        transformation,
        suppress_unit_conversion: suppress,
        origin: origin.clone(),
    })
}

/// `first` (nearer the source) followed by `then`.
fn compose(
    first: Option<Transformation>,
    then: Option<Transformation>,
) -> Result<Option<Transformation>, &'static str> {
    match (first, then) {
        (Some(a), Some(b)) => a.then(b).map(Some),
        (a, b) => Ok(a.or(b)),
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    fn end(element: &str, connector: &str) -> End {
        End {
            element: element.into(),
            connector: connector.into(),
        }
    }

    fn conn(from: (&str, &str), to: (&str, &str), t: Option<Transformation>, line: usize) -> Raw {
        Raw {
            start: end(from.0, from.1),
            end: end(to.0, to.1),
            transformation: t,
            suppress_unit_conversion: false,
            origin: Origin {
                file: "s.ssd".into(),
                line,
            },
        }
    }

    fn lin(factor: f64, offset: f64) -> Option<Transformation> {
        Some(Transformation::Linear { factor, offset })
    }

    fn systems(list: &[(&str, &[&str])]) -> Systems {
        list.iter()
            .map(|(p, c)| (p.to_string(), c.iter().map(|s| s.to_string()).collect()))
            .collect()
    }

    #[test]
    fn chains_through_two_levels_compose_linear_transformations() {
        // src -> A.in (2x+1) -> A.B.in (3x+0.5) -> A.B.c.u; A.B.c.y -> A.B.out -> A.out (x-1) -> dst.u
        let raw = [
            conn(("src", "y"), ("A", "in"), lin(2.0, 1.0), 10),
            conn(("A", "in"), ("A.B", "in"), lin(3.0, 0.5), 11),
            conn(("A.B", "in"), ("A.B.c", "u"), None, 12),
            conn(("A.B.c", "y"), ("A.B", "out"), None, 13),
            conn(("A.B", "out"), ("A", "out"), None, 14),
            conn(("A", "out"), ("dst", "u"), lin(1.0, -1.0), 15),
        ];
        let sys = systems(&[("", &[]), ("A", &["in", "out"]), ("A.B", &["in", "out"])]);
        let mut problems = Vec::new();
        let flat = flatten(&raw, &sys, &mut problems);
        assert!(problems.is_empty(), "{problems:?}");
        assert_eq!(flat.len(), 2);
        let c = &flat[0];
        assert_eq!(
            (c.start_element.as_str(), c.end_element.as_str()),
            ("src", "A.B.c")
        );
        // 3 (2x + 1) + 0.5 = 6x + 3.5
        assert_eq!(c.transformation, lin(6.0, 3.5));
        assert_eq!(
            c.origin.line, 12,
            "reported where the component end was written"
        );
        let c = &flat[1];
        assert_eq!(
            (c.start_element.as_str(), c.end_element.as_str()),
            ("A.B.c", "dst")
        );
        assert_eq!(c.transformation, lin(1.0, -1.0));
    }

    #[test]
    fn root_connectors_stay_as_empty_elements() {
        let raw = [
            conn(("", "x"), ("S", "in"), None, 3),
            conn(("S", "in"), ("S.c", "u"), lin(2.0, 0.0), 4),
            conn(("S.c", "y"), ("", "out"), None, 5),
        ];
        let sys = systems(&[("", &["x", "out"]), ("S", &["in"])]);
        let mut problems = Vec::new();
        let flat = flatten(&raw, &sys, &mut problems);
        assert!(problems.is_empty(), "{problems:?}");
        assert_eq!(flat[0].start_element, "");
        assert_eq!(flat[0].start_connector, "x");
        assert_eq!(flat[0].transformation, lin(2.0, 0.0));
        assert_eq!(
            flat[0].origin.line, 3,
            "a root input is reported where it is connected"
        );
        assert_eq!(
            (flat[1].end_element.as_str(), flat[1].end_connector.as_str()),
            ("", "out")
        );
    }

    #[test]
    fn dangling_undeclared_doubly_driven_and_mapping_chains_are_problems() {
        let map = Some(Transformation::Integer(vec![(1, 2)]));
        let raw = [
            conn(("S", "in"), ("S.c", "u"), None, 7), // nobody drives S.in
            conn(("S", "nope"), ("S.c", "v"), None, 8), // S has no connector nope (and dangling)
            conn(("a", "y"), ("T", "in"), None, 9),
            conn(("b", "y"), ("T", "in"), None, 10),
            conn(("T", "in"), ("T.c", "u"), None, 11), // driven twice
            conn(("a", "i"), ("M", "in"), map.clone(), 12),
            conn(("M", "in"), ("M.c", "i"), lin(2.0, 0.0), 13), // mapping then linear
        ];
        let sys = systems(&[("", &[]), ("S", &["in"]), ("T", &["in"]), ("M", &["in"])]);
        let mut problems = Vec::new();
        let flat = flatten(&raw, &sys, &mut problems);
        assert!(flat.is_empty(), "{flat:?}");
        let text: Vec<String> = problems.iter().map(|(o, m)| format!("{o}: {m}")).collect();
        let has = |needle: &str| text.iter().any(|t| t.contains(needle));
        assert!(
            has("s.ssd:7: connector \"in\" of system \"S\" is dangling"),
            "{text:#?}"
        );
        assert!(
            has("s.ssd:8: system \"S\" has no connector \"nope\""),
            "{text:#?}"
        );
        assert!(has("s.ssd:11: connector \"in\" of system \"T\" is driven by 2 connections (s.ssd:9, s.ssd:10)"), "{text:#?}");
        assert!(
            has("s.ssd:13: a mapping transformation cannot be composed"),
            "{text:#?}"
        );
        // a mapping alone on a chain passes through unchanged
        let ok = [
            conn(("a", "i"), ("M", "in"), map.clone(), 1),
            conn(("M", "in"), ("M.c", "i"), None, 2),
        ];
        let mut problems = Vec::new();
        let flat = flatten(&ok, &sys, &mut problems);
        assert!(problems.is_empty());
        assert_eq!(flat[0].transformation, map);
    }
}
