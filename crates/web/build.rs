//! Embeds the shipped graphs, scenes, profiles and shaders in the wasm module: the page has no
//! file system, so every file a frame reads comes from this bundle.

#[path = "../../build/bundle.rs"]
mod bundle;

fn main() {
    let crate_dir = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets this");
    let root = std::path::Path::new(&crate_dir).join("../..");
    bundle::write_bundle(&root);
}
