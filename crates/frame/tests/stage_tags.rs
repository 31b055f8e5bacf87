//! Every pass that any shipped scene, variant and profile compiles into the host graph's plan
//! is tagged with one of the technique's stages, so per-stage timing leaves nothing in
//! "other". A pass added without a tag, or tagged with a misspelt stage, fails it.

use epigraph_frame::stages::{stage_of, STAGES};
use epigraph_frame::{FrameSpec, VARIANTS};
use epigraph_graph::ParamSet;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scenes() -> Vec<PathBuf> {
    let dir = root().join("graphs/scenes");
    let mut all: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.expect("directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    all.sort();
    all
}

#[test]
fn every_planned_pass_of_every_scene_variant_and_profile_has_a_known_stage() {
    let profiles = root().join("graphs/profiles.ron");
    let names = ParamSet::profile_names(&profiles).unwrap_or_else(|e| panic!("{e}"));
    let (mut plans, mut passes) = (0, 0);
    let mut stages_seen = std::collections::BTreeSet::new();
    // Read once: the frame graph flattens fifteen light copies.
    let desc = epigraph_graph::load(&FrameSpec::new(&root(), &VARIANTS[0]).graph)
        .unwrap_or_else(|e| panic!("{e}"));
    for scene_path in scenes() {
        let scene = epigraph_scene::load(&scene_path).unwrap_or_else(|e| panic!("{e}"));
        for variant in VARIANTS {
            // A planet's air draws either the light shafts or the sky pass alone; the outdoor
            // profiles set the parameters the others do, so indoors they add nothing.
            let outdoors = scene.atmosphere.is_some();
            let shafts: &[f64] = if outdoors { &[1.0, 0.0] } else { &[1.0] };
            for (profile, &shafts) in names
                .iter()
                .filter(|p| outdoors || !p.starts_with("outdoor_"))
                .flat_map(|p| shafts.iter().map(move |s| (p, s)))
            {
                let mut spec = FrameSpec::new(&root(), variant);
                spec.params = ParamSet::profile(&profiles, profile)
                    .unwrap_or_else(|e| panic!("{e}"))
                    .with("screen.w", 64.0)
                    .with("screen.h", 36.0)
                    .with("shafts", shafts);
                let plan = spec
                    .compile_loaded(&desc, &scene)
                    .unwrap_or_else(|e| panic!("{e}"));
                for pass in &plan.passes {
                    let stage = stage_of(&plan, &pass.name);
                    assert!(
                        STAGES.contains(&stage),
                        "{} / {} / {profile}: pass `{}` is tagged {:?}",
                        scene_path.display(),
                        variant.name,
                        pass.name,
                        pass.stage
                    );
                    stages_seen.insert(stage.to_owned());
                    passes += 1;
                }
                plans += 1;
            }
        }
    }
    assert!(plans >= 7 * VARIANTS.len(), "only {plans} plans compiled");
    assert!(passes > plans * 5, "only {passes} passes in {plans} plans");
    // Across every shipped combination each stage runs somewhere.
    assert_eq!(
        stages_seen.into_iter().collect::<Vec<_>>().len(),
        STAGES.len()
    );
}

#[test]
fn an_untagged_or_unknown_stage_is_other() {
    let scene = epigraph_scene::load(&root().join("graphs/scenes/spot_colonnade.ron"))
        .unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), &VARIANTS[0]);
    spec.params = ParamSet::default()
        .with("screen.w", 64.0)
        .with("screen.h", 36.0);
    let mut plan = spec.compile(&scene).unwrap_or_else(|e| panic!("{e}"));
    let name = plan.passes[0].name.clone();
    assert!(STAGES.contains(&stage_of(&plan, &name)));
    plan.passes[0].stage = Some("scene passes".into());
    assert_eq!(stage_of(&plan, &name), "other");
    plan.passes[0].stage = None;
    assert_eq!(stage_of(&plan, &name), "other");
    assert_eq!(stage_of(&plan, "no such pass"), "other");
}
