//! The walk over RON structure that records where each value starts: lists, maps, tuples,
//! structs and enum-variant payloads, down to a depth limit.

use crate::cursor::{is_ident_start, is_number_start, Cursor};
use crate::map::{NodeId, SourceMap, Start, ROOT};
use crate::path::PathSeg;

/// Deepest nesting walked; deeper text is skipped rather than overflowing the stack.
const MAX_DEPTH: usize = 256;

impl SourceMap {
    /// Walks RON text and records where each value starts. Enum-variant payloads are
    /// addressed through the variant (`Sampled("x")` at `p`, `"x"` at `p[0]`), `Some(..)` is
    /// transparent. Malformed text never panics; what could be walked is recorded.
    pub fn build(src: &str) -> SourceMap {
        let mut walker = Walker {
            cur: Cursor::new(src),
            stack: vec![ROOT],
            map: SourceMap::default(),
        };
        walker.cur.skip_trivia();
        while walker.cur.peek() == Some('#') {
            walker.cur.skip_attribute();
            walker.cur.skip_trivia();
        }
        walker.value(0);
        walker.map
    }
}

struct Walker {
    cur: Cursor,
    /// Node of the value being walked and its ancestors.
    stack: Vec<NodeId>,
    map: SourceMap,
}

impl Walker {
    fn current(&self) -> NodeId {
        self.stack.last().copied().unwrap_or(ROOT)
    }

    fn record(&mut self) {
        let start = Start {
            line: self.cur.line,
            column: self.cur.column,
            quoted: self.cur.peek() == Some('"'),
        };
        self.map.set_start(self.current(), start);
    }

    /// Walks one nested value reached through `seg`.
    fn nested(&mut self, seg: PathSeg, depth: usize) {
        let child = self.map.add_child(self.current(), seg);
        self.stack.push(child);
        self.value(depth + 1);
        self.stack.pop();
    }

    fn value(&mut self, depth: usize) {
        self.cur.skip_trivia();
        let Some(c) = self.cur.peek() else { return };
        if depth > MAX_DEPTH {
            self.cur.bump();
            return;
        }
        self.record();
        let cur = &mut self.cur;
        match c {
            '"' => {
                cur.string();
            }
            '\'' => cur.char_literal(),
            '[' => self.list(depth),
            '{' => self.map(depth),
            '(' => {
                cur.bump();
                self.paren_body(depth);
            }
            'r' if cur.raw_string_ahead(1) => {
                cur.bump();
                cur.raw_string();
            }
            'b' if cur.peek_at(1) == Some('"') => {
                cur.bump();
                cur.string();
            }
            'b' if cur.peek_at(1) == Some('r') && cur.raw_string_ahead(2) => {
                cur.bump();
                cur.bump();
                cur.raw_string();
            }
            c if is_number_start(c) => {
                cur.number();
            }
            c if is_ident_start(c) => self.ident_value(depth),
            _ => {
                cur.bump();
            }
        }
    }

    /// An identifier value: `true`, a unit variant, `Some(x)`, `Name(..)`.
    fn ident_value(&mut self, depth: usize) {
        let name = self.cur.ident();
        if name.is_empty() {
            self.cur.bump();
            return;
        }
        self.cur.skip_trivia();
        if self.cur.peek() != Some('(') {
            return;
        }
        self.cur.bump();
        if name == "Some" {
            // `Some(x)` and an implicit `x` address the same value.
            self.value(depth + 1);
            self.cur.skip_trivia();
            if self.cur.peek() == Some(')') {
                self.cur.bump();
            }
        } else {
            self.paren_body(depth);
        }
    }

    /// After `(`: named fields (`a: 1, b: 2`) or positional elements (`1, 2`), up to `)`.
    fn paren_body(&mut self, depth: usize) {
        let mut index = 0usize;
        while let Some(start) = self.element_start(')') {
            let seg = match self.cur.field_name_ahead() {
                Some(field) => PathSeg::Field(field),
                None => {
                    let seg = PathSeg::Index(index);
                    index += 1;
                    seg
                }
            };
            self.nested(seg, depth);
            if self.element_end(')', start) {
                return;
            }
        }
    }

    fn list(&mut self, depth: usize) {
        self.cur.bump();
        let mut index = 0usize;
        while let Some(start) = self.element_start(']') {
            self.nested(PathSeg::Index(index), depth);
            index += 1;
            if self.element_end(']', start) {
                return;
            }
        }
    }

    fn map(&mut self, depth: usize) {
        self.cur.bump();
        while let Some(start) = self.element_start('}') {
            let cur = &mut self.cur;
            let key = match cur.peek() {
                Some('"') => cur.string(),
                Some('r') if cur.raw_string_ahead(1) => {
                    cur.bump();
                    cur.raw_string()
                }
                Some(c) if is_number_start(c) => cur.number(),
                Some(c) if is_ident_start(c) => cur.ident(),
                _ => {
                    cur.bump();
                    continue;
                }
            };
            self.cur.skip_trivia();
            if self.cur.peek() == Some(':') {
                self.cur.bump();
            }
            self.nested(PathSeg::Key(key), depth);
            if self.element_end('}', start) {
                return;
            }
        }
    }

    /// Before an element: `None` at the end of the text or after consuming `close`, else the
    /// offset the element starts at.
    fn element_start(&mut self, close: char) -> Option<usize> {
        self.cur.skip_trivia();
        match self.cur.peek() {
            None => None,
            Some(c) if c == close => {
                self.cur.bump();
                None
            }
            _ => Some(self.cur.offset()),
        }
    }

    /// After an element: skips a `,`; true when `close` was consumed. A step that consumed
    /// nothing skips a character, so malformed text cannot loop.
    fn element_end(&mut self, close: char, start: usize) -> bool {
        self.cur.skip_trivia();
        match self.cur.peek() {
            Some(',') => {
                self.cur.bump();
            }
            Some(c) if c == close => {
                self.cur.bump();
                return true;
            }
            _ => {}
        }
        if self.cur.offset() == start {
            self.cur.bump();
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::DuplicateKey;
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
}
