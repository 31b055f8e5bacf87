//! `epigraph export-gltf`: a scene as one glTF 2.0 JSON file, buffer embedded.

use super::console::Out;
use super::output::{check_output, write_file, Kind};
use clap::Args;
use std::path::PathBuf;

/// Arguments of `epigraph export-gltf`.
#[derive(Args, Debug)]
pub struct ExportArgs {
    /// Scene file, e.g. graphs/scenes/spot_colonnade.ron.
    #[arg(long)]
    pub scene: PathBuf,
    /// Output file, ending in .gltf.
    #[arg(long)]
    pub out: PathBuf,
}

/// Loads the scene and writes it; the output path is checked before the scene is read.
pub fn run(args: &ExportArgs, out: &mut Out) -> Result<(), String> {
    check_output("--out", &args.out, Kind::Gltf)?;
    let scene = epigraph_scene::load(&args.scene).map_err(|e| e.to_string())?;
    let meshes = scene.raster_meshes();
    write_file(&args.out, epigraph_scene::gltf_export::to_gltf(&scene))?;
    out.line(format!(
        "wrote {}: {} meshes, {} materials, {} instances, {} triangles, a camera and a light",
        args.out.display(),
        meshes.meshes.len(),
        meshes.materials.len(),
        meshes.instances.len(),
        meshes.triangle_count()
    ));
    Ok(())
}
