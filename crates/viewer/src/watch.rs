//! Watches the files a frame is made of and says, debounced, which kinds changed.

use epigraph_graph::GraphDesc;
use notify::{RecursiveMode, Watcher as _};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{channel, Receiver};
use std::time::{Duration, Instant};

/// Quiet time after the last event before a change is reported: editors write a file in
/// several steps (truncate, write, rename).
pub const DEBOUNCE: Duration = Duration::from_millis(120);

/// What a changed file is to the frame; ordered by how much a reload redoes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Change {
    /// A WGSL file under the shader root (a pass's shader or an include).
    Shader,
    /// The scene file.
    Scene,
    /// The profile file.
    Profiles,
    /// The host graph or one of its subgraphs.
    Graph,
}

/// The files and directories being watched.
#[derive(Debug, Clone, Default)]
pub struct WatchedFiles {
    /// The host graph and every subgraph file.
    pub graphs: BTreeSet<PathBuf>,
    /// The shader root (every `.wgsl` below it counts).
    pub shader_root: PathBuf,
    /// The scene file.
    pub scene: PathBuf,
    /// The profile file.
    pub profiles: PathBuf,
}

impl WatchedFiles {
    /// The files of `desc` (every file an item of it was written in), the shader root, the
    /// scene and the profiles, made absolute.
    pub fn new(
        graph: &Path,
        desc: Option<&GraphDesc>,
        shaders: &Path,
        scene: &Path,
        profiles: &Path,
    ) -> Self {
        let mut graphs = BTreeSet::from([absolute(graph)]);
        if let Some(desc) = desc {
            let passes = desc.passes.iter().map(|p| &p.name.location.file);
            let textures = desc.textures.iter().map(|t| &t.name.location.file);
            let params = desc.params.values().map(|p| &p.value.location.file);
            graphs.extend(passes.chain(textures).chain(params).map(|f| absolute(f)));
        }
        WatchedFiles {
            graphs,
            shader_root: absolute(shaders),
            scene: absolute(scene),
            profiles: absolute(profiles),
        }
    }

    /// What `path` is to the frame, if anything.
    pub fn classify(&self, path: &Path) -> Option<Change> {
        let path = absolute(path);
        if self.graphs.contains(&path) {
            Some(Change::Graph)
        } else if path == self.scene {
            Some(Change::Scene)
        } else if path == self.profiles {
            Some(Change::Profiles)
        } else if path.starts_with(&self.shader_root)
            && path.extension().is_some_and(|e| e == "wgsl")
        {
            Some(Change::Shader)
        } else {
            None
        }
    }

    /// The directories to watch: each file's own (editors replace files by renaming) and the
    /// shader root with everything below it.
    fn directories(&self) -> BTreeSet<(PathBuf, bool)> {
        let mut dirs = BTreeSet::new();
        let files = self.graphs.iter().chain([&self.scene, &self.profiles]);
        for file in files {
            if let Some(dir) = file.parent() {
                dirs.insert((dir.to_path_buf(), false));
            }
        }
        dirs.insert((self.shader_root.clone(), true));
        dirs
    }
}

/// `path` absolute with symbolic links resolved where it exists; else its directory's
/// resolved path joined with its name (a file just removed by an editor).
fn absolute(path: &Path) -> PathBuf {
    if let Ok(p) = path.canonicalize() {
        return p;
    }
    match (path.parent(), path.file_name()) {
        (Some(dir), Some(name)) => {
            let dir = if dir.as_os_str().is_empty() {
                Path::new(".")
            } else {
                dir
            };
            dir.canonicalize()
                .map(|d| d.join(name))
                .unwrap_or_else(|_| path.to_path_buf())
        }
        _ => path.to_path_buf(),
    }
}

/// A file watcher that reports the kinds of change once events stop for [`DEBOUNCE`].
pub struct Watcher {
    watcher: notify::RecommendedWatcher,
    events: Receiver<notify::Result<notify::Event>>,
    files: WatchedFiles,
    watching: BTreeSet<(PathBuf, bool)>,
    pending: BTreeSet<Change>,
    last_event: Option<Instant>,
}

impl Watcher {
    /// Starts watching `files`.
    pub fn new(files: WatchedFiles) -> Result<Watcher, String> {
        let (send, events) = channel();
        let watcher = notify::recommended_watcher(move |event| {
            // The viewer may have quit; nothing to tell then.
            let _ = send.send(event);
        })
        .map_err(|e| format!("cannot watch files: {e}"))?;
        let mut watcher = Watcher {
            watcher,
            events,
            files: WatchedFiles::default(),
            watching: BTreeSet::new(),
            pending: BTreeSet::new(),
            last_event: None,
        };
        watcher.set_files(files)?;
        Ok(watcher)
    }

    /// Watches another set of files (a graph edit added or removed a subgraph).
    pub fn set_files(&mut self, files: WatchedFiles) -> Result<(), String> {
        let wanted = files.directories();
        for (dir, recursive) in wanted.difference(&self.watching) {
            if !dir.is_dir() {
                // Files served from the binary's bundle have nothing on disk to edit.
                eprintln!("{}: not on disk; its files are not watched", dir.display());
                continue;
            }
            let mode = if *recursive {
                RecursiveMode::Recursive
            } else {
                RecursiveMode::NonRecursive
            };
            self.watcher
                .watch(dir, mode)
                .map_err(|e| format!("{}: cannot watch: {e}", dir.display()))?;
        }
        for (dir, _) in self.watching.difference(&wanted) {
            // A directory removed meanwhile is no longer watched anyway.
            let _ = self.watcher.unwatch(dir);
        }
        self.watching = wanted;
        self.files = files;
        Ok(())
    }

    /// The files watched.
    pub fn files(&self) -> &WatchedFiles {
        &self.files
    }

    /// The kinds changed once events have been quiet for [`DEBOUNCE`]; never waits.
    pub fn poll(&mut self) -> Option<BTreeSet<Change>> {
        while let Ok(event) = self.events.try_recv() {
            let Ok(event) = event else { continue };
            if matches!(event.kind, notify::EventKind::Access(_)) {
                continue;
            }
            let kinds: Vec<Change> = event
                .paths
                .iter()
                .filter_map(|p| self.files.classify(p))
                .collect();
            if !kinds.is_empty() {
                self.pending.extend(kinds);
                self.last_event = Some(Instant::now());
            }
        }
        let quiet = self.last_event.is_some_and(|t| t.elapsed() >= DEBOUNCE);
        if quiet && !self.pending.is_empty() {
            self.last_event = None;
            return Some(std::mem::take(&mut self.pending));
        }
        None
    }

    /// Waits up to `timeout` for [`Self::poll`] to report.
    pub fn wait(&mut self, timeout: Duration) -> Option<BTreeSet<Change>> {
        let start = Instant::now();
        loop {
            if let Some(changes) = self.poll() {
                return Some(changes);
            }
            if start.elapsed() > timeout {
                return None;
            }
            std::thread::sleep(Duration::from_millis(10));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn files_are_classified_by_role() {
        let dir = std::env::temp_dir().join(format!("epigraph-watch-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("shaders/common")).unwrap();
        let file = |name: &str| {
            let path = dir.join(name);
            std::fs::write(&path, "x").unwrap();
            path
        };
        let graph = file("frame.ron");
        let scene = file("scene.ron");
        let profiles = file("profiles.ron");
        let include = file("shaders/common/medium.wgsl");
        let other = file("shaders/notes.txt");
        let files = WatchedFiles::new(&graph, None, &dir.join("shaders"), &scene, &profiles);
        assert_eq!(files.classify(&graph), Some(Change::Graph));
        assert_eq!(files.classify(&scene), Some(Change::Scene));
        assert_eq!(files.classify(&profiles), Some(Change::Profiles));
        assert_eq!(files.classify(&include), Some(Change::Shader));
        assert_eq!(files.classify(&other), None);
        assert_eq!(files.classify(&dir.join("gone.ron")), None);
    }
}
