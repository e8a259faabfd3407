//! The decay of Taylor-Green vortices: at each frame of a run, the largest fluid speed and the
//! L1 error of the velocity field, mean_i |v_i - u(x_i, t)| over the exact peak speed
//! U e^(bt) ([`TaylorGreen`]), as `decay.csv` (t, max_speed, l1_error) in the run's folder,
//! the whole file written atomically at each frame. A resumed run keeps the rows from before
//! its first frame.

use sphlab::analytic::TaylorGreen;
use sphlab::frame::{Frame, FrameRole};
use sphlab::output::write_atomic;
use sphlab::run::Observer;
use sphlab_viz::table::Table;
use std::path::{Path, PathBuf};

/// The decay file's name in a run's folder.
pub const FILE: &str = "decay.csv";

/// One row of the decay file.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DecayRow {
    /// Time [s].
    pub t: f64,
    /// The largest fluid speed [m/s].
    pub max_speed: f64,
    /// The velocity field's L1 error over the exact peak speed.
    pub l1_error: f64,
}

/// The rows of the decay file in `dir`, if it is there.
pub fn read(dir: &Path) -> Option<Vec<DecayRow>> {
    let table = Table::read(&dir.join(FILE)).ok()?;
    let (t, speed, l1) = (
        table.column("t")?,
        table.column("max_speed")?,
        table.column("l1_error")?,
    );
    Some(
        t.into_iter()
            .zip(speed)
            .zip(l1)
            .map(|((t, max_speed), l1_error)| DecayRow {
                t,
                max_speed,
                l1_error,
            })
            .collect(),
    )
}

/// Whether `rows` are a whole run's to `end` with a frame every `interval`: from t = 0 to
/// the end, one row per frame.
pub fn complete(rows: &[DecayRow], end: f64, interval: f64) -> bool {
    let frames = (end / interval - 1e-9).ceil() as usize + 1;
    rows.len() == frames
        && rows.first().is_some_and(|r| r.t == 0.0)
        && rows.last().is_some_and(|r| (r.t - end).abs() <= 1e-9 * end)
}

/// The row of `frame` of a run of `vortices` in a fluid of kinematic viscosity `nu`.
pub fn measure(frame: &Frame, vortices: &TaylorGreen, nu: f64) -> DecayRow {
    let peak = vortices.speed * (vortices.decay_rate(nu) * frame.t).exp();
    let fluid = frame.pos.iter().zip(&frame.vel).take(frame.n_fluid);
    let (mut max_speed, mut sum) = (0.0f64, 0.0);
    for (x, v) in fluid {
        let exact = vortices.velocity([x[0], x[1]], frame.t, nu);
        max_speed = max_speed.max(v[0].hypot(v[1]));
        sum += (v[0] - exact[0]).hypot(v[1] - exact[1]);
    }
    DecayRow {
        t: frame.t,
        max_speed,
        l1_error: sum / frame.n_fluid as f64 / peak,
    }
}

/// Writes the decay file of a run of `vortices`.
pub struct DecayWriter {
    /// The run's folder.
    dir: PathBuf,
    /// The vortices the run starts with.
    vortices: TaylorGreen,
    /// Kinematic viscosity [m^2/s].
    nu: f64,
    /// The rows so far, with those of an interrupted run until the first frame comes.
    rows: Vec<DecayRow>,
    /// Whether a frame has come.
    started: bool,
}

impl DecayWriter {
    /// The writer of a run in `dir`, continuing `rows`, those an interrupted run there wrote
    /// (none for a run from the start).
    pub fn new(dir: PathBuf, vortices: TaylorGreen, nu: f64, rows: Vec<DecayRow>) -> Self {
        Self {
            dir,
            vortices,
            nu,
            rows,
            started: false,
        }
    }
}

impl Observer for DecayWriter {
    fn frame(&mut self, frame: &Frame, role: FrameRole) -> std::io::Result<()> {
        if !role.sequence {
            return Ok(());
        }
        if !self.started {
            self.rows.retain(|r| r.t < frame.t);
            self.started = true;
        }
        self.rows.push(measure(frame, &self.vortices, self.nu));
        let mut text = String::from("t,max_speed,l1_error\n");
        for r in &self.rows {
            text.push_str(&format!("{:e},{:e},{:e}\n", r.t, r.max_speed, r.l1_error));
        }
        write_atomic(&self.dir.join(FILE), text.as_bytes()).map_err(std::io::Error::other)
    }

    fn wants_frames(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A record is whole from t = 0 to the end with a row per frame (2 s every 0.02 s: 101).
    #[test]
    fn a_record_is_complete_from_start_to_end() {
        let rows = |times: &[f64]| -> Vec<DecayRow> {
            times
                .iter()
                .map(|&t| DecayRow {
                    t,
                    max_speed: 1.0,
                    l1_error: 0.0,
                })
                .collect()
        };
        let all: Vec<f64> = (0..=100).map(|k| 0.02 * f64::from(k)).collect();
        assert!(complete(&rows(&all), 2.0, 0.02));
        assert!(!complete(&rows(&all[1..]), 2.0, 0.02), "no start");
        assert!(!complete(&rows(&all[..100]), 2.0, 0.02), "no end");
        let mut gap = all.clone();
        gap.remove(50);
        assert!(!complete(&rows(&gap), 2.0, 0.02), "a frame missing");
        // An interval that does not divide the run: frames at 0, 0.3, 0.6, 0.9 and the end.
        assert!(complete(&rows(&[0.0, 0.3, 0.6, 0.9, 1.0]), 1.0, 0.3));
    }

    /// A resumed run keeps the rows of the interrupted one before its first frame and
    /// replaces those from it on; frames that are not of the sequence add nothing.
    #[test]
    fn a_resumed_run_keeps_the_rows_before_it() {
        let dir = std::env::temp_dir().join(format!("sphlab-decay-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let old = "t,max_speed,l1_error\n0e0,1e0,0e0\n2e-2,9e-1,1e-3\n4e-2,8e-1,2e-3\n";
        std::fs::write(dir.join(FILE), old).unwrap();
        let tg = TaylorGreen {
            side: 1.0,
            speed: 1.0,
        };
        let mut writer = DecayWriter::new(dir.clone(), tg, 0.01, read(&dir).unwrap());
        let frame = |t: f64| Frame {
            t,
            dim: 2,
            n_fluid: 1,
            pos: vec![[0.25, 0.0, 0.0]],
            vel: vec![[0.0, 0.5, 0.0]],
            p: vec![0.0],
            rho: vec![1000.0],
            id: vec![0],
        };
        let snapshot = FrameRole {
            sequence: false,
            snapshot: true,
        };
        writer.frame(&frame(0.03), snapshot).unwrap();
        assert_eq!(read(&dir).unwrap().len(), 3, "a snapshot is no row");
        let sequence = FrameRole {
            sequence: true,
            snapshot: false,
        };
        writer.frame(&frame(0.02), sequence).unwrap();
        writer.frame(&frame(0.04), sequence).unwrap();
        let rows = read(&dir).unwrap();
        let times: Vec<f64> = rows.iter().map(|r| r.t).collect();
        assert_eq!(times, vec![0.0, 0.02, 0.04]);
        assert_eq!((rows[0].max_speed, rows[1].max_speed), (1.0, 0.5));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// Particles on the exact field read no error and the peak speed; a field 10 % slow reads
    /// an L1 error of 0.1 times the mean exact speed over the peak (0.677473 on the square, by
    /// the midpoint rule on 2000 x 2000 points); the field turned through a right angle, of
    /// the same speed everywhere, reads sqrt(2) times it.
    #[test]
    fn exact_particles_read_no_error() {
        let tg = TaylorGreen {
            side: 1.0,
            speed: 2.0,
        };
        let (nu, t, n) = (0.01, 0.5, 200);
        let mut frame = Frame {
            t,
            dim: 2,
            n_fluid: n * n,
            pos: Vec::new(),
            vel: Vec::new(),
            p: Vec::new(),
            rho: Vec::new(),
            id: (0..n as u32 * n as u32).collect(),
        };
        for i in 0..n * n {
            let x = [(i % n) as f64 + 0.5, (i / n) as f64 + 0.5].map(|c| c / n as f64);
            let u = tg.velocity(x, t, nu);
            frame.pos.push([x[0], x[1], 0.0]);
            frame.vel.push([u[0], u[1], 0.0]);
        }
        let peak = 2.0 * (tg.decay_rate(nu) * t).exp();
        let exact = measure(&frame, &tg, nu);
        assert!(exact.l1_error < 1e-15, "{exact:?}");
        assert!((exact.max_speed / peak - 1.0).abs() < 1e-3, "{exact:?}");
        for v in &mut frame.vel {
            *v = v.map(|c| 0.9 * c);
        }
        let slow = measure(&frame, &tg, nu);
        let mean_speed = 0.677473;
        assert!(
            (slow.l1_error / (0.1 * mean_speed) - 1.0).abs() < 1e-3,
            "{slow:?}"
        );
        for v in &mut frame.vel {
            *v = [-v[1] / 0.9, v[0] / 0.9, 0.0];
        }
        let turned = measure(&frame, &tg, nu);
        assert!(
            (turned.l1_error / (2f64.sqrt() * mean_speed) - 1.0).abs() < 1e-3,
            "{turned:?}"
        );
    }
}
