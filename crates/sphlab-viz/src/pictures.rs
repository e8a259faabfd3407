//! The run observer that makes pictures: a PNG per snapshot time and the animation of the
//! frame sequence.

use crate::animation::Animation;
use crate::figure::write_png;
use crate::settings::PictureSettings;
use crate::snapshot::Scene;
use crate::VizError;
use sphlab::case::Case;
use sphlab::frame::{Frame, FrameRole};
use sphlab::output::OutputError;
use sphlab::run::Observer;
use std::path::{Path, PathBuf};

/// Widest animation frame [pixels]; larger pictures are scaled down for the GIF.
const ANIMATION_WIDTH: u32 = 720;
/// Playing time the animation aims at [1/100 s].
const ANIMATION_LENGTH_CS: f64 = 1000.0;

/// Folder of the snapshots, inside the output folder.
pub const SNAPSHOTS_DIR: &str = "snapshots";

/// Makes the snapshots and the animation of a run as its frames arrive.
pub struct Pictures {
    case: Case,
    settings: PictureSettings,
    dir: PathBuf,
    scene: Option<Scene>,
    animation: Option<Animation>,
    written: Vec<PathBuf>,
}

impl Pictures {
    /// Pictures of `case` with `settings` into the output folder `dir`.
    pub fn new(case: &Case, settings: &PictureSettings, dir: &Path) -> Self {
        Self {
            case: case.clone(),
            settings: settings.clone(),
            dir: dir.to_path_buf(),
            scene: None,
            animation: None,
            written: Vec::new(),
        }
    }

    /// The path of the snapshot at time `t`.
    pub fn snapshot_path(dir: &Path, t: f64) -> PathBuf {
        dir.join(SNAPSHOTS_DIR).join(format!("t_{t:.4}s.png"))
    }

    fn scene(&mut self, frame: &Frame) -> &Scene {
        self.scene
            .get_or_insert_with(|| Scene::of(&self.case, &self.settings, frame))
    }

    fn on_frame(&mut self, frame: &Frame, role: FrameRole) -> Result<(), VizError> {
        if role.snapshot {
            let image = self.scene(frame).render(frame)?;
            let path = Self::snapshot_path(&self.dir, frame.t);
            let folder = self.dir.join(SNAPSHOTS_DIR);
            std::fs::create_dir_all(&folder).map_err(|source| OutputError {
                path: folder,
                source,
            })?;
            write_png(&path, &image)?;
            self.written.push(path);
        }
        if role.sequence && self.settings.animation {
            if self.animation.is_none() {
                self.animation = Some(self.start_animation()?);
            }
            let size = self.animation.as_ref().map_or((0, 0), Animation::size);
            let image = self.scene(frame).with_size(size).render(frame)?;
            self.animation
                .as_mut()
                .expect("the animation was started")
                .push(&image)?;
        }
        Ok(())
    }

    /// The GIF of the frame sequence: the snapshot size, at most [`ANIMATION_WIDTH`] wide,
    /// each frame shown so that the whole plays for about [`ANIMATION_LENGTH_CS`].
    fn start_animation(&self) -> Result<Animation, VizError> {
        let (w, h) = self.settings.image_size;
        let size = if w > ANIMATION_WIDTH {
            (ANIMATION_WIDTH, (h * ANIMATION_WIDTH / w).max(2))
        } else {
            (w, h)
        };
        let interval = self.case.output.frame_interval;
        let frames = (self.case.end_time / interval).ceil() + 1.0;
        let delay = (ANIMATION_LENGTH_CS / frames).round().clamp(4.0, 50.0) as u16;
        Animation::create(&self.dir.join("animation.gif"), size, delay)
    }

    /// Ends the animation; returns every file written.
    pub fn finish(mut self) -> Result<Vec<PathBuf>, VizError> {
        if let Some(animation) = self.animation.take() {
            self.written.push(animation.finish()?);
        }
        Ok(self.written)
    }
}

impl Observer for Pictures {
    fn frame(&mut self, frame: &Frame, role: FrameRole) -> std::io::Result<()> {
        self.on_frame(frame, role).map_err(Into::into)
    }

    fn wants_frames(&self) -> bool {
        self.settings.animation
    }

    /// The RGBA canvas a snapshot or an animation frame is drawn on.
    fn held_bytes(&self) -> u64 {
        let (w, h) = self.settings.image_size;
        if self.settings.animation || !self.case.output.snapshots.is_empty() {
            4 * u64::from(w) * u64::from(h)
        } else {
            0
        }
    }
}
