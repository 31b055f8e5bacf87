//! The page's viewer: the adapter and device from the browser, the frame driver on the
//! canvas, and the exports the page's controls, timings and tests call.

use crate::canvas::{copy_into, Canvas};
use crate::frame_pixels::read_rgba8;
use crate::missing_features::missing_features;
use crate::page_state::{light_rows, Controls, Timings, TIMED_FRAMES};
use crate::sky::{follow_sun, time_of_day};
use epigraph_frame::fly::{drag_light, fly, initial_speed, look, step_light, LOOK_PER_PIXEL};
use epigraph_frame::settings::Settings;
use epigraph_frame::{FrameDriver, FrameSpec, Variant};
use epigraph_graph::GraphDesc;
use epigraph_resources::{FrameStats, Gpu, GpuRequest};
use epigraph_scene::light::Light;
use epigraph_scene::Scene;
use std::collections::VecDeque;
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

/// The frame on a canvas, with what the page's controls change.
#[wasm_bindgen]
pub struct WebViewer {
    gpu: Gpu,
    canvas: Canvas,
    settings: Settings,
    /// What the plan was compiled from, for a view move that needs another plan.
    spec: FrameSpec,
    /// The scene file's scene with the camera and lights where the page moved them.
    scene: Scene,
    driver: FrameDriver,
    desc: Option<GraphDesc>,
    stats: VecDeque<FrameStats>,
    presented: u32,
    /// The light the keys and a shift-drag move: an index into the scene's lights.
    selected: usize,
    /// Fly speed, scene units per second.
    speed: f64,
}

#[wasm_bindgen]
impl WebViewer {
    /// Opens the browser's adapter for `canvas` and builds the frame that `query` (a JSON
    /// array of the page query's `[key, value]` pairs) asks for. Rejects with the error's
    /// text: a bad option, a file that does not parse (at its `file:line:column`), no
    /// WebGPU, or a graph needing features the adapter lacks (naming graph and pass).
    /// `adapter_label` names the adapter where wgpu's information has no name (WebGPU gives
    /// vendor and architecture only to the page).
    pub async fn start(
        canvas: HtmlCanvasElement,
        query: String,
        adapter_label: String,
    ) -> Result<WebViewer, JsError> {
        epigraph_source::set_bundle(crate::bundle::BUNDLE);
        let pairs: Vec<(String, String)> = serde_json::from_str(&query)
            .map_err(|e| JsError::new(&format!("the page query is not [key, value] pairs: {e}")))?;
        let settings = crate::page_options::settings(&pairs).map_err(|e| JsError::new(&e))?;
        let desc = epigraph_graph::load(&settings.graph).map_err(to_js)?;
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
            backends: wgpu::Backends::BROWSER_WEBGPU,
            ..wgpu::InstanceDescriptor::new_without_display_handle()
        });
        let canvas = Canvas::new(&instance, canvas).map_err(|e| JsError::new(&e))?;
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions {
                compatible_surface: Some(&canvas.surface),
                ..Default::default()
            })
            .await
            .map_err(|e| {
                JsError::new(&format!(
                    "the browser offers no WebGPU adapter ({e}); Chromium needs \
                     --enable-unsafe-webgpu, and without a GPU --use-webgpu-adapter=swiftshader"
                ))
            })?;
        let name = Some(adapter.get_info().name)
            .filter(|n| !n.is_empty())
            .unwrap_or(adapter_label);
        if let Some(error) = missing_features(&desc, &name, adapter.features()) {
            return Err(JsError::new(&error));
        }
        let scene = epigraph_scene::load(&settings.scene).map_err(to_js)?;
        let spec = settings.spec().map_err(|e| JsError::new(&e))?;
        let plan = spec.compile(&scene).map_err(to_js)?;
        let request = GpuRequest {
            features: plan.features,
            ..Default::default()
        };
        let mut gpu = Gpu::open_adapter(adapter, &request).await.map_err(to_js)?;
        gpu.info.name = name;
        // Errors the browser reports outside any scope reach the page instead of a panic.
        gpu.device
            .on_uncaptured_error(std::sync::Arc::new(|e: wgpu::Error| {
                web_sys::console::error_1(&format!("WebGPU: {e}").into());
            }));
        let driver = FrameDriver::new(&gpu, &scene, &spec).map_err(to_js)?;
        Ok(WebViewer {
            selected: 0,
            speed: initial_speed(&scene.camera),
            gpu,
            canvas,
            settings,
            spec,
            scene,
            driver,
            desc: Some(desc),
            stats: VecDeque::new(),
            presented: 0,
        })
    }

    /// Renders one frame into the canvas without waiting for the GPU, then takes the stats of
    /// frames whose timestamps have arrived. An error wgpu reported late (see
    /// `epigraph_resources::late_errors`) fails the frame with its text.
    pub fn frame(&mut self) -> Result<(), JsError> {
        self.canvas.fit(&self.gpu.device, self.driver.screen());
        let Some(target) = self.canvas.current().map_err(|e| JsError::new(&e))? else {
            return Ok(());
        };
        let mut encoder = self
            .gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("page frame"),
            });
        self.driver.prepare_frame().map_err(to_js)?;
        self.driver.encode_frame(&mut encoder).map_err(to_js)?;
        copy_into(
            &mut encoder,
            self.driver.final_texture().map_err(to_js)?,
            &target.texture,
        );
        self.gpu.queue.submit([encoder.finish()]);
        self.gpu.queue.present(target);
        self.presented += 1;
        for (_, stats) in self.driver.poll_stats().map_err(to_js)? {
            self.stats.push_back(stats);
            while self.stats.len() > TIMED_FRAMES {
                self.stats.pop_front();
            }
        }
        let late = epigraph_resources::late_errors();
        if !late.is_empty() {
            return Err(JsError::new(&late.join("; ")));
        }
        Ok(())
    }

    /// Frames presented so far.
    pub fn presented(&self) -> u32 {
        self.presented
    }

    /// Sets a graph parameter over the profile and compiles the plan again; on error the
    /// last good plan keeps running and the parameter is not set.
    pub fn set_param(&mut self, name: &str, value: f64) -> Result<(), JsError> {
        let mut next = self.settings.clone();
        next.overrides = next.overrides.with(name, value);
        self.apply(next)
    }

    /// Switches the variant (`epipolar`, `brute_force`, ...).
    pub fn set_variant(&mut self, name: &str) -> Result<(), JsError> {
        let mut next = self.settings.clone();
        next.variant = Variant::by_name(name).map_err(to_js)?;
        self.apply(next)
    }

    /// Switches the profile; an empty name applies none.
    pub fn set_profile(&mut self, name: &str) -> Result<(), JsError> {
        let mut next = self.settings.clone();
        next.profile = Some(name.to_owned()).filter(|n| !n.is_empty());
        self.apply(next)
    }

    /// Switches the scene: a name in `graphs/scenes` or a bundled path.
    pub fn set_scene(&mut self, name: &str) -> Result<(), JsError> {
        let mut next = self.settings.clone();
        next.scene = crate::page_options::scene_path(name);
        let scene = epigraph_scene::load(&next.scene).map_err(to_js)?;
        let spec = next.spec().map_err(|e| JsError::new(&e))?;
        self.driver
            .recompile(&self.gpu, &scene, &spec)
            .map_err(to_js)?;
        self.selected = 0;
        self.speed = initial_speed(&scene.camera);
        self.scene = scene;
        self.settings = next;
        self.spec = spec;
        self.stats.clear();
        Ok(())
    }

    /// Turns the camera by a drag of `dx`, `dy` pixels, as the window viewer's drag does;
    /// only the camera's uniform block is written.
    pub fn look(&mut self, dx: f64, dy: f64) -> Result<(), JsError> {
        look(
            &mut self.scene.camera,
            dx * LOOK_PER_PIXEL,
            -dy * LOOK_PER_PIXEL,
        );
        self.apply_view()
    }

    /// Flies the camera for `seconds` along held keys: `forward` (W minus S), `right` (D minus
    /// A) and `up` (E minus Q), each -1, 0 or 1.
    pub fn fly(&mut self, forward: f64, right: f64, up: f64, seconds: f64) -> Result<(), JsError> {
        let step = self.speed * seconds;
        fly(
            &mut self.scene.camera,
            forward * step,
            right * step,
            up * step,
        );
        self.apply_view()
    }

    /// Moves the selected light by a shift-drag of `dx`, `dy` pixels, as the window viewer's
    /// does: a point or spot light across and along the ground, the sun turned.
    pub fn drag_light(&mut self, dx: f64, dy: f64) -> Result<(), JsError> {
        let speed = self.speed;
        drag_light(self.selected_light(), dx, dy, speed);
        self.apply_view()
    }

    /// Selects light `index` of the scene (0-based, in the file's order) as the one the keys
    /// and a shift-drag move.
    pub fn select_light(&mut self, index: usize) -> Result<(), JsError> {
        let count = self.scene.light_count();
        if index >= count {
            let last = count - 1;
            let e = format!("no light {index}: the scene's lights are 0 to {last}");
            return Err(JsError::new(&e));
        }
        self.selected = index;
        Ok(())
    }

    /// Moves the selected light for `seconds` along held keys: `across` (right minus left
    /// arrow), `up` (PgUp minus PgDn) and `along` (down minus up arrow), each -1, 0 or 1.
    pub fn step_light(
        &mut self,
        across: f64,
        up: f64,
        along: f64,
        seconds: f64,
    ) -> Result<(), JsError> {
        let speed = self.speed;
        step_light(self.selected_light(), [across, up, along], speed, seconds);
        self.apply_view()
    }

    /// Moves the sun of a scene whose medium is an atmosphere to `hours` after midnight (0 to
    /// 24) along its day's path, as the time-of-day slider asks: only uniform blocks are
    /// written, nothing compiles, and later moves and compiles keep the sun there. A scene
    /// without an atmosphere, or hours outside [0, 24] (NaN too), is an error and nothing
    /// moves.
    pub fn set_time_of_day(&mut self, hours: f64) -> Result<(), JsError> {
        self.driver.set_time_of_day(hours).map_err(to_js)?;
        follow_sun(&mut self.scene, self.driver.scene());
        Ok(())
    }

    /// The hours the time-of-day slider shows: the time the sun was placed at (noon where
    /// the scene file leaves it out), `undefined` for a scene without an atmosphere, which
    /// shows no slider.
    pub fn time_of_day(&self) -> Option<f64> {
        time_of_day(self.driver.scene())
    }

    /// The selected light's position (point and spot) or the direction it travels
    /// (directional), as `[x, y, z]`, as the frame shows it.
    pub fn light(&self) -> Vec<f64> {
        let kind = &self.driver.scene().light_at(self.selected).kind;
        kind.position()
            .unwrap_or_else(|| kind.axis())
            .to_array()
            .to_vec()
    }

    /// The scene's lights as the frame shows them, as JSON: per light `index`, `kind`
    /// (point, spot, directional), `color` (the radiance scaled to a brightest channel of
    /// 1), `casts_shadows`, `rendered` (whether it reaches the view), `selected` and `at`
    /// (position, or direction for the sun).
    pub fn lights(&self) -> String {
        serde_json::to_string(&light_rows(self.driver.scene(), self.selected)).unwrap_or_default()
    }

    /// The pickers and parameter controls, as JSON.
    pub fn controls(&self) -> String {
        let controls = Controls::new(
            self.gpu.info.name.clone(),
            self.gpu.has_timestamps(),
            &self.settings,
            self.driver.plan(),
            self.desc.as_ref(),
        );
        serde_json::to_string(&controls).unwrap_or_default()
    }

    /// Median per-pass GPU and CPU times over the last frames whose stats arrived, as JSON.
    pub fn timings(&self) -> String {
        serde_json::to_string(&Timings::new(&self.stats)).unwrap_or_default()
    }

    /// A promise of the last frame's back buffer: RGBA8, sRGB-encoded as `render` writes
    /// its PNG, rows top to bottom. The overlay is not in it.
    pub fn read_frame(&self) -> Result<js_sys::Promise, JsError> {
        let texture = self.driver.final_texture().map_err(to_js)?;
        Ok(read_rgba8(&self.gpu.device, &self.gpu.queue, texture))
    }

    /// Width and height of the frame.
    pub fn screen(&self) -> Vec<u32> {
        self.driver.screen().to_vec()
    }
}

impl WebViewer {
    /// Compiles the plan for `next` and keeps it on success, with the camera and lights as
    /// moved; the stats restart.
    fn apply(&mut self, next: Settings) -> Result<(), JsError> {
        let spec = next.spec().map_err(|e| JsError::new(&e))?;
        self.driver
            .recompile(&self.gpu, &self.scene, &spec)
            .map_err(to_js)?;
        self.settings = next;
        self.spec = spec;
        self.stats.clear();
        Ok(())
    }

    /// The selected light, to move.
    fn selected_light(&mut self) -> &mut Light {
        match self.selected {
            0 => &mut self.scene.light,
            k => &mut self.scene.more_lights[k - 1],
        }
    }

    /// Writes the camera and lights as moved into the frame's uniforms; a move that changes
    /// which lights the frame renders compiles the plan again for the moved scene. A view
    /// the scene cannot take is an error, and the camera and lights go back to the last
    /// view the frame took.
    fn apply_view(&mut self) -> Result<(), JsError> {
        let lights: Vec<Light> = self.scene.lights().copied().collect();
        let applied = self
            .driver
            .move_view(&self.gpu, &self.spec, &self.scene.camera, &lights);
        // Another plan: its stats start again.
        if let Ok(Some(_)) = applied {
            self.stats.clear();
        }
        if applied.is_err() {
            let shown = self.driver.scene();
            self.scene.camera = shown.camera;
            for (light, taken) in self.scene.lights_mut().zip(shown.lights()) {
                *light = *taken;
            }
        }
        applied.map(|_| ()).map_err(to_js)
    }
}

fn to_js(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}
