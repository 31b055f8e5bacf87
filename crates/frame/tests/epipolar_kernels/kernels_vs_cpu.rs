//! End points, coordinates, refinement, marking and tree levels: kernel against CPU rule.

use crate::fixture::{Frame, Rng};
use crate::harness::{as_f32, as_u32, f32_texture, output_texture, u32_texture, Bind, Harness};
use epigraph_passes_scatter::epipolar::coordinates::epipolar_samples;
use epigraph_passes_scatter::epipolar::end_points::{all_slice_ends, light_on_screen, SliceEnds};
use epigraph_passes_scatter::epipolar::f16_bounds::pack_min_max;
use epigraph_passes_scatter::epipolar::min_max_tree::{build_levels, slice_tree, TreeLayout};
use epigraph_passes_scatter::epipolar::refine::{interpolation_sources, pack_source, RefineRule};
use epigraph_passes_scatter::epipolar::work_list::{dispatch_args, work_list};
use epigraph_passes_scatter::epipolar::{EpipolarConfig, INVALID_Z};
use glam::{Mat4, Vec4};
use wgpu::TextureFormat;

/// The sampling most kernels run at: 256 x 144, 64 slices of 128 samples.
const CONFIG: EpipolarConfig = EpipolarConfig::SMALL;

/// Short rows for the refine and mark kernels: 8 slices of 200 samples (not a multiple of
/// the step, so the last segment is short).
const ROWS: EpipolarConfig = EpipolarConfig {
    slices: 8,
    samples: 200,
    ..CONFIG
};

fn close(a: f32, b: f32, tol: f32) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1.0)
}

#[test]
fn slice_end_points_kernel_matches_cpu_for_every_light_position() {
    let h = Harness::new();
    let k = h.kernel("slice_end_points.wgsl");
    let bx = CONFIG.border().x;
    let behind = Mat4::from_diagonal(Vec4::new(1.0, 1.0, 1.0, -1.0));
    let near_w0 = Mat4::from_cols(Vec4::X, Vec4::Y, Vec4::Z, Vec4::new(0.0, 0.0, 0.0, 1e-9));
    let cases = [
        ("on screen", Mat4::IDENTITY, Vec4::new(0.3, -0.2, 0.5, 1.0)),
        (
            "on the border",
            Mat4::IDENTITY,
            Vec4::new(bx, 0.1, 0.5, 1.0),
        ),
        (
            "just inside",
            Mat4::IDENTITY,
            Vec4::new(bx - 1e-3, 0.1, 0.5, 1.0),
        ),
        (
            "just outside",
            Mat4::IDENTITY,
            Vec4::new(bx + 1e-3, 0.1, 0.5, 1.0),
        ),
        (
            "far off screen",
            Mat4::IDENTITY,
            Vec4::new(-50.0, 3.0, 0.5, 1.0),
        ),
        ("behind the camera", behind, Vec4::new(0.4, 0.3, 0.5, 1.0)),
        ("near w = 0", near_w0, Vec4::new(0.4, -2.0, 0.5, 1.0)),
    ];
    for (what, view_proj, light) in cases {
        let frame = Frame {
            camera_view_proj: view_proj,
            ..Frame::screen_space(CONFIG, light)
        };
        let mut binds = frame.uniforms(&k, &["epipolar", "camera", "light"]);
        binds.push((
            "slice_end_points",
            output_texture(TextureFormat::Rgba32Float, 64, 1),
        ));
        let out = k.run("slice_end_points_main", [1, 1, 1], &binds);
        let gpu = as_f32(&out["slice_end_points"]);
        let cpu = all_slice_ends(frame.light_ndc(), &CONFIG);
        let mut valid = 0;
        for (s, ends) in cpu.iter().enumerate() {
            let want = SliceEnds::texel(*ends);
            let got = &gpu[4 * s..4 * s + 4];
            valid += ends.is_some() as usize;
            for c in 0..4 {
                assert!(
                    close(got[c], want[c], 1e-5),
                    "{what}, slice {s}: {got:?} vs {want:?}"
                );
            }
        }
        assert!(valid > 0, "{what}: no valid slice to compare");
    }
}

#[test]
fn coordinates_kernel_matches_cpu_samples_and_depths() {
    let config = EpipolarConfig {
        width: 64,
        height: 36,
        slices: 32,
        samples: 64,
        ..CONFIG
    };
    let h = Harness::new();
    let k = h.kernel("coordinates.wgsl");
    let frame = Frame::screen_space(config, Vec4::new(0.2, 0.35, 0.5, 1.0));
    let ends = all_slice_ends(frame.light_ndc(), &config);
    let mut rng = Rng::new(7);
    let camera_z: Vec<f32> = (0..64 * 36).map(|_| 1.0 + 49.0 * rng.next()).collect();
    let end_texels: Vec<f32> = ends.iter().flat_map(|e| SliceEnds::texel(*e)).collect();
    let mut binds = frame.uniforms(&k, &["epipolar"]);
    binds.extend([
        (
            "slice_end_points",
            f32_texture(TextureFormat::Rgba32Float, 32, 1, &end_texels),
        ),
        (
            "camera_z",
            f32_texture(TextureFormat::R32Float, 64, 36, &camera_z),
        ),
        (
            "coordinates",
            output_texture(TextureFormat::Rg32Float, 64, 32),
        ),
        (
            "epipolar_z",
            output_texture(TextureFormat::R32Float, 64, 32),
        ),
    ]);
    let out = k.run("coordinates_main", [1, 32, 1], &binds);
    let coords = as_f32(&out["coordinates"]);
    let z = as_f32(&out["epipolar_z"]);
    let cpu = epipolar_samples(&ends, &camera_z, &config).unwrap();
    let mut invalid = 0;
    for i in 0..64 * 32 {
        invalid += (cpu.z[i] == INVALID_Z) as usize;
        assert_eq!(
            z[i] == INVALID_Z,
            cpu.z[i] == INVALID_Z,
            "validity of sample {i}"
        );
        assert!(
            close(z[i], cpu.z[i], 1e-5),
            "z of sample {i} at {}: {} vs {} (texels holding it: {:?})",
            cpu.coords[i],
            z[i],
            cpu.z[i],
            (0..camera_z.len())
                .filter(|&t| camera_z[t] == z[i])
                .map(|t| (t % 64, t / 64))
                .collect::<Vec<_>>()
        );
        assert!(
            close(coords[2 * i], cpu.coords[i].x, 1e-5),
            "x of sample {i}"
        );
        assert!(
            close(coords[2 * i + 1], cpu.coords[i].y, 1e-5),
            "y of sample {i}"
        );
    }
    assert!(
        invalid > 0 && invalid < 64 * 32,
        "{invalid} invalid samples"
    );
}

/// Depth rows with steps above and below the threshold and invalid tails.
fn random_depth_rows(rng: &mut Rng, slices: usize, samples: usize) -> Vec<f32> {
    let mut z = Vec::with_capacity(slices * samples);
    for s in 0..slices {
        let mut level = 10.0;
        let valid_until = if s % 3 == 0 {
            samples
        } else {
            (rng.next() * samples as f32) as usize
        };
        for i in 0..samples {
            if rng.next() < 0.04 {
                level += 4.0 * (rng.next() - 0.5) * 2.0;
            }
            let v = level + 0.1 * rng.next();
            z.push(if i < valid_until { v } else { INVALID_Z });
        }
    }
    z
}

/// Per slice: the epipole distance of sample 0 and the sample spacing, in pixels. Slices of
/// an on-screen light start at it (0.3 pixels); off screen 5 to 300 pixels away.
/// Fractional starts keep every segment clear of the density bound (a whole pixel count).
fn slice_spans(slices: u32, on_screen: bool) -> Vec<(f32, f32)> {
    (0..slices)
        .map(|s| {
            let start = if on_screen {
                0.3
            } else {
                [5.3, 27.3, 45.8, 90.3, 300.3][s as usize % 5]
            };
            (start, [1.0, 1.5][s as usize % 2])
        })
        .collect()
}

/// Sample coordinates along rays from the epipole (directions fanning over +-60 degrees,
/// so that x stays valid), as the refine kernel reads them.
fn slice_coordinates(
    config: &EpipolarConfig,
    epipole: glam::Vec2,
    spans: &[(f32, f32)],
) -> Vec<f32> {
    let ppn = config.pixels_per_ndc();
    let mut out = Vec::new();
    for (s, (start, step)) in spans.iter().enumerate() {
        let angle = -1.0 + 2.0 * s as f32 / spans.len() as f32;
        let dir = glam::Vec2::new(angle.cos(), angle.sin());
        for i in 0..config.samples {
            let p = epipole + dir * (start + i as f32 * step) / ppn;
            out.extend([p.x, p.y]);
        }
    }
    out
}

#[test]
fn refine_kernel_matches_cpu_sample_for_sample() {
    let (slices, samples) = (ROWS.slices, ROWS.samples);
    let h = Harness::new();
    let k = h.kernel_defined(
        "refine.wgsl",
        &[
            ("INSCATTER_CRITERION", 0.0),
            ("POINT_LIGHT", 0.0),
            ("OUTDOOR", 0.0),
        ],
    );
    let mut rng = Rng::new(11);
    let z = random_depth_rows(&mut rng, slices as usize, samples as usize);
    // Steps below, at and above the 64 threads of a workgroup (256: one segment, 7 words);
    // 16 and 3 share a workgroup among 4 and 8 segments, 20 among 2 (32 lanes each).
    let steps = [(16, 4), (3, 1), (20, 4), (128, 2), (256, 8)];
    let lights = [Vec4::new(0.1, 0.2, 0.5, 1.0), Vec4::new(3.0, 0.2, 0.5, 1.0)];
    for ((initial_step, epipole_density), light) in steps
        .into_iter()
        .flat_map(|s| lights.into_iter().map(move |l| (s, l)))
    {
        let config = EpipolarConfig {
            initial_step,
            epipole_density,
            ..ROWS
        };
        let frame = Frame::screen_space(config, light);
        let epipole = frame.light_ndc();
        let on_screen = light_on_screen(epipole, config.border());
        let spans = slice_spans(slices, on_screen);
        let coords = slice_coordinates(&config, epipole, &spans);
        let mut binds = frame.uniforms(&k, &["epipolar", "camera", "light"]);
        binds.extend([
            (
                "epipolar_z",
                f32_texture(TextureFormat::R32Float, samples, slices, &z),
            ),
            (
                "coordinates",
                f32_texture(TextureFormat::Rg32Float, samples, slices, &coords),
            ),
            (
                "interpolation_source",
                output_texture(TextureFormat::R32Uint, samples, slices),
            ),
        ]);
        let out = k.run("refine_main", [config.refine_groups(), slices, 1], &binds);
        let gpu = as_u32(&out["interpolation_source"]);
        let mut marched = 0;
        for s in 0..slices as usize {
            let rule = RefineRule::new(&config, on_screen, spans[s].0, spans[s].1);
            let row = &z[s * samples as usize..(s + 1) * samples as usize];
            for (i, (l, r)) in interpolation_sources(row, &rule).into_iter().enumerate() {
                let got = gpu[s * samples as usize + i];
                assert_eq!(
                    got,
                    pack_source(l, r),
                    "step {initial_step}, on screen {on_screen}, slice {s}, sample {i}: \
                     ({}, {}) vs ({l}, {r})",
                    got & 0xFFFF,
                    got >> 16
                );
                marched += (l == r) as usize;
            }
        }
        assert!(marched > 0, "no ray-marching sample");
    }
}

#[test]
fn mark_kernel_lists_the_cpu_work_list_and_its_dispatch() {
    let (config, slices, samples) = (ROWS, ROWS.slices, ROWS.samples);
    let h = Harness::new();
    let k = h.kernel("mark_ray_march.wgsl");
    let mut rng = Rng::new(5);
    let z = random_depth_rows(&mut rng, slices as usize, samples as usize);
    let rule = RefineRule::new(&config, false, 1.0e4, 1.0);
    let sources: Vec<u32> = z
        .chunks(samples as usize)
        .flat_map(|row| interpolation_sources(row, &rule))
        .map(|(l, r)| pack_source(l, r))
        .collect();
    let frame = Frame::screen_space(config, Vec4::new(3.0, 0.0, 0.5, 1.0));
    let mut binds = frame.uniforms(&k, &["epipolar"]);
    binds.extend([
        (
            "interpolation_source",
            u32_texture(samples, slices, &sources),
        ),
        (
            "epipolar_z",
            f32_texture(TextureFormat::R32Float, samples, slices, &z),
        ),
        (
            "march_args",
            Bind::Buffer(bytemuck::cast_slice(&[0u32, 1, 1, 0]).to_vec()),
        ),
        (
            "march_list",
            Bind::Buffer(vec![0; 4 * (slices * samples) as usize]),
        ),
        ("march_count", Bind::Buffer(vec![0; 4])),
    ]);
    let out = k.run(
        "mark_ray_march_main",
        [samples.div_ceil(64), slices, 1],
        &binds,
    );
    let args = as_u32(&out["march_args"]);
    let want = work_list(&sources, &z);
    assert_eq!(args, dispatch_args(want.len() as u32));
    assert_eq!(as_u32(&out["march_count"]), vec![want.len() as u32]);
    let mut list = as_u32(&out["march_list"])[..want.len()].to_vec();
    list.sort_unstable();
    assert_eq!(list, want);

    let clear = vec![
        ("march_args", Bind::Buffer(vec![0xAB; 16])),
        ("march_count", Bind::Buffer(vec![0xAB; 4])),
    ];
    let out = k.run("clear_march_args_main", [1, 1, 1], &clear);
    assert_eq!(as_u32(&out["march_args"]), vec![0, 1, 1, 0]);
    assert_eq!(as_u32(&out["march_count"]), vec![0]);
}

#[test]
fn min_max_levels_kernel_matches_cpu_levels() {
    let (resolution, max_step, slices) = (64u32, 16u32, 8u32);
    let layout = TreeLayout::new(resolution, max_step).unwrap();
    let h = Harness::new();
    let k = h.kernel("min_max_levels.wgsl");
    let mut rng = Rng::new(3);
    let mut level1 = vec![0u32; (resolution * slices) as usize];
    for s in 0..slices {
        for i in 0..resolution / 2 {
            let (a, b) = (rng.next(), rng.next());
            level1[(s * resolution + i) as usize] = pack_min_max(a.min(b), a.max(b));
        }
    }
    let frame = Frame {
        tree: [resolution, max_step],
        ..Frame::screen_space(CONFIG, Vec4::W)
    };
    let mut binds = frame.uniforms(&k, &["epipolar"]);
    binds.extend([
        ("min_max_tree_a", u32_texture(resolution, slices, &level1)),
        (
            "min_max_tree_b",
            output_texture(TextureFormat::R32Uint, resolution, slices),
        ),
    ]);
    let out = k.run("min_max_levels_main", [slices, 1, 1], &binds);
    let gpu = as_u32(&out["min_max_tree_b"]);
    for s in 0..slices as usize {
        let mut row = level1[s * resolution as usize..(s + 1) * resolution as usize].to_vec();
        build_levels(&mut row, &layout);
        // Texels 0..60 hold levels 1..=4 (level 1 copied from tree a; the last four are
        // unused).
        assert_eq!(gpu[s * 64..s * 64 + 60], row[..60], "slice {s}");
    }
}

#[test]
fn min_max_init_kernel_matches_cpu_first_level() {
    let (size, resolution, slices) = (64u32, 64u32, 6u32);
    let layout = TreeLayout::new(resolution, 16).unwrap();
    let h = Harness::new();
    let k = h.kernel("min_max_init.wgsl");
    let mut rng = Rng::new(9);
    // Occluder blocks over a far background, with a little noise everywhere.
    let shadow: Vec<f32> = (0..size * size)
        .map(|i| {
            let (x, y) = (i % size, i / size);
            let base = if (x / 8 + y / 8) % 3 == 0 { 0.35 } else { 0.9 };
            base + 0.05 * rng.next()
        })
        .collect();
    // Origins and one-texel steps in several directions; the last two leave the map.
    let texel = 1.0 / size as f32;
    let slice_uv: Vec<[f32; 4]> = vec![
        [3.37 * texel, 5.21 * texel, texel, 0.0],
        [60.63 * texel, 2.29 * texel, -texel, 0.43 * texel],
        [10.41 * texel, 61.17 * texel, 0.31 * texel, -texel],
        [1.13 * texel, 1.77 * texel, 0.71 * texel, texel],
        [40.27 * texel, 30.39 * texel, texel, 0.13 * texel],
        [-5.33 * texel, 20.61 * texel, texel, -0.27 * texel],
    ];
    let texels: Vec<f32> = slice_uv.iter().flatten().copied().collect();
    let frame = Frame {
        tree: [resolution, 16],
        ..Frame::screen_space(CONFIG, Vec4::W)
    };
    let mut binds = frame.uniforms(&k, &["epipolar"]);
    binds.extend([
        (
            "slice_uv",
            f32_texture(TextureFormat::Rgba32Float, slices, 1, &texels),
        ),
        (
            "shadow_map",
            Bind::Depth {
                size,
                depths: shadow.clone(),
            },
        ),
        ("point_clamp", Bind::PointClamp),
        (
            "min_max_tree_a",
            output_texture(TextureFormat::R32Uint, resolution, slices),
        ),
    ]);
    let out = k.run("min_max_init_main", [1, slices, 1], &binds);
    let gpu = as_u32(&out["min_max_tree_a"]);
    for (s, uv) in slice_uv.iter().enumerate() {
        let row = slice_tree(&shadow, size, *uv, &layout);
        let got = &gpu[s * 64..s * 64 + 32];
        assert_eq!(got, &row[..32], "slice {s}");
    }
}
