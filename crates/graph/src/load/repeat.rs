//! Repeated passes (`repeat: (index, from, to)`): a run of passes unrolled once per index
//! value, the index bound as a number in every expression and `{index}` in the names.

use super::passes::pass;
use super::scope::{f, Scope};
use super::Loader;
use crate::error::GraphError;
use crate::resolve::constants::is_identifier;
use crate::schema::{PassDecl, RepeatDecl};
use crate::source::PathSeg;

/// Most copies one repeat may make.
const MAX_REPEAT: i64 = 1024;

impl Loader {
    /// Unrolls a run of passes with the same repeat (the first at declaration index `first`),
    /// value by value.
    pub(super) fn repeated(
        &mut self,
        run: &[PassDecl],
        first: usize,
        repeat: &RepeatDecl,
        s: &Scope,
    ) {
        let at = s.at(&[f("passes"), PathSeg::Index(first), f("repeat")]);
        let count = repeat.to.saturating_sub(repeat.from).saturating_add(1);
        if !is_identifier(&repeat.index) {
            self.errors.push(GraphError::at(
                &at,
                format!("repeat index `{}`: expected an identifier", repeat.index),
            ));
            return;
        }
        if !(1..=MAX_REPEAT).contains(&count) {
            self.errors.push(GraphError::at(
                &at,
                format!(
                    "repeat `{}` from {} to {}: expected 1 to {MAX_REPEAT} values",
                    repeat.index, repeat.from, repeat.to
                ),
            ));
            return;
        }
        for value in repeat.from..=repeat.to {
            *s.index.borrow_mut() = Some((repeat.index.clone(), value));
            for (k, p) in run.iter().enumerate() {
                let mut p = p.clone();
                p.name = p
                    .name
                    .replace(&format!("{{{}}}", repeat.index), &value.to_string());
                let pass = pass(&p, &[f("passes"), PathSeg::Index(first + k)], s);
                self.out.passes.push(pass);
            }
        }
        *s.index.borrow_mut() = None;
    }
}

/// `text` with every whole name `index` replaced by `value` (names may hold dots, as
/// `screen.w` does, so `l` in `l.x` is not the index).
pub(super) fn bind_index(text: &str, index: &str, value: i64) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(start) = rest.find(|c: char| c.is_ascii_alphabetic() || c == '_') {
        let (before, from) = rest.split_at(start);
        out.push_str(before);
        let end = from
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '.'))
            .unwrap_or(from.len());
        let name = &from[..end];
        // A name right after a digit is part of a number (`1e5`).
        let in_number = before.ends_with(|c: char| c.is_ascii_digit() || c == '.');
        if name == index && !in_number {
            out.push_str(&format!("({value})"));
        } else {
            out.push_str(name);
        }
        rest = &from[end..];
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod repeat_tests {
    use super::bind_index;

    #[test]
    fn only_the_whole_index_name_is_bound() {
        assert_eq!(bind_index("l", "l", 3), "(3)");
        assert_eq!(
            bind_index("pow(2, l - 1) + l", "l", 3),
            "pow(2, (3) - 1) + (3)"
        );
        // Other names that contain it, dotted names and exponents keep theirs.
        assert_eq!(
            bind_index("log2(level) + l.x + ll", "l", 3),
            "log2(level) + l.x + ll"
        );
        assert_eq!(bind_index("1e5 * e", "e", 2), "1e5 * (2)");
        assert_eq!(bind_index("-l", "l", -4), "-(-4)");
    }
}
