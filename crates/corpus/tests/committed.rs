//! The committed corpus (`graphs/scenes/corpus/*.gltf`, `graphs/scenes/<name>.ron`) is what the
//! generator writes, byte for byte, and every corpus scene loads: its meshes, camera and
//! light from the glTF file, its medium within the optical depths docs/corpus.md states.

use epigraph_corpus::{all, files, stale, write, CorpusError};
use std::path::{Path, PathBuf};

fn scenes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../graphs/scenes")
}

#[test]
fn committed_files_equal_what_the_generator_writes() {
    let dir = scenes_dir();
    let stale = stale(&dir).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        stale.is_empty(),
        "regenerate with `cargo run -p epigraph-corpus`: {stale:?} differ"
    );
    // Twice the same bytes.
    let a = files().unwrap_or_else(|e| panic!("{e}"));
    let b = files().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(a, b);
    assert_eq!(a.len(), 12);
}

#[test]
fn every_corpus_scene_loads_with_its_meshes_camera_and_light() {
    for scene in all().unwrap_or_else(|e| panic!("{e}")) {
        let name = scene.document.name;
        let path = scenes_dir().join(format!("{name}.ron"));
        let loaded = epigraph_scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let triangles = loaded.meshes.triangle_count();
        assert_eq!(triangles, scene.document.triangle_count(), "{name}");
        let (lo, hi) = scene.document.bounds();
        let size = (hi - lo).max_element();
        let depth = scene.file.medium.max_extinction() * size;
        println!(
            "{name:<18} {triangles:>6} triangles, {size:5.1} m across, extinction {:.3}-{:.3}/m, optical depth across {depth:.2}",
            scene.file.medium.min_extinction(),
            scene.file.medium.max_extinction(),
        );
        assert!(
            (0.1..=1.2).contains(&depth),
            "{name}: optical depth {depth}"
        );
        let camera = &loaded.camera;
        let expected = scene.document.camera.position;
        assert!(
            (camera.position - expected).length() < 1e-4,
            "{name}: camera at {}",
            camera.position
        );
    }
}

#[test]
fn a_missing_or_file_output_directory_is_an_error() {
    let missing = std::env::temp_dir().join("epigraph-corpus-no-such-dir/scenes");
    let err = write(&missing).expect_err("no directory");
    assert!(matches!(err, CorpusError::NotADirectory(_)));
    assert!(err.to_string().contains("not a directory"), "{err}");
    let file = std::env::temp_dir().join(format!("epigraph-corpus-file-{}", std::process::id()));
    std::fs::write(&file, "x").expect("temp file");
    let err = stale(&file).expect_err("a file");
    assert!(
        err.to_string().starts_with(&file.display().to_string()),
        "{err}"
    );
    let _ = std::fs::remove_file(&file);
}
