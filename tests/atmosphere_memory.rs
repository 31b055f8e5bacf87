//! Memory of the atmosphere's tables, asserted to the byte at each table profile of
//! graphs/sky_profiles.ron: each table is its texels times 8 bytes (four 16-bit floats; the
//! optical-depth table two 32-bit floats), kept across frames apart from the transients, and
//! a scene of homogeneous medium plans none of them. No GPU: the plans are compiled alone.

mod plan_support;

use epigraph_frame::{FrameSpec, Variant};
use epigraph_graph::accounting::Accounting;
use epigraph_graph::plan::{Plan, Role};
use epigraph_graph::ParamSet;
use plan_support::{root, scene};

/// The frame's plan with the sky pass drawing the air (`shafts` 0: the light shafts,
/// docs/outdoor.md, read the transmittance and multiple-scattering tables alone).
fn plan(scene_name: &str, profile: &str, extra: &[(&str, f64)]) -> Plan {
    let variant = Variant::by_name("epipolar").unwrap_or_else(|e| panic!("{e}"));
    let mut spec = FrameSpec::new(&root(), variant);
    let mut params = ParamSet::profile(&root().join("graphs/sky_profiles.ron"), profile)
        .unwrap_or_else(|e| panic!("{e}"))
        .with("screen.w", 1280.0)
        .with("screen.h", 720.0)
        .with("shafts", 0.0);
    for (name, value) in extra {
        params = params.with(name, *value);
    }
    spec.params = params;
    spec.compile(&scene(scene_name))
        .unwrap_or_else(|e| panic!("{scene_name} at {profile}: {e}"))
}

/// Bytes of every live atmosphere table in `plan`, by local name (the sky's own, and those
/// the frame maps for the light shafts under their own names).
fn tables(plan: &Plan) -> Vec<(String, u64)> {
    const MAPPED: [&str; 2] = ["transmittance_table", "multiple_scattering_table"];
    plan.resources
        .iter()
        .filter(|r| {
            let sky = r.name.starts_with("sky/") && r.name.ends_with("_table");
            r.lifetime.is_some() && (sky || MAPPED.contains(&r.name.as_str()))
        })
        .map(|r| {
            assert_eq!(r.role, Role::History, "{} is kept across frames", r.name);
            let local = r.name.strip_prefix("sky/").unwrap_or(&r.name);
            (local.to_owned(), r.bytes)
        })
        .collect()
}

#[test]
fn every_table_takes_its_texels_times_eight_bytes_at_every_profile() {
    // (profile, transmittance w x h, multiple scattering side, sky view w x h, aerial side)
    let profiles = [
        ("sky_low", (128, 32), 16, (96, 54), 16),
        ("sky_published", (256, 64), 32, (192, 108), 32),
        ("sky_high", (512, 128), 64, (384, 216), 64),
    ];
    let rule = Accounting::slides();
    for (profile, (tw, th), ms, (sw, sh), ap) in profiles {
        let p = plan("outdoor", profile, &[]);
        let expected = vec![
            ("transmittance_table".to_owned(), tw * th * 8),
            ("multiple_scattering_table".to_owned(), ms * ms * 8),
            ("sky_view_table".to_owned(), sw * sh * 8),
            ("aerial_perspective_table".to_owned(), ap * ap * ap * 8),
        ];
        let mut got = tables(&p);
        got.sort();
        let mut want = expected.clone();
        want.sort();
        assert_eq!(got, want, "{profile}");
        // The sky's output is the frame's, as the scattering's is: the technique is the tables.
        let technique = rule.technique(&p);
        let sum: u64 = expected.iter().map(|(_, b)| b).sum();
        assert_eq!(technique.requested_bytes, sum, "{profile}");
        assert_eq!(
            technique.allocated_bytes, sum,
            "{profile}: tables never alias"
        );
    }
    // The published sizes: 131,072 + 8,192 + 165,888 + 262,144 bytes.
    let published = rule.technique(&plan("outdoor", "sky_published", &[]));
    assert_eq!(published.requested_bytes, 567_296);
}

#[test]
fn the_outdoor_epipolar_table_is_planned_only_when_asked_for() {
    let with = plan(
        "outdoor",
        "sky_published",
        &[("atmosphere.optical_depth", 1.0)],
    );
    let optical = tables(&with)
        .into_iter()
        .find(|(n, _)| n == "optical_depth_table")
        .map(|(_, b)| b);
    assert_eq!(optical, Some(1024 * 1024 * 8), "RG32F, 1024 x 1024");
    let without = plan("outdoor", "sky_published", &[]);
    assert!(tables(&without)
        .iter()
        .all(|(n, _)| n != "optical_depth_table"));
}

#[test]
fn a_homogeneous_medium_plans_no_sky() {
    let p = plan("sun_occluders", "sky_published", &[]);
    assert!(tables(&p).is_empty(), "{:?}", tables(&p));
    assert!(p.passes.iter().all(|pass| !pass.name.starts_with("sky/")));
}
