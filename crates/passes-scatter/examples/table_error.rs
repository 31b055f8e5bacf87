//! Prints the largest relative error of the sampled CPU point-light table against f64
//! quadrature over a 200 x 201 lattice of (h, a), for the medium and table range of each scene given (or all point/spot scenes).
//!
//!     cargo run --release -p epigraph-passes-scatter --example table_error [scene.ron ...]

use epigraph_passes_scatter::table::{max_relative_error, PointLightTable, TABLE_SIZE};
use std::path::PathBuf;

fn main() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../graphs/scenes");
    let mut files: Vec<PathBuf> = std::env::args().skip(1).map(PathBuf::from).collect();
    if files.is_empty() {
        let mut all: Vec<PathBuf> = std::fs::read_dir(&root)
            .map(|d| d.filter_map(|e| Some(e.ok()?.path())).collect())
            .unwrap_or_default();
        all.sort();
        files = all;
    }
    for file in files {
        let scene = match epigraph_scene::load(&file) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("{e}");
                std::process::exit(1);
            }
        };
        if scene.light.kind.position().is_none() {
            continue;
        }
        let table = PointLightTable::build(&scene.medium, scene.table_range(), TABLE_SIZE);
        let (err, h, a) = max_relative_error(&table, &scene.medium, 200, 1e-6);
        println!(
            "{}: D = {} m, max relative error {err:.3e} at h = {h:.3e}, a = {a:.3}",
            file.file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default(),
            scene.table_range(),
        );
    }
}
