//! A picture of every particle at one time, independent of the dimension: what the particle
//! files, snapshots and animations are made from.

use crate::particles::{Kind, Particles};

/// Every particle at time `t`, in 3 components (z = 0 in 2D); fluid first, then walls, with
/// their ids.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Frame {
    /// Simulated time [s].
    pub t: f64,
    /// 2 or 3.
    pub dim: usize,
    /// Number of fluid particles (they come first).
    pub n_fluid: usize,
    /// Positions [m].
    pub pos: Vec<[f64; 3]>,
    /// Velocities [m/s].
    pub vel: Vec<[f64; 3]>,
    /// Pressures [Pa].
    pub p: Vec<f64>,
    /// Densities [kg/m^3].
    pub rho: Vec<f64>,
    /// Ids ([`Particles::id`]).
    pub id: Vec<u32>,
}

impl Frame {
    /// The state of `particles` at time `t`.
    pub fn of<const D: usize>(t: f64, particles: &Particles<D>) -> Self {
        let pad = |v: &nalgebra::SVector<f64, D>| {
            let mut out = [0.0; 3];
            out[..D].copy_from_slice(v.as_slice());
            out
        };
        Self {
            t,
            dim: D,
            n_fluid: particles.n_fluid,
            pos: particles.pos.iter().map(pad).collect(),
            vel: particles.vel.iter().map(pad).collect(),
            p: particles.p.clone(),
            rho: particles.rho.clone(),
            id: particles.id.clone(),
        }
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// True when there are no particles.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Fluid or wall.
    pub fn kind(&self, i: usize) -> Kind {
        Kind::of(i, self.n_fluid)
    }
}

/// Why a frame was taken; one frame can be both.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FrameRole {
    /// One of the regular sequence of frames (VTK files, animation).
    pub sequence: bool,
    /// A snapshot the case asked for.
    pub snapshot: bool,
}
