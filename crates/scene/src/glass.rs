//! The validated stained-glass pane.

use glam::DVec3;

/// Maximum number of distinct glass colours (the uniform block holds a fixed array).
pub const MAX_GLASS_COLORS: usize = 8;

/// A rectangular pane of coloured tiles. Renderers tint the light's whole ray through the pane
/// by the tile colour (a gobo: the light-colour texture is rendered from the light).
#[derive(Debug, Clone, PartialEq)]
pub struct Glass {
    /// Centre of the pane.
    pub center: DVec3,
    /// Unit normal.
    pub normal: DVec3,
    /// Unit in-plane axis along the width (`tiles[0]`).
    pub tangent: DVec3,
    /// Unit in-plane axis along the height (`tiles[1]`).
    pub bitangent: DVec3,
    /// Half width and half height.
    pub half_size: [f64; 2],
    /// Tile counts across and down.
    pub tiles: [u32; 2],
    /// Tile colours, assigned in row-major order, cycling.
    pub colors: Vec<DVec3>,
}

impl Glass {
    /// Builds the in-plane frame from the normal (the width axis is horizontal when possible).
    pub fn new(
        center: DVec3,
        normal: DVec3,
        half_size: [f64; 2],
        tiles: [u32; 2],
        colors: Vec<DVec3>,
    ) -> Self {
        let normal = normal.normalize();
        let tangent = crate::light::up_hint(normal).cross(normal).normalize();
        let bitangent = normal.cross(tangent);
        Glass {
            center,
            normal,
            tangent,
            bitangent,
            half_size,
            tiles,
            colors,
        }
    }

    /// Distance from `p` to the pane.
    pub fn distance(&self, p: DVec3) -> f64 {
        let local = p - self.center;
        let u = self
            .tangent
            .dot(local)
            .clamp(-self.half_size[0], self.half_size[0]);
        let v = self
            .bitangent
            .dot(local)
            .clamp(-self.half_size[1], self.half_size[1]);
        (local - self.tangent * u - self.bitangent * v).length()
    }

    /// Transmittance of the segment from `from` to `to`: the tile colour where it crosses the
    /// pane, white where it does not.
    pub fn transmittance(&self, from: DVec3, to: DVec3) -> DVec3 {
        let d = to - from;
        let denom = self.normal.dot(d);
        if denom.abs() < 1e-12 {
            return DVec3::ONE;
        }
        let t = self.normal.dot(self.center - from) / denom;
        if !(0.0..=1.0).contains(&t) {
            return DVec3::ONE;
        }
        let local = from + d * t - self.center;
        let u = (self.tangent.dot(local) / self.half_size[0] + 1.0) * 0.5;
        let v = (self.bitangent.dot(local) / self.half_size[1] + 1.0) * 0.5;
        if !(0.0..1.0).contains(&u) || !(0.0..1.0).contains(&v) {
            return DVec3::ONE;
        }
        let tx = (u * f64::from(self.tiles[0])) as usize;
        let ty = (v * f64::from(self.tiles[1])) as usize;
        self.colors[(ty * self.tiles[0] as usize + tx) % self.colors.len()]
    }
}
