//! Wall particles: layers of particles beyond each closed face that enter the fluid's sums
//! like any neighbour. The wall model decides the density, pressure and velocity they show
//! the fluid, and the volume the sums give them.

pub mod adami2012;
pub mod dbc_crespo2007;

use crate::eos::Eos;
use crate::kernel::{Kernel, Shape};
use crate::neighbours::NeighbourList;
use crate::particles::{Particles, Vector};
pub use adami2012::Adami2012;
pub use dbc_crespo2007::Dbc2007;
use serde::{Deserialize, Serialize};

/// The wall model a case names (`physics.wall`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum WallModel {
    /// Dummy particles with pressure extrapolated from the fluid ([`Adami2012`]).
    #[default]
    Adami,
    /// Dynamic boundary particles ([`Dbc2007`]).
    Dbc,
}

impl WallModel {
    /// The model of a run whose still water balances `hydrostatic_gravity` (the gravity
    /// scaled by the run's pressure gradient).
    pub fn walls<const D: usize>(self, hydrostatic_gravity: Vector<D>) -> Walls<D> {
        match self {
            Self::Adami => Walls::Adami(Adami2012::new(hydrostatic_gravity)),
            Self::Dbc => Walls::Dbc(Dbc2007),
        }
    }
}

/// A run's wall model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Walls<const D: usize> {
    /// Adami, Hu & Adams 2012.
    Adami(Adami2012<D>),
    /// Crespo et al. 2007.
    Dbc(Dbc2007),
}

/// The bracket p_i / rho_i^2 + p_w / rho_w^2 of fluid particle i's momentum sum for a wall
/// neighbour w, in a run without gradient correction: a wall pushes and never pulls, so the
/// bracket is clamped at 0 (the artificial viscosity, which resists approach, is added after).
/// A film in tension beside a wall whose pressure is clamped at 0 (Adami) or at rest (DBC)
/// would otherwise be drawn into it.
///
/// With gradient correction the bracket is kept as it is: the corrected gradient need not lie
/// along r_iw, its pull is part of what makes the gradient exact at the free surface, and
/// dropping it lets the surface particles beside a wall of a corrected rational(6) still tank
/// (dp = 0.02 m) be thrown out.
#[inline]
pub fn contact(p_term_i: f64, p_term_w: f64) -> f64 {
    (p_term_i + p_term_w).max(0.0)
}

/// The pressure a fluid particle closing on a wall meets, in a run without gradient
/// correction: the interface pressure of the acoustic Riemann problem between the particle and
/// its mirror image (Zhang, Hu & Adams 2017, as SPHinXsys solves wall pairs),
/// P_a = (rho0 c0 / 2) beta U with beta = min(3 U / c0, 1) ([`ZhangHuAdams2017`]'s limiter) and
/// U = 2 max(v_i . s_i, 0) the speed at which the particle and its mirror close. s_i is the unit
/// vector towards the wall, sum_w V_w grad_i W_iw normalised, so only the approach across the
/// wall counts, not sliding along it. It is added to both sides of each wall pair's bracket
/// ([`contact`] + 2 P_a / (rho_i rho_w)): without it a particle at ambient pressure, in a thin
/// sheet landing on the floor, is held off only by its own pressure, which the sheet's
/// stretching keeps near zero.
///
/// [`ZhangHuAdams2017`]: crate::scheme::ZhangHuAdams2017
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Approach {
    rho0_c0: f64,
    c0: f64,
}

impl Approach {
    /// At reference density `rho0` and sound speed `c0`.
    pub fn new(rho0: f64, c0: f64) -> Self {
        Self {
            rho0_c0: rho0 * c0,
            c0,
        }
    }

    /// P_a of a particle with velocity `v_i` whose wall neighbours sum to
    /// `towards` = sum_w V_w grad_i W_iw.
    #[inline]
    pub fn pressure<const D: usize>(&self, v_i: &Vector<D>, towards: &Vector<D>) -> f64 {
        let norm = towards.norm();
        if norm == 0.0 {
            return 0.0;
        }
        let closing = 2.0 * (v_i.dot(towards) / norm).max(0.0);
        let beta = (crate::scheme::zhang_hu_adams2017::LIMITER * closing / self.c0).min(1.0);
        0.5 * self.rho0_c0 * beta * closing
    }
}

impl<const D: usize> Walls<D> {
    /// Whether wall particles keep their lattice cell as volume, m / rho0, and show the sums
    /// a mass of rho_w m / rho0 (Adami), rather than m / rho_w and m (DBC).
    #[inline]
    pub fn fixed_volume(&self) -> bool {
        matches!(self, Self::Adami(_))
    }

    /// Whether the wall density is a state variable that the continuity equation advances
    /// (DBC) rather than a value derived at every evaluation (Adami).
    pub fn integrates_density(&self) -> bool {
        matches!(self, Self::Dbc(_))
    }

    /// Sets every wall particle's density, pressure and (for the viscous terms) velocity
    /// from the fluid, before the fluid's sums.
    pub fn update<S: Shape>(
        &self,
        kernel: &Kernel<S>,
        eos: &Eos,
        pt: &mut Particles<D>,
        nb: &NeighbourList,
    ) {
        match self {
            Self::Adami(a) => a.update(kernel, eos, pt, nb),
            Self::Dbc(d) => d.update(eos, pt),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_wall_pushes_and_never_pulls() {
        assert_eq!(contact(3e-3, 2e-3), 5e-3);
        assert_eq!(contact(-3e-3, 0.0), 0.0);
        assert_eq!(contact(-3e-3, 2e-3), 0.0);
    }

    /// Against the acoustic solution: a particle closing on a rigid wall at u_n meets
    /// rho0 c0 u_n once beta saturates (3 * 2 u_n >= c0), and (rho0 c0 / 2) (6 u_n / c0) 2 u_n =
    /// 6 rho0 u_n^2 below; sliding along the wall or leaving it meets nothing.
    #[test]
    fn a_particle_closing_on_a_wall_meets_the_acoustic_pressure() {
        let a = Approach::new(1000.0, 20.0);
        let towards = Vector::<2>::new(0.0, -0.3);
        let fast = a.pressure(&Vector::<2>::new(5.0, -4.0), &towards);
        assert!((fast - 1000.0 * 20.0 * 4.0).abs() < 1e-9, "{fast}");
        let slow = a.pressure(&Vector::<2>::new(5.0, -0.5), &towards);
        assert!((slow - 6.0 * 1000.0 * 0.25).abs() < 1e-9, "{slow}");
        assert_eq!(a.pressure(&Vector::<2>::new(5.0, 0.0), &towards), 0.0);
        assert_eq!(a.pressure(&Vector::<2>::new(0.0, 1.0), &towards), 0.0);
        assert_eq!(
            a.pressure(&Vector::<2>::new(0.0, -1.0), &Vector::zeros()),
            0.0
        );
    }
}
