//! A pass's pipeline-overridable constants checked against the `override` declarations of
//! its shader: every name set is declared, and every declaration without a default is set.

use crate::error::LoadError;
use epigraph_graph::plan::Pass;
use std::path::Path;

/// The problems of `pass`'s constants against `module` (the composed shader).
pub fn check_constants(pass: &Pass, shader: &Path, module: &naga::Module) -> Vec<LoadError> {
    let declared: Vec<(&str, bool)> = module
        .overrides
        .iter()
        .filter_map(|(_, o)| o.name.as_deref().map(|n| (n, o.init.is_some())))
        .collect();
    let error = |origin: &epigraph_graph::plan::Location, message: String| LoadError::Constant {
        origin: origin.clone(),
        pass: pass.name.clone(),
        shader: shader.to_path_buf(),
        message,
    };
    let names: Vec<&str> = declared.iter().map(|(n, _)| *n).collect();
    let known = if names.is_empty() {
        "it declares none".to_owned()
    } else {
        format!("it declares {}", names.join(", "))
    };
    let mut errors: Vec<LoadError> = pass
        .constants
        .iter()
        .filter(|c| !names.contains(&c.name.as_str()))
        .map(|c| {
            error(
                &c.origin,
                format!(
                    "constant `{}` is not an `override` of the shader; {known}",
                    c.name
                ),
            )
        })
        .collect();
    for (name, has_default) in &declared {
        if !has_default && !pass.constants.iter().any(|c| c.name == *name) {
            errors.push(error(
                &pass.origin,
                format!("`override {name}` has no default: set it in the pass's `constants`"),
            ));
        }
    }
    errors
}
