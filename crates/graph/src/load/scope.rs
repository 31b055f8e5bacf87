//! One file being flattened: how its local names map to full names, and where each of its
//! items was written.

use crate::flat::{At, ExprAt, NameRef};
use crate::plan::Location;
use crate::source::{PathSeg, SourceMap};
use std::cell::RefCell;
use std::collections::HashMap;
use std::path::Path;

use super::repeat::bind_index;

/// How the names of one included file map to full names.
#[derive(Default)]
pub(super) struct Names {
    pub(super) prefix: String,
    /// Mapped imports and exports: local name -> full name in the including graph.
    pub(super) renames: HashMap<String, String>,
    /// Where each mapped import was mapped (in the including file).
    pub(super) import_sites: HashMap<String, Location>,
    /// Mapped uniform blocks, the includers' mappings included: name here -> host block.
    pub(super) uniforms: HashMap<String, String>,
}

impl Names {
    pub(super) fn full(&self, local: &str) -> String {
        match self.renames.get(local) {
            Some(full) => full.clone(),
            None => format!("{}{local}", self.prefix),
        }
    }

    /// The host block a uniform block of this file binds.
    pub(super) fn block(&self, local: &str) -> String {
        self.uniforms
            .get(local)
            .cloned()
            .unwrap_or_else(|| local.to_owned())
    }
}

/// One file being flattened.
pub(super) struct Scope<'a> {
    pub(super) file: &'a Path,
    pub(super) map: &'a SourceMap,
    pub(super) names: Names,
    pub(super) depth: usize,
    /// The repeat index and its value while a repeated pass is unrolled.
    pub(super) index: RefCell<Option<(String, i64)>>,
}

impl Scope<'_> {
    pub(super) fn at(&self, path: &[PathSeg]) -> Location {
        let (line, column) = self.map.locate_nearest(path);
        Location {
            file: self.file.to_path_buf(),
            line,
            column,
        }
    }

    pub(super) fn expr(&self, text: &str, path: &[PathSeg]) -> ExprAt {
        let (line, column) = self
            .map
            .locate_text(path)
            .unwrap_or_else(|| self.map.locate_nearest(path));
        let text = match &*self.index.borrow() {
            Some((name, value)) => bind_index(text, name, *value),
            None => text.to_owned(),
        };
        ExprAt {
            text,
            location: Location {
                file: self.file.to_path_buf(),
                line,
                column,
            },
        }
    }

    pub(super) fn name_ref(&self, local: &str, path: &[PathSeg]) -> NameRef {
        NameRef {
            full: self.names.full(local),
            local: local.to_owned(),
            location: self.at(path),
        }
    }

    pub(super) fn is_root(&self) -> bool {
        self.depth == 0
    }
}

pub(super) fn f(name: &str) -> PathSeg {
    PathSeg::field(name)
}

pub(super) fn join(base: &[PathSeg], tail: &[PathSeg]) -> Vec<PathSeg> {
    [base, tail].concat()
}

/// The names of a list field with the position of each.
pub(super) fn located(names: &[String], field: &str, s: &Scope) -> Vec<At<String>> {
    names
        .iter()
        .enumerate()
        .map(|(i, name)| At {
            value: name.clone(),
            location: s.at(&[f(field), PathSeg::Index(i)]),
        })
        .collect()
}

pub(super) fn at_string(value: &Option<String>, path: &[PathSeg], s: &Scope) -> Option<At<String>> {
    value.as_ref().map(|v| At {
        value: v.clone(),
        location: s.at(path),
    })
}
