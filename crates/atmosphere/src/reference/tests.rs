//! Unit tests across the modules: the quadratures against refined versions of themselves.

use super::arriving::ArrivalCounts;
use super::grading::Scheme;
use super::second_order::{second_order, Counts};
use super::single::first_order_with;
use super::sphere::SphereCounts;
use super::{optical::SUN_SCHEME, single::FIRST_ORDER_SCHEME};
use crate::planet::Atmosphere;
use glam::DVec3;

/// A unit direction from its elevation and azimuth (degrees), y up.
fn dir(elevation_deg: f64, azimuth_deg: f64) -> DVec3 {
    let (e, a) = (elevation_deg.to_radians(), azimuth_deg.to_radians());
    DVec3::new(e.cos() * a.cos(), e.sin(), e.cos() * a.sin())
}

/// A spread of eyes, views and suns over both planets: (atmosphere, eye, view, sun), the sun
/// from the zenith to below the horizon, the eye from the ground to high up.
fn cases() -> Vec<(Atmosphere, DVec3, DVec3, DVec3)> {
    let mut out = Vec::new();
    for atm in [Atmosphere::earth(), Atmosphere::synthetic()] {
        let scale = atm.thickness() / 100_000.0;
        for height in [1.0, 1_500.0 * scale, 20_000.0 * scale, 80_000.0 * scale] {
            let eye = DVec3::new(0.0, atm.ground_radius + height, 0.0);
            for view in [
                dir(90.0, 0.0),
                dir(30.0, 40.0),
                dir(2.0, 0.0),
                dir(0.0, 170.0),
                dir(-8.0, 60.0),
                dir(-40.0, 0.0),
            ] {
                for sun in [
                    dir(90.0, 0.0),
                    dir(35.0, 0.0),
                    dir(3.0, 0.0),
                    dir(-0.5, 10.0),
                    dir(-4.0, 0.0),
                ] {
                    out.push((atm, eye, view, sun));
                }
            }
        }
    }
    out
}

/// The largest relative difference of any channel.
fn relative(a: DVec3, b: DVec3) -> f64 {
    ((a - b).abs() / b.abs().max(DVec3::splat(1e-300))).max_element()
}

#[test]
fn first_order_is_converged_to_well_under_1e_minus_6() {
    let fine_view = Scheme {
        step: 0.4,
        growth: 0.08,
        max_depth: 0.15,
        nodes: 12,
        ground_levels: 0,
    };
    let fine_sun = Scheme {
        step: 0.7,
        growth: 0.1,
        max_depth: f64::INFINITY,
        nodes: 12,
        ground_levels: 0,
    };
    let mut worst = 0.0f64;
    for (atm, eye, view, sun) in cases() {
        let radiance = |v: &Scheme, s: &Scheme| {
            first_order_with(&atm, v, s, eye, view, sun, f64::INFINITY, true).radiance
        };
        let standard = radiance(&FIRST_ORDER_SCHEME, &SUN_SCHEME);
        let fine = radiance(&fine_view, &fine_sun);
        if fine.max_element() > 0.0 {
            worst = worst.max(relative(standard, fine));
        } else {
            assert_eq!(standard, DVec3::ZERO);
        }
    }
    assert!(worst < 1e-6, "first order off its refinement by {worst:e}");
}

#[test]
fn second_order_changes_under_half_a_percent_when_its_counts_double() {
    let earth = Atmosphere::earth();
    let synthetic = Atmosphere::synthetic();
    let on = |atm: &Atmosphere, h: f64| DVec3::new(0.0, atm.ground_radius + h, 0.0);
    let cases = [
        // Noon, looking at the zenith.
        (earth, on(&earth, 1.0), DVec3::Y, DVec3::Y),
        // Sunset, looking along the horizon away from the sun.
        (earth, on(&earth, 1.0), dir(1.0, 150.0), dir(2.0, 0.0)),
        // Down at the sunlit ground, which reflects the sky too.
        (earth, on(&earth, 1_500.0), dir(-20.0, 60.0), dir(40.0, 0.0)),
        // Looking down from high up.
        (
            synthetic,
            on(&synthetic, 200_000.0),
            dir(-30.0, 20.0),
            dir(20.0, 0.0),
        ),
    ];
    let standard = Counts::STANDARD;
    let doubled = standard.doubled();
    for (atm, eye, view, sun) in cases {
        let a = second_order(&atm, eye, view, sun, f64::INFINITY, true, &standard);
        let b = second_order(&atm, eye, view, sun, f64::INFINITY, true, &doubled);
        assert!(b.min_element() > 0.0);
        let change = relative(a, b);
        println!("view {view:.3} sun {sun:.3}: doubling changes the second order by {change:.2e}");
        assert!(
            change < 5e-3,
            "view {view} sun {sun}: {a} doubled {b} ({change:e})"
        );
    }
}

/// Much finer counts than the standard ones, to judge them by.
fn much_finer() -> Counts {
    let fine = |nodes| Scheme {
        step: 1.5,
        growth: 0.25,
        max_depth: 0.75,
        nodes,
        ground_levels: 8,
    };
    Counts {
        outer: fine(6),
        outer_fine: 12,
        arrival: ArrivalCounts {
            rays: Scheme {
                ground_levels: 0,
                ..fine(6)
            },
            limb: fine(0),
            angle_ratio: 2.0,
            peak_share: 0.0,
            sphere: SphereCounts {
                theta_nodes: 5,
                phi_nodes: 5,
                peak_theta_nodes: 6,
                peak_phi_nodes: 6,
                phi_segments: 8,
                ring_peak_limit: 1.6,
                peak_cuts: &[0.5, 1.5, 4.0],
            },
        },
    }
}

/// How the standard counts were chosen: every 13th case against much finer counts (a few
/// minutes a case in release; run with --ignored --nocapture), the cases spread over threads.
#[test]
#[ignore]
fn second_order_against_much_finer_counts() {
    let finer = much_finer();
    let picked: Vec<_> = cases().into_iter().step_by(13).collect();
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get());
    let offs: Vec<f64> = std::thread::scope(|scope| {
        let handles: Vec<_> = picked
            .chunks(picked.len().div_ceil(threads))
            .map(|chunk| {
                scope.spawn(|| {
                    chunk
                        .iter()
                        .map(|&(atm, eye, view, sun)| {
                            let second = |c: &Counts| {
                                second_order(&atm, eye, view, sun, f64::INFINITY, true, c)
                            };
                            relative(second(&Counts::STANDARD), second(&finer))
                        })
                        .collect::<Vec<f64>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    });
    for ((atm, eye, view, sun), off) in picked.iter().zip(&offs) {
        println!(
            "{off:.2e}: ground {} km, eye {:.0} m, view {view:.3}, sun {sun:.3}",
            atm.ground_radius / 1000.0,
            eye.length() - atm.ground_radius
        );
    }
    let worst = offs.iter().copied().fold(0.0, f64::max);
    println!("worst {worst:.2e}");
    assert!(worst < 5e-3);
}
