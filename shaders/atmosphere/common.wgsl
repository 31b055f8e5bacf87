// The atmosphere's shared arithmetic: densities, phase functions, ray geometry on the
// planet's spheres, the optical-length quadrature and the tables' texel <-> parameter maps.
// Planet space: the planet's centre at the origin, kilometres, y up; a ray is described by
// the radius r of its origin, h = r - ground radius, b = r mu (mu the cosine of its zenith
// angle) and, where the sun matters, mu_s (the sun's zenith cosine at the origin) and nu (the
// cosine between the ray and the sun). Heights along a ray are computed from t (t + 2 b),
// never as a difference of squares of radii, which f32 cannot hold at a planet's radius.
// The including shader declares `atmosphere: Atmosphere` (common/atmosphere_types.wgsl).
#include "common/atmosphere_types.wgsl"

const ATMOSPHERE_PI: f32 = 3.14159265358979;
// Returned for optical lengths of rays that meet the ground (km): exp(-beta * it) is 0.
const ATMOSPHERE_OPAQUE: f32 = 1e30;

fn ground_radius() -> f32 {
    return atmosphere.radii.x;
}

fn top_radius() -> f32 {
    return atmosphere.radii.y;
}

// ---------------------------------------------------------------------------------------
// Constituents

// 0 below the bottom, 1 at the peak, 0 from the top on; linear between.
fn ozone_tent(h: f32) -> f32 {
    let tent = atmosphere.ozone_tent;
    if h <= tent.x || h >= tent.z {
        return 0.0;
    }
    if h <= tent.y {
        return (h - tent.x) / max(tent.y - tent.x, 1e-30);
    }
    return (tent.z - h) / max(tent.z - tent.y, 1e-30);
}

// Integral of the ozone tent from below its bottom to height h (km).
fn ozone_tent_integral(h: f32) -> f32 {
    let tent = atmosphere.ozone_tent;
    let rise = max(tent.y - tent.x, 1e-30);
    let fall = max(tent.z - tent.y, 1e-30);
    if h <= tent.x {
        return 0.0;
    }
    if h <= tent.y {
        return 0.5 * (h - tent.x) * (h - tent.x) / rise;
    }
    let above = max(tent.z - h, 0.0);
    return 0.5 * (tent.y - tent.x) + 0.5 * (fall * fall - above * above) / fall;
}

// The ozone tent's mean over the heights between ha and hb (its value at their middle
// where they nearly meet): exact whatever kinks lie between.
fn ozone_tent_mean(ha: f32, hb: f32) -> f32 {
    if atmosphere.ozone.w != 1.0 {
        return 0.0;
    }
    if abs(hb - ha) < 1e-3 {
        return ozone_tent(0.5 * (ha + hb));
    }
    return (ozone_tent_integral(hb) - ozone_tent_integral(ha)) / (hb - ha);
}

// Density factors at height h (km): x Rayleigh, y Mie, z ozone. An inverse scale height of
// 0 gives exp(0) = 1, the constant profile, with no branch.
fn densities(h: f32) -> vec3<f32> {
    let ozone = select(0.0, ozone_tent(h), atmosphere.ozone.w == 1.0);
    return vec3(exp(-h * atmosphere.rayleigh.w), exp(-h * atmosphere.mie.z), ozone);
}

// Extinction (/km, rgb) of the density factors (or of optical lengths, in km, to an optical
// depth: the same linear map).
fn extinction_of(d: vec3<f32>) -> vec3<f32> {
    return atmosphere.rayleigh.rgb * d.x + (atmosphere.mie.x + atmosphere.mie.y) * d.y
        + atmosphere.ozone.rgb * d.z;
}

// Rayleigh and Mie scattering (/km, rgb each) of the density factors.
fn rayleigh_scattering_of(d: vec3<f32>) -> vec3<f32> {
    return atmosphere.rayleigh.rgb * d.x;
}

fn mie_scattering_of(d: vec3<f32>) -> vec3<f32> {
    return vec3(atmosphere.mie.x * d.y);
}

fn rayleigh_phase(c: f32) -> f32 {
    return 3.0 / (16.0 * ATMOSPHERE_PI) * (1.0 + c * c);
}

// Cornette-Shanks with g = mie.w.
fn mie_phase(c: f32) -> f32 {
    let g = atmosphere.mie.w;
    let g2 = g * g;
    let denom = max(1.0 + g2 - 2.0 * g * c, 1e-6);
    return 3.0 * (1.0 - g2) * (1.0 + c * c)
        / (8.0 * ATMOSPHERE_PI * (2.0 + g2) * denom * sqrt(denom));
}

// ---------------------------------------------------------------------------------------
// Geometry

// r^2 - ground^2 from the height: h (h + 2 ground), exact where the radii are not.
fn rho_squared(h: f32) -> f32 {
    return h * (h + 2.0 * ground_radius());
}

// Height at distance t along a ray from height h0, radius r0, b0 = r0 mu0:
// r(t)^2 - r0^2 = t (t + 2 b0), and r(t) - r0 = that / (r(t) + r0).
fn height_along(h0: f32, r0: f32, b0: f32, t: f32) -> f32 {
    let q = t * (t + 2.0 * b0);
    let rt = sqrt(max(r0 * r0 + q, 0.0));
    return h0 + q / (rt + r0);
}

// Whether the ray from height h (radius r) with b = r mu meets the ground ahead.
fn meets_ground(h: f32, b: f32) -> bool {
    return b < 0.0 && b * b >= rho_squared(max(h, 0.0));
}

// Distance to the ground along a ray that meets it; the root nearer the origin, in the
// form without cancellation.
fn distance_to_ground(h: f32, b: f32) -> f32 {
    let rho2 = rho_squared(max(h, 0.0));
    let disc = max(b * b - rho2, 0.0);
    return rho2 / max(-b + sqrt(disc), 1e-30);
}

// Distance to the top from inside the atmosphere (r <= top), cancellation-free for mu > 0.
fn distance_to_top(r: f32, b: f32) -> f32 {
    let rt = top_radius();
    let q = max((rt - r) * (rt + r), 0.0);
    let disc = sqrt(b * b + q);
    if b > 0.0 {
        return q / (b + disc);
    }
    return disc - b;
}

// The part of a ray inside the atmosphere: x from t, y to t (y < x where it misses), z = 1
// where it ends on the ground. The origin may lie outside (a camera in space).
fn atmosphere_span(h: f32, r: f32, b: f32) -> vec3<f32> {
    let rt = top_radius();
    var t0 = 0.0;
    if r > rt {
        let q = (r - rt) * (r + rt);
        let disc = b * b - q;
        if b >= 0.0 || disc < 0.0 {
            return vec3(0.0, -1.0, 0.0);
        }
        t0 = q / (-b + sqrt(disc));
    }
    if meets_ground(h, b) {
        return vec3(t0, distance_to_ground(h, b), 1.0);
    }
    if r > rt {
        let q = (r - rt) * (r + rt);
        return vec3(t0, -b + sqrt(max(b * b - q, 0.0)), 0.0);
    }
    return vec3(0.0, distance_to_top(r, b), 0.0);
}

// Distance along the line (r, b = r mu) to where it leaves the top sphere for good (the far
// root, whether or not the ray meets the ground first); 0 where the line misses the sphere.
fn line_exit_top(r: f32, b: f32) -> f32 {
    let rt = top_radius();
    if r <= rt {
        return distance_to_top(r, b);
    }
    let disc = b * b - (r - rt) * (r + rt);
    return max(-b + sqrt(max(disc, 0.0)), 0.0);
}

// ---------------------------------------------------------------------------------------
// Optical lengths

// 4-point Gauss-Legendre nodes on [0, 1] and weights summing to 1.
const GL_X = array<f32, 4>(0.0694318442029737, 0.330009478207572, 0.669990521792428,
                           0.930568155797026);
const GL_W = array<f32, 4>(0.173927422568727, 0.326072577431273, 0.326072577431273,
                           0.173927422568727);

// Rayleigh (x) and Mie (y) optical lengths (km) of the ascending leg t in [0, len] from
// (h0, r0, b0 >= 0): density falls away from t = 0, so the leg is integrated in x with
// t = len x^2 (samples crowd where the density is), segments Gauss-Legendre segments of 4
// points. 8 segments hold 1e-5 relative for Earth's 1.2 km Mie scale height at the ground
// horizon.
fn leg_rayleigh_mie(h0: f32, r0: f32, b0: f32, len: f32, segments: u32) -> vec2<f32> {
    var sum = vec2(0.0);
    let inv = 1.0 / f32(segments);
    for (var k = 0u; k < segments; k++) {
        for (var g = 0u; g < 4u; g++) {
            let x = (f32(k) + GL_X[g]) * inv;
            let t = len * x * x;
            let d = densities(height_along(h0, r0, b0, t));
            sum += d.xy * (2.0 * len * x * GL_W[g]);
        }
    }
    return sum * inv;
}

// Distance along the ascending leg from (h0, r0, b0 >= 0) at which it reaches height hk
// (0 where it starts above): t^2 + 2 b0 t = rk^2 - r0^2 = (hk - h0)(rk + r0).
fn leg_distance_to_height(h0: f32, r0: f32, b0: f32, hk: f32) -> f32 {
    if hk <= h0 {
        return 0.0;
    }
    let delta = (hk - h0) * (ground_radius() + hk + r0);
    return delta / (b0 + sqrt(b0 * b0 + delta));
}

// Ozone's optical length over one linear piece of its tent (heights lo..hi, density
// (h - base) / (top - base) times sign): split where the leg crosses lo and hi, so that the
// kinks never fall inside a Gauss-Legendre segment.
fn leg_ozone_piece(h0: f32, r0: f32, b0: f32, len: f32, lo: f32, hi: f32, rising: bool)
    -> f32 {
    if hi <= lo {
        return 0.0;
    }
    let ta = min(leg_distance_to_height(h0, r0, b0, lo), len);
    let tb = min(leg_distance_to_height(h0, r0, b0, hi), len);
    if tb <= ta {
        return 0.0;
    }
    var sum = 0.0;
    let segments = 2u;
    let step = (tb - ta) / f32(segments);
    for (var k = 0u; k < segments; k++) {
        for (var g = 0u; g < 4u; g++) {
            let t = ta + (f32(k) + GL_X[g]) * step;
            let h = clamp(height_along(h0, r0, b0, t), lo, hi);
            let f = select((hi - h) / (hi - lo), (h - lo) / (hi - lo), rising);
            sum += f * GL_W[g];
        }
    }
    return sum * step;
}

fn leg_ozone(h0: f32, r0: f32, b0: f32, len: f32) -> f32 {
    if atmosphere.ozone.w != 1.0 {
        return 0.0;
    }
    let tent = atmosphere.ozone_tent;
    return leg_ozone_piece(h0, r0, b0, len, tent.x, tent.y, true)
        + leg_ozone_piece(h0, r0, b0, len, tent.y, tent.z, false);
}

fn leg_optical_lengths(h0: f32, r0: f32, b0: f32, len: f32, segments: u32) -> vec3<f32> {
    return vec3(leg_rayleigh_mie(h0, r0, b0, len, segments), leg_ozone(h0, r0, b0, len));
}

// Rayleigh, Mie and ozone optical lengths (km) from (h, r, b = r mu) over the distance d
// (the ray must not meet the ground before d). A descending ray is split at its lowest
// point (radius r_p, r_p^2 - ground^2 = rho^2 - b^2) into two legs ascending from it.
fn optical_lengths(h: f32, r: f32, b: f32, d: f32, segments: u32) -> vec3<f32> {
    if b >= 0.0 {
        return leg_optical_lengths(h, r, b, d, segments);
    }
    let q = rho_squared(h) - b * b;
    let rg = ground_radius();
    let rp = sqrt(max(rg * rg + q, 0.0));
    let hp = q / (rp + rg);
    // The leg from the lowest point back to the origin, and the one beyond it (if d passes
    // the lowest point; else the part of the first leg from there to the end is removed).
    let back = leg_optical_lengths(hp, rp, 0.0, -b, segments);
    if d >= -b {
        return back + leg_optical_lengths(hp, rp, 0.0, d + b, segments);
    }
    return back - leg_optical_lengths(hp, rp, 0.0, -b - d, segments);
}

// Optical lengths to the top of the atmosphere, ATMOSPHERE_OPAQUE for rays meeting the ground.
fn optical_lengths_to_top(h: f32, r: f32, b: f32, segments: u32) -> vec3<f32> {
    if meets_ground(h, b) {
        return vec3(ATMOSPHERE_OPAQUE);
    }
    return optical_lengths(h, r, b, distance_to_top(r, b), segments);
}

// (1 - exp(-x)) / x, by its series where the quotient loses f32's digits.
fn one_minus_exp_over(x: vec3<f32>) -> vec3<f32> {
    let series = 1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0)));
    return select((1.0 - exp(-x)) / max(x, vec3(1e-30)), series, x < vec3(0.1));
}

// ---------------------------------------------------------------------------------------
// The planet's shadow

// The part of the line from (h, r, b = r mu) that lies in the planet's shadow, for a
// directional sun at zenith cosine mu_s at the origin and nu = cos(line, sun): the night
// side (r mu_s + t nu < 0) of the cylinder of the ground's radius about the axis through the
// centre along the sun. The squared distance from that axis is r(t)^2 - (r mu_s + t nu)^2,
// so the cylinder's inside is (1 - nu^2) t^2 + 2 (b - r mu_s nu) t + rho^2 - (r mu_s)^2 < 0,
// rho^2 = r^2 - ground^2. Returns (from, to); to <= from where the line is lit throughout.
// A point of the night side is lit exactly where its ray towards the sun misses the ground,
// so this interval and meets_ground(h, r mu_s) agree.
fn shadow_interval(h: f32, r: f32, b: f32, mu_s: f32, nu: f32) -> vec2<f32> {
    let none = vec2(1.0, 0.0);
    let bs = r * mu_s;
    let a = (1.0 - nu) * (1.0 + nu);
    let half_b = b - bs * nu;
    let c = rho_squared(max(h, 0.0)) - bs * bs;
    var lo = -3e38;
    var hi = 3e38;
    if a > 1e-6 {
        let disc = half_b * half_b - a * c;
        if disc <= 0.0 {
            return none;
        }
        // The two roots without cancellation: q / a and c / q.
        let q = -(half_b + select(1.0, -1.0, half_b < 0.0) * sqrt(disc));
        lo = min(q / a, c / q);
        hi = max(q / a, c / q);
    } else if c >= 0.0 {
        // Along the axis the distance from it does not change.
        return none;
    }
    if nu > 0.0 {
        hi = min(hi, -bs / nu);
    } else if nu < 0.0 {
        lo = max(lo, -bs / nu);
    } else if bs >= 0.0 {
        return none;
    }
    if hi <= lo {
        return none;
    }
    return vec2(lo, hi);
}

// The span [t0, t1] of a ray cut by its shadow interval: the lit piece before the shadow,
// the shadowed piece and the lit piece after it, each (from, to) with to <= from where
// empty.
struct ShadowCut {
    before: vec2<f32>,
    shade: vec2<f32>,
    after: vec2<f32>,
}

fn cut_by_shadow(t0: f32, t1: f32, shadow: vec2<f32>) -> ShadowCut {
    if shadow.y <= shadow.x || shadow.y <= t0 || shadow.x >= t1 {
        return ShadowCut(vec2(t0, t1), vec2(t1, t1), vec2(t1, t1));
    }
    let a = max(shadow.x, t0);
    let b = min(shadow.y, t1);
    return ShadowCut(vec2(t0, a), vec2(a, b), vec2(b, t1));
}

// ---------------------------------------------------------------------------------------
// One step of a march

// The exponential through 1 at the middle of a step of length dt that falls at the rate k
// along the ray (a density): x its value at the step's start, e^(k dt / 2), y its mean
// over the step, sinh(k dt / 2) / (k dt / 2), z = k dt. k dt is held within +-60, far past
// any density that matters, so that nothing overflows f32.
fn step_exponential(k: f32, dt: f32) -> vec3<f32> {
    let kd = clamp(k * dt, -60.0, 60.0);
    let half = 0.5 * kd;
    let start = exp(half);
    var mean = 1.0 + half * half / 6.0;
    if abs(half) > 1e-2 {
        mean = 0.5 * (start - 1.0 / start) / half;
    }
    return vec3(start, mean, kd);
}

// Integral over s in [0, dt] of that exponential (e = step_exponential) times the
// transmittance from the step's start, for a step of optical depth tau (transmittance
// t = exp(-tau), the extinction constant across it): (e^(kd/2) - t e^(-kd/2)) / (tau + kd)
// dt, by its series where the quotient loses f32's digits. No new exponential is taken.
fn step_scattering(e: vec3<f32>, dt: f32, tau: vec3<f32>, t: vec3<f32>) -> vec3<f32> {
    let x = tau + e.z;
    let series = e.x * (1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0))));
    let near = abs(x) < vec3(0.1);
    let quotient = (e.x - t / e.x) / select(x, vec3(1.0), near);
    return dt * select(quotient, series, near);
}

// Where, from a step's start, the mean of s over [0, dt] weighted by exp(-k s) lies, given
// e = exp(k dt) (k dt = x): dt (1 / x - 1 / (e - 1)).
fn weighted_centre(x: f32, e: f32, dt: f32) -> f32 {
    if abs(x) < 1e-2 {
        return dt * (0.5 - x / 12.0);
    }
    return dt * clamp(1.0 / x - 1.0 / (e - 1.0), 0.0, 1.0);
}

// Height at offset u from a point of a ray at height h (radius r) where its zenith cosine is
// mu, to second order: h + mu u + (1 - mu^2) u^2 / (2 r); within a step of the march (u
// half a step at most) off by tens of metres over the longest steps, by far less over most.
fn height_near(h: f32, r: f32, mu: f32, u: f32) -> f32 {
    return h + u * (mu + (1.0 - mu * mu) * u / (2.0 * r));
}

// One step [ta, tb] of the ray from (h0, r0, b0 = r0 mu0) with nu = cos(ray, sun), bs0 =
// r0 mu_s0. Within the step each density is taken as the exponential through its value at
// the middle with the rate at which it falls there (the height's derivative along the ray
// is the local cosine, (b0 + t) / r(t)), the height as linear in t, and the extinction as
// constant: the optical depth and the integrals of Rayleigh's and Mie's scattering against
// the transmittance from the step's start are then closed forms, exact for the air's
// exponential fall over steps many scale heights long (ozone's tent is averaged exactly over
// the heights the step spans, so its kinks cost nothing). What varies besides the air (the
// sunlight, psi_ms) is looked up by the caller once, at the centre of the step weighted by
// Rayleigh's density (the point where a quantity linear within the step takes its weighted
// mean, which the middle is not once the air thins several times over the step), whose
// height, radius and sun zenith cosine are returned.
struct MarchStep {
    h: f32,
    r: f32,
    mu_s: f32,
    // Integrals over the step of the Rayleigh and Mie scattering (/km) times the
    // transmittance from the step's start (dimensionless, rgb).
    rayleigh: vec3<f32>,
    mie: vec3<f32>,
    // Transmittance across the step.
    transmittance: vec3<f32>,
}

fn march_step_at(h0: f32, r0: f32, b0: f32, bs0: f32, nu: f32, ta: f32, tb: f32) -> MarchStep {
    let dt = max(tb - ta, 0.0);
    let tm = 0.5 * (ta + tb);
    let hm = max(height_along(h0, r0, b0, tm), 0.0);
    let rm = ground_radius() + hm;
    let mu = clamp((b0 + tm) / rm, -1.0, 1.0);
    let d = densities(hm);
    let k_rayleigh = mu * atmosphere.rayleigh.w;
    let rayleigh = step_exponential(k_rayleigh, dt);
    let mie = step_exponential(mu * atmosphere.mie.z, dt);
    let depth = atmosphere.rayleigh.rgb * (d.x * dt * rayleigh.y)
        + (atmosphere.mie.x + atmosphere.mie.y) * d.y * dt * mie.y
        + atmosphere.ozone.rgb * (dt * ozone_tent_mean(height_near(hm, rm, mu, -0.5 * dt),
                                                       height_near(hm, rm, mu, 0.5 * dt)));
    var out: MarchStep;
    out.transmittance = exp(-depth);
    out.rayleigh = rayleigh_scattering_of(d) * step_scattering(rayleigh, dt, depth,
                                                               out.transmittance);
    out.mie = mie_scattering_of(d) * step_scattering(mie, dt, depth, out.transmittance);
    // Rayleigh's weighted centre: e^(k dt) = (e^(k dt / 2))^2.
    let tc = ta + weighted_centre(rayleigh.z, rayleigh.x * rayleigh.x, dt);
    out.h = max(height_near(hm, rm, mu, tc - tm), 0.0);
    out.r = ground_radius() + out.h;
    out.mu_s = clamp((bs0 + tc * nu) / out.r, -1.0, 1.0);
    return out;
}

// How a march of n segments covers the span [t0, t1] of a ray: from its lowest point tl (where
// the air is densest) one piece runs back to t0 and one on to t1, each given segments in
// proportion to its air, ell (1 - exp(-length / ell)), with ell the distance over which the
// height rises by one scale height from tl along the piece. Within a piece, the distance s
// from tl of boundary x in [0, 1] is uniform in 1 - exp(-s / (2 ell)), the spacing that
// minimises the midpoint rule's error on a density falling as exp(-s / ell) (segments as
// dense as the square root of the density). The scale height is Rayleigh's, or Mie's
// without Rayleigh; with neither (constant air) the segments are equal.
struct MarchPlan {
    tl: f32,
    // Lengths of the piece before tl and of the one after it.
    down: f32,
    up: f32,
    // Their decay lengths.
    ell_down: f32,
    ell_up: f32,
    n: u32,
    // Segments before tl.
    n_down: u32,
}

// The march's scale height (km), 0 for constant air.
fn march_scale_height() -> f32 {
    if atmosphere.rayleigh.w > 0.0 {
        return 1.0 / atmosphere.rayleigh.w;
    }
    if atmosphere.mie.z > 0.0 {
        return 1.0 / atmosphere.mie.z;
    }
    return 0.0;
}

// Distance along a piece rising from radius r with b = r mu >= 0 over which the height
// gains `scale`: s (s + 2 b) = 2 r scale.
fn decay_length(r: f32, b: f32, scale: f32) -> f32 {
    if scale <= 0.0 {
        return 1e30;
    }
    let q = 2.0 * r * scale;
    return q / (sqrt(b * b + q) + b);
}

// The air of a piece of length len and decay length ell (its length for constant air).
fn piece_air(len: f32, ell: f32) -> f32 {
    if len <= 0.0 {
        return 0.0;
    }
    if len < 1e-3 * ell {
        return len;
    }
    return ell * (1.0 - exp(-len / ell));
}

// The plan for n segments over [t0, t1] of the ray from (h, r, b = r mu), lowest at tl.
fn march_plan(n_in: u32, t0: f32, t1: f32, tl: f32, h: f32, r: f32, b: f32) -> MarchPlan {
    let n = max(n_in, 2u);
    let down = max(tl - t0, 0.0);
    let up = max(t1 - tl, 0.0);
    let scale = march_scale_height();
    let rl = ground_radius() + max(height_along(h, r, b, tl), 0.0);
    // r mu at tl is b + tl; the piece back to t0 runs the other way.
    let ell_down = decay_length(rl, max(-(b + tl), 0.0), scale);
    let ell_up = decay_length(rl, max(b + tl, 0.0), scale);
    var n_down = 0u;
    if down > 0.0 {
        let a_down = piece_air(down, ell_down);
        let a_up = piece_air(up, ell_up);
        let share = u32(round(f32(n) * a_down / max(a_down + a_up, 1e-30)));
        n_down = clamp(share, 1u, n - select(0u, 1u, up > 0.0));
    }
    return MarchPlan(tl, down, up, ell_down, ell_up, n, n_down);
}

// Distance from the lowest point of boundary x in [0, 1] of a piece (len, ell).
fn piece_boundary(x: f32, len: f32, ell: f32) -> f32 {
    if x >= 1.0 {
        return len;
    }
    let k = len / (2.0 * ell);
    if k < 1e-3 {
        return x * len;
    }
    return min(-2.0 * ell * log(1.0 - x * (1.0 - exp(-k))), len);
}

// Bounds (t) of segment i of the plan.
fn plan_segment(p: MarchPlan, i: u32) -> vec2<f32> {
    if i < p.n_down {
        let nd = f32(p.n_down);
        let s0 = piece_boundary(f32(p.n_down - i) / nd, p.down, p.ell_down);
        let s1 = piece_boundary(f32(p.n_down - i - 1u) / nd, p.down, p.ell_down);
        return vec2(p.tl - s0, p.tl - s1);
    }
    let nu = f32(p.n - p.n_down);
    let s0 = piece_boundary(f32(i - p.n_down) / nu, p.up, p.ell_up);
    let s1 = piece_boundary(f32(i - p.n_down + 1u) / nu, p.up, p.ell_up);
    return vec2(p.tl + s0, p.tl + s1);
}

// The air of [t0, t1] of the ray from (h, r, b = r mu), in the plan's measure (km of air at
// the density of the span's lowest point) times that density: what the lit pieces of a ray
// cut by the planet's shadow share its steps by.
fn span_air(t0: f32, t1: f32, h: f32, r: f32, b: f32) -> f32 {
    if t1 <= t0 {
        return 0.0;
    }
    let p = march_plan(2u, t0, t1, clamp(-b, t0, t1), h, r, b);
    let scale = march_scale_height();
    var density = 1.0;
    if scale > 0.0 {
        density = exp(-max(height_along(h, r, b, p.tl), 0.0) / scale);
    }
    return density * (piece_air(p.down, p.ell_down) + piece_air(p.up, p.ell_up));
}

// How n steps are shared by the lit pieces of a ray cut by the shadow (from (h, r, b)):
// all to the one there is, or in proportion to their air, at least 2 each, where there are
// two. x: the steps before the shadow, y: after it.
fn lit_steps(cut: ShadowCut, n_in: u32, h: f32, r: f32, b: f32) -> vec2<u32> {
    if cut.before.y > cut.before.x && cut.after.y > cut.after.x {
        let n = max(n_in, 4u);
        let a = span_air(cut.before.x, cut.before.y, h, r, b);
        let c = span_air(cut.after.x, cut.after.y, h, r, b);
        let before = clamp(u32(round(f32(n) * a / max(a + c, 1e-30))), 2u, n - 2u);
        return vec2(before, n - before);
    }
    return vec2(n_in);
}

// The lowest point of the span [t0, t1] of a ray with b = r mu.
fn lowest_point(span: vec3<f32>, b: f32) -> f32 {
    return clamp(-b, span.x, span.y);
}

// A value for an rgba16float table, rounded to the nearest half here: a driver may truncate
// when it converts a storage write (lavapipe does), which doubles the f16 error. Only f16's
// normal range is rounded so: lavapipe's quantizeToF16 flushes subnormals (below 2^-14) to
// 0, which the storage write itself keeps; above the largest half it saturates.
fn nearest_f16(v: vec4<f32>) -> vec4<f32> {
    let q = quantizeToF16(clamp(v, vec4(-65504.0), vec4(65504.0)));
    return select(v, q, abs(v) >= vec4(6.103515625e-5));
}

// ---------------------------------------------------------------------------------------
// Table parameterisations. Texel centres sit exactly at the ends: a coordinate x in [0, 1]
// is the texture coordinate 0.5 / n + x (1 - 1 / n), texel i is x = i / (n - 1).

fn texel_to_unit(i: u32, n: u32) -> f32 {
    return f32(i) / f32(max(n, 2u) - 1u);
}

fn unit_to_texture(x: f32, n: u32) -> f32 {
    let fn_ = f32(n);
    return 0.5 / fn_ + clamp(x, 0.0, 1.0) * (1.0 - 1.0 / fn_);
}

// Transmittance table (Bruneton): x_r = rho / H (rho^2 = r^2 - ground^2, H^2 = top^2 -
// ground^2), x_mu = (d - d_min) / (d_max - d_min) with d the distance to the top,
// d_min = top - r, d_max = rho + H. Returns the unit coordinates (x_mu, x_r).
fn transmittance_unit(h: f32, r: f32, b: f32) -> vec2<f32> {
    let rg = ground_radius();
    let rt = top_radius();
    let big_h = sqrt((rt - rg) * (rt + rg));
    let rho = sqrt(max(rho_squared(h), 0.0));
    let d = distance_to_top(r, b);
    let d_min = rt - r;
    let d_max = rho + big_h;
    return vec2((d - d_min) / max(d_max - d_min, 1e-30), rho / big_h);
}

// Multiple-scattering table: x = (mu_s + 1) / 2 across, x = h / (top - ground) down.
fn multiple_scattering_unit(h: f32, mu_s: f32) -> vec2<f32> {
    return vec2(0.5 * (mu_s + 1.0), h / (top_radius() - ground_radius()));
}

// Sky-view rows: the upper `sky_view_upper_rows(height)` rows run from the zenith (row 0)
// to the horizon, the rest from the horizon to the nadir (last row), so that no texel
// straddles the horizon and filtering never blends sky with ground. Within each half the
// angular distance from the horizon is quadratic in the row: rows crowd at the horizon
// (Hillaire's non-linear latitude, v = 0.5 +- 0.5 sqrt(|l| / l_max), per half).
fn sky_view_upper_rows(height: u32) -> u32 {
    return max(height / 2u, 1u);
}

// Zenith angle of the horizon seen from radius r: cos = -rho / r.
fn horizon_zenith_angle(h: f32, r: f32) -> f32 {
    return acos(clamp(-sqrt(max(rho_squared(h), 0.0)) / r, -1.0, 1.0));
}

// View zenith angle of sky-view row j (texel centre) of `height` rows.
fn sky_view_row_zenith(j: u32, height: u32, theta_h: f32) -> f32 {
    let upper = sky_view_upper_rows(height);
    if j < upper {
        let a = 1.0 - f32(j) / f32(max(upper - 1u, 1u));
        return theta_h * (1.0 - a * a);
    }
    let lower = height - upper;
    let b = f32(j - upper) / f32(max(lower - 1u, 1u));
    return theta_h + (ATMOSPHERE_PI - theta_h) * b * b;
}

// Texture v of view zenith angle theta (inverse of sky_view_row_zenith, continuous within
// each half; the ray grazing the ground counts as sky).
fn sky_view_v(theta: f32, height: u32, theta_h: f32) -> f32 {
    let upper = sky_view_upper_rows(height);
    let fh = f32(height);
    if theta <= theta_h {
        let a = sqrt(clamp((theta_h - theta) / max(theta_h, 1e-30), 0.0, 1.0));
        return (0.5 + (1.0 - a) * f32(upper - 1u)) / fh;
    }
    let lower = height - upper;
    let b = sqrt(clamp((theta - theta_h) / max(ATMOSPHERE_PI - theta_h, 1e-30), 0.0, 1.0));
    return (0.5 + f32(upper) + b * f32(lower - 1u)) / fh;
}

// Sky-view columns: azimuth from the sun, phi = pi u_unit (the sky is symmetric about the
// sun's vertical plane), texel centres at phi = 0 and pi.
fn sky_view_column_azimuth(i: u32, width: u32) -> f32 {
    return ATMOSPHERE_PI * texel_to_unit(i, width);
}

// The camera in planet space (km).
fn planet_position(world: vec3<f32>) -> vec3<f32> {
    return atmosphere.origin.xyz + world * atmosphere.origin.w;
}
