//! The initial state (METHOD.md section 4): fluid on a lattice dp/2 from the block faces with
//! hydrostatic density, and wall layers at dp continuing outward from every closed face.

use crate::case::Case;
use crate::eos::Eos;
use crate::particles::{Particles, Vector};

/// The box that particles must stay in: the tank, its wall layers and, beyond open faces,
/// room for splashes (one tank size).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Domain<const D: usize> {
    /// Lower corner [m].
    pub lower: Vector<D>,
    /// Upper corner [m].
    pub upper: Vector<D>,
}

impl<const D: usize> Domain<D> {
    /// The domain of `case`'s tank.
    pub fn of(case: &Case) -> Self {
        let t = &case.tank;
        let thick = t.layers as f64 * case.dp;
        let mut lower = Vector::zeros();
        let mut upper = Vector::zeros();
        for axis in 0..D {
            let (lo, hi) = t.closed[axis];
            lower[axis] = if lo { -thick } else { -t.size[axis] };
            upper[axis] = t.size[axis] + if hi { thick } else { t.size[axis] };
        }
        Self { lower, upper }
    }

    /// True when `x` lies inside.
    pub fn contains(&self, x: &Vector<D>) -> bool {
        (0..D).all(|a| x[a] >= self.lower[a] && x[a] <= self.upper[a])
    }
}

/// Lattice coordinates dp/2 + k dp filling [lo, hi].
fn lattice(lo: f64, hi: f64, dp: f64) -> impl Iterator<Item = f64> {
    let n = ((hi - lo) / dp + 1e-6).floor() as usize;
    (0..n).map(move |k| lo + dp * (k as f64 + 0.5))
}

/// The particles of `case`: fluid with hydrostatic density, then the walls, every particle of
/// mass `mass`. Wall particles start at rest density, or with `hydrostatic_walls` (DBC, whose
/// wall density is a state variable) at the density of the water column over them.
pub fn initial_particles<const D: usize>(
    case: &Case,
    eos: &Eos,
    mass: f64,
    hydrostatic_walls: bool,
) -> Particles<D> {
    let up = D - 1;
    let g = case.fluid.gravity;
    let dp = case.dp;
    let mut particles = Particles::default();
    for block in &case.blocks {
        let axes: Vec<Vec<f64>> = (0..D)
            .map(|a| lattice(block.min[a], block.max[a], dp).collect())
            .collect();
        for index in grid(&axes) {
            let x = Vector::from_fn(|a, _| axes[a][index[a]]);
            let rho = eos.hydrostatic_density(g, block.max[up] - x[up]);
            particles.push(x, rho, eos.pressure(rho), mass);
        }
    }
    particles.n_fluid = particles.len();
    let t = &case.tank;
    let thick = t.layers as f64 * dp;
    let (axes, is_wall): (Vec<Vec<f64>>, Vec<Vec<bool>>) = (0..D)
        .map(|axis| {
            let size = t.size[axis];
            let n = ((size / dp).round() as usize).max(1);
            let spacing = size / n as f64;
            let (lo, hi) = t.closed[axis];
            let below = (0..if lo { t.layers } else { 0 })
                .rev()
                .map(|k| (-dp * (k as f64 + 0.5), true));
            let inside = (0..n).map(|k| (spacing * (k as f64 + 0.5), false));
            let above =
                (0..if hi { t.layers } else { 0 }).map(|k| (size + dp * (k as f64 + 0.5), true));
            below.chain(inside).chain(above).unzip()
        })
        .unzip();
    for index in grid(&axes) {
        if !(0..D).any(|a| is_wall[a][index[a]]) {
            continue;
        }
        let x = Vector::from_fn(|a, _| axes[a][index[a]]);
        let rho = if hydrostatic_walls {
            let over = case.blocks.iter().find(|b| {
                (0..up).all(|a| x[a] >= b.min[a] - thick && x[a] <= b.max[a] + thick)
                    && x[up] < b.max[up]
            });
            over.map_or(eos.rho0(), |b| {
                eos.hydrostatic_density(g, b.max[up] - x[up])
            })
        } else {
            eos.rho0()
        };
        particles.push(x, rho, eos.pressure(rho), mass);
    }
    particles
}

/// Every index tuple of a grid with the given per-axis lists, first axis fastest.
fn grid(axes: &[Vec<f64>]) -> impl Iterator<Item = Vec<usize>> + '_ {
    let total: usize = axes.iter().map(Vec::len).product();
    (0..total).map(move |mut flat| {
        axes.iter()
            .map(|coords| {
                let k = flat % coords.len();
                flat /= coords.len();
                k
            })
            .collect()
    })
}
