//! The monotonic clock of CPU timings: std's natively; on the web, where std's `Instant`
//! panics, one that reads the page's `performance.now()`.

#[cfg(not(target_arch = "wasm32"))]
pub(crate) use std::time::Instant;
#[cfg(target_arch = "wasm32")]
pub(crate) use web_time::Instant;
