//! What the atmosphere's GPU tests share: the adapter, the host graphs' executors, a camera
//! block, a frame with the atmosphere's blocks set, and readbacks.

use epigraph_atmosphere::{Atmosphere, AtmosphereUniform, Sampling, SunUniform};
use epigraph_graph::{load_and_compile, ParamSet};
use epigraph_resources::{Executor, Gpu, GpuRequest, Readback};
use epigraph_scene::uniforms::CameraUniform;
use glam::{DMat4, DVec3, Vec4};
use std::path::PathBuf;
use std::sync::OnceLock;

/// The host graphs' screen (crates/frame/tests/graphs/atmosphere_*.ron).
pub const SCREEN: [u32; 2] = [32, 18];
/// Transmittance on the table's texels, after f16 storage.
pub const TOLERANCE: f64 = 1e-3;

pub fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
}

pub fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        let request = GpuRequest {
            features: wgpu::Features::FLOAT32_FILTERABLE,
            ..Default::default()
        };
        Gpu::new(&request).unwrap_or_else(|e| {
            panic!(
                "the atmosphere's GPU tests need an adapter (install mesa-vulkan-drivers for \
                 lavapipe): {e}"
            )
        })
    })
}

pub fn executor(graph: &str) -> Executor {
    executor_with(graph, &ParamSet::default())
}

/// [`executor`] with parameter overrides.
pub fn executor_with(graph: &str, params: &ParamSet) -> Executor {
    let plan = load_and_compile(&repo(graph), params).unwrap_or_else(|e| panic!("{graph}: {e}"));
    Executor::new(gpu(), &plan, &repo("shaders")).unwrap_or_else(|e| panic!("{graph}: {e}"))
}

/// A camera at `eye` looking at `target` (world metres, y up), 40 degrees tall, near 1 m,
/// far 100 km.
pub fn camera(eye: DVec3, target: DVec3) -> CameraUniform {
    let (w, h) = (f64::from(SCREEN[0]), f64::from(SCREEN[1]));
    let aspect = w / h;
    let (fov, near, far) = (40f64.to_radians(), 1.0, 100_000.0);
    let view = DMat4::look_at_rh(eye, target, DVec3::Y);
    let proj = DMat4::perspective_rh(fov, aspect, near, far);
    let view_proj = proj * view;
    CameraUniform {
        view: view.as_mat4(),
        proj: proj.as_mat4(),
        view_proj: view_proj.as_mat4(),
        inv_view_proj: view_proj.inverse().as_mat4(),
        position: eye.as_vec3().extend(1.0),
        forward: (target - eye).normalize().as_vec3().extend(0.0),
        clip: Vec4::new(
            near as f32,
            far as f32,
            (fov / 2.0).tan() as f32,
            aspect as f32,
        ),
        screen: Vec4::new(w as f32, h as f32, (1.0 / w) as f32, (1.0 / h) as f32),
    }
}

/// One frame with `atmosphere`, the world origin on the ground, one metre a world unit.
pub fn run(ex: &mut Executor, atmosphere: &Atmosphere, sampling: &Sampling, sun: DVec3) {
    run_from(
        ex,
        atmosphere,
        sampling,
        sun,
        &camera(DVec3::new(0.0, 2.0, 0.0), DVec3::X * 1e3),
    );
}

pub fn run_from(
    ex: &mut Executor,
    atmosphere: &Atmosphere,
    sampling: &Sampling,
    sun: DVec3,
    camera: &CameraUniform,
) {
    let block =
        AtmosphereUniform::new(atmosphere, sampling, 0.0, 1.0).unwrap_or_else(|e| panic!("{e}"));
    ex.set_uniform("atmosphere", &block)
        .unwrap_or_else(|e| panic!("{e}"));
    ex.set_uniform("sun", &SunUniform::new(atmosphere, sun))
        .unwrap_or_else(|e| panic!("{e}"));
    ex.set_uniform("camera", camera)
        .unwrap_or_else(|e| panic!("{e}"));
    ex.run_frame().unwrap_or_else(|e| panic!("{e}"));
}

pub fn read(ex: &Executor, name: &str) -> Readback {
    ex.read_f32(name).unwrap_or_else(|e| panic!("{name}: {e}"))
}

pub fn rgb(texel: &[f32]) -> DVec3 {
    DVec3::new(
        f64::from(texel[0]),
        f64::from(texel[1]),
        f64::from(texel[2]),
    )
}
