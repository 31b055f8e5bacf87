//! Embeds the shipped graphs, scenes, profiles and shaders in the binary, so that `epigraph`
//! renders its default scene from any directory.

#[path = "build/bundle.rs"]
mod bundle;

fn main() {
    let root = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets this");
    bundle::write_bundle(std::path::Path::new(&root));
}
