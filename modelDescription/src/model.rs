//! FMI 2.0 model description as plain Rust types.
//!
//! One struct per element of `fmi2ModelDescription.xsd`, one field per attribute. Optional attributes are
//! `Option`, so "absent" and "present" stay distinct; lists whose absence means something different from
//! emptiness (e.g. `dependencies`) are `Option<Vec<_>>`.
//!
//! Value references are `u32` (`fmi2ValueReference`); indices into `ModelVariables` in `ModelStructure` are
//! 1-based, as in the XML.

use serde::{Deserialize, Serialize};

/// `<fmiModelDescription>`: the root element.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelDescription {
    /// Always "2.0" for this crate.
    pub fmi_version: String,
    pub model_name: String,
    /// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}` or any string; must match fmi2Instantiate's argument.
    pub guid: String,
    pub description: Option<String>,
    pub author: Option<String>,
    pub version: Option<String>,
    pub copyright: Option<String>,
    pub license: Option<String>,
    pub generation_tool: Option<String>,
    pub generation_date_and_time: Option<String>,
    pub variable_naming_convention: Option<NamingConvention>,
    pub number_of_event_indicators: Option<u32>,

    pub model_exchange: Option<ModelExchange>,
    pub co_simulation: Option<CoSimulation>,
    /// Empty when the element is absent (an empty `<UnitDefinitions/>` is illegal and never written);
    /// the same holds for the other lists of this struct.
    pub unit_definitions: Vec<Unit>,
    pub type_definitions: Vec<SimpleType>,
    pub log_categories: Vec<LogCategory>,
    pub default_experiment: Option<DefaultExperiment>,
    /// `<VendorAnnotations>`: each `<Tool name=...>` with its raw inner XML, kept verbatim.
    pub vendor_annotations: Vec<ToolAnnotation>,
    pub model_variables: Vec<ScalarVariable>,
    pub model_structure: ModelStructure,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum NamingConvention {
    Flat,
    Structured,
}

/// Attributes and children common to `<ModelExchange>` and `<CoSimulation>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CommonCapabilities {
    pub model_identifier: String,
    pub needs_execution_tool: Option<bool>,
    pub can_be_instantiated_only_once_per_process: Option<bool>,
    pub can_not_use_memory_management_functions: Option<bool>,
    pub can_get_and_set_fmu_state: Option<bool>,
    pub can_serialize_fmu_state: Option<bool>,
    pub provides_directional_derivative: Option<bool>,
    /// `<SourceFiles><File name=.../></SourceFiles>`; `None` when the element is absent (an empty
    /// `<SourceFiles/>`, which the XSD forbids, also reads as `None`).
    pub source_files: Option<Vec<String>>,
}

/// `<ModelExchange>`: parsed so that third-party FMUs load; this project does not export it.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelExchange {
    pub common: CommonCapabilities,
    pub completed_integrator_step_not_needed: Option<bool>,
}

/// `<CoSimulation>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CoSimulation {
    pub common: CommonCapabilities,
    pub can_handle_variable_communication_step_size: Option<bool>,
    pub can_interpolate_inputs: Option<bool>,
    pub max_output_derivative_order: Option<u32>,
    pub can_run_asynchronuously: Option<bool>,
}

/// `<Unit>` with its optional `<BaseUnit>` and `<DisplayUnit>`s.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unit {
    pub name: String,
    pub base_unit: Option<BaseUnit>,
    pub display_units: Vec<DisplayUnit>,
}

/// SI exponents of a unit plus `factor` and `offset`: value_SI = factor * value + offset.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BaseUnit {
    pub kg: Option<i32>,
    pub m: Option<i32>,
    pub s: Option<i32>,
    pub a: Option<i32>,
    pub k: Option<i32>,
    pub mol: Option<i32>,
    pub cd: Option<i32>,
    pub rad: Option<i32>,
    pub factor: Option<f64>,
    pub offset: Option<f64>,
}

/// `<DisplayUnit name factor offset/>`: value_display = factor * value_unit + offset.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DisplayUnit {
    pub name: String,
    pub factor: Option<f64>,
    pub offset: Option<f64>,
}

/// `<SimpleType>` in `<TypeDefinitions>`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SimpleType {
    pub name: String,
    pub description: Option<String>,
    pub kind: TypeKind,
}

/// The one child of a `<SimpleType>`: the type's attributes (no start values here).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum TypeKind {
    Real(RealAttributes),
    Integer(IntegerAttributes),
    Boolean,
    String,
    Enumeration {
        quantity: Option<String>,
        items: Vec<EnumerationItem>,
    },
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EnumerationItem {
    pub name: String,
    pub value: i32,
    pub description: Option<String>,
}

/// Attributes a `<Real>` may carry in a type definition or a variable.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RealAttributes {
    pub quantity: Option<String>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub relative_quantity: Option<bool>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
    pub unbounded: Option<bool>,
}

/// Attributes an `<Integer>` (or `<Enumeration>` variable) may carry.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct IntegerAttributes {
    pub quantity: Option<String>,
    pub min: Option<i32>,
    pub max: Option<i32>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LogCategory {
    pub name: String,
    pub description: Option<String>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// `<Tool name="...">...</Tool>`; `content` is the inner XML exactly as read (or to be written).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ToolAnnotation {
    pub name: String,
    pub content: String,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    #[default]
    Local,
    Independent,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    #[default]
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The XML spellings of the enumerated attributes, one table per type so reader, writer and every
/// report agree.
macro_rules! xml_names {
    ($t:ty { $($v:ident = $s:literal),* $(,)? }) => {
        impl $t {
            /// The attribute value as the XSD spells it.
            pub fn xml_name(self) -> &'static str {
                match self { $(<$t>::$v => $s),* }
            }

            /// The value for an XSD spelling, if it is one.
            pub fn from_xml_name(text: &str) -> Option<Self> {
                match text { $($s => Some(<$t>::$v),)* _ => None }
            }
        }
    };
}

xml_names!(Causality {
    Parameter = "parameter",
    CalculatedParameter = "calculatedParameter",
    Input = "input",
    Output = "output",
    Local = "local",
    Independent = "independent",
});
xml_names!(Variability {
    Constant = "constant",
    Fixed = "fixed",
    Tunable = "tunable",
    Discrete = "discrete",
    Continuous = "continuous",
});
xml_names!(Initial {
    Exact = "exact",
    Approx = "approx",
    Calculated = "calculated",
});

/// `<ScalarVariable>`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub description: Option<String>,
    /// `None`: attribute absent (the XSD default `local` applies).
    pub causality: Option<Causality>,
    /// `None`: attribute absent (the XSD default `continuous` applies).
    pub variability: Option<Variability>,
    pub initial: Option<Initial>,
    pub can_handle_multiple_set_per_time_instant: Option<bool>,
    pub kind: VariableKind,
    /// `<Annotations>` of the variable: raw `<Tool>` elements.
    pub annotations: Vec<ToolAnnotation>,
}

/// The type element of a `<ScalarVariable>`, with its start value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum VariableKind {
    Real {
        declared_type: Option<String>,
        attributes: RealAttributes,
        start: Option<f64>,
        /// `derivative`: 1-based index of the state this is the derivative of.
        derivative: Option<u32>,
        reinit: Option<bool>,
    },
    Integer {
        declared_type: Option<String>,
        attributes: IntegerAttributes,
        start: Option<i32>,
    },
    Boolean {
        declared_type: Option<String>,
        start: Option<bool>,
    },
    String {
        declared_type: Option<String>,
        start: Option<String>,
    },
    Enumeration {
        declared_type: String,
        attributes: IntegerAttributes,
        start: Option<i32>,
    },
}

/// The five FMI base types, for type checks on connections and value access.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl VariableKind {
    pub fn base_type(&self) -> BaseType {
        match self {
            VariableKind::Real { .. } => BaseType::Real,
            VariableKind::Integer { .. } => BaseType::Integer,
            VariableKind::Boolean { .. } => BaseType::Boolean,
            VariableKind::String { .. } => BaseType::String,
            VariableKind::Enumeration { .. } => BaseType::Enumeration,
        }
    }

    /// Whether a `start` attribute is present.
    pub fn has_start(&self) -> bool {
        match self {
            VariableKind::Real { start, .. } => start.is_some(),
            VariableKind::Integer { start, .. } | VariableKind::Enumeration { start, .. } => {
                start.is_some()
            }
            VariableKind::Boolean { start, .. } => start.is_some(),
            VariableKind::String { start, .. } => start.is_some(),
        }
    }
}

impl ScalarVariable {
    /// Causality with the XSD default applied.
    pub fn causality(&self) -> Causality {
        self.causality.unwrap_or_default()
    }

    /// Variability with the XSD default applied.
    pub fn variability(&self) -> Variability {
        self.variability.unwrap_or_default()
    }

    /// `initial` as the standard resolves it when absent (FMI 2.0, Section 2.2.7, the table of defaults);
    /// `None` where no `initial` is allowed at all (independent, or input).
    pub fn resolved_initial(&self) -> Option<Initial> {
        if let Some(i) = self.initial {
            return Some(i);
        }
        use Causality as C;
        use Variability as V;
        match (self.causality(), self.variability()) {
            (C::Independent, _) | (C::Input, _) => None,
            (C::Parameter, _) => Some(Initial::Exact),
            (C::CalculatedParameter, _) => Some(Initial::Calculated),
            (C::Output, V::Constant) | (C::Local, V::Constant) => Some(Initial::Exact),
            (C::Output, _) => Some(Initial::Calculated),
            (C::Local, _) => Some(Initial::Calculated),
        }
    }
}

/// `<Unknown index dependencies dependenciesKind/>` in `<ModelStructure>`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    /// 1-based index into `ModelVariables`.
    pub index: u32,
    /// `None`: attribute absent (depends on everything). `Some(vec![])`: depends on nothing.
    pub dependencies: Option<Vec<u32>>,
    /// Same length as `dependencies` when both are present.
    pub dependencies_kind: Option<Vec<DependencyKind>>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum DependencyKind {
    Dependent,
    Constant,
    Fixed,
    Tunable,
    Discrete,
}

/// `<ModelStructure>`; an empty list means the element is absent (empty elements are illegal).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelStructure {
    pub outputs: Vec<Unknown>,
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
}

impl ModelDescription {
    /// The variable with this 1-based `ModelStructure` index.
    pub fn variable_by_index(&self, index: u32) -> Option<&ScalarVariable> {
        let i = usize::try_from(index).ok()?.checked_sub(1)?;
        self.model_variables.get(i)
    }

    /// The first variable with this value reference accessed through the fmi2Get/Set functions of `ty`.
    /// Value references are unique per access type; Enumerations share Integer's (fmi2GetInteger).
    pub fn variable_by_vr(&self, ty: BaseType, vr: u32) -> Option<&ScalarVariable> {
        let access = |t: BaseType| match t {
            BaseType::Enumeration => BaseType::Integer,
            other => other,
        };
        self.model_variables
            .iter()
            .find(|v| v.value_reference == vr && access(v.kind.base_type()) == access(ty))
    }

    pub fn variable_by_name(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables.iter().find(|v| v.name == name)
    }

    /// A Real variable's unit: its own `unit`, else its declared type's (FMI 2.0, 2.2.7); `None`
    /// for other types and for Reals without one.
    pub fn real_unit<'a>(&'a self, v: &'a ScalarVariable) -> Option<&'a str> {
        let VariableKind::Real {
            declared_type,
            attributes,
            ..
        } = &v.kind
        else {
            return None;
        };
        if let Some(u) = &attributes.unit {
            return Some(u);
        }
        let declared = declared_type.as_deref()?;
        match &self
            .type_definitions
            .iter()
            .find(|t| t.name == declared)?
            .kind
        {
            TypeKind::Real(a) => a.unit.as_deref(),
            _ => None,
        }
    }
}
