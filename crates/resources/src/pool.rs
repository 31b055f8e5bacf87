//! The physical resources of a plan: one texture per texture slot, one arena buffer, and the
//! host's imports. A new plan reuses every texture whose descriptor is unchanged.

use epigraph_graph::formats::texture_bytes;
use epigraph_graph::plan::{Placement, Plan, ResourceDesc, Role, TextureDesc};
use std::collections::BTreeMap;
use wgpu::{BufferUsages, Extent3d, TextureDimension, TextureFormat, TextureUsages};

/// A resource the host hands in; equal when it is the same wgpu object.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Imported {
    /// A texture.
    Texture(wgpu::Texture),
    /// A buffer.
    Buffer(wgpu::Buffer),
}

/// What a rebuild created and what it kept.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RebuildStats {
    /// Physical textures created.
    pub textures_created: usize,
    /// Physical textures kept from the previous plan.
    pub textures_reused: usize,
    /// Whether the arena buffer was created anew.
    pub arena_created: bool,
}

/// Where a resource lives, resolved.
#[derive(Debug, Clone, Copy)]
pub enum Physical<'a> {
    /// A whole texture.
    Texture(&'a wgpu::Texture),
    /// A buffer range.
    Buffer {
        /// The buffer.
        buffer: &'a wgpu::Buffer,
        /// Byte offset.
        offset: u64,
        /// Byte size.
        size: u64,
    },
}

/// Why a resource could not be resolved or imported.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PoolError {
    /// No resource of that name.
    #[error("no resource named `{name}` in the plan")]
    Unknown {
        /// The name.
        name: String,
    },
    /// The resource is not an import.
    #[error("`{name}` is not an import of the graph (imports: {imports})")]
    NotImport {
        /// The name.
        name: String,
        /// The graph's imports.
        imports: String,
    },
    /// An import does not match the graph's declaration.
    #[error("import `{name}` does not match its declaration: expected {expected}, got {found}")]
    ImportMismatch {
        /// The name.
        name: String,
        /// What the graph declares.
        expected: String,
        /// What the host passed.
        found: String,
    },
    /// An import was never bound.
    #[error("import `{name}` has not been bound (call import_texture / import_buffer)")]
    MissingImport {
        /// The name.
        name: String,
    },
    /// A live resource of the plan has no memory (a compiler bug).
    #[error("resource `{name}` has no placement")]
    Unplaced {
        /// The name.
        name: String,
    },
}

/// The physical resources of the current plan; a clone shares the same wgpu objects.
#[derive(Debug, Default, Clone)]
pub struct Pool {
    slots: Vec<(TextureDesc, wgpu::Texture)>,
    arena: Option<(u64, BufferUsages, wgpu::Buffer)>,
    imports: BTreeMap<String, Imported>,
}

/// Usage added to every texture so any resource can be read back.
const EXTRA_TEXTURE_USAGE: TextureUsages = TextureUsages::COPY_SRC;
/// Usage added to the arena so any buffer can be read back.
const EXTRA_BUFFER_USAGE: BufferUsages = BufferUsages::COPY_SRC;

impl Pool {
    /// Creates what `plan` needs, reusing textures of the previous plan whose descriptor is
    /// unchanged and the arena when its size and usage are.
    pub fn realise(&mut self, device: &wgpu::Device, plan: &Plan) -> RebuildStats {
        let mut stats = RebuildStats::default();
        let mut old: Vec<Option<(TextureDesc, wgpu::Texture)>> = std::mem::take(&mut self.slots)
            .into_iter()
            .map(Some)
            .collect();
        for (index, slot) in plan.texture_slots.iter().enumerate() {
            let reused = old
                .iter_mut()
                .find(|o| o.as_ref().is_some_and(|(d, _)| *d == slot.desc))
                .and_then(Option::take);
            let texture = match reused {
                Some((_, texture)) => {
                    stats.textures_reused += 1;
                    texture
                }
                None => {
                    stats.textures_created += 1;
                    device.create_texture(&texture_descriptor(&slot.desc, &format!("slot {index}")))
                }
            };
            self.slots.push((slot.desc.clone(), texture));
        }
        let usage = plan.arena.usage | EXTRA_BUFFER_USAGE;
        let keep = matches!(&self.arena, Some((s, u, _)) if *s == plan.arena.size && *u == usage);
        if !keep {
            self.arena = (plan.arena.size > 0).then(|| {
                stats.arena_created = true;
                let buffer = device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("arena"),
                    size: plan.arena.size,
                    usage,
                    mapped_at_creation: false,
                });
                (plan.arena.size, usage, buffer)
            });
        }
        // An import that no longer matches (a resize) must be bound again.
        self.imports
            .retain(|name, resource| check_import(plan, name, resource).is_ok());
        stats
    }

    /// Bytes of what was really created: each slot texture's size in its format, summed over
    /// mips and layers, plus the arena buffer's size.
    pub fn allocated_bytes(&self) -> u64 {
        let textures: u64 = self
            .slots
            .iter()
            .map(|(_, t)| created_texture_bytes(t))
            .sum();
        textures + self.arena.as_ref().map_or(0, |(_, _, b)| b.size())
    }

    /// Number of physical textures.
    pub fn texture_count(&self) -> usize {
        self.slots.len()
    }

    /// Binds a host texture or buffer to an import of the plan, checked against its
    /// declaration; whether it differs from the resource bound before.
    pub fn import(
        &mut self,
        plan: &Plan,
        name: &str,
        resource: Imported,
    ) -> Result<bool, PoolError> {
        check_import(plan, name, &resource)?;
        let changed = self.imports.get(name) != Some(&resource);
        self.imports.insert(name.to_owned(), resource);
        Ok(changed)
    }

    /// The host resource bound to import `name`, if any.
    pub fn imported(&self, name: &str) -> Option<&Imported> {
        self.imports.get(name)
    }

    /// The memory of a resource of `plan`.
    pub fn physical<'a>(&'a self, plan: &Plan, index: usize) -> Result<Physical<'a>, PoolError> {
        let r = &plan.resources[index];
        let unplaced = || PoolError::Unplaced {
            name: r.name.clone(),
        };
        match (r.placement, &r.desc) {
            (Placement::TextureSlot(slot), _) => self
                .slots
                .get(slot)
                .map(|(_, t)| Physical::Texture(t))
                .ok_or_else(unplaced),
            (Placement::Arena(offset), ResourceDesc::Buffer(b)) => self
                .arena
                .as_ref()
                .map(|(_, _, buffer)| Physical::Buffer {
                    buffer,
                    offset,
                    size: b.size,
                })
                .ok_or_else(unplaced),
            (Placement::Imported, desc) => match self.imports.get(&r.name) {
                Some(Imported::Texture(t)) => Ok(Physical::Texture(t)),
                Some(Imported::Buffer(buffer)) => Ok(Physical::Buffer {
                    buffer,
                    offset: 0,
                    size: match desc {
                        ResourceDesc::Buffer(b) => b.size,
                        ResourceDesc::Texture(_) => buffer.size(),
                    },
                }),
                None => Err(PoolError::MissingImport {
                    name: r.name.clone(),
                }),
            },
            _ => Err(unplaced()),
        }
    }
}

/// Checks a host resource against the plan's declaration of import `name`.
fn check_import(plan: &Plan, name: &str, resource: &Imported) -> Result<(), PoolError> {
    let r = plan
        .resources
        .iter()
        .find(|r| r.name == name)
        .ok_or_else(|| PoolError::Unknown { name: name.into() })?;
    if r.role != Role::Import {
        let imports: Vec<_> = plan
            .resources
            .iter()
            .filter(|r| r.role == Role::Import)
            .map(|r| r.name.as_str())
            .collect();
        return Err(PoolError::NotImport {
            name: name.into(),
            imports: imports.join(", "),
        });
    }
    let mismatch = |expected: String, found: String| PoolError::ImportMismatch {
        name: name.into(),
        expected,
        found,
    };
    match (&r.desc, resource) {
        (ResourceDesc::Texture(d), Imported::Texture(t)) => {
            let found = describe_texture(t.format(), t.dimension(), t.size(), t.mip_level_count());
            let expected = describe_texture(d.format, d.dimension, extent(d), d.mip_level_count);
            if found != expected {
                return Err(mismatch(expected, found));
            }
            if !t.usage().contains(d.usage) {
                return Err(mismatch(
                    format!("usage {:?}", d.usage),
                    format!("usage {:?}", t.usage()),
                ));
            }
        }
        (ResourceDesc::Buffer(d), Imported::Buffer(b)) => {
            if b.size() < d.size || !b.usage().contains(d.usage) {
                return Err(mismatch(
                    format!(
                        "a buffer of at least {} bytes with usage {:?}",
                        d.size, d.usage
                    ),
                    format!("{} bytes with usage {:?}", b.size(), b.usage()),
                ));
            }
        }
        (ResourceDesc::Texture(_), Imported::Buffer(_)) => {
            return Err(mismatch("a texture".into(), "a buffer".into()))
        }
        (ResourceDesc::Buffer(_), Imported::Texture(_)) => {
            return Err(mismatch("a buffer".into(), "a texture".into()))
        }
    }
    Ok(())
}

fn extent(d: &TextureDesc) -> Extent3d {
    Extent3d {
        width: d.size[0],
        height: d.size[1],
        depth_or_array_layers: d.size[2],
    }
}

fn describe_texture(
    format: TextureFormat,
    dimension: TextureDimension,
    size: Extent3d,
    mips: u32,
) -> String {
    format!(
        "{format:?} {dimension:?} {}x{}x{} with {mips} mip(s)",
        size.width, size.height, size.depth_or_array_layers
    )
}

/// The descriptor of the texture the executor creates for `desc`: the plan's usage plus
/// `COPY_SRC`, so that any resource can be read back.
pub fn texture_descriptor<'a>(desc: &TextureDesc, label: &'a str) -> wgpu::TextureDescriptor<'a> {
    wgpu::TextureDescriptor {
        label: Some(label),
        size: extent(desc),
        mip_level_count: desc.mip_level_count,
        sample_count: 1,
        dimension: desc.dimension,
        format: desc.format,
        usage: desc.usage | EXTRA_TEXTURE_USAGE,
        view_formats: &[],
    }
}

/// Counted by the compiler's own function, so the plan's budget is what the pool holds.
fn created_texture_bytes(t: &wgpu::Texture) -> u64 {
    let size = t.size();
    let extent = [size.width, size.height, size.depth_or_array_layers];
    texture_bytes(t.format(), t.dimension(), extent, t.mip_level_count())
}

#[cfg(test)]
mod tests {
    use super::*;
    use epigraph_graph::plan::TextureUsages;

    #[test]
    fn the_descriptor_keeps_the_plan_and_adds_copy_source() {
        let desc = TextureDesc {
            format: TextureFormat::Depth32FloatStencil8,
            dimension: TextureDimension::D2,
            size: [16, 8, 3],
            mip_level_count: 2,
            usage: TextureUsages::RENDER_ATTACHMENT,
        };
        let d = texture_descriptor(&desc, "depth");
        assert_eq!(d.label, Some("depth"));
        assert_eq!(
            (d.size.width, d.size.height, d.size.depth_or_array_layers),
            (16, 8, 3)
        );
        assert_eq!((d.mip_level_count, d.sample_count), (2, 1));
        assert_eq!(d.format, TextureFormat::Depth32FloatStencil8);
        assert_eq!(
            d.usage,
            TextureUsages::RENDER_ATTACHMENT | TextureUsages::COPY_SRC
        );
    }
}
