//! Bonet & Lok 1999 kernel gradient correction: grad_i W_ij is replaced by L_i^-1 grad_i W_ij
//! with L_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij, which makes the gradient of any linear
//! field exact.

use crate::kernel::{Kernel, Shape};
use crate::neighbours::NeighbourList;
use crate::particles::{Particles, Vector};
use nalgebra::SMatrix;
use rayon::prelude::*;

/// Below this share of the bulk's |det L| the particle has too few neighbours for a
/// correction, e.g. an isolated splash, and keeps the plain gradient. In the bulk of a lattice
/// L = c I (c the kernel's lattice gradient sum), so the floor is `MIN_DETERMINANT * c^D`:
/// relative, so that it does not depend on the kernel's normalisation constant.
pub const MIN_DETERMINANT: f64 = 0.1;

/// The |det L| below which the plain gradient is kept, for a kernel whose lattice gradient
/// sum is `c`, in D dimensions.
pub fn determinant_floor(c: f64, dim: usize) -> f64 {
    MIN_DETERMINANT * c.powi(dim as i32)
}

/// The value of h |L_i^-1 sum_j V_j grad_i W_ij|, the corrected gradient of a constant field
/// (zero wherever the support is complete), at which a particle counts as fully truncated by a
/// free surface ([`surface_weight`]). Its momentum then keeps the symmetric form scaled by the
/// bulk's 1/c rather than L_i^-1: the symmetric form sets p = 0 half a spacing above the top
/// row (it acts as if the missing neighbours held -p_i), and L_i^-1 of the truncated support
/// turns that into a net upward force, so that the top rows of still water would settle with
/// less pressure than the hydrostatic column. The value is the one of 0, 0.01, 0.03 and 0.1
/// with which the most corrected still tanks read rho g h (CHANGELOG.md has the comparison).
pub const SURFACE_GAUGE: f64 = 0.01;

/// How far particle i's momentum has moved from L_i^-1 to the bulk's 1/c, from its `gauge`
/// h |L_i^-1 sum_j V_j grad_i W_ij|: w = min(1, gauge / [`SURFACE_GAUGE`]), so that the
/// momentum gradient (1 - w) L_i^-1 grad W + w grad W / c is continuous in the positions (a
/// switch would kick particles as they cross the gauge).
pub fn surface_weight(gauge: f64) -> f64 {
    (gauge / SURFACE_GAUGE).min(1.0)
}

/// The share of the density diffusion a particle keeps: 1 up to [`SURFACE_GAUGE`], falling
/// linearly to 0 at twice it; a pair diffuses with the product of its two shares. Where a
/// free surface truncates the support, the top rows hold the density their momentum balance
/// needs, and diffusing it away drives a slow circulation from the corners of the surface.
/// The fade starts where the momentum's ramp ends, so that the bulk of a disordered lattice,
/// whose gauges stay below [`SURFACE_GAUGE`], keeps all of its diffusion.
pub fn diffusion_share(gauge: f64) -> f64 {
    (2.0 - gauge / SURFACE_GAUGE).clamp(0.0, 1.0)
}

/// A run's gradient correction: the determinant floor and the bulk's lattice sum c.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Correction {
    /// |det L| below which the plain gradient is kept ([`determinant_floor`]).
    pub floor: f64,
    /// 1/c, the bulk lattice's L^-1 = I / c, for particles at a free surface.
    pub inverse_c: f64,
}

impl Correction {
    /// The correction for a kernel whose lattice gradient sum is `c`, in `dim` dimensions.
    pub fn new(c: f64, dim: usize) -> Self {
        Self {
            floor: determinant_floor(c, dim),
            inverse_c: 1.0 / c,
        }
    }

    /// L_i^-1 and the surface gauge h |L_i^-1 sum_j V_j grad_i W_ij| of every fluid particle,
    /// into `inverses` and `gauges` (one entry per fluid particle), with the neighbours' volumes
    /// from `volume`. L_i sums over fluid and wall neighbours.
    pub fn matrices<const D: usize, S: Shape>(
        &self,
        kernel: &Kernel<S>,
        pt: &Particles<D>,
        nb: &NeighbourList,
        volume: impl Fn(usize) -> f64 + Sync,
        inverses: &mut [SMatrix<f64, D, D>],
        gauges: &mut [f64],
    ) {
        let h = kernel.h();
        inverses
            .par_iter_mut()
            .zip(gauges)
            .enumerate()
            .for_each(|(i, (inv, gauge))| {
                let mut l = SMatrix::<f64, D, D>::zeros();
                let mut constant_gradient = Vector::<D>::zeros();
                for &j in nb.of(i) {
                    let j = j as usize;
                    let r_ij = pt.separation(i, j);
                    let grad = kernel.grad(&r_ij, r_ij.norm()) * volume(j);
                    l -= r_ij * grad.transpose();
                    constant_gradient += grad;
                }
                *inv = inverse(&l, self.floor);
                *gauge = h * (*inv * constant_gradient).norm();
            });
    }
}

/// L_i^-1 from the accumulated L_i (D = 1, 2 or 3, by the adjugate), or the identity where
/// |det L_i| is below `floor`.
pub fn inverse<const D: usize>(l: &SMatrix<f64, D, D>, floor: f64) -> SMatrix<f64, D, D> {
    let m = |r: usize, c: usize| l[(r, c)];
    // Cofactor C_rc of a 3x3 matrix, with indices taken cyclically.
    let cofactor = |r: usize, c: usize| {
        let (r1, r2, c1, c2) = ((r + 1) % 3, (r + 2) % 3, (c + 1) % 3, (c + 2) % 3);
        m(r1, c1) * m(r2, c2) - m(r1, c2) * m(r2, c1)
    };
    let det = match D {
        1 => m(0, 0),
        2 => m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0),
        _ => (0..3).map(|c| m(0, c) * cofactor(0, c)).sum(),
    };
    if det.is_nan() || det.abs() < floor {
        return SMatrix::identity();
    }
    SMatrix::from_fn(|r, c| match D {
        1 => 1.0 / det,
        2 => {
            let adj = [[m(1, 1), -m(0, 1)], [-m(1, 0), m(0, 0)]];
            adj[r][c] / det
        }
        _ => cofactor(c, r) / det,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Matrix3};

    #[test]
    fn the_surface_weight_ramps_from_the_bulk_to_the_surface() {
        assert_eq!(surface_weight(0.0), 0.0);
        assert!((surface_weight(0.5 * SURFACE_GAUGE) - 0.5).abs() < 1e-15);
        assert_eq!(surface_weight(SURFACE_GAUGE), 1.0);
        assert_eq!(surface_weight(0.3), 1.0);
    }

    #[test]
    fn the_diffusion_fades_where_the_momentum_ramp_ends() {
        assert_eq!(diffusion_share(0.0), 1.0);
        assert_eq!(diffusion_share(SURFACE_GAUGE), 1.0);
        assert!((diffusion_share(1.5 * SURFACE_GAUGE) - 0.5).abs() < 1e-15);
        assert_eq!(diffusion_share(2.0 * SURFACE_GAUGE), 0.0);
        assert_eq!(diffusion_share(0.3), 0.0);
    }

    #[test]
    fn inverse_inverts_2x2_and_3x3() {
        let a = Matrix2::new(0.8, 0.1, -0.05, 0.9);
        assert!((inverse(&a, 0.1) * a - Matrix2::identity()).norm() < 1e-14);
        let b = Matrix3::new(0.8, 0.1, 0.02, -0.05, 0.9, 0.1, 0.03, -0.2, 0.7);
        assert!((inverse(&b, 0.1) * b - Matrix3::identity()).norm() < 1e-14);
    }

    #[test]
    fn near_singular_matrix_falls_back_to_identity() {
        let a = Matrix2::new(0.01, 0.0, 0.0, 0.5);
        assert_eq!(inverse(&a, determinant_floor(1.0, 2)), Matrix2::identity());
    }

    #[test]
    fn the_floor_scales_with_the_kernel_so_a_scaled_kernel_is_still_corrected() {
        // The paper's constant scales W, hence L, by 0.27 at kappa = 4: det L = 0.074 in the
        // bulk of a 2D lattice, under the absolute 0.1 but well above the relative floor.
        let (c, scale) = (0.7836, 0.272);
        let l = Matrix2::identity() * (c * scale);
        let floor = determinant_floor(c * scale, 2);
        assert!((inverse(&l, floor) * l - Matrix2::identity()).norm() < 1e-14);
    }
}
