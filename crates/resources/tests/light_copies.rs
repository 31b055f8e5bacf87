//! Copies of a repeated subgraph on the GPU: each copy's pass binds the uniform block its
//! declaration maps (`light` -> `light{i}`) and adds its value into one target by additive
//! blending, in every way the executor binds uniform blocks.

mod common;

use bytemuck::{Pod, Zeroable};
use common::{gpu, plan, shader_root};
use epigraph_resources::{Executor, UniformBinding};

/// The `light` block of `tests/shaders/light_copy.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Light {
    value: [f32; 4],
}

#[test]
fn each_copy_adds_its_own_block_into_the_sum() {
    let plan = plan("light_copies.ron", &[]);
    assert_eq!(plan.uniforms, ["light1", "light2", "light3"]);
    for mode in UniformBinding::ALL {
        let ex = Executor::with_uniform_binding(gpu(), &plan, &shader_root(), mode)
            .unwrap_or_else(|e| panic!("{mode}: {e}"));
        sums_of_three_lights(ex, mode);
    }
}

/// Two frames of the three lights, each texel of the sum checked.
fn sums_of_three_lights(mut ex: Executor, mode: UniformBinding) {
    // No block is registered under the WGSL name itself.
    assert_eq!(ex.uniform_size("light"), None);
    let mut frame = |values: [f32; 3]| {
        for (i, v) in values.iter().enumerate() {
            let light = Light {
                value: [*v, 2.0 * v, 0.0, 0.5],
            };
            ex.set_uniform(&format!("light{}", i + 1), &light).unwrap();
        }
        ex.run_frame().unwrap();
        let out = ex.read_f32("sum").unwrap();
        assert_eq!((out.width, out.height, out.channels), (4, 4, 4));
        let texels: Vec<Vec<f32>> = (0..16).map(|t| out.texel(t % 4, t / 4).to_vec()).collect();
        texels
    };
    // Replacing would leave the last light's value; one block for all would triple one.
    let sums = frame([1.0, 10.0, 100.0]);
    let all = |want: [f32; 4]| sums.iter().all(|t| *t == want);
    assert!(all([111.0, 222.0, 0.0, 1.5]), "{mode}: {sums:?}");
    let sums = frame([1.0, 20.0, 100.0]);
    let all = |want: [f32; 4]| sums.iter().all(|t| *t == want);
    assert!(all([121.0, 242.0, 0.0, 1.5]), "{mode}: {sums:?}");
}
