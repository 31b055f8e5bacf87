//! The ranges a scene's numbers keep so that the GPU holds every value the shaders form from
//! them: they compute in f32 (largest 3.4e38, 24 significant bits) and store radiance in
//! 16-bit floats (largest 65504, 11 significant bits); depth is f32 in [0, 1], 0 at near.

use std::f64::consts::LN_2;

/// Largest magnitude of a coordinate or a length, in metres. The shaders square distances
/// (sphere and cylinder discriminants, the cone quadratics, the table's sqrt(a^2 + h^2)) and
/// take plane hits up to 1e12 times a distance away (rays within 1e-12 of parallel) through
/// matrices that scale by up to 1.2e5 (see [`MIN_ANGLE_DEGREES`]): at 1e15 every product
/// stays below 3e32.
pub const MAX_LENGTH: f64 = 1e15;

/// Smallest positive length (radius, half size, near plane), in metres: the shaders divide by
/// radii and by squared glass half sizes, and at 1e-15 a square (1e-30) is still a normal f32.
pub const MIN_LENGTH: f64 = 1e-15;

/// Smallest field of view or cone angle, in degrees: projections scale by 1 / tan of the half
/// angle, 1.2e5 at 0.001 degrees.
pub const MIN_ANGLE_DEGREES: f64 = 1e-3;

/// Largest scattering or absorption coefficient, per metre: the point-light table multiplies
/// the extinction (the sum of three) by distances clamped at 1e30, 3e37 at most.
pub const MAX_COEFFICIENT: f64 = 1e7;

/// Largest |g| of a Mie phase function. Its forward peak divides by d^1.5 with
/// d = (1 - |g|)^2, formed in f32 as 1 + g^2 - 2g cos with a rounding error up to 1.2e-7; at
/// 0.99 d is 1e-4 and the peak within 0.2 %, at 0.999 it would be off by 18 %.
pub const MAX_ASYMMETRY: f64 = 0.99;

/// Largest far / near ratio of a depth projection (camera or shadow map). f32 depth
/// 1 - near / z resolves z to 2^-24 z / near, and the reconstructed rays lose as much:
/// 2^16 keeps the error within 2^-8 (0.4 %) at the far plane.
pub const MAX_DEPTH_RATIO: f64 = 65536.0;

/// Far / near ratio of a perspective light's shadow projection when no surface is nearer:
/// depth within 2^-12 of distance at its far plane.
pub const SHADOW_DEPTH_RATIO: f64 = 4096.0;

/// Optical depth (ln 4096) beyond which the camera stops tracing: the medium passes 2^-12 of
/// the light from there, below what the 16-bit radiance targets resolve.
pub const REACH_OPTICAL_DEPTH: f64 = 12.0 * LN_2;

/// The largest finite 16-bit float, the most a radiance target (`rgba16float`) holds.
pub const F16_MAX: f64 = 65504.0;

/// The largest finite f32.
pub const F32_MAX: f64 = f32::MAX as f64;

/// Rows of the largest point-light table the shipped graphs and profiles build
/// (`table.size`): the inscattering next to a point light is the first row's, at
/// h = range / (2 x 512).
pub const TABLE_ROWS: f64 = 512.0;

/// Most stained-glass tiles across or down: the shader converts the counts to f32 and
/// indexes tiles as row x across + column in u32; 65536 keeps both exact.
pub const MAX_GLASS_TILES: u32 = 65536;

/// Most lights a scene may have (`light` or `lights`, or a glTF file's): each is a shadow map,
/// a set of uniforms and a pass of the frame, and the graph's light masks are bits of one f64
/// (exact to 2^53).
pub const MAX_LIGHTS: usize = 16;
