//! Resolving a [`System`] against its loaded FMUs: every connection, start value and declared connector
//! checked, all problems reported at once with file and line; then the Gauss-Seidel order and the
//! algebraic loops, from the ModelStructure output dependencies.

use crate::fmu::Fmu;
use crate::graph::strongly_connected;
use crate::output::Value;
use crate::system::{Origin, System};
use model_description::{
    BaseType, Causality, Initial, ModelDescription, ScalarVariable, Variability, VariableKind,
};
use std::collections::HashMap;

/// A problem in the system description, located in its file.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    pub origin: Origin,
    pub message: String,
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.origin, self.message)
    }
}

/// A variable of one component.
#[derive(Clone, Debug, PartialEq)]
pub struct VarRef {
    pub slot: usize,
    pub name: String,
    /// "element.variable", for messages and CSV columns.
    pub qualified: String,
    pub base: BaseType,
    pub vr: u32,
    /// 1-based index in ModelVariables (ModelStructure's numbering).
    pub index: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub unit: Option<String>,
}

/// A checked connection: `to = factor * from + offset` for Reals (unit conversion folded in).
#[derive(Clone, Debug, PartialEq)]
pub struct Wire {
    pub from: VarRef,
    pub to: VarRef,
    pub factor: f64,
    pub offset: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct StartSetting {
    pub target: VarRef,
    pub value: Value,
}

#[derive(Clone, Debug, Default)]
pub struct Wiring {
    pub wires: Vec<Wire>,
    pub starts: Vec<StartSetting>,
    /// Component indices in Gauss-Seidel order (sources first; cycles broken in declaration order).
    pub gauss_seidel_order: Vec<usize>,
    /// Each algebraic loop as the names of the variables on it.
    pub algebraic_loops: Vec<Vec<String>>,
}

/// Looks up `variable` of component `slot`.
pub fn lookup(
    system: &System,
    fmus: &[Fmu],
    slot: usize,
    variable: &str,
) -> Result<VarRef, String> {
    let (Some(component), Some(fmu)) = (system.components.get(slot), fmus.get(slot)) else {
        return Err(format!("no component #{slot}"));
    };
    let md = &fmu.description;
    let v = md
        .variable_by_name(variable)
        .ok_or_else(|| format!("{} has no variable {variable:?}", component.name))?;
    let index = md
        .model_variables
        .iter()
        .position(|x| std::ptr::eq(x, v))
        .unwrap_or(0);
    Ok(VarRef {
        slot,
        name: variable.to_owned(),
        qualified: format!("{}.{}", component.name, variable),
        base: v.kind.base_type(),
        vr: v.value_reference,
        index: u32::try_from(index + 1).unwrap_or(u32::MAX),
        causality: v.causality(),
        variability: v.variability(),
        initial: v.resolved_initial(),
        unit: real_unit(md, v),
    })
}

/// The variable's unit, or its declared type's.
fn real_unit(md: &ModelDescription, v: &ScalarVariable) -> Option<String> {
    let VariableKind::Real {
        declared_type,
        attributes,
        ..
    } = &v.kind
    else {
        return None;
    };
    if let Some(u) = &attributes.unit {
        return Some(u.clone());
    }
    let t = md
        .type_definitions
        .iter()
        .find(|t| Some(&t.name) == declared_type.as_ref())?;
    match &t.kind {
        model_description::TypeKind::Real(a) => a.unit.clone(),
        _ => None,
    }
}

/// Resolves and checks the whole system; `Err` lists every problem found.
pub fn resolve(system: &System, fmus: &[Fmu]) -> Result<Wiring, Vec<Problem>> {
    let mut problems = Vec::new();
    let mut wiring = Wiring::default();
    check_connectors(system, fmus, &mut problems);
    let mut fed: HashMap<(usize, u32), &Origin> = HashMap::new();
    for c in &system.connections {
        let mut bad = |message: String| {
            problems.push(Problem {
                origin: c.origin.clone(),
                message,
            })
        };
        let ends = (
            system.component_index(&c.start_element),
            system.component_index(&c.end_element),
        );
        let (Some(s), Some(e)) = ends else {
            for (name, found) in [(&c.start_element, ends.0), (&c.end_element, ends.1)] {
                if found.is_none() {
                    bad(format!("connection names unknown element {name:?}"));
                }
            }
            continue;
        };
        let from = lookup(system, fmus, s, &c.start_connector);
        let to = lookup(system, fmus, e, &c.end_connector);
        let (from, to) = match (from, to) {
            (Ok(f), Ok(t)) => (f, t),
            (f, t) => {
                for err in [f.err(), t.err()].into_iter().flatten() {
                    bad(err);
                }
                continue;
            }
        };
        let linear = match (c.linear, c.suppress_unit_conversion) {
            (None, true) => Some((1.0, 0.0)),
            (l, _) => l,
        };
        match check_connection(&from, &to, linear, fmus, &system.units) {
            Ok((factor, offset)) => {
                if let Some(first) = fed.insert((e, to.vr), &c.origin) {
                    bad(format!(
                        "{} is already driven by the connection at {first}",
                        to.qualified
                    ));
                }
                wiring.wires.push(Wire {
                    from,
                    to,
                    factor,
                    offset,
                });
            }
            Err(messages) => messages.into_iter().for_each(&mut bad),
        }
    }
    resolve_starts(system, fmus, &mut wiring, &mut problems);
    if !problems.is_empty() {
        return Err(problems);
    }
    wiring.gauss_seidel_order = gauss_seidel_order(system.components.len(), &wiring.wires);
    wiring.algebraic_loops = algebraic_loops(fmus, &wiring.wires);
    Ok(wiring)
}

/// Causality, type and unit rules of one connection; `(factor, offset)` on success. An explicit
/// `linear` transformation (or suppressed unit conversion, passed as identity) replaces the unit check.
fn check_connection(
    from: &VarRef,
    to: &VarRef,
    linear: Option<(f64, f64)>,
    fmus: &[Fmu],
    system_units: &[model_description::Unit],
) -> Result<(f64, f64), Vec<String>> {
    let mut errors = Vec::new();
    if !matches!(
        from.causality,
        Causality::Output | Causality::CalculatedParameter
    ) {
        errors.push(format!(
            "{} has causality {:?}; a connection starts at an output or calculatedParameter",
            from.qualified, from.causality
        ));
    }
    if to.causality != Causality::Input {
        errors.push(format!(
            "{} has causality {:?}; a connection ends at an input",
            to.qualified, to.causality
        ));
    }
    if from.base != to.base {
        errors.push(format!(
            "type mismatch: {} is {:?} but {} is {:?}",
            from.qualified, from.base, to.qualified, to.base
        ));
    }
    if linear.is_some() && from.base != BaseType::Real {
        errors.push(format!(
            "LinearTransformation on non-Real connection {} -> {}",
            from.qualified, to.qualified
        ));
    }
    let conversion = match linear {
        Some(l) => Some(l),
        None => unit_conversion(from, to, fmus, system_units)
            .map_err(|e| errors.push(e))
            .ok(),
    };
    match (errors.is_empty(), conversion) {
        (true, Some(c)) => Ok(c),
        _ => Err(errors),
    }
}

/// `(factor, offset)` turning a value in `from`'s unit into `to`'s, via the SI base units of the two
/// FMUs' UnitDefinitions (or the SSD's Units) (value_SI = factor * value + offset, FMI 2.0 Section 2.2.2).
fn unit_conversion(
    from: &VarRef,
    to: &VarRef,
    fmus: &[Fmu],
    system_units: &[model_description::Unit],
) -> Result<(f64, f64), String> {
    let (Some(uf), Some(ut)) = (&from.unit, &to.unit) else {
        return Ok((1.0, 0.0));
    };
    if uf == ut {
        return Ok((1.0, 0.0));
    }
    // The FMU's own definition first, then the SSD's <ssd:Units>.
    let base = |slot: usize, unit: &str| {
        let own = fmus
            .get(slot)
            .map_or(&[][..], |f| f.description.unit_definitions.as_slice());
        own.iter()
            .chain(system_units)
            .find(|u| u.name == unit)?
            .base_unit
            .clone()
    };
    let mismatch = || {
        format!(
            "unit mismatch: {} is in {uf:?} but {} is in {ut:?}, and no conversion is defined",
            from.qualified, to.qualified
        )
    };
    let (Some(bf), Some(bt)) = (base(from.slot, uf), base(to.slot, ut)) else {
        return Err(mismatch());
    };
    let exps = |b: &model_description::BaseUnit| {
        [b.kg, b.m, b.s, b.a, b.k, b.mol, b.cd, b.rad].map(|e| e.unwrap_or(0))
    };
    if exps(&bf) != exps(&bt) {
        return Err(mismatch());
    }
    let (ff, of) = (bf.factor.unwrap_or(1.0), bf.offset.unwrap_or(0.0));
    let (ft, ot) = (bt.factor.unwrap_or(1.0), bt.offset.unwrap_or(0.0));
    Ok((ff / ft, (of - ot) / ft))
}

/// Declared SSP connectors must exist in the FMU with a fitting causality, type and unit.
fn check_connectors(system: &System, fmus: &[Fmu], problems: &mut Vec<Problem>) {
    for (slot, component) in system.components.iter().enumerate() {
        for c in &component.connectors {
            let mut bad = |message: String| {
                problems.push(Problem {
                    origin: c.origin.clone(),
                    message,
                })
            };
            let v = match lookup(system, fmus, slot, &c.name) {
                Ok(v) => v,
                Err(e) => {
                    bad(format!("connector: {e}"));
                    continue;
                }
            };
            let expected = match c.kind.as_str() {
                "input" => Some(Causality::Input),
                "output" => Some(Causality::Output),
                "parameter" => Some(Causality::Parameter),
                "calculatedParameter" => Some(Causality::CalculatedParameter),
                _ => None,
            };
            if expected.is_some_and(|k| k != v.causality) {
                bad(format!(
                    "connector {} has kind {:?} but the FMU says causality {:?}",
                    v.qualified, c.kind, v.causality
                ));
            }
            if let Some(t) = &c.type_name {
                if format!("{:?}", v.base) != *t {
                    bad(format!(
                        "connector {} has type {t} but the FMU variable is {:?}",
                        v.qualified, v.base
                    ));
                }
            }
            if let (Some(cu), Some(vu)) = (&c.unit, &v.unit) {
                if cu != vu {
                    bad(format!(
                        "connector {} has unit {cu:?} but the FMU variable has {vu:?}",
                        v.qualified
                    ));
                }
            }
        }
    }
}

fn resolve_starts(system: &System, fmus: &[Fmu], wiring: &mut Wiring, problems: &mut Vec<Problem>) {
    for s in &system.start_values {
        let mut bad = |message: String| {
            problems.push(Problem {
                origin: s.origin.clone(),
                message,
            })
        };
        let Some(slot) = system.component_index(&s.element) else {
            bad(format!("unknown element {:?}", s.element));
            continue;
        };
        let target = match lookup(system, fmus, slot, &s.variable) {
            Ok(t) => t,
            Err(e) => {
                bad(e);
                continue;
            }
        };
        let settable = target.variability != Variability::Constant
            && (target.causality == Causality::Input
                || matches!(target.initial, Some(Initial::Exact | Initial::Approx)));
        if !settable {
            bad(format!(
                "{} cannot be set (causality {:?}, variability {:?}, initial {:?})",
                target.qualified, target.causality, target.variability, target.initial
            ));
            continue;
        }
        match parse_value(target.base, &s.value) {
            Ok(value) => wiring.starts.push(StartSetting { target, value }),
            Err(e) => bad(format!("{}: {e}", target.qualified)),
        }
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

/// Components ordered so that each comes after the components it reads from, where the connection
/// graph allows it (cycles are broken in declaration order).
fn gauss_seidel_order(n: usize, wires: &[Wire]) -> Vec<usize> {
    let mut edges = vec![Vec::new(); n];
    for w in wires {
        if w.from.slot != w.to.slot {
            if let Some(e) = edges.get_mut(w.from.slot) {
                e.push(w.to.slot);
            }
        }
    }
    strongly_connected(n, &edges)
        .into_iter()
        .flatten()
        .collect()
}

/// Cycles of direct feedthrough: output -> (connection) -> input -> (ModelStructure dependency) -> output.
/// An output without a `dependencies` attribute depends on every input (FMI 2.0 Section 2.2.8).
fn algebraic_loops(fmus: &[Fmu], wires: &[Wire]) -> Vec<Vec<String>> {
    let mut ids: HashMap<(usize, u32), usize> = HashMap::new();
    let mut names: Vec<String> = Vec::new();
    let mut node = |v: &VarRef, ids: &mut HashMap<(usize, u32), usize>| {
        *ids.entry((v.slot, v.index)).or_insert_with(|| {
            names.push(v.qualified.clone());
            names.len() - 1
        })
    };
    let mut pairs = Vec::new();
    for w in wires {
        let a = node(&w.from, &mut ids);
        let b = node(&w.to, &mut ids);
        pairs.push((a, b));
    }
    let mut edges = vec![Vec::new(); names.len()];
    for (a, b) in pairs {
        if let Some(e) = edges.get_mut(a) {
            e.push(b);
        }
    }
    for w in wires {
        let Some(&input) = ids.get(&(w.to.slot, w.to.index)) else {
            continue;
        };
        for ((slot, index), &output) in &ids {
            if *slot == w.to.slot && output_depends_on(fmus, *slot, *index, w.to.index) {
                if let Some(e) = edges.get_mut(input) {
                    e.push(output);
                }
            }
        }
    }
    strongly_connected(names.len(), &edges)
        .into_iter()
        .filter(|c| c.len() > 1)
        .map(|c| {
            c.into_iter()
                .filter_map(|i| names.get(i).cloned())
                .collect()
        })
        .collect()
}

fn output_depends_on(fmus: &[Fmu], slot: usize, output: u32, input: u32) -> bool {
    let Some(fmu) = fmus.get(slot) else {
        return false;
    };
    let Some(unknown) = fmu
        .description
        .model_structure
        .outputs
        .iter()
        .find(|u| u.index == output)
    else {
        return false;
    };
    unknown
        .dependencies
        .as_ref()
        .is_none_or(|d| d.contains(&input))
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
