//! May this component output drive that component input, and how is its value converted on the way
//! (causality, type, transformation or unit conversion)?

use super::transformation::{transformation, Conversion};
use super::units::unit_conversion;
use super::{lookup, VarRef, Wire};
use crate::fmu::Fmu;
use crate::system::{Connection, System};
use model_description::Causality;

/// The wire of a connection between two components; `Err` lists every problem of it (unknown
/// elements, unknown variables, then the rules of [`check_connection`]).
pub(super) fn component_wire(
    system: &System,
    fmus: &[Fmu],
    c: &Connection,
) -> Result<Wire, Vec<String>> {
    let ends = (
        system.component_index(&c.start_element),
        system.component_index(&c.end_element),
    );
    let (Some(s), Some(e)) = ends else {
        let unknown = [(&c.start_element, ends.0), (&c.end_element, ends.1)]
            .into_iter()
            .filter(|(_, found)| found.is_none())
            .map(|(name, _)| format!("connection names unknown element {name:?}"));
        return Err(unknown.collect());
    };
    let (from, to) = match (
        lookup(system, fmus, s, &c.start_connector),
        lookup(system, fmus, e, &c.end_connector),
    ) {
        (Ok(f), Ok(t)) => (f, t),
        (f, t) => return Err([f.err(), t.err()].into_iter().flatten().collect()),
    };
    let (factor, offset, map) = check_connection(&from, &to, c, fmus, &system.units)?;
    Ok(Wire {
        from,
        to,
        factor,
        offset,
        map,
    })
}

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
