//! Reading modelDescription.xml into a [`ModelDescription`].
//!
//! Two passes: [`dom`] turns the text into an element tree that knows the line of every element and
//! attribute; the functions here and in [`variables`] and [`structure`] convert that tree into the types
//! of [`crate::model`]. Every error names its line and the element (`line 12: <ScalarVariable name="x">:
//! attribute valueReference: invalid unsigned integer "abc"`).
//!
//! Unknown elements and attributes (vendor extensions, `xmlns:*`) are skipped. Absent and present-but-empty
//! attributes stay distinct (`dependencies` absent -> `None`, `dependencies=""` -> `Some(vec![])`).
//! Empty container elements, which the XSD forbids but some exporters write (`<InitialUnknowns/>`,
//! `<SourceFiles/>`), read as absent, so that reading what [`crate::write`] wrote gives the same value.

mod dom;
mod structure;
mod values;
mod variables;

use dom::Element;

use crate::{
    BaseUnit, CoSimulation, CommonCapabilities, DefaultExperiment, DisplayUnit, EnumerationItem,
    IntegerAttributes, LogCategory, ModelDescription, ModelExchange, RealAttributes, SimpleType,
    ToolAnnotation, TypeKind, Unit,
};

/// A reading error and the 1-based line it was found on.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("line {line}: {message}")]
pub struct ReadError {
    pub line: usize,
    pub message: String,
}

/// Parses an FMI 2.0 modelDescription.xml (UTF-8, with or without BOM and XML declaration).
pub fn from_str(xml: &str) -> Result<ModelDescription, ReadError> {
    let xml = xml.strip_prefix('\u{feff}').unwrap_or(xml);
    let root = dom::parse(xml)?;
    if root.name != "fmiModelDescription" {
        return Err(ReadError {
            line: root.line,
            message: format!(
                "root element is <{}>, expected <fmiModelDescription>",
                root.name
            ),
        });
    }
    model_description(&root)
}

fn model_description(root: &Element<'_>) -> Result<ModelDescription, ReadError> {
    let fmi_version = root.req_string("fmiVersion")?;
    if !fmi_version.starts_with("2.") {
        let a = root.attr("fmiVersion");
        let msg = format!("unsupported fmiVersion \"{fmi_version}\" (this reader is for FMI 2.0)");
        return Err(a.map_or_else(|| root.error(&msg), |a| root.attr_error(a, &msg)));
    }
    let model_variables = required_child(root, "ModelVariables")?;
    let model_structure = required_child(root, "ModelStructure")?;
    Ok(ModelDescription {
        fmi_version,
        model_name: root.req_string("modelName")?,
        guid: root.req_string("guid")?,
        description: root.opt_string("description"),
        author: root.opt_string("author"),
        version: root.opt_string("version"),
        copyright: root.opt_string("copyright"),
        license: root.opt_string("license"),
        generation_tool: root.opt_string("generationTool"),
        generation_date_and_time: root.opt_string("generationDateAndTime"),
        variable_naming_convention: root
            .opt("variableNamingConvention", values::naming_convention)?,
        number_of_event_indicators: root.opt("numberOfEventIndicators", values::unsigned)?,
        model_exchange: root
            .child("ModelExchange")?
            .map(model_exchange)
            .transpose()?,
        co_simulation: root.child("CoSimulation")?.map(co_simulation).transpose()?,
        unit_definitions: list(root, "UnitDefinitions", "Unit", unit)?,
        type_definitions: list(root, "TypeDefinitions", "SimpleType", simple_type)?,
        log_categories: list(root, "LogCategories", "Category", log_category)?,
        default_experiment: root
            .child("DefaultExperiment")?
            .map(default_experiment)
            .transpose()?,
        vendor_annotations: list(root, "VendorAnnotations", "Tool", tool)?,
        model_variables: model_variables
            .children_named("ScalarVariable")
            .map(variables::scalar_variable)
            .collect::<Result<_, _>>()?,
        model_structure: structure::model_structure(model_structure)?,
    })
}

fn required_child<'e, 'a>(
    parent: &'e Element<'a>,
    name: &str,
) -> Result<&'e Element<'a>, ReadError> {
    parent
        .child(name)?
        .ok_or_else(|| parent.error(format!("missing element <{name}>")))
}

/// The `item` children of the optional container `container` of `parent`, converted; empty if absent.
fn list<T>(
    parent: &Element<'_>,
    container: &str,
    item: &str,
    convert: impl Fn(&Element<'_>) -> Result<T, ReadError>,
) -> Result<Vec<T>, ReadError> {
    match parent.child(container)? {
        Some(c) => c.children_named(item).map(convert).collect(),
        None => Ok(Vec::new()),
    }
}

fn capabilities(el: &Element<'_>) -> Result<CommonCapabilities, ReadError> {
    let files = list(el, "SourceFiles", "File", |f| f.req_string("name"))?;
    Ok(CommonCapabilities {
        model_identifier: el.req_string("modelIdentifier")?,
        needs_execution_tool: el.opt("needsExecutionTool", values::boolean)?,
        can_be_instantiated_only_once_per_process: el
            .opt("canBeInstantiatedOnlyOncePerProcess", values::boolean)?,
        can_not_use_memory_management_functions: el
            .opt("canNotUseMemoryManagementFunctions", values::boolean)?,
        can_get_and_set_fmu_state: el.opt("canGetAndSetFMUstate", values::boolean)?,
        can_serialize_fmu_state: el.opt("canSerializeFMUstate", values::boolean)?,
        provides_directional_derivative: el
            .opt("providesDirectionalDerivative", values::boolean)?,
        source_files: if files.is_empty() { None } else { Some(files) },
    })
}

fn model_exchange(el: &Element<'_>) -> Result<ModelExchange, ReadError> {
    Ok(ModelExchange {
        common: capabilities(el)?,
        completed_integrator_step_not_needed: el
            .opt("completedIntegratorStepNotNeeded", values::boolean)?,
    })
}

fn co_simulation(el: &Element<'_>) -> Result<CoSimulation, ReadError> {
    Ok(CoSimulation {
        common: capabilities(el)?,
        can_handle_variable_communication_step_size: el
            .opt("canHandleVariableCommunicationStepSize", values::boolean)?,
        can_interpolate_inputs: el.opt("canInterpolateInputs", values::boolean)?,
        max_output_derivative_order: el.opt("maxOutputDerivativeOrder", values::unsigned)?,
        can_run_asynchronuously: el.opt("canRunAsynchronuously", values::boolean)?,
    })
}

fn unit(el: &Element<'_>) -> Result<Unit, ReadError> {
    Ok(Unit {
        name: el.req_string("name")?,
        base_unit: el.child("BaseUnit")?.map(base_unit).transpose()?,
        display_units: el
            .children_named("DisplayUnit")
            .map(display_unit)
            .collect::<Result<_, _>>()?,
    })
}

/// `<BaseUnit>`: exponents of kg, m, s, A, K, mol, cd, rad; value_SI = factor * value + offset.
fn base_unit(el: &Element<'_>) -> Result<BaseUnit, ReadError> {
    let exponent = |name| el.opt(name, values::integer);
    Ok(BaseUnit {
        kg: exponent("kg")?,
        m: exponent("m")?,
        s: exponent("s")?,
        a: exponent("A")?,
        k: exponent("K")?,
        mol: exponent("mol")?,
        cd: exponent("cd")?,
        rad: exponent("rad")?,
        factor: el.opt("factor", values::double)?,
        offset: el.opt("offset", values::double)?,
    })
}

fn display_unit(el: &Element<'_>) -> Result<DisplayUnit, ReadError> {
    Ok(DisplayUnit {
        name: el.req_string("name")?,
        factor: el.opt("factor", values::double)?,
        offset: el.opt("offset", values::double)?,
    })
}

/// `<SimpleType>` with exactly one of `<Real>`, `<Integer>`, `<Boolean>`, `<String>`, `<Enumeration>`.
fn simple_type(el: &Element<'_>) -> Result<SimpleType, ReadError> {
    let mut kinds = el.children.iter().filter_map(|c| type_kind(c).transpose());
    let kind = kinds
        .next()
        .ok_or_else(|| el.error("missing type element (<Real>, <Integer>, ...)"))??;
    if kinds.next().is_some() {
        return Err(el.error("more than one type element"));
    }
    Ok(SimpleType {
        name: el.req_string("name")?,
        description: el.opt_string("description"),
        kind,
    })
}

/// The type a child of `<SimpleType>` declares; `None` for elements that are no type.
fn type_kind(el: &Element<'_>) -> Result<Option<TypeKind>, ReadError> {
    Ok(Some(match el.name.as_str() {
        "Real" => TypeKind::Real(real_attributes(el)?),
        "Integer" => TypeKind::Integer(integer_attributes(el)?),
        "Boolean" => TypeKind::Boolean,
        "String" => TypeKind::String,
        "Enumeration" => TypeKind::Enumeration {
            quantity: el.opt_string("quantity"),
            items: el
                .children_named("Item")
                .map(item)
                .collect::<Result<_, _>>()?,
        },
        _ => return Ok(None),
    }))
}

fn item(el: &Element<'_>) -> Result<EnumerationItem, ReadError> {
    Ok(EnumerationItem {
        name: el.req_string("name")?,
        value: el.req("value", values::integer)?,
        description: el.opt_string("description"),
    })
}

/// `fmi2RealAttributes`, shared by `<Real>` in type definitions and in variables.
fn real_attributes(el: &Element<'_>) -> Result<RealAttributes, ReadError> {
    Ok(RealAttributes {
        quantity: el.opt_string("quantity"),
        unit: el.opt_string("unit"),
        display_unit: el.opt_string("displayUnit"),
        relative_quantity: el.opt("relativeQuantity", values::boolean)?,
        min: el.opt("min", values::double)?,
        max: el.opt("max", values::double)?,
        nominal: el.opt("nominal", values::double)?,
        unbounded: el.opt("unbounded", values::boolean)?,
    })
}

/// `fmi2IntegerAttributes`, shared by `<Integer>` and `<Enumeration>`.
fn integer_attributes(el: &Element<'_>) -> Result<IntegerAttributes, ReadError> {
    Ok(IntegerAttributes {
        quantity: el.opt_string("quantity"),
        min: el.opt("min", values::integer)?,
        max: el.opt("max", values::integer)?,
    })
}

fn log_category(el: &Element<'_>) -> Result<LogCategory, ReadError> {
    Ok(LogCategory {
        name: el.req_string("name")?,
        description: el.opt_string("description"),
    })
}

/// `<DefaultExperiment>`: times in seconds.
fn default_experiment(el: &Element<'_>) -> Result<DefaultExperiment, ReadError> {
    Ok(DefaultExperiment {
        start_time: el.opt("startTime", values::double)?,
        stop_time: el.opt("stopTime", values::double)?,
        tolerance: el.opt("tolerance", values::double)?,
        step_size: el.opt("stepSize", values::double)?,
    })
}

/// `<Tool name>`: its inner XML is kept byte for byte.
fn tool(el: &Element<'_>) -> Result<ToolAnnotation, ReadError> {
    Ok(ToolAnnotation {
        name: el.req_string("name")?,
        content: el.inner.to_owned(),
    })
}
