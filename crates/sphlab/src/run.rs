//! Running a case from start to end: the time loop, sampling at the output interval, and the
//! report that becomes summary.json.

use crate::case::Case;
use crate::kernel::{Normalised, Shape, ShapeVisitor};
use crate::probe::Sample;
use crate::simulation::{BlowUp, Simulation};
use serde::Serialize;
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// How far a run has got, for progress display.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    /// Simulated time [s].
    pub time: f64,
    /// End time [s].
    pub end: f64,
    /// Steps taken.
    pub steps: u64,
    /// Wall-clock seconds since the time loop started.
    pub wall_seconds: f64,
}

/// Receives what a run produces as it goes.
pub trait Observer {
    /// A row of measurements, at t = 0 and every output interval. An error stops the run.
    fn sample(&mut self, sample: &Sample) -> std::io::Result<()>;
    /// Called after every step.
    fn progress(&mut self, _progress: &Progress) {}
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
    /// The kernel's lattice sum S0 at this h/dp (METHOD.md).
    pub lattice_s0: f64,
    /// The kernel's lattice gradient consistency c at this h/dp; uncorrected still-tank
    /// pressure comes out as rho g h / c.
    pub lattice_c: f64,
    /// The S0 that summation density divides the particle mass by (1 with continuity).
    pub mass_calibration: f64,
    /// Number of fluid particles.
    pub fluid_particles: usize,
    /// Number of wall particles.
    pub wall_particles: usize,
    /// Rayon worker threads.
    pub threads: usize,
    /// Steps taken.
    pub steps: u64,
    /// Simulated time reached [s].
    pub simulated_time: f64,
    /// Wall-clock seconds of the time loop.
    pub wall_seconds: f64,
    /// Fluid particles x steps / wall seconds.
    pub particle_steps_per_second: f64,
    /// Largest |M(t) - M(0)| / M(0) over the samples.
    pub max_mass_error: f64,
    /// Largest fluid speed at the end [m/s].
    pub max_speed: f64,
    /// Largest distance any fluid particle got beyond a closed wall face [m]; negative when
    /// every particle stayed inside the tank.
    pub max_wall_penetration: f64,
    /// Per pressure probe, how many samples found it dry.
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
    match case.dim {
        2 => case.kernel.visit_in(
            2,
            Runner::<2> {
                case,
                observer,
                stop,
            },
        ),
        _ => case.kernel.visit_in(
            3,
            Runner::<3> {
                case,
                observer,
                stop,
            },
        ),
    }
}

struct Runner<'a, const D: usize> {
    case: &'a Case,
    observer: &'a mut dyn Observer,
    stop: &'a AtomicBool,
}

impl<const D: usize> ShapeVisitor for Runner<'_, D> {
    type Output = RunReport;

    fn visit<S: Shape + Normalised>(self, shape: S) -> RunReport {
        let Runner {
            case,
            observer,
            stop,
        } = self;
        let mut sim = Simulation::<D, S>::new(case, shape);
        let started = Instant::now();
        let interval = case.output_interval;
        let eps = 1e-9 * interval;
        let mut dry = vec![0usize; case.probes.len()];
        let mut mass0 = None;
        let mut max_mass_error: f64 = 0.0;
        let mut record = |sample: &Sample, observer: &mut dyn Observer| {
            for (count, &d) in dry.iter_mut().zip(&sample.dry) {
                *count += usize::from(d);
            }
            let m0 = *mass0.get_or_insert(sample.mass);
            max_mass_error = max_mass_error.max(((sample.mass - m0) / m0).abs());
            observer.sample(sample)
        };
        let mut status = Status::Ok;
        let mut failure = None;
        let mut output_error = record(&sim.sample(), observer).err();
        let mut outputs = 1u64;
        let mut next_output = interval;
        while output_error.is_none() && sim.time() < case.end_time - eps {
            if stop.load(Ordering::Relaxed) {
                status = Status::Interrupted;
                break;
            }
            let target = next_output.min(case.end_time);
            if let Err(blow_up) = sim.step(target) {
                status = Status::BlewUp;
                failure = Some(*blow_up);
                break;
            }
            if sim.time() >= target - eps {
                output_error = record(&sim.sample(), observer).err();
                outputs += 1;
                next_output = outputs as f64 * interval;
            }
            observer.progress(&Progress {
                time: sim.time(),
                end: case.end_time,
                steps: sim.steps(),
                wall_seconds: started.elapsed().as_secs_f64(),
            });
        }
        if output_error.is_some() {
            status = Status::OutputFailed;
        }
        let wall_seconds = started.elapsed().as_secs_f64();
        let pt = sim.particles();
        let lattice = sim.lattice();
        RunReport {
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
            mass_calibration: sim.mass_calibration(),
            fluid_particles: pt.n_fluid,
            wall_particles: pt.n_wall(),
            threads: rayon::current_num_threads(),
            steps: sim.steps(),
            simulated_time: sim.time(),
            wall_seconds,
            particle_steps_per_second: pt.n_fluid as f64 * sim.steps() as f64
                / wall_seconds.max(1e-9),
            max_mass_error,
            max_speed: sim.max_speed(),
            max_wall_penetration: sim.max_wall_penetration(),
            dry_samples: case
                .probes
                .iter()
                .zip(dry)
                .filter(|(p, _)| matches!(p.kind, crate::case::ProbeKind::Pressure { .. }))
                .map(|(p, n)| (p.name.clone(), n))
                .collect(),
            status,
            failure,
            output_error: output_error.map(|e| e.to_string()),
        }
    }
}
