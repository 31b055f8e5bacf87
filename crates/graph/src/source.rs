//! Source positions of RON values, and RON parsing with positioned errors.
//!
//! serde does not report where a value was written, so [`SourceMap::build`] walks the RON
//! text a second time and records the 1-based line and column of every value by its path
//! (`passes[2].uses[0]`). Errors found after deserialisation point at the text with it.

use crate::error::GraphError;
use serde::de::DeserializeOwned;
use std::fmt;
use std::path::Path;

/// One step of a path from the root value to a nested one.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PathSeg {
    /// A named struct field (also the named fields of an enum variant).
    Field(String),
    /// A list element, a tuple element or a positional enum-variant payload.
    Index(usize),
    /// A map entry, by the key's text (a string key without its quotes).
    Key(String),
}

impl PathSeg {
    /// `Field(name)`.
    pub fn field(name: &str) -> Self {
        PathSeg::Field(name.to_owned())
    }
    /// `Key(key)`.
    pub fn key(key: &str) -> Self {
        PathSeg::Key(key.to_owned())
    }
}

/// Writes a path the way a user reads it: `passes[2].uses[0]`, `params["shadow.size"]`.
pub struct PathDisplay<'a>(pub &'a [PathSeg]);

impl fmt::Display for PathDisplay<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, seg) in self.0.iter().enumerate() {
            match seg {
                PathSeg::Field(n) if i == 0 => write!(f, "{n}")?,
                PathSeg::Field(n) => write!(f, ".{n}")?,
                PathSeg::Index(k) => write!(f, "[{k}]")?,
                PathSeg::Key(k) => write!(f, "[{k:?}]")?,
            }
        }
        Ok(())
    }
}

/// 1-based line and column (in characters) of every value of a RON document, by path.
#[derive(Debug, Clone)]
pub struct SourceMap {
    /// A tree of path segments; node 0 is the root value.
    nodes: Vec<Node>,
}

/// A map key written twice: its text and the line and column of both values.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DuplicateKey {
    /// The key.
    pub key: String,
    /// Where its first value starts.
    pub first: (u32, u32),
    /// Where the value written again starts.
    pub again: (u32, u32),
}

/// One value: where it starts and its nested values.
#[derive(Debug, Clone, Default)]
struct Node {
    start: Option<Start>,
    children: Vec<(PathSeg, u32)>,
}

impl Default for SourceMap {
    fn default() -> Self {
        SourceMap {
            nodes: vec![Node::default()],
        }
    }
}

/// Where a value starts and whether it is a quoted string.
#[derive(Debug, Clone, Copy)]
struct Start {
    line: u32,
    column: u32,
    quoted: bool,
}

impl SourceMap {
    /// Walks RON text and records where each value starts. Enum-variant payloads are
    /// addressed through the variant (`Sampled("x")` at `p`, `"x"` at `p[0]`), `Some(..)` is
    /// transparent. Malformed text never panics; what could be walked is recorded.
    pub fn build(src: &str) -> SourceMap {
        let mut walker = Walker {
            chars: src.chars().collect(),
            pos: 0,
            line: 1,
            column: 1,
            stack: vec![0],
            map: SourceMap::default(),
        };
        walker.skip_trivia();
        while walker.peek() == Some('#') {
            walker.skip_attribute();
            walker.skip_trivia();
        }
        walker.value(0);
        walker.map
    }

    /// Where the value at `path` starts, if the text has it.
    pub fn locate(&self, path: &[PathSeg]) -> Option<(u32, u32)> {
        self.start(path).map(|s| (s.line, s.column))
    }

    fn start(&self, path: &[PathSeg]) -> Option<Start> {
        let mut node = 0usize;
        for seg in path {
            // The last of duplicate keys wins, as in deserialisation.
            let (_, child) = self.nodes[node]
                .children
                .iter()
                .rev()
                .find(|(s, _)| s == seg)?;
            node = *child as usize;
        }
        self.nodes[node].start
    }

    /// Map keys written twice in the map at `path`: the key, where it was first written and
    /// where again (deserialisation silently keeps the last).
    pub fn duplicate_keys(&self, path: &[PathSeg]) -> Vec<DuplicateKey> {
        let mut node = 0usize;
        for seg in path {
            match self.nodes[node]
                .children
                .iter()
                .rev()
                .find(|(s, _)| s == seg)
            {
                Some((_, child)) => node = *child as usize,
                None => return Vec::new(),
            }
        }
        let children = &self.nodes[node].children;
        let at = |i: u32| {
            self.nodes[i as usize]
                .start
                .map_or((1, 1), |s| (s.line, s.column))
        };
        let mut out = Vec::new();
        for (k, (seg, child)) in children.iter().enumerate() {
            let PathSeg::Key(key) = seg else { continue };
            if let Some((_, first)) = children[..k].iter().find(|(s, _)| s == seg) {
                out.push(DuplicateKey {
                    key: key.clone(),
                    first: at(*first),
                    again: at(*child),
                });
            }
        }
        out
    }

    /// Where the text of the value at `path` starts: inside the quotes of a string, so that
    /// a character offset into the string adds to the column.
    pub fn locate_text(&self, path: &[PathSeg]) -> Option<(u32, u32)> {
        self.start(path)
            .map(|s| (s.line, s.column + u32::from(s.quoted)))
    }

    /// Where the value at `path` starts, or else its nearest enclosing value that the text
    /// has (a defaulted field is reported at its struct), or else `1:1`.
    pub fn locate_nearest(&self, path: &[PathSeg]) -> (u32, u32) {
        (0..=path.len())
            .rev()
            .find_map(|n| self.locate(&path[..n]))
            .unwrap_or((1, 1))
    }

    /// Number of recorded values.
    pub fn len(&self) -> usize {
        self.nodes.iter().filter(|n| n.start.is_some()).count()
    }

    /// Whether nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Deepest nesting walked; deeper text is skipped rather than overflowing the stack.
const MAX_DEPTH: usize = 256;

struct Walker {
    chars: Vec<char>,
    pos: usize,
    line: u32,
    column: u32,
    /// Node of the value being walked and its ancestors.
    stack: Vec<u32>,
    map: SourceMap,
}

impl Walker {
    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).copied()
    }

    fn peek_at(&self, ahead: usize) -> Option<char> {
        self.chars.get(self.pos + ahead).copied()
    }

    fn bump(&mut self) -> Option<char> {
        let c = self.peek()?;
        self.pos += 1;
        if c == '\n' {
            self.line += 1;
            self.column = 1;
        } else {
            self.column += 1;
        }
        Some(c)
    }

    fn skip_trivia(&mut self) {
        loop {
            match (self.peek(), self.peek_at(1)) {
                (Some(c), _) if c.is_whitespace() => {
                    self.bump();
                }
                (Some('/'), Some('/')) => {
                    while let Some(c) = self.bump() {
                        if c == '\n' {
                            break;
                        }
                    }
                }
                (Some('/'), Some('*')) => self.skip_block_comment(),
                _ => return,
            }
        }
    }

    fn skip_block_comment(&mut self) {
        let mut depth = 0usize;
        while let Some(c) = self.peek() {
            match (c, self.peek_at(1)) {
                ('/', Some('*')) => {
                    depth += 1;
                    self.bump();
                    self.bump();
                }
                ('*', Some('/')) => {
                    self.bump();
                    self.bump();
                    depth -= 1;
                    if depth == 0 {
                        return;
                    }
                }
                _ => {
                    self.bump();
                }
            }
        }
    }

    /// `#![enable(...)]` and similar attributes before the root value.
    fn skip_attribute(&mut self) {
        let mut depth = 0usize;
        while let Some(c) = self.bump() {
            match c {
                '[' => depth += 1,
                ']' => {
                    depth = depth.saturating_sub(1);
                    if depth == 0 {
                        return;
                    }
                }
                _ => {}
            }
        }
    }

    fn record(&mut self) {
        let start = Start {
            line: self.line,
            column: self.column,
            quoted: self.peek() == Some('"'),
        };
        let node = self.stack.last().copied().unwrap_or(0) as usize;
        self.map.nodes[node].start = Some(start);
    }

    /// Descends into a nested value.
    fn push(&mut self, seg: PathSeg) {
        let child = self.map.nodes.len() as u32;
        self.map.nodes.push(Node::default());
        let parent = self.stack.last().copied().unwrap_or(0) as usize;
        self.map.nodes[parent].children.push((seg, child));
        self.stack.push(child);
    }

    fn pop(&mut self) {
        self.stack.pop();
    }

    fn value(&mut self, depth: usize) {
        self.skip_trivia();
        let Some(c) = self.peek() else { return };
        if depth > MAX_DEPTH {
            self.bump();
            return;
        }
        self.record();
        match c {
            '"' => {
                self.string();
            }
            '\'' => self.char_literal(),
            '[' => self.list(depth),
            '{' => self.map(depth),
            '(' => {
                self.bump();
                self.paren_body(depth);
            }
            'r' if self.raw_string_ahead(1) => {
                self.bump();
                self.raw_string();
            }
            'b' if self.peek_at(1) == Some('"') => {
                self.bump();
                self.string();
            }
            'b' if self.peek_at(1) == Some('r') && self.raw_string_ahead(2) => {
                self.bump();
                self.bump();
                self.raw_string();
            }
            c if c.is_ascii_digit() || matches!(c, '-' | '+' | '.') => {
                self.number();
            }
            c if is_ident_start(c) => self.ident_value(depth),
            _ => {
                self.bump();
            }
        }
    }

    /// Whether a raw string (`r"`, `r#"`, ...) starts `ahead` characters after the cursor.
    fn raw_string_ahead(&self, ahead: usize) -> bool {
        let mut i = ahead;
        while self.peek_at(i) == Some('#') {
            i += 1;
        }
        self.peek_at(i) == Some('"')
    }

    /// Consumes a quoted string with escapes and returns its contents (escapes kept as written).
    fn string(&mut self) -> String {
        self.bump();
        let mut text = String::new();
        while let Some(c) = self.bump() {
            match c {
                '"' => break,
                '\\' => {
                    if let Some(e) = self.bump() {
                        text.push(unescape(e));
                    }
                }
                c => text.push(c),
            }
        }
        text
    }

    /// Consumes `#*"..."#*` after the `r`.
    fn raw_string(&mut self) -> String {
        let mut hashes = 0usize;
        while self.peek() == Some('#') {
            hashes += 1;
            self.bump();
        }
        self.bump();
        let mut text = String::new();
        while let Some(c) = self.bump() {
            if c == '"' && (0..hashes).all(|i| self.peek_at(i) == Some('#')) {
                for _ in 0..hashes {
                    self.bump();
                }
                break;
            }
            text.push(c);
        }
        text
    }

    fn char_literal(&mut self) {
        self.bump();
        while let Some(c) = self.bump() {
            match c {
                '\'' => break,
                '\\' => {
                    self.bump();
                }
                _ => {}
            }
        }
    }

    fn number(&mut self) -> String {
        let mut text = String::new();
        while let Some(c) = self.peek() {
            let exponent_sign = matches!(c, '+' | '-')
                && (text.is_empty() || text.ends_with(['e', 'E']) && !text.starts_with("0x"));
            if c.is_ascii_alphanumeric() || c == '_' || c == '.' || exponent_sign {
                text.push(c);
                self.bump();
            } else {
                break;
            }
        }
        text
    }

    fn ident(&mut self) -> String {
        let mut text = String::new();
        if self.peek() == Some('r') && self.peek_at(1) == Some('#') {
            self.bump();
            self.bump();
        }
        while let Some(c) = self.peek() {
            if is_ident_continue(c) {
                text.push(c);
                self.bump();
            } else {
                break;
            }
        }
        text
    }

    /// An identifier value: `true`, a unit variant, `Some(x)`, `Name(..)`.
    fn ident_value(&mut self, depth: usize) {
        let name = self.ident();
        if name.is_empty() {
            self.bump();
            return;
        }
        self.skip_trivia();
        if self.peek() != Some('(') {
            return;
        }
        self.bump();
        if name == "Some" {
            // `Some(x)` and an implicit `x` address the same value.
            self.value(depth + 1);
            self.skip_trivia();
            if self.peek() == Some(')') {
                self.bump();
            }
        } else {
            self.paren_body(depth);
        }
    }

    /// After `(`: named fields (`a: 1, b: 2`) or positional elements (`1, 2`), up to `)`.
    fn paren_body(&mut self, depth: usize) {
        let mut index = 0usize;
        loop {
            self.skip_trivia();
            match self.peek() {
                None => return,
                Some(')') => {
                    self.bump();
                    return;
                }
                _ => {}
            }
            let start = self.pos;
            if let Some(field) = self.field_name_ahead() {
                self.push(PathSeg::Field(field));
            } else {
                self.push(PathSeg::Index(index));
                index += 1;
            }
            self.value(depth + 1);
            self.pop();
            if self.separator(')') {
                return;
            }
            if self.pos == start {
                self.bump();
            }
        }
    }

    /// If the cursor is at `ident :`, consumes it and returns the identifier.
    fn field_name_ahead(&mut self) -> Option<String> {
        let c = self.peek()?;
        if !is_ident_start(c) {
            return None;
        }
        let saved = (self.pos, self.line, self.column);
        let name = self.ident();
        self.skip_trivia();
        if !name.is_empty() && self.peek() == Some(':') && self.peek_at(1) != Some(':') {
            self.bump();
            return Some(name);
        }
        (self.pos, self.line, self.column) = saved;
        None
    }

    /// Skips a `,` after an element; returns true when the closing bracket was consumed.
    fn separator(&mut self, close: char) -> bool {
        self.skip_trivia();
        match self.peek() {
            Some(',') => {
                self.bump();
                false
            }
            Some(c) if c == close => {
                self.bump();
                true
            }
            _ => false,
        }
    }

    fn list(&mut self, depth: usize) {
        self.bump();
        let mut index = 0usize;
        loop {
            self.skip_trivia();
            match self.peek() {
                None => return,
                Some(']') => {
                    self.bump();
                    return;
                }
                _ => {}
            }
            let start = self.pos;
            self.push(PathSeg::Index(index));
            index += 1;
            self.value(depth + 1);
            self.pop();
            if self.separator(']') {
                return;
            }
            if self.pos == start {
                self.bump();
            }
        }
    }

    fn map(&mut self, depth: usize) {
        self.bump();
        loop {
            self.skip_trivia();
            let start = self.pos;
            let key = match self.peek() {
                None => return,
                Some('}') => {
                    self.bump();
                    return;
                }
                Some('"') => self.string(),
                Some('r') if self.raw_string_ahead(1) => {
                    self.bump();
                    self.raw_string()
                }
                Some(c) if c.is_ascii_digit() || matches!(c, '-' | '+' | '.') => self.number(),
                Some(c) if is_ident_start(c) => self.ident(),
                Some(_) => {
                    self.bump();
                    continue;
                }
            };
            self.skip_trivia();
            if self.peek() == Some(':') {
                self.bump();
            }
            self.push(PathSeg::Key(key));
            self.value(depth + 1);
            self.pop();
            if self.separator('}') {
                return;
            }
            if self.pos == start {
                self.bump();
            }
        }
    }
}

fn is_ident_start(c: char) -> bool {
    c.is_alphabetic() || c == '_'
}

fn is_ident_continue(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

fn unescape(e: char) -> char {
    match e {
        'n' => '\n',
        't' => '\t',
        'r' => '\r',
        '0' => '\0',
        other => other,
    }
}

/// RON options every graph, profile and scene file is read with: `Some(..)` may be omitted.
pub fn ron_options() -> ron::Options {
    ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
}

/// Parses RON text into `T`; a syntax or schema error becomes `file:line:column: message`.
pub fn parse_ron<T: DeserializeOwned>(file: &Path, src: &str) -> Result<T, GraphError> {
    ron_options().from_str(src).map_err(|e| {
        let at = e.span.start;
        GraphError::new(
            file,
            (to_u32(at.line), to_u32(at.col)),
            format!("RON: {}", e.code),
        )
    })
}

/// Reads a file to a string; an I/O failure is an error at `file:1:1`.
pub fn read_source(file: &Path) -> Result<String, GraphError> {
    std::fs::read_to_string(file)
        .map_err(|e| GraphError::new(file, (1, 1), format!("cannot read the file: {e}")))
}

/// Reads and parses a RON file, returning the value and the positions of its text.
pub fn load_ron<T: DeserializeOwned>(file: &Path) -> Result<(T, SourceMap), GraphError> {
    let src = read_source(file)?;
    let value = parse_ron(file, &src)?;
    Ok((value, SourceMap::build(&src)))
}

fn to_u32(n: usize) -> u32 {
    u32::try_from(n).unwrap_or(u32::MAX).max(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use PathSeg::{Field as F, Index as I, Key as K};

    fn f(s: &str) -> PathSeg {
        F(s.to_owned())
    }

    fn k(s: &str) -> PathSeg {
        K(s.to_owned())
    }

    const DOC: &str = r##"#![enable(implicit_some)]
// header comment with "quotes" and (parens)
(
    version: 1,
    params: { "shadow.size": 1024, slices: "min(a, 2)" },
    /* block /* nested */ still comment: x */
    passes: [
        (name: "a", kind: Compute(dispatch: Groups("s/8", 1, 1))),
        (
            name: r#"raw "name""#,
            uses: [Sampled("x"), Color("c\"q", Clear(0, 0, 0, 1.5e-3))],
            shader: Some("s.wgsl"),
        ),
    ],
    tuple: (1, -2.5, 'c', b"bytes"),
)
"##;

    #[test]
    fn locates_fields_lists_and_maps() {
        let m = SourceMap::build(DOC);
        assert_eq!(m.locate(&[]), Some((3, 1)));
        assert_eq!(m.locate(&[f("version")]), Some((4, 14)));
        assert_eq!(m.locate(&[f("params")]), Some((5, 13)));
        assert_eq!(m.locate(&[f("params"), k("shadow.size")]), Some((5, 30)));
        assert_eq!(m.locate(&[f("params"), k("slices")]), Some((5, 44)));
        assert_eq!(m.locate(&[f("passes"), I(0), f("name")]), Some((8, 16)));
        assert_eq!(m.locate(&[f("passes"), I(1)]), Some((9, 9)));
        assert_eq!(m.locate_text(&[f("params"), k("slices")]), Some((5, 45)));
        assert_eq!(m.locate_text(&[f("version")]), Some((4, 14)));
    }

    #[test]
    fn variant_payloads_are_indexed_through_the_variant() {
        let m = SourceMap::build(DOC);
        let kind = [f("passes"), I(0), f("kind")];
        assert_eq!(m.locate(&kind), Some((8, 27)));
        let dispatch = [f("passes"), I(0), f("kind"), f("dispatch")];
        assert_eq!(m.locate(&dispatch), Some((8, 45)));
        let mut x = dispatch.to_vec();
        x.push(I(0));
        assert_eq!(m.locate(&x), Some((8, 52)));
        x[4] = I(2);
        assert_eq!(m.locate(&x), Some((8, 62)));
        let uses = [f("passes"), I(1), f("uses")];
        let at = |tail: &[PathSeg]| m.locate(&[&uses[..], tail].concat());
        assert_eq!(at(&[I(0)]), Some((11, 20)));
        assert_eq!(at(&[I(0), I(0)]), Some((11, 28)));
        assert_eq!(at(&[I(1)]), Some((11, 34)));
        // The escaped quote inside "c\"q" must not end the string early.
        assert_eq!(at(&[I(1), I(1)]), Some((11, 48)));
        assert_eq!(at(&[I(1), I(1), I(3)]), Some((11, 63)));
    }

    #[test]
    fn raw_strings_some_and_literals() {
        let m = SourceMap::build(DOC);
        assert_eq!(m.locate(&[f("passes"), I(1), f("name")]), Some((10, 19)));
        // `Some(..)` is transparent: the path has no extra Index.
        assert_eq!(m.locate(&[f("passes"), I(1), f("shader")]), Some((12, 26)));
        assert_eq!(m.locate(&[f("tuple"), I(1)]), Some((15, 16)));
        assert_eq!(m.locate(&[f("tuple"), I(2)]), Some((15, 22)));
        assert_eq!(m.locate(&[f("tuple"), I(3)]), Some((15, 27)));
        assert_eq!(m.locate(&[f("tuple"), I(4)]), None);
    }

    #[test]
    fn duplicate_map_keys_are_listed() {
        let m = SourceMap::build("(p: {\"a\": 1, \"b\": 2,\n \"a\": 3})");
        assert_eq!(
            m.duplicate_keys(&[f("p")]),
            vec![DuplicateKey {
                key: "a".to_owned(),
                first: (1, 11),
                again: (2, 7)
            }]
        );
        assert_eq!(m.locate(&[f("p"), k("a")]), Some((2, 7)));
        assert!(m.duplicate_keys(&[f("q")]).is_empty());
    }

    #[test]
    fn nearest_falls_back_to_the_enclosing_value() {
        let m = SourceMap::build(DOC);
        let missing = [f("passes"), I(0), f("enabled_if")];
        assert_eq!(m.locate(&missing), None);
        assert_eq!(m.locate_nearest(&missing), (8, 9));
        assert_eq!(PathDisplay(&missing).to_string(), "passes[0].enabled_if");
        assert_eq!(
            PathDisplay(&[f("params"), k("a.b")]).to_string(),
            "params[\"a.b\"]"
        );
    }

    #[test]
    fn malformed_text_never_panics() {
        for src in [
            "", "(", "[(", "{\"a\": ", "/* open", "r#\"x", "(a: b: c", "\u{e9}(", "##",
        ] {
            let _ = SourceMap::build(src);
        }
        let deep = "[".repeat(10_000);
        assert!(SourceMap::build(&deep).len() > MAX_DEPTH);
    }

    #[derive(serde::Deserialize, Debug)]
    #[serde(deny_unknown_fields)]
    struct Small {
        #[allow(dead_code)]
        a: u32,
        b: Option<String>,
    }

    #[test]
    fn parse_errors_carry_file_line_and_column() {
        let file = Path::new("g.ron");
        let ok: Small = parse_ron(file, "(a: 1, b: \"x\")").expect("valid");
        assert_eq!(ok.b.as_deref(), Some("x"));
        let e = parse_ron::<Small>(file, "(\n  a: 1,\n  c: 2)").expect_err("unknown field");
        assert_eq!((e.location.line, e.location.column), (3, 3));
        assert!(e.to_string().starts_with("g.ron:3:3: RON: "), "{e}");
        assert!(e.message.contains("`c`"), "{}", e.message);
        let e = parse_ron::<Small>(file, "(a: 1,\n b: \"x)").expect_err("open string");
        assert_eq!(e.location.line, 2);
    }

    #[test]
    fn unreadable_file_is_an_error_value() {
        let e = read_source(Path::new("/nonexistent/graph.ron")).expect_err("missing");
        assert_eq!((e.location.line, e.location.column), (1, 1));
        assert!(e.message.starts_with("cannot read the file"));
    }
}
