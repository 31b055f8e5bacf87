//! The reference's radiances: the optically thin limit of single scattering, the second order
//! against the first, the aerial perspective against the sky, and the dome's directions.

use epigraph_atmosphere::reference::{
    aerial_perspective, dome_direction, sky_radiance, transmittance_between,
};
use epigraph_atmosphere::{Atmosphere, Profile};
use glam::DVec3;
use std::f64::consts::PI;

fn rayleigh_phase(c: f64) -> f64 {
    3.0 / (16.0 * PI) * (1.0 + c * c)
}

fn mie_phase(c: f64, g: f64) -> f64 {
    3.0 * (1.0 - g * g) * (1.0 + c * c)
        / (8.0 * PI * (2.0 + g * g) * (1.0 + g * g - 2.0 * g * c).powf(1.5))
}

/// A unit direction from its elevation and azimuth (degrees), y up.
fn dir(elevation_deg: f64, azimuth_deg: f64) -> DVec3 {
    let (e, a) = (elevation_deg.to_radians(), azimuth_deg.to_radians());
    DVec3::new(e.cos() * a.cos(), e.sin(), e.cos() * a.sin())
}

/// Distance from radius r along cosine mu to the sphere of radius `sphere` (the far root).
fn chord(r: f64, mu: f64, sphere: f64) -> f64 {
    -r * mu + (r * r * mu * mu - (r * r - sphere * sphere)).sqrt()
}

#[test]
fn single_scattering_in_the_optically_thin_limit() {
    let synthetic = Atmosphere::synthetic();
    let atm = Atmosphere {
        rayleigh: synthetic.rayleigh * 1e-4,
        rayleigh_profile: Profile::Constant,
        mie_scattering: synthetic.mie_scattering * 1e-4,
        mie_extinction: synthetic.mie_extinction * 1e-4,
        mie_profile: Profile::Constant,
        ..synthetic
    };
    let eye = DVec3::new(0.0, atm.ground_radius + 20_000.0, 0.0);
    for (view, sun) in [
        (dir(90.0, 0.0), dir(90.0, 0.0)),
        (dir(30.0, 10.0), dir(60.0, 0.0)),
        (dir(5.0, 170.0), dir(40.0, 0.0)),
        (dir(2.0, 0.0), dir(15.0, 0.0)),
    ] {
        let r = eye.length();
        let length = chord(r, eye.dot(view) / r, atm.top_radius);
        let c = view.dot(sun);
        let beta_p = atm.rayleigh * rayleigh_phase(c)
            + DVec3::splat(atm.mie_scattering * mie_phase(c, atm.mie_g));
        let want = atm.sun_irradiance * beta_p * length;
        let got = sky_radiance(&atm, eye, view, sun, 1);
        let off = ((got - want) / want).abs().max_element();
        assert!(off < 1e-3, "view {view}: {got} vs {want} ({off:e})");
    }
}

#[test]
fn the_second_order_adds_light_and_a_clear_atmosphere_has_none() {
    for atm in [Atmosphere::earth(), Atmosphere::synthetic()] {
        let eye = DVec3::new(0.0, atm.ground_radius + 300.0, 0.0);
        for (view, sun) in [
            (dir(60.0, 30.0), dir(45.0, 0.0)),
            (dir(3.0, 180.0), dir(10.0, 0.0)),
            (dir(-20.0, 90.0), dir(70.0, 0.0)),
        ] {
            let one = sky_radiance(&atm, eye, view, sun, 1);
            let two = sky_radiance(&atm, eye, view, sun, 2);
            assert!(one.min_element() > 0.0);
            assert!((two - one).min_element() > 0.0, "{one} then {two}");
        }
    }
    let clear = Atmosphere {
        rayleigh: DVec3::ZERO,
        mie_scattering: 0.0,
        mie_extinction: 0.0,
        ..Atmosphere::earth()
    };
    let eye = DVec3::new(0.0, clear.ground_radius + 300.0, 0.0);
    let black = Atmosphere {
        ground_albedo: DVec3::ZERO,
        ..clear
    };
    for orders in [1, 2] {
        assert_eq!(
            sky_radiance(&black, eye, dir(30.0, 0.0), dir(40.0, 0.0), orders),
            DVec3::ZERO
        );
        assert_eq!(
            sky_radiance(&clear, eye, dir(30.0, 0.0), dir(40.0, 0.0), orders),
            DVec3::ZERO
        );
    }
}

#[test]
fn a_clear_atmosphere_shows_the_sunlit_ground_through_its_ozone() {
    let clear = Atmosphere {
        rayleigh: DVec3::ZERO,
        mie_scattering: 0.0,
        mie_extinction: 0.0,
        ..Atmosphere::earth()
    };
    let eye = DVec3::new(0.0, clear.ground_radius + 30_000.0, 0.0);
    let (view, sun) = (DVec3::NEG_Y, dir(60.0, 0.0));
    let ground = DVec3::new(0.0, clear.ground_radius, 0.0);
    let t_view = transmittance_between(&clear, eye, ground);
    let t_sun = epigraph_atmosphere::reference::sun_transmittance(&clear, ground, sun);
    let want = clear.ground_albedo / PI * clear.sun_irradiance * t_sun * sun.y * t_view;
    for orders in [1, 2] {
        let got = sky_radiance(&clear, eye, view, sun, orders);
        assert!(
            ((got - want) / want).abs().max_element() < 1e-12,
            "{got} vs {want}"
        );
    }
}

#[test]
fn second_order_at_noon_is_a_sensible_fraction_of_the_first() {
    let atm = Atmosphere::earth();
    let eye = DVec3::new(0.0, atm.ground_radius + 1.0, 0.0);
    let one = sky_radiance(&atm, eye, DVec3::Y, DVec3::Y, 1);
    let two = sky_radiance(&atm, eye, DVec3::Y, DVec3::Y, 2);
    let fraction = (two - one) / one;
    println!("second / first at noon, zenith: {fraction}");
    for f in fraction.to_array() {
        assert!((0.02..0.40).contains(&f), "second / first {fraction}");
    }
}

#[test]
fn from_space_the_ray_starts_where_it_enters() {
    let atm = Atmosphere::earth();
    let eye = DVec3::new(0.0, atm.top_radius + 300_000.0, 0.0);
    let sun = dir(30.0, 0.0);
    // Down through the limb, and straight down onto the ground.
    for view in [DVec3::new(0.4, -0.92, 0.0).normalize(), DVec3::NEG_Y] {
        let r = eye.length();
        let mu = eye.dot(view) / r;
        let entry = -r * mu - (r * r * mu * mu - (r * r - atm.top_radius * atm.top_radius)).sqrt();
        let inside = eye + view * entry;
        for orders in [1, 2] {
            let a = sky_radiance(&atm, eye, view, sun, orders);
            let b = sky_radiance(&atm, inside, view, sun, orders);
            assert!(((a - b) / b).abs().max_element() < 1e-9, "{a} vs {b}");
        }
    }
    // Missing the atmosphere altogether.
    assert_eq!(sky_radiance(&atm, eye, DVec3::X, sun, 2), DVec3::ZERO);
}

#[test]
#[should_panic(expected = "1 or 2")]
fn only_one_or_two_orders() {
    let atm = Atmosphere::synthetic();
    sky_radiance(
        &atm,
        DVec3::new(0.0, atm.ground_radius, 0.0),
        DVec3::Y,
        DVec3::Y,
        3,
    );
}

#[test]
fn aerial_perspective_adds_up_along_the_ray() {
    let atm = Atmosphere::earth();
    let eye = DVec3::new(0.0, atm.ground_radius + 500.0, 0.0);
    let (view, sun) = (dir(4.0, 120.0), dir(20.0, 0.0));
    let (d1, d2) = (12_000.0, 40_000.0);
    let (near, t_near) = aerial_perspective(&atm, eye, view, d1, sun, 1);
    let (whole, t_whole) = aerial_perspective(&atm, eye, view, d2, sun, 1);
    let (far, t_far) = aerial_perspective(&atm, eye + view * d1, view, d2 - d1, sun, 1);
    let sum = near + t_near * far;
    assert!(
        ((sum - whole) / whole).abs().max_element() < 1e-7,
        "{sum} vs {whole}"
    );
    assert!(((t_near * t_far - t_whole) / t_whole).abs().max_element() < 1e-9);
    let t = transmittance_between(&atm, eye, eye + view * d2);
    assert!(((t - t_whole) / t).abs().max_element() < 1e-9);
    // Past the top the aerial perspective is the sky.
    let (sky, _) = aerial_perspective(&atm, eye, view, 1e9, sun, 1);
    let want = sky_radiance(&atm, eye, view, sun, 1);
    assert!(((sky - want) / want).abs().max_element() < 1e-12);
}

#[test]
fn aerial_perspective_to_the_second_order() {
    let atm = Atmosphere::earth();
    let eye = DVec3::new(0.0, atm.ground_radius + 500.0, 0.0);
    let (view, sun) = (dir(4.0, 120.0), dir(20.0, 0.0));
    let (one, t1) = aerial_perspective(&atm, eye, view, 20_000.0, sun, 1);
    let (two, t2) = aerial_perspective(&atm, eye, view, 20_000.0, sun, 2);
    assert_eq!(t1, t2);
    let extra = (two - one) / one;
    assert!(
        extra.min_element() > 0.01 && extra.max_element() < 1.0,
        "{extra}"
    );
}

#[test]
fn dome_directions_are_unit_and_round_trip() {
    let position = DVec3::new(1.0e6, 6.3e6, -0.4e6);
    let up = position.normalize();
    let sun = DVec3::new(0.3, 0.4, 0.8).normalize();
    let s = (sun - up * sun.dot(up)).normalize();
    let side = up.cross(s);
    let (w, h) = (64, 32);
    for j in 0..h {
        for i in 0..w {
            let d = dome_direction(position, sun, i, j, w, h);
            assert!((d.length() - 1.0).abs() < 1e-12);
            let elevation = d.dot(up).asin();
            let want_e = PI / 2.0 * (1.0 - (j as f64 + 0.5) / h as f64);
            assert!((elevation - want_e).abs() < 1e-9, "texel {i} {j}");
            let azimuth = d.dot(side).atan2(d.dot(s)).rem_euclid(2.0 * PI);
            let want_phi = 2.0 * PI * (i as f64 + 0.5) / w as f64;
            assert!((azimuth - want_phi).abs() < 1e-9, "texel {i} {j}");
        }
    }
    // phi = 0 is the sun's azimuth: texels either side of it straddle the sun symmetrically.
    let first = dome_direction(position, sun, 0, h - 1, w, h);
    let last = dome_direction(position, sun, w - 1, h - 1, w, h);
    assert!((first.dot(s) - last.dot(s)).abs() < 1e-12);
    assert!((first.dot(side) + last.dot(side)).abs() < 1e-12);
    assert!(first.dot(side) > 0.0 && first.dot(s) > 0.99);
}

#[test]
fn dome_directions_with_the_sun_at_the_zenith_use_world_x() {
    let position = DVec3::new(0.0, 0.0, 6.4e6);
    let sun = DVec3::new(1e-9, 0.0, 1.0).normalize();
    let d = dome_direction(position, sun, 0, 7, 8, 8);
    // The lowest texel of column 0: nearly horizontal, just past world x towards up x s.
    let side = DVec3::Z.cross(DVec3::X);
    let phi = 2.0 * PI * 0.5 / 8.0;
    let e = PI / 2.0 * (1.0 - 7.5 / 8.0);
    let want = (DVec3::X * phi.cos() + side * phi.sin()) * e.cos() + DVec3::Z * e.sin();
    assert!((d - want).length() < 1e-12, "{d} vs {want}");
}

/// Per-ray timings of both orders (release: cargo test --release -p epigraph-atmosphere
/// --test scattering -- --ignored --nocapture).
#[test]
#[ignore]
fn timings() {
    let atm = Atmosphere::earth();
    let rays: Vec<(DVec3, DVec3, DVec3)> = [1.0, 1_500.0, 10_000.0]
        .iter()
        .flat_map(|&h| {
            let eye = DVec3::new(0.0, atm.ground_radius + h, 0.0);
            [
                (eye, DVec3::Y, DVec3::Y),
                (eye, dir(30.0, 40.0), dir(35.0, 0.0)),
                (eye, dir(2.0, 150.0), dir(3.0, 0.0)),
                (eye, dir(-10.0, 60.0), dir(50.0, 0.0)),
            ]
        })
        .collect();
    // Build the sun's table first: it is made once per atmosphere.
    sky_radiance(&atm, rays[0].0, rays[0].1, rays[0].2, 2);
    for orders in [1, 2] {
        let start = std::time::Instant::now();
        let reps = if orders == 1 { 50 } else { 1 };
        for _ in 0..reps {
            for &(eye, view, sun) in &rays {
                std::hint::black_box(sky_radiance(&atm, eye, view, sun, orders));
            }
        }
        let per_ray = start.elapsed().as_secs_f64() / (reps * rays.len()) as f64;
        println!("orders {orders}: {:.3} ms a ray", per_ray * 1e3);
    }
    for &(eye, view, sun) in &rays {
        let start = std::time::Instant::now();
        std::hint::black_box(sky_radiance(&atm, eye, view, sun, 2));
        println!(
            "  eye {:6.0} m, view {view:.2}, sun {sun:.2}: {:.1} ms",
            eye.length() - atm.ground_radius,
            start.elapsed().as_secs_f64() * 1e3
        );
    }
}
