//! Each `<ScalarVariable>` on its own: causality/variability/initial, start values, declared types,
//! units, bounds, and the `derivative`/`reinit` attributes.

use super::types::{check_min_max, check_real_bounds, check_unit_reference};
use super::{Problem, Rule};
use crate::{
    BaseType, Causality, Initial, IntegerAttributes, ModelDescription, RealAttributes,
    ScalarVariable, SimpleType, TypeKind, Variability, VariableKind,
};

pub(super) fn check(md: &ModelDescription, out: &mut Vec<Problem>) {
    for v in &md.model_variables {
        check_variability(v, out);
        check_start(v, out);
        check_declared_type(md, v, out);
        check_value_attributes(md, v, out);
        check_derivative(md, v, out);
        check_model_exchange_only(md, v, out);
    }
    check_independent(md, out);
}

/// `initial` as fmpy resolves it: the attribute, or fmpy's default for (variability, causality).
/// `Err(())` when the attribute is absent and the combination has no default (fmpy rejects it).
pub(super) fn fmpy_initial(v: &ScalarVariable) -> Result<Option<Initial>, ()> {
    if let Some(i) = v.initial {
        return Ok(Some(i));
    }
    use Causality as C;
    use Variability as V;
    match (v.variability(), v.causality()) {
        (V::Constant, C::Output | C::Local) => Ok(Some(Initial::Exact)),
        (V::Fixed | V::Tunable, C::Parameter) => Ok(Some(Initial::Exact)),
        (V::Fixed | V::Tunable, C::CalculatedParameter | C::Local) => Ok(Some(Initial::Calculated)),
        (V::Discrete | V::Continuous, C::Input) => Ok(Some(Initial::Exact)),
        (V::Discrete | V::Continuous, C::Output | C::Local) => Ok(Some(Initial::Calculated)),
        (V::Continuous, C::Independent) => Ok(None),
        _ => Err(()),
    }
}

/// fmpy's `legal_combinations` for FMI 2.0 (the standard's table in 2.2.7).
fn is_legal(c: Causality, var: Variability, initial: Option<Initial>) -> bool {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    matches!(
        (c, var, initial),
        (C::Parameter, V::Fixed | V::Tunable, Some(I::Exact))
            | (
                C::CalculatedParameter,
                V::Fixed | V::Tunable,
                Some(I::Calculated | I::Approx)
            )
            | (C::Input, V::Discrete | V::Continuous, Some(I::Exact))
            | (C::Output | C::Local, V::Constant, Some(I::Exact))
            | (C::Output, V::Discrete | V::Continuous, Some(_))
            | (
                C::Local,
                V::Fixed | V::Tunable,
                Some(I::Calculated | I::Approx)
            )
            | (C::Local, V::Discrete | V::Continuous, Some(_))
            | (C::Independent, V::Continuous, None)
    )
}

fn check_variability(v: &ScalarVariable, out: &mut Vec<Problem>) {
    let var = v.variability();
    if v.kind.base_type() != BaseType::Real && var == Variability::Continuous {
        out.push(Problem::new(
            Rule::ContinuousNonReal,
            Some(&v.name),
            format!(
                "is of type {:?} and must have variability != \"continuous\" (the default when absent)",
                v.kind.base_type()
            ),
        ));
    }
    let legal = fmpy_initial(v).is_ok_and(|i| is_legal(v.causality(), var, i));
    if !legal {
        out.push(Problem::new(
            Rule::IllegalCombination,
            Some(&v.name),
            format!(
                "the combination causality={:?}, variability={:?}, initial={:?} is not allowed",
                v.causality(),
                var,
                v.initial
            ),
        ));
    }
}

fn check_start(v: &ScalarVariable, out: &mut Vec<Problem>) {
    let initial = fmpy_initial(v).ok().flatten();
    let has_start = v.kind.has_start();
    let needs_start = matches!(initial, Some(Initial::Exact | Initial::Approx))
        || v.causality() == Causality::Input;
    if needs_start && !has_start {
        out.push(Problem::new(
            Rule::StartMissing,
            Some(&v.name),
            "has no start value (inputs and initial=\"exact\"/\"approx\" need one)",
        ));
    }
    if has_start && initial == Some(Initial::Calculated) {
        out.push(Problem::new(
            Rule::StartCalculated,
            Some(&v.name),
            "has initial=\"calculated\" but provides a start value",
        ));
    }
    if has_start && v.causality() == Causality::Independent {
        out.push(Problem::new(
            Rule::StartIndependent,
            Some(&v.name),
            "has causality=\"independent\" but provides a start value",
        ));
    }
}

fn declared_type_name(kind: &VariableKind) -> Option<&str> {
    match kind {
        VariableKind::Real { declared_type, .. }
        | VariableKind::Integer { declared_type, .. }
        | VariableKind::Boolean { declared_type, .. }
        | VariableKind::String { declared_type, .. } => declared_type.as_deref(),
        VariableKind::Enumeration { declared_type, .. } => Some(declared_type),
    }
}

fn type_base(kind: &TypeKind) -> BaseType {
    match kind {
        TypeKind::Real(_) => BaseType::Real,
        TypeKind::Integer(_) => BaseType::Integer,
        TypeKind::Boolean => BaseType::Boolean,
        TypeKind::String => BaseType::String,
        TypeKind::Enumeration { .. } => BaseType::Enumeration,
    }
}

/// The `<SimpleType>` the variable declares, when it exists and has the variable's base type.
fn declared_type<'a>(md: &'a ModelDescription, v: &ScalarVariable) -> Option<&'a SimpleType> {
    let name = declared_type_name(&v.kind)?;
    md.type_definitions
        .iter()
        .find(|t| t.name == name)
        .filter(|t| type_base(&t.kind) == v.kind.base_type())
}

fn check_declared_type(md: &ModelDescription, v: &ScalarVariable, out: &mut Vec<Problem>) {
    let Some(name) = declared_type_name(&v.kind) else {
        return;
    };
    match md.type_definitions.iter().find(|t| t.name == name) {
        None => out.push(Problem::new(
            Rule::DeclaredTypeUndefined,
            Some(&v.name),
            format!("declaredType=\"{name}\" has not been defined"),
        )),
        Some(t) if type_base(&t.kind) != v.kind.base_type() => out.push(Problem::new(
            Rule::DeclaredTypeMismatch,
            Some(&v.name),
            format!(
                "is {:?} but its declaredType \"{name}\" is {:?}",
                v.kind.base_type(),
                type_base(&t.kind)
            ),
        )),
        Some(_) => {}
    }
}

fn check_value_attributes(md: &ModelDescription, v: &ScalarVariable, out: &mut Vec<Problem>) {
    let declared = declared_type(md, v).map(|t| &t.kind);
    match &v.kind {
        VariableKind::Real {
            attributes, start, ..
        } => {
            let inherited = match declared {
                Some(TypeKind::Real(a)) => Some(a),
                _ => None,
            };
            check_real(md, v, attributes, inherited, *start, out);
        }
        VariableKind::Integer {
            attributes, start, ..
        } => {
            let inherited = match declared {
                Some(TypeKind::Integer(a)) => Some(a),
                _ => None,
            };
            check_integer(v, attributes, inherited, *start, out);
        }
        VariableKind::Enumeration {
            attributes, start, ..
        } => check_integer(v, attributes, None, *start, out),
        VariableKind::Boolean { .. } | VariableKind::String { .. } => {}
    }
}

/// Units (fmpy takes the unit from the declared type when the variable has none, the display unit
/// from the variable only), then bounds with the declared type's min/max as defaults.
fn check_real(
    md: &ModelDescription,
    v: &ScalarVariable,
    own: &RealAttributes,
    inherited: Option<&RealAttributes>,
    start: Option<f64>,
    out: &mut Vec<Problem>,
) {
    let unit = own
        .unit
        .as_deref()
        .or(inherited.and_then(|t| t.unit.as_deref()));
    check_unit_reference(md, unit, own.display_unit.as_deref(), &v.name, out);
    check_real_bounds(own, &v.name, out);
    let min = own.min.or(inherited.and_then(|t| t.min));
    let max = own.max.or(inherited.and_then(|t| t.max));
    // When both bounds come from the type, the type's own check has reported them already.
    let mixed = own.min.is_some() != own.max.is_some();
    if let (true, Some(lo), Some(hi)) = (mixed, min, max) {
        check_min_max(lo, hi, &v.name, out);
    }
    if let Some(s) = start {
        check_start_range(s, min, max, &v.name, out);
    }
}

fn check_integer(
    v: &ScalarVariable,
    own: &IntegerAttributes,
    inherited: Option<&IntegerAttributes>,
    start: Option<i32>,
    out: &mut Vec<Problem>,
) {
    let min = own.min.or(inherited.and_then(|t| t.min)).map(f64::from);
    let max = own.max.or(inherited.and_then(|t| t.max)).map(f64::from);
    if let (true, Some(lo), Some(hi)) = (own.min.is_some() || own.max.is_some(), min, max) {
        check_min_max(lo, hi, &v.name, out);
    }
    if let Some(s) = start {
        check_start_range(f64::from(s), min, max, &v.name, out);
    }
}

/// NaN compares false, so a NaN start (legal in the XSD) never counts as out of range.
fn check_start_range(
    start: f64,
    min: Option<f64>,
    max: Option<f64>,
    subject: &str,
    out: &mut Vec<Problem>,
) {
    if let Some(lo) = min.filter(|lo| start < *lo) {
        out.push(Problem::new(
            Rule::StartOutOfRange,
            Some(subject),
            format!("start {start} is below min {lo}"),
        ));
    }
    if let Some(hi) = max.filter(|hi| start > *hi) {
        out.push(Problem::new(
            Rule::StartOutOfRange,
            Some(subject),
            format!("start {start} is above max {hi}"),
        ));
    }
}

fn check_derivative(md: &ModelDescription, v: &ScalarVariable, out: &mut Vec<Problem>) {
    let VariableKind::Real {
        derivative, reinit, ..
    } = &v.kind
    else {
        return;
    };
    let continuous = v.variability() == Variability::Continuous;
    if let Some(d) = *derivative {
        match md.variable_by_index(d) {
            None => out.push(Problem::new(
                Rule::DerivativeIndex,
                Some(&v.name),
                format!(
                    "derivative=\"{d}\" is not a variable index (1..={})",
                    md.model_variables.len()
                ),
            )),
            Some(state) if state.kind.base_type() != BaseType::Real => out.push(Problem::new(
                Rule::DerivativeIndex,
                Some(&v.name),
                format!(
                    "derivative=\"{d}\" refers to \"{}\", which is not Real",
                    state.name
                ),
            )),
            Some(_) => {}
        }
        if !continuous {
            out.push(Problem::new(
                Rule::DerivativeNotContinuous,
                Some(&v.name),
                "the derivative attribute may only appear on continuous-time Real variables",
            ));
        }
    }
    if *reinit == Some(true) && !continuous {
        out.push(Problem::new(
            Rule::ReinitNotContinuous,
            Some(&v.name),
            "reinit=\"true\" may only be set on continuous-time states",
        ));
    }
}

fn check_model_exchange_only(md: &ModelDescription, v: &ScalarVariable, out: &mut Vec<Problem>) {
    let multiple_set = v.can_handle_multiple_set_per_time_instant.is_some();
    if multiple_set && v.causality() != Causality::Input {
        out.push(Problem::new(
            Rule::MultipleSetNonInput,
            Some(&v.name),
            "canHandleMultipleSetPerTimeInstant is only for inputs",
        ));
    }
    let reinit = matches!(
        v.kind,
        VariableKind::Real {
            reinit: Some(_),
            ..
        }
    );
    let co_simulation_only = md.model_exchange.is_none() && md.co_simulation.is_some();
    if co_simulation_only && (multiple_set || reinit) {
        let attr = if multiple_set {
            "canHandleMultipleSetPerTimeInstant"
        } else {
            "reinit"
        };
        out.push(Problem::new(
            Rule::ModelExchangeOnly,
            Some(&v.name),
            format!("{attr} is only for Model Exchange, and this FMU is Co-Simulation only"),
        ));
    }
}

fn check_independent(md: &ModelDescription, out: &mut Vec<Problem>) {
    let independents = md
        .model_variables
        .iter()
        .filter(|v| v.causality() == Causality::Independent);
    for (k, v) in independents.enumerate() {
        if k > 0 {
            out.push(Problem::new(
                Rule::Independent,
                Some(&v.name),
                "a second variable with causality=\"independent\"; at most one is allowed",
            ));
        }
        if v.kind.base_type() != BaseType::Real {
            out.push(Problem::new(
                Rule::Independent,
                Some(&v.name),
                "the independent variable must be Real",
            ));
        }
    }
}
