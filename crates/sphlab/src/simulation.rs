//! A running simulation: the state, one time step, the blow-up checks and the measurements.

use crate::case::{Case, FaceName, Held, Settle};
use crate::checkpoint::SimState;
use crate::correction::bonet_lok1999;
use crate::damping::DampingZone;
use crate::density::{summation, DensityModel};
use crate::eos::Eos;
use crate::forces::{Model, Rates};
use crate::integrate::{self, Integrator};
use crate::kernel::{
    lattice_stability, lattice_sums, Kernel, LatticeStability, LatticeSums, Normalised, Shape,
    WendlandC2, ETA2_OVER_H2,
};
use crate::motion::MovingWalls;
use crate::neighbours::{CellList, NeighbourList};
use crate::particles::{Kind, Leaving, Particles, Vector};
use crate::penetration::Penetration;
use crate::probe::{self, FacePatch, ProbeKind, Resolved, Sample};
use crate::setup::{initial_particles, moving_walls, solid_walls, Domain};
use crate::shifting::Sun2017;
use crate::solid::Solid;
use crate::wall::Walls;
use rayon::prelude::*;
use serde::Serialize;
use std::ops::Range;

/// Extra reach of the neighbour lists beyond the kernel support, in units of h (a Verlet
/// list): the lists are rebuilt only once some particle has moved half of it, so that every
/// pair within the support is always listed.
pub(crate) const SKIN: f64 = 0.2;

/// The reach of the neighbour lists, and the width of a cell of their grid [m]: the kernel's
/// support radius R_c h plus the skin, for `support` R_c and smoothing length `h`.
pub(crate) fn list_radius(support: f64, h: f64) -> f64 {
    support * h + SKIN * h
}

/// A run that stopped because its state turned unphysical.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BlowUp {
    /// Id of the particle at fault (its index at the start).
    pub particle: usize,
    /// "fluid" or "wall".
    pub kind: &'static str,
    /// Which quantity went wrong.
    pub quantity: &'static str,
    /// Its value, as text (may be NaN).
    pub value: String,
    /// The particle's position [m].
    pub position: Vec<f64>,
    /// The step that produced it.
    pub step: u64,
    /// Simulated time at the end of that step [s].
    pub time: f64,
    /// One line saying all of the above.
    pub message: String,
}

/// What a step keeps besides the particles: the symplectic corrector's start-of-step state,
/// or the Verlet scheme's previous velocities and densities (v^{n-1}, rho^{n-1}).
#[derive(Clone, Debug, Default)]
struct Saved<const D: usize> {
    pos: Vec<Vector<D>>,
    vel: Vec<Vector<D>>,
    rho: Vec<f64>,
}

impl<const D: usize> Saved<D> {
    /// Takes out the `leaving` fluid particles, as [`Particles::remove_fluid`] does.
    fn remove_fluid(&mut self, leaving: &Leaving) {
        leaving.fluid_rows(&mut self.pos);
        leaving.fluid_rows(&mut self.vel);
        leaving.every_row(&mut self.rho);
    }
}

/// The fluid that has left the run through open faces.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Outflow {
    /// Fluid particles.
    pub particles: u64,
    /// Their mass [kg] (per metre of span in 2D).
    pub mass: f64,
}

/// What a fluid particle is measured against for the penetration.
#[derive(Clone, Copy, Debug)]
enum Beyond {
    /// The closed tank face normal to an axis, its upper or lower one.
    Face(usize, bool),
    /// A solid, by its place in the case's solids.
    Solid(usize),
}

/// A simulation of one case in D dimensions with kernel shape S.
pub struct Simulation<const D: usize, S: Shape> {
    model: Model<D, S>,
    particles: Particles<D>,
    cells: CellList<D>,
    neighbours: NeighbourList,
    list_radius: f64,
    /// Fluid positions when the lists were last built (every particle's when walls move).
    listed_at: Vec<Vector<D>>,
    /// The walls that move, one entry per `[[motion]]`.
    movers: Vec<MovingWalls<D>>,
    /// Per axis: the index into `movers` of the motion moving the (lower, upper) face.
    moved_by: Vec<(Option<usize>, Option<usize>)>,
    /// Damping zones.
    damping: Vec<DampingZone<D>>,
    rates: Rates<D>,
    saved: Saved<D>,
    domain: Domain<D>,
    tank_size: Vector<D>,
    closed: Vec<(bool, bool)>,
    /// The solids, for the penetration.
    solids: Vec<Body<D>>,
    /// Per axis: (lower, upper) face open.
    open: Vec<(bool, bool)>,
    outflow: Outflow,
    probes: Vec<Resolved<D>>,
    lattice: LatticeSums,
    stability: LatticeStability,
    shear_growth: Option<f64>,
    /// Judges whether a pressure probe's point is wet (see [`probe::pressure_at`]).
    wetness: Kernel<WendlandC2>,
    mass_calibration: f64,
    cfl: f64,
    integrator: Integrator,
    dp: f64,
    settle: Option<Settle>,
    /// The largest fluid speed when the settling ended, before it was set to zero.
    settled_speed: Option<f64>,
    /// Simulated time; negative while settling.
    time: f64,
    /// Simulated time at the start of the step being taken (the last good state's).
    step_start: f64,
    steps: u64,
    first_dt: Option<f64>,
    penetration: Option<Penetration>,
    /// Particle shifting after each step, if the case has it.
    shifting: Option<Sun2017>,
    /// Its work space: the shift of every fluid particle.
    shifts: Vec<Vector<D>>,
}

/// A solid as the penetration check sees it.
#[derive(Clone, Debug)]
struct Body<const D: usize> {
    /// Its shape where it starts.
    solid: Solid,
    /// The corners of the box that holds it at the start.
    bounds: [Vector<D>; 2],
    /// The motion that moves it, by its place in the case's motions.
    mover: Option<usize>,
    /// The solid its wall particles hold, for a box along the axes.
    held: Option<Held>,
}

impl<const D: usize, S: Shape + Normalised> Simulation<D, S> {
    /// The initial state of `case`, run with `shape` (the case's kernel).
    pub fn new(case: &Case, shape: S) -> Self {
        assert_eq!(case.dim, D, "the case's dimension picks D");
        let up = D - 1;
        let g = case.fluid.gravity;
        let dp = case.dp;
        let h = case.h_over_dp * dp;
        let column = case.column_height();
        let kernel = shape.kernel(h, D);
        let unit = shape.kernel(case.h_over_dp, D);
        let lattice = lattice_sums(&unit, D);
        let stability = lattice_stability(&unit, D);
        // Still water under the momentum sum: c grad p = rho g on the lattice without
        // correction (docs/method.md section 1, lattice sums), so p = rho g depth / c; with
        // correction grad p = rho g. The start, the walls, the diffusion and the sound speed take
        // that pressure, so a still tank starts in the equilibrium it holds and is compressed by
        // about 1 / coef_sound^2 whatever the kernel.
        // What the momentum sum's gradient of a linear field comes out as: c, or 1 with
        // correction. Gravity and the body force are balanced over it.
        let gradient_sum = if case.gradient_correction {
            1.0
        } else {
            lattice.c
        };
        let hydrostatic_g = g / gradient_sum;
        let c0 = case.fluid.sound.c0(hydrostatic_g, column);
        let rho0 = case.fluid.rho0;
        let eos = Eos::new(case.physics.eos, case.physics.gamma, rho0, c0);
        let mass_calibration = match case.physics.density {
            DensityModel::Summation => lattice.s0,
            DensityModel::Continuity(_) => 1.0,
        };
        let mass = summation::calibrated_mass(rho0, dp, D, mass_calibration);
        let mut gravity = Vector::zeros();
        gravity[up] = -g;
        let hydrostatic_gravity = if g > 0.0 {
            gravity * (hydrostatic_g / g)
        } else {
            Vector::zeros()
        };
        let body_force = Vector::<D>::from_column_slice(&case.fluid.body_force);
        let balanced_body_force = body_force / gradient_sum;
        let diffusion = match case.physics.density {
            DensityModel::Continuity(d) => d.term(h, c0, -rho0 * hydrostatic_gravity[up]),
            DensityModel::Summation => None,
        };
        let walls = case
            .physics
            .wall
            .walls(hydrostatic_gravity + balanced_body_force, gradient_sum);
        let viscosity = case.physics.viscosity.terms(
            c0,
            case.fluid.nu,
            dp,
            lattice.laplacian / mass_calibration,
        );
        let model = Model {
            kernel,
            eos,
            gravity,
            external: gravity + body_force,
            hydrostatic_gravity,
            c0,
            eta2: ETA2_OVER_H2 * h * h,
            density: case.physics.density,
            diffusion,
            walls,
            approach: case.physics.wall_answer.approach(rho0, c0),
            scheme: case
                .physics
                .scheme
                .scheme(rho0, c0, -rho0 * hydrostatic_gravity[up]),
            viscosity,
            correction: case
                .gradient_correction
                .then(|| bonet_lok1999::Correction::new(lattice.c, D)),
        };
        let particles =
            initial_particles::<D>(case, &eos, hydrostatic_g, mass, walls.integrates_density());
        let solid_walls = solid_walls(case);
        // The wall particles of the solid a force or moment probe names, by their place among
        // the walls.
        let walls_of = |name: &str| {
            let k = case
                .solids
                .iter()
                .position(|s| s.solid.name == name)
                .expect("a validated case's probe names one of its solids");
            solid_walls[k].clone()
        };
        let movers: Vec<MovingWalls<D>> = case
            .motions
            .iter()
            .zip(moving_walls(case, particles.n_fluid))
            .map(|(m, walls)| MovingWalls::new(m.motion::<D>(), walls, &particles))
            .collect();
        let deepest = particles.p[..particles.n_fluid]
            .iter()
            .fold(0.0, |a: f64, &b| a.max(b));
        let shear_growth = stability.growth_rate(
            deepest,
            rho0,
            h,
            if case.gradient_correction {
                lattice.c
            } else {
                1.0
            },
        );
        let domain = Domain::of(case);
        let list_radius = list_radius(shape.support(), h);
        let probes = case
            .probes
            .iter()
            .map(|p| match &p.kind {
                ProbeKind::Pressure { at } => {
                    let at = Vector::<D>::from_column_slice(at);
                    match (&model.walls, case.tank.face_at(at.as_slice(), 1e-6 * dp)) {
                        (Walls::Dbc(_), Some(face)) => {
                            Resolved::Face(FacePatch::new(&at, face, 2.0 * h, &particles, dp))
                        }
                        _ => Resolved::Pressure(at),
                    }
                }
                ProbeKind::Particle { start, quantity } => {
                    let start = Vector::from_column_slice(start);
                    let nearest = (0..particles.n_fluid)
                        .min_by(|&a, &b| {
                            let da = (particles.pos[a] - start).norm_squared();
                            let db = (particles.pos[b] - start).norm_squared();
                            da.total_cmp(&db)
                        })
                        .expect("a validated case has fluid");
                    Resolved::Particle(particles.id[nearest], *quantity)
                }
                ProbeKind::Velocity { at, axis } => {
                    Resolved::Velocity(Vector::from_column_slice(at), axis.index())
                }
                ProbeKind::Front { axis, direction } => Resolved::Front(axis.index(), *direction),
                ProbeKind::Height => Resolved::Height,
                ProbeKind::Gauge { at } => {
                    Resolved::Gauge(Vector::from_fn(|a, _| at.get(a).copied().unwrap_or(0.0)))
                }
                ProbeKind::Force { solid, axis } => Resolved::Force(walls_of(solid), axis.index()),
                ProbeKind::Moment { solid, about, axis } => Resolved::Moment(
                    walls_of(solid),
                    Vector::from_column_slice(about),
                    axis.index(),
                ),
            })
            .collect();
        let mut sim = Self {
            model,
            cells: CellList::new(domain.lower, domain.upper, list_radius, domain.space),
            particles,
            neighbours: NeighbourList::default(),
            list_radius,
            listed_at: Vec::new(),
            movers,
            moved_by: case.tank.moved_by.clone(),
            damping: case
                .damping
                .iter()
                .map(|d| {
                    DampingZone::new(
                        Vector::from_column_slice(&d.from),
                        Vector::from_column_slice(&d.to),
                        d.rate,
                    )
                })
                .collect(),
            rates: Rates::default(),
            saved: Saved::default(),
            domain,
            tank_size: Vector::from_column_slice(&case.tank.size),
            solids: case
                .solids
                .iter()
                .enumerate()
                .map(|(k, s)| {
                    let (lo, hi) = s.solid.bounds();
                    let corners = [lo, hi].map(|c| Vector::from_column_slice(&c));
                    Body {
                        solid: s.solid.clone(),
                        bounds: corners,
                        mover: case.motions.iter().position(|m| m.solids.contains(&k)),
                        held: s.held.clone(),
                    }
                })
                .collect(),
            closed: case.tank.closed.clone(),
            open: case.tank.open.clone(),
            outflow: Outflow::default(),
            probes,
            lattice,
            stability,
            shear_growth,
            wetness: WendlandC2::for_dim(D).kernel(0.5 * kernel.radius(), D),
            mass_calibration,
            cfl: case.physics.cfl,
            integrator: case.physics.integrator,
            dp,
            settle: case.settle,
            settled_speed: None,
            time: case.settle.map_or(0.0, |s| -s.duration),
            step_start: 0.0,
            steps: 0,
            first_dt: None,
            penetration: None,
            shifting: case
                .physics
                .shifting
                .shifting(&kernel, dp, case.physics.cfl, lattice.c),
            shifts: Vec::new(),
        };
        sim.move_walls(sim.time);
        sim.ensure_neighbours()
            .expect("setup places every particle inside the domain");
        sim.model
            .evaluate(&mut sim.particles, &sim.neighbours, &mut sim.rates);
        sim.track_penetration();
        sim
    }
}

impl<const D: usize, S: Shape> Simulation<D, S> {
    /// The particles.
    pub fn particles(&self) -> &Particles<D> {
        &self.particles
    }

    /// Simulated time [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Reference sound speed c0 [m/s].
    pub fn c0(&self) -> f64 {
        self.model.c0
    }

    /// Smoothing length h [m].
    pub fn h(&self) -> f64 {
        self.model.kernel.h()
    }

    /// The kernel's lattice sums at the case's h/dp.
    pub fn lattice(&self) -> LatticeSums {
        self.lattice
    }

    /// Whether the start lattice holds under pressure at the case's h/dp
    /// ([`lattice_stability`]).
    pub fn lattice_stability(&self) -> LatticeStability {
        self.stability
    }

    /// The growth rate [1/s] of the start lattice's most unstable shear wave at the deepest
    /// start pressure (the floor of a still tank); `None` where the lattice is stable.
    pub fn shear_growth_rate(&self) -> Option<f64> {
        self.shear_growth
    }

    /// The S0 that summation density divides the particle mass by (1 with continuity).
    pub fn mass_calibration(&self) -> f64 {
        self.mass_calibration
    }

    /// The largest distance any fluid particle has been beyond a closed wall face or into a
    /// solid [m] (negative: the closest approach stayed inside the tank).
    pub fn max_wall_penetration(&self) -> f64 {
        self.penetration
            .as_ref()
            .map_or(f64::NEG_INFINITY, |p| p.depth)
    }

    /// The particle, wall and time of [`Self::max_wall_penetration`]; none in a run without
    /// walls.
    pub fn penetration(&self) -> Option<&Penetration> {
        self.penetration.as_ref()
    }

    /// Everything a step reads, for a checkpoint.
    pub fn state(&self) -> SimState {
        let flat = |v: &[Vector<D>]| v.iter().flat_map(|x| x.iter().copied()).collect::<Vec<_>>();
        let pt = &self.particles;
        SimState {
            dim: D,
            n_fluid: pt.n_fluid,
            time: self.time,
            step_start: self.step_start,
            steps: self.steps,
            first_dt: self.first_dt,
            penetration: self.penetration.clone(),
            pos: flat(&pt.pos),
            vel: flat(&pt.vel),
            rho: pt.rho.clone(),
            p: pt.p.clone(),
            mass: pt.mass.clone(),
            id: pt.id.clone(),
            outflow_particles: self.outflow.particles,
            outflow_mass: self.outflow.mass,
            saved: [
                flat(&self.saved.pos),
                flat(&self.saved.vel),
                self.saved.rho.clone(),
            ],
            listed_at: flat(&self.listed_at),
        }
    }

    /// Puts back a checkpointed state of this case and rebuilds the neighbour lists from the
    /// positions they were built from, so that the run continues exactly as it would have.
    /// Fails when the state is not one of this case.
    pub fn restore(&mut self, state: &SimState) -> Result<(), String> {
        let pt = &mut self.particles;
        let walls = pt.n_wall();
        let state_walls = state.rho.len() - state.n_fluid.min(state.rho.len());
        // The case's fluid at the start, whatever has left this simulation so far.
        let start = pt.n_fluid + usize::try_from(self.outflow.particles).expect("a count");
        let left = u64::try_from(start - state.n_fluid.min(start)).expect("a count");
        if state.dim != D
            || state.n_fluid > start
            || state_walls != walls
            || state.outflow_particles != left
            || state.id.len() != state.rho.len()
        {
            return Err(format!(
                "it holds {} fluid particles ({} more left through open faces) and {state_walls} wall particles in {}D; this case has {start} and {walls} in {D}D",
                state.n_fluid, state.outflow_particles, state.dim,
            ));
        }
        let (fluid_ids, wall_ids) = state.id.split_at(state.n_fluid);
        if fluid_ids.last().is_some_and(|&l| l as usize >= start)
            || *wall_ids != pt.id[pt.n_fluid..]
        {
            return Err("its particle ids are not this case's".into());
        }
        pt.n_fluid = state.n_fluid;
        pt.id.clone_from(&state.id);
        self.outflow = Outflow {
            particles: state.outflow_particles,
            mass: state.outflow_mass,
        };
        let vectors = |flat: &[f64]| -> Vec<Vector<D>> {
            flat.chunks_exact(D)
                .map(Vector::from_column_slice)
                .collect()
        };
        pt.pos = vectors(&state.pos);
        pt.vel = vectors(&state.vel);
        pt.rho.clone_from(&state.rho);
        pt.p.clone_from(&state.p);
        pt.mass.clone_from(&state.mass);
        self.saved.pos = vectors(&state.saved[0]);
        self.saved.vel = vectors(&state.saved[1]);
        self.saved.rho.clone_from(&state.saved[2]);
        self.time = state.time;
        self.step_start = state.step_start;
        self.steps = state.steps;
        self.first_dt = state.first_dt;
        self.penetration.clone_from(&state.penetration);
        self.move_walls(self.time);
        let listed_at = vectors(&state.listed_at);
        let mut listed: Vec<Vector<D>> = listed_at.clone();
        if listed.len() == self.particles.n_fluid {
            // Fixed walls are listed where they are.
            listed.extend_from_slice(&self.particles.pos[self.particles.n_fluid..]);
        }
        self.cells
            .build(&listed)
            .map_err(|o| format!("particle {} lies outside the domain", o.index))?;
        self.neighbours
            .build(&self.cells, &listed, self.list_radius);
        self.listed_at = listed_at;
        Ok(())
    }

    /// Re-evaluates the rates and the derived fields (pressures, wall values) at the current
    /// state: one force evaluation, the work of a verlet step and half a symplectic one.
    pub fn evaluate(&mut self) {
        self.model
            .evaluate(&mut self.particles, &self.neighbours, &mut self.rates);
    }

    /// The largest fluid speed now [m/s].
    pub fn max_speed(&self) -> f64 {
        self.particles.vel[..self.particles.n_fluid]
            .par_iter()
            .map(|v| v.norm())
            .reduce(|| 0.0, f64::max)
    }

    /// Puts every moving wall where its motion has it at time `t`.
    fn move_walls(&mut self, t: f64) {
        for m in &self.movers {
            m.apply(&mut self.particles, t);
        }
    }

    /// Rebuilds the cell and neighbour lists when a fluid particle (or a moving wall
    /// particle) has moved more than half the skin since they were built (two particles
    /// closing the skin between them); fails with the particle that left the grid. A rebuild
    /// first wraps the fluid into one period of each periodic axis, the state the corrector
    /// starts from with it.
    fn ensure_neighbours(&mut self) -> Result<(), usize> {
        let pt = &self.particles;
        let space = pt.space;
        let half_skin2 = (0.5 * SKIN * self.model.kernel.h()).powi(2);
        let tracked = if self.movers.is_empty() {
            pt.n_fluid
        } else {
            pt.len()
        };
        let stale = self.listed_at.len() != tracked
            || pt.pos[..tracked]
                .par_iter()
                .zip(&self.listed_at)
                .any(|(x, x0)| space.delta(x, x0).norm_squared() > half_skin2);
        if !stale {
            return Ok(());
        }
        if space.is_periodic() {
            self.wrap_fluid();
        }
        self.cells
            .build(&self.particles.pos)
            .map_err(|outside| outside.index)?;
        self.neighbours
            .build(&self.cells, &self.particles.pos, self.list_radius);
        self.listed_at.clear();
        self.listed_at
            .extend_from_slice(&self.particles.pos[..tracked]);
        Ok(())
    }

    /// [`Self::ensure_neighbours`] within a step: a particle off the grid is a blow-up.
    fn listed_or_blown_up(&mut self) -> Result<(), Box<BlowUp>> {
        self.ensure_neighbours()
            .map_err(|i| self.blow_up(i, "position", "outside the domain".into()))
    }

    /// Moves every fluid particle into one period of each periodic axis, and the saved
    /// start-of-step positions by the same whole periods.
    fn wrap_fluid(&mut self) {
        let nf = self.particles.n_fluid;
        let space = self.particles.space;
        let saved = &mut self.saved.pos;
        let saved = if saved.len() == nf {
            &mut saved[..]
        } else {
            &mut []
        };
        for (i, x) in self.particles.pos[..nf].iter_mut().enumerate() {
            if !x.iter().all(|c| c.is_finite()) {
                // The rebuild names it; the last good state keeps its start.
                continue;
            }
            let wrapped = space.wrap(x);
            let shift = wrapped - *x;
            *x = wrapped;
            if let Some(s) = saved.get_mut(i) {
                *s += shift;
            }
        }
    }

    /// The largest fluid speed when the settling ended at t = 0, before the velocities were
    /// set to zero; `None` before then and without settling.
    pub fn settled_speed(&self) -> Option<f64> {
        self.settled_speed
    }

    /// Advances one step, ending no later than time `target` (to land on output times
    /// exactly), nor than t = 0 while settling.
    pub fn step(&mut self, target: f64) -> Result<(), Box<BlowUp>> {
        let target = if self.time < 0.0 {
            target.min(0.0)
        } else {
            target
        };
        self.listed_or_blown_up()?;
        self.model
            .evaluate(&mut self.particles, &self.neighbours, &mut self.rates);
        let h = self.model.kernel.h();
        let (dt_stable, limiting) = integrate::time_step(
            self.cfl,
            h,
            self.model.c0,
            self.model.viscous_step(),
            &self.rates.acc,
            &self.rates.mu_max,
        );
        let first = *self.first_dt.get_or_insert(dt_stable);
        if dt_stable.is_nan() || dt_stable < 1e-4 * first {
            let text = format!("{dt_stable:e} s, below 1e-4 of the first step ({first:e} s)");
            return Err(self.blow_up(limiting, "time step", text));
        }
        let clipped = dt_stable >= target - self.time;
        let dt = if clipped {
            target - self.time
        } else {
            dt_stable
        };
        self.step_start = self.time;
        let end = if clipped { target } else { self.time + dt };
        match self.integrator {
            Integrator::Symplectic => self.symplectic(dt)?,
            Integrator::Verlet { euler_every } => self.verlet(dt, euler_every),
        }
        self.move_walls(end);
        if let Some(shifting) = &self.shifting {
            // The volumes of the step's last force evaluation.
            let mach = self.max_speed() / self.model.c0;
            let terms = &self.rates.pair_terms;
            shifting.apply(
                &self.model.kernel,
                mach,
                &mut self.particles,
                &self.neighbours,
                |j| terms[j].volume,
                &mut self.shifts,
            );
        }
        self.time = end;
        self.steps += 1;
        if let Some(settle) = self.settle.filter(|_| self.step_start < 0.0) {
            self.damp(settle.damping, dt);
        }
        if !self.damping.is_empty() {
            self.damp_zones(dt);
        }
        self.check()?;
        if self.remove_outflow() {
            // The lists name particles by index, which the removal changed.
            self.listed_at.clear();
            self.listed_or_blown_up()?;
        }
        self.track_penetration();
        Ok(())
    }

    /// Takes out the fluid particles beyond an open face, adding them to the outflow; true
    /// when some left.
    fn remove_outflow(&mut self) -> bool {
        if !self.open.iter().any(|&(lo, hi)| lo || hi) {
            return false;
        }
        let (size, open) = (&self.tank_size, &self.open);
        let pt = &self.particles;
        let gone: Vec<usize> = (0..pt.n_fluid)
            .into_par_iter()
            .filter(|&i| {
                let x = &pt.pos[i];
                (0..D).any(|a| (open[a].0 && x[a] < 0.0) || (open[a].1 && x[a] > size[a]))
            })
            .collect();
        if gone.is_empty() {
            return false;
        }
        self.outflow.particles += gone.len() as u64;
        self.outflow.mass += gone.iter().map(|&i| pt.mass[i]).sum::<f64>();
        let leaving = Leaving::new(pt.n_fluid, &gone);
        self.particles.remove_fluid(&leaving);
        self.saved.remove_fluid(&leaving);
        self.rates.remove_fluid(&leaving);
        leaving.fluid_rows(&mut self.shifts);
        true
    }

    /// The fluid that has left through open faces so far.
    pub fn outflow(&self) -> Outflow {
        self.outflow
    }

    /// Settling: v <- v exp(-damping dt), the exact solution of dv/dt = -damping v split from
    /// the forces (the Verlet scheme's v^n too); at t = 0 every velocity is set to zero.
    fn damp(&mut self, damping: f64, dt: f64) {
        let nf = self.particles.n_fluid;
        let factor = if self.time >= 0.0 {
            self.settled_speed = Some(self.max_speed());
            0.0
        } else {
            (-damping * dt).exp()
        };
        let verlet_previous = match self.integrator {
            Integrator::Verlet { .. } => &mut self.saved.vel[..],
            Integrator::Symplectic => &mut [],
        };
        for v in self.particles.vel[..nf].iter_mut().chain(verlet_previous) {
            *v *= factor;
        }
    }

    /// The damping zones over a step `dt`: each fluid velocity (and the Verlet scheme's saved
    /// v^n, the other leapfrog chain's) times every zone's factor at the particle.
    fn damp_zones(&mut self, dt: f64) {
        let nf = self.particles.n_fluid;
        let zones = &self.damping;
        let pos = &self.particles.pos[..nf];
        let factor = |x: &Vector<D>| zones.iter().map(|z| z.factor(x, dt)).product::<f64>();
        self.particles.vel[..nf]
            .par_iter_mut()
            .zip(pos)
            .for_each(|(v, x)| *v *= factor(x));
        if let Integrator::Verlet { .. } = self.integrator {
            self.saved.vel[..nf]
                .par_iter_mut()
                .zip(pos)
                .for_each(|(v, x)| *v *= factor(x));
        }
    }

    /// Symplectic predictor, force evaluation at t + dt/2, corrector.
    fn symplectic(&mut self, dt: f64) -> Result<(), Box<BlowUp>> {
        let nf = self.particles.n_fluid;
        let m = self.integrated_densities();
        let pt = &mut self.particles;
        self.saved.pos.clear();
        self.saved.pos.extend_from_slice(&pt.pos[..nf]);
        self.saved.vel.clear();
        self.saved.vel.extend_from_slice(&pt.vel[..nf]);
        self.saved.rho.clear();
        self.saved.rho.extend_from_slice(&pt.rho);
        let pt = &mut self.particles;
        integrate::predict_motion(&mut pt.pos[..nf], &mut pt.vel[..nf], &self.rates.acc, dt);
        integrate::predict_density(&mut pt.rho[..m], &self.rates.drho[..m], dt);
        self.move_walls(self.time + 0.5 * dt);
        self.listed_or_blown_up()?;
        let pt = &mut self.particles;
        self.model.evaluate(pt, &self.neighbours, &mut self.rates);
        integrate::correct_motion(
            &mut pt.pos[..nf],
            &mut pt.vel[..nf],
            &self.saved.pos,
            &self.saved.vel,
            &self.rates.acc,
            dt,
        );
        integrate::correct_density(
            &mut pt.rho[..m],
            &self.saved.rho[..m],
            &self.rates.drho[..m],
            dt,
        );
        if m > 0 {
            self.model.fluid_pressures(pt);
        }
        Ok(())
    }

    /// How many leading particles the integrator advances the density of: with continuity
    /// density the fluid, and the DBC walls after it; with summation none.
    fn integrated_densities(&self) -> usize {
        match self.model.density {
            DensityModel::Summation => 0,
            DensityModel::Continuity(_) if self.model.walls.integrates_density() => {
                self.particles.len()
            }
            DensityModel::Continuity(_) => self.particles.n_fluid,
        }
    }

    /// One leapfrog Verlet step from the rates at t (one force evaluation a step); the first
    /// step and every `euler_every`-th are first-order.
    fn verlet(&mut self, dt: f64, euler_every: u32) {
        let nf = self.particles.n_fluid;
        let m = self.integrated_densities();
        let pt = &mut self.particles;
        let saved = &mut self.saved;
        let kind = if self.steps.is_multiple_of(u64::from(euler_every)) {
            integrate::VerletKind::Euler
        } else {
            integrate::VerletKind::Leapfrog
        };
        saved.vel.resize(nf, Vector::zeros());
        saved.rho.resize(pt.len(), 0.0);
        saved.pos.clear();
        saved.pos.extend_from_slice(&pt.pos[..nf]);
        let rates = &self.rates;
        integrate::verlet_motion(
            &mut pt.pos[..nf],
            &mut pt.vel[..nf],
            &mut saved.vel,
            &rates.acc,
            dt,
            kind,
        );
        integrate::verlet_density(
            &mut pt.rho[..m],
            &mut saved.rho[..m],
            &rates.drho[..m],
            dt,
            kind,
        );
        if m > 0 {
            self.model.fluid_pressures(pt);
        }
    }

    /// The state at the start of the last step, with its time: after a blow-up, the last good
    /// state. Both integrators keep it: the symplectic corrector starts from it, the Verlet
    /// scheme keeps r^n, v^n and rho^n beside the new values.
    pub fn last_good(&self) -> (f64, Particles<D>) {
        let mut good = self.particles.clone();
        for m in &self.movers {
            m.apply(&mut good, self.step_start);
        }
        let nf = good.n_fluid;
        let saved = &self.saved;
        if saved.pos.len() == nf && saved.vel.len() == nf {
            good.pos[..nf].copy_from_slice(&saved.pos);
            good.vel[..nf].copy_from_slice(&saved.vel);
            // The symplectic step saves every density; the Verlet one keeps those it advances.
            let integrated = match self.integrator {
                Integrator::Symplectic => good.len(),
                Integrator::Verlet { .. } => self.integrated_densities(),
            };
            good.rho[..integrated].copy_from_slice(&saved.rho[..integrated]);
            let eos = self.model.eos;
            for (p, &rho) in good.p[..nf].iter_mut().zip(&good.rho[..nf]) {
                *p = eos.pressure(rho);
            }
        }
        (self.step_start, good)
    }

    /// NaN anywhere, or a fluid particle outside the domain.
    fn check(&self) -> Result<(), Box<BlowUp>> {
        let pt = &self.particles;
        let bad = (0..pt.len()).into_par_iter().find_first(|&i| {
            !(pt.rho[i].is_finite() && pt.p[i].is_finite() && pt.rho[i] > 0.0)
                || (i < pt.n_fluid
                    && !(pt.pos[i].iter().all(|x| x.is_finite())
                        && pt.vel[i].iter().all(|v| v.is_finite())
                        && self.domain.contains(&pt.pos[i])))
        });
        let Some(i) = bad else { return Ok(()) };
        let (quantity, value) = if !pt.pos[i].iter().all(|x| x.is_finite()) {
            ("position", format!("{:?}", pt.pos[i].as_slice()))
        } else if !pt.vel[i].iter().all(|v| v.is_finite()) {
            ("velocity", format!("{:?}", pt.vel[i].as_slice()))
        } else if !(pt.rho[i].is_finite() && pt.rho[i] > 0.0) {
            ("density", format!("{}", pt.rho[i]))
        } else if !pt.p[i].is_finite() {
            ("pressure", format!("{}", pt.p[i]))
        } else {
            ("position", "outside the domain".to_string())
        };
        Err(self.blow_up(i, quantity, value))
    }

    fn blow_up(&self, i: usize, quantity: &'static str, value: String) -> Box<BlowUp> {
        let kind = match self.particles.kind(i) {
            Kind::Fluid => "fluid",
            Kind::Wall => "wall",
        };
        let position: Vec<f64> = self.particles.pos[i].iter().copied().collect();
        let id = self.particles.id[i];
        let message = format!(
            "step {}, t = {:.6} s: {kind} particle {id} at {position:?}: {quantity} is {value}",
            self.steps, self.time
        );
        Box::new(BlowUp {
            particle: id as usize,
            kind,
            quantity,
            value,
            position,
            step: self.steps,
            time: self.time,
            message,
        })
    }

    /// Tracks how far a fluid particle has gone beyond a closed face, a moving face's measured
    /// in the frame that moves with it, or into a solid (a box along the axes: into the solid
    /// its wall particles hold, [`Held`]), and which particle it was (the lowest index among
    /// equals, so that any thread count finds the same one).
    fn track_penetration(&mut self) {
        let pt = &self.particles;
        let (size, closed, moved_by) = (&self.tank_size, &self.closed, &self.moved_by);
        let solids = &self.solids;
        let frames: Vec<_> = self
            .movers
            .iter()
            .map(|m| m.motion.frame(self.time))
            .collect();
        let seen = |x: &Vector<D>, m: Option<usize>| m.map_or(*x, |m| frames[m].to_start(x));
        let mover = |beyond: Beyond| match beyond {
            Beyond::Face(a, upper) => {
                if upper {
                    moved_by[a].1
                } else {
                    moved_by[a].0
                }
            }
            Beyond::Solid(k) => solids[k].mover,
        };
        // The depth, and for a box solid the face (axis, upper) it is measured from.
        let depth = |x: &Vector<D>, beyond: Beyond| {
            let x = seen(x, mover(beyond));
            match beyond {
                Beyond::Face(a, false) => (-x[a], None),
                Beyond::Face(a, true) => (x[a] - size[a], None),
                Beyond::Solid(k) => match &solids[k].held {
                    Some(held) => {
                        let (d, face) = held.depth(x.as_slice());
                        (d, Some(face))
                    }
                    None => {
                        let [lo, hi] = &solids[k].bounds;
                        if (0..D).all(|a| x[a] >= lo[a] && x[a] <= hi[a]) {
                            (solids[k].solid.depth(x.as_slice()), None)
                        } else {
                            (f64::NEG_INFINITY, None)
                        }
                    }
                },
            }
        };
        let walls: Vec<Beyond> = (0..D)
            .flat_map(|a| {
                let (lo, hi) = closed[a];
                [(lo, Beyond::Face(a, false)), (hi, Beyond::Face(a, true))]
            })
            .filter_map(|(closed, face)| closed.then_some(face))
            .chain((0..solids.len()).map(Beyond::Solid))
            .collect();
        let deeper = |a: (f64, usize, Beyond), b: (f64, usize, Beyond)| {
            if b.0 > a.0 || (b.0 == a.0 && b.1 < a.1) {
                b
            } else {
                a
            }
        };
        let Some(&first) = walls.first() else {
            return;
        };
        let none = (f64::NEG_INFINITY, usize::MAX, first);
        let (worst, i, wall) = pt.pos[..pt.n_fluid]
            .par_iter()
            .enumerate()
            .map(|(i, x)| {
                walls
                    .iter()
                    .map(|&w| (depth(x, w).0, i, w))
                    .fold(none, deeper)
            })
            .reduce(|| none, deeper);
        if worst == f64::NEG_INFINITY || self.penetration.as_ref().is_some_and(|p| p.depth >= worst)
        {
            return;
        }
        let face = |(a, upper): (usize, bool)| FaceName::at(a, upper, D).as_str().to_string();
        self.penetration = Some(Penetration {
            depth: worst,
            particle: pt.id[i],
            wall: match wall {
                Beyond::Face(a, upper) => face((a, upper)),
                Beyond::Solid(k) => solids[k].solid.name.clone(),
            },
            face: depth(&pt.pos[i], wall).1.map(face),
            time: self.time,
            position: seen(&pt.pos[i], mover(wall)).iter().copied().collect(),
        });
    }

    /// The particle indices of the walls at `places` among the walls.
    fn wall_indices(pt: &Particles<D>, places: &Range<usize>) -> Range<usize> {
        pt.n_fluid + places.start..pt.n_fluid + places.end
    }

    /// Measures every probe and the totals now.
    pub fn sample(&self) -> Sample {
        let pt = &self.particles;
        let k = &self.model.kernel;
        let mut values = Vec::with_capacity(self.probes.len());
        let mut dry = Vec::with_capacity(self.probes.len());
        for probe in &self.probes {
            let read = |p: Option<f64>| p.map_or((0.0, true), |p| (p, false));
            let (value, is_dry) = match probe {
                Resolved::Pressure(x) => read(probe::pressure_at(
                    x,
                    pt,
                    &self.cells,
                    k,
                    &self.wetness,
                    |j| self.model.volume(pt, j),
                )),
                Resolved::Face(patch) => read(probe::face_pressure(
                    patch,
                    pt,
                    &self.neighbours,
                    &self.model,
                    &self.rates,
                )),
                Resolved::Particle(id, q) => {
                    read(pt.fluid_index(*id).map(|i| probe::particle(pt, i, *q)))
                }
                Resolved::Velocity(x, axis) => read(
                    probe::velocity_at(x, pt, &self.cells, k, &self.wetness, |j| {
                        self.model.volume(pt, j)
                    })
                    .map(|u| u[*axis]),
                ),
                Resolved::Front(axis, direction) => {
                    read(probe::front(pt, &self.cells, k, *axis, *direction))
                }
                Resolved::Height => (probe::height(pt, self.dp), false),
                Resolved::Gauge(at) => read(probe::gauge(pt, at, self.dp)),
                Resolved::Moment(places, about, axis) => (
                    probe::solid_moment(
                        &Self::wall_indices(pt, places),
                        about,
                        *axis,
                        pt,
                        &self.neighbours,
                        &self.model,
                        &self.rates,
                    ),
                    false,
                ),
                Resolved::Force(places, axis) => (
                    probe::solid_force(
                        &Self::wall_indices(pt, places),
                        pt,
                        &self.neighbours,
                        &self.model,
                        &self.rates,
                    )[*axis],
                    false,
                ),
            };
            values.push(value);
            dry.push(is_dry);
        }
        let totals = probe::totals(pt, -self.model.gravity[D - 1], &self.model.eos);
        Sample {
            t: self.time,
            values,
            dry,
            mass: totals.mass,
            kinetic_energy: totals.kinetic,
            potential_energy: totals.potential,
            compression_energy: totals.compression,
        }
    }
}
