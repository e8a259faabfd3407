//! An animated GIF written frame by frame into a temporary file and renamed into place when
//! finished, so that a reader never sees a half-written animation.

use crate::raster::Rgb;
use crate::VizError;
use sphlab::output::temporary_sibling;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Colour quantisation speed of the gif crate's NeuQuant (1 best, 30 fastest).
const QUANTISE_SPEED: i32 = 10;

/// A GIF being written.
pub struct Animation {
    encoder: gif::Encoder<BufWriter<File>>,
    tmp: PathBuf,
    path: PathBuf,
    size: (u32, u32),
    delay_cs: u16,
    frames: usize,
}

impl Animation {
    /// Starts `path`, `size` pixels, showing each frame for `delay_cs` hundredths of a second
    /// and looping.
    pub fn create(path: &Path, size: (u32, u32), delay_cs: u16) -> Result<Self, VizError> {
        let err = |message: String| VizError::Encode {
            path: path.display().to_string(),
            message,
        };
        let tmp = temporary_sibling(path);
        let file = File::create(&tmp).map_err(|e| err(e.to_string()))?;
        let (w, h) = (
            u16::try_from(size.0).map_err(|e| err(e.to_string()))?,
            u16::try_from(size.1).map_err(|e| err(e.to_string()))?,
        );
        let mut encoder =
            gif::Encoder::new(BufWriter::new(file), w, h, &[]).map_err(|e| err(e.to_string()))?;
        encoder
            .set_repeat(gif::Repeat::Infinite)
            .map_err(|e| err(e.to_string()))?;
        Ok(Self {
            encoder,
            tmp,
            path: path.to_path_buf(),
            size,
            delay_cs,
            frames: 0,
        })
    }

    /// The frame size [pixels].
    pub fn size(&self) -> (u32, u32) {
        self.size
    }

    /// Appends `image` (of the animation's size) as the next frame.
    pub fn push(&mut self, image: &Rgb) -> Result<(), VizError> {
        assert_eq!((image.width, image.height), self.size, "frame size");
        let mut frame = gif::Frame::from_rgb_speed(
            self.size.0 as u16,
            self.size.1 as u16,
            &image.pixels,
            QUANTISE_SPEED,
        );
        frame.delay = self.delay_cs;
        self.encoder
            .write_frame(&frame)
            .map_err(|e| VizError::Encode {
                path: self.path.display().to_string(),
                message: e.to_string(),
            })?;
        self.frames += 1;
        Ok(())
    }

    /// Number of frames so far.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// Ends the GIF and moves it into place; returns its path.
    pub fn finish(self) -> Result<PathBuf, VizError> {
        let err = |e: std::io::Error| {
            VizError::Output(sphlab::output::OutputError {
                path: self.path.clone(),
                source: e,
            })
        };
        let mut writer = self.encoder.into_inner().map_err(err)?;
        writer.flush().map_err(err)?;
        let file = writer.into_inner().map_err(|e| err(e.into_error()))?;
        file.sync_data().map_err(err)?;
        std::fs::rename(&self.tmp, &self.path).map_err(err)?;
        Ok(self.path)
    }
}
