//! The viewer's frame settings ([`epigraph_frame::settings::Settings`], shared with the web
//! page) as the command line starts them.

use crate::options::ViewOptions;
pub use epigraph_frame::settings::{Settings, MODEST_SIZE};
use epigraph_frame::Variant;

/// The settings `options` start with: the window size is `--size`, else the profile's
/// screen, else [`MODEST_SIZE`].
pub fn from_options(options: &ViewOptions) -> Result<Settings, String> {
    let variant = Variant::by_name(options.variant.as_deref().unwrap_or("epipolar"))
        .map_err(|e| e.to_string())?;
    Settings {
        scene: options.scene.clone(),
        graph: options.graph.clone(),
        shaders: options.shaders.clone(),
        profiles: options.profiles.clone(),
        profile: options.profile.clone(),
        variant,
        screen: MODEST_SIZE,
        overrides: options.overrides.clone(),
    }
    .sized(options.size)
}
