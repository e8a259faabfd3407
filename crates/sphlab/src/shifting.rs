//! Particle shifting (`physics.shifting`): after each step every fluid particle moves a little
//! from where particles crowd towards where they are sparse, which keeps the particle
//! distribution regular where the flow stretches it (behind a front, in a jet) without adding
//! dissipation to the momentum equation. Mass and momentum are unchanged; the particle carries
//! its velocity and density to the shifted position.

use crate::kernel::{Kernel, Shape};
use crate::neighbours::NeighbourList;
use crate::particles::{Particles, Vector};
use nalgebra::SMatrix;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// The shifting a case names (`physics.shifting`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ShiftingName {
    /// None: particles move with the flow.
    #[default]
    None,
    /// The delta-plus SPH shifting of Sun et al. 2017 ([`Sun2017`]).
    Sun2017,
}

impl ShiftingName {
    /// The shifting of a run with `kernel` at spacing `dp`, Courant number `cfl` and lattice
    /// sum `lattice_c`, if any.
    pub fn shifting<S: Shape>(
        self,
        kernel: &Kernel<S>,
        dp: f64,
        cfl: f64,
        lattice_c: f64,
    ) -> Option<Sun2017> {
        match self {
            Self::None => None,
            Self::Sun2017 => Some(Sun2017::new(kernel, dp, cfl, lattice_c)),
        }
    }
}

/// The particle shifting technique of the delta-plus SPH scheme (Sun, Colagrossi, Marrone &
/// Zhang 2017, "The delta-plus-SPH model: simple procedures for a further improvement of the
/// SPH scheme", CMAME 315, section 3):
///
/// dr_i = -CFL Ma (2h)^2 sum_j [1 + R (W_ij / W(dp))^n] grad_i W_ij V_j,  R = 0.2, n = 4,
///
/// Ma = U / c0 with U the fastest fluid particle. The R term is the anti-clustering part: it
/// grows as a pair closes in below dp. A free surface truncates the support, and shifting
/// along its normal would spread the surface out, so particles are told apart by
/// lambda_i / c, the smallest eigenvalue of L_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij over
/// its value c on the still lattice (1 in a full support): above 0.75 the full shift; from
/// 0.4 to 0.75, at the surface, only the part tangent to it, n_i along sum_j V_j grad_i W_ij
/// (towards where the support is full); below 0.4, a splash, none. Wall particles count in the
/// sums, so a full support against a wall is not a surface and nothing is shifted into it.
///
/// Sun et al. set R and n for the Wendland C2 kernel, whose W(r) / W(dp) stays below 2.5; a
/// more peaked kernel makes the R term explode for a close pair (the rational kernel at
/// kappa = 10 has W(0.3 dp) / W(dp) of about 8, a factor 1 + 0.2 8^4 = 800, and shot a
/// particle of the coarse Lobovsky case through the floor). sphlab therefore bounds the shift
/// to [`Sun2017::MAX_SHIFT`] dp a step, about three times the shift of a Wendland C2 lattice
/// site displaced by 0.1 dp at Ma = 0.2 (0.036 dp).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sun2017 {
    /// CFL (2h)^2 [m^2].
    scale: f64,
    /// The largest shift of a step [m].
    max_shift: f64,
    /// W(dp).
    w_dp: f64,
    /// The still lattice's lambda, the lattice sum c.
    lattice_c: f64,
}

impl Sun2017 {
    /// R of the anti-clustering term.
    pub const R: f64 = 0.2;
    /// Its exponent n.
    pub const N: i32 = 4;
    /// lambda / c below which a particle is a splash and is not shifted.
    pub const SPLASH: f64 = 0.4;
    /// lambda / c up to which a particle is at the free surface and is shifted along it.
    pub const SURFACE: f64 = 0.75;
    /// The largest shift of a step, in dp.
    pub const MAX_SHIFT: f64 = 0.1;

    /// The shifting of a run with `kernel` at spacing `dp`, Courant number `cfl` and lattice
    /// sum `lattice_c`.
    pub fn new<S: Shape>(kernel: &Kernel<S>, dp: f64, cfl: f64, lattice_c: f64) -> Self {
        Self {
            scale: cfl * (2.0 * kernel.h()).powi(2),
            max_shift: Self::MAX_SHIFT * dp,
            w_dp: kernel.w(dp),
            lattice_c,
        }
    }

    /// dr_i at Mach number `mach` from the neighbours' (r_ij = x_i - x_j, V_j).
    pub fn shift<const D: usize, S: Shape>(
        &self,
        kernel: &Kernel<S>,
        mach: f64,
        neighbours: impl IntoIterator<Item = (Vector<D>, f64)>,
    ) -> Vector<D> {
        let mut push = Vector::<D>::zeros();
        let mut towards_full = Vector::<D>::zeros();
        let mut l = SMatrix::<f64, D, D>::zeros();
        for (r_ij, volume) in neighbours {
            let r = r_ij.norm();
            if r == 0.0 || r > kernel.radius() {
                continue;
            }
            let grad = kernel.grad(&r_ij, r) * volume;
            let crowding = kernel.w(r) / self.w_dp;
            push += grad * (1.0 + Self::R * crowding.powi(Self::N));
            towards_full += grad;
            l -= r_ij * grad.transpose();
        }
        let lambda = smallest_eigenvalue(&l) / self.lattice_c;
        let dr = push * (-self.scale * mach);
        let dr = dr * (self.max_shift / dr.norm()).min(1.0);
        if lambda < Self::SPLASH {
            Vector::zeros()
        } else if lambda <= Self::SURFACE {
            match towards_full.try_normalize(0.0) {
                Some(n) => dr - n * n.dot(&dr),
                None => dr,
            }
        } else {
            dr
        }
    }

    /// Moves every fluid particle of `pt` by its dr at Mach number `mach`, with the
    /// neighbours of `nb` and the volumes `volume(j)`; `shifts` is the work space.
    pub fn apply<const D: usize, S: Shape>(
        &self,
        kernel: &Kernel<S>,
        mach: f64,
        pt: &mut Particles<D>,
        nb: &NeighbourList,
        volume: impl Fn(usize) -> f64 + Sync,
        shifts: &mut Vec<Vector<D>>,
    ) {
        let nf = pt.n_fluid;
        let at = &*pt;
        shifts.resize(nf, Vector::zeros());
        shifts.par_iter_mut().enumerate().for_each(|(i, out)| {
            let around = nb.of(i).iter().map(|&j| {
                let j = j as usize;
                (at.separation(i, j), volume(j))
            });
            *out = self.shift(kernel, mach, around);
        });
        pt.pos[..nf]
            .par_iter_mut()
            .zip(shifts.par_iter())
            .for_each(|(x, dr)| *x += dr);
    }
}

/// The smallest eigenvalue of the symmetric part of `m`, by nalgebra's symmetric eigensolver
/// on the 2x2 or 3x3 matrix (its const-generic D cannot name them directly).
fn smallest_eigenvalue<const D: usize>(m: &SMatrix<f64, D, D>) -> f64 {
    let symmetric = (m + m.transpose()) * 0.5;
    match D {
        2 => symmetric
            .fixed_view::<2, 2>(0, 0)
            .into_owned()
            .symmetric_eigenvalues()
            .min(),
        3 => symmetric
            .fixed_view::<3, 3>(0, 0)
            .into_owned()
            .symmetric_eigenvalues()
            .min(),
        _ => unreachable!("sphlab runs in 2D and 3D"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::kernel::{lattice_sums, Normalised, WendlandC2};

    /// Of the symmetric part, in 2D and 3D: [[2, 0.7], [0.7, 0.5]] has 1.25 - sqrt(0.5625 +
    /// 0.49); a diagonal matrix its smallest entry; an antisymmetric part does not count.
    #[test]
    fn the_smallest_eigenvalue_is_that_of_the_symmetric_part() {
        let m2 = nalgebra::Matrix2::new(2.0, 0.9, 0.5, 0.5);
        let exact = 1.25 - (0.5625f64 + 0.49).sqrt();
        assert!((smallest_eigenvalue(&m2) - exact).abs() < 1e-12);
        let m3 = nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::new(1.9, 0.6, 1.1));
        assert!((smallest_eigenvalue(&m3) - 0.6).abs() < 1e-12);
    }

    type V = Vector<2>;

    /// Wendland C2 at h = 1.3 dp, dp = 1.
    fn kernel() -> Kernel<WendlandC2> {
        WendlandC2::for_dim(2).kernel(1.3, 2)
    }

    fn shifting() -> Sun2017 {
        let k = kernel();
        Sun2017::new(&k, 1.0, 0.2, lattice_sums(&k, 2).c)
    }

    /// The unit square lattice around a particle at `at`, rows up to `top` (inclusive) above
    /// the lattice site at the origin, each node of volume 1; the origin itself is left out.
    fn lattice(at: Vector<2>, top: i32) -> Vec<(Vector<2>, f64)> {
        let mut out = Vec::new();
        for i in -5..=5 {
            for j in -5..=top {
                if (i, j) != (0, 0) {
                    out.push((at - V::new(f64::from(i), f64::from(j)), 1.0));
                }
            }
        }
        out
    }

    /// sum_j V_j grad_i W_ij of `neighbours`.
    fn concentration_gradient(
        k: &Kernel<WendlandC2>,
        neighbours: &[(Vector<2>, f64)],
    ) -> Vector<2> {
        neighbours
            .iter()
            .map(|(r, v)| k.grad(r, r.norm()) * *v)
            .sum()
    }

    /// Inside the lattice: no shift at a lattice site; displaced from it, the particle is
    /// pushed back, at the rate the formula gives: without the R term the push is
    /// -CFL Ma (2h)^2 times the gradient of the concentration C(x) = sum_j V_j W(|x - x_j|),
    /// checked by central differences, and the R term, which weighs the closest neighbours
    /// most, adds to it.
    #[test]
    fn a_displaced_particle_is_pushed_back_down_the_concentration_gradient() {
        let (k, s) = (kernel(), shifting());
        let mach = 0.1;
        let still = s.shift(&k, mach, lattice(V::zeros(), 5));
        assert!(still.norm() < 1e-15, "{still}");
        let at = V::new(0.12, -0.05);
        let dr = s.shift(&k, mach, lattice(at, 5));
        assert!(dr.dot(&at) < 0.0, "{dr} from {at}");
        let concentration =
            |x: Vector<2>| -> f64 { lattice(x, 5).iter().map(|(r, v)| v * k.w(r.norm())).sum() };
        let e = 1e-6;
        let fd = |d: Vector<2>| (concentration(at + d * e) - concentration(at - d * e)) / (2.0 * e);
        let grad_c = V::new(fd(V::x()), fd(V::y()));
        let scale = 0.2 * (2.0f64 * 1.3).powi(2) * mach;
        assert!((s.scale * mach - scale).abs() < 1e-15);
        let without_r = concentration_gradient(&k, &lattice(at, 5)) * -scale;
        assert!(
            (without_r + grad_c * scale).norm() < 1e-6 * without_r.norm(),
            "{without_r} against {}",
            -grad_c * scale
        );
        assert!(
            dr.dot(&without_r) > without_r.norm_squared(),
            "{dr} vs {without_r}"
        );
    }

    /// The anti-clustering factor 1 + R (W / W(dp))^n of a pair: 1.2 at dp, more closer in,
    /// less further out.
    #[test]
    fn the_anti_clustering_term_is_r_at_dp_and_grows_closer() {
        let (k, s) = (kernel(), shifting());
        let factor = |r: f64| {
            // At a low Mach number, where the bound does not act.
            let lone = s.shift(&k, 1e-3, lattice(V::zeros(), 5));
            let with_pair = s.shift(
                &k,
                1e-3,
                lattice(V::zeros(), 5)
                    .into_iter()
                    .chain([(V::new(r, 0.0), 1.0)]),
            );
            let plain = k.grad(&V::new(r, 0.0), r) * (-s.scale * 1e-3);
            (with_pair - lone).x / plain.x
        };
        assert!((factor(1.0) - 1.2).abs() < 1e-12, "{}", factor(1.0));
        assert!(factor(0.8) > 1.2 && factor(1.2) < 1.2);
        let r = 0.7;
        let expected = 1.0 + 0.2 * (k.w(r) / k.w(1.0)).powi(4);
        assert!((factor(r) - expected).abs() < 1e-12);
    }

    /// The bound of a step's shift: about three times what a Wendland C2 lattice site
    /// displaced by 0.1 dp gets at Ma = 0.2, and what holds a close pair of the rational kernel
    /// at kappa = 10, whose W(0.3 dp) / W(dp) is about 8.
    #[test]
    fn the_bound_is_far_above_a_regular_shift_and_holds_a_peaked_kernels_close_pair() {
        use crate::kernel::{Normalisation, Rational};
        let (k, s) = (kernel(), shifting());
        let regular = s.shift(&k, 0.2, lattice(V::new(0.1, 0.0), 5)).norm();
        assert!(
            regular > 0.02 && regular < 0.5 * Sun2017::MAX_SHIFT,
            "{regular} dp"
        );
        let peaked = Rational::new(10.0, Normalisation::Exact).kernel(1.3, 2);
        let ratio = peaked.w(0.3) / peaked.w(1.0);
        assert!((ratio / 8.0 - 1.0).abs() < 0.1, "{ratio}");
        let sr = Sun2017::new(&peaked, 1.0, 0.2, lattice_sums(&peaked, 2).c);
        let close = lattice(V::zeros(), 5)
            .into_iter()
            .chain([(V::new(0.3, 0.0), 1.0)]);
        let dr = sr.shift(&peaked, 0.2, close);
        assert!((dr.norm() - Sun2017::MAX_SHIFT).abs() < 1e-12, "{dr}");
        assert!(dr.x > 0.0, "away from the close neighbour: {dr}");
    }

    /// On the top row of the lattice (lambda / c about 0.6) a particle displaced sideways and
    /// up is shifted along the surface only, perpendicular to sum_j V_j grad_i W_ij; a lone
    /// particle is not shifted; in the bulk the same displacement is undone in both directions.
    #[test]
    fn the_surface_is_shifted_along_itself_and_splashes_not_at_all() {
        let (k, s) = (kernel(), shifting());
        let at = V::new(0.15, 0.05);
        let top = lattice(at, 0);
        let surface = s.shift(&k, 0.1, top.clone());
        let n = concentration_gradient(&k, &top).normalize();
        assert!(surface.norm() > 1e-4, "{surface}");
        assert!(
            surface.dot(&n).abs() < 1e-12 * surface.norm(),
            "{surface} along {n}"
        );
        let lone = s.shift(&k, 0.1, vec![(V::new(0.9, 0.0), 1.0)]);
        assert_eq!(lone, V::zeros());
        let bulk = s.shift(&k, 0.1, lattice(at, 5));
        assert!(bulk.x < 0.0 && bulk.y < 0.0, "{bulk}");
    }
}
