//! `[[motion]]`: which tank faces move, and their laws of motion, checked against the tank
//! and the run's time span. A table law's CSV file is read here, so a run never meets a
//! missing or malformed one.

use super::check::Checker;
use super::geometry::{face_axis, face_names};
use super::solids::named;
use super::{CaseError, LawFile, MotionFile, PlacedSolid, Source, Tank};
use crate::motion::{CubicSpline, Law, Motion, Rotation};
use crate::particles::Vector;
use nalgebra::{Unit, Vector3};
use std::path::Path;

/// A rotation of a [`WallMotion`], in any dimension.
#[derive(Clone, Debug, PartialEq)]
pub struct RotationSpec {
    /// The point it turns about [m].
    pub about: Vec<f64>,
    /// The unit axis (z in 2D).
    pub axis: [f64; 3],
    /// The angle law [rad].
    pub angle: Law,
}

/// Tank faces and solids that move together, and how.
#[derive(Clone, Debug, PartialEq)]
pub struct WallMotion {
    /// The faces, as (axis, upper side).
    pub faces: Vec<(usize, bool)>,
    /// The solids, by their place in the case's solids.
    pub solids: Vec<usize>,
    /// Per axis, the translation law along it.
    pub translation: Vec<Option<Law>>,
    /// The rotation, if any.
    pub rotation: Option<RotationSpec>,
}

impl WallMotion {
    /// Whether it moves the face normal to `axis` on the `upper` side.
    pub fn moves(&self, axis: usize, upper: bool) -> bool {
        self.faces.contains(&(axis, upper))
    }

    /// The motion in D dimensions.
    pub fn motion<const D: usize>(&self) -> Motion<D> {
        assert_eq!(self.translation.len(), D, "the case's dimension picks D");
        Motion {
            translation: std::array::from_fn(|a| self.translation[a].clone()),
            rotation: self.rotation.as_ref().map(|r| Rotation {
                about: Vector::from_column_slice(&r.about),
                axis: Unit::new_normalize(Vector3::from(r.axis)),
                angle: r.angle.clone(),
            }),
        }
    }
}

/// The case's motions; table paths in `files` are made absolute, so that the resolved case
/// reads the same tables from wherever it is written.
pub(super) fn motions(
    files: &mut [MotionFile],
    tank: &Tank,
    solids: &[PlacedSolid],
    dim: usize,
    end_time: f64,
    source: &Source,
    c: &Checker,
) -> Result<Vec<WallMotion>, CaseError> {
    let mut out: Vec<WallMotion> = Vec::new();
    for (k, m) in files.iter_mut().enumerate() {
        let key = |field: &str| format!("motion[{k}].{field}");
        if m.walls.is_empty() && m.solids.is_empty() {
            return Err(c.err(
                key("walls"),
                format!(
                    "name the faces it moves ({}) or the solids (motion.solids)",
                    face_names(dim)
                ),
            ));
        }
        let mut moved = Vec::new();
        for name in &m.solids {
            let s = named(solids, name, &key("solids"), c)?;
            if moved.contains(&s) {
                return Err(c.err(key("solids"), format!("solid `{name}` is named twice")));
            }
            if let Some(j) = out.iter().position(|o| o.solids.contains(&s)) {
                return Err(c.err(
                    key("solids"),
                    format!("solid `{name}` is moved by motion[{j}] already"),
                ));
            }
            moved.push(s);
        }
        let mut faces = Vec::new();
        for face in &m.walls {
            let (axis, upper) = face_axis(*face, dim).ok_or_else(|| {
                c.err(
                    key("walls"),
                    format!(
                        "face {face:?} does not exist in {dim}D; allowed: {}",
                        face_names(dim)
                    ),
                )
            })?;
            let closed = if upper {
                tank.closed[axis].1
            } else {
                tank.closed[axis].0
            };
            if !closed {
                return Err(c.err(
                    key("walls"),
                    format!("face {face:?} has no wall to move: add it to tank.walls"),
                ));
            }
            if faces.contains(&(axis, upper)) {
                return Err(c.err(key("walls"), format!("face {face:?} is named twice")));
            }
            if let Some(j) = out.iter().position(|o| o.moves(axis, upper)) {
                return Err(c.err(
                    key("walls"),
                    format!("face {face:?} is moved by motion[{j}] already"),
                ));
            }
            faces.push((axis, upper));
        }
        // Faces of two bodies on different axes share a corner, which cannot follow both.
        for (j, other) in out.iter().enumerate() {
            if other.faces.iter().any(|f| faces.iter().any(|g| g.0 != f.0)) {
                return Err(c.err(
                    key("walls"),
                    format!("its faces meet the faces of motion[{j}] at a corner, which cannot follow both motions: move them together in one [[motion]]"),
                ));
            }
        }
        let t = &mut m.translation;
        let mut translation = Vec::with_capacity(dim);
        for (axis, (name, law)) in [("x", &mut t.x), ("y", &mut t.y), ("z", &mut t.z)]
            .into_iter()
            .enumerate()
        {
            match law {
                Some(_) if axis >= dim => {
                    return Err(c.err(
                        key(&format!("translation.{name}")),
                        format!("axis {name} does not exist in {dim}D"),
                    ))
                }
                Some(file) => translation.push(Some(law_of(
                    file,
                    &key(&format!("translation.{name}")),
                    end_time,
                    source,
                    c,
                )?)),
                None if axis < dim => translation.push(None),
                None => {}
            }
        }
        let rotation = match &mut m.rotation {
            None => None,
            Some(_) if tank.periodic.contains(&true) => {
                return Err(c.err(
                    key("rotation"),
                    "a rotation would tilt a face across a periodic seam, whose two sides must stay in line: translate only, or drop tank.periodic",
                ))
            }
            Some(r) => {
                let about = c.point(&key("rotation.about"), &r.about, dim)?;
                let axis = match (dim, &r.axis) {
                    (2, None) => [0.0, 0.0, 1.0],
                    (2, Some(_)) => {
                        return Err(c.err(
                            key("rotation.axis"),
                            "a 2D rotation turns about z: remove the axis",
                        ))
                    }
                    (_, None) => {
                        return Err(c.err(
                            key("rotation.axis"),
                            "a 3D rotation needs its axis, a vector of 3 numbers",
                        ))
                    }
                    (_, Some(a)) => {
                        let a = c.point(&key("rotation.axis"), a, 3)?;
                        let n = Vector3::new(a[0], a[1], a[2]);
                        if n.norm() == 0.0 {
                            return Err(c.err(key("rotation.axis"), "must not be zero"));
                        }
                        let n = n.normalize();
                        [n[0], n[1], n[2]]
                    }
                };
                Some(RotationSpec {
                    about,
                    axis,
                    angle: law_of(&mut r.angle, &key("rotation.angle"), end_time, source, c)?,
                })
            }
        };
        if rotation.is_none() && translation.iter().all(Option::is_none) {
            return Err(c.err(
                format!("motion[{k}]"),
                "moves nothing: give a [motion.translation] law or a [motion.rotation]",
            ));
        }
        out.push(WallMotion {
            faces,
            solids: moved,
            translation,
            rotation,
        });
    }
    Ok(out)
}

/// A law of motion from its file form.
fn law_of(
    file: &mut LawFile,
    key: &str,
    end_time: f64,
    source: &Source,
    c: &Checker,
) -> Result<Law, CaseError> {
    match file {
        LawFile::Sinusoid {
            amplitude,
            period,
            phase,
        } => {
            for (field, value) in [("amplitude", *amplitude), ("phase", *phase)] {
                if !value.is_finite() {
                    return Err(c.err(
                        format!("{key}.sinusoid.{field}"),
                        format!("must be a finite number (got {value})"),
                    ));
                }
            }
            Ok(Law::Sinusoid {
                amplitude: *amplitude,
                period: c.positive(&format!("{key}.sinusoid.period"), *period)?,
                phase: *phase,
            })
        }
        LawFile::Polynomial(coefficients) => {
            if coefficients.is_empty() || coefficients.iter().any(|v| !v.is_finite()) {
                return Err(c.err(
                    format!("{key}.polynomial"),
                    format!("must be a list of finite coefficients from the constant term up (got {coefficients:?})"),
                ));
            }
            Ok(Law::Polynomial(coefficients.clone()))
        }
        LawFile::Table(path) => {
            let full = source.base.join(&*path);
            let full = full.canonicalize().unwrap_or(full);
            let spline =
                table(&full, end_time).map_err(|message| c.err(format!("{key}.table"), message))?;
            *path = full.display().to_string();
            Ok(Law::Table(spline))
        }
    }
}

/// The spline through the (time, value) rows of the CSV file at `path`: `#` lines and one
/// header line are skipped; times must increase and span [0, end_time].
fn table(path: &Path, end_time: f64) -> Result<CubicSpline, String> {
    let name = path.display();
    let text =
        std::fs::read_to_string(path).map_err(|e| format!("cannot read the table {name}: {e}"))?;
    let (mut t, mut y) = (Vec::new(), Vec::new());
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let numbers: Option<Vec<f64>> = fields.iter().map(|f| f.parse().ok()).collect();
        match numbers {
            Some(v) if v.len() == 2 && v.iter().all(|x| x.is_finite()) => {
                t.push(v[0]);
                y.push(v[1]);
            }
            // One header line before the data.
            None if t.is_empty() && fields.len() == 2 && !text.lines().take(n).any(|l| {
                let l = l.trim();
                !l.is_empty() && !l.starts_with('#')
            }) => {}
            _ => {
                return Err(format!(
                    "{name} line {}: expected two numbers, time [s] and value, separated by a comma (got `{line}`)",
                    n + 1
                ))
            }
        }
    }
    if t.len() < 2 {
        return Err(format!(
            "{name} holds {} rows; a table needs at least 2",
            t.len()
        ));
    }
    if let Some(k) = (1..t.len()).find(|&k| t[k] <= t[k - 1]) {
        return Err(format!(
            "{name}: times must increase, but row {} at t = {} follows t = {}",
            k + 1,
            t[k],
            t[k - 1]
        ));
    }
    let (first, last) = (t[0], t[t.len() - 1]);
    if first > 0.0 || last < end_time {
        return Err(format!(
            "{name} spans t = {first} to {last} s, which does not cover the run's 0 to {end_time} s"
        ));
    }
    Ok(CubicSpline::new(t, y))
}

/// How far beyond the tank, in tank sizes along an axis, moving walls may go.
pub const MAX_SWEEP: f64 = 10.0;

/// What the moving walls do over a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    /// The box they sweep: its lower corner [m].
    pub lower: Vec<f64>,
    /// Its upper corner [m].
    pub upper: Vec<f64>,
    /// The largest speed of a corner of their start box [m/s].
    pub speed: f64,
}

/// Records on `tank` which faces move, how far the fixed walls must continue under the room
/// the moving faces sweep outwards, and the [`Sweep`]: each motion's walls are followed by the
/// corners of their start box at [`instants`] over the run. Walls that would go more than
/// [`MAX_SWEEP`] tank sizes beyond a face on an axis that is not periodic, or that reach no
/// finite position, are refused.
pub(super) fn fit(
    tank: &mut Tank,
    motions: &[WallMotion],
    solids: &[PlacedSolid],
    dp: f64,
    end_time: f64,
    c: &Checker,
) -> Result<(), CaseError> {
    if motions.is_empty() {
        return Ok(());
    }
    for (m, motion) in motions.iter().enumerate() {
        for &(axis, upper) in &motion.faces {
            let slot = &mut tank.moved_by[axis];
            if upper {
                slot.1 = Some(m);
            } else {
                slot.0 = Some(m);
            }
        }
    }
    let dim = tank.size.len();
    let sites = tank.wall_sites(dp);
    let mut swept = Sweep {
        lower: vec![f64::INFINITY; dim],
        upper: vec![f64::NEG_INFINITY; dim],
        speed: 0.0,
    };
    for (m, motion) in motions.iter().enumerate() {
        let mut start = (vec![f64::INFINITY; dim], vec![f64::NEG_INFINITY; dim]);
        let faces = sites
            .iter()
            .filter(|s| s.moved_by == Some(m))
            .map(|s| &s.x[..]);
        let bodies = motion
            .solids
            .iter()
            .flat_map(|&s| solids[s].walls.iter().map(|x| &x[..]));
        for x in faces.chain(bodies) {
            for (a, &v) in x.iter().enumerate().take(dim) {
                start.0[a] = start.0[a].min(v);
                start.1[a] = start.1[a].max(v);
            }
        }
        let times = instants(motion, end_time);
        let reach = match dim {
            2 => sweep::<2>(motion, &start, &times),
            _ => sweep::<3>(motion, &start, &times),
        };
        for a in 0..dim {
            let size = tank.size[a];
            let (lo, hi) = (reach.lower[a], reach.upper[a]);
            let bounded =
                tank.periodic[a] || (lo >= -MAX_SWEEP * size && hi <= (1.0 + MAX_SWEEP) * size);
            if !(lo.is_finite() && hi.is_finite() && bounded && reach.speed.is_finite()) {
                return Err(c.err(
                    format!("motion[{m}]"),
                    format!(
                        "its walls reach {lo:.4e} to {hi:.4e} m along axis {a} over the run, beyond {MAX_SWEEP} tank sizes ({size} m) from the tank's faces: make the motion smaller or the tank larger"
                    ),
                ));
            }
        }
        for &(axis, upper) in &motion.faces {
            let outwards = if upper {
                reach.upper[axis] - start.1[axis]
            } else {
                start.0[axis] - reach.lower[axis]
            };
            let rows = (outwards / dp - 1e-9).ceil().max(0.0) as usize;
            let slot = &mut tank.extension[axis];
            if upper {
                slot.1 = rows;
            } else {
                slot.0 = rows;
            }
        }
        for a in 0..dim {
            swept.lower[a] = swept.lower[a].min(reach.lower[a]);
            swept.upper[a] = swept.upper[a].max(reach.upper[a]);
        }
        swept.speed = swept.speed.max(reach.speed);
    }
    tank.swept = Some(swept);
    Ok(())
}

/// The instants at which a motion is followed over [0, end_time]: evenly spaced, at least 64
/// per period of its fastest sinusoid and 2000 in all (at most 200,000), and every node of its
/// tables.
fn instants(motion: &WallMotion, end_time: f64) -> Vec<f64> {
    let laws = motion
        .translation
        .iter()
        .flatten()
        .chain(motion.rotation.as_ref().map(|r| &r.angle));
    let mut nodes = Vec::new();
    let mut shortest = f64::INFINITY;
    for law in laws {
        match law {
            Law::Sinusoid { period, .. } => shortest = shortest.min(*period),
            Law::Table(spline) => {
                nodes.extend(spline.nodes().filter(|&t| (0.0..=end_time).contains(&t)))
            }
            Law::Polynomial(_) => {}
        }
    }
    let n = (64.0 * end_time / shortest).ceil().clamp(2000.0, 200_000.0) as usize;
    (0..=n)
        .map(|k| end_time * k as f64 / n as f64)
        .chain(nodes)
        .collect()
}

/// The box the corners of the box `start` sweep under `motion` at the instants `times`, and
/// their largest speed.
fn sweep<const D: usize>(
    motion: &WallMotion,
    start: &(Vec<f64>, Vec<f64>),
    times: &[f64],
) -> Sweep {
    let motion = motion.motion::<D>();
    let mut reach = Sweep {
        lower: start.0.clone(),
        upper: start.1.clone(),
        speed: 0.0,
    };
    let corners: Vec<Vector<D>> = (0..1usize << D)
        .map(|corner| {
            Vector::<D>::from_fn(|a, _| {
                if corner >> a & 1 == 0 {
                    start.0[a]
                } else {
                    start.1[a]
                }
            })
        })
        .collect();
    for &t in times {
        let frame = motion.frame(t);
        for x0 in &corners {
            let placed = frame.place(x0);
            for a in 0..D {
                // NaN poisons the box, so the check refuses it.
                reach.lower[a] = if placed.pos[a].is_nan() {
                    f64::NAN
                } else {
                    reach.lower[a].min(placed.pos[a])
                };
                reach.upper[a] = if placed.pos[a].is_nan() {
                    f64::NAN
                } else {
                    reach.upper[a].max(placed.pos[a])
                };
            }
            let speed = placed.vel.norm();
            reach.speed = if speed.is_nan() {
                f64::NAN
            } else {
                reach.speed.max(speed)
            };
        }
    }
    reach
}
