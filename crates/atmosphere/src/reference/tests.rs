//! Unit tests across the modules: the quadratures against refined versions of themselves.

use super::grading::Scheme;
use super::optical::SUN_SCHEME;
use super::second_order::{second_order, Counts};
use super::single::{first_order, first_order_with, FIRST_ORDER_SCHEME};
use crate::planet::Atmosphere;
use glam::DVec3;

/// A spread of eyes, views and suns over both planets: (atmosphere, eye, view, sun).
fn cases() -> Vec<(Atmosphere, DVec3, DVec3, DVec3)> {
    let mut out = Vec::new();
    let dir = |elevation_deg: f64, azimuth_deg: f64| {
        let (e, a) = (elevation_deg.to_radians(), azimuth_deg.to_radians());
        DVec3::new(e.cos() * a.cos(), e.sin(), e.cos() * a.sin())
    };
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

fn fine_view() -> Scheme {
    Scheme {
        step: 0.4,
        growth: 0.08,
        max_depth: 0.15,
        nodes: 12,
    }
}

fn fine_sun() -> Scheme {
    Scheme {
        step: 0.7,
        growth: 0.1,
        max_depth: f64::INFINITY,
        nodes: 12,
    }
}

#[test]
#[ignore]
fn explore_first_order() {
    let cases = cases();
    let fine: Vec<DVec3> = cases
        .iter()
        .map(|(atm, eye, view, sun)| {
            first_order_with(
                atm,
                &fine_view(),
                &fine_sun(),
                *eye,
                *view,
                *sun,
                f64::INFINITY,
                true,
            )
            .radiance
        })
        .collect();
    let mut variants = vec![(FIRST_ORDER_SCHEME, SUN_SCHEME)];
    for (vs, vg, vd, vn) in [
        (1.0, 0.2, 0.5, 8),
        (1.5, 0.25, 0.7, 8),
        (2.0, 0.3, 1.0, 8),
        (1.0, 0.2, 0.5, 6),
        (1.5, 0.25, 0.5, 6),
    ] {
        for (ss, sg, sn) in [
            (2.0, 0.25, 8),
            (3.0, 0.3, 8),
            (2.0, 0.25, 6),
            (3.0, 0.4, 6),
            (4.0, 0.5, 8),
        ] {
            variants.push((
                Scheme {
                    step: vs,
                    growth: vg,
                    max_depth: vd,
                    nodes: vn,
                },
                Scheme {
                    step: ss,
                    growth: sg,
                    max_depth: f64::INFINITY,
                    nodes: sn,
                },
            ));
        }
    }
    for (v, s) in variants {
        let start = std::time::Instant::now();
        let got: Vec<DVec3> = cases
            .iter()
            .map(|(atm, eye, view, sun)| {
                first_order_with(atm, &v, &s, *eye, *view, *sun, f64::INFINITY, true).radiance
            })
            .collect();
        let per_ray = start.elapsed().as_secs_f64() / cases.len() as f64;
        let mut worst = 0.0f64;
        for (g, f) in got.iter().zip(&fine) {
            if f.max_element() > 0.0 {
                worst =
                    worst.max(((*g - *f).abs() / f.abs().max(DVec3::splat(1e-300))).max_element());
            }
        }
        println!(
            "view {v:?} sun {s:?}: worst {worst:.2e}, {:.3} ms a ray",
            per_ray * 1e3
        );
    }
}

fn second_order_cases() -> Vec<(Atmosphere, DVec3, DVec3, DVec3)> {
    cases().into_iter().step_by(13).collect()
}

fn run_second(pick: &[(Atmosphere, DVec3, DVec3, DVec3)], counts: &Counts) -> (Vec<DVec3>, f64) {
    let start = std::time::Instant::now();
    let out = pick
        .iter()
        .map(|(atm, eye, view, sun)| {
            second_order(atm, *eye, *view, *sun, f64::INFINITY, true, counts)
        })
        .collect();
    (out, start.elapsed().as_secs_f64() / pick.len() as f64)
}

fn run_second_parallel(pick: &[(Atmosphere, DVec3, DVec3, DVec3)], counts: &Counts) -> Vec<DVec3> {
    let half = pick.len() / 2;
    std::thread::scope(|scope| {
        let a = scope.spawn(|| run_second(&pick[..half], counts).0);
        let b = run_second(&pick[half..], counts).0;
        let mut a = a.join().unwrap();
        a.extend(b);
        a
    })
}

fn worst(a: &[DVec3], b: &[DVec3]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(a, b)| ((*a - *b).abs() / b.abs().max(DVec3::splat(1e-300))).max_element())
        .fold(0.0, f64::max)
}

fn variant() -> Counts {
    let mut c = Counts::STANDARD;
    let get = |k: &str| std::env::var(k).ok().map(|v| v.parse::<f64>().unwrap());
    if let Some(v) = get("OUTER_STEP") {
        c.outer.step = v;
    }
    if let Some(v) = get("OUTER_GROWTH") {
        c.outer.growth = v;
    }
    if let Some(v) = get("OUTER_NODES") {
        c.outer.nodes = v as usize;
    }
    if let Some(v) = get("INNER_STEP") {
        c.inner.step = v;
    }
    if let Some(v) = get("INNER_GROWTH") {
        c.inner.growth = v;
    }
    if let Some(v) = get("INNER_DEPTH") {
        c.inner.max_depth = v;
    }
    if let Some(v) = get("INNER_NODES") {
        c.inner.nodes = v as usize;
    }
    if let Some(v) = get("LIMB_STEP") {
        c.limb.step = v;
    }
    if let Some(v) = get("LIMB_GROWTH") {
        c.limb.growth = v;
    }
    if let Some(v) = get("THETA") {
        c.sphere.theta_nodes = v as usize;
    }
    if let Some(v) = get("PHI") {
        c.sphere.phi_nodes = v as usize;
    }
    if let Some(v) = get("PHI_SEG") {
        c.sphere.phi_segments = v as usize;
    }
    if let Some(v) = get("RING") {
        c.sphere.ring_peak_limit = v;
    }
    if let Ok(v) = std::env::var("PEAK") {
        let v: Vec<f64> = v.split(',').map(|x| x.parse().unwrap()).collect();
        c.sphere.peak_cuts = [v[0], v[1], v[2]];
    }
    c
}

#[test]
#[ignore]
fn explore_second_order() {
    use std::sync::atomic::Ordering::Relaxed;
    let pick = second_order_cases();
    let counts = variant();
    for c in &super::second_order::COUNTERS {
        c.store(0, Relaxed);
    }
    let only: Option<Vec<usize>> = std::env::var("CASES")
        .ok()
        .map(|v| v.split(',').map(|x| x.parse().unwrap()).collect());
    let (standard, per_ray) = match &only {
        None => run_second(&pick, &counts),
        Some(list) => {
            let sub: Vec<_> = list.iter().map(|&i| pick[i]).collect();
            let (got, t) = run_second(&sub, &counts);
            let mut all = vec![DVec3::ONE; pick.len()];
            for (k, &i) in list.iter().enumerate() {
                all[i] = got[k];
            }
            (all, t)
        }
    };
    let c: Vec<usize> = super::second_order::COUNTERS
        .iter()
        .map(|c| c.load(Relaxed))
        .collect();
    println!(
        "{} rays, {:.1} ms a ray; outer nodes {:.1} a ray, directions {:.0} a node, inner nodes {:.1} a direction",
        pick.len(),
        per_ray * 1e3,
        c[0] as f64 / pick.len() as f64,
        c[1] as f64 / c[0] as f64,
        c[2] as f64 / c[1] as f64
    );
    let path = "/tmp/atmosphere_refined.txt";
    let refined: Vec<DVec3> = match std::fs::read_to_string(path) {
        Ok(text) => text
            .lines()
            .map(|l| {
                let v: Vec<f64> = l.split(' ').map(|x| x.parse().unwrap()).collect();
                DVec3::new(v[0], v[1], v[2])
            })
            .collect(),
        Err(_) => {
            let r = run_second_parallel(&pick, &Counts::STANDARD.refined());
            let text: String = r
                .iter()
                .map(|v| format!("{:e} {:e} {:e}\n", v.x, v.y, v.z))
                .collect();
            std::fs::write(path, text).unwrap();
            r
        }
    };
    if only.is_none() {
        println!("vs refined {:.2e}", worst(&standard, &refined));
    }
    for (i, (atm, eye, view, sun)) in pick.iter().enumerate() {
        if only.as_ref().is_some_and(|l| !l.contains(&i)) {
            continue;
        }
        let first = first_order(atm, *eye, *view, *sun, f64::INFINITY, true).radiance;
        println!(
            "{:.2e} (2nd/1st {:.3}): {} h {:.0} view {view:.3} sun {sun:.3}",
            worst(&standard[i..=i], &refined[i..=i]),
            (refined[i] / first).max_element(),
            atm.ground_radius,
            eye.length() - atm.ground_radius
        );
    }
}

#[test]
#[ignore]
fn explore_nan() {
    let atm = Atmosphere::earth();
    let eye = DVec3::new(0.0, atm.ground_radius + 1.0, 0.0);
    let up = DVec3::Y;
    let v = second_order(&atm, eye, up, up, f64::INFINITY, true, &Counts::STANDARD);
    println!("{v}");
    let f = first_order(&atm, eye, up, up, f64::INFINITY, true);
    println!("{f:?}");
}

#[test]
#[ignore]
fn explore_nan2() {
    use super::sphere::*;
    let up = DVec3::Y;
    let mut rule = Vec::new();
    let peaks = [
        Peak {
            dir: up,
            width: 0.2,
        },
        Peak {
            dir: up,
            width: 0.2,
        },
    ];
    let counts = Counts::STANDARD.sphere;
    sphere_rule(
        up,
        DVec3::X,
        (0.0, std::f64::consts::PI),
        &[1.7],
        &peaks,
        &counts,
        &mut rule,
    );
    for (d, w) in &rule {
        if !d.is_finite() || !w.is_finite() {
            println!("{d} {w}");
        }
    }
    let atm = Atmosphere::earth();
    let eye = DVec3::new(0.0, atm.ground_radius + 100.0, 0.0);
    for (d, _) in &rule {
        let f = first_order(&atm, eye, *d, up, f64::INFINITY, true);
        if !f.radiance.is_finite() {
            println!("{d}: {f:?}");
        }
    }
}

#[test]
#[ignore]
fn explore_nan3() {
    let atm = Atmosphere::earth();
    let table = super::sun_table::sun_table(&atm);
    for h in [0.0, 1.0, 100.0, 50_000.0, 99_999.0, 100_000.0] {
        for mu in [1.0, 0.999999, 0.5, 0.0, -0.1] {
            let t = table.transmittance(atm.ground_radius + h, mu);
            if !t.is_finite() {
                println!("{h} {mu} {t}");
            }
        }
    }
}

#[test]
#[ignore]
fn explore_rule_size() {
    use super::sphere::*;
    let atm = Atmosphere::earth();
    for h in [1.0, 1500.0, 20_000.0, 80_000.0] {
        let r = atm.ground_radius + h;
        let thetas = super::second_order::polar_cuts_for_test(&atm, &Counts::STANDARD, r);
        let up = DVec3::Y;
        let sun = DVec3::new(0.819, 0.574, 0.0);
        let view = DVec3::new(0.663, 0.5, 0.557);
        let peaks = [
            Peak {
                dir: sun,
                width: 0.2,
            },
            Peak {
                dir: view,
                width: 0.2,
            },
        ];
        let mut rule = Vec::new();
        sphere_rule(
            up,
            DVec3::X,
            (0.0, std::f64::consts::PI),
            &thetas,
            &peaks,
            &Counts::STANDARD.sphere,
            &mut rule,
        );
        let mut none = Vec::new();
        sphere_rule(
            up,
            DVec3::X,
            (0.0, std::f64::consts::PI),
            &thetas,
            &[],
            &Counts::STANDARD.sphere,
            &mut none,
        );
        println!(
            "h {h}: {} polar cuts, {} directions ({} without peaks)",
            thetas.len(),
            rule.len(),
            none.len()
        );
    }
}
