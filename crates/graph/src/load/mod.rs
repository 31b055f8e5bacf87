//! Reading graph files: parse, include subgraphs, prefix their names, flatten.
//!
//! One [`Loader`] walks the root file and, depth first, every subgraph it includes
//! (`subgraph`), each in a [`scope::Scope`] that maps its local names to full names; a file's
//! resources (`resources`) and passes (`passes`, unrolled by `repeat`) land in one
//! [`GraphDesc`]. A repeated subgraph is included once per index value (`instances`), each
//! copy flattened on its own so that `local` can give its parameters its prefix (`exprs`
//! reaches every expression). Once flattened, `switches` checks that every parameter an
//! `enabled_if` or a shader define uses as a switch or selector declares its range.

mod exprs;
mod instances;
mod local;
mod passes;
mod repeat;
mod resources;
mod scope;
mod subgraph;
mod switches;

use crate::error::{Errors, GraphError};
use crate::flat::{At, ExprAt, GraphDesc, ParamDef};
use crate::plan::Location;
use crate::schema::{GraphFile, SCHEMA_VERSION};
use crate::source::{parse_ron, read_text, PathSeg, SourceMap};
use scope::{f, located, Names, Scope};
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::{Path, PathBuf};
use std::rc::Rc;

/// Deepest subgraph nesting accepted.
const MAX_NESTING: usize = 16;

/// Reads a graph file, includes its subgraphs and flattens everything into one description.
pub fn load(path: &Path) -> Result<GraphDesc, Errors> {
    let src = read_text(path)?;
    load_str(path, &src)
}

/// Like [`load`] for text already in memory; subgraph files are read relative to `file`.
pub fn load_str(file: &Path, src: &str) -> Result<GraphDesc, Errors> {
    let mut loader = Loader {
        out: empty(file),
        ranks: HashMap::new(),
        carried_ranges: BTreeSet::new(),
        errors: Errors::default(),
        stack: vec![canonical(file)],
        parsed: HashMap::new(),
    };
    match parse_ron::<GraphFile>(file, src) {
        Ok(graph) => {
            let map = SourceMap::build(src);
            let scope = Scope {
                file,
                map: &map,
                names: Names::default(),
                depth: 0,
                index: Default::default(),
            };
            loader.file(&graph, &scope);
            loader.drop_carried_ranges();
            loader.switch_ranges();
        }
        Err(e) => loader.errors.push(e),
    }
    loader.errors.into_result(loader.out)
}

fn canonical(path: &Path) -> PathBuf {
    path.canonicalize().unwrap_or_else(|_| path.to_path_buf())
}

/// A description with nothing in it yet.
fn empty(file: &Path) -> GraphDesc {
    GraphDesc {
        file: file.to_path_buf(),
        params: BTreeMap::new(),
        ranges: BTreeMap::new(),
        features: Vec::new(),
        uniforms: Vec::new(),
        geometry: Vec::new(),
        textures: Vec::new(),
        buffers: Vec::new(),
        imports: Vec::new(),
        exports: Vec::new(),
        passes: Vec::new(),
        bindings: Vec::new(),
    }
}

struct Loader {
    out: GraphDesc,
    /// Strength of each parameter's winning definition: lower wins.
    ranks: HashMap<String, usize>,
    /// Ranges of parameters that repeated copies made local, under their own names: kept
    /// only where some file still declares the parameter itself (`local`).
    carried_ranges: BTreeSet<String>,
    errors: Errors,
    stack: Vec<PathBuf>,
    /// Subgraph files already read, by canonical path, with their source maps.
    parsed: HashMap<PathBuf, Rc<(GraphFile, SourceMap)>>,
}

impl Loader {
    /// Flattens one file; returns the parameter names its subtree declares.
    fn file(&mut self, g: &GraphFile, s: &Scope) -> BTreeSet<String> {
        if g.version != SCHEMA_VERSION {
            self.errors.push(GraphError::at(
                &s.at(&[f("version")]),
                format!(
                    "unsupported schema version {} (expected {SCHEMA_VERSION})",
                    g.version
                ),
            ));
        }
        self.duplicate_keys(s, &[f("params")], "parameter");
        for (i, _) in g.subgraphs.iter().enumerate() {
            for field in ["params", "imports", "exports", "uniforms"] {
                let path = [f("subgraphs"), PathSeg::Index(i), f(field)];
                self.duplicate_keys(s, &path, "mapping");
            }
        }
        let mut declared: BTreeSet<String> = g.params.keys().cloned().collect();
        for (name, expr) in &g.params {
            let value = s.expr(&expr.0, &[f("params"), PathSeg::key(name)]);
            self.define_param(name, value, 2 * s.depth + 1);
        }
        self.duplicate_keys(s, &[f("ranges")], "range");
        for (name, range) in &g.ranges {
            let location = s.at(&[f("ranges"), PathSeg::key(name)]);
            self.out.ranges.entry(name.clone()).or_insert(At {
                value: *range,
                location,
            });
        }
        self.out
            .features
            .extend(located(&g.features, "features", s));
        // A block an includer maps is registered under the host's name for it.
        let uniforms = located(&g.uniforms, "uniforms", s).into_iter();
        self.out.uniforms.extend(uniforms.map(|u| At {
            value: s.names.block(&u.value),
            location: u.location,
        }));
        for (i, geometry) in g.geometry.iter().enumerate() {
            self.geometry(geometry, i, s);
        }
        if s.is_root() {
            self.out.imports.extend(located(&g.imports, "imports", s));
            self.out.exports.extend(located(&g.exports, "exports", s));
        }
        for (i, t) in g.textures.iter().enumerate() {
            self.texture(t, &[f("textures"), PathSeg::Index(i)], s);
        }
        for (i, b) in g.buffers.iter().enumerate() {
            self.buffer(b, &[f("buffers"), PathSeg::Index(i)], s);
        }
        // A file's own passes come before its subgraphs' in declaration order.
        let mut i = 0;
        while i < g.passes.len() {
            let Some(repeat) = &g.passes[i].repeat else {
                let pass = passes::pass(&g.passes[i], &[f("passes"), PathSeg::Index(i)], s);
                self.out.passes.push(pass);
                i += 1;
                continue;
            };
            let run = g.passes[i..]
                .iter()
                .take_while(|p| p.repeat.as_ref() == Some(repeat))
                .count();
            self.repeated(&g.passes[i..i + run], i, repeat, s);
            i += run;
        }
        for (i, sub) in g.subgraphs.iter().enumerate() {
            let path = [f("subgraphs"), PathSeg::Index(i)];
            declared.extend(match &sub.repeat {
                None => self.subgraph(sub, &path, s),
                Some(repeat) => self.instances(sub, repeat, &path, s),
            });
        }
        declared
    }

    /// A key written twice in one map would silently keep the last value.
    fn duplicate_keys(&mut self, s: &Scope, path: &[PathSeg], what: &str) {
        for d in s.map.duplicate_keys(path) {
            let at = Location {
                file: s.file.to_path_buf(),
                line: d.again.0,
                column: d.again.1,
            };
            let (line, column) = d.first;
            self.errors.push(GraphError::at(
                &at,
                format!(
                    "duplicate {what} `{}` (first written at {line}:{column})",
                    d.key
                ),
            ));
        }
    }

    fn define_param(&mut self, name: &str, value: ExprAt, rank: usize) {
        let stronger = self.ranks.get(name).is_none_or(|&r| rank < r);
        if stronger {
            self.ranks.insert(name.to_owned(), rank);
            self.out.params.insert(name.to_owned(), ParamDef { value });
        }
    }
}
