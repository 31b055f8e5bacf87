use super::*;
use std::path::Path;

const ASPECT: f64 = 16.0 / 9.0;
const AZIMUTH_DEG: f64 = 40.0;

fn camera_looking(forward: DVec3, position: DVec3) -> Camera {
    // The up hint must not be parallel to the view direction.
    let up = if forward.y.abs() > 0.99 {
        DVec3::Z
    } else {
        DVec3::Y
    };
    Camera {
        position,
        target: position + forward * 10.0,
        up,
        fov_y: 60f64.to_radians(),
        near: 0.1,
        far: 400.0,
    }
}

/// Unit direction sunlight travels for a sun `elevation_deg` above the horizon.
fn sun(elevation_deg: f64) -> DVec3 {
    let (e, a) = (elevation_deg.to_radians(), AZIMUTH_DEG.to_radians());
    -(DVec3::new(a.cos(), 0.0, a.sin()) * e.cos() + DVec3::Y * e.sin())
}

/// Looking along the sun, against it, sideways (horizontal) and straight down.
fn forwards(dir: DVec3) -> [DVec3; 4] {
    let a = AZIMUTH_DEG.to_radians();
    [dir, -dir, DVec3::new(-a.sin(), 0.0, a.cos()), DVec3::NEG_Y]
}

/// Every sun elevation (3, 30, 90 degrees) times every view of [`forwards`] times a wide
/// lens (the sphere's centre clamps to the slice's far plane) and a narrow one (it does not):
/// a label, the camera and the light direction.
fn views() -> Vec<(String, Camera, DVec3)> {
    let mut out = Vec::new();
    for elevation in [3.0, 30.0, 90.0] {
        let dir = sun(elevation);
        for forward in forwards(dir) {
            for fov in [60f64, 20.0] {
                let mut cam = camera_looking(forward.normalize(), DVec3::new(3.0, 2.0, -7.0));
                cam.fov_y = fov.to_radians();
                out.push((
                    format!("sun {elevation} forward {forward} fov {fov}"),
                    cam,
                    dir,
                ));
            }
        }
    }
    out
}

fn settings_list() -> [CascadeSettings; 2] {
    [
        CascadeSettings::default(),
        CascadeSettings {
            count: 3,
            first: 1,
            size: 512,
            lambda: 0.5,
            reach: 100.0,
            caster_margin: 30.0,
        },
    ]
}

/// Frustum corners at view depth `z`, found from the camera's own inverse projection.
fn corners_at(camera: &Camera, z: f64) -> Vec<DVec3> {
    let inv = camera.view_projection(ASPECT).inverse();
    let forward = camera.forward();
    [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)]
        .into_iter()
        .map(|(x, y)| {
            let d = inv.project_point3(DVec3::new(x, y, 0.5)) - camera.position;
            camera.position + d * (z / d.dot(forward))
        })
        .collect()
}

fn inside_box(ndc: DVec3) -> bool {
    ndc.x.abs() <= 1.0 && ndc.y.abs() <= 1.0 && (0.0..=1.0).contains(&ndc.z)
}

#[test]
fn split_depths_follow_the_blend_and_hit_both_ends() {
    let z = split_depths(1.0, 1000.0, 4, 0.95);
    assert_eq!(z.len(), 5);
    assert_eq!(z[0], 1.0);
    assert_eq!(z[4], 1000.0);
    let by_hand = 0.95 * 1000f64.sqrt() + 0.05 * (1.0 + 999.0 * 0.5);
    assert!((z[2] - by_hand).abs() < 1e-9, "{} vs {by_hand}", z[2]);
    assert!(z.windows(2).all(|w| w[0] < w[1]), "{z:?}");
    let uniform = split_depths(1.0, 1000.0, 4, 0.0);
    for (i, v) in uniform.iter().enumerate() {
        let want = 1.0 + 999.0 * i as f64 / 4.0;
        assert!((v - want).abs() < 1e-9, "uniform {i}: {v} vs {want}");
    }
    let log = split_depths(1.0, 1000.0, 4, 1.0);
    for (i, v) in log.iter().enumerate() {
        let want = 1000f64.powf(i as f64 / 4.0);
        assert!((v - want).abs() < 1e-9, "log {i}: {v} vs {want}");
    }
}

#[test]
fn slice_corners_match_the_cameras_frustum() {
    let cam = camera_looking(DVec3::new(0.3, -0.2, -1.0).normalize(), DVec3::ONE);
    let got = slice_corners(&cam, ASPECT, 2.0, 9.0);
    let want: Vec<DVec3> = corners_at(&cam, 2.0)
        .into_iter()
        .chain(corners_at(&cam, 9.0))
        .collect();
    for (g, w) in got.iter().zip(&want) {
        assert!((*g - *w).length() < 1e-9, "{g} vs {w}");
    }
}

#[test]
fn bounding_sphere_centre_minimises_the_radius() {
    for (near, far, spread) in [
        (1.0, 5.0, 0.7),
        (0.0, 10.0, 1.2),
        (10.0, 11.0, 0.1),
        (3.0, 30.0, 2.0),
    ] {
        let (c, r) = bounding_sphere(near, far, spread);
        let reach = |c: f64| {
            let to_near = ((c - near) * (c - near) + near * near * spread * spread).sqrt();
            let to_far = ((far - c) * (far - c) + far * far * spread * spread).sqrt();
            to_near.max(to_far)
        };
        assert!((reach(c) - r).abs() < 1e-12, "radius {r} vs {}", reach(c));
        for dc in [-1e-3, 1e-3] {
            assert!(reach(c + dc) >= r - 1e-12, "a centre {dc} off does better");
        }
    }
}

#[test]
fn every_slice_corner_lies_inside_its_cascade() {
    for (what, cam, dir) in views() {
        for settings in settings_list() {
            let list = cascades(&cam, ASPECT, dir, &settings).unwrap();
            assert_eq!(list.len(), settings.count as usize);
            for (i, c) in list.iter().enumerate() {
                let corners = corners_at(&cam, c.near)
                    .into_iter()
                    .chain(corners_at(&cam, c.far));
                for p in corners {
                    let ndc = c.view_proj.project_point3(p);
                    let what = format!("{what} cascade {i}: {p} -> {ndc}");
                    assert!(inside_box(ndc), "{what}");
                    assert!(
                        (p - c.center).length() <= c.radius,
                        "outside the sphere: {what}"
                    );
                }
            }
        }
    }
}

#[test]
fn casters_within_the_margin_towards_the_sun_stay_in_the_box() {
    let dir = sun(30.0);
    let cam = camera_looking(
        DVec3::new(1.0, -0.1, 0.2).normalize(),
        DVec3::new(-4.0, 1.5, 2.0),
    );
    for settings in settings_list() {
        for c in cascades(&cam, ASPECT, dir, &settings).unwrap() {
            let margin = if settings.caster_margin > 0.0 {
                settings.caster_margin
            } else {
                2.0 * c.radius
            };
            let depth = |p: DVec3| c.view_proj.project_point3(p).z;
            let half = depth(c.center - dir * (margin * 0.5));
            assert!(half >= 0.0, "margin / 2 towards the sun: depth {half}");
            let edge = depth(c.center - dir * (c.radius + margin * 0.99));
            assert!(edge >= 0.0, "just inside the sun-side plane: depth {edge}");
            let beyond = depth(c.center - dir * (c.radius + margin * 1.01));
            assert!(beyond < 0.0, "beyond the sun-side plane: depth {beyond}");
            let span = c.radius * 2.0 + margin;
            assert!(
                (c.depth_span - span).abs() < 1e-9 * span,
                "{} vs {span}",
                c.depth_span
            );
        }
    }
}

#[test]
fn the_camera_lies_inside_cascade_zero() {
    for (what, mut cam, dir) in views() {
        for near in [0.01, 0.5, 5.0] {
            cam.near = near;
            for settings in settings_list() {
                let c0 = cascades(&cam, ASPECT, dir, &settings).unwrap()[0];
                assert_eq!(c0.near, near);
                let ndc = c0.view_proj.project_point3(cam.position);
                assert!(inside_box(ndc), "{what} near {near}: {ndc}");
            }
        }
    }
}

#[test]
fn moving_sideways_keeps_the_texel_grid() {
    let dir = sun(30.0);
    let start = camera_looking(
        DVec3::new(0.2, -0.3, -1.0).normalize(),
        DVec3::new(1.3, 4.0, 0.7),
    );
    let settings = CascadeSettings::default();
    let first = cascades(&start, ASPECT, dir, &settings).unwrap();
    // The light view's x axis is perpendicular to the light.
    let side = light_view(dir).inverse().transform_vector3(DVec3::X);
    assert!(side.dot(dir).abs() < 1e-12);
    let step = side * (0.3 * first[0].texel);
    let fixed = first[0].center + DVec3::new(0.37, -0.21, 0.11);
    let texel_ndc = 2.0 / f64::from(settings.size);
    let ndc0: Vec<DVec3> = first
        .iter()
        .map(|c| c.view_proj.project_point3(fixed))
        .collect();
    let mut shifted = false;
    for k in 1..=12 {
        let mut cam = start;
        cam.position += step * f64::from(k);
        cam.target += step * f64::from(k);
        for (i, c) in cascades(&cam, ASPECT, dir, &settings)
            .unwrap()
            .iter()
            .enumerate()
        {
            assert_eq!(
                c.radius, first[i].radius,
                "cascade {i} radius after {k} steps"
            );
            let ndc = c.view_proj.project_point3(fixed);
            for (axis, d) in [("x", ndc.x - ndc0[i].x), ("y", ndc.y - ndc0[i].y)] {
                let texels = d / texel_ndc;
                assert!(
                    (texels - texels.round()).abs() < 1e-6,
                    "cascade {i} step {k}: NDC {axis} moved {texels} texels"
                );
                shifted |= i == 0 && texels.round() != 0.0;
            }
        }
    }
    assert!(shifted, "3.6 texels of travel never moved cascade 0's grid");
}

#[test]
fn bad_settings_name_the_bad_value() {
    let cam = camera_looking(DVec3::NEG_Z, DVec3::ZERO);
    let dir = sun(30.0);
    let err = |s: CascadeSettings| cascades(&cam, ASPECT, dir, &s).unwrap_err();
    let base = CascadeSettings::default();
    let cases = [
        (CascadeSettings { count: 0, ..base }, "count 0"),
        (CascadeSettings { count: 9, ..base }, "count 9"),
        (
            CascadeSettings {
                count: 3,
                first: 3,
                ..base
            },
            "first cascade 3",
        ),
        (CascadeSettings { first: 7, ..base }, "first cascade 7"),
        (CascadeSettings { size: 0, ..base }, "size 0"),
        (
            CascadeSettings {
                lambda: 1.5,
                ..base
            },
            "lambda 1.5",
        ),
        (
            CascadeSettings {
                reach: 0.05,
                ..base
            },
            "reach 0.05",
        ),
        (
            CascadeSettings {
                caster_margin: -1.0,
                ..base
            },
            "margin -1",
        ),
    ];
    for (s, want) in cases {
        let e = err(s);
        assert!(e.contains(want), "{e:?} does not name {want:?}");
    }
    let c = cascades(&cam, ASPECT, dir, &base).unwrap();
    let e = cascades_uniform(&c, 4, 1024).unwrap_err();
    assert!(e.contains("first cascade 4"), "{e}");
    let e = cascades_uniform(&[], 0, 1024).unwrap_err();
    assert!(e.contains("count 0"), "{e}");
}

const SCENE: &str = r#"(
    camera: (position: (0.0, 1.0, 8.0), target: (0.0, 2.0, 0.0), fov_y_degrees: 60.0, near: 0.1, far: 30.0),
    light: LIGHT,
    medium: (rayleigh: (0.01, 0.02, 0.04), mie: 0.03, mie_phase: Isotropic),
    shadow: (size: 256),
)"#;

#[test]
fn scene_uniform_fills_the_used_cascades_and_zeroes_the_rest() {
    let sun = "Directional(direction: (0.3, -0.6, -1.0), irradiance: 5.0, \
               shadow_center: (0.0, 0.0, 0.0), shadow_extent: 40.0)";
    let scene = crate::parse(Path::new("sun.ron"), &SCENE.replace("LIGHT", sun)).unwrap();
    let settings = CascadeSettings {
        count: 3,
        first: 1,
        size: 512,
        ..CascadeSettings::default()
    };
    let u = cascades_uniform_of(&scene, [640, 360], &settings)
        .unwrap()
        .expect("a directional light");
    assert_eq!(u.counts, [3, 1, 512, 0]);
    let LightKind::Directional { direction, .. } = scene.light.kind else {
        unreachable!()
    };
    let list = cascades(&scene.camera, 640.0 / 360.0, direction, &settings).unwrap();
    for (i, c) in list.iter().enumerate() {
        assert_eq!(
            u.world_to_shadow[i],
            c.view_proj.as_mat4().to_cols_array_2d()
        );
        assert_eq!(
            u.ranges[i],
            [
                c.near as f32,
                c.far as f32,
                c.texel as f32,
                c.depth_span as f32
            ]
        );
    }
    assert_eq!(u.ranges[0][0], 0.1);
    assert_eq!(u.ranges[2][1], 30.0);
    for i in 3..MAX_CASCADES {
        assert_eq!(u.world_to_shadow[i], [[0.0; 4]; 4]);
        assert_eq!(u.ranges[i], [0.0; 4]);
    }

    let spot = "Spot(position: (-2.0, 5.0, -1.0), target: (1.0, 0.0, 2.0), \
                cone_half_angle_degrees: 25.0, intensity: 300.0)";
    let scene = crate::parse(Path::new("spot.ron"), &SCENE.replace("LIGHT", spot)).unwrap();
    assert!(cascades_uniform_of(&scene, [640, 360], &settings)
        .unwrap()
        .is_none());
}
