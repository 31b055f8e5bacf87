//! The stability suite: every failure case of docs/technique.md section 7 swept over a range
//! (scene mutations in [`cases`], the valley's outdoor ones in [`outdoor_cases`]), each frame
//! checked for NaN/Inf and unfilled pixels, its error against brute force and its
//! frame-to-frame change against brute force's ([`figures`]), held to a profile's
//! [`bounds`], reported per position ([`report`]); [`run`] drives the frames on a GPU.

pub mod bounds;
pub mod cases;
pub mod figures;
pub mod outdoor_cases;
pub mod report;
pub mod run;

pub use bounds::Bounds;
pub use cases::{Case, Sweep, CASES};
pub use outdoor_cases::{cases_for, OUTDOOR_CASES};
pub use report::Row;
pub use run::{run_all, run_case, run_cases, CaseRun, Settings};
