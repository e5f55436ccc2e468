//! Which start values are set, on which variables, to what? Values are offered for a component
//! variable ("element.variable"), for the variable of that name of every component that has one
//! ("*.variable", [`EVERY_COMPONENT`]), for a root input connector (passed on to every input it
//! drives), or through a system parameter connector (see `parameters`); then precedence picks one
//! per variable:
//!
//! - a value given on the command line (`--set`, or a program's [`StartValue`] without a file
//!   origin) wins over what the system description gives; of several, the last one given wins;
//! - the system description gives a variable at most one value: its component's binding, a
//!   system's binding naming it "element.variable", or a connection from a system parameter
//!   connector. Two of these on one variable are refused, naming both (SSP would let the outer or
//!   later one win silently; a doubly bound variable is more likely a mistake than a wish).
//!
//! Each variable is set once, to the winning value, in the order the variables were first named.

use super::{lookup, Problem, RootInput, StartSetting, VarRef, Wiring};
use crate::fmu::Fmu;
use crate::output::Value;
use crate::system::{Origin, StartValue, System};
use model_description::{BaseType, Causality, Initial, Variability};
use std::collections::HashMap;

/// A value offered for a component variable, before precedence.
pub(super) struct Offer {
    pub target: VarRef,
    /// `None`: the variable keeps its FMU start value (a system parameter connector without a value
    /// is connected to it).
    pub value: Option<Value>,
    pub origin: Origin,
    /// The system parameter connector the value came through, if any, and where it is connected
    /// to the variable.
    pub via: Option<(String, Origin)>,
    /// Written in the system description (a binding, or a connection from a system parameter
    /// connector), as opposed to given on the command line.
    pub described: bool,
}

impl Offer {
    /// "value at origin[, through system parameter connector "x"]", for messages.
    fn describe(&self) -> String {
        let value = self
            .value
            .as_ref()
            .map_or_else(|| "its start value".to_owned(), ToString::to_string);
        let mut s = format!("{value} at {}", self.origin);
        if let Some((v, at)) = &self.via {
            s.push_str(&format!(
                " through system parameter connector {v:?} connected at {at}"
            ));
        }
        s
    }

    /// Where the variable was named: the binding, or the connection from the system parameter
    /// connector.
    fn named_at(&self) -> &Origin {
        self.via.as_ref().map_or(&self.origin, |(_, at)| at)
    }
}

/// The offers of the start values that name component variables or root input connectors (those
/// naming system parameter connectors are the `parameters` module's); root inputs given a value are
/// recorded in `wiring`.
pub(super) fn offers(
    system: &System,
    fmus: &[Fmu],
    wiring: &mut Wiring,
    problems: &mut Vec<Problem>,
) -> Vec<Offer> {
    let mut out = Vec::new();
    for s in &system.start_values {
        if system.parameter(&qualified(s)).is_some() {
            continue;
        }
        let errors = if s.element.is_empty() {
            root_start(s, wiring, &mut out)
        } else if s.element == EVERY_COMPONENT {
            every_component_start(system, fmus, s, &mut out)
        } else {
            match component_start(system, fmus, s) {
                Ok(offer) => {
                    out.push(offer);
                    Vec::new()
                }
                Err(e) => vec![e],
            }
        };
        problems.extend(errors.into_iter().map(|message| Problem {
            origin: s.origin.clone(),
            message,
        }));
    }
    out
}

/// The element name of a start value for every component that has the variable
/// (`--set '*.world=columns.json'`): one value given once for all the components that take it.
pub const EVERY_COMPONENT: &str = "*";

/// Start value `s` (element [`EVERY_COMPONENT`]) on the variable of that name of every component
/// that has one; a name no component has is a problem. Returns the problems found.
fn every_component_start(
    system: &System,
    fmus: &[Fmu],
    s: &StartValue,
    out: &mut Vec<Offer>,
) -> Vec<String> {
    let mut errors = Vec::new();
    let mut found = false;
    for (component, fmu) in system.components.iter().zip(fmus) {
        if fmu.description.variable_by_name(&s.variable).is_none() {
            continue;
        }
        found = true;
        let one = StartValue {
            element: component.name.clone(),
            ..s.clone()
        };
        match component_start(system, fmus, &one) {
            Ok(offer) => out.push(offer),
            Err(e) => errors.push(e),
        }
    }
    if !found {
        errors.push(format!(
            "no component has a variable {:?} (given for every component, {EVERY_COMPONENT:?})",
            s.variable
        ));
    }
    errors
}

/// "element.variable", or the bare name of a root connector.
pub(super) fn qualified(s: &StartValue) -> String {
    if s.element.is_empty() {
        s.variable.clone()
    } else {
        format!("{}.{}", s.element, s.variable)
    }
}

/// Precedence (module documentation): one setting per variable; doubly described variables are
/// problems.
pub(super) fn settle(offers: Vec<Offer>, problems: &mut Vec<Problem>) -> Vec<StartSetting> {
    let mut order: Vec<(usize, u32)> = Vec::new();
    let mut by_target: HashMap<(usize, u32), Vec<Offer>> = HashMap::new();
    for o in offers {
        let key = (o.target.slot, o.target.vr);
        let group = by_target.entry(key).or_default();
        if group.is_empty() {
            order.push(key);
        }
        group.push(o);
    }
    let mut starts = Vec::with_capacity(order.len());
    for key in order {
        let Some(group) = by_target.remove(&key) else {
            continue;
        };
        let described: Vec<&Offer> = group.iter().filter(|o| o.described).collect();
        if let [first, second, ..] = described.as_slice() {
            let all: Vec<String> = described.iter().map(|o| o.describe()).collect();
            problems.push(Problem {
                origin: second.named_at().clone(),
                message: format!(
                    "{} is given {} values by the system description ({}); a variable takes one (a --set overrides it)",
                    first.target.qualified,
                    described.len(),
                    all.join("; ")
                ),
            });
            continue;
        }
        let winner = group
            .iter()
            .rev()
            .find(|o| !o.described)
            .or(described.first().copied());
        if let Some(Offer {
            target,
            value: Some(value),
            origin,
            via,
            ..
        }) = winner
        {
            starts.push(StartSetting {
                target: target.clone(),
                value: value.clone(),
                origin: origin.clone(),
                via: via.as_ref().map(|(name, _)| name.clone()),
            });
        }
    }
    starts
}

/// Start value `s` on root input connector `s.variable`: one offer per component input the
/// connector drives, its value through the connection's transformation; the connector is recorded
/// as set. Returns the problems found.
fn root_start(s: &StartValue, wiring: &mut Wiring, out: &mut Vec<Offer>) -> Vec<String> {
    let mut errors = Vec::new();
    let targets: Vec<RootInput> = wiring
        .root_inputs
        .iter()
        .filter(|r| r.name == s.variable)
        .cloned()
        .collect();
    if targets.is_empty() {
        errors.push(format!(
            "{:?} is no input connector of the root system that drives a component, nor a system parameter connector",
            s.variable
        ));
    }
    for r in targets {
        match parse_value(r.to.base, &s.value) {
            Ok(v) => out.push(Offer {
                value: Some(r.transform(&v)),
                target: r.to,
                origin: s.origin.clone(),
                via: None,
                described: !s.origin.is_command_line(),
            }),
            Err(e) => errors.push(format!("{}: {e}", s.variable)),
        }
    }
    wiring.root_inputs_set.push(s.variable.clone());
    errors
}

/// Start value `s` on a component variable: the component found by name or, nested, by its longest
/// dotted path; the variable must be settable (an input, or initial exact/approx, not constant).
fn component_start(system: &System, fmus: &[Fmu], s: &StartValue) -> Result<Offer, String> {
    let qualified = qualified(s);
    let found = match system.component_index(&s.element) {
        Some(slot) => Some((slot, s.variable.as_str())),
        None => system.split_qualified(&qualified),
    };
    let Some((slot, variable)) = found else {
        return Err(format!(
            "unknown element {:?} ({qualified:?} names no component nor system parameter connector; nested ones go by their dotted path)",
            s.element
        ));
    };
    let target = lookup(system, fmus, slot, variable)?;
    let settable = target.variability != Variability::Constant
        && (target.causality == Causality::Input
            || matches!(target.initial, Some(Initial::Exact | Initial::Approx)));
    if !settable {
        return Err(format!(
            "{} cannot be set (causality {:?}, variability {:?}, initial {:?})",
            target.qualified, target.causality, target.variability, target.initial
        ));
    }
    match parse_value(target.base, &s.value) {
        Ok(value) => Ok(Offer {
            target,
            value: Some(value),
            origin: s.origin.clone(),
            via: None,
            described: !s.origin.is_command_line(),
        }),
        Err(e) => Err(format!("{}: {e}", target.qualified)),
    }
}

/// Parses a start value written as text for a variable of type `base`.
pub fn parse_value(base: BaseType, text: &str) -> Result<Value, String> {
    let t = text.trim();
    match base {
        BaseType::Real => t
            .parse::<f64>()
            .map(Value::Real)
            .map_err(|_| format!("{t:?} is not a Real")),
        BaseType::Integer | BaseType::Enumeration => t
            .parse::<i32>()
            .map(Value::Integer)
            .map_err(|_| format!("{t:?} is not an Integer")),
        BaseType::Boolean => match t {
            "true" | "1" => Ok(Value::Boolean(true)),
            "false" | "0" => Ok(Value::Boolean(false)),
            _ => Err(format!("{t:?} is not a Boolean (true/false/1/0)")),
        },
        BaseType::String => Ok(Value::String(text.to_owned())),
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn start_values_parse_by_type() {
        assert_eq!(
            parse_value(BaseType::Real, " 1e-3 ").unwrap(),
            Value::Real(1e-3)
        );
        assert_eq!(
            parse_value(BaseType::Integer, "-7").unwrap(),
            Value::Integer(-7)
        );
        assert_eq!(
            parse_value(BaseType::Enumeration, "2").unwrap(),
            Value::Integer(2)
        );
        assert_eq!(
            parse_value(BaseType::Boolean, "true").unwrap(),
            Value::Boolean(true)
        );
        assert_eq!(
            parse_value(BaseType::Boolean, "0").unwrap(),
            Value::Boolean(false)
        );
        assert_eq!(
            parse_value(BaseType::String, " a b ").unwrap(),
            Value::String(" a b ".into())
        );
        assert!(parse_value(BaseType::Integer, "1.5").is_err());
        assert!(parse_value(BaseType::Boolean, "yes").is_err());
        assert!(parse_value(BaseType::Real, "x").is_err());
    }

    fn offer(name: &str, vr: u32, value: i32, line: usize, described: bool) -> Offer {
        Offer {
            target: VarRef {
                slot: 0,
                name: name.into(),
                qualified: format!("a.{name}"),
                base: BaseType::Integer,
                vr,
                index: vr + 1,
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                initial: Some(Initial::Exact),
                unit: None,
            },
            value: Some(Value::Integer(value)),
            origin: Origin {
                file: if described { "s.ssd".into() } else { "".into() },
                line,
            },
            via: (line == 9).then(|| {
                let at = Origin {
                    file: "s.ssd".into(),
                    line: 12,
                };
                ("world".to_owned(), at)
            }),
            described,
        }
    }

    #[test]
    fn the_command_line_wins_and_the_description_gives_one_value() {
        let mut problems = Vec::new();
        let starts = settle(
            vec![
                offer("mode", 0, 1, 3, true),
                offer("k", 1, 5, 4, true),
                offer("mode", 0, 2, 0, false),
                offer("mode", 0, 3, 0, false),
            ],
            &mut problems,
        );
        assert!(problems.is_empty(), "{problems:?}");
        let set: Vec<(&str, &Value)> = starts
            .iter()
            .map(|s| (s.target.name.as_str(), &s.value))
            .collect();
        assert_eq!(
            set,
            [("mode", &Value::Integer(3)), ("k", &Value::Integer(5))],
            "the last --set wins, in the order the variables were first named"
        );
        let starts = settle(
            vec![offer("mode", 0, 1, 3, true), offer("mode", 0, 2, 9, true)],
            &mut problems,
        );
        assert!(starts.is_empty());
        assert_eq!(
            problems[0].to_string(),
            "s.ssd:12: a.mode is given 2 values by the system description (1 at s.ssd:3; 2 at s.ssd:9 through system parameter connector \"world\" connected at s.ssd:12); a variable takes one (a --set overrides it)"
        );
    }
}
