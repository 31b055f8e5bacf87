//! Screenshots: the frame's final image (the pixels `render` writes) or the composed window
//! with the overlay, written as PNG through a temporary file renamed over the target.

use epigraph_resources::{save_png, Readback, ToneMap};
use std::path::Path;

/// [`epigraph_source::write_atomically`] into `path`'s directory, created when missing.
fn write_atomically(
    path: &Path,
    write: impl FnOnce(&Path) -> Result<(), String>,
) -> Result<(), String> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("{}: cannot create the directory: {e}", dir.display()))?;
    }
    epigraph_source::write_atomically(path, write)
}

/// Writes the frame's final image as `render` does (clamped, sRGB-encoded, 8 bits).
pub fn save_frame(image: &Readback, path: &Path) -> Result<(), String> {
    write_atomically(path, |tmp| {
        save_png(image, tmp, ToneMap::Clamp { exposure: 1.0 })
            .map_err(|e| format!("{}: {e}", path.display()))
    })
}

/// Writes 8-bit RGBA pixels already encoded for display.
pub fn save_rgba(width: u32, height: u32, rgba: Vec<u8>, path: &Path) -> Result<(), String> {
    let image = image::RgbaImage::from_raw(width, height, rgba)
        .ok_or_else(|| format!("{}: pixel count does not match the size", path.display()))?;
    write_atomically(path, |tmp| {
        image
            .save_with_format(tmp, image::ImageFormat::Png)
            .map_err(|e| format!("{}: cannot write: {e}", path.display()))
    })
}

/// An error unless `path` ends in `.png`, checked before the window opens.
pub fn check_png(flag: &str, path: &Path) -> Result<(), String> {
    let png = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !png {
        return Err(format!(
            "{flag} {}: expected a file name ending in .png",
            path.display()
        ));
    }
    if path.is_dir() {
        return Err(format!("{flag} {}: is a directory", path.display()));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_write_keeps_the_old_file_and_no_temporary() {
        let dir = std::env::temp_dir().join(format!("epigraph-shot-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("keep.png");
        std::fs::write(&path, b"old").unwrap();
        let err = save_rgba(2, 2, vec![0; 3], &path).unwrap_err();
        assert!(err.contains("pixel count"), "{err}");
        assert_eq!(std::fs::read(&path).unwrap(), b"old");
        save_rgba(1, 1, vec![255, 0, 0, 255], &path).unwrap();
        let back = image::open(&path).unwrap().to_rgba8();
        assert_eq!(back.get_pixel(0, 0).0, [255, 0, 0, 255]);
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
    }

    #[test]
    fn only_png_names_are_accepted() {
        assert!(check_png("--screenshot", Path::new("a.PNG")).is_ok());
        let err = check_png("--screenshot", Path::new("a.jpg")).unwrap_err();
        assert_eq!(
            err,
            "--screenshot a.jpg: expected a file name ending in .png"
        );
    }
}
