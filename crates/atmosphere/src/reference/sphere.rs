//! Product rules over directions about a local up: Gauss-Legendre in the polar angle, cut at given angles and graded about phase peaks, and on each ring Gauss-Legendre in azimuth, graded about the peaks' azimuths.

use super::quadrature::{for_each_node, rule};
use glam::DVec3;
use std::f64::consts::PI;

/// A direction towards which the integrand has a peak of about `width` radians.
#[derive(Debug, Clone, Copy)]
pub(super) struct Peak {
    /// Unit direction of the peak.
    pub dir: DVec3,
    /// Its angular width, radians.
    pub width: f64,
}

/// The node counts of a rule over directions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct SphereCounts {
    /// Gauss-Legendre nodes per polar segment.
    pub theta_nodes: usize,
    /// Gauss-Legendre nodes per azimuth segment.
    pub phi_nodes: usize,
    /// Gauss-Legendre nodes per polar segment within a peak's outermost cuts.
    pub peak_theta_nodes: usize,
    /// Gauss-Legendre nodes per azimuth segment within a peak's outermost cuts.
    pub peak_phi_nodes: usize,
    /// Even azimuth segments of every ring before the peaks' cuts.
    pub phi_segments: usize,
    /// A ring is cut about a peak's azimuth only where the peak spans less than this many
    /// radians of azimuth along it.
    pub ring_peak_limit: f64,
    /// Cuts either side of a peak, ascending, in multiples of its width (polar) or of the
    /// azimuth over which it changes along a ring.
    pub peak_cuts: &'static [f64],
}

/// Appends to `out` the directions and solid-angle weights of a rule over the polar angles
/// `theta_lo` to `theta_hi` about unit `up`, with azimuth measured from unit `east`
/// (perpendicular to `up`). Polar segments end at `theta_cuts` and about each peak's polar
/// angle; each ring's azimuth segments are even and cut again about each peak's azimuth by
/// multiples of the angle over which the peak changes along that ring.
pub(super) fn sphere_rule(
    up: DVec3,
    east: DVec3,
    (theta_lo, theta_hi): (f64, f64),
    theta_cuts: &[f64],
    peaks: &[Peak],
    counts: &SphereCounts,
    out: &mut Vec<(DVec3, f64)>,
) {
    let north = up.cross(east);
    let polar: Vec<(f64, f64, f64)> = peaks
        .iter()
        .map(|p| {
            let theta = p.dir.dot(up).clamp(-1.0, 1.0).acos();
            let phi = p.dir.dot(north).atan2(p.dir.dot(east)).rem_euclid(2.0 * PI);
            (theta, phi, p.width)
        })
        .collect();
    let mut thetas = vec![theta_lo, theta_hi];
    thetas.extend(theta_cuts.iter().copied());
    for &(theta, _, width) in &polar {
        for &c in counts.peak_cuts {
            thetas.extend([theta - c * width, theta + c * width]);
        }
    }
    let thetas = sorted_inside(thetas, theta_lo, theta_hi);
    // Segments within the outermost cuts of a peak get the peak's node counts.
    let reach = counts.peak_cuts.last().copied().unwrap_or(0.0);
    let mut phis = Vec::new();
    let mut near_phi: Vec<(f64, f64)> = Vec::new();
    for pair in thetas.windows(2) {
        let mid = 0.5 * (pair[0] + pair[1]);
        let near = polar.iter().any(|&(t, _, w)| (mid - t).abs() < reach * w);
        let n_theta = if near {
            counts.peak_theta_nodes
        } else {
            counts.theta_nodes
        };
        for_each_node(pair, rule(n_theta), |theta, w_theta| {
            let (sin_t, cos_t) = theta.sin_cos();
            phis.clear();
            near_phi.clear();
            phis.extend(
                (0..=counts.phi_segments).map(|k| 2.0 * PI * k as f64 / counts.phi_segments as f64),
            );
            for &(theta_p, phi_p, width) in &polar {
                let s = sin_t * theta_p.sin();
                if s <= 1e-12 {
                    continue;
                }
                let d = (theta - theta_p).abs();
                let scale = (width * width + d * d).sqrt() / s.sqrt();
                if scale > counts.ring_peak_limit {
                    // The peak is as broad as the even segments along this ring.
                    continue;
                }
                near_phi.push((phi_p, reach * scale));
                for &c in counts.peak_cuts {
                    let delta = c * scale;
                    if delta < PI {
                        phis.push((phi_p - delta).rem_euclid(2.0 * PI));
                        phis.push((phi_p + delta).rem_euclid(2.0 * PI));
                    }
                }
            }
            let ring = sorted_inside(std::mem::take(&mut phis), 0.0, 2.0 * PI);
            for seg in ring.windows(2) {
                let mid = 0.5 * (seg[0] + seg[1]);
                let near = near_phi.iter().any(|&(p, r)| {
                    let d = (mid - p).rem_euclid(2.0 * PI);
                    d.min(2.0 * PI - d) < r
                });
                let n_phi = if near {
                    counts.peak_phi_nodes
                } else {
                    counts.phi_nodes
                };
                for_each_node(seg, rule(n_phi), |phi, w_phi| {
                    let (sin_p, cos_p) = phi.sin_cos();
                    let dir = (east * cos_p + north * sin_p) * sin_t + up * cos_t;
                    out.push((dir, w_theta * sin_t * w_phi));
                });
            }
            phis = ring;
        });
    }
}

/// The values in [lo, hi], with lo and hi, ascending, without near-duplicates.
fn sorted_inside(mut v: Vec<f64>, lo: f64, hi: f64) -> Vec<f64> {
    v.retain(|&x| x >= lo && x <= hi);
    v.push(lo);
    v.push(hi);
    v.sort_by(f64::total_cmp);
    let eps = 1e-9 * (hi - lo);
    v.dedup_by(|later, earlier| *later - *earlier <= eps);
    if let Some(last) = v.last_mut() {
        *last = hi;
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::phase;

    #[test]
    fn rules_integrate_peaked_phase_functions() {
        let up = DVec3::Z;
        let east = DVec3::X;
        let counts = SphereCounts {
            theta_nodes: 4,
            phi_nodes: 4,
            peak_theta_nodes: 4,
            peak_phi_nodes: 4,
            phi_segments: 4,
            ring_peak_limit: 0.8,
            peak_cuts: &[0.5, 1.5, 4.0],
        };
        let sun = DVec3::new(0.6, 0.0, 0.8);
        let view = DVec3::new(-0.3, 0.5, 0.1).normalize();
        let width = phase::mie_peak_width(0.8);
        let peaks = [Peak { dir: sun, width }, Peak { dir: view, width }];
        let mut rule = Vec::new();
        let horizon = 1.7;
        sphere_rule(up, east, (0.0, PI), &[horizon], &peaks, &counts, &mut rule);
        let total: f64 = rule.iter().map(|(_, w)| w).sum();
        assert!((total - 4.0 * PI).abs() < 1e-8, "{total}");
        for peak in [sun, view] {
            let m: f64 = rule
                .iter()
                .map(|(d, w)| w * phase::mie(d.dot(peak), 0.8))
                .sum();
            assert!((m - 1.0).abs() < 1e-4, "{m}");
        }
        // The product of both peaks, against a much finer rule.
        let product = |rule: &[(DVec3, f64)]| -> f64 {
            rule.iter()
                .map(|(d, w)| w * phase::mie(d.dot(sun), 0.8) * phase::mie(d.dot(view), 0.8))
                .sum()
        };
        let mut fine = Vec::new();
        let fine_counts = SphereCounts {
            theta_nodes: 16,
            phi_nodes: 16,
            peak_theta_nodes: 16,
            peak_phi_nodes: 16,
            phi_segments: 16,
            ring_peak_limit: 10.0,
            peak_cuts: &[0.5, 1.5, 4.0],
        };
        sphere_rule(
            up,
            east,
            (0.0, PI),
            &[horizon],
            &peaks,
            &fine_counts,
            &mut fine,
        );
        let (coarse, fine) = (product(&rule), product(&fine));
        assert!(((coarse - fine) / fine).abs() < 1e-3, "{coarse} vs {fine}");
    }
}
