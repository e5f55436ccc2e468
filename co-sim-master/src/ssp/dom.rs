//! A minimal element tree over quick-xml, with the line of every element, for the SSP readers.
//! Names are matched without their namespace prefix (`ssd:Component` and `Component` are the same),
//! so files that bind the SSP namespaces to other prefixes still read.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

#[derive(Debug, thiserror::Error)]
#[error("{file}:{line}: {message}")]
pub struct XmlError {
    pub file: String,
    pub line: usize,
    pub message: String,
}

#[derive(Clone, Debug, Default)]
pub struct Element {
    /// Local name (prefix removed).
    pub name: String,
    /// (local name, value) pairs; values unescaped.
    pub attributes: Vec<(String, String)>,
    pub children: Vec<Element>,
    pub line: usize,
}

fn local(name: &str) -> String {
    match name.rsplit_once(':') {
        Some((_, l)) => l.to_owned(),
        None => name.to_owned(),
    }
}

impl Element {
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    pub fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.name == name)
    }

    pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }

    /// The first element named `name` anywhere below this one (depth first).
    pub fn find(&self, name: &str) -> Option<&Element> {
        self.children.iter().find_map(|c| {
            if c.name == name {
                Some(c)
            } else {
                c.find(name)
            }
        })
    }

    /// `Annotation` children of `<Annotations>` with this `type`.
    pub fn annotations<'a>(&'a self, kind: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
        self.children_named("Annotations")
            .flat_map(|a| a.children_named("Annotation"))
            .filter(move |a| a.attr("type") == Some(kind))
    }
}

fn line_of(xml: &str, pos: usize) -> usize {
    Lines::default().at(xml, pos)
}

/// Line numbers of increasing byte positions, counting each newline once: counting from the start
/// for every element made reading an SSD quadratic in its size (a 50 kB SSD cost 74 million
/// instructions, more than unpacking its FMUs).
#[derive(Default)]
struct Lines {
    pos: usize,
    newlines: usize,
}

impl Lines {
    /// The 1-based line of byte `pos` (at or after the last position asked).
    fn at(&mut self, xml: &str, pos: usize) -> usize {
        let end = pos.min(xml.len());
        if end < self.pos {
            *self = Lines::default();
        }
        let counted = xml.as_bytes().get(self.pos..end).unwrap_or_default();
        self.newlines += counted.iter().filter(|c| **c == b'\n').count();
        self.pos = end;
        self.newlines + 1
    }
}

fn element(e: &BytesStart<'_>, file: &str, line: usize) -> Result<Element, XmlError> {
    let mut el = Element {
        name: local(e.name().into_inner()),
        line,
        ..Element::default()
    };
    for a in e.attributes() {
        let a = a.map_err(|err| XmlError {
            file: file.to_owned(),
            line: el.line,
            message: err.to_string(),
        })?;
        let value = a
            .normalized_value(quick_xml::XmlVersion::Implicit1_0)
            .map_err(|err| XmlError {
                file: file.to_owned(),
                line: el.line,
                message: err.to_string(),
            })?;
        el.attributes
            .push((local(a.key.into_inner()), value.into_owned()));
    }
    Ok(el)
}

/// Parses `xml` (from `file`, for messages) into its root element.
pub fn parse(xml: &str, file: &str) -> Result<Element, XmlError> {
    let mut reader = Reader::from_str(xml);
    let mut stack: Vec<Element> = Vec::new();
    let mut lines = Lines::default();
    let err = |pos: usize, message: String| XmlError {
        file: file.to_owned(),
        line: line_of(xml, pos),
        message,
    };
    loop {
        let pos = usize::try_from(reader.buffer_position()).unwrap_or(usize::MAX);
        match reader.read_event() {
            Err(e) => return Err(err(pos, e.to_string())),
            Ok(Event::Start(e)) => stack.push(element(&e, file, lines.at(xml, pos))?),
            Ok(Event::Empty(e)) => {
                let el = element(&e, file, lines.at(xml, pos))?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => return Ok(el),
                }
            }
            Ok(Event::End(_)) => {
                let Some(done) = stack.pop() else {
                    return Err(err(pos, "unbalanced end tag".into()));
                };
                match stack.last_mut() {
                    Some(parent) => parent.children.push(done),
                    None => return Ok(done),
                }
            }
            Ok(Event::Eof) => {
                return Err(err(
                    pos,
                    "unexpected end of file (no complete root element)".into(),
                ))
            }
            Ok(_) => {}
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn lines_and_prefixes() {
        let root = parse(
            "<?xml version=\"1.0\"?>\n<a:Root x=\"1&amp;2\">\n  <b:Child/>\n</a:Root>",
            "f.ssd",
        )
        .unwrap();
        assert_eq!(root.name, "Root");
        assert_eq!(root.attr("x"), Some("1&2"));
        assert_eq!(root.children[0].name, "Child");
        assert_eq!(root.children[0].line, 3);
        let e = parse("<a>\n<b>\n</a>", "f.ssd").unwrap_err();
        assert_eq!(e.file, "f.ssd");
        assert!(e.line >= 2, "{e}");
    }
}
