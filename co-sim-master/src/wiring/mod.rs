//! Resolving a [`System`] against its loaded FMUs: every connection, start value and declared connector
//! checked, all problems reported at once with file and line; then the Gauss-Seidel order and the
//! algebraic loops, from the ModelStructure output dependencies.

use crate::fmu::Fmu;
use crate::graph::strongly_connected;
use crate::output::Value;
use crate::system::{Connection, Origin, System, Transformation};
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

/// A checked connection: `to = factor * from + offset` for Reals (unit conversion folded in),
/// `to = map(from)` for Integers, Enumerations and Booleans with a mapping transformation.
#[derive(Clone, Debug, PartialEq)]
pub struct Wire {
    pub from: VarRef,
    pub to: VarRef,
    pub factor: f64,
    pub offset: f64,
    pub map: Option<ValueMap>,
}

/// A mapping transformation at run time (SSP 1.0 Boolean-, Integer- and
/// EnumerationMappingTransformation, enumeration item names already turned into values): (source,
/// target) pairs over fmi2Integer values, Booleans as 0/1, sorted by source. A value without an entry
/// passes unchanged: the standard's schema and text define a table of entries and nothing for other
/// values, and passing them on is what a table that lists only the values to change means.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ValueMap {
    entries: Vec<(i32, i32)>,
    boolean: bool,
}

impl ValueMap {
    fn new(mut entries: Vec<(i32, i32)>, boolean: bool) -> ValueMap {
        entries.sort_unstable_by_key(|e| e.0);
        ValueMap { entries, boolean }
    }

    /// The target of `x` (binary search, no allocation: this runs every step).
    pub fn apply(&self, x: i32) -> i32 {
        let x = if self.boolean { i32::from(x != 0) } else { x };
        match self.entries.binary_search_by_key(&x, |e| e.0) {
            Ok(i) => self.entries.get(i).map_or(x, |e| e.1),
            Err(_) => x,
        }
    }
}

/// An input connector of the root system, resolved to one component input it drives, with the
/// transformation of the connection.
#[derive(Clone, Debug, PartialEq)]
pub struct RootInput {
    pub name: String,
    pub to: VarRef,
    pub factor: f64,
    pub offset: f64,
    pub map: Option<ValueMap>,
    pub origin: Origin,
}

impl RootInput {
    /// The target value for a value `x` given at the root connector.
    pub fn transform(&self, x: &Value) -> Value {
        match (x, &self.map) {
            (Value::Real(v), _) => Value::Real(self.factor * v + self.offset),
            (Value::Integer(i), Some(m)) => Value::Integer(m.apply(*i)),
            (Value::Boolean(b), Some(m)) => Value::Boolean(m.apply(i32::from(*b)) != 0),
            (other, _) => other.clone(),
        }
    }
}

/// An output connector of the root system: a result column named after it.
#[derive(Clone, Debug, PartialEq)]
pub struct RootOutput {
    pub name: String,
    pub from: VarRef,
    pub origin: Origin,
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
    /// Root input connectors by target (one entry per component input a connector drives).
    pub root_inputs: Vec<RootInput>,
    /// Root input connectors given a value by a start value (`--set NAME=VALUE`).
    pub root_inputs_set: Vec<String>,
    pub root_outputs: Vec<RootOutput>,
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
        if c.start_element.is_empty() || c.end_element.is_empty() {
            root_connection(system, fmus, c, &mut wiring)
                .unwrap_or_else(|m| m.into_iter().for_each(&mut bad));
            continue;
        }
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
        match check_connection(&from, &to, c, fmus, &system.units) {
            Ok((factor, offset, map)) => {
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
                    map,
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

/// The linear part and the map of a connection (factor, offset, map).
type Conversion = (f64, f64, Option<ValueMap>);

/// Causality, type and unit rules of one connection; its conversion on success. An explicit
/// LinearTransformation (or suppressed unit conversion, identity) replaces the unit check.
fn check_connection(
    from: &VarRef,
    to: &VarRef,
    c: &Connection,
    fmus: &[Fmu],
    system_units: &[model_description::Unit],
) -> Result<Conversion, Vec<String>> {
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
    let conversion = match transformation(from, to, c.transformation.as_ref(), fmus) {
        Ok(Some(conversion)) => Some(conversion),
        Ok(None) if c.suppress_unit_conversion => Some((1.0, 0.0, None)),
        Ok(None) => unit_conversion(from, to, fmus, system_units)
            .map(|(f, o)| (f, o, None))
            .map_err(|e| errors.push(e))
            .ok(),
        Err(e) => {
            errors.push(e);
            None
        }
    };
    match (errors.is_empty(), conversion) {
        (true, Some(c)) => Ok(c),
        _ => Err(errors),
    }
}

/// The conversion a transformation asks for, checked against the types of its ends.
fn transformation(
    from: &VarRef,
    to: &VarRef,
    t: Option<&Transformation>,
    fmus: &[Fmu],
) -> Result<Option<Conversion>, String> {
    let ends = || format!("{} -> {}", from.qualified, to.qualified);
    let fits = |bases: &[BaseType], what: &str| {
        if bases.contains(&from.base) && bases.contains(&to.base) {
            Ok(())
        } else {
            Err(format!(
                "{what} on a {:?} -> {:?} connection {}",
                from.base,
                to.base,
                ends()
            ))
        }
    };
    let int = |x: i64| {
        i32::try_from(x)
            .map_err(|_| format!("map entry {x} does not fit an fmi2Integer ({})", ends()))
    };
    match t {
        None => Ok(None),
        Some(Transformation::Linear { factor, offset }) => {
            fits(&[BaseType::Real], "LinearTransformation")
                .map_err(|_| format!("LinearTransformation on non-Real connection {}", ends()))?;
            Ok(Some((*factor, *offset, None)))
        }
        Some(Transformation::Boolean(entries)) => {
            fits(&[BaseType::Boolean], "BooleanMappingTransformation")?;
            let e = entries
                .iter()
                .map(|(s, t)| (i32::from(*s), i32::from(*t)))
                .collect();
            Ok(Some((1.0, 0.0, Some(ValueMap::new(e, true)))))
        }
        Some(Transformation::Integer(entries)) => {
            fits(
                &[BaseType::Integer, BaseType::Enumeration],
                "IntegerMappingTransformation",
            )?;
            let e = entries
                .iter()
                .map(|(s, t)| Ok((int(*s)?, int(*t)?)))
                .collect::<Result<_, String>>()?;
            Ok(Some((1.0, 0.0, Some(ValueMap::new(e, false)))))
        }
        Some(Transformation::Enumeration(entries)) => {
            fits(&[BaseType::Enumeration], "EnumerationMappingTransformation")?;
            let e = entries
                .iter()
                .map(|(s, t)| Ok((enum_value(fmus, from, s)?, enum_value(fmus, to, t)?)))
                .collect::<Result<_, String>>()?;
            Ok(Some((1.0, 0.0, Some(ValueMap::new(e, false)))))
        }
    }
}

/// The value of enumeration item `item` in the declared type of `v`.
fn enum_value(fmus: &[Fmu], v: &VarRef, item: &str) -> Result<i32, String> {
    let md = fmus.get(v.slot).map(|f| &f.description);
    let declared = md
        .and_then(|md| md.variable_by_name(&v.name))
        .and_then(|var| match &var.kind {
            VariableKind::Enumeration { declared_type, .. } => Some(declared_type),
            _ => None,
        });
    let items = md.zip(declared).and_then(|(md, d)| {
        md.type_definitions
            .iter()
            .find(|t| &t.name == d)
            .and_then(|t| match &t.kind {
                model_description::TypeKind::Enumeration { items, .. } => Some(items),
                _ => None,
            })
    });
    items
        .and_then(|items| items.iter().find(|i| i.name == item))
        .map(|i| i.value)
        .ok_or_else(|| format!("{}: its enumeration type has no item {item:?}", v.qualified))
}

/// A connection from a root input connector (empty start element) or to a root output connector
/// (empty end element).
fn root_connection(
    system: &System,
    fmus: &[Fmu],
    c: &Connection,
    wiring: &mut Wiring,
) -> Result<(), Vec<String>> {
    let component = |element: &str, connector: &str| {
        let slot = system
            .component_index(element)
            .ok_or_else(|| vec![format!("connection names unknown element {element:?}")])?;
        lookup(system, fmus, slot, connector).map_err(|e| vec![e])
    };
    match (c.start_element.is_empty(), c.end_element.is_empty()) {
        (true, true) => Err(vec![format!(
            "root input {:?} connected straight to root output {:?}: connect both to a component",
            c.start_connector, c.end_connector
        )]),
        (true, false) => {
            let to = component(&c.end_element, &c.end_connector)?;
            let input = root_input(system, fmus, c, to)?;
            wiring.root_inputs.push(input);
            Ok(())
        }
        (false, _) => {
            let from = component(&c.start_element, &c.start_connector)?;
            if c.transformation.is_some() {
                return Err(vec![format!(
                    "a transformation on the connection to root output {:?} is not supported: the result column records {} as it is",
                    c.end_connector, from.qualified
                )]);
            }
            if wiring
                .root_outputs
                .iter()
                .any(|o| o.name == c.end_connector)
            {
                return Err(vec![format!(
                    "root output {:?} is driven twice",
                    c.end_connector
                )]);
            }
            wiring.root_outputs.push(RootOutput {
                name: c.end_connector.clone(),
                from,
                origin: c.origin.clone(),
            });
            Ok(())
        }
    }
}

/// Root input connector `c.start_connector` driving component input `to`: causality, declared type
/// and transformation checked (the connector stands in as the source, of `to`'s type).
fn root_input(
    system: &System,
    fmus: &[Fmu],
    c: &Connection,
    to: VarRef,
) -> Result<RootInput, Vec<String>> {
    let name = &c.start_connector;
    let mut errors = Vec::new();
    if to.causality != Causality::Input {
        errors.push(format!(
            "{} has causality {:?}; root input {name:?} must drive an input",
            to.qualified, to.causality
        ));
    }
    if let Some(t) = system.connector(name).and_then(|k| k.type_name.as_ref()) {
        if *t != format!("{:?}", to.base) {
            errors.push(format!(
                "root input {name:?} is declared {t} but drives {} of type {:?}",
                to.qualified, to.base
            ));
        }
    }
    let mut from = to.clone();
    from.qualified.clone_from(name);
    let (factor, offset, map) = match transformation(&from, &to, c.transformation.as_ref(), fmus) {
        Ok(conversion) => conversion.unwrap_or((1.0, 0.0, None)),
        Err(e) => {
            errors.push(e);
            (1.0, 0.0, None)
        }
    };
    if !errors.is_empty() {
        return Err(errors);
    }
    Ok(RootInput {
        name: name.clone(),
        to,
        factor,
        offset,
        map,
        origin: c.origin.clone(),
    })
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

/// Start values: on a component variable ("element.variable", nested components by their longest
/// dotted path), or on a root input connector (empty element), passed through its transformation to
/// every input it drives.
fn resolve_starts(system: &System, fmus: &[Fmu], wiring: &mut Wiring, problems: &mut Vec<Problem>) {
    for s in &system.start_values {
        let mut bad = |message: String| {
            problems.push(Problem {
                origin: s.origin.clone(),
                message,
            })
        };
        if s.element.is_empty() {
            let targets: Vec<RootInput> = wiring
                .root_inputs
                .iter()
                .filter(|r| r.name == s.variable)
                .cloned()
                .collect();
            if targets.is_empty() {
                bad(format!(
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
                    Err(e) => bad(format!("{}: {e}", s.variable)),
                }
            }
            wiring.root_inputs_set.push(s.variable.clone());
            continue;
        }
        let qualified = format!("{}.{}", s.element, s.variable);
        let found = match system.component_index(&s.element) {
            Some(slot) => Some((slot, s.variable.as_str())),
            None => system.split_qualified(&qualified),
        };
        let Some((slot, variable)) = found else {
            bad(format!(
                "unknown element {:?} ({qualified:?} names no component; nested ones go by their dotted path)",
                s.element
            ));
            continue;
        };
        let target = match lookup(system, fmus, slot, variable) {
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

    #[test]
    fn value_maps_pass_values_without_an_entry() {
        let m = ValueMap::new(vec![(3, 30), (1, 10), (-2, 7)], false);
        assert_eq!([m.apply(1), m.apply(3), m.apply(-2)], [10, 30, 7]);
        assert_eq!(m.apply(2), 2, "no entry: unchanged");
        let not = ValueMap::new(vec![(1, 0), (0, 1)], true);
        assert_eq!(
            [not.apply(0), not.apply(1), not.apply(-1)],
            [1, 0, 0],
            "any nonzero is true"
        );
        let only_true = ValueMap::new(vec![(1, 0)], true);
        assert_eq!(only_true.apply(0), 0);
    }
}
