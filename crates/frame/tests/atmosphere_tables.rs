//! The atmosphere's tables (shaders/atmosphere/) on a real adapter (lavapipe without a GPU;
//! no adapter fails loudly) against closed forms, on the synthetic planet of
//! `Atmosphere::synthetic` (ground 1000 km, top 1500 km): the vertical transmittance of its
//! exponential profiles, every texel of a constant-density atmosphere, ozone's tent alone and
//! the optical-depth table's lengths; every texel of both tables against the f64 quadrature of
//! `epigraph_atmosphere::reference`, on Earth too; the multiple-scattering table's orders on
//! Earth; the sky and the dome from the tables against the brute force. And every atmosphere
//! shader composes and validates with naga, with its entry points.
//!
//! Transmittances are held to 1e-3 absolute (Bruneton's tests' bound) after the table's f16
//! storage: the kernels round to the nearest half (2^-12 relative, under 2.5e-4 on values up
//! to 1), where lavapipe's storage writes alone would truncate (twice that).

mod atmosphere_support;

use atmosphere_support::*;
use epigraph_atmosphere::{Atmosphere, Profile, Sampling};
use epigraph_resources::Readback;
use glam::DVec3;

/// The synthetic planet's radii, km.
const GROUND: f64 = 1000.0;
const TOP: f64 = 1500.0;

/// The ray of transmittance texel (i, j) of a w x h table (Bruneton's parameterisation, the
/// texel centres at the ends): its radius and its distance to the top, km.
fn transmittance_texel_ray(i: u32, j: u32, w: u32, h: u32) -> (f64, f64) {
    let big_h = (TOP * TOP - GROUND * GROUND).sqrt();
    let rho = big_h * f64::from(j) / f64::from(h - 1);
    let r = (rho * rho + GROUND * GROUND).sqrt();
    let (d_min, d_max) = (TOP - r, rho + big_h);
    (r, d_min + f64::from(i) / f64::from(w - 1) * (d_max - d_min))
}

/// The table's value at (r, mu) by the shaders' look-up: unit coordinates, texel-centre
/// remap, bilinear.
fn transmittance_lookup(table: &Readback, r: f64, mu: f64) -> DVec3 {
    let big_h = (TOP * TOP - GROUND * GROUND).sqrt();
    let rho = (r * r - GROUND * GROUND).max(0.0).sqrt();
    let d = -r * mu + (r * r * (mu * mu - 1.0) + TOP * TOP).max(0.0).sqrt();
    let (d_min, d_max) = (TOP - r, rho + big_h);
    let x = [(d - d_min) / (d_max - d_min), rho / big_h];
    let size = [table.width, table.height];
    // Texture coordinate 0.5 / n + x (1 - 1 / n) is texel x (n - 1).
    let at = |k: usize| x[k].clamp(0.0, 1.0) * f64::from(size[k] - 1);
    let (fx, fy) = (at(0), at(1));
    let (x0, y0) = (fx.floor() as u32, fy.floor() as u32);
    let (x1, y1) = ((x0 + 1).min(size[0] - 1), (y0 + 1).min(size[1] - 1));
    let (ax, ay) = (fx - f64::from(x0), fy - f64::from(y0));
    let t = |x, y| rgb(table.texel(x, y));
    (t(x0, y0) * (1.0 - ax) + t(x1, y0) * ax) * (1.0 - ay)
        + (t(x0, y1) * (1.0 - ax) + t(x1, y1) * ax) * ay
}

/// Density-integrated length (km) of an exponential profile of scale height `scale` from
/// height `h` straight up to the top.
fn vertical_exponential(h: f64, scale: f64) -> f64 {
    scale * ((-h / scale).exp() - (-(TOP - GROUND) / scale).exp())
}

/// Density-integrated length (km) of Earth's ozone tent (10, 25, 40 km) from height h up.
fn vertical_tent(h: f64) -> f64 {
    let (bottom, peak, top) = (10.0, 25.0, 40.0);
    let above_peak = |h: f64| (top - h).max(0.0).powi(2) / (2.0 * (top - peak));
    if h <= bottom {
        0.5 * (top - bottom)
    } else if h <= peak {
        0.5 * (top - bottom) - (h - bottom).powi(2) / (2.0 * (peak - bottom))
    } else {
        above_peak(h)
    }
}

fn constant_rayleigh() -> Atmosphere {
    Atmosphere {
        rayleigh_profile: Profile::Constant,
        mie_profile: Profile::None,
        ..Atmosphere::synthetic()
    }
}

fn ozone_only() -> Atmosphere {
    Atmosphere {
        rayleigh_profile: Profile::None,
        mie_profile: Profile::None,
        ozone: DVec3::splat(2e-5),
        ozone_profile: Profile::Tent {
            bottom: 10_000.0,
            peak: 25_000.0,
            top: 40_000.0,
        },
        ..Atmosphere::synthetic()
    }
}

fn sun_at(elevation_deg: f64, azimuth_deg: f64) -> DVec3 {
    let (e, a) = (elevation_deg.to_radians(), azimuth_deg.to_radians());
    DVec3::new(e.cos() * a.cos(), e.sin(), e.cos() * a.sin())
}

/// Largest |gpu - expected| over the texels `expected` gives a value for, and where.
fn worst_texel(
    table: &Readback,
    mut expected: impl FnMut(u32, u32) -> Option<DVec3>,
) -> (f64, [u32; 2]) {
    let mut worst = (0.0, [0, 0]);
    for j in 0..table.height {
        for i in 0..table.width {
            if let Some(e) = expected(i, j) {
                let err = (rgb(table.texel(i, j)) - e).abs().max_element();
                if err > worst.0 || err.is_nan() {
                    worst = (err, [i, j]);
                }
            }
        }
    }
    worst
}

#[test]
fn transmittance_and_optical_depth_tables_match_closed_forms() {
    let mut ex = executor("crates/frame/tests/graphs/atmosphere_tables.ron");
    let sampling = Sampling::default();
    let sun = sun_at(30.0, 0.0);

    // 1. Vertical rays (column 0) of the exponential profiles: Rayleigh 0.001 /km over 60 km,
    //    Mie extinction 0.002 /km over 30 km.
    run(&mut ex, &Atmosphere::synthetic(), &sampling, sun);
    let table = read(&ex, "transmittance");
    let (w, h) = (table.width, table.height);
    let vertical = |height: f64| {
        (-(1e-3 * vertical_exponential(height, 60.0) + 2e-3 * vertical_exponential(height, 30.0)))
            .exp()
    };
    let (err, at) = worst_texel(&table, |i, j| {
        (i == 0).then(|| {
            let (r, _) = transmittance_texel_ray(0, j, w, h);
            DVec3::splat(vertical(r - GROUND))
        })
    });
    println!("exponential, vertical column: max error {err:.2e} at texel {at:?}");
    assert!(
        err < TOLERANCE,
        "vertical transmittance off by {err:e} at texel {at:?}"
    );

    // 4. The optical-depth table's vertical column (mu_s = 1, the last) against the same
    //    lengths, and 1e30 where the ray meets the ground.
    let depth = read(&ex, "optical_depth");
    let n = depth.width;
    let mut worst: (f64, u32) = (0.0, 0);
    for j in 0..n {
        let height = (TOP - GROUND) * f64::from(j) / f64::from(n - 1);
        let texel = depth.texel(n - 1, j);
        for (value, scale) in [(texel[0], 60.0), (texel[1], 30.0)] {
            let expected = vertical_exponential(height, scale);
            let rel = (f64::from(value) - expected).abs() / expected.max(1e-9);
            if rel > worst.0 || rel.is_nan() {
                worst = (rel, j);
            }
        }
        // Row 0 is the ground, where every ray below the horizon meets it.
        if j == 0 {
            for i in 0..(n - 1) / 2 {
                let texel = depth.texel(i, 0);
                assert!(
                    texel[0] >= 1e29 && texel[1] >= 1e29,
                    "texel ({i}, 0): {texel:?}"
                );
            }
        }
    }
    println!(
        "optical depth, vertical column: max relative error {:.2e} at row {}",
        worst.0, worst.1
    );
    assert!(
        worst.0 < 1e-4,
        "optical length off by {:e} (relative) at row {}",
        worst.0,
        worst.1
    );

    // 2. Constant density, Rayleigh alone (0.001 /km): every texel exp(-0.001 d), d the
    //    distance to the top, and the look-up at r = 1400 km, mu = 0: exp(-0.001 sqrt(1500^2
    //    - 1400^2)) = 0.5836.
    run(&mut ex, &constant_rayleigh(), &sampling, sun);
    let table = read(&ex, "transmittance");
    let (err, at) = worst_texel(&table, |i, j| {
        let (_, d) = transmittance_texel_ray(i, j, w, h);
        Some(DVec3::splat((-1e-3 * d).exp()))
    });
    println!("constant density, every texel: max error {err:.2e} at texel {at:?}");
    assert!(
        err < TOLERANCE,
        "constant-density transmittance off by {err:e} at {at:?}"
    );
    let looked_up = transmittance_lookup(&table, 1400.0, 0.0);
    let exact = (-1e-3 * (TOP * TOP - 1400.0f64.powi(2)).sqrt()).exp();
    println!("constant density, r = 1400 km, mu = 0: {looked_up:?} (exact {exact:.5})");
    assert!((exact - 0.5836).abs() < 1e-4);
    assert!(
        (looked_up - DVec3::splat(exact)).abs().max_element() < TOLERANCE,
        "look-up at r = 1400 km, mu = 0: {looked_up:?}, expected {exact}"
    );
    // Constant density: the optical-depth table's Rayleigh length is the distance to the top.
    let depth = read(&ex, "optical_depth");
    let mut worst: (f64, [u32; 2]) = (0.0, [0, 0]);
    for j in 0..n {
        let r = GROUND + (TOP - GROUND) * f64::from(j) / f64::from(n - 1);
        for i in 0..n {
            let mu = -1.0 + 2.0 * f64::from(i) / f64::from(n - 1);
            let b = r * mu;
            if b < 0.0 && b * b >= r * r - GROUND * GROUND {
                continue;
            }
            let d = -b + (b * b + TOP * TOP - r * r).sqrt();
            let err = (f64::from(depth.texel(i, j)[0]) - d).abs() / d.max(1.0);
            if err > worst.0 || err.is_nan() {
                worst = (err, [i, j]);
            }
        }
    }
    println!(
        "constant density, optical depth table: max relative error {:.2e} at texel {:?}",
        worst.0, worst.1
    );
    assert!(
        worst.0 < 1e-4,
        "optical length off by {:e} at {:?}",
        worst.0,
        worst.1
    );

    // 3. Ozone's tent alone (10, 25, 40 km, 0.02 /km at the peak): straight up from the
    //    ground exp(-0.02 * 15) = 0.7408, and the whole vertical column.
    run(&mut ex, &ozone_only(), &sampling, sun);
    let table = read(&ex, "transmittance");
    let ground = rgb(table.texel(0, 0));
    println!(
        "ozone, vertical from the ground: {ground:?} (exact {:.5})",
        (-0.3f64).exp()
    );
    assert!(
        (ground - DVec3::splat((-0.3f64).exp())).abs().max_element() < TOLERANCE,
        "ozone's vertical transmittance {ground:?}"
    );
    let (err, at) = worst_texel(&table, |i, j| {
        (i == 0).then(|| {
            let (r, _) = transmittance_texel_ray(0, j, w, h);
            DVec3::splat((-0.02 * vertical_tent(r - GROUND)).exp())
        })
    });
    println!("ozone, vertical column: max error {err:.2e} at texel {at:?}");
    assert!(
        err < TOLERANCE,
        "ozone's transmittance off by {err:e} at texel {at:?}"
    );
}

#[test]
fn every_atmosphere_shader_validates() {
    let root = repo("shaders");
    let (c, f) = (naga::ShaderStage::Compute, naga::ShaderStage::Fragment);
    let files: [(&str, &[(&str, naga::ShaderStage)]); 9] = [
        (
            "atmosphere/transmittance.wgsl",
            &[("transmittance_main", c)],
        ),
        (
            "atmosphere/multiple_scattering.wgsl",
            &[("multiple_scattering_main", c)],
        ),
        ("atmosphere/sky_view.wgsl", &[("sky_view_main", c)]),
        (
            "atmosphere/aerial_perspective.wgsl",
            &[("aerial_perspective_main", c)],
        ),
        (
            "atmosphere/optical_depth.wgsl",
            &[("optical_depth_main", c)],
        ),
        ("atmosphere/sky.wgsl", &[("sky_main", f)]),
        ("atmosphere/sky_dome.wgsl", &[("sky_dome_main", f)]),
        (
            "atmosphere/sky_brute_force.wgsl",
            &[
                ("sky_brute_force_main", f),
                ("sky_dome_brute_force_main", f),
            ],
        ),
        (
            "atmosphere/test_scene.wgsl",
            &[("atmosphere_test_scene_main", f)],
        ),
    ];
    for (file, expected) in files {
        let shader = epigraph_resources::shader::load_shader(&root, file.as_ref())
            .unwrap_or_else(|e| panic!("{e}"));
        let entries: Vec<(&str, naga::ShaderStage)> = shader
            .module
            .entry_points
            .iter()
            .map(|e| (e.name.as_str(), e.stage))
            .collect();
        assert_eq!(entries, expected, "{file}");
    }
}

/// 5. Earth's multiple-scattering table: 0 with no order past the first, positive with the
///    second order alone, and growing texel by texel with the orders (1 < 2 < all).
#[test]
fn multiple_scattering_grows_with_the_orders() {
    let mut ex = executor("crates/frame/tests/graphs/atmosphere_tables.ron");
    let earth = Atmosphere::earth();
    let sun = sun_at(30.0, 0.0);
    let mut tables = Vec::new();
    for orders in [0, 1, 2, Sampling::ALL_ORDERS] {
        let sampling = Sampling {
            extra_orders: orders,
            ..Sampling::default()
        };
        run(&mut ex, &earth, &sampling, sun);
        tables.push(read(&ex, "atmosphere/multiple_scattering_table"));
    }
    let n = tables[0].width;
    let rgb_at = |t: &Readback, k: usize| rgb(&t.data[k * 4..k * 4 + 3]);
    let texels = (n * n) as usize;
    assert!(
        (0..texels).all(|k| rgb_at(&tables[0], k) == DVec3::ZERO),
        "psi_ms is not 0 with no orders past the first"
    );
    let sums: Vec<DVec3> = tables
        .iter()
        .map(|t| (0..texels).map(|k| rgb_at(t, k)).sum())
        .collect();
    println!("multiple scattering, table sums by orders 0, 1, 2, all: {sums:?}");
    // Every texel with the sun above the horizon (mu_s > 0: the right half) is lit.
    for k in 0..texels {
        let (i, j) = (k as u32 % n, k as u32 / n);
        let (one, two, all) = (
            rgb_at(&tables[1], k),
            rgb_at(&tables[2], k),
            rgb_at(&tables[3], k),
        );
        assert!(one.min_element() >= 0.0, "texel ({i}, {j}): {one:?}");
        if 2 * i > n {
            assert!(one.min_element() > 0.0, "texel ({i}, {j}) is dark: {one:?}");
        }
        // Each order adds a non-negative term; f16 rounds each table alike (2^-11 relative).
        let slack = |v: DVec3| v * 2f64.powi(-10);
        assert!(
            (two - one + slack(two)).min_element() >= 0.0,
            "texel ({i}, {j}): 2 orders {two:?} < 1 order {one:?}"
        );
        assert!(
            (all - two + slack(all)).min_element() >= 0.0,
            "texel ({i}, {j}): all orders {all:?} < 2 orders {two:?}"
        );
    }
    assert!(sums[1].min_element() > 0.0, "{sums:?}");
    assert!((sums[2] - sums[1]).min_element() > 0.0, "{sums:?}");
    assert!((sums[3] - sums[2]).min_element() > 0.0, "{sums:?}");
}

/// Largest relative difference (per channel, against max(reference, floor)) between two
/// images over the texels `pick` accepts, and where.
fn worst_relative(
    image: &Readback,
    reference: &Readback,
    floor: f64,
    pick: impl Fn(u32, u32) -> bool,
) -> (f64, [u32; 2]) {
    let mut worst = (0.0, [0, 0]);
    for y in 0..image.height {
        for x in 0..image.width {
            if !pick(x, y) {
                continue;
            }
            let (a, b) = (rgb(image.texel(x, y)), rgb(reference.texel(x, y)));
            let rel = ((a - b).abs() / b.abs().max(DVec3::splat(floor))).max_element();
            if rel > worst.0 || rel.is_nan() {
                worst = (rel, [x, y]);
            }
        }
    }
    worst
}

/// The sky and the dome from the tables against the brute force, on Earth with single
/// scattering only (the brute force has no other), the camera 500 m up looking level over
/// the test scene's plane with the sun 20 degrees up, 30 degrees to the right.
#[test]
fn sky_from_the_tables_matches_the_brute_force() {
    let earth = Atmosphere::earth();
    let sampling = Sampling {
        extra_orders: 0,
        ..Sampling::default()
    };
    let sun = sun_at(20.0, 30.0);
    let eye = DVec3::new(0.0, 500.0, 0.0);
    let view = camera(eye, eye + DVec3::X);
    let mut tables = executor("crates/frame/tests/graphs/atmosphere_tables.ron");
    run_from(&mut tables, &earth, &sampling, sun, &view);
    let mut brute = executor("crates/frame/tests/graphs/atmosphere_brute.ron");
    run_from(&mut brute, &earth, &sampling, sun, &view);
    let sky = read(&tables, "sky");
    let sky_brute = read(&brute, "sky_brute");
    let peak = sky_brute.data.iter().fold(0.0f32, |m, &v| m.max(v));
    let floor = 1e-3 * f64::from(peak);
    // The test scene's plane fills the rows below the horizon.
    let surface = |_: u32, y: u32| y >= SCREEN[1] / 2;
    let (err_sky, at_sky) = worst_relative(&sky, &sky_brute, floor, |x, y| !surface(x, y));
    let (err_surface, at_surface) = worst_relative(&sky, &sky_brute, floor, surface);
    println!(
        "sky pass vs brute force: sky {err_sky:.2e} at {at_sky:?}, surfaces \
         {err_surface:.2e} at {at_surface:?}"
    );
    let dome = read(&tables, "dome");
    let dome_brute = read(&tables, "dome_brute");
    let peak = dome_brute.data.iter().fold(0.0f32, |m, &v| m.max(v));
    let (err_dome, at_dome) =
        worst_relative(&dome, &dome_brute, 1e-3 * f64::from(peak), |_, _| true);
    println!("dome vs brute force: {err_dome:.2e} at {at_dome:?}");
    // Measured on lavapipe: about 1e-2 each. The sky's and the dome's worst lie beside the
    // sun (30 steps a sky-view ray, where Mie's 1.2 km scale height wants more: 3e-3 with
    // 60); the surfaces' on the farthest row (26 km), from the 256 x 64 transmittance table's
    // interpolation of the view ray's transmittance near the horizon (3e-3 at 1024 x 256).
    assert!(err_sky < 1.5e-2, "sky {err_sky:e} at {at_sky:?}");
    assert!(
        err_surface < 1.5e-2,
        "surfaces {err_surface:e} at {at_surface:?}"
    );
    assert!(err_dome < 1.5e-2, "dome {err_dome:e} at {at_dome:?}");
}

/// Every texel of the transmittance table, and the optical-depth table's lengths, against the
/// f64 quadrature of `epigraph_atmosphere::reference`, for Earth and the synthetic planet.
#[test]
fn every_table_texel_matches_the_f64_reference() {
    use epigraph_atmosphere::reference::{optical_length, transmittance};
    let mut ex = executor("crates/frame/tests/graphs/atmosphere_tables.ron");
    for (name, atm) in [
        ("earth", Atmosphere::earth()),
        ("synthetic", Atmosphere::synthetic()),
    ] {
        run(&mut ex, &atm, &Sampling::default(), sun_at(30.0, 0.0));
        let (rg, rt) = (atm.ground_radius / 1e3, atm.top_radius / 1e3);
        let big_h = (rt * rt - rg * rg).sqrt();
        let table = read(&ex, "transmittance");
        let (w, h) = (table.width, table.height);
        let (err, at) = worst_texel(&table, |i, j| {
            let rho = big_h * f64::from(j) / f64::from(h - 1);
            let r = (rho * rho + rg * rg).sqrt();
            let (d_min, d_max) = (rt - r, rho + big_h);
            let d = d_min + f64::from(i) / f64::from(w - 1) * (d_max - d_min);
            let mu = if d > 0.0 {
                ((rt * rt - r * r - d * d) / (2.0 * r * d)).clamp(-1.0, 1.0)
            } else {
                1.0
            };
            // The last column grazes the ground; held off it by 1e-10 so that rounding does
            // not end the reference's ray at the tangent point.
            let horizon = -(1.0 - (rg / r).powi(2)).max(0.0).sqrt();
            Some(transmittance(&atm, r * 1e3, mu.max(horizon + 1e-10)))
        });
        println!("{name}: transmittance table, every texel: max error {err:.2e} at {at:?}");
        assert!(
            err < TOLERANCE,
            "{name}: transmittance off by {err:e} at texel {at:?}"
        );

        let depth = read(&ex, "optical_depth");
        let n = depth.width;
        let mut worst: (f64, [u32; 2]) = (0.0, [0, 0]);
        for j in 0..n {
            let r = rg + (rt - rg) * f64::from(j) / f64::from(n - 1);
            for i in 0..n {
                let mu = -1.0 + 2.0 * f64::from(i) / f64::from(n - 1);
                let b = r * mu;
                if b < 0.0 && b * b >= r * r - rg * rg {
                    continue;
                }
                let texel = depth.texel(i, j);
                for (value, profile) in [
                    (texel[0], atm.rayleigh_profile),
                    (texel[1], atm.mie_profile),
                ] {
                    let exact = optical_length(&atm, profile, r * 1e3, mu) / 1e3;
                    // Relative, but no finer than 1e-6 of a vertical length from the ground.
                    let scale = optical_length(&atm, profile, rg * 1e3, 1.0) / 1e3;
                    let err = (f64::from(value) - exact).abs() / exact.max(1e-6 * scale);
                    if err > worst.0 || err.is_nan() {
                        worst = (err, [i, j]);
                    }
                }
            }
        }
        println!(
            "{name}: optical-depth table: max relative error {:.2e} at {:?}",
            worst.0, worst.1
        );
        assert!(
            worst.0 < 1e-4,
            "{name}: optical length off by {:e} at {:?}",
            worst.0,
            worst.1
        );
    }
}
