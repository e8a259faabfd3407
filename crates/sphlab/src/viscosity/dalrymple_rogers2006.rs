//! Dalrymple & Rogers 2006 sub-particle-scale (SPS) turbulence, as DualSPHysics has it: an
//! eddy viscosity nu_t = (C_s dp)^2 |S| from the strain rate S = (grad v + grad v^T) / 2,
//! |S| = sqrt(2 S:S), and the SPS stress per unit mass
//! T = tau / rho = 2 nu_t (S - tr(S) / D I) - (2/3) C_I dp^2 |S|^2 I
//! (the last term Yoshizawa's sub-particle kinetic energy), C_s = 0.12, C_I = 0.0066. The
//! momentum sum gains a_i += sum_j m_j (T_i / rho_i + T_j / rho_j) grad_i W_ij, which is
//! sum_j m_j (tau_i / rho_i^2 + tau_j / rho_j^2) grad_i W_ij; wall particles carry no SPS stress.
//! The velocity gradient is the SPH one, grad v_i = sum_j V_j (v_j - v_i) (x) grad_i W_ij,
//! over fluid and wall neighbours (walls with their no-slip velocity).

use nalgebra::SMatrix;

/// Smagorinsky constant C_s.
pub const SMAGORINSKY: f64 = 0.12;
/// Blin et al.'s isotropic constant C_I.
pub const ISOTROPIC: f64 = 0.0066;

/// The model at a run's particle spacing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DalrympleRogers2006 {
    /// (C_s dp)^2.
    cs_dp2: f64,
    /// (2/3) C_I dp^2.
    ci_dp2: f64,
}

impl DalrympleRogers2006 {
    /// With the filter width dp [m], the particle spacing.
    pub fn new(dp: f64) -> Self {
        Self {
            cs_dp2: (SMAGORINSKY * dp).powi(2),
            ci_dp2: 2.0 / 3.0 * ISOTROPIC * dp * dp,
        }
    }

    /// The eddy viscosity nu_t = (C_s dp)^2 |S| of a velocity gradient
    /// `grad_v` (grad_v[(a, b)] = d v_a / d x_b).
    pub fn eddy_viscosity<const D: usize>(&self, grad_v: &SMatrix<f64, D, D>) -> f64 {
        self.cs_dp2 * strain_rate(grad_v).1
    }

    /// The SPS stress per unit mass T = tau / rho of a velocity gradient.
    pub fn stress<const D: usize>(&self, grad_v: &SMatrix<f64, D, D>) -> SMatrix<f64, D, D> {
        let (s, norm) = strain_rate(grad_v);
        let nu_t = self.cs_dp2 * norm;
        let trace = s.trace() / D as f64;
        let deviator = s - SMatrix::identity() * trace;
        deviator * (2.0 * nu_t) - SMatrix::identity() * (self.ci_dp2 * norm * norm)
    }
}

/// S = (grad v + grad v^T) / 2 and |S| = sqrt(2 S:S).
fn strain_rate<const D: usize>(grad_v: &SMatrix<f64, D, D>) -> (SMatrix<f64, D, D>, f64) {
    let s = (grad_v + grad_v.transpose()) * 0.5;
    let norm = (2.0 * s.component_mul(&s).sum()).sqrt();
    (s, norm)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix2;

    #[test]
    fn simple_shear_has_the_smagorinsky_viscosity_and_yoshizawa_pressure() {
        // u = (gamma y, 0): S has gamma / 2 off the diagonal, |S| = gamma.
        let (gamma, dp) = (3.0, 0.01);
        let grad_v = Matrix2::new(0.0, gamma, 0.0, 0.0);
        let sps = DalrympleRogers2006::new(dp);
        let nu_t = (0.12 * dp).powi(2) * gamma;
        assert!((sps.eddy_viscosity(&grad_v) - nu_t).abs() < 1e-18);
        let t = sps.stress(&grad_v);
        // Off the diagonal 2 nu_t S_xy = nu_t gamma; on it -(2/3) 0.0066 dp^2 gamma^2.
        assert!((t[(0, 1)] - nu_t * gamma).abs() < 1e-15);
        assert!((t[(1, 0)] - nu_t * gamma).abs() < 1e-15);
        let k = 2.0 / 3.0 * 0.0066 * dp * dp * gamma * gamma;
        assert!((t[(0, 0)] + k).abs() < 1e-15 && (t[(1, 1)] + k).abs() < 1e-15);
    }

    #[test]
    fn a_rigid_rotation_has_no_stress_and_compression_only_its_deviator() {
        let sps = DalrympleRogers2006::new(0.02);
        let rotation = Matrix2::new(0.0, -2.0, 2.0, 0.0);
        assert_eq!(sps.stress(&rotation), Matrix2::zeros());
        // Uniform compression: S = -I, |S| = 2; the deviator vanishes, only the isotropic part is
        // left.
        let t = sps.stress(&Matrix2::new(-1.0, 0.0, 0.0, -1.0));
        let k = 2.0 / 3.0 * 0.0066 * 0.02f64.powi(2) * 4.0;
        assert!((t - Matrix2::identity() * -k).norm() < 1e-18);
    }
}
