//! The sky from the tables against the f64 quadrature of `epigraph_atmosphere::reference`,
//! which shares no code with them, over the visible dome seen from 2 m above Earth's ground
//! (a 256 x 144 lat-long image: azimuth from the sun across, elevation 0 to 90 degrees down
//! the rows) at sun zenith angles 0, 45, 80, 90 and 95 degrees: single scattering with the
//! median relative error at most 1% and the 99th percentile at most 3%; and with the tables'
//! second order against the reference's two orders, the median within 3%.
//!
//! The dome is mirror-symmetric about the sun's azimuth: texel i and 255 - i share a
//! direction's reflection, so the reference computes half of it, on every core.

#[allow(dead_code)] // the closed-form tests' helpers
mod atmosphere_support;

use atmosphere_support::{camera, executor_with, read, run_from};
use epigraph_atmosphere::reference::{dome_direction, sky_radiance};
use epigraph_atmosphere::{Atmosphere, Sampling};
use epigraph_graph::ParamSet;
use epigraph_resources::Readback;
use glam::DVec3;

const GRAPH: &str = "crates/frame/tests/graphs/atmosphere_tables.ron";
/// The camera's height above the ground, metres.
const EYE: f64 = 2.0;

/// The sun at `zenith` degrees, in the x-y plane.
fn sun(zenith: f64) -> DVec3 {
    let z = zenith.to_radians();
    DVec3::new(z.sin(), z.cos(), 0.0)
}

/// The tables' dome (w x h) for the sun at `zenith` degrees, with `extra_orders` orders past
/// the first.
fn gpu_dome(earth: &Atmosphere, zenith: f64, extra_orders: u32, [w, h]: [u32; 2]) -> Readback {
    let params = ParamSet::default()
        .with("dome.w", f64::from(w))
        .with("dome.h", f64::from(h));
    let mut ex = executor_with(GRAPH, &params);
    let sampling = Sampling {
        extra_orders,
        ..Sampling::default()
    };
    let eye = DVec3::new(0.0, EYE, 0.0);
    run_from(
        &mut ex,
        earth,
        &sampling,
        sun(zenith),
        &camera(eye, eye + DVec3::X),
    );
    read(&ex, "dome")
}

/// Per texel of the dome, the largest relative error over r, g and b against the reference
/// with `orders` scattering events, its mirror half reused.
fn relative_errors(earth: &Atmosphere, dome: &Readback, zenith: f64, orders: u32) -> Vec<f64> {
    let (w, h) = (dome.width, dome.height);
    let position = DVec3::new(0.0, earth.ground_radius + EYE, 0.0);
    let s = sun(zenith);
    let texel = |i: u32, j: u32| {
        let k = ((j * w + i) * dome.channels) as usize;
        DVec3::new(
            f64::from(dome.data[k]),
            f64::from(dome.data[k + 1]),
            f64::from(dome.data[k + 2]),
        )
    };
    let rows: Vec<u32> = (0..h).collect();
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get());
    let chunks: Vec<&[u32]> = rows.chunks(rows.len().div_ceil(threads)).collect();
    std::thread::scope(|scope| {
        let handles: Vec<_> = chunks
            .into_iter()
            .map(|chunk| {
                scope.spawn(move || {
                    let mut errors = Vec::new();
                    for &j in chunk {
                        for i in 0..w.div_ceil(2) {
                            let dir = dome_direction(position, s, i, j, w, h);
                            let want = sky_radiance(earth, position, dir, s, orders);
                            for got in [texel(i, j), texel(w - 1 - i, j)] {
                                let e = (got - want).abs() / want.max(DVec3::splat(1e-30));
                                errors.push(e.max_element());
                            }
                        }
                    }
                    errors
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|t| t.join().expect("a reference thread"))
            .collect()
    })
}

fn quantile(errors: &mut [f64], q: f64) -> f64 {
    errors.sort_by(f64::total_cmp);
    let n = errors.len();
    errors[((q * n as f64).ceil() as usize).clamp(1, n) - 1]
}

#[test]
fn single_scattering_from_the_tables_matches_the_quadrature_over_the_dome() {
    let mut earth = Atmosphere::earth();
    earth.sun_irradiance = DVec3::splat(1.0);
    let mut failures = Vec::new();
    for zenith in [0.0, 45.0, 80.0, 90.0, 95.0] {
        let dome = gpu_dome(&earth, zenith, 0, [256, 144]);
        let mut errors = relative_errors(&earth, &dome, zenith, 1);
        let (median, p99) = (quantile(&mut errors, 0.5), quantile(&mut errors, 0.99));
        println!(
            "sun zenith {zenith:>4} deg: median {:.3}%, p99 {:.3}%, worst {:.3}%",
            median * 100.0,
            p99 * 100.0,
            quantile(&mut errors, 1.0) * 100.0
        );
        if median > 0.01 || p99 > 0.03 {
            failures.push(format!("{zenith} deg: median {median:.4}, p99 {p99:.4}"));
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

#[test]
fn the_tables_second_order_matches_the_quadratures_two_orders() {
    let mut earth = Atmosphere::earth();
    earth.sun_irradiance = DVec3::splat(1.0);
    let mut failures = Vec::new();
    // A coarse dome: the reference's second order integrates the sphere at every step.
    for zenith in [0.0, 45.0, 80.0] {
        let dome = gpu_dome(&earth, zenith, 1, [16, 8]);
        let mut errors = relative_errors(&earth, &dome, zenith, 2);
        let median = quantile(&mut errors, 0.5);
        println!(
            "two orders, sun zenith {zenith:>4} deg: median {:.3}%, p99 {:.3}%",
            median * 100.0,
            quantile(&mut errors, 0.99) * 100.0
        );
        if median > 0.03 {
            failures.push(format!("{zenith} deg: median {median:.4}"));
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}
