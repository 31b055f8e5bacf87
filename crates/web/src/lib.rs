//! The viewer in a browser tab on WebGPU. The frame is the native viewer's:
//! [`epigraph_frame::FrameDriver`] encodes it into the page's encoder, its back buffer is
//! copied into the canvas, and the stats arrive as the browser reads the timestamps back;
//! nothing in the frame path waits. Files come from the bundle embedded in the module. The
//! page in `web/` draws the controls and the timings and calls the exports of `WebViewer`.
//!
//! ```text
//! page query --page_options--> Settings --WebViewer::start(canvas)--> adapter, device, frame
//!     requestAnimationFrame --frame()--> encode, copy to the canvas, submit, poll stats
//!     controls --set_param / set_variant / set_profile / set_scene--> recompile
//!     time-of-day slider --set_time_of_day--> the sun's uniform blocks (atmosphere scenes)
//!     tests --read_frame()--> RGBA8 of the last frame's back buffer
//! ```

#![warn(missing_docs)]

pub mod missing_features;
pub mod page_options;
pub mod sky;

#[cfg(target_arch = "wasm32")]
mod bundle;
#[cfg(target_arch = "wasm32")]
mod canvas;
#[cfg(target_arch = "wasm32")]
mod frame_pixels;
#[cfg(target_arch = "wasm32")]
mod page_state;
#[cfg(target_arch = "wasm32")]
mod viewer;
