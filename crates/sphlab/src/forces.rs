//! One evaluation of the WCSPH right-hand side (METHOD.md sections 2 and 3): wall values,
//! optional summation density and gradient correction, then per fluid particle the
//! continuity, diffusion and momentum sums over its neighbours.

use crate::case::{DensityModel, Diffusion, WallModel};
use crate::correction::bonet_lok1999;
use crate::density::{self, fourtakas2019};
use crate::eos::Eos;
use crate::kernel::{Kernel, Shape};
use crate::neighbours::NeighbourList;
use crate::particles::{Particles, Vector};
use crate::viscosity::{lo_shao2002, monaghan1992};
use crate::wall::{adami2012, dbc_crespo2007};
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
    /// The gravity that still water under this model's pressure gradient balances: g / c
    /// without gradient correction (c the lattice sum of METHOD.md), g with it. Adami walls
    /// extrapolate with it and Fourtakas diffusion subtracts its hydrostatic density, so both
    /// agree with the pressure the fluid holds.
    pub hydrostatic_gravity: Vector<D>,
    /// Reference sound speed c0.
    pub c0: f64,
    /// eta^2 = 0.01 h^2.
    pub eta2: f64,
    /// Density model.
    pub density: DensityModel,
    /// Wall model.
    pub wall: WallModel,
    /// Artificial viscosity alpha (0: off).
    pub alpha: f64,
    /// Laminar viscosity nu, when switched on.
    pub laminar_nu: Option<f64>,
    /// Kernel gradient correction, when switched on.
    pub correction: Option<bonet_lok1999::Correction>,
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

    /// V_j: m_j / rho_j for fluid and DBC walls; the fixed lattice cell m_j / rho0 of an Adami
    /// wall particle (Adami et al. 2012 keep wall volumes constant). Taking m_j / rho_w there
    /// instead leaves the wall short of the space it fills by rho0 / rho_w, about 1 % at the
    /// floor of the still tank, and the floor rows sink at the start (4.1 mm/s rms at 0.01 s
    /// in the coarse tank, against 0.8 mm/s with the fixed volume).
    pub fn volume(&self, pt: &Particles<D>, j: usize) -> f64 {
        let rho = if self.keeps_cell(pt, j) {
            self.eos.rho0()
        } else {
            pt.rho[j]
        };
        pt.mass[j] / rho
    }

    /// Particle j is an Adami wall particle, whose volume is its lattice cell.
    fn keeps_cell(&self, pt: &Particles<D>, j: usize) -> bool {
        self.wall == WallModel::Adami && j >= pt.n_fluid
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
            self.summation_density(pt, nb);
        }
        let eos = self.eos;
        self.fluid_pressures(pt);
        match self.wall {
            WallModel::Adami => self.adami_walls(pt, nb),
            WallModel::Dbc => {
                let rho0 = eos.rho0();
                let (rho, p) = (&mut pt.rho[nf..], &mut pt.p[nf..]);
                rho.par_iter_mut().zip(p).for_each(|(rho, p)| {
                    *rho = dbc_crespo2007::clamp_density(*rho, rho0);
                    *p = eos.pressure(*rho);
                });
            }
        }
        rates.pair_terms.resize(n, PairTerms::default());
        let pt = &*pt;
        rates
            .pair_terms
            .par_iter_mut()
            .enumerate()
            .for_each(|(j, out)| {
                let (rho, volume) = (pt.rho[j], self.volume(pt, j));
                *out = PairTerms {
                    volume,
                    mass: if self.keeps_cell(pt, j) {
                        rho * volume
                    } else {
                        pt.mass[j]
                    },
                    p_term: pt.p[j] / (rho * rho),
                    sound_speed2: self.eos.sound_speed2(rho, pt.p[j]),
                };
            });
        if let Some(correction) = self.correction {
            self.correction_matrices(pt, nb, correction.floor, rates);
        }
        self.fluid_rates(pt, nb, rates);
        rates.drho[nf..].iter_mut().for_each(|d| *d = 0.0);
        if self.wall == WallModel::Dbc && matches!(self.density, DensityModel::Continuity(_)) {
            self.dbc_wall_rates(pt, nb, &mut rates.drho[nf..]);
        }
    }

    /// rho_i = sum_j m_j W_ij over all neighbours, self included; DBC walls too (clamped).
    fn summation_density(&self, pt: &mut Particles<D>, nb: &NeighbourList) {
        let k = &self.kernel;
        let w0 = k.w(0.0);
        let (pos, mass) = (&pt.pos, &pt.mass);
        let nf = pt.n_fluid;
        let wall = self.wall;
        let sum = |i: usize| {
            nb.of(i).iter().fold(mass[i] * w0, |acc, &j| {
                let j = j as usize;
                acc + mass[j] * k.w((pos[i] - pos[j]).norm())
            })
        };
        let rho0 = self.eos.rho0();
        pt.rho.par_iter_mut().enumerate().for_each(|(i, rho)| {
            if i < nf {
                *rho = sum(i);
            } else if wall == WallModel::Dbc {
                *rho = dbc_crespo2007::clamp_density(sum(i), rho0);
            }
        });
    }

    /// Adami et al. 2012: wall pressure, density and no-slip velocity from the fluid.
    fn adami_walls(&self, pt: &mut Particles<D>, nb: &NeighbourList) {
        let nf = pt.n_fluid;
        let k = &self.kernel;
        let (eos, gravity) = (self.eos, self.hydrostatic_gravity);
        let (fluid_p, wall_p) = pt.p.split_at_mut(nf);
        let (fluid_rho, wall_rho) = pt.rho.split_at_mut(nf);
        let (fluid_v, wall_v) = pt.vel.split_at_mut(nf);
        let (fluid_p, fluid_rho, fluid_v) = (&*fluid_p, &*fluid_rho, &*fluid_v);
        let pos = &pt.pos;
        wall_p
            .par_iter_mut()
            .zip(wall_rho)
            .zip(wall_v)
            .enumerate()
            .for_each(|(w, ((p, rho), v))| {
                let i = nf + w;
                let mut sums = adami2012::Sums::default();
                for &f in nb.of(i) {
                    let f = f as usize;
                    if f >= nf {
                        continue;
                    }
                    let r_wf = pos[i] - pos[f];
                    let weight = k.w(r_wf.norm());
                    if weight > 0.0 {
                        sums.add(weight, fluid_p[f], fluid_rho[f], &r_wf, &fluid_v[f]);
                    }
                }
                match sums.extrapolate(&gravity) {
                    Some((p_w, v_w)) => {
                        *p = p_w;
                        *rho = eos.density(p_w);
                        *v = v_w;
                    }
                    None => {
                        *p = 0.0;
                        *rho = eos.rho0();
                        *v = Vector::zeros();
                    }
                }
            });
    }

    /// L_i^-1 for every fluid particle (Bonet & Lok 1999), and how far a free surface
    /// truncates its support.
    fn correction_matrices(
        &self,
        pt: &Particles<D>,
        nb: &NeighbourList,
        floor: f64,
        rates: &mut Rates<D>,
    ) {
        let k = &self.kernel;
        let h = k.h();
        let terms = &rates.pair_terms;
        rates
            .correction
            .par_iter_mut()
            .zip(&mut rates.surface_gauge)
            .enumerate()
            .for_each(|(i, (inv, gauge))| {
                let mut l = SMatrix::<f64, D, D>::zeros();
                let mut constant_gradient = Vector::<D>::zeros();
                for &j in nb.of(i) {
                    let j = j as usize;
                    let r_ij = pt.pos[i] - pt.pos[j];
                    let grad = k.grad(&r_ij, r_ij.norm()) * terms[j].volume;
                    l -= r_ij * grad.transpose();
                    constant_gradient += grad;
                }
                *inv = bonet_lok1999::inverse(&l, floor);
                *gauge = h * (*inv * constant_gradient).norm();
            });
    }

    /// Continuity, diffusion and momentum of every fluid particle.
    fn fluid_rates(&self, pt: &Particles<D>, nb: &NeighbourList, rates: &mut Rates<D>) {
        let nf = pt.n_fluid;
        let k = &self.kernel;
        let h = k.h();
        let radius2 = k.radius() * k.radius();
        let eta2 = self.eta2;
        let alpha_c0 = self.alpha * self.c0;
        let (diffusion_coefficient, fourtakas) = match self.density {
            DensityModel::Continuity(Diffusion::None) | DensityModel::Summation => (0.0, false),
            DensityModel::Continuity(Diffusion::MolteniColagrossi(delta)) => {
                (delta * h * self.c0, false)
            }
            DensityModel::Continuity(Diffusion::Fourtakas(delta)) => (delta * h * self.c0, true),
        };
        let rho0_g = -self.eos.rho0() * self.hydrostatic_gravity[D - 1];
        let (correction, gauge) = (&rates.correction, &rates.surface_gauge);
        let (corrected, inverse_c) = self
            .correction
            .map_or((false, 1.0), |c| (true, c.inverse_c));
        let terms = &rates.pair_terms;
        let (acc, drho) = (&mut rates.acc, &mut rates.drho[..nf]);
        acc.par_iter_mut()
            .zip(drho)
            .zip(&mut rates.mu_max)
            .enumerate()
            .for_each(|(i, ((acc_i, drho_i), mu_i))| {
                let (x_i, v_i, rho_i) = (pt.pos[i], pt.vel[i], pt.rho[i]);
                let (p_term_i, c2_i) = (terms[i].p_term, terms[i].sound_speed2);
                let w_surface = bonet_lok1999::surface_weight(gauge[i]);
                let share_i = bonet_lok1999::diffusion_share(gauge[i]);
                let y_i = self.up(&x_i);
                let mut a = self.gravity;
                let mut d = 0.0;
                let mut mu_max: f64 = 0.0;
                for &j in nb.of(i) {
                    let j = j as usize;
                    let r_ij = x_i - pt.pos[j];
                    let r2 = r_ij.norm_squared();
                    if r2 > radius2 || r2 == 0.0 {
                        continue;
                    }
                    let plain = k.grad(&r_ij, r2.sqrt());
                    let grad = if corrected {
                        correction[i] * plain
                    } else {
                        plain
                    };
                    let wall = j >= nf;
                    let rho_j = pt.rho[j];
                    let PairTerms {
                        volume: volume_j,
                        mass: mass_j,
                        p_term: p_term_j,
                        sound_speed2: c2_j,
                    } = terms[j];
                    let inv_r2_eta2 = 1.0 / (r2 + eta2);
                    // Walls are fixed: continuity sees their true velocity (zero), the viscous
                    // terms their no-slip extrapolation.
                    let v_ij = v_i - pt.vel[j];
                    let v_ij_wall = if wall { v_i } else { v_ij };
                    d += density::continuity(rho_i, volume_j, &v_ij_wall, &grad);
                    if diffusion_coefficient > 0.0 && !wall {
                        let hydro = if fourtakas {
                            fourtakas2019::hydrostatic_part(
                                rho0_g,
                                y_i,
                                self.up(&pt.pos[j]),
                                c2_i,
                                c2_j,
                            )
                        } else {
                            0.0
                        };
                        let share = share_i * bonet_lok1999::diffusion_share(gauge[j]);
                        let weight = density::laplacian_weight(&r_ij, &grad, inv_r2_eta2) * share;
                        d += density::diffusion(
                            diffusion_coefficient,
                            rho_i,
                            rho_j,
                            hydro,
                            weight,
                            volume_j,
                        );
                    }
                    let vr = v_ij.dot(&r_ij);
                    let mu = h * vr * inv_r2_eta2;
                    let pi_ij = if alpha_c0 > 0.0 && vr < 0.0 {
                        monaghan1992::pi_from_mu(alpha_c0, mu, rho_i, rho_j)
                    } else {
                        0.0
                    };
                    let grad_momentum = if w_surface > 0.0 {
                        grad * (1.0 - w_surface) + plain * (w_surface * inverse_c)
                    } else {
                        grad
                    };
                    a -= grad_momentum * (mass_j * (p_term_i + p_term_j + pi_ij));
                    if let Some(nu) = self.laminar_nu {
                        a += lo_shao2002::acceleration(
                            mass_j, nu, &r_ij, &plain, r2, eta2, rho_i, rho_j, &v_ij,
                        );
                    }
                    mu_max = mu_max.max(mu.abs());
                }
                *acc_i = a;
                *drho_i = d;
                *mu_i = mu_max;
            });
    }

    /// DBC walls: d rho_w / dt = rho_w sum_f V_f v_wf . grad_w W_wf over fluid neighbours.
    fn dbc_wall_rates(&self, pt: &Particles<D>, nb: &NeighbourList, drho: &mut [f64]) {
        let nf = pt.n_fluid;
        let k = &self.kernel;
        drho.par_iter_mut().enumerate().for_each(|(w, d)| {
            let i = nf + w;
            *d = nb
                .of(i)
                .iter()
                .map(|&f| f as usize)
                .filter(|&f| f < nf)
                .map(|f| {
                    let r_wf = pt.pos[i] - pt.pos[f];
                    let grad = k.grad(&r_wf, r_wf.norm());
                    density::continuity(pt.rho[i], self.volume(pt, f), &(-pt.vel[f]), &grad)
                })
                .sum();
        });
    }
}
