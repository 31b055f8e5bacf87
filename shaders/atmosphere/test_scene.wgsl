// A scene for the atmosphere's GPU tests (crates/frame/tests/graphs/atmosphere_tables.ron):
// the world plane y = 0 seen from the camera up to its far plane, of one constant radiance
// (as if lit by the unattenuated sun), and the sky (depth 1, no radiance) elsewhere. Writes
// scene_radiance and camera_depth as the scene passes do.
@group(0) @binding(0) var<uniform> camera: Camera;

#include "common/scene_types.wgsl"
#include "common/pixel_ray.wgsl"

const TEST_SCENE_RADIANCE: vec3<f32> = vec3(0.25, 0.5, 1.0);

struct FullscreenIn {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

struct TestSceneOut {
    @location(0) radiance: vec4<f32>,
    @builtin(frag_depth) depth: f32,
}

@fragment
fn atmosphere_test_scene_main(in: FullscreenIn) -> TestSceneOut {
    let dir = pixel_ray_dir(in.position.xy, camera.screen.xy);
    var out = TestSceneOut(vec4(0.0, 0.0, 0.0, 1.0), 1.0);
    if dir.y < 0.0 {
        let t = -camera.position.y / dir.y;
        let hit = camera.position.xyz + t * dir;
        let clip = camera.view_proj * vec4(hit, 1.0);
        let depth = clip.z / clip.w;
        if depth < 1.0 {
            out = TestSceneOut(vec4(TEST_SCENE_RADIANCE, 1.0), depth);
        }
    }
    return out;
}
