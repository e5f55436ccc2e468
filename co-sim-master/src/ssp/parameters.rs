//! Which connections carry a system parameter connector's value? SSP 1.0 connects a system's
//! `kind="parameter"` connector (the system side written without startElement) to component
//! parameters by ordinary `ssd:Connection`s. Those connections are taken out before the signal
//! connections are flattened ([`super::flatten`]): they hand one start value on, they carry no
//! signal. A connection starting at a system parameter connector ends at a component variable or at
//! a nested system's parameter connector, without a transformation (the value passes as it is); a
//! system parameter connector takes values only from such connections and from bindings.

use super::flatten::{check_declared, Problems, Raw, Systems};
use super::join;
use crate::system::{ParameterLink, SystemParameter};

/// The connections among `raw` that start at a system parameter connector, as links; the others
/// (signal connections) are returned for flattening. Misused parameter connectors are problems.
pub fn links(
    raw: Vec<Raw>,
    parameters: &[SystemParameter],
    systems: &Systems,
    problems: &mut Problems,
) -> (Vec<ParameterLink>, Vec<Raw>) {
    let is_parameter = |element: &str, connector: &str| {
        parameters
            .iter()
            .any(|p| p.system == element && p.connector.name == connector)
    };
    let mut links = Vec::new();
    let mut signals = Vec::new();
    for r in raw {
        let from = is_parameter(&r.start.element, &r.start.connector);
        let to = is_parameter(&r.end.element, &r.end.connector);
        if !from && !to {
            signals.push(r);
            continue;
        }
        check_declared(&r.start, systems, &r.origin, problems);
        check_declared(&r.end, systems, &r.origin, problems);
        let ends_at_system = systems.contains_key(&r.end.element);
        let wrong = if !from {
            Some(format!(
                "connector {:?} of {} is a parameter connector: it takes its value from a binding or from a parameter connector of the enclosing system, not from {:?}",
                r.end.connector,
                which(&r.end.element),
                join(&r.start.element, &r.start.connector)
            ))
        } else if ends_at_system && !to {
            Some(format!(
                "a system parameter connector connects to component parameters or to parameter connectors of nested systems, not to connector {:?} of {}",
                r.end.connector,
                which(&r.end.element)
            ))
        } else if r.transformation.is_some() {
            Some(format!(
                "a transformation on a connection from system parameter connector {:?} is not supported: the value passes as it is",
                join(&r.start.element, &r.start.connector)
            ))
        } else {
            None
        };
        match wrong {
            Some(message) => problems.push((r.origin, message)),
            None => links.push(ParameterLink {
                from: join(&r.start.element, &r.start.connector),
                to_element: r.end.element,
                to_connector: r.end.connector,
                origin: r.origin,
            }),
        }
    }
    (links, signals)
}

fn which(system: &str) -> String {
    if system.is_empty() {
        "the root system".to_owned()
    } else {
        format!("system {system:?}")
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;
    use crate::ssp::flatten::End;
    use crate::system::{Connector, Origin, Transformation};

    fn raw(from: (&str, &str), to: (&str, &str), line: usize) -> Raw {
        let end = |(element, connector): (&str, &str)| End {
            element: element.into(),
            connector: connector.into(),
        };
        Raw {
            start: end(from),
            end: end(to),
            transformation: None,
            suppress_unit_conversion: false,
            origin: Origin {
                file: "s.ssd".into(),
                line,
            },
        }
    }

    fn parameter(system: &str, name: &str) -> SystemParameter {
        SystemParameter {
            system: system.into(),
            connector: Connector {
                name: name.into(),
                kind: "parameter".into(),
                type_name: Some("String".into()),
                unit: None,
                origin: Origin::default(),
            },
        }
    }

    #[test]
    fn parameter_connections_become_links_and_misuses_are_problems() {
        let parameters = [parameter("", "world"), parameter("S", "world")];
        let systems: Systems = [
            (String::new(), vec!["world".to_owned(), "x".to_owned()]),
            ("S".to_owned(), vec!["world".to_owned(), "in".to_owned()]),
        ]
        .into_iter()
        .collect();
        let mut lin = raw(("", "world"), ("b", "world"), 6);
        lin.transformation = Some(Transformation::Linear {
            factor: 2.0,
            offset: 0.0,
        });
        let all = vec![
            raw(("", "world"), ("a", "world"), 1),
            raw(("", "world"), ("S", "world"), 2),
            raw(("S", "world"), ("S.c", "world"), 3),
            raw(("", "x"), ("S", "world"), 4),
            raw(("", "world"), ("S", "in"), 5),
            lin,
            raw(("a", "y"), ("b", "u"), 7),
        ];
        let mut problems = Vec::new();
        let (links, signals) = links(all, &parameters, &systems, &mut problems);
        let ends: Vec<(&str, &str, &str)> = links
            .iter()
            .map(|l| {
                (
                    l.from.as_str(),
                    l.to_element.as_str(),
                    l.to_connector.as_str(),
                )
            })
            .collect();
        assert_eq!(
            ends,
            [
                ("world", "a", "world"),
                ("world", "S", "world"),
                ("S.world", "S.c", "world")
            ]
        );
        assert_eq!(signals.len(), 1);
        let text: Vec<String> = problems.iter().map(|(o, m)| format!("{o}: {m}")).collect();
        assert_eq!(text.len(), 3, "{text:#?}");
        assert!(
            text[0].starts_with(
                "s.ssd:4: connector \"world\" of system \"S\" is a parameter connector"
            ),
            "{text:#?}"
        );
        assert!(
            text[1].starts_with(
                "s.ssd:5: a system parameter connector connects to component parameters"
            ),
            "{text:#?}"
        );
        assert!(text[2].starts_with("s.ssd:6: a transformation on a connection from system parameter connector \"world\""), "{text:#?}");
    }
}
