//! Every uniform-binding mode reads the same values: a kernel whose loop bound, branch and
//! array index come from a uniform block (read in the entry point and in a helper) writes the
//! sums a CPU loop computes, bound as uniforms, as storage and as storage copied at the entry
//! point, for two value sets in a row (a mode that kept the first values would fail the second);
//! a fragment stage draws the same sums (in `storage-copied`, reading uniform buffers through
//! the opaque index).

mod common;

use bytemuck::{Pod, Zeroable};
use common::{gpu, plan, shader_root};
use epigraph_resources::{Executor, UniformBinding};

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Steer {
    count: u32,
    flip: u32,
    scale: f32,
    pad: f32,
    weights: [[f32; 4]; 4],
}

fn steer(count: u32, flip: bool, scale: f32) -> Steer {
    let mut weights = [[0.0; 4]; 4];
    for (i, w) in weights.iter_mut().enumerate() {
        w[0] = 0.5 + i as f32;
    }
    Steer {
        count,
        flip: u32::from(flip),
        scale,
        pad: 0.0,
        weights,
    }
}

fn expected(s: &Steer) -> Vec<f32> {
    (0..64u32)
        .map(|thread| {
            let sum: f32 = (0..s.count)
                .map(|i| {
                    let w = s.weights[((i + thread) % 4) as usize][0] * i as f32;
                    if s.flip != 0 {
                        -w
                    } else {
                        w
                    }
                })
                .sum();
            sum * s.scale
        })
        .collect()
}

#[test]
fn every_binding_mode_reads_the_values_the_host_set() {
    let plan = plan("uniform_modes.ron", &[]);
    for mode in UniformBinding::ALL {
        let mut ex = Executor::with_uniform_binding(gpu(), &plan, &shader_root(), mode)
            .unwrap_or_else(|e| panic!("{mode}: {e}"));
        assert_eq!(ex.uniform_binding(), mode);
        assert_eq!(ex.uniforms_as_storage(), mode != UniformBinding::Uniform);
        let opaque = mode == UniformBinding::StorageCopied;
        let expected_opaque: &[&str] = if opaque { &["steered_fragment"] } else { &[] };
        assert_eq!(ex.opaque_uniform_passes(), expected_opaque, "{mode}");
        for values in [steer(7, false, 2.0), steer(13, true, 0.25)] {
            ex.set_uniform("steer", &values).unwrap();
            ex.run_frame().unwrap();
            let bytes = ex.read_bytes("sums").unwrap();
            let got: &[f32] = bytemuck::cast_slice(&bytes);
            assert_eq!(
                got,
                expected(&values).as_slice(),
                "{mode}, count {}",
                values.count
            );
            let drawn = ex.read_f32("drawn_sums").unwrap();
            assert_eq!(
                drawn.data,
                expected(&values),
                "{mode}, fragment, count {}",
                values.count
            );
        }
    }
}
