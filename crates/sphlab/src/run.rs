//! Running a case from start to end: the time loop, sampling at the output interval, and the
//! report that becomes summary.json.

use crate::case::Case;
use crate::checkpoint::{Checkpoint, LoopState, Tally};
use crate::estimate::{peak_resident_bytes, resident_bytes, Estimate};
use crate::frame::{Frame, FrameRole};
use crate::kernel::{Normalised, Shape, ShapeVisitor};
use crate::penetration::Penetration;
use crate::probe::ProbeKind;
use crate::probe::Sample;
use crate::simulation::{BlowUp, Outflow, Simulation};
use crate::ENGINE;
use serde::Serialize;
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// How far a run has got, for progress display.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    /// Simulated time [s]; negative while settling.
    pub time: f64,
    /// Start time [s]: minus the settling time, or 0.
    pub start: f64,
    /// End time [s].
    pub end: f64,
    /// Steps taken.
    pub steps: u64,
    /// Wall-clock seconds since the time loop started.
    pub wall_seconds: f64,
}

impl Progress {
    /// The share of the run done, 0 at the start (settling included) to 1 at the end.
    pub fn fraction(&self) -> f64 {
        (self.time - self.start) / (self.end - self.start)
    }
}

/// Receives what a run produces as it goes.
pub trait Observer {
    /// A row of measurements, at t = 0 and every output interval. An error stops the run.
    fn sample(&mut self, _sample: &Sample) -> std::io::Result<()> {
        Ok(())
    }
    /// Every particle, at each frame of the sequence (`output.frame_interval`, then the end)
    /// and at each snapshot time. An error stops the run.
    fn frame(&mut self, _frame: &Frame, _role: FrameRole) -> std::io::Result<()> {
        Ok(())
    }
    /// Called after every step.
    fn progress(&mut self, _progress: &Progress) {}
    /// Whether this observer wants the frame sequence (`output.frame_interval`) even when the
    /// case writes no VTK files, as an animation does. The run lands on every frame time, so
    /// this changes the steps, not only what is seen.
    fn wants_frames(&self) -> bool {
        false
    }
    /// After a blow-up: every particle as it was before the step that failed.
    fn last_good(&mut self, _frame: &Frame) -> std::io::Result<()> {
        Ok(())
    }
    /// A checkpoint, every `output.checkpoint_interval` of simulated time. An error stops the
    /// run.
    fn checkpoint(&mut self, _checkpoint: &Checkpoint) -> std::io::Result<()> {
        Ok(())
    }
    /// The memory it will hold at most while the run goes [bytes], for the run's estimate.
    fn held_bytes(&self) -> u64 {
        0
    }
}

/// Several observers as one, called in order.
pub struct Fanout<'a>(pub Vec<&'a mut dyn Observer>);

impl Observer for Fanout<'_> {
    fn sample(&mut self, sample: &Sample) -> std::io::Result<()> {
        self.0.iter_mut().try_for_each(|o| o.sample(sample))
    }

    fn frame(&mut self, frame: &Frame, role: FrameRole) -> std::io::Result<()> {
        self.0.iter_mut().try_for_each(|o| o.frame(frame, role))
    }

    fn progress(&mut self, progress: &Progress) {
        self.0.iter_mut().for_each(|o| o.progress(progress));
    }
    fn wants_frames(&self) -> bool {
        self.0.iter().any(|o| o.wants_frames())
    }
    fn last_good(&mut self, frame: &Frame) -> std::io::Result<()> {
        self.0.iter_mut().try_for_each(|o| o.last_good(frame))
    }
    fn checkpoint(&mut self, checkpoint: &Checkpoint) -> std::io::Result<()> {
        self.0.iter_mut().try_for_each(|o| o.checkpoint(checkpoint))
    }
    fn held_bytes(&self) -> u64 {
        self.0.iter().map(|o| o.held_bytes()).sum()
    }
}

/// The times k * interval, k = 0, 1, ..., and the end time.
struct Ticks {
    interval: f64,
    k: u64,
    end: f64,
}

impl Ticks {
    fn new(interval: f64, end: f64) -> Self {
        Self {
            interval,
            k: 0,
            end,
        }
    }

    fn next(&self) -> f64 {
        (self.k as f64 * self.interval).min(self.end)
    }

    /// True, moving on to the next tick, when `t` has reached the current one.
    fn take(&mut self, t: f64, eps: f64) -> bool {
        let due = t >= self.next() - eps;
        if due {
            self.k += 1;
        }
        due
    }

    /// Moves past every tick up to `t`, by the test of [`Ticks::take`] on the unclamped tick
    /// (so that it ends even at the end time); true when it passed any.
    fn pass(&mut self, t: f64, eps: f64) -> bool {
        let before = self.k;
        while t >= self.k as f64 * self.interval - eps {
            self.k += 1;
        }
        self.k > before
    }
}

/// When the loop stops to measure and to take frames.
struct Schedule {
    series: Ticks,
    frames: Option<Ticks>,
    snapshots: Vec<f64>,
    next_snapshot: usize,
    /// Checkpoint times; the loop does not land on them (so that checkpoints change no step),
    /// it writes one after the step that passes each.
    checkpoints: Option<Ticks>,
    eps: f64,
}

impl Schedule {
    /// The schedule of `case`, with the frame sequence when `frames` is set.
    fn of(case: &Case, frames: bool) -> Self {
        let end = case.end_time;
        Self {
            series: Ticks::new(case.output_interval, end),
            frames: frames.then(|| Ticks::new(case.output.frame_interval, end)),
            snapshots: case.output.snapshots.clone(),
            next_snapshot: 0,
            checkpoints: case.output.checkpoint_interval.map(|dt| Ticks {
                interval: dt,
                k: 1,
                end: f64::INFINITY,
            }),
            eps: 1e-9 * case.output_interval,
        }
    }

    /// Places every tick as a run that has reached `t` (a resumed one) left it: the series
    /// rows, frames and snapshots up to `t` taken, the checkpoints up to `t` passed. From the
    /// time, not from counts, so that a resumed run may change its output intervals.
    fn resume_at(&mut self, t: f64) {
        let eps = self.eps;
        self.series.pass(t, eps);
        if let Some(f) = &mut self.frames {
            f.pass(t, eps);
        }
        self.take_snapshots(t);
        self.checkpoint_due(t);
    }

    /// True, moving past them, when snapshot times are due at `t`.
    fn take_snapshots(&mut self, t: f64) -> bool {
        let start = self.next_snapshot;
        while self
            .snapshots
            .get(self.next_snapshot)
            .is_some_and(|&s| t >= s - self.eps)
        {
            self.next_snapshot += 1;
        }
        self.next_snapshot > start
    }

    /// True, moving past every checkpoint time up to `t`, when one is due.
    fn checkpoint_due(&mut self, t: f64) -> bool {
        let eps = self.eps;
        self.checkpoints.as_mut().is_some_and(|c| c.pass(t, eps))
    }

    /// The next time the loop must land on exactly.
    fn target(&self) -> f64 {
        let mut t = self.series.next();
        if let Some(f) = &self.frames {
            t = t.min(f.next());
        }
        if let Some(&s) = self.snapshots.get(self.next_snapshot) {
            t = t.min(s);
        }
        t
    }

    /// What is due at time `t`: a series row, and the frame's role.
    fn due(&mut self, t: f64) -> (bool, FrameRole) {
        let eps = self.eps;
        let sample = self.series.take(t, eps);
        let sequence = self.frames.as_mut().is_some_and(|f| f.take(t, eps));
        let snapshot = self.take_snapshots(t);
        (sample, FrameRole { sequence, snapshot })
    }
}

/// How a run ended.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// Reached the end time.
    Ok,
    /// Stopped on an unphysical state.
    BlewUp,
    /// Stopped on request (Ctrl-C).
    Interrupted,
    /// An output could not be written.
    OutputFailed,
}

/// What a run did: the content of summary.json.
#[derive(Clone, Debug, Serialize)]
pub struct RunReport {
    /// The engine version and source fingerprint ([`crate::ENGINE`]).
    pub engine: String,
    /// Case name.
    pub case: String,
    /// Dimension.
    pub dim: usize,
    /// Kernel label, e.g. `rational(kappa=4)`.
    pub kernel: String,
    /// Kernel gradient correction on.
    pub gradient_correction: bool,
    /// Particle spacing dp [m].
    pub dp: f64,
    /// h / dp.
    pub h_over_dp: f64,
    /// Smoothing length [m].
    pub h: f64,
    /// Reference sound speed [m/s].
    pub c0: f64,
    /// The kernel's lattice sum S0 at this h/dp (docs/method.md section 1).
    pub lattice_s0: f64,
    /// The kernel's lattice gradient consistency c at this h/dp; uncorrected still-tank
    /// pressure comes out as rho g h / c.
    pub lattice_c: f64,
    /// The least shear stiffness lambda of the square (cubic) start lattice under pressure at
    /// this h/dp, in units of 1 / h^2 ([`crate::kernel::lattice_stability`]): below zero the
    /// lattice is unstable.
    pub lattice_lambda: f64,
    /// The growth rate [1/s] of that instability at the deepest start pressure, sigma =
    /// sqrt(2 p |lambda| / rho) / h (over sqrt(c) with gradient correction); `null` where
    /// the lattice is stable or the start pressure is nowhere above 0.
    pub shear_growth_rate: Option<f64>,
    /// The S0 that summation density divides the particle mass by (1 with continuity).
    pub mass_calibration: f64,
    /// Number of fluid particles at the start.
    pub fluid_particles: usize,
    /// Number of wall particles.
    pub wall_particles: usize,
    /// Rayon worker threads.
    pub threads: usize,
    /// The time integrator, `symplectic` or `verlet`.
    pub integrator: &'static str,
    /// Steps taken.
    pub steps: u64,
    /// Simulated time reached [s].
    pub simulated_time: f64,
    /// Wall-clock seconds of the time loop.
    pub wall_seconds: f64,
    /// Fluid particles (at the end) x steps / wall seconds.
    pub particle_steps_per_second: f64,
    /// The process's peak resident memory at the end of the run [bytes] (Linux's VmHWM;
    /// absent where the system does not say).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak_memory_bytes: Option<u64>,
    /// What the run was estimated to cost before it started.
    pub estimate: Estimate,
    /// Largest |M(t) + M_out(t) - M(0)| / M(0) over the samples, M_out the mass that has
    /// left through open faces.
    pub max_mass_error: f64,
    /// Largest fluid speed at the end [m/s].
    pub max_speed: f64,
    /// Largest distance any fluid particle got beyond a closed wall face or into a solid [m];
    /// negative when every particle stayed out of the walls.
    pub max_wall_penetration: f64,
    /// Its particle, wall, time and place.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wall_penetration: Option<Penetration>,
    /// The fluid that left through open faces: particles and mass.
    pub outflow: Outflow,
    /// Per pressure probe, wave gauge and particle probe, how many samples found it dry (a
    /// dry gauge reads the floor, 0; a particle probe is dry, reading 0, once its particle
    /// has left through an open face).
    pub dry_samples: BTreeMap<String, usize>,
    /// How the run ended.
    pub status: Status,
    /// What went wrong, when something did.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failure: Option<BlowUp>,
    /// The output error, when one stopped the run.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub output_error: Option<String>,
}

/// Runs `case` to its end time (or until `stop` is set), sampling into `observer`.
pub fn run(case: &Case, observer: &mut dyn Observer, stop: &AtomicBool) -> RunReport {
    run_from(case, observer, stop, None).expect("a fresh run restores nothing")
}

/// Runs `case` from `resume` (a checkpoint of this case), or from its start; fails only when
/// the checkpoint's state does not fit the case.
pub fn run_from(
    case: &Case,
    observer: &mut dyn Observer,
    stop: &AtomicBool,
    resume: Option<&Checkpoint>,
) -> Result<RunReport, String> {
    let mut running = start(case, observer, resume)?;
    running.advance(case.end_time, observer, stop);
    Ok(running.report())
}

/// The particles of a run as flat arrays, fluid first: `dim` components per particle for
/// positions and velocities.
#[derive(Clone, Copy, Debug)]
pub struct ParticleArrays<'a> {
    /// 2 or 3.
    pub dim: usize,
    /// Number of fluid particles (they come first).
    pub n_fluid: usize,
    /// Positions [m], `dim` per particle.
    pub pos: &'a [f64],
    /// Velocities [m/s], `dim` per particle.
    pub vel: &'a [f64],
    /// Densities [kg/m^3].
    pub rho: &'a [f64],
    /// Pressures [Pa].
    pub p: &'a [f64],
    /// Masses [kg].
    pub mass: &'a [f64],
    /// Ids: a particle's index at the start, kept while others leave through open faces.
    pub id: &'a [u32],
}

/// A run under way, advanced in pieces: what [`run_from`] drives to the end in one piece and
/// a script drives step by step. Its series rows, frames and checkpoints go to the observer
/// given to each [`Running::advance`].
pub trait Running: Send + Sync {
    /// Steps until the time reaches `until` (at most the end time), the run ends, or `stop` is
    /// set (checked before each step; the run can then go on). Steps land exactly on the
    /// case's output times only, so that a run advanced in pieces takes the same steps as
    /// one advanced at once; it stops at the first step that reaches `until`. False when
    /// `stop` ended it early.
    fn advance(&mut self, until: f64, observer: &mut dyn Observer, stop: &AtomicBool) -> bool;
    /// Simulated time [s]; negative while settling.
    fn time(&self) -> f64;
    /// Steps taken.
    fn steps(&self) -> u64;
    /// Every particle now. The arrays are allocated when the run starts and stay in place
    /// while it goes (a step writes into them, and fluid leaving through an open face
    /// shrinks them within their allocation), so that a view of them stays valid memory; its
    /// length is that of the step it was taken after.
    fn particles(&self) -> ParticleArrays<'_>;
    /// The fluid that has left through open faces so far.
    fn outflow(&self) -> Outflow;
    /// How the run ended, or `None` while it can go on: [`Status::Ok`] at the end time.
    fn ended(&self) -> Option<Status>;
    /// What the run did so far: the content of summary.json; [`Status::Interrupted`] before
    /// it ended.
    fn report(&self) -> RunReport;
}

/// Starts `case` from `resume` (a checkpoint of this case), or from its start, where the
/// first series row and frame go to `observer`; fails only when the checkpoint's state does
/// not fit the case. The simulation is monomorphised for the case's dimension and kernel.
pub fn start(
    case: &Case,
    observer: &mut dyn Observer,
    resume: Option<&Checkpoint>,
) -> Result<Box<dyn Running>, String> {
    match case.dim {
        2 => case.kernel.visit_in(
            2,
            Starter::<2> {
                case,
                observer,
                resume,
            },
        ),
        _ => case.kernel.visit_in(
            3,
            Starter::<3> {
                case,
                observer,
                resume,
            },
        ),
    }
}

/// The warning of a start lattice that is unstable under pressure: a warning where the case
/// starts from still water, which the instability sets moving; a note otherwise (a dam break's
/// column is not meant to stay still).
fn warn_unstable_lattice(case: &Case, lambda: f64, sigma: f64) {
    let text = format!(
        "{} at h/dp = {}: the square start lattice is unstable under pressure (lambda = {lambda:.4}); \
         in still water its rows slide past each other, with an e-folding time of {:.0} ms at the \
         deepest start pressure; `sphlab kernels --h-over-dp {}` lists the kernels that hold",
        case.kernel.label(),
        case.h_over_dp,
        1e3 / sigma,
        case.h_over_dp
    );
    if case.starts_still() {
        tracing::warn!("{text}");
    } else {
        tracing::info!("{text}");
    }
}

/// The warning of walls that move faster than a tenth of the sound speed: weakly compressible
/// SPH holds density variations near 1 % only for flow below 0.1 c0, and walls that fast drive
/// the water at their speed.
fn warn_fast_walls(speed: f64, c0: f64) {
    if speed > 0.1 * c0 {
        tracing::warn!(
            "the moving walls reach {speed:.3} m/s, {:.2} c0 (c0 = {c0:.3} m/s): weakly compressible SPH wants the flow below 0.1 c0; raise fluid.coef_sound or give fluid.c0",
            speed / c0
        );
    }
}

struct Starter<'a, const D: usize> {
    case: &'a Case,
    observer: &'a mut dyn Observer,
    resume: Option<&'a Checkpoint>,
}

impl<const D: usize> ShapeVisitor for Starter<'_, D> {
    type Output = Result<Box<dyn Running>, String>;

    fn visit<S: Shape + Normalised>(self, shape: S) -> Self::Output {
        let Starter {
            case,
            observer,
            resume,
        } = self;
        let estimate = Estimate::of(case, resident_bytes(), observer.held_bytes());
        let mut sim = Simulation::<D, S>::new(case, shape);
        if let (Some(sigma), None) = (sim.shear_growth_rate(), resume) {
            warn_unstable_lattice(case, sim.lattice_stability().lambda, sigma);
        }
        if let Some(swept) = &case.tank.swept {
            warn_fast_walls(swept.speed, sim.c0());
        }
        let mut schedule = Schedule::of(case, case.output.vtk || observer.wants_frames());
        let mut tally = Tally {
            dry: vec![0; case.probes.len()],
            mass0: None,
            max_mass_error: 0.0,
        };
        let mut earlier_wall_seconds = 0.0;
        if let Some(cp) = resume {
            sim.restore(&cp.sim)?;
            let r = &cp.run;
            if r.tally.dry.len() != tally.dry.len() {
                return Err(format!(
                    "it counts {} probes, this case has {}",
                    r.tally.dry.len(),
                    tally.dry.len()
                ));
            }
            schedule.resume_at(sim.time());
            tally.clone_from(&r.tally);
            earlier_wall_seconds = r.wall_seconds;
        }
        let settling = sim.time() < 0.0;
        if settling {
            tracing::info!(
                "settling for {} s before t = 0, the velocities damped at {} /s",
                -sim.time(),
                case.settle.map_or(0.0, |s| s.damping)
            );
        }
        let mut running = Loop {
            case: case.clone(),
            sim,
            schedule,
            tally,
            estimate,
            resumed_wall_seconds: earlier_wall_seconds,
            wall_seconds: 0.0,
            settling,
            failure: None,
            output_error: None,
        };
        if resume.is_none() {
            let began = Instant::now();
            running.output_error = running.observe(observer).err();
            running.wall_seconds = began.elapsed().as_secs_f64();
        }
        Ok(Box::new(running))
    }
}

/// The state of a run under way besides the simulation: when to measure, what it measured,
/// and how it ended.
struct Loop<const D: usize, S: Shape> {
    case: Case,
    sim: Simulation<D, S>,
    schedule: Schedule,
    tally: Tally,
    estimate: Estimate,
    /// Wall-clock seconds of the run a checkpoint continues.
    resumed_wall_seconds: f64,
    /// Wall-clock seconds of the loop in this process: the first observation and every
    /// advance.
    wall_seconds: f64,
    settling: bool,
    failure: Option<BlowUp>,
    output_error: Option<std::io::Error>,
}

impl<const D: usize, S: Shape + Normalised> Loop<D, S> {
    /// Takes the series row and frame due now, if any.
    fn observe(&mut self, observer: &mut dyn Observer) -> std::io::Result<()> {
        let sim = &self.sim;
        let (sample, role) = self.schedule.due(sim.time());
        if sample {
            let sample = sim.sample();
            let tally = &mut self.tally;
            for (count, &d) in tally.dry.iter_mut().zip(&sample.dry) {
                *count += u64::from(d);
            }
            // The mass in the run and the mass that left through open faces.
            let mass = sample.mass + sim.outflow().mass;
            let m0 = *tally.mass0.get_or_insert(mass);
            tally.max_mass_error = tally.max_mass_error.max(((mass - m0) / m0).abs());
            observer.sample(&sample)?;
        }
        if role != FrameRole::default() {
            observer.frame(&Frame::of(sim.time(), sim.particles()), role)?;
        }
        Ok(())
    }

    /// One step towards the next output time, with what falls due after it.
    fn step(&mut self, observer: &mut dyn Observer, started: &Instant) {
        let eps = self.schedule.eps;
        let end = self.case.end_time;
        let target = self.schedule.target();
        if let Err(blow_up) = self.sim.step(target) {
            let (t, good) = self.sim.last_good();
            self.output_error = observer.last_good(&Frame::of(t, &good)).err();
            self.failure = Some(*blow_up);
            return;
        }
        let sim = &self.sim;
        if let (true, Some(speed)) = (self.settling, sim.settled_speed()) {
            self.settling = false;
            tracing::info!(
                "settled after {} steps: the fastest particle moved at {speed:.3e} m/s; t = 0 starts at rest",
                sim.steps()
            );
        }
        if sim.time() >= target - eps {
            self.output_error = self.observe(observer).err();
        }
        let sim = &self.sim;
        // No checkpoint after the step that lands on the end time: that step was clipped to
        // it, so a run extended from there would not repeat one made straight to a later end.
        let finished = sim.time() >= end - eps;
        if self.output_error.is_none() && !finished && self.schedule.checkpoint_due(sim.time()) {
            let checkpoint = Checkpoint {
                engine: ENGINE.to_string(),
                case: self.case.resolved_text(),
                sim: sim.state(),
                run: LoopState {
                    tally: self.tally.clone(),
                    wall_seconds: self.resumed_wall_seconds
                        + self.wall_seconds
                        + started.elapsed().as_secs_f64(),
                },
            };
            self.output_error = observer.checkpoint(&checkpoint).err();
        }
        observer.progress(&Progress {
            time: sim.time(),
            start: self.case.settle.map_or(0.0, |s| -s.duration),
            end,
            steps: sim.steps(),
            wall_seconds: self.wall_seconds + started.elapsed().as_secs_f64(),
        });
    }
}

impl<const D: usize, S: Shape + Normalised> Running for Loop<D, S> {
    fn advance(&mut self, until: f64, observer: &mut dyn Observer, stop: &AtomicBool) -> bool {
        let started = Instant::now();
        let until = until.min(self.case.end_time) - self.schedule.eps;
        let mut reached = true;
        while self.ended().is_none() && self.sim.time() < until {
            if stop.load(Ordering::Relaxed) {
                reached = false;
                break;
            }
            self.step(observer, &started);
        }
        self.wall_seconds += started.elapsed().as_secs_f64();
        reached
    }

    fn time(&self) -> f64 {
        self.sim.time()
    }

    fn steps(&self) -> u64 {
        self.sim.steps()
    }

    fn particles(&self) -> ParticleArrays<'_> {
        let pt = self.sim.particles();
        ParticleArrays {
            dim: D,
            n_fluid: pt.n_fluid,
            pos: bytemuck::cast_slice(&pt.pos),
            vel: bytemuck::cast_slice(&pt.vel),
            rho: &pt.rho,
            p: &pt.p,
            mass: &pt.mass,
            id: &pt.id,
        }
    }

    fn outflow(&self) -> Outflow {
        self.sim.outflow()
    }

    fn ended(&self) -> Option<Status> {
        if self.failure.is_some() {
            Some(Status::BlewUp)
        } else if self.output_error.is_some() {
            Some(Status::OutputFailed)
        } else if self.sim.time() >= self.case.end_time - self.schedule.eps {
            Some(Status::Ok)
        } else {
            None
        }
    }

    fn report(&self) -> RunReport {
        let (case, sim) = (&self.case, &self.sim);
        let pt = sim.particles();
        let lattice = sim.lattice();
        let wall_seconds = self.resumed_wall_seconds + self.wall_seconds;
        let fluid_particles = pt.n_fluid as u64 + sim.outflow().particles;
        RunReport {
            engine: ENGINE.to_string(),
            case: case.name.clone(),
            dim: D,
            kernel: case.kernel.label(),
            gradient_correction: case.gradient_correction,
            dp: case.dp,
            h_over_dp: case.h_over_dp,
            h: sim.h(),
            c0: sim.c0(),
            lattice_s0: lattice.s0,
            lattice_c: lattice.c,
            lattice_lambda: sim.lattice_stability().lambda,
            shear_growth_rate: sim.shear_growth_rate(),
            mass_calibration: sim.mass_calibration(),
            fluid_particles: fluid_particles as usize,
            wall_particles: pt.n_wall(),
            threads: rayon::current_num_threads(),
            integrator: case.physics.integrator.name(),
            steps: sim.steps(),
            simulated_time: sim.time(),
            wall_seconds,
            particle_steps_per_second: pt.n_fluid as f64 * sim.steps() as f64
                / wall_seconds.max(1e-9),
            peak_memory_bytes: peak_resident_bytes(),
            estimate: self.estimate,
            max_mass_error: self.tally.max_mass_error,
            max_speed: sim.max_speed(),
            max_wall_penetration: sim.max_wall_penetration(),
            wall_penetration: sim.penetration().cloned(),
            outflow: sim.outflow(),
            dry_samples: case
                .probes
                .iter()
                .zip(&self.tally.dry)
                .filter(|(p, _)| {
                    matches!(
                        p.kind,
                        ProbeKind::Pressure { .. }
                            | ProbeKind::Gauge { .. }
                            | ProbeKind::Particle { .. }
                    )
                })
                .map(|(p, &n)| (p.name.clone(), n as usize))
                .collect(),
            status: self.ended().unwrap_or(Status::Interrupted),
            failure: self.failure.clone(),
            output_error: self.output_error.as_ref().map(|e| e.to_string()),
        }
    }
}
