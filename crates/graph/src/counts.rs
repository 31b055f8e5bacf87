//! Whole-number evaluation of extents, counts, offsets and rectangle edges.

use crate::error::GraphError;
use crate::flat::ExprAt;
use crate::params::eval;
use std::collections::BTreeMap;

/// Evaluates a count: a whole number of at least `min`.
pub(crate) fn count(
    e: &ExprAt,
    params: &BTreeMap<String, f64>,
    what: &str,
    min: f64,
) -> Result<u64, GraphError> {
    let v = eval(e, params)?;
    let fail =
        |why: String| GraphError::at(&e.location, format!("{what} `{}` gives {v}: {why}", e.text));
    if !v.is_finite() {
        return Err(fail("expected a finite number".to_owned()));
    }
    if v.fract() != 0.0 {
        return Err(fail(
            "expected a whole number (use floor, ceil or round)".to_owned(),
        ));
    }
    if v < min {
        return Err(fail(format!("expected at least {min}")));
    }
    if v > u32::MAX as f64 * 65536.0 {
        return Err(fail("too large".to_owned()));
    }
    Ok(v as u64)
}

/// Evaluates a count that must also fit 32 bits (texel extents, dispatch sizes, rectangles).
pub(crate) fn count32(
    e: &ExprAt,
    params: &BTreeMap<String, f64>,
    what: &str,
    min: f64,
) -> Result<u32, GraphError> {
    let v = count(e, params, what, min)?;
    u32::try_from(v).map_err(|_| {
        GraphError::at(
            &e.location,
            format!(
                "{what} `{}` gives {v}: expected at most {}",
                e.text,
                u32::MAX
            ),
        )
    })
}
