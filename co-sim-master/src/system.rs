//! A system to simulate, independent of where it was described (an SSP file or a single FMU on the
//! command line): components, connections between their variables, start values, the experiment.

use std::path::PathBuf;

/// Where something was written, for error messages ("file:line").
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Origin {
    pub file: PathBuf,
    pub line: usize,
}

impl Origin {
    /// A value given on the command line (or by a program through the library), not written in a
    /// file: such values override what the system description gives (see [`crate::wiring`]).
    pub fn is_command_line(&self) -> bool {
        self.file.as_os_str().is_empty()
    }
}

impl std::fmt::Display for Origin {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.file.as_os_str().is_empty() {
            f.write_str("command line")
        } else {
            write!(f, "{}:{}", self.file.display(), self.line)
        }
    }
}

/// One FMU instance of the system (`ssd:Component`).
#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    pub name: String,
    pub source: PathBuf,
    /// The component steps every `step_multiple` base steps (libcosim `stepSizeHint`, 1 = every step).
    pub step_multiple: u64,
    /// SSP connectors declared for the component (checked against the FMU's variables).
    pub connectors: Vec<Connector>,
    pub origin: Origin,
}

/// `ssd:Connector`: a declared port of a component or of the root system.
#[derive(Clone, Debug, PartialEq)]
pub struct Connector {
    pub name: String,
    /// `input`, `output`, `parameter`, `calculatedParameter`, `inout` as written.
    pub kind: String,
    /// `Real`, `Integer`, `Boolean`, `String`, `Enumeration` (the ssc: type element), if given.
    pub type_name: Option<String>,
    pub unit: Option<String>,
    pub origin: Origin,
}

/// `ssd:Connection` from an output to an input, after flattening (SSP 1.0 Section 5.3.5): both ends are
/// component connectors, except that an empty `start_element` names an input connector of the root
/// system (driven by `--set`/`--input`) and an empty `end_element` an output connector of the root
/// system (a result column named after it).
#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
    /// The transformation of the connection, composed along the chain of system connectors it was
    /// resolved through.
    pub transformation: Option<Transformation>,
    /// `suppressUnitConversion="true"`: values pass as they are, whatever the units.
    pub suppress_unit_conversion: bool,
    pub origin: Origin,
}

/// `ssc:GTransformationChoice` on a connection (SSP 1.0 Section 5.3.5, SystemStructureCommon.xsd).
#[derive(Clone, Debug, PartialEq)]
pub enum Transformation {
    /// `ssc:LinearTransformation`: end = factor * start + offset (Reals, after unit conversion).
    Linear { factor: f64, offset: f64 },
    /// `ssc:BooleanMappingTransformation`: (source, target) map entries.
    Boolean(Vec<(bool, bool)>),
    /// `ssc:IntegerMappingTransformation` (Integers and Enumerations by value): (source, target).
    Integer(Vec<(i64, i64)>),
    /// `ssc:EnumerationMappingTransformation`: (source, target) enumeration item names.
    Enumeration(Vec<(String, String)>),
}

impl Transformation {
    /// The transformation of `self` followed by `then` (`self` is nearer the source): linear ones
    /// compose as f2 (f1 x + o1) + o2; a mapping composes with nothing.
    pub fn then(self, then: Transformation) -> Result<Transformation, &'static str> {
        match (self, then) {
            (
                Transformation::Linear {
                    factor: f1,
                    offset: o1,
                },
                Transformation::Linear {
                    factor: f2,
                    offset: o2,
                },
            ) => Ok(Transformation::Linear {
                factor: f2 * f1,
                offset: f2 * o1 + o2,
            }),
            _ => Err("a mapping transformation cannot be composed with another transformation on the same chain of connections"),
        }
    }
}

/// A value given for a variable before initialization (ParameterBinding, `--set`), as text; it is parsed
/// by the variable's type once the FMU is loaded.
#[derive(Clone, Debug, PartialEq)]
pub struct StartValue {
    pub element: String,
    pub variable: String,
    pub value: String,
    pub origin: Origin,
}

/// `ssd:Connector kind="parameter"` of a system, root or nested (SSP 1.0 Connectors): a value the
/// system is given once, by a ParameterBinding of its own ("world") or of an enclosing system
/// ("Sub.world"), or by `--set`, and hands on through its connections to component parameters and to
/// nested systems' parameter connectors ([`ParameterLink`]).
#[derive(Clone, Debug, PartialEq)]
pub struct SystemParameter {
    /// Full path of the system ("" = the root).
    pub system: String,
    pub connector: Connector,
}

impl SystemParameter {
    /// The connector's name relative to the root: "world" on the root, "Sub.world" on system Sub.
    pub fn qualified(&self) -> String {
        if self.system.is_empty() {
            self.connector.name.clone()
        } else {
            format!("{}.{}", self.system, self.connector.name)
        }
    }
}

/// A value a ParameterBinding gives a system parameter connector, as text.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterValue {
    /// The connector, by [`SystemParameter::qualified`] name.
    pub parameter: String,
    pub value: String,
    /// How deeply nested the binding system is (0 = the root): the outermost binding wins.
    pub depth: usize,
    pub origin: Origin,
}

/// An `ssd:Connection` from a system parameter connector to a component variable or to a nested
/// system's parameter connector (kept apart from the signal connections: it carries a start value,
/// not a signal, and passes it as it is: no transformation).
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterLink {
    /// The source connector, by [`SystemParameter::qualified`] name.
    pub from: String,
    /// Full path of the component or system at the other end, and its connector.
    pub to_element: String,
    pub to_connector: String,
    pub origin: Origin,
}

/// `ssd:DefaultExperiment` plus the step from vendor annotations.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Experiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub step_size: Option<f64>,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct System {
    pub name: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub start_values: Vec<StartValue>,
    pub experiment: Experiment,
    /// Result columns and `--input`/`--set` names without the element prefix (`cosim run-single`).
    pub bare_names: bool,
    /// `ssd:Units`: used for unit conversion where an FMU does not define a unit itself.
    pub units: Vec<model_description::Unit>,
    /// Connectors of the root system (inputs and outputs of the whole system).
    pub connectors: Vec<Connector>,
    /// Parameter connectors of every system, root and nested.
    pub parameters: Vec<SystemParameter>,
    /// What the ParameterBindings give them.
    pub parameter_values: Vec<ParameterValue>,
    /// The connections that start at them.
    pub parameter_links: Vec<ParameterLink>,
}

impl System {
    /// A system of one FMU, named after its file, without connections (`cosim run-single`).
    pub fn single(fmu: PathBuf, name: &str) -> System {
        System {
            name: name.to_owned(),
            components: vec![Component {
                name: name.to_owned(),
                source: fmu,
                step_multiple: 1,
                connectors: Vec::new(),
                origin: Origin::default(),
            }],
            bare_names: true,
            ..System::default()
        }
    }

    pub fn component_index(&self, name: &str) -> Option<usize> {
        self.components.iter().position(|c| c.name == name)
    }

    /// Splits "path.of.Component.variable" into the component (the longest component name that is a
    /// prefix followed by '.') and the variable name; nested components have dotted names.
    pub fn split_qualified<'a>(&self, name: &'a str) -> Option<(usize, &'a str)> {
        self.components
            .iter()
            .enumerate()
            .filter_map(|(i, c)| {
                let rest = name.strip_prefix(c.name.as_str())?.strip_prefix('.')?;
                Some((c.name.len(), i, rest))
            })
            .max_by_key(|(len, _, _)| *len)
            .map(|(_, i, rest)| (i, rest))
    }

    /// The system parameter connector with this [`SystemParameter::qualified`] name.
    pub fn parameter(&self, qualified: &str) -> Option<usize> {
        self.parameters
            .iter()
            .position(|p| p.qualified() == qualified)
    }

    /// The root system's connector named `name`.
    pub fn connector(&self, name: &str) -> Option<&Connector> {
        self.connectors.iter().find(|c| c.name == name)
    }
}
