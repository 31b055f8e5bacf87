//! Vertex attributes in the component types `KHR_mesh_quantization` allows, decoded to f32:
//! normalized integers map to [0, 1] (unsigned) or [-1, 1] (signed, -128 and -32768 clamped
//! to -1), plain integers keep their value (the node's scale, or the texture transform for
//! texture coordinates, dequantises them).

use crate::checker::num;
use crate::gltf_read::Accessors;
use gltf::accessor::{DataType, Dimensions};
use gltf::Accessor;

/// Which component types an attribute accepts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Accepts {
    /// FLOAT; BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT normalized or not (POSITION,
    /// TEXCOORD_n).
    Integer,
    /// FLOAT; normalized BYTE or SHORT (NORMAL).
    SignedNormalized,
}

/// One component as f32, `normalized` or as its integer value.
fn component(t: DataType, bytes: &[u8], normalized: bool) -> f32 {
    let b = |k: usize| bytes.get(k).copied().unwrap_or_default();
    match t {
        DataType::F32 => f32::from_le_bytes([b(0), b(1), b(2), b(3)]),
        DataType::I8 => {
            let v = f32::from(b(0) as i8);
            if normalized {
                (v / 127.0).max(-1.0)
            } else {
                v
            }
        }
        DataType::U8 => {
            let v = f32::from(b(0));
            if normalized {
                v / 255.0
            } else {
                v
            }
        }
        DataType::I16 => {
            let v = f32::from(i16::from_le_bytes([b(0), b(1)]));
            if normalized {
                (v / 32767.0).max(-1.0)
            } else {
                v
            }
        }
        DataType::U16 => {
            let v = f32::from(u16::from_le_bytes([b(0), b(1)]));
            if normalized {
                v / 65535.0
            } else {
                v
            }
        }
        DataType::U32 => b(0) as f32,
    }
}

fn allowed(accepts: Accepts, t: DataType, normalized: bool) -> bool {
    match (t, normalized) {
        (DataType::F32, false) => true,
        (DataType::F32 | DataType::U32, _) => false,
        (DataType::I8 | DataType::I16, n) => accepts == Accepts::Integer || n,
        (DataType::U8 | DataType::U16, _) => accepts == Accepts::Integer,
    }
}

impl Accessors<'_> {
    /// The elements of a `N`-component accessor of a type `accepts` allows, decoded, each
    /// finite and of magnitude at most `limit`.
    pub(crate) fn decoded<const N: usize>(
        &self,
        a: &Accessor,
        accepts: Accepts,
        limit: f64,
    ) -> Result<Vec<[f32; N]>, String> {
        let what = format!("accessor {}", a.index());
        let dims = match N {
            2 => Dimensions::Vec2,
            3 => Dimensions::Vec3,
            _ => Dimensions::Vec4,
        };
        let (t, normalized) = (a.data_type(), a.normalized());
        if a.dimensions() != dims || !allowed(accepts, t, normalized) {
            let wanted = match accepts {
                Accepts::Integer => {
                    "FLOAT, or BYTE, UNSIGNED_BYTE, SHORT or UNSIGNED_SHORT (normalized or not)"
                }
                Accepts::SignedNormalized => "FLOAT, or normalized BYTE or SHORT",
            };
            return Err(format!(
                "{what}: expected {wanted} {dims:?}, found {}{t:?} {:?}",
                if normalized { "normalized " } else { "" },
                a.dimensions()
            ));
        }
        let width = t.size();
        let mut out = Vec::new();
        for (i, e) in self.elements(a)?.into_iter().enumerate() {
            let v: [f32; N] =
                std::array::from_fn(|k| component(t, &e[k * width..(k + 1) * width], normalized));
            if v.iter()
                .any(|x| !(x.is_finite() && f64::from(x.abs()) <= limit))
            {
                return Err(format!(
                    "{what}: element {i} {v:?} is not finite or exceeds {} in magnitude",
                    num(limit)
                ));
            }
            out.push(v);
        }
        Ok(out)
    }
}
