//! The transformation of one `ssd:Connection` (`ssc:GTransformationChoice`, SSP 1.0 Section 5.3.5 and
//! SystemStructureCommon.xsd): at most one of LinearTransformation, BooleanMappingTransformation,
//! IntegerMappingTransformation and EnumerationMappingTransformation. SSP 1.0 defines no
//! `ssc:MapTransformation`; it is reported as such.

use super::dom::Element;
use super::Reader;
use crate::system::Transformation;

/// The four transformation elements of SSP 1.0.
const KINDS: [&str; 4] = [
    "LinearTransformation",
    "BooleanMappingTransformation",
    "IntegerMappingTransformation",
    "EnumerationMappingTransformation",
];

/// xs:boolean: "true", "false", "1", "0".
fn xs_boolean(s: &str) -> Option<bool> {
    match s.trim() {
        "true" | "1" => Some(true),
        "false" | "0" => Some(false),
        _ => None,
    }
}

impl Reader {
    /// The connection's transformation, if any; every malformed part is a problem.
    pub(super) fn transformation(&mut self, c: &Element) -> Option<Transformation> {
        if let Some(m) = c.child("MapTransformation") {
            self.problem(
                m,
                "<ssc:MapTransformation> is not an SSP 1.0 element; a connection takes ssc:LinearTransformation, ssc:BooleanMappingTransformation, ssc:IntegerMappingTransformation or ssc:EnumerationMappingTransformation".into(),
            );
        }
        let mut found = c
            .children
            .iter()
            .filter(|t| KINDS.contains(&t.name.as_str()));
        let t = found.next()?;
        if let Some(second) = found.next() {
            self.problem(
                second,
                format!(
                    "a connection has at most one transformation (<ssc:{}> already given)",
                    t.name
                ),
            );
        }
        match t.name.as_str() {
            "LinearTransformation" => Some(Transformation::Linear {
                factor: self.num(t, "factor").unwrap_or(1.0),
                offset: self.num(t, "offset").unwrap_or(0.0),
            }),
            "BooleanMappingTransformation" => self
                .map_entries(t, |s| xs_boolean(s).ok_or("not an xs:boolean"))
                .map(Transformation::Boolean),
            "IntegerMappingTransformation" => self
                .map_entries(t, |s| s.trim().parse::<i64>().map_err(|_| "not an integer"))
                .map(Transformation::Integer),
            _ => self
                .map_entries(t, |s| Ok::<_, &str>(s.to_owned()))
                .map(Transformation::Enumeration),
        }
    }

    /// The `ssc:MapEntry` children (source, target) of a mapping transformation: at least one, each
    /// source at most once.
    fn map_entries<T: PartialEq + std::fmt::Debug>(
        &mut self,
        t: &Element,
        parse: impl Fn(&str) -> Result<T, &'static str>,
    ) -> Option<Vec<(T, T)>> {
        let mut entries: Vec<(T, T)> = Vec::new();
        let mut ok = true;
        for e in t.children_named("MapEntry") {
            let mut value = |attr: &str| match e.attr(attr).map(&parse) {
                Some(Ok(v)) => Some(v),
                Some(Err(m)) => {
                    self.problem(
                        e,
                        format!("MapEntry {attr}={:?}: {m}", e.attr(attr).unwrap_or("")),
                    );
                    None
                }
                None => {
                    self.problem(e, format!("<ssc:MapEntry> needs {attr}"));
                    None
                }
            };
            let (Some(source), Some(target)) = (value("source"), value("target")) else {
                ok = false;
                continue;
            };
            if entries.iter().any(|(s, _)| *s == source) {
                self.problem(e, format!("MapEntry source {source:?} is mapped twice"));
                ok = false;
                continue;
            }
            entries.push((source, target));
        }
        if entries.is_empty() && ok {
            self.problem(t, format!("<ssc:{}> without <ssc:MapEntry>", t.name));
            return None;
        }
        ok.then_some(entries)
    }
}
