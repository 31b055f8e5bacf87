//! Device limits only the shader decides, checked when the executor loads the plan: a
//! `Threads` dispatch's workgroups at the shader's workgroup size, and a uniform block's size.
//!
//! What each test checks:
//! - `threads_over_the_workgroup_limit_is_an_error_at_the_dispatch_expression`: one thread
//!   more than the device's workgroup limit times @workgroup_size(4) is refused at the
//!   `threads` expression's line and column; one thread fewer loads
//! - `a_uniform_block_over_the_binding_limit_is_an_error_at_the_pass`: a uniform block 16
//!   bytes over the limit that applies (uniform, or storage where blocks are bound as storage)
//!   is refused at the pass's declaration, naming the block and the limit; at the limit it loads

mod common;

use common::{gpu, graph_path, plan, shader_root};
use epigraph_resources::Executor;

/// The line and column of `needle`'s first character in a test graph (1-based).
fn position_of(graph: &str, needle: &str) -> (usize, usize) {
    let text = std::fs::read_to_string(graph_path(graph)).unwrap();
    let (line, row) = text
        .lines()
        .enumerate()
        .find_map(|(i, l)| l.find(needle).map(|c| (i + 1, c + 1)))
        .unwrap_or_else(|| panic!("`{needle}` not in {graph}"));
    (line, row)
}

#[test]
fn threads_over_the_workgroup_limit_is_an_error_at_the_dispatch_expression() {
    let max = gpu().device.limits().max_compute_workgroups_per_dimension;
    let fits = f64::from(max) * 4.0;
    let over = plan("threads_limit.ron", &[("threads", fits + 1.0)]);
    let err = Executor::new(gpu(), &over, &shader_root())
        .map(|_| ())
        .expect_err("one thread over the limit loads")
        .to_string();
    let (line, column) = position_of("threads_limit.ron", "threads\", 1, 1");
    let at = format!("threads_limit.ron:{line}:{column}: pass `many`: dispatch x `threads`");
    assert!(err.contains(&at), "{err}");
    let groups = u64::from(max) + 1;
    assert!(
        err.contains(&format!("{groups} workgroups of the shader's 4")),
        "{err}"
    );
    assert!(
        err.contains("max_compute_workgroups_per_dimension"),
        "{err}"
    );
    let at_limit = plan("threads_limit.ron", &[("threads", fits)]);
    assert!(Executor::new(gpu(), &at_limit, &shader_root()).is_ok());
}

/// A shader root holding `big_uniform.wgsl` with a uniform block of `bytes` (a multiple of 16).
fn big_uniform_root(bytes: u64) -> std::path::PathBuf {
    let root =
        std::env::temp_dir().join(format!("epigraph-uniform-{}-{bytes}", std::process::id()));
    std::fs::create_dir_all(&root).unwrap();
    let shader = format!(
        "struct Big {{ v: array<vec4<f32>, {}> }}\n\
         @group(0) @binding(0) var<uniform> big: Big;\n\
         @group(0) @binding(1) var<storage, read_write> marks: array<f32, 16>;\n\
         @compute @workgroup_size(1)\n\
         fn main() {{ marks[0] = big.v[0].x; }}\n",
        bytes / 16
    );
    std::fs::write(root.join("big_uniform.wgsl"), shader).unwrap();
    root
}

#[test]
fn a_uniform_block_over_the_binding_limit_is_an_error_at_the_pass() {
    let limits = gpu().device.limits();
    let probe = plan("uniform_limit.ron", &[]);
    let as_storage = Executor::new(gpu(), &probe, &big_uniform_root(16))
        .unwrap()
        .uniforms_as_storage();
    let (max, name) = if as_storage {
        (
            limits.max_storage_buffer_binding_size,
            "max_storage_buffer_binding_size",
        )
    } else {
        (
            limits.max_uniform_buffer_binding_size,
            "max_uniform_buffer_binding_size",
        )
    };
    assert_eq!(max % 16, 0, "{name} {max} is not a whole number of vec4s");
    let root = big_uniform_root(max + 16);
    let err = Executor::new(gpu(), &probe, &root)
        .map(|_| ())
        .expect_err("a block over the limit loads")
        .to_string();
    let (line, column) = position_of("uniform_limit.ron", "(name: \"reads_big\"");
    let at = format!("uniform_limit.ron:{line}:{column}: pass `reads_big`");
    assert!(err.contains(&at), "{err}");
    let size = format!("uniform `big` (big_uniform.wgsl:2) is {} bytes", max + 16);
    assert!(err.contains(&size), "{err}");
    assert!(err.contains(&format!("{name} {max}")), "{err}");
    assert!(Executor::new(gpu(), &probe, &big_uniform_root(max)).is_ok());
    std::fs::remove_dir_all(root).unwrap();
}
