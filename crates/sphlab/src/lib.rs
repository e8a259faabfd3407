//! sphlab: a weakly compressible SPH engine for free-surface water flows, in 2D and 3D, whose
//! smoothing kernel is a swappable, measured choice.
//!
//! The data flow one way: case file -> validated [`case::Case`] -> initial particles
//! ([`setup`]) -> a loop of (neighbour search -> forces -> integration -> measurement)
//! ([`simulation`], [`run`]) -> writers ([`output`]).
#![deny(missing_docs)]

pub mod analytic;
pub mod case;
pub mod checkpoint;
pub mod correction;
pub mod damping;
pub mod density;
pub mod eos;
pub mod estimate;
pub mod forces;
pub mod frame;
pub mod integrate;
pub mod kernel;
pub mod motion;
pub mod neighbours;
pub mod output;
pub mod particles;
pub mod penetration;
pub mod probe;
pub mod run;
pub mod scheme;
pub mod setup;
pub mod shifting;
pub mod simulation;
pub mod solid;
pub mod space;
pub mod viscosity;
pub mod wall;

/// The engine that makes runs: the crate version and a fingerprint of its sources. A run's
/// summary.json and every checkpoint carry it, so that a validation never reuses a run made
/// by different physics and a checkpoint is resumed only by the engine that wrote it.
pub const ENGINE: &str = concat!(env!("CARGO_PKG_VERSION"), "+", env!("SPHLAB_ENGINE_HASH"));
