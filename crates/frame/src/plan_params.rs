//! The `epipolar` uniform block from a compiled plan's parameters, so the host fills it from
//! the same numbers that sized the graph's textures.

use crate::error::PlanParamsError;
use epigraph_passes_scatter::epipolar::min_max_tree::TreeLayout;
use epigraph_passes_scatter::epipolar::uniforms::{EpipolarParams, MarchParams};
use epigraph_passes_scatter::epipolar::EpipolarConfig;
use std::collections::BTreeMap;

/// Total bilateral weight below which unwarp hands a pixel to the fix-up pass: every
/// neighbour is more than about 3.2 T away in depth ((1 / 3.2)^4 = 0.0095).
pub const FIXUP_MIN_WEIGHT: f32 = 0.01;

fn get(params: &BTreeMap<String, f64>, name: &'static str) -> Result<f64, PlanParamsError> {
    params
        .get(name)
        .copied()
        .ok_or(PlanParamsError::MissingParam { name })
}

fn count(params: &BTreeMap<String, f64>, name: &'static str) -> Result<u32, PlanParamsError> {
    let value = get(params, name)?;
    if value.fract() != 0.0 || !(0.0..=u32::MAX as f64).contains(&value) {
        return Err(PlanParamsError::NotACount { name, value });
    }
    Ok(value as u32)
}

/// The sampling configuration and the uniform block. `refine_threshold` is a relative depth
/// difference (over the nearer camera z), and the bilateral weight's threshold is the same
/// fraction of the pixel's own camera z, so neither depends on the scene's scale;
/// `inscatter_threshold` is the relative inscattering difference of `refine_criterion` 1.
pub fn from_plan_params(
    params: &BTreeMap<String, f64>,
) -> Result<(EpipolarConfig, EpipolarParams), PlanParamsError> {
    let threshold = get(params, "refine_threshold")? as f32;
    let config = EpipolarConfig {
        width: count(params, "screen.w")?,
        height: count(params, "screen.h")?,
        slices: count(params, "slices")?,
        samples: count(params, "samples")?,
        initial_step: count(params, "initial_step")?,
        epipole_density: count(params, "epipole_density")?,
        refine_threshold: threshold,
        inscatter_threshold: get(params, "inscatter_threshold")? as f32,
    };
    config.validate()?;
    let layout = TreeLayout::new(count(params, "minmax_res")?, count(params, "max_step")?)?;
    check_tree_build(params.get("minmax_build").copied().unwrap_or(0.0))?;
    let march = MarchParams {
        min_max_resolution: layout.resolution,
        max_step: layout.max_step,
        fixup_steps: count(params, "fixup_steps")?,
        bilateral_threshold: threshold,
        fixup_min_weight: FIXUP_MIN_WEIGHT,
        max_distance: get(params, "max_distance")? as f32,
    };
    Ok((config, EpipolarParams::new(&config, &march)))
}

/// The deepest level graphs/min_max_levels.ron's repeats unroll passes for (builds 1 and 2):
/// max_step 8192, the largest min/max resolution (what the one-dispatch build holds in
/// workgroup memory), so every build reaches every level a tree can have.
pub const DEEPEST_LEVEL_PASS: u32 = 13;

/// `build` is one of the three.
fn check_tree_build(build: f64) -> Result<(), PlanParamsError> {
    if ![0.0, 1.0, 2.0].contains(&build) {
        return Err(PlanParamsError::TreeBuild(build));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use epigraph_graph::{load_and_compile, ParamSet};
    use epigraph_passes_scatter::epipolar::EpipolarError;
    use std::path::Path;

    fn graph_params() -> BTreeMap<String, f64> {
        let graph = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../graphs/epipolar.ron");
        load_and_compile(&graph, &ParamSet::default())
            .unwrap_or_else(|e| panic!("{e}"))
            .params
    }

    #[test]
    fn the_graph_defaults_fill_the_block() {
        let (config, block) = from_plan_params(&graph_params()).unwrap();
        assert_eq!(block.counts, [config.slices, config.samples, 16, 4]);
        assert_eq!((config.width, config.height), (1280, 720));
        // shadow.size 1024: R = 1024, max step 1024 / 32, fix-up steps min(1024 / 4, 256).
        assert_eq!(block.tree, [1024, 32, 256, 0]);
        // Relative thresholds, whatever the scene's size.
        assert_eq!(block.thresholds, [0.01, 0.01, FIXUP_MIN_WEIGHT, 0.03]);
        assert_eq!(block.ranges, [100.0, 0.0, 0.0, 0.0]);
    }

    #[test]
    fn missing_and_fractional_parameters_are_named() {
        let mut params = graph_params();
        params.remove("epipole_density");
        assert_eq!(
            from_plan_params(&params).unwrap_err().to_string(),
            "graph parameter `epipole_density` is missing"
        );
        let mut params = graph_params();
        params.insert("slices".into(), 1000.5);
        assert_eq!(
            from_plan_params(&params).unwrap_err().to_string(),
            "graph parameter `slices` = 1000.5: expected a whole count"
        );
        params.insert("slices".into(), 1022.0);
        assert_eq!(
            from_plan_params(&params).unwrap_err(),
            PlanParamsError::Epipolar(EpipolarError::SliceCount { slices: 1022 })
        );
    }

    #[test]
    fn every_build_takes_the_deepest_tree_and_no_fourth_build_exists() {
        let mut params = graph_params();
        params.insert("max_step".into(), 8192.0);
        params.insert("minmax_res".into(), 8192.0);
        for build in [0.0, 1.0, 2.0] {
            params.insert("minmax_build".into(), build);
            assert!(from_plan_params(&params).is_ok(), "build {build}");
        }
        params.insert("minmax_build".into(), 3.0);
        assert_eq!(
            from_plan_params(&params).unwrap_err(),
            PlanParamsError::TreeBuild(3.0)
        );
    }

    #[test]
    fn the_levels_graph_declares_passes_down_to_the_deepest_level() {
        let graph = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../graphs/epipolar.ron");
        for (build, kind) in [(1.0, "fragment"), (2.0, "compute")] {
            let set = ParamSet::default()
                .with("minmax_build", build)
                .with("max_step", f64::from(1u32 << DEEPEST_LEVEL_PASS))
                .with("minmax_res", f64::from(1u32 << DEEPEST_LEVEL_PASS))
                .with("shadow.size", f64::from(1u32 << DEEPEST_LEVEL_PASS));
            let plan = load_and_compile(&graph, &set).unwrap_or_else(|e| panic!("{e}"));
            let has = |level: u32| {
                // The fragment build's odd levels are their own repeated pass.
                let name = format!("tree_levels/min_max_level_{level}_{kind}");
                let odd = format!("{name}_odd");
                plan.passes.iter().any(|p| p.name == name || p.name == odd)
            };
            assert!(
                (2..=DEEPEST_LEVEL_PASS).all(has),
                "{kind}: a level is missing"
            );
            assert!(!has(DEEPEST_LEVEL_PASS + 1), "{kind}: deeper than declared");
        }
    }
}
