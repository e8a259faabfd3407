//! Particle data as structure of arrays: fluid particles first, wall particles after them.

use crate::space::Space;
use nalgebra::SVector;

/// A position, velocity or force in D dimensions.
pub type Vector<const D: usize> = SVector<f64, D>;

/// Fluid or wall.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A fluid particle.
    Fluid,
    /// A wall particle.
    Wall,
}

impl Kind {
    /// The kind of particle `i` when the first `n_fluid` are fluid.
    pub fn of(i: usize, n_fluid: usize) -> Self {
        if i < n_fluid {
            Self::Fluid
        } else {
            Self::Wall
        }
    }
}

/// All particles of a run; index i < `n_fluid` is fluid, the rest wall. Each carries its id,
/// its index at the start; the ids stay in increasing order, and index and id differ only
/// after fluid particles have left through an open face ([`Particles::remove_fluid`]).
#[derive(Clone, Debug, Default)]
pub struct Particles<const D: usize> {
    /// Number of fluid particles (they come first).
    pub n_fluid: usize,
    /// Positions [m].
    pub pos: Vec<Vector<D>>,
    /// Velocities [m/s]; for wall particles, the velocity the viscous terms see (the Adami
    /// no-slip extrapolation, or the wall's own with DBC).
    pub vel: Vec<Vector<D>>,
    /// Densities [kg/m^3].
    pub rho: Vec<f64>,
    /// Pressures [Pa].
    pub p: Vec<f64>,
    /// Masses [kg].
    pub mass: Vec<f64>,
    /// Ids.
    pub id: Vec<u32>,
    /// Per wall particle (index i - n_fluid): the wall's own velocity u_w [m/s], zero where
    /// it is fixed.
    pub wall_vel: Vec<Vector<D>>,
    /// Per wall particle: the wall's own acceleration a_w [m/s^2].
    pub wall_acc: Vec<Vector<D>>,
    /// The space they live in: which axes are periodic.
    pub space: Space<D>,
}

impl<const D: usize> Particles<D> {
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// True when there are no particles.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Number of wall particles.
    pub fn n_wall(&self) -> usize {
        self.len() - self.n_fluid
    }

    /// Fluid or wall.
    pub fn kind(&self, i: usize) -> Kind {
        Kind::of(i, self.n_fluid)
    }

    /// x_i - x_j, the minimum image on periodic axes.
    #[inline(always)]
    pub fn separation(&self, i: usize, j: usize) -> Vector<D> {
        self.space.delta(&self.pos[i], &self.pos[j])
    }

    /// The index of the fluid particle with id `id`, if it is still in the run.
    pub fn fluid_index(&self, id: u32) -> Option<usize> {
        self.id[..self.n_fluid].binary_search(&id).ok()
    }

    /// Appends a particle, its id its index.
    pub(crate) fn push(&mut self, pos: Vector<D>, rho: f64, p: f64, mass: f64) {
        self.id
            .push(u32::try_from(self.pos.len()).expect("fewer than 2^32 particles"));
        self.pos.push(pos);
        self.vel.push(Vector::zeros());
        self.rho.push(rho);
        self.p.push(p);
        self.mass.push(mass);
    }

    /// Takes out the `leaving` fluid particles, keeping the order of the rest and of the
    /// walls, which move down by as many places; the arrays shrink where they are, never
    /// moving.
    pub(crate) fn remove_fluid(&mut self, leaving: &Leaving) {
        assert_eq!(leaving.n_fluid(), self.n_fluid);
        leaving.every_row(&mut self.pos);
        leaving.every_row(&mut self.vel);
        leaving.every_row(&mut self.rho);
        leaving.every_row(&mut self.p);
        leaving.every_row(&mut self.mass);
        leaving.every_row(&mut self.id);
        self.n_fluid -= leaving.count();
    }
}

/// Fluid particles leaving the run, and how an array loses their rows: one with a row per
/// fluid particle, or one with a row per particle, the walls' after the fluid's. Whatever
/// holds per-particle state takes them out with it, in place and in order.
pub(crate) struct Leaving {
    /// Per fluid particle: it leaves.
    flags: Vec<bool>,
    count: usize,
}

impl Leaving {
    /// The fluid particles `gone` (indices) of `n_fluid`.
    pub(crate) fn new(n_fluid: usize, gone: &[usize]) -> Self {
        let mut flags = vec![false; n_fluid];
        for &i in gone {
            flags[i] = true;
        }
        let count = flags.iter().filter(|&&l| l).count();
        Self { flags, count }
    }

    /// How many leave.
    pub(crate) fn count(&self) -> usize {
        self.count
    }

    /// The fluid particles there were.
    pub(crate) fn n_fluid(&self) -> usize {
        self.flags.len()
    }

    /// Takes their rows out of `v`, which has one per fluid particle.
    pub(crate) fn fluid_rows<T>(&self, v: &mut Vec<T>) {
        self.retain(v, |i| !self.flags[i]);
    }

    /// Takes their rows out of `v`, which has one per particle, the walls' after the fluid's.
    pub(crate) fn every_row<T>(&self, v: &mut Vec<T>) {
        self.retain(v, |i| i >= self.flags.len() || !self.flags[i]);
    }

    fn retain<T>(&self, v: &mut Vec<T>, keep: impl Fn(usize) -> bool) {
        let mut i = 0;
        v.retain(|_| {
            i += 1;
            keep(i - 1)
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Removing fluid particles keeps the rest and the walls in order, with their ids, in the
    /// same allocation; the remaining ids are found by id.
    #[test]
    fn leaving_fluid_particles_take_nothing_else_with_them() {
        let mut pt = Particles::<2>::default();
        for k in 0..6 {
            let x = f64::from(k);
            pt.push(Vector::<2>::new(x, 0.0), 1000.0 + x, x, 0.1 * x);
        }
        pt.n_fluid = 4;
        let before = pt.pos.as_ptr();
        pt.remove_fluid(&Leaving::new(4, &[1, 3]));
        assert_eq!(pt.n_fluid, 2);
        assert_eq!(pt.id, vec![0, 2, 4, 5]);
        let xs: Vec<f64> = pt.pos.iter().map(|x| x[0]).collect();
        assert_eq!(xs, vec![0.0, 2.0, 4.0, 5.0]);
        assert_eq!(pt.rho, vec![1000.0, 1002.0, 1004.0, 1005.0]);
        assert_eq!(pt.p, vec![0.0, 2.0, 4.0, 5.0]);
        assert_eq!(pt.mass[1], 0.2);
        assert_eq!(pt.vel.len(), 4);
        assert_eq!(pt.pos.as_ptr(), before);
        assert_eq!((pt.kind(1), pt.kind(2)), (Kind::Fluid, Kind::Wall));
        assert_eq!(pt.fluid_index(2), Some(1));
        assert_eq!(pt.fluid_index(1), None);
        assert_eq!(pt.fluid_index(4), None, "a wall is not fluid");
    }
}
