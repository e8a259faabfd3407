//! `sphlab validate`: the seed study's three experiments and the kernel table for every kernel
//! docs/cases.md names, judged against its bars, written as `metrics.json` and `report.md` with
//! figures. Finished runs whose resolved case and engine match are reused, and an unfinished
//! one continues from its newest checkpoint, so an interrupted or extended validation does only
//! the missing work.

mod convergence;
mod judge;
mod matrix;
mod metrics;
mod profile;
mod report;
mod vortex;

use crate::progress::ProgressView;
use crate::run_cmd::stop_on_ctrl_c;
use crate::{EXIT_BAD_INPUT, EXIT_INTERRUPTED};
use anyhow::Context;
use judge::{Judged, RunData};
use matrix::{variants, CaseName, Variant, PROFILE_TIMES};
use profile::ProfileWriter;
use sphlab::case::{Case, Override};
use sphlab::checkpoint::Checkpoint;
use sphlab::output::{newest_checkpoint, ResumeError, CHECKPOINT_DIR};
use sphlab::run::{Fanout, Observer, Status};
use sphlab::ENGINE;
use sphlab_viz::run_with_pictures;
use sphlab_viz::table::Table;
use sphlab_viz::Presentation;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;
use vortex::DecayWriter;

/// h / dp of the kernel table: the seed cases' value.
const KERNEL_TABLE_H_OVER_DP: f64 = 1.3;

/// Exit code when a bar fails.
const EXIT_BARS_FAILED: u8 = 4;

/// Checkpoints a run writes over its simulated time, so that an interrupted validation loses
/// at most this share of each unfinished run.
const CHECKPOINTS_PER_RUN: f64 = 20.0;

/// What `sphlab validate` was asked.
#[derive(clap::Args)]
pub struct ValidateArgs {
    /// The coarse test resolutions (minutes instead of hours).
    #[arg(long)]
    pub quick: bool,
    /// Output folder (default: out/validation/, or out/validation-quick/ with --quick; the
    /// repository's committed report is made with --out validation).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// One case: hydrostatic, dam_break_pressure, dam_break_front, kernels, dam_break_soak,
    /// analytic, wavemaker, taylor_green or spheric_test2.
    #[arg(long, value_name = "CASE")]
    pub only: Option<String>,
    /// Runs at a time, sharing the cores.
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Only these runs of the cases, by their folder name (e.g. wendland_c2, quintic_spline_kgc,
    /// wendland_c2_h200); repeatable. The bars are those of the runs made.
    #[arg(long = "variant", value_name = "SLUG")]
    pub variants: Vec<String>,
    /// The folder of the seed case files (default: the built-in ones).
    #[arg(long, value_name = "DIR")]
    pub cases: Option<PathBuf>,
    /// Rerun every case, even those whose finished runs match.
    #[arg(long)]
    pub fresh: bool,
}

/// A run to make or reuse.
struct Job {
    variant: Variant,
    case: Case,
    look: Presentation,
    dir: PathBuf,
}

impl Job {
    /// True when `dir` holds a finished run of exactly this case by this engine.
    fn reusable(&self) -> bool {
        let resolved = self.case.resolved_text();
        let same_case =
            std::fs::read_to_string(self.dir.join("case.toml")).is_ok_and(|text| text == resolved);
        let summary: Option<serde_json::Value> =
            std::fs::read_to_string(self.dir.join("summary.json"))
                .ok()
                .and_then(|text| serde_json::from_str(&text).ok());
        let finished = summary.as_ref().is_some_and(|s| {
            s["engine"] == ENGINE
                && match s["status"].as_str() {
                    Some("ok") => self.has_profiles(),
                    Some("blew_up") => true,
                    _ => false,
                }
        });
        same_case && finished && self.dir.join("series.csv").is_file()
    }

    /// True unless its case compares profiles or a decay and one is missing.
    fn has_profiles(&self) -> bool {
        match self.variant.case {
            CaseName::Analytic => PROFILE_TIMES
                .iter()
                .all(|&t| profile::path(&self.dir, t).is_file()),
            CaseName::TaylorGreen => vortex::read(&self.dir).is_some_and(|rows| {
                vortex::complete(&rows, self.case.end_time, self.case.output.frame_interval)
            }),
            _ => true,
        }
    }

    /// The newest checkpoint in `dir` of exactly this case by this engine: where an unfinished
    /// run continues. Any other checkpoint (another case, another engine, a damaged file) is
    /// passed over and the run starts again.
    fn resume_point(&self) -> Option<Checkpoint> {
        match newest_checkpoint(&self.dir) {
            Ok((_, cp)) if cp.case == self.case.resolved_text() => Some(cp),
            Ok((file, _)) => {
                tracing::info!("{}: of another case; starting again", file.display());
                None
            }
            Err(ResumeError::None(_)) => None,
            Err(e) => {
                tracing::info!("{e}; starting again");
                None
            }
        }
    }

    /// Makes the run, from its resume point unless `fresh`, and drops its checkpoints once it
    /// has finished; returns its report and the time it continued from.
    fn make(
        &self,
        fresh: bool,
        stop: &AtomicBool,
    ) -> anyhow::Result<(sphlab::run::RunReport, Option<f64>)> {
        let checkpoints = self.dir.join(CHECKPOINT_DIR);
        let mut resume = if fresh { None } else { self.resume_point() };
        let vortices = (self.variant.case == CaseName::TaylorGreen)
            .then(|| self.case.blocks.iter().find_map(|b| b.flow.vortices()))
            .flatten();
        let mut decay_rows = vortex::read(&self.dir).unwrap_or_default();
        if vortices.is_some() && decay_rows.first().is_none_or(|r| r.t != 0.0) {
            // The decay file is written from t = 0, before any checkpoint: without its start
            // the run's record cannot be whole.
            resume = None;
        }
        if resume.is_none() {
            decay_rows.clear();
        }
        let profiles = self.dir.join(profile::FOLDER);
        for old in [&checkpoints, &profiles] {
            // A run made again from the start leaves nothing of the one before it.
            if resume.is_none() && old.exists() {
                std::fs::remove_dir_all(old)
                    .with_context(|| format!("removing {}", old.display()))?;
            }
        }
        let decay_file = self.dir.join(vortex::FILE);
        if resume.is_none() && decay_file.exists() {
            std::fs::remove_file(&decay_file)
                .with_context(|| format!("removing {}", decay_file.display()))?;
        }
        let mut quiet = ProgressView::Quiet;
        let mut profiles = ProfileWriter {
            dir: self.dir.clone(),
            dp: self.case.dp,
            width: self.case.tank.size[1],
        };
        let mut decay =
            vortices.map(|v| DecayWriter::new(self.dir.clone(), v, self.case.fluid.nu, decay_rows));
        let mut observers: Vec<&mut dyn Observer> = vec![&mut quiet];
        if self.variant.case == CaseName::Analytic {
            observers.push(&mut profiles);
        }
        if let Some(decay) = &mut decay {
            observers.push(decay);
        }
        let (report, _) = run_with_pictures(
            &self.case,
            &self.look,
            &self.dir,
            &mut Fanout(observers),
            stop,
            resume.as_ref(),
        )?;
        if matches!(report.status, Status::Ok | Status::BlewUp) {
            std::fs::remove_dir_all(&checkpoints)
                .with_context(|| format!("removing {}", checkpoints.display()))?;
        }
        Ok((report, resume.map(|cp| cp.sim.time)))
    }

    /// The run's work, up to a constant: fluid particles times steps times pairs per
    /// particle, N steps (support h / dp)^D, with the engine's floor on the steps.
    fn cost(&self) -> f64 {
        let c = &self.case;
        let reach = c.kernel.support() * c.h_over_dp;
        let steps = sphlab::estimate::Estimate::of(c, 0, 0).steps as f64;
        c.fluid_particles() * steps * reach.powi(c.dim as i32)
    }

    fn load(&self) -> anyhow::Result<RunData> {
        let summary = std::fs::read_to_string(self.dir.join("summary.json"))
            .with_context(|| format!("reading {}", self.dir.join("summary.json").display()))?;
        let profiles = match self.variant.case {
            CaseName::Analytic => PROFILE_TIMES
                .iter()
                .filter_map(|&t| Some((t, profile::read(&self.dir, t)?)))
                .collect(),
            _ => Vec::new(),
        };
        Ok(RunData {
            profiles,
            decay: vortex::read(&self.dir).unwrap_or_default(),
            variant: self.variant.clone(),
            case: self.case.clone(),
            look: self.look.clone(),
            summary: serde_json::from_str(&summary)?,
            series: Table::read(&self.dir.join("series.csv"))?,
            dir: self.dir.clone(),
        })
    }
}

/// Runs the validation; `Ok` carries the exit code (0 all bars hold, 4 some fail, 130
/// interrupted, 2 bad arguments).
pub fn validate(args: ValidateArgs) -> anyhow::Result<ExitCode> {
    let cases: Vec<CaseName> = match &args.only {
        Some(name) => match CaseName::parse(name) {
            Some(c) => vec![c],
            None => {
                eprintln!(
                    "error: --only {name}: unknown case; allowed: {}",
                    CaseName::ALL.map(CaseName::name).join(", ")
                );
                return Ok(ExitCode::from(EXIT_BAD_INPUT));
            }
        },
        None => CaseName::ALL.to_vec(),
    };
    if args.jobs == 0 {
        eprintln!("error: --jobs must be at least 1");
        return Ok(ExitCode::from(EXIT_BAD_INPUT));
    }
    let out = args.out.clone().unwrap_or_else(|| {
        PathBuf::from(if args.quick {
            "out/validation-quick"
        } else {
            "out/validation"
        })
    });
    let mut matrix: Vec<(CaseName, Vec<Variant>)> = cases
        .iter()
        .map(|&case| (case, variants(case, args.quick)))
        .collect();
    if !args.variants.is_empty() {
        let known: Vec<&str> = matrix
            .iter()
            .flat_map(|(_, vs)| vs.iter().map(|v| v.slug.as_str()))
            .collect();
        if let Some(unknown) = args.variants.iter().find(|v| !known.contains(&v.as_str())) {
            eprintln!(
                "error: --variant {unknown}: no such run{}; allowed: {}",
                if args.quick { " with --quick" } else { "" },
                known.join(", ")
            );
            return Ok(ExitCode::from(EXIT_BAD_INPUT));
        }
        for (_, vs) in &mut matrix {
            vs.retain(|v| args.variants.contains(&v.slug));
        }
        matrix.retain(|(case, vs)| !vs.is_empty() || *case == CaseName::Kernels);
    }
    let cases: Vec<CaseName> = matrix.iter().map(|(case, _)| *case).collect();
    let started = Instant::now();
    let mut jobs = Vec::new();
    if cases.iter().any(|&c| c != CaseName::Kernels) {
        let dir = crate::builtin::cases_dir(args.cases.clone(), &out.join("runs").join("inputs"))?;
        for (case, vs) in matrix {
            for variant in vs {
                let overrides = variant
                    .sets
                    .iter()
                    .map(|s| Override::parse(s))
                    .collect::<Result<Vec<_>, _>>()?;
                let file = dir.join(format!("{}.toml", variant.file()));
                let mut loaded = checkpointed(&file, overrides)
                    .with_context(|| format!("the {} variant {}", case, variant.slug))?;
                let look = Presentation::resolve(&mut loaded)
                    .with_context(|| format!("the {} variant {}", case, variant.slug))?;
                jobs.push(Job {
                    dir: out.join("runs").join(case.name()).join(&variant.slug),
                    variant,
                    case: loaded,
                    look,
                });
            }
        }
    }
    // Largest first, so that no core waits at the end for one long run.
    let mut pending: Vec<&Job> = jobs
        .iter()
        .filter(|j| args.fresh || !j.reusable())
        .collect();
    pending.sort_by(|a, b| b.cost().total_cmp(&a.cost()));
    tracing::info!(
        "validate{}: {} runs ({} to make, {} reused) into {}",
        if args.quick { " --quick" } else { "" },
        jobs.len(),
        pending.len(),
        jobs.len() - pending.len(),
        out.display()
    );
    let stop = stop_on_ctrl_c()?;
    run_all(&pending, args.jobs, args.fresh, &stop)?;
    if stop.load(Ordering::Relaxed) {
        eprintln!(
            "interrupted; finished runs are kept in {} and reused next time, unfinished ones continue from their checkpoints",
            out.join("runs").display()
        );
        return Ok(ExitCode::from(EXIT_INTERRUPTED));
    }
    let mut groups: Vec<(CaseName, Vec<RunData>)> = Vec::new();
    for &case in &cases {
        let runs = jobs
            .iter()
            .filter(|j| j.variant.case == case)
            .map(Job::load)
            .collect::<anyhow::Result<Vec<_>>>()?;
        groups.push((case, runs));
    }
    let judged: Vec<Judged> = groups
        .iter()
        .map(|(case, runs)| match case {
            CaseName::Hydrostatic => judge::hydrostatic(runs),
            CaseName::DamBreakPressure => judge::dam_break_pressure(runs),
            CaseName::DamBreakFront => judge::dam_break_front(runs),
            CaseName::DamBreakSoak => judge::dam_break_soak(runs),
            CaseName::Kernels => judge::kernels(KERNEL_TABLE_H_OVER_DP),
            CaseName::Analytic => judge::analytic(runs),
            CaseName::Wavemaker => judge::wavemaker(runs),
            CaseName::TaylorGreen => judge::taylor_green(runs),
            CaseName::SphericTest2 => judge::spheric_test2(runs),
        })
        .collect();
    let failures = judge::failures(&judged);
    report::write(&report::Inputs {
        out: &out,
        quick: args.quick,
        judged: &judged,
        groups: &groups,
        failures: &failures,
        wall_seconds: started.elapsed().as_secs_f64(),
        made: pending.len(),
    })?;
    tracing::info!(
        "wrote {} and {} in {:.0} s",
        out.join("report.md").display(),
        out.join("metrics.json").display(),
        started.elapsed().as_secs_f64()
    );
    if failures.is_empty() {
        tracing::info!("every bar holds");
        Ok(ExitCode::SUCCESS)
    } else {
        eprintln!("{} bars fail:", failures.len());
        for f in &failures {
            eprintln!("  {f}");
        }
        Ok(ExitCode::from(EXIT_BARS_FAILED))
    }
}

/// The case `file` with `overrides`, writing [`CHECKPOINTS_PER_RUN`] checkpoints over its
/// simulated time.
fn checkpointed(file: &std::path::Path, mut overrides: Vec<Override>) -> anyhow::Result<Case> {
    let end = Case::load(file, &overrides)?.end_time;
    overrides.push(Override::parse(&format!(
        "output.checkpoint_interval={}",
        end / CHECKPOINTS_PER_RUN
    ))?);
    Ok(Case::load(file, &overrides)?)
}

/// Makes `pending` runs, `jobs` at a time, each with its share of the cores, from their
/// checkpoints unless `fresh`.
fn run_all(pending: &[&Job], jobs: usize, fresh: bool, stop: &AtomicBool) -> anyhow::Result<()> {
    let next = AtomicUsize::new(0);
    let errors = Mutex::new(Vec::new());
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    let threads = (cores / jobs).max(1);
    let total = pending.len();
    std::thread::scope(|scope| {
        for _ in 0..jobs.min(total) {
            scope.spawn(|| {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .expect("a thread pool");
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    if k >= total || stop.load(Ordering::Relaxed) {
                        break;
                    }
                    let job = pending[k];
                    let name = format!("{}/{}", job.variant.case, job.variant.slug);
                    tracing::info!("[{}/{total}] {name}: running", k + 1);
                    let began = Instant::now();
                    match pool.install(|| job.make(fresh, stop)) {
                        Ok((report, from)) => tracing::info!(
                            "[{}/{total}] {name}: {:?} after {} steps in {:.0} s{}",
                            k + 1,
                            report.status,
                            report.steps,
                            began.elapsed().as_secs_f64(),
                            from.map_or(String::new(), |t| format!(", continued from t = {t} s"))
                        ),
                        Err(e) => errors
                            .lock()
                            .expect("no poisoned lock")
                            .push(format!("{name}: {e:#}")),
                    }
                }
            });
        }
    });
    let errors = errors.into_inner().expect("no poisoned lock");
    if errors.is_empty() {
        Ok(())
    } else {
        anyhow::bail!("runs failed to write their outputs: {}", errors.join("; "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use sphlab::run::Observer;

    /// The full validation's run `slug` of `case`, with `extra` settings, made in `dir`.
    fn job_in(case: CaseName, slug: &str, extra: &[&str], dir: PathBuf) -> Job {
        let variant = variants(case, false)
            .into_iter()
            .find(|v| v.slug == slug)
            .unwrap();
        let overrides: Vec<Override> = variant
            .sets
            .iter()
            .map(String::as_str)
            .chain(extra.iter().copied())
            .map(|s| Override::parse(s).unwrap())
            .collect();
        let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(format!("../../cases/{}.toml", variant.file()));
        let mut case = checkpointed(&file, overrides).unwrap();
        let look = Presentation::resolve(&mut case).unwrap();
        Job {
            variant,
            case,
            look,
            dir,
        }
    }

    fn job(case: CaseName, slug: &str) -> Job {
        job_in(case, slug, &[], PathBuf::new())
    }

    /// Stops the run it watches at its first checkpoint, as a killed validation would.
    struct StopAtCheckpoint<'a>(&'a AtomicBool);

    impl Observer for StopAtCheckpoint<'_> {
        fn checkpoint(&mut self, _: &Checkpoint) -> std::io::Result<()> {
            self.0.store(true, Ordering::Relaxed);
            Ok(())
        }
    }

    /// A run stopped at a checkpoint and made again continues from it, to the same bits as a
    /// run made in one go, and keeps no checkpoints once finished; a checkpoint of another
    /// case is passed over.
    #[test]
    fn an_interrupted_run_continues_from_its_checkpoint_to_the_same_series() {
        let root =
            std::env::temp_dir().join(format!("sphlab-validate-resume-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        let short = ["time.end=0.04", "output.plots=false", "output.snapshots=[]"];
        let front = CaseName::DamBreakFront;
        let whole = job_in(front, "wendland_c2_a20", &short, root.join("whole"));
        let parts = job_in(front, "wendland_c2_a20", &short, root.join("parts"));
        let never = AtomicBool::new(false);
        assert_eq!(whole.make(false, &never).unwrap().1, None);
        assert!(!whole.dir.join(CHECKPOINT_DIR).exists());

        let stop = AtomicBool::new(false);
        let (report, _) = run_with_pictures(
            &parts.case,
            &parts.look,
            &parts.dir,
            &mut StopAtCheckpoint(&stop),
            &stop,
            None,
        )
        .unwrap();
        assert_eq!(report.status, Status::Interrupted);
        assert!(!parts.reusable());
        let at = parts
            .resume_point()
            .expect("a checkpoint to continue from")
            .sim
            .time;
        assert!(at > 0.0 && at < 0.04, "{at}");
        let other = job_in(
            front,
            "wendland_c2_a20",
            &["time.end=0.05"],
            parts.dir.clone(),
        );
        assert!(other.resume_point().is_none());

        let (report, from) = parts.make(false, &never).unwrap();
        assert_eq!((report.status, from), (Status::Ok, Some(at)));
        assert!(parts.reusable());
        assert!(!parts.dir.join(CHECKPOINT_DIR).exists());
        let series = |j: &Job| std::fs::read(j.dir.join("series.csv")).unwrap();
        assert_eq!(series(&whole), series(&parts));
        std::fs::remove_dir_all(&root).unwrap();
    }

    /// Halving dp in 2D makes four times the particles and twice the steps; the Gaussian's
    /// support of 3 h has (3 / 2)^2 times Wendland C2's pairs.
    #[test]
    fn the_cost_that_orders_the_runs_scales_as_particles_times_steps_times_pairs() {
        let p = CaseName::DamBreakPressure;
        let ratio = job(p, "wendland_c2_h200").cost() / job(p, "wendland_c2").cost();
        // The step estimate is rounded up to whole steps.
        assert!((ratio / 8.0 - 1.0).abs() < 1e-4, "{ratio}");
        let ratio = job(p, "gaussian").cost() / job(p, "wendland_c2").cost();
        assert!((ratio - 2.25).abs() < 1e-9, "{ratio}");
    }
}
