//! A minimal, deterministic XML writer: tags with attributes in the order they are added, escaped values,
//! two-space indentation.

/// A start tag being built: element name and its attributes, already escaped.
pub(super) struct Tag {
    name: &'static str,
    attrs: String,
}

impl Tag {
    pub fn new(name: &'static str) -> Self {
        Tag {
            name,
            attrs: String::new(),
        }
    }

    pub fn name(&self) -> &'static str {
        self.name
    }

    pub fn str(mut self, key: &str, value: &str) -> Self {
        self.attrs.push(' ');
        self.attrs.push_str(key);
        self.attrs.push_str("=\"");
        escape_attribute(value, &mut self.attrs);
        self.attrs.push('"');
        self
    }

    pub fn opt_str(self, key: &str, value: Option<&str>) -> Self {
        match value {
            Some(v) => self.str(key, v),
            None => self,
        }
    }

    pub fn u32(self, key: &str, value: u32) -> Self {
        self.str(key, &value.to_string())
    }

    pub fn i32(self, key: &str, value: i32) -> Self {
        self.str(key, &value.to_string())
    }

    pub fn opt_u32(self, key: &str, value: Option<u32>) -> Self {
        self.opt_str(key, value.map(|v| v.to_string()).as_deref())
    }

    pub fn opt_i32(self, key: &str, value: Option<i32>) -> Self {
        self.opt_str(key, value.map(|v| v.to_string()).as_deref())
    }

    pub fn opt_bool(self, key: &str, value: Option<bool>) -> Self {
        self.opt_str(key, value.map(|v| if v { "true" } else { "false" }))
    }

    pub fn opt_f64(self, key: &str, value: Option<f64>) -> Self {
        self.opt_str(key, value.map(xsd_double).as_deref())
    }
}

/// `xs:double` lexical form: `INF`, `-INF`, `NaN`, else Rust's shortest decimal that reads back to the
/// same bits (`{:?}`: `0.1`, `1.0`, `1e-7`, `1e21`), which XSD accepts.
pub(super) fn xsd_double(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x == f64::INFINITY {
        "INF".into()
    } else if x == f64::NEG_INFINITY {
        "-INF".into()
    } else {
        format!("{x:?}")
    }
}

/// Escapes markup characters, and the whitespace that attribute-value normalization would turn into
/// spaces (tab, CR, LF), so that a reader gets back exactly `value`.
fn escape_attribute(value: &str, out: &mut String) {
    for c in value.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c => out.push(c),
        }
    }
}

/// The document being written and the current nesting depth.
pub(super) struct Xml {
    out: String,
    depth: usize,
}

impl Xml {
    pub fn new() -> Self {
        Xml {
            out: String::with_capacity(4096),
            depth: 0,
        }
    }

    pub fn declaration(&mut self) {
        self.out
            .push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    }

    fn open(&mut self, tag: &Tag) {
        for _ in 0..self.depth {
            self.out.push_str("  ");
        }
        self.out.push('<');
        self.out.push_str(tag.name);
        self.out.push_str(&tag.attrs);
    }

    /// `<name ...>` on its own line; children follow one level deeper.
    pub fn start(&mut self, tag: Tag) {
        self.open(&tag);
        self.out.push_str(">\n");
        self.depth += 1;
    }

    /// `<name .../>`.
    pub fn empty(&mut self, tag: Tag) {
        self.open(&tag);
        self.out.push_str("/>\n");
    }

    pub fn end(&mut self, name: &str) {
        self.depth = self.depth.saturating_sub(1);
        for _ in 0..self.depth {
            self.out.push_str("  ");
        }
        self.out.push_str("</");
        self.out.push_str(name);
        self.out.push_str(">\n");
    }

    /// `<name ...>content</name>` with `content` written byte for byte (raw XML), or `<name .../>` if empty.
    pub fn raw_element(&mut self, tag: Tag, content: &str) {
        if content.is_empty() {
            return self.empty(tag);
        }
        self.open(&tag);
        self.out.push('>');
        self.out.push_str(content);
        self.out.push_str("</");
        self.out.push_str(tag.name);
        self.out.push_str(">\n");
    }

    /// The container `name` holding `items`, each written by `item`; nothing at all if `items` is empty.
    pub fn list<T>(&mut self, name: &'static str, items: &[T], item: impl Fn(&mut Self, &T)) {
        if !items.is_empty() {
            self.mandatory_list_tag(Tag::new(name), items, item);
        }
    }

    /// Like [`Self::list`] for a container that must be present: `<name/>` if `items` is empty.
    pub fn mandatory_list<T>(
        &mut self,
        name: &'static str,
        items: &[T],
        item: impl Fn(&mut Self, &T),
    ) {
        self.mandatory_list_tag(Tag::new(name), items, item);
    }

    pub fn mandatory_list_tag<T>(&mut self, tag: Tag, items: &[T], item: impl Fn(&mut Self, &T)) {
        if items.is_empty() {
            return self.empty(tag);
        }
        let name = tag.name;
        self.start(tag);
        for i in items {
            item(self, i);
        }
        self.end(name);
    }

    pub fn finish(self) -> String {
        self.out
    }
}
