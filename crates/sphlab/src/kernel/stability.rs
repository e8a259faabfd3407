//! Linear stability of the square (cubic) start lattice under pressure (Swegle et al. 1995,
//! Morris 1996, Dehnen & Aly 2012 section 4): why a still tank at h = 1.3 dp does not stay
//! still with the Wendland, cubic or rational kernels, and does with the quintic spline.
//!
//! Linearise the symmetric pressure force of docs/method.md section 2,
//! a_i = -sum_j m (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij, about the lattice at a uniform
//! pressure p, for a displacement wave u_j = eps exp(i k . x_j). Two terms appear:
//! - the density change, sum_j m grad W_ij . (u_i - u_j), which pushes back along
//!   g(k) = sum_j grad W(x_j) sin(k . x_j) only, with the stiffness of sound;
//! - the pressure already there acting on the moved pairs:
//!   d^2 eps / dt^2 = -(2 p / rho) M(k) eps / h^2,
//!   M(k) = h^2 sum_j (1 - cos k . x_j) H(x_j) V_j, H the Hessian of W.
//!
//! Across g(k), and in every direction where g vanishes (the zone boundary, where alternate
//! rows slide past each other), sound does not help and M alone decides. The integral of a
//! Hessian is zero, so the stiffness across g is a pure discretisation effect; where the least
//! eigenvalue lambda of M across g is negative the lattice is unstable and the wave grows as
//! exp(sigma t), sigma = sqrt(2 p |lambda| / rho) / h. Kernel gradient correction divides the
//! force by the lattice sum c (L = c I on the lattice) and sigma by sqrt(c): it does not
//! stabilise.

use super::{Kernel, Shape};
use nalgebra::{DMatrix, SMatrix, SVector};
use std::f64::consts::PI;

/// Zone samples per axis over [0, pi] (the zone boundary included).
const SAMPLES: usize = 32;

/// Below this |lambda| (in units of h^-2 dp^0) the lattice counts as marginal, not unstable:
/// the sums' own rounding and the continuum limit (lambda -> 0 as k -> 0).
const MARGIN: f64 = 1e-4;

/// The least stiffness of the square (cubic) lattice against a shear wave, and where it is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LatticeStability {
    /// lambda: the least eigenvalue of M(k) across g(k), over the Brillouin zone,
    /// dimensionless (lattice of spacing dp = 1, lengths in h).
    pub lambda: f64,
    /// The wave vector k dp / pi where lambda is reached (unused axes 0).
    pub wave: [f64; 3],
}

impl LatticeStability {
    /// No shear wave grows (lambda within [`MARGIN`] of zero or above).
    pub fn is_stable(&self) -> bool {
        self.lambda > -MARGIN
    }

    /// sigma = sqrt(2 p |lambda| / (rho c)) / h [1/s], the growth rate of the most unstable
    /// wave in water of pressure `p` and density `rho` at smoothing length `h`, with `c` the
    /// lattice gradient sum when the gradient is corrected (1 without); `None` when stable,
    /// or when nothing presses on the lattice (p <= 0, as in a channel without gravity).
    pub fn growth_rate(&self, p: f64, rho: f64, h: f64, c: f64) -> Option<f64> {
        (!self.is_stable() && p > 0.0).then(|| (2.0 * p * self.lambda.abs() / (rho * c)).sqrt() / h)
    }
}

/// A neighbour of the lattice origin: its offset, grad W there and the Hessian of W.
struct Site<const D: usize> {
    x: SVector<f64, D>,
    grad: SVector<f64, D>,
    hessian: SMatrix<f64, D, D>,
}

/// The stability of the square (cubic) lattice of `dim` dimensions for `kernel`, built with
/// h = h/dp (so dp = 1), scanning the irreducible wedge pi >= k_1 >= ... >= k_d >= 0.
pub fn lattice_stability<S: Shape>(kernel: &Kernel<S>, dim: usize) -> LatticeStability {
    match dim {
        1 => stability_in::<1, S>(kernel),
        2 => stability_in::<2, S>(kernel),
        _ => stability_in::<3, S>(kernel),
    }
}

fn stability_in<const D: usize, S: Shape>(kernel: &Kernel<S>) -> LatticeStability {
    let sites = sites::<D, S>(kernel);
    // |g| below 1e-9 of the sum of |grad W| counts as zero: g has no direction there.
    let g_floor = 1e-9 * sites.iter().map(|s| s.grad.norm()).sum::<f64>();
    let h2 = kernel.h() * kernel.h();
    let mut least = LatticeStability {
        lambda: f64::INFINITY,
        wave: [0.0; 3],
    };
    let mut index = [0usize; D];
    while next_in_wedge(&mut index) {
        let k = SVector::<f64, D>::from_fn(|a, _| PI * index[a] as f64 / SAMPLES as f64);
        let lambda = h2 * least_shear_stiffness(&sites, &k, g_floor);
        if lambda < least.lambda {
            let mut wave = [0.0; 3];
            for (w, &i) in wave.iter_mut().zip(&index) {
                *w = i as f64 / SAMPLES as f64;
            }
            least = LatticeStability { lambda, wave };
        }
    }
    least
}

/// Advances `index` through SAMPLES >= i_1 >= i_2 >= ... >= 0 (from all zeros, which it
/// skips); false after the last.
fn next_in_wedge(index: &mut [usize]) -> bool {
    for axis in (0..index.len()).rev() {
        let cap = if axis == 0 { SAMPLES } else { index[axis - 1] };
        if index[axis] < cap {
            index[axis] += 1;
            for later in &mut index[axis + 1..] {
                *later = 0;
            }
            return true;
        }
    }
    false
}

/// Every lattice point within the support but the origin, with grad W and its Hessian
/// ([`Kernel::hessian`], from the gradient the solver sums).
fn sites<const D: usize, S: Shape>(kernel: &Kernel<S>) -> Vec<Site<D>> {
    let reach = kernel.radius().ceil() as i64;
    let span = 2 * reach + 1;
    let count = span.pow(D as u32);
    (0..count)
        .filter_map(|n| {
            let x =
                SVector::<f64, D>::from_fn(|a, _| ((n / span.pow(a as u32)) % span - reach) as f64);
            let r = x.norm();
            (r > 0.0 && r <= kernel.radius()).then(|| Site {
                x,
                grad: kernel.grad(&x, r),
                hessian: kernel.hessian(&x),
            })
        })
        .collect()
}

/// The least eigenvalue of M(k) / h^2 across g(k) (all directions where |g| <= `g_floor`);
/// infinite where there is no direction across (1D, away from the zone boundary).
fn least_shear_stiffness<const D: usize>(
    sites: &[Site<D>],
    k: &SVector<f64, D>,
    g_floor: f64,
) -> f64 {
    let mut m = SMatrix::<f64, D, D>::zeros();
    let mut g = SVector::<f64, D>::zeros();
    for site in sites {
        let phase = k.dot(&site.x);
        m += site.hessian * (1.0 - phase.cos());
        g += site.grad * phase.sin();
    }
    let along = (g.norm() > g_floor).then(|| g.normalize());
    let mut across: Vec<SVector<f64, D>> = Vec::new();
    for axis in 0..D {
        let mut v = SVector::<f64, D>::from_fn(|a, _| f64::from(u8::from(a == axis)));
        for u in along.iter().chain(&across) {
            v -= u * u.dot(&v);
        }
        if v.norm() > 1e-6 {
            across.push(v.normalize());
        }
    }
    if across.is_empty() {
        return f64::INFINITY;
    }
    let basis = DMatrix::from_fn(D, across.len(), |row, col| across[col][row]);
    let m = DMatrix::from_column_slice(D, D, m.as_slice());
    (basis.transpose() * m * &basis)
        .symmetric_eigenvalues()
        .min()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::{
        CubicSpline, Normalisation, Normalised, QuinticSpline, Rational, WendlandC2, WendlandC4,
    };

    /// At k = (pi, 0) the sine sum g vanishes, so the least stiffness is the smaller diagonal
    /// entry of h^2 sum_j (1 - cos pi x_j) H(x_j), H = alpha / h^2 [f'' n n + f'/R (I - n n)],
    /// here with Wendland C2's f'' = (1 - R/2)^2 (10 R - 5) written out, not differenced.
    #[test]
    fn wendland_c2_at_the_zone_boundary_is_its_hessian_sum() {
        let h = 1.3;
        let kernel = WendlandC2::for_dim(2).kernel(h, 2);
        let (mut m_xx, mut m_yy) = (0.0, 0.0);
        for i in -3i32..=3 {
            for j in -3i32..=3 {
                let (x, y) = (f64::from(i), f64::from(j));
                let r = x.hypot(y);
                let big_r = r / h;
                if r == 0.0 || big_r > 2.0 {
                    continue;
                }
                let s = 1.0 - 0.5 * big_r;
                let f2 = s * s * (10.0 * big_r - 5.0);
                let f1_over_r = -5.0 * s.powi(3);
                let a = kernel.alpha() / (h * h);
                let weight = 1.0 - (std::f64::consts::PI * x).cos();
                let (nx, ny) = (x / r, y / r);
                m_xx += weight * a * (f2 * nx * nx + f1_over_r * (1.0 - nx * nx));
                m_yy += weight * a * (f2 * ny * ny + f1_over_r * (1.0 - ny * ny));
            }
        }
        let expected = h * h * m_xx.min(m_yy);
        let got = lattice_stability(&kernel, 2);
        assert!(
            (got.lambda - expected).abs() < 1e-8,
            "{got:?} against {expected}"
        );
        assert!((got.lambda + 0.052_490_6).abs() < 1e-6, "{got:?}");
        assert_eq!(got.wave, [1.0, 0.0, 0.0]);
        // sigma = sqrt(2 p |lambda| / rho) / h at the floor of the coarse still tank.
        let sigma = got.growth_rate(4804.7, 1000.0, 0.026, 1.0).unwrap();
        assert!((sigma - 27.316).abs() < 1e-3, "{sigma}");
        let corrected = got.growth_rate(4804.7, 1000.0, 0.026, 0.9739).unwrap();
        assert!((corrected / sigma - 0.9739f64.powf(-0.5)).abs() < 1e-12);
        // Unpressed water (a channel without gravity) sets no wave growing.
        assert_eq!(got.growth_rate(0.0, 1000.0, 0.026, 1.0), None);
    }

    /// The verdicts the still tanks bear out (tests/still_tank.rs): at h = 1.3 dp only the
    /// quintic spline (support 3.9 dp) holds the square lattice; Wendland C2 holds it at 2 dp.
    #[test]
    fn the_square_lattice_holds_for_the_quintic_spline_and_wide_wendland_only() {
        let stable = |s: LatticeStability| s.is_stable();
        assert!(stable(lattice_stability(&QuinticSpline.kernel(1.3, 2), 2)));
        assert!(stable(lattice_stability(
            &WendlandC2::for_dim(2).kernel(2.0, 2),
            2
        )));
        assert!(!stable(lattice_stability(
            &WendlandC2::for_dim(2).kernel(1.3, 2),
            2
        )));
        assert!(!stable(lattice_stability(
            &WendlandC4::for_dim(2).kernel(1.3, 2),
            2
        )));
        assert!(!stable(lattice_stability(&CubicSpline.kernel(1.3, 2), 2)));
        for kappa in [1.0, 4.0, 6.0, 10.0] {
            let k = Rational::new(kappa, Normalisation::Exact).kernel(1.3, 2);
            let s = lattice_stability(&k, 2);
            assert!(s.lambda < -0.25, "kappa {kappa}: {s:?}");
        }
        // The 3D lattice fails the same way: its planes hold the 2D lattice's wave.
        assert!(!stable(lattice_stability(
            &WendlandC2::for_dim(3).kernel(1.3, 3),
            3
        )));
        assert!(stable(lattice_stability(&QuinticSpline.kernel(1.3, 3), 3)));
    }
}
