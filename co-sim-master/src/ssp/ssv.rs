//! SSP 1.0 parameter values (`ssv:ParameterSet`), inline or in a `.ssv` file.

use super::dom::{self, Element};
use crate::system::Origin;
use std::path::Path;

/// One `ssv:Parameter` with its value as text.
pub struct Parameter {
    pub name: String,
    pub value: String,
    /// The typed element the value was written in: Real, Integer, Boolean, String or Enumeration.
    pub type_name: String,
    pub origin: Origin,
}

#[derive(Debug, thiserror::Error)]
pub enum SsvError {
    #[error("{0}: {1}")]
    Io(String, String),
    #[error(transparent)]
    Xml(#[from] dom::XmlError),
}

/// The parameters, or every problem found in them (file and line).
pub type Parameters = Result<Vec<Parameter>, Vec<(Origin, String)>>;

/// Reads a `.ssv` file; the outer error is for unreadable or malformed XML.
pub fn read_file(path: &Path) -> Result<Parameters, SsvError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| SsvError::Io(path.display().to_string(), e.to_string()))?;
    parse(&text, path)
}

/// Reads the text of a `.ssv` file found at `path`; the outer error is for malformed XML.
pub fn parse(text: &str, path: &Path) -> Result<Parameters, SsvError> {
    let root = dom::parse(text, &path.display().to_string())?;
    if root.name != "ParameterSet" {
        let o = Origin {
            file: path.to_path_buf(),
            line: root.line,
        };
        return Ok(Err(vec![(
            o,
            format!(
                "root element is <{}>, expected <ssv:ParameterSet>",
                root.name
            ),
        )]));
    }
    Ok(parameters(&root, path))
}

/// The parameters of a `<ssv:ParameterSet>`; all malformed ones reported.
pub fn parameters(set: &Element, file: &Path) -> Parameters {
    let mut out = Vec::new();
    let mut problems = Vec::new();
    for p in set
        .child("Parameters")
        .into_iter()
        .flat_map(|ps| ps.children_named("Parameter"))
    {
        let origin = Origin {
            file: file.to_path_buf(),
            line: p.line,
        };
        let Some(name) = p.attr("name") else {
            problems.push((origin, "<ssv:Parameter> without name".into()));
            continue;
        };
        let typed = p.children.iter().find(|t| {
            matches!(
                t.name.as_str(),
                "Real" | "Integer" | "Boolean" | "String" | "Enumeration"
            )
        });
        match typed.and_then(|t| Some((t.name.as_str(), t.attr("value")?))) {
            Some((type_name, v)) => out.push(Parameter {
                name: name.to_owned(),
                value: v.to_owned(),
                type_name: type_name.to_owned(),
                origin,
            }),
            None => problems.push((
                origin,
                format!("parameter {name:?} has no typed value (ssv:Real value=...)"),
            )),
        }
    }
    if problems.is_empty() {
        Ok(out)
    } else {
        Err(problems)
    }
}
