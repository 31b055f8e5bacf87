//! The graph's refine dispatch covers every segment exactly as the kernel packs them: for
//! initial steps from 1 to 256, `epipolar.ron` dispatches the workgroups
//! `EpipolarConfig::refine_groups` counts (segments, a thread each, 64 to a group), which the refine
//! kernel's test runs against the CPU rule. Pure compilation, no GPU.

use epigraph_graph::plan::{Dispatch, PassKind};
use epigraph_graph::{load_and_compile, ParamSet};
use epigraph_passes_scatter::epipolar::EpipolarConfig;
use std::path::Path;

#[test]
fn refine_groups_follow_the_initial_step() {
    let graph = Path::new(env!("CARGO_MANIFEST_DIR")).join("graphs/epipolar.ron");
    for (initial_step, samples) in [
        (1, 256),
        (3, 1024),
        (16, 1024),
        (17, 512),
        (20, 1024),
        (64, 1024),
        (256, 1024),
    ] {
        let params = ParamSet::default()
            .with("initial_step", f64::from(initial_step))
            .with("samples", f64::from(samples))
            .with("slices", 32.0);
        let plan = load_and_compile(&graph, &params).unwrap_or_else(|e| panic!("{e}"));
        let refine = plan
            .passes
            .iter()
            .find(|p| p.name == "refine")
            .expect("a refine pass");
        let config = EpipolarConfig {
            initial_step,
            samples,
            ..EpipolarConfig::SMALL
        };
        let PassKind::Compute(Dispatch::Groups(groups)) = refine.kind else {
            panic!("refine is not a Groups dispatch: {:?}", refine.kind);
        };
        assert_eq!(
            groups,
            [config.refine_groups(), 32, 1],
            "initial step {initial_step}"
        );
        // Every segment has a workgroup, and no workgroup is wholly idle.
        let per_group = 64;
        assert!(
            groups[0] * per_group >= config.segments(),
            "step {initial_step}"
        );
        assert!(
            (groups[0] - 1) * per_group < config.segments(),
            "step {initial_step}"
        );
    }
}
