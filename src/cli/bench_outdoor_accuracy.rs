//! `epigraph bench-outdoor`'s accuracy sweep: the first profile of a size (the chapter's high
//! quality) against the outdoor brute force on several scenes (the camera on the ground and in
//! the air) at several times of day, one frame each: PSNR and the 99th percentile of the
//! tone-mapped difference, a CSV and a console table.

use super::frame_setup::load_scene;
use epigraph_frame::metrics::compare;
use epigraph_frame::{FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::{Gpu, Readback};
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// One scene at one hour, measured.
#[derive(Debug, Clone)]
pub struct AccuracyRow {
    /// Width and height.
    pub size: [u32; 2],
    /// Profile.
    pub profile: String,
    /// The scene file.
    pub scene: PathBuf,
    /// Hours after midnight the sun was moved to.
    pub hours: f64,
    /// PSNR of the radiance against the brute force's (tone-mapped).
    pub psnr_db: f64,
    /// 99th percentile of the per-pixel tone-mapped difference.
    pub p99: f64,
}

/// What the sweep runs: scenes, hours, and per size the profile and its parameters.
pub struct Sweep<'a> {
    /// Scene files with their scenes, each with an atmosphere ([`load_scenes`]).
    pub scenes: Vec<(PathBuf, epigraph_scene::Scene)>,
    /// Hours after midnight.
    pub hours: &'a [f64],
    /// Sizes with the profile and parameters to run there.
    pub sizes: Vec<([u32; 2], String, ParamSet)>,
}

/// One frame of `variant` on `scene` with its sun at `hours`.
fn frame_at(
    gpu: &Gpu,
    scene: &epigraph_scene::Scene,
    variant: &'static Variant,
    params: &ParamSet,
    hours: f64,
) -> Result<Readback, String> {
    let spec = FrameSpec {
        variant,
        params: params.clone(),
        ..FrameSpec::new(Path::new("."), variant)
    };
    let mut driver = FrameDriver::new(gpu, scene, &spec).map_err(|e| e.to_string())?;
    driver.set_time_of_day(hours).map_err(|e| e.to_string())?;
    driver.run_frame().map_err(|e| e.to_string())?;
    driver.radiance().map_err(|e| e.to_string())
}

/// Loads the sweep's scenes, each checked for an atmosphere, before any frame runs.
pub fn load_scenes(paths: &[PathBuf]) -> Result<Vec<(PathBuf, epigraph_scene::Scene)>, String> {
    let mut scenes = Vec::new();
    for path in paths {
        let scene = load_scene(path)?;
        if scene.atmosphere.is_none() {
            return Err(format!(
                "{}: --accuracy-scenes: the scene's medium is not a planet's atmosphere",
                path.display()
            ));
        }
        scenes.push((path.clone(), scene));
    }
    Ok(scenes)
}

/// Runs the sweep.
pub fn run_sweep(gpu: &Gpu, sweep: &Sweep) -> Result<Vec<AccuracyRow>, String> {
    let brute = Variant::by_name("brute_force").map_err(|e| e.to_string())?;
    let trees = Variant::by_name("epipolar").map_err(|e| e.to_string())?;
    let mut rows = Vec::new();
    for (size, profile, params) in &sweep.sizes {
        for (path, scene) in &sweep.scenes {
            for &hours in sweep.hours {
                let label = |what: &str| format!("{} at {hours} h ({what})", path.display());
                let reference =
                    frame_at(gpu, scene, brute, params, hours).map_err(|e| label(&e))?;
                let image = frame_at(gpu, scene, trees, params, hours).map_err(|e| label(&e))?;
                let error = compare(&image, &reference)
                    .ok_or_else(|| label("the images differ in size"))?;
                eprintln!("{}: {:.2} dB", label(profile), error.psnr_db);
                rows.push(AccuracyRow {
                    size: *size,
                    profile: profile.clone(),
                    scene: path.clone(),
                    hours,
                    psnr_db: error.psnr_db,
                    p99: error.p99,
                });
            }
        }
    }
    Ok(rows)
}

/// The accuracy CSV's header.
pub const ACCURACY_HEADER: &str = "width,height,profile,scene,hours,psnr_db,p99";

/// The rows as CSV.
pub fn accuracy_csv(rows: &[AccuracyRow]) -> String {
    let mut csv = format!("{ACCURACY_HEADER}\n");
    for r in rows {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{:.2},{:.6}",
            r.size[0],
            r.size[1],
            r.profile,
            r.scene.display(),
            r.hours,
            r.psnr_db,
            r.p99
        );
    }
    csv
}

/// The rows as the console's table.
pub fn accuracy_table(rows: &[AccuracyRow]) -> String {
    let mut t =
        String::from("size       profile                      hours    PSNR      p99  scene\n");
    for r in rows {
        let _ = writeln!(
            t,
            "{:<10} {:<28} {:>5.2} {:>7.2} {:>8.5}  {}",
            format!("{}x{}", r.size[0], r.size[1]),
            r.profile,
            r.hours,
            r.psnr_db,
            r.p99,
            r.scene.display()
        );
    }
    t
}
