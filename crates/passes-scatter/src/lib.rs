//! placeholder

pub mod epipolar;
