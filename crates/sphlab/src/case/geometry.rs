//! `[tank]`, `[[fluid_block]]` and `[[fluid_region]]`: the box of walls and the fluid inside it.

use super::check::Checker;
use super::motion::Sweep;
use super::{AxisName, BlockFile, CaseError, FaceName, RegionFile, Source, TankFile};
use crate::analytic::TaylorGreen;
use crate::solid::Solid;

/// The most wall layers a case may ask for (the widest kernel support at the largest h / dp
/// needs 30).
pub const MAX_WALL_LAYERS: usize = 32;

/// The tank: an inner box [0, size] with some faces closed by walls.
#[derive(Clone, Debug, PartialEq)]
pub struct Tank {
    /// Inner size per axis [m].
    pub size: Vec<f64>,
    /// Per axis: (lower face closed, upper face closed).
    pub closed: Vec<(bool, bool)>,
    /// Per axis: periodic, its period the tank's size (such an axis has no wall).
    pub periodic: Vec<bool>,
    /// Per axis: (lower face open, upper face open); a fluid particle beyond an open face
    /// leaves the run. An open face is neither closed nor on a periodic axis.
    pub open: Vec<(bool, bool)>,
    /// Layers of wall particles.
    pub layers: usize,
    /// Per axis: the [[motion]] that moves the (lower, upper) face, if one does.
    pub moved_by: Vec<(Option<usize>, Option<usize>)>,
    /// Per axis: extra rows of the fixed walls beyond the (lower, upper) face, under the
    /// room a moving face sweeps outwards, so that the fluid following it keeps a floor.
    pub extension: Vec<(usize, usize)>,
    /// What the moving walls sweep over the run, if any moves.
    pub swept: Option<Sweep>,
}

/// A coordinate of the tank's lattice along one axis and, beyond a closed face, the face's side
/// (upper or not) and the row's depth in rows from it.
type LatticeRow = (f64, Option<(bool, usize)>);

/// A wall particle of the tank: where it starts and the motion that moves it.
#[derive(Clone, Debug, PartialEq)]
pub struct WallSite {
    /// Its start position [m].
    pub x: Vec<f64>,
    /// The index of the [[motion]] that moves it; `None` for a fixed wall.
    pub moved_by: Option<usize>,
}

/// A closed face of the tank: the axis it is normal to, its coordinate on that axis, and
/// whether the wall lies beyond it towards +axis (an upper face).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Face {
    /// The axis it is normal to.
    pub axis: usize,
    /// Its coordinate on that axis [m]: 0 or the tank's size.
    pub at: f64,
    /// The wall lies towards +axis.
    pub upper: bool,
}

impl Tank {
    /// The number of its wall particles at spacing `dp`: `layers` rows beyond each closed
    /// face, on the lattice that fills the tank with round(size / dp) cells per axis (and the
    /// corners), and the [`Tank::extension`] rows.
    pub fn wall_particles(&self, dp: f64) -> usize {
        if self.extension.iter().any(|&(lo, hi)| lo + hi > 0) {
            return self.wall_sites(dp).len();
        }
        let inside = |a: usize| self.cells(a, dp);
        let with_walls: usize = (0..self.size.len())
            .map(|a| {
                inside(a) + self.layers * (self.closed[a].0 as usize + self.closed[a].1 as usize)
            })
            .product();
        with_walls - (0..self.size.len()).map(inside).product::<usize>()
    }

    /// The cells of its inner lattice along `axis` at spacing `dp`: size / dp rounded, at least
    /// one. The lattice's spacing along the axis is size over that, within rounding of dp; the
    /// tank's wall particles and the solids' sit on it.
    pub fn cells(&self, axis: usize, dp: f64) -> usize {
        ((self.size[axis] / dp).round() as usize).max(1)
    }

    /// Every wall particle at spacing `dp`, first axis fastest: `layers` rows beyond each
    /// closed face on the lattice of [`Tank::wall_particles`], the fixed walls continued by
    /// their [`Tank::extension`] rows. A particle beyond faces of one motion only moves with
    /// it; one beyond a fixed face (a corner) stays.
    pub fn wall_sites(&self, dp: f64) -> Vec<WallSite> {
        let dim = self.size.len();
        // Per axis, the coordinates with, for a wall row, its side and depth in rows.
        let axes: Vec<Vec<LatticeRow>> = (0..dim)
            .map(|axis| {
                let size = self.size[axis];
                let n = self.cells(axis, dp);
                let spacing = size / n as f64;
                let (lo, hi) = self.closed[axis];
                let (ext_lo, ext_hi) = self.extension[axis];
                let rows = |closed: bool, ext: usize| if closed { self.layers + ext } else { 0 };
                let below = (0..rows(lo, ext_lo))
                    .rev()
                    .map(|k| (-dp * (k as f64 + 0.5), Some((false, k))));
                let inside = (0..n).map(|k| (spacing * (k as f64 + 0.5), None));
                let above =
                    (0..rows(hi, ext_hi)).map(|k| (size + dp * (k as f64 + 0.5), Some((true, k))));
                below.chain(inside).chain(above).collect()
            })
            .collect();
        // The first axis fastest; where no other axis is in a wall row, only the first axis's
        // wall rows (so the interior is not walked).
        let first_walls: Vec<usize> = (0..axes[0].len())
            .filter(|&k| axes[0][k].1.is_some())
            .collect();
        let all_first: Vec<usize> = (0..axes[0].len()).collect();
        let outer: usize = axes[1..].iter().map(Vec::len).product();
        let mut sites = Vec::new();
        let mut beyond = Vec::with_capacity(dim);
        for mut flat in 0..outer {
            let mut rows = Vec::with_capacity(dim);
            rows.push(axes[0][0]);
            for coords in &axes[1..] {
                rows.push(coords[flat % coords.len()]);
                flat /= coords.len();
            }
            let outer_wall = rows[1..].iter().any(|r| r.1.is_some());
            let firsts = if outer_wall { &all_first } else { &first_walls };
            for &k in firsts {
                rows[0] = axes[0][k];
                beyond.clear();
                beyond.extend(
                    rows.iter()
                        .enumerate()
                        .filter_map(|(axis, r)| r.1.map(|(upper, depth)| (axis, upper, depth))),
                );
                let owner = |&(axis, upper, _): &(usize, bool, usize)| {
                    let (lo, hi) = self.moved_by[axis];
                    if upper {
                        hi
                    } else {
                        lo
                    }
                };
                let first = owner(&beyond[0]);
                let moved_by = match first {
                    Some(m) if beyond.iter().all(|b| owner(b) == Some(m)) => Some(m),
                    _ => None,
                };
                if moved_by.is_some() && beyond.iter().any(|&(_, _, depth)| depth >= self.layers) {
                    // An extension row beyond a moving face only: the face's own wall is its
                    // `layers` rows.
                    continue;
                }
                sites.push(WallSite {
                    x: rows.iter().map(|r| r.0).collect(),
                    moved_by,
                });
            }
        }
        sites
    }

    /// The closed face the point `x` lies on, within `tol` [m], if any.
    pub fn face_at(&self, x: &[f64], tol: f64) -> Option<Face> {
        (0..self.size.len()).find_map(|axis| {
            let (lo, hi) = self.closed[axis];
            let face = |at: f64, upper| Face { axis, at, upper };
            if lo && x[axis].abs() <= tol {
                Some(face(0.0, false))
            } else if hi && (x[axis] - self.size[axis]).abs() <= tol {
                Some(face(self.size[axis], true))
            } else {
                None
            }
        })
    }
}

/// Fluid on the dp lattice of an axis-aligned box: the whole box (a `[[fluid_block]]`) or the
/// inside of a shape in it (a `[[fluid_region]]`, the box its bounds).
#[derive(Clone, Debug)]
pub struct Block {
    /// Lower corner [m].
    pub min: Vec<f64>,
    /// Upper corner [m].
    pub max: Vec<f64>,
    /// Its initial flow.
    pub flow: InitialFlow,
    /// The shape whose inside holds the fluid; `None` fills the box.
    pub shape: Option<Solid>,
}

/// The flow a fluid block starts with.
#[derive(Clone, Debug, PartialEq)]
pub enum InitialFlow {
    /// Every particle at this velocity [m/s], at the hydrostatic pressure under the top of its
    /// block or region.
    Uniform(Vec<f64>),
    /// Every particle at this velocity [m/s] at zero pressure (the rest density): water in free
    /// fall, as a drop or a jet.
    Unloaded(Vec<f64>),
    /// Taylor-Green vortices over the block, with their pressure (no gravity).
    TaylorGreen(TaylorGreen),
}

impl InitialFlow {
    /// Whether the block starts at rest.
    pub fn at_rest(&self) -> bool {
        match self {
            InitialFlow::Uniform(v) | InitialFlow::Unloaded(v) => v.iter().all(|&v| v == 0.0),
            InitialFlow::TaylorGreen(_) => false,
        }
    }

    /// The Taylor-Green vortices it starts with, if it does.
    pub fn vortices(&self) -> Option<TaylorGreen> {
        match self {
            InitialFlow::TaylorGreen(v) => Some(*v),
            InitialFlow::Uniform(_) | InitialFlow::Unloaded(_) => None,
        }
    }
}

impl Block {
    /// The fluid particles it holds at spacing `dp`, before the solids take theirs: for a box
    /// the product over the axes of its size in dp, rounded; for a shape its sites.
    pub fn particles(&self, dp: f64) -> f64 {
        if self.shape.is_some() {
            return self.sites(dp).count() as f64;
        }
        self.min
            .iter()
            .zip(&self.max)
            .map(|(lo, hi)| ((hi - lo) / dp).round())
            .product()
    }

    /// Whether the point `x` lies in it: in its box and, for a shape, inside the shape.
    pub fn holds(&self, x: &[f64]) -> bool {
        (0..self.min.len()).all(|a| x[a] >= self.min[a] && x[a] <= self.max[a]) && self.in_shape(x)
    }

    /// Whether `x` is inside its shape (any point is, without one).
    fn in_shape(&self, x: &[f64]) -> bool {
        self.shape.as_ref().is_none_or(|s| s.depth(x) > 0.0)
    }

    /// The horizontal area of its top row of sites at spacing `dp`: dp^(d-1) for each site
    /// less than dp under its top.
    pub fn top_row_area(&self, dp: f64) -> f64 {
        let up = self.min.len() - 1;
        let top = self.max[up] - dp;
        let sites = self.sites(dp).filter(|x| x[up] > top).count();
        sites as f64 * dp.powi(up as i32)
    }

    /// Its lattice sites at spacing `dp`, the first dp/2 from its box's lower faces: per axis
    /// min + dp (k + 1/2) while within max, the first axis fastest; for a shape, those inside
    /// it.
    pub fn sites(&self, dp: f64) -> impl Iterator<Item = Vec<f64>> + '_ {
        let axes: Vec<Vec<f64>> = self
            .min
            .iter()
            .zip(&self.max)
            .map(|(&lo, &hi)| {
                let n = ((hi - lo) / dp + 1e-6).floor() as usize;
                (0..n).map(|k| lo + dp * (k as f64 + 0.5)).collect()
            })
            .collect();
        crate::solid::lattice(axes).filter(|x| self.in_shape(x))
    }
}

impl FaceName {
    /// The face normal to `axis` on its `upper` or lower side, in `dim` dimensions.
    pub fn at(axis: usize, upper: bool, dim: usize) -> Self {
        use FaceName::*;
        [Left, Right, Bottom, Top, Front, Back]
            .into_iter()
            .find(|&f| face_axis(f, dim) == Some((axis, upper)))
            .expect("every axis of 2 or 3 dimensions has two faces")
    }

    /// Its name in a case file.
    pub fn as_str(self) -> &'static str {
        match self {
            FaceName::Left => "left",
            FaceName::Right => "right",
            FaceName::Bottom => "bottom",
            FaceName::Top => "top",
            FaceName::Front => "front",
            FaceName::Back => "back",
        }
    }
}

/// Face name -> (axis, upper side), for a dimension.
pub(super) fn face_axis(face: FaceName, dim: usize) -> Option<(usize, bool)> {
    let up = dim - 1;
    match (face, dim) {
        (FaceName::Left, _) => Some((0, false)),
        (FaceName::Right, _) => Some((0, true)),
        (FaceName::Bottom, _) => Some((up, false)),
        (FaceName::Top, _) => Some((up, true)),
        (FaceName::Front, 3) => Some((1, false)),
        (FaceName::Back, 3) => Some((1, true)),
        _ => None,
    }
}

pub(super) fn face_names(dim: usize) -> &'static str {
    if dim == 2 {
        "left, right, bottom, top"
    } else {
        "left, right, front, back, bottom, top"
    }
}

fn axis_names(dim: usize) -> &'static str {
    if dim == 2 {
        "x, y"
    } else {
        "x, y, z"
    }
}

/// The faces `names` of the case file's `key` as per-axis (lower, upper) flags: each one that
/// exists in the dimension, named once and not on a `periodic` axis (which it would `verb`).
fn faces(
    names: &[FaceName],
    key: &str,
    verb: &str,
    periodic: &[bool],
    c: &Checker,
) -> Result<Vec<(bool, bool)>, CaseError> {
    let dim = periodic.len();
    let mut flags = vec![(false, false); dim];
    for face in names {
        let (axis, upper) = face_axis(*face, dim).ok_or_else(|| {
            c.err(
                key,
                format!(
                    "face {face:?} does not exist in {dim}D; allowed: {}",
                    face_names(dim)
                ),
            )
        })?;
        let slot = if upper {
            &mut flags[axis].1
        } else {
            &mut flags[axis].0
        };
        if *slot {
            return Err(c.err(key, format!("face {face:?} is named twice")));
        }
        if periodic[axis] {
            return Err(c.err(
                key,
                format!(
                    "face {face:?} {verb} the periodic axis {:?}: remove the face, or the axis from tank.periodic",
                    [AxisName::X, AxisName::Y, AxisName::Z][axis]
                ),
            ));
        }
        *slot = true;
    }
    Ok(flags)
}

/// `[tank]` at spacing `dp` for a kernel reaching `support` dp, whose neighbour lists reach
/// `list_radius` m (the width of a cell of the neighbour grid).
pub(super) fn tank(
    t: &TankFile,
    dim: usize,
    dp: f64,
    support: f64,
    list_radius: f64,
    c: &Checker,
) -> Result<Tank, CaseError> {
    let size = c.point("tank.size", &t.size, dim)?;
    for (axis, s) in size.iter().enumerate() {
        c.positive(&format!("tank.size[{axis}]"), *s)?;
    }
    let mut periodic = vec![false; dim];
    for axis in &t.periodic {
        let a = axis.index();
        if a >= dim {
            return Err(c.err(
                "tank.periodic",
                format!(
                    "axis {axis:?} does not exist in {dim}D; allowed: {}",
                    axis_names(dim)
                ),
            ));
        }
        if periodic[a] {
            return Err(c.err("tank.periodic", format!("axis {axis:?} is named twice")));
        }
        periodic[a] = true;
        // The fluid lattice fills floor(size / dp + 1e-6) cells.
        let cells = size[a] / dp;
        if (cells - cells.round()).abs() > 1e-6 {
            return Err(c.err(
                format!("tank.size[{a}]"),
                format!(
                    "must be a whole number of particle spacings on the periodic axis {axis:?} (got {} = {cells:.4} dp at dp = {dp}), or the particles would bunch at the seam",
                    size[a]
                ),
            ));
        }
        // As the neighbour grid counts its cells.
        if ((size[a] / list_radius).floor() as usize) < 3 {
            let need = 3.0 * list_radius;
            return Err(c.err(
                format!("tank.size[{a}]"),
                format!(
                    "a periodic axis must be at least 3 neighbour-search radii long, {need:.4e} m ({:.2} dp) for this kernel and h / dp (got {} = {cells:.2} dp)",
                    need / dp,
                    size[a]
                ),
            ));
        }
    }
    if t.walls.is_empty() && !periodic.contains(&true) {
        return Err(c.err(
            "tank.walls",
            format!(
                "name at least one closed face ({}), or make an axis periodic (tank.periodic)",
                face_names(dim)
            ),
        ));
    }
    let closed = faces(&t.walls, "tank.walls", "closes", &periodic, c)?;
    let open = faces(&t.open, "tank.open", "lies on", &periodic, c)?;
    for face in &t.open {
        let (axis, upper) = face_axis(*face, dim).expect("checked by faces");
        let walled = if upper {
            closed[axis].1
        } else {
            closed[axis].0
        };
        if walled {
            return Err(c.err(
                "tank.open",
                format!(
                    "face {face:?} is closed by a wall (tank.walls): a face is one or the other"
                ),
            ));
        }
    }
    let needed = ((support - 0.5).ceil() as usize).max(1);
    let layers = match t.wall_layers {
        Some(0) => {
            return Err(c.err(
                "tank.wall_layers",
                format!("must be at least 1 ({needed} fill this kernel's support)"),
            ))
        }
        Some(n) if n > MAX_WALL_LAYERS => {
            return Err(c.err(
                "tank.wall_layers",
                format!(
                "must be at most {MAX_WALL_LAYERS} (got {n}; {needed} fill this kernel's support)"
            ),
            ))
        }
        Some(n) => n,
        None => needed,
    };
    Ok(Tank {
        moved_by: vec![(None, None); dim],
        extension: vec![(0, 0); dim],
        swept: None,
        size,
        closed,
        periodic,
        open,
        layers,
    })
}

pub(super) fn blocks(
    blocks: &[BlockFile],
    tank: &Tank,
    dim: usize,
    dp: f64,
    c: &Checker,
) -> Result<Vec<Block>, CaseError> {
    let mut out: Vec<Block> = Vec::new();
    for (k, b) in blocks.iter().enumerate() {
        let key = |field: &str| format!("fluid_block[{k}].{field}");
        let min = c.point(&key("min"), &b.min, dim)?;
        let max = c.point(&key("max"), &b.max, dim)?;
        for axis in 0..dim {
            if max[axis] - min[axis] < dp * (1.0 - 1e-9) {
                return Err(c.err(
                    key("max"),
                    format!("must exceed min by at least one particle spacing dp = {dp} on every axis (axis {axis}: {} to {})", min[axis], max[axis]),
                ));
            }
            let (low_closed, high_closed) = tank.closed[axis];
            let eps = 1e-9 * tank.size[axis];
            for (field, value) in [("min", min[axis]), ("max", max[axis])] {
                let below = value < -eps;
                let above = value > tank.size[axis] + eps;
                if below || above {
                    let what = if (below && low_closed) || (above && high_closed) {
                        "overlaps a wall"
                    } else {
                        "lies outside the tank"
                    };
                    return Err(c.err(
                        key(field),
                        format!(
                            "the block {what}: axis {axis} value {value} is not within the tank's inner extent 0 to {}",
                            tank.size[axis]
                        ),
                    ));
                }
            }
        }
        let flow = match (&b.velocity, b.taylor_green) {
            (Some(_), Some(_)) => {
                return Err(c.err(
                    key("taylor_green"),
                    "the vortices set the velocity: give velocity or taylor_green, not both",
                ))
            }
            (_, Some(_)) if b.hydrostatic.is_some() => {
                return Err(c.err(
                    key("hydrostatic"),
                    "the vortices set the pressure: remove hydrostatic, or taylor_green",
                ))
            }
            (v, None) => uniform(v.as_deref(), b.hydrostatic, dim, &key, c)?,
            (None, Some(speed)) => {
                let speed = c.positive(&key("taylor_green"), speed)?;
                vortices(&min, &max, tank, c, &key("taylor_green"))?;
                InitialFlow::TaylorGreen(TaylorGreen {
                    side: tank.size[0],
                    speed,
                })
            }
        };
        let block = Block {
            min,
            max,
            flow,
            shape: None,
        };
        if let Some(j) = out.iter().position(|other| overlaps(other, &block, dp)) {
            return Err(c.err(
                format!("fluid_block[{k}]"),
                format!("overlaps fluid_block[{j}]: their particles would coincide"),
            ));
        }
        out.push(block);
    }
    Ok(out)
}

/// The `[[fluid_region]]` tables, after `blocks` (the `[[fluid_block]]` ones): each shape
/// inside the tank, at rest or at its `velocity`, overlapping no block or other region.
pub(super) fn regions(
    files: &[RegionFile],
    blocks: &[Block],
    tank: &Tank,
    dim: usize,
    dp: f64,
    source: &Source,
    c: &Checker,
) -> Result<Vec<Block>, CaseError> {
    let mut out: Vec<Block> = Vec::new();
    for (k, r) in files.iter().enumerate() {
        let key = |field: &str| format!("fluid_region[{k}].{field}");
        let name = super::solids::name_of(files, k, |r| r.shape.name(), "fluid_region", c)?;
        let shape = super::solids::shape(&r.shape, name, dim, source, &key, c)?;
        let (min, max) = shape.bounds();
        super::solids::within_particle_cap(
            &min,
            &max,
            &vec![dp; dim],
            dp,
            &format!("fluid region `{name}`"),
            &key("shape"),
            c,
        )?;
        super::solids::inside_tank(
            &min,
            &max,
            tank,
            &format!("fluid region `{name}`"),
            &key("shape"),
            c,
        )?;
        let region = Block {
            min,
            max,
            flow: uniform(r.velocity.as_deref(), r.hydrostatic, dim, &key, c)?,
            shape: Some(shape),
        };
        if region.sites(dp).next().is_none() {
            return Err(c.err(
                key("shape"),
                format!("fluid region `{name}` holds no lattice site at dp = {dp} m: make it larger, or dp smaller"),
            ));
        }
        let others = blocks.iter().map(|b| (b, "fluid_block")).enumerate();
        let earlier = out.iter().map(|b| (b, "fluid_region")).enumerate();
        let mut against = others.chain(earlier);
        if let Some((j, (_, table))) = against.find(|(_, (other, _))| overlaps(other, &region, dp))
        {
            return Err(c.err(
                format!("fluid_region[{k}]"),
                format!(
                    "fluid region `{name}` overlaps {table}[{j}]: their particles would coincide"
                ),
            ));
        }
        out.push(region);
    }
    Ok(out)
}

/// Taylor-Green vortices solve the periodic square: a 2D block filling a square tank that is
/// periodic on both axes.
fn vortices(
    min: &[f64],
    max: &[f64],
    tank: &Tank,
    c: &Checker,
    key: &str,
) -> Result<(), CaseError> {
    let size = &tank.size;
    if size.len() != 2 {
        return Err(c.err(key, "the vortices are 2D: set dim = 2"));
    }
    if !tank.periodic.iter().all(|&p| p) {
        return Err(c.err(
            key,
            "the vortices are periodic: set tank.periodic = [\"x\", \"y\"]",
        ));
    }
    let eps = 1e-9 * size[0];
    if (size[0] - size[1]).abs() > eps {
        return Err(c.err(
            key,
            format!("the vortices fill a square: tank.size is {size:?}"),
        ));
    }
    if (0..2).any(|a| min[a].abs() > eps || (max[a] - size[a]).abs() > eps) {
        return Err(c.err(
            key,
            format!(
                "the vortices fill the tank: the block must span 0 to {} on both axes",
                size[0]
            ),
        ));
    }
    Ok(())
}

/// The uniform flow of a block's or region's `velocity` (default at rest) and `hydrostatic`
/// start (default true).
fn uniform(
    velocity: Option<&[f64]>,
    hydrostatic: Option<bool>,
    dim: usize,
    key: &dyn Fn(&str) -> String,
    c: &Checker,
) -> Result<InitialFlow, CaseError> {
    let v = match velocity {
        Some(v) => c.point(&key("velocity"), v, dim)?,
        None => vec![0.0; dim],
    };
    Ok(if hydrostatic.unwrap_or(true) {
        InitialFlow::Uniform(v)
    } else {
        InitialFlow::Unloaded(v)
    })
}

/// Whether two blocks share space: their boxes do and, when either has a shape, a lattice site
/// at spacing `dp` of a shaped one lies in the other.
fn overlaps(a: &Block, b: &Block, dp: f64) -> bool {
    let boxes = (0..a.min.len()).all(|axis| a.min[axis] < b.max[axis] && b.min[axis] < a.max[axis]);
    if !boxes || (a.shape.is_none() && b.shape.is_none()) {
        return boxes;
    }
    let within =
        |one: &Block, other: &Block| one.shape.is_some() && one.sites(dp).any(|x| other.holds(&x));
    within(a, b) || within(b, a)
}
