//! Do connected components agree on the parameters they must share? An FMU declares that a
//! parameter must have the same value as its peers' by a tool annotation on the variable (FMI 2.0
//! allows `<Annotations><Tool name=...>` in a ScalarVariable):
//!
//! ```xml
//! <ScalarVariable name="world" causality="parameter" ...><String start="default.json"/>
//!   <Annotations><Tool name="acts-cosim"><SharedParameter/></Tool></Annotations></ScalarVariable>
//! ```
//!
//! Two components are connected when a connection joins them (directly or through system
//! connectors) or one system parameter connector feeds both. For each connected pair where one
//! declares a SharedParameter the other also has (same name, both parameters), the values they will
//! start with (the winning start value, else the FMU's start value) must be equal; a difference is a
//! problem naming both components, the parameter, both values and where each came from.

use super::{Problem, StartSetting, Wiring};
use crate::fmu::Fmu;
use crate::output::Value;
use crate::system::System;
use model_description::{Causality, ScalarVariable, VariableKind};
use std::collections::BTreeSet;

pub use model_description::shared_parameter::{ELEMENT, TOOL};

/// Whether `v` is a parameter declared shared.
pub fn is_shared(v: &ScalarVariable) -> bool {
    v.causality() == Causality::Parameter
        && v.annotations.iter().any(|t| {
            t.name == TOOL
                && crate::ssp::dom::parse(&format!("<Tool>{}</Tool>", t.content), "annotation")
                    .is_ok_and(|tool| tool.children.iter().any(|c| c.name == ELEMENT))
        })
}

/// The check (module documentation); `groups` are the component slots each system parameter
/// connector feeds.
pub(super) fn check(
    system: &System,
    fmus: &[Fmu],
    wiring: &Wiring,
    groups: &[Vec<usize>],
    problems: &mut Vec<Problem>,
) {
    let mut pairs = BTreeSet::new();
    for w in &wiring.wires {
        pairs.insert((w.from.slot.min(w.to.slot), w.from.slot.max(w.to.slot)));
    }
    for g in groups {
        for (i, a) in g.iter().enumerate() {
            for b in g.get(i + 1..).into_iter().flatten() {
                pairs.insert((*a.min(b), *a.max(b)));
            }
        }
    }
    for (a, b) in pairs.into_iter().filter(|(a, b)| a != b) {
        compare(system, fmus, &wiring.starts, a, b, problems);
    }
}

/// One connected pair: every parameter either declares shared and both have.
fn compare(
    system: &System,
    fmus: &[Fmu],
    starts: &[StartSetting],
    a: usize,
    b: usize,
    problems: &mut Vec<Problem>,
) {
    let (Some(fa), Some(fb)) = (fmus.get(a), fmus.get(b)) else {
        return;
    };
    let name = |slot: usize| system.components.get(slot).map_or("", |c| c.name.as_str());
    for va in &fa.description.model_variables {
        let Some(vb) = fb.description.variable_by_name(&va.name) else {
            continue;
        };
        let parameters =
            va.causality() == Causality::Parameter && vb.causality() == Causality::Parameter;
        let declared: Vec<&str> = [(a, va), (b, vb)]
            .into_iter()
            .filter(|(_, v)| is_shared(v))
            .map(|(slot, _)| name(slot))
            .collect();
        if !parameters || declared.is_empty() {
            continue;
        }
        let (xa, xb) = (effective(fa, starts, a, va), effective(fb, starts, b, vb));
        if xa.value == xb.value {
            continue;
        }
        let origin = [&xa, &xb]
            .into_iter()
            .find_map(|x| x.origin.clone())
            .or_else(|| system.components.get(a).map(|c| c.origin.clone()))
            .unwrap_or_default();
        problems.push(Problem {
            origin,
            message: format!(
                "components {:?} and {:?} must agree on parameter {:?} (declared shared by {}) but {}.{} = {} ({}) and {}.{} = {} ({})",
                name(a),
                name(b),
                va.name,
                declared.join(" and "),
                name(a),
                va.name,
                shown(&xa.value),
                xa.whence,
                name(b),
                vb.name,
                shown(&xb.value),
                xb.whence
            ),
        });
    }
}

/// What a parameter starts with, and where that came from.
struct Effective {
    value: Option<Value>,
    whence: String,
    /// Where it was written, if in a file.
    origin: Option<crate::system::Origin>,
}

fn effective(fmu: &Fmu, starts: &[StartSetting], slot: usize, v: &ScalarVariable) -> Effective {
    let set = starts.iter().find(|s| {
        s.target.slot == slot && s.target.vr == v.value_reference && s.target.name == v.name
    });
    if let Some(s) = set {
        let mut whence = if s.origin.is_command_line() {
            "given on the command line".to_owned()
        } else {
            format!("bound at {}", s.origin)
        };
        if let Some(via) = &s.via {
            whence.push_str(&format!(", through system parameter connector {via:?}"));
        }
        return Effective {
            value: Some(s.value.clone()),
            whence,
            origin: (!s.origin.is_command_line()).then(|| s.origin.clone()),
        };
    }
    let value = match &v.kind {
        VariableKind::Real { start, .. } => start.map(Value::Real),
        VariableKind::Integer { start, .. } | VariableKind::Enumeration { start, .. } => {
            start.map(Value::Integer)
        }
        VariableKind::Boolean { start, .. } => start.map(Value::Boolean),
        VariableKind::String { start, .. } => start.clone().map(Value::String),
    };
    Effective {
        value,
        whence: format!("the start value in {}", fmu.path.display()),
        origin: None,
    }
}

fn shown(v: &Option<Value>) -> String {
    v.as_ref()
        .map_or_else(|| "no start value".to_owned(), ToString::to_string)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use model_description::ToolAnnotation;

    fn variable(causality: Causality, tools: &[(&str, &str)]) -> ScalarVariable {
        ScalarVariable {
            name: "world".into(),
            value_reference: 0,
            description: None,
            causality: Some(causality),
            variability: None,
            initial: None,
            can_handle_multiple_set_per_time_instant: None,
            kind: VariableKind::String {
                declared_type: None,
                start: Some("default.json".into()),
            },
            annotations: tools
                .iter()
                .map(|(name, content)| ToolAnnotation {
                    name: (*name).into(),
                    content: (*content).into(),
                })
                .collect(),
        }
    }

    #[test]
    fn a_shared_parameter_is_a_parameter_with_the_tool_annotation() {
        assert!(is_shared(&variable(
            Causality::Parameter,
            &[(TOOL, "<SharedParameter/>")]
        )));
        assert!(is_shared(&variable(
            Causality::Parameter,
            &[
                ("other", "<x/>"),
                (TOOL, "\n  <SharedParameter></SharedParameter>\n")
            ]
        )));
        assert!(!is_shared(&variable(Causality::Parameter, &[])));
        assert!(!is_shared(&variable(
            Causality::Parameter,
            &[("other", "<SharedParameter/>")]
        )));
        assert!(!is_shared(&variable(
            Causality::Input,
            &[(TOOL, "<SharedParameter/>")]
        )));
        assert!(!is_shared(&variable(
            Causality::Parameter,
            &[(TOOL, "<SharedParameterX/>")]
        )));
    }
}
