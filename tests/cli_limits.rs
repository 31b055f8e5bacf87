//! `epigraph render` with figures over the device's limits, a parameter outside its range (a
//! switch or selector too, where the variant's switch would replace it) and an override that
//! contradicts the scene or the variant: exit 1 with a positioned message, no panic.

mod cli_support;

use cli_support::{epigraph, position, scratch, text};

const SCENE: &str = "graphs/scenes/spot_colonnade.ron";

/// Renders with `args` after the scene and the lavapipe profile; returns stderr after
/// checking the exit code is 1 and nothing panicked.
fn fails(args: &[&str]) -> String {
    let dir = scratch(&format!(
        "limits_{}",
        args.join("_").replace(['=', '.'], "_")
    ));
    let png = dir.join("r.png");
    let mut all = vec!["render", "--scene", SCENE, "--profile", "lavapipe"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--out", png.to_str().unwrap()]);
    let out = epigraph(&all);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    assert!(!png.exists(), "{args:?} wrote an image");
    stderr
}

fn first_line(stderr: &str) -> &str {
    stderr.lines().next().unwrap_or("")
}

#[test]
fn a_screen_wider_than_the_2d_limit() {
    let e = fails(&["--size", "65536x1"]);
    assert_eq!(
        first_line(&e),
        format!(
            "{}: width of `back_buffer` `screen.w` gives 65536: over the \
         device's max_texture_dimension_2d 8192",
            position("graphs/frame.ron", "name: \"back_buffer\"", "screen.w\"")
        )
    );
}

#[test]
fn a_screen_over_the_limit_both_ways() {
    let e = fails(&["--size", "100000x100000"]);
    assert!(
        e.contains(&format!(
            "{}: height of `back_buffer` `screen.h` gives 100000: over the \
             device's max_texture_dimension_2d 8192",
            position("graphs/frame.ron", "name: \"back_buffer\"", "screen.h\"")
        )),
        "{e}"
    );
}

#[test]
fn samples_over_the_2d_limit() {
    let e = fails(&["--size", "32x18", "--set", "samples=1000000"]);
    assert_eq!(
        first_line(&e),
        "graphs/epipolar.ron:82:60: width of `scatter/coordinates` `samples` gives 1000000: over \
         the device's max_texture_dimension_2d 8192"
    );
}

#[test]
fn a_shadow_map_over_the_2d_limit() {
    let e = fails(&["--size", "32x18", "--set", "shadow.size=32768"]);
    assert_eq!(
        first_line(&e),
        format!(
            "{}: width of `shadow_map` `shadow.size` gives 32768: over the \
         device's max_texture_dimension_2d 8192",
            position(
                "graphs/frame.ron",
                "name: \"shadow_map\", format",
                "shadow.size\""
            )
        )
    );
}

#[test]
fn a_point_light_table_over_the_2d_limit() {
    let e = fails(&["--size", "32x18", "--set", "table.size=100000"]);
    assert_eq!(
        first_line(&e),
        format!(
            "{}: width of `point_light_table` `table.size` gives 100000: over \
         the device's max_texture_dimension_2d 8192",
            position(
                "graphs/frame.ron",
                "name: \"point_light_table\", format",
                "table.size\""
            )
        )
    );
}

#[test]
fn a_fixup_list_over_the_storage_binding_limit() {
    let e = fails(&["--size", "8192x8192"]);
    assert_eq!(
        first_line(&e),
        "graphs/epipolar.ron:103:37: `scatter/fixup_list` is 268435456 bytes and bound as \
         storage: over the device's max_storage_buffer_binding_size 134217728"
    );
}

#[test]
fn a_negative_refine_threshold_is_outside_its_range() {
    let e = fails(&["--size", "32x18", "--set", "refine_threshold=-1"]);
    assert_eq!(
        first_line(&e),
        "--set:1:1: parameter `refine_threshold` is -1 (set): expected at least 0 (its range, \
         declared at graphs/epipolar.ron:52:29)"
    );
}

#[test]
fn the_light_kind_follows_the_scene() {
    let e = fails(&["--size", "32x18", "--set", "point_light=0"]);
    assert_eq!(
        first_line(&e),
        "--set:1:1: `point_light` is set by the scene (to 1): overriding it to 0 contradicts \
         the scene's light and medium; change the scene file instead"
    );
}

/// Where `graph` declares the range of `name`: `file:line:column` of its `(min: ...)`.
fn range_at(graph: &str, name: &str) -> String {
    position(graph, &format!("\"{name}\": (min:"), "(min:")
}

/// Switches and selectors out of their ranges are refused at the `--set`, though the
/// variant's own switches (`epipolar`: use_trees 1, method 0) would replace them.
#[test]
fn switches_and_selectors_outside_their_ranges() {
    let trees = range_at("graphs/epipolar.ron", "use_trees");
    let method = range_at("graphs/frame.ron", "method");
    let cases = [
        (
            "use_trees=-1",
            format!(
                "--set:1:1: parameter `use_trees` is -1 (set): expected a whole number from 0 \
                 to 1 (its range, declared at {trees})"
            ),
        ),
        (
            "use_trees=3.5",
            format!(
                "--set:1:1: parameter `use_trees` is 3.5 (set): expected a whole number from 0 \
                 to 1 (its range, declared at {trees})"
            ),
        ),
        (
            "method=1e9",
            format!(
                "--set:1:1: parameter `method` is 1000000000 (set): expected a whole number \
                 from 0 to 2 (its range, declared at {method})"
            ),
        ),
    ];
    for (set, message) in cases {
        let e = fails(&["--size", "32x18", "--set", set]);
        assert_eq!(first_line(&e), message, "{set}");
    }
}

#[test]
fn a_switch_the_variant_sets_cannot_be_overridden() {
    let e = fails(&["--size", "32x18", "--set", "use_trees=0"]);
    assert_eq!(
        first_line(&e),
        "--set:1:1: `use_trees` is set by the variant `epipolar` (to 1): overriding it to 0 \
         would not reach the frame; pick the variant epipolar_no_trees, \
         epipolar_no_trees_uncolored instead"
    );
}
