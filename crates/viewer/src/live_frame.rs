//! The frame being shown and how it is rebuilt: a failed rebuild leaves the last good frame
//! running and says why.

use crate::settings::Settings;
use crate::watch::Change;
use epigraph_frame::{FrameDriver, FrameSpec};
use epigraph_graph::{load, GraphDesc};
use epigraph_resources::Gpu;
use epigraph_scene::camera::Camera;
use epigraph_scene::light::Light;
use epigraph_scene::Scene;
use std::collections::BTreeSet;
use std::time::Instant;

/// The driver, the scene it was bound with and the camera and lights as moved since.
pub struct LiveFrame {
    /// The device.
    pub gpu: Gpu,
    /// The last scene that loaded, at the time of day set since (a compile keeps it).
    pub scene: Scene,
    /// The frame.
    pub driver: FrameDriver,
    /// The last graph description that loaded (the overlay's parameter controls).
    pub desc: Option<GraphDesc>,
    /// The eye as flown.
    pub camera: Camera,
    /// Every light of the scene as moved, in [`Scene::lights`] order.
    pub lights: Vec<Light>,
    /// The light the keys, the mouse and a script's `MoveLight` move: an index into
    /// [`Self::lights`].
    pub selected: usize,
    /// What the running plan was compiled from: a move that changes which lights the frame
    /// renders compiles it again.
    spec: FrameSpec,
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
            lights: scene.lights().copied().collect(),
            selected: 0,
            scene,
            driver,
            spec,
        })
    }

    /// Selects light `index` of the scene's lights (0-based) as the one moves move.
    pub fn select(&mut self, index: usize) -> Result<(), String> {
        let count = self.lights.len();
        if index >= count {
            let lights = match count {
                1 => "1 light (0)".to_owned(),
                n => format!("{n} lights (0 to {})", n - 1),
            };
            return Err(format!("no light {index}: the scene has {lights}"));
        }
        self.selected = index;
        Ok(())
    }

    /// The selected light, to move.
    pub fn selected_light(&mut self) -> &mut Light {
        &mut self.lights[self.selected]
    }

    /// Moves the sun of a scene whose medium is an atmosphere to `hours` after midnight
    /// along its day's path ([`FrameDriver::set_time_of_day`]: uniform blocks only). The
    /// first light and the recorded time follow it, so that a later move or compile keeps
    /// the sun where it went; a scene without an atmosphere or hours outside [0, 24] are an
    /// error, and nothing moves.
    pub fn set_time_of_day(&mut self, hours: f64) -> Result<(), String> {
        self.driver
            .set_time_of_day(hours)
            .map_err(|e| e.to_string())?;
        let shown = self.driver.scene();
        self.lights[0] = shown.light;
        self.scene.atmosphere = shown.atmosphere;
        Ok(())
    }

    /// The scene with the camera and lights as moved.
    fn moved_scene(&self) -> Scene {
        let mut scene = self.scene.clone();
        scene.camera = self.camera;
        scene.light = self.lights[0];
        scene.more_lights = self.lights[1..].to_vec();
        scene
    }

    /// Writes the camera and lights into the frame's uniforms. A move that changes which
    /// lights the frame renders (a spot turned out of view or into it) compiles the plan
    /// again for the moved scene; that is `Some` with the reason. A view the scene cannot
    /// take is an error, and the camera and lights go back to the last view the frame took.
    pub fn apply_view(&mut self) -> Result<Option<String>, String> {
        let applied = self
            .driver
            .move_view(&self.gpu, &self.spec, &self.camera, &self.lights);
        if applied.is_err() {
            let shown = self.driver.scene();
            self.camera = shown.camera;
            self.lights = shown.lights().copied().collect();
        }
        applied.map_err(|e| e.to_string())
    }

    /// Compiles the plan again for the current settings (a resize, a profile, variant or
    /// parameter change, a graph edit), keeping the camera and lights as moved.
    pub fn recompile(&mut self, settings: &Settings) -> Result<(), String> {
        let spec = settings.spec()?;
        self.driver
            .recompile(&self.gpu, &self.moved_scene(), &spec)
            .map_err(|e| e.to_string())?;
        self.spec = spec;
        if let Ok(desc) = load(&settings.graph) {
            self.desc = Some(desc);
        }
        Ok(())
    }

    /// Reloads what `changes` name, least work first: shaders rebuild pipelines, a scene
    /// edit reloads the scene (the camera and lights go back to the file's) and compiles the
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
        self.lights = scene.lights().copied().collect();
        self.selected = self.selected.min(self.lights.len() - 1);
        self.scene = scene;
        self.spec = spec;
        Ok(())
    }
}
