//! Writing a [`ModelDescription`] as modelDescription.xml.
//!
//! Elements in the XSD's order (ModelExchange?, CoSimulation?, UnitDefinitions?, TypeDefinitions?,
//! LogCategories?, DefaultExperiment?, VendorAnnotations?, ModelVariables, ModelStructure), attributes in
//! the XSD's order, two-space indentation, `\n` line ends. Empty containers are omitted, except
//! `<ModelVariables/>` and `<ModelStructure/>` which are mandatory. Doubles are written as `INF`, `-INF`,
//! `NaN` or Rust's shortest round-trip decimal (`0.1`, `1e-7`). The output depends on the value only, so
//! the GUID, a hash of it, is reproducible.

mod variables;
mod xml;

use xml::{Tag, Xml};

use crate::{
    BaseUnit, CoSimulation, CommonCapabilities, DefaultExperiment, DependencyKind, EnumerationItem,
    ModelDescription, ModelExchange, ModelStructure, NamingConvention, SimpleType, ToolAnnotation,
    TypeKind, Unit, Unknown,
};

/// The XML text of `md`, UTF-8, with an XML declaration.
pub fn to_string(md: &ModelDescription) -> String {
    let mut w = Xml::new();
    w.declaration();
    let naming = md.variable_naming_convention.map(|n| match n {
        NamingConvention::Flat => "flat",
        NamingConvention::Structured => "structured",
    });
    let root = Tag::new("fmiModelDescription")
        .str("fmiVersion", &md.fmi_version)
        .str("modelName", &md.model_name)
        .str("guid", &md.guid)
        .opt_str("description", md.description.as_deref())
        .opt_str("author", md.author.as_deref())
        .opt_str("version", md.version.as_deref())
        .opt_str("copyright", md.copyright.as_deref())
        .opt_str("license", md.license.as_deref())
        .opt_str("generationTool", md.generation_tool.as_deref())
        .opt_str(
            "generationDateAndTime",
            md.generation_date_and_time.as_deref(),
        )
        .opt_str("variableNamingConvention", naming)
        .opt_u32("numberOfEventIndicators", md.number_of_event_indicators);
    w.start(root);
    if let Some(me) = &md.model_exchange {
        model_exchange(&mut w, me);
    }
    if let Some(cs) = &md.co_simulation {
        co_simulation(&mut w, cs);
    }
    w.list("UnitDefinitions", &md.unit_definitions, unit);
    w.list("TypeDefinitions", &md.type_definitions, simple_type);
    w.list("LogCategories", &md.log_categories, |w, c| {
        w.empty(
            Tag::new("Category")
                .str("name", &c.name)
                .opt_str("description", c.description.as_deref()),
        );
    });
    if let Some(de) = &md.default_experiment {
        default_experiment(&mut w, de);
    }
    w.list("VendorAnnotations", &md.vendor_annotations, tool);
    w.mandatory_list(
        "ModelVariables",
        &md.model_variables,
        variables::scalar_variable,
    );
    model_structure(&mut w, &md.model_structure);
    w.end("fmiModelDescription");
    w.finish()
}

/// The attributes `<ModelExchange>` and `<CoSimulation>` share that come before the type-specific ones.
fn common_head(tag: Tag, c: &CommonCapabilities) -> Tag {
    tag.str("modelIdentifier", &c.model_identifier)
        .opt_bool("needsExecutionTool", c.needs_execution_tool)
}

/// The attributes they share that come after the type-specific ones.
fn common_tail(tag: Tag, c: &CommonCapabilities) -> Tag {
    tag.opt_bool(
        "canBeInstantiatedOnlyOncePerProcess",
        c.can_be_instantiated_only_once_per_process,
    )
    .opt_bool(
        "canNotUseMemoryManagementFunctions",
        c.can_not_use_memory_management_functions,
    )
    .opt_bool("canGetAndSetFMUstate", c.can_get_and_set_fmu_state)
    .opt_bool("canSerializeFMUstate", c.can_serialize_fmu_state)
    .opt_bool(
        "providesDirectionalDerivative",
        c.provides_directional_derivative,
    )
}

fn source_files(w: &mut Xml, tag: Tag, c: &CommonCapabilities) {
    let files = c.source_files.as_deref().unwrap_or_default();
    if files.is_empty() {
        w.empty(tag);
        return;
    }
    let name = tag.name();
    w.start(tag);
    w.list("SourceFiles", files, |w, f| {
        w.empty(Tag::new("File").str("name", f))
    });
    w.end(name);
}

fn model_exchange(w: &mut Xml, me: &ModelExchange) {
    let tag = common_head(Tag::new("ModelExchange"), &me.common).opt_bool(
        "completedIntegratorStepNotNeeded",
        me.completed_integrator_step_not_needed,
    );
    source_files(w, common_tail(tag, &me.common), &me.common);
}

fn co_simulation(w: &mut Xml, cs: &CoSimulation) {
    let tag = common_head(Tag::new("CoSimulation"), &cs.common)
        .opt_bool(
            "canHandleVariableCommunicationStepSize",
            cs.can_handle_variable_communication_step_size,
        )
        .opt_bool("canInterpolateInputs", cs.can_interpolate_inputs)
        .opt_u32("maxOutputDerivativeOrder", cs.max_output_derivative_order)
        .opt_bool("canRunAsynchronuously", cs.can_run_asynchronuously);
    source_files(w, common_tail(tag, &cs.common), &cs.common);
}

fn unit(w: &mut Xml, u: &Unit) {
    let tag = Tag::new("Unit").str("name", &u.name);
    if u.base_unit.is_none() && u.display_units.is_empty() {
        w.empty(tag);
        return;
    }
    w.start(tag);
    if let Some(b) = &u.base_unit {
        base_unit(w, b);
    }
    for d in &u.display_units {
        let tag = Tag::new("DisplayUnit").str("name", &d.name);
        w.empty(tag.opt_f64("factor", d.factor).opt_f64("offset", d.offset));
    }
    w.end("Unit");
}

fn base_unit(w: &mut Xml, b: &BaseUnit) {
    let tag = Tag::new("BaseUnit")
        .opt_i32("kg", b.kg)
        .opt_i32("m", b.m)
        .opt_i32("s", b.s)
        .opt_i32("A", b.a)
        .opt_i32("K", b.k)
        .opt_i32("mol", b.mol)
        .opt_i32("cd", b.cd)
        .opt_i32("rad", b.rad)
        .opt_f64("factor", b.factor)
        .opt_f64("offset", b.offset);
    w.empty(tag);
}

fn simple_type(w: &mut Xml, t: &SimpleType) {
    let tag = Tag::new("SimpleType")
        .str("name", &t.name)
        .opt_str("description", t.description.as_deref());
    w.start(tag);
    match &t.kind {
        TypeKind::Real(a) => w.empty(variables::real_attributes(Tag::new("Real"), a)),
        TypeKind::Integer(a) => w.empty(variables::integer_attributes(Tag::new("Integer"), a)),
        TypeKind::Boolean => w.empty(Tag::new("Boolean")),
        TypeKind::String => w.empty(Tag::new("String")),
        TypeKind::Enumeration { quantity, items } => {
            let tag = Tag::new("Enumeration").opt_str("quantity", quantity.as_deref());
            w.mandatory_list_tag(tag, items, item);
        }
    }
    w.end("SimpleType");
}

fn item(w: &mut Xml, i: &EnumerationItem) {
    let tag = Tag::new("Item").str("name", &i.name).i32("value", i.value);
    w.empty(tag.opt_str("description", i.description.as_deref()));
}

fn default_experiment(w: &mut Xml, de: &DefaultExperiment) {
    let tag = Tag::new("DefaultExperiment")
        .opt_f64("startTime", de.start_time)
        .opt_f64("stopTime", de.stop_time)
        .opt_f64("tolerance", de.tolerance)
        .opt_f64("stepSize", de.step_size);
    w.empty(tag);
}

/// `<Tool name>` with its inner XML written verbatim.
fn tool(w: &mut Xml, t: &ToolAnnotation) {
    w.raw_element(Tag::new("Tool").str("name", &t.name), &t.content);
}

fn model_structure(w: &mut Xml, s: &ModelStructure) {
    let lists = [
        ("Outputs", &s.outputs),
        ("Derivatives", &s.derivatives),
        ("InitialUnknowns", &s.initial_unknowns),
    ];
    if lists.iter().all(|(_, l)| l.is_empty()) {
        w.empty(Tag::new("ModelStructure"));
        return;
    }
    w.start(Tag::new("ModelStructure"));
    for (name, l) in lists {
        w.list(name, l, unknown);
    }
    w.end("ModelStructure");
}

/// `<Unknown>`; `dependencies=""` (depends on nothing) is written, an absent list is not.
fn unknown(w: &mut Xml, u: &Unknown) {
    let kinds = u.dependencies_kind.as_ref().map(|ks| {
        let names: Vec<&str> = ks.iter().map(|&k| dependency_kind(k)).collect();
        names.join(" ")
    });
    let deps = u.dependencies.as_ref().map(|ds| {
        let items: Vec<String> = ds.iter().map(u32::to_string).collect();
        items.join(" ")
    });
    let tag = Tag::new("Unknown")
        .u32("index", u.index)
        .opt_str("dependencies", deps.as_deref())
        .opt_str("dependenciesKind", kinds.as_deref());
    w.empty(tag);
}

fn dependency_kind(k: DependencyKind) -> &'static str {
    match k {
        DependencyKind::Dependent => "dependent",
        DependencyKind::Constant => "constant",
        DependencyKind::Fixed => "fixed",
        DependencyKind::Tunable => "tunable",
        DependencyKind::Discrete => "discrete",
    }
}
