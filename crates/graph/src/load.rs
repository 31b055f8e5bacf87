//! Reading graph files: parse, include subgraphs, prefix their names, flatten.

use crate::error::{Errors, GraphError};
use crate::flat::{
    At, BufferDef, DispatchDef, DrawDef, ExprAt, GeometryDef, GraphDesc, ImportBinding, NameRef,
    ParamDef, PassDef, PassKindDef, RectDef, TextureDef, TextureExtent, UseDef, UseKind, ViewDef,
};
use crate::plan::Location;
use crate::resolve::constants::is_identifier;
use crate::schema::{
    BufferDecl, DispatchDecl, GraphFile, PassDecl, PassKindDecl, RectDecl, RepeatDecl,
    SubgraphDecl, TextureDecl, UseDecl, SCHEMA_VERSION,
};
use crate::source::{parse_ron, read_text, PathSeg, SourceMap};
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::{Path, PathBuf};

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
        out: GraphDesc {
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
        },
        ranks: HashMap::new(),
        errors: Errors::default(),
        stack: vec![canonical(file)],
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
        }
        Err(e) => loader.errors.push(e),
    }
    loader.errors.into_result(loader.out)
}

fn canonical(path: &Path) -> PathBuf {
    path.canonicalize().unwrap_or_else(|_| path.to_path_buf())
}

/// How the names of one included file map to full names.
#[derive(Default)]
struct Names {
    prefix: String,
    /// Mapped imports and exports: local name -> full name in the including graph.
    renames: HashMap<String, String>,
    /// Where each mapped import was mapped (in the including file).
    import_sites: HashMap<String, Location>,
}

impl Names {
    fn full(&self, local: &str) -> String {
        match self.renames.get(local) {
            Some(full) => full.clone(),
            None => format!("{}{local}", self.prefix),
        }
    }
}

/// One file being flattened.
struct Scope<'a> {
    file: &'a Path,
    map: &'a SourceMap,
    names: Names,
    depth: usize,
    /// The repeat index and its value while a repeated pass is unrolled.
    index: std::cell::RefCell<Option<(String, i64)>>,
}

impl Scope<'_> {
    fn at(&self, path: &[PathSeg]) -> Location {
        let (line, column) = self.map.locate_nearest(path);
        Location {
            file: self.file.to_path_buf(),
            line,
            column,
        }
    }

    fn expr(&self, text: &str, path: &[PathSeg]) -> ExprAt {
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

    fn name_ref(&self, local: &str, path: &[PathSeg]) -> NameRef {
        NameRef {
            full: self.names.full(local),
            local: local.to_owned(),
            location: self.at(path),
        }
    }

    fn is_root(&self) -> bool {
        self.depth == 0
    }
}

fn f(name: &str) -> PathSeg {
    PathSeg::field(name)
}

fn join(base: &[PathSeg], tail: &[PathSeg]) -> Vec<PathSeg> {
    [base, tail].concat()
}

struct Loader {
    out: GraphDesc,
    /// Strength of each parameter's winning definition: lower wins.
    ranks: HashMap<String, usize>,
    errors: Errors,
    stack: Vec<PathBuf>,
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
            for field in ["params", "imports", "exports"] {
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
        self.out
            .uniforms
            .extend(located(&g.uniforms, "uniforms", s));
        for (i, geometry) in g.geometry.iter().enumerate() {
            let at = |segs: &[PathSeg]| {
                let mut path = vec![f("geometry"), PathSeg::Index(i)];
                path.extend_from_slice(segs);
                s.at(&path)
            };
            let attributes = geometry
                .attributes
                .iter()
                .enumerate()
                .map(|(j, a)| {
                    let attr = [f("attributes"), PathSeg::Index(j)];
                    (
                        At {
                            value: a.name.clone(),
                            location: at(&[attr[0].clone(), attr[1].clone(), f("name")]),
                        },
                        At {
                            value: a.format.clone(),
                            location: at(&[attr[0].clone(), attr[1].clone(), f("format")]),
                        },
                    )
                })
                .collect();
            self.out.geometry.push(GeometryDef {
                name: At {
                    value: geometry.name.clone(),
                    location: at(&[f("name")]),
                },
                attributes,
                index: geometry.index.as_ref().map(|index| At {
                    value: index.clone(),
                    location: at(&[f("index")]),
                }),
            });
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
                let pass = pass(&g.passes[i], &[f("passes"), PathSeg::Index(i)], s);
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
            declared.extend(self.subgraph(sub, &path, s));
        }
        declared
    }

    /// Unrolls a run of passes with the same repeat (the first at declaration index `first`),
    /// value by value.
    fn repeated(&mut self, run: &[PassDecl], first: usize, repeat: &RepeatDecl, s: &Scope) {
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

    /// Whether a subgraph mapping names one of the child's imports or exports (`what`).
    fn mapped(
        &mut self,
        name: &str,
        list: &[String],
        what: &str,
        file: &str,
        at: &Location,
    ) -> bool {
        let known = list.iter().any(|n| n == name);
        if !known {
            self.errors.push(GraphError::at(
                at,
                format!(
                    "`{name}` is not an {what} of {file} (it {what}s: {})",
                    list_or_none(list)
                ),
            ));
        }
        known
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

    /// A child's declaration of a mapped import is replaced by the parent's resource.
    fn mapped_import(&mut self, local: &str, format: Option<At<String>>, s: &Scope) -> bool {
        let Some(site) = s.names.import_sites.get(local) else {
            return false;
        };
        self.out.bindings.push(ImportBinding {
            expected_format: format,
            import: local.to_owned(),
            parent: s.names.full(local),
            location: site.clone(),
        });
        true
    }

    fn texture(&mut self, t: &TextureDecl, path: &[PathSeg], s: &Scope) {
        let format = At {
            value: t.format.clone(),
            location: s.at(&join(path, &[f("format")])),
        };
        if self.mapped_import(&t.name, Some(format.clone()), s) {
            return;
        }
        let e = |field: &str, x: &crate::schema::Expr| s.expr(&x.0, &join(path, &[f(field)]));
        self.out.textures.push(TextureDef {
            name: At {
                value: s.names.full(&t.name),
                location: s.at(path),
            },
            format,
            extent: TextureExtent {
                width: e("width", &t.width),
                height: e("height", &t.height),
                depth: e("depth", &t.depth),
                layers: e("layers", &t.layers),
                mips: e("mips", &t.mips),
            },
            dimension: t.dimension,
            history: t.history,
        });
    }

    fn buffer(&mut self, b: &BufferDecl, path: &[PathSeg], s: &Scope) {
        if self.mapped_import(&b.name, None, s) {
            return;
        }
        self.out.buffers.push(BufferDef {
            name: At {
                value: s.names.full(&b.name),
                location: s.at(path),
            },
            size: s.expr(&b.size.0, &join(path, &[f("size")])),
            history: b.history,
        });
    }

    /// Includes one subgraph; returns the parameter names its subtree declares.
    fn subgraph(&mut self, sub: &SubgraphDecl, path: &[PathSeg], s: &Scope) -> BTreeSet<String> {
        let here = s.at(path);
        let fail = |this: &mut Self, message: String| {
            this.errors.push(GraphError::at(&here, message));
            BTreeSet::new()
        };
        if sub.name.is_empty() || sub.name.contains('/') {
            return fail(
                self,
                format!(
                    "subgraph name `{}` must be non-empty and contain no `/`",
                    sub.name
                ),
            );
        }
        if s.depth + 1 > MAX_NESTING {
            return fail(
                self,
                format!("subgraphs nested deeper than {MAX_NESTING} levels"),
            );
        }
        let child_file = s
            .file
            .parent()
            .unwrap_or_else(|| Path::new(""))
            .join(&sub.file);
        let key = canonical(&child_file);
        if let Some(start) = self.stack.iter().position(|p| *p == key) {
            let chain: Vec<String> = self.stack[start..]
                .iter()
                .chain(std::iter::once(&key))
                .map(|p| p.display().to_string())
                .collect();
            return fail(
                self,
                format!("subgraph includes itself: {}", chain.join(" -> ")),
            );
        }
        let src = match read_text(&child_file) {
            Ok(src) => src,
            Err(e) => return fail(self, format!("subgraph `{}`: {}", sub.name, e.message)),
        };
        let child = match parse_ron::<GraphFile>(&child_file, &src) {
            Ok(g) => g,
            Err(e) => {
                self.errors.push(e);
                return BTreeSet::new();
            }
        };
        let names = self.child_names(sub, &child, path, s);
        let map = SourceMap::build(&src);
        let scope = Scope {
            file: &child_file,
            map: &map,
            names,
            depth: s.depth + 1,
            index: Default::default(),
        };
        self.stack.push(key);
        let declared = self.file(&child, &scope);
        self.stack.pop();
        for (name, expr) in &sub.params {
            let at = join(path, &[f("params"), PathSeg::key(name)]);
            if !declared.contains(name) {
                self.errors.push(GraphError::at(
                    &s.at(&at),
                    format!(
                        "subgraph `{}` ({}) has no parameter `{name}`",
                        sub.name, sub.file
                    ),
                ));
                continue;
            }
            self.define_param(name, s.expr(&expr.0, &at), 2 * s.depth);
        }
        declared
    }

    /// Checks the import and export mappings of a subgraph and builds its name table.
    fn child_names(
        &mut self,
        sub: &SubgraphDecl,
        child: &GraphFile,
        path: &[PathSeg],
        s: &Scope,
    ) -> Names {
        let mut names = Names {
            prefix: format!("{}{}/", s.names.prefix, sub.name),
            ..Names::default()
        };
        for (import, parent) in &sub.imports {
            let at = s.at(&join(path, &[f("imports"), PathSeg::key(import)]));
            if self.mapped(import, &child.imports, "import", &sub.file, &at) {
                names.renames.insert(import.clone(), s.names.full(parent));
                names.import_sites.insert(import.clone(), at);
            }
        }
        for (export, parent) in &sub.exports {
            let at = s.at(&join(path, &[f("exports"), PathSeg::key(export)]));
            if self.mapped(export, &child.exports, "export", &sub.file, &at) {
                names.renames.insert(export.clone(), s.names.full(parent));
            }
        }
        for import in &child.imports {
            if !sub.imports.contains_key(import) {
                self.errors.push(GraphError::at(
                    &s.at(path),
                    format!(
                        "subgraph `{}` leaves its import `{import}` unmapped (add it to `imports`)",
                        sub.name
                    ),
                ));
            }
        }
        names
    }
}

/// The names of a list field with the position of each.
fn located(names: &[String], field: &str, s: &Scope) -> Vec<At<String>> {
    names
        .iter()
        .enumerate()
        .map(|(i, name)| At {
            value: name.clone(),
            location: s.at(&[f(field), PathSeg::Index(i)]),
        })
        .collect()
}

fn list_or_none(names: &[String]) -> String {
    if names.is_empty() {
        "nothing".to_owned()
    } else {
        names.join(", ")
    }
}

fn at_string(value: &Option<String>, path: &[PathSeg], s: &Scope) -> Option<At<String>> {
    value.as_ref().map(|v| At {
        value: v.clone(),
        location: s.at(path),
    })
}

fn pass(p: &PassDecl, path: &[PathSeg], s: &Scope) -> PassDef {
    let kind_path = join(path, &[f("kind")]);
    let kind = match &p.kind {
        PassKindDecl::Compute { dispatch } => {
            let d = join(&kind_path, &[f("dispatch")]);
            let arg =
                |i: usize, e: &crate::schema::Expr| s.expr(&e.0, &join(&d, &[PathSeg::Index(i)]));
            PassKindDef::Compute(match dispatch {
                DispatchDecl::Groups(x, y, z) => {
                    DispatchDef::Groups([arg(0, x), arg(1, y), arg(2, z)])
                }
                DispatchDecl::Threads(x, y, z) => {
                    DispatchDef::Threads([arg(0, x), arg(1, y), arg(2, z)])
                }
                DispatchDecl::Indirect(buffer, offset) => DispatchDef::Indirect(
                    s.name_ref(buffer, &join(&d, &[PathSeg::Index(0)])),
                    arg(1, offset),
                ),
            })
        }
        PassKindDecl::Fullscreen => PassKindDef::Fullscreen,
        PassKindDecl::Render {
            vertices,
            instances,
        } => PassKindDef::Render {
            vertices: s.expr(&vertices.0, &join(&kind_path, &[f("vertices")])),
            instances: s.expr(&instances.0, &join(&kind_path, &[f("instances")])),
        },
        PassKindDecl::Draw {
            geometry,
            only,
            topology,
            cull,
            front_face,
            depth_bias,
            slope_bias,
            blend,
        } => PassKindDef::Draw(Box::new(DrawDef {
            geometry: At {
                value: geometry.clone(),
                location: s.at(&join(&kind_path, &[f("geometry")])),
            },
            only: only.clone(),
            topology: *topology,
            cull: *cull,
            front_face: *front_face,
            depth_bias: s.expr(&depth_bias.0, &join(&kind_path, &[f("depth_bias")])),
            slope_bias: s.expr(&slope_bias.0, &join(&kind_path, &[f("slope_bias")])),
            blend: *blend,
        })),
        PassKindDecl::Copy { from, to, region } => PassKindDef::Copy {
            from: s.name_ref(from, &join(&kind_path, &[f("from")])),
            to: s.name_ref(to, &join(&kind_path, &[f("to")])),
            region: region
                .as_ref()
                .map(|r| Box::new(rect(r, &join(&kind_path, &[f("region")]), s))),
        },
    };
    let uses = p
        .uses
        .iter()
        .enumerate()
        .map(|(i, u)| use_def(u, &join(path, &[f("uses"), PathSeg::Index(i)]), s))
        .collect();
    PassDef {
        name: At {
            value: format!("{}{}", s.names.prefix, p.name),
            location: s.at(path),
        },
        kind,
        shader: at_string(&p.shader, &join(path, &[f("shader")]), s),
        entry: at_string(&p.entry, &join(path, &[f("entry")]), s),
        vertex_entry: at_string(&p.vertex_entry, &join(path, &[f("vertex_entry")]), s),
        stage: at_string(&p.stage, &join(path, &[f("stage")]), s),
        uses,
        enabled_if: p
            .enabled_if
            .as_ref()
            .map(|e| s.expr(&e.0, &join(path, &[f("enabled_if")]))),
        viewport: p
            .viewport
            .as_ref()
            .map(|r| rect(r, &join(path, &[f("viewport")]), s)),
        constants: named_exprs(&p.constants, "constants", path, s),
        defines: named_exprs(&p.defines, "defines", path, s),
    }
}

/// A map of named expressions (`constants`, `defines`), each with its position.
fn named_exprs(
    map: &BTreeMap<String, crate::schema::Expr>,
    field: &'static str,
    path: &[PathSeg],
    s: &Scope,
) -> Vec<(At<String>, ExprAt)> {
    map.iter()
        .map(|(name, e)| {
            let at = join(path, &[f(field), PathSeg::key(name)]);
            let name = At {
                value: name.clone(),
                location: s.at(&at),
            };
            (name, s.expr(&e.0, &at))
        })
        .collect()
}

fn rect(r: &RectDecl, path: &[PathSeg], s: &Scope) -> RectDef {
    let field = |name: &'static str, e: &crate::schema::Expr| s.expr(&e.0, &join(path, &[f(name)]));
    RectDef {
        xywh: [
            field("x", &r.x),
            field("y", &r.y),
            field("width", &r.width),
            field("height", &r.height),
        ],
        location: s.at(path),
    }
}

fn use_def(u: &UseDecl, path: &[PathSeg], s: &Scope) -> UseDef {
    let kind = match u {
        UseDecl::Sampled(..) => UseKind::Sampled,
        UseDecl::Filtered(..) => UseKind::Filtered,
        UseDecl::StorageRead(..) => UseKind::StorageRead,
        UseDecl::StorageWrite(..) => UseKind::StorageWrite,
        UseDecl::StorageReadWrite(..) => UseKind::StorageReadWrite,
        UseDecl::Color(_, load, _) => UseKind::Color(load.clone()),
        UseDecl::Depth(_, load, write, _) => UseKind::Depth(load.clone(), *write),
        UseDecl::Uniform(_) => UseKind::Uniform,
    };
    let (name, view) = u.target();
    let name_path = join(path, &[PathSeg::Index(0)]);
    let mut name = if kind == UseKind::Uniform {
        // Uniform blocks are registered by the host under one global name.
        NameRef {
            full: name.to_owned(),
            local: name.to_owned(),
            location: s.at(&name_path),
        }
    } else {
        s.name_ref(name, &name_path)
    };
    // The view is the payload's last element: after the name, a colour's load, a depth's
    // load and write.
    let view_index = match u {
        UseDecl::Color(..) => 2,
        UseDecl::Depth(..) => 3,
        _ => 1,
    };
    let view = view.map(|v| {
        let at = join(path, &[PathSeg::Index(view_index)]);
        let bound = |field: &'static str, e: &Option<crate::schema::Expr>| {
            e.as_ref().map(|e| s.expr(&e.0, &join(&at, &[f(field)])))
        };
        if let Some(binding) = &v.binding {
            name.local = binding.clone();
        }
        ViewDef {
            mip: bound("mip", &v.mip),
            mips: bound("mips", &v.mips),
            layer: bound("layer", &v.layer),
            layers: bound("layers", &v.layers),
            location: s.at(&at),
        }
    });
    UseDef {
        kind,
        name,
        view,
        location: s.at(path),
    }
}

/// Most copies one repeat may make.
const MAX_REPEAT: i64 = 1024;

/// `text` with every whole name `index` replaced by `value` (names may hold dots, as
/// `screen.w` does, so `l` in `l.x` is not the index).
fn bind_index(text: &str, index: &str, value: i64) -> String {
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
