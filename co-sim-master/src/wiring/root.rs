//! What do the root system's connectors drive and record? A root input connector drives component
//! inputs (through the connection's transformation); a root output connector names a result column.

use super::transformation::transformation;
use super::{lookup, ValueMap, VarRef, Wiring};
use crate::fmu::Fmu;
use crate::output::Value;
use crate::system::{Connection, Origin, System};
use model_description::Causality;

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

/// A connection from a root input connector (empty start element) or to a root output connector
/// (empty end element).
pub(super) fn root_connection(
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
            let output = root_output(c, from, &wiring.root_outputs)?;
            wiring.root_outputs.push(output);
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

/// Root output connector `c.end_connector` recording component variable `from`: no transformation
/// (the column holds the variable as it is), and one source per connector.
fn root_output(
    c: &Connection,
    from: VarRef,
    known: &[RootOutput],
) -> Result<RootOutput, Vec<String>> {
    if c.transformation.is_some() {
        return Err(vec![format!(
            "a transformation on the connection to root output {:?} is not supported: the result column records {} as it is",
            c.end_connector, from.qualified
        )]);
    }
    if known.iter().any(|o| o.name == c.end_connector) {
        return Err(vec![format!(
            "root output {:?} is driven twice",
            c.end_connector
        )]);
    }
    Ok(RootOutput {
        name: c.end_connector.clone(),
        from,
        origin: c.origin.clone(),
    })
}
