//! Offline studies that exercise the flight-software laws (no simulation needed).
//!
//! * [`attitude_maneuvers`]: the Monte Carlo study of MIT SGA Memo #26 (`rvd study
//!   attitude-maneuvers`).
//! * [`iru_appendix_b`]: the IRU alignment test cases of seed 9.6.2.1 Appendix B (`rvd study
//!   iru-alignment`).
//!
//! Random cases come from [`crate::rng::SplitMix64`], so the crate stays nalgebra-only.

pub mod attitude_maneuvers;
pub mod iru_appendix_b;

pub use attitude_maneuvers::{StudyConfig, StudyReport, run_study, run_study_with};
