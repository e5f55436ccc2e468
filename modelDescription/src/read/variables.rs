//! `<ScalarVariable>`: its attributes, its one type element (with start value) and its `<Annotations>`.

use super::dom::Element;
use super::{integer_attributes, list, real_attributes, tool, values, ReadError};
use crate::{ScalarVariable, VariableKind};

pub(super) fn scalar_variable(el: &Element<'_>) -> Result<ScalarVariable, ReadError> {
    let mut kinds = el
        .children
        .iter()
        .filter_map(|c| variable_kind(c).transpose());
    let kind = kinds.next().ok_or_else(|| {
        el.error("missing type element (<Real>, <Integer>, <Boolean>, <String> or <Enumeration>)")
    })??;
    if kinds.next().is_some() {
        return Err(el.error("more than one type element"));
    }
    Ok(ScalarVariable {
        name: el.req_string("name")?,
        value_reference: el.req("valueReference", values::unsigned)?,
        description: el.opt_string("description"),
        causality: el.opt("causality", values::causality)?,
        variability: el.opt("variability", values::variability)?,
        initial: el.opt("initial", values::initial)?,
        can_handle_multiple_set_per_time_instant: el
            .opt("canHandleMultipleSetPerTimeInstant", values::boolean)?,
        kind,
        annotations: list(el, "Annotations", "Tool", tool)?,
    })
}

/// The variable type a child of `<ScalarVariable>` declares; `None` for other children.
fn variable_kind(el: &Element<'_>) -> Result<Option<VariableKind>, ReadError> {
    let declared_type = el.opt_string("declaredType");
    Ok(Some(match el.name.as_str() {
        "Real" => VariableKind::Real {
            declared_type,
            attributes: real_attributes(el)?,
            start: el.opt("start", values::double)?,
            derivative: el.opt("derivative", values::unsigned)?,
            reinit: el.opt("reinit", values::boolean)?,
        },
        "Integer" => VariableKind::Integer {
            declared_type,
            attributes: integer_attributes(el)?,
            start: el.opt("start", values::integer)?,
        },
        "Boolean" => VariableKind::Boolean {
            declared_type,
            start: el.opt("start", values::boolean)?,
        },
        // A string start value is taken as written: XSD strings keep their whitespace.
        "String" => VariableKind::String {
            declared_type,
            start: el.opt_string("start"),
        },
        "Enumeration" => VariableKind::Enumeration {
            declared_type: el.req_string("declaredType")?,
            attributes: integer_attributes(el)?,
            start: el.opt("start", values::integer)?,
        },
        _ => return Ok(None),
    }))
}
