//! Validation: every problem `fmpy validate` (fmpy 0.3.32) would report for an FMI 2.0 description, plus
//! the rules of FMI Library (FMIL, the parser of libcosim) and of the FMI 2.0 standard text that fmpy
//! leaves out.
//!
//! Each [`Rule`] says in its doc comment where it comes from:
//! - **fmpy**: `fmpy/validation.py`, `fmpy/model_description.py`, or the XSD that fmpy validates against
//!   (`fmpy/schema/fmi2/*.xsd`, checked by lxml/libxml2);
//! - **FMIL**: `fmi-library/src/XML/src/FMI2/*.c` (what libcosim rejects);
//! - **standard**: the FMI 2.0 specification text, where neither tool checks.
//!
//! [`validate()`] never stops at the first problem: a description with several faults yields one
//! [`Problem`] per fault. Checks that need a valid reference (an index, a declared type) skip the
//! dangling ones, which are reported by their own rule, so one fault does not cascade into many.
//! (fmpy itself stops at the first fault it meets while reading, e.g. an undefined declared type.)
//!
//! Checked against the tool: the test suite's valid document and each of its one-fault mutations were
//! written with [`crate::write::to_string`] and run through fmpy 0.3.32's `validate_fmu`. fmpy accepted
//! the valid document and reported a problem for every mutation that breaks one of its own checks; the
//! mutations it accepted are those of FMIL and standard rules, or of the FMIL/standard half of a mixed
//! rule (a dependency index 0, a type's undefined display unit, a derivative pointing to a String).

mod aliases;
mod header;
mod names;
mod structure;
mod types;
mod variables;

use std::fmt;

use crate::ModelDescription;

/// The rules the validator checks; [`Rule::code`] is the stable machine-readable name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Rule {
    /// fmpy (XSD `fixed="2.0"`): `fmiVersion` is exactly `"2.0"`.
    FmiVersion,
    /// standard (2.2.1: the GUID is the fingerprint checked by `fmi2Instantiate`): `guid` is not empty.
    GuidEmpty,
    /// standard (2.2.1): `modelName` is not empty.
    ModelNameEmpty,
    /// standard (2.2.1: at least one of the two is present): `<ModelExchange>` or `<CoSimulation>`.
    NoInterface,
    /// standard (2.2.1: "short class name according to C syntax", the prefix of the C functions and the
    /// name of the shared library): `modelIdentifier` is a C identifier.
    ModelIdentifier,
    /// fmpy (XSD `xs:dateTime`): `generationDateAndTime` is `YYYY-MM-DDThh:mm:ss[.f][Z|±hh:mm]`.
    DateTime,
    /// fmpy (XSD `minOccurs`): `<ModelVariables>`, `<SourceFiles>` and an `<Enumeration>` type are not
    /// empty.
    EmptyElement,
    /// fmpy (XSD: `<Tool>` holds at most one element, no character data): tool annotations.
    ToolContent,
    /// standard (2.2.2-2.2.3): unit names, display-unit names within a unit, and type names are unique.
    DuplicateDefinition,
    /// standard (2.2.3: item names and values unique within an enumeration).
    EnumerationItems,
    /// fmpy (`validation.py`): variable names are unique.
    NameNotUnique,
    /// fmpy (`validation.py`, flat naming): names contain no CR, LF or TAB.
    NameIllegalCharacter,
    /// fmpy (`validation.py`, its Lark grammar for `variableNamingConvention="structured"`).
    NameNotStructured,
    /// FMIL (`fmi2_xml_variable.c`): among variables sharing a value reference of one base type (an alias
    /// set; Enumeration shares Integer's space, they go through `fmi2Get/SetInteger`) at most one has a
    /// `start`.
    AliasStart,
    /// fmpy (`validation.py`): a variable that is not Real has a variability other than `continuous`
    /// (the default when the attribute is absent).
    ContinuousNonReal,
    /// fmpy (`validation.py`, the table of legal causality/variability/initial combinations).
    IllegalCombination,
    /// fmpy (`validation.py`): inputs and variables with initial `exact` or `approx` have a `start`.
    StartMissing,
    /// fmpy (`validation.py`), FMIL: no `start` when initial is `calculated`.
    StartCalculated,
    /// fmpy (`validation.py`): no `start` on the independent variable.
    StartIndependent,
    /// standard (2.2.7: at most one independent variable, and it is Real).
    Independent,
    /// fmpy (`model_description.py`), FMIL: `declaredType` names a `<SimpleType>`.
    DeclaredTypeUndefined,
    /// FMIL ("Declared type %s does not match variable type"), standard (2.2.7: the declared type has
    /// the variable's base type).
    DeclaredTypeMismatch,
    /// fmpy (variables), standard (type definitions): every `unit` is in `<UnitDefinitions>`.
    UnitUndefined,
    /// fmpy (variables), standard (type definitions): a `displayUnit` is one of its unit's
    /// `<DisplayUnit>`s (so it needs a unit).
    DisplayUnitUndefined,
    /// standard (2.2.7: min <= max) for variables (attributes merged with their declared type) and types.
    MinMax,
    /// standard (2.2.7: min <= start <= max).
    StartOutOfRange,
    /// standard: doubles that take part in arithmetic are finite: unit and display-unit `factor` and
    /// `offset`, `nominal`, the DefaultExperiment's values; `min` and `max` may be infinite but not NaN.
    /// (A Real `start` may be `NaN` or `INF`: the XSD's `xs:double` and fmpy accept it.)
    NotFinite,
    /// fmpy (`model_description.py`), standard: a `derivative` attribute is an index 1..=N of a Real.
    DerivativeIndex,
    /// FMIL (`fmi2_xml_variable.c`): the `derivative` attribute only on continuous variables.
    DerivativeNotContinuous,
    /// FMIL (`fmi2_xml_variable.c`): `reinit="true"` only on continuous variables.
    ReinitNotContinuous,
    /// standard (2.2.7: `canHandleMultipleSetPerTimeInstant` and `reinit` are "only for Model
    /// Exchange"): neither is present in a Co-Simulation-only FMU.
    ModelExchangeOnly,
    /// standard (2.2.7: `canHandleMultipleSetPerTimeInstant` is "only for variables with causality =
    /// input").
    MultipleSetNonInput,
    /// FMIL (`fmi2_xml_model_structure.c`), standard: a state (the target of a listed derivative) is
    /// continuous and neither an input nor a parameter.
    StateIllegal,
    /// fmpy (`model_description.py`, index error), FMIL: `<Unknown index>` is in 1..=N.
    UnknownIndex,
    /// fmpy (index error), FMIL (index 0): every `dependencies` entry is in 1..=N.
    DependencyIndex,
    /// fmpy, FMIL: `dependenciesKind` only together with `dependencies`.
    DependenciesKindWithoutDependencies,
    /// fmpy, FMIL: `dependencies` and `dependenciesKind` have the same length.
    DependenciesKindLength,
    /// fmpy (`validation.py`), FMIL: `<Outputs>` lists exactly the variables with causality `output`.
    OutputsMismatch,
    /// standard (XSD annotations: InitialUnknowns "ordered according to their ScalarVariable index",
    /// Outputs in the order of ModelVariables, no duplicates): `<Outputs>` and `<InitialUnknowns>`
    /// ascending, and no list of `<ModelStructure>` names a variable twice.
    UnknownsOrder,
    /// fmpy (`validation.py`): a `<Derivatives>` entry points to a variable with a `derivative` attribute.
    DerivativeAttributeMissing,
    /// fmpy (`validation.py`, its exact set): `<InitialUnknowns>` = outputs with initial approx or
    /// calculated + calculated parameters + listed derivatives and their states with initial approx or
    /// calculated.
    InitialUnknownsMismatch,
    /// standard (XSD annotations): `dependencies` name knowns only: for Outputs and Derivatives inputs,
    /// continuous states and the independent variable; for InitialUnknowns inputs, variables with
    /// initial `exact` and the independent variable.
    DependencyNotKnown,
    /// standard (XSD annotation: "ordered according to magnitude"): `dependencies` ascending, no repeats.
    DependenciesOrder,
    /// FMIL (`fmi2_xml_model_structure.c`): in `<InitialUnknowns>`, `dependenciesKind` is only
    /// `dependent` or `constant`.
    InitialUnknownKind,
    /// standard (XSD annotation: the factor kinds are "only for Real variables"): an unknown that is not
    /// Real has only `dependent` in `dependenciesKind`.
    DependencyKindNonReal,
    /// standard: DefaultExperiment `stopTime >= startTime` (with the defaults 0 and none).
    StopBeforeStart,
    /// standard: DefaultExperiment `stepSize > 0`.
    StepSize,
    /// standard: DefaultExperiment `tolerance > 0`.
    Tolerance,
}

impl Rule {
    /// Every rule, in declaration order.
    pub const ALL: [Rule; 48] = [
        Rule::FmiVersion,
        Rule::GuidEmpty,
        Rule::ModelNameEmpty,
        Rule::NoInterface,
        Rule::ModelIdentifier,
        Rule::DateTime,
        Rule::EmptyElement,
        Rule::ToolContent,
        Rule::DuplicateDefinition,
        Rule::EnumerationItems,
        Rule::NameNotUnique,
        Rule::NameIllegalCharacter,
        Rule::NameNotStructured,
        Rule::AliasStart,
        Rule::ContinuousNonReal,
        Rule::IllegalCombination,
        Rule::StartMissing,
        Rule::StartCalculated,
        Rule::StartIndependent,
        Rule::Independent,
        Rule::DeclaredTypeUndefined,
        Rule::DeclaredTypeMismatch,
        Rule::UnitUndefined,
        Rule::DisplayUnitUndefined,
        Rule::MinMax,
        Rule::StartOutOfRange,
        Rule::NotFinite,
        Rule::DerivativeIndex,
        Rule::DerivativeNotContinuous,
        Rule::ReinitNotContinuous,
        Rule::ModelExchangeOnly,
        Rule::MultipleSetNonInput,
        Rule::StateIllegal,
        Rule::UnknownIndex,
        Rule::DependencyIndex,
        Rule::DependenciesKindWithoutDependencies,
        Rule::DependenciesKindLength,
        Rule::OutputsMismatch,
        Rule::UnknownsOrder,
        Rule::DerivativeAttributeMissing,
        Rule::InitialUnknownsMismatch,
        Rule::DependencyNotKnown,
        Rule::DependenciesOrder,
        Rule::InitialUnknownKind,
        Rule::DependencyKindNonReal,
        Rule::StopBeforeStart,
        Rule::StepSize,
        Rule::Tolerance,
    ];

    /// The stable machine-readable name of the rule (snake case, never renamed).
    pub fn code(self) -> &'static str {
        use Rule as R;
        match self {
            R::FmiVersion => "fmi_version",
            R::GuidEmpty => "guid_empty",
            R::ModelNameEmpty => "model_name_empty",
            R::NoInterface => "no_interface",
            R::ModelIdentifier => "model_identifier",
            R::DateTime => "date_time",
            R::EmptyElement => "empty_element",
            R::ToolContent => "tool_content",
            R::DuplicateDefinition => "duplicate_definition",
            R::EnumerationItems => "enumeration_items",
            R::NameNotUnique => "name_not_unique",
            R::NameIllegalCharacter => "name_illegal_character",
            R::NameNotStructured => "name_not_structured",
            R::AliasStart => "alias_start",
            R::ContinuousNonReal => "continuous_non_real",
            R::IllegalCombination => "illegal_combination",
            R::StartMissing => "start_missing",
            R::StartCalculated => "start_calculated",
            R::StartIndependent => "start_independent",
            R::Independent => "independent",
            R::DeclaredTypeUndefined => "declared_type_undefined",
            R::DeclaredTypeMismatch => "declared_type_mismatch",
            R::UnitUndefined => "unit_undefined",
            R::DisplayUnitUndefined => "display_unit_undefined",
            R::MinMax => "min_max",
            R::StartOutOfRange => "start_out_of_range",
            R::NotFinite => "not_finite",
            R::DerivativeIndex => "derivative_index",
            R::DerivativeNotContinuous => "derivative_not_continuous",
            R::ReinitNotContinuous => "reinit_not_continuous",
            R::ModelExchangeOnly => "model_exchange_only",
            R::MultipleSetNonInput => "multiple_set_non_input",
            R::StateIllegal => "state_illegal",
            R::UnknownIndex => "unknown_index",
            R::DependencyIndex => "dependency_index",
            R::DependenciesKindWithoutDependencies => "dependencies_kind_without_dependencies",
            R::DependenciesKindLength => "dependencies_kind_length",
            R::OutputsMismatch => "outputs_mismatch",
            R::UnknownsOrder => "unknowns_order",
            R::DerivativeAttributeMissing => "derivative_attribute_missing",
            R::InitialUnknownsMismatch => "initial_unknowns_mismatch",
            R::DependencyNotKnown => "dependency_not_known",
            R::DependenciesOrder => "dependencies_order",
            R::InitialUnknownKind => "initial_unknown_kind",
            R::DependencyKindNonReal => "dependency_kind_non_real",
            R::StopBeforeStart => "stop_before_start",
            R::StepSize => "step_size",
            R::Tolerance => "tolerance",
        }
    }
}

/// Who rejects a description that breaks a rule.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Origin {
    /// `fmpy validate` 0.3.32 (its Python checks or the XSD it validates against).
    Fmpy,
    /// FMI Library, the parser libcosim uses.
    Fmil,
    /// The FMI 2.0 standard text, where the tools above do not check.
    Standard,
}

impl Rule {
    /// Where the rule comes from (see each variant's documentation). An importer that only wants to
    /// refuse what fmpy or libcosim would refuse can filter on this.
    pub fn origins(self) -> &'static [Origin] {
        use Origin::{Fmil as L, Fmpy as P, Standard as S};
        use Rule as R;
        match self {
            R::FmiVersion | R::DateTime | R::EmptyElement | R::ToolContent => &[P],
            R::NameNotUnique | R::NameIllegalCharacter | R::NameNotStructured => &[P],
            R::ContinuousNonReal | R::StartIndependent | R::DerivativeAttributeMissing => &[P],
            R::InitialUnknownsMismatch => &[P],
            R::IllegalCombination | R::StartMissing | R::StartCalculated => &[P, L],
            R::DeclaredTypeUndefined | R::UnknownIndex | R::DependencyIndex => &[P, L],
            R::DependenciesKindWithoutDependencies | R::DependenciesKindLength => &[P, L],
            R::OutputsMismatch => &[P, L],
            R::UnitUndefined | R::DisplayUnitUndefined | R::DerivativeIndex => &[P, S],
            R::AliasStart | R::DerivativeNotContinuous | R::ReinitNotContinuous => &[L],
            R::InitialUnknownKind => &[L],
            R::DeclaredTypeMismatch | R::StateIllegal => &[L, S],
            R::GuidEmpty | R::ModelNameEmpty | R::NoInterface | R::ModelIdentifier => &[S],
            R::DuplicateDefinition | R::EnumerationItems | R::Independent | R::MinMax => &[S],
            R::StartOutOfRange | R::NotFinite | R::UnknownsOrder | R::DependencyNotKnown => &[S],
            R::DependenciesOrder | R::DependencyKindNonReal => &[S],
            R::StopBeforeStart | R::StepSize | R::Tolerance => &[S],
            R::ModelExchangeOnly | R::MultipleSetNonInput => &[S],
        }
    }
}

impl fmt::Display for Rule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.code())
    }
}

/// One violation of one [`Rule`].
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    pub rule: Rule,
    /// What the problem concerns: a variable name, or an element path such as
    /// `ModelStructure/Outputs/Unknown[2]` or `UnitDefinitions/Unit[m]`; `None` for the root element.
    pub subject: Option<String>,
    /// A sentence for humans.
    pub message: String,
}

impl Problem {
    pub(crate) fn new(rule: Rule, subject: Option<&str>, message: impl Into<String>) -> Problem {
        Problem {
            rule,
            subject: subject.map(str::to_owned),
            message: message.into(),
        }
    }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.subject {
            Some(s) => write!(f, "[{}] {}: {}", self.rule, s, self.message),
            None => write!(f, "[{}] {}", self.rule, self.message),
        }
    }
}

/// All problems of `md`, in document order of the checks (header, definitions, variables, structure).
/// An empty vector means fmpy, FMIL and the standard's checked rules accept the description.
pub fn validate(md: &ModelDescription) -> Vec<Problem> {
    let mut out = Vec::new();
    header::check(md, &mut out);
    types::check(md, &mut out);
    names::check(md, &mut out);
    aliases::check(md, &mut out);
    variables::check(md, &mut out);
    structure::check(md, &mut out);
    out
}
