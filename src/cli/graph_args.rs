//! The arguments every graph-compiling subcommand takes: graph, profile, size, overrides.

use super::limit_args::LimitArgs;
use clap::Args;
use epigraph_frame::Variant;
use epigraph_graph::plan::{Location, Plan};
use epigraph_graph::{compile_with, load, Errors, GraphDesc, GraphError, ParamSet};
use std::path::PathBuf;

/// Which graph to compile and under which parameters.
#[derive(Args, Debug, Clone)]
pub struct GraphArgs {
    /// Graph file (RON), e.g. graphs/epipolar.ron.
    pub graph: PathBuf,
    /// Profile, size and overrides.
    #[command(flatten)]
    pub params: ParamArgs,
    /// Another device's limits and an allocation budget.
    #[command(flatten)]
    pub limits: LimitArgs,
    /// Variant of graphs/frame.ron whose switches to set (brute_force, epipolar, froxel,
    /// march, march_half, ...); the profile, --size and --set win over them.
    #[arg(long)]
    pub variant: Option<String>,
}

/// The parameter arguments every frame-running or graph-compiling subcommand shares.
#[derive(Args, Debug, Clone)]
pub struct ParamArgs {
    /// Profile whose parameter values to apply (from --profiles).
    #[arg(long)]
    pub profile: Option<String>,
    /// Profile file.
    #[arg(long, default_value = "graphs/profiles.ron")]
    pub profiles: PathBuf,
    /// Screen size WxH (sets screen.w and screen.h).
    #[arg(long, value_name = "WxH")]
    pub size: Option<String>,
    /// Parameter override name=value (repeatable); wins over the profile and --size.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
}

impl ParamArgs {
    /// The overrides: profile, then --size, then every --set.
    pub fn params(&self) -> Result<ParamSet, Errors> {
        let mut params = match &self.profile {
            Some(name) => ParamSet::profile(&self.profiles, name)?,
            None => ParamSet::default(),
        };
        if let Some(size) = &self.size {
            let (w, h) = parse_size(size)?;
            let origin = Location {
                file: PathBuf::from("--size"),
                line: 1,
                column: 1,
            };
            params.set("screen.w", w, origin.clone());
            params.set("screen.h", h, origin);
        }
        let mut errors = Errors::default();
        for s in &self.set {
            if let Err(e) = params.parse_set(s) {
                errors.push(e);
            }
        }
        errors.into_result(params)
    }
}

impl GraphArgs {
    /// Loads and compiles the graph, keeping the flattened description for callers that draw
    /// culled passes too.
    pub fn compile(&self) -> Result<(GraphDesc, Plan), Errors> {
        let params = self.variant_params()?.merged(&self.params.params()?);
        let limits = self.limits.limits()?.unwrap_or_default();
        let desc = load(&self.graph)?;
        let plan = compile_with(&desc, &params, &limits)?;
        Ok((desc, plan))
    }
}

impl GraphArgs {
    /// The switches of `--variant`, each attributed to `--variant` in error messages.
    fn variant_params(&self) -> Result<ParamSet, GraphError> {
        let mut set = ParamSet::default();
        let Some(name) = &self.variant else {
            return Ok(set);
        };
        let origin = Location {
            file: PathBuf::from("--variant"),
            line: 1,
            column: 1,
        };
        let variant = Variant::by_name(name)
            .map_err(|e| GraphError::new(&origin.file, (1, 1), e.to_string()))?;
        for (key, value) in variant.overrides().iter() {
            set.set(key, value, origin.clone());
        }
        Ok(set)
    }
}

fn parse_size(text: &str) -> Result<(f64, f64), GraphError> {
    let [w, h] = super::numbers::screen_size(text)
        .map_err(|message| GraphError::new(&PathBuf::from("--size"), (1, 1), message))?;
    Ok((f64::from(w), f64::from(h)))
}
