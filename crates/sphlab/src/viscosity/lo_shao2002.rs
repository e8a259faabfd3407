//! Lo & Shao 2002 laminar viscosity (as in DualSPHysics): the nu laplacian(u) term.

use crate::particles::Vector;

/// m_j 4 nu r_ij . grad_i W_ij / ((rho_i + rho_j)(r^2 + eta^2)) v_ij.
#[inline]
#[allow(clippy::too_many_arguments)]
pub fn acceleration<const D: usize>(
    mass_j: f64,
    nu: f64,
    r_ij: &Vector<D>,
    grad: &Vector<D>,
    r2: f64,
    eta2: f64,
    rho_i: f64,
    rho_j: f64,
    v_ij: &Vector<D>,
) -> Vector<D> {
    v_ij * (mass_j * 4.0 * nu * r_ij.dot(grad) / ((rho_i + rho_j) * (r2 + eta2)))
}
