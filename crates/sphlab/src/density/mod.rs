//! Density: the continuity equation's pair term, summation density, and density diffusion
//! (METHOD.md section 2).

pub mod fourtakas2019;

use crate::particles::Vector;

/// The continuity pair term rho_i V_j v_ij . grad_i W_ij of d rho_i / dt.
#[inline]
pub fn continuity<const D: usize>(
    rho_i: f64,
    volume_j: f64,
    v_ij: &Vector<D>,
    grad: &Vector<D>,
) -> f64 {
    rho_i * volume_j * v_ij.dot(grad)
}

/// F_ij = -r_ij . grad_i W_ij / (r^2 + eta^2) = -r dW/dr / (r^2 + eta^2) for an uncorrected
/// gradient, given 1 / (r^2 + eta^2): positive, so that 2 sum_j (f_j - f_i) F_ij V_j
/// approximates the Laplacian of f.
#[inline]
pub fn laplacian_weight<const D: usize>(
    r_ij: &Vector<D>,
    grad: &Vector<D>,
    inv_r2_eta2: f64,
) -> f64 {
    -r_ij.dot(grad) * inv_r2_eta2
}

/// The diffusion pair term delta h c0 2 (rho_j - rho_i - hydro) F_ij V_j, where `hydro` is the
/// hydrostatic part of rho_j - rho_i that the model leaves alone: zero for Molteni &
/// Colagrossi 2009, [`fourtakas2019::hydrostatic_part`] for Fourtakas et al. 2019.
#[inline]
pub fn diffusion(
    delta_h_c0: f64,
    rho_i: f64,
    rho_j: f64,
    hydro: f64,
    weight: f64,
    volume_j: f64,
) -> f64 {
    delta_h_c0 * 2.0 * (rho_j - rho_i - hydro) * weight * volume_j
}
