//! Base-colour images of a glTF file: PNG or JPEG bytes from a data URI, a file beside the
//! glTF file or a GLB buffer view, decoded to 8-bit sRGB RGBA. Each image is decoded once,
//! however many materials use it; a bad image is an error naming the image and the material.

use crate::gltf_load::{named, InFile};
use crate::gltf_read::from_uri;
use crate::mesh::Texture;
use gltf::image::Source;
use std::io::Cursor;
use std::path::Path;

/// Widest and tallest image decoded, in texels.
pub const MAX_IMAGE_SIZE: u32 = 8192;

/// The images decoded so far and where each went in the mesh set's textures.
pub(crate) struct Images<'a> {
    /// The file's buffers (GLB views and bufferView images read from them).
    pub buffers: &'a [Vec<u8>],
    /// Per glTF image, its index in `textures` once decoded.
    pub slots: Vec<Option<usize>>,
    /// Decoded images.
    pub textures: Vec<Texture>,
}

impl<'a> Images<'a> {
    /// No image decoded yet for a document of `count` images.
    pub fn new(buffers: &'a [Vec<u8>], count: usize) -> Self {
        Images {
            buffers,
            slots: vec![None; count],
            textures: Vec::new(),
        }
    }

    /// The texture index of `image`, decoding it on first use; `material` names the user in
    /// errors.
    pub fn texture(
        &mut self,
        f: &mut InFile,
        image: &gltf::Image,
        material: &str,
    ) -> Option<usize> {
        if let Some(done) = self.slots.get(image.index()).copied().flatten() {
            return Some(done);
        }
        let what = named("image", image.name(), image.index());
        match self.bytes(f.file, image).and_then(|b| decode(&b)) {
            Ok((width, height, rgba)) => {
                self.textures.push(Texture {
                    name: image
                        .name()
                        .map_or_else(|| format!("image {}", image.index()), str::to_owned),
                    width,
                    height,
                    rgba,
                });
                let slot = self.textures.len() - 1;
                if let Some(s) = self.slots.get_mut(image.index()) {
                    *s = Some(slot);
                }
                Some(slot)
            }
            Err(e) => {
                f.fail(format!("{material}: base colour {what}: {e}"));
                None
            }
        }
    }

    fn bytes(&self, file: &Path, image: &gltf::Image) -> Result<Vec<u8>, String> {
        match image.source() {
            Source::View { view, .. } => {
                let data = &self.buffers[view.buffer().index()];
                let end = view.offset().checked_add(view.length());
                end.and_then(|end| data.get(view.offset()..end))
                    .map(<[u8]>::to_vec)
                    .ok_or_else(|| {
                        format!(
                            "buffer view {} lies past the {} bytes of buffer {}",
                            view.index(),
                            data.len(),
                            view.buffer().index()
                        )
                    })
            }
            Source::Uri { uri, .. } => from_uri(file, uri),
        }
    }
}

/// A PNG or JPEG image as (width, height, RGBA8 texels).
pub fn decode(bytes: &[u8]) -> Result<(u32, u32, Vec<u8>), String> {
    let format = image::guess_format(bytes)
        .map_err(|_| "not a PNG or JPEG image (unrecognised bytes)".to_owned())?;
    if !matches!(format, image::ImageFormat::Png | image::ImageFormat::Jpeg) {
        return Err(format!(
            "a {format:?} image: only PNG and JPEG are supported"
        ));
    }
    let mut reader = image::ImageReader::with_format(Cursor::new(bytes), format);
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_IMAGE_SIZE);
    limits.max_image_height = Some(MAX_IMAGE_SIZE);
    reader.limits(limits);
    let decoded = reader.decode().map_err(|e| match e {
        image::ImageError::Limits(_) => {
            format!("larger than {MAX_IMAGE_SIZE} x {MAX_IMAGE_SIZE} texels")
        }
        other => format!("cannot decode the {format:?} image: {other}"),
    })?;
    let rgba = decoded.to_rgba8();
    Ok((rgba.width(), rgba.height(), rgba.into_raw()))
}
