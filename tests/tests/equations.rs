//! docs/equations.md maps every numbered equation of the paper (1 to 56) to the item that implements
//! it. This test keeps the page true to the code: it fails, naming the row, unless
//!
//! - every equation 1..=56 has exactly one row, and the rows are in order;
//! - every item `file::name` or `file::Type::name` names an existing file that defines `name`
//!   (`fn`, `struct`, `enum`, `trait`, `const`, `static`, `type`, `mod`, `macro_rules!`), and for
//!   `Type::name` an `impl` or `trait` block of `Type` in that file with `name` among its members;
//! - every other backticked text of the third column is an existing file;
//! - every row is an item, "not implemented: <reason>" or "used only by tests: <test file> ...".
//!
//! The source is read as tokens (comments and string literals removed), so a name in a comment or a
//! string does not count as a definition.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

const DOC: &str = "docs/equations.md";
const EQUATIONS: std::ops::RangeInclusive<u32> = 1..=56;
const NOT_IMPLEMENTED: &str = "not implemented:";
const TESTS_ONLY: &str = "used only by tests:";
/// Keywords whose next token is the name they define.
const DEFINERS: [&str; 8] = [
    "fn", "struct", "enum", "trait", "const", "static", "type", "mod",
];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the acts-tests crate lives in the workspace root")
        .to_path_buf()
}

/// One equation row of the page.
struct Row {
    line: usize,
    eq: u32,
    what: String,
    cell: String,
}

/// How a row's third column reads.
#[derive(Debug, PartialEq)]
enum Kind {
    Implemented,
    NotImplemented,
    TestsOnly,
}

/// The equation rows of `text`; malformed table rows are reported in `problems`.
fn rows(text: &str, problems: &mut Vec<String>) -> Vec<Row> {
    let mut out = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let line_no = k + 1;
        let Some(first) = line
            .strip_prefix('|')
            .map(|r| r.split('|').next().unwrap_or(""))
        else {
            continue;
        };
        let first = first.trim();
        if first == "Eq." || !first.starts_with("Eq") {
            continue;
        }
        let Some(eq) = first
            .strip_prefix("Eq. ")
            .and_then(|n| n.parse::<u32>().ok())
        else {
            problems.push(format!(
                "line {line_no}: first column {first:?} is not \"Eq. N\""
            ));
            continue;
        };
        let cells: Vec<&str> = line.split('|').collect();
        if cells.len() != 5 || !cells[0].is_empty() || !cells[4].trim().is_empty() {
            problems.push(format!(
                "line {line_no} (Eq. {eq}): needs exactly three columns (no '|' inside a cell)"
            ));
            continue;
        }
        out.push(Row {
            line: line_no,
            eq,
            what: cells[2].trim().to_string(),
            cell: cells[3].trim().to_string(),
        });
    }
    out
}

/// Every equation once, in order.
fn check_numbering(rows: &[Row], problems: &mut Vec<String>) {
    let mut seen: BTreeMap<u32, usize> = BTreeMap::new();
    for w in rows.windows(2) {
        if w[1].eq <= w[0].eq {
            problems.push(format!(
                "line {}: Eq. {} comes after Eq. {} (rows must be in increasing order)",
                w[1].line, w[1].eq, w[0].eq
            ));
        }
    }
    for r in rows {
        if !EQUATIONS.contains(&r.eq) {
            problems.push(format!("line {}: the paper has no Eq. {}", r.line, r.eq));
        }
        if let Some(first) = seen.insert(r.eq, r.line) {
            problems.push(format!(
                "line {}: Eq. {} already has a row (line {first})",
                r.line, r.eq
            ));
        }
    }
    for n in EQUATIONS {
        if !seen.contains_key(&n) {
            problems.push(format!("Eq. {n} has no row"));
        }
    }
}

/// The texts between backticks.
fn backticked(cell: &str) -> Vec<&str> {
    cell.split('`').skip(1).step_by(2).collect()
}

/// Classifies the third column and checks the words that must follow its kind.
fn kind(row: &Row, problems: &mut Vec<String>) -> Option<Kind> {
    let at = format!("line {} (Eq. {})", row.line, row.eq);
    if row.what.is_empty() {
        problems.push(format!("{at}: the second column (what it is) is empty"));
    }
    if let Some(reason) = row.cell.strip_prefix(NOT_IMPLEMENTED) {
        let words = reason.split_whitespace().count();
        if words < 3 {
            problems.push(format!("{at}: \"{NOT_IMPLEMENTED}\" needs a reason"));
        }
        return Some(Kind::NotImplemented);
    }
    if let Some(rest) = row.cell.strip_prefix(TESTS_ONLY) {
        let first = rest.trim_start();
        let test_file = backticked(first)
            .first()
            .copied()
            .filter(|_| first.starts_with('`'));
        match test_file {
            Some(f) if !f.contains("::") && f.contains("tests/") => {}
            _ => problems.push(format!(
                "{at}: \"{TESTS_ONLY}\" must be followed by a test file in backticks"
            )),
        }
        return Some(Kind::TestsOnly);
    }
    match backticked(&row.cell).first() {
        Some(first) if row.cell.starts_with('`') && first.contains("::") => Some(Kind::Implemented),
        _ => {
            problems.push(format!(
                "{at}: the third column must start with an item `file::item`, \
                 \"{NOT_IMPLEMENTED}\" or \"{TESTS_ONLY}\""
            ));
            None
        }
    }
}

/// A token of Rust source: an identifier (or keyword, or number) or one punctuation character.
#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Ident(String),
    Punct(char),
}

/// Skips a string literal whose opening quote is at `i` (with `hashes` raw-string hashes, or
/// escapes when `raw` is false); returns the index after it.
fn skip_string(c: &[char], i: usize, raw: bool, hashes: usize) -> usize {
    let mut j = i + 1;
    while j < c.len() {
        if !raw && c[j] == '\\' {
            j += 2;
            continue;
        }
        if c[j] == '"' && (0..hashes).all(|h| c.get(j + 1 + h) == Some(&'#')) {
            return j + 1 + hashes;
        }
        j += 1;
    }
    j
}

/// Skips a (nested) block comment starting at `i`; returns the index after it.
fn skip_block_comment(c: &[char], i: usize) -> usize {
    let (mut j, mut depth) = (i + 2, 1);
    while j < c.len() && depth > 0 {
        if c[j] == '/' && c.get(j + 1) == Some(&'*') {
            depth += 1;
            j += 2;
        } else if c[j] == '*' && c.get(j + 1) == Some(&'/') {
            depth -= 1;
            j += 2;
        } else {
            j += 1;
        }
    }
    j
}

/// After an identifier `id` ending before `j`: the end of the raw or byte string it prefixes, if any.
fn string_prefix_end(c: &[char], j: usize, id: &str) -> Option<usize> {
    let raw = id == "r" || id == "br";
    if (raw || id == "b") && c.get(j) == Some(&'"') {
        return Some(skip_string(c, j, raw, 0));
    }
    if raw && c.get(j) == Some(&'#') {
        let hashes = c[j..].iter().take_while(|x| **x == '#').count();
        if c.get(j + hashes) == Some(&'"') {
            return Some(skip_string(c, j + hashes, true, hashes));
        }
    }
    None
}

/// Skips a char literal at `i` (a lifetime is skipped as its quote only); returns the next index.
fn skip_quote(c: &[char], i: usize) -> usize {
    if c.get(i + 1) == Some(&'\\') {
        // '\n', '\'', '\u{..}': the closing quote comes after the escaped character.
        let rest = c.get(i + 3..).unwrap_or(&[]);
        return i + 4 + rest.iter().position(|x| *x == '\'').unwrap_or(0);
    }
    if c.get(i + 2) == Some(&'\'') {
        return i + 3;
    }
    i + 1
}

fn is_ident(ch: char) -> bool {
    ch.is_alphanumeric() || ch == '_'
}

/// The tokens of `src` without comments, string and char literals.
fn tokens(src: &str) -> Vec<Tok> {
    let c: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < c.len() {
        let ch = c[i];
        let next = c.get(i + 1).copied();
        if ch.is_whitespace() {
            i += 1;
        } else if ch == '/' && next == Some('/') {
            i = c[i..]
                .iter()
                .position(|x| *x == '\n')
                .map_or(c.len(), |p| i + p);
        } else if ch == '/' && next == Some('*') {
            i = skip_block_comment(&c, i);
        } else if ch == '"' {
            i = skip_string(&c, i, false, 0);
        } else if ch == '\'' {
            i = skip_quote(&c, i);
        } else if ch == '-' && next == Some('>') {
            // `->` must not close an angle bracket.
            out.push(Tok::Punct('→'));
            i += 2;
        } else if is_ident(ch) {
            let len = c[i..].iter().take_while(|x| is_ident(**x)).count();
            let id: String = c[i..i + len].iter().collect();
            match string_prefix_end(&c, i + len, &id) {
                Some(end) => i = end,
                None => {
                    out.push(Tok::Ident(id));
                    i += len;
                }
            }
        } else {
            out.push(Tok::Punct(ch));
            i += 1;
        }
    }
    out
}

fn ident(t: Option<&Tok>) -> Option<&str> {
    match t {
        Some(Tok::Ident(s)) => Some(s),
        _ => None,
    }
}

/// Whether tokens[k..] define `name` (`fn name`, `struct name`, ..., `macro_rules! name`).
fn defines_at(t: &[Tok], k: usize, name: &str) -> bool {
    match ident(t.get(k)) {
        Some(kw) if DEFINERS.contains(&kw) => ident(t.get(k + 1)) == Some(name),
        Some("macro_rules") => {
            t.get(k + 1) == Some(&Tok::Punct('!')) && ident(t.get(k + 2)) == Some(name)
        }
        _ => false,
    }
}

/// Index after the `<...>` group opening at `k` (or `k` if there is none).
fn skip_generics(t: &[Tok], k: usize) -> usize {
    if t.get(k) != Some(&Tok::Punct('<')) {
        return k;
    }
    let mut depth = 0;
    for (j, tok) in t.iter().enumerate().skip(k) {
        match tok {
            Tok::Punct('<') => depth += 1,
            Tok::Punct('>') => {
                depth -= 1;
                if depth == 0 {
                    return j + 1;
                }
            }
            _ => {}
        }
    }
    t.len()
}

/// The last segment of the type path starting at `k` (`a::b::Name<..>` -> `Name`).
fn path_name(t: &[Tok], mut k: usize) -> Option<&str> {
    while matches!(t.get(k), Some(Tok::Punct('&')))
        || matches!(ident(t.get(k)), Some("mut" | "dyn"))
    {
        k += 1;
    }
    let mut name = ident(t.get(k))?;
    while t.get(k + 1) == Some(&Tok::Punct(':')) && t.get(k + 2) == Some(&Tok::Punct(':')) {
        k += 3;
        name = ident(t.get(k))?;
    }
    Some(name)
}

/// For an `impl` or `trait` at `k`: the type (or trait) the block is for, and the index of its `{`.
fn block_head(t: &[Tok], k: usize) -> Option<(&str, usize)> {
    let open = k + t[k..]
        .iter()
        .position(|x| matches!(x, Tok::Punct('{' | ';')))?;
    if t.get(open) != Some(&Tok::Punct('{')) {
        return None;
    }
    if ident(t.get(k)) == Some("trait") {
        return Some((ident(t.get(k + 1))?, open));
    }
    // A trait impl names its type after `for` (not the `for<'a>` of a higher-ranked bound).
    let after_for = (k..open)
        .rfind(|&j| ident(t.get(j)) == Some("for") && t.get(j + 1) != Some(&Tok::Punct('<')));
    let start = after_for.map_or_else(|| skip_generics(t, k + 1), |j| j + 1);
    Some((path_name(t, start)?, open))
}

/// Whether the block opening at `open` has `name` among its direct members.
fn block_defines(t: &[Tok], open: usize, name: &str) -> bool {
    let mut depth = 0;
    for j in open..t.len() {
        match t[j] {
            Tok::Punct('{') => depth += 1,
            Tok::Punct('}') => {
                depth -= 1;
                if depth == 0 {
                    return false;
                }
            }
            _ if depth == 1 && defines_at(t, j, name) => return true,
            _ => {}
        }
    }
    false
}

/// Checks one `file::name` or `file::Type::name`; `Err` says what is wrong.
fn check_item(root: &Path, item: &str) -> Result<(), String> {
    let mut parts = item.split("::");
    let file = parts.next().unwrap_or("");
    let names: Vec<&str> = parts.collect();
    if !file.ends_with(".rs") {
        return Err(format!("`{item}`: {file:?} is not a .rs file"));
    }
    if names.is_empty() || names.len() > 2 || names.iter().any(|n| !n.chars().all(is_ident)) {
        return Err(format!("`{item}`: expected file::name or file::Type::name"));
    }
    let src = fs::read_to_string(root.join(file)).map_err(|e| format!("`{item}`: {file}: {e}"))?;
    let t = tokens(&src);
    let (owner, name) = match names[..] {
        [name] => (None, name),
        [owner, name] => (Some(owner), name),
        _ => unreachable!(),
    };
    let found = match owner {
        None => (0..t.len()).any(|k| defines_at(&t, k, name)),
        Some(owner) => (0..t.len())
            .filter(|&k| matches!(ident(t.get(k)), Some("impl" | "trait")))
            .filter_map(|k| block_head(&t, k))
            .any(|(ty, open)| ty == owner && block_defines(&t, open, name)),
    };
    if found {
        Ok(())
    } else if let Some(owner) = owner {
        Err(format!(
            "`{item}`: no impl or trait block of {owner} with a member {name} in {file}"
        ))
    } else {
        Err(format!("`{item}`: {file} defines no {name}"))
    }
}

/// Checks every backticked text of the third column: an item, or else an existing file.
fn check_references(root: &Path, row: &Row, problems: &mut Vec<String>) {
    let at = format!("line {} (Eq. {})", row.line, row.eq);
    for text in backticked(&row.cell) {
        let result = if text.contains("::") {
            check_item(root, text)
        } else if text.ends_with(".rs") && root.join(text).is_file() {
            Ok(())
        } else {
            Err(format!(
                "`{text}` is neither an existing .rs file nor an item"
            ))
        };
        if let Err(e) = result {
            problems.push(format!("{at}: {e}"));
        }
    }
}

/// All problems of the page `text`, and the number of rows of each kind.
fn check(root: &Path, text: &str) -> (Vec<String>, BTreeMap<String, usize>) {
    let mut problems = Vec::new();
    let rows = rows(text, &mut problems);
    check_numbering(&rows, &mut problems);
    let mut counts = BTreeMap::new();
    for row in &rows {
        if let Some(k) = kind(row, &mut problems) {
            *counts.entry(format!("{k:?}")).or_insert(0) += 1;
        }
        check_references(root, row, &mut problems);
    }
    (problems, counts)
}

fn doc() -> String {
    fs::read_to_string(root().join(DOC)).expect("docs/equations.md")
}

#[test]
fn every_equation_maps_to_existing_code() {
    let (problems, counts) = check(&root(), &doc());
    println!("{DOC}: {counts:?}");
    assert!(
        problems.is_empty(),
        "{DOC} is out of date:\n  {}",
        problems.join("\n  ")
    );
}

/// The checker itself must catch the mistakes it exists for.
#[test]
fn the_checker_catches_typos_and_gaps() {
    let root = root();
    let good = doc();
    let cases = [
        (
            "::anchor_position`",
            "::anchor_positon`",
            "defines no anchor_positon",
        ),
        (
            "TaskSpaceController::wrench`",
            "TaskSpaceController::wrenc`",
            "with a member wrenc",
        ),
        (
            "TaskSpaceController::wrench`",
            "PayloadReference::wrench`",
            "no impl or trait block of PayloadReference",
        ),
        ("kinematics.rs::", "kinematic.rs::", "kinematic.rs"),
        ("| Eq. 12 |", "| Eq. 13 |", "Eq. 12 has no row"),
        (
            "| haptic device dynamics | `",
            "| haptic device dynamics | unclear `",
            "must start with an item",
        ),
        (
            "used only by tests: `fmu-controller/tests/model.rs`",
            "used only by tests: `fmu-controller/tests/modle.rs`",
            "neither an existing .rs file",
        ),
    ];
    for (from, to, expected) in cases {
        assert!(good.contains(from), "the page no longer contains {from:?}");
        let broken = good.replacen(from, to, 1);
        let (problems, _) = check(&root, &broken);
        assert!(
            problems.iter().any(|p| p.contains(expected)),
            "replacing {from:?} by {to:?} was not reported as {expected:?}: {problems:?}"
        );
    }
}

#[test]
fn the_tokenizer_ignores_comments_and_strings() {
    let src = r##"
        // fn in_comment() {}
        /* fn in_block() { /* nested */ } */
        const S: &str = "fn in_string() {";
        const R: &str = r#"fn in_raw() "{"#;
        const C: char = '{';
        const Q: [char; 2] = ['\'', '\u{7b}'];
        struct Holder<'a>(&'a str);
        impl<'a> Holder<'a> { pub fn real(&self) -> char { '}' } }
        impl std::fmt::Debug for Holder<'_> { fn fmt(&self, _: &mut std::fmt::Formatter) -> std::fmt::Result { Ok(()) } }
    "##;
    let t = tokens(src);
    let defines = |name: &str| (0..t.len()).any(|k| defines_at(&t, k, name));
    for absent in ["in_comment", "in_block", "in_string", "in_raw"] {
        assert!(!defines(absent), "{absent} found");
    }
    assert!(defines("real") && defines("Holder") && defines("S"));
    let blocks: Vec<(&str, bool, bool)> = (0..t.len())
        .filter(|&k| ident(t.get(k)) == Some("impl"))
        .filter_map(|k| block_head(&t, k))
        .map(|(ty, open)| {
            (
                ty,
                block_defines(&t, open, "real"),
                block_defines(&t, open, "fmt"),
            )
        })
        .collect();
    assert_eq!(blocks, [("Holder", true, false), ("Holder", false, true)]);
}
