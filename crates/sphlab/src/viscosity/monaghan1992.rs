//! Monaghan 1992 artificial viscosity.

/// Pi_ij = -alpha c0 mu_ij / rho_avg for an approaching pair (v_ij . r_ij < 0; zero
/// otherwise, which the caller decides), with mu_ij = h v_ij . r_ij / (r^2 + eta^2) and
/// rho_avg = (rho_i + rho_j) / 2.
#[inline]
pub fn pi_from_mu(alpha_c0: f64, mu: f64, rho_i: f64, rho_j: f64) -> f64 {
    -2.0 * alpha_c0 * mu / (rho_i + rho_j)
}
