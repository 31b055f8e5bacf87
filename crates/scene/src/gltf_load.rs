//! Reading a glTF 2.0 file a scene references: its meshes (triangles only) placed by the node
//! hierarchy, materials' base colour and emissive factors, and a camera and punctual lights
//! for scenes that give none. Problems with the reference are positioned at the scene file's
//! `gltf` field; problems inside the glTF file at `file.gltf:1:1` (or the JSON's line and
//! column), naming the mesh, primitive, node, accessor, camera or light.

use crate::checker::{num, Checker};
use crate::file::{CameraDesc, GltfDesc, LightDesc};
use crate::gltf_extensions;
use crate::gltf_images::Images;
use crate::gltf_lights::{chosen, read_lights, GltfLight};
use crate::gltf_read::{read_buffers, Accessors, UvSet};
use crate::limits::{F16_MAX, MAX_LENGTH, MIN_ANGLE_DEGREES, MIN_LENGTH};
use crate::mesh::{AlphaMode, Instance, Material, MeshSet};
use epigraph_source::Error;
use glam::{DMat4, DVec3};
use gltf::camera::Projection;
use gltf::mesh::Mode;
use gltf::{Document, Gltf, Node};
use std::path::{Path, PathBuf};

/// Luminous efficacy (lm/W) the glTF photometric units are converted with: a scene's
/// intensity (W/sr) is the glTF candela / 683, its irradiance (W/m^2) the glTF lux / 683.
pub const LUMENS_PER_WATT: f64 = 683.0;

/// The largest glTF file (JSON or GLB) read: 256 MiB.
pub const MAX_GLTF_BYTES: u64 = 256 << 20;

/// Deepest node tree walked: deeper files are an error, not a stack overflow.
pub const MAX_NODE_DEPTH: usize = 256;

/// Most instances the node tree may place (nodes shared by several parents multiply).
pub const MAX_INSTANCES: usize = 1 << 20;

/// What a glTF file gives a scene.
pub(crate) struct Imported {
    /// Every mesh primitive, placed by the nodes.
    pub meshes: MeshSet,
    /// The chosen camera, when asked for.
    pub camera: Option<CameraDesc>,
    /// The chosen lights, when asked for (the `light` index alone, or every light the nodes
    /// place in the order of their first placement); directional shadow boxes still to fit.
    pub lights: Vec<GltfLight>,
    /// What was left out (one line per ignored extension) and which lights were used.
    pub notes: Vec<String>,
}

/// Errors inside one glTF file, all at its start.
pub(crate) struct InFile<'a> {
    pub file: &'a Path,
    pub errors: Vec<Error>,
}

impl InFile<'_> {
    pub fn fail(&mut self, message: impl Into<String>) {
        self.errors.push(Error::new(self.file, (1, 1), message));
    }
}

/// `kind `name` (index i)`, or `kind i` when unnamed.
pub(crate) fn named(kind: &str, name: Option<&str>, index: usize) -> String {
    match name {
        Some(n) => format!("{kind} `{n}` (index {index})"),
        None => format!("{kind} {index}"),
    }
}

/// Reads the file `d` names, relative to `scene`'s directory; `c` stands at the `gltf`
/// field. A camera or lights are looked up only when the scene gives none (`want_*`).
pub(crate) fn import(
    c: &mut Checker,
    scene: &Path,
    d: &GltfDesc,
    want_camera: bool,
    want_light: bool,
) -> Option<Imported> {
    let file = resolve(scene, &d.path);
    let bytes = match read_bytes(&file) {
        Ok(b) => b,
        Err(e) => {
            c.fail_at(&["path"], format!("glTF file {}: {e}", file.display()));
            return None;
        }
    };
    // The gltf crate's own validation refuses every required extension it does not know;
    // `gltf_extensions::check` runs the same schema checks and sorts the extensions itself.
    let gltf = match Gltf::from_slice_without_validation(&bytes) {
        Ok(g) => g,
        Err(e) => {
            c.errors.extend(parse_errors(&file, e));
            return None;
        }
    };
    let mut f = InFile {
        file: &file,
        errors: Vec::new(),
    };
    let mut notes = gltf_extensions::check(&mut f, &gltf.document);
    if !f.errors.is_empty() {
        c.errors.append(&mut f.errors);
        return None;
    }
    let buffers = read_buffers(&mut f, &gltf.document, gltf.blob.clone());
    let placed = buffers.and_then(|b| {
        let acc = Accessors { buffers: &b };
        place(&mut f, &gltf.document, &acc)
    });
    let Some(placed) = placed.filter(|_| f.errors.is_empty()) else {
        c.errors.append(&mut f.errors);
        return None;
    };
    let camera = want_camera
        .then(|| {
            pick(
                c,
                "camera",
                d.camera,
                gltf.document.cameras().len(),
                &placed.cameras,
            )
        })
        .flatten()
        .and_then(|(i, world)| camera(&mut f, &gltf.document, i, world));
    let light_count = gltf.document.lights().map_or(0, |l| l.len());
    let lights = read_lights(&mut f, &gltf.document, &placed.lights);
    let lights = if want_light {
        let placement = (light_count, placed.lights.as_slice());
        chosen(c, &file, d.light, placement, &lights, &mut notes)
    } else {
        Vec::new()
    };
    c.errors.append(&mut f.errors);
    Some(Imported {
        meshes: placed.meshes,
        camera,
        lights,
        notes,
    })
}

/// The file's bytes: a regular file of at most [`MAX_GLTF_BYTES`].
pub(crate) fn read_bytes(file: &Path) -> Result<Vec<u8>, String> {
    let meta = std::fs::metadata(file).map_err(|e| e.to_string())?;
    if !meta.is_file() {
        return Err("not a regular file".into());
    }
    if meta.len() > MAX_GLTF_BYTES {
        return Err(format!(
            "{} bytes, more than the {MAX_GLTF_BYTES} read",
            meta.len()
        ));
    }
    std::fs::read(file).map_err(|e| e.to_string())
}

/// A parse or schema failure: JSON errors at their line and column, each validation
/// problem at the file's start with its JSON path.
fn parse_errors(file: &Path, e: gltf::Error) -> Vec<Error> {
    match e {
        gltf::Error::Deserialize(j) => {
            let at = (j.line().max(1) as u32, j.column().max(1) as u32);
            vec![Error::new(file, at, format!("glTF JSON: {j}"))]
        }
        gltf::Error::Validation(list) => list
            .into_iter()
            .map(|(path, err)| Error::new(file, (1, 1), format!("{path}: {err}")))
            .collect(),
        other => vec![Error::new(file, (1, 1), format!("glTF: {other}"))],
    }
}

/// Meshes placed by the node tree, and where each camera and light is placed first.
struct Placed {
    meshes: MeshSet,
    /// (camera index, node world matrix), in traversal order.
    cameras: Vec<(usize, DMat4)>,
    /// (light index, node world matrix), in traversal order.
    lights: Vec<(usize, DMat4)>,
}

/// Reads every mesh primitive and material, then walks the default scene (or the first, or
/// every root node when there is no scene) composing transforms.
fn place(f: &mut InFile, doc: &Document, acc: &Accessors) -> Option<Placed> {
    let mut set = MeshSet::default();
    let mut images = Images::new(acc.buffers, doc.images().len());
    // The texture coordinates each material's base colour texture reads.
    let mut uvs = Vec::new();
    for m in doc.materials() {
        if let Some(i) = m.index() {
            let what = named("material", m.name(), i);
            set.materials.push(material(f, &what, &m, &mut images));
            uvs.push(
                m.pbr_metallic_roughness()
                    .base_color_texture()
                    .map(|t| UvSet::of(&t)),
            );
        }
    }
    set.textures = images.textures;
    let default_material = set.materials.len();
    set.materials.push(Material::default());
    // Our meshes (with their material) of each glTF mesh, one per primitive.
    let mut parts: Vec<Vec<(usize, usize)>> = Vec::new();
    for mesh in doc.meshes() {
        let what = named("mesh", mesh.name(), mesh.index());
        let several = mesh.primitives().len() > 1;
        let mut these = Vec::new();
        for p in mesh.primitives() {
            let at = format!("{what}, primitive {}", p.index());
            if p.mode() != Mode::Triangles {
                f.fail(format!(
                    "{at}: mode {:?} is not supported (only TRIANGLES)",
                    p.mode()
                ));
                continue;
            }
            let base = mesh
                .name()
                .map_or_else(|| format!("mesh {}", mesh.index()), str::to_owned);
            let name = if several {
                format!("{base}/{}", p.index())
            } else {
                base
            };
            let material = p.material().index().unwrap_or(default_material);
            let uv = uvs.get(material).copied().flatten();
            match acc.triangles(&p, name, uv.as_ref()) {
                Ok(m) => {
                    these.push((set.meshes.len(), material));
                    set.meshes.push(m);
                }
                Err(e) => f.fail(format!("{at}: {e}")),
            }
        }
        parts.push(these);
    }
    let mut placed = Placed {
        meshes: set,
        cameras: Vec::new(),
        lights: Vec::new(),
    };
    let roots: Vec<Node> = match doc.default_scene().or_else(|| doc.scenes().next()) {
        Some(s) => s.nodes().collect(),
        None => {
            let children: Vec<usize> = doc
                .nodes()
                .flat_map(|n| n.children().map(|c| c.index()))
                .collect();
            doc.nodes()
                .filter(|n| !children.contains(&n.index()))
                .collect()
        }
    };
    let mut path = Vec::new();
    for root in roots {
        walk(f, &root, DMat4::IDENTITY, &parts, &mut placed, &mut path);
    }
    if placed.meshes.materials.last() == Some(&Material::default())
        && !placed
            .meshes
            .instances
            .iter()
            .any(|i| i.material == default_material)
    {
        // Nothing used the default: keep the materials the file lists, and no more.
        placed.meshes.materials.pop();
    }
    Some(placed)
}

fn material(f: &mut InFile, what: &str, m: &gltf::Material, images: &mut Images) -> Material {
    let pbr = m.pbr_metallic_roughness();
    let [r, g, b, alpha] = pbr.base_color_factor();
    let base = [r, g, b];
    if [r, g, b, alpha].iter().any(|x| !(0.0..=1.0).contains(x)) {
        f.fail(format!(
            "{what}: baseColorFactor {:?}: every component must be in [0, 1]",
            [r, g, b, alpha]
        ));
    }
    let strength = m.emissive_strength().unwrap_or(1.0);
    let emissive = m.emissive_factor().map(|e| e * strength);
    if emissive
        .iter()
        .any(|x| !(*x >= 0.0 && f64::from(*x) <= F16_MAX))
    {
        f.fail(format!(
            "{what}: emissiveFactor {:?} x emissive strength {strength}: every component must be in [0, {}]",
            m.emissive_factor(),
            num(F16_MAX)
        ));
    }
    let alpha_mode = match m.alpha_mode() {
        gltf::material::AlphaMode::Opaque => AlphaMode::Opaque,
        gltf::material::AlphaMode::Mask => {
            let cutoff = m.alpha_cutoff().unwrap_or(0.5);
            if !(cutoff >= 0.0 && cutoff.is_finite()) {
                f.fail(format!(
                    "{what}: alphaCutoff {cutoff} must be a finite number >= 0"
                ));
            }
            AlphaMode::Mask(cutoff)
        }
        gltf::material::AlphaMode::Blend => AlphaMode::Blend,
    };
    let texture = pbr.base_color_texture().and_then(|t| {
        let source = t.texture().source();
        images.texture(f, &source, what)
    });
    Material {
        base_color: base,
        emissive,
        alpha,
        alpha_mode,
        texture,
    }
}

/// Places `node` under `parent`, then its children; `path` holds the nodes above, so that a
/// node that is its own ancestor is reported instead of walked forever.
fn walk(
    f: &mut InFile,
    node: &Node,
    parent: DMat4,
    parts: &[Vec<(usize, usize)>],
    out: &mut Placed,
    path: &mut Vec<usize>,
) {
    let what = named("node", node.name(), node.index());
    if path.contains(&node.index()) {
        f.fail(format!(
            "{what}: is its own ancestor (the node tree has a cycle)"
        ));
        return;
    }
    let local = node.transform().matrix();
    if local.iter().flatten().any(|x| !x.is_finite()) {
        f.fail(format!("{what}: its transform has a non-finite entry"));
        return;
    }
    let world = parent * DMat4::from_cols_array_2d(&local.map(|c| c.map(f64::from)));
    let origin = world.transform_point3(DVec3::ZERO);
    if origin.abs().max_element() > MAX_LENGTH {
        f.fail(format!(
            "{what}: it lies at {origin}, outside the range the GPU can hold (each coordinate at most {} m in magnitude)",
            num(MAX_LENGTH)
        ));
        return;
    }
    if let Some(m) = node.mesh() {
        if world.determinant() == 0.0 {
            f.fail(format!(
                "{what}: its transform scales mesh {} to nothing",
                m.index()
            ));
        }
        for &(mesh, material) in &parts[m.index()] {
            if !within_range(world, &out.meshes.meshes[mesh].positions) {
                f.fail(format!(
                    "{what}: it places mesh {} outside the range the GPU can hold (each coordinate at most {} m in magnitude)",
                    m.index(),
                    num(MAX_LENGTH)
                ));
                return;
            }
            out.meshes.instances.push(Instance {
                mesh,
                material,
                world,
                casts_shadows: true,
            });
        }
    }
    if let Some(cam) = node.camera() {
        out.cameras.push((cam.index(), world));
    }
    if let Some(light) = node.light() {
        out.lights.push((light.index(), world));
    }
    path.push(node.index());
    for child in node.children() {
        walk(f, &child, world, parts, out, path);
    }
    path.pop();
}

/// Whether every vertex of `positions` placed by `world` is finite and within [`MAX_LENGTH`]
/// (checked at the corners of their box, which bound them).
fn within_range(world: DMat4, positions: &[[f32; 3]]) -> bool {
    let Some(first) = positions.first() else {
        return true;
    };
    let start = DVec3::from(first.map(f64::from));
    let (lo, hi) = positions.iter().fold((start, start), |(lo, hi), p| {
        let p = DVec3::from(p.map(f64::from));
        (lo.min(p), hi.max(p))
    });
    (0..8).all(|k| {
        let corner = DVec3::new(
            if k & 1 == 0 { lo.x } else { hi.x },
            if k & 2 == 0 { lo.y } else { hi.y },
            if k & 4 == 0 { lo.z } else { hi.z },
        );
        let w = world.transform_point3(corner);
        w.is_finite() && w.abs().max_element() <= MAX_LENGTH
    }) && world.is_finite()
}

/// The camera or light the scene's `gltf.camera` / `gltf.light` index names (or the first
/// placed), with the world matrix of the first node placing it.
pub(crate) fn pick(
    c: &mut Checker,
    kind: &str,
    index: Option<usize>,
    count: usize,
    placed: &[(usize, DMat4)],
) -> Option<(usize, DMat4)> {
    let Some(i) = index else {
        let first = placed.first().copied();
        if first.is_none() {
            c.fail(format!(
                "the scene gives no `{kind}` and the glTF file places none (add `{kind}` to the scene file)"
            ));
        }
        return first;
    };
    if i >= count {
        c.fail_at(
            &[kind],
            format!("{kind} {i} is out of range: the glTF file has {count}"),
        );
        return None;
    }
    let found = placed.iter().find(|(k, _)| *k == i).copied();
    if found.is_none() {
        c.fail_at(
            &[kind],
            format!("{kind} {i} is placed by no node of the glTF scene"),
        );
    }
    found
}

/// Eye position, unit forward (-Z) and unit up (+Y) of a node's world matrix.
pub(crate) fn frame(world: DMat4) -> Option<(DVec3, DVec3, DVec3)> {
    let forward = world.transform_vector3(DVec3::NEG_Z).try_normalize()?;
    let up = world.transform_vector3(DVec3::Y).try_normalize()?;
    Some((world.transform_point3(DVec3::ZERO), forward, up))
}

fn camera(f: &mut InFile, doc: &Document, i: usize, world: DMat4) -> Option<CameraDesc> {
    let cam = doc.cameras().nth(i)?;
    let what = named("camera", cam.name(), i);
    let Projection::Perspective(p) = cam.projection() else {
        f.fail(format!("{what}: orthographic cameras are not supported"));
        return None;
    };
    let fov = f64::from(p.yfov()).to_degrees();
    let (near, far) = (f64::from(p.znear()), p.zfar().map(f64::from));
    let errors = f.errors.len();
    if !(MIN_ANGLE_DEGREES..180.0).contains(&fov) {
        f.fail(format!(
            "{what}: yfov {} rad ({} degrees) must be in [{} degrees, pi)",
            p.yfov(),
            num(fov),
            num(MIN_ANGLE_DEGREES)
        ));
    }
    if !(MIN_LENGTH..=MAX_LENGTH).contains(&near) {
        f.fail(format!(
            "{what}: znear {} must be from {} to {} m",
            num(near),
            num(MIN_LENGTH),
            num(MAX_LENGTH)
        ));
    }
    match far {
        None => f.fail(format!(
            "{what}: has no zfar (an infinite projection); give the scene file a `camera`"
        )),
        Some(z) if !(z > near && z <= MAX_LENGTH) => f.fail(format!(
            "{what}: zfar {} must be greater than znear {} and at most {} m",
            num(z),
            num(near),
            num(MAX_LENGTH)
        )),
        Some(_) => {}
    }
    let Some((position, forward, up)) = frame(world) else {
        f.fail(format!(
            "{what}: its node's transform has no view direction"
        ));
        return None;
    };
    (f.errors.len() == errors).then(|| CameraDesc {
        position: position.to_array(),
        target: (position + forward).to_array(),
        up: up.to_array(),
        fov_y_degrees: fov,
        near,
        far: far.unwrap_or(near),
    })
}

/// Sets a directional light's shadow box to the sphere around `bounds` (min, max): any
/// direction's box then holds every mesh.
pub(crate) fn fit_shadow_box(light: &mut LightDesc, (lo, hi): (DVec3, DVec3)) {
    if let LightDesc::Directional {
        shadow_center,
        shadow_extent,
        ..
    } = light
    {
        *shadow_center = ((lo + hi) * 0.5).to_array();
        *shadow_extent = ((hi - lo).length() * 0.5).max(MIN_LENGTH);
    }
}

/// The glTF file a scene's reference resolves to (for messages and tests).
pub fn resolve(scene: &Path, reference: &str) -> PathBuf {
    scene.parent().unwrap_or(Path::new("")).join(reference)
}
