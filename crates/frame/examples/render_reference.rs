//! Renders a scene with the scene passes and the brute-force reference and writes the result
//! (Reinhard tone mapping) as a PNG.
//!
//!     cargo run --release -p epigraph-frame --example render_reference -- \
//!         graphs/scenes/spot_colonnade.ron out.png [width height exposure]

use epigraph_frame::scene_inputs::{bind_scene, scene_params};
use epigraph_graph::{load_and_compile, ParamSet};
use epigraph_resources::{save_png, Executor, Gpu, GpuRequest, ToneMap};
use std::path::{Path, PathBuf};

fn main() {
    if let Err(e) = run() {
        eprintln!("{e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [scene_path, out, rest @ ..] = args.as_slice() else {
        return Err("usage: render_reference SCENE.ron OUT.png [WIDTH HEIGHT EXPOSURE]".into());
    };
    let number = |i: usize, default: f64| -> Result<f64, String> {
        rest.get(i).map_or(Ok(default), |s| {
            s.parse().map_err(|_| format!("`{s}` is not a number"))
        })
    };
    let screen = [number(0, 256.0)? as u32, number(1, 144.0)? as u32];
    let exposure = number(2, 4.0)? as f32;
    let scene = epigraph_scene::load(Path::new(scene_path)).map_err(|e| e.to_string())?;
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let graph = root.join("crates/frame/tests/graphs/reference.ron");
    let plan = load_and_compile(&graph, &scene_params(&scene, screen, ParamSet::default()))
        .map_err(|e| e.to_string())?;
    let gpu = Gpu::new(&GpuRequest {
        features: plan.features,
        ..Default::default()
    })
    .map_err(|e| e.to_string())?;
    let mut ex = Executor::new(&gpu, &plan, &root.join("shaders")).map_err(|e| e.to_string())?;
    bind_scene(&mut ex, &gpu, &scene, screen).map_err(|e| e.to_string())?;
    let stats = ex.run_frame().map_err(|e| e.to_string())?;
    let image = ex.read_f32("scattered").map_err(|e| e.to_string())?;
    save_png(&image, Path::new(out), ToneMap::Reinhard { exposure }).map_err(|e| e.to_string())?;
    for pass in &stats.passes {
        println!(
            "{:<40} {:>9.3} ms",
            pass.name,
            pass.gpu.map_or(f64::NAN, |s| s.ms())
        );
    }
    Ok(())
}
