//! Measurements (METHOD.md section 7): point pressure probes, particle probes, the surge front,
//! the column height and the totals.

use crate::case::Quantity;
use crate::kernel::{Kernel, Shape};
use crate::neighbours::CellList;
use crate::particles::{Particles, Vector};
use rayon::prelude::*;

/// A probe with its place resolved for a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Resolved<const D: usize> {
    /// Shepard-interpolated fluid pressure at a point.
    Pressure(Vector<D>),
    /// A quantity of one fluid particle.
    Particle(usize, Quantity),
    /// Surge front.
    Front,
    /// Column height at the left wall.
    Height,
}

/// One row of measurements.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Simulated time [s].
    pub t: f64,
    /// One value per probe, in case order.
    pub values: Vec<f64>,
    /// Per probe: the point was dry (value reported as 0).
    pub dry: Vec<bool>,
    /// Total fluid mass [kg] (per metre of span in 2D).
    pub mass: f64,
    /// Fluid kinetic energy [J].
    pub kinetic_energy: f64,
    /// Fluid potential energy above the floor [J].
    pub potential_energy: f64,
}

/// Shepard pressure at `x`: p(x) = sum_f p_f W V_f / sum_f W V_f over fluid particles, or
/// `None` where the point is dry.
///
/// METHOD.md calls a point dry when sum_f W V_f < 0.5. A sensor on a wall face has half its
/// support inside the wall, a corner sensor three quarters, so the rule here compares the
/// fluid's share with the part of the support that the walls leave open: wet when
/// sum_f W V_f >= 0.5 (s0 - sum_w W V_w), s0 the kernel's full lattice sum. Away from walls,
/// with s0 = 1, that is METHOD.md's rule.
pub fn pressure_at<const D: usize, S: Shape>(
    x: &Vector<D>,
    pt: &Particles<D>,
    cells: &CellList<D>,
    kernel: &Kernel<S>,
    s0: f64,
) -> Option<f64> {
    let (mut fluid, mut weighted, mut wall) = (0.0, 0.0, 0.0);
    cells.for_each_near(x, kernel.radius(), &pt.pos, |j, _, r2| {
        let wv = kernel.w(r2.sqrt()) * pt.mass[j] / pt.rho[j];
        if j < pt.n_fluid {
            fluid += wv;
            weighted += wv * pt.p[j];
        } else {
            wall += wv;
        }
    });
    (fluid > 0.0 && fluid >= 0.5 * (s0 - wall)).then(|| weighted / fluid)
}

/// The largest x of fluid particles with at least 3 fluid neighbours within the support
/// (isolated splashes do not count).
pub fn front<const D: usize, S: Shape>(
    pt: &Particles<D>,
    cells: &CellList<D>,
    kernel: &Kernel<S>,
) -> f64 {
    (0..pt.n_fluid)
        .into_par_iter()
        .filter(|&i| {
            let mut count = 0;
            cells.for_each_near(&pt.pos[i], kernel.radius(), &pt.pos, |j, _, _| {
                if j < pt.n_fluid && j != i {
                    count += 1;
                }
            });
            count >= 3
        })
        .map(|i| pt.pos[i][0])
        .reduce(|| 0.0, f64::max)
}

/// The largest height of fluid particles within `dp` of the left wall face (x = 0).
pub fn height<const D: usize>(pt: &Particles<D>, dp: f64) -> f64 {
    pt.pos[..pt.n_fluid]
        .par_iter()
        .filter(|x| x[0] < dp)
        .map(|x| x[D - 1])
        .reduce(|| 0.0, f64::max)
}

/// The value of `quantity` carried by fluid particle `i`.
pub fn particle<const D: usize>(pt: &Particles<D>, i: usize, quantity: Quantity) -> f64 {
    match quantity {
        Quantity::Pressure => pt.p[i],
        Quantity::Density => pt.rho[i],
        Quantity::Speed => pt.vel[i].norm(),
    }
}

/// Total mass, kinetic and potential energy of the fluid, summed in index order (so the
/// result does not depend on the thread count).
pub fn totals<const D: usize>(pt: &Particles<D>, gravity: f64) -> (f64, f64, f64) {
    let nf = pt.n_fluid;
    let mut mass = 0.0;
    let mut kinetic = 0.0;
    let mut potential = 0.0;
    for i in 0..nf {
        let m = pt.mass[i];
        mass += m;
        kinetic += 0.5 * m * pt.vel[i].norm_squared();
        potential += m * gravity * pt.pos[i][D - 1];
    }
    (mass, kinetic, potential)
}
