//! Draw viewports, texture-region copies and WGSL `override` constants on the GPU: exactly
//! the rectangle drawn or copied changes, constants reach the pipeline, and constants the
//! shader does not declare (or leaves without a default) are load errors at their place.

mod common;

use common::{executor, graph_path, plan, shader_root};
use epigraph_resources::{ExecError, Executor};

/// Reads `name` back (one channel) and lists every texel differing from `expected`, as
/// `(x, y, got, expected)`, after checking its size.
fn wrong_texels(
    ex: &Executor,
    name: &str,
    size: (u32, u32),
    expected: impl Fn(u32, u32) -> f32,
) -> Vec<(u32, u32, f32, f32)> {
    let out = ex.read_f32(name).unwrap();
    assert_eq!((out.width, out.height, out.channels), (size.0, size.1, 1));
    let mut wrong = Vec::new();
    for y in 0..size.1 {
        for x in 0..size.0 {
            let (got, want) = (out.texel(x, y)[0], expected(x, y));
            if got != want {
                wrong.push((x, y, got, want));
            }
        }
    }
    wrong
}

/// Whether texel (x, y) lies in the rectangle x0..x1, y0..y1.
fn inside(x: u32, y: u32, (x0, x1): (u32, u32), (y0, y1): (u32, u32)) -> bool {
    (x0..x1).contains(&x) && (y0..y1).contains(&y)
}

/// The fill of both viewport targets.
fn filled(x: u32, y: u32) -> f32 {
    (5000 + x + 16 * y) as f32
}

#[test]
fn a_fullscreen_viewport_changes_exactly_its_rectangle() {
    let plan = plan("dr_viewports.ron", &[]);
    let mut ex = executor(&plan);
    ex.run_frame().unwrap();
    // Viewport x 4..12, y 2..6: the fragment writes its own x + 100 y there.
    let wrong = wrong_texels(&ex, "vp_full", (16, 8), |x, y| {
        if inside(x, y, (4, 12), (2, 6)) {
            (x + 100 * y) as f32
        } else {
            filled(x, y)
        }
    });
    assert!(wrong.is_empty(), "{} texels wrong: {wrong:?}", wrong.len());
}

#[test]
fn a_render_viewport_maps_clip_space_into_its_rectangle() {
    let plan = plan("dr_viewports.ron", &[]);
    let mut ex = executor(&plan);
    ex.run_frame().unwrap();
    // NDC -0.5..0.5 of the viewport x 8..16, y 0..8 is x 10..14, y 2..6; a scissor without
    // the viewport transform would give x 8..12 instead. BASE = 3000 is a pipeline constant.
    let wrong = wrong_texels(&ex, "vp_quad", (16, 8), |x, y| {
        if inside(x, y, (10, 14), (2, 6)) {
            (3000 + x + 100 * y) as f32
        } else {
            filled(x, y)
        }
    });
    assert!(wrong.is_empty(), "{} texels wrong: {wrong:?}", wrong.len());
}

#[test]
fn override_constants_reach_the_pipeline() {
    // (x + 10 y) * SCALE + OFFSET; at (3, 1): 13 * 2.5 + 7 and 13 * 2.5 + 9.
    for (graph, offset, at_3_1) in [
        ("dr_constants.ron", 7.0, 39.5),
        ("dr_constants_offset.ron", 9.0, 41.5),
    ] {
        let plan = plan(graph, &[]);
        let mut ex = executor(&plan);
        ex.run_frame().unwrap();
        assert_eq!(
            ex.read_f32("scaled").unwrap().texel(3, 1),
            [at_3_1],
            "{graph}"
        );
        let wrong = wrong_texels(&ex, "scaled", (8, 2), |x, y| {
            (x + 10 * y) as f32 * 2.5 + offset
        });
        assert!(
            wrong.is_empty(),
            "{graph}: {} wrong: {wrong:?}",
            wrong.len()
        );
    }
}

/// 1-based line and column of the first `needle` in `src`, plus `shift` columns.
fn position(src: &str, needle: &str, shift: usize) -> (usize, usize) {
    let byte = src
        .find(needle)
        .unwrap_or_else(|| panic!("`{needle}` not in the graph"));
    let before = &src[..byte];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().unwrap().chars().count() + 1;
    (line, column + shift)
}

#[test]
fn constants_the_shader_does_not_take_are_load_errors_at_their_place() {
    let name = "dr_constant_errors.ron";
    let plan = plan(name, &[]);
    let err = match Executor::new(common::gpu(), &plan, &shader_root()) {
        Err(e @ ExecError::Load(_)) => e,
        Err(e) => panic!("expected load errors, got {e}"),
        Ok(_) => panic!("expected load errors, the executor was built"),
    };
    let errors: Vec<String> = err.load_errors().iter().map(|e| e.to_string()).collect();
    let text = errors.join("\n");
    let path = graph_path(name);
    let src = std::fs::read_to_string(&path).unwrap();
    let at = |(line, column): (usize, usize)| format!("{}:{line}:{column}", path.display());
    // A constant is located at its value: the `1` of `"BOGUS": 1`.
    let bogus = at(position(&src, "\"BOGUS\": 1", "\"BOGUS\": ".len()));
    let gain = at(position(&src, "\"GAIN\": 2", "\"GAIN\": ".len()));
    // An unset `override` is located at the pass.
    let unset = at(position(&src, "(\n            name: \"unset\"", 0));
    let expected = [
        format!(
            "{bogus}: pass `undeclared`, shader `dr_scale.wgsl`: constant `BOGUS` is not an \
             `override` of the shader; it declares SCALE, OFFSET"
        ),
        format!(
            "{unset}: pass `unset`, shader `dr_unset.wgsl`: `override SCALE` has no default: \
             set it in the pass's `constants`"
        ),
        format!(
            "{gain}: pass `none`, shader `known_fill.wgsl`: constant `GAIN` is not an \
             `override` of the shader; it declares none"
        ),
    ];
    for e in &expected {
        assert!(errors.contains(e), "missing\n  {e}\nin\n{text}");
    }
    assert_eq!(errors.len(), 3, "{text}");
}

/// The expected `b` after copying x 8..16, y 2..6 of `a` (16x8, 1000 + x + 100 y) into it
/// (32x8, 20000 + x + 100 y).
fn copied(x: u32, y: u32) -> f32 {
    if inside(x, y, (8, 16), (2, 6)) {
        (1000 + x + 100 * y) as f32
    } else {
        (20000 + x + 100 * y) as f32
    }
}

#[test]
fn a_region_copy_changes_exactly_its_rectangle_of_the_destination() {
    let plan = plan("dr_copy_one_fill.ron", &[]);
    let mut ex = executor(&plan);
    ex.run_frame().unwrap();
    let wrong = wrong_texels(&ex, "b", (32, 8), copied);
    assert!(wrong.is_empty(), "{} texels wrong: {wrong:?}", wrong.len());
}

/// The region copy keeps the destination's other texels, so it must be ordered after the
/// pass that wrote them even when nothing else orders the two.
#[test]
fn a_region_copy_is_ordered_after_the_destinations_writer() {
    let plan = plan("dr_copy.ron", &[]);
    let mut ex = executor(&plan);
    ex.run_frame().unwrap();
    let wrong = wrong_texels(&ex, "b", (32, 8), copied);
    assert!(wrong.is_empty(), "{} texels wrong: {wrong:?}", wrong.len());
}
