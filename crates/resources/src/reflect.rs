//! What a shader's entry points bind, read from naga's IR: names, slots, binding kinds,
//! stages and workgroup sizes. Bind group layouts are derived from this alone.

use crate::shader::Shader;
use naga::{AddressSpace, ImageClass, ImageDimension, ScalarKind, StorageAccess, TypeInner};
use std::fmt;
use std::path::PathBuf;
use wgpu::{ShaderStages, StorageTextureAccess, TextureFormat, TextureViewDimension};

/// The element type a sampled texture binding returns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SampleKind {
    /// `texture_*<f32>`.
    Float,
    /// `texture_*<u32>`.
    Uint,
    /// `texture_*<i32>`.
    Sint,
    /// `texture_depth_*`.
    Depth,
}

/// A binding as the shader declares it.
#[derive(Debug, Clone, PartialEq)]
pub enum BindingKind {
    /// A sampled texture.
    Texture {
        /// Element type.
        sample: SampleKind,
        /// View dimension.
        view: TextureViewDimension,
        /// Multisampled.
        multisampled: bool,
    },
    /// A storage texture.
    StorageTexture {
        /// Read, write or both.
        access: StorageTextureAccess,
        /// Texel format.
        format: TextureFormat,
        /// View dimension.
        view: TextureViewDimension,
    },
    /// A sampler.
    Sampler {
        /// `sampler_comparison`.
        comparison: bool,
    },
    /// A uniform block.
    Uniform {
        /// Size of the WGSL type in bytes.
        size: u64,
    },
    /// A storage buffer.
    Storage {
        /// `var<storage, read>`.
        read_only: bool,
        /// Size of the fixed part (one element for a runtime-sized array).
        size: u64,
    },
    /// Something the executor cannot bind (external textures, binding arrays, ...).
    Unsupported(String),
}

impl fmt::Display for BindingKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BindingKind::Texture {
                sample,
                view,
                multisampled,
            } => {
                let ms = if *multisampled { "multisampled " } else { "" };
                write!(f, "{ms}sampled texture ({}, {sample:?})", view_name(*view))
            }
            BindingKind::StorageTexture {
                access,
                format,
                view,
            } => write!(
                f,
                "storage texture ({}, {format:?}, {access:?})",
                view_name(*view)
            ),
            BindingKind::Sampler { comparison: true } => f.write_str("comparison sampler"),
            BindingKind::Sampler { comparison: false } => f.write_str("sampler"),
            BindingKind::Uniform { size } => write!(f, "uniform block of {size} bytes"),
            BindingKind::Storage {
                read_only: true, ..
            } => f.write_str("read-only storage buffer"),
            BindingKind::Storage { .. } => f.write_str("read-write storage buffer"),
            BindingKind::Unsupported(what) => write!(f, "unsupported binding ({what})"),
        }
    }
}

/// The WGSL spelling of a view dimension.
pub fn view_name(view: TextureViewDimension) -> &'static str {
    match view {
        TextureViewDimension::D1 => "1d",
        TextureViewDimension::D2 => "2d",
        TextureViewDimension::D2Array => "2d_array",
        TextureViewDimension::Cube => "cube",
        TextureViewDimension::CubeArray => "cube_array",
        TextureViewDimension::D3 => "3d",
    }
}

/// One resource binding used by the entry points of a pass.
#[derive(Debug, Clone, PartialEq)]
pub struct ReflectedBinding {
    /// The WGSL global's name.
    pub name: String,
    /// `@group`.
    pub group: u32,
    /// `@binding`.
    pub binding: u32,
    /// What it is.
    pub kind: BindingKind,
    /// Stages whose entry point uses it.
    pub stages: ShaderStages,
    /// Where it is declared: file relative to the shader root and 1-based line.
    pub declared_at: (PathBuf, u32),
}

/// The bindings and workgroup size of a set of entry points of one shader.
#[derive(Debug, Clone, PartialEq)]
pub struct Reflection {
    /// Bindings used by at least one entry point, sorted by group then binding.
    pub bindings: Vec<ReflectedBinding>,
    /// Workgroup size of the compute entry point (`[1, 1, 1]` otherwise).
    pub workgroup_size: [u32; 3],
}

/// Why reflection could not start.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum EntryError {
    /// No entry point of that name.
    Missing {
        /// The name asked for.
        entry: String,
        /// The names the shader has.
        available: Vec<String>,
    },
    /// The entry point exists for another stage.
    WrongStage {
        /// The name asked for.
        entry: String,
        /// The stage needed.
        expected: naga::ShaderStage,
        /// The stage found.
        found: naga::ShaderStage,
    },
}

impl fmt::Display for EntryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EntryError::Missing { entry, available } => write!(
                f,
                "no entry point `{entry}` (the shader has: {})",
                available.join(", ")
            ),
            EntryError::WrongStage {
                entry,
                expected,
                found,
            } => write!(
                f,
                "entry point `{entry}` is a {found:?} entry, expected {expected:?}"
            ),
        }
    }
}

/// Reflects the bindings that the named entry points use.
pub fn reflect(
    shader: &Shader,
    entries: &[(naga::ShaderStage, &str)],
) -> Result<Reflection, EntryError> {
    let module = &shader.module;
    let mut uses: Vec<ShaderStages> = vec![ShaderStages::NONE; module.global_variables.len()];
    let mut workgroup_size = [1, 1, 1];
    for &(stage, name) in entries {
        let (index, ep) = module
            .entry_points
            .iter()
            .enumerate()
            .find(|(_, ep)| ep.name == name)
            .ok_or_else(|| EntryError::Missing {
                entry: name.to_owned(),
                available: module.entry_points.iter().map(|e| e.name.clone()).collect(),
            })?;
        if ep.stage != stage {
            return Err(EntryError::WrongStage {
                entry: name.to_owned(),
                expected: stage,
                found: ep.stage,
            });
        }
        if stage == naga::ShaderStage::Compute {
            workgroup_size = ep.workgroup_size;
        }
        let info = shader.info.get_entry_point(index);
        for (handle, _) in module.global_variables.iter() {
            if !info[handle].is_empty() {
                uses[handle.index()] |= wgpu_naga_bridge::map_naga_stage(stage);
            }
        }
    }
    let mut bindings = Vec::new();
    for (handle, var) in module.global_variables.iter() {
        let (Some(slot), stages) = (&var.binding, uses[handle.index()]) else {
            continue;
        };
        if stages.is_empty() {
            continue;
        }
        let span = module.global_variables.get_span(handle);
        let declared_at = declaration(shader, span);
        bindings.push(ReflectedBinding {
            name: var.name.clone().unwrap_or_default(),
            group: slot.group,
            binding: slot.binding,
            kind: kind_of(module, var.space, &module.types[var.ty].inner),
            stages,
            declared_at,
        });
    }
    bindings.sort_by_key(|b| (b.group, b.binding));
    Ok(Reflection {
        bindings,
        workgroup_size,
    })
}

fn declaration(shader: &Shader, span: naga::Span) -> (PathBuf, u32) {
    let line = if span.is_defined() {
        span.location(&shader.composed.text).line_number
    } else {
        1
    };
    match shader.composed.lines.resolve(line) {
        Some((file, line)) => (file.to_owned(), line),
        None => (shader.path.clone(), line),
    }
}

fn kind_of(module: &naga::Module, space: AddressSpace, inner: &TypeInner) -> BindingKind {
    let size = u64::from(inner.size(module.to_ctx()));
    match (space, inner) {
        (AddressSpace::Uniform, _) => BindingKind::Uniform { size },
        (AddressSpace::Storage { access }, _) => BindingKind::Storage {
            read_only: !access.contains(StorageAccess::STORE),
            size,
        },
        (
            AddressSpace::Handle,
            TypeInner::Image {
                dim,
                arrayed,
                class,
            },
        ) => {
            let view = view_dimension(*dim, *arrayed);
            match class {
                ImageClass::Sampled { kind, multi } => BindingKind::Texture {
                    sample: match kind {
                        ScalarKind::Uint => SampleKind::Uint,
                        ScalarKind::Sint => SampleKind::Sint,
                        _ => SampleKind::Float,
                    },
                    view,
                    multisampled: *multi,
                },
                ImageClass::Depth { multi } => BindingKind::Texture {
                    sample: SampleKind::Depth,
                    view,
                    multisampled: *multi,
                },
                ImageClass::Storage { format, access } => BindingKind::StorageTexture {
                    access: storage_access(*access),
                    format: wgpu_naga_bridge::map_storage_format_from_naga(*format),
                    view,
                },
                ImageClass::External => BindingKind::Unsupported("texture_external".into()),
            }
        }
        (AddressSpace::Handle, TypeInner::Sampler { comparison }) => BindingKind::Sampler {
            comparison: *comparison,
        },
        (_, other) => BindingKind::Unsupported(format!("{other:?}")),
    }
}

fn view_dimension(dim: ImageDimension, arrayed: bool) -> TextureViewDimension {
    match (dim, arrayed) {
        (ImageDimension::D1, _) => TextureViewDimension::D1,
        (ImageDimension::D2, false) => TextureViewDimension::D2,
        (ImageDimension::D2, true) => TextureViewDimension::D2Array,
        (ImageDimension::D3, _) => TextureViewDimension::D3,
        (ImageDimension::Cube, false) => TextureViewDimension::Cube,
        (ImageDimension::Cube, true) => TextureViewDimension::CubeArray,
    }
}

fn storage_access(access: StorageAccess) -> StorageTextureAccess {
    let load = access.contains(StorageAccess::LOAD);
    let store = access.contains(StorageAccess::STORE);
    match (load, store) {
        (true, true) => StorageTextureAccess::ReadWrite,
        (true, false) => StorageTextureAccess::ReadOnly,
        _ => StorageTextureAccess::WriteOnly,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shader::load_shader;
    use std::path::Path;

    const SRC: &str = "\
struct Params { a: vec4<f32>, b: f32 }
@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var src: texture_2d<f32>;
@group(0) @binding(2) var linear_clamp: sampler;
@group(1) @binding(0) var dst: texture_storage_2d<rgba16float, write>;
@group(1) @binding(1) var<storage, read> table: array<vec2<f32>>;
@group(1) @binding(2) var<storage, read_write> counts: array<atomic<u32>, 8>;
@group(2) @binding(0) var unused: texture_depth_2d;

@compute @workgroup_size(8, 4, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let v = textureSampleLevel(src, linear_clamp, vec2(0.5), 0.0) * params.a + table[id.x].x;
    textureStore(dst, id.xy, v);
    atomicAdd(&counts[0], 1u);
}
";

    #[test]
    fn reflects_kinds_sizes_and_only_used_globals() {
        let dir = std::env::temp_dir().join(format!("epigraph-reflect-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("r.wgsl"), SRC).unwrap();
        let shader = load_shader(&dir, Path::new("r.wgsl")).unwrap();
        let r = reflect(&shader, &[(naga::ShaderStage::Compute, "main")]).unwrap();
        assert_eq!(r.workgroup_size, [8, 4, 1]);
        let names: Vec<_> = r.bindings.iter().map(|b| b.name.as_str()).collect();
        assert_eq!(
            names,
            ["params", "src", "linear_clamp", "dst", "table", "counts"]
        );
        assert_eq!(r.bindings[0].kind, BindingKind::Uniform { size: 32 });
        assert_eq!(r.bindings[0].declared_at, (PathBuf::from("r.wgsl"), 2));
        assert_eq!(
            r.bindings[3].kind,
            BindingKind::StorageTexture {
                access: StorageTextureAccess::WriteOnly,
                format: TextureFormat::Rgba16Float,
                view: TextureViewDimension::D2
            }
        );
        assert_eq!(
            r.bindings[4].kind,
            BindingKind::Storage {
                read_only: true,
                size: 8
            }
        );
        assert_eq!(
            r.bindings[5].kind,
            BindingKind::Storage {
                read_only: false,
                size: 32
            }
        );
        assert_eq!(r.bindings[1].stages, ShaderStages::COMPUTE);
        let err = reflect(&shader, &[(naga::ShaderStage::Fragment, "main")]).unwrap_err();
        assert!(
            err.to_string().contains("Compute entry, expected Fragment"),
            "{err}"
        );
        let err = reflect(&shader, &[(naga::ShaderStage::Compute, "nope")]).unwrap_err();
        assert_eq!(
            err.to_string(),
            "no entry point `nope` (the shader has: main)"
        );
    }
}
