//! Cell-linked-list neighbour search (docs/method.md section 6): a uniform grid of cells at least
//! as wide as the search radius, particles counting-sorted by cell, and every pair found by
//! scanning the 3^d cells around a particle. On a periodic axis the cells wrap round and pairs
//! are formed with the minimum image ([`Space`]).

use crate::space::Space;
use nalgebra::SVector;
use rayon::prelude::*;

/// A particle outside the grid the cell list was made for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutsideGrid {
    /// Index of the particle.
    pub index: usize,
}

/// A uniform grid over a box with the particles sorted by cell.
#[derive(Clone, Debug)]
pub struct CellList<const D: usize> {
    lower: SVector<f64, D>,
    upper: SVector<f64, D>,
    cell: f64,
    dims: [usize; D],
    space: Space<D>,
    /// `start[c]..start[c + 1]` indexes `order` for the particles of cell c.
    start: Vec<u32>,
    order: Vec<u32>,
    cell_of: Vec<u32>,
}

impl<const D: usize> CellList<D> {
    /// A grid over the box [`lower`, `upper`] with cells of width at least `cell` (> 0), in
    /// `space`: a periodic axis of period L spans [0, L] and holds at least 3 cells.
    pub fn new(lower: SVector<f64, D>, upper: SVector<f64, D>, cell: f64, space: Space<D>) -> Self {
        let mut dims = [1usize; D];
        for (axis, n) in dims.iter_mut().enumerate() {
            *n = (((upper[axis] - lower[axis]) / cell).floor() as usize).max(1);
            if let Some(l) = space.period(axis) {
                assert!(
                    lower[axis] == 0.0 && upper[axis] == l && *n >= 3,
                    "a periodic axis spans [0, L] with L at least 3 cells"
                );
            }
        }
        let count: usize = dims.iter().product();
        Self {
            lower,
            upper,
            cell,
            dims,
            space,
            start: vec![0; count + 1],
            order: Vec::new(),
            cell_of: Vec::new(),
        }
    }

    /// Width of a cell: the largest radius [`CellList::for_each_near`] can search.
    pub fn cell_width(&self) -> f64 {
        self.cell
    }

    /// The integer cell coordinates of `x` (wrapped on periodic axes), or `None` when it lies
    /// outside the grid.
    #[inline]
    fn coords(&self, x: &SVector<f64, D>) -> Option<[usize; D]> {
        let x = self.space.wrap(x);
        let mut c = [0usize; D];
        for axis in 0..D {
            if !(x[axis] >= self.lower[axis] && x[axis] <= self.upper[axis]) {
                return None;
            }
            // The last cell takes the remainder of the box, so it is at least `cell` wide.
            let k = ((x[axis] - self.lower[axis]) / self.cell) as usize;
            c[axis] = k.min(self.dims[axis] - 1);
        }
        Some(c)
    }

    #[inline]
    fn linear(&self, c: &[usize; D]) -> usize {
        let mut index = 0;
        for axis in (0..D).rev() {
            index = index * self.dims[axis] + c[axis];
        }
        index
    }

    /// Sorts `positions` into cells (counting sort).
    pub fn build(&mut self, positions: &[SVector<f64, D>]) -> Result<(), OutsideGrid> {
        let cells = self.start.len() - 1;
        self.cell_of.clear();
        self.cell_of.reserve(positions.len());
        for (index, x) in positions.iter().enumerate() {
            let c = self.coords(x).ok_or(OutsideGrid { index })?;
            self.cell_of.push(self.linear(&c) as u32);
        }
        self.start.iter_mut().for_each(|s| *s = 0);
        for &c in &self.cell_of {
            self.start[c as usize + 1] += 1;
        }
        for c in 0..cells {
            self.start[c + 1] += self.start[c];
        }
        self.order.resize(positions.len(), 0);
        let mut next = self.start.clone();
        for (index, &c) in self.cell_of.iter().enumerate() {
            self.order[next[c as usize] as usize] = index as u32;
            next[c as usize] += 1;
        }
        Ok(())
    }

    /// Particle indices in cell order: neighbours in space are close in this list.
    pub fn order(&self) -> &[u32] {
        &self.order
    }

    /// Calls `visit(j, x - x_j, |x - x_j|^2)` for every particle j with |x - x_j| <= `radius`
    /// (`radius` at most the cell width), in cell order.
    #[inline]
    pub fn for_each_near(
        &self,
        x: &SVector<f64, D>,
        radius: f64,
        positions: &[SVector<f64, D>],
        mut visit: impl FnMut(usize, SVector<f64, D>, f64),
    ) {
        debug_assert!(radius <= self.cell * (1.0 + 1e-12));
        let wrapped = self.space.wrap(x);
        let mut centre = [0i64; D];
        for axis in 0..D {
            let s = ((wrapped[axis] - self.lower[axis]) / self.cell).floor() as i64;
            centre[axis] = s.clamp(-1, self.dims[axis] as i64 - 1);
        }
        let radius2 = radius * radius;
        for k in 0..3usize.pow(D as u32) {
            let mut c = [0usize; D];
            let mut rest = k;
            let mut inside = true;
            for axis in 0..D {
                let mut n = centre[axis] + (rest % 3) as i64 - 1;
                rest /= 3;
                if self.space.period(axis).is_some() {
                    n = n.rem_euclid(self.dims[axis] as i64);
                }
                if n < 0 || n >= self.dims[axis] as i64 {
                    inside = false;
                    break;
                }
                c[axis] = n as usize;
            }
            if !inside {
                continue;
            }
            let cell = self.linear(&c);
            for &j in &self.order[self.start[cell] as usize..self.start[cell + 1] as usize] {
                let j = j as usize;
                let d = self.space.delta(x, &positions[j]);
                let r2 = d.norm_squared();
                if r2 <= radius2 {
                    visit(j, d, r2);
                }
            }
        }
    }
}

/// Compressed neighbour lists: `of(i)` are the particles within the radius of particle i,
/// itself excluded.
#[derive(Clone, Debug, Default)]
pub struct NeighbourList {
    offsets: Vec<usize>,
    indices: Vec<u32>,
}

/// How many particles one parallel task lists.
const CHUNK: usize = 512;

impl NeighbourList {
    /// Lists, for every particle, its neighbours within `radius`, in parallel over particles.
    pub fn build<const D: usize>(
        &mut self,
        cells: &CellList<D>,
        positions: &[SVector<f64, D>],
        radius: f64,
    ) {
        let chunks: Vec<(Vec<u32>, Vec<u32>)> = (0..positions.len())
            .into_par_iter()
            .chunks(CHUNK)
            .map(|chunk| {
                let mut counts = Vec::with_capacity(chunk.len());
                let mut found = Vec::new();
                for i in chunk {
                    let before = found.len();
                    cells.for_each_near(&positions[i], radius, positions, |j, _, _| {
                        if j != i {
                            found.push(j as u32);
                        }
                    });
                    counts.push((found.len() - before) as u32);
                }
                (counts, found)
            })
            .collect();
        self.offsets.clear();
        self.offsets.reserve(positions.len() + 1);
        self.offsets.push(0);
        self.indices.clear();
        for (counts, found) in chunks {
            for c in counts {
                let last = *self.offsets.last().expect("offsets start with 0");
                self.offsets.push(last + c as usize);
            }
            self.indices.extend_from_slice(&found);
        }
    }

    /// The neighbours of particle `i`.
    #[inline]
    pub fn of(&self, i: usize) -> &[u32] {
        &self.indices[self.offsets[i]..self.offsets[i + 1]]
    }

    /// Total number of listed (ordered) pairs.
    pub fn pair_count(&self) -> usize {
        self.indices.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Every pair within `radius` over all images: on a periodic axis of a unit box the
    /// images of j lie at x_j + k, k = -1, 0, 1 (enough for radius < 1/2).
    fn brute_force<const D: usize>(
        positions: &[SVector<f64, D>],
        radius: f64,
        periodic: [bool; D],
    ) -> Vec<Vec<u32>> {
        let images: Vec<SVector<f64, D>> = (0..3usize.pow(D as u32))
            .map(|k| {
                SVector::from_fn(|axis, _| {
                    let shift = ((k / 3usize.pow(axis as u32)) % 3) as f64 - 1.0;
                    if periodic[axis] {
                        shift
                    } else {
                        0.0
                    }
                })
            })
            .collect();
        (0..positions.len())
            .map(|i| {
                (0..positions.len())
                    .filter(|&j| {
                        j != i
                            && images
                                .iter()
                                .any(|s| (positions[i] - positions[j] - s).norm() <= radius)
                    })
                    .map(|j| j as u32)
                    .collect()
            })
            .collect()
    }

    fn cell_search<const D: usize>(
        positions: &[SVector<f64, D>],
        radius: f64,
        periodic: [bool; D],
    ) -> Vec<Vec<u32>> {
        let space = Space::new(periodic.map(|p| p.then_some(1.0)));
        let mut cells = CellList::new(SVector::zeros(), SVector::repeat(1.0), radius, space);
        cells.build(positions).expect("all inside");
        let mut list = NeighbourList::default();
        list.build(&cells, positions, radius);
        (0..positions.len())
            .map(|i| {
                let mut n = list.of(i).to_vec();
                n.sort_unstable();
                n
            })
            .collect()
    }

    fn points<const D: usize>(coords: &[f64]) -> Vec<SVector<f64, D>> {
        coords
            .chunks_exact(D)
            .map(SVector::<f64, D>::from_column_slice)
            .collect()
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]

        #[test]
        fn cell_list_matches_brute_force_in_2d(
            coords in prop::collection::vec(0.0..=1.0f64, 2..1400), radius in 0.01..0.4f64,
        ) {
            let p = points::<2>(&coords);
            prop_assert_eq!(cell_search(&p, radius, [false; 2]), brute_force(&p, radius, [false; 2]));
        }

        #[test]
        fn cell_list_matches_brute_force_in_3d(
            coords in prop::collection::vec(0.0..=1.0f64, 3..2100), radius in 0.02..0.4f64,
        ) {
            let p = points::<3>(&coords);
            prop_assert_eq!(cell_search(&p, radius, [false; 3]), brute_force(&p, radius, [false; 3]));
        }

        /// Periodic axes (a unit period, at least 3 cells), points anywhere in [0, 1]
        /// including both faces of a period.
        #[test]
        fn periodic_cell_list_matches_brute_force_in_2d(
            coords in prop::collection::vec(0.0..=1.0f64, 2..1400), radius in 0.01..0.33f64,
            x_periodic: bool,
        ) {
            let p = points::<2>(&coords);
            let periodic = [x_periodic, true];
            prop_assert_eq!(cell_search(&p, radius, periodic), brute_force(&p, radius, periodic));
        }

        #[test]
        fn periodic_cell_list_matches_brute_force_in_3d(
            coords in prop::collection::vec(0.0..=1.0f64, 3..2100), radius in 0.02..0.33f64,
            periodic: [bool; 3],
        ) {
            let p = points::<3>(&coords);
            prop_assert_eq!(cell_search(&p, radius, periodic), brute_force(&p, radius, periodic));
        }
    }

    #[test]
    fn particle_outside_the_grid_is_named() {
        let mut cells =
            CellList::<2>::new(SVector::zeros(), SVector::repeat(1.0), 0.1, Space::closed());
        let p = points::<2>(&[0.5, 0.5, 0.2, 1.3]);
        assert_eq!(cells.build(&p), Err(OutsideGrid { index: 1 }));
        let nan = points::<2>(&[f64::NAN, 0.5]);
        assert_eq!(cells.build(&nan), Err(OutsideGrid { index: 0 }));
    }
}
