//! Scenes of meshes through the rasterised scene passes: the colonnade exported to glTF and
//! loaded back renders as the analytic colonnade does, and the procedural atrium's epipolar
//! frame matches its brute force (160x90, lavapipe profile).
//!
//! The rasterised scene passes also replace the ray-cast ones on analytic scenes (`raster: 1`:
//! the primitives tessellated and drawn as meshes).
//!
//! What each test checks:
//! - `rasterised_scenes_match_the_ray_cast_ones`: for the epipolar variant and the brute
//!   force, camera depth agrees on 99.5% of the pixels both hit (within 2e-4) and the final
//!   image is at least 55 dB PSNR against the ray-cast frame (measured: every hit pixel, and
//!   69-75 dB)
//! - `the_rasterised_plan_draws_and_the_ray_cast_plan_does_not`: pass names of both plans
//! - `the_colonnade_from_its_gltf_export_renders_as_the_analytic_one`: the glTF scene (no
//!   primitives, drawn rasterised) against the shipped colonnade (ray-cast), epipolar and
//!   brute force: camera depth within 2e-4 on 99.5% of the pixels both hit, and the final
//!   image at least 40 dB PSNR
//! - `the_atrium_matches_its_brute_force`: epipolar high quality against brute force on the
//!   atrium's 85k triangles, at least 40 dB PSNR; the plan draws the meshes
//! - `the_cpu_reference_traces_a_mesh_scene_from_its_depth`: on the atrium (lavapipe
//!   profile), the brute force's inscattering at 84 pixels against the CPU f64 integral along
//!   the ray the read-back camera depth ends, with the read-back shadow map: within 1% plus
//!   the march's per-step visibility bound and a 16-bit rounding of the radiance

use epigraph_frame::metrics::compare;
use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::plan::Plan;
use epigraph_graph::ParamSet;
use epigraph_passes_scatter::reference::{
    inscatter, pixel_ray_at_depth, step_visibility_bound, ShadowMap,
};
use epigraph_resources::{Gpu, Readback};
use epigraph_scene::Scene;
use glam::DVec3;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        open_gpu(wgpu::Features::FLOAT32_FILTERABLE | wgpu::Features::FLOAT32_BLENDABLE)
            .unwrap_or_else(|e| panic!("GPU tests need an adapter: {e}"))
    })
}

fn frame(scene: &Scene, variant: &str, profile: &str) -> FrameDriver {
    frame_with(scene, variant, profile, ParamSet::default())
}

/// A driver for `scene` at 160x90 with `variant`, `profile` and `extra` overrides, after one
/// frame.
fn frame_with(scene: &Scene, variant: &str, profile: &str, extra: ParamSet) -> FrameDriver {
    let root = repo();
    let profile = ParamSet::profile(&root.join("graphs/profiles.ron"), profile).unwrap();
    let mut spec = FrameSpec::new(&root, Variant::by_name(variant).unwrap());
    spec.params = profile
        .with("screen.w", 160.0)
        .with("screen.h", 90.0)
        .merged(&extra);
    let mut driver = FrameDriver::new(gpu(), scene, &spec).unwrap_or_else(|e| panic!("{e}"));
    driver.run_frame().unwrap_or_else(|e| panic!("{e}"));
    driver
}

/// A shipped scene through the lavapipe profile, rasterised or ray-cast.
fn shipped_frame(scene: &str, variant: &str, raster: bool) -> FrameDriver {
    let scene = epigraph_scene::load(&repo().join("graphs/scenes").join(scene))
        .unwrap_or_else(|e| panic!("{e}"));
    let raster = ParamSet::default().with("raster", if raster { 1.0 } else { 0.0 });
    frame_with(&scene, variant, "lavapipe", raster)
}

/// Of the pixels both depths hit (< 1), the fraction within `tolerance`, and their count.
fn depth_agreement(a: &Readback, b: &Readback, tolerance: f32) -> (f64, usize) {
    let both: Vec<(f32, f32)> = a
        .data
        .iter()
        .zip(&b.data)
        .map(|(x, y)| (*x, *y))
        .filter(|(x, y)| *x < 1.0 && *y < 1.0)
        .collect();
    let close = both
        .iter()
        .filter(|(x, y)| (x - y).abs() <= tolerance)
        .count();
    (close as f64 / both.len().max(1) as f64, both.len())
}

fn pass_names(plan: &Plan) -> Vec<&str> {
    plan.passes.iter().map(|p| p.name.as_str()).collect()
}

/// The colonnade exported to glTF, with a scene file carrying its medium, shadow and ambient.
fn gltf_colonnade(dir: &Path) -> Scene {
    let source = repo().join("graphs/scenes/spot_colonnade.ron");
    let original = epigraph_scene::load(&source).unwrap();
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(
        dir.join("colonnade.gltf"),
        epigraph_scene::gltf_export::to_gltf(&original),
    )
    .unwrap();
    let text = std::fs::read_to_string(&source).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let from = lines
        .iter()
        .position(|l| l.starts_with("    medium:"))
        .unwrap();
    let to = lines
        .iter()
        .position(|l| l.starts_with("    ambient:"))
        .unwrap();
    let carried = lines[from..=to].join("\n");
    let scene = dir.join("colonnade.ron");
    std::fs::write(
        &scene,
        format!("(\n    gltf: (path: \"colonnade.gltf\", camera: 0, light: 0),\n{carried}\n)\n"),
    )
    .unwrap();
    epigraph_scene::load(&scene).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_colonnade_from_its_gltf_export_renders_as_the_analytic_one() {
    let dir = std::env::temp_dir().join(format!("epigraph-gltf-colonnade-{}", std::process::id()));
    let meshes = gltf_colonnade(&dir);
    assert!(meshes.primitives.is_empty() && !meshes.meshes.instances.is_empty());
    let analytic = epigraph_scene::load(&repo().join("graphs/scenes/spot_colonnade.ron")).unwrap();
    for variant in ["epipolar", "brute_force"] {
        let cast = frame(&analytic, variant, "lavapipe");
        let drawn = frame(&meshes, variant, "lavapipe");
        assert!(drawn
            .plan()
            .passes
            .iter()
            .any(|p| p.name == "camera_raster"));
        let (agree, hits) = depth_agreement(
            &drawn.read("camera_depth").unwrap(),
            &cast.read("camera_depth").unwrap(),
            2e-4,
        );
        let m = compare(&drawn.final_image().unwrap(), &cast.final_image().unwrap()).unwrap();
        println!(
            "glTF colonnade {variant}: depth within 2e-4 on {:.2}% of {} hit pixels, {:.2} dB",
            agree * 100.0,
            hits,
            m.psnr_db
        );
        assert!(hits > 1000, "{variant}");
        assert!(agree >= 0.995, "{variant}: {agree}");
        assert!(m.psnr_db >= 40.0, "{variant}: {:.2} dB", m.psnr_db);
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn the_atrium_matches_its_brute_force() {
    let atrium = epigraph_scene::load(&repo().join("graphs/scenes/atrium.ron")).unwrap();
    let epipolar = frame(&atrium, "epipolar", "high_quality");
    assert!(epipolar
        .plan()
        .passes
        .iter()
        .any(|p| p.name == "shadow_map_raster"));
    let brute = frame(&atrium, "brute_force", "high_quality");
    let m = compare(
        &epipolar.final_image().unwrap(),
        &brute.final_image().unwrap(),
    )
    .unwrap();
    println!(
        "atrium: epipolar high_quality against brute force {:.2} dB",
        m.psnr_db
    );
    assert!(m.psnr_db >= 40.0, "{:.2} dB", m.psnr_db);
}

#[test]
fn the_cpu_reference_traces_a_mesh_scene_from_its_depth() {
    let atrium = epigraph_scene::load(&repo().join("graphs/scenes/atrium.ron")).unwrap();
    let brute = frame(&atrium, "brute_force", "lavapipe");
    let shadow = brute.read("shadow_map").unwrap();
    let shadow = ShadowMap {
        size: shadow.width,
        depth: shadow.data,
    };
    let depth = brute.read("camera_depth").unwrap();
    let gpu = brute.inscatter().unwrap();
    let radiance = brute.radiance().unwrap();
    let mut scene = atrium.clone();
    scene.shadow_size = shadow.size;
    let rgb = |data: &[f32], i: usize| {
        DVec3::new(
            f64::from(data[i * 4]),
            f64::from(data[i * 4 + 1]),
            f64::from(data[i * 4 + 2]),
        )
    };
    let (mut checked, mut hits, mut worst) = (0, 0, 0.0f64);
    for y in (4..90).step_by(13) {
        for x in (5..160).step_by(13) {
            let i = (y * 160 + x) as usize;
            let ray = pixel_ray_at_depth(&scene, [x, y], [160, 90], f64::from(depth.data[i]));
            let cpu = inscatter(&scene, Some(&shadow), &ray, 1e-6);
            let bound = step_visibility_bound(&scene, &shadow, &ray);
            let g = rgb(&gpu.data, i);
            let allowed =
                cpu.abs() * 0.01 + bound + rgb(&radiance.data, i).abs() * 2f64.powi(-10) + 1e-7;
            let excess = ((g - cpu).abs() - allowed).max_element();
            assert!(
                excess <= 0.0,
                "[{x}, {y}]: GPU {g} against CPU {cpu} (allowed {allowed})"
            );
            if cpu.min_element() > 1e-4 {
                worst = worst.max(((g - cpu).abs() / cpu).max_element());
            }
            checked += 1;
            hits += usize::from(ray.hit);
        }
    }
    println!("atrium: {checked} pixels ({hits} on surfaces), worst relative {worst:.3e}");
    assert_eq!(checked, 84);
    assert!(hits > 40, "{hits} of the pixels hit a surface");
}

#[test]
fn rasterised_scenes_match_the_ray_cast_ones() {
    for scene in ["spot_colonnade.ron", "sun_occluders.ron"] {
        for variant in ["epipolar", "brute_force"] {
            let cast = shipped_frame(scene, variant, false);
            let drawn = shipped_frame(scene, variant, true);
            let (agree, hits) = depth_agreement(
                &drawn.read("camera_depth").unwrap(),
                &cast.read("camera_depth").unwrap(),
                2e-4,
            );
            assert!(hits > 1000, "{scene} {variant}: {hits} pixels hit");
            assert!(
                agree >= 0.995,
                "{scene} {variant}: depth agrees on {agree:.4} of {hits}"
            );
            let m = compare(&drawn.final_image().unwrap(), &cast.final_image().unwrap())
                .expect("same size");
            println!(
                "{scene} {variant}: depth within 2e-4 on {:.2}% of {hits} hit pixels, final image {:.2} dB",
                agree * 100.0,
                m.psnr_db
            );
            assert!(m.psnr_db >= 55.0, "{scene} {variant}: {:.2} dB", m.psnr_db);
        }
    }
}

#[test]
fn the_rasterised_plan_draws_and_the_ray_cast_plan_does_not() {
    let drawn = shipped_frame("spot_colonnade.ron", "epipolar", true);
    let names = pass_names(drawn.plan());
    assert!(names.contains(&"shadow_map_raster") && names.contains(&"camera_raster"));
    assert!(!names.contains(&"shadow_map") && !names.contains(&"camera"));
    let cast = shipped_frame("spot_colonnade.ron", "epipolar", false);
    let names = pass_names(cast.plan());
    assert!(names.contains(&"shadow_map") && names.contains(&"camera"));
    assert!(!names.iter().any(|n| n.ends_with("_raster")));
}
