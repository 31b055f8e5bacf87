//! Scenes: camera, light, medium and primitives.
