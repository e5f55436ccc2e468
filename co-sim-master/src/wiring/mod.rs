//! Resolving a [`System`] against its loaded FMUs: every connection, start value, system parameter
//! connector and declared connector checked, and connected components' shared parameters compared,
//! all problems reported at once with file and line; then the Gauss-Seidel order and the algebraic
//! loops, from the ModelStructure output dependencies.
//!
//! One module per question: `connection` (may this output drive that input, and how is the value
//! converted), `transformation` (what a mapping or linear transformation asks for), `units`
//! (the factor and offset between two units), `root` (what the root system's connectors drive
//! and record), `connectors` (do declared connectors match their FMU), `parameters` (which value
//! each system parameter connector holds and which component parameters receive it), `starts`
//! (which start values are set, to what: the precedence rules), [`shared`] (do connected
//! components agree on the parameters they must share), `order` (in which order to step, and
//! where the algebraic loops are).

mod connection;
mod connectors;
mod order;
mod parameters;
mod root;
pub mod shared;
mod starts;
mod transformation;
mod units;

pub use root::{RootInput, RootOutput};
pub use starts::parse_value;
pub use transformation::ValueMap;

use crate::fmu::Fmu;
use crate::output::Value;
use crate::system::{Origin, System};
use model_description::{BaseType, Causality, Initial, Variability};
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

/// A value set before initialization: the one that won for this variable (see the `starts` module).
#[derive(Clone, Debug, PartialEq)]
pub struct StartSetting {
    pub target: VarRef,
    pub value: Value,
    /// Where the value was given (a binding's file and line, or the command line).
    pub origin: Origin,
    /// The system parameter connector it came through, if any.
    pub via: Option<String>,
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
        unit: md.real_unit(v).map(str::to_owned),
    })
}

/// Resolves and checks the whole system; `Err` lists every problem found.
pub fn resolve(system: &System, fmus: &[Fmu]) -> Result<Wiring, Vec<Problem>> {
    let mut problems = Vec::new();
    let mut wiring = Wiring::default();
    connectors::check_connectors(system, fmus, &mut problems);
    let mut fed: HashMap<(usize, u32), &Origin> = HashMap::new();
    for c in &system.connections {
        let mut bad = |message: String| {
            problems.push(Problem {
                origin: c.origin.clone(),
                message,
            })
        };
        if c.start_element.is_empty() || c.end_element.is_empty() {
            root::root_connection(system, fmus, c, &mut wiring)
                .unwrap_or_else(|m| m.into_iter().for_each(&mut bad));
            continue;
        }
        match connection::component_wire(system, fmus, c) {
            Ok(wire) => {
                if let Some(first) = fed.insert((wire.to.slot, wire.to.vr), &c.origin) {
                    bad(format!(
                        "{} is already driven by the connection at {first}",
                        wire.to.qualified
                    ));
                }
                wiring.wires.push(wire);
            }
            Err(messages) => messages.into_iter().for_each(&mut bad),
        }
    }
    let mut offers = starts::offers(system, fmus, &mut wiring, &mut problems);
    let propagation = parameters::propagate(system, fmus, &mut problems);
    offers.extend(propagation.offers);
    wiring.starts = starts::settle(offers, &mut problems);
    shared::check(system, fmus, &wiring, &propagation.groups, &mut problems);
    if !problems.is_empty() {
        return Err(problems);
    }
    wiring.gauss_seidel_order = order::gauss_seidel_order(system.components.len(), &wiring.wires);
    wiring.algebraic_loops = order::algebraic_loops(fmus, &wiring.wires);
    Ok(wiring)
}
