//! One evaluation of the WCSPH right-hand side (docs/method.md sections 2 and 3), composed of
//! the physics modules: the wall model sets the walls' values, summation density and the
//! gradient correction their per-particle fields, then per fluid particle one loop over its
//! neighbours sums the continuity term, the density diffusion, the pressure gradient and the
//! viscous terms. The kernel is a type parameter, so the loop is monomorphised; the models
//! are plain values whose per-pair terms inline into it.

use crate::correction::bonet_lok1999::{self, Correction};
use crate::density::{self, summation, DensityModel, DiffusionTerm, Side};
use crate::eos::Eos;
use crate::kernel::{Kernel, Shape};
use crate::neighbours::NeighbourList;
use crate::particles::{Leaving, Particles, Vector};
use crate::scheme::{FluidPair, PairState, Scheme};
use crate::viscosity::{self, Viscosity};
use crate::wall::{self, Walls};
use nalgebra::SMatrix;
use rayon::prelude::*;

/// The physical model of a run, fixed at its start.
#[derive(Clone, Debug)]
pub struct Model<const D: usize, S: Shape> {
    /// The kernel at the run's h.
    pub kernel: Kernel<S>,
    /// Equation of state.
    pub eos: Eos,
    /// Gravity vector, along -y (2D) or -z (3D).
    pub gravity: Vector<D>,
    /// The acceleration from outside on every fluid particle: gravity and the body force.
    pub external: Vector<D>,
    /// The gravity that still water under this model's pressure gradient balances: g / c
    /// without gradient correction (c the lattice sum of docs/method.md), g with it. Adami
    /// walls extrapolate with it and Fourtakas diffusion subtracts its hydrostatic density,
    /// so both agree with the pressure the fluid holds.
    pub hydrostatic_gravity: Vector<D>,
    /// Reference sound speed c0.
    pub c0: f64,
    /// eta^2 = 0.01 h^2.
    pub eta2: f64,
    /// Density model.
    pub density: DensityModel,
    /// Density diffusion, when the continuity equation has one.
    pub diffusion: Option<DiffusionTerm>,
    /// Wall model.
    pub walls: Walls<D>,
    /// The wall's answer to a particle moving across it (runs without gradient correction;
    /// none with `physics.wall_answer = "none"`).
    pub approach: Option<wall::Approach>,
    /// How pairs exchange momentum and mass.
    pub scheme: Scheme,
    /// Viscous terms.
    pub viscosity: Viscosity,
    /// Kernel gradient correction, when switched on.
    pub correction: Option<Correction>,
}

/// Time derivatives and per-particle quantities of one evaluation.
#[derive(Clone, Debug, Default)]
pub struct Rates<const D: usize> {
    /// d v / dt of the fluid particles.
    pub acc: Vec<Vector<D>>,
    /// d rho / dt of every particle (fluid, then DBC walls; zero for Adami walls).
    pub drho: Vec<f64>,
    /// Per fluid particle: max_j |h v_ij . r_ij / (r^2 + eta^2)|, for the time step.
    pub mu_max: Vec<f64>,
    /// Per fluid particle: L_i^-1 (the identity without gradient correction).
    pub correction: Vec<SMatrix<f64, D, D>>,
    /// Per fluid particle: how far a free surface truncates its support, the gauge
    /// h |L_i^-1 sum_j V_j grad_i W_ij| ([`bonet_lok1999::SURFACE_GAUGE`]); 0 without gradient
    /// correction.
    pub surface_gauge: Vec<f64>,
    /// Per particle: its volume, mass and p / rho^2 as the pair sums see them, computed once
    /// per evaluation.
    pub pair_terms: Vec<PairTerms>,
    /// Per fluid particle: the SPS stress tau_i / rho_i^2 ([`viscosity::DalrympleRogers2006`]);
    /// empty without the SPS term.
    pub sps_stress: Vec<SMatrix<f64, D, D>>,
}

impl<const D: usize> Rates<D> {
    /// Takes out the fluid particles whose `leaving` is true (one entry per fluid particle),
    /// as [`Particles::remove_fluid`] does.
    pub(crate) fn remove_fluid(&mut self, leaving: &Leaving) {
        leaving.fluid_rows(&mut self.acc);
        leaving.every_row(&mut self.drho);
        leaving.fluid_rows(&mut self.mu_max);
        leaving.fluid_rows(&mut self.correction);
        leaving.fluid_rows(&mut self.surface_gauge);
        leaving.every_row(&mut self.pair_terms);
        leaving.fluid_rows(&mut self.sps_stress);
    }
}

/// What the pair sums read of a neighbour j.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PairTerms {
    /// V_j ([`Model::volume`]).
    pub volume: f64,
    /// The mass of the momentum sums, rho_j V_j: m_j for fluid and DBC walls.
    pub mass: f64,
    /// p_j / rho_j^2.
    pub p_term: f64,
    /// c_j^2 = dp/drho at j ([`Eos::sound_speed2`]), for the Fourtakas hydrostatic part.
    pub sound_speed2: f64,
}

impl<const D: usize, S: Shape> Model<D, S> {
    fn up(&self, x: &Vector<D>) -> f64 {
        x[D - 1]
    }

    /// V_j: m_j / rho_j for fluid and DBC walls, the fixed lattice cell m_j / rho0 of an Adami
    /// wall particle ([`Walls::fixed_volume`]).
    pub fn volume(&self, pt: &Particles<D>, j: usize) -> f64 {
        let rho = if self.keeps_cell(pt, j) {
            self.eos.rho0()
        } else {
            pt.rho[j]
        };
        pt.mass[j] / rho
    }

    /// Particle j is a wall particle whose volume is its lattice cell.
    fn keeps_cell(&self, pt: &Particles<D>, j: usize) -> bool {
        j >= pt.n_fluid && self.walls.fixed_volume()
    }

    /// What the pair sums read of particle j now.
    fn pair_terms(&self, pt: &Particles<D>, j: usize) -> PairTerms {
        let (rho, volume) = (pt.rho[j], self.volume(pt, j));
        PairTerms {
            volume,
            mass: if self.keeps_cell(pt, j) {
                rho * volume
            } else {
                pt.mass[j]
            },
            p_term: pt.p[j] / (rho * rho),
            sound_speed2: self.eos.sound_speed2(rho, pt.p[j]),
        }
    }

    /// The viscous limit of the time step [s] (infinite without a laminar term).
    pub fn viscous_step(&self) -> f64 {
        self.viscosity
            .laminar
            .map_or(f64::INFINITY, |laminar| laminar.time_step(self.kernel.h()))
    }

    /// p = p(rho) for every fluid particle.
    pub fn fluid_pressures(&self, pt: &mut Particles<D>) {
        let (eos, nf) = (self.eos, pt.n_fluid);
        pt.p[..nf]
            .par_iter_mut()
            .zip(&pt.rho[..nf])
            .for_each(|(p, &rho)| *p = eos.pressure(rho));
    }

    /// Evaluates `rates` at the particles' current positions, velocities and densities,
    /// updating the derived fields (pressures; wall density, pressure and velocity; summation
    /// density).
    pub fn evaluate(&self, pt: &mut Particles<D>, nb: &NeighbourList, rates: &mut Rates<D>) {
        let n = pt.len();
        let nf = pt.n_fluid;
        rates.acc.resize(nf, Vector::zeros());
        rates.drho.resize(n, 0.0);
        rates.mu_max.resize(nf, 0.0);
        rates.correction.resize(nf, SMatrix::identity());
        rates.surface_gauge.resize(nf, 0.0);
        if self.density == DensityModel::Summation {
            summation::densities(&self.kernel, pt, nb, self.walls.integrates_density());
        }
        self.fluid_pressures(pt);
        self.walls.update(&self.kernel, &self.eos, pt, nb);
        rates.pair_terms.resize(n, PairTerms::default());
        let pt = &*pt;
        rates
            .pair_terms
            .par_iter_mut()
            .enumerate()
            .for_each(|(j, out)| *out = self.pair_terms(pt, j));
        if let Some(correction) = &self.correction {
            let terms = &rates.pair_terms;
            correction.matrices(
                &self.kernel,
                pt,
                nb,
                |j| terms[j].volume,
                &mut rates.correction,
                &mut rates.surface_gauge,
            );
        }
        if let Some(sps) = &self.viscosity.sps {
            self.sps_stresses(sps, pt, nb, rates);
        }
        match &self.scheme {
            Scheme::Standard(sums) => self.fluid_rates(sums, pt, nb, rates),
            Scheme::Riemann(riemann) => self.fluid_rates(riemann, pt, nb, rates),
        }
        rates.drho[nf..].iter_mut().for_each(|d| *d = 0.0);
        if let (Walls::Dbc(dbc), DensityModel::Continuity(_)) = (&self.walls, self.density) {
            dbc.rates(
                &self.kernel,
                pt,
                nb,
                |f| self.volume(pt, f),
                &mut rates.drho[nf..],
            );
        }
    }

    /// tau_i / rho_i^2 of every fluid particle from its SPH velocity gradient.
    fn sps_stresses(
        &self,
        sps: &viscosity::DalrympleRogers2006,
        pt: &Particles<D>,
        nb: &NeighbourList,
        rates: &mut Rates<D>,
    ) {
        let k = &self.kernel;
        let radius2 = k.radius() * k.radius();
        let terms = &rates.pair_terms;
        rates.sps_stress.resize(pt.n_fluid, SMatrix::zeros());
        rates
            .sps_stress
            .par_iter_mut()
            .enumerate()
            .for_each(|(i, out)| {
                let mut grad_v = SMatrix::<f64, D, D>::zeros();
                for &j in nb.of(i) {
                    let j = j as usize;
                    let r_ij = pt.separation(i, j);
                    let r2 = r_ij.norm_squared();
                    if r2 > radius2 || r2 == 0.0 {
                        continue;
                    }
                    let grad = k.grad(&r_ij, r2.sqrt());
                    grad_v += (pt.vel[j] - pt.vel[i]) * (grad.transpose() * terms[j].volume);
                }
                *out = sps.stress(&grad_v) / pt.rho[i];
            });
    }

    /// The pair loop over `pt` with the per-particle fields of an evaluation ([`Rates`]).
    fn pair_loop<'a, F: FluidPair>(
        &'a self,
        scheme: &'a F,
        pt: &'a Particles<D>,
        terms: &'a [PairTerms],
        gauge: &'a [f64],
        sps_stress: &'a [SMatrix<f64, D, D>],
    ) -> PairLoop<'a, D, S, F> {
        let (corrected, inverse_c) = self
            .correction
            .map_or((false, 1.0), |c| (true, c.inverse_c));
        PairLoop {
            model: self,
            scheme,
            pt,
            terms,
            gauge,
            sps_stress,
            radius2: self.kernel.radius() * self.kernel.radius(),
            corrected,
            inverse_c,
            approach: self.approach.as_ref().filter(|_| !corrected),
        }
    }

    /// The force fluid particle i puts on the wall particles that `share` weighs,
    /// sum_w share(w) F_wi, at the particles' positions and velocities now and the pair terms
    /// and gradient correction of the last evaluation (`rates`). F_wi = -F_iw is the reaction to w's term in i's momentum sum,
    /// m_i m_w (B_iw + Pi_iw) grad_i W_iw with the wall bracket B_iw ([`wall::contact`]), plus
    /// its share of the wall's answer, 2 P_a m_i V_w grad_i W_iw / rho_i: over every wall
    /// particle they add up to minus the wall pairs' part of m_i d v_i / dt.
    pub fn wall_reaction(
        &self,
        pt: &Particles<D>,
        nb: &NeighbourList,
        rates: &Rates<D>,
        i: usize,
        share: impl Fn(usize) -> Option<f64>,
    ) -> Vector<D> {
        let (terms, gauge, sps) = (&rates.pair_terms, &rates.surface_gauge, &rates.sps_stress);
        let correction = &rates.correction[i];
        match &self.scheme {
            Scheme::Standard(sums) => self
                .pair_loop(sums, pt, terms, gauge, sps)
                .wall_reaction(i, nb, correction, share),
            Scheme::Riemann(riemann) => self
                .pair_loop(riemann, pt, terms, gauge, sps)
                .wall_reaction(i, nb, correction, share),
        }
    }

    /// Continuity, diffusion and momentum of every fluid particle, with the scheme's rule for
    /// fluid pairs.
    fn fluid_rates<F: FluidPair>(
        &self,
        scheme: &F,
        pt: &Particles<D>,
        nb: &NeighbourList,
        rates: &mut Rates<D>,
    ) {
        let nf = pt.n_fluid;
        let pairs = self.pair_loop(
            scheme,
            pt,
            &rates.pair_terms,
            &rates.surface_gauge,
            &rates.sps_stress,
        );
        let correction = &rates.correction;
        let (acc, drho) = (&mut rates.acc, &mut rates.drho[..nf]);
        acc.par_iter_mut()
            .zip(drho)
            .zip(&mut rates.mu_max)
            .enumerate()
            .for_each(|(i, ((acc_i, drho_i), mu_i))| {
                let own = pairs.own(i, &correction[i]);
                let mut sums = Sums {
                    a: self.external,
                    d: 0.0,
                    mu_max: 0.0,
                    towards_walls: Vector::zeros(),
                    from_walls: Vector::zeros(),
                    wall_motion: Vector::zeros(),
                    wall_volume: 0.0,
                };
                // In cell order, so the sums do not depend on how the list is split; each
                // kind of neighbour has its own compiled body.
                for &j in nb.of(i) {
                    let j = j as usize;
                    if j < nf {
                        pairs.add::<false>(&own, j, &mut sums);
                    } else {
                        pairs.add::<true>(&own, j, &mut sums);
                    }
                }
                if let Some(approach) = pairs.approach {
                    // The approach pressure enters every wall pair's bracket as
                    // 2 P_a / (rho_i rho_w); summed, m_w / rho_w = V_w leaves
                    // -2 P_a / rho_i sum_w V_w grad_i W_iw.
                    let v_rel = own.v - wall_mean(&sums.wall_motion, sums.wall_volume);
                    let p_a =
                        approach.pressure(own.rho, &v_rel, &sums.towards_walls, &sums.from_walls);
                    sums.a -= sums.towards_walls * (2.0 * p_a / own.rho);
                }
                *acc_i = sums.a;
                *drho_i = sums.d;
                *mu_i = sums.mu_max;
            });
    }
}

/// What one fluid particle's pair loop sums.
struct Sums<const D: usize> {
    /// d v_i / dt.
    a: Vector<D>,
    /// d rho_i / dt.
    d: f64,
    /// max_j |mu_ij|.
    mu_max: f64,
    /// sum_w V_w grad_i W_iw over the wall neighbours, towards the walls (where the wall's
    /// answer acts).
    towards_walls: Vector<D>,
    /// The wall pairs' share of d v_i / dt (where the wall's answer acts).
    from_walls: Vector<D>,
    /// sum_w V_w u_w over the wall neighbours (where the wall's answer acts).
    wall_motion: Vector<D>,
    /// sum_w V_w.
    wall_volume: f64,
}

/// The walls' mean velocity sum_w V_w u_w / sum_w V_w (zero without wall neighbours), which
/// the wall's answer takes the particle's approach against.
#[inline]
fn wall_mean<const D: usize>(motion: &Vector<D>, volume: f64) -> Vector<D> {
    if volume > 0.0 {
        motion / volume
    } else {
        Vector::zeros()
    }
}

/// What the pair terms read of fluid particle i, once per particle.
struct Own<'a, const D: usize> {
    i: usize,
    x: Vector<D>,
    v: Vector<D>,
    rho: f64,
    p: f64,
    p_term: f64,
    side: Side,
    /// The free-surface weight of the momentum gradient ([`bonet_lok1999::surface_weight`]).
    w_surface: f64,
    /// i's share of the diffusion ([`bonet_lok1999::diffusion_share`]).
    share: f64,
    /// L_i^-1.
    correction: &'a SMatrix<f64, D, D>,
}

/// One evaluation's pair loop: the model, the state and the per-particle fields it reads.
struct PairLoop<'a, const D: usize, S: Shape, F: FluidPair> {
    model: &'a Model<D, S>,
    scheme: &'a F,
    pt: &'a Particles<D>,
    terms: &'a [PairTerms],
    gauge: &'a [f64],
    sps_stress: &'a [SMatrix<f64, D, D>],
    radius2: f64,
    corrected: bool,
    inverse_c: f64,
    /// The wall's answer, where it acts (runs without gradient correction that have one).
    approach: Option<&'a wall::Approach>,
}

/// A neighbour j within i's support: r_ij = x_i - x_j, r^2, r, grad_i W_ij and the gradient
/// the sums use (L_i^-1 grad_i W_ij with correction).
struct Near<const D: usize> {
    r_ij: Vector<D>,
    r2: f64,
    r: f64,
    plain: Vector<D>,
    grad: Vector<D>,
}

impl<'a, const D: usize, S: Shape, F: FluidPair> PairLoop<'a, D, S, F> {
    /// j as i's pair sums see it, or `None` beyond the support (or j = i).
    #[inline(always)]
    fn near(&self, own: &Own<'_, D>, j: usize) -> Option<Near<D>> {
        let r_ij = self.pt.space.delta(&own.x, &self.pt.pos[j]);
        let r2 = r_ij.norm_squared();
        if r2 > self.radius2 || r2 == 0.0 {
            return None;
        }
        let r = r2.sqrt();
        let plain = self.model.kernel.grad(&r_ij, r);
        let grad = if self.corrected {
            own.correction * plain
        } else {
            plain
        };
        Some(Near {
            r_ij,
            r2,
            r,
            plain,
            grad,
        })
    }

    /// j's term of i's momentum sum, grad (B_ij + Pi_ij) m_j with the pair's pressure bracket
    /// B_ij (the scheme's for fluid pairs, [`wall::contact`] for walls), and
    /// mu_ij = h v_ij . r_ij / (r^2 + eta^2).
    #[inline(always)]
    fn momentum<const WALL: bool>(
        &self,
        own: &Own<'_, D>,
        pair: &PairState<'_, D>,
        grad: &Vector<D>,
        plain: &Vector<D>,
        mass_j: f64,
        inv_r2_eta2: f64,
    ) -> (Vector<D>, f64) {
        let mu = self.model.kernel.h() * pair.v_ij.dot(pair.r_ij) * inv_r2_eta2;
        let pi_ij = self.model.viscosity.pi(mu, own.rho, pair.rho.1);
        let grad_momentum = if own.w_surface > 0.0 {
            grad * (1.0 - own.w_surface) + plain * (own.w_surface * self.inverse_c)
        } else {
            *grad
        };
        let pressure = match (WALL, self.corrected) {
            (false, _) => self.scheme.bracket(pair),
            (true, false) => wall::contact(own.p_term, pair.p_term.1),
            (true, true) => own.p_term + pair.p_term.1,
        };
        (grad_momentum * (mass_j * (pressure + pi_ij)), mu)
    }

    /// [`Model::wall_reaction`] of fluid particle i, with i's L_i^-1 `correction`.
    fn wall_reaction(
        &self,
        i: usize,
        nb: &NeighbourList,
        correction: &'a SMatrix<f64, D, D>,
        share: impl Fn(usize) -> Option<f64>,
    ) -> Vector<D> {
        let (model, pt) = (self.model, self.pt);
        let own = self.own(i, correction);
        let (mut towards, mut from_walls) = (Vector::<D>::zeros(), Vector::<D>::zeros());
        let (mut pushed, mut toward_patch) = (Vector::<D>::zeros(), Vector::<D>::zeros());
        let (mut wall_motion, mut wall_volume) = (Vector::<D>::zeros(), 0.0);
        for &j in nb.of(i) {
            let j = j as usize;
            if j < pt.n_fluid {
                continue;
            }
            let Some(Near {
                r_ij,
                r2,
                r,
                plain,
                grad,
            }) = self.near(&own, j)
            else {
                continue;
            };
            let terms = self.terms[j];
            let v_ij = own.v - pt.vel[j];
            let pair = PairState {
                p: (own.p, pt.p[j]),
                p_term: (own.p_term, terms.p_term),
                rho: (own.rho, pt.rho[j]),
                r_ij: &r_ij,
                r,
                v_ij: &v_ij,
            };
            let inv_r2_eta2 = 1.0 / (r2 + model.eta2);
            let (momentum, _) =
                self.momentum::<true>(&own, &pair, &grad, &plain, terms.mass, inv_r2_eta2);
            towards += plain * terms.volume;
            from_walls -= momentum;
            wall_motion += pt.wall_vel[j - pt.n_fluid] * terms.volume;
            wall_volume += terms.volume;
            if let Some(weight) = share(j) {
                pushed += momentum * weight;
                toward_patch += plain * (terms.volume * weight);
            }
        }
        if let Some(approach) = self.approach {
            let v_rel = own.v - wall_mean(&wall_motion, wall_volume);
            let p_a = approach.pressure(own.rho, &v_rel, &towards, &from_walls);
            pushed += toward_patch * (2.0 * p_a / own.rho);
        }
        pushed * pt.mass[i]
    }

    fn own(&self, i: usize, correction: &'a SMatrix<f64, D, D>) -> Own<'a, D> {
        let (x, rho) = (self.pt.pos[i], self.pt.rho[i]);
        Own {
            i,
            x,
            v: self.pt.vel[i],
            rho,
            p: self.pt.p[i],
            p_term: self.terms[i].p_term,
            side: Side {
                rho,
                y: self.model.up(&x),
                c2: self.terms[i].sound_speed2,
            },
            w_surface: bonet_lok1999::surface_weight(self.gauge[i]),
            share: bonet_lok1999::diffusion_share(self.gauge[i]),
            correction,
        }
    }

    /// Adds neighbour j's terms to i's sums; `WALL` says whether j is a wall particle.
    #[inline(always)]
    fn add<const WALL: bool>(&self, own: &Own<'_, D>, j: usize, sums: &mut Sums<D>) {
        let (model, pt) = (self.model, self.pt);
        let Some(Near {
            r_ij,
            r2,
            r,
            plain,
            grad,
        }) = self.near(own, j)
        else {
            return;
        };
        let rho_j = pt.rho[j];
        let PairTerms {
            volume: volume_j,
            mass: mass_j,
            p_term: p_term_j,
            sound_speed2: c2_j,
        } = self.terms[j];
        let eta2 = model.eta2;
        let inv_r2_eta2 = 1.0 / (r2 + eta2);
        // Continuity sees a wall's own velocity u_w, the viscous terms its no-slip
        // extrapolation.
        let v_ij = own.v - pt.vel[j];
        let v_continuity = if WALL {
            own.v - pt.wall_vel[j - pt.n_fluid]
        } else {
            v_ij
        };
        sums.d += density::continuity(own.rho, volume_j, &v_continuity, &grad);
        let pair = PairState {
            p: (own.p, pt.p[j]),
            p_term: (own.p_term, p_term_j),
            rho: (own.rho, rho_j),
            r_ij: &r_ij,
            r,
            v_ij: &v_ij,
        };
        if !WALL {
            let y_j = model.up(&pt.pos[j]);
            sums.d += self
                .scheme
                .density_term(&pair, volume_j, plain.norm(), own.side.y, y_j);
            if let Some(diffusion) = &model.diffusion {
                let side_j = Side {
                    rho: rho_j,
                    y: y_j,
                    c2: c2_j,
                };
                let share = own.share * bonet_lok1999::diffusion_share(self.gauge[j]);
                let weight = density::laplacian_weight(&r_ij, &grad, inv_r2_eta2) * share;
                sums.d += diffusion.pair(&own.side, &side_j, weight, volume_j);
            }
        }
        let viscosity = &model.viscosity;
        let (momentum, mu) = self.momentum::<WALL>(own, &pair, &grad, &plain, mass_j, inv_r2_eta2);
        sums.a -= momentum;
        if WALL && self.approach.is_some() {
            sums.towards_walls += plain * volume_j;
            sums.from_walls -= momentum;
            sums.wall_motion += pt.wall_vel[j - pt.n_fluid] * volume_j;
            sums.wall_volume += volume_j;
        }
        if let Some(laminar) = &viscosity.laminar {
            sums.a += laminar.acceleration(&viscosity::Pair {
                r_ij,
                r2,
                eta2,
                v_ij,
                rho_i: own.rho,
                rho_j,
                mass_j,
                grad: plain,
            });
        }
        if viscosity.sps.is_some() {
            let tau = if WALL {
                self.sps_stress[own.i]
            } else {
                self.sps_stress[own.i] + self.sps_stress[j]
            };
            sums.a += tau * plain * mass_j;
        }
        sums.mu_max = sums.mu_max.max(mu.abs());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Removing fluid particles takes their entries out of the per-fluid rates and of the
    /// per-particle ones, whose walls move down with the particles.
    #[test]
    fn leaving_fluid_particles_take_their_rates_with_them() {
        let terms = |v: f64| PairTerms {
            volume: v,
            ..PairTerms::default()
        };
        let mut rates = Rates::<2> {
            acc: (0..3).map(|k| Vector::<2>::repeat(f64::from(k))).collect(),
            drho: vec![0.0, 1.0, 2.0, 3.0, 4.0],
            mu_max: vec![0.0, 1.0, 2.0],
            correction: (0..3).map(|k| SMatrix::identity() * f64::from(k)).collect(),
            surface_gauge: vec![0.0, 1.0, 2.0],
            pair_terms: (0..5).map(|k| terms(f64::from(k))).collect(),
            sps_stress: Vec::new(),
        };
        rates.remove_fluid(&Leaving::new(3, &[1]));
        assert_eq!(
            rates.acc,
            vec![Vector::<2>::repeat(0.0), Vector::<2>::repeat(2.0)]
        );
        assert_eq!(rates.drho, vec![0.0, 2.0, 3.0, 4.0]);
        assert_eq!(rates.mu_max, vec![0.0, 2.0]);
        assert_eq!(rates.correction[1], SMatrix::<f64, 2, 2>::identity() * 2.0);
        assert_eq!(rates.surface_gauge, vec![0.0, 2.0]);
        let volumes: Vec<f64> = rates.pair_terms.iter().map(|t| t.volume).collect();
        assert_eq!(volumes, vec![0.0, 2.0, 3.0, 4.0]);
        assert!(rates.sps_stress.is_empty());
    }
}
