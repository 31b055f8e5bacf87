//! Extreme values the loader handles: directions of any finite length, far planes beyond the
//! medium's reach, lights close to a surface, and lengths at the edge of their range, each
//! with the figures the GPU then receives.

mod support;

use epigraph_scene::limits::REACH_OPTICAL_DEPTH;
use epigraph_scene::params::graph_params;
use epigraph_scene::primitive::{cast, Shape};
use epigraph_scene::uniforms::{
    camera_uniform, light_uniform, medium_uniform, primitives_gpu, surfaces_uniform,
};
use epigraph_scene::Scene;
use glam::{DVec3, Vec4};
use support::{good_with, scene, SPOT, SUN};

const SCREEN: [u32; 2] = [32, 18];

/// Every float of every uniform block and primitive the frame uploads.
fn gpu_floats(s: &Scene) -> Vec<f32> {
    let mut floats: Vec<f32> = Vec::new();
    floats.extend_from_slice(bytemuck::cast_slice(&[camera_uniform(s, SCREEN)]));
    floats.extend_from_slice(bytemuck::cast_slice(&[light_uniform(s)]));
    floats.extend_from_slice(bytemuck::cast_slice(&[medium_uniform(s)]));
    floats.extend_from_slice(bytemuck::cast_slice(&[surfaces_uniform(s)]));
    floats.extend_from_slice(bytemuck::cast_slice(&primitives_gpu(s)));
    floats
}

fn assert_gpu_finite(s: &Scene) {
    let floats = gpu_floats(s);
    let bad = floats.iter().filter(|f| !f.is_finite()).count();
    assert_eq!(
        bad,
        0,
        "{bad} of {} uploaded floats are not finite",
        floats.len()
    );
}

#[test]
fn a_direction_of_any_finite_length_is_its_exact_unit_vector() {
    let sun = |direction: &str| {
        let src = good_with(&[(SPOT, SUN), ("direction: (0.3, -1.0, 0.2)", direction)]);
        scene(&src).light.kind.axis()
    };
    // Squaring 1e155 overflows f64; scaled by the largest component first, it is exact.
    assert_eq!(sun("direction: (0.0, -1e155, 0.0)"), DVec3::NEG_Y);
    assert_eq!(sun("direction: (0.0, -1e-300, 0.0)"), DVec3::NEG_Y);
    let tilted = sun("direction: (3e200, -4e200, 0.0)");
    assert!(
        (tilted - DVec3::new(0.6, -0.8, 0.0)).length() < 1e-15,
        "{tilted}"
    );
    let src = good_with(&[
        (SPOT, SUN),
        (
            "direction: (0.3, -1.0, 0.2)",
            "direction: (0.0, -1e155, 0.0)",
        ),
    ]);
    let u = light_uniform(&scene(&src));
    assert_eq!(u.direction.truncate(), glam::Vec3::NEG_Y);
}

#[test]
fn a_plane_normal_of_1e200_keeps_its_plane() {
    let src = good_with(&[("normal: (0.0, 1.0, 0.0)", "normal: (0.0, 1e200, 0.0)")]);
    let s = scene(&src);
    let Shape::Plane { normal, offset } = s.primitives[0].shape else {
        panic!("a plane")
    };
    assert_eq!((normal, offset), (DVec3::Y, 0.0));
    // A ray down from (3, 5, 0) meets the ground 5 m below, beside the sphere.
    let (index, hit) =
        cast(&s.primitives, DVec3::new(3.0, 5.0, 0.0), DVec3::NEG_Y, 0.0).expect("the ground");
    assert_eq!((index, hit.t), (0, 5.0));
    assert_eq!(primitives_gpu(&s)[0].a, Vec4::new(0.0, 1.0, 0.0, 0.0));
    assert_gpu_finite(&s);
}

#[test]
fn a_far_plane_beyond_the_medium_s_reach_traces_to_the_reach() {
    // Extinction 0.04 per m in red, the clearest channel: the medium passes 2^-12 of the light
    // from ln(4096) / 0.04 = 207.9 m; beyond it the table (twice the range) would be too coarse
    // for a 10 m scene, and a shadow near plane of far / 4096 would clip it.
    let reach = REACH_OPTICAL_DEPTH / 0.04;
    assert!((reach - 207.944).abs() < 1e-3, "{reach}");
    for far in ["10000.0", "40000.0"] {
        let s = scene(&good_with(&[("far: 30.0", &format!("far: {far}"))]));
        assert_eq!(s.camera.far, reach, "far {far}");
        let params = graph_params(&s);
        assert_eq!(params["max_distance"], reach);
        assert_eq!(params["table_range"], 2.0 * reach);
        // The shadow map reaches the farthest traced point; the sphere's top, 3 m below the
        // light, lies inside its depth range.
        let light_to_camera = DVec3::new(0.0, 4.0, -8.0).length();
        assert!((s.light.far - (light_to_camera + reach)).abs() < 1e-9);
        assert!((s.light.near - s.light.far / 4096.0).abs() < 1e-12);
        let top = s
            .light
            .shadow_coords(DVec3::new(0.0, 2.0, 0.0))
            .expect("lit side");
        assert!(top.z > 0.0 && top.z < 1.0, "{top}");
        assert_gpu_finite(&s);
    }
    // Within reach, far stays as written.
    let s = scene(&good_with(&[("far: 30.0", "far: 200.0")]));
    assert_eq!(s.camera.far, 200.0);
}

#[test]
fn a_light_near_a_surface_starts_its_shadow_map_before_that_surface() {
    // 5 mm above the sphere's top. far / 4096 = 0.0093 m would put the top in front of the
    // near plane, out of the shadow map; the corners of the 30-degree frustum lie
    // atan(sqrt(2) tan 30) off axis, so a surface 5 mm away is at least 5 cos(that) mm deep.
    // A dimmer light keeps the sphere's radiance there within 16-bit floats.
    let src = good_with(&[
        ("position: (0.0, 5.0, 0.0)", "position: (0.0, 2.005, 0.0)"),
        ("intensity: 10.0", "intensity: 1.0"),
    ]);
    let s = scene(&src);
    let tan = 30f64.to_radians().tan();
    let cos = 1.0 / (1.0 + 2.0 * tan * tan).sqrt();
    assert!(s.light.far / 4096.0 > 0.009, "{}", s.light.far);
    assert!(
        (s.light.near - 0.005 * cos).abs() < 1e-14,
        "{}",
        s.light.near
    );
    let top = s
        .light
        .shadow_coords(DVec3::new(0.0, 2.0, 0.0))
        .expect("below");
    assert!(top.z >= 0.0, "{top}");
    assert_gpu_finite(&s);
}

#[test]
fn lengths_at_the_edge_of_their_range_upload_finite_figures() {
    // A sphere 1e15 m in radius whose top is the ground, a sun with a 1e15 m shadow box, the
    // narrowest field of view and the smallest primitive.
    let src = good_with(&[
        (SPOT, SUN),
        ("shadow_extent: 20.0", "shadow_extent: 1e15"),
        ("fov_y_degrees: 60.0", "fov_y_degrees: 0.001"),
        (
            "Sphere(center: (0.0, 1.0, 0.0), radius: 1.0,",
            "Sphere(center: (0.0, -1e15, 0.0), radius: 1e15,",
        ),
        (
            "albedo: (0.5, 0.5, 0.5)),\n    ],",
            "albedo: (0.5, 0.5, 0.5)),\n        Box(center: (0.0, 1.0, 0.0), half_size: (1e-15, 1e-15, 1e-15), albedo: (1.0, 1.0, 1.0)),\n    ],",
        ),
    ]);
    let s = scene(&src);
    assert_eq!(s.primitives.len(), 3);
    assert_eq!(s.light.far, 2e15);
    assert_gpu_finite(&s);
}
