//! `epigraph export-gltf` round trip: every shipped scene with something to draw (primitives
//! or meshes) is exported, a scene file referencing the export (with the original's medium,
//! shadow and ambient) is loaded, and its meshes, materials, camera and light are the
//! original's.

mod cli_support;

use cli_support::{epigraph, scratch, text};
use epigraph_scene::light::LightKind;
use epigraph_scene::medium::{Medium, Phase};
use epigraph_scene::mesh::MeshSet;
use epigraph_scene::Scene;
use std::path::Path;

/// Relative closeness, for values written as f32.
fn near(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-6 * a.abs().max(b.abs()).max(1.0)
}

fn near3(a: impl Into<[f64; 3]>, b: impl Into<[f64; 3]>) -> bool {
    let (a, b) = (a.into(), b.into());
    (0..3).all(|k| near(a[k], b[k]))
}

/// The medium, shadow and ambient of `s` as scene-file fields.
fn carried(s: &Scene) -> String {
    let Medium {
        rayleigh,
        mie,
        mie_absorption,
        mie_phase,
    } = s.medium;
    let phase = match mie_phase {
        Phase::Isotropic => "Isotropic".to_owned(),
        Phase::HenyeyGreenstein(g) => format!("HenyeyGreenstein(g: {g:?})"),
        Phase::CornetteShanks(g) => format!("CornetteShanks(g: {g:?})"),
    };
    format!(
        "    medium: (rayleigh: ({:?}, {:?}, {:?}), mie: {mie:?}, mie_absorption: {mie_absorption:?}, mie_phase: {phase}),\n    shadow: (size: {}),\n    ambient: {:?},\n",
        rayleigh.x, rayleigh.y, rayleigh.z, s.shadow_size, s.ambient
    )
}

fn assert_meshes_match(name: &str, got: &MeshSet, want: &MeshSet) {
    assert_eq!(got.meshes.len(), want.meshes.len(), "{name}");
    for (g, w) in got.meshes.iter().zip(&want.meshes) {
        assert_eq!(g.name, w.name, "{name}");
        assert_eq!(g.indices, w.indices, "{name} {}", w.name);
        for (a, b) in g
            .positions
            .iter()
            .zip(&w.positions)
            .chain(g.normals.iter().zip(&w.normals))
        {
            assert!(
                (0..3).all(|k| (a[k] - b[k]).abs() <= 1e-6 * b[k].abs().max(1.0)),
                "{name} {}: {a:?} {b:?}",
                w.name
            );
        }
        assert_eq!(
            (g.positions.len(), g.normals.len()),
            (w.positions.len(), w.normals.len())
        );
    }
    assert_eq!(got.materials, want.materials, "{name}");
    assert_eq!(got.instances.len(), want.instances.len(), "{name}");
    for (g, w) in got.instances.iter().zip(&want.instances) {
        assert_eq!((g.mesh, g.material), (w.mesh, w.material), "{name}");
        let (a, b) = (g.world.to_cols_array(), w.world.to_cols_array());
        assert!(
            a.iter().zip(b).all(|(x, y)| near(*x, y)),
            "{name}: {a:?} {b:?}"
        );
    }
}

fn assert_light_matches(name: &str, got: &Scene, want: &Scene) {
    assert_eq!(got.light.kind.code(), want.light.kind.code(), "{name}");
    assert!(
        near3(got.light.radiance, want.light.radiance),
        "{name}: {} {}",
        got.light.radiance,
        want.light.radiance
    );
    assert!(
        (got.light.kind.axis() - want.light.kind.axis()).length() < 1e-6,
        "{name}"
    );
    match (got.light.kind, want.light.kind) {
        (
            LightKind::Spot {
                cone_half_angle: a, ..
            },
            LightKind::Spot {
                cone_half_angle: b, ..
            },
        ) => {
            assert!(near(a, b), "{name}: cone {a} {b}");
        }
        (
            LightKind::Directional {
                shadow_center,
                shadow_extent,
                ..
            },
            _,
        ) => {
            // The shadow box is fitted to the meshes, which glTF gives and the original drew.
            let (lo, hi) = got.meshes.bounds().expect("meshes");
            assert!(near3(shadow_center, (lo + hi) / 2.0), "{name}");
            assert!(near(shadow_extent, (hi - lo).length() / 2.0), "{name}");
        }
        _ => {}
    }
    assert_eq!(
        got.light.kind.position().is_some(),
        want.light.kind.position().is_some()
    );
    if let (Some(a), Some(b)) = (got.light.kind.position(), want.light.kind.position()) {
        assert!(near3(a, b), "{name}: {a} {b}");
    }
}

fn round_trip(dir: &Path, name: &str) {
    let source = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("graphs/scenes")
        .join(format!("{name}.ron"));
    let original = epigraph_scene::load(&source).unwrap_or_else(|e| panic!("{e}"));
    let out = dir.join(format!("{name}.gltf"));
    let run = epigraph(&[
        "export-gltf",
        "--scene",
        &source.to_string_lossy(),
        "--out",
        &out.to_string_lossy(),
    ]);
    assert!(run.status.success(), "{name}: {}", text(&run.stderr));
    let want = original.raster_meshes();
    assert!(
        text(&run.stdout).contains(&format!("{} triangles", want.triangle_count())),
        "{}",
        text(&run.stdout)
    );
    let scene = dir.join(format!("{name}.ron"));
    std::fs::write(
        &scene,
        format!(
            "(\n    gltf: (path: \"{name}.gltf\"),\n{})\n",
            carried(&original)
        ),
    )
    .expect("write scene");
    let back = epigraph_scene::load(&scene).unwrap_or_else(|e| panic!("{name}: {e}"));
    assert!(back.primitives.is_empty());
    assert_meshes_match(name, &back.meshes, &want);
    assert_eq!(back.raster_meshes(), back.meshes, "{name}");
    assert!(
        (back
            .camera
            .view()
            .to_cols_array()
            .iter()
            .zip(original.camera.view().to_cols_array()))
        // Relative: glTF keeps f32, and a camera kilometres out has a view translation of 1e4.
        .all(|(a, b)| (a - b).abs() < 1e-5 * b.abs().max(1.0)),
        "{name}: camera view"
    );
    for (a, b) in [
        (back.camera.fov_y, original.camera.fov_y),
        (back.camera.near, original.camera.near),
        (back.camera.far, original.camera.far),
    ] {
        assert!(near(a, b), "{name}: camera {a} {b}");
    }
    assert_light_matches(name, &back, &original);
}

#[test]
fn every_shipped_scene_round_trips_through_gltf() {
    let dir = scratch("cli_export");
    let mut names: Vec<String> =
        std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("graphs/scenes"))
            .expect("graphs/scenes")
            .filter_map(|e| {
                e.ok()?
                    .file_name()
                    .into_string()
                    .ok()?
                    .strip_suffix(".ron")
                    .map(str::to_owned)
            })
            .collect();
    names.sort();
    let mut exported = 0;
    for name in &names {
        let s = epigraph_scene::load(
            &Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("graphs/scenes/{name}.ron")),
        )
        .unwrap_or_else(|e| panic!("{e}"));
        if s.raster_meshes().instances.is_empty() {
            continue;
        }
        round_trip(&dir, name);
        exported += 1;
    }
    assert!(exported >= 8, "{exported} of {names:?}");
}

#[test]
fn a_wrong_extension_is_refused_before_the_scene_is_read() {
    let dir = scratch("cli_export_ext");
    let out = dir.join("scene.json");
    let run = epigraph(&[
        "export-gltf",
        "--scene",
        "no/such/scene.ron",
        "--out",
        &out.to_string_lossy(),
    ]);
    assert!(!run.status.success());
    let err = text(&run.stderr);
    assert!(
        err.contains("--out") && err.contains("expected a file name ending in .gltf"),
        "{err}"
    );
    assert!(!out.exists());
}

#[test]
fn the_atrium_renders_at_a_tiny_size_and_exports_its_generated_triangles() {
    let dir = scratch("cli_export_atrium");
    let png = dir.join("atrium.png");
    let mut args = cli_support::TINY_RENDER.to_vec();
    let png_arg = png.to_string_lossy().into_owned();
    args.extend(["--scene", "graphs/scenes/atrium.ron", "--out", &png_arg]);
    let run = epigraph(&args);
    assert_eq!(run.status.code(), Some(0), "{}", text(&run.stderr));
    assert!(png.is_file());
    let scene = epigraph_scene::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("graphs/scenes/atrium.ron"),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let want = epigraph_scene::atrium::AtriumParams::default().triangle_count();
    assert_eq!(scene.raster_meshes().triangle_count() as u64, want);
}
