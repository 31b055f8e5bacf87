//! The executor's error values.

use crate::binding_check::BindingError;
use crate::geometry::GeometryError;
use crate::pool::PoolError;
use crate::shader::ShaderError;
use crate::uniforms::UniformError;
use epigraph_graph::plan::Location;
use std::fmt;
use std::path::PathBuf;

/// One problem found while loading a plan's shaders and pipelines.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// A shader did not load.
    #[error("{}:{}:{}: pass `{pass}`: {source}", origin.file.display(), origin.line, origin.column)]
    Shader {
        /// The pass's declaration.
        origin: Location,
        /// Pass name.
        pass: String,
        /// The shader error (file, line, column inside the shader).
        source: ShaderError,
    },
    /// An entry point is missing or has the wrong stage.
    #[error("{}:{}:{}: pass `{pass}`, shader `{}`: {message}", origin.file.display(), origin.line, origin.column, shader.display())]
    Entry {
        /// The pass's declaration.
        origin: Location,
        /// Pass name.
        pass: String,
        /// Shader path.
        shader: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A binding mismatch.
    #[error(transparent)]
    Binding(#[from] BindingError),
    /// Uniform sizes disagree between passes.
    #[error("{}:{}:{}: pass `{pass}`: {source}", origin.file.display(), origin.line, origin.column)]
    Uniform {
        /// The later pass's declaration.
        origin: Location,
        /// Pass name.
        pass: String,
        /// The disagreement.
        source: UniformError,
    },
    /// wgpu rejected a shader module or pipeline.
    #[error("{}:{}:{}: pass `{pass}`: wgpu rejected the {what}: {message}", origin.file.display(), origin.line, origin.column)]
    Wgpu {
        /// The pass's declaration.
        origin: Location,
        /// Pass name.
        pass: String,
        /// `pipeline`, `shader module`, ...
        what: &'static str,
        /// wgpu's message.
        message: String,
    },
    /// A pipeline constant the shader does not declare, or an `override` left unset.
    #[error("{}:{}:{}: pass `{pass}`, shader `{}`: {message}", origin.file.display(), origin.line, origin.column, shader.display())]
    Constant {
        /// Where the constant was set (or the pass, for an unset one).
        origin: Location,
        /// Pass name.
        pass: String,
        /// Shader path.
        shader: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A vertex shader input and the pass's geometry disagree.
    #[error("{}:{}:{}: pass `{pass}`: {message}", origin.file.display(), origin.line, origin.column)]
    Vertex {
        /// The pass's declaration.
        origin: Location,
        /// Pass name.
        pass: String,
        /// Which input, which attribute, and where each is declared.
        message: String,
    },
    /// A figure only the shader decides is over a device limit.
    #[error("{}:{}:{}: pass `{pass}`: {message}", origin.file.display(), origin.line, origin.column)]
    Limit {
        /// The expression that produced it, or the pass's declaration.
        origin: Location,
        /// Pass name.
        pass: String,
        /// The figure, the limit and its value.
        message: String,
    },
    /// Something the plan asks for that the executor cannot record.
    #[error("{}:{}:{}: pass `{pass}`: {message}", origin.file.display(), origin.line, origin.column)]
    Unsupported {
        /// The pass's declaration.
        origin: Location,
        /// Pass name.
        pass: String,
        /// What is not supported.
        message: String,
    },
}

/// Every load problem of a plan, in pass order.
#[derive(Debug)]
pub struct LoadErrors(pub Vec<LoadError>);

impl fmt::Display for LoadErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} error(s) loading the plan:", self.0.len())?;
        for e in &self.0 {
            write!(f, "\n  {e}")?;
        }
        Ok(())
    }
}

impl std::error::Error for LoadErrors {}

/// Errors of the executor.
#[derive(Debug, thiserror::Error)]
pub enum ExecError {
    /// Shaders, bindings or pipelines did not load.
    #[error(transparent)]
    Load(#[from] LoadErrors),
    /// The device lacks features the plan needs.
    #[error("the device lacks features the graph needs: {missing}")]
    MissingFeatures {
        /// Feature names.
        missing: String,
    },
    /// Resources or imports.
    #[error(transparent)]
    Pool(#[from] PoolError),
    /// Host geometry.
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// Uniform blocks.
    #[error(transparent)]
    Uniform(#[from] UniformError),
    /// A resource cannot be read back.
    #[error("cannot read back `{name}`: {message}")]
    Readback {
        /// Resource name.
        name: String,
        /// Why.
        message: String,
    },
    /// wgpu reported an error while recording or running a frame.
    #[error("wgpu error during {during}: {message}")]
    Wgpu {
        /// What was going on.
        during: String,
        /// wgpu's message.
        message: String,
    },
    /// The environment names a binding mode that does not exist.
    #[error("{0}")]
    UniformBinding(String),
    /// Writing an image failed.
    #[error("cannot write {}: {message}", path.display())]
    Image {
        /// The file.
        path: PathBuf,
        /// Why.
        message: String,
    },
}

impl ExecError {
    /// The load errors, if this is one (handy in tests and tools).
    pub fn load_errors(&self) -> &[LoadError] {
        match self {
            ExecError::Load(LoadErrors(errors)) => errors,
            _ => &[],
        }
    }
}
