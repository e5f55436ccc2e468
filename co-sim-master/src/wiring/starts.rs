//! Which start values are set, on which variables, to what? On a component variable
//! ("element.variable"), or on a root input connector, passed on to every input it drives.

use super::{lookup, Problem, RootInput, StartSetting, Wiring};
use crate::fmu::Fmu;
use crate::output::Value;
use crate::system::{StartValue, System};
use model_description::{BaseType, Causality, Initial, Variability};

/// Start values: on a component variable ("element.variable", nested components by their longest
/// dotted path), or on a root input connector (empty element), passed through its transformation to
/// every input it drives.
pub(super) fn resolve_starts(
    system: &System,
    fmus: &[Fmu],
    wiring: &mut Wiring,
    problems: &mut Vec<Problem>,
) {
    for s in &system.start_values {
        let errors = if s.element.is_empty() {
            root_start(s, wiring)
        } else {
            match component_start(system, fmus, s) {
                Ok(start) => {
                    wiring.starts.push(start);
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
}

/// Start value `s` on root input connector `s.variable`: one setting per component input the
/// connector drives, its value through the connection's transformation; the connector is recorded
/// as set. Returns the problems found.
fn root_start(s: &StartValue, wiring: &mut Wiring) -> Vec<String> {
    let mut errors = Vec::new();
    let targets: Vec<RootInput> = wiring
        .root_inputs
        .iter()
        .filter(|r| r.name == s.variable)
        .cloned()
        .collect();
    if targets.is_empty() {
        errors.push(format!(
            "{:?} is no input connector of the root system that drives a component",
            s.variable
        ));
    }
    for r in targets {
        match parse_value(r.to.base, &s.value) {
            Ok(v) => wiring.starts.push(StartSetting {
                value: r.transform(&v),
                target: r.to,
            }),
            Err(e) => errors.push(format!("{}: {e}", s.variable)),
        }
    }
    wiring.root_inputs_set.push(s.variable.clone());
    errors
}

/// Start value `s` on a component variable: the component found by name or, nested, by its longest
/// dotted path; the variable must be settable (an input, or initial exact/approx, not constant).
fn component_start(system: &System, fmus: &[Fmu], s: &StartValue) -> Result<StartSetting, String> {
    let qualified = format!("{}.{}", s.element, s.variable);
    let found = match system.component_index(&s.element) {
        Some(slot) => Some((slot, s.variable.as_str())),
        None => system.split_qualified(&qualified),
    };
    let Some((slot, variable)) = found else {
        return Err(format!(
            "unknown element {:?} ({qualified:?} names no component; nested ones go by their dotted path)",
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
        Ok(value) => Ok(StartSetting { target, value }),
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
#[allow(clippy::unwrap_used)]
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
}
