//! Running script steps and screenshots on the viewer.

use crate::debug_view::DebugView;
use crate::fly::move_light;
use crate::lights::lights_line;
use crate::screenshot::{save_frame, save_rgba};
use crate::script::{apply_edit, step_error, Action, Step};
use crate::viewer::Viewer;
use epigraph_frame::Variant;
use glam::DVec3;
use std::collections::VecDeque;
use std::path::Path;
use std::time::Duration;

/// How long an `Edit` step waits for the watcher to see the edit and the reload to end.
pub const EDIT_TIMEOUT: Duration = Duration::from_secs(20);

impl Viewer {
    /// Runs the steps due once `self.frame` frames were presented; an error ends the run.
    pub(crate) fn run_steps(
        &mut self,
        steps: &mut VecDeque<Step>,
        overlay: bool,
    ) -> Result<(), String> {
        while steps.front().is_some_and(|s| s.frame <= self.frame) {
            let Some(step) = steps.pop_front() else { break };
            self.run_step(&step, overlay)?;
        }
        Ok(())
    }

    fn run_step(&mut self, step: &Step, overlay: bool) -> Result<(), String> {
        let mut settings = self.settings.clone();
        match &step.action {
            Action::Camera { position, target } => {
                self.live.camera.position = DVec3::from_array(*position);
                self.live.camera.target = DVec3::from_array(*target);
                self.move_view().map_err(|e| step_error(step, e))?;
                return Ok(());
            }
            Action::MoveLight { by } => {
                move_light(self.live.selected_light(), DVec3::from_array(*by));
                self.move_view().map_err(|e| step_error(step, e))?;
                // What the frame took, for the log (and the tests that read it).
                eprintln!("{}: {}", step.at, lights_line(self.live.driver.scene()));
                return Ok(());
            }
            Action::SelectLight(k) => {
                self.live.select(*k).map_err(|e| step_error(step, e))?;
                let light = &self.live.lights[*k];
                eprintln!("{}: selected light {k} ({})", step.at, light.kind.name());
                return Ok(());
            }
            Action::TimeOfDay(hours) => {
                self.live
                    .set_time_of_day(*hours)
                    .map_err(|e| step_error(step, e))?;
                // Where the sun went, for the log (and the tests that read it).
                let scene = self.live.driver.scene();
                eprintln!("{}: time of day {hours} h: {}", step.at, lights_line(scene));
                return Ok(());
            }
            Action::DebugView(name) => {
                self.debug_view = match name {
                    Some(n) => Some(DebugView::by_name(n).map_err(|e| step_error(step, e))?),
                    None => None,
                };
                return Ok(());
            }
            Action::Edit {
                file,
                find,
                replace,
            } => {
                apply_edit(&step.at, file, find, replace)?;
                let changes = self.watcher.wait(EDIT_TIMEOUT).ok_or_else(|| {
                    step_error(
                        step,
                        format!(
                            "the file watcher did not report the edit of {} within {} s \
                             (is it a file the frame uses?)",
                            file.display(),
                            EDIT_TIMEOUT.as_secs()
                        ),
                    )
                })?;
                self.apply_changes(&changes);
                return Ok(());
            }
            Action::Screenshot(path) => {
                return self
                    .screenshot(path, overlay)
                    .map_err(|e| step_error(step, e));
            }
            Action::Resize(w, h) => {
                if *w == 0 || *h == 0 {
                    return Err(step_error(step, "a size needs two positive numbers"));
                }
                let max = self.display.gpu.device.limits().max_texture_dimension_2d;
                if *w > max || *h > max {
                    let e =
                        format!("{w}x{h} is larger than the device's textures ({max} per side)");
                    return Err(step_error(step, e));
                }
                let _ = self
                    .window
                    .request_inner_size(winit::dpi::PhysicalSize::new(*w, *h));
                self.resize([*w, *h]);
                return Ok(());
            }
            Action::Set { name, value } => {
                // A rejected value is reported at the step that set it.
                settings.overrides.set(name, *value, step.location.clone());
            }
            Action::Variant(name) => {
                settings.variant = Variant::by_name(name).map_err(|e| step_error(step, e))?;
            }
            Action::Profile(name) => settings.profile = Some(name.clone()),
        }
        self.change(settings, &format!("step at {}", step.at));
        Ok(())
    }

    /// Writes the last frame to `path`: the final image read back as `render` writes it, or
    /// with `overlay` (or a debug view shown) what the window shows.
    pub(crate) fn screenshot(&mut self, path: &Path, overlay: bool) -> Result<(), String> {
        if self.frame == 0 {
            return Err("no frame has been rendered yet".to_owned());
        }
        let driver = &mut self.live.driver;
        let plan = driver.plan().clone();
        for (_, stats) in driver.finish_frames().map_err(|e| e.to_string())? {
            self.history.add_stats(&plan, &stats);
        }
        if overlay || self.debug_view.is_some() {
            let (w, h, rgba) = self.composed_rgba(overlay)?;
            save_rgba(w, h, rgba, path)?;
        } else {
            let image = self.live.driver.final_image().map_err(|e| e.to_string())?;
            save_frame(&image, path)?;
        }
        eprintln!("wrote {}", path.display());
        Ok(())
    }
}
