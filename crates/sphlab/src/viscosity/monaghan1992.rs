//! Monaghan 1992 artificial viscosity.

use crate::particles::Vector;

/// Pi_ij = -alpha c0 mu_ij / rho_avg when v_ij . r_ij < 0 (approaching), else 0, with
/// mu_ij = h v_ij . r_ij / (r^2 + eta^2) and rho_avg = (rho_i + rho_j) / 2.
#[inline]
#[allow(clippy::too_many_arguments)]
pub fn pi_ij<const D: usize>(
    alpha_c0: f64,
    h: f64,
    v_ij: &Vector<D>,
    r_ij: &Vector<D>,
    r2: f64,
    eta2: f64,
    rho_i: f64,
    rho_j: f64,
) -> f64 {
    let vr = v_ij.dot(r_ij);
    if vr >= 0.0 {
        return 0.0;
    }
    let mu = h * vr / (r2 + eta2);
    -alpha_c0 * mu / (0.5 * (rho_i + rho_j))
}
