//! B-spline kernels: Monaghan's cubic M4 (Monaghan & Lattanzio 1985) and Morris's quintic M6
//! (Morris 1996).

use super::{Normalised, Shape};
use std::f64::consts::PI;

/// f(R) = 1 - 1.5 R^2 + 0.75 R^3 on [0, 1); 0.25 (2 - R)^3 on [1, 2).
#[derive(Clone, Copy, Debug)]
pub struct CubicSpline;

impl Shape for CubicSpline {
    fn support(&self) -> f64 {
        2.0
    }

    #[inline]
    fn f(&self, r: f64) -> f64 {
        if r < 1.0 {
            1.0 - 1.5 * r * r + 0.75 * r * r * r
        } else if r < 2.0 {
            0.25 * (2.0 - r).powi(3)
        } else {
            0.0
        }
    }

    #[inline]
    fn df(&self, r: f64) -> f64 {
        if r < 1.0 {
            -3.0 * r + 2.25 * r * r
        } else if r < 2.0 {
            -0.75 * (2.0 - r).powi(2)
        } else {
            0.0
        }
    }

    /// The familiar alpha_d = 2/3, 10/(7 pi), 1/pi (over h^d) inverted.
    fn integral(&self, dim: usize) -> f64 {
        match dim {
            1 => 1.5,
            2 => 0.7 * PI,
            _ => PI,
        }
    }
}

impl Normalised for CubicSpline {}

/// f(R) = (3-R)^5 - 6 (2-R)^5 + 15 (1-R)^5, each term dropped where its base is negative.
#[derive(Clone, Copy, Debug)]
pub struct QuinticSpline;

impl Shape for QuinticSpline {
    fn support(&self) -> f64 {
        3.0
    }

    #[inline]
    fn f(&self, r: f64) -> f64 {
        let p = |a: f64| if a > 0.0 { a.powi(5) } else { 0.0 };
        p(3.0 - r) - 6.0 * p(2.0 - r) + 15.0 * p(1.0 - r)
    }

    #[inline]
    fn df(&self, r: f64) -> f64 {
        let p = |a: f64| if a > 0.0 { -5.0 * a.powi(4) } else { 0.0 };
        p(3.0 - r) - 6.0 * p(2.0 - r) + 15.0 * p(1.0 - r)
    }

    /// The familiar alpha_d = 1/120, 7/(478 pi), 1/(120 pi) (over h^d) inverted.
    fn integral(&self, dim: usize) -> f64 {
        match dim {
            1 => 120.0,
            2 => 478.0 * PI / 7.0,
            _ => 120.0 * PI,
        }
    }
}

impl Normalised for QuinticSpline {}
