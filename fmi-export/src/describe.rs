//! modelDescription.xml generated from a component's declarations: the same [`Variable`] list the ABI
//! serves, start values read from a fresh instance, value references in declaration order.

use std::collections::BTreeMap;

use model_description::{
    guid::interface_guid, Causality, CoSimulation, CommonCapabilities, DefaultExperiment, Initial,
    IntegerAttributes, LogCategory, ModelDescription, ModelStructure, NamingConvention,
    RealAttributes, ScalarVariable, Unit, Unknown, VariableKind,
};

use crate::model::{Context, Model};
use crate::units;
use crate::variable::{Access, Variable};

/// The log categories every FMU of this project offers (fmi2SetDebugLogging).
pub const LOG_CATEGORIES: [(&str, &str); 5] = [
    ("logEvents", "Model events and information messages"),
    ("logStatusWarning", "Messages with status fmi2Warning"),
    ("logStatusDiscard", "Messages with status fmi2Discard"),
    ("logStatusError", "Messages with status fmi2Error"),
    ("logCalls", "Every FMI function call"),
];

/// The complete model description of `M`, GUID included.
pub fn model_description<M: Model>() -> Result<ModelDescription, String> {
    let vars = M::variables();
    let no_log = |_: crate::LogLevel, _: &str| {};
    let ctx = Context::new("modelDescription", None, &no_log);
    let instance = M::new(&ctx)?;
    describe(&instance, &vars)
}

/// The model description of `M` given its variables and a default instance to read start values from.
pub(crate) fn describe<M: Model>(
    instance: &M,
    vars: &[Variable<M>],
) -> Result<ModelDescription, String> {
    let info = M::info();
    let model_variables = vars
        .iter()
        .enumerate()
        .map(|(vr, v)| scalar_variable(instance, v, vr))
        .collect::<Result<Vec<_>, _>>()?;
    let mut md = ModelDescription {
        fmi_version: "2.0".into(),
        model_name: info.model_name.clone(),
        description: Some(info.description.clone()),
        author: non_empty(&info.provenance.author),
        version: non_empty(&info.provenance.version),
        copyright: non_empty(&info.provenance.copyright),
        license: non_empty(&info.provenance.license),
        generation_tool: Some(format!("fmi-export {}", env!("CARGO_PKG_VERSION"))),
        variable_naming_convention: Some(NamingConvention::Structured),
        co_simulation: Some(co_simulation::<M>(
            &info.model_identifier,
            info.variable_step,
        )),
        unit_definitions: unit_definitions(vars),
        log_categories: LOG_CATEGORIES
            .iter()
            .map(|(name, text)| LogCategory {
                name: (*name).into(),
                description: Some((*text).into()),
            })
            .collect(),
        default_experiment: Some(DefaultExperiment {
            start_time: Some(info.default_start_time),
            stop_time: Some(info.default_stop_time),
            tolerance: None,
            step_size: Some(info.default_step_size),
        }),
        model_structure: model_structure(vars, &model_variables)?,
        model_variables,
        ..ModelDescription::default()
    };
    md.guid = interface_guid(&md);
    Ok(md)
}

fn non_empty(s: &str) -> Option<String> {
    (!s.is_empty()).then(|| s.to_string())
}

fn co_simulation<M: Model>(model_identifier: &str, variable_step: bool) -> CoSimulation {
    CoSimulation {
        common: CommonCapabilities {
            model_identifier: model_identifier.into(),
            needs_execution_tool: Some(false),
            can_be_instantiated_only_once_per_process: Some(false),
            can_not_use_memory_management_functions: Some(true),
            can_get_and_set_fmu_state: Some(M::CAN_SAVE_STATE),
            can_serialize_fmu_state: Some(M::CAN_SAVE_STATE),
            provides_directional_derivative: Some(false),
            source_files: None,
        },
        can_handle_variable_communication_step_size: Some(variable_step),
        can_interpolate_inputs: Some(false),
        max_output_derivative_order: Some(0),
        can_run_asynchronuously: Some(false),
    }
}

/// Whether the standard requires (true) or forbids (false) a start value.
fn needs_start(sv: &ScalarVariable) -> bool {
    matches!(sv.causality(), Causality::Input | Causality::Parameter)
        || matches!(
            sv.resolved_initial(),
            Some(Initial::Exact | Initial::Approx)
        )
}

fn scalar_variable<M>(instance: &M, v: &Variable<M>, vr: usize) -> Result<ScalarVariable, String> {
    let value_reference =
        u32::try_from(vr).map_err(|_| format!("too many variables at '{}'", v.name))?;
    let mut sv = ScalarVariable {
        name: v.name.clone(),
        value_reference,
        description: v.description.clone(),
        causality: Some(v.causality),
        variability: Some(v.variability),
        initial: v.initial,
        can_handle_multiple_set_per_time_instant: None,
        kind: VariableKind::Boolean {
            declared_type: None,
            start: None,
        },
        annotations: if v.shared_with_peers {
            vec![model_description::shared_parameter::annotation()]
        } else {
            Vec::new()
        },
    };
    let with_start = needs_start(&sv);
    sv.kind = match &v.access {
        Access::Real { get, .. } => {
            let start = get(instance);
            if with_start && !start.is_finite() {
                return Err(format!("start value of '{}' is not finite", v.name));
            }
            VariableKind::Real {
                declared_type: None,
                attributes: RealAttributes {
                    unit: v.unit.clone(),
                    display_unit: v.display_unit.clone(),
                    min: v.min,
                    max: v.max,
                    ..RealAttributes::default()
                },
                start: with_start.then_some(start),
                derivative: None,
                reinit: None,
            }
        }
        Access::Integer { get, .. } => VariableKind::Integer {
            declared_type: None,
            attributes: IntegerAttributes::default(),
            start: with_start.then(|| get(instance)),
        },
        Access::Boolean { get, .. } => VariableKind::Boolean {
            declared_type: None,
            start: with_start.then(|| get(instance)),
        },
        Access::String { get, .. } => VariableKind::String {
            declared_type: None,
            start: with_start.then(|| get(instance)),
        },
    };
    Ok(sv)
}

fn unit_definitions<M>(vars: &[Variable<M>]) -> Vec<Unit> {
    let mut units: BTreeMap<String, Unit> = BTreeMap::new();
    for v in vars {
        let Some(name) = &v.unit else { continue };
        let unit = units.entry(name.clone()).or_insert_with(|| Unit {
            name: name.clone(),
            base_unit: units::base_unit(name),
            display_units: Vec::new(),
        });
        if let Some(display) = v.display_unit.as_deref() {
            if !unit.display_units.iter().any(|d| d.name == display) {
                if let Some(du) = units::display_unit(name, display) {
                    unit.display_units.push(du);
                }
            }
        }
    }
    units.into_values().collect()
}

/// Outputs with their declared direct dependencies on inputs; InitialUnknowns are the outputs (and
/// calculated parameters) computed during initialization, depending on any known (attribute absent).
fn model_structure<M>(
    vars: &[Variable<M>],
    svs: &[ScalarVariable],
) -> Result<ModelStructure, String> {
    let index_of = |name: &str| -> Result<u32, String> {
        let i = vars
            .iter()
            .position(|v| v.name == name && v.causality == Causality::Input)
            .ok_or_else(|| format!("dependency '{name}' is not an input"))?;
        u32::try_from(i + 1).map_err(|e| e.to_string())
    };
    let mut structure = ModelStructure::default();
    for (i, (v, sv)) in vars.iter().zip(svs).enumerate() {
        let index = u32::try_from(i + 1).map_err(|e| e.to_string())?;
        if v.causality == Causality::Output {
            let dependencies = match &v.depends_on {
                None => None,
                Some(names) => {
                    let mut deps = names
                        .iter()
                        .map(|n| index_of(n))
                        .collect::<Result<Vec<_>, _>>()
                        .map_err(|e| format!("output '{}': {e}", v.name))?;
                    // The standard lists dependencies in ascending order, without repeats.
                    deps.sort_unstable();
                    deps.dedup();
                    Some(deps)
                }
            };
            structure.outputs.push(Unknown {
                index,
                dependencies,
                dependencies_kind: None,
            });
        }
        let initial_unknown = match sv.causality() {
            Causality::Output => {
                matches!(
                    sv.resolved_initial(),
                    Some(Initial::Approx | Initial::Calculated)
                )
            }
            Causality::CalculatedParameter => true,
            _ => false,
        };
        if initial_unknown {
            structure.initial_unknowns.push(Unknown {
                index,
                dependencies: None,
                dependencies_kind: None,
            });
        }
    }
    Ok(structure)
}
