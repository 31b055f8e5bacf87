//! `epigraph render` on lavapipe at 128x72: exit codes, the PNG's size, light shafts in the
//! inscattering EXR against the scene's unshadowed inscattering, positioned errors.
//!
//! What each test checks:
//! - `render_writes_png_and_exrs_with_light_shafts`: exit 0, a 128x72 PNG, and the inscattering
//!   EXR's luminance over 144 grid pixels between 0.2 and 1.02 of the unshadowed CPU quadrature of
//!   the same pixels (13.06 against 19.54: the columns' shadows)
//! - `brute_force_variant_renders_and_names_itself`: 64x36 PNG whose brightest green is above 100
//!   of 255
//! - `no_arguments_render_the_default_scene_to_out_render_png`: no arguments: `out/render.png` at
//!   640x360, variant epipolar
//! - `no_matching_adapter_is_an_error_that_lists_the_adapters`: `EPIGRAPH_ADAPTER=no-such-adapter`:
//!   exit 1, the adapters listed
//! - `bad_scene_is_reported_at_its_position`, `bad_graph_variant_and_size_are_reported`: exit 1
//!   with `bad.ron:LINE:` of a negative Mie coefficient, `g.ron:3:5:` of an unknown field, the
//!   variant list, `--size:1:1:`

mod cli_support;

use cli_support::{epigraph, epigraph_in_env, scratch, text};
use epigraph_passes_scatter::reference::{inscatter, pixel_ray};
use std::path::Path;

const SCENE: &str = "graphs/scenes/spot_colonnade.ron";

/// The sRGB transfer curve, linear [0, 1] to encoded [0, 1].
fn srgb_encode(linear: f64) -> f64 {
    if linear <= 0.0031308 {
        12.92 * linear
    } else {
        1.055 * linear.powf(1.0 / 2.4) - 0.055
    }
}

fn luminance(rgb: [f64; 3]) -> f64 {
    0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]
}

#[test]
fn render_writes_png_and_exrs_with_light_shafts() {
    let dir = scratch("render_png_exr");
    let (png, exr) = (dir.join("r.png"), dir.join("r.exr"));
    let out = epigraph(&[
        "render",
        "--scene",
        SCENE,
        "--profile",
        "lavapipe",
        "--size",
        "128x72",
        "--out",
        png.to_str().unwrap(),
        "--exr",
        exr.to_str().unwrap(),
        "--frames",
        "2",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(
        stdout.contains("with epipolar (128x72, 2 frames)"),
        "{stdout}"
    );
    assert!(stdout.contains("scatter/ray_march_point_trees"), "{stdout}");
    assert!(stdout.contains("memory: requested "), "{stdout}");

    let image = image::open(&png).expect("png").to_rgb8();
    assert_eq!(image.dimensions(), (128, 72));

    // The PNG is the sRGB encoding of the tone-mapped radiance to within one code: a linear
    // 8-bit back buffer would be off by up to a dozen codes in the dark shafts (banding).
    let radiance = image::open(&exr).expect("exr").to_rgba32f();
    let mut worst = 0.0f64;
    for (x, y, p) in image.enumerate_pixels() {
        let hdr = radiance.get_pixel(x, y).0;
        for (&code, &linear) in p.0.iter().zip(&hdr[..3]) {
            let v = f64::from(linear.max(0.0));
            let expected = 255.0 * srgb_encode(v / (1.0 + v));
            worst = worst.max((f64::from(code) - expected).abs());
        }
    }
    assert!(
        worst <= 1.0,
        "PNG off the sRGB-encoded tone map by {worst} codes"
    );

    // Inscattering on a grid of pixels against the same pixels unshadowed (CPU quadrature,
    // cone only): the columns shadow part of it, so the GPU mean lies between a fifth and
    // all of the unshadowed one.
    let inscatter_exr = image::open(dir.join("r.inscatter.exr"))
        .expect("exr")
        .to_rgba32f();
    assert_eq!(inscatter_exr.dimensions(), (128, 72));
    assert!(exr.exists());
    let scene = epigraph_scene::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(SCENE))
        .unwrap_or_else(|e| panic!("{e}"));
    let (mut gpu, mut cpu) = (0.0, 0.0);
    for y in (4..72).step_by(8) {
        for x in (4..128).step_by(8) {
            let p = inscatter_exr.get_pixel(x, y).0;
            gpu += luminance([p[0], p[1], p[2]].map(f64::from));
            let ray = pixel_ray(&scene, [x, y], [128, 72]);
            let c = inscatter(&scene, None, &ray, 1e-4);
            cpu += luminance([c.x, c.y, c.z]);
        }
    }
    println!("inscattering luminance sum: GPU {gpu:.4}, unshadowed CPU {cpu:.4}");
    assert!(cpu > 0.0);
    assert!(
        gpu > 0.2 * cpu && gpu < 1.02 * cpu,
        "GPU {gpu} against unshadowed {cpu}"
    );
}

#[test]
fn brute_force_variant_renders_and_names_itself() {
    let dir = scratch("render_brute_force");
    let png = dir.join("b.png");
    let out = epigraph(&[
        "render",
        "--variant",
        "brute_force",
        "--profile",
        "lavapipe",
        "--size",
        "64x36",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(
        stdout.contains("with brute_force (64x36, 1 frame)"),
        "{stdout}"
    );
    assert!(stdout.contains("brute/brute_force_point"), "{stdout}");
    let image = image::open(&png).expect("png").to_rgb8();
    assert_eq!(image.dimensions(), (64, 36));
    // Not black: the brightest pixel (the light's glow) is well above the ambient floor.
    let brightest = image.pixels().map(|p| p.0[1]).max().unwrap_or(0);
    assert!(brightest > 100, "brightest green {brightest}");
}

#[test]
fn no_arguments_render_the_default_scene_to_out_render_png() {
    let png = Path::new(env!("CARGO_MANIFEST_DIR")).join("out/render.png");
    let _ = std::fs::remove_file(&png);
    let out = epigraph(&[]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("wrote out/render.png"), "{stdout}");
    assert!(
        stdout.contains("rendered graphs/scenes/spot_colonnade.ron with epipolar (640x360"),
        "{stdout}"
    );
    // Every timing names its adapter, binding mode and clock (lavapipe copies its blocks).
    assert!(
        stdout.contains("(Vulkan, Cpu), uniforms as storage-copied, GPU timestamps")
            || stdout.contains(", uniforms as uniform, GPU timestamps"),
        "{stdout}"
    );
    let image = image::open(&png).expect("png").to_rgb8();
    assert_eq!(image.dimensions(), (640, 360));
}

#[test]
fn bad_scene_is_reported_at_its_position() {
    let dir = scratch("render_bad_scene");
    let scene = dir.join("bad.ron");
    let good =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(SCENE)).expect("scene");
    // A negative Mie coefficient, on the line that declares it.
    let bad = good.replace("mie: 0.025", "mie: -0.025");
    let line = bad.lines().position(|l| l.contains("mie: -0.025")).unwrap() + 1;
    std::fs::write(&scene, bad).expect("write");
    let out = epigraph(&[
        "render",
        "--scene",
        scene.to_str().unwrap(),
        "--size",
        "16x16",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    let at = format!("{}:{line}:", scene.display());
    assert!(stderr.contains(&at), "expected {at} in {stderr}");
}

#[test]
fn bad_graph_variant_and_size_are_reported() {
    let dir = scratch("render_bad_graph");
    let graph = dir.join("g.ron");
    std::fs::write(&graph, "(\n    version: 1,\n    pases: [],\n)\n").expect("write");
    let out = epigraph(&[
        "render",
        "--graph",
        graph.to_str().unwrap(),
        "--size",
        "16x16",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    let at = format!("{}:3:5:", graph.display());
    assert!(stderr.contains(&at), "expected {at} in {stderr}");

    let out = epigraph(&["render", "--variant", "epipolr", "--size", "16x16"]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("unknown variant `epipolr`; expected one of: brute_force"),
        "{stderr}"
    );

    let out = epigraph(&["render", "--size", "16by9"]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("--size:1:1: `16by9`: expected WxH"),
        "{stderr}"
    );
}

#[test]
fn no_matching_adapter_is_an_error_that_lists_the_adapters() {
    let out = epigraph_in_env(
        &["render", "--size", "16x16"],
        &[("EPIGRAPH_ADAPTER", "no-such-adapter")],
        &[],
    );
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("no adapter matches EPIGRAPH_ADAPTER=\"no-such-adapter\"; available: "),
        "{stderr}"
    );
}

#[test]
fn an_unknown_binding_mode_in_the_environment_is_an_error_naming_the_modes() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_epigraph"))
        .args([
            "render",
            "--size",
            "32x18",
            "--out",
            "target/tmp/binding_mode.png",
        ])
        .env("EPIGRAPH_UNIFORM_BINDING", "ubo")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("epigraph runs");
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert_eq!(
        stderr.trim(),
        "EPIGRAPH_UNIFORM_BINDING=\"ubo\": not a binding mode (one of uniform, storage, \
         storage-copied)"
    );
}
