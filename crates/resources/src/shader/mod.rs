//! WGSL loading: compose includes, parse and validate with naga, and report every error at
//! its file, line and column.

mod include;

pub use include::{Composed, LineMap};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A shader that did not load.
#[derive(Debug, thiserror::Error)]
pub enum ShaderError {
    /// The file could not be read.
    #[error("{}: {source}", path.display())]
    Io {
        /// Full path tried.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// An include, parse or validation error at a source position.
    #[error("{}:{line}:{column}: {message}", file.display())]
    At {
        /// File relative to the shader root.
        file: PathBuf,
        /// 1-based line in that file.
        line: u32,
        /// 1-based column (bytes) in that line.
        column: u32,
        /// What is wrong.
        message: String,
    },
}

impl ShaderError {
    /// An error at a source position.
    pub(crate) fn at(file: &Path, line: u32, column: u32, message: String) -> Self {
        ShaderError::At {
            file: file.to_owned(),
            line,
            column,
            message,
        }
    }
}

/// A pass's preprocessor defines: name and value, sorted by name (non-zero is true).
pub type Defines = [(String, f64)];

/// A parsed and validated WGSL module.
#[derive(Debug)]
pub struct Shader {
    /// Path relative to the shader root.
    pub path: PathBuf,
    /// The defines it was composed with.
    pub defines: Vec<(String, f64)>,
    /// The composed text and its line table.
    pub composed: Composed,
    /// naga's IR, for reflection.
    pub module: naga::Module,
    /// naga's analysis (which globals each entry point uses).
    pub info: naga::valid::ModuleInfo,
}

impl Shader {
    /// Whether entry point `entry` reads or writes the global called `global` (what it binds);
    /// `None` when the module has no such entry point or global.
    pub fn entry_uses(&self, entry: &str, global: &str) -> Option<bool> {
        let index = self
            .module
            .entry_points
            .iter()
            .position(|e| e.name == entry)?;
        let (handle, _) = self
            .module
            .global_variables
            .iter()
            .find(|(_, g)| g.name.as_deref() == Some(global))?;
        Some(!self.info.get_entry_point(index)[handle].is_empty())
    }
}

/// Loads shaders from a root folder, each file once.
#[derive(Debug)]
pub struct ShaderLibrary {
    root: PathBuf,
    capabilities: naga::valid::Capabilities,
    loaded: HashMap<PermutationKey, Arc<Shader>>,
}

/// A loaded permutation's identity: its path and its defines by bits.
type PermutationKey = (PathBuf, Vec<(String, u64)>);

/// A cache key for defines: values by their bits.
pub(crate) fn define_bits(defines: &Defines) -> Vec<(String, u64)> {
    defines
        .iter()
        .map(|(n, v)| (n.clone(), v.to_bits()))
        .collect()
}

impl ShaderLibrary {
    /// A library reading from `root` (usually the repository's `shaders/`).
    pub fn new(root: &Path) -> Self {
        Self::with_capabilities(root, naga::valid::Capabilities::all())
    }

    /// A library validating against a device's capabilities, so that a shader using what the
    /// device lacks fails with its source position rather than inside wgpu.
    pub fn with_capabilities(root: &Path, capabilities: naga::valid::Capabilities) -> Self {
        ShaderLibrary {
            root: root.to_owned(),
            capabilities,
            loaded: HashMap::new(),
        }
    }

    /// The shader root.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// The naga capabilities shaders are validated against.
    pub fn capabilities(&self) -> naga::valid::Capabilities {
        self.capabilities
    }

    /// Loads (or returns the cached) shader at `path`, relative to the root, with no defines.
    pub fn load(&mut self, path: &Path) -> Result<Arc<Shader>, ShaderError> {
        self.load_defined(path, &[])
    }

    /// Loads (or returns the cached) permutation of the shader at `path` that `defines`
    /// select (sorted by name).
    pub fn load_defined(
        &mut self,
        path: &Path,
        defines: &Defines,
    ) -> Result<Arc<Shader>, ShaderError> {
        let key = (path.to_owned(), define_bits(defines));
        if let Some(shader) = self.loaded.get(&key) {
            return Ok(shader.clone());
        }
        let shader = Arc::new(load_shader_with(
            &self.root,
            path,
            defines,
            self.capabilities,
        )?);
        self.loaded.insert(key, shader.clone());
        Ok(shader)
    }
}

/// Composes, parses and validates one shader file against every naga capability.
pub fn load_shader(root: &Path, path: &Path) -> Result<Shader, ShaderError> {
    load_shader_with(root, path, &[], naga::valid::Capabilities::all())
}

/// [`load_shader`] of the permutation that `defines` (name, value) select.
pub fn load_shader_defined(
    root: &Path,
    path: &Path,
    defines: &Defines,
) -> Result<Shader, ShaderError> {
    load_shader_with(root, path, defines, naga::valid::Capabilities::all())
}

/// Composes, parses and validates one shader file against the given capabilities.
pub(crate) fn load_shader_with(
    root: &Path,
    path: &Path,
    defines: &Defines,
    capabilities: naga::valid::Capabilities,
) -> Result<Shader, ShaderError> {
    let composed = include::compose(root, path, defines)?;
    let module = naga::front::wgsl::parse_str(&composed.text).map_err(|e| {
        let at = e.location(&composed.text);
        located(&composed, path, at, e.message().to_owned())
    })?;
    let mut validator =
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), capabilities);
    let info = validator.validate(&module).map_err(|e| {
        let at = e.location(&composed.text);
        located(&composed, path, at, error_chain(e.as_inner()))
    })?;
    Ok(Shader {
        path: path.to_owned(),
        defines: defines.to_vec(),
        composed,
        module,
        info,
    })
}

/// Maps a position in the composed text to its source file.
fn located(
    composed: &Composed,
    root_file: &Path,
    at: Option<naga::SourceLocation>,
    message: String,
) -> ShaderError {
    match at {
        Some(loc) => match composed.lines.resolve(loc.line_number) {
            Some((file, line)) => ShaderError::at(file, line, loc.line_position, message),
            None => ShaderError::at(root_file, loc.line_number, loc.line_position, message),
        },
        None => ShaderError::at(root_file, 1, 1, message),
    }
}

/// An error and its causes on one line.
fn error_chain(e: &dyn std::error::Error) -> String {
    let mut text = e.to_string();
    let mut cause = e.source();
    while let Some(c) = cause {
        text.push_str(": ");
        text.push_str(&c.to_string());
        cause = c.source();
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    fn root_with(name: &str, files: &[(&str, &str)]) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("epigraph-shader-{}-{name}", std::process::id()));
        for (file, text) in files {
            std::fs::create_dir_all(dir.join(file).parent().unwrap()).unwrap();
            std::fs::write(dir.join(file), text).unwrap();
        }
        dir
    }

    #[test]
    fn parse_error_in_included_file_points_into_that_file() {
        let root = root_with(
            "parse",
            &[
                ("a.wgsl", "// first\n#include \"common/m.wgsl\"\n@compute @workgroup_size(1) fn main() {}\n"),
                ("common/m.wgsl", "fn ok() {}\nfn broken( {}\n"),
            ],
        );
        let err = load_shader(&root, Path::new("a.wgsl")).unwrap_err();
        match &err {
            ShaderError::At {
                file, line, column, ..
            } => {
                assert_eq!(file, Path::new("common/m.wgsl"));
                assert_eq!((*line, *column), (2, 12), "{err}");
            }
            other => panic!("unexpected {other}"),
        }
    }

    #[test]
    fn validation_error_after_an_include_keeps_its_line() {
        let root = root_with(
            "valid",
            &[
                (
                    "b.wgsl",
                    "#include \"c.wgsl\"\n\nfn f() -> f32 { return 1u; }\n",
                ),
                ("c.wgsl", "fn g() {}\nfn h() {}\nfn i() {}\n"),
            ],
        );
        let err = load_shader(&root, Path::new("b.wgsl")).unwrap_err();
        match &err {
            ShaderError::At { file, line, .. } => {
                assert_eq!(file, Path::new("b.wgsl"), "{err}");
                assert_eq!(*line, 3, "{err}");
            }
            other => panic!("unexpected {other}"),
        }
    }

    #[test]
    fn capabilities_the_device_lacks_fail_at_the_source_position() {
        let text =
            "\n@compute @workgroup_size(64)\nfn main() {\n    let b = subgroupBallot(true);\n}\n";
        let root = root_with("caps", &[("ballot.wgsl", text)]);
        assert!(load_shader(&root, Path::new("ballot.wgsl")).is_ok());
        let none = naga::valid::Capabilities::empty();
        let err = load_shader_with(&root, Path::new("ballot.wgsl"), &[], none).unwrap_err();
        assert!(err.to_string().starts_with("ballot.wgsl:4:"), "{err}");
    }

    #[test]
    fn missing_file_names_the_full_path() {
        let err = load_shader(Path::new("/nonexistent-root"), Path::new("x.wgsl")).unwrap_err();
        assert!(
            err.to_string().starts_with("/nonexistent-root/x.wgsl: "),
            "{err}"
        );
    }
}
