//! First pass of the reader: XML text to a small element tree that remembers the line of every element
//! and attribute, and the raw inner XML of every element (for `<Tool>` contents kept verbatim).
//!
//! FMI 2.0 elements carry no text content, so text, comments, CDATA, processing instructions and the
//! DOCTYPE are skipped; only elements and attributes are kept.

use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};

use super::ReadError;

/// One attribute, its value with entities resolved and whitespace normalized as XML 1.0 prescribes.
#[derive(Debug)]
pub(crate) struct Attr {
    pub name: String,
    pub value: String,
    pub line: usize,
}

/// One element: name, attributes, child elements, and its inner XML as written in the source.
#[derive(Debug)]
pub(crate) struct Element<'a> {
    pub name: String,
    pub line: usize,
    pub attrs: Vec<Attr>,
    pub children: Vec<Element<'a>>,
    /// Everything between the start and the end tag; empty for `<x/>`.
    pub inner: &'a str,
}

/// Byte offset -> 1-based line number, by binary search over the offsets where lines start.
struct Lines {
    starts: Vec<usize>,
}

impl Lines {
    fn new(xml: &str) -> Self {
        let breaks = xml.match_indices('\n').map(|(i, _)| i + 1);
        Lines {
            starts: std::iter::once(0).chain(breaks).collect(),
        }
    }

    fn line(&self, offset: usize) -> usize {
        self.starts.partition_point(|&s| s <= offset).max(1)
    }
}

/// An element whose end tag has not been read yet.
struct Open<'a> {
    element: Element<'a>,
    inner_start: usize,
}

/// The tree builder's state: the source, its line index and the stack of open elements.
struct Builder<'a> {
    xml: &'a str,
    lines: Lines,
    stack: Vec<Open<'a>>,
    root: Option<Element<'a>>,
}

/// Parses `xml` (without BOM) into its root element.
pub(crate) fn parse(xml: &str) -> Result<Element<'_>, ReadError> {
    let mut b = Builder {
        xml,
        lines: Lines::new(xml),
        stack: Vec::new(),
        root: None,
    };
    let mut reader = Reader::from_str(xml);
    loop {
        let start = offset(reader.buffer_position());
        let event = reader.read_event().map_err(|e| {
            b.error(
                offset(reader.error_position()),
                format!("malformed XML: {e}"),
            )
        })?;
        let end = offset(reader.buffer_position());
        match event {
            Event::Start(e) => {
                let element = b.element(&e, start)?;
                b.stack.push(Open {
                    element,
                    inner_start: end,
                });
            }
            Event::Empty(e) => {
                let element = b.element(&e, start)?;
                b.attach(element)?;
            }
            Event::End(_) => b.close(start)?,
            Event::Eof => break,
            _ => {}
        }
    }
    b.finish()
}

fn offset(position: u64) -> usize {
    usize::try_from(position).unwrap_or(usize::MAX)
}

impl<'a> Builder<'a> {
    fn error(&self, offset: usize, message: String) -> ReadError {
        ReadError {
            line: self.lines.line(offset),
            message,
        }
    }

    /// Line of a slice that borrows from the source (attribute names do), else of `fallback`.
    fn line_of(&self, part: &str, fallback: usize) -> usize {
        let base = self.xml.as_ptr() as usize;
        let at = (part.as_ptr() as usize)
            .checked_sub(base)
            .filter(|&o| o <= self.xml.len());
        self.lines.line(at.unwrap_or(fallback))
    }

    fn element(&self, e: &BytesStart<'_>, start: usize) -> Result<Element<'a>, ReadError> {
        let name = e.name().0.to_owned();
        let line = self.lines.line(start);
        let mut attrs = Vec::new();
        for a in e.attributes() {
            let a = a.map_err(|err| ReadError {
                line,
                message: format!("<{name}>: malformed attribute: {err}"),
            })?;
            let key = a.key.0;
            let attr_line = self.line_of(key, start);
            let value = a
                .normalized_value(XmlVersion::Implicit1_0)
                .map_err(|err| ReadError {
                    line: attr_line,
                    message: format!("<{name}>: attribute {key}: {err}"),
                })?;
            attrs.push(Attr {
                name: key.to_owned(),
                value: value.into_owned(),
                line: attr_line,
            });
        }
        Ok(Element {
            name,
            line,
            attrs,
            children: Vec::new(),
            inner: "",
        })
    }

    fn attach(&mut self, element: Element<'a>) -> Result<(), ReadError> {
        if let Some(parent) = self.stack.last_mut() {
            parent.element.children.push(element);
        } else if self.root.is_some() {
            return Err(ReadError {
                line: element.line,
                message: format!("<{}> after the root element", element.name),
            });
        } else {
            self.root = Some(element);
        }
        Ok(())
    }

    /// The end tag at byte `start` closes the innermost open element (quick-xml checks the names).
    fn close(&mut self, start: usize) -> Result<(), ReadError> {
        let Some(Open {
            mut element,
            inner_start,
        }) = self.stack.pop()
        else {
            return Err(self.error(start, "end tag without start tag".into()));
        };
        element.inner = self.xml.get(inner_start..start).unwrap_or_default();
        self.attach(element)
    }

    fn finish(self) -> Result<Element<'a>, ReadError> {
        if let Some(open) = self.stack.last() {
            return Err(self.error(
                self.xml.len(),
                format!(
                    "malformed XML: <{}> opened on line {} is never closed",
                    open.element.name, open.element.line
                ),
            ));
        }
        let end = self.error(self.xml.len(), "no root element".into());
        self.root.ok_or(end)
    }
}

/// Accessors for the typed conversion, with errors that name the element and its line.
impl<'a> Element<'a> {
    pub fn attr(&self, name: &str) -> Option<&Attr> {
        self.attrs.iter().find(|a| a.name == name)
    }

    /// `<Name name="x">` or `<Name>`: how messages refer to this element.
    pub fn label(&self) -> String {
        match self.attr("name") {
            Some(n) => format!("<{} name=\"{}\">", self.name, n.value),
            None => format!("<{}>", self.name),
        }
    }

    pub fn error(&self, message: impl std::fmt::Display) -> ReadError {
        ReadError {
            line: self.line,
            message: format!("{}: {message}", self.label()),
        }
    }

    pub fn attr_error(&self, a: &Attr, message: impl std::fmt::Display) -> ReadError {
        ReadError {
            line: a.line,
            message: format!("{}: attribute {}: {message}", self.label(), a.name),
        }
    }

    pub fn children_named<'s>(
        &'s self,
        name: &'s str,
    ) -> impl Iterator<Item = &'s Element<'a>> + 's {
        self.children.iter().filter(move |c| c.name == name)
    }

    /// The child called `name`, if any; an error if there are two (the XSD allows at most one).
    pub fn child(&self, name: &str) -> Result<Option<&Element<'a>>, ReadError> {
        let mut it = self.children.iter().filter(|c| c.name == name);
        let first = it.next();
        match it.next() {
            Some(second) => Err(second.error(format!("more than one in {}", self.label()))),
            None => Ok(first),
        }
    }

    pub fn opt_string(&self, name: &str) -> Option<String> {
        self.attr(name).map(|a| a.value.clone())
    }

    pub fn req_string(&self, name: &str) -> Result<String, ReadError> {
        self.opt_string(name).ok_or_else(|| self.missing(name))
    }

    /// The attribute `name` parsed with `parse`; `None` if absent.
    pub fn opt<T>(
        &self,
        name: &str,
        parse: impl Fn(&str) -> Result<T, String>,
    ) -> Result<Option<T>, ReadError> {
        self.attr(name)
            .map(|a| parse(&a.value).map_err(|m| self.attr_error(a, m)))
            .transpose()
    }

    /// The mandatory attribute `name` parsed with `parse`.
    pub fn req<T>(
        &self,
        name: &str,
        parse: impl Fn(&str) -> Result<T, String>,
    ) -> Result<T, ReadError> {
        self.opt(name, parse)?.ok_or_else(|| self.missing(name))
    }

    fn missing(&self, name: &str) -> ReadError {
        self.error(format!("missing attribute {name}"))
    }
}
