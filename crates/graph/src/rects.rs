//! Evaluation and checks of draw viewports, copy regions and pipeline constants.

use crate::error::GraphError;
use crate::flat::{ExprAt, RectDef};
use crate::params::eval;
use crate::plan::{Constant, Rect};
use crate::resolve::count32;
use std::collections::BTreeMap;

/// Evaluates a rectangle: whole-number corners, width and height of at least 1.
pub(crate) fn eval_rect(
    r: &RectDef,
    params: &BTreeMap<String, f64>,
    what: &str,
) -> Result<Rect, Vec<GraphError>> {
    const FIELDS: [(&str, f64); 4] = [("x", 0.0), ("y", 0.0), ("width", 1.0), ("height", 1.0)];
    let mut values = [0u32; 4];
    let mut errors = Vec::new();
    for (i, (field, min)) in FIELDS.iter().enumerate() {
        match count32(&r.xywh[i], params, &format!("{what} {field}"), *min) {
            Ok(v) => values[i] = v,
            Err(e) => errors.push(e),
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    let [x, y, width, height] = values;
    Ok(Rect {
        x,
        y,
        width,
        height,
    })
}

/// Why `rect` does not fit a `size[0]` x `size[1]` texture, if it does not.
pub(crate) fn outside(rect: Rect, size: [u32; 2]) -> Option<String> {
    let right = u64::from(rect.x) + u64::from(rect.width);
    let bottom = u64::from(rect.y) + u64::from(rect.height);
    (right > u64::from(size[0]) || bottom > u64::from(size[1])).then(|| {
        format!(
            "x {}..{right}, y {}..{bottom} reaches past its {}x{} texels",
            rect.x, rect.y, size[0], size[1]
        )
    })
}

/// Evaluates a pass's constants; each must be a finite number.
pub(crate) fn eval_constants(
    constants: &[(crate::flat::At<String>, ExprAt)],
    params: &BTreeMap<String, f64>,
    pass: &str,
) -> Result<Vec<Constant>, Vec<GraphError>> {
    let mut out = Vec::with_capacity(constants.len());
    let mut errors = Vec::new();
    for (name, e) in constants {
        if !is_identifier(&name.value) {
            errors.push(GraphError::at(
                &name.location,
                format!(
                    "constant `{}` of pass `{pass}`: expected a WGSL identifier",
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
                    "constant `{}` of pass `{pass}` gives {v}: expected a finite number",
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

fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(x: u32, y: u32, width: u32, height: u32) -> Rect {
        Rect {
            x,
            y,
            width,
            height,
        }
    }

    #[test]
    fn rectangles_fit_up_to_the_last_texel() {
        assert_eq!(outside(rect(96, 0, 32, 8), [128, 8]), None);
        assert_eq!(
            outside(rect(97, 0, 32, 8), [128, 8]).as_deref(),
            Some("x 97..129, y 0..8 reaches past its 128x8 texels")
        );
        assert!(outside(rect(0, 1, 1, 8), [128, 8]).is_some());
        assert!(outside(rect(u32::MAX, 0, u32::MAX, 1), [128, 8]).is_some());
    }

    #[test]
    fn identifiers_follow_wgsl() {
        assert!(is_identifier("LEVEL"));
        assert!(is_identifier("_level_2"));
        assert!(!is_identifier("2nd"));
        assert!(!is_identifier("a-b"));
        assert!(!is_identifier(""));
    }
}
