//! The `sphlab` command: parses arguments, loads a case, shows progress and calls the library.

use anyhow::Context;
use clap::{Parser, Subcommand};
use sphlab::case::{Case, CaseError, Override};
use sphlab::output::run_to_dir;
use sphlab::run::{Progress, Status};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::AtomicBool;

/// Exit code for bad input: the case file, an override or an argument.
const EXIT_BAD_INPUT: u8 = 2;
/// Exit code for a run that blew up.
const EXIT_BLEW_UP: u8 = 3;

#[derive(Parser)]
#[command(
    name = "sphlab",
    version,
    about = "SPH for free-surface water flows, with swappable, measured kernels"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate a case file and write series.csv, summary.json and case.toml.
    Run {
        /// The case file (TOML), e.g. cases/dam_break_front.toml.
        case: PathBuf,
        /// Output folder (default: out/<case name>/).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Override a case key by its dotted path, e.g. --set kernel.kappa=6 (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
        /// No progress output.
        #[arg(long)]
        quiet: bool,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    tracing_subscriber::fmt()
        .with_writer(std::io::stderr)
        .with_ansi(std::io::stderr().is_terminal())
        .with_target(false)
        .init();
    match cli.command {
        Command::Run {
            case,
            out,
            set,
            threads,
            quiet,
        } => match run(case, out, &set, threads, quiet) {
            Ok(code) => code,
            Err(e) => {
                eprintln!("error: {e:#}");
                ExitCode::FAILURE
            }
        },
    }
}

fn bad_input(e: &CaseError) -> ExitCode {
    eprintln!("error: {e}");
    ExitCode::from(EXIT_BAD_INPUT)
}

fn run(
    path: PathBuf,
    out: Option<PathBuf>,
    set: &[String],
    threads: Option<usize>,
    quiet: bool,
) -> anyhow::Result<ExitCode> {
    let overrides = match set
        .iter()
        .map(|s| Override::parse(s))
        .collect::<Result<Vec<_>, _>>()
    {
        Ok(o) => o,
        Err(e) => return Ok(bad_input(&e)),
    };
    let case = match Case::load(&path, &overrides) {
        Ok(case) => case,
        Err(e) => return Ok(bad_input(&e)),
    };
    if threads == Some(0) {
        eprintln!("error: --threads must be at least 1");
        return Ok(ExitCode::from(EXIT_BAD_INPUT));
    }
    if let Some(n) = threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .context("starting the thread pool")?;
    }
    let dir = out.unwrap_or_else(|| PathBuf::from("out").join(&case.name));
    if !quiet {
        tracing::info!(
            "{}: {}D, kernel {}, dp = {} m, to t = {} s, into {}",
            case.name,
            case.dim,
            case.kernel.label(),
            case.dp,
            case.end_time,
            dir.display()
        );
    }
    let mut next_tenth = 1;
    let mut progress = |p: &Progress| {
        if quiet {
            return;
        }
        while p.time >= p.end * next_tenth as f64 / 10.0 - 1e-12 && next_tenth <= 10 {
            tracing::info!(
                "t = {:.4} s ({}%), {} steps, {:.1} s",
                p.time,
                next_tenth * 10,
                p.steps,
                p.wall_seconds
            );
            next_tenth += 1;
        }
    };
    let stop = AtomicBool::new(false);
    let report = run_to_dir(&case, &dir, &mut progress, &stop)?;
    match report.status {
        Status::Ok => {
            if !quiet {
                tracing::info!(
                    "done: {} fluid particles, {} steps in {:.1} s ({:.3e} particle-steps/s); outputs in {}",
                    report.fluid_particles,
                    report.steps,
                    report.wall_seconds,
                    report.particle_steps_per_second,
                    dir.display()
                );
            }
            Ok(ExitCode::SUCCESS)
        }
        Status::BlewUp => {
            let message = report.failure.as_ref().map_or("", |f| f.message.as_str());
            eprintln!("error: the run blew up: {message}; series.csv keeps the rows up to then, summary.json has the details");
            Ok(ExitCode::from(EXIT_BLEW_UP))
        }
        Status::Interrupted => Ok(ExitCode::from(130)),
        Status::OutputFailed => {
            eprintln!(
                "error: writing outputs failed: {}",
                report.output_error.unwrap_or_default()
            );
            Ok(ExitCode::FAILURE)
        }
    }
}
