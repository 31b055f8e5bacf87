// Reading the sky-view table in a direction (decoding atmosphere/sky_view.wgsl's texels and
// interpolating them by hand, across the planet's shadow with the help of an analytic
// stand-in for the single scattering), and the view ray's transmittance from the
// transmittance table: the sky and the dome passes share them. Needs `camera`,
// `atmosphere`, `sun`, `transmittance_table`, `sky_view_table` (texture_2d<f32>) and
// `linear_clamp`.
#include "atmosphere/transmittance_lookup.wgsl"
#include "atmosphere/view.wgsl"

// Optical depth (rgb) of the chord of the atmosphere whose lowest point is at height q: for
// each exponential profile its density there times sqrt(2 pi r H) (the chord of a planet
// whose air has no top), for a constant profile the chord's length inside the top; ozone
// aside.
fn chord_depth(q: f32) -> vec3<f32> {
    let r = ground_radius() + q;
    let top = top_radius();
    let chord = 2.0 * sqrt(max((top - r) * (top + r), 0.0));
    var rayleigh = chord;
    if atmosphere.rayleigh.w > 0.0 {
        rayleigh = exp(-q * atmosphere.rayleigh.w) * sqrt(2.0 * ATMOSPHERE_PI * r / atmosphere.rayleigh.w);
    }
    var mie = chord;
    if atmosphere.mie.z > 0.0 {
        mie = exp(-q * atmosphere.mie.z) * sqrt(2.0 * ATMOSPHERE_PI * r / atmosphere.mie.z);
    }
    return atmosphere.rayleigh.rgb * rayleigh + (atmosphere.mie.x + atmosphere.mie.y) * mie;
}

// A smooth stand-in for the single scattering seen along the ray from the eye with cosines mu
// (zenith) and nu (sun), for interpolating the sky-view table's single scattering across the
// edge of the planet's shadow, where it falls by orders of magnitude between texels: the
// share of the ray's length outside the shadow (which goes to 0 at the edge as the
// radiance does); from an eye in the shadow, whose ray's lit part is the one beyond it, that
// share times the transmittance of the chord through the lowest point of the sunlight's path
// to the ray's far end (where that part is lit best: the chord's height is the end's
// distance from the shadow's axis less the ground's radius on the night side, its own
// height on the day side), which carries the sunlight's steep rise away from the edge. 1
// where no shadow lies on the ray.
fn single_scattering_proxy(eye: Eye, mu: f32, nu: f32) -> vec3<f32> {
    let b = eye.r * mu;
    let span = atmosphere_span(eye.h, eye.r, b);
    if span.y <= span.x {
        return vec3(1.0);
    }
    let cut = cut_by_shadow(span.x, span.y, shadow_interval(eye.h, eye.r, b, eye.mu_s, nu));
    if cut.shade.y <= cut.shade.x {
        return vec3(1.0);
    }
    let all = max(span.y - span.x, 1e-30);
    let after = (cut.after.y - cut.after.x) / all;
    if cut.before.y > cut.before.x {
        return vec3((cut.before.y - cut.before.x) / all + after);
    }
    if after <= 0.0 {
        return vec3(0.0);
    }
    let t = cut.after.y;
    let h = max(height_along(eye.h, eye.r, b, t), 0.0);
    let bs = eye.r * eye.mu_s + t * nu;
    var q = h;
    if bs < 0.0 {
        let q2 = max(rho_squared(h) - bs * bs, 0.0);
        q = q2 / (sqrt(ground_radius() * ground_radius() + q2) + ground_radius());
    }
    return after * exp(-chord_depth(q));
}

// The sky-view table's texel c (atmosphere/sky_view.wgsl): its radiance (decoded from
// 256 sqrt(L / E_sun)) and the single-scattering share.
fn sky_view_texel(c: vec2<i32>) -> vec4<f32> {
    let v = textureLoad(sky_view_table, c, 0);
    let root = v.rgb * (1.0 / 256.0);
    return vec4(root * root * sun.irradiance.rgb, v.a);
}

// Radiance from the sky-view table in the unit direction `dir`, bilinear over its four
// nearest texels (by hand: the table is stored encoded). Each texel's radiance is split by
// its single-scattering share: the multiple-scattering parts are interpolated linearly;
// the single-scattering parts are divided by single_scattering_proxy at their own
// directions (those wholly in the shadow left out), interpolated geometrically where every
// quotient is positive (exact for radiance that falls exponentially across texels, as it
// does near the horizon at sunset), linearly elsewhere, and multiplied by the proxy at
// `dir`.
fn sky_view_radiance(eye: Eye, dir: vec3<f32>) -> vec3<f32> {
    let size = textureDimensions(sky_view_table);
    let uv = sky_view_uv(eye, dir, size);
    let p = uv * vec2<f32>(size) - 0.5;
    let i0 = vec2<i32>(floor(p));
    let f = p - floor(p);
    let last = vec2<i32>(size) - 1;
    let theta_h = horizon_zenith_angle(eye.h, eye.r);
    let sin_s = sqrt(max(1.0 - eye.mu_s * eye.mu_s, 0.0));
    var multiple = vec3(0.0);
    var single_lin = vec3(0.0);
    var single_log = vec3(0.0);
    var single_weight = vec3(0.0);
    var single_positive = vec3(true);
    for (var k = 0; k < 4; k++) {
        let o = vec2(k & 1, k >> 1);
        let c = clamp(i0 + o, vec2(0), last);
        let w = select(1.0 - f.x, f.x, o.x == 1) * select(1.0 - f.y, f.y, o.y == 1);
        let texel = sky_view_texel(c);
        multiple += w * texel.rgb * (1.0 - texel.a);
        // The texel's direction: its row's zenith angle and column's azimuth from the sun.
        let theta = sky_view_row_zenith(u32(c.y), size.y, theta_h);
        let mu = cos(theta);
        let nu = mu * eye.mu_s + sin(theta) * sin_s * cos(sky_view_column_azimuth(u32(c.x), size.x));
        let proxy = single_scattering_proxy(eye, mu, nu);
        // Texels wholly in the shadow carry no single scattering to scale.
        let use_it = (proxy > vec3(0.0)) & vec3(w > 0.0);
        let ratio = texel.rgb * texel.a / select(vec3(1.0), proxy, use_it);
        let wk = select(vec3(0.0), vec3(w), use_it);
        single_lin += wk * ratio;
        single_log += wk * log(max(ratio, vec3(1e-37)));
        single_weight += wk;
        single_positive = single_positive & ((ratio > vec3(0.0)) | !use_it);
    }
    let norm = max(single_weight, vec3(1e-30));
    let single_ratio = select(single_lin / norm, exp(single_log / norm), single_positive);
    let proxy = single_scattering_proxy(eye, clamp(dot(dir, eye.up), -1.0, 1.0),
                                        dot(dir, sun.direction.xyz));
    let single = select(vec3(0.0), proxy * single_ratio, single_weight > vec3(0.0));
    return multiple + single;
}

// Transmittance from the camera to distance d along `dir` (clamped to the atmosphere's
// span; a camera in space starts where the ray enters), from the transmittance table.
fn view_transmittance_table(eye: Eye, dir: vec3<f32>, d: f32) -> vec3<f32> {
    let b = eye.r * clamp(dot(dir, eye.up), -1.0, 1.0);
    let span = atmosphere_span(eye.h, eye.r, b);
    if span.y <= span.x || d <= span.x {
        return vec3(1.0);
    }
    var h = eye.h;
    var r = eye.r;
    var b0 = b;
    if span.x > 0.0 {
        // Enter at the top: r = top, r mu = b + t0.
        r = top_radius();
        h = r - ground_radius();
        b0 = b + span.x;
    }
    if d >= span.y && span.z == 0.0 {
        // Through to the top: one look-up.
        return transmittance_to_top(h, r, b0);
    }
    return transmittance_along(h, r, b0, min(d, span.y) - span.x);
}
