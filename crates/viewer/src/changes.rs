//! How the viewer applies changes: new settings (overlay, script, resize) compile the plan
//! again, file changes reload what they touch; a failure keeps the last good frame.

use crate::live_frame::{LiveFrame, Reload};
use crate::overlay::Request;
use crate::settings::Settings;
use crate::viewer::{watched, Viewer};
use crate::watch::Change;
use std::collections::BTreeSet;
use std::time::Instant;

impl Viewer {
    /// Applies new settings: compiles the plan for them, keeps them on success and the old
    /// ones (with the error shown) on failure; whether they were kept.
    pub(crate) fn change(&mut self, settings: Settings, why: &str) -> bool {
        let scene_changed = settings.scene != self.settings.scene;
        let start = Instant::now();
        let result = if scene_changed {
            LiveFrame::new(&self.live.gpu, &settings).map(|live| self.live = live)
        } else {
            self.live.recompile(&settings)
        };
        let ms = start.elapsed().as_secs_f64() * 1e3;
        match result {
            Ok(()) => {
                self.settings = settings;
                self.error = None;
                self.frame_failed = false;
                self.last_reload = Some(Reload {
                    what: why.to_owned(),
                    ms,
                    error: None,
                });
                if scene_changed {
                    self.refresh_watch();
                }
                self.report_plan(why);
                true
            }
            Err(e) => {
                eprintln!("{why} failed (keeping the last good frame):\n{e}");
                self.error = Some(e);
                false
            }
        }
    }

    /// Watches the current files again (a subgraph or the scene may have changed).
    fn refresh_watch(&mut self) {
        if let Err(e) = self.watcher.set_files(watched(&self.settings, &self.live)) {
            eprintln!("{e}");
        }
    }

    /// Reloads after file changes, if the watcher reports any.
    pub(crate) fn poll_files(&mut self) {
        if let Some(changes) = self.watcher.poll() {
            self.apply_changes(&changes);
        }
    }

    /// Reloads what `changes` name and reports it.
    pub(crate) fn apply_changes(&mut self, changes: &BTreeSet<Change>) {
        let reload = self.live.reload(&self.settings, changes);
        match &reload.error {
            Some(e) => {
                eprintln!(
                    "reload of {} failed (keeping the last good frame):\n{e}",
                    reload.what
                );
                self.error = Some(e.clone());
            }
            None => {
                eprintln!("reloaded {} in {:.1} ms", reload.what, reload.ms);
                self.error = None;
                self.frame_failed = false;
                self.refresh_watch();
                if changes.iter().any(|c| *c != Change::Shader) {
                    self.report_plan("reload");
                }
            }
        }
        self.last_reload = Some(reload);
    }

    /// Applies an overlay request.
    pub(crate) fn request(&mut self, request: Request) {
        let mut settings = self.settings.clone();
        match request {
            Request::Variant(v) => settings.variant = v,
            Request::Profile(p) => settings.profile = p,
            Request::Scene(s) => settings.scene = s,
            Request::Param(name, value) => {
                // Named as the overlay in the message when the graph rejects the value.
                let origin = epigraph_graph::plan::Location {
                    file: "overlay".into(),
                    line: 1,
                    column: 1,
                };
                settings.overrides.set(&name, value, origin);
            }
            Request::DebugView(view) => {
                self.debug_view = view;
                return;
            }
            Request::SelectLight(k) => {
                if let Err(e) = self.live.select(k) {
                    self.error = Some(e);
                }
                return;
            }
            Request::TimeOfDay(hours) => {
                if let Err(e) = self.live.set_time_of_day(hours) {
                    self.error = Some(e);
                }
                return;
            }
        }
        self.change(settings, "overlay change");
    }

    /// Writes the camera and lights as moved into the frame; a move that changed which
    /// lights the frame renders compiled the plan again, reported as every plan change is.
    pub(crate) fn move_view(&mut self) -> Result<(), String> {
        if let Some(why) = self.live.apply_view()? {
            self.report_plan(&why);
        }
        Ok(())
    }

    /// Resizes the surface and compiles the plan at the new size.
    pub(crate) fn resize(&mut self, size: [u32; 2]) {
        if size[0] == 0 || size[1] == 0 || size == self.window_size {
            return;
        }
        self.window_size = size;
        let max = self.display.gpu.device.limits().max_texture_dimension_2d;
        if size[0] > max || size[1] > max {
            let e = format!(
                "a {}x{} window is larger than the device's textures ({max} per side)",
                size[0], size[1]
            );
            eprintln!("resize failed (keeping the last good frame):\n{e}");
            self.error = Some(e);
            return;
        }
        self.display.resize(size);
        let mut settings = self.settings.clone();
        settings.screen = size;
        self.change(settings, "resize");
    }
}
