//! Zhang, Hu & Adams 2017, a weakly compressible SPH method on a low-dissipation Riemann solver
//! (SPHinXsys's default for free-surface flow). Each pair is the interface of a
//! one-dimensional Riemann problem along e_ij = (x_j - x_i) / r_ij, with left state i and right
//! state j, U_L = v_i . e_ij, U_R = v_j . e_ij, solved with the linearised (acoustic) solver at
//! the reference impedance rho0 c0:
//!
//! - momentum: d v_i / dt = -2 sum_j m_j P* / (rho_i rho_j) grad_i W_ij,
//!   P* = (p_i + p_j) / 2 + (rho0 c0 / 2) beta (U_L - U_R),
//!   with the low-dissipation limiter beta = min(3 max(U_L - U_R, 0) / c0, 1): no dissipation
//!   for pairs moving apart, growing with the square of the approach speed below c0 / 3;
//! - continuity: d rho_i / dt = 2 rho_i sum_j V_j (v_i - v*) . grad_i W_ij with
//!   U* = (U_L + U_R) / 2 + (p_i - p_j) / (2 rho0 c0), which is the plain continuity sum plus
//!   -rho_i sum_j V_j |grad_i W_ij| (p_i - p_j) / (rho0 c0), a pressure diffusion.
//!
//! The diffusion acts on the dynamic pressure only: p_i - p_j less its hydrostatic part
//! rho0 g (y_j - y_i), for the reason Fourtakas et al. 2019 give for delta-SPH (a still tank
//! would otherwise be driven by its own hydrostatic gradient). Fluid pairs only: a wall
//! neighbour enters the momentum sum through [`crate::wall::contact`], and the continuity sum
//! without the diffusion.

use super::{FluidPair, PairState};
use crate::particles::Vector;

/// The solver at a run's reference impedance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ZhangHuAdams2017 {
    rho0_c0: f64,
    c0: f64,
    rho0_g: f64,
}

/// Limiter slope: beta = min(LIMITER U / c0, 1).
pub const LIMITER: f64 = 3.0;

impl ZhangHuAdams2017 {
    /// With reference density `rho0`, sound speed `c0` and `rho0_g`, rho0 times the gravity
    /// still water balances.
    pub fn new(rho0: f64, c0: f64, rho0_g: f64) -> Self {
        Self {
            rho0_c0: rho0 * c0,
            c0,
            rho0_g,
        }
    }

    /// P* of a pair with pressures `p_i`, `p_j` at r_ij = x_i - x_j with relative velocity
    /// v_ij = v_i - v_j.
    #[inline]
    pub fn pressure<const D: usize>(
        &self,
        p_i: f64,
        p_j: f64,
        r_ij: &Vector<D>,
        r: f64,
        v_ij: &Vector<D>,
    ) -> f64 {
        // U_L - U_R = v_ij . e_ij = -v_ij . r_ij / r: the approach speed.
        let approach = -v_ij.dot(r_ij) / r;
        let beta = (LIMITER * approach.max(0.0) / self.c0).min(1.0);
        0.5 * (p_i + p_j) + 0.5 * self.rho0_c0 * beta * approach
    }

    /// The diffusive part of the pair's d rho_i / dt,
    /// -rho_i V_j |grad_i W_ij| [(p_i - p_j) - rho0 g (y_j - y_i)] / (rho0 c0).
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn diffusion(
        &self,
        rho_i: f64,
        volume_j: f64,
        grad_norm: f64,
        p_i: f64,
        p_j: f64,
        y_i: f64,
        y_j: f64,
    ) -> f64 {
        let dynamic = (p_i - p_j) - self.rho0_g * (y_j - y_i);
        -rho_i * volume_j * grad_norm * dynamic / self.rho0_c0
    }
}

/// B_ij = 2 P* / (rho_i rho_j), and the pressure diffusion in the continuity equation.
impl FluidPair for ZhangHuAdams2017 {
    #[inline]
    fn bracket<const D: usize>(&self, pair: &PairState<'_, D>) -> f64 {
        2.0 * self.pressure(pair.p.0, pair.p.1, pair.r_ij, pair.r, pair.v_ij)
            / (pair.rho.0 * pair.rho.1)
    }

    #[inline]
    fn density_term<const D: usize>(
        &self,
        pair: &PairState<'_, D>,
        volume_j: f64,
        grad_norm: f64,
        y_i: f64,
        y_j: f64,
    ) -> f64 {
        self.diffusion(
            pair.rho.0, volume_j, grad_norm, pair.p.0, pair.p.1, y_i, y_j,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    /// The acoustic Riemann solution between two equal states: a pair approaching at U each
    /// (U_L - U_R = 2U) against P* from the exact linear acoustic interface pressure,
    /// p + rho0 c0 U, scaled by the limiter; pairs moving apart see the mean pressure only.
    #[test]
    fn the_interface_pressure_is_the_limited_acoustic_solution() {
        let (rho0, c0) = (1000.0, 20.0);
        let solver = ZhangHuAdams2017::new(rho0, c0, 0.0);
        let r_ij = Vector2::new(-0.01, 0.0); // j to the right of i
        let (p_i, p_j) = (300.0, 100.0);
        for u in [0.1, 1.0, 4.0, 10.0] {
            // i moves right at u, j left at u.
            let v_ij = Vector2::new(2.0 * u, 0.0);
            let beta = (3.0 * 2.0 * u / c0).min(1.0);
            let expected = 200.0 + rho0 * c0 * u * beta;
            let got = solver.pressure(p_i, p_j, &r_ij, 0.01, &v_ij);
            assert!((got - expected).abs() < 1e-9 * expected, "u {u}: {got}");
            let apart = solver.pressure(p_i, p_j, &r_ij, 0.01, &(-v_ij));
            assert_eq!(apart, 200.0);
        }
        // Above c0 / 6 per particle the limiter is 1: the full acoustic impedance.
        let fast = solver.pressure(0.0, 0.0, &r_ij, 0.01, &Vector2::new(8.0, 0.0));
        assert!((fast - rho0 * c0 * 4.0).abs() < 1e-9);
    }

    /// The diffusion is the Riemann interface velocity's pressure jump, and leaves a hydrostatic
    /// column alone: p_i - p_j = rho0 g (y_j - y_i) gives no flux.
    #[test]
    fn the_diffusion_moves_density_down_the_dynamic_pressure_only() {
        let (rho0, c0, g) = (1000.0, 20.0, 9.81);
        let solver = ZhangHuAdams2017::new(rho0, c0, rho0 * g);
        let (y_i, y_j) = (0.1, 0.11);
        let hydrostatic = rho0 * g * (y_j - y_i);
        let still = solver.diffusion(rho0, 1e-4, 50.0, 500.0 + hydrostatic, 500.0, y_i, y_j);
        assert!(still.abs() < 1e-15, "{still}");
        // 100 Pa above the hydrostatic difference: i loses density at
        // rho_i V_j |grad W| 100 / (rho0 c0).
        let d = solver.diffusion(rho0, 1e-4, 50.0, 600.0 + hydrostatic, 500.0, y_i, y_j);
        assert!((d + rho0 * 1e-4 * 50.0 * 100.0 / (rho0 * c0)).abs() < 1e-12);
    }
}
