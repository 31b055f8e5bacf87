//! Feeding a scene to a graph: the parameter overrides it implies and, on an executor, its
//! uniform blocks and primitive buffer.

use crate::scene_meshes::has_meshes;
use bytemuck::Zeroable;
use epigraph_atmosphere::{AtmosphereUniform, Sampling, SunUniform};
use epigraph_graph::plan::Role;
use epigraph_graph::{Errors, GraphError, ParamSet};
use epigraph_resources::{ExecError, Executor, Gpu};
use epigraph_scene::atmosphere::atmosphere_uniforms;
use epigraph_scene::cascades::{cascades_uniform_of, CascadeSettings, CascadesUniform};
use epigraph_scene::params::{graph_params, rendered_lights};
use epigraph_scene::uniforms::{
    camera_uniform, light_uniform_of, medium_uniform, primitives_gpu, surfaces_uniform,
    PrimitiveGpu,
};
use epigraph_scene::Scene;
use wgpu::util::DeviceExt;

/// Parameters the scene implies that the graphs do not read: the point-light table's range
/// reaches the shaders through the `light` block.
pub(crate) const NOT_GRAPH_PARAMS: [&str; 1] = ["table_range"];

/// Parameters the scene implies that overrides may still change (a quality setting).
const OVERRIDABLE: [&str; 1] = ["shadow.size"];

/// The parameters the scene decides, which no override may contradict and which an
/// interactive host shows as facts of the scene rather than as controls: the lights it
/// renders and their kinds and shadows (as masks), the first light's kind,
/// the glass, whether anything casts a shadow, the tracing distance and whether it brings
/// meshes, and whether its medium is an atmosphere. (`graph_params` less the table range and
/// the shadow map's size, and `scene_meshes`.)
pub const SCENE_DECIDED: [&str; 12] = [
    "atmosphere",
    "lights",
    "lights.point",
    "lights.spot",
    "lights.shadowed",
    "point_light",
    "spot_light",
    "directional_light",
    "colored_shafts",
    "shadow_casters",
    "max_distance",
    "scene_meshes",
];

/// The scene's graph parameters (`point_light`, `shadow.size`, ...), the screen size and
/// `primitives.bytes` as overrides on top of `base`.
pub fn scene_params(scene: &Scene, screen: [u32; 2], base: ParamSet) -> ParamSet {
    let bytes = primitives_gpu(scene).len() * std::mem::size_of::<PrimitiveGpu>();
    let mut set = base
        .with("screen.w", f64::from(screen[0]))
        .with("screen.h", f64::from(screen[1]))
        .with("primitives.bytes", bytes as f64);
    let one_light = rendered_lights(scene).len() == 1;
    for (name, value) in graph_params(scene) {
        // One light's count and masks are the graph's defaults, which follow its facts; a
        // graph of one light need not declare them.
        let default_mask = one_light && (name == "lights" || name.starts_with("lights."));
        // Only host graphs that draw a sky declare it; a homogeneous medium leaves it out.
        let no_atmosphere = name == "atmosphere" && value == 0.0;
        if !NOT_GRAPH_PARAMS.contains(&name.as_str()) && !default_mask && !no_atmosphere {
            set = set.with(&name, value);
        }
    }
    // Only graphs that draw meshes declare it; a scene without meshes leaves the default.
    if has_meshes(scene) {
        set = set.with("scene_meshes", 1.0);
    }
    set
}

/// Every override of a parameter the scene decides (its light kind, glass, tracing distance)
/// to another value than the scene's: the frame would contradict its own uniforms.
pub fn check_scene_overrides(scene: &Scene, overrides: &ParamSet) -> Result<(), Errors> {
    let mut errors = Errors::default();
    for (name, value) in graph_params(scene) {
        if OVERRIDABLE.contains(&name.as_str()) {
            continue;
        }
        let (Some(set), Some(at)) = (overrides.get(&name), overrides.origin(&name)) else {
            continue;
        };
        if set != value {
            errors.push(GraphError::at(
                at,
                format!(
                    "`{name}` is set by the scene (to {value}): overriding it to {set} \
                     contradicts the scene's light and medium; change the scene file instead"
                ),
            ));
        }
    }
    let meshes = if has_meshes(scene) { 1.0 } else { 0.0 };
    if let (Some(set), Some(at)) = (
        overrides.get("scene_meshes"),
        overrides.origin("scene_meshes"),
    ) {
        if set != meshes {
            errors.push(GraphError::at(
                at,
                format!(
                    "`scene_meshes` is set by the scene (to {meshes}: whether it brings meshes): \
                     overriding it to {set} contradicts the scene; `raster` chooses how the \
                     analytic primitives are drawn"
                ),
            ));
        }
    }
    // The meshes are drawn by the rasterised scene passes alone.
    if let (true, Some(0.0), Some(at)) = (
        has_meshes(scene),
        overrides.get("raster"),
        overrides.origin("raster"),
    ) {
        errors.push(GraphError::at(
            at,
            "`raster` 0 would ray-cast the scene's analytic primitives alone: the scene brings \
             meshes, which only the rasterised scene passes draw"
                .to_owned(),
        ));
    }
    errors.into_result(())
}

/// The uniform block of the `k`-th light the frame renders: `light` for the first, then
/// `light1`, `light2`, ... (the blocks frame.ron maps each further light's copy to).
pub fn light_block_name(k: usize) -> String {
    if k == 0 {
        "light".to_owned()
    } else {
        format!("light{k}")
    }
}

/// Writes the block of every light the frame renders ([`rendered_lights`], in that order)
/// that some pass of the plan binds.
pub fn set_light_blocks(ex: &mut Executor, scene: &Scene) -> Result<(), ExecError> {
    for (k, &index) in rendered_lights(scene).iter().enumerate() {
        let name = light_block_name(k);
        if ex.uniform_size(&name).is_some() {
            let block = light_uniform_of(scene, scene.light_at(index), index == 0);
            ex.set_uniform(&name, &block)?;
        }
    }
    Ok(())
}

/// The sky's sampling as the plan's `atmosphere.*` parameters set it (defaults where a
/// graph leaves one out).
pub fn sky_sampling(params: &std::collections::BTreeMap<String, f64>) -> Sampling {
    let default = Sampling::default();
    let get = |name: &str, or: f64| params.get(name).copied().unwrap_or(or);
    Sampling {
        extra_orders: get("atmosphere.orders", f64::from(default.extra_orders)) as u32,
        sky_samples: get("atmosphere.sky_samples", f64::from(default.sky_samples)) as u32,
        aerial_depth: get("atmosphere.aerial_depth", default.aerial_depth),
        brute_samples: get("atmosphere.brute_samples", f64::from(default.brute_samples)) as u32,
    }
}

/// Writes the `atmosphere` and `sun` blocks where some pass binds them: the scene's planet
/// and its sun along the first light, or zeros for a scene of homogeneous medium (whose plan
/// draws no sky).
pub fn set_atmosphere_block(ex: &mut Executor, scene: &Scene) -> Result<(), ExecError> {
    let (planet, sun) = (ex.uniform_size("atmosphere"), ex.uniform_size("sun"));
    if planet.is_none() && sun.is_none() {
        return Ok(());
    }
    let (block, sun_block) = atmosphere_uniforms(scene, &sky_sampling(&ex.plan().params))
        .unwrap_or_else(|| Ok((AtmosphereUniform::zeroed(), SunUniform::zeroed())))
        .map_err(|message| ExecError::UniformBinding(format!("atmosphere: {message}")))?;
    if planet.is_some() {
        ex.set_uniform("atmosphere", &block)?;
    }
    if sun.is_some() {
        ex.set_uniform("sun", &sun_block)?;
    }
    Ok(())
}

/// The sun's cascades as the plan's `cascades`, `cascade.first` and `shadow.size` set them.
pub fn cascade_settings(params: &std::collections::BTreeMap<String, f64>) -> CascadeSettings {
    let default = CascadeSettings::default();
    let get = |name: &str, or: u32| params.get(name).map_or(or, |&v| v as u32);
    CascadeSettings {
        count: get("cascades", default.count),
        first: get("cascade.first", default.first),
        size: get("shadow.size", default.size),
        ..default
    }
}

/// Writes the `cascades` block where some pass binds it: the sun's cascades fitted to the
/// scene's camera, or zeros for a scene whose first light is not directional.
pub fn set_cascades_block(
    ex: &mut Executor,
    scene: &Scene,
    screen: [u32; 2],
) -> Result<(), ExecError> {
    if ex.uniform_size("cascades").is_none() {
        return Ok(());
    }
    let settings = cascade_settings(&ex.plan().params);
    let block = cascades_uniform_of(scene, screen, &settings)
        .map_err(|message| ExecError::UniformBinding(format!("cascades: {message}")))?
        .unwrap_or_else(CascadesUniform::zeroed);
    ex.set_uniform("cascades", &block)
}

/// Sets every scene uniform block some pass of the executor's plan binds (`camera`, `light`,
/// `medium`, `surfaces`, `atmosphere`, `cascades`) and, when the plan imports `primitives`, creates and imports the
/// primitive storage buffer.
pub fn bind_scene(
    ex: &mut Executor,
    gpu: &Gpu,
    scene: &Scene,
    screen: [u32; 2],
) -> Result<(), ExecError> {
    if ex.uniform_size("camera").is_some() {
        ex.set_uniform("camera", &camera_uniform(scene, screen))?;
    }
    set_light_blocks(ex, scene)?;
    if ex.uniform_size("medium").is_some() {
        ex.set_uniform("medium", &medium_uniform(scene))?;
    }
    set_atmosphere_block(ex, scene)?;
    set_cascades_block(ex, scene, screen)?;
    if ex.uniform_size("surfaces").is_some() {
        ex.set_uniform("surfaces", &surfaces_uniform(scene))?;
    }
    let imports_primitives = ex
        .plan()
        .resources
        .iter()
        .any(|r| r.name == "primitives" && r.role == Role::Import);
    if imports_primitives {
        let buffer = gpu
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("primitives"),
                contents: bytemuck::cast_slice(&primitives_gpu(scene)),
                usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
            });
        ex.import_buffer("primitives", buffer)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn scene(name: &str) -> Scene {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../graphs/scenes")
            .join(format!("{name}.ron"));
        epigraph_scene::load(&path).unwrap_or_else(|e| panic!("{e}"))
    }

    /// What `scene_params` takes from the scene, less what overrides may change, is the
    /// list the hosts show as facts.
    #[test]
    fn the_scene_decided_list_is_what_the_scene_sets() {
        let s = scene("atrium");
        let set = scene_params(&s, [64, 36], ParamSet::default());
        let mut from_scene: Vec<String> = graph_params(&s)
            .into_keys()
            .filter(|n| !NOT_GRAPH_PARAMS.contains(&n.as_str()))
            .filter(|n| !OVERRIDABLE.contains(&n.as_str()))
            .chain(["scene_meshes".to_owned()])
            .collect();
        from_scene.sort();
        let mut listed: Vec<&str> = SCENE_DECIDED.to_vec();
        listed.sort_unstable();
        assert_eq!(from_scene, listed);
        // One light's count and masks are left to the graph's defaults; three lights set them.
        let three = scene_params(&scene("three_lights"), [64, 36], ParamSet::default());
        for name in SCENE_DECIDED {
            let mask = name.starts_with("lights") || name == "atmosphere";
            assert_eq!(set.get(name).is_some(), !mask, "{name}");
            let lights = name.starts_with("lights");
            assert!(!lights || three.get(name).is_some(), "{name}");
        }
        assert_eq!(three.get("lights"), Some(3.0));
        assert_eq!(three.get("atmosphere"), None, "a homogeneous medium");
    }

    #[test]
    fn scene_meshes_follow_the_scene() {
        let meshes = |v: f64| ParamSet::default().with("scene_meshes", v);
        let atrium = scene("atrium");
        assert!(check_scene_overrides(&atrium, &meshes(1.0)).is_ok());
        let err = check_scene_overrides(&atrium, &meshes(0.0))
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("`scene_meshes` is set by the scene (to 1: whether it brings meshes)"),
            "{err}"
        );
        let colonnade = scene("spot_colonnade");
        assert!(check_scene_overrides(&colonnade, &meshes(1.0)).is_err());
        assert!(check_scene_overrides(&colonnade, &meshes(0.0)).is_ok());
    }
}
