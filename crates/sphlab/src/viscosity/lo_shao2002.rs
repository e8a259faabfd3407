//! Lo & Shao 2002 laminar viscosity (as in DualSPHysics), the nu laplacian(u) term:
//! a_i += sum_j m_j 4 nu r_ij . grad_i W_ij / ((rho_i + rho_j)(r^2 + eta^2)) v_ij.

use super::Pair;
use crate::particles::Vector;

/// The term at the fluid's kinematic viscosity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoShao2002 {
    nu: f64,
}

impl LoShao2002 {
    /// With kinematic viscosity `nu` [m^2/s].
    pub fn new(nu: f64) -> Self {
        Self { nu }
    }

    /// The longest stable step of the explicit viscous term at smoothing length `h`,
    /// dt_nu = 0.125 h^2 / nu (Morris, Fox & Zhu 1997, eq. 23); infinite for nu = 0.
    pub fn time_step(&self, h: f64) -> f64 {
        0.125 * h * h / self.nu
    }

    /// The pair's acceleration of particle i.
    #[inline]
    pub fn acceleration<const D: usize>(&self, p: &Pair<D>) -> Vector<D> {
        p.v_ij
            * (p.mass_j * 4.0 * self.nu * p.r_ij.dot(&p.grad)
                / ((p.rho_i + p.rho_j) * (p.r2 + p.eta2)))
    }
}
