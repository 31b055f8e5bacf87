//! The scene passes, the GPU point-light table and the brute-force reference on a real adapter
//! (lavapipe without a GPU; no adapter fails loudly), checked against the CPU f64 reference.

use epigraph_frame::scene_inputs::{bind_scene, scene_params};
use epigraph_graph::{load_and_compile, ParamSet};
use epigraph_passes_scatter::reference::{
    inscatter, midpoint_march, pixel_ray, step_visibility_bound, surface_radiance, ShadowMap,
};
use epigraph_passes_scatter::table::PointLightTable;
use epigraph_resources::{Executor, Gpu, GpuRequest};
use epigraph_scene::Scene;
use glam::DVec3;
use std::path::PathBuf;
use std::sync::OnceLock;

const SCREEN: [u32; 2] = [64, 36];

fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
}

fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        let request = GpuRequest {
            features: wgpu::Features::FLOAT32_FILTERABLE | wgpu::Features::FLOAT32_BLENDABLE,
            ..Default::default()
        };
        Gpu::new(&request).unwrap_or_else(|e| {
            panic!("GPU tests need an adapter (install mesa-vulkan-drivers for lavapipe): {e}")
        })
    })
}

/// Everything one frame produced, read back.
struct Frame {
    scene: Scene,
    shadow: ShadowMap,
    radiance: Vec<f32>,
    depth: Vec<f32>,
    scattered: Vec<f32>,
    table: Vec<f32>,
}

fn render(scene_file: &str) -> Frame {
    let scene = epigraph_scene::load(&repo(&format!("graphs/scenes/{scene_file}")))
        .unwrap_or_else(|e| panic!("{e}"));
    let params = scene_params(&scene, SCREEN, ParamSet::default());
    let plan = load_and_compile(&repo("crates/frame/tests/graphs/reference.ron"), &params)
        .unwrap_or_else(|e| panic!("{e}"));
    let gpu = gpu();
    let mut ex = Executor::new(gpu, &plan, &repo("shaders")).unwrap_or_else(|e| panic!("{e}"));
    bind_scene(&mut ex, gpu, &scene, SCREEN).unwrap_or_else(|e| panic!("{e}"));
    ex.run_frame().unwrap_or_else(|e| panic!("{e}"));
    let read = |name: &str| ex.read_f32(name).unwrap_or_else(|e| panic!("{name}: {e}"));
    let shadow = read("shadow_map");
    Frame {
        shadow: ShadowMap {
            size: shadow.width,
            depth: shadow.data.clone(),
        },
        radiance: read("scene_radiance").data,
        depth: read("camera_depth").data,
        scattered: read("scattered").data,
        table: read("point_light_table").data,
        scene,
    }
}

fn rgb(data: &[f32], index: usize) -> DVec3 {
    DVec3::new(
        f64::from(data[index * 4]),
        f64::from(data[index * 4 + 1]),
        f64::from(data[index * 4 + 2]),
    )
}

/// Largest relative difference over the sampled pixels between the GPU's inscattering
/// (scattered minus attenuated surface radiance) and the CPU reference.
fn worst_inscatter_error(frame: &Frame, shadowed: bool) -> (f64, [u32; 2]) {
    let mut worst = (0.0, [0, 0]);
    for y in (2..SCREEN[1]).step_by(5) {
        for x in (3..SCREEN[0]).step_by(7) {
            let i = (y * SCREEN[0] + x) as usize;
            let ray = pixel_ray(&frame.scene, [x, y], SCREEN);
            let t = (-frame.scene.medium.extinction() * ray.length).exp();
            let gpu = rgb(&frame.scattered, i) - rgb(&frame.radiance, i) * t;
            let cpu = inscatter(&frame.scene, shadowed.then_some(&frame.shadow), &ray, 1e-7);
            let rel = ((gpu - cpu).abs() / cpu.abs().max(DVec3::splat(1e-12))).max_element();
            if rel > worst.0 {
                worst = (rel, [x, y]);
            }
        }
    }
    worst
}

#[test]
fn gpu_table_matches_the_cpu_table() {
    let frame = render("unshadowed_point.ron");
    let cpu = PointLightTable::build(&frame.scene.medium, frame.scene.table_range(), 512);
    let max = cpu
        .texels
        .iter()
        .map(|t| t.max_element())
        .fold(0.0, f64::max);
    // A look-up at |a| <= D interpolates texels with a + r up to about 16 D (the columns
    // next to theta = pi/2 are up to 8 times apart in a); beyond, f32 cannot hold the
    // exponent beta (a + r) the texel's value is counted from, and nothing reads them.
    let reach = 16.0 * cpu.range;
    let mut worst = (0.0, 0);
    for (k, texel) in cpu.texels.iter().enumerate() {
        if cpu.texel_a_plus_r(k / cpu.size, k % cpu.size) > reach {
            continue;
        }
        let g = rgb(&frame.table, k);
        for c in 0..3 {
            if texel[c] > 1e-6 * max {
                let rel = ((g[c] - texel[c]) / texel[c]).abs();
                if rel > worst.0 {
                    worst = (rel, k);
                }
            }
        }
    }
    println!(
        "GPU table vs CPU table: max relative error {:.3e} at texel {}",
        worst.0, worst.1
    );
    assert!(
        worst.0 < 1e-3,
        "GPU table relative error {:e} at texel {}",
        worst.0,
        worst.1
    );
}

/// Unshadowed scenes: the brute force against the quadrature within 1% at every sampled pixel.
fn unshadowed_within_one_percent(scene_file: &str) {
    let frame = render(scene_file);
    let (err, at) = worst_inscatter_error(&frame, false);
    println!("{scene_file}: max relative error {err:.3e} at {at:?}");
    assert!(
        err < 0.01,
        "{scene_file}: relative error {err:e} at pixel {at:?}"
    );
}

#[test]
fn unshadowed_point_light_within_one_percent() {
    unshadowed_within_one_percent("unshadowed_point.ron");
}

#[test]
fn unshadowed_spot_light_within_one_percent() {
    unshadowed_within_one_percent("unshadowed_spot.ron");
}

#[test]
fn unshadowed_directional_light_within_one_percent() {
    unshadowed_within_one_percent("unshadowed_directional.ron");
}

/// Shadowed scenes: the GPU march samples PCF visibility once per texel step, the reference
/// integrates the continuous PCF; they may differ by `step_visibility_bound` (visibility
/// spread within each step times the step's unshadowed integral), plus 1% and two f16
/// roundings (2^-11 each: radiance and composite) of what the inscattering is recovered from.
fn shadowed_within_pcf_bound(scene_file: &str) {
    let frame = render(scene_file);
    let mut worst_excess: (f64, [u32; 2]) = (f64::NEG_INFINITY, [0, 0]);
    let (mut worst_rel, mut worst_bound, mut worst_march) = (0.0f64, 0.0f64, 0.0f64);
    let mut lit = 0;
    for y in (2..SCREEN[1]).step_by(5) {
        for x in (3..SCREEN[0]).step_by(7) {
            let i = (y * SCREEN[0] + x) as usize;
            let ray = pixel_ray(&frame.scene, [x, y], SCREEN);
            let t = (-frame.scene.medium.extinction() * ray.length).exp();
            let surface = rgb(&frame.radiance, i) * t;
            let gpu = rgb(&frame.scattered, i) - surface;
            let cpu = inscatter(&frame.scene, Some(&frame.shadow), &ray, 1e-6);
            let bound = step_visibility_bound(&frame.scene, &frame.shadow, &ray);
            let allowed = cpu.abs() * 0.01
                + bound
                + (surface + cpu).abs() * 2f64.powi(-10)
                + DVec3::splat(1e-7);
            let excess = ((gpu - cpu).abs() - allowed).max_element();
            if excess > worst_excess.0 {
                worst_excess = (excess, [x, y]);
            }
            // The same algorithm in f64: what is left is the GPU's arithmetic (f32, table, 8-bit
            // filtering weights), held to 1%; 2% with stained glass, whose colour the GPU reads
            // bilinearly from an 8-bit texture while the f64 march takes each tile's exact colour.
            let march = midpoint_march(&frame.scene, &frame.shadow, &ray);
            let share = if frame.scene.glass.is_some() {
                0.02
            } else {
                0.01
            };
            let march_allowed =
                march.abs() * share + (surface + march).abs() * 2f64.powi(-10) + DVec3::splat(1e-7);
            assert!(
                ((gpu - march).abs() - march_allowed).max_element() <= 0.0,
                "{scene_file} [{x}, {y}]: GPU {gpu} vs the f64 midpoint march {march}"
            );
            if cpu.min_element() > 1e-4 {
                lit += 1;
                worst_march = worst_march.max(((gpu - march).abs() / march).max_element());
                worst_rel = worst_rel.max(((gpu - cpu).abs() / cpu).max_element());
                worst_bound = worst_bound.max((bound / cpu).max_element());
            }
        }
    }
    println!(
        "{scene_file}: max relative error {worst_rel:.3e}, max PCF step bound {worst_bound:.3e} (relative), GPU vs f64 march {worst_march:.3e}, over {lit} lit pixels; worst excess {:.3e} at {:?}",
        worst_excess.0, worst_excess.1
    );
    assert!(
        lit >= 10,
        "{scene_file}: only {lit} sampled pixels see light"
    );
    assert!(
        worst_excess.0 <= 0.0,
        "{scene_file}: error exceeds the bound by {:e} at pixel {:?}",
        worst_excess.0,
        worst_excess.1
    );
}

#[test]
fn spot_colonnade_within_the_pcf_bound() {
    shadowed_within_pcf_bound("spot_colonnade.ron");
}

#[test]
fn sun_through_occluders_within_the_pcf_bound() {
    shadowed_within_pcf_bound("sun_occluders.ron");
}

#[test]
fn point_light_room_within_the_pcf_bound() {
    shadowed_within_pcf_bound("point_room.ron");
}

#[test]
fn stained_glass_within_the_pcf_bound() {
    shadowed_within_pcf_bound("stained_glass.ron");
}

/// The WGSL ray caster and the Rust one agree: every pixel's camera depth, turned back into a
/// distance, against the CPU cast of the same pixel ray. Pixels whose centre ray grazes a
/// silhouette may flip between hit and miss in f32: at most 12 of 2304; the rest agree to 1e-3.
fn camera_depth_matches_the_cpu_cast(scene_file: &str) {
    let frame = render(scene_file);
    let vp = frame
        .scene
        .camera
        .view_projection(f64::from(SCREEN[0]) / f64::from(SCREEN[1]));
    let inverse = vp.inverse();
    let (mut flips, mut worst) = (0, 0.0f64);
    for y in 0..SCREEN[1] {
        for x in 0..SCREEN[0] {
            let d = f64::from(frame.depth[(y * SCREEN[0] + x) as usize]);
            let ray = pixel_ray(&frame.scene, [x, y], SCREEN);
            if (d < 1.0) != ray.hit {
                flips += 1;
                continue;
            }
            if ray.hit {
                let ndc_x = (f64::from(x) + 0.5) / f64::from(SCREEN[0]) * 2.0 - 1.0;
                let ndc_y = 1.0 - (f64::from(y) + 0.5) / f64::from(SCREEN[1]) * 2.0;
                let p = inverse.project_point3(DVec3::new(ndc_x, ndc_y, d));
                // Both trace at most the far-plane distance.
                let gpu = (p - ray.origin).length().min(frame.scene.camera.far);
                worst = worst.max((gpu - ray.length).abs() / ray.length);
            }
        }
    }
    println!("{scene_file}: camera depth vs CPU cast: {flips} hit/miss flips, max relative distance error {worst:.3e}");
    assert!(
        flips <= 12,
        "{scene_file}: {flips} of 2304 pixels flip between hit and miss"
    );
    assert!(worst < 1e-3, "{scene_file}: distance error {worst:e}");
}

#[test]
fn colonnade_camera_depth_matches_the_cpu_cast() {
    camera_depth_matches_the_cpu_cast("spot_colonnade.ron");
}

#[test]
fn room_camera_depth_matches_the_cpu_cast() {
    camera_depth_matches_the_cpu_cast("point_room.ron");
}

/// The slope bias `shaders/scene/shadow_map.wgsl` adds to a hit at `p` with normal `n` seen
/// through light NDC `ndc`: 2 x the larger depth change of its tangent plane over one texel.
fn slope_bias(
    light: &epigraph_scene::light::Light,
    ndc: [f64; 2],
    texel: f64,
    p: DVec3,
    n: DVec3,
    z: f64,
) -> f64 {
    let inverse = light.view_projection().inverse();
    let step = |dx: f64, dy: f64| {
        let a = inverse.project_point3(DVec3::new(ndc[0] + dx, ndc[1] + dy, 0.0));
        let b = inverse.project_point3(DVec3::new(ndc[0] + dx, ndc[1] + dy, 1.0));
        let d = (b - a).normalize();
        let denom = d.dot(n);
        if denom.abs() < 1e-6 {
            return 0.0;
        }
        let q = a + d * ((p - a).dot(n) / denom);
        light.shadow_coords(q).map_or(0.0, |c| (c.z - z).abs())
    };
    2.0 * step(texel, 0.0).max(step(0.0, texel))
}

/// Every 4th shadow-map texel's depth against the CPU cast of the light ray through its centre
/// plus the slope bias: at most 0.5% of texels (silhouettes, where f32 and f64 pick different
/// primitives) may disagree on what is hit; the rest agree to 1e-5 in depth.
#[test]
fn shadow_map_matches_the_cpu_light_rays() {
    for scene_file in ["spot_colonnade.ron", "sun_occluders.ron", "point_room.ron"] {
        let frame = render(scene_file);
        let light = &frame.scene.light;
        let inverse = light.view_projection().inverse();
        let n = frame.shadow.size;
        let (mut flips, mut worst, mut hits) = (0, 0.0f64, 0);
        for ty in (0..n).step_by(4) {
            for tx in (0..n).step_by(4) {
                let ndc_x = (f64::from(tx) + 0.5) / f64::from(n) * 2.0 - 1.0;
                let ndc_y = 1.0 - (f64::from(ty) + 0.5) / f64::from(n) * 2.0;
                let a = inverse.project_point3(DVec3::new(ndc_x, ndc_y, 0.0));
                let b = inverse.project_point3(DVec3::new(ndc_x, ndc_y, 1.0));
                let dir = (b - a).normalize();
                let texel = 2.0 / f64::from(n);
                let cpu = epigraph_scene::primitive::cast(&frame.scene.primitives, a, dir, 0.0)
                    .and_then(|(_, h)| {
                        let p = a + dir * h.t;
                        let z = light.shadow_coords(p)?.z;
                        Some((z, slope_bias(light, [ndc_x, ndc_y], texel, p, h.normal, z)))
                    })
                    .filter(|&(z, _)| z <= 1.0)
                    .map(|(z, bias)| (z + bias).min(1.0));
                let gpu = f64::from(frame.shadow.depth[(ty * n + tx) as usize]);
                match cpu {
                    // Beyond 1e-5 the two casters hit different primitives at a silhouette.
                    Some(z) if (gpu - z).abs() <= 1e-5 => {
                        hits += 1;
                        worst = worst.max((gpu - z).abs());
                    }
                    None if gpu >= 1.0 => {}
                    _ => flips += 1,
                }
            }
        }
        let texels = (n / 4) * (n / 4);
        println!("{scene_file}: shadow map vs CPU: {hits} hits, {flips} flips of {texels}, max depth error {worst:.3e}");
        assert!(
            hits > texels as usize / 10,
            "{scene_file}: only {hits} texels see geometry"
        );
        assert!(
            flips * 200 <= texels as usize,
            "{scene_file}: {flips} of {texels} texels flip"
        );
    }
}

/// The camera pass's shading against the CPU's, on every surface pixel whose PCF is saturated
/// (fully lit or fully shadowed: 8-bit filtering weights cannot matter there), within 0.2%:
/// the f16 rounding of the output (2^-11) and f32 hit points and normals, which at grazing
/// angles move the cosine by about 1e-3.
#[test]
fn camera_pass_shading_matches_the_cpu() {
    for scene_file in [
        "spot_colonnade.ron",
        "sun_occluders.ron",
        "point_room.ron",
        "stained_glass.ron",
    ] {
        let frame = render(scene_file);
        let (mut checked, mut surfaces, mut worst) = (0, 0, 0.0f64);
        for y in 0..SCREEN[1] {
            for x in 0..SCREEN[0] {
                let ray = pixel_ray(&frame.scene, [x, y], SCREEN);
                let Some((cpu, v)) = surface_radiance(&frame.scene, &frame.shadow, &ray) else {
                    continue;
                };
                surfaces += 1;
                if v != 0.0 && v != 1.0 {
                    continue;
                }
                checked += 1;
                let gpu = rgb(&frame.radiance, (y * SCREEN[0] + x) as usize);
                let rel = ((gpu - cpu).abs() / cpu.abs().max(DVec3::splat(1e-6))).max_element();
                assert!(
                    rel < 2e-3,
                    "{scene_file} [{x}, {y}]: GPU {gpu} vs CPU {cpu}"
                );
                worst = worst.max(rel);
            }
        }
        println!("{scene_file}: camera pass vs CPU shading on {checked} of {surfaces} surface pixels: max relative error {worst:.3e}");
        assert!(
            checked * 2 >= surfaces,
            "{scene_file}: only {checked} of {surfaces} pixels saturated"
        );
    }
}
