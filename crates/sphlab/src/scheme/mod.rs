//! How a pair of particles exchanges momentum and mass (`physics.scheme`): the standard
//! weakly compressible sums, whose dissipation is the artificial viscosity and the density
//! diffusion a case chooses, or a Riemann solver between the two particles, whose
//! dissipation comes from the solver itself ([`ZhangHuAdams2017`]).

pub mod zhang_hu_adams2017;

use crate::particles::Vector;
use serde::{Deserialize, Serialize};
pub use zhang_hu_adams2017::ZhangHuAdams2017;

/// The scheme a case names (`physics.scheme`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SchemeName {
    /// p_i / rho_i^2 + p_j / rho_j^2 in the momentum sum, the plain continuity sum.
    #[default]
    Standard,
    /// The low-dissipation Riemann solver of Zhang, Hu & Adams 2017.
    Riemann,
}

/// A run's scheme, at its reference impedance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scheme {
    /// The standard sums.
    Standard(StandardSums),
    /// Zhang, Hu & Adams 2017.
    Riemann(ZhangHuAdams2017),
}

impl SchemeName {
    /// The scheme of a run with reference density `rho0`, sound speed `c0` and `rho0_g`, rho0
    /// times the gravity still water balances under the run's pressure gradient.
    pub fn scheme(self, rho0: f64, c0: f64, rho0_g: f64) -> Scheme {
        match self {
            Self::Standard => Scheme::Standard(StandardSums),
            Self::Riemann => Scheme::Riemann(ZhangHuAdams2017::new(rho0, c0, rho0_g)),
        }
    }
}

/// What a scheme makes of a pair of fluid particles i and j: the pressure bracket B_ij of
/// d v_i / dt = -sum_j m_j (B_ij + Pi_ij) grad_i W_ij and its own term of d rho_i / dt beside
/// the continuity sum. The pair loop is generic over it, so each scheme's loop is compiled on
/// its own.
pub trait FluidPair: Sync {
    /// B_ij from the pair's pressures p, p / rho^2 and densities at r_ij = x_i - x_j with
    /// relative velocity v_ij = v_i - v_j.
    fn bracket<const D: usize>(&self, pair: &PairState<'_, D>) -> f64;

    /// The scheme's term of d rho_i / dt for neighbour volume `volume_j`, |grad_i W_ij| =
    /// `grad_norm` and heights `y_i`, `y_j`.
    fn density_term<const D: usize>(
        &self,
        pair: &PairState<'_, D>,
        volume_j: f64,
        grad_norm: f64,
        y_i: f64,
        y_j: f64,
    ) -> f64;
}

/// The state of a fluid pair that a [`FluidPair`] reads.
#[derive(Clone, Copy, Debug)]
pub struct PairState<'a, const D: usize> {
    /// p_i and p_j.
    pub p: (f64, f64),
    /// p_i / rho_i^2 and p_j / rho_j^2.
    pub p_term: (f64, f64),
    /// rho_i and rho_j.
    pub rho: (f64, f64),
    /// x_i - x_j.
    pub r_ij: &'a Vector<D>,
    /// |r_ij|.
    pub r: f64,
    /// v_i - v_j.
    pub v_ij: &'a Vector<D>,
}

/// The standard sums: B_ij = p_i / rho_i^2 + p_j / rho_j^2, nothing beside the continuity sum.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StandardSums;

impl FluidPair for StandardSums {
    #[inline]
    fn bracket<const D: usize>(&self, pair: &PairState<'_, D>) -> f64 {
        pair.p_term.0 + pair.p_term.1
    }

    #[inline]
    fn density_term<const D: usize>(
        &self,
        _: &PairState<'_, D>,
        _: f64,
        _: f64,
        _: f64,
        _: f64,
    ) -> f64 {
        0.0
    }
}
