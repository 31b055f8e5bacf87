//! The frame being shown and how it is rebuilt: a failed rebuild leaves the last good frame
//! running and says why.

use crate::settings::Settings;
use crate::watch::Change;
use epigraph_frame::FrameDriver;
use epigraph_graph::{load, GraphDesc};
use epigraph_resources::Gpu;
use epigraph_scene::camera::Camera;
use epigraph_scene::light::Light;
use epigraph_scene::Scene;
use std::collections::BTreeSet;
use std::time::Instant;

/// The driver, the scene it was bound with and the camera and light as moved since.
pub struct LiveFrame {
    /// The device.
    pub gpu: Gpu,
    /// The last scene that loaded.
    pub scene: Scene,
    /// The frame.
    pub driver: FrameDriver,
    /// The last graph description that loaded (the overlay's parameter controls).
    pub desc: Option<GraphDesc>,
    /// The eye as flown.
    pub camera: Camera,
    /// The light as moved.
    pub light: Light,
}

/// What a reload did.
#[derive(Debug, Clone)]
pub struct Reload {
    /// What was reloaded, in words.
    pub what: String,
    /// Milliseconds it took.
    pub ms: f64,
    /// The error, when the previous frame was kept.
    pub error: Option<String>,
}

impl LiveFrame {
    /// Loads the scene and the graph and builds the frame.
    pub fn new(gpu: &Gpu, settings: &Settings) -> Result<LiveFrame, String> {
        let scene = epigraph_scene::load(&settings.scene).map_err(|e| e.to_string())?;
        let spec = settings.spec()?;
        let driver = FrameDriver::new(gpu, &scene, &spec).map_err(|e| e.to_string())?;
        Ok(LiveFrame {
            gpu: gpu.clone(),
            desc: load(&settings.graph).ok(),
            camera: scene.camera,
            light: scene.light,
            scene,
            driver,
        })
    }

    /// Writes the camera and light into the frame's uniforms; a view the scene cannot take
    /// is an error, and the camera and light go back to the last view the frame took.
    pub fn apply_view(&mut self) -> Result<(), String> {
        let applied = self.driver.set_view(&self.camera, &self.light);
        if applied.is_err() {
            let shown = self.driver.scene();
            (self.camera, self.light) = (shown.camera, shown.light);
        }
        applied.map_err(|e| e.to_string())
    }

    /// Compiles the plan again for the current settings (a resize, a profile, variant or
    /// parameter change, a graph edit), keeping the camera and light.
    pub fn recompile(&mut self, settings: &Settings) -> Result<(), String> {
        let spec = settings.spec()?;
        self.driver
            .recompile(&self.gpu, &self.scene, &spec)
            .map_err(|e| e.to_string())?;
        if let Ok(desc) = load(&settings.graph) {
            self.desc = Some(desc);
        }
        self.apply_view()
    }

    /// Reloads what `changes` name, least work first: shaders rebuild pipelines, a scene
    /// edit reloads the scene (the camera and light go back to the file's) and compiles the
    /// plan, a graph or profile edit compiles the plan.
    pub fn reload(&mut self, settings: &Settings, changes: &BTreeSet<Change>) -> Reload {
        let start = Instant::now();
        let mut what = Vec::new();
        let mut result = Ok(());
        if changes.contains(&Change::Scene) {
            what.push("scene");
            result = self.reload_scene(settings);
        } else if changes.contains(&Change::Graph) || changes.contains(&Change::Profiles) {
            what.push(if changes.contains(&Change::Graph) {
                "graph"
            } else {
                "profiles"
            });
            result = self.recompile(settings);
        }
        if changes.contains(&Change::Shader) && result.is_ok() {
            what.push("shaders");
            result = self.driver.reload_shaders().map_err(|e| e.to_string());
        }
        Reload {
            what: what.join(" + "),
            ms: start.elapsed().as_secs_f64() * 1e3,
            error: result.err(),
        }
    }

    fn reload_scene(&mut self, settings: &Settings) -> Result<(), String> {
        let scene = epigraph_scene::load(&settings.scene).map_err(|e| e.to_string())?;
        let spec = settings.spec()?;
        self.driver
            .recompile(&self.gpu, &scene, &spec)
            .map_err(|e| e.to_string())?;
        self.camera = scene.camera;
        self.light = scene.light;
        self.scene = scene;
        self.apply_view()
    }
}
