//! Shader hot reload: a rewritten file takes effect; a broken one is reported and the
//! previous pipeline keeps running.
//!
//! What each test checks:
//! - `reload_picks_up_edited_shaders_and_keeps_the_old_on_error`: an edited shader gives 2.5 after
//!   `reload`; a broken one is reported at `reload.wgsl:5:` and 2.5 stays

mod common;

use common::{gpu, plan};
use epigraph_resources::Executor;

fn shader(value: &str) -> String {
    format!(
        "@group(0) @binding(0) var out: texture_storage_2d<r32float, write>;\n\n\
         @compute @workgroup_size(8, 8, 1)\n\
         fn main(@builtin(global_invocation_id) id: vec3<u32>) {{\n    \
         textureStore(out, id.xy, vec4<f32>({value}, 0.0, 0.0, 0.0));\n}}\n"
    )
}

#[test]
fn reload_picks_up_edited_shaders_and_keeps_the_old_on_error() {
    let root = std::env::temp_dir().join(format!("epigraph-reload-{}", std::process::id()));
    std::fs::create_dir_all(&root).unwrap();
    let file = root.join("reload.wgsl");
    std::fs::write(&file, shader("1.0")).unwrap();
    let plan = plan("reload.ron", &[]);
    let mut ex = Executor::new(gpu(), &plan, &root).unwrap();
    let value = |ex: &mut Executor| {
        ex.run_frame().unwrap();
        ex.read_f32("out").unwrap().texel(7, 7)[0]
    };
    assert_eq!(value(&mut ex), 1.0);

    std::fs::write(&file, shader("2.5")).unwrap();
    assert_eq!(value(&mut ex), 1.0, "nothing changes before a reload");
    ex.reload(&plan).unwrap();
    assert_eq!(value(&mut ex), 2.5);

    std::fs::write(&file, shader("2.5 +")).unwrap();
    let err = ex.reload(&plan).unwrap_err().to_string();
    assert!(err.contains("pass `constant`: reload.wgsl:5:"), "{err}");
    assert_eq!(value(&mut ex), 2.5, "the previous pipeline still runs");
}
