// The host's `Settings` (pipeline.rs): the same four f32 fields in the same order, 16 bytes.
struct Settings {
    threshold: f32,
    strength: f32,
    exposure: f32,
    _pad: f32,
}

@group(0) @binding(0) var<uniform> settings: Settings;
