//! What the plant's modelDescription.xml must say (docs/interface.md, "The plant contract"): every
//! required variable with its causality, type and unit (compared as FMI 2.0 compares units: by
//! BaseUnit exponents, factor and offset), and the ModelStructure that tells a master the measured
//! state does not feed through.

use super::ports::{self, Need, Port, Quantity};
use super::Violation;
use model_description::{ModelDescription, ScalarVariable};

pub const STRUCTURE: &str = "ModelStructure";

/// Every violation of the declared interface, in contract order.
pub fn check(md: &ModelDescription) -> Vec<Violation> {
    let mut found = Vec::new();
    if md.co_simulation.is_none() {
        found.push(Violation::new(
            STRUCTURE,
            "the FMU offers no CoSimulation interface (FMI 2.0 CS is required)".into(),
        ));
    }
    let all = [
        ports::measured_state(),
        ports::commands(),
        ports::optional(),
        ports::parameters(),
    ]
    .concat();
    for port in &all {
        match md.variable_by_name(&port.name) {
            None if port.need == Need::Required => found.push(Violation::new(
                port.section,
                format!("{} is missing (a required {:?})", port.name, port.causality),
            )),
            None => {}
            Some(v) => found.extend(variable(md, port, v)),
        }
    }
    found.extend(structure(md));
    found
}

fn variable(md: &ModelDescription, port: &Port, v: &ScalarVariable) -> Vec<Violation> {
    let mut found = Vec::new();
    let at = |m: String| Violation::new(port.section, m);
    if v.causality() != port.causality {
        found.push(at(format!(
            "{} has causality {:?}; the contract's is {:?}",
            port.name,
            v.causality(),
            port.causality
        )));
    }
    if v.kind.base_type() != port.ty {
        found.push(at(format!(
            "{} is {:?}; the contract's type is {:?}",
            port.name,
            v.kind.base_type(),
            port.ty
        )));
    }
    if port.quantity != Quantity::None {
        found.extend(unit(md, port, v).map(at));
    }
    found
}

/// The unit rule: dimensional signals declare a unit whose BaseUnit is the contract's quantity
/// with factor 1 and offset 0 (libcosim and fmpy pass values unconverted); quaternions none.
fn unit(md: &ModelDescription, port: &Port, v: &ScalarVariable) -> Option<String> {
    let wanted = port.quantity.unit();
    let declared = md.real_unit(v).filter(|u| !u.is_empty() && *u != "1");
    let Some(u) = declared else {
        return (port.quantity != Quantity::Dimensionless).then(|| {
            format!(
                "{} declares no unit; the contract's is {wanted:?} (declare it, with its BaseUnit in UnitDefinitions)",
                port.name
            )
        });
    };
    let Some(base) = md
        .unit_definitions
        .iter()
        .find(|d| d.name == u)
        .and_then(|d| d.base_unit.as_ref())
    else {
        return Some(format!(
            "{} is in {u:?}, which UnitDefinitions does not define with a BaseUnit: it cannot be compared with {wanted:?}",
            port.name
        ));
    };
    if !port.quantity.matches(base) {
        return Some(format!(
            "{} is in {u:?}, whose BaseUnit is not the contract's {wanted:?}",
            port.name
        ));
    }
    let (factor, offset) = (base.factor.unwrap_or(1.0), base.offset.unwrap_or(0.0));
    (factor != 1.0 || offset != 0.0).then(|| {
        format!(
            "{} is in {u:?} = {factor} {wanted} + {offset}: cosim converts it, but libcosim and fmpy pass values unconverted; declare {wanted:?}",
            port.name
        )
    })
}

/// The measured state depends on the plant's state only: each required output listed in
/// ModelStructure/Outputs with `dependencies=""`, and InitialUnknowns declared.
fn structure(md: &ModelDescription) -> Vec<Violation> {
    let mut found = Vec::new();
    let index = |name: &str| {
        md.model_variables
            .iter()
            .position(|v| v.name == name)
            .and_then(|i| u32::try_from(i + 1).ok())
    };
    let mut undeclared = Vec::new();
    for port in ports::measured_state() {
        let Some(ix) = index(&port.name) else {
            continue;
        };
        let listed = md.model_structure.outputs.iter().find(|u| u.index == ix);
        match listed.map(|u| u.dependencies.as_deref()) {
            Some(Some([])) => {}
            Some(Some(_)) => found.push(Violation::new(
                STRUCTURE,
                format!(
                    "{} depends on inputs in ModelStructure/Outputs; the measured state must not feed through (dependencies=\"\")",
                    port.name
                ),
            )),
            Some(None) | None => undeclared.push(port.name),
        }
    }
    if let Some(first) = undeclared.first() {
        found.push(Violation::new(
            STRUCTURE,
            format!(
                "{} measured-state outputs (first {first}) are not declared with dependencies=\"\" in ModelStructure/Outputs: FMI then means \"depends on every input\", and a master sees an algebraic loop plant <-> controller",
                undeclared.len()
            ),
        ));
    }
    if md.model_structure.initial_unknowns.is_empty() {
        found.push(Violation::new(
            STRUCTURE,
            "ModelStructure has no InitialUnknowns: FMI 2.0 requires every output with initial=\"calculated\" there (fmpy's validation reports it)".into(),
        ));
    }
    found
}
