//! Checkpoint and restart: a run stopped after a checkpoint and resumed from it ends with
//! the same bits as the run that went straight through (series.csv, every VTK frame, the step
//! count), for both integrators and after settling (`time.settle`); only the newest two
//! checkpoints are kept.

#[allow(dead_code)] // each test binary uses part of the helpers
mod common;

use sphlab::case::Case;
use sphlab::output::{newest_checkpoint, run_in_dir, CHECKPOINT_DIR};
use sphlab::run::{Observer, Progress};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sphlab-restart-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn case(integrator: &str, settle: &str) -> Case {
    let choice = format!("physics.integrator={integrator}");
    let mut sets = vec![
        "resolution.dp=0.0028575",
        "time.end=0.06",
        "output.checkpoint_interval=0.015",
        &choice,
    ];
    if !settle.is_empty() {
        sets.push(settle);
    }
    common::load_case("dam_break_front", &sets)
}

/// Asks the run to stop once it has passed `at`.
struct StopAt<'a> {
    at: f64,
    stop: &'a AtomicBool,
}

impl Observer for StopAt<'_> {
    fn progress(&mut self, p: &Progress) {
        if p.time >= self.at {
            self.stop.store(true, Ordering::Relaxed);
        }
    }
}

struct Nothing;
impl Observer for Nothing {}

fn read(dir: &Path, file: &str) -> Vec<u8> {
    std::fs::read(dir.join(file)).unwrap_or_else(|e| panic!("{}: {e}", dir.join(file).display()))
}

#[test]
fn a_resumed_run_ends_bit_identical_to_an_uninterrupted_one() {
    for (integrator, settle) in [
        ("symplectic", ""),
        ("verlet", ""),
        ("verlet", "time.settle=0.01"),
    ] {
        let case = case(integrator, settle);
        let integrator = if settle.is_empty() {
            integrator.to_string()
        } else {
            format!("{integrator}-settled")
        };
        let straight = scratch(&format!("straight-{integrator}"));
        let never = AtomicBool::new(false);
        let full = run_in_dir(&case, &straight, &mut Nothing, &never, None).unwrap();

        let stopped = scratch(&format!("stopped-{integrator}"));
        let stop = AtomicBool::new(false);
        let first = run_in_dir(
            &case,
            &stopped,
            &mut StopAt {
                at: 0.05,
                stop: &stop,
            },
            &stop,
            None,
        )
        .unwrap();
        assert!(
            first.simulated_time < case.end_time,
            "{integrator}: the run was stopped"
        );
        let kept = std::fs::read_dir(stopped.join(CHECKPOINT_DIR))
            .unwrap()
            .count();
        assert_eq!(
            kept, 2,
            "{integrator}: checkpoints at 0.015, 0.03, 0.045: the newest two kept"
        );
        let (_, checkpoint) = newest_checkpoint(&stopped).unwrap();
        assert!(checkpoint.sim.time >= 0.045 && checkpoint.sim.time < first.simulated_time);
        let resumed_case = Case::parse(&checkpoint.case, "checkpoint", "case", &[]).unwrap();
        let resumed = run_in_dir(
            &resumed_case,
            &stopped,
            &mut Nothing,
            &never,
            Some(&checkpoint),
        )
        .unwrap();

        assert_eq!(resumed.steps, full.steps, "{integrator}");
        assert_eq!(
            resumed.simulated_time.to_bits(),
            full.simulated_time.to_bits()
        );
        assert_eq!(
            read(&stopped, "series.csv"),
            read(&straight, "series.csv"),
            "{integrator}: series.csv"
        );
        assert_eq!(
            read(&stopped, "particles.pvd"),
            read(&straight, "particles.pvd")
        );
        let frames: Vec<_> = std::fs::read_dir(straight.join("particles"))
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert!(frames.len() > 20, "{} frames", frames.len());
        for f in frames {
            let f = Path::new("particles").join(f);
            let f = f.to_str().unwrap();
            assert!(
                read(&stopped, f) == read(&straight, f),
                "{integrator}: {f} differs"
            );
        }
    }
}
