//! The ray march's work independent of the device: loop iterations per marched epipolar
//! sample with and without min/max trees, counted by a copy of the shaders compiled with
//! `COUNT_ITERATIONS` (`march_core.wgsl`), on the spot and sun scenes at shadow-map sizes
//! 1024 and 2048. Without trees an iteration is one PCF per slice texel the ray covers; with
//! trees it is one tree node or one PCF at the finest level. Figures print with `--nocapture`.

use epigraph_frame::{open_gpu, FrameDriver, FrameSpec, Variant};
use epigraph_graph::ParamSet;
use epigraph_resources::Gpu;
use epigraph_scene::Scene;
use std::fs;
use std::path::{Path, PathBuf};

/// Screen size: the march's work per sample does not depend on it.
const SIZE: [u32; 2] = [160, 90];

/// The switch the counting copy of `march_core.wgsl` turns on.
const COUNT_OFF: &str = "const COUNT_ITERATIONS: bool = false;";

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scene(name: &str) -> Scene {
    let path = root().join(format!("graphs/scenes/{name}.ron"));
    epigraph_scene::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn params(profile: &str) -> ParamSet {
    ParamSet::profile(&root().join("graphs/profiles.ron"), profile)
        .unwrap_or_else(|e| panic!("{e}"))
        .with("screen.w", f64::from(SIZE[0]))
        .with("screen.h", f64::from(SIZE[1]))
}

fn copy_dir(from: &Path, to: &Path) {
    fs::create_dir_all(to).unwrap_or_else(|e| panic!("{}: {e}", to.display()));
    for entry in fs::read_dir(from).unwrap_or_else(|e| panic!("{}: {e}", from.display())) {
        let entry = entry.expect("directory entry");
        let target = to.join(entry.file_name());
        if entry.path().is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            fs::copy(entry.path(), &target).unwrap_or_else(|e| panic!("{}: {e}", target.display()));
        }
    }
}

/// `shaders/` copied with the iteration counter switched on.
fn counting_shaders() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("counting_shaders");
    copy_dir(&root().join("shaders"), &dir);
    let core = dir.join("epipolar/march_core.wgsl");
    let text = fs::read_to_string(&core).expect("march_core.wgsl");
    assert!(
        text.contains(COUNT_OFF),
        "march_core.wgsl lost `{COUNT_OFF}`"
    );
    fs::write(
        &core,
        text.replace(COUNT_OFF, &COUNT_OFF.replace("false", "true")),
    )
    .expect("write the counting march_core.wgsl");
    dir
}

/// Marched samples and their summed loop iterations, PCF samples and descents.
fn count(
    gpu: &Gpu,
    shaders: &Path,
    scene: &Scene,
    variant: &str,
    params: &ParamSet,
) -> (u64, [f64; 3]) {
    let variant = Variant::by_name(variant).unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = params.clone();
    spec.shader_root = shaders.to_path_buf();
    let mut driver = FrameDriver::new(gpu, scene, &spec).unwrap_or_else(|e| panic!("{e}"));
    driver.run_frame().unwrap_or_else(|e| panic!("{e}"));
    let image = driver
        .read("scatter/initial_inscatter")
        .unwrap_or_else(|e| panic!("{e}"));
    let marched = image.data.chunks(4).filter(|t| t[3] == 1.0);
    marched.fold((0, [0.0; 3]), |(n, sum), t| {
        (n + 1, [0, 1, 2].map(|c| sum[c] + f64::from(t[c])))
    })
}

#[test]
fn tree_walk_visits_a_fraction_of_the_plain_march_texels() {
    let shaders = counting_shaders();
    let first = params("high_performance");
    let gpu = {
        let variant = Variant::by_name("epipolar").unwrap_or_else(|e| panic!("{e}"));
        let mut spec = FrameSpec::new(&root(), variant);
        spec.params = first.clone();
        let plan = spec
            .compile(&scene("spot_colonnade"))
            .unwrap_or_else(|e| panic!("{e}"));
        open_gpu(plan.features).unwrap_or_else(|e| panic!("no GPU adapter for the count: {e}"))
    };
    for name in ["spot_colonnade", "sun_occluders"] {
        let s = scene(name);
        let mut ratios = Vec::new();
        for profile in ["high_performance", "balanced"] {
            let p = params(profile);
            let (n_plain, plain) = count(&gpu, &shaders, &s, "epipolar_no_trees", &p);
            let (n_trees, trees) = count(&gpu, &shaders, &s, "epipolar", &p);
            assert_eq!(
                n_plain, n_trees,
                "{name} {profile}: both march the same samples"
            );
            assert!(n_plain > 100, "{name} {profile}: {n_plain} marched samples");
            let ratio = trees[0] / plain[0];
            let per = |x: f64| x / n_plain as f64;
            println!(
                "{name:<15} {profile:<17} {n_plain} samples: {:.1} texels plain, {:.1} iterations with trees per sample ({ratio:.3}; {:.1} PCF, {:.1} descents)",
                per(plain[0]),
                per(trees[0]),
                per(trees[1]),
                per(trees[2]),
            );
            // Shadow edges cost a PCF sample and a climb per level, lit and shadowed runs
            // one node per max_step texels: a fifth of the texels at most.
            assert!(
                ratio <= 0.2,
                "{name} {profile}: trees take {ratio:.3} of the plain march's iterations"
            );
            ratios.push(ratio);
        }
        // Twice the resolution doubles the texels but adds only one level to each edge.
        assert!(
            ratios[1] < 0.75 * ratios[0],
            "{name}: 2048 texels take {:.3} of the plain march, 1024 {:.3}",
            ratios[1],
            ratios[0]
        );
    }
}
