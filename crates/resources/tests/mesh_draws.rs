//! `Draw` passes of host geometry on the device: coverage, depth test and write, back-face
//! culling, draw tags, base vertex and first instance, and the positioned errors of vertex
//! layouts and geometry that do not match.
//!
//! What each test checks:
//! - `triangles_land_on_the_texels_they_cover_at_their_depth`: a triangle over the lower-left
//!   half at depth 0.25 (tint doubled by first instance 1) in front of a full-screen one at
//!   0.75 (drawn through base vertex 3); a clockwise triangle at 0.1 is culled and an untagged
//!   one at 0.0 is not drawn: every texel off the diagonal has the expected colour and depth
//! - `a_shader_input_without_an_attribute_is_an_error_at_the_pass`: names the input, its
//!   location, the geometry and where the geometry is declared
//! - `a_shader_input_of_another_scalar_kind_is_an_error`: f32 input, uint32x4 attribute
//! - `unknown_geometry_and_formats_are_compile_errors_at_their_position`
//! - `geometry_that_does_not_match_its_declaration_is_refused`: a missing and an extra
//!   attribute, a draw past the buffers, no geometry at all when a frame starts

mod common;

use common::{executor, gpu, graph_path, shader_root};
use epigraph_graph::{compile, load, load_str, ParamSet};
use epigraph_resources::{DrawRange, Executor, Geometry};
use wgpu::util::DeviceExt;

fn buffer(contents: &[u8], usage: wgpu::BufferUsages) -> wgpu::Buffer {
    gpu()
        .device
        .create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: None,
            contents,
            usage,
        })
}

const RED: [f32; 4] = [0.5, 0.0, 0.0, 1.0];
const BLUE: [f32; 4] = [0.0, 0.0, 1.0, 1.0];
const GREEN: [f32; 4] = [0.0, 1.0, 0.0, 1.0];
const WHITE: [f32; 4] = [1.0; 4];

/// Four triangles: lower-left half at 0.25 (red), full screen at 0.75 (blue), full screen
/// clockwise at 0.1 (green), full screen at 0.0 (white).
fn triangles() -> (Vec<[f32; 3]>, Vec<[f32; 4]>, Vec<u16>) {
    let big = |z| [[-1.0, -1.0, z], [3.0, -1.0, z], [-1.0, 3.0, z]];
    let mut positions = vec![[-1.0, -1.0, 0.25], [1.0, -1.0, 0.25], [-1.0, 1.0, 0.25]];
    positions.extend(big(0.75));
    let [a, b, c] = big(0.1);
    positions.extend([a, c, b]);
    positions.extend(big(0.0));
    let tints = [RED, BLUE, GREEN, WHITE]
        .iter()
        .flat_map(|t| [*t; 3])
        .collect();
    // The blue triangle's indices count from its base vertex.
    let indices = vec![0, 1, 2, 0, 1, 2, 6, 7, 8, 9, 10, 11];
    (positions, tints, indices)
}

fn draw(first: u32, base_vertex: i32, instances: std::ops::Range<u32>, tag: &str) -> DrawRange {
    DrawRange {
        first,
        count: 3,
        base_vertex,
        instances,
        tags: if tag.is_empty() {
            vec![]
        } else {
            vec![tag.to_owned()]
        },
    }
}

fn geometry() -> Geometry {
    let (positions, tints, indices) = triangles();
    let vertex = wgpu::BufferUsages::VERTEX;
    Geometry {
        attributes: vec![
            (
                "position".into(),
                buffer(bytemuck::cast_slice(&positions), vertex),
            ),
            ("tint".into(), buffer(bytemuck::cast_slice(&tints), vertex)),
        ],
        index: Some(buffer(
            bytemuck::cast_slice(&indices),
            wgpu::BufferUsages::INDEX,
        )),
        draws: vec![
            draw(0, 0, 1..2, "front"),
            draw(3, 3, 0..1, "front"),
            draw(6, 0, 0..1, "front"),
            draw(9, 0, 0..1, ""),
        ],
    }
}

#[test]
fn triangles_land_on_the_texels_they_cover_at_their_depth() {
    let plan = load(&graph_path("mesh.ron"))
        .and_then(|d| compile(&d, &ParamSet::default()))
        .unwrap();
    let mut ex = executor(&plan);
    ex.set_geometry("tris", geometry()).unwrap();
    ex.run_frame().unwrap();
    let color = ex.read_f32("color").unwrap();
    let depth = ex.read_f32("depth").unwrap();
    let mut checked = 0;
    for y in 0..8usize {
        for x in 0..8usize {
            if x == y {
                continue; // the red triangle's edge runs through these texel centres
            }
            // Texel centres left of the anti-diagonal from the top left are in NDC x + y < 0.
            let in_red = x < y;
            let (want, z) = if in_red {
                ([1.0, 0.0, 0.0, 2.0], 0.25)
            } else {
                (BLUE, 0.75)
            };
            let got = &color.data[(y * 8 + x) * 4..][..4];
            assert_eq!(got, want, "colour at ({x}, {y})");
            assert_eq!(depth.data[y * 8 + x], z, "depth at ({x}, {y})");
            checked += 1;
        }
    }
    assert_eq!(checked, 56);
}

/// The load error of mesh.ron with `from` replaced by `to` in the graph text.
fn load_error(from: &str, to: &str) -> String {
    let path = graph_path("mesh.ron");
    let text = std::fs::read_to_string(&path).unwrap().replace(from, to);
    let plan = load_str(&path, &text)
        .and_then(|d| compile(&d, &ParamSet::default()))
        .unwrap();
    Executor::new(gpu(), &plan, &shader_root())
        .map(|_| ())
        .expect_err("the plan loads")
        .to_string()
}

/// `mesh.ron:line:column` of `needle`'s first character on the first line holding `on`.
fn at(on: &str, needle: &str) -> String {
    let text = std::fs::read_to_string(graph_path("mesh.ron")).unwrap();
    let (i, line) = text
        .lines()
        .enumerate()
        .find(|(_, l)| l.contains(on))
        .unwrap();
    let path = graph_path("mesh.ron");
    format!(
        "{}:{}:{}",
        path.display(),
        i + 1,
        line.find(needle).unwrap() + 1
    )
}

/// Where the pass is declared: the `(` on the line before its name.
fn pass_at() -> String {
    let text = std::fs::read_to_string(graph_path("mesh.ron")).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let i = lines
        .iter()
        .position(|l| l.contains("name: \"draw\""))
        .unwrap()
        - 1;
    let path = graph_path("mesh.ron");
    format!(
        "{}:{}:{}",
        path.display(),
        i + 1,
        lines[i].find('(').unwrap() + 1
    )
}

#[test]
fn a_shader_input_without_an_attribute_is_an_error_at_the_pass() {
    let err = load_error("(name: \"tint\", format: \"float32x4\"), ", "");
    let expected = format!(
        "{}: pass `draw`: shader `mesh_tint.wgsl`, vertex entry `vs`: input `tint` \
         (@location(1)) has no attribute of that name in geometry `tris` (declared at {}: \
         position)",
        pass_at(),
        at("name: \"tris\"", "\"tris\"")
    );
    assert!(err.contains(&expected), "{err}\nexpected {expected}");
}

#[test]
fn a_shader_input_of_another_scalar_kind_is_an_error() {
    let err = load_error("format: \"float32x4\"", "format: \"uint32x4\"");
    let expected = format!(
        "{}: pass `draw`: shader `mesh_tint.wgsl`, vertex entry `vs`: input `tint` reads f32 \
         but attribute `tint` of geometry `tris` is uint32x4 (declared at {}), which a shader \
         reads as u32",
        pass_at(),
        at("name: \"tris\"", "\"tint\"")
    );
    assert!(err.contains(&expected), "{err}\nexpected {expected}");
}

/// The compile error of mesh.ron with `from` replaced by `to`.
fn compile_error(from: &str, to: &str) -> String {
    let path = graph_path("mesh.ron");
    let text = std::fs::read_to_string(&path).unwrap().replace(from, to);
    load_str(&path, &text)
        .and_then(|d| compile(&d, &ParamSet::default()))
        .map(|_| ())
        .expect_err("compiles")
        .to_string()
}

#[test]
fn unknown_geometry_and_formats_are_compile_errors_at_their_position() {
    let err = compile_error("geometry: \"tris\", only", "geometry: \"trees\", only");
    let expected = format!(
        "{}: pass `draw` draws unknown geometry `trees` (declared: tris)",
        at("kind: Draw", "\"tris\"")
    );
    assert_eq!(err, expected);
    let err = compile_error("\"float32x3\"", "\"float32x5\"");
    assert!(
        err.starts_with(&format!(
            "{}: unknown vertex format `float32x5` (expected one of: uint8,",
            at("name: \"tris\"", "\"float32x3\"")
        )),
        "{err}"
    );
    let err = compile_error("index: \"uint16\"", "index: \"uint8\"");
    assert_eq!(
        err,
        format!(
            "{}: unknown index format `uint8` (expected uint16 or uint32)",
            at("name: \"tris\"", "\"uint16\"")
        )
    );
}

#[test]
fn geometry_that_does_not_match_its_declaration_is_refused() {
    let plan = load(&graph_path("mesh.ron"))
        .and_then(|d| compile(&d, &ParamSet::default()))
        .unwrap();
    let mut ex = executor(&plan);
    let err = ex
        .run_frame()
        .map(|_| ())
        .expect_err("a frame without geometry ran");
    assert_eq!(
        err.to_string(),
        "geometry `tris` has not been set (call set_geometry); pass `draw` draws it"
    );
    let declared = at("name: \"tris\"", "\"tris\"");
    let mut missing = geometry();
    missing.attributes.remove(1);
    assert_eq!(
        ex.set_geometry("tris", missing).unwrap_err().to_string(),
        format!("geometry `tris` (declared at {declared}): attribute `tint` has no buffer")
    );
    let mut extra = geometry();
    let spare = extra.attributes[0].1.clone();
    extra.attributes.push(("uv".into(), spare));
    assert_eq!(
        ex.set_geometry("tris", extra).unwrap_err().to_string(),
        format!("geometry `tris` (declared at {declared}): attribute `uv` is not declared (declared: tint, position)")
    );
    let mut past = geometry();
    past.draws.push(draw(11, 0, 0..1, ""));
    assert_eq!(
        ex.set_geometry("tris", past).unwrap_err().to_string(),
        format!("geometry `tris` (declared at {declared}): draw 4 reads indices 11..14, past the buffers' 12")
    );
    assert!(ex.set_geometry("tris", geometry()).is_ok());
    assert!(ex
        .set_geometry("pyramids", geometry())
        .unwrap_err()
        .to_string()
        .starts_with("no geometry named `pyramids`"));
}
