//! Whole epipolar frames through the executor against integrals computed here. A directional
//! light whose shadow map is empty lights every ray fully, so the inscattering of a pixel
//! whose view ray has length S is E P_sigma(cos) / beta (1 - exp(-beta S)) exactly; with the
//! left half of the map an occluder at depth 0, a ray is lit where its shadow-map u is past
//! the middle (PCF ramps over one texel), integrated numerically per pixel.

use super::harness::Harness;
use crate::epipolar::min_max_tree::{pcf, pcf_footprint};
use crate::epipolar::uniforms::{EpipolarParams, MarchParams};
use crate::epipolar::EpipolarConfig;
use crate::phase::p_sigma;
use crate::point::{inscatter_quadrature, inscatter_segments, RayGeometry};
use crate::table::PointLightTable;
use epigraph_graph::{load_and_compile, ParamSet};
use epigraph_resources::{Executor, Gpu, GpuRequest};
use epigraph_scene::medium::{Medium, Phase};
use epigraph_scene::uniforms::{CameraUniform, LightUniform, MediumUniform};
use glam::{DVec3, Mat4, UVec4, Vec3, Vec4};
use std::path::Path;

const W: u32 = 64;
const H: u32 = 36;
const SHADOW: u32 = 64;
const NEAR: f32 = 0.1;
const FAR: f32 = 100.0;
/// Camera z of every pixel.
const SURFACE_Z: f32 = 20.0;

fn medium() -> Medium {
    Medium {
        rayleigh: DVec3::new(0.01, 0.02, 0.04),
        mie: 0.01,
        mie_absorption: 0.0,
        mie_phase: Phase::CornetteShanks(0.5),
    }
}

fn uniforms(direction: Vec3) -> (CameraUniform, LightUniform, MediumUniform) {
    let view = Mat4::look_to_rh(Vec3::ZERO, Vec3::NEG_Z, Vec3::Y);
    let proj = Mat4::perspective_rh(1.0, W as f32 / H as f32, NEAR, FAR);
    let view_proj = proj * view;
    let camera = CameraUniform {
        view,
        proj,
        view_proj,
        inv_view_proj: view_proj.inverse(),
        position: Vec4::new(0.0, 0.0, 0.0, 1.0),
        forward: Vec4::new(0.0, 0.0, -1.0, 0.0),
        clip: Vec4::new(NEAR, FAR, 0.5f32.tan(), W as f32 / H as f32),
        screen: Vec4::new(W as f32, H as f32, 1.0 / W as f32, 1.0 / H as f32),
    };
    let light_view = Mat4::look_to_rh(-direction * 50.0, direction, Vec3::Z);
    let light_proj = Mat4::orthographic_rh(-60.0, 60.0, -60.0, 60.0, 0.0, 100.0);
    let light = LightUniform {
        view_proj: light_proj * light_view,
        view: light_view,
        inv_view_proj: (light_proj * light_view).inverse(),
        position: (-direction * 50.0).extend(0.0),
        direction: direction.extend(-1.0),
        radiance: Vec4::new(1.0, 1.0, 1.0, SHADOW as f32),
        params: Vec4::new(0.0, 100.0, 1.0 / SHADOW as f32, FAR),
        kind: UVec4::new(2, 0, 0, 0),
        frustum: Vec4::new(60.0, 0.0, 0.0, 0.0),
    };
    let m = medium();
    let medium = MediumUniform {
        rayleigh: m.rayleigh.as_vec3().extend(0.0),
        mie: Vec4::new(m.mie as f32, 0.0, 0.5, 0.0),
        extinction: m.extinction().as_vec3().extend(0.0),
        phase: UVec4::new(2, 0, 0, 0),
    };
    (camera, light, medium)
}

fn texture(gpu: &Gpu, format: wgpu::TextureFormat, width: u32, height: u32) -> wgpu::Texture {
    gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("import"),
        size: wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    })
}

const DIRECTION: Vec3 = Vec3::new(0.3, -0.4, -0.8);

/// Writes a whole texture from tightly packed rows.
fn fill(gpu: &Gpu, texture: &wgpu::Texture, bytes: &[u8], texel_bytes: u32) {
    gpu.queue.write_texture(
        texture.as_image_copy(),
        bytes,
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(texture.width() * texel_bytes),
            rows_per_image: None,
        },
        texture.size(),
    );
}

/// What differs between the frames of these tests.
struct Setup {
    use_trees: bool,
    /// Samples between initial ray-marching samples.
    initial_step: u32,
    light: LightUniform,
    shadow_depths: Vec<f32>,
    /// The point-light table (RGBA per texel, TABLE x TABLE) for point and spot lights.
    table: Option<Vec<f32>>,
    /// A uniform stained-glass colour (RGBA8) for the coloured variants.
    glass: Option<[u8; 4]>,
    /// A pixel column nearer than the rest (at camera z = THIN_Z): thinner than the
    /// sampling, so unwarp finds no neighbour of its depth and the fix-up pass takes it.
    thin_column: Option<u32>,
}

/// Camera z of the thin column.
const THIN_Z: f32 = 5.0;

/// Camera z of pixel (x, y) in a frame.
fn surface_z(x: u32, thin_column: Option<u32>) -> f32 {
    if thin_column == Some(x) {
        THIN_Z
    } else {
        SURFACE_Z
    }
}

/// Table texels per side for the spot-light frame.
const TABLE: u32 = 256;

/// Renders one frame and returns `scattered` (RGBA per pixel).
fn render_with(setup: &Setup) -> Vec<f32> {
    let point = setup.table.is_some();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let params = ParamSet::default()
        .with("screen.w", W as f64)
        .with("screen.h", H as f64)
        .with("slices", 64.0)
        .with("samples", 64.0)
        .with("shadow.size", SHADOW as f64)
        .with("max_step", 8.0)
        .with("point_light", point as u32 as f64)
        .with("spot_light", point as u32 as f64)
        .with("table.size", TABLE as f64)
        .with("use_trees", setup.use_trees as u32 as f64)
        .with("initial_step", setup.initial_step as f64)
        .with("colored_shafts", setup.glass.is_some() as u32 as f64);
    let plan = load_and_compile(&root.join("graphs/epipolar.ron"), &params)
        .unwrap_or_else(|e| panic!("{e}"));
    let gpu = Gpu::new(&GpuRequest {
        features: plan.features,
        no_timestamps: true,
        ..Default::default()
    })
    .unwrap_or_else(|e| panic!("this GPU test needs a wgpu adapter: {e}"));
    let mut exec =
        Executor::new(&gpu, &plan, &root.join("shaders")).unwrap_or_else(|e| panic!("{e}"));
    let harness = Harness::with_gpu(gpu.clone());
    // Depth of camera z under the [0, 1] perspective: d = (far - near far / z) / (far - near).
    let depths: Vec<f32> = (0..W * H)
        .map(|i| (FAR - NEAR * FAR / surface_z(i % W, setup.thin_column)) / (FAR - NEAR))
        .collect();
    let depth = harness.depth_texture(W, H, &depths);
    let shadow = harness.depth_texture(SHADOW, SHADOW, &setup.shadow_depths);
    exec.import_texture("camera_depth", depth).unwrap();
    exec.import_texture("shadow_map", shadow).unwrap();
    let radiance = texture(&gpu, wgpu::TextureFormat::Rgba16Float, W, H);
    exec.import_texture("scene_radiance", radiance).unwrap();
    let glass = texture(&gpu, wgpu::TextureFormat::Rgba8Unorm, SHADOW, SHADOW);
    if let Some(color) = setup.glass {
        let texels: Vec<u8> = (0..SHADOW * SHADOW).flat_map(|_| color).collect();
        fill(&gpu, &glass, &texels, 4);
    }
    exec.import_texture("light_color", glass).unwrap();
    if let Some(table) = &setup.table {
        let texture = texture(&gpu, wgpu::TextureFormat::Rgba32Float, TABLE, TABLE);
        fill(&gpu, &texture, bytemuck::cast_slice(table), 16);
        exec.import_texture("point_light_table", texture).unwrap();
    }
    let (camera, _, medium_block) = uniforms(DIRECTION.normalize());
    let light = setup.light;
    let config = EpipolarConfig {
        width: W,
        height: H,
        slices: 64,
        samples: 64,
        initial_step: setup.initial_step,
        epipole_density: 4,
        refine_threshold: 0.5,
    };
    let march = MarchParams {
        min_max_resolution: SHADOW,
        max_step: 8,
        fixup_steps: 16,
        bilateral_threshold: 0.5,
        fixup_min_weight: 1e-3,
        max_distance: FAR,
    };
    exec.set_uniform("camera", &camera).unwrap();
    exec.set_uniform("light", &light).unwrap();
    exec.set_uniform("medium", &medium_block).unwrap();
    exec.set_uniform("epipolar", &EpipolarParams::new(&config, &march))
        .unwrap();
    exec.run_frame().unwrap_or_else(|e| panic!("{e}"));
    let out = exec.read_f32("scattered").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(out.channels, 4);
    out.data
}

/// A directional-light frame.
fn render(use_trees: bool, shadow_depths: &[f32]) -> Vec<f32> {
    render_with(&Setup {
        use_trees,
        initial_step: 16,
        light: uniforms(DIRECTION.normalize()).1,
        shadow_depths: shadow_depths.to_vec(),
        table: None,
        glass: None,
        thin_column: None,
    })
}

/// The view direction of pixel (x, y) and the length of its ray to the z = 20 plane.
fn pixel_ray(x: u32, y: u32) -> (DVec3, f64) {
    pixel_ray_to(x, y, SURFACE_Z)
}

/// The same to a surface at camera z `z`.
fn pixel_ray_to(x: u32, y: u32, z: f32) -> (DVec3, f64) {
    let (camera, _, _) = uniforms(DIRECTION.normalize());
    let ndc = glam::DVec2::new(
        (x as f64 + 0.5) / W as f64 * 2.0 - 1.0,
        1.0 - (y as f64 + 0.5) / H as f64 * 2.0,
    );
    let p = camera.inv_view_proj.as_dmat4() * glam::DVec4::new(ndc.x, ndc.y, 0.5, 1.0);
    let v = (p.truncate() / p.w).normalize();
    (v, z as f64 / -v.z)
}

/// Largest error of a frame against `want`, relative to the largest wanted value.
fn frame_error(frame: &[f32], want: impl Fn(u32, u32) -> DVec3) -> f64 {
    let (mut worst, mut peak) = (0.0f64, 0.0f64);
    for y in 0..H {
        for x in 0..W {
            let w = want(x, y);
            let got = &frame[((y * W + x) * 4) as usize..];
            for c in 0..3 {
                worst = worst.max((got[c] as f64 - w[c]).abs());
                peak = peak.max(w[c]);
            }
        }
    }
    worst / peak
}

#[test]
fn fully_lit_directional_frame_matches_the_closed_form() {
    let m = medium();
    let beta = m.extinction();
    let lit = vec![1.0; (SHADOW * SHADOW) as usize];
    // The sun behind the camera (the epipole is where the shafts converge, on screen) and
    // in front of it, on screen (the epipole is the sun itself, with its glow).
    let behind = DIRECTION.normalize();
    let in_front = Vec3::new(-0.2, 0.1, 1.0).normalize();
    // Beside: the direction to the sun has no view-z component, clip w = 0, and the
    // epipole is clamped 100 NDC units out along its direction.
    let beside = Vec3::new(1.0, -0.3, 0.0).normalize();
    // Beside, the slices are nearly parallel lines across the whole screen and the phase
    // function bends along them between initial samples 16 pixels apart: the linear
    // interpolation along slices costs 4.8e-2 there.
    let cases = [
        ("behind", behind, 1e-2),
        ("in front", in_front, 1e-2),
        ("beside", beside, 6e-2),
    ];
    for (what, direction, bound) in cases {
        let closed_form = |x, y| {
            let (v, length) = pixel_ray(x, y);
            let cos = v.dot(-direction.as_dvec3());
            p_sigma(&m, cos) * (DVec3::ONE - (-beta * length).exp()) / beta
        };
        for use_trees in [false, true] {
            let frame = render_with(&Setup {
                use_trees,
                initial_step: 16,
                light: uniforms(direction).1,
                shadow_depths: lit.clone(),
                table: None,
                glass: None,
                thin_column: None,
            });
            let err = frame_error(&frame, closed_form);
            println!(
                "fully lit, sun {what}, trees {use_trees}: largest error {err:.2e} of the peak"
            );
            assert!(err < bound, "sun {what}, trees {use_trees}: error {err}");
        }
    }
}

#[test]
fn stained_glass_tints_the_lit_frame_channel_by_channel() {
    let m = medium();
    let beta = m.extinction();
    // RGBA8 (255, 128, 64): the glass passes 1, 128/255 and 64/255 of the light.
    let tint = DVec3::new(1.0, 128.0 / 255.0, 64.0 / 255.0);
    let tinted = |x, y| {
        let (v, length) = pixel_ray(x, y);
        let cos = v.dot(-DIRECTION.normalize().as_dvec3());
        p_sigma(&m, cos) * (DVec3::ONE - (-beta * length).exp()) / beta * tint
    };
    for use_trees in [false, true] {
        let frame = render_with(&Setup {
            use_trees,
            initial_step: 16,
            light: uniforms(DIRECTION.normalize()).1,
            shadow_depths: vec![1.0; (SHADOW * SHADOW) as usize],
            table: None,
            glass: Some([255, 128, 64, 255]),
            thin_column: None,
        });
        let err = frame_error(&frame, tinted);
        println!("stained glass, trees {use_trees}: largest error {err:.2e} of the peak");
        assert!(err < 1.5e-2, "trees {use_trees}: error {err}");
    }
}

#[test]
fn half_shadowed_directional_frame_matches_the_lit_integral() {
    let m = medium();
    let beta = m.extinction();
    let (_, light, _) = uniforms(DIRECTION.normalize());
    let light_vp = light.view_proj.as_dmat4();
    // PCF visibility at u of the map whose texels x < 29 hold depth 0 (the camera, at u = 0.5,
    // is lit).
    let visibility = |u: f64| (u * SHADOW as f64 - 28.5).clamp(0.0, 1.0);
    let integral = |x, y| {
        let (v, length) = pixel_ray(x, y);
        let cos = v.dot(-DIRECTION.normalize().as_dvec3());
        let steps = 4000;
        let ds = length / steps as f64;
        let mut sum = DVec3::ZERO;
        for i in 0..steps {
            let s = (i as f64 + 0.5) * ds;
            let clip = light_vp * (v * s).extend(1.0);
            let u = clip.x / clip.w * 0.5 + 0.5;
            sum += (-beta * s).exp() * visibility(u) * ds;
        }
        p_sigma(&m, cos) * sum
    };
    let half: Vec<f32> = (0..SHADOW * SHADOW)
        .map(|i| if i % SHADOW < 29 { 0.0 } else { 1.0 })
        .collect();
    let plain = render(false, &half);
    let trees = render(true, &half);
    let (e_plain, e_trees) = (frame_error(&plain, integral), frame_error(&trees, integral));
    let lit = |x: u32, y: u32| {
        let i = ((y * W + x) * 4) as usize;
        DVec3::new(plain[i] as f64, plain[i + 1] as f64, plain[i + 2] as f64)
    };
    let e_between = frame_error(&trees, lit);
    println!(
        "half shadowed: plain {e_plain:.2e}, trees {e_trees:.2e} of the peak; \
         trees vs plain {e_between:.2e}"
    );
    assert!(e_plain < 5e-2 && e_trees < 5e-2, "{e_plain} {e_trees}");
    assert!(e_between < 5e-2, "{e_between}");
}

/// A spot light above the view (apex (0, 9, -12), off screen, pointing down, 30 degree
/// half-angle): the epipole is off screen, so no pixel sits at the apex's singular glow.
fn spot_light() -> LightUniform {
    let position = Vec3::new(0.0, 9.0, -12.0);
    let axis = Vec3::NEG_Y;
    let half = std::f32::consts::FRAC_PI_6;
    let view = Mat4::look_to_rh(position, axis, Vec3::Z);
    let proj = Mat4::perspective_rh(2.0 * half, 1.0, 0.5, 50.0);
    LightUniform {
        view_proj: proj * view,
        view,
        inv_view_proj: (proj * view).inverse(),
        position: position.extend(1.0),
        direction: axis.extend(half.cos()),
        radiance: Vec4::new(40.0, 40.0, 40.0, SHADOW as f32),
        params: Vec4::new(0.5, 50.0, 1.0 / SHADOW as f32, 60.0),
        kind: UVec4::new(1, 0, 0, 0),
        frustum: Vec4::new(half.tan(), 0.0, 0.0, 0.0),
    }
}

/// Apex, axis and cosine of the half-angle of a spot light block, in f64.
fn spot_cone(light: &LightUniform) -> (DVec3, DVec3, f64) {
    (
        light.position.truncate().as_dvec3(),
        light.direction.truncate().as_dvec3(),
        light.direction.w as f64,
    )
}

/// The CPU point-light table over the light's range and its RGBA texels.
fn spot_table(m: &Medium, light: &LightUniform) -> (PointLightTable, Vec<f32>) {
    let table = PointLightTable::build(m, light.params.w as f64, TABLE as usize);
    let texels = table
        .texels
        .iter()
        .flat_map(|g| [g.x as f32, g.y as f32, g.z as f32, 1.0])
        .collect();
    (table, texels)
}

#[test]
fn unshadowed_spot_frame_matches_quadrature_inside_the_cone() {
    let m = medium();
    let light = spot_light();
    let (apex, axis, cos_half) = spot_cone(&light);
    let (table, texels) = spot_table(&m, &light);
    let inside = |p: DVec3| {
        let w = p - apex;
        w.dot(axis) >= w.length() * cos_half
    };
    let reference = |x, y| {
        let (v, length) = pixel_ray(x, y);
        // Where the ray crosses the cone, found by scanning and bisection.
        let steps = 2000;
        let mut breaks = Vec::new();
        for i in 0..steps {
            let (mut a, mut b) = (
                length * i as f64 / steps as f64,
                length * (i + 1) as f64 / steps as f64,
            );
            if inside(v * a) != inside(v * b) {
                for _ in 0..50 {
                    let mid = 0.5 * (a + b);
                    if inside(v * mid) == inside(v * a) {
                        a = mid;
                    } else {
                        b = mid;
                    }
                }
                breaks.push(0.5 * (a + b));
            }
        }
        let intensity = light.radiance.truncate().as_dvec3();
        let exact = {
            let lit = |p: DVec3| if inside(p) { DVec3::ONE } else { DVec3::ZERO };
            inscatter_quadrature(
                &m,
                intensity,
                apex,
                DVec3::ZERO,
                v,
                length,
                lit,
                &breaks,
                1e-7,
            )
        };
        // The same lit interval through the table as the kernels sample it.
        let mut ends = vec![0.0];
        ends.extend(&breaks);
        ends.push(length);
        let segments: Vec<(f64, f64)> = ends
            .windows(2)
            .filter(|w| inside(v * (0.5 * (w[0] + w[1]))))
            .map(|w| (w[0], w[1]))
            .collect();
        let geometry = RayGeometry::new(DVec3::ZERO, v, apex);
        let tabled = inscatter_segments(&m, intensity, geometry, &segments, |h, a| {
            table.sample(h, a)
        });
        (exact, tabled)
    };
    let (mut table_err, mut exact_err) = (Vec::new(), Vec::new());
    for use_trees in [false, true] {
        // The default 16-sample step: near the light the inscattering is interpolated as
        // r times its value (1 / r fall-off), which took this frame from 27% to 5%.
        let frame = render_with(&Setup {
            use_trees,
            initial_step: 16,
            light,
            shadow_depths: vec![1.0; (SHADOW * SHADOW) as usize],
            table: Some(texels.clone()),
            glass: None,
            thin_column: None,
        });
        table_err.push(frame_error(&frame, |x, y| reference(x, y).1));
        exact_err.push(frame_error(&frame, |x, y| reference(x, y).0));
    }
    println!("spot (plain, trees): against the same table {table_err:.2?}, against quadrature {exact_err:.2?}");
    assert!(table_err.iter().all(|e| *e < 6e-2), "{table_err:?}");
    assert!(exact_err.iter().all(|e| *e < 8e-2), "{exact_err:?}");
}

#[test]
fn shadowed_spot_frame_matches_quadrature_with_and_without_trees() {
    let m = medium();
    let light = spot_light();
    let (apex, axis, cos_half) = spot_cone(&light);
    let light_vp = light.view_proj.as_dmat4();
    let (_, texels) = spot_table(&m, &light);
    // An occluder across the middle of the map, 3 units below the apex: a dark column.
    let occluder_depth = {
        let c = light_vp * (apex + axis * 3.0).extend(1.0);
        (c.z / c.w) as f32
    };
    let shadow: Vec<f32> = (0..SHADOW * SHADOW)
        .map(|i| {
            let x = i % SHADOW;
            if (26..38).contains(&x) {
                occluder_depth
            } else {
                1.0
            }
        })
        .collect();
    let visibility = |p: DVec3| {
        let w = p - apex;
        if w.dot(axis) < w.length() * cos_half {
            return DVec3::ZERO;
        }
        let c = light_vp * p.extend(1.0);
        let uv = glam::Vec2::new(
            (c.x / c.w * 0.5 + 0.5) as f32,
            (0.5 - c.y / c.w * 0.5) as f32,
        );
        let (d, wts) = pcf_footprint(&shadow, SHADOW, uv);
        DVec3::splat(pcf(&d, &wts, (c.z / c.w) as f32) as f64)
    };
    let reference = |x, y| {
        let (v, length) = pixel_ray(x, y);
        let intensity = light.radiance.truncate().as_dvec3();
        inscatter_quadrature(
            &m,
            intensity,
            apex,
            DVec3::ZERO,
            v,
            length,
            visibility,
            &[],
            1e-6,
        )
    };
    let mut frames = Vec::new();
    for use_trees in [false, true] {
        frames.push(render_with(&Setup {
            use_trees,
            initial_step: 16,
            light,
            shadow_depths: shadow.clone(),
            table: Some(texels.clone()),
            glass: None,
            thin_column: None,
        }));
    }
    let plain = frame_error(&frames[0], reference);
    let trees = frame_error(&frames[1], reference);
    let between = frame_error(&frames[1], |x, y| {
        let i = ((y * W + x) * 4) as usize;
        DVec3::new(
            frames[0][i] as f64,
            frames[0][i + 1] as f64,
            frames[0][i + 2] as f64,
        )
    });
    println!(
        "shadowed spot: plain {plain:.2e}, trees {trees:.2e} of the peak; between {between:.2e}"
    );
    // At the default 16-sample step, with the apex just above the screen: 1.8e-1, from the
    // cone's edges, where 64 slices round a 64 x 36 screen blend lit and unlit neighbours
    // (1.1e-1 with every other sample marched). Without denser initial samples near the
    // off-screen epipole the first segments below the top border were 3.9e-1 off. Both
    // marches step the same slice texels: identical.
    assert!(plain < 2e-1 && trees < 2e-1, "{plain} {trees}");
    assert!(between < 1e-6, "{between}");
}

#[test]
fn a_column_thinner_than_the_sampling_is_fixed_up() {
    let m = medium();
    let beta = m.extinction();
    let column = 41;
    let closed_form = |x, y| {
        let (v, length) = pixel_ray_to(x, y, surface_z(x, Some(column)));
        let cos = v.dot(-DIRECTION.normalize().as_dvec3());
        p_sigma(&m, cos) * (DVec3::ONE - (-beta * length).exp()) / beta
    };
    let frame = render_with(&Setup {
        use_trees: true,
        initial_step: 16,
        light: uniforms(DIRECTION.normalize()).1,
        shadow_depths: vec![1.0; (SHADOW * SHADOW) as usize],
        table: None,
        glass: None,
        thin_column: Some(column),
    });
    // Only the column: its rays are a quarter as long, so it is far darker than its
    // neighbours; interpolated from them it would be several times too bright.
    let (mut worst, mut ratio) = (0.0f64, 0.0f64);
    for y in 0..H {
        let want = closed_form(column, y);
        let got = &frame[((y * W + column) * 4) as usize..];
        let beside = closed_form(column + 1, y);
        ratio = ratio.max(beside.y / want.y);
        for c in 0..3 {
            worst = worst.max((got[c] as f64 - want[c]).abs() / want[c]);
        }
    }
    println!(
        "thin column: largest relative error {worst:.2e}, neighbours up to {ratio:.1}x brighter"
    );
    assert!(ratio > 2.0, "{ratio}");
    assert!(worst < 2e-2, "{worst}");
    assert!(frame_error(&frame, closed_form) < 2e-2);
}
