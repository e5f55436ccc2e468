//! SSP 1.0 system structure: `.ssd` files and zipped `.ssp` packages, read into a [`System`].
//!
//! Read: System/Elements/Component (source relative to the .ssd), nested ssd:System elements to any
//! depth (flattened at read time, see [`flatten`]: components named by their dotted path), Connectors
//! (kind, type, unit) of components and systems, Connections with their transformation (the `transform` module),
//! ParameterBindings (inline ssv:ParameterSet or a .ssv file, on components or on a system with names
//! relative to it, "element.variable"), DefaultExperiment, and the
//! step-size annotations of libcosim (`com.opensimulationplatform`: osp:FixedStepAlgorithm
//! baseStepSize on the DefaultExperiment, osp:StepSizeHint on a component) and OMSimulator
//! (`org.openmodelica`: oms:FixedStepMaster stepSize on the system).

pub mod dom;
pub mod flatten;
mod ssv;
mod transform;

use crate::archive::{self, Limits, Unpacked};
use crate::system::{Component, Connector, Experiment, Origin, StartValue, System};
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
    let file = path.display().to_string();
    let root = dom::parse(&text, &file)?;
    let base = path.parent().unwrap_or(Path::new(".")).to_path_buf();
    Reader {
        file: path.to_path_buf(),
        base,
        problems: Vec::new(),
        raw: Vec::new(),
        systems: Systems::new(),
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
    /// osp:StepSizeHint per component: (full name, hint [s], where it was written).
    hints: Vec<(String, f64, Origin)>,
}

/// Where a ParameterBinding's names point: a component's variables, or "element.variable" names
/// relative to the system at this path ("" = root).
#[derive(Clone, Copy)]
enum Scope<'a> {
    Component(&'a str),
    System(&'a str),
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
        system.connectors = self.elements_of(sys, "", &mut system);
        system.connections = flatten::flatten(&self.raw, &self.systems, &mut self.problems);
        system.experiment = self.experiment(root, sys);
        system.units = self.units(root);
        self.step_multiples(&mut system);
        if self.problems.is_empty() {
            Ok(system)
        } else {
            Err(SspError::Invalid(self.problems))
        }
    }

    /// One system (the root at path "", or a nested one): its components and subsystems into
    /// `system`, its connections into `self.raw`, its bindings; returns its declared connectors.
    fn elements_of(&mut self, sys: &Element, path: &str, system: &mut System) -> Vec<Connector> {
        let connectors = self.connectors(sys);
        self.systems.insert(
            path.to_owned(),
            connectors.iter().map(|c| c.name.clone()).collect(),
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
                    self.elements_of(e, &full, system);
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
            let values = self.bindings(bindings, Scope::System(path));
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

    /// ParameterBindings of a component (names are its variables) or of a system (names are
    /// "element.variable" relative to it; a nested element's variables as "Inner.Comp.var", split by
    /// the wiring at the longest component path).
    fn bindings(&mut self, b: &Element, scope: Scope<'_>) -> Vec<StartValue> {
        let mut out = Vec::new();
        for binding in b.children_named("ParameterBinding") {
            let prefix = binding.attr("prefix").unwrap_or("");
            let parameters = match (binding.attr("source"), binding.child("ParameterValues")) {
                (Some(src), _) => {
                    let path = self.base.join(src);
                    match ssv::read_file(&path) {
                        Ok(p) => p,
                        Err(e) => {
                            self.problem(binding, e.to_string());
                            continue;
                        }
                    }
                }
                (None, Some(values)) => match values.child("ParameterSet") {
                    Some(set) => ssv::parameters(set, &self.file),
                    None => {
                        self.problem(
                            values,
                            "<ssd:ParameterValues> without <ssv:ParameterSet>".into(),
                        );
                        continue;
                    }
                },
                (None, None) => {
                    self.problem(
                        binding,
                        "<ssd:ParameterBinding> has neither source nor ParameterValues".into(),
                    );
                    continue;
                }
            };
            let parameters = match parameters {
                Ok(p) => p,
                Err(problems) => {
                    self.problems.extend(problems);
                    continue;
                }
            };
            for p in parameters {
                let name = p.name.strip_prefix(prefix).unwrap_or(&p.name).to_owned();
                let (el, var) = match scope {
                    Scope::Component(e) => (e.to_owned(), name),
                    Scope::System(path) => match name.split_once('.') {
                        Some((e, v)) => (join(path, e), v.to_owned()),
                        None => {
                            self.problems.push((p.origin.clone(), format!("system-level parameter {name:?} must be named element.variable")));
                            continue;
                        }
                    },
                };
                out.push(StartValue {
                    element: el,
                    variable: var,
                    value: p.value,
                    origin: p.origin,
                });
            }
        }
        out
    }

    /// `<ssd:Units>`: `ssc:Unit` with `ssc:BaseUnit`, the same shape as FMI's UnitDefinitions.
    fn units(&mut self, root: &Element) -> Vec<model_description::Unit> {
        let mut out = Vec::new();
        for u in root
            .child("Units")
            .into_iter()
            .flat_map(|u| u.children_named("Unit"))
        {
            let Some(name) = u.attr("name") else {
                self.problem(u, "<ssc:Unit> without name".into());
                continue;
            };
            let base_unit = u.child("BaseUnit").map(|b| {
                let mut exp = |a: &str| match b.attr(a).map(|v| v.trim().parse::<i32>()) {
                    Some(Ok(e)) => Some(e),
                    Some(Err(_)) => {
                        self.problem(b, format!("{a}: not an integer exponent"));
                        None
                    }
                    None => None,
                };
                let (kg, m, s, a, k, mol, cd, rad) = (
                    exp("kg"),
                    exp("m"),
                    exp("s"),
                    exp("A"),
                    exp("K"),
                    exp("mol"),
                    exp("cd"),
                    exp("rad"),
                );
                model_description::BaseUnit {
                    kg,
                    m,
                    s,
                    a,
                    k,
                    mol,
                    cd,
                    rad,
                    factor: self.num(b, "factor"),
                    offset: self.num(b, "offset"),
                }
            });
            out.push(model_description::Unit {
                name: name.to_owned(),
                base_unit,
                display_units: Vec::new(),
            });
        }
        out
    }

    fn experiment(&mut self, root: &Element, sys: &Element) -> Experiment {
        let mut ex = Experiment::default();
        if let Some(de) = root.child("DefaultExperiment") {
            ex.start_time = self.num(de, "startTime");
            ex.stop_time = self.num(de, "stopTime");
            for a in de.annotations("com.opensimulationplatform") {
                if let Some(f) = a.find("FixedStepAlgorithm") {
                    ex.step_size = self
                        .num(f, "baseStepSize")
                        .or_else(|| self.num(f, "stepSize"));
                }
            }
        }
        if ex.step_size.is_none() {
            for a in sys.annotations("org.openmodelica") {
                if let Some(f) = a.find("FixedStepMaster") {
                    ex.step_size = self.num(f, "stepSize");
                }
            }
        }
        ex
    }

    /// Notes a component's osp:StepSizeHint (applied once the base step is known).
    fn hint(&mut self, e: &Element, full: &str) {
        let Some(hint_el) = e
            .annotations("com.opensimulationplatform")
            .find_map(|a| a.find("StepSizeHint"))
        else {
            return;
        };
        if let Some(hint) = self.num(hint_el, "value") {
            let o = self.origin(hint_el);
            self.hints.push((full.to_owned(), hint, o));
        }
    }

    /// osp:StepSizeHint per component -> step multiple of the base step (rounded, at least 1).
    fn step_multiples(&mut self, system: &mut System) {
        for (name, hint, origin) in std::mem::take(&mut self.hints) {
            let Some(base) = system.experiment.step_size else {
                self.problems.push((
                    origin,
                    "osp:StepSizeHint without a base step (osp:FixedStepAlgorithm baseStepSize)"
                        .into(),
                ));
                continue;
            };
            let multiple = (hint / base).round().max(1.0);
            if ((multiple * base) - hint).abs() > 1e-9 * hint.abs().max(1e-300) {
                log::warn!(
                    "{origin}: step size hint {hint} rounded to {multiple} x base step {base}"
                );
            }
            if let Some(c) = system.components.iter_mut().find(|c| c.name == name) {
                c.step_multiple = multiple as u64;
            }
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn component_sources_are_uri_references() {
        assert_eq!(
            source_path("resources/a%20b.fmu"),
            PathBuf::from("resources/a b.fmu")
        );
        assert_eq!(
            source_path("file:///tmp/x.fmu"),
            PathBuf::from("///tmp/x.fmu")
        );
        assert_eq!(
            source_path("file://localhost/tmp/x.fmu"),
            PathBuf::from("/tmp/x.fmu")
        );
        assert_eq!(source_path("100%.fmu"), PathBuf::from("100%.fmu"));
        assert_eq!(
            Path::new("/base").join(source_path("file:///tmp/x.fmu")),
            PathBuf::from("/tmp/x.fmu")
        );
    }

    /// A root with a component and Outer { k, Inner { m } }; Outer binds "k.mode" and "Inner.m.mode".
    const NESTED: &str = r#"<ssd:SystemStructureDescription xmlns:ssd="x" xmlns:ssc="y" xmlns:ssv="z" version="1.0" name="n">
<ssd:System name="root">
 <ssd:Connectors><ssd:Connector name="x" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors>
 <ssd:Elements>
  <ssd:Component name="top" source="top.fmu"/>
  <ssd:System name="Outer">
   <ssd:Connectors><ssd:Connector name="in" kind="input"/></ssd:Connectors>
   <ssd:Elements>
    <ssd:Component name="k" source="sub/k.fmu"/>
    <ssd:System name="Inner"><ssd:Elements><ssd:Component name="m" source="m.fmu"/></ssd:Elements></ssd:System>
   </ssd:Elements>
   <ssd:Connections><ssd:Connection startElement="" startConnector="in" endElement="k" endConnector="u"/></ssd:Connections>
   <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
    <ssv:Parameter name="k.mode"><ssv:Integer value="1"/></ssv:Parameter>
    <ssv:Parameter name="Inner.m.mode"><ssv:Integer value="2"/></ssv:Parameter>
   </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
  </ssd:System>
 </ssd:Elements>
 <ssd:Connections>
  <ssd:Connection startConnector="x" endElement="Outer" endConnector="in"><ssc:LinearTransformation factor="2"/></ssd:Connection>
  <ssd:Connection startElement="top" startConnector="y" endElement="Outer" endConnector="in"/>
 </ssd:Connections>
</ssd:System>
</ssd:SystemStructureDescription>"#;

    #[test]
    fn nested_systems_flatten_into_dotted_components_bindings_and_connections() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("n.ssd");
        std::fs::write(&path, NESTED).unwrap();
        let e = read_ssd(&path).err().unwrap().to_string();
        // Outer.in is driven twice (from x and from top.y): one problem, at the inner connection.
        assert!(
            e.contains("1 problem(s)")
                && e.contains(
                    "n.ssd:12: connector \"in\" of system \"Outer\" is driven by 2 connections ("
                ),
            "{e}"
        );
        std::fs::write(&path, NESTED.replace(r#"<ssd:Connection startElement="top" startConnector="y" endElement="Outer" endConnector="in"/>"#, "")).unwrap();
        let s = read_ssd(&path).unwrap();
        let names: Vec<&str> = s.components.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["top", "Outer.k", "Outer.Inner.m"]);
        assert_eq!(s.components[1].source, dir.path().join("sub/k.fmu"));
        assert_eq!(s.connectors.len(), 1);
        let c = &s.connections[0];
        assert_eq!(
            (c.start_element.as_str(), c.start_connector.as_str()),
            ("", "x")
        );
        assert_eq!(
            (c.end_element.as_str(), c.end_connector.as_str()),
            ("Outer.k", "u")
        );
        assert_eq!(
            c.transformation,
            Some(crate::system::Transformation::Linear {
                factor: 2.0,
                offset: 0.0
            })
        );
        let starts: Vec<(&str, &str)> = s
            .start_values
            .iter()
            .map(|v| (v.element.as_str(), v.variable.as_str()))
            .collect();
        assert_eq!(starts, [("Outer.k", "mode"), ("Outer.Inner", "m.mode")]);
        assert_eq!(
            s.split_qualified("Outer.Inner.m.mode")
                .map(|(i, v)| (i, v.to_owned())),
            Some((2, "mode".to_owned()))
        );
    }
}
