//! The directions of the texels of a lat-long image of the visible dome, oriented to the sun's azimuth.

use glam::DVec3;
use std::f64::consts::PI;

/// The direction of texel (i, j) of a w x h lat-long image of the visible dome seen from
/// `position`: azimuth phi = 2 pi (i + 0.5) / w measured from the sun's azimuth, elevation
/// e = (pi / 2)(1 - (j + 0.5) / h); with up = position.normalize(), s = normalize(sun - up *
/// dot(sun, up)) (if the sun is within 1e-6 of the zenith, s = normalize of world x with its
/// up component removed), side = up.cross(s): direction = cos(e) (cos(phi) s + sin(phi) side)
/// + sin(e) up.
///
/// "Within 1e-6 of the zenith" means the sun's component across up is shorter than 1e-6 (the
/// nadir too). Where up is itself along world x, world z stands in for it.
pub fn dome_direction(position: DVec3, sun: DVec3, i: u32, j: u32, w: u32, h: u32) -> DVec3 {
    let up = position.normalize();
    let across = sun - up * sun.dot(up);
    let s = if across.length() > 1e-6 {
        across.normalize()
    } else {
        let x = DVec3::X - up * up.x;
        if x.length() > 1e-6 {
            x.normalize()
        } else {
            (DVec3::Z - up * up.z).normalize()
        }
    };
    let side = up.cross(s);
    let phi = 2.0 * PI * (i as f64 + 0.5) / w as f64;
    let e = PI / 2.0 * (1.0 - (j as f64 + 0.5) / h as f64);
    let (sin_p, cos_p) = phi.sin_cos();
    let (sin_e, cos_e) = e.sin_cos();
    (s * cos_p + side * sin_p) * cos_e + up * sin_e
}
