//! Which lights can light what the camera sees, so that a frame models no light that adds
//! nothing to the image. The test is conservative: a light it drops lights no point of the
//! camera's view frustum, while some lights it keeps may light none either.

use crate::camera::Camera;
use crate::light::{Light, LightKind};
use crate::scene::Scene;
use glam::DVec3;

/// The widest screen (width over height) reach is judged for: the frustum's horizontal
/// half-angle is taken at this aspect, which holds every narrower screen's frustum (the
/// vertical field of view is the camera's own). 4 is wider than 32:9.
pub const REACH_ASPECT: f64 = 4.0;

/// Whether `light` can light any point of the camera's view frustum (near to far, for any
/// screen up to [`REACH_ASPECT`] wide): false for a light of zero radiance and for a spot
/// light whose cone (apex at its position, out to its shadow `far`) misses the frustum. Point
/// and directional lights of any radiance always reach.
pub fn reaches_view(scene: &Scene, light: &Light) -> bool {
    if light.radiance.max_element() <= 0.0 {
        return false;
    }
    let LightKind::Spot {
        position,
        cone_half_angle,
        ..
    } = light.kind
    else {
        return true;
    };
    // Before the shadow range is derived (far 0), the cone has no end.
    let reach = if light.far > 0.0 {
        light.far
    } else {
        f64::INFINITY
    };
    let cone = Cone {
        apex: position,
        axis: light.kind.axis(),
        half_angle: cone_half_angle,
        length: reach,
    };
    !Frustum::of(&scene.camera).separated_from(&cone)
}

/// Indices of the lights that reach the view ([`reaches_view`]), in the order of
/// [`Scene::lights`] (0 is [`Scene::light`], k is `more_lights[k - 1]`); `[0]` when none does,
/// since a frame always renders one light.
pub fn rendered_lights(scene: &Scene) -> Vec<usize> {
    let reaching: Vec<usize> = scene
        .lights()
        .enumerate()
        .filter(|(_, l)| reaches_view(scene, l))
        .map(|(k, _)| k)
        .collect();
    if reaching.is_empty() {
        vec![0]
    } else {
        reaching
    }
}

/// A spot light's cone, cut off `length` from its apex.
struct Cone {
    apex: DVec3,
    /// Unit axis.
    axis: DVec3,
    /// In radians, below pi / 2.
    half_angle: f64,
    length: f64,
}

/// The camera's view frustum at [`REACH_ASPECT`]: its corners and its faces' planes.
struct Frustum {
    corners: [DVec3; 8],
    /// (unit outward normal, a point on the plane) of each face.
    faces: [(DVec3, DVec3); 6],
}

impl Frustum {
    fn of(camera: &Camera) -> Frustum {
        let (eye, forward) = (camera.position, camera.forward());
        let right = forward.cross(camera.up).normalize();
        let up = right.cross(forward);
        let tan_y = (0.5 * camera.fov_y).tan();
        let tan_x = tan_y * REACH_ASPECT;
        let mut corners = [DVec3::ZERO; 8];
        for (k, corner) in corners.iter_mut().enumerate() {
            let depth = if k & 4 == 0 { camera.near } else { camera.far };
            let sx = if k & 1 == 0 { -tan_x } else { tan_x };
            let sy = if k & 2 == 0 { -tan_y } else { tan_y };
            *corner = eye + (forward + right * sx + up * sy) * depth;
        }
        // The side faces pass through the eye, each leaning out by the half-angle's tangent.
        let faces = [
            (-forward, eye + forward * camera.near),
            (forward, eye + forward * camera.far),
            ((right - forward * tan_x).normalize(), eye),
            ((-right - forward * tan_x).normalize(), eye),
            ((up - forward * tan_y).normalize(), eye),
            ((-up - forward * tan_y).normalize(), eye),
        ];
        Frustum { corners, faces }
    }

    /// Whether the frustum and the cone provably do not meet: a plane separates them (one of
    /// the frustum's faces, or the plane across the cone's axis at its apex), or the least
    /// distance from the frustum to the cone is shown positive ([`Frustum::min_distance_bound`]).
    /// False does not prove they meet.
    fn separated_from(&self, cone: &Cone) -> bool {
        let behind_apex = self
            .corners
            .iter()
            .all(|&p| cone.axis.dot(p - cone.apex) < 0.0);
        let outside_a_face = self
            .faces
            .iter()
            .any(|&(n, q)| cone.lowest_along(n, q) > 0.0);
        behind_apex || outside_a_face || self.min_distance_bound(cone) > 0.0
    }

    /// A lower bound of the least distance from the frustum to the cone (0 when none is
    /// found), by Frank-Wolfe steps: the distance is convex, so at any point of the frustum
    /// its value plus its slope towards the best corner bounds it from below everywhere.
    fn min_distance_bound(&self, cone: &Cone) -> f64 {
        let centre = self.corners.iter().sum::<DVec3>() / 8.0;
        let scale = (centre - cone.apex).length() + (self.corners[7] - self.corners[0]).length();
        // Rounding in the distances: a bound below this proves nothing.
        let margin = 1e-9 * scale;
        let mut x = centre;
        for step in 0..REACH_STEPS {
            let (distance, slope) = cone.distance(x);
            if distance <= margin {
                return 0.0;
            }
            let corner = self
                .corners
                .iter()
                .copied()
                .min_by(|a, b| slope.dot(*a).total_cmp(&slope.dot(*b)))
                .unwrap_or(x);
            let bound = distance + slope.dot(corner - x);
            if bound > margin {
                return bound;
            }
            x += (corner - x) * (2.0 / (f64::from(step) + 2.0));
        }
        0.0
    }
}

/// Frank-Wolfe steps [`Frustum::min_distance_bound`] takes before it gives up (and the light
/// is kept).
const REACH_STEPS: u32 = 64;

impl Cone {
    /// The least n . (x - q) over the points x of the cut-off cone (`n` unit): the apex's, or
    /// the end of the generator leaning farthest against `n`.
    fn lowest_along(&self, n: DVec3, q: DVec3) -> f64 {
        let at_apex = n.dot(self.apex - q);
        let tilt = n.dot(self.axis).clamp(-1.0, 1.0).acos();
        let steepest = (tilt + self.half_angle).min(std::f64::consts::PI).cos();
        if steepest >= 0.0 {
            at_apex
        } else if self.length.is_finite() {
            at_apex + self.length * steepest
        } else {
            f64::NEG_INFINITY
        }
    }

    /// A lower bound of the distance from `x` to the cut-off cone, the larger of the distances
    /// to the whole cone and to the ball of its length (both convex, both 0 on the cut-off
    /// cone), with its gradient (zero inside).
    fn distance(&self, x: DVec3) -> (f64, DVec3) {
        let v = x - self.apex;
        let length = v.length();
        if length == 0.0 {
            return (0.0, DVec3::ZERO);
        }
        let along = v / length;
        let off_axis = along.dot(self.axis).clamp(-1.0, 1.0).acos();
        let outside = off_axis - self.half_angle;
        let to_cone = if outside <= 0.0 {
            (0.0, DVec3::ZERO)
        } else if outside >= std::f64::consts::FRAC_PI_2 {
            // The apex is the cone's nearest point.
            (length, along)
        } else {
            // Off the surface, along the normal of the generator nearest `x`.
            let across = (along - self.axis * along.dot(self.axis)).normalize_or_zero();
            let normal = across * self.half_angle.cos() - self.axis * self.half_angle.sin();
            (length * outside.sin(), normal)
        };
        let to_ball = (length - self.length, along);
        if to_ball.0 > to_cone.0 {
            to_ball
        } else {
            to_cone
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cone_judged_apart_from_the_frustum_holds_none_of_its_points() {
        let camera = Camera {
            position: DVec3::new(0.0, 1.0, 8.0),
            target: DVec3::new(0.0, 2.0, 0.0),
            up: DVec3::Y,
            fov_y: 60f64.to_radians(),
            near: 0.1,
            far: 30.0,
        };
        let frustum = Frustum::of(&camera);
        let steps = [-1.0, -0.5, 0.0, 0.5, 1.0];
        let grid = || steps.into_iter();
        let points: Vec<DVec3> = grid()
            .flat_map(|x| grid().flat_map(move |y| grid().map(move |z| DVec3::new(x, y, z))))
            .collect();
        // Points of the frustum: each corner weighted by a grid of 7 x 7 x 7 fractions.
        let fractions = (0..7).map(|i| f64::from(i) / 6.0);
        let inside: Vec<DVec3> = fractions
            .clone()
            .flat_map(|a| fractions.clone().map(move |b| (a, b)))
            .flat_map(|(a, b)| fractions.clone().map(move |c| (a, b, c)))
            .map(|(a, b, c)| {
                let k = |i: usize| frustum.corners[i];
                let lerp = |p: DVec3, q: DVec3, t: f64| p + (q - p) * t;
                let near = lerp(lerp(k(0), k(1), a), lerp(k(2), k(3), a), b);
                let far = lerp(lerp(k(4), k(5), a), lerp(k(6), k(7), a), b);
                lerp(near, far, c)
            })
            .collect();
        let axes = points
            .iter()
            .filter(|p| p.length() > 0.0 && p.abs().max_element() == 1.0);
        let (mut cases, mut apart) = (0, 0);
        for apex in points.iter().map(|p| *p * 50.0) {
            for axis in axes.clone().map(|a| a.normalize()) {
                for (half_angle, length) in [(0.15, 10.0), (0.15, 80.0), (1.0, 10.0), (1.0, 80.0)] {
                    let cone = Cone {
                        apex,
                        axis,
                        half_angle,
                        length,
                    };
                    cases += 1;
                    if !frustum.separated_from(&cone) {
                        continue;
                    }
                    apart += 1;
                    for p in &inside {
                        let v = *p - apex;
                        let held =
                            v.length() <= length && v.normalize().dot(axis) >= half_angle.cos();
                        assert!(!held, "{p} lies in a cone judged apart: {apex} {axis}");
                    }
                }
            }
        }
        // Most cones round a 30 m view miss it; the test must find them.
        assert!(apart > cases / 2, "{apart} of {cases} judged apart");
    }
}
