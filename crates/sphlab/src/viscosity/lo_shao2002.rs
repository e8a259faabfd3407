//! Lo & Shao 2002 laminar viscosity (as in DualSPHysics), the nu laplacian(u) term:
//! a_i += sum_j m_j 4 nu' r_ij . grad_i W_ij / ((rho_i + rho_j)(r^2 + eta^2)) v_ij, with
//! nu' = nu / lambda. On the start lattice the sum is lambda nu laplacian(u) for a quadratic
//! field, whatever dp: lambda is the kernel's lattice sum
//! ([`crate::kernel::LatticeSums::laplacian`], 0.963 for Wendland C2 at h = 1.3 dp), over S0
//! with summation density (whose particle volumes are dp^d / S0). Dividing by it makes a
//! sheared lattice diffuse momentum at the fluid's nu (a Poiseuille flow would otherwise run
//! 1 / lambda too fast at every resolution).

use super::Pair;
use crate::particles::Vector;

/// The term at the fluid's kinematic viscosity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoShao2002 {
    /// nu / lambda.
    nu: f64,
}

impl LoShao2002 {
    /// With kinematic viscosity `nu` [m^2/s] and the lattice factor `laplacian` (lambda).
    pub fn new(nu: f64, laplacian: f64) -> Self {
        Self { nu: nu / laplacian }
    }

    /// The longest stable step of the explicit viscous term at smoothing length `h`,
    /// dt_nu = 0.125 h^2 / nu' (Morris, Fox & Zhu 1997, eq. 23); infinite for nu = 0.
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::{lattice_sums, Kernel, WendlandC2, ETA2_OVER_H2};

    /// On a square lattice at h = 1.3 dp the calibrated term gives the exact nu laplacian of
    /// v = (x^2 + y^2 / 2, x y): (3 nu, 0); uncalibrated it falls short by lambda.
    #[test]
    fn the_calibrated_term_is_exact_for_a_quadratic_field_on_the_lattice() {
        let (dp, rho, nu) = (0.01, 1000.0, 1e-6);
        let h = 1.3 * dp;
        let kernel = Kernel::new(WendlandC2::for_dim(2), h, 2);
        let lambda = lattice_sums(&Kernel::new(WendlandC2::for_dim(2), 1.3, 2), 2).laplacian;
        assert!((lambda - 0.96268).abs() < 1e-5, "lambda = {lambda}");
        let field = |x: &Vector<2>| Vector::<2>::new(x[0] * x[0] + 0.5 * x[1] * x[1], x[0] * x[1]);
        let acceleration = |term: &LoShao2002| {
            let mut a = Vector::<2>::zeros();
            for i in -4i32..=4 {
                for j in -4i32..=4 {
                    let x_j = Vector::<2>::new(i as f64 * dp, j as f64 * dp);
                    let r = x_j.norm();
                    if r == 0.0 || r > kernel.radius() {
                        continue;
                    }
                    let r_ij = -x_j;
                    a += term.acceleration(&Pair {
                        r_ij,
                        r2: r * r,
                        eta2: ETA2_OVER_H2 * h * h,
                        v_ij: field(&Vector::zeros()) - field(&x_j),
                        rho_i: rho,
                        rho_j: rho,
                        mass_j: rho * dp * dp,
                        grad: kernel.grad(&r_ij, r),
                    });
                }
            }
            a
        };
        let exact = Vector::<2>::new(3.0 * nu, 0.0);
        let calibrated = acceleration(&LoShao2002::new(nu, lambda));
        assert!((calibrated - exact).norm() < 1e-12 * nu, "{calibrated:?}");
        let plain = acceleration(&LoShao2002::new(nu, 1.0));
        assert!((plain[0] / exact[0] - lambda).abs() < 1e-12, "{plain:?}");
    }
}
