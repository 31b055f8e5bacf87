//! Spot-light frames (a point light inside a cone, through the point-light table) against
//! adaptive quadrature of the same integral, unshadowed and with an occluder, with and
//! without min/max trees.

use crate::closed_form::{frame_error, medium, pixel_ray, render_with, Setup, SHADOW, TABLE, W};
use epigraph_passes_scatter::epipolar::min_max_tree::{pcf, pcf_footprint};
use epigraph_passes_scatter::point::{inscatter_quadrature, inscatter_segments, RayGeometry};
use epigraph_passes_scatter::table::PointLightTable;
use epigraph_scene::medium::Medium;
use epigraph_scene::uniforms::LightUniform;
use glam::{DVec3, Mat4, UVec4, Vec3, Vec4};

/// A spot light above the view (apex (0, 9, -12), off screen, pointing down, 30 degree
/// half-angle): the epipole is off screen, so no pixel sits at the apex's singular glow.
fn spot_light() -> LightUniform {
    let position = Vec3::new(0.0, 9.0, -12.0);
    let axis = Vec3::NEG_Y;
    let half = std::f32::consts::FRAC_PI_6;
    let view = Mat4::look_to_rh(position, axis, Vec3::Z);
    let proj = Mat4::perspective_rh(2.0 * half, 1.0, 0.5, 50.0);
    LightUniform {
        view_proj: proj * view,
        view,
        inv_view_proj: (proj * view).inverse(),
        position: position.extend(1.0),
        direction: axis.extend(half.cos()),
        radiance: Vec4::new(40.0, 40.0, 40.0, SHADOW as f32),
        params: Vec4::new(0.5, 50.0, 1.0 / SHADOW as f32, 60.0),
        kind: UVec4::new(1, 0, 0, 0),
        frustum: Vec4::new(half.tan(), 0.0, 0.0, 0.0),
    }
}

/// Apex, axis and cosine of the half-angle of a spot light block, in f64.
fn spot_cone(light: &LightUniform) -> (DVec3, DVec3, f64) {
    (
        light.position.truncate().as_dvec3(),
        light.direction.truncate().as_dvec3(),
        light.direction.w as f64,
    )
}

/// The CPU point-light table over the light's range and its RGBA texels.
fn spot_table(m: &Medium, light: &LightUniform) -> (PointLightTable, Vec<f32>) {
    let table = PointLightTable::build(m, light.params.w as f64, TABLE as usize);
    let texels = table
        .texels
        .iter()
        .flat_map(|g| [g.x as f32, g.y as f32, g.z as f32, 1.0])
        .collect();
    (table, texels)
}

#[test]
fn unshadowed_spot_frame_matches_quadrature_inside_the_cone() {
    let m = medium();
    let light = spot_light();
    let (apex, axis, cos_half) = spot_cone(&light);
    let (table, texels) = spot_table(&m, &light);
    let inside = |p: DVec3| {
        let w = p - apex;
        w.dot(axis) >= w.length() * cos_half
    };
    let reference = |x, y| {
        let (v, length) = pixel_ray(x, y);
        // Where the ray crosses the cone, found by scanning and bisection.
        let steps = 2000;
        let mut breaks = Vec::new();
        for i in 0..steps {
            let (mut a, mut b) = (
                length * i as f64 / steps as f64,
                length * (i + 1) as f64 / steps as f64,
            );
            if inside(v * a) != inside(v * b) {
                for _ in 0..50 {
                    let mid = 0.5 * (a + b);
                    if inside(v * mid) == inside(v * a) {
                        a = mid;
                    } else {
                        b = mid;
                    }
                }
                breaks.push(0.5 * (a + b));
            }
        }
        let intensity = light.radiance.truncate().as_dvec3();
        let exact = {
            let lit = |p: DVec3| if inside(p) { DVec3::ONE } else { DVec3::ZERO };
            inscatter_quadrature(
                &m,
                intensity,
                apex,
                DVec3::ZERO,
                v,
                length,
                lit,
                &breaks,
                1e-7,
            )
        };
        // The same lit interval through the table as the kernels sample it.
        let mut ends = vec![0.0];
        ends.extend(&breaks);
        ends.push(length);
        let segments: Vec<(f64, f64)> = ends
            .windows(2)
            .filter(|w| inside(v * (0.5 * (w[0] + w[1]))))
            .map(|w| (w[0], w[1]))
            .collect();
        let geometry = RayGeometry::new(DVec3::ZERO, v, apex);
        let tabled = inscatter_segments(&m, intensity, geometry, &segments, |h, a| {
            table.sample(h, a)
        });
        (exact, tabled)
    };
    let (mut table_err, mut exact_err) = (Vec::new(), Vec::new());
    for use_trees in [false, true] {
        // The default 16-sample step: near the light the inscattering is interpolated as
        // r times its value (1 / r fall-off), which took this frame from 27% to 5%.
        let frame = render_with(&Setup {
            use_trees,
            initial_step: 16,
            light,
            shadow_depths: vec![1.0; (SHADOW * SHADOW) as usize],
            table: Some(texels.clone()),
            glass: None,
            thin_column: None,
        });
        table_err.push(frame_error(&frame, |x, y| reference(x, y).1));
        exact_err.push(frame_error(&frame, |x, y| reference(x, y).0));
    }
    println!("spot (plain, trees): against the same table {table_err:.2?}, against quadrature {exact_err:.2?}");
    assert!(table_err.iter().all(|e| *e < 6e-2), "{table_err:?}");
    assert!(exact_err.iter().all(|e| *e < 8e-2), "{exact_err:?}");
}

#[test]
fn shadowed_spot_frame_matches_quadrature_with_and_without_trees() {
    let m = medium();
    let light = spot_light();
    let (apex, axis, cos_half) = spot_cone(&light);
    let light_vp = light.view_proj.as_dmat4();
    let (_, texels) = spot_table(&m, &light);
    // An occluder across the middle of the map, 3 units below the apex: a dark column.
    let occluder_depth = {
        let c = light_vp * (apex + axis * 3.0).extend(1.0);
        (c.z / c.w) as f32
    };
    let shadow: Vec<f32> = (0..SHADOW * SHADOW)
        .map(|i| {
            let x = i % SHADOW;
            if (26..38).contains(&x) {
                occluder_depth
            } else {
                1.0
            }
        })
        .collect();
    let visibility = |p: DVec3| {
        let w = p - apex;
        if w.dot(axis) < w.length() * cos_half {
            return DVec3::ZERO;
        }
        let c = light_vp * p.extend(1.0);
        let uv = glam::Vec2::new(
            (c.x / c.w * 0.5 + 0.5) as f32,
            (0.5 - c.y / c.w * 0.5) as f32,
        );
        let (d, wts) = pcf_footprint(&shadow, SHADOW, uv);
        DVec3::splat(pcf(&d, &wts, (c.z / c.w) as f32) as f64)
    };
    let reference = |x, y| {
        let (v, length) = pixel_ray(x, y);
        let intensity = light.radiance.truncate().as_dvec3();
        inscatter_quadrature(
            &m,
            intensity,
            apex,
            DVec3::ZERO,
            v,
            length,
            visibility,
            &[],
            1e-6,
        )
    };
    let mut frames = Vec::new();
    for use_trees in [false, true] {
        frames.push(render_with(&Setup {
            use_trees,
            initial_step: 16,
            light,
            shadow_depths: shadow.clone(),
            table: Some(texels.clone()),
            glass: None,
            thin_column: None,
        }));
    }
    let plain = frame_error(&frames[0], reference);
    let trees = frame_error(&frames[1], reference);
    let between = frame_error(&frames[1], |x, y| {
        let i = ((y * W + x) * 4) as usize;
        DVec3::new(
            frames[0][i] as f64,
            frames[0][i + 1] as f64,
            frames[0][i + 2] as f64,
        )
    });
    println!(
        "shadowed spot: plain {plain:.2e}, trees {trees:.2e} of the peak; between {between:.2e}"
    );
    // At the default 16-sample step, with the apex just above the screen: 1.8e-1, from the
    // cone's edges, where 64 slices round a 64 x 36 screen blend lit and unlit neighbours
    // (1.1e-1 with every other sample marched). Without denser initial samples near the
    // off-screen epipole the first segments below the top border were 3.9e-1 off. Both
    // marches step the same slice texels: identical.
    assert!(plain < 2e-1 && trees < 2e-1, "{plain} {trees}");
    assert!(between < 1e-6, "{between}");
}
