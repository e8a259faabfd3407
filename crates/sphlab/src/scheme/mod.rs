//! How a pair of particles exchanges momentum and mass (`physics.scheme`): the standard
//! weakly compressible sums, whose dissipation is the artificial viscosity and the density
//! diffusion a case chooses, or a Riemann solver between the two particles, whose
//! dissipation comes from the solver itself ([`ZhangHuAdams2017`]).

pub mod zhang_hu_adams2017;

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
    Standard,
    /// Zhang, Hu & Adams 2017.
    Riemann(ZhangHuAdams2017),
}

impl SchemeName {
    /// The scheme of a run with reference density `rho0`, sound speed `c0` and `rho0_g`, rho0
    /// times the gravity still water balances under the run's pressure gradient.
    pub fn scheme(self, rho0: f64, c0: f64, rho0_g: f64) -> Scheme {
        match self {
            Self::Standard => Scheme::Standard,
            Self::Riemann => Scheme::Riemann(ZhangHuAdams2017::new(rho0, c0, rho0_g)),
        }
    }
}
