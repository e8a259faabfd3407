//! Running a seed case with overrides and keeping every sample, for the physics tests.

use sphlab::case::{Case, Override};
use sphlab::frame::{Frame, FrameRole};
use sphlab::probe::Sample;
use sphlab::run::{run, Observer, RunReport, Status};
use std::path::Path;
use std::sync::atomic::AtomicBool;

/// An observer that keeps every sample and the largest speed of every frame.
#[derive(Default)]
pub struct Keep {
    samples: Vec<Sample>,
    frame_speeds: Vec<(f64, f64)>,
}

impl Keep {
    /// The samples so far.
    pub fn samples(&self) -> &[Sample] {
        &self.samples
    }
}

impl Observer for Keep {
    fn sample(&mut self, sample: &Sample) -> std::io::Result<()> {
        self.samples.push(sample.clone());
        Ok(())
    }

    fn frame(&mut self, frame: &Frame, _role: FrameRole) -> std::io::Result<()> {
        let fastest = frame.vel[..frame.n_fluid]
            .iter()
            .map(|v| v.iter().map(|c| c * c).sum::<f64>().sqrt())
            .fold(0.0, f64::max);
        self.frame_speeds.push((frame.t, fastest));
        Ok(())
    }
}

/// A finished run: its report and its samples.
pub struct Run {
    pub case: Case,
    pub report: RunReport,
    pub samples: Vec<Sample>,
    /// (t, the largest fluid speed) at every frame (`output.frame_interval`, snapshots).
    pub frame_speeds: Vec<(f64, f64)>,
}

impl Run {
    /// The series of probe `name`.
    pub fn series(&self, name: &str) -> Vec<(f64, f64)> {
        let k = self
            .case
            .probes
            .iter()
            .position(|p| p.name == name)
            .unwrap_or_else(|| panic!("no probe {name}"));
        self.samples.iter().map(|s| (s.t, s.values[k])).collect()
    }

    /// Mean of probe `name` over samples with t in [from, to].
    pub fn mean(&self, name: &str, from: f64, to: f64) -> f64 {
        let values: Vec<f64> = self
            .series(name)
            .into_iter()
            .filter(|&(t, _)| t >= from - 1e-9 && t <= to + 1e-9)
            .map(|(_, v)| v)
            .collect();
        assert!(!values.is_empty(), "no samples of {name} in [{from}, {to}]");
        values.iter().sum::<f64>() / values.len() as f64
    }
}

/// The path of `cases/<name>.toml`.
pub fn case_path(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../cases/{name}.toml"))
}

/// `cases/<name>.toml` with `sets` (`--set` overrides) applied; panics on bad input.
pub fn load_case(name: &str, sets: &[&str]) -> Case {
    let path = case_path(name);
    let overrides: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    Case::load(&path, &overrides).unwrap_or_else(|e| panic!("{e}"))
}

/// `f` on a pool of one thread of its own: the tests of a binary run side by side, one core
/// each, and the run's parallel loops run inline instead of being handed to a shared pool.
pub fn on_one_thread<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a thread pool")
        .install(f)
}

/// Runs `cases/<name>.toml` with `sets` applied, on one thread; panics unless it finishes.
pub fn run_case(name: &str, sets: &[&str]) -> Run {
    let case = load_case(name, sets);
    let mut keep = Keep::default();
    let report = on_one_thread(|| run(&case, &mut keep, &AtomicBool::new(false)));
    assert_eq!(
        report.status,
        Status::Ok,
        "{name} {sets:?}: {:?}",
        report.failure
    );
    Run {
        case,
        report,
        samples: keep.samples,
        frame_speeds: keep.frame_speeds,
    }
}
