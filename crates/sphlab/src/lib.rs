//! sphlab: a weakly compressible SPH engine for free-surface water flows, in 2D and 3D, whose
//! smoothing kernel is a swappable, measured choice.
//!
//! The data flow one way: case file -> validated [`case::Case`] -> initial particles ->
//! a loop of (neighbour search -> forces -> integration -> measurement) -> writers.
#![deny(missing_docs)]

pub mod kernel;
