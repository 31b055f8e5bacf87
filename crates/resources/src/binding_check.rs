//! Both directions of the name match between a pass and its shader, checked by reflection:
//! every binding the shader uses is declared by the pass with a compatible access, sample
//! type, view dimension and storage format, and every binding the pass declares is used.

use crate::reflect::{view_name, BindingKind, ReflectedBinding, SampleKind};
use crate::samplers::{sampler_type, SAMPLERS};
use epigraph_graph::plan::{Access, Location, Pass, Plan, ResourceDesc, Subresource, TextureDesc};
use std::fmt;
use std::path::PathBuf;
use wgpu::{
    Features, StorageTextureAccess, TextureDimension, TextureFormatFeatureFlags, TextureSampleType,
    TextureViewDimension,
};

/// A mismatch between a pass and its shader.
#[derive(Debug, Clone, PartialEq)]
pub struct BindingError {
    /// Where in the graph file: the use, or the pass when the pass does not declare it.
    pub origin: Location,
    /// Pass name.
    pub pass: String,
    /// Shader path relative to the shader root.
    pub shader: PathBuf,
    /// WGSL global / resource local name.
    pub binding: String,
    /// What is wrong.
    pub problem: Problem,
}

impl fmt::Display for BindingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}: pass `{}`, shader `{}`, binding `{}`: {}",
            self.origin.file.display(),
            self.origin.line,
            self.origin.column,
            self.pass,
            self.shader.display(),
            self.binding,
            self.problem
        )
    }
}

impl std::error::Error for BindingError {}

/// The kinds of mismatch.
#[derive(Debug, Clone, PartialEq)]
pub enum Problem {
    /// The shader uses a binding the pass does not declare.
    NotDeclaredByPass {
        /// What the shader declares.
        found: String,
        /// Shader file and line of the declaration.
        declared_at: (PathBuf, u32),
    },
    /// The pass declares a binding the shader's entry points do not use.
    NotUsedByShader {
        /// The pass's access.
        access: String,
    },
    /// The pass's access and the shader's binding kind disagree.
    Access {
        /// The pass's access.
        declared: String,
        /// What the shader declares.
        found: String,
    },
    /// The texture format's sample type and the shader's element type disagree.
    SampleType {
        /// The resource's format.
        format: wgpu::TextureFormat,
        /// What the shader declares.
        found: String,
    },
    /// A filtered read of a format that cannot be filtered on this device.
    NotFilterable {
        /// The resource's format.
        format: wgpu::TextureFormat,
    },
    /// The resource cannot be viewed with the shader's view dimension.
    ViewDimension {
        /// The resource's shape.
        resource: String,
        /// The shader's view dimension.
        found: TextureViewDimension,
    },
    /// A storage texture's format differs from the resource's.
    StorageFormat {
        /// The resource's format.
        declared: wgpu::TextureFormat,
        /// The shader's format.
        found: wgpu::TextureFormat,
    },
    /// A buffer smaller than the shader's type.
    BufferTooSmall {
        /// Bytes of the resource.
        size: u64,
        /// Bytes the shader's type needs.
        needed: u64,
    },
    /// A sampler global that is not one of the built-in set, or of the wrong kind.
    Sampler {
        /// What is wrong.
        message: String,
    },
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Problem::NotDeclaredByPass { found, declared_at } => write!(
                f,
                "the shader uses a {found} (declared at {}:{}) that the pass does not declare",
                declared_at.0.display(),
                declared_at.1
            ),
            Problem::NotUsedByShader { access } => write!(
                f,
                "the pass declares {access} but the shader's entry points do not use it"
            ),
            Problem::Access { declared, found } => {
                write!(f, "the pass declares {declared} but the shader declares a {found}")
            }
            Problem::SampleType { format, found } => {
                write!(f, "format {format:?} cannot be read as a {found}")
            }
            Problem::NotFilterable { format } => write!(
                f,
                "Filtered access to format {format:?}, which this device cannot filter \
                 (use Sampled, or enable float32_filterable)"
            ),
            Problem::ViewDimension { resource, found } => write!(
                f,
                "a {resource} cannot be viewed as texture_{}",
                view_name(*found)
            ),
            Problem::StorageFormat { declared, found } => write!(
                f,
                "the resource's format is {declared:?} but the shader's storage texture is {found:?}"
            ),
            Problem::BufferTooSmall { size, needed } => write!(
                f,
                "the buffer has {size} bytes but the shader's type needs {needed}"
            ),
            Problem::Sampler { message } => f.write_str(message),
        }
    }
}

/// What a shader binding is bound to, once checked.
#[derive(Debug, Clone, PartialEq)]
pub enum BindingSource {
    /// A plan resource with its access.
    Resource {
        /// Index into `pass.uses`.
        use_index: usize,
        /// The access.
        access: Access,
    },
    /// A host uniform block, by the name the host registers it under (a subgraph's
    /// `uniforms` may map the WGSL global to another block).
    Uniform(String),
    /// A built-in sampler.
    Sampler(wgpu::SamplerBindingType),
}

/// Checks one pass against its reflected bindings; returns what each binding is bound to.
pub fn check_pass(
    plan: &Plan,
    pass: &Pass,
    shader: &std::path::Path,
    bindings: &[ReflectedBinding],
    features: Features,
) -> Result<Vec<BindingSource>, Vec<BindingError>> {
    let mut errors = Vec::new();
    let mut sources = Vec::new();
    let error = |origin: &Location, binding: &str, problem| BindingError {
        origin: origin.clone(),
        pass: pass.name.clone(),
        shader: shader.to_owned(),
        binding: binding.to_owned(),
        problem,
    };
    for b in bindings {
        let use_index = pass
            .uses
            .iter()
            .position(|u| u.local_name == b.name && is_binding(u.access));
        let checked = if let BindingKind::Sampler { .. } = b.kind {
            match sampler_type(&b.name) {
                Some(kind) => {
                    check_sampler(&b.name, kind, &b.kind).map(|()| BindingSource::Sampler(kind))
                }
                None => Err(Problem::Sampler {
                    message: format!("not a built-in sampler ({})", sampler_names()),
                }),
            }
        } else if let Some(kind) = sampler_type(&b.name) {
            check_sampler(&b.name, kind, &b.kind).map(|()| BindingSource::Sampler(kind))
        } else if let Some(u) = pass.uniforms.iter().find(|u| u.binding == b.name) {
            match b.kind {
                BindingKind::Uniform { .. } => Ok(BindingSource::Uniform(u.block.clone())),
                _ => Err(Problem::Access {
                    declared: "a uniform block".into(),
                    found: b.kind.to_string(),
                }),
            }
        } else if let Some(i) = use_index {
            let u = &pass.uses[i];
            let desc = &plan.resources[u.resource.0 as usize].desc;
            check_resource(u.access, desc, u.view, &b.kind, features).map(|()| {
                BindingSource::Resource {
                    use_index: i,
                    access: u.access,
                }
            })
        } else {
            Err(Problem::NotDeclaredByPass {
                found: b.kind.to_string(),
                declared_at: b.declared_at.clone(),
            })
        };
        match checked {
            Ok(source) => sources.push(source),
            Err(problem) => {
                let origin = use_index.map_or(&pass.origin, |i| &pass.uses[i].origin);
                errors.push(error(origin, &b.name, problem));
            }
        }
    }
    let used = |name: &str| bindings.iter().any(|b| b.name == name);
    for u in &pass.uses {
        if is_binding(u.access) && !used(&u.local_name) {
            let access = format!("{} access", u.access.ron_name());
            errors.push(error(
                &u.origin,
                &u.local_name,
                Problem::NotUsedByShader { access },
            ));
        }
    }
    for u in &pass.uniforms {
        if !used(&u.binding) {
            let access = "a uniform block".to_owned();
            errors.push(error(
                &pass.origin,
                &u.binding,
                Problem::NotUsedByShader { access },
            ));
        }
    }
    if errors.is_empty() {
        Ok(sources)
    } else {
        Err(errors)
    }
}

/// Whether an access is a shader binding (rather than an attachment, copy or indirect use).
pub fn is_binding(access: Access) -> bool {
    matches!(
        access,
        Access::Sampled
            | Access::Filtered
            | Access::StorageRead
            | Access::StorageWrite
            | Access::StorageReadWrite
    )
}

fn sampler_names() -> String {
    SAMPLERS
        .iter()
        .map(|(n, _)| *n)
        .collect::<Vec<_>>()
        .join(", ")
}

fn check_sampler(
    name: &str,
    kind: wgpu::SamplerBindingType,
    found: &BindingKind,
) -> Result<(), Problem> {
    let want_comparison = kind == wgpu::SamplerBindingType::Comparison;
    match found {
        BindingKind::Sampler { comparison } if *comparison == want_comparison => Ok(()),
        other => Err(Problem::Sampler {
            message: format!(
                "`{name}` is the built-in {} but the shader declares a {other}",
                if want_comparison {
                    "comparison sampler"
                } else {
                    "sampler"
                }
            ),
        }),
    }
}

fn check_resource(
    access: Access,
    desc: &ResourceDesc,
    subresource: Option<Subresource>,
    found: &BindingKind,
    features: Features,
) -> Result<(), Problem> {
    let mismatch = |what: &str| Problem::Access {
        declared: format!("{} access to a {what}", access.ron_name()),
        found: found.to_string(),
    };
    match desc {
        ResourceDesc::Buffer(b) => match (access, found) {
            (
                Access::StorageRead,
                BindingKind::Storage {
                    read_only: true,
                    size,
                },
            )
            | (
                Access::StorageWrite | Access::StorageReadWrite,
                BindingKind::Storage {
                    read_only: false,
                    size,
                },
            ) => {
                if b.size < *size {
                    Err(Problem::BufferTooSmall {
                        size: b.size,
                        needed: *size,
                    })
                } else {
                    Ok(())
                }
            }
            _ => Err(mismatch("buffer")),
        },
        ResourceDesc::Texture(t) => {
            let view = match found {
                BindingKind::Texture { view, .. } | BindingKind::StorageTexture { view, .. } => {
                    *view
                }
                _ => return Err(mismatch("texture")),
            };
            check_view(t, subresource, view)?;
            match (access, found) {
                (
                    Access::Sampled | Access::Filtered,
                    BindingKind::Texture {
                        sample,
                        multisampled,
                        ..
                    },
                ) => {
                    if *multisampled {
                        return Err(mismatch("single-sampled texture"));
                    }
                    check_sample(access, t.format, *sample, found, features)
                }
                (
                    Access::StorageRead | Access::StorageWrite | Access::StorageReadWrite,
                    BindingKind::StorageTexture {
                        access: a, format, ..
                    },
                ) => {
                    let wanted = match access {
                        Access::StorageRead => StorageTextureAccess::ReadOnly,
                        Access::StorageWrite => StorageTextureAccess::WriteOnly,
                        _ => StorageTextureAccess::ReadWrite,
                    };
                    if *a != wanted {
                        Err(mismatch("texture"))
                    } else if *format != t.format {
                        Err(Problem::StorageFormat {
                            declared: t.format,
                            found: *format,
                        })
                    } else {
                        Ok(())
                    }
                }
                _ => Err(mismatch("texture")),
            }
        }
    }
}

fn check_sample(
    access: Access,
    format: wgpu::TextureFormat,
    sample: SampleKind,
    found: &BindingKind,
    features: Features,
) -> Result<(), Problem> {
    let format_type = format.sample_type(None, Some(features));
    let ok = matches!(
        (sample, format_type),
        (SampleKind::Float, Some(TextureSampleType::Float { .. }))
            | (SampleKind::Float, Some(TextureSampleType::Depth))
            | (SampleKind::Depth, Some(TextureSampleType::Depth))
            | (SampleKind::Uint, Some(TextureSampleType::Uint))
            | (SampleKind::Sint, Some(TextureSampleType::Sint))
    );
    if !ok {
        return Err(Problem::SampleType {
            format,
            found: found.to_string(),
        });
    }
    let filterable = format
        .guaranteed_format_features(features)
        .flags
        .contains(TextureFormatFeatureFlags::FILTERABLE);
    if access == Access::Filtered && (sample != SampleKind::Float || !filterable) {
        return Err(Problem::NotFilterable { format });
    }
    Ok(())
}

/// Whether the WGSL view dimension fits the texture, or the layers of the graph's view of it.
fn check_view(
    t: &TextureDesc,
    subresource: Option<Subresource>,
    view: TextureViewDimension,
) -> Result<(), Problem> {
    let layers = subresource.map_or(t.size[2], |v| v.layers);
    let ok = match (t.dimension, view) {
        (TextureDimension::D2, TextureViewDimension::D2) => layers == 1,
        (TextureDimension::D2, TextureViewDimension::D2Array) => true,
        (TextureDimension::D2, TextureViewDimension::Cube) => layers == 6,
        (TextureDimension::D2, TextureViewDimension::CubeArray) => layers.is_multiple_of(6),
        (TextureDimension::D3, TextureViewDimension::D3) => true,
        (TextureDimension::D1, TextureViewDimension::D1) => true,
        _ => false,
    };
    if ok {
        Ok(())
    } else {
        let resource = match t.dimension {
            TextureDimension::D2 if layers > 1 => format!("2d texture with {layers} layers"),
            TextureDimension::D2 => "2d texture".to_owned(),
            TextureDimension::D3 => "3d texture".to_owned(),
            TextureDimension::D1 => "1d texture".to_owned(),
        };
        Err(Problem::ViewDimension {
            resource,
            found: view,
        })
    }
}
