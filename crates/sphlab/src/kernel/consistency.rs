//! Discrete consistency of a kernel on a regular lattice (docs/method.md section 1, lattice
//! sums): why the rational kernel's hydrostatic pressure depends on kappa.

use super::{Kernel, Shape, ETA2_OVER_H2};

/// Sums over the neighbours j of an interior particle i of a square (cubic) lattice of spacing
/// dp = 1 with volumes V_j = 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LatticeSums {
    /// S0 = sum_j W_ij V_j, self included: 1 for a kernel that interpolates a constant exactly.
    pub s0: f64,
    /// c = -sum_j V_j x_ij^2 W'(r) / r: 1 for a gradient that is exact for linear fields. The
    /// symmetric pressure gradient then balances gravity at p = rho g h / c.
    pub c: f64,
    /// lambda = -sum_j V_j x_ij^2 W'(r) r / (r^2 + eta^2), eta^2 = 0.01 h^2: the laminar
    /// term's Laplacian of a quadratic field over the exact one (Lo & Shao 2002,
    /// [`crate::viscosity::LoShao2002`]); c with the eta^2 regularisation.
    pub laplacian: f64,
}

/// The lattice sums of `kernel` (built with h = h/dp, since dp = 1) in `dim` dimensions.
pub fn lattice_sums<S: Shape>(kernel: &Kernel<S>, dim: usize) -> LatticeSums {
    let reach = kernel.radius().ceil() as i64;
    let span = 2 * reach + 1;
    let count = span.pow(u32::try_from(dim).expect("dimension is 1, 2 or 3"));
    let eta2 = ETA2_OVER_H2 * kernel.h() * kernel.h();
    let mut s0 = 0.0;
    let mut c = 0.0;
    let mut laplacian = 0.0;
    for index in 0..count {
        let mut rest = index;
        let mut r2 = 0.0;
        let mut x = 0.0;
        for axis in 0..dim {
            let offset = (rest % span - reach) as f64;
            rest /= span;
            if axis == 0 {
                x = offset;
            }
            r2 += offset * offset;
        }
        let r = r2.sqrt();
        s0 += kernel.w(r);
        if r > 0.0 {
            c -= x * x * kernel.dw_dr(r) / r;
            laplacian -= x * x * kernel.dw_dr(r) * r / (r2 + eta2);
        }
    }
    LatticeSums { s0, c, laplacian }
}
