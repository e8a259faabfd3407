//! Plots of `series.csv`: the probes grouped by unit (pressures together, front and height
//! together), with reference data over them in the run's units; and, per reference file, the
//! probe against the data in the data's own normalisation (e.g. Z = x/a against
//! T = t sqrt(2g/a)).

use crate::figure::{save, Figure};
use crate::font::FAMILY;
use crate::settings::{Presentation, Reference, ReferenceData, Style};
use crate::table::Table;
use crate::VizError;
use plotters::coord::Shift;
use plotters::prelude::*;
use sphlab::case::Case;
use sphlab::probe::{ProbeKind, Quantity};
use std::path::{Path, PathBuf};

/// Size of every plot [pixels].
pub const PLOT_SIZE: (u32, u32) = (1000, 600);

/// How a curve is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stroke {
    /// A solid line.
    Line,
    /// A dashed line (a theory value).
    Dashed,
    /// A hollow circle per point (measurements).
    Markers,
}

/// A labelled set of points.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    /// Legend text.
    pub label: String,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// How it is drawn.
    pub stroke: Stroke,
    /// Index into the colour cycle.
    pub colour: usize,
}

/// An x-y plot with axis labels and a legend.
#[derive(Clone, Debug, PartialEq)]
pub struct LinePlot {
    /// Caption.
    pub title: String,
    /// x axis label, with units.
    pub x_label: String,
    /// y axis label, with units.
    pub y_label: String,
    /// The curves, drawn in order.
    pub curves: Vec<Curve>,
}

/// The colour of cycle index `k` (Tableau 10).
pub fn colour(k: usize) -> RGBColor {
    let c = colorous::TABLEAU10[k % colorous::TABLEAU10.len()];
    RGBColor(c.r, c.g, c.b)
}

/// The range of `values` padded by 5 % (by 1 around a single value).
fn padded(values: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return 0.0..1.0;
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.05 * lo.abs().max(1.0)
    };
    lo - pad..hi + pad
}

impl Figure for LinePlot {
    fn what(&self) -> String {
        format!("the plot `{}`", self.title)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        root.fill(&WHITE)?;
        let all = || self.curves.iter().flat_map(|c| c.points.iter());
        let xs = padded(all().map(|p| p.0));
        let ys = padded(all().map(|p| p.1));
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, (FAMILY, 22))
            .margin(15)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(xs, ys)?;
        chart
            .configure_mesh()
            .light_line_style(RGBColor(235, 235, 235))
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .label_style((FAMILY, 15))
            .axis_desc_style((FAMILY, 17))
            .draw()?;
        for curve in &self.curves {
            let c = colour(curve.colour);
            let points = curve
                .points
                .iter()
                .copied()
                .filter(|p| p.0.is_finite() && p.1.is_finite());
            let drawn = match curve.stroke {
                Stroke::Line => chart.draw_series(LineSeries::new(points, c.stroke_width(2)))?,
                Stroke::Dashed => {
                    chart.draw_series(DashedLineSeries::new(points, 10, 6, c.stroke_width(2)))?
                }
                Stroke::Markers => {
                    chart.draw_series(points.map(|p| Circle::new(p, 4, c.stroke_width(2))))?
                }
            };
            let stroke = curve.stroke;
            drawn.label(&curve.label).legend(move |(x, y)| {
                let style = c.stroke_width(2);
                match stroke {
                    Stroke::Markers => Circle::new((x + 10, y), 4, style).into_dyn(),
                    Stroke::Dashed => plotters::element::DashedPathElement::new(
                        vec![(x, y), (x + 20, y)],
                        6,
                        4,
                        style,
                    )
                    .into_dyn(),
                    Stroke::Line => PathElement::new(vec![(x, y), (x + 20, y)], style).into_dyn(),
                }
            });
        }
        chart
            .configure_series_labels()
            .label_font((FAMILY, 15))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()?;
        Ok(())
    }
}

/// What a probe measures, as (axis label, plot file stem).
fn unit_of(kind: &ProbeKind) -> (&'static str, &'static str) {
    match kind {
        ProbeKind::Pressure { .. }
        | ProbeKind::Particle {
            quantity: Quantity::Pressure,
            ..
        } => ("p [Pa]", "pressure"),
        ProbeKind::Particle {
            quantity: Quantity::Density,
            ..
        } => ("density [kg/m^3]", "density"),
        ProbeKind::Particle {
            quantity: Quantity::Speed,
            ..
        } => ("speed [m/s]", "speed"),
        ProbeKind::Velocity { .. } => ("velocity [m/s]", "velocity"),
        ProbeKind::Front { .. } | ProbeKind::Height => ("length [m]", "front_height"),
        ProbeKind::Gauge { .. } => ("surface height [m]", "gauges"),
        ProbeKind::Force { .. } => ("force [N, per m in 2D]", "force"),
        ProbeKind::Moment { .. } => ("moment [N m, per m in 2D]", "moment"),
    }
}

/// A file-name-safe form of `label`: lower case letters, digits and `_`.
fn slug(label: &str) -> String {
    let mut out = String::new();
    for ch in label.chars() {
        if ch.is_ascii_alphanumeric() {
            out.push(ch.to_ascii_lowercase());
        } else if !out.ends_with('_') && !out.is_empty() {
            out.push('_');
        }
    }
    out.trim_end_matches('_').to_string()
}

/// The plots of `series` (series.csv of a run of `case`) with the references of `look`, each
/// with the file stem it is saved under.
pub fn series_plots(case: &Case, look: &Presentation, series: &Table) -> Vec<(String, LinePlot)> {
    let t = series.column("t").unwrap_or_default();
    let mut plots: Vec<(String, LinePlot)> = Vec::new();
    for (k, probe) in case.probes.iter().enumerate() {
        let Some(values) = series.column(&probe.name) else {
            continue;
        };
        let (y_label, stem) = unit_of(&probe.kind);
        let index = match plots.iter().position(|(s, _)| s == stem) {
            Some(i) => i,
            None => {
                plots.push((
                    stem.to_string(),
                    LinePlot {
                        title: format!("{} · {}", case.name, case.kernel.label()),
                        x_label: "t [s]".into(),
                        y_label: y_label.into(),
                        curves: Vec::new(),
                    },
                ));
                plots.len() - 1
            }
        };
        let curves = &mut plots[index].1.curves;
        curves.push(Curve {
            label: probe.name.clone(),
            points: t.iter().copied().zip(values.iter().copied()).collect(),
            stroke: Stroke::Line,
            colour: k,
        });
        let t_end = t.last().copied().unwrap_or(case.end_time);
        for r in look.references.iter().filter(|r| r.probe == k) {
            let mut curve = reference_curve(r, k, t_end);
            curve.points.retain(|p| p.0 <= t_end * (1.0 + 1e-9));
            curves.push(curve);
        }
    }
    for r in &look.references {
        if let Some(plot) = normalised_plot(case, series, r) {
            let stem = format!("{}_vs_{}", case.probes[r.probe].name, slug(&r.label));
            plots.push((stem, plot));
        }
    }
    plots
}

/// A reference drawn in the run's units, with the probe's colour `colour`.
fn reference_curve(r: &Reference, colour: usize, t_end: f64) -> Curve {
    match &r.data {
        ReferenceData::Constant(v) => Curve {
            label: r.label.clone(),
            points: vec![(0.0, *v), (t_end, *v)],
            stroke: Stroke::Dashed,
            colour,
        },
        ReferenceData::Table { style, .. } => Curve {
            label: r.label.clone(),
            points: r.in_run_units(),
            stroke: match style {
                Style::Markers => Stroke::Markers,
                Style::Line => Stroke::Dashed,
            },
            colour,
        },
    }
}

/// The probe against a reference file in the file's normalisation; none for a constant.
fn normalised_plot(case: &Case, series: &Table, r: &Reference) -> Option<LinePlot> {
    let ReferenceData::Table {
        t: rt,
        y: ry,
        time_scale,
        value_scale,
        axes,
        style,
        ..
    } = &r.data
    else {
        return None;
    };
    let probe = &case.probes[r.probe];
    let t = series.column("t")?;
    let values = series.column(&probe.name)?;
    let run = Curve {
        label: format!(
            "sphlab {} ({}, dp = {} m)",
            probe.name,
            case.kernel.label(),
            case.dp
        ),
        points: t
            .iter()
            .zip(&values)
            .map(|(t, v)| (t * time_scale, v * value_scale))
            .collect(),
        stroke: Stroke::Line,
        colour: 0,
    };
    let data_end = t.last().copied().unwrap_or(case.end_time) * time_scale * (1.0 + 1e-9);
    let data = Curve {
        label: r.label.clone(),
        points: rt
            .iter()
            .copied()
            .zip(ry.iter().copied())
            .filter(|p| p.0 <= data_end)
            .collect(),
        stroke: match style {
            Style::Markers => Stroke::Markers,
            Style::Line => Stroke::Dashed,
        },
        colour: 3,
    };
    Some(LinePlot {
        title: format!("{}: {} against {}", case.name, probe.name, r.label),
        x_label: axes.0.clone(),
        y_label: axes.1.clone(),
        curves: vec![run, data],
    })
}

/// Reads `dir/series.csv` and writes every plot of it, with the references of `look`, into
/// `dir/plots/` as PNG and SVG; returns the files written.
pub fn write_series_plots(
    case: &Case,
    look: &Presentation,
    dir: &Path,
) -> Result<Vec<PathBuf>, VizError> {
    let series = Table::read(&dir.join("series.csv"))?;
    let plots_dir = dir.join("plots");
    std::fs::create_dir_all(&plots_dir).map_err(|source| sphlab::output::OutputError {
        path: plots_dir.clone(),
        source,
    })?;
    let mut written = Vec::new();
    for (stem, plot) in series_plots(case, look, &series) {
        written.extend(save(&plot, &plots_dir.join(stem), PLOT_SIZE)?);
    }
    Ok(written)
}

/// Writes `plot` as the PNG file `path` of `size` pixels.
pub fn save_plot_png(plot: &LinePlot, path: &Path, size: (u32, u32)) -> Result<(), VizError> {
    crate::figure::write_png(path, &crate::figure::render(plot, size)?)
}

/// Writes `plot` as `stem.png` and `stem.svg` of `size` pixels; returns both paths.
pub fn save_plot(plot: &LinePlot, stem: &Path, size: (u32, u32)) -> Result<Vec<PathBuf>, VizError> {
    save(plot, stem, size)
}

#[cfg(test)]
mod tests;
