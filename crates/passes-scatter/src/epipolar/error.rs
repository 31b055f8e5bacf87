//! What can be wrong with the pipeline's parameters or inputs.

/// A parameter or input the epipolar rules cannot work with.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EpipolarError {
    /// Exits are spread S/4 per screen side.
    #[error("slices = {slices}: expected a positive multiple of 4 (S/4 exits per screen side)")]
    SliceCount {
        /// The value given.
        slices: u32,
    },
    /// Interpolation sources pack two sample indices into 16 bits each.
    #[error("samples = {samples}: expected 2..=65536 (sources are packed as two u16 indices)")]
    SampleCount {
        /// The value given.
        samples: u32,
    },
    /// The border is the rectangle of the outermost pixel centres.
    #[error("screen = {width}x{height}: expected at least 2x2 pixels")]
    ScreenSize {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },
    /// One refine workgroup holds one segment's flags.
    #[error("initial_step = {step}: expected 1..={max}")]
    InitialStep {
        /// The value given.
        step: u32,
        /// The largest step a refine workgroup holds.
        max: u32,
    },
    /// A density factor of zero would place no samples.
    #[error("epipole_density = 0: expected at least 1")]
    EpipoleDensity,
    /// Tree levels halve the width each time.
    #[error("min/max {what} = {value}: expected a power of two >= 2")]
    TreeSize {
        /// Which size (`resolution` or `max_step`).
        what: &'static str,
        /// The value given.
        value: u32,
    },
    /// The levels kernel keeps level 2 in workgroup memory.
    #[error(
        "min/max resolution = {resolution} exceeds {max}, what the levels kernel holds in \
         workgroup memory"
    )]
    TreeResolution {
        /// Row width asked for.
        resolution: u32,
        /// The largest the kernel holds.
        max: u32,
    },
    /// The coarsest level must fit in the row.
    #[error("min/max max_step = {max_step} exceeds resolution = {resolution}")]
    TreeStep {
        /// Largest step.
        max_step: u32,
        /// Row width.
        resolution: u32,
    },
    /// An input array of the wrong size.
    #[error("{what} has {got} elements, expected {expected}")]
    Length {
        /// Which input.
        what: &'static str,
        /// Elements given.
        got: usize,
        /// Elements expected.
        expected: usize,
    },
}
