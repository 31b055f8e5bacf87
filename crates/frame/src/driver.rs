//! Compiles a host graph for a scene and a variant, binds the scene on an executor, runs
//! frames and reads the results back.

use crate::error::FrameError;
use crate::history::FrameHistory;
use crate::inscatter::inscatter;
use crate::plan_params::from_plan_params;
use crate::scene_change::{needs_plan, same_but_the_view, same_light};
use crate::scene_inputs::{
    bind_scene, check_scene_overrides, scene_params, set_atmosphere_block, set_cascades_block,
    set_light_blocks,
};
use crate::scene_meshes::{bind_meshes, draws_meshes, mesh_params};
use crate::variant::Variant;
use epigraph_graph::plan::{Placement, Plan, ResourceDesc, Role};
use epigraph_graph::{compile_with, load, GraphDesc, Limits, ParamSet};
use epigraph_resources::{texture_descriptor, Executor, FrameId, FrameStats, Gpu, Readback};
use epigraph_scene::camera::Camera;
use epigraph_scene::light::Light;
use epigraph_scene::ranges::refit_shadow_range;
use epigraph_scene::uniforms::camera_uniform;
use epigraph_scene::Scene;
use std::path::{Path, PathBuf};

/// The host graph every variant runs in, relative to the repository root.
pub const DEFAULT_GRAPH: &str = "graphs/frame.ron";

/// The screen when the parameters name none: the host graph's default.
pub const DEFAULT_SCREEN: [u32; 2] = [1280, 720];

/// The host graph's final image, tone-mapped.
const BACK_BUFFER: &str = "back_buffer";

/// What to render: graph, shader directory, variant and parameter overrides (profile, size,
/// `--set`), which win over the scene's own parameters.
#[derive(Debug, Clone)]
pub struct FrameSpec {
    /// Host graph file.
    pub graph: PathBuf,
    /// Directory the graph's shader paths are relative to.
    pub shader_root: PathBuf,
    /// The variant.
    pub variant: &'static Variant,
    /// Overrides on top of the scene's parameters.
    pub params: ParamSet,
    /// Limits (and a budget) the plan must fit besides the device's: another device to plan
    /// for. `None`: the device's alone (wgpu's defaults without a device).
    pub limits: Option<Limits>,
}

impl FrameSpec {
    /// `graphs/frame.ron` and `shaders/` under `root`, no overrides.
    pub fn new(root: &Path, variant: &'static Variant) -> FrameSpec {
        FrameSpec {
            graph: root.join(DEFAULT_GRAPH),
            shader_root: root.join("shaders"),
            variant,
            params: ParamSet::default(),
            limits: None,
        }
    }

    /// The screen size the overrides ask for, else [`DEFAULT_SCREEN`].
    pub fn screen(&self) -> [u32; 2] {
        let get = |name, default| self.params.get(name).map_or(default, |v| v as u32);
        [
            get("screen.w", DEFAULT_SCREEN[0]),
            get("screen.h", DEFAULT_SCREEN[1]),
        ]
    }

    /// Scene parameters, then the overrides, then the variant's switches, and the bytes of
    /// the meshes' instance buffer (read only where the graph rasterises the scene: `raster`,
    /// which the graph may derive from the scene's primitive count).
    pub fn param_set(&self, scene: &Scene) -> ParamSet {
        scene_params(scene, self.screen(), ParamSet::default())
            .merged(&self.params)
            .merged(&self.variant.overrides())
            .merged(&mesh_params(scene))
    }

    /// The compiled plan for `scene`, within [`Self::limits`] or else wgpu's default limits
    /// (no device needed).
    ///
    /// Every override is held to its declared range first, also one a variant's switch
    /// replaces; then an override may not contradict the scene or the variant.
    pub fn compile(&self, scene: &Scene) -> Result<Plan, FrameError> {
        self.compile_loaded(&load(&self.graph)?, scene)
    }

    /// [`Self::compile`] of a graph already loaded from [`Self::graph`]: a host that plans one
    /// graph for many scenes or settings reads its files once.
    pub fn compile_loaded(&self, desc: &GraphDesc, scene: &Scene) -> Result<Plan, FrameError> {
        let limits = self.limits.unwrap_or_default();
        self.params.check_ranges(desc)?;
        check_scene_overrides(scene, &self.params)?;
        self.variant.check_overrides(&self.params)?;
        Ok(compile_with(desc, &self.param_set(scene), &limits)?)
    }

    /// The compiled plan for `scene`, within `device`'s limits and [`Self::limits`].
    pub fn compile_for(&self, scene: &Scene, device: &Limits) -> Result<Plan, FrameError> {
        let limits = match &self.limits {
            Some(l) => device.min(l),
            None => *device,
        };
        let spec = FrameSpec {
            limits: Some(limits),
            ..self.clone()
        };
        spec.compile(scene)
    }
}

/// Opens the preferred adapter with `features` (a plan's `features`). Native only: a page
/// awaits the browser's adapter ([`Gpu::open_adapter`]).
#[cfg(not(target_arch = "wasm32"))]
pub fn open_gpu(features: wgpu::Features) -> Result<Gpu, FrameError> {
    Ok(Gpu::new(&epigraph_resources::GpuRequest {
        features,
        ..Default::default()
    })?)
}

/// An executor with a scene bound, ready to run frames of one variant.
pub struct FrameDriver {
    executor: Executor,
    scene: Scene,
    screen: [u32; 2],
    variant: &'static Variant,
    graph: PathBuf,
    /// The previous frame's camera and the jitter index, for a plan that binds `history`.
    history: FrameHistory,
}

impl FrameDriver {
    /// Compiles `spec` for `scene` within the device's limits, builds the executor and binds the scene: uniforms,
    /// primitives, the `epipolar` block when a pass reads it, and the back buffer.
    pub fn new(gpu: &Gpu, scene: &Scene, spec: &FrameSpec) -> Result<FrameDriver, FrameError> {
        let plan = spec.compile_for(scene, &Limits::from(&gpu.device.limits()))?;
        let (screen, scene) = planned_scene(&plan, scene, spec)?;
        let mut executor = Executor::new(gpu, &plan, &spec.shader_root)?;
        bind_inputs(&mut executor, gpu, &plan, &scene, screen)?;
        Ok(FrameDriver {
            executor,
            scene,
            screen,
            variant: spec.variant,
            graph: spec.graph.clone(),
            history: FrameHistory::default(),
        })
    }

    /// Compiles `spec` for `scene` again and switches the executor to the new plan, keeping
    /// the pipelines and textures that did not change (a resize, a profile or variant
    /// switch, a graph or scene edit), then binds the scene again. A plan that does not
    /// compile or build leaves the previous one running.
    pub fn recompile(
        &mut self,
        gpu: &Gpu,
        scene: &Scene,
        spec: &FrameSpec,
    ) -> Result<(), FrameError> {
        let plan = spec.compile_for(scene, &Limits::from(&gpu.device.limits()))?;
        let (screen, scene) = planned_scene(&plan, scene, spec)?;
        self.executor.rebuild(&plan)?;
        bind_inputs(&mut self.executor, gpu, &plan, &scene, screen)?;
        self.scene = scene;
        self.screen = screen;
        self.variant = spec.variant;
        self.graph = spec.graph.clone();
        // A rebuilt plan may hold new history textures: nothing to blend with yet.
        self.history = FrameHistory::default();
        Ok(())
    }

    /// The compiled plan.
    pub fn plan(&self) -> &Plan {
        self.executor.plan()
    }

    /// Width and height rendered.
    pub fn screen(&self) -> [u32; 2] {
        self.screen
    }

    /// The scene the frames show: the last view [`Self::set_view`] or [`Self::set_scene`]
    /// took, its light's shadow range fitted to it.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The variant rendered.
    pub fn variant(&self) -> &'static Variant {
        self.variant
    }

    /// Bytes of every texture and buffer the executor allocated (imports excluded).
    pub fn allocated_bytes(&self) -> u64 {
        self.executor.allocated_bytes()
    }

    /// Runs one frame.
    pub fn run_frame(&mut self) -> Result<FrameStats, FrameError> {
        self.advance_history()?;
        Ok(self.executor.run_frame()?)
    }

    /// Prepares the next frame for a host that encodes it itself ([`Executor::prepare_frame`]).
    pub fn prepare_frame(&mut self) -> Result<FrameId, FrameError> {
        self.advance_history()?;
        Ok(self.executor.prepare_frame()?)
    }

    /// Writes the `history` block of the frame about to run, where a pass binds it.
    fn advance_history(&mut self) -> Result<(), FrameError> {
        if self.executor.uniform_size("history").is_some() {
            let block = self.history.next(&camera_uniform(&self.scene, self.screen));
            self.executor.set_uniform("history", &block)?;
        }
        Ok(())
    }

    /// Records the prepared frame into the host's encoder ([`Executor::encode_frame`]).
    pub fn encode_frame(
        &mut self,
        encoder: &mut wgpu::CommandEncoder,
    ) -> Result<FrameId, FrameError> {
        Ok(self.executor.encode_frame(encoder)?)
    }

    /// Submits a frame without waiting for it ([`Executor::submit_frame`]).
    pub fn submit_frame(&mut self) -> Result<FrameId, FrameError> {
        Ok(self.executor.submit_frame()?)
    }

    /// The stats of frames finished since the last call; never waits
    /// ([`Executor::poll_stats`]).
    pub fn poll_stats(&mut self) -> Result<Vec<(FrameId, FrameStats)>, FrameError> {
        Ok(self.executor.poll_stats()?)
    }

    /// Waits for every submitted frame and returns the stats not yet polled
    /// ([`Executor::finish_frames`]).
    pub fn finish_frames(&mut self) -> Result<Vec<(FrameId, FrameStats)>, FrameError> {
        Ok(self.executor.finish_frames()?)
    }

    /// Runs `count` frames, calling `after` with each frame's index, and returns their stats.
    pub fn run_frames(
        &mut self,
        count: usize,
        after: impl FnMut(usize),
    ) -> Result<Vec<FrameStats>, FrameError> {
        frames(count, after, || self.run_frame())
    }

    /// Like [`Self::run_frames`], each frame run one pass at a time for per-pass wall clock
    /// (`Executor::run_frame_isolated`).
    pub fn run_frames_isolated(
        &mut self,
        count: usize,
        after: impl FnMut(usize),
    ) -> Result<Vec<FrameStats>, FrameError> {
        frames(count, after, || {
            self.advance_history()?;
            Ok(self.executor.run_frame_isolated()?)
        })
    }

    /// The back buffer's texture, which every frame's tonemap writes: what an interactive
    /// host samples to present the frame without reading it back.
    pub fn final_texture(&self) -> Result<&wgpu::Texture, FrameError> {
        Ok(self.executor.texture(BACK_BUFFER)?)
    }

    /// Moves the camera and the first light without compiling anything: only their uniform
    /// blocks are written (the next frame reads them). The light's shadow range is fitted to
    /// the new view as loading fits it; a view it cannot fit is an error and the previous
    /// view stays. A moved light drops the temporal history, as [`Self::set_scene`] says.
    pub fn set_view(&mut self, camera: &Camera, light: &Light) -> Result<(), FrameError> {
        let mut lights: Vec<Light> = self.scene.lights().copied().collect();
        lights[0] = *light;
        self.set_view_lights(camera, &lights)
    }

    /// Moves the camera and every light (`lights`, as many as the scene has, first first),
    /// as [`Self::set_view`] moves one. A move that changes which lights the frame renders
    /// (a spot turned out of view or into it) or their kinds needs another plan: that is
    /// [`FrameError::SceneNeedsPlan`], and the previous view stays.
    pub fn set_view_lights(&mut self, camera: &Camera, lights: &[Light]) -> Result<(), FrameError> {
        if lights.len() != self.scene.light_count() {
            return Err(FrameError::View(format!(
                "{} lights given for a scene of {}",
                lights.len(),
                self.scene.light_count()
            )));
        }
        let was = self.scene.clone();
        self.scene.camera = *camera;
        self.scene.light = lights[0];
        self.scene.more_lights = lights[1..].to_vec();
        if let Err(why) = refit_shadow_range(&mut self.scene) {
            self.scene = was;
            return Err(FrameError::View(why));
        }
        if let Some(err) = needs_plan(&was, &self.scene, false) {
            self.scene = was;
            return Err(err);
        }
        let moved = was
            .lights()
            .zip(self.scene.lights())
            .any(|(a, b)| !same_light(a, b));
        if moved {
            self.history = FrameHistory::default();
        }
        if self.executor.uniform_size("camera").is_some() {
            let block = camera_uniform(&self.scene, self.screen);
            self.executor.set_uniform("camera", &block)?;
        }
        set_light_blocks(&mut self.executor, &self.scene)?;
        // The sky's sun is the first light; its cascades follow the camera.
        set_atmosphere_block(&mut self.executor, &self.scene)?;
        set_cascades_block(&mut self.executor, &self.scene, self.screen)?;
        Ok(())
    }

    /// Moves the sun of a scene whose medium is an atmosphere to `hours` after midnight along
    /// its day's path (the first light turns with it); only uniform blocks are written, and
    /// the tables that depend on the sun are built again by the next frame. A scene without
    /// an atmosphere, or hours outside [0, 24], is an error and nothing moves.
    pub fn set_time_of_day(&mut self, hours: f64) -> Result<(), FrameError> {
        let Some(mut atmosphere) = self.scene.atmosphere else {
            return Err(FrameError::View(
                "the scene's medium is not an atmosphere: it has no time of day".into(),
            ));
        };
        if !(0.0..=24.0).contains(&hours) {
            return Err(FrameError::View(format!(
                "time of day {hours} hours is outside [0, 24]"
            )));
        }
        let mut sun = self.scene.light;
        atmosphere.set_time_of_day(&mut sun, hours);
        let (was, camera) = (self.scene.atmosphere, self.scene.camera);
        self.scene.atmosphere = Some(atmosphere);
        self.set_view(&camera, &sun).inspect_err(|_| {
            self.scene.atmosphere = was;
        })
    }

    /// [`Self::set_view_lights`], and where the move needs another plan (a spot turned out of
    /// view or into it) `spec` compiled again for the moved scene: `Some` with the reason
    /// then. On an error the previous view and plan stay.
    pub fn move_view(
        &mut self,
        gpu: &Gpu,
        spec: &FrameSpec,
        camera: &Camera,
        lights: &[Light],
    ) -> Result<Option<String>, FrameError> {
        match self.set_view_lights(camera, lights) {
            Ok(()) => Ok(None),
            Err(FrameError::SceneNeedsPlan { name, from, to }) => {
                let mut moved = self.scene.clone();
                moved.camera = *camera;
                moved.light = lights[0];
                moved.more_lights = lights[1..].to_vec();
                self.recompile(gpu, &moved, spec)?;
                Ok(Some(format!("moved view: `{name}` {from} -> {to}")))
            }
            Err(e) => Err(e),
        }
    }

    /// Moves to another state of the same scene (camera, light, medium, surfaces, primitives)
    /// without compiling anything, so history textures keep what earlier frames left. The
    /// scene must imply the plan's parameters (light kind, glass, tracing distance, primitive
    /// count); otherwise the error names the first that differs, and [`Self::recompile`] is
    /// the way. Reprojection follows the camera alone: a change to anything else (light,
    /// medium, surfaces, primitives) drops the temporal history, so the next frame is a
    /// first frame of the new scene instead of a blend with light that is no longer there.
    pub fn set_scene(&mut self, gpu: &Gpu, scene: &Scene) -> Result<(), FrameError> {
        let mut next = scene.clone();
        next.shadow_size = self.scene.shadow_size;
        if let Some(err) = needs_plan(&self.scene, &next, true) {
            return Err(err);
        }
        // A new view alone writes the camera and light blocks; nothing else needs binding.
        if same_but_the_view(&self.scene, &next) {
            let lights: Vec<Light> = next.lights().copied().collect();
            return self.set_view_lights(&next.camera, &lights);
        }
        refit_shadow_range(&mut next).map_err(FrameError::View)?;
        bind_scene_state(&mut self.executor, gpu, &next, self.screen)?;
        self.history = FrameHistory::default();
        self.scene = next;
        Ok(())
    }

    /// Reads every shader file again and rebuilds the pipelines of the same plan (a shader
    /// edit); on error the previous pipelines keep running.
    pub fn reload_shaders(&mut self) -> Result<(), FrameError> {
        let plan = self.executor.plan().clone();
        self.executor.reload(&plan)?;
        Ok(())
    }

    /// Reads a resource of the last frame; an error if a later resident of its texture
    /// slot overwrote it.
    pub fn read(&self, name: &str) -> Result<Readback, FrameError> {
        self.check_resident(name)?;
        Ok(self.executor.read_f32(name)?)
    }

    /// A resource's raw bytes (see [`Executor::read_bytes`]), checked like [`Self::read`].
    pub fn read_bytes(&self, name: &str) -> Result<Vec<u8>, FrameError> {
        self.check_resident(name)?;
        Ok(self.executor.read_bytes(name)?)
    }

    /// An error unless `name` exists and still holds its data after the frame.
    fn check_resident(&self, name: &str) -> Result<(), FrameError> {
        let plan = self.plan();
        let Some(resource) = plan.resources.iter().find(|r| r.name == name) else {
            return Err(self.missing("resource", name));
        };
        if let Placement::TextureSlot(slot) = resource.placement {
            let last = plan.texture_slots[slot].residents.last();
            if let Some(&later) = last.filter(|&&id| id != resource.id) {
                return Err(FrameError::Overwritten {
                    name: name.to_owned(),
                    by: plan.resources[later.0 as usize].name.clone(),
                });
            }
        }
        Ok(())
    }

    /// The tone-mapped back buffer (linear 8-bit values in [0, 1]).
    pub fn final_image(&self) -> Result<Readback, FrameError> {
        self.read(BACK_BUFFER)
    }

    /// The linear radiance with inscattering added, before tone mapping.
    pub fn radiance(&self) -> Result<Readback, FrameError> {
        self.read(self.scattered())
    }

    /// The texture holding [`FrameDriver::radiance`]: the variant's scattering result, or for
    /// an atmosphere the sky pass's (the tables' or, for the reference, the brute force's).
    pub fn scattered(&self) -> &'static str {
        let shafts = self.plan().params.get("shafts").is_some_and(|&v| v != 0.0);
        match (
            self.scene.atmosphere.is_some(),
            shafts,
            self.variant.brute_force,
        ) {
            (false, _, _) => self.variant.scattered(),
            (true, false, false) => "sky_radiance",
            (true, false, true) => "sky_brute",
            (true, true, false) => "outdoor_scattered",
            (true, true, true) => "outdoor_brute",
        }
    }

    /// The inscattering alone: the radiance minus the attenuated surface radiance.
    pub fn inscatter(&self) -> Result<Readback, FrameError> {
        let scattered = self.radiance()?;
        let surface = self.read("scene_radiance")?;
        let depth = self.read("camera_depth")?;
        Ok(inscatter(&self.scene, &scattered, &surface, &depth))
    }

    fn missing(&self, what: &'static str, name: &str) -> FrameError {
        FrameError::MissingInGraph {
            graph: self.graph.display().to_string(),
            what,
            name: name.to_owned(),
        }
    }
}

/// `count` frames of `run`, `after` called with each index.
fn frames(
    count: usize,
    mut after: impl FnMut(usize),
    mut run: impl FnMut() -> Result<FrameStats, FrameError>,
) -> Result<Vec<FrameStats>, FrameError> {
    let mut stats = Vec::with_capacity(count);
    for i in 0..count {
        stats.push(run()?);
        after(i);
    }
    Ok(stats)
}

/// The plan's screen and the scene with the shadow map's size the plan allocates: the light
/// block's texel size must be the plan's (a profile's `shadow.size`), not the scene file's.
fn planned_scene(
    plan: &Plan,
    scene: &Scene,
    spec: &FrameSpec,
) -> Result<([u32; 2], Scene), FrameError> {
    let screen = [
        param(plan, "screen.w", spec)?,
        param(plan, "screen.h", spec)?,
    ];
    let mut scene = scene.clone();
    scene.shadow_size = param(plan, "shadow.size", spec)?;
    Ok((screen, scene))
}

/// Binds the scene (uniforms, primitives, meshes, the `epipolar` block when a pass reads it)
/// and the back buffer.
fn bind_inputs(
    executor: &mut Executor,
    gpu: &Gpu,
    plan: &Plan,
    scene: &Scene,
    screen: [u32; 2],
) -> Result<(), FrameError> {
    bind_scene_state(executor, gpu, scene, screen)?;
    if let Some(texture) = back_buffer(gpu, plan) {
        executor.import_texture(BACK_BUFFER, texture)?;
    }
    Ok(())
}

/// Binds the scene's uniforms, primitives, meshes and the `epipolar` block (from the
/// executor's plan) when a pass reads it.
fn bind_scene_state(
    executor: &mut Executor,
    gpu: &Gpu,
    scene: &Scene,
    screen: [u32; 2],
) -> Result<(), FrameError> {
    bind_scene(executor, gpu, scene, screen)?;
    if executor.uniform_size("epipolar").is_some() {
        let (_, block) = from_plan_params(&executor.plan().params)?;
        executor.set_uniform("epipolar", &block)?;
    }
    if draws_meshes(executor) {
        bind_meshes(executor, gpu, &scene.raster_meshes())?;
    }
    Ok(())
}

fn param(plan: &Plan, name: &str, spec: &FrameSpec) -> Result<u32, FrameError> {
    plan.params
        .get(name)
        .map(|&v| v as u32)
        .ok_or_else(|| FrameError::MissingInGraph {
            graph: spec.graph.display().to_string(),
            what: "parameter",
            name: name.to_owned(),
        })
}

/// A texture for the imported back buffer, readable after the frame and sampleable; `None`
/// when the plan imports none.
fn back_buffer(gpu: &Gpu, plan: &Plan) -> Option<wgpu::Texture> {
    let resource = plan
        .resource(BACK_BUFFER)
        .filter(|r| r.role == Role::Import)?;
    let ResourceDesc::Texture(desc) = &resource.desc else {
        return None;
    };
    let mut descriptor = texture_descriptor(desc, BACK_BUFFER);
    // Sampled too, so that a window host draws it without a copy.
    descriptor.usage |= wgpu::TextureUsages::TEXTURE_BINDING;
    Some(gpu.device.create_texture(&descriptor))
}
