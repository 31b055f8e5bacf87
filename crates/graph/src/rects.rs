//! Rectangles of texels (draw viewports, copy regions): evaluation and bounds.

use crate::counts::count32;
use crate::error::GraphError;
use crate::flat::RectDef;
use crate::plan::Rect;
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
}
