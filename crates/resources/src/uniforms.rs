//! Host uniform blocks: one buffer per name, sized by reflection, written once per frame.

use std::collections::BTreeMap;

/// Why a uniform write or upload failed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum UniformError {
    /// No live pass binds a block of that name.
    #[error("no pass binds a uniform block named `{name}` (blocks: {known})")]
    Unknown {
        /// The name.
        name: String,
        /// The blocks the plan binds.
        known: String,
    },
    /// The host struct's size differs from the WGSL struct's.
    #[error("uniform block `{name}`: the host value has {found} bytes but the shader's struct has {expected}")]
    Size {
        /// The name.
        name: String,
        /// Reflected size.
        expected: u64,
        /// Host size.
        found: u64,
    },
    /// Shaders disagree on the size of one block.
    #[error("uniform block `{name}` is {first} bytes in `{first_pass}` but {second} bytes in `{second_pass}`")]
    Conflict {
        /// The name.
        name: String,
        /// Size in the first pass.
        first: u64,
        /// That pass.
        first_pass: String,
        /// Size in the other pass.
        second: u64,
        /// That pass.
        second_pass: String,
    },
    /// A frame ran before the host set a block.
    #[error("uniform block(s) never set: {names}")]
    Unset {
        /// The names.
        names: String,
    },
}

#[derive(Debug, Clone)]
struct Block {
    size: u64,
    first_pass: String,
    buffer: Option<wgpu::Buffer>,
    data: Option<Vec<u8>>,
    dirty: bool,
}

/// The uniform blocks of a plan; a clone shares the same buffers.
#[derive(Debug, Default, Clone)]
pub struct Uniforms {
    blocks: BTreeMap<String, Block>,
}

impl Uniforms {
    /// Records that `pass` binds block `name` of `size` bytes; all passes must agree.
    pub fn declare(&mut self, name: &str, size: u64, pass: &str) -> Result<(), UniformError> {
        if let Some(b) = self.blocks.get(name) {
            if b.size != size {
                return Err(UniformError::Conflict {
                    name: name.into(),
                    first: b.size,
                    first_pass: b.first_pass.clone(),
                    second: size,
                    second_pass: pass.into(),
                });
            }
            return Ok(());
        }
        self.blocks.insert(
            name.into(),
            Block {
                size,
                first_pass: pass.into(),
                buffer: None,
                data: None,
                dirty: false,
            },
        );
        Ok(())
    }

    /// Creates the buffers of declared blocks, keeping values (and buffers) from `previous`
    /// where name and size match; `as_storage` adds STORAGE usage for blocks bound as
    /// read-only storage.
    pub fn realise(&mut self, device: &wgpu::Device, previous: Uniforms, as_storage: bool) {
        let mut usage = wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST;
        if as_storage {
            usage |= wgpu::BufferUsages::STORAGE;
        }
        let mut previous = previous.blocks;
        for (name, block) in &mut self.blocks {
            if let Some(old) = previous.remove(name).filter(|o| o.size == block.size) {
                block.buffer = old.buffer;
                block.data = old.data;
                block.dirty = old.dirty;
            }
            if block.buffer.is_none() {
                block.buffer = Some(device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(name),
                    size: block.size,
                    usage,
                    mapped_at_creation: false,
                }));
            }
        }
    }

    /// The bytes last set for a block, if any.
    pub fn data(&self, name: &str) -> Option<&[u8]> {
        self.blocks.get(name).and_then(|b| b.data.as_deref())
    }

    /// Stores the bytes of a block for the next frame.
    pub fn set(&mut self, name: &str, bytes: &[u8]) -> Result<(), UniformError> {
        let known = self.names();
        let block = self
            .blocks
            .get_mut(name)
            .ok_or_else(|| UniformError::Unknown {
                name: name.into(),
                known,
            })?;
        if bytes.len() as u64 != block.size {
            return Err(UniformError::Size {
                name: name.into(),
                expected: block.size,
                found: bytes.len() as u64,
            });
        }
        block.data = Some(bytes.to_vec());
        block.dirty = true;
        Ok(())
    }

    /// Reflected size of a block.
    pub fn size(&self, name: &str) -> Option<u64> {
        self.blocks.get(name).map(|b| b.size)
    }

    /// The buffer of a block.
    pub fn buffer(&self, name: &str) -> Option<&wgpu::Buffer> {
        self.blocks.get(name).and_then(|b| b.buffer.as_ref())
    }

    /// Writes the blocks changed since the last frame; every block must have been set.
    pub fn upload(&mut self, queue: &wgpu::Queue) -> Result<(), UniformError> {
        let unset: Vec<_> = self
            .blocks
            .iter()
            .filter(|(_, b)| b.data.is_none())
            .map(|(n, _)| n.as_str())
            .collect();
        if !unset.is_empty() {
            return Err(UniformError::Unset {
                names: unset.join(", "),
            });
        }
        for block in self.blocks.values_mut().filter(|b| b.dirty) {
            if let (Some(buffer), Some(data)) = (&block.buffer, &block.data) {
                queue.write_buffer(buffer, 0, data);
            }
            block.dirty = false;
        }
        Ok(())
    }

    fn names(&self) -> String {
        self.blocks.keys().cloned().collect::<Vec<_>>().join(", ")
    }
}
