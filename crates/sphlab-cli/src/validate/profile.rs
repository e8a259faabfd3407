//! The velocity profile of a channel flow: at each snapshot, the mean x-velocity of each row
//! of fluid particles at its mean height, written as `profiles/t<time>.csv` (y, u) in the run's
//! folder, each file atomically as its snapshot is taken (so a resumed run keeps those made
//! before its checkpoint).

use sphlab::analytic::row_means;
use sphlab::frame::{Frame, FrameRole};
use sphlab::output::{create_dir, write_atomic};
use sphlab::run::Observer;
use sphlab_viz::table::Table;
use std::path::{Path, PathBuf};

/// The folder of the profile files in a run's folder.
pub const FOLDER: &str = "profiles";

/// The profile file of time `t` in the run folder `dir`.
pub fn path(dir: &Path, t: f64) -> PathBuf {
    dir.join(FOLDER).join(format!("t{t:.4}.csv"))
}

/// (y, u) per row, from the file of time `t` in `dir`, if it is there.
pub fn read(dir: &Path, t: f64) -> Option<Vec<(f64, f64)>> {
    let table = Table::read(&path(dir, t)).ok()?;
    Some(
        table
            .column("y")?
            .into_iter()
            .zip(table.column("u")?)
            .collect(),
    )
}

/// Writes the profile at each snapshot of a run whose rows are `dp` apart in a channel
/// `width` wide along y.
pub struct ProfileWriter {
    /// The run's folder.
    pub dir: PathBuf,
    /// Row spacing [m].
    pub dp: f64,
    /// The channel's width [m].
    pub width: f64,
}

impl Observer for ProfileWriter {
    fn frame(&mut self, frame: &Frame, role: FrameRole) -> std::io::Result<()> {
        if !role.snapshot {
            return Ok(());
        }
        let fluid = frame.pos.iter().zip(&frame.vel).take(frame.n_fluid);
        let rows = row_means(fluid.map(|(x, v)| (x[1], v[0])), self.dp, self.width);
        let mut text = String::from("y,u\n");
        for (y, u) in rows {
            text.push_str(&format!("{y:e},{u:e}\n"));
        }
        let file = path(&self.dir, frame.t);
        create_dir(file.parent().expect("a profile file has a folder"))
            .map_err(std::io::Error::other)?;
        write_atomic(&file, text.as_bytes()).map_err(std::io::Error::other)
    }
}
