//! The validated light and its shadow-map matrices.
//!
//! Shadow depth runs like camera depth: 0 at the light's near plane, 1 at its far plane, so a
//! point is lit when its light-space depth is <= the stored depth (cleared to 1).

use glam::{DMat4, DVec3};

/// Which kind of light, with its geometry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LightKind {
    /// Point light; outside its shadow frustum counts as lit.
    Point {
        /// Light position.
        position: DVec3,
        /// Where the shadow frustum looks.
        target: DVec3,
        /// Full angle of the square shadow frustum in radians.
        shadow_fov: f64,
    },
    /// Spot light with a hard circular cone.
    Spot {
        /// Light position.
        position: DVec3,
        /// The cone axis points at this.
        target: DVec3,
        /// Cone half-angle in radians (also the shadow frustum's half-angle).
        cone_half_angle: f64,
    },
    /// Directional light.
    Directional {
        /// Unit direction the light travels.
        direction: DVec3,
        /// Centre of the orthographic shadow box.
        shadow_center: DVec3,
        /// Half width of the shadow box; depth spans twice this.
        shadow_extent: f64,
    },
}

/// A light with its power, checked on load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Light {
    /// Geometry.
    pub kind: LightKind,
    /// Intensity (point, spot) or irradiance (directional) times colour, per channel.
    pub radiance: DVec3,
    /// Near plane of the shadow projection (perspective lights): in front of every surface
    /// ([`crate::ranges::shadow_planes`]).
    pub near: f64,
    /// Far plane of the shadow projection (perspective lights): the farthest traced point.
    pub far: f64,
    /// Whether the primitives shadow it (the scene file's `casts_shadows`).
    pub casts_shadows: bool,
}

impl LightKind {
    /// Position of a point or spot light.
    pub fn position(&self) -> Option<DVec3> {
        match *self {
            LightKind::Point { position, .. } | LightKind::Spot { position, .. } => Some(position),
            LightKind::Directional { .. } => None,
        }
    }

    /// Unit shadow-frustum axis (direction the light points or travels).
    pub fn axis(&self) -> DVec3 {
        match *self {
            LightKind::Point {
                position, target, ..
            }
            | LightKind::Spot {
                position, target, ..
            } => (target - position).normalize(),
            LightKind::Directional { direction, .. } => direction,
        }
    }

    /// `point`, `spot` or `directional`, as the hosts name the kind.
    pub fn name(&self) -> &'static str {
        match self {
            LightKind::Point { .. } => "point",
            LightKind::Spot { .. } => "spot",
            LightKind::Directional { .. } => "directional",
        }
    }

    /// Stable numeric code shared with WGSL: 0 point, 1 spot, 2 directional.
    pub fn code(&self) -> u32 {
        match self {
            LightKind::Point { .. } => 0,
            LightKind::Spot { .. } => 1,
            LightKind::Directional { .. } => 2,
        }
    }
}

/// An up vector that is not parallel to `axis`.
pub fn up_hint(axis: DVec3) -> DVec3 {
    if axis.y.abs() > 0.99 {
        DVec3::Z
    } else {
        DVec3::Y
    }
}

impl Light {
    /// World -> light view (right-handed, the light looks down -Z).
    pub fn view(&self) -> DMat4 {
        let axis = self.kind.axis();
        let eye = match self.kind {
            LightKind::Point { position, .. } | LightKind::Spot { position, .. } => position,
            LightKind::Directional {
                shadow_center,
                shadow_extent,
                ..
            } => shadow_center - axis * shadow_extent,
        };
        DMat4::look_at_rh(eye, eye + axis, up_hint(axis))
    }

    /// Light view -> clip: perspective for point and spot, orthographic for directional.
    pub fn projection(&self) -> DMat4 {
        match self.kind {
            LightKind::Point { shadow_fov, .. } => {
                DMat4::perspective_rh(shadow_fov, 1.0, self.near, self.far)
            }
            LightKind::Spot {
                cone_half_angle, ..
            } => DMat4::perspective_rh(2.0 * cone_half_angle, 1.0, self.near, self.far),
            LightKind::Directional { shadow_extent, .. } => {
                let e = shadow_extent;
                DMat4::orthographic_rh(-e, e, -e, e, 0.0, 2.0 * e)
            }
        }
    }

    /// World -> light clip space (the shadow map's projection).
    pub fn view_projection(&self) -> DMat4 {
        self.projection() * self.view()
    }

    /// Shadow-map UV (origin top left) and depth of a world point, or `None` behind a
    /// perspective light.
    pub fn shadow_coords(&self, p: DVec3) -> Option<DVec3> {
        let clip = self.view_projection() * p.extend(1.0);
        if clip.w <= 0.0 {
            return None;
        }
        let ndc = clip.truncate() / clip.w;
        Some(DVec3::new(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5, ndc.z))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spot_cone_edge_lands_on_the_shadow_map_edge() {
        let half = 30f64.to_radians();
        let light = Light {
            kind: LightKind::Spot {
                position: DVec3::new(0.0, 10.0, 0.0),
                target: DVec3::ZERO,
                cone_half_angle: half,
            },
            radiance: DVec3::ONE,
            near: 0.1,
            far: 100.0,
            casts_shadows: true,
        };
        // A point on the cone boundary straight "right" of the axis in light view.
        let right = light.view().inverse().transform_vector3(DVec3::X);
        let p = DVec3::new(0.0, 10.0, 0.0) + (DVec3::NEG_Y * half.cos() + right * half.sin()) * 5.0;
        let uv = light.shadow_coords(p).expect("in front of the light");
        assert!(
            (uv.x - 1.0).abs() < 1e-12 && (uv.y - 0.5).abs() < 1e-12,
            "{uv}"
        );
    }

    #[test]
    fn directional_box_maps_its_depth_range_onto_zero_one() {
        let light = Light {
            kind: LightKind::Directional {
                direction: DVec3::new(1.0, -2.0, 0.5).normalize(),
                shadow_center: DVec3::new(3.0, 0.0, -1.0),
                shadow_extent: 20.0,
            },
            radiance: DVec3::ONE,
            near: 0.0,
            far: 40.0,
            casts_shadows: true,
        };
        let axis = light.kind.axis();
        let c = light.shadow_coords(DVec3::new(3.0, 0.0, -1.0)).unwrap();
        let front = light
            .shadow_coords(DVec3::new(3.0, 0.0, -1.0) - axis * 20.0)
            .unwrap();
        assert!((c - DVec3::new(0.5, 0.5, 0.5)).length() < 1e-12, "{c}");
        assert!(front.z.abs() < 1e-12, "{front}");
    }
}
