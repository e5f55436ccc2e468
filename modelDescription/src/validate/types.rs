//! `<UnitDefinitions>` and `<TypeDefinitions>`: unique names, conversion factors, and the units, bounds
//! and items of each `<SimpleType>`.

use std::collections::HashSet;

use super::{Problem, Rule};
use crate::{ModelDescription, RealAttributes, SimpleType, TypeKind, Unit};

pub(super) fn check(md: &ModelDescription, out: &mut Vec<Problem>) {
    check_units(&md.unit_definitions, out);
    check_duplicates(
        md.type_definitions.iter().map(|t| t.name.as_str()),
        "TypeDefinitions/SimpleType",
        out,
    );
    for t in &md.type_definitions {
        check_simple_type(md, t, out);
    }
}

/// Reports each name that occurs more than once (once per extra occurrence).
fn check_duplicates<'a>(
    names: impl Iterator<Item = &'a str>,
    element: &str,
    out: &mut Vec<Problem>,
) {
    let mut seen = HashSet::new();
    for name in names {
        if !seen.insert(name) {
            out.push(Problem::new(
                Rule::DuplicateDefinition,
                Some(&format!("{element}[{name}]")),
                format!("\"{name}\" is defined more than once"),
            ));
        }
    }
}

fn check_units(units: &[Unit], out: &mut Vec<Problem>) {
    check_duplicates(
        units.iter().map(|u| u.name.as_str()),
        "UnitDefinitions/Unit",
        out,
    );
    for unit in units {
        let element = format!("UnitDefinitions/Unit[{}]", unit.name);
        check_duplicates(
            unit.display_units.iter().map(|d| d.name.as_str()),
            &format!("{element}/DisplayUnit"),
            out,
        );
        let base = unit.base_unit.as_ref();
        let mut values = vec![
            ("BaseUnit factor", base.and_then(|b| b.factor)),
            ("BaseUnit offset", base.and_then(|b| b.offset)),
        ];
        for d in &unit.display_units {
            values.push(("DisplayUnit factor", d.factor));
            values.push(("DisplayUnit offset", d.offset));
        }
        for (attr, value) in values {
            if let Some(x) = value.filter(|x| !x.is_finite()) {
                out.push(Problem::new(
                    Rule::NotFinite,
                    Some(&element),
                    format!("{attr} is {x}"),
                ));
            }
        }
    }
}

fn check_simple_type(md: &ModelDescription, t: &SimpleType, out: &mut Vec<Problem>) {
    let element = format!("TypeDefinitions/SimpleType[{}]", t.name);
    match &t.kind {
        TypeKind::Real(a) => {
            check_unit_reference(
                md,
                a.unit.as_deref(),
                a.display_unit.as_deref(),
                &element,
                out,
            );
            check_real_bounds(a, &element, out);
        }
        TypeKind::Integer(a) => {
            if let (Some(min), Some(max)) = (a.min, a.max) {
                check_min_max(f64::from(min), f64::from(max), &element, out);
            }
        }
        TypeKind::Enumeration { items, .. } => check_items(items, &element, out),
        TypeKind::Boolean | TypeKind::String => {}
    }
}

fn check_items(items: &[crate::EnumerationItem], element: &str, out: &mut Vec<Problem>) {
    if items.is_empty() {
        out.push(Problem::new(
            Rule::EmptyElement,
            Some(element),
            "an <Enumeration> type needs at least one <Item>",
        ));
    }
    let mut names = HashSet::new();
    let mut values = HashSet::new();
    for item in items {
        if !names.insert(item.name.as_str()) {
            out.push(Problem::new(
                Rule::EnumerationItems,
                Some(element),
                format!("item name \"{}\" occurs more than once", item.name),
            ));
        }
        if !values.insert(item.value) {
            out.push(Problem::new(
                Rule::EnumerationItems,
                Some(element),
                format!("item value {} occurs more than once", item.value),
            ));
        }
    }
}

/// `unit` must be declared in `<UnitDefinitions>`, and `display_unit` must be one of its display units.
pub(super) fn check_unit_reference(
    md: &ModelDescription,
    unit: Option<&str>,
    display_unit: Option<&str>,
    subject: &str,
    out: &mut Vec<Problem>,
) {
    let declared = unit.and_then(|u| md.unit_definitions.iter().find(|d| d.name == u));
    if let (Some(u), None) = (unit, declared) {
        out.push(Problem::new(
            Rule::UnitUndefined,
            Some(subject),
            format!("unit \"{u}\" is not defined in <UnitDefinitions>"),
        ));
    }
    let Some(du) = display_unit else {
        return;
    };
    match (unit, declared) {
        (None, _) => out.push(Problem::new(
            Rule::DisplayUnitUndefined,
            Some(subject),
            format!("displayUnit \"{du}\" is given without a unit"),
        )),
        (Some(u), Some(d)) if !d.display_units.iter().any(|x| x.name == du) => {
            out.push(Problem::new(
                Rule::DisplayUnitUndefined,
                Some(subject),
                format!("display unit \"{du}\" is not defined for unit \"{u}\""),
            ));
        }
        // An undefined unit is reported above; its display units cannot be checked.
        _ => {}
    }
}

/// min <= max, neither NaN, nominal finite.
pub(super) fn check_real_bounds(a: &RealAttributes, subject: &str, out: &mut Vec<Problem>) {
    for (attr, value) in [("min", a.min), ("max", a.max)] {
        if value.is_some_and(f64::is_nan) {
            out.push(Problem::new(
                Rule::NotFinite,
                Some(subject),
                format!("{attr} is NaN"),
            ));
        }
    }
    if let Some(x) = a.nominal.filter(|x| !x.is_finite()) {
        out.push(Problem::new(
            Rule::NotFinite,
            Some(subject),
            format!("nominal is {x}"),
        ));
    }
    if let (Some(min), Some(max)) = (a.min, a.max) {
        check_min_max(min, max, subject, out);
    }
}

pub(super) fn check_min_max(min: f64, max: f64, subject: &str, out: &mut Vec<Problem>) {
    if min > max {
        out.push(Problem::new(
            Rule::MinMax,
            Some(subject),
            format!("min {min} is greater than max {max}"),
        ));
    }
}
