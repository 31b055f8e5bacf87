//! A graph of compute, fullscreen, buffer and copy passes whose exact output is known.
//!
//! What each test checks:
//! - `compute_fullscreen_and_copy_outputs_match_texel_by_texel`: compute -> fullscreen (uniform,
//!   `textureLoad`) -> copy, and a storage buffer of row sums: 0 texels differ
//! - `allocated_bytes_equal_the_plan`: `allocated_bytes()` == `plan.memory.allocated_bytes`

mod common;

use common::{executor, plan, ramp, Shade};

const SHADE: Shade = Shade::new(2.0, 0.5);

#[test]
fn compute_fullscreen_and_copy_outputs_match_texel_by_texel() {
    let plan = plan("known.ron", &[]);
    let mut ex = executor(&plan);
    ex.set_uniform("shade", &SHADE).unwrap();
    ex.run_frame().unwrap();
    let out = ex.read_f32("final").unwrap();
    assert_eq!((out.width, out.height, out.channels), (16, 8, 4));
    let mut wrong = 0;
    for y in 0..8 {
        for x in 0..16 {
            let expected = [ramp(x, y) * 2.0 + 0.5, x as f32 + 0.5, y as f32 + 0.5, 1.0];
            if out.texel(x, y) != expected {
                wrong += 1;
            }
        }
    }
    assert_eq!(wrong, 0, "texels differing from the known output");
    let sums = ex.read_f32("row_sums").unwrap();
    let expected: Vec<f32> = (0..8).map(|y| (0..16).map(|x| ramp(x, y)).sum()).collect();
    assert_eq!(sums.data, expected);
}

#[test]
fn allocated_bytes_equal_the_plan() {
    let plan = plan("known.ron", &[]);
    let ex = executor(&plan);
    // ramp 16x8x4 + shaded and final 16x8x16 each (no two can share a slot) + 32-byte arena.
    assert_eq!(ex.allocated_bytes(), plan.memory.allocated_bytes);
    assert_eq!(
        ex.allocated_bytes(),
        16 * 8 * 4 + 2 * 16 * 8 * 16 + plan.arena.size
    );
}

#[test]
fn uniform_size_is_checked_against_the_shader() {
    let plan = plan("known.ron", &[]);
    let mut ex = executor(&plan);
    assert_eq!(ex.uniform_size("shade"), Some(16));
    let err = ex
        .set_uniform("shade", &[1.0f32; 3])
        .unwrap_err()
        .to_string();
    assert_eq!(
        err,
        "uniform block `shade`: the host value has 12 bytes but the shader's struct has 16"
    );
    let err = ex.run_frame().unwrap_err().to_string();
    assert_eq!(err, "uniform block(s) never set: shade");
    let err = ex.set_uniform("nope", &SHADE).unwrap_err().to_string();
    assert!(
        err.starts_with("no pass binds a uniform block named `nope`"),
        "{err}"
    );
}
