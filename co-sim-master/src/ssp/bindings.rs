//! What a ParameterBinding names (SSP 1.0 ParameterBindings): on a component, its variables; on a
//! system, hierarchical names relative to that system: a name without a dot is the system's own
//! parameter connector ("world"), "element.variable" a variable of one of its elements, and a nested
//! system's parameter connector goes by its path ("Sub.world", "Sub.Inner.world"). A value given to
//! a system parameter connector becomes a [`ParameterValue`] (handed on by the wiring through the
//! connector's connections); every other value a [`StartValue`] of a component variable.
//!
//! The `prefix` attribute is removed from the names of the parameter source that start with it (SSP
//! says it is prepended to every name; the reading is kept so that existing SSDs mean what they did).

use super::dom::Element;
use super::{join, ssv, Reader};
use crate::system::{ParameterValue, StartValue};

/// Where a ParameterBinding's names point: a component's variables, or names relative to the
/// system at this path ("" = root) and nesting depth (0 = root).
#[derive(Clone, Copy)]
pub(super) enum Scope<'a> {
    Component(&'a str),
    System { path: &'a str, depth: usize },
}

impl Reader {
    /// The ParameterBindings of a component or system: component variables returned as start values,
    /// system parameter connectors' values noted in `self.parameter_values`.
    pub(super) fn bindings(&mut self, b: &Element, scope: Scope<'_>) -> Vec<StartValue> {
        let mut out = Vec::new();
        for binding in b.children_named("ParameterBinding") {
            let Some(parameters) = self.parameter_source(binding) else {
                continue;
            };
            let prefix = binding.attr("prefix").unwrap_or("");
            for p in parameters {
                let name = p.name.strip_prefix(prefix).unwrap_or(&p.name).to_owned();
                let (element, variable) = match scope {
                    Scope::Component(e) => (e.to_owned(), name),
                    Scope::System { path, depth } => {
                        match self.system_binding(&p, &name, path, depth) {
                            Some(target) => target,
                            None => continue,
                        }
                    }
                };
                out.push(StartValue {
                    element,
                    variable,
                    value: p.value,
                    origin: p.origin,
                });
            }
        }
        out
    }

    /// The parameters of one ParameterBinding: its `.ssv` file (relative to the .ssd) or its inline
    /// ssv:ParameterSet; `None` after a problem.
    fn parameter_source(&mut self, binding: &Element) -> Option<Vec<ssv::Parameter>> {
        let parameters = match (binding.attr("source"), binding.child("ParameterValues")) {
            (Some(src), _) => match ssv::read_file(&self.base.join(src)) {
                Ok(p) => p,
                Err(e) => {
                    self.problem(binding, e.to_string());
                    return None;
                }
            },
            (None, Some(values)) => match values.child("ParameterSet") {
                Some(set) => ssv::parameters(set, &self.file),
                None => {
                    self.problem(
                        values,
                        "<ssd:ParameterValues> without <ssv:ParameterSet>".into(),
                    );
                    return None;
                }
            },
            (None, None) => {
                self.problem(
                    binding,
                    "<ssd:ParameterBinding> has neither source nor ParameterValues".into(),
                );
                return None;
            }
        };
        parameters
            .map_err(|problems| self.problems.extend(problems))
            .ok()
    }

    /// Parameter `name` bound by the system at `path`: a system parameter connector's value (noted,
    /// `None` returned), or the (element, variable) of a component variable ("element.variable",
    /// a nested element's variables as "Inner.Comp.var", split by the wiring at the longest
    /// component path).
    fn system_binding(
        &mut self,
        p: &ssv::Parameter,
        name: &str,
        path: &str,
        depth: usize,
    ) -> Option<(String, String)> {
        let qualified = join(path, name);
        if let Some(sp) = self.parameters.iter().find(|s| s.qualified() == qualified) {
            match &sp.connector.type_name {
                Some(t) if *t != p.type_name => self.problems.push((
                    p.origin.clone(),
                    format!(
                        "parameter {name:?} is given as ssv:{} but the system parameter connector is declared {t}",
                        p.type_name
                    ),
                )),
                _ => self.parameter_values.push(ParameterValue {
                    parameter: qualified,
                    value: p.value.clone(),
                    depth,
                    origin: p.origin.clone(),
                }),
            }
            return None;
        }
        match name.split_once('.') {
            Some((e, v)) => Some((join(path, e), v.to_owned())),
            None => {
                let which = if path.is_empty() {
                    "the root system".to_owned()
                } else {
                    format!("system {path:?}")
                };
                self.problems.push((
                    p.origin.clone(),
                    format!(
                        "system-level parameter {name:?} names no parameter connector of {which} (a system's bindings name its own parameter connectors, or element.variable)"
                    ),
                ));
                None
            }
        }
    }
}
