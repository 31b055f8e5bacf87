//! The reference against closed forms on the synthetic planet (ground 1000 km, top 1500 km),
//! to Bruneton's tolerance of 1e-3 or much better where the quadrature allows.

use epigraph_atmosphere::reference::{
    optical_length, sun_transmittance, transmittance, transmittance_between,
};
use epigraph_atmosphere::{Atmosphere, Profile};
use glam::DVec3;

fn assert_relative(got: f64, want: f64, tolerance: f64, what: &str) {
    let off = ((got - want) / want).abs();
    assert!(
        off < tolerance,
        "{what}: {got} vs {want} (relative {off:e})"
    );
}

#[test]
fn vertical_optical_length_of_each_exponential_profile() {
    let atm = Atmosphere::synthetic();
    let top = atm.thickness();
    for scale_height in [60_000.0, 30_000.0] {
        let profile = Profile::Exponential { scale_height };
        for h in [0.0, 1_000.0, 10_000.0, 60_000.0, 200_000.0, 450_000.0] {
            let got = optical_length(&atm, profile, atm.ground_radius + h, 1.0);
            let want = scale_height * ((-h / scale_height).exp() - (-top / scale_height).exp());
            assert_relative(got, want, 1e-9, &format!("H {scale_height} from {h} m"));
        }
    }
}

#[test]
fn vertical_optical_length_of_constant_and_tent_profiles() {
    let atm = Atmosphere::synthetic();
    for h in [0.0, 12_345.0, 300_000.0] {
        let got = optical_length(&atm, Profile::Constant, atm.ground_radius + h, 1.0);
        assert_relative(got, atm.thickness() - h, 1e-12, "constant");
    }
    let tent = Profile::Tent {
        bottom: 10_000.0,
        peak: 25_000.0,
        top: 40_000.0,
    };
    // The whole tent above: half its base. From inside it, the part of the triangle above.
    let got = optical_length(&atm, tent, atm.ground_radius, 1.0);
    assert_relative(got, 15_000.0, 1e-12, "whole tent");
    let got = optical_length(&atm, tent, atm.ground_radius + 30_000.0, 1.0);
    assert_relative(
        got,
        0.5 * 10_000.0 * (10_000.0 / 15_000.0),
        1e-12,
        "upper tent",
    );
}

#[test]
fn horizontal_ray_through_a_constant_atmosphere() {
    let atm = Atmosphere {
        rayleigh: DVec3::splat(1e-6),
        rayleigh_profile: Profile::Constant,
        mie_scattering: 0.0,
        mie_extinction: 0.0,
        mie_profile: Profile::None,
        ..Atmosphere::synthetic()
    };
    let t = transmittance(&atm, 1_400_000.0, 0.0);
    // In kilometres: exp(-0.001 sqrt(1500^2 - 1400^2)).
    let want = (-0.001 * (1500.0f64 * 1500.0 - 1400.0 * 1400.0).sqrt()).exp();
    for c in t.to_array() {
        assert_relative(c, want, 1e-12, "horizontal");
        assert_eq!((c * 1e4).round() / 1e4, 0.5836);
    }
}

#[test]
fn vertical_transmittance_through_an_ozone_tent() {
    let atm = Atmosphere {
        rayleigh: DVec3::ZERO,
        rayleigh_profile: Profile::None,
        mie_scattering: 0.0,
        mie_extinction: 0.0,
        mie_profile: Profile::None,
        ozone: DVec3::splat(2e-5),
        ozone_profile: Profile::Tent {
            bottom: 10_000.0,
            peak: 25_000.0,
            top: 40_000.0,
        },
        ..Atmosphere::synthetic()
    };
    let t = transmittance(&atm, atm.ground_radius, 1.0);
    for c in t.to_array() {
        assert_relative(c, (-0.3f64).exp(), 1e-12, "ozone");
        assert_eq!((c * 1e4).round() / 1e4, 0.7408);
    }
}

#[test]
fn slanted_optical_length_of_a_constant_profile_is_the_chord() {
    let atm = Atmosphere::synthetic();
    for (h, mu) in [
        (0.0, 0.3),
        (100_000.0, -0.2),
        (499_000.0, 0.01),
        (5.0, -0.9),
    ] {
        let r = atm.ground_radius + h;
        let got = optical_length(&atm, Profile::Constant, r, mu);
        // To the ground where the ray meets it first, else to the top.
        let b = r * mu;
        let ground = b * b - (r * r - atm.ground_radius * atm.ground_radius);
        let want = if mu < 0.0 && ground >= 0.0 {
            -b - ground.sqrt()
        } else {
            -b + (b * b - (r * r - atm.top_radius * atm.top_radius)).sqrt()
        };
        assert_relative(got, want, 1e-9, &format!("chord from {h} m at {mu}"));
    }
}

#[test]
fn transmittance_multiplies_along_a_ray() {
    for atm in [Atmosphere::earth(), Atmosphere::synthetic()] {
        let a = DVec3::new(0.0, atm.ground_radius + 700.0, 0.0);
        for dir in [
            DVec3::new(0.3, 0.9, 0.1),
            DVec3::new(1.0, 0.02, 0.0),
            DVec3::new(1.0, -0.01, 0.3),
        ] {
            let dir = dir.normalize();
            let to_top = |p: DVec3| transmittance(&atm, p.length(), p.dot(dir) / p.length());
            for d in [500.0, 20_000.0, 150_000.0] {
                let b = a + dir * d;
                if b.length() > atm.top_radius {
                    continue;
                }
                let product = transmittance_between(&atm, a, b) * to_top(b);
                let whole = to_top(a);
                for (p, w) in product.to_array().into_iter().zip(whole.to_array()) {
                    assert_relative(p, w, 1e-10, &format!("{d} m along {dir}"));
                }
            }
        }
    }
}

#[test]
fn transmittance_between_is_symmetric_and_stops_at_the_ground() {
    let atm = Atmosphere::earth();
    let a = DVec3::new(0.0, atm.ground_radius + 2_000.0, 0.0);
    let b = DVec3::new(80_000.0, atm.ground_radius + 9_000.0, 3_000.0);
    let (ab, ba) = (
        transmittance_between(&atm, a, b),
        transmittance_between(&atm, b, a),
    );
    assert!((ab - ba).abs().max_element() < 1e-12 * ab.max_element());
    // Through the planet.
    let far = DVec3::new(0.0, -atm.ground_radius - 2_000.0, 0.0);
    assert_eq!(transmittance_between(&atm, a, far), DVec3::ZERO);
    assert_eq!(transmittance_between(&atm, a, a), DVec3::ONE);
}

#[test]
fn sun_transmittance_is_the_transmittance_towards_the_sun_or_zero_in_shadow() {
    let atm = Atmosphere::earth();
    let p = DVec3::new(0.0, atm.ground_radius + 5_000.0, 0.0);
    let sun = DVec3::new(0.6, 0.8, 0.0);
    assert_eq!(
        sun_transmittance(&atm, p, sun),
        transmittance(&atm, p.length(), 0.8)
    );
    let below = DVec3::new(0.999, -0.05, 0.0).normalize();
    assert_eq!(sun_transmittance(&atm, p, below), DVec3::ZERO);
    // Just above this height's horizon the sun still shines, through a long path.
    let dip =
        -((p.length() - atm.ground_radius) * (p.length() + atm.ground_radius)).sqrt() / p.length();
    let grazing = DVec3::new((1.0 - (dip + 1e-4).powi(2)).sqrt(), dip + 1e-4, 0.0);
    let t = sun_transmittance(&atm, p, grazing);
    assert!(t.x > 0.0 && t.x < 0.1, "{t}");
}
