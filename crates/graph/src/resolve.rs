//! Name resolution and static validation: resources get ids, descriptors and roles; passes get
//! typed accesses checked against formats and features.

use crate::error::{Errors, GraphError};
use crate::flat::{
    BufferDef, DispatchDef, ExprAt, GraphDesc, NameRef, PassDef, PassKindDef, TextureDef, UseKind,
};
use crate::formats::{format_name, parse_feature, parse_format, texture_bytes};
use crate::params::eval;
use crate::plan::{
    Access, BufferDesc, BufferUsages, Constant, Dispatch, Features, LoadOp, Location, PassId,
    PassKind, Rect, ResourceDesc, ResourceId, Role, ShaderRef, TextureDesc, TextureDimension,
    TextureFormat, TextureUsages, Use,
};
use crate::rects::{eval_constants, eval_rect, outside};
use crate::schema::{ColorLoad, DepthLoad, DepthWrite, Dimension};
use std::collections::{BTreeMap, HashMap, HashSet};
use std::path::PathBuf;
use wgpu_types::TextureFormatFeatureFlags;

/// A declared resource with its evaluated descriptor.
#[derive(Debug, Clone)]
pub(crate) struct Declared {
    pub name: String,
    pub origin: Location,
    pub role: Role,
    /// Listed in `exports` (an import may be exported too).
    pub exported: bool,
    pub desc: ResourceDesc,
    pub bytes: u64,
}

impl Declared {
    /// Whether the frame starts with meaningful contents (host-provided or last frame's).
    pub fn has_initial_contents(&self) -> bool {
        matches!(self.role, Role::Import | Role::History)
    }
}

/// A pass after resolution, enabled or not.
#[derive(Debug, Clone)]
pub(crate) struct Resolved {
    pub id: PassId,
    pub name: String,
    pub origin: Location,
    /// `Some(condition)` when a false `enabled_if` removed it.
    pub disabled_by: Option<String>,
    pub kind: PassKind,
    pub shader: Option<ShaderRef>,
    pub uses: Vec<Use>,
    pub uniforms: Vec<String>,
    pub viewport: Option<Rect>,
    pub constants: Vec<Constant>,
}

/// Everything resolution produced.
pub(crate) struct Resolution {
    pub features: Features,
    pub resources: Vec<Declared>,
    pub passes: Vec<Resolved>,
}

/// Resolves and validates `desc` under evaluated parameters, collecting every error.
pub(crate) fn resolve(
    desc: &GraphDesc,
    params: &BTreeMap<String, f64>,
) -> Result<Resolution, Errors> {
    let mut errors = Errors::default();
    let features = features(desc, &mut errors);
    let mut resources = Vec::new();
    let mut index: HashMap<String, ResourceId> = HashMap::new();
    let mut seen: HashMap<String, Location> = HashMap::new();
    let declared_names = desc
        .textures
        .iter()
        .map(|t| &t.name)
        .chain(desc.buffers.iter().map(|b| &b.name));
    for name in declared_names {
        if let Some(first) = seen.get(&name.value) {
            errors.push(GraphError::at(
                &name.location,
                format!(
                    "duplicate resource name `{}` (first declared at {}:{}:{})",
                    name.value,
                    first.file.display(),
                    first.line,
                    first.column
                ),
            ));
        } else {
            seen.insert(name.value.clone(), name.location.clone());
        }
    }
    let roles = Roles::new(desc, &seen, &mut errors);
    for t in &desc.textures {
        if let Some(d) = texture(t, params, features, &roles, &mut errors) {
            index
                .entry(d.name.clone())
                .or_insert(ResourceId(resources.len() as u32));
            resources.push(d);
        }
    }
    for b in &desc.buffers {
        if let Some(d) = buffer(b, params, &roles, &mut errors) {
            index
                .entry(d.name.clone())
                .or_insert(ResourceId(resources.len() as u32));
            resources.push(d);
        }
    }
    // Resources that failed to evaluate are still known names, so uses of them are not
    // reported a second time as unknown.
    let failed: HashSet<&str> = seen
        .keys()
        .filter(|n| !index.contains_key(*n))
        .map(String::as_str)
        .collect();
    let uniforms: HashSet<&str> = desc.uniforms.iter().map(|u| u.value.as_str()).collect();
    let mut ctx = PassContext {
        params,
        features,
        resources: &resources,
        index: &index,
        failed: &failed,
        uniforms: &uniforms,
        errors: &mut errors,
    };
    let mut pass_names: HashMap<&str, &Location> = HashMap::new();
    let mut passes = Vec::new();
    for (i, p) in desc.passes.iter().enumerate() {
        if let Some(first) = pass_names.insert(&p.name.value, &p.name.location) {
            ctx.errors.push(GraphError::at(
                &p.name.location,
                format!(
                    "duplicate pass name `{}` (first declared at {}:{}:{})",
                    p.name.value,
                    first.file.display(),
                    first.line,
                    first.column
                ),
            ));
        }
        if let Some(r) = ctx.pass(PassId(i as u32), p) {
            passes.push(r);
        }
    }
    check_bindings(desc, &resources, &index, &failed, &mut errors);
    errors.into_result(Resolution {
        features,
        resources,
        passes,
    })
}

fn features(desc: &GraphDesc, errors: &mut Errors) -> Features {
    let mut all = Features::empty();
    for f in &desc.features {
        match parse_feature(&f.value) {
            Some(feature) => all |= feature,
            None => errors.push(GraphError::at(
                &f.location,
                format!(
                    "unknown feature `{}` (expected a wgpu feature name in snake case, e.g. \
                     `float32_filterable`)",
                    f.value
                ),
            )),
        }
    }
    all
}

/// Which names are imported, exported or kept across frames.
struct Roles {
    imports: HashSet<String>,
    exports: HashSet<String>,
}

impl Roles {
    fn new(desc: &GraphDesc, declared: &HashMap<String, Location>, errors: &mut Errors) -> Roles {
        let mut check = |list: &[crate::flat::At<String>], what: &str| {
            let mut out = HashSet::new();
            for name in list {
                if !declared.contains_key(&name.value) {
                    errors.push(GraphError::at(
                        &name.location,
                        format!(
                            "unknown resource `{}` in {what} (declare it in `textures` or `buffers`)",
                            name.value
                        ),
                    ));
                } else if !out.insert(name.value.clone()) {
                    errors.push(GraphError::at(
                        &name.location,
                        format!("`{}` is listed twice in {what}", name.value),
                    ));
                }
            }
            out
        };
        let imports = check(&desc.imports, "imports");
        let exports = check(&desc.exports, "exports");
        Roles { imports, exports }
    }

    fn role(&self, name: &str, history: bool, at: &Location, errors: &mut Errors) -> Role {
        let imported = self.imports.contains(name);
        if imported && history {
            errors.push(GraphError::at(
                at,
                format!("`{name}` is imported and so cannot be a history resource"),
            ));
        }
        if imported {
            Role::Import
        } else if history {
            Role::History
        } else if self.exports.contains(name) {
            Role::Export
        } else {
            Role::Transient
        }
    }
}

/// Evaluates a count: a whole number of at least `min`.
pub(crate) fn count(
    e: &ExprAt,
    params: &BTreeMap<String, f64>,
    what: &str,
    min: f64,
) -> Result<u64, GraphError> {
    let v = eval(e, params)?;
    let fail =
        |why: String| GraphError::at(&e.location, format!("{what} `{}` gives {v}: {why}", e.text));
    if !v.is_finite() {
        return Err(fail("expected a finite number".to_owned()));
    }
    if v.fract() != 0.0 {
        return Err(fail(
            "expected a whole number (use floor, ceil or round)".to_owned(),
        ));
    }
    if v < min {
        return Err(fail(format!("expected at least {min}")));
    }
    if v > u32::MAX as f64 * 65536.0 {
        return Err(fail("too large".to_owned()));
    }
    Ok(v as u64)
}

pub(crate) fn count32(
    e: &ExprAt,
    params: &BTreeMap<String, f64>,
    what: &str,
    min: f64,
) -> Result<u32, GraphError> {
    let v = count(e, params, what, min)?;
    u32::try_from(v).map_err(|_| {
        GraphError::at(
            &e.location,
            format!(
                "{what} `{}` gives {v}: expected at most {}",
                e.text,
                u32::MAX
            ),
        )
    })
}

fn texture(
    t: &TextureDef,
    params: &BTreeMap<String, f64>,
    features: Features,
    roles: &Roles,
    errors: &mut Errors,
) -> Option<Declared> {
    let name = &t.name.value;
    let format = parse_format(&t.format.value);
    if format.is_none() {
        errors.push(GraphError::at(
            &t.format.location,
            format!(
                "unknown texture format `{}` of `{name}` (expected a wgpu-types name such as \
                 `rgba16float`, `r32uint` or `depth32float`)",
                t.format.value
            ),
        ));
    }
    let mut dim =
        |e: &ExprAt, what: &str| match count32(e, params, &format!("{what} of `{name}`"), 1.0) {
            Ok(v) => Some(v),
            Err(err) => {
                errors.push(err);
                None
            }
        };
    let x = &t.extent;
    let (w, h, d, layers, mips) = (
        dim(&x.width, "width"),
        dim(&x.height, "height"),
        dim(&x.depth, "depth"),
        dim(&x.layers, "layers"),
        dim(&x.mips, "mips"),
    );
    let (format, w, h, d, layers, mips) = (format?, w?, h?, d?, layers?, mips?);
    let (dimension, third) = match t.dimension {
        Dimension::D2 => {
            if d != 1 {
                errors.push(GraphError::at(
                    &x.depth.location,
                    format!("`{name}` is 2D: depth must be 1 (use `layers` or `dimension: D3`)"),
                ));
            }
            (TextureDimension::D2, layers)
        }
        Dimension::D3 => {
            if layers != 1 {
                errors.push(GraphError::at(
                    &x.layers.location,
                    format!("`{name}` is 3D: layers must be 1"),
                ));
            }
            (TextureDimension::D3, d)
        }
    };
    let largest = match dimension {
        TextureDimension::D3 => w.max(h).max(d),
        _ => w.max(h),
    };
    let max_mips = 32 - largest.leading_zeros();
    if mips > max_mips {
        errors.push(GraphError::at(
            &x.mips.location,
            format!(
                "`{name}` has {mips} mips but a {largest}-texel extent allows at most {max_mips}"
            ),
        ));
        return None;
    }
    let required = format.required_features();
    if !features.contains(required) {
        errors.push(GraphError::at(
            &t.format.location,
            format!(
                "format `{}` of `{name}` needs the feature(s) {required:?}; add it to `features`",
                t.format.value
            ),
        ));
    }
    let size = [w, h, third];
    let role = roles.role(name, t.history, &t.name.location, errors);
    Some(Declared {
        name: name.clone(),
        origin: t.name.location.clone(),
        role,
        exported: roles.exports.contains(name),
        bytes: texture_bytes(format, dimension, size, mips),
        desc: ResourceDesc::Texture(TextureDesc {
            format,
            dimension,
            size,
            mip_level_count: mips,
            usage: TextureUsages::empty(),
        }),
    })
}

fn buffer(
    b: &BufferDef,
    params: &BTreeMap<String, f64>,
    roles: &Roles,
    errors: &mut Errors,
) -> Option<Declared> {
    let name = &b.name.value;
    let size = match count(&b.size, params, &format!("size of `{name}`"), 4.0) {
        Ok(v) => v,
        Err(e) => {
            errors.push(e);
            return None;
        }
    };
    if !size.is_multiple_of(4) {
        errors.push(GraphError::at(
            &b.size.location,
            format!("size of `{name}` is {size} bytes: expected a multiple of 4"),
        ));
    }
    let role = roles.role(name, b.history, &b.name.location, errors);
    Some(Declared {
        name: name.clone(),
        origin: b.name.location.clone(),
        role,
        exported: roles.exports.contains(name),
        bytes: size,
        desc: ResourceDesc::Buffer(BufferDesc {
            size,
            usage: BufferUsages::empty(),
        }),
    })
}

/// Subgraph imports must be fed a resource of the format the subgraph declares.
fn check_bindings(
    desc: &GraphDesc,
    resources: &[Declared],
    index: &HashMap<String, ResourceId>,
    failed: &HashSet<&str>,
    errors: &mut Errors,
) {
    for b in &desc.bindings {
        if failed.contains(b.parent.as_str()) {
            // Its own error was reported where it was declared.
            continue;
        }
        let Some(id) = index.get(&b.parent) else {
            errors.push(GraphError::at(
                &b.location,
                format!(
                    "import `{}` is mapped to `{}`, which is not a resource of the including graph",
                    b.import, b.parent
                ),
            ));
            continue;
        };
        let actual = &resources[id.0 as usize].desc;
        match (&b.expected_format, actual) {
            (Some(expected), ResourceDesc::Texture(t)) => {
                if parse_format(&expected.value) != Some(t.format) {
                    errors.push(GraphError::at(
                        &b.location,
                        format!(
                            "import `{}` expects format `{}` (declared at {}:{}:{}), but `{}` is `{}`",
                            b.import,
                            expected.value,
                            expected.location.file.display(),
                            expected.location.line,
                            expected.location.column,
                            b.parent,
                            format_name(t.format)
                        ),
                    ));
                }
            }
            (Some(_), ResourceDesc::Buffer(_)) => errors.push(GraphError::at(
                &b.location,
                format!(
                    "import `{}` is a texture, but `{}` is a buffer",
                    b.import, b.parent
                ),
            )),
            (None, ResourceDesc::Texture(_)) => errors.push(GraphError::at(
                &b.location,
                format!(
                    "import `{}` is a buffer, but `{}` is a texture",
                    b.import, b.parent
                ),
            )),
            (None, ResourceDesc::Buffer(_)) => {}
        }
    }
}

struct PassContext<'a> {
    params: &'a BTreeMap<String, f64>,
    features: Features,
    resources: &'a [Declared],
    index: &'a HashMap<String, ResourceId>,
    failed: &'a HashSet<&'a str>,
    uniforms: &'a HashSet<&'a str>,
    errors: &'a mut Errors,
}

fn load_op_color(load: &ColorLoad) -> LoadOp {
    match load {
        ColorLoad::Load => LoadOp::Load,
        ColorLoad::Clear(r, g, b, a) => LoadOp::Clear([*r, *g, *b, *a]),
    }
}

fn load_op_depth(load: &DepthLoad) -> LoadOp {
    match load {
        DepthLoad::Load => LoadOp::Load,
        DepthLoad::Clear(d) => LoadOp::Clear([*d, 0.0, 0.0, 0.0]),
    }
}

impl PassContext<'_> {
    fn err(&mut self, at: &Location, message: String) {
        self.errors.push(GraphError::at(at, message));
    }

    fn lookup(&mut self, name: &NameRef, pass: &str) -> Option<ResourceId> {
        if let Some(id) = self.index.get(&name.full) {
            return Some(*id);
        }
        if !self.failed.contains(name.full.as_str()) {
            self.err(
                &name.location,
                format!(
                    "pass `{pass}` uses unknown resource `{}` (declare it in `textures` or `buffers`)",
                    name.full
                ),
            );
        }
        None
    }

    fn pass(&mut self, id: PassId, p: &PassDef) -> Option<Resolved> {
        let name = p.name.value.clone();
        let disabled_by = match &p.enabled_if {
            None => None,
            Some(cond) => match eval(cond, self.params) {
                Ok(v) if v != 0.0 && !v.is_nan() => None,
                Ok(_) => Some(cond.text.clone()),
                Err(e) => {
                    self.errors.push(e);
                    None
                }
            },
        };
        let enabled = disabled_by.is_none();
        let mut uses = Vec::new();
        let mut uniforms = Vec::new();
        let mut ok = true;
        for u in &p.uses {
            if u.kind == UseKind::Uniform {
                if !self.uniforms.contains(u.name.full.as_str()) {
                    self.err(
                        &u.name.location,
                        format!(
                            "pass `{name}` binds unknown uniform block `{}` (declare it in `uniforms`)",
                            u.name.full
                        ),
                    );
                }
                uniforms.push(u.name.full.clone());
                continue;
            }
            let access = match &u.kind {
                UseKind::Sampled => Access::Sampled,
                UseKind::Filtered => Access::Filtered,
                UseKind::StorageRead => Access::StorageRead,
                UseKind::StorageWrite => Access::StorageWrite,
                UseKind::StorageReadWrite => Access::StorageReadWrite,
                UseKind::Color(load) => Access::Color {
                    load: load_op_color(load),
                    store: false,
                },
                UseKind::Depth(load, write) => Access::Depth {
                    load: load_op_depth(load),
                    write: *write == DepthWrite::ReadWrite,
                    store: false,
                },
                UseKind::Uniform => continue,
            };
            ok &= self.push_use(&mut uses, &u.name, access, &name);
        }
        let kind = self.kind(p, &mut uses, enabled, &mut ok);
        self.check_kind(p);
        let attachment = self.check_attachment_sizes(p, &uses);
        let viewport = match (&p.viewport, enabled) {
            (Some(r), true) => self.viewport(p, r, attachment),
            _ => None,
        };
        let constants = if enabled {
            eval_constants(&p.constants, self.params, &name).unwrap_or_else(|errors| {
                ok = false;
                self.errors.extend(errors);
                Vec::new()
            })
        } else {
            Vec::new()
        };
        let shader = match (&p.shader, &p.entry) {
            (Some(path), Some(entry)) => Some(ShaderRef {
                path: PathBuf::from(&path.value),
                entry: entry.value.clone(),
                vertex_entry: p.vertex_entry.as_ref().map(|v| v.value.clone()),
            }),
            _ => None,
        };
        let kind = kind?;
        ok.then_some(Resolved {
            id,
            name,
            origin: p.name.location.clone(),
            disabled_by,
            kind,
            shader,
            uses,
            uniforms,
            viewport,
            constants,
        })
    }

    /// A draw's viewport, evaluated and checked against its attachments' size.
    fn viewport(
        &mut self,
        p: &PassDef,
        r: &crate::flat::RectDef,
        attachment: Option<(String, [u32; 2])>,
    ) -> Option<Rect> {
        let pass = &p.name.value;
        if !matches!(p.kind, PassKindDef::Fullscreen | PassKindDef::Render { .. }) {
            self.err(
                &r.location,
                format!("pass `{pass}` does not draw: a viewport applies to Fullscreen and Render passes"),
            );
            return None;
        }
        let rect = eval_rect(r, self.params, &format!("viewport of pass `{pass}`"))
            .map_err(|errors| self.errors.extend(errors))
            .ok()?;
        let (name, size) = attachment?;
        if let Some(why) = outside(rect, size) {
            self.err(
                &r.location,
                format!("viewport of pass `{pass}` on attachment `{name}`: {why}"),
            );
        }
        Some(rect)
    }

    /// Resolves a use, checks it against the resource and records it; false on error.
    fn push_use(
        &mut self,
        uses: &mut Vec<Use>,
        name: &NameRef,
        access: Access,
        pass: &str,
    ) -> bool {
        let Some(id) = self.lookup(name, pass) else {
            return false;
        };
        // An indirect argument buffer may also be read as storage in the same pass.
        let compatible = |a: &Access, b: &Access| {
            matches!(
                (a, b),
                (Access::Indirect, Access::StorageRead) | (Access::StorageRead, Access::Indirect)
            )
        };
        if let Some(previous) = uses
            .iter()
            .find(|u| u.resource == id && !compatible(&u.access, &access))
        {
            self.err(
                &name.location,
                format!(
                    "pass `{pass}` uses `{}` twice (first at {}:{}); one access per resource and pass",
                    name.full, previous.origin.line, previous.origin.column
                ),
            );
            return false;
        }
        let ok = self.check_access(id, &access, name, pass);
        uses.push(Use {
            resource: id,
            access,
            local_name: name.local.clone(),
            origin: name.location.clone(),
        });
        ok
    }

    fn check_access(
        &mut self,
        id: ResourceId,
        access: &Access,
        name: &NameRef,
        pass: &str,
    ) -> bool {
        let r = &self.resources[id.0 as usize];
        let what = access.ron_name();
        let texture = match &r.desc {
            ResourceDesc::Texture(t) => t,
            ResourceDesc::Buffer(_) => {
                let buffer_ok = matches!(
                    access,
                    Access::StorageRead
                        | Access::StorageWrite
                        | Access::StorageReadWrite
                        | Access::Indirect
                        | Access::CopySrc
                        | Access::CopyDst
                        | Access::CopyDstRegion
                );
                if !buffer_ok {
                    self.err(
                        &name.location,
                        format!(
                            "pass `{pass}`: `{}` is a buffer; {what} needs a texture",
                            r.name
                        ),
                    );
                }
                return buffer_ok;
            }
        };
        let f = texture.format;
        let ff = f.guaranteed_format_features(self.features);
        let fail = |this: &mut Self, why: String| {
            this.err(
                &name.location,
                format!(
                    "pass `{pass}`: {what} access to `{}` ({}): {why}",
                    r.name,
                    format_name(f)
                ),
            );
            false
        };
        let storage = |flag: TextureFormatFeatureFlags, mode: &str| {
            if f.is_depth_stencil_format() {
                Some("a depth format cannot be a storage texture".to_owned())
            } else if !ff.allowed_usages.contains(TextureUsages::STORAGE_BINDING)
                || !ff.flags.contains(flag)
            {
                Some(format!(
                    "the format has no {mode} storage binding under the declared features"
                ))
            } else {
                None
            }
        };
        let problem = match access {
            Access::Indirect => Some("indirect arguments must be a buffer".to_owned()),
            Access::Sampled => (!ff.allowed_usages.contains(TextureUsages::TEXTURE_BINDING))
                .then(|| "the format cannot be bound as a texture".to_owned()),
            Access::Filtered => filter_problem(f, self.features, ff.flags),
            Access::StorageRead => {
                storage(TextureFormatFeatureFlags::STORAGE_READ_ONLY, "read-only")
            }
            Access::StorageWrite => {
                storage(TextureFormatFeatureFlags::STORAGE_WRITE_ONLY, "write-only")
            }
            Access::StorageReadWrite => storage(
                TextureFormatFeatureFlags::STORAGE_READ_WRITE,
                "read-write (only r32float, r32uint and r32sint have one)",
            ),
            Access::Color { .. } => {
                if f.has_depth_aspect() || f.has_stencil_aspect() {
                    Some("a colour attachment needs a colour format; use Depth".to_owned())
                } else if !ff.allowed_usages.contains(TextureUsages::RENDER_ATTACHMENT) {
                    Some("the format cannot be a render attachment".to_owned())
                } else if texture.dimension != TextureDimension::D2 {
                    Some("attachments must be 2D".to_owned())
                } else {
                    None
                }
            }
            Access::Depth { .. } => (!f.has_depth_aspect()).then(|| {
                "a depth attachment needs a depth format (depth16unorm, depth24plus, \
                 depth24plus-stencil8, depth32float or depth32float-stencil8)"
                    .to_owned()
            }),
            Access::CopySrc | Access::CopyDst | Access::CopyDstRegion => None,
        };
        match problem {
            Some(why) => fail(self, why),
            None => true,
        }
    }

    fn kind(
        &mut self,
        p: &PassDef,
        uses: &mut Vec<Use>,
        enabled: bool,
        ok: &mut bool,
    ) -> Option<PassKind> {
        let pass = p.name.value.clone();
        let num = |this: &mut Self, e: &ExprAt, what: &str, min: f64| {
            if !enabled {
                return Some(0);
            }
            match count32(e, this.params, &format!("{what} of pass `{pass}`"), min) {
                Ok(v) => Some(v),
                Err(err) => {
                    this.errors.push(err);
                    None
                }
            }
        };
        match &p.kind {
            PassKindDef::Compute(d) => {
                let dispatch = match d {
                    DispatchDef::Groups(xyz) | DispatchDef::Threads(xyz) => {
                        let x = num(self, &xyz[0], "dispatch x", 1.0);
                        let y = num(self, &xyz[1], "dispatch y", 1.0);
                        let z = num(self, &xyz[2], "dispatch z", 1.0);
                        let v = [x?, y?, z?];
                        if matches!(d, DispatchDef::Groups(_)) {
                            Dispatch::Groups(v)
                        } else {
                            Dispatch::Threads(v)
                        }
                    }
                    DispatchDef::Indirect(buffer, offset) => {
                        let off = num(self, offset, "indirect offset", 0.0);
                        *ok &= self.push_use(uses, buffer, Access::Indirect, &p.name.value);
                        let id = self.index.get(&buffer.full).copied()?;
                        let off = u64::from(off?);
                        self.check_indirect(id, off, offset, enabled);
                        Dispatch::Indirect {
                            buffer: id,
                            offset: off,
                        }
                    }
                };
                Some(PassKind::Compute(dispatch))
            }
            PassKindDef::Fullscreen => Some(PassKind::Fullscreen),
            PassKindDef::Render {
                vertices,
                instances,
            } => {
                let v = num(self, vertices, "vertex count", 1.0);
                let i = num(self, instances, "instance count", 1.0);
                Some(PassKind::Render {
                    vertices: v?,
                    instances: i?,
                })
            }
            PassKindDef::Copy { from, to, region } => {
                *ok &= self.push_use(uses, from, Access::CopySrc, &p.name.value);
                let dst = match region {
                    Some(_) => Access::CopyDstRegion,
                    None => Access::CopyDst,
                };
                *ok &= self.push_use(uses, to, dst, &p.name.value);
                let (from_id, to_id) = (
                    self.index.get(&from.full).copied()?,
                    self.index.get(&to.full).copied()?,
                );
                let region = match (region, enabled) {
                    (Some(r), true) => {
                        let what = format!("region of pass `{pass}`");
                        match eval_rect(r, self.params, &what) {
                            Ok(rect) => Some((rect, r.location.clone())),
                            Err(errors) => {
                                self.errors.extend(errors);
                                return None;
                            }
                        }
                    }
                    _ => None,
                };
                match &region {
                    Some((rect, at)) => self.check_copy_region(from_id, to_id, *rect, at),
                    None => self.check_copy(from_id, to_id, to),
                }
                Some(PassKind::Copy {
                    from: from_id,
                    to: to_id,
                    region: region.map(|(rect, _)| rect),
                })
            }
        }
    }

    fn check_indirect(&mut self, id: ResourceId, offset: u64, at: &ExprAt, enabled: bool) {
        let r = &self.resources[id.0 as usize];
        if !enabled || !matches!(r.desc, ResourceDesc::Buffer(_)) {
            return;
        }
        if !offset.is_multiple_of(4) || offset + 12 > r.bytes {
            self.err(
                &at.location,
                format!(
                    "indirect offset {offset} into `{}` ({} bytes): expected a multiple of 4 with \
                     12 bytes of arguments after it",
                    r.name, r.bytes
                ),
            );
        }
    }

    fn check_copy(&mut self, from: ResourceId, to: ResourceId, at: &NameRef) {
        let (a, b) = (
            &self.resources[from.0 as usize],
            &self.resources[to.0 as usize],
        );
        let problem = match (&a.desc, &b.desc) {
            (ResourceDesc::Texture(x), ResourceDesc::Texture(y)) => {
                (x.format != y.format || x.size != y.size || x.dimension != y.dimension).then(|| {
                    format!(
                        "copy from `{}` ({} {:?}) to `{}` ({} {:?}): expected the same format and extent",
                        a.name,
                        format_name(x.format),
                        x.size,
                        b.name,
                        format_name(y.format),
                        y.size
                    )
                })
            }
            (ResourceDesc::Buffer(_), ResourceDesc::Buffer(_)) => (b.bytes < a.bytes).then(|| {
                format!(
                    "copy from `{}` ({} bytes) to `{}` ({} bytes): the destination is smaller",
                    a.name, a.bytes, b.name, b.bytes
                )
            }),
            _ => Some(format!(
                "copy from `{}` to `{}`: expected two textures or two buffers",
                a.name, b.name
            )),
        };
        if let Some(m) = problem {
            self.err(&at.location, m);
        }
    }

    /// A rectangle copy: two textures of one format, the rectangle inside both.
    fn check_copy_region(&mut self, from: ResourceId, to: ResourceId, rect: Rect, at: &Location) {
        let (a, b) = (
            &self.resources[from.0 as usize],
            &self.resources[to.0 as usize],
        );
        let (ResourceDesc::Texture(x), ResourceDesc::Texture(y)) = (&a.desc, &b.desc) else {
            let m = format!(
                "copy from `{}` to `{}`: a region copies between textures; buffers copy whole",
                a.name, b.name
            );
            return self.err(at, m);
        };
        let mut problems = Vec::new();
        if x.format != y.format {
            problems.push(format!(
                "copy from `{}` ({}) to `{}` ({}): expected the same format",
                a.name,
                format_name(x.format),
                b.name,
                format_name(y.format)
            ));
        }
        for (name, t) in [(&a.name, x), (&b.name, y)] {
            if let Some(why) = outside(rect, [t.size[0], t.size[1]]) {
                problems.push(format!("copy region on `{name}`: {why}"));
            }
        }
        for m in problems {
            self.err(at, m);
        }
    }

    fn check_kind(&mut self, p: &PassDef) {
        let pass = &p.name.value;
        // Counted as declared, so an unknown attachment name is reported once.
        let attachments = p
            .uses
            .iter()
            .filter(|u| matches!(u.kind, UseKind::Color(_) | UseKind::Depth(..)))
            .count();
        let needs_shader = !matches!(p.kind, PassKindDef::Copy { .. });
        if needs_shader {
            if p.shader.is_none() {
                self.err(
                    &p.name.location,
                    format!("pass `{pass}` needs a `shader` (a WGSL file)"),
                );
            }
            if p.entry.is_none() {
                self.err(
                    &p.name.location,
                    format!("pass `{pass}` needs an `entry` point"),
                );
            }
        } else if let Some(s) = &p.shader {
            self.err(
                &s.location,
                format!("pass `{pass}` is a Copy: it has no shader"),
            );
        }
        if let Some(s) = &p.shader {
            if !s.value.ends_with(".wgsl") {
                self.err(
                    &s.location,
                    format!(
                        "shader `{}` of pass `{pass}`: expected a .wgsl file",
                        s.value
                    ),
                );
            }
        }
        match &p.kind {
            PassKindDef::Compute(_) if attachments > 0 => self.err(
                &p.name.location,
                format!(
                    "pass `{pass}` is a compute pass: it cannot have Color or Depth attachments"
                ),
            ),
            PassKindDef::Fullscreen | PassKindDef::Render { .. } if attachments == 0 => self.err(
                &p.name.location,
                format!("pass `{pass}` draws: it needs at least one Color or Depth attachment"),
            ),
            PassKindDef::Render { .. } if p.vertex_entry.is_none() => self.err(
                &p.name.location,
                format!("pass `{pass}` is a Render pass: it needs a `vertex_entry`"),
            ),
            _ => {}
        }
    }

    /// Checks that the attachments share one size; returns the first one's name and size.
    fn check_attachment_sizes(&mut self, p: &PassDef, uses: &[Use]) -> Option<(String, [u32; 2])> {
        let mut first: Option<(&str, [u32; 2])> = None;
        for u in uses {
            if !matches!(u.access, Access::Color { .. } | Access::Depth { .. }) {
                continue;
            }
            let r = &self.resources[u.resource.0 as usize];
            let ResourceDesc::Texture(t) = &r.desc else {
                continue;
            };
            let size = [t.size[0], t.size[1]];
            match first {
                None => first = Some((&r.name, size)),
                Some((other, s)) if s != size => {
                    let message = format!(
                        "pass `{}`: attachment `{}` is {}x{} but `{other}` is {}x{}; attachments \
                         of a pass must have one size",
                        p.name.value, r.name, size[0], size[1], s[0], s[1]
                    );
                    self.err(&u.origin, message);
                }
                _ => {}
            }
        }
        first.map(|(name, size)| (name.to_owned(), size))
    }
}

fn filter_problem(
    f: TextureFormat,
    features: Features,
    flags: TextureFormatFeatureFlags,
) -> Option<String> {
    if flags.contains(TextureFormatFeatureFlags::FILTERABLE) {
        return None;
    }
    if f.has_depth_aspect() {
        return Some(
            "depth formats cannot be filtered; use Sampled with a comparison sampler".to_owned(),
        );
    }
    match f.sample_type(None, Some(features)) {
        Some(wgpu_types::TextureSampleType::Uint | wgpu_types::TextureSampleType::Sint) => {
            Some("integer formats cannot be filtered; use Sampled".to_owned())
        }
        Some(wgpu_types::TextureSampleType::Float { filterable: false })
            if f.sample_type(None, Some(Features::FLOAT32_FILTERABLE))
                == Some(wgpu_types::TextureSampleType::Float { filterable: true }) =>
        {
            Some(
                "32-bit float formats are filterable only with the feature `float32_filterable`"
                    .to_owned(),
            )
        }
        _ => Some("the format is not filterable".to_owned()),
    }
}
