//! Runs one epipolar kernel on a real adapter (lavapipe without a GPU) with given inputs and
//! reads every bound resource back. No adapter is a test failure that says how to get one.

use epigraph_resources::readback::{read_buffer, read_texture};
use epigraph_resources::shader::{load_shader_defined, Shader};
use epigraph_resources::{Gpu, GpuRequest};
use std::collections::HashMap;
use std::path::Path;
use wgpu::util::DeviceExt;

/// A resource bound to a kernel global of the same name.
pub enum Bind {
    /// A 2D texture with initial contents (tightly packed rows).
    Texture {
        /// Texel format.
        format: wgpu::TextureFormat,
        /// Width in texels.
        width: u32,
        /// Height in texels.
        height: u32,
        /// Initial contents.
        data: Vec<u8>,
    },
    /// A uniform block's bytes.
    Uniform(Vec<u8>),
    /// A storage buffer's initial bytes.
    Buffer(Vec<u8>),
    /// A nearest, clamp-to-edge sampler.
    PointClamp,
    /// A square `depth32float` texture with the given depths (drawn, since depth formats
    /// take no copies in).
    Depth {
        /// Width and height in texels.
        size: u32,
        /// Row-major depths.
        depths: Vec<f32>,
    },
}

/// Writes a depth texture from an `r32float` one, texel for texel.
const DEPTH_FILL: &str = "
@group(0) @binding(0) var source: texture_2d<f32>;

@vertex
fn vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let uv = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4(uv * 2.0 - vec2(1.0), 0.0, 1.0);
}

@fragment
fn fs(@builtin(position) p: vec4<f32>) -> @builtin(frag_depth) f32 {
    return textureLoad(source, vec2<i32>(p.xy), 0).x;
}
";

/// The device, opened once per test.
pub struct Harness {
    gpu: Gpu,
}

/// A loaded kernel file.
pub struct Kernel<'h> {
    harness: &'h Harness,
    shader: Shader,
}

impl Harness {
    /// Opens the preferred adapter; panics with the reason when there is none.
    pub fn new() -> Harness {
        let request = GpuRequest {
            no_timestamps: true,
            ..Default::default()
        };
        let gpu = Gpu::new(&request)
            .unwrap_or_else(|e| panic!("this GPU test needs a wgpu adapter: {e}"));
        Harness { gpu }
    }

    /// A harness on an open device (shared with an executor).
    pub fn with_gpu(gpu: Gpu) -> Harness {
        Harness { gpu }
    }

    /// Loads `shaders/epipolar/<file>` through the include scheme.
    pub fn kernel(&self, file: &str) -> Kernel<'_> {
        self.kernel_defined(file, &[])
    }

    /// [`Harness::kernel`] of the permutation `defines` select.
    pub fn kernel_defined(&self, file: &str, defines: &[(&str, f64)]) -> Kernel<'_> {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shaders");
        let defines: Vec<(String, f64)> =
            defines.iter().map(|(n, v)| (n.to_string(), *v)).collect();
        let shader = load_shader_defined(&root, &Path::new("epipolar").join(file), &defines)
            .unwrap_or_else(|e| panic!("{e}"));
        Kernel {
            harness: self,
            shader,
        }
    }
}

impl Harness {
    /// A `depth32float` texture holding `depths` (row-major), drawn from an `r32float` copy.
    pub fn depth_texture(&self, width: u32, height: u32, depths: &[f32]) -> wgpu::Texture {
        let device = &self.gpu.device;
        let queue = &self.gpu.queue;
        let extent = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let texture = |format, usage| wgpu::TextureDescriptor {
            label: Some("depth fill"),
            size: extent,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage,
            view_formats: &[],
        };
        let source = device.create_texture_with_data(
            queue,
            &texture(
                wgpu::TextureFormat::R32Float,
                wgpu::TextureUsages::TEXTURE_BINDING,
            ),
            wgpu::util::TextureDataOrder::LayerMajor,
            bytemuck::cast_slice(depths),
        );
        let depth = device.create_texture(&texture(
            wgpu::TextureFormat::Depth32Float,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
        ));
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("depth fill"),
            source: wgpu::ShaderSource::Wgsl(DEPTH_FILL.into()),
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("depth fill"),
            layout: None,
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs"),
                compilation_options: Default::default(),
                buffers: &[],
            },
            primitive: Default::default(),
            depth_stencil: Some(wgpu::DepthStencilState {
                format: wgpu::TextureFormat::Depth32Float,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Always),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs"),
                compilation_options: Default::default(),
                targets: &[],
            }),
            multiview_mask: None,
            cache: None,
        });
        let view = source.create_view(&Default::default());
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("depth fill"),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(&view),
            }],
        });
        let target = depth.create_view(&Default::default());
        let mut encoder = device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("depth fill"),
                color_attachments: &[],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &target,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Store,
                    }),
                    stencil_ops: None,
                }),
                ..Default::default()
            });
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, &group, &[]);
            pass.draw(0..3, 0..1);
        }
        queue.submit([encoder.finish()]);
        depth
    }
}

impl Kernel<'_> {
    /// Bytes of the WGSL struct `type_name`, zeroed, to fill member by member.
    pub fn uniform(&self, type_name: &str) -> UniformBytes {
        let module = &self.shader.module;
        let (_, ty) = module
            .types
            .iter()
            .find(|(_, t)| t.name.as_deref() == Some(type_name))
            .unwrap_or_else(|| panic!("no struct {type_name}"));
        let naga::TypeInner::Struct { members, span } = &ty.inner else {
            panic!("{type_name} is not a struct");
        };
        UniformBytes {
            members: members
                .iter()
                .map(|m| (m.name.clone().unwrap_or_default(), m.offset as usize))
                .collect(),
            bytes: vec![0; *span as usize],
        }
    }

    fn binding(&self, name: &str) -> u32 {
        self.shader
            .module
            .global_variables
            .iter()
            .find(|(_, v)| v.name.as_deref() == Some(name))
            .and_then(|(_, v)| v.binding.as_ref())
            .unwrap_or_else(|| panic!("no bound global {name}"))
            .binding
    }

    /// Dispatches `entry` and returns every texture's and buffer's contents afterwards.
    pub fn run(
        &self,
        entry: &str,
        groups: [u32; 3],
        binds: &[(&str, Bind)],
    ) -> HashMap<String, Vec<u8>> {
        let device = &self.harness.gpu.device;
        let queue = &self.harness.gpu.queue;
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(entry),
            source: wgpu::ShaderSource::Wgsl(self.shader.composed.text.as_str().into()),
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(entry),
            layout: None,
            module: &module,
            entry_point: Some(entry),
            compilation_options: Default::default(),
            cache: None,
        });
        let mut textures = Vec::new();
        let mut buffers = Vec::new();
        let mut views = Vec::new();
        let mut samplers = Vec::new();
        for (name, bind) in binds {
            match bind {
                Bind::Texture {
                    format,
                    width,
                    height,
                    data,
                } => {
                    let mut usage = wgpu::TextureUsages::TEXTURE_BINDING
                        | wgpu::TextureUsages::COPY_SRC
                        | wgpu::TextureUsages::COPY_DST;
                    if !format.is_depth_stencil_format() {
                        usage |= wgpu::TextureUsages::STORAGE_BINDING;
                    }
                    let texture = device.create_texture_with_data(
                        queue,
                        &wgpu::TextureDescriptor {
                            label: Some(name),
                            size: wgpu::Extent3d {
                                width: *width,
                                height: *height,
                                depth_or_array_layers: 1,
                            },
                            mip_level_count: 1,
                            sample_count: 1,
                            dimension: wgpu::TextureDimension::D2,
                            format: *format,
                            usage,
                            view_formats: &[],
                        },
                        wgpu::util::TextureDataOrder::LayerMajor,
                        data,
                    );
                    views.push((*name, texture.create_view(&Default::default())));
                    textures.push((*name, texture));
                }
                Bind::Uniform(bytes) | Bind::Buffer(bytes) => {
                    let usage = if matches!(bind, Bind::Uniform(_)) {
                        wgpu::BufferUsages::UNIFORM
                    } else {
                        wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC
                    };
                    let buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                        label: Some(name),
                        contents: bytes,
                        usage,
                    });
                    buffers.push((*name, buffer, matches!(bind, Bind::Buffer(_))));
                }
                Bind::PointClamp => {
                    samplers.push((*name, device.create_sampler(&Default::default())));
                }
                Bind::Depth { size, depths } => {
                    let texture = self.harness.depth_texture(*size, *size, depths);
                    views.push((*name, texture.create_view(&Default::default())));
                }
            }
        }
        let mut entries = Vec::new();
        for (name, view) in &views {
            entries.push(wgpu::BindGroupEntry {
                binding: self.binding(name),
                resource: wgpu::BindingResource::TextureView(view),
            });
        }
        for (name, buffer, _) in &buffers {
            entries.push(wgpu::BindGroupEntry {
                binding: self.binding(name),
                resource: buffer.as_entire_binding(),
            });
        }
        for (name, sampler) in &samplers {
            entries.push(wgpu::BindGroupEntry {
                binding: self.binding(name),
                resource: wgpu::BindingResource::Sampler(sampler),
            });
        }
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(entry),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &entries,
        });
        let mut encoder = device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_compute_pass(&Default::default());
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, &group, &[]);
            pass.dispatch_workgroups(groups[0], groups[1], groups[2]);
        }
        queue.submit([encoder.finish()]);
        let mut out = HashMap::new();
        for (name, texture) in &textures {
            let texel = texture.format().block_copy_size(None).unwrap_or(4);
            let bytes = read_texture(device, queue, texture, texel)
                .unwrap_or_else(|e| panic!("reading {name}: {e}"));
            out.insert(name.to_string(), bytes);
        }
        for (name, buffer, storage) in &buffers {
            if *storage {
                let bytes = read_buffer(device, queue, buffer, 0, buffer.size())
                    .unwrap_or_else(|e| panic!("reading {name}: {e}"));
                out.insert(name.to_string(), bytes);
            }
        }
        out
    }
}

/// A WGSL struct's bytes, filled by member name.
pub struct UniformBytes {
    members: Vec<(String, usize)>,
    bytes: Vec<u8>,
}

impl UniformBytes {
    fn put(mut self, member: &str, data: &[u8]) -> Self {
        let offset = self
            .members
            .iter()
            .find(|(n, _)| n == member)
            .unwrap_or_else(|| panic!("no member {member}"))
            .1;
        self.bytes[offset..offset + data.len()].copy_from_slice(data);
        self
    }

    /// Writes f32 values (a vector or a column-major matrix) at a member.
    pub fn f32s(self, member: &str, values: &[f32]) -> Self {
        self.put(member, bytemuck::cast_slice(values))
    }

    /// Writes u32 values at a member.
    pub fn u32s(self, member: &str, values: &[u32]) -> Self {
        self.put(member, bytemuck::cast_slice(values))
    }

    /// The finished bytes.
    pub fn bind(self) -> Bind {
        Bind::Uniform(self.bytes)
    }
}

/// A texture input from f32 texels.
pub fn f32_texture(format: wgpu::TextureFormat, width: u32, height: u32, texels: &[f32]) -> Bind {
    Bind::Texture {
        format,
        width,
        height,
        data: bytemuck::cast_slice(texels).to_vec(),
    }
}

/// A texture input from u32 texels.
pub fn u32_texture(width: u32, height: u32, texels: &[u32]) -> Bind {
    Bind::Texture {
        format: wgpu::TextureFormat::R32Uint,
        width,
        height,
        data: bytemuck::cast_slice(texels).to_vec(),
    }
}

/// An output texture, zero-initialised.
pub fn output_texture(format: wgpu::TextureFormat, width: u32, height: u32) -> Bind {
    let texel = format.block_copy_size(None).unwrap_or(4);
    Bind::Texture {
        format,
        width,
        height,
        data: vec![0; (width * height * texel) as usize],
    }
}

/// Reads bytes back as f32 values.
pub fn as_f32(bytes: &[u8]) -> Vec<f32> {
    bytemuck::pod_collect_to_vec(bytes)
}

/// Reads bytes back as u32 values.
pub fn as_u32(bytes: &[u8]) -> Vec<u32> {
    bytemuck::pod_collect_to_vec(bytes)
}
