//! `<ScalarVariable>` and the attribute groups its type elements share with `<SimpleType>`.

use super::xml::{Tag, Xml};
use crate::{
    Causality, Initial, IntegerAttributes, RealAttributes, ScalarVariable, Variability,
    VariableKind,
};

pub(super) fn scalar_variable(w: &mut Xml, v: &ScalarVariable) {
    let tag = Tag::new("ScalarVariable")
        .str("name", &v.name)
        .u32("valueReference", v.value_reference)
        .opt_str("description", v.description.as_deref())
        .opt_str("causality", v.causality.map(Causality::xml_name))
        .opt_str("variability", v.variability.map(Variability::xml_name))
        .opt_str("initial", v.initial.map(Initial::xml_name))
        .opt_bool(
            "canHandleMultipleSetPerTimeInstant",
            v.can_handle_multiple_set_per_time_instant,
        );
    w.start(tag);
    w.empty(kind(&v.kind));
    w.list("Annotations", &v.annotations, super::tool);
    w.end("ScalarVariable");
}

/// The type element with `declaredType`, the type's attribute group, then `start` (XSD order).
fn kind(k: &VariableKind) -> Tag {
    match k {
        VariableKind::Real {
            declared_type,
            attributes,
            start,
            derivative,
            reinit,
        } => {
            let tag = Tag::new("Real").opt_str("declaredType", declared_type.as_deref());
            real_attributes(tag, attributes)
                .opt_f64("start", *start)
                .opt_u32("derivative", *derivative)
                .opt_bool("reinit", *reinit)
        }
        VariableKind::Integer {
            declared_type,
            attributes,
            start,
        } => {
            let tag = Tag::new("Integer").opt_str("declaredType", declared_type.as_deref());
            integer_attributes(tag, attributes).opt_i32("start", *start)
        }
        VariableKind::Boolean {
            declared_type,
            start,
        } => Tag::new("Boolean")
            .opt_str("declaredType", declared_type.as_deref())
            .opt_bool("start", *start),
        VariableKind::String {
            declared_type,
            start,
        } => Tag::new("String")
            .opt_str("declaredType", declared_type.as_deref())
            .opt_str("start", start.as_deref()),
        VariableKind::Enumeration {
            declared_type,
            attributes,
            start,
        } => {
            let tag = Tag::new("Enumeration").str("declaredType", declared_type);
            integer_attributes(tag, attributes).opt_i32("start", *start)
        }
    }
}

/// `fmi2RealAttributes` in XSD order.
pub(super) fn real_attributes(tag: Tag, a: &RealAttributes) -> Tag {
    tag.opt_str("quantity", a.quantity.as_deref())
        .opt_str("unit", a.unit.as_deref())
        .opt_str("displayUnit", a.display_unit.as_deref())
        .opt_bool("relativeQuantity", a.relative_quantity)
        .opt_f64("min", a.min)
        .opt_f64("max", a.max)
        .opt_f64("nominal", a.nominal)
        .opt_bool("unbounded", a.unbounded)
}

/// `fmi2IntegerAttributes` in XSD order.
pub(super) fn integer_attributes(tag: Tag, a: &IntegerAttributes) -> Tag {
    tag.opt_str("quantity", a.quantity.as_deref())
        .opt_i32("min", a.min)
        .opt_i32("max", a.max)
}
