//! The scene's lights as the overlay and the script's log name them, and which rendered
//! light each pass of the frame belongs to (for the per-light GPU time).

use epigraph_frame::stages::light_copy_of;
use epigraph_scene::light::Light;
use epigraph_scene::Scene;

/// The light's colour for a swatch: its radiance scaled to a brightest channel of 1,
/// sRGB-encoded (black for a dark light).
pub fn swatch(light: &Light) -> [u8; 3] {
    let peak = light.radiance.max_element();
    let scaled = if peak > 0.0 {
        light.radiance / peak
    } else {
        light.radiance * 0.0
    };
    scaled
        .to_array()
        .map(|c| (c.clamp(0.0, 1.0).powf(1.0 / 2.2) * 255.0).round() as u8)
}

/// Where a point or spot light is, or where a directional one travels, as the script's log
/// writes it: `at [x, y, z]` or `towards [x, y, z]` (shortest round-trip decimals).
pub fn whereabouts(light: &Light) -> String {
    match light.kind.position() {
        Some(p) => format!("at {:?}", p.to_array()),
        None => format!("towards {:?}", light.kind.axis().to_array()),
    }
}

/// Every light of the scene the frame shows, one clause each: `light 0 directional
/// towards [..]; light 1 point at [..]`.
pub fn lights_line(scene: &Scene) -> String {
    scene
        .lights()
        .enumerate()
        .map(|(k, l)| format!("light {k} {} {}", l.kind.name(), whereabouts(l)))
        .collect::<Vec<_>>()
        .join("; ")
}

/// The rendered light (its index among the lights the frame renders) a pass of the frame
/// graph belongs to: its copy's light ([`light_copy_of`]), 0 for every other pass (the first
/// rendered light's passes are the frame's own, the shared ones among them: point-light
/// table, tonemap).
pub fn rendered_light_of(pass: &str) -> usize {
    light_copy_of(pass).unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use epigraph_scene::light::LightKind;
    use glam::DVec3;

    #[test]
    fn passes_belong_to_the_light_their_prefix_names() {
        assert_eq!(rendered_light_of("shadow_map"), 0);
        assert_eq!(rendered_light_of("scatter/ray_march_point_trees"), 0);
        assert_eq!(rendered_light_of("light_color_mip_3"), 0);
        assert_eq!(rendered_light_of("tonemap"), 0);
        assert_eq!(rendered_light_of("light_1/shadow_map"), 1);
        assert_eq!(rendered_light_of("light_12/camera_light"), 12);
        assert_eq!(rendered_light_of("light_2_scatter/add_epipolar"), 2);
        assert_eq!(rendered_light_of("light_2_scatter/scatter/unwarp"), 2);
        assert_eq!(rendered_light_of("light_2_other/x"), 0);
        assert_eq!(rendered_light_of("light_/x"), 0);
    }

    #[test]
    fn a_swatch_is_the_colour_at_full_brightness() {
        let light = Light {
            kind: LightKind::Point {
                position: DVec3::ZERO,
                target: DVec3::NEG_Z,
                shadow_fov: 1.0,
            },
            radiance: DVec3::new(40.0, 22.0, 0.0),
            near: 0.1,
            far: 10.0,
            casts_shadows: true,
        };
        assert_eq!(swatch(&light), [255, 194, 0]);
        assert_eq!(light.kind.name(), "point");
        assert_eq!(whereabouts(&light), "at [0.0, 0.0, 0.0]");
        let dark = Light {
            radiance: DVec3::ZERO,
            ..light
        };
        assert_eq!(swatch(&dark), [0, 0, 0]);
    }
}
