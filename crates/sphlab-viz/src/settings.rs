//! What a case asks of its pictures: the picture keys of `[output]` (animation, picture size,
//! pressure colour range, plots, the 3D view) and the `[[reference]]` data drawn over the
//! probes' plots. The engine carries these sections along unread; [`Presentation::resolve`]
//! reads and checks them, with errors naming the file and the key as the engine's do, and
//! writes their resolved form back into the case, so that `DIR/case.toml` holds every default
//! and the absolute path of every reference file.

use crate::table::Table;
use serde::{Deserialize, Serialize};
use sphlab::case::{Case, CaseError};
use std::path::PathBuf;

/// Smallest and largest picture side [pixels].
const IMAGE_SIDE: (u32, u32) = (200, 8000);

/// The `[output]` keys the engine reads itself, named in the message of an unknown key.
const ENGINE_OUTPUT_KEYS: &str = "frame_interval, vtk, snapshots, checkpoint_interval";

/// A plane of the 3D view: the two axes drawn, horizontal first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Plane {
    /// x across, z up.
    #[default]
    Xz,
    /// y across, z up.
    Yz,
    /// x across, y up (seen from above).
    Xy,
}

impl Plane {
    /// (horizontal axis, vertical axis, normal axis) in 3D.
    pub fn axes(self) -> (usize, usize, usize) {
        match self {
            Plane::Xz => (0, 2, 1),
            Plane::Yz => (1, 2, 0),
            Plane::Xy => (0, 1, 2),
        }
    }
}

/// How particles are pictured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum View {
    /// On a plane of the domain's axes.
    Plane(PlaneView),
    /// A 3D run seen from a direction, in parallel projection.
    Camera(Camera),
}

/// A picture on a plane of the domain's axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlaneView {
    /// (horizontal, vertical) axes drawn.
    pub axes: (usize, usize),
    /// A 3D slice: (normal axis, coordinate [m]); particles within dp of it are drawn.
    pub slice: Option<(usize, f64)>,
    /// The third axis in 3D; in a projection the nearest particles (smallest coordinate) are
    /// drawn on top.
    pub depth: Option<usize>,
}

/// Where a 3D picture is seen from: the eye lies along
/// e = (cos(el) sin(az), -cos(el) cos(az), sin(el)), azimuth 0 looking from the front (-y)
/// along +y, a positive azimuth swinging the eye towards +x, the elevation above the
/// horizontal. The picture's right is r = (cos(az), sin(az), 0) and its up e x r; the
/// particles are drawn farthest first (smallest x . e), so the near ones cover the far.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct Camera {
    /// Azimuth [degrees].
    pub azimuth: f64,
    /// Elevation [degrees], from -90 to 90.
    pub elevation: f64,
}

impl Default for Camera {
    fn default() -> Self {
        Self {
            azimuth: 30.0,
            elevation: 25.0,
        }
    }
}

impl Camera {
    /// (right, up, towards the eye), unit vectors.
    pub fn basis(&self) -> [[f64; 3]; 3] {
        let (az, el) = (self.azimuth.to_radians(), self.elevation.to_radians());
        let e = [el.cos() * az.sin(), -el.cos() * az.cos(), el.sin()];
        let r = [az.cos(), az.sin(), 0.0];
        let up = [
            e[1] * r[2] - e[2] * r[1],
            e[2] * r[0] - e[0] * r[2],
            e[0] * r[1] - e[1] * r[0],
        ];
        [r, up, e]
    }
}

/// How reference points are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Style {
    /// A marker per point.
    #[default]
    Markers,
    /// A line through the points (dense series).
    Line,
}

/// The picture keys of `[output]`, checked.
#[derive(Clone, Debug, PartialEq)]
pub struct PictureSettings {
    /// Write `animation.gif` of the frame sequence.
    pub animation: bool,
    /// Picture size [pixels] (width, height).
    pub image_size: (u32, u32),
    /// Colour-bar range of pressure [Pa].
    pub pressure_range: (f64, f64),
    /// Plot series.csv.
    pub plots: bool,
    /// How particles are pictured.
    pub view: View,
}

/// What a reference holds.
#[derive(Clone, Debug, PartialEq)]
pub enum ReferenceData {
    /// A constant in the probe's units.
    Constant(f64),
    /// Points in the data's normalisation: `t[k] = t_run * time_scale`,
    /// `y[k] = value * value_scale`.
    Table {
        /// The CSV, as an absolute path.
        file: PathBuf,
        /// The data's time column.
        t: Vec<f64>,
        /// The data's value column.
        y: Vec<f64>,
        /// Data time per run second.
        time_scale: f64,
        /// Data value per probe unit.
        value_scale: f64,
        /// The data's axis labels (time, value).
        axes: (String, String),
        /// Markers or a line.
        style: Style,
    },
}

/// Reference data for one probe.
#[derive(Clone, Debug, PartialEq)]
pub struct Reference {
    /// Index of the probe (series column) in the case's probes.
    pub probe: usize,
    /// Legend text.
    pub label: String,
    /// The data.
    pub data: ReferenceData,
}

impl Reference {
    /// The data as (run time [s], probe value) points; a constant gives none.
    pub fn in_run_units(&self) -> Vec<(f64, f64)> {
        match &self.data {
            ReferenceData::Constant(_) => Vec::new(),
            ReferenceData::Table {
                t,
                y,
                time_scale,
                value_scale,
                ..
            } => t
                .iter()
                .zip(y)
                .map(|(t, y)| (t / time_scale, y / value_scale))
                .collect(),
        }
    }
}

/// A case's pictures and references.
#[derive(Clone, Debug, PartialEq)]
pub struct Presentation {
    /// The picture keys.
    pub pictures: PictureSettings,
    /// The references, in file order.
    pub references: Vec<Reference>,
}

/// `[output.view]`.
#[derive(Clone, Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
struct ViewFile {
    #[serde(skip_serializing_if = "Option::is_none")]
    plane: Option<Plane>,
    #[serde(skip_serializing_if = "Option::is_none")]
    at: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    camera: Option<Camera>,
}

/// The picture keys of `[output]` as written.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
struct PicturesFile {
    animation: bool,
    image_size: Vec<u32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pressure_range: Option<Vec<f64>>,
    plots: bool,
    view: ViewFile,
}

impl Default for PicturesFile {
    fn default() -> Self {
        Self {
            animation: false,
            image_size: vec![1200, 600],
            pressure_range: None,
            plots: true,
            view: ViewFile::default(),
        }
    }
}

/// `[[reference]]` as written: a constant `value` in the probe's units, or a CSV `file` whose
/// columns hold the data in its own normalisation, T = t * time_scale, Y = value * value_scale.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct ReferenceFile {
    probe: String,
    label: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    value: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    file: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    columns: Option<Vec<String>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    time_scale: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    value_scale: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    axes: Option<Vec<String>>,
    #[serde(default)]
    style: Style,
}

/// Deserialises `value` as a `T`, with errors at `prefix` + the path inside.
fn read<T: serde::de::DeserializeOwned>(
    label: &str,
    prefix: &str,
    value: toml::Value,
    hint: &str,
) -> Result<T, CaseError> {
    serde_path_to_error::deserialize::<_, T>(value).map_err(|e| {
        let inner = e.path().to_string();
        let key = match inner.as_str() {
            "." => prefix.to_string(),
            p if p.starts_with('[') => format!("{prefix}{p}"),
            p => format!("{prefix}.{p}"),
        };
        CaseError::new(label, key, format!("{}{hint}", e.inner()))
    })
}

impl Presentation {
    /// Reads and checks the picture keys and references of `case`, and writes their resolved
    /// form (defaults filled in, reference files as absolute paths) back into `case.file`.
    pub fn resolve(case: &mut Case) -> Result<Self, CaseError> {
        let label = case.source.label.clone();
        let err = |key: String, message: String| CaseError::new(&label, key, message);
        let file: PicturesFile = read(
            &label,
            "output",
            toml::Value::Table(case.file.output.pictures.clone()),
            &format!(" (the engine reads {ENGINE_OUTPUT_KEYS})"),
        )?;
        let pictures = pictures(case, &file, &err)?;
        let mut refs: Vec<ReferenceFile> = read(
            &label,
            "reference",
            toml::Value::Array(
                case.file
                    .reference
                    .iter()
                    .cloned()
                    .map(toml::Value::Table)
                    .collect(),
            ),
            "",
        )?;
        let references = references(case, &mut refs, &err)?;
        case.file.output.pictures = table_of(&file);
        case.file.reference = refs.iter().map(table_of).collect();
        Ok(Self {
            pictures,
            references,
        })
    }

    /// The reference of `probe` that is a constant, if any.
    pub fn constant(&self, case: &Case, probe: &str) -> Option<f64> {
        self.references.iter().find_map(|r| match r.data {
            ReferenceData::Constant(v) if case.probes[r.probe].name == probe => Some(v),
            _ => None,
        })
    }

    /// The reference of `probe` that is a table, if any.
    pub fn table(&self, case: &Case, probe: &str) -> Option<&Reference> {
        self.references.iter().find(|r| {
            matches!(r.data, ReferenceData::Table { .. }) && case.probes[r.probe].name == probe
        })
    }
}

fn table_of<T: Serialize>(value: &T) -> toml::Table {
    match toml::Value::try_from(value).expect("settings serialise") {
        toml::Value::Table(t) => t,
        _ => unreachable!("settings serialise to a table"),
    }
}

fn pictures(
    case: &Case,
    o: &PicturesFile,
    err: &dyn Fn(String, String) -> CaseError,
) -> Result<PictureSettings, CaseError> {
    let image_size = match o.image_size[..] {
        [w, h]
            if [w, h]
                .iter()
                .all(|s| (IMAGE_SIDE.0..=IMAGE_SIDE.1).contains(s)) =>
        {
            (w, h)
        }
        _ => {
            return Err(err(
                "output.image_size".into(),
                format!(
                    "must be [width, height] in pixels, each from {} to {} (got {:?})",
                    IMAGE_SIDE.0, IMAGE_SIDE.1, o.image_size
                ),
            ))
        }
    };
    let pressure_range = match o.pressure_range.as_deref() {
        None => {
            let up = case.dim - 1;
            let top = case.blocks.iter().map(|b| b.max[up]).fold(0.0, f64::max);
            let deepest = case.fluid.rho0 * case.fluid.gravity * top;
            if deepest > 0.0 {
                (0.0, deepest)
            } else {
                // Without gravity: the pressure of a 1 % compression either way.
                let c0 = case.fluid.sound.c0(case.fluid.gravity, top);
                let p = 0.01 * case.fluid.rho0 * c0 * c0;
                (-p, p)
            }
        }
        Some(&[lo, hi]) if lo.is_finite() && hi.is_finite() && lo < hi => (lo, hi),
        Some(other) => {
            return Err(err(
                "output.pressure_range".into(),
                format!("must be [low, high] in Pa with low < high (got {other:?})"),
            ))
        }
    };
    let view = if case.dim == 2 {
        if o.view.at.is_some() || o.view.plane.is_some() || o.view.camera.is_some() {
            return Err(err(
                "output.view".into(),
                "applies to 3D runs only; a 2D run is drawn in its x-y plane".into(),
            ));
        }
        View::Plane(PlaneView {
            axes: (0, 1),
            slice: None,
            depth: None,
        })
    } else if let Some(camera) = o.view.camera {
        if o.view.at.is_some() || o.view.plane.is_some() {
            return Err(err(
                "output.view.camera".into(),
                "draws the whole run from a direction: give it without output.view.plane and output.view.at".into(),
            ));
        }
        let (az, el) = (camera.azimuth, camera.elevation);
        if !az.is_finite() || !el.is_finite() || el.abs() > 90.0 {
            return Err(err(
                "output.view.camera".into(),
                format!("needs a finite azimuth and an elevation from -90 to 90 degrees (got {az}, {el})"),
            ));
        }
        View::Camera(camera)
    } else {
        let (u, v, n) = o.view.plane.unwrap_or_default().axes();
        let slice = match o.view.at {
            Some(at) if at.is_finite() => Some((n, at)),
            Some(at) => {
                return Err(err(
                    "output.view.at".into(),
                    format!("must be a finite coordinate [m] (got {at})"),
                ))
            }
            None => None,
        };
        View::Plane(PlaneView {
            axes: (u, v),
            slice,
            depth: Some(n),
        })
    };
    Ok(PictureSettings {
        animation: o.animation,
        image_size,
        pressure_range,
        plots: o.plots,
        view,
    })
}

/// Checks the references and reads their files from the case file's folder, writing the
/// absolute paths back into `refs`.
fn references(
    case: &Case,
    refs: &mut [ReferenceFile],
    err: &dyn Fn(String, String) -> CaseError,
) -> Result<Vec<Reference>, CaseError> {
    let positive = |key: String, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(err(key, format!("must be a finite number > 0 (got {v})")))
        }
    };
    let mut out = Vec::with_capacity(refs.len());
    for (k, r) in refs.iter_mut().enumerate() {
        let key = |field: &str| format!("reference[{k}].{field}");
        let probe = case
            .probes
            .iter()
            .position(|p| p.name == r.probe)
            .ok_or_else(|| {
                let names: Vec<&str> = case.probes.iter().map(|p| p.name.as_str()).collect();
                err(
                    key("probe"),
                    format!(
                        "`{}` is not a probe of this case; allowed: {names:?}",
                        r.probe
                    ),
                )
            })?;
        let table_keys = [
            ("columns", r.columns.is_some()),
            ("time_scale", r.time_scale.is_some()),
            ("value_scale", r.value_scale.is_some()),
            ("axes", r.axes.is_some()),
        ];
        let data = match (r.value, &r.file) {
            (Some(v), None) => {
                if let Some((name, _)) = table_keys.iter().find(|(_, set)| *set) {
                    return Err(err(
                        key(name),
                        "belongs to a reference `file`; a constant `value` takes only probe, label and value".into(),
                    ));
                }
                if !v.is_finite() {
                    return Err(err(key("value"), format!("must be finite (got {v})")));
                }
                ReferenceData::Constant(v)
            }
            (None, Some(file)) => {
                let path = std::path::absolute(case.source.base.join(file))
                    .map_err(|e| err(key("file"), format!("`{file}` cannot be resolved: {e}")))?;
                let table = Table::read(&path)
                    .map_err(|e| err(key("file"), format!("cannot be read: {e}")))?;
                let columns = r.columns.as_deref().ok_or_else(|| {
                    err(
                        key("columns"),
                        format!(
                            "is required with `file`: [time column, value column], from {:?}",
                            table.columns
                        ),
                    )
                })?;
                let [tc, yc] = columns else {
                    return Err(err(
                        key("columns"),
                        format!("must name two columns [time, value] (got {columns:?})"),
                    ));
                };
                let column = |name: &str| {
                    table.column(name).ok_or_else(|| {
                        err(
                            key("columns"),
                            format!(
                                "`{name}` is not a column of {}; allowed: {:?}",
                                path.display(),
                                table.columns
                            ),
                        )
                    })
                };
                let t = column(tc)?;
                let y = column(yc)?;
                let time_scale = positive(key("time_scale"), r.time_scale.unwrap_or(1.0))?;
                let value_scale = positive(key("value_scale"), r.value_scale.unwrap_or(1.0))?;
                let axes = match r.axes.as_deref() {
                    None => (tc.clone(), yc.clone()),
                    Some([a, b]) => (a.clone(), b.clone()),
                    Some(other) => {
                        return Err(err(
                            key("axes"),
                            format!("must be two labels [time axis, value axis] (got {other:?})"),
                        ))
                    }
                };
                let data = ReferenceData::Table {
                    file: path.clone(),
                    t,
                    y,
                    time_scale,
                    value_scale,
                    axes,
                    style: r.style,
                };
                r.file = Some(path.display().to_string());
                data
            }
            _ => return Err(err(
                format!("reference[{k}]"),
                "needs exactly one of `value` (a constant in the probe's units) or `file` (a CSV)"
                    .into(),
            )),
        };
        out.push(Reference {
            probe,
            label: r.label.clone(),
            data,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests;
