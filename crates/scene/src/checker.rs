//! Checks of single scene values, each error positioned at the value in the file.

use crate::limits::{
    MAX_ASYMMETRY, MAX_COEFFICIENT, MAX_GLASS_TILES, MAX_LENGTH, MIN_ANGLE_DEGREES, MIN_LENGTH,
};
use epigraph_source::Error;
use epigraph_source::{PathDisplay, PathSeg, SourceMap};
use glam::DVec3;
use std::path::Path;

/// Walks a scene file's values, collecting positioned errors.
pub(crate) struct Checker<'a> {
    pub file: &'a Path,
    pub map: &'a SourceMap,
    pub errors: Vec<Error>,
    pub at: Vec<PathSeg>,
}

impl Checker<'_> {
    pub fn field<T>(&mut self, name: &str, f: impl FnOnce(&mut Self) -> T) -> T {
        self.at.push(PathSeg::field(name));
        let v = f(self);
        self.at.pop();
        v
    }

    pub fn index<T>(&mut self, i: usize, f: impl FnOnce(&mut Self) -> T) -> T {
        self.at.push(PathSeg::Index(i));
        let v = f(self);
        self.at.pop();
        v
    }

    /// Runs `f` at `path` below the current path (a light's `lights[2]`, say).
    pub fn within<T>(&mut self, path: &[PathSeg], f: impl FnOnce(&mut Self) -> T) -> T {
        let depth = self.at.len();
        self.at.extend_from_slice(path);
        let v = f(self);
        self.at.truncate(depth);
        v
    }

    /// Records an error at the current path (or its nearest written ancestor).
    pub fn fail(&mut self, message: impl std::fmt::Display) {
        let at = self.map.locate_nearest(&self.at);
        let text = format!("{}: {message}", PathDisplay(&self.at));
        self.errors.push(Error::new(self.file, at, text));
    }

    /// Records an error at the field path `path` below the current one.
    pub fn fail_at(&mut self, path: &[&str], message: impl std::fmt::Display) {
        let depth = self.at.len();
        self.at.extend(path.iter().map(|name| PathSeg::field(name)));
        self.fail(message);
        self.at.truncate(depth);
    }

    /// A coordinate or signed offset.
    pub fn coordinate(&mut self, v: f64) -> f64 {
        if !v.is_finite() {
            self.fail(format!("{v} is not a finite number"));
        } else if v.abs() > MAX_LENGTH {
            self.fail(outside(
                v,
                &format!("at most {} m in magnitude", num(MAX_LENGTH)),
            ));
        }
        v
    }

    pub fn point(&mut self, v: [f64; 3]) -> DVec3 {
        if v.iter().any(|x| !x.is_finite()) {
            self.fail(format!("{v:?} has a non-finite component"));
        } else if v.iter().any(|x| x.abs() > MAX_LENGTH) {
            self.fail(format!(
                "{v:?} is outside the range the GPU can hold (each component at most {} m in magnitude)",
                num(MAX_LENGTH)
            ));
        }
        DVec3::from_array(v)
    }

    /// A positive length in [`MIN_LENGTH`, `MAX_LENGTH`].
    pub fn length(&mut self, v: f64) -> f64 {
        if !(v > 0.0 && v.is_finite()) {
            self.fail(format!("expected a finite number > 0, found {v}"));
        } else if !(MIN_LENGTH..=MAX_LENGTH).contains(&v) {
            self.fail(outside(v, &length_range()));
        }
        v
    }

    /// Positive lengths, one per axis.
    pub fn lengths(&mut self, v: &[f64]) {
        if v.iter().any(|h| !(*h > 0.0 && h.is_finite())) {
            self.fail(format!("{v:?}: every component must be a length > 0"));
        } else if v.iter().any(|h| !(MIN_LENGTH..=MAX_LENGTH).contains(h)) {
            self.fail(format!(
                "{v:?} is outside the range the GPU can hold (each component {})",
                length_range()
            ));
        }
    }

    /// A unit direction; scaled by its largest component first so that no square overflows.
    pub fn direction(&mut self, v: [f64; 3]) -> DVec3 {
        if v.iter().any(|x| !x.is_finite()) {
            self.fail(format!("{v:?} has a non-finite component"));
            return DVec3::Y;
        }
        let d = DVec3::from_array(v);
        let largest = d.abs().max_element();
        if largest == 0.0 {
            self.fail(format!("{v:?} is not a direction (zero length)"));
            return DVec3::Y;
        }
        (d / largest).normalize()
    }

    /// A non-negative factor (light power, colour, ambient); the products the frame forms
    /// from them are checked once the scene is whole ([`crate::peak`]).
    pub fn non_negative(&mut self, v: f64) -> f64 {
        if !(v >= 0.0 && v.is_finite()) {
            self.fail(format!("expected a finite number >= 0, found {v}"));
        }
        v
    }

    pub fn non_negative_rgb(&mut self, v: [f64; 3]) -> DVec3 {
        if v.iter().any(|x| !(*x >= 0.0 && x.is_finite())) {
            self.fail(format!(
                "{v:?}: every component must be a finite number >= 0"
            ));
        }
        DVec3::from_array(v)
    }

    /// A scattering or absorption coefficient per metre.
    pub fn coefficient(&mut self, v: f64) -> f64 {
        if !(v >= 0.0 && v.is_finite()) {
            self.fail(format!("expected a finite number >= 0, found {v}"));
        } else if v > MAX_COEFFICIENT {
            self.fail(outside(
                v,
                &format!("at most {} per m", num(MAX_COEFFICIENT)),
            ));
        }
        v
    }

    pub fn coefficient_rgb(&mut self, v: [f64; 3]) -> DVec3 {
        if v.iter().any(|x| !(*x >= 0.0 && x.is_finite())) {
            self.fail(format!(
                "{v:?}: every component must be a finite number >= 0"
            ));
        } else if v.iter().any(|x| *x > MAX_COEFFICIENT) {
            self.fail(format!(
                "{v:?} is outside the range the GPU can hold (each component at most {} per m)",
                num(MAX_COEFFICIENT)
            ));
        }
        DVec3::from_array(v)
    }

    pub fn albedo(&mut self, v: [f64; 3]) -> DVec3 {
        if v.iter().any(|x| !(0.0..=1.0).contains(x)) {
            self.fail(format!("{v:?}: every component must be in [0, 1]"));
        }
        DVec3::from_array(v)
    }

    /// An angle in degrees in [`MIN_ANGLE_DEGREES`], `max`), in radians.
    pub fn angle(&mut self, degrees: f64, max: f64) -> f64 {
        if !(degrees > 0.0 && degrees < max) {
            self.fail(format!("angle {degrees} degrees must be in (0, {max})"));
        } else if degrees < MIN_ANGLE_DEGREES {
            self.fail(format!(
                "angle {} degrees is outside the range the GPU can hold (at least {} degrees)",
                num(degrees),
                num(MIN_ANGLE_DEGREES)
            ));
        }
        degrees.to_radians()
    }

    pub fn asymmetry(&mut self, g: f64) -> f64 {
        if !(-MAX_ASYMMETRY..=MAX_ASYMMETRY).contains(&g) {
            self.fail(format!(
                "asymmetry g = {g} must be in [-{MAX_ASYMMETRY}, {MAX_ASYMMETRY}] (beyond, f32 loses the phase function's forward peak)"
            ));
        }
        g
    }

    pub fn tiles(&mut self, tiles: [u32; 2]) {
        if tiles.iter().any(|t| !(1..=MAX_GLASS_TILES).contains(t)) {
            self.fail(format!(
                "{tiles:?}: tile counts must be in [1, {MAX_GLASS_TILES}]"
            ));
        }
    }
}

/// `v` is outside the range the GPU can hold (`range`).
pub(crate) fn outside(v: f64, range: &str) -> String {
    format!("{} is outside the range the GPU can hold ({range})", num(v))
}

fn length_range() -> String {
    format!("from {} to {} m", num(MIN_LENGTH), num(MAX_LENGTH))
}

/// A number as messages write it: the shortest form that reads back exactly, with an
/// exponent when very large or small (`1e39`, `0.1`, `60.0`).
pub(crate) fn num(v: f64) -> String {
    if v != 0.0 && !(1e-4..1e7).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v:?}")
    }
}

/// `v` to three significant digits, rounded down (`up` false) or up, so that a bound
/// printed from it is still inside the range it states.
pub(crate) fn rounded(v: f64, up: bool) -> String {
    if !(v.is_finite() && v > 0.0) {
        return num(v);
    }
    let exponent = v.log10().floor() as i32 - 2;
    let scaled = v / 10f64.powi(exponent);
    let mut digits = if up { scaled.ceil() } else { scaled.floor() } as u64;
    let value = |digits: u64| -> f64 { format!("{digits}e{exponent}").parse().unwrap_or(v) };
    // The division may round across an integer: step back inside.
    while !up && value(digits) > v && digits > 1 {
        digits -= 1;
    }
    while up && value(digits) < v {
        digits += 1;
    }
    num(value(digits))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_print_inside_the_range_they_state() {
        assert_eq!(rounded(32712.34, false), "32700.0");
        assert_eq!(rounded(0.000915527, true), "0.000916");
        assert_eq!(rounded(1e15, false), "1e15");
        assert_eq!(rounded(6553.6, false), "6550.0");
        assert_eq!(num(1e39), "1e39");
        assert_eq!(num(-0.03), "-0.03");
        assert_eq!(rounded(f32::MAX as f64, false), "3.4e38");
    }
}
