// The atmosphere and sun uniform blocks, laid out like epigraph_atmosphere's AtmosphereUniform
// and SunUniform: the planet's block never holds the sun, so the tables that do not see the
// sun (transmittance, multiple scattering) are not built again when it moves. Lengths are
// kilometres and coefficients per kilometre on the GPU: f32 keeps metre precision at a
// planet's radius only in kilometres, and every table is parameterised in them.
struct Atmosphere {
    // x ground radius, y top radius (km), z sun angular radius (rad), w cos of it.
    radii: vec4<f32>,
    // rgb Rayleigh scattering at the ground (/km), w inverse scale height (/km, 0 = constant).
    rayleigh: vec4<f32>,
    // x Mie scattering, y Mie absorption (extinction - scattering) at the ground (/km),
    // z inverse scale height (/km, 0 = constant), w phase asymmetry g (Cornette-Shanks).
    mie: vec4<f32>,
    // rgb ozone absorption where its tent is 1 (/km), w = 1 when ozone is present.
    ozone: vec4<f32>,
    // Ozone tent: x bottom, y peak, z top height (km), w = 0.
    ozone_tent: vec4<f32>,
    // rgb ground albedo, w = 0.
    ground_albedo: vec4<f32>,
    // xyz the world origin in planet space (km, the planet's centre at 0; y up), w km per
    // world unit.
    origin: vec4<f32>,
    // x multiple-scattering orders beyond the first that the tables add (0 none, 1 the
    // second alone, ..., 255 the whole series), y sky-view samples per ray, z aerial
    // perspective volume depth (km, f32 bits: bitcast<f32>), w brute-force samples per ray.
    counts: vec4<u32>,
}

struct Sun {
    // xyz unit direction towards the sun (world), w = 0.
    direction: vec4<f32>,
    // rgb sun irradiance at the top of the atmosphere, w = 0.
    irradiance: vec4<f32>,
}
