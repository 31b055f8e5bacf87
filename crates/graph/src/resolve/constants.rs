//! Pipeline-overridable constants of a pass (WGSL `override`): names checked, values
//! evaluated.

use crate::error::GraphError;
use crate::flat::{At, ExprAt};
use crate::params::eval;
use crate::plan::Constant;
use std::collections::BTreeMap;

/// Evaluates a pass's constants; each must be a finite number.
pub(crate) fn eval_constants(
    constants: &[(At<String>, ExprAt)],
    params: &BTreeMap<String, f64>,
    pass: &str,
) -> Result<Vec<Constant>, Vec<GraphError>> {
    eval_named(constants, params, pass, "constant")
}

/// Evaluates a pass's preprocessor defines, as (name, value) sorted by name.
pub(crate) fn eval_defines(
    defines: &[(At<String>, ExprAt)],
    params: &BTreeMap<String, f64>,
    pass: &str,
) -> Result<Vec<(String, f64)>, Vec<GraphError>> {
    let named = eval_named(defines, params, pass, "define")?;
    Ok(named.into_iter().map(|c| (c.name, c.value)).collect())
}

/// Named values of a pass (`what`: "constant" or "define"): WGSL identifiers, finite values.
fn eval_named(
    constants: &[(At<String>, ExprAt)],
    params: &BTreeMap<String, f64>,
    pass: &str,
    what: &str,
) -> Result<Vec<Constant>, Vec<GraphError>> {
    let mut out = Vec::with_capacity(constants.len());
    let mut errors = Vec::new();
    for (name, e) in constants {
        if !is_identifier(&name.value) {
            errors.push(GraphError::at(
                &name.location,
                format!(
                    "{what} `{}` of pass `{pass}`: expected a WGSL identifier",
                    name.value
                ),
            ));
            continue;
        }
        match eval(e, params) {
            Ok(v) if v.is_finite() => out.push(Constant {
                name: name.value.clone(),
                value: v,
                origin: name.location.clone(),
            }),
            Ok(v) => errors.push(GraphError::at(
                &e.location,
                format!(
                    "{what} `{}` of pass `{pass}` gives {v}: expected a finite number",
                    name.value
                ),
            )),
            Err(err) => errors.push(err),
        }
    }
    if errors.is_empty() {
        out.sort_by(|a, b| a.name.cmp(&b.name));
        Ok(out)
    } else {
        Err(errors)
    }
}

/// Whether `name` is an ASCII WGSL identifier (what constants, defines and repeat indices
/// are named with).
pub(crate) fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identifiers_follow_wgsl() {
        assert!(is_identifier("LEVEL"));
        assert!(is_identifier("_level_2"));
        assert!(!is_identifier("2nd"));
        assert!(!is_identifier("a-b"));
        assert!(!is_identifier(""));
    }
}
