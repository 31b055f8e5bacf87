//! Where a ray is cut into quadrature segments: at heights graded to each profile's scale height, the tent's kinks, the tangent point, given extra cuts, and where a segment would be optically thick.

use super::optical::densities;
use super::ray::{height_at, sphere_roots, Span};
use crate::planet::{Atmosphere, Profile};

/// How finely rays are cut, and how many Gauss-Legendre nodes each segment gets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Scheme {
    /// Height per segment near the ray's lowest point, in scale heights of the thinnest
    /// exponential profile.
    pub step: f64,
    /// Farther up a segment may instead span this fraction of its height above the lowest
    /// point (where the density is already e^(-step / growth) of its largest).
    pub growth: f64,
    /// The largest optical depth (any channel, bounded from the segment's ends) of a segment;
    /// thicker ones are split evenly.
    pub max_depth: f64,
    /// Gauss-Legendre nodes per segment.
    pub nodes: usize,
    /// Extra heights graded towards the ground, a quarter apart (step, step / 4, ... scale
    /// heights): for integrands that change like the square root of the height there.
    pub ground_levels: u32,
}

/// The profiles of the constituents present (non-zero coefficients) of an atmosphere.
#[derive(Debug, Clone, Copy)]
pub(super) struct Present {
    list: [Profile; 3],
    len: usize,
}

impl Present {
    /// Rayleigh's, Mie's and ozone's profiles, those whose coefficients are not all zero.
    pub fn of(atm: &Atmosphere) -> Present {
        let mut out = Present {
            list: [Profile::None; 3],
            len: 0,
        };
        let present = [
            (atm.rayleigh != glam::DVec3::ZERO, atm.rayleigh_profile),
            (
                atm.mie_extinction != 0.0 || atm.mie_scattering != 0.0,
                atm.mie_profile,
            ),
            (atm.ozone != glam::DVec3::ZERO, atm.ozone_profile),
        ];
        for (here, profile) in present {
            if here {
                out.list[out.len] = profile;
                out.len += 1;
            }
        }
        out
    }

    /// The profiles.
    pub fn profiles(&self) -> &[Profile] {
        &self.list[..self.len]
    }
}

/// Heights in (h_min, top) where segments of a ray whose lowest height is `h_min` end: from
/// the lowest point up, each step is the smallest over the exponential profiles of
/// max(step H, growth (h - h_min)), and every kink of a tent is a cut.
pub(super) fn height_cuts(
    profiles: &[Profile],
    scheme: &Scheme,
    h_min: f64,
    top: f64,
    out: &mut Vec<f64>,
) {
    let mut kinks = [f64::INFINITY; 9];
    let mut n_kinks = 0;
    let mut scale = f64::INFINITY;
    for p in profiles {
        match *p {
            Profile::Exponential { scale_height } => scale = scale.min(scale_height),
            Profile::Tent { bottom, peak, top } => {
                for k in [bottom, peak, top] {
                    if n_kinks < kinks.len() {
                        kinks[n_kinks] = k;
                        n_kinks += 1;
                    }
                }
            }
            Profile::Constant | Profile::None => {}
        }
    }
    let kinks = &mut kinks[..n_kinks];
    kinks.sort_by(f64::total_cmp);
    let mut next_kink = kinks.iter().copied().filter(|&k| k > h_min);
    let mut kink = next_kink.next().unwrap_or(f64::INFINITY);
    if scale.is_finite() {
        let mut level = scheme.step * scale;
        for _ in 0..scheme.ground_levels {
            level /= 4.0;
            if level > h_min && level < top {
                out.push(level);
            }
        }
    }
    let mut h = h_min;
    loop {
        let step = (scheme.step * scale).max(scheme.growth * (h - h_min));
        let mut next = h + step;
        // A kink just past the regular cut replaces it, so that no sliver is left.
        if kink <= next + 0.25 * step {
            next = kink;
            kink = next_kink.next().unwrap_or(f64::INFINITY);
        }
        if next >= top {
            break;
        }
        out.push(next);
        h = next;
    }
}

/// The bound (largest channel) of the extinction of the atmosphere's constituents on a stretch
/// where each density is monotone, from the density factors at its ends.
fn extinction_bound(atm: &Atmosphere, da: [f64; 3], db: [f64; 3]) -> f64 {
    atm.rayleigh.max_element() * da[0].max(db[0])
        + atm.mie_extinction * da[1].max(db[1])
        + atm.ozone.max_element() * da[2].max(db[2])
}

/// The cuts, ascending from `span.start` to `span.end`, of the ray from radius `r` with
/// cosine `mu`: the crossings of the graded heights of `profiles`, the tangent point, the
/// `extra` distances inside the span, and with `depth_of` (the atmosphere whose optical depth
/// bounds segments) even splits of thick segments. Between two cuts the height is monotone and
/// every profile smooth.
#[allow(clippy::too_many_arguments)]
pub(super) fn cuts(
    ground: f64,
    top: f64,
    profiles: &[Profile],
    depth_of: Option<&Atmosphere>,
    scheme: &Scheme,
    r: f64,
    mu: f64,
    span: &Span,
    extra: &[f64],
    out: &mut Vec<f64>,
) {
    out.clear();
    let (a, b) = (span.start, span.end);
    let tangent = -r * mu;
    let has_tangent = tangent > a && tangent < b;
    let h_min = if has_tangent {
        r * ((1.0 - mu) * (1.0 + mu)).sqrt() - ground
    } else {
        height_at(r, mu, a, ground).min(height_at(r, mu, b, ground))
    };
    out.push(a);
    out.push(b);
    if has_tangent {
        out.push(tangent);
    }
    out.extend(extra.iter().copied().filter(|&t| t > a && t < b));
    let first_level = out.len();
    height_cuts(profiles, scheme, h_min, top - ground, out);
    for i in first_level..out.len() {
        // Replace each height by its crossings; NaN marks the ones outside the span.
        let mut crossings = [f64::NAN; 2];
        if let Some((t1, t2)) = sphere_roots(r, mu, ground + out[i]) {
            for (slot, t) in crossings.iter_mut().zip([t1, t2]) {
                if t > a && t < b {
                    *slot = t;
                }
            }
        }
        out[i] = crossings[0];
        if !crossings[1].is_nan() {
            out.push(crossings[1]);
        }
    }
    out.retain(|t| !t.is_nan());
    out.sort_by(f64::total_cmp);
    let eps = 1e-9 * (b - a).max(1.0);
    out.dedup_by(|later, earlier| *later - *earlier <= eps);
    // The last point may have been merged into a neighbour: end exactly at b.
    if let Some(last) = out.last_mut() {
        *last = b;
    }
    if let Some(atm) = depth_of {
        if scheme.max_depth.is_finite() {
            // Even splits of thick segments go after the cuts, then all are sorted again.
            let n = out.len();
            let mut prev = densities(atm, height_at(r, mu, out[0], ground));
            for i in 1..n {
                let (ta, tb) = (out[i - 1], out[i]);
                let next = densities(atm, height_at(r, mu, tb, ground));
                let bound = extinction_bound(atm, prev, next) * (tb - ta);
                prev = next;
                let pieces = (bound / scheme.max_depth).ceil().clamp(1.0, 256.0) as usize;
                for k in 1..pieces {
                    out.push(ta + (tb - ta) * k as f64 / pieces as f64);
                }
            }
            if out.len() > n {
                out.sort_by(f64::total_cmp);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::ray::shell_span;

    #[test]
    fn cuts_cover_the_span_in_order_and_include_the_kinks_and_tangent() {
        let atm = Atmosphere::earth();
        let scheme = Scheme {
            step: 1.0,
            growth: 0.25,
            max_depth: 1.0,
            nodes: 6,
            ground_levels: 0,
        };
        let r = atm.ground_radius + 30_000.0;
        let mu = -0.05;
        let span = shell_span(atm.ground_radius, atm.top_radius, r, mu, f64::INFINITY).unwrap();
        let mut out = Vec::new();
        let present = Present::of(&atm);
        let profiles = present.profiles();
        cuts(
            atm.ground_radius,
            atm.top_radius,
            profiles,
            Some(&atm),
            &scheme,
            r,
            mu,
            &span,
            &[],
            &mut out,
        );
        assert_eq!(out[0], span.start);
        assert_eq!(*out.last().unwrap(), span.end);
        assert!(out.windows(2).all(|p| p[1] > p[0]));
        let tangent = -r * mu;
        assert!(out.iter().any(|&t| (t - tangent).abs() < 1e-6));
        // The ray's lowest point is 22 km up: the 10 km kink is never reached.
        for kink in [25_000.0, 40_000.0] {
            let near = out
                .iter()
                .map(|&t| (height_at(r, mu, t, atm.ground_radius) - kink).abs())
                .fold(f64::INFINITY, f64::min);
            assert!(near < 1e-6, "kink {kink}: nearest cut {near} m off");
        }
    }
}
