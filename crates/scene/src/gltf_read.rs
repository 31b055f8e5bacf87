//! The bytes behind a glTF file's accessors: buffers from data URIs, files next to it or a
//! GLB's binary chunk, and accessors read with every range checked against what the buffers
//! hold, so a short or lying file is an error, never a panic.

use crate::base64;
use crate::gltf_load::{named, read_bytes, InFile};
use crate::gltf_quantized::Accepts;
use crate::limits::MAX_LENGTH;
use crate::mesh::Mesh;
use gltf::accessor::{DataType, Dimensions};
use gltf::buffer::Source;
use gltf::mesh::Semantic;
use gltf::texture::Info;
use gltf::{Accessor, Document};
use std::path::Path;

/// Each buffer's bytes, or `None` after reporting the buffers that cannot be read.
pub(crate) fn read_buffers(
    f: &mut InFile,
    doc: &Document,
    blob: Option<Vec<u8>>,
) -> Option<Vec<Vec<u8>>> {
    let mut out = Vec::new();
    for b in doc.buffers() {
        let what = named("buffer", b.name(), b.index());
        let data = match b.source() {
            Source::Bin => blob
                .clone()
                .ok_or_else(|| "refers to a GLB binary chunk the file does not have".to_owned()),
            Source::Uri(uri) => from_uri(f.file, uri),
        };
        match data {
            Ok(d) if d.len() < b.length() => f.fail(format!(
                "{what}: holds {} bytes, less than its byteLength {}",
                d.len(),
                b.length()
            )),
            Ok(d) => out.push(d),
            Err(e) => f.fail(format!("{what}: {e}")),
        }
    }
    (out.len() == doc.buffers().len()).then_some(out)
}

/// A `data:...;base64,` URI's bytes, or a file's relative to the glTF file (`%XX` escapes
/// decoded).
pub(crate) fn from_uri(gltf: &Path, uri: &str) -> Result<Vec<u8>, String> {
    if let Some(rest) = uri.strip_prefix("data:") {
        let (_, payload) = rest
            .split_once(";base64,")
            .ok_or("a data URI that is not base64")?;
        return base64::decode(payload).map_err(|e| format!("data URI: {e}"));
    }
    let file = gltf
        .parent()
        .unwrap_or(Path::new(""))
        .join(percent_decoded(uri));
    read_bytes(&file).map_err(|e| format!("{}: {e}", file.display()))
}

/// The texture coordinate set a base colour texture reads, and its `KHR_texture_transform`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct UvSet {
    /// `TEXCOORD_n`'s n.
    pub set: u32,
    /// Rows of the 2x3 matrix taking (u, v, 1) to the transformed coordinates.
    pub transform: [[f32; 3]; 2],
}

impl UvSet {
    /// The set and transform of a texture reference (the transform's `texCoord` wins).
    pub fn of(info: &Info) -> UvSet {
        let Some(t) = info.texture_transform() else {
            return UvSet {
                set: info.tex_coord(),
                transform: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            };
        };
        let ([ox, oy], [sx, sy], r) = (t.offset(), t.scale(), t.rotation());
        let (sin, cos) = r.sin_cos();
        UvSet {
            set: t.tex_coord().unwrap_or(info.tex_coord()),
            // translation x rotation x scale, as the extension composes them.
            transform: [[cos * sx, sin * sy, ox], [-sin * sx, cos * sy, oy]],
        }
    }

    /// `c` transformed.
    pub fn apply(&self, [u, v]: [f32; 2]) -> [f32; 2] {
        self.transform.map(|[a, b, c]| a * u + b * v + c)
    }
}

/// A relative URI's path with `%XX` escapes decoded (an invalid escape stays as written).
fn percent_decoded(uri: &str) -> String {
    let bytes = uri.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = bytes
            .get(i + 1..i + 3)
            .and_then(|h| std::str::from_utf8(h).ok())
            .and_then(|h| u8::from_str_radix(h, 16).ok());
        match (bytes[i], hex) {
            (b'%', Some(v)) => {
                out.push(v);
                i += 3;
            }
            (b, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Reads accessors out of loaded buffers.
pub(crate) struct Accessors<'a> {
    pub buffers: &'a [Vec<u8>],
}

impl Accessors<'_> {
    /// The element byte slices of `a`, after checking that the view and buffer hold them.
    pub(crate) fn elements<'b>(&'b self, a: &Accessor) -> Result<Vec<&'b [u8]>, String> {
        let what = format!("accessor {}", a.index());
        if a.sparse().is_some() {
            return Err(format!("{what}: sparse accessors are not supported"));
        }
        let view = a.view().ok_or_else(|| {
            format!("{what}: has no bufferView (zero-filled accessors are not supported)")
        })?;
        let size = a.size();
        let stride = view.stride().unwrap_or(size).max(size);
        let count = a.count();
        let needed = count
            .checked_sub(1)
            .map_or(Some(0), |last| {
                stride
                    .checked_mul(last)?
                    .checked_add(size)?
                    .checked_add(a.offset())
            })
            .ok_or_else(|| format!("{what}: its byte range overflows"))?;
        if needed > view.length() {
            return Err(format!(
                "{what}: needs {needed} bytes of buffer view {}, which holds {}",
                view.index(),
                view.length()
            ));
        }
        let data = &self.buffers[view.buffer().index()];
        let end = view.offset().saturating_add(view.length());
        if end > data.len() {
            return Err(format!(
                "{what}: buffer view {} ends at byte {end}, past the {} bytes of buffer {}",
                view.index(),
                data.len(),
                view.buffer().index()
            ));
        }
        let start = view.offset() + a.offset();
        Ok((0..count)
            .map(|i| &data[start + i * stride..start + i * stride + size])
            .collect())
    }

    /// An unsigned SCALAR accessor's elements.
    fn indices(&self, a: &Accessor) -> Result<Vec<u32>, String> {
        let width = match (a.data_type(), a.dimensions()) {
            (DataType::U8, Dimensions::Scalar) => 1,
            (DataType::U16, Dimensions::Scalar) => 2,
            (DataType::U32, Dimensions::Scalar) => 4,
            (t, d) => {
                return Err(format!(
                    "accessor {}: indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT SCALAR, found {t:?} {d:?}",
                    a.index()
                ))
            }
        };
        Ok(self
            .elements(a)?
            .into_iter()
            .map(|e| {
                e[..width]
                    .iter()
                    .rev()
                    .fold(0u32, |v, &b| v << 8 | u32::from(b))
            })
            .collect())
    }

    /// A TRIANGLES primitive as a mesh named `name`: positions, normals (computed when the
    /// file has none), the texture coordinates `uv` asks for, and indices (0, 1, 2, ... when
    /// it has none), every index in range.
    pub fn triangles(
        &self,
        p: &gltf::Primitive,
        name: String,
        uv: Option<&UvSet>,
    ) -> Result<Mesh, String> {
        let positions = p
            .get(&Semantic::Positions)
            .ok_or("has no POSITION attribute")?;
        let positions = self.decoded::<3>(&positions, Accepts::Integer, MAX_LENGTH)?;
        let indices = match p.indices() {
            Some(a) => self.indices(&a)?,
            None => (0..positions.len() as u32).collect(),
        };
        if indices.len() % 3 != 0 {
            return Err(format!(
                "{} indices do not make whole triangles",
                indices.len()
            ));
        }
        if let Some((k, i)) = indices
            .iter()
            .enumerate()
            .find(|(_, i)| **i as usize >= positions.len())
        {
            return Err(format!(
                "index {k} is {i}, out of range for {} vertices",
                positions.len()
            ));
        }
        let normals = match p.get(&Semantic::Normals) {
            Some(a) => {
                let n = self.decoded::<3>(&a, Accepts::SignedNormalized, f64::from(f32::MAX))?;
                if n.len() != positions.len() {
                    return Err(format!(
                        "{} normals for {} positions",
                        n.len(),
                        positions.len()
                    ));
                }
                unit(n, a.index())?
            }
            None => smooth_normals(&positions, &indices),
        };
        let texcoords = match uv {
            Some(uv) => {
                let a = p.get(&Semantic::TexCoords(uv.set)).ok_or_else(|| {
                    format!(
                        "its material's base colour texture reads TEXCOORD_{}, which it does not have",
                        uv.set
                    )
                })?;
                let t = self.decoded::<2>(&a, Accepts::Integer, MAX_LENGTH)?;
                if t.len() != positions.len() {
                    return Err(format!(
                        "{} texture coordinates for {} positions",
                        t.len(),
                        positions.len()
                    ));
                }
                t.into_iter().map(|c| uv.apply(c)).collect()
            }
            None => Vec::new(),
        };
        Ok(Mesh {
            name,
            positions,
            normals,
            indices,
            texcoords,
        })
    }
}

/// Normals scaled to unit length; a zero normal is an error.
fn unit(normals: Vec<[f32; 3]>, accessor: usize) -> Result<Vec<[f32; 3]>, String> {
    normals
        .into_iter()
        .enumerate()
        .map(|(i, n)| {
            glam::Vec3::from(n)
                .try_normalize()
                .map(|u| u.to_array())
                .ok_or_else(|| format!("accessor {accessor}: normal {i} has zero length"))
        })
        .collect()
}

/// Area-weighted sums of the normals of the triangles at each vertex, normalised: smooth
/// where triangles share vertices, flat where they do not (unindexed meshes); +Y for a
/// vertex of degenerate triangles only.
fn smooth_normals(positions: &[[f32; 3]], indices: &[u32]) -> Vec<[f32; 3]> {
    let p = |i: u32| glam::DVec3::from(positions[i as usize].map(f64::from));
    let mut sums = vec![glam::DVec3::ZERO; positions.len()];
    for t in indices.chunks_exact(3) {
        let n = (p(t[1]) - p(t[0])).cross(p(t[2]) - p(t[0]));
        for &i in t {
            sums[i as usize] += n;
        }
    }
    sums.into_iter()
        .map(|s| {
            s.try_normalize()
                .unwrap_or(glam::DVec3::Y)
                .as_vec3()
                .to_array()
        })
        .collect()
}
