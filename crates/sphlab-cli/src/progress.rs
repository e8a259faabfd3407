//! How a run shows it is alive: an indicatif bar on a terminal (simulated time, steps per
//! second, ETA), a plain tracing line about every 10 % of the simulated time otherwise, and
//! nothing with `--quiet`.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use sphlab::run::{Observer, Progress};
use std::time::Duration;

/// Resolution of the bar: thousandths of the end time.
const BAR_STEPS: u64 = 1000;

/// The progress display of one run.
pub enum ProgressView {
    /// A bar on the terminal.
    Bar(ProgressBar),
    /// Log lines; the next tenth of the run to report.
    Lines {
        /// The next tenth (1 to 10) to report.
        next_tenth: u32,
    },
    /// Nothing.
    Quiet,
}

impl ProgressView {
    /// The display for stderr being a terminal or not, or quiet.
    pub fn new(terminal: bool, quiet: bool) -> Self {
        match (quiet, terminal) {
            (true, _) => Self::Quiet,
            (false, true) => {
                let bar = ProgressBar::with_draw_target(
                    Some(BAR_STEPS),
                    ProgressDrawTarget::stderr_with_hz(5),
                );
                bar.set_style(
                    ProgressStyle::with_template(
                        "{bar:30.cyan/blue} {percent:>3}% {msg}, ETA {eta}",
                    )
                    .expect("a valid progress template")
                    .progress_chars("=> "),
                );
                bar.enable_steady_tick(Duration::from_millis(500));
                Self::Bar(bar)
            }
            (false, false) => Self::Lines { next_tenth: 1 },
        }
    }

    /// Removes the bar, if there is one.
    pub fn finish(&self) {
        if let Self::Bar(bar) = self {
            bar.finish_and_clear();
        }
    }
}

/// Steps per wall-clock second so far.
fn steps_per_second(p: &Progress) -> f64 {
    p.steps as f64 / p.wall_seconds.max(1e-9)
}

/// The line logged when the run passes a tenth of its simulated time (settling included).
pub fn tenth_line(p: &Progress, tenth: u32) -> String {
    format!(
        "t = {:.4} s of {:.4} s ({}%), {} steps, {:.1} s, {:.0} steps/s",
        p.time,
        p.end,
        tenth * 10,
        p.steps,
        p.wall_seconds,
        steps_per_second(p)
    )
}

impl Observer for ProgressView {
    fn progress(&mut self, p: &Progress) {
        match self {
            Self::Bar(bar) => {
                bar.set_position((p.fraction() * BAR_STEPS as f64) as u64);
                bar.set_message(format!(
                    "t = {:.4}/{:.4} s, {:.0} steps/s",
                    p.time,
                    p.end,
                    steps_per_second(p)
                ));
            }
            Self::Lines { next_tenth } => {
                while *next_tenth <= 10 && p.fraction() >= f64::from(*next_tenth) / 10.0 - 1e-12 {
                    tracing::info!("{}", tenth_line(p, *next_tenth));
                    *next_tenth += 1;
                }
            }
            Self::Quiet => {}
        }
    }
}
