//! Measurements: point pressure and velocity probes, particle probes, the surge front, the
//! column height, wave gauges, the loads on solids and the totals.

use crate::case::{AxisName, Face};
use crate::eos::Eos;
use crate::forces::{Model, Rates};
use crate::kernel::{Kernel, Shape, WendlandC2};
use crate::neighbours::{CellList, NeighbourList};
use crate::particles::{Particles, Vector};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// What a particle probe reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Pressure [Pa].
    #[default]
    Pressure,
    /// Density [kg/m^3].
    Density,
    /// Speed [m/s].
    Speed,
}

/// Which way a front advances along its axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// Towards larger coordinates: the front is the largest one.
    #[default]
    Positive,
    /// Towards smaller coordinates: the front is the smallest one.
    Negative,
}

/// A probe's kind and where it looks.
#[derive(Clone, Debug, PartialEq)]
pub enum ProbeKind {
    /// Shepard-interpolated pressure at a fixed point ([`pressure_at`]); on a tank wall's face
    /// over DBC walls, the load on the face around it ([`face_pressure`]) [Pa].
    Pressure {
        /// The point [m].
        at: Vec<f64>,
    },
    /// A value carried by the fluid particle starting nearest `start`.
    Particle {
        /// Start position [m].
        start: Vec<f64>,
        /// What it reads.
        quantity: Quantity,
    },
    /// Shepard-interpolated fluid velocity at a fixed point, one component ([`velocity_at`])
    /// [m/s].
    Velocity {
        /// The point [m].
        at: Vec<f64>,
        /// The component.
        axis: AxisName,
    },
    /// Surge front along an axis ([`front`]) [m].
    Front {
        /// The axis it advances along.
        axis: AxisName,
        /// Which way.
        direction: Direction,
    },
    /// Column height at the left wall ([`height`]) [m].
    Height,
    /// A wave gauge: the water's surface above the floor at a horizontal position ([`gauge`])
    /// [m].
    Gauge {
        /// Where: x (2D) or (x, y) (3D) [m].
        at: Vec<f64>,
    },
    /// The fluid's force on a named solid along an axis ([`solid_force`]) [N in 3D, N/m in
    /// 2D].
    Force {
        /// The `[[solid]]` by name.
        solid: String,
        /// The component.
        axis: AxisName,
    },
    /// The fluid's moment on a named solid about a point, along an axis (z in 2D)
    /// ([`solid_moment`]) [N m in 3D, N m/m in 2D].
    Moment {
        /// The `[[solid]]` by name.
        solid: String,
        /// The point it is taken about [m].
        about: Vec<f64>,
        /// The component.
        axis: AxisName,
    },
}

/// A named probe, one column of series.csv (`[[probe]]`, by `kind`).
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(from = "ProbeFile", into = "ProbeFile")]
pub struct Probe {
    /// Column name.
    pub name: String,
    /// What it measures.
    pub kind: ProbeKind,
}

/// `[[probe]]` as the case file writes it: the kind as a tag beside the name.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
enum ProbeFile {
    Pressure {
        name: String,
        at: Vec<f64>,
    },
    Particle {
        name: String,
        start: Vec<f64>,
        #[serde(default)]
        quantity: Quantity,
    },
    Velocity {
        name: String,
        at: Vec<f64>,
        axis: AxisName,
    },
    Front {
        name: String,
        #[serde(default = "along_x")]
        axis: AxisName,
        #[serde(default)]
        direction: Direction,
    },
    Height {
        name: String,
    },
    Gauge {
        name: String,
        at: Vec<f64>,
    },
    Force {
        name: String,
        solid: String,
        axis: AxisName,
    },
    Moment {
        name: String,
        solid: String,
        about: Vec<f64>,
        axis: AxisName,
    },
}

/// A front's axis when the file names none: x, the dam breaks' own.
fn along_x() -> AxisName {
    AxisName::X
}

impl From<ProbeFile> for Probe {
    fn from(p: ProbeFile) -> Self {
        let (name, kind) = match p {
            ProbeFile::Pressure { name, at } => (name, ProbeKind::Pressure { at }),
            ProbeFile::Particle {
                name,
                start,
                quantity,
            } => (name, ProbeKind::Particle { start, quantity }),
            ProbeFile::Velocity { name, at, axis } => (name, ProbeKind::Velocity { at, axis }),
            ProbeFile::Front {
                name,
                axis,
                direction,
            } => (name, ProbeKind::Front { axis, direction }),
            ProbeFile::Height { name } => (name, ProbeKind::Height),
            ProbeFile::Gauge { name, at } => (name, ProbeKind::Gauge { at }),
            ProbeFile::Force { name, solid, axis } => (name, ProbeKind::Force { solid, axis }),
            ProbeFile::Moment {
                name,
                solid,
                about,
                axis,
            } => (name, ProbeKind::Moment { solid, about, axis }),
        };
        Self { name, kind }
    }
}

impl From<Probe> for ProbeFile {
    fn from(p: Probe) -> Self {
        let name = p.name;
        match p.kind {
            ProbeKind::Pressure { at } => Self::Pressure { name, at },
            ProbeKind::Particle { start, quantity } => Self::Particle {
                name,
                start,
                quantity,
            },
            ProbeKind::Velocity { at, axis } => Self::Velocity { name, at, axis },
            ProbeKind::Front { axis, direction } => Self::Front {
                name,
                axis,
                direction,
            },
            ProbeKind::Height => Self::Height { name },
            ProbeKind::Gauge { at } => Self::Gauge { name, at },
            ProbeKind::Force { solid, axis } => Self::Force { name, solid, axis },
            ProbeKind::Moment { solid, about, axis } => Self::Moment {
                name,
                solid,
                about,
                axis,
            },
        }
    }
}

/// A probe with its place resolved for a run.
#[derive(Clone, Debug, PartialEq)]
pub enum Resolved<const D: usize> {
    /// Shepard-interpolated fluid pressure at a point.
    Pressure(Vector<D>),
    /// The load on a patch of a DBC wall's face.
    Face(FacePatch<D>),
    /// A quantity of one fluid particle, by its id; dry once it has left through an open
    /// face.
    Particle(u32, Quantity),
    /// One component of the Shepard-interpolated fluid velocity at a point.
    Velocity(Vector<D>, usize),
    /// Surge front along an axis, advancing the way given.
    Front(usize, Direction),
    /// Column height at the left wall.
    Height,
    /// A wave gauge at a point of the floor (its vertical coordinate 0).
    Gauge(Vector<D>),
    /// The force on the solid whose wall particles are these, by their place among the walls
    /// (index - n_fluid, which fluid leaving through an open face does not change), along this
    /// axis.
    Force(std::ops::Range<usize>, usize),
    /// The moment on the solid whose wall particles are these, by their place among the walls,
    /// about a point, along an axis (2 in 2D: z).
    Moment(std::ops::Range<usize>, Vector<D>, usize),
}

/// One row of measurements.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Simulated time [s].
    pub t: f64,
    /// One value per probe, in case order.
    pub values: Vec<f64>,
    /// Per probe: the point was dry (value reported as 0).
    pub dry: Vec<bool>,
    /// Total fluid mass [kg] (per metre of span in 2D).
    pub mass: f64,
    /// Fluid kinetic energy [J].
    pub kinetic_energy: f64,
    /// Fluid potential energy above the floor [J].
    pub potential_energy: f64,
    /// Fluid compression energy, sum_i m_i e(rho_i) ([`Eos::compression_energy`]) [J].
    pub compression_energy: f64,
}

/// Shepard pressure at `x` over fluid and wall particles,
/// p(x) = sum_j p_j W(x - x_j) V_j / sum_j W(x - x_j) V_j with V_j = `volume(j)` (the pair
/// sums' volumes), or `None` where the point is dry.
///
/// Walls are included because the wall model gives them the pressure the fluid feels at the
/// boundary (Adami: the hydrostatic extrapolation of the fluid's); with fluid alone a point
/// within h of a floor averages particles that sit on average above it and reads low by about
/// rho g h / 4.
///
/// Dryness is judged with `wetness`, a Wendland C2 kernel with the run kernel's support, whose
/// lattice sums are close to 1 at any point: a spiky kernel's sum (rational, large kappa) swings
/// with the distance to the nearest particle. The point is wet when the fluid fills at least
/// half of the support the walls leave open, sum_f Ww V_f >= 0.5 (1 - sum_w Ww V_w); away from
/// walls that is sum_f W V_f >= 0.5 (DualSPHysics's MeasureTool threshold).
pub fn pressure_at<const D: usize, S: Shape>(
    x: &Vector<D>,
    pt: &Particles<D>,
    cells: &CellList<D>,
    kernel: &Kernel<S>,
    wetness: &Kernel<WendlandC2>,
    volume: impl Fn(usize) -> f64,
) -> Option<f64> {
    shepard_at(
        x,
        pt,
        cells,
        kernel,
        wetness,
        volume,
        |_| true,
        0.0,
        |j| pt.p[j],
    )
}

/// Shepard velocity at `x` over the fluid particles,
/// u(x) = sum_f u_f W(x - x_f) V_f / sum_f W(x - x_f) V_f, or `None` where the point is dry
/// (judged as [`pressure_at`] judges it). The walls do not count: their velocities are the
/// wall models' mirror values, not the water's.
pub fn velocity_at<const D: usize, S: Shape>(
    x: &Vector<D>,
    pt: &Particles<D>,
    cells: &CellList<D>,
    kernel: &Kernel<S>,
    wetness: &Kernel<WendlandC2>,
    volume: impl Fn(usize) -> f64,
) -> Option<Vector<D>> {
    let fluid = |j: usize| j < pt.n_fluid;
    shepard_at(
        x,
        pt,
        cells,
        kernel,
        wetness,
        volume,
        fluid,
        Vector::zeros(),
        |j| pt.vel[j],
    )
}

/// The Shepard interpolation at `x` of `value` over the particles `counts` admits, or `None`
/// where the point is dry ([`pressure_at`] says when); `zero` is `value`'s zero.
#[allow(clippy::too_many_arguments)]
fn shepard_at<const D: usize, S: Shape, T>(
    x: &Vector<D>,
    pt: &Particles<D>,
    cells: &CellList<D>,
    kernel: &Kernel<S>,
    wetness: &Kernel<WendlandC2>,
    volume: impl Fn(usize) -> f64,
    counts: impl Fn(usize) -> bool,
    zero: T,
    value: impl Fn(usize) -> T,
) -> Option<T>
where
    T: std::ops::AddAssign + std::ops::Mul<f64, Output = T> + std::ops::Div<f64, Output = T>,
{
    let (mut sum, mut weighted, mut fluid_wet, mut wall_wet) = (0.0, zero, 0.0, 0.0);
    let radius = kernel.radius().max(wetness.radius());
    cells.for_each_near(x, radius, &pt.pos, |j, _, r2| {
        let (r, volume) = (r2.sqrt(), volume(j));
        if counts(j) {
            let wv = kernel.w(r) * volume;
            sum += wv;
            weighted += value(j) * wv;
        }
        if j < pt.n_fluid {
            fluid_wet += wetness.w(r) * volume;
        } else {
            wall_wet += wetness.w(r) * volume;
        }
    });
    (sum > 0.0 && fluid_wet >= 0.5 * (1.0 - wall_wet)).then(|| weighted / sum)
}

/// A sensor on a tank wall's face: the wall particles behind a square of side `side` on the
/// face centred on the sensor's point (a strip in 2D, per metre of span), each weighed by the
/// share of its lattice cell's face, of side dp, inside the square, so that the weights of a
/// flat wall add up to the square's area over dp^(D-1) wherever the point lies on the lattice.
#[derive(Clone, Debug, PartialEq)]
pub struct FacePatch<const D: usize> {
    /// (wall particle, weight), by the particle's place among the walls (index - n_fluid),
    /// which fluid leaving through an open face does not change.
    members: Vec<(usize, f64)>,
    /// Unit normal from the fluid into the wall.
    normal: Vector<D>,
    /// The square's area [m^(D-1)].
    area: f64,
}

impl<const D: usize> FacePatch<D> {
    /// The patch of side `side` at `at` on the tank's `face`, over the wall particles of `pt`
    /// on a lattice of spacing `dp`.
    pub fn new(at: &Vector<D>, face: Face, side: f64, pt: &Particles<D>, dp: f64) -> Self {
        let Face {
            axis,
            at: plane,
            upper,
        } = face;
        let overlap = |x: f64, c: f64| {
            let lo = (x - 0.5 * dp).max(c - 0.5 * side);
            let hi = (x + 0.5 * dp).min(c + 0.5 * side);
            (hi - lo).max(0.0) / dp
        };
        let members = (pt.n_fluid..pt.len())
            .filter(|&w| (pt.pos[w][axis] > plane) == upper && pt.pos[w][axis] != plane)
            .map(|w| {
                // The wall particle's image nearest the sensor, on a periodic axis.
                let x = at + pt.space.delta(&pt.pos[w], at);
                let weight = (0..D)
                    .filter(|&b| b != axis)
                    .map(|b| overlap(x[b], at[b]))
                    .product::<f64>();
                (w - pt.n_fluid, weight)
            })
            .filter(|&(_, weight)| weight > 0.0)
            .collect();
        let mut normal = Vector::zeros();
        normal[axis] = if upper { 1.0 } else { -1.0 };
        Self {
            members,
            normal,
            area: side.powi(D as i32 - 1),
        }
    }

    /// The weight of wall particle `w` (its place among the walls).
    fn weight(&self, w: usize) -> Option<f64> {
        self.members
            .binary_search_by_key(&w, |&(j, _)| j)
            .ok()
            .map(|k| self.members[k].1)
    }
}

/// The pressure on a DBC wall's face under `patch`, p = n . sum_w c_w F_w / A: the force the
/// fluid puts on its wall particles ([`Model::wall_reaction`], the reaction to what the wall
/// pairs do to the fluid), each weighed by its share c_w of the sensor, along the normal n
/// into the wall, over the sensor's area A; `None` where no fluid particle is within reach of
/// the patch. A DBC wall holds the fluid about 1.5 dp off its first layer, so no point on its
/// face is wet; the load is what a sensor there feels. In still water it is the weight above
/// the sensor, rho0 g depth, whatever the kernel's lattice sum.
pub fn face_pressure<const D: usize, S: Shape>(
    patch: &FacePatch<D>,
    pt: &Particles<D>,
    nb: &NeighbourList,
    model: &Model<D, S>,
    rates: &Rates<D>,
) -> Option<f64> {
    let walls = patch.members.iter().map(|&(w, _)| pt.n_fluid + w);
    let force = wall_load(
        walls,
        |w| patch.weight(w - pt.n_fluid),
        pt,
        nb,
        model,
        rates,
    )?;
    Some(force.dot(&patch.normal) / patch.area)
}

/// The force of the fluid on the solid whose wall particles are `walls`, F = sum_i F_i: each
/// fluid particle's reaction on them ([`Model::wall_reaction`], every wall particle of the
/// solid weighing 1), over the fluid particles within reach of one. Pressure and viscous
/// stress both count, and the walls' answer; in still water F is the buoyancy rho0 g V of a
/// submerged solid of volume V. Zero when no fluid is near.
pub fn solid_force<const D: usize, S: Shape>(
    walls: &std::ops::Range<usize>,
    pt: &Particles<D>,
    nb: &NeighbourList,
    model: &Model<D, S>,
    rates: &Rates<D>,
) -> Vector<D> {
    let weight = |w: usize| walls.contains(&w).then_some(1.0);
    wall_load(walls.clone(), weight, pt, nb, model, rates).unwrap_or_else(Vector::zeros)
}

/// The moment of the fluid on the solid whose wall particles are `walls` about the point `a`,
/// component `axis` (x, y, z = 0, 1, 2; 2 in 2D), M = sum_w (r_w - a) x F_w with F_w the load
/// on wall particle w as in [`solid_force`]: for (axis, j, k) in cyclic order,
/// M_axis = sum_w (r_w - a)_j F_w,k - (r_w - a)_k F_w,j, each sum one [`wall_load`] with the
/// lever arm as the weight. Zero when no fluid is near.
pub fn solid_moment<const D: usize, S: Shape>(
    walls: &std::ops::Range<usize>,
    a: &Vector<D>,
    axis: usize,
    pt: &Particles<D>,
    nb: &NeighbourList,
    model: &Model<D, S>,
    rates: &Rates<D>,
) -> f64 {
    let (j, k) = ((axis + 1) % 3, (axis + 2) % 3);
    let arm = |c: usize| move |w: usize| walls.contains(&w).then(|| pt.pos[w][c] - a[c]);
    let along = |c: usize| {
        wall_load(walls.clone(), arm(c), pt, nb, model, rates).unwrap_or_else(Vector::zeros)
    };
    along(j)[k] - along(k)[j]
}

/// sum_i [`Model::wall_reaction`] of the fluid particles i within reach of the wall particles
/// `walls`, each wall particle w weighing `weight(w)`; `None` when no fluid particle is near.
/// Each particle's share is taken in parallel and the shares summed in the particles' order,
/// so the load is bit-identical on any number of threads.
fn wall_load<const D: usize, S: Shape>(
    walls: impl Iterator<Item = usize>,
    weight: impl Fn(usize) -> Option<f64> + Sync,
    pt: &Particles<D>,
    nb: &NeighbourList,
    model: &Model<D, S>,
    rates: &Rates<D>,
) -> Option<Vector<D>> {
    let radius2 = model.kernel.radius().powi(2);
    let mut fluid: Vec<usize> = walls
        .flat_map(|w| {
            nb.of(w)
                .iter()
                .map(|&f| f as usize)
                .filter(move |&f| f < pt.n_fluid && pt.separation(f, w).norm_squared() < radius2)
        })
        .collect();
    if fluid.is_empty() {
        return None;
    }
    fluid.sort_unstable();
    fluid.dedup();
    let shares: Vec<Vector<D>> = fluid
        .par_iter()
        .map(|&i| model.wall_reaction(pt, nb, rates, i, &weight))
        .collect();
    Some(shares.iter().sum())
}

/// The front along `axis`: the largest coordinate on it (the smallest, advancing in the
/// negative direction) of the fluid particles with at least 3 fluid neighbours within the
/// support (isolated splashes do not count); `None` when there is none.
pub fn front<const D: usize, S: Shape>(
    pt: &Particles<D>,
    cells: &CellList<D>,
    kernel: &Kernel<S>,
    axis: usize,
    direction: Direction,
) -> Option<f64> {
    let sign = match direction {
        Direction::Positive => 1.0,
        Direction::Negative => -1.0,
    };
    (0..pt.n_fluid)
        .into_par_iter()
        .filter(|&i| {
            let mut count = 0;
            cells.for_each_near(&pt.pos[i], kernel.radius(), &pt.pos, |j, _, _| {
                if j < pt.n_fluid && j != i {
                    count += 1;
                }
            });
            count >= 3
        })
        .map(|i| sign * pt.pos[i][axis])
        .max_by(f64::total_cmp)
        .map(|x| sign * x)
}

/// The largest height of fluid particles within `dp` of the left wall face (x = 0).
pub fn height<const D: usize>(pt: &Particles<D>, dp: f64) -> f64 {
    pt.pos[..pt.n_fluid]
        .par_iter()
        .filter(|x| x[0] < dp)
        .map(|x| x[D - 1])
        .reduce(|| 0.0, f64::max)
}

/// A wave gauge at the floor point `at`: the top of the water column standing on the floor
/// there, the fluid particles within `dp` horizontally taken from the lowest up while each is
/// within 2 dp of the one below (spray above a gap is not the surface), plus half a spacing
/// (a particle stands for the dp-thick layer around it). `None` where no water stands within
/// 2 dp of the floor.
pub fn gauge<const D: usize>(pt: &Particles<D>, at: &Vector<D>, dp: f64) -> Option<f64> {
    let up = D - 1;
    let mut heights: Vec<f64> = pt.pos[..pt.n_fluid]
        .par_iter()
        .filter_map(|x| {
            let mut r = pt.space.delta(x, at);
            r[up] = 0.0;
            (r.norm() <= dp).then_some(x[up])
        })
        .collect();
    heights.sort_by(f64::total_cmp);
    let mut top = *heights.first()?;
    if top > 2.0 * dp {
        return None;
    }
    for &y in &heights[1..] {
        if y - top > 2.0 * dp {
            break;
        }
        top = y;
    }
    Some(top + 0.5 * dp)
}

/// The value of `quantity` carried by fluid particle `i`.
pub fn particle<const D: usize>(pt: &Particles<D>, i: usize, quantity: Quantity) -> f64 {
    match quantity {
        Quantity::Pressure => pt.p[i],
        Quantity::Density => pt.rho[i],
        Quantity::Speed => pt.vel[i].norm(),
    }
}

/// The fluid's totals: mass, kinetic, potential and compression energy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Totals {
    /// Mass [kg].
    pub mass: f64,
    /// sum_i m_i |v_i|^2 / 2 [J].
    pub kinetic: f64,
    /// sum_i m_i g z_i above the floor [J].
    pub potential: f64,
    /// sum_i m_i e(rho_i) [J].
    pub compression: f64,
}

/// The fluid's totals, summed in index order (so the result does not depend on the thread
/// count). Walls at rest do no work and gravity is conservative, so without a body force or a
/// moving wall kinetic + potential + compression energy only falls in the equations of
/// motion, by viscosity; the discrete model's wall and diffusion terms add a small noise to that.
pub fn totals<const D: usize>(pt: &Particles<D>, gravity: f64, eos: &Eos) -> Totals {
    let mut t = Totals {
        mass: 0.0,
        kinetic: 0.0,
        potential: 0.0,
        compression: 0.0,
    };
    for i in 0..pt.n_fluid {
        let m = pt.mass[i];
        t.mass += m;
        t.kinetic += 0.5 * m * pt.vel[i].norm_squared();
        t.potential += m * gravity * pt.pos[i][D - 1];
        t.compression += m * eos.compression_energy(pt.rho[i]);
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::Normalised;

    /// A gauge reads the top of the column standing on the floor within dp of it, plus half a
    /// spacing: a drop above a gap, a column beyond dp and a column off the floor are not it.
    #[test]
    fn a_gauge_reads_the_column_standing_on_the_floor() {
        let dp = 0.01;
        let mut pt = Particles::<2>::default();
        let mut add = |x: f64, y: f64| pt.push(Vector::<2>::new(x, y), 1000.0, 0.0, 0.1);
        for k in 0..30 {
            add(1.995, 0.005 + k as f64 * dp);
            add(2.005, 0.005 + k as f64 * dp);
            add(2.2, 0.005 + 1.9 * k as f64 * dp);
        }
        add(2.003, 0.5); // spray
        add(3.0, 0.2); // a drop in the air
        pt.n_fluid = pt.len();
        let at = |x: f64| Vector::<2>::new(x, 0.0);
        let h = gauge(&pt, &at(2.0), dp).unwrap();
        assert!((h - (0.005 + 29.0 * dp + 0.5 * dp)).abs() < 1e-12, "{h}");
        assert_eq!(gauge(&pt, &at(3.0), dp), None);
        assert_eq!(gauge(&pt, &at(2.5), dp), None);
        // Rows 1.9 dp apart still make one column.
        let sparse = gauge(&pt, &at(2.2), dp).unwrap();
        assert!(
            (sparse - (0.005 + 1.9 * 29.0 * dp + 0.5 * dp)).abs() < 1e-12,
            "{sparse}"
        );
    }

    /// Fluid on the lattice over 0 < x < 1, 0 < y < 0.5 moving as u = (1 + x, -2 y), with
    /// wall particles three layers below y = 0 moving the other way (a wall model's mirror
    /// values), and its cell list.
    fn shear_flow(dp: f64, h: f64) -> (Particles<2>, CellList<2>) {
        let mut pt = Particles::<2>::default();
        let rows = |n: f64| (0..(n / dp).round() as i64).map(|k| (k as f64 + 0.5) * dp);
        for x in rows(1.0) {
            for y in rows(0.5) {
                pt.push(Vector::<2>::new(x, y), 1000.0, 0.0, 1000.0 * dp * dp);
                let last = pt.len() - 1;
                pt.vel[last] = Vector::<2>::new(1.0 + x, -2.0 * y);
            }
        }
        pt.n_fluid = pt.len();
        for x in rows(1.0) {
            for y in rows(3.0 * dp) {
                pt.push(Vector::<2>::new(x, -y), 1000.0, 0.0, 1000.0 * dp * dp);
                let last = pt.len() - 1;
                pt.vel[last] = Vector::<2>::new(-5.0, 0.0);
            }
        }
        let mut cells = CellList::new(
            Vector::<2>::new(-0.1, -0.1),
            Vector::<2>::new(1.1, 0.6),
            2.0 * h,
            crate::space::Space::closed(),
        );
        cells.build(&pt.pos).expect("inside the grid");
        (pt, cells)
    }

    /// The velocity probe is the Shepard mean of the fluid's velocities: a linear field's value
    /// at a point of the lattice's symmetry, whatever the walls' mirror velocities next to it
    /// (they do not count); dry outside the water; and it reads every component.
    #[test]
    fn a_velocity_probe_reads_the_fluid_s_velocity_at_its_point() {
        let (dp, h) = (0.02, 0.026);
        let (pt, cells) = shear_flow(dp, h);
        let kernel = WendlandC2::for_dim(2).kernel(h, 2);
        let wetness = WendlandC2::for_dim(2).kernel(h, 2);
        let volume = |j: usize| pt.mass[j] / pt.rho[j];
        let at = |x: f64, y: f64| {
            velocity_at(
                &Vector::<2>::new(x, y),
                &pt,
                &cells,
                &kernel,
                &wetness,
                volume,
            )
        };
        // Inside, on a node of the lattice: the symmetric sums reproduce the linear field.
        let u = at(0.51, 0.25).expect("wet");
        assert!(
            (u[0] - 1.51).abs() < 1e-12 && (u[1] + 0.5).abs() < 1e-12,
            "{u}"
        );
        // Next to the wall, its particles (-5 m/s) are left out: one-sided fluid sums read the
        // mean of the rows above, within 2 dp of the floor, so within 2 (2 dp) of -2 y.
        let u = at(0.51, 0.01).expect("wet");
        assert!((u[0] - 1.51).abs() < 1e-12, "{u}");
        assert!(u[1] < 0.0 && u[1] > -2.0 * 2.0 * 2.0 * dp, "{u}");
        assert_eq!(at(0.5, 0.58), None, "above the water");
    }

    /// The front along each axis and each way is the outermost particle with 3 neighbours:
    /// a lone splash beyond it does not count.
    #[test]
    fn the_front_is_the_outermost_connected_particle_along_its_axis() {
        let (dp, h) = (0.02, 0.026);
        let (mut pt, _) = shear_flow(dp, h);
        pt.push(Vector::<2>::new(-0.05, 0.3), 1000.0, 0.0, 1.0); // a splash
        let last = pt.len() - 1;
        pt.pos.swap(pt.n_fluid, last);
        pt.n_fluid += 1;
        let mut cells = CellList::new(
            Vector::<2>::new(-0.1, -0.1),
            Vector::<2>::new(1.1, 0.6),
            2.0 * h,
            crate::space::Space::closed(),
        );
        cells.build(&pt.pos).expect("inside the grid");
        let kernel = WendlandC2::for_dim(2).kernel(h, 2);
        let front = |axis, direction| front(&pt, &cells, &kernel, axis, direction).unwrap();
        assert!((front(0, Direction::Positive) - (1.0 - 0.5 * dp)).abs() < 1e-12);
        assert!((front(0, Direction::Negative) - 0.5 * dp).abs() < 1e-12);
        assert!((front(1, Direction::Positive) - (0.5 - 0.5 * dp)).abs() < 1e-12);
        assert!((front(1, Direction::Negative) - 0.5 * dp).abs() < 1e-12);
    }

    /// Wall particles on a lattice of spacing dp beyond the face x = 0, three layers deep, over
    /// -1 < y, z < 1 (z only in 3D).
    fn wall<const D: usize>(dp: f64) -> Particles<D> {
        let n = (2.0 / dp) as i64;
        let mut pt = Particles::<D>::default();
        for layer in 0..3 {
            for a in 0..n {
                for b in 0..if D == 3 { n } else { 1 } {
                    let mut x = Vector::<D>::zeros();
                    x[0] = -(layer as f64 + 0.5) * dp;
                    x[1] = -1.0 + (a as f64 + 0.5) * dp;
                    if D == 3 {
                        x[2] = -1.0 + (b as f64 + 0.5) * dp;
                    }
                    pt.push(x, 1000.0, 0.0, 1.0);
                }
            }
        }
        pt
    }

    /// Wherever the sensor lies on the lattice, its weights add up to its area over the cell
    /// face dp^(D-1), per layer, and it lies on the wall side of the face.
    #[test]
    fn a_face_patch_weighs_the_cells_under_it_to_its_area() {
        fn check<const D: usize>() {
            let dp = 0.1;
            let pt = wall::<D>(dp);
            let face = Face {
                axis: 0,
                at: 0.0,
                upper: false,
            };
            for offset in [0.0, 0.013, 0.05, 0.077] {
                let mut at = Vector::<D>::zeros();
                at[1] = offset;
                let patch = FacePatch::new(&at, face, 0.26, &pt, dp);
                let sum: f64 = patch.members.iter().map(|m| m.1).sum();
                let cells = patch.area / dp.powi(D as i32 - 1);
                assert!((sum / 3.0 - cells).abs() < 1e-9, "{D}D at {offset}: {sum}");
                assert_eq!(patch.normal[0], -1.0);
            }
        }
        check::<2>();
        check::<3>();
    }
}
