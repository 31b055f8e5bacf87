//! Memory of several shadowed lights at high quality, 1280 x 720, asserted to the byte: the
//! technique's transients stay those of one light (each further light's copy of the pass set
//! aliases the one before), and what grows with the light count is only each light's shadow
//! map. No GPU: the plans are compiled alone.

mod plan_support;

use epigraph_frame::{FrameSpec, Variant};
use epigraph_graph::accounting::Accounting;
use epigraph_graph::plan::Plan;
use epigraph_graph::ParamSet;
use epigraph_scene::Scene;
use plan_support::{root, scene};

/// The three-light room with `count` lights (lamp, spot, sun, then the spot turned about the
/// vertical axis for every light past the third, each a light of its own that reaches the
/// view).
fn with_lights(count: usize) -> Scene {
    let base = scene("three_lights");
    // The lamp first, so every count has a point light and so the one point-light table.
    let mut lights = vec![*base.light_at(1), *base.light_at(2), *base.light_at(0)];
    let spot = lights[1];
    while lights.len() < count {
        let mut next = spot;
        let turn = 0.15 * lights.len() as f64;
        if let epigraph_scene::light::LightKind::Spot {
            target, position, ..
        } = &mut next.kind
        {
            let d = *target - *position;
            let (s, c) = turn.sin_cos();
            *target = *position + glam::DVec3::new(c * d.x + s * d.z, d.y, -s * d.x + c * d.z);
        }
        lights.push(next);
    }
    lights.truncate(count);
    let mut s = base;
    s.light = lights[0];
    s.more_lights = lights[1..].to_vec();
    s
}

fn plan(count: usize) -> Plan {
    let variant = Variant::by_name("epipolar").unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    spec.params = ParamSet::profile(&root().join("graphs/profiles.ron"), "high_quality")
        .unwrap_or_else(|e| panic!("{e}"))
        .with("screen.w", 1280.0)
        .with("screen.h", 720.0);
    spec.compile(&with_lights(count))
        .unwrap_or_else(|e| panic!("{count} lights: {e}"))
}

#[test]
fn further_lights_add_their_shadow_maps_alone() {
    let rule = Accounting::slides();
    let one = plan(1);
    let technique = rule.technique(&one);
    let shadow = u64::from(one.params["shadow.size"] as u32).pow(2) * 4;
    let screen_rgba16f = 1280 * 720 * 8;
    for count in [2usize, 4, 8] {
        let p = plan(count);
        assert_eq!(p.params["lights"], count as f64);
        let t = rule.technique(&p);
        assert_eq!(
            t.allocated_bytes, technique.allocated_bytes,
            "{count} lights: the technique's transients"
        );
        let grown = p.memory.allocated_bytes - one.memory.allocated_bytes;
        println!(
            "{count} lights: {} bytes allocated, {grown} more than one light",
            p.memory.allocated_bytes
        );
        // Each further light's shadow map, and once the black radiance the further lights
        // scatter against and the further light's inscattering alive at a time.
        let expected = (count as u64 - 1) * shadow + 2 * screen_rgba16f;
        assert_eq!(grown, expected, "{count} lights");
    }
}
