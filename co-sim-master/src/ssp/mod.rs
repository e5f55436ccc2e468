//! SSP 1.0 system structure: `.ssd` files and zipped `.ssp` packages, read into a [`System`].
//!
//! Read: System/Elements/Component (source relative to the .ssd), nested ssd:System elements to any
//! depth (flattened at read time, see [`flatten`]: components named by their dotted path), Connectors
//! (kind, type, unit) of components and systems, Connections with their transformation (the
//! `transform` module), system parameter connectors (`kind="parameter"` on a system: their
//! connections are kept apart as [`crate::system::ParameterLink`]s, the `parameters` module),
//! ParameterBindings (inline ssv:ParameterSet or a .ssv file; on a component its variables, on a
//! system names relative to it: "world" its own parameter connector, "element.variable", "Sub.world";
//! the `bindings` module), DefaultExperiment, and the step-size annotations of libcosim
//! (`com.opensimulationplatform`: osp:FixedStepAlgorithm baseStepSize on the DefaultExperiment,
//! osp:StepSizeHint on a component) and OMSimulator (`org.openmodelica`: oms:FixedStepMaster stepSize
//! on the system), both in the `experiment` module.
//!
//! What the values mean once the FMUs are loaded (who wins when several are given, the checks) is the
//! wiring's question: see [`crate::wiring`].

mod bindings;
pub mod dom;
mod experiment;
pub mod flatten;
mod parameters;
mod ssv;
pub use ssv::parse as parse_ssv;
mod transform;

use crate::archive::{self, Limits, Unpacked};
use crate::system::{
    Component, Connector, Origin, ParameterValue, StartValue, System, SystemParameter,
};
use bindings::Scope;
use dom::Element;
use flatten::{End, Raw, Systems};
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum SspError {
    #[error(transparent)]
    Xml(#[from] dom::XmlError),
    #[error(transparent)]
    Archive(#[from] archive::ArchiveError),
    #[error("{0}: {1}")]
    Io(String, String),
    #[error("{} problem(s) in the SSP description:\n  {}", .0.len(), .0.iter().map(|(o, m)| format!("{o}: {m}")).collect::<Vec<_>>().join("\n  "))]
    Invalid(Vec<(Origin, String)>),
}

/// Reads a `.ssd`, or a `.ssp` (zip with SystemStructure.ssd at its root, unpacked safely; keep the
/// returned directory alive while the system runs).
pub fn read_system(path: &Path) -> Result<(System, Option<Unpacked>), SspError> {
    let is_zip = std::fs::File::open(path)
        .and_then(|mut f| {
            let mut magic = [0u8; 4];
            std::io::Read::read_exact(&mut f, &mut magic).map(|_| magic == *b"PK\x03\x04")
        })
        .unwrap_or(false);
    if is_zip {
        let unpacked = archive::unpack(path, &Limits::default())?;
        let ssd = unpacked.path().join("SystemStructure.ssd");
        let system = read_ssd(&ssd)?;
        Ok((system, Some(unpacked)))
    } else {
        Ok((read_ssd(path)?, None))
    }
}

/// Reads one `.ssd` file.
pub fn read_ssd(path: &Path) -> Result<System, SspError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| SspError::Io(path.display().to_string(), e.to_string()))?;
    parse_ssd(&text, path)
}

/// Reads the text of a `.ssd` file found at `path` (files it names are relative to its directory).
pub fn parse_ssd(text: &str, path: &Path) -> Result<System, SspError> {
    let file = path.display().to_string();
    let root = dom::parse(text, &file)?;
    let base = path.parent().unwrap_or(Path::new(".")).to_path_buf();
    Reader {
        file: path.to_path_buf(),
        base,
        problems: Vec::new(),
        raw: Vec::new(),
        systems: Systems::new(),
        parameters: Vec::new(),
        parameter_values: Vec::new(),
        hints: Vec::new(),
    }
    .system(&root)
}

struct Reader {
    file: PathBuf,
    base: PathBuf,
    problems: Vec<(Origin, String)>,
    /// Connections of every system, ends as full paths (see [`flatten`]).
    raw: Vec<Raw>,
    /// Every system's full path ("" = root) and declared connector names.
    systems: Systems,
    /// Parameter connectors of every system read so far (a system's bindings may name those of the
    /// systems inside it, read before them).
    parameters: Vec<SystemParameter>,
    /// What system bindings give them.
    parameter_values: Vec<ParameterValue>,
    /// osp:StepSizeHint per component: (full name, hint [s], where it was written).
    hints: Vec<(String, f64, Origin)>,
}

/// The full path of element `name` in the system at `path` ("" = root: names stay plain).
fn join(path: &str, name: &str) -> String {
    if path.is_empty() {
        name.to_owned()
    } else {
        format!("{path}.{name}")
    }
}

/// A component `source` (a URI reference, SSP 1.0 Section 5.3.1) as a path: `file:` scheme removed and
/// percent-escapes decoded; relative paths stay relative to the .ssd.
fn source_path(source: &str) -> PathBuf {
    let s = source
        .strip_prefix("file://localhost")
        .or_else(|| source.strip_prefix("file:"))
        .unwrap_or(source);
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while let Some(&b) = bytes.get(i) {
        let hex = bytes
            .get(i + 1..i + 3)
            .and_then(|h| std::str::from_utf8(h).ok())
            .and_then(|h| u8::from_str_radix(h, 16).ok());
        match (b, hex) {
            (b'%', Some(decoded)) => {
                out.push(decoded);
                i += 3;
            }
            _ => {
                out.push(b);
                i += 1;
            }
        }
    }
    use std::os::unix::ffi::OsStringExt;
    PathBuf::from(std::ffi::OsString::from_vec(out))
}

fn number(s: Option<&str>) -> Option<Result<f64, String>> {
    s.map(|v| {
        v.trim()
            .parse::<f64>()
            .map_err(|_| format!("{v:?} is not a number"))
    })
}

impl Reader {
    fn origin(&self, e: &Element) -> Origin {
        Origin {
            file: self.file.clone(),
            line: e.line,
        }
    }

    fn problem(&mut self, e: &Element, message: String) {
        let o = self.origin(e);
        self.problems.push((o, message));
    }

    /// An optional numeric attribute; a malformed one is a problem.
    fn num(&mut self, e: &Element, attr: &str) -> Option<f64> {
        match number(e.attr(attr)) {
            Some(Ok(x)) => Some(x),
            Some(Err(m)) => {
                self.problem(e, format!("{attr}: {m}"));
                None
            }
            None => None,
        }
    }

    fn system(mut self, root: &Element) -> Result<System, SspError> {
        if root.name != "SystemStructureDescription" {
            self.problem(
                root,
                format!(
                    "root element is <{}>, expected <ssd:SystemStructureDescription>",
                    root.name
                ),
            );
            return Err(SspError::Invalid(self.problems));
        }
        let Some(sys) = root.child("System") else {
            self.problem(root, "no <ssd:System>".into());
            return Err(SspError::Invalid(self.problems));
        };
        let mut system = System {
            name: sys.attr("name").unwrap_or("system").to_owned(),
            ..System::default()
        };
        system.connectors = self.elements_of(sys, "", 0, &mut system);
        let raw = std::mem::take(&mut self.raw);
        let (links, signals) =
            parameters::links(raw, &self.parameters, &self.systems, &mut self.problems);
        system.connections = flatten::flatten(&signals, &self.systems, &mut self.problems);
        system.parameter_links = links;
        system.parameters = std::mem::take(&mut self.parameters);
        system.parameter_values = std::mem::take(&mut self.parameter_values);
        system.experiment = self.experiment(root, sys);
        system.units = self.units(root);
        self.step_multiples(&mut system);
        if self.problems.is_empty() {
            Ok(system)
        } else {
            Err(SspError::Invalid(self.problems))
        }
    }

    /// One system (the root at path "" and depth 0, or a nested one): its components and subsystems
    /// into `system`, its connections into `self.raw`, its parameter connectors and bindings; returns
    /// its declared connectors.
    fn elements_of(
        &mut self,
        sys: &Element,
        path: &str,
        depth: usize,
        system: &mut System,
    ) -> Vec<Connector> {
        let connectors = self.connectors(sys);
        self.systems.insert(
            path.to_owned(),
            connectors.iter().map(|c| c.name.clone()).collect(),
        );
        self.parameters.extend(
            connectors
                .iter()
                .filter(|c| c.kind == "parameter")
                .map(|c| SystemParameter {
                    system: path.to_owned(),
                    connector: c.clone(),
                }),
        );
        for e in sys.child("Elements").iter().flat_map(|el| &el.children) {
            let Some(name) = e.attr("name") else {
                self.problem(e, format!("<{}> without name", e.name));
                continue;
            };
            let full = join(path, name);
            match e.name.as_str() {
                "Component" => {
                    if let Some((c, starts)) = self.component(e, &full) {
                        system.components.push(c);
                        system.start_values.extend(starts);
                    }
                }
                "System" => {
                    self.elements_of(e, &full, depth + 1, system);
                }
                other => self.problem(
                    e,
                    format!(
                        "<{other}> elements are not supported (only FMU components and systems)"
                    ),
                ),
            }
        }
        for c in sys
            .child("Connections")
            .into_iter()
            .flat_map(|c| c.children_named("Connection"))
        {
            if let Some(r) = self.connection(c, path) {
                self.raw.push(r);
            }
        }
        if let Some(bindings) = sys.child("ParameterBindings") {
            let values = self.bindings(bindings, Scope::System { path, depth });
            system.start_values.extend(values);
        }
        connectors
    }

    /// `<ssd:Connectors>` of a component or system.
    fn connectors(&mut self, e: &Element) -> Vec<Connector> {
        let mut connectors = Vec::new();
        for c in e
            .child("Connectors")
            .into_iter()
            .flat_map(|c| c.children_named("Connector"))
        {
            let Some(cname) = c.attr("name") else {
                self.problem(c, "<ssd:Connector> without name".into());
                continue;
            };
            let ty = c.children.iter().find(|t| {
                matches!(
                    t.name.as_str(),
                    "Real" | "Integer" | "Boolean" | "String" | "Enumeration"
                )
            });
            connectors.push(Connector {
                name: cname.to_owned(),
                kind: c.attr("kind").unwrap_or("").to_owned(),
                type_name: ty.map(|t| t.name.clone()),
                unit: ty.and_then(|t| t.attr("unit")).map(str::to_owned),
                origin: self.origin(c),
            });
        }
        connectors
    }

    /// A component named `full` (its dotted path).
    fn component(&mut self, e: &Element, full: &str) -> Option<(Component, Vec<StartValue>)> {
        let Some(source) = e.attr("source") else {
            self.problem(e, "<ssd:Component> needs name and source".into());
            return None;
        };
        let name = full;
        if let Some(t) = e.attr("type") {
            if t != "application/x-fmu-sharedlibrary" {
                self.problem(
                    e,
                    format!("component {name:?} has type {t:?}; only FMUs are supported"),
                );
            }
        }
        let source = self.base.join(source_path(source));
        let connectors = self.connectors(e);
        self.hint(e, full);
        let starts = match e.child("ParameterBindings") {
            Some(b) => self.bindings(b, Scope::Component(name)),
            None => Vec::new(),
        };
        let component = Component {
            name: name.to_owned(),
            source,
            step_multiple: 1,
            connectors,
            origin: self.origin(e),
        };
        Some((component, starts))
    }

    /// A connection of the system at `path`, its ends as full paths; a missing or empty
    /// startElement/endElement is the system's own connector.
    fn connection(&mut self, c: &Element, path: &str) -> Option<Raw> {
        let (Some(sc), Some(ec)) = (c.attr("startConnector"), c.attr("endConnector")) else {
            self.problem(
                c,
                "<ssd:Connection> needs startConnector and endConnector".into(),
            );
            return None;
        };
        let end = |element: Option<&str>, connector: &str| End {
            element: match element {
                Some(e) if !e.is_empty() => join(path, e),
                _ => path.to_owned(),
            },
            connector: connector.to_owned(),
        };
        Some(Raw {
            start: end(c.attr("startElement"), sc),
            end: end(c.attr("endElement"), ec),
            transformation: self.transformation(c),
            suppress_unit_conversion: c.attr("suppressUnitConversion") == Some("true"),
            origin: self.origin(c),
        })
    }
}

#[cfg(test)]
mod tests;
