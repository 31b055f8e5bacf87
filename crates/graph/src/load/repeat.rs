//! Repeated passes (`repeat: (index, from, to)`): a run of passes unrolled once per index
//! value, the index bound as a number in every expression and `{index}` in the names. The
//! index's checks serve repeated subgraphs too (`instances`).

use super::passes::pass;
use super::scope::{f, Scope};
use super::Loader;
use crate::error::GraphError;
use crate::names::rename;
use crate::plan::Location;
use crate::resolve::constants::is_identifier;
use crate::schema::{PassDecl, RepeatDecl};
use crate::source::PathSeg;
use std::ops::RangeInclusive;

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
        let Some(values) = self.repeat_values(repeat, &at) else {
            return;
        };
        for value in values {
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

    /// The values of a repeat (written at `at`), or none with the error recorded: the index
    /// must be an identifier, the values 1 to [`MAX_REPEAT`].
    pub(super) fn repeat_values(
        &mut self,
        repeat: &RepeatDecl,
        at: &Location,
    ) -> Option<RangeInclusive<i64>> {
        let count = repeat.to.saturating_sub(repeat.from).saturating_add(1);
        if !is_identifier(&repeat.index) {
            self.errors.push(GraphError::at(
                at,
                format!("repeat index `{}`: expected an identifier", repeat.index),
            ));
            return None;
        }
        if !(1..=MAX_REPEAT).contains(&count) {
            self.errors.push(GraphError::at(
                at,
                format!(
                    "repeat `{}` from {} to {}: expected 1 to {MAX_REPEAT} values",
                    repeat.index, repeat.from, repeat.to
                ),
            ));
            return None;
        }
        Some(repeat.from..=repeat.to)
    }
}

/// `text` with every whole name `index` replaced by `value` (names may hold dots, as
/// `screen.w` does, so `l` in `l.x` is not the index).
pub(super) fn bind_index(text: &str, index: &str, value: i64) -> String {
    rename(text, |name| (name == index).then(|| format!("({value})")))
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
