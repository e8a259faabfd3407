//! The space particles live in: a box whose axes may each be periodic (`tank.periodic`). On a
//! periodic axis of period L a particle at x is the same particle at x + k L, so pairs are
//! formed with the minimum-image separation (docs/method.md section 6) and positions are
//! wrapped into [0, L) whenever the neighbour lists are rebuilt.

use crate::particles::Vector;

/// Per axis, its period [m] when periodic.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Space<const D: usize> {
    period: [Option<f64>; D],
    /// Some axis is periodic (so that a closed box pays nothing).
    any: bool,
}

impl<const D: usize> Default for Space<D> {
    fn default() -> Self {
        Self::closed()
    }
}

impl<const D: usize> Space<D> {
    /// A space with no periodic axis.
    pub fn closed() -> Self {
        Self {
            period: [None; D],
            any: false,
        }
    }

    /// A space whose axes have the given periods (each > 0).
    pub fn new(period: [Option<f64>; D]) -> Self {
        assert!(
            period.iter().flatten().all(|&l| l > 0.0 && l.is_finite()),
            "a period is a positive length"
        );
        Self {
            period,
            any: period.iter().any(Option::is_some),
        }
    }

    /// The period of `axis`, when it is periodic.
    #[inline]
    pub fn period(&self, axis: usize) -> Option<f64> {
        self.period[axis]
    }

    /// Whether some axis is periodic.
    #[inline]
    pub fn is_periodic(&self) -> bool {
        self.any
    }

    /// The separation a - b, on each periodic axis the image nearest to zero,
    /// d - L round(d / L), so |d| <= L / 2 there.
    #[inline(always)]
    pub fn delta(&self, a: &Vector<D>, b: &Vector<D>) -> Vector<D> {
        let mut d = a - b;
        if self.any {
            for axis in 0..D {
                if let Some(l) = self.period[axis] {
                    d[axis] -= l * (d[axis] / l).round();
                }
            }
        }
        d
    }

    /// `x` brought into [0, L) on every periodic axis (unchanged elsewhere).
    #[inline]
    pub fn wrap(&self, x: &Vector<D>) -> Vector<D> {
        let mut w = *x;
        for axis in 0..D {
            if let Some(l) = self.period[axis] {
                w[axis] = w[axis].rem_euclid(l);
                // rem_euclid of a tiny negative number rounds up to l itself.
                if w[axis] >= l {
                    w[axis] = 0.0;
                }
            }
        }
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// The minimum image is the shortest of a - b + k L over the images k, and a wrapped
        /// point differs from the original by a whole number of periods.
        #[test]
        fn delta_is_the_nearest_image_and_wrap_moves_by_periods(
            a in -3.0..3.0f64, b in -3.0..3.0f64, y in -1.0..1.0f64, l in 0.1..2.0f64,
        ) {
            let space = Space::<2>::new([Some(l), None]);
            let (pa, pb) = (Vector::<2>::new(a, y), Vector::<2>::new(b, 0.0));
            let d = space.delta(&pa, &pb);
            let nearest = (-80..=80)
                .map(|k| (a - b + k as f64 * l).abs())
                .fold(f64::INFINITY, f64::min);
            prop_assert!((d[0].abs() - nearest).abs() < 1e-12);
            prop_assert!(((a - b - d[0]) / l - ((a - b - d[0]) / l).round()).abs() < 1e-9);
            prop_assert_eq!(d[1], y);
            let w = space.wrap(&pa);
            prop_assert!((0.0..l).contains(&w[0]));
            prop_assert!(((a - w[0]) / l - ((a - w[0]) / l).round()).abs() < 1e-9);
            prop_assert_eq!(w[1], y);
        }
    }

    #[test]
    fn a_closed_space_subtracts_plainly() {
        let (a, b) = (
            Vector::<3>::new(0.1, 5.0, -7.0),
            Vector::<3>::new(0.3, -2.0, 1.5),
        );
        assert_eq!(Space::<3>::closed().delta(&a, &b), a - b);
        assert_eq!(Space::<3>::closed().wrap(&a), a);
        assert!(!Space::<3>::closed().is_periodic());
    }

    #[test]
    fn wrapping_a_point_just_below_zero_stays_below_the_period() {
        let space = Space::<2>::new([Some(1.0), None]);
        let w = space.wrap(&Vector::<2>::new(-1e-18, 0.0));
        assert!((0.0..1.0).contains(&w[0]), "{w:?}");
    }
}
