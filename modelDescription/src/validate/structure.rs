//! `<ModelStructure>`: indices, dependency lists, and the three lists against the variables.

use std::collections::BTreeSet;

use super::variables::fmpy_initial;
use super::{Problem, Rule};
use crate::{
    BaseType, Causality, DependencyKind, Initial, ModelDescription, ScalarVariable, Unknown,
    Variability, VariableKind,
};

#[derive(Clone, Copy, PartialEq, Eq)]
enum List {
    Outputs,
    Derivatives,
    InitialUnknowns,
}

impl List {
    fn name(self) -> &'static str {
        match self {
            List::Outputs => "Outputs",
            List::Derivatives => "Derivatives",
            List::InitialUnknowns => "InitialUnknowns",
        }
    }
}

pub(super) fn check(md: &ModelDescription, out: &mut Vec<Problem>) {
    let ms = &md.model_structure;
    let states = states(md);
    for (list, unknowns) in [
        (List::Outputs, &ms.outputs),
        (List::Derivatives, &ms.derivatives),
        (List::InitialUnknowns, &ms.initial_unknowns),
    ] {
        check_order(list, unknowns, out);
        for (p, u) in unknowns.iter().enumerate() {
            let subject = format!("ModelStructure/{}/Unknown[{}]", list.name(), p + 1);
            check_unknown(md, list, u, &states, &subject, out);
        }
    }
    check_outputs(md, out);
    check_derivatives(md, out);
    check_initial_unknowns(md, out);
}

/// Indices of the continuous states: the `derivative` targets of the listed derivatives.
fn states(md: &ModelDescription) -> BTreeSet<u32> {
    md.model_structure
        .derivatives
        .iter()
        .filter_map(|u| derivative_of(md.variable_by_index(u.index)?))
        .filter(|s| md.variable_by_index(*s).is_some())
        .collect()
}

fn derivative_of(v: &ScalarVariable) -> Option<u32> {
    match &v.kind {
        VariableKind::Real { derivative, .. } => *derivative,
        _ => None,
    }
}

/// Outputs and InitialUnknowns ascending; no list names a variable twice.
fn check_order(list: List, unknowns: &[Unknown], out: &mut Vec<Problem>) {
    let mut seen = BTreeSet::new();
    let mut previous = 0;
    for (p, u) in unknowns.iter().enumerate() {
        let subject = format!("ModelStructure/{}/Unknown[{}]", list.name(), p + 1);
        if !seen.insert(u.index) {
            out.push(Problem::new(
                Rule::UnknownsOrder,
                Some(&subject),
                format!("index {} is listed more than once", u.index),
            ));
        } else if list != List::Derivatives && u.index < previous {
            out.push(Problem::new(
                Rule::UnknownsOrder,
                Some(&subject),
                format!(
                    "index {} comes after {previous}: the list must be ascending",
                    u.index
                ),
            ));
        }
        previous = previous.max(u.index);
    }
}

fn check_unknown(
    md: &ModelDescription,
    list: List,
    u: &Unknown,
    states: &BTreeSet<u32>,
    subject: &str,
    out: &mut Vec<Problem>,
) {
    let n = md.model_variables.len();
    let unknown = md.variable_by_index(u.index);
    if unknown.is_none() {
        out.push(Problem::new(
            Rule::UnknownIndex,
            Some(subject),
            format!("index {} is not a variable index (1..={n})", u.index),
        ));
    }
    if let Some(deps) = &u.dependencies {
        check_dependencies(md, list, deps, states, subject, out);
    }
    if let Some(kinds) = &u.dependencies_kind {
        check_kinds(list, unknown, kinds, subject, out);
        match &u.dependencies {
            None => out.push(Problem::new(
                Rule::DependenciesKindWithoutDependencies,
                Some(subject),
                "dependenciesKind is given without dependencies",
            )),
            Some(deps) if deps.len() != kinds.len() => out.push(Problem::new(
                Rule::DependenciesKindLength,
                Some(subject),
                format!(
                    "dependencies has {} entries but dependenciesKind has {}",
                    deps.len(),
                    kinds.len()
                ),
            )),
            Some(_) => {}
        }
    }
}

fn check_dependencies(
    md: &ModelDescription,
    list: List,
    deps: &[u32],
    states: &BTreeSet<u32>,
    subject: &str,
    out: &mut Vec<Problem>,
) {
    if deps.windows(2).any(|w| matches!(w, [a, b] if a >= b)) {
        out.push(Problem::new(
            Rule::DependenciesOrder,
            Some(subject),
            "dependencies must be ascending without repeats",
        ));
    }
    for &d in deps {
        let Some(known) = md.variable_by_index(d) else {
            out.push(Problem::new(
                Rule::DependencyIndex,
                Some(subject),
                format!(
                    "dependency {d} is not a variable index (1..={})",
                    md.model_variables.len()
                ),
            ));
            continue;
        };
        if !is_known(list, d, known, states) {
            out.push(Problem::new(
                Rule::DependencyNotKnown,
                Some(subject),
                format!(
                    "depends on \"{}\", which is not a known of {}",
                    known.name,
                    list.name()
                ),
            ));
        }
    }
}

/// The knowns of each list (XSD annotations): inputs and the independent variable always; continuous
/// states for Outputs and Derivatives; variables with initial="exact" for InitialUnknowns.
fn is_known(list: List, index: u32, v: &ScalarVariable, states: &BTreeSet<u32>) -> bool {
    if matches!(v.causality(), Causality::Input | Causality::Independent) {
        return true;
    }
    match list {
        List::Outputs | List::Derivatives => states.contains(&index),
        List::InitialUnknowns => fmpy_initial(v) == Ok(Some(Initial::Exact)),
    }
}

fn check_kinds(
    list: List,
    unknown: Option<&ScalarVariable>,
    kinds: &[DependencyKind],
    subject: &str,
    out: &mut Vec<Problem>,
) {
    let not_dependent = || kinds.iter().filter(|k| **k != DependencyKind::Dependent);
    if list == List::InitialUnknowns {
        if let Some(k) = not_dependent().find(|k| **k != DependencyKind::Constant) {
            out.push(Problem::new(
                Rule::InitialUnknownKind,
                Some(subject),
                format!("dependenciesKind {k:?} is not allowed in InitialUnknowns (only dependent, constant)"),
            ));
        }
    }
    if let Some(v) = unknown.filter(|v| v.kind.base_type() != BaseType::Real) {
        if let Some(k) = not_dependent().next() {
            out.push(Problem::new(
                Rule::DependencyKindNonReal,
                Some(subject),
                format!(
                    "dependenciesKind {k:?} is only allowed for Real unknowns, \"{}\" is not Real",
                    v.name
                ),
            ));
        }
    }
}

fn names(md: &ModelDescription, indices: &BTreeSet<u32>) -> String {
    let mut names: Vec<&str> = indices
        .iter()
        .filter_map(|i| md.variable_by_index(*i))
        .map(|v| v.name.as_str())
        .collect();
    names.sort_unstable();
    names.join(", ")
}

/// Indices of a list, or `None` when one is out of range (reported as `UnknownIndex`; fmpy stops there).
fn index_set(md: &ModelDescription, unknowns: &[Unknown]) -> Option<BTreeSet<u32>> {
    unknowns
        .iter()
        .map(|u| md.variable_by_index(u.index).map(|_| u.index))
        .collect()
}

fn indices_where(md: &ModelDescription, keep: impl Fn(&ScalarVariable) -> bool) -> BTreeSet<u32> {
    (1..)
        .zip(&md.model_variables)
        .filter(|(_, v)| keep(v))
        .map(|(i, _)| i)
        .collect()
}

fn check_outputs(md: &ModelDescription, out: &mut Vec<Problem>) {
    let Some(listed) = index_set(md, &md.model_structure.outputs) else {
        return;
    };
    let expected = indices_where(md, |v| v.causality() == Causality::Output);
    if listed != expected {
        out.push(Problem::new(
            Rule::OutputsMismatch,
            Some("ModelStructure/Outputs"),
            format!(
                "must have exactly one entry for each variable with causality=\"output\": expected {{{}}} \
                 but was {{{}}}",
                names(md, &expected),
                names(md, &listed)
            ),
        ));
    }
}

fn check_derivatives(md: &ModelDescription, out: &mut Vec<Problem>) {
    for (p, u) in md.model_structure.derivatives.iter().enumerate() {
        let Some(v) = md.variable_by_index(u.index) else {
            continue;
        };
        let subject = format!("ModelStructure/Derivatives/Unknown[{}]", p + 1);
        let Some(state) = derivative_of(v) else {
            out.push(Problem::new(
                Rule::DerivativeAttributeMissing,
                Some(&subject),
                format!(
                    "\"{}\" is listed as a derivative but has no derivative attribute",
                    v.name
                ),
            ));
            continue;
        };
        if let Some(s) = md.variable_by_index(state) {
            check_state(s, &subject, out);
        }
    }
}

fn check_state(s: &ScalarVariable, subject: &str, out: &mut Vec<Problem>) {
    if matches!(s.causality(), Causality::Input | Causality::Parameter) {
        out.push(Problem::new(
            Rule::StateIllegal,
            Some(subject),
            format!("the state \"{}\" has causality {:?}", s.name, s.causality()),
        ));
    }
    if s.variability() != Variability::Continuous {
        out.push(Problem::new(
            Rule::StateIllegal,
            Some(subject),
            format!(
                "the state \"{}\" has variability {:?}",
                s.name,
                s.variability()
            ),
        ));
    }
}

/// fmpy's expected set; `None` where fmpy gives up (a dangling index or a derivative without its
/// attribute, each reported by its own rule).
fn expected_initial_unknowns(md: &ModelDescription) -> Option<BTreeSet<u32>> {
    let approx_or_calculated = |v: &ScalarVariable| {
        matches!(
            fmpy_initial(v),
            Ok(Some(Initial::Approx | Initial::Calculated))
        )
    };
    let mut expected = indices_where(md, |v| {
        (v.causality() == Causality::Output && approx_or_calculated(v))
            || v.causality() == Causality::CalculatedParameter
    });
    for u in &md.model_structure.derivatives {
        let derivative = md.variable_by_index(u.index)?;
        let state_index = derivative_of(derivative)?;
        let state = md.variable_by_index(state_index)?;
        for (i, v) in [(u.index, derivative), (state_index, state)] {
            if approx_or_calculated(v) {
                expected.insert(i);
            }
        }
    }
    Some(expected)
}

fn check_initial_unknowns(md: &ModelDescription, out: &mut Vec<Problem>) {
    let (Some(listed), Some(expected)) = (
        index_set(md, &md.model_structure.initial_unknowns),
        expected_initial_unknowns(md),
    ) else {
        return;
    };
    if listed != expected {
        out.push(Problem::new(
            Rule::InitialUnknownsMismatch,
            Some("ModelStructure/InitialUnknowns"),
            format!(
                "does not contain the expected set of variables: expected {{{}}} but was {{{}}}",
                names(md, &expected),
                names(md, &listed)
            ),
        ));
    }
}
