// The scene's uniform blocks and primitive array, bound by name; scene passes use bindings 5+.
#include "common/scene_types.wgsl"

@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> light: Light;
@group(0) @binding(2) var<uniform> medium: Medium;
@group(0) @binding(3) var<uniform> surfaces: Surfaces;
@group(0) @binding(4) var<storage, read> primitives: array<Primitive>;
