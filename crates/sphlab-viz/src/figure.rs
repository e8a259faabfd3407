//! Drawings that go to any plotters backend, saved as PNG (through the `png` crate) and SVG.

use crate::font;
use crate::raster::{encode_png, Rgb};
use crate::VizError;
use plotters::coord::Shift;
use plotters::prelude::*;
use sphlab::output::write_atomic;
use std::path::{Path, PathBuf};

/// The error of a drawing step, naming what was drawn.
pub(crate) fn draw_error<E: std::error::Error + Send + Sync>(
    what: &str,
    e: DrawingAreaErrorKind<E>,
) -> VizError {
    VizError::Draw {
        what: what.to_string(),
        message: e.to_string(),
    }
}

/// Something drawn the same way on a bitmap and in SVG.
pub trait Figure {
    /// What it shows, for error messages.
    fn what(&self) -> String;
    /// Draws onto `root`.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>;
}

/// The figure as an RGB image of `size` pixels.
pub fn render<F: Figure>(figure: &F, (w, h): (u32, u32)) -> Result<Rgb, VizError> {
    font::ensure();
    let mut image = Rgb::white(w, h);
    {
        let root = BitMapBackend::with_buffer(&mut image.pixels, (w, h)).into_drawing_area();
        figure
            .draw(&root)
            .and_then(|()| root.present())
            .map_err(|e| draw_error(&figure.what(), e))?;
    }
    Ok(image)
}

/// The figure as SVG text.
pub fn render_svg<F: Figure>(figure: &F, size: (u32, u32)) -> Result<String, VizError> {
    font::ensure();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        figure
            .draw(&root)
            .and_then(|()| root.present())
            .map_err(|e| draw_error(&figure.what(), e))?;
    }
    Ok(svg)
}

/// Writes `image` as a PNG file, atomically.
pub fn write_png(path: &Path, image: &Rgb) -> Result<(), VizError> {
    let bytes = encode_png(image).map_err(|e| VizError::Encode {
        path: path.display().to_string(),
        message: e.to_string(),
    })?;
    write_atomic(path, &bytes)?;
    Ok(())
}

/// Writes `stem.png` and `stem.svg`; returns their paths.
pub fn save<F: Figure>(
    figure: &F,
    stem: &Path,
    size: (u32, u32),
) -> Result<Vec<PathBuf>, VizError> {
    let png = stem.with_extension("png");
    write_png(&png, &render(figure, size)?)?;
    let svg = stem.with_extension("svg");
    write_atomic(&svg, render_svg(figure, size)?.as_bytes())?;
    Ok(vec![png, svg])
}
