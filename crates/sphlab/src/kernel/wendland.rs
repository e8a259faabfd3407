//! Wendland's compactly supported kernels (Wendland 1995), written in R = r/h with support
//! R = 2, in the forms of Dehnen & Aly 2012 for 1D and for 2D/3D.

use super::{Normalised, Shape};
use std::f64::consts::PI;

/// Which profile of a Wendland kernel: the 1D functions differ from the 2D/3D ones.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Form {
    OneD,
    TwoOrThreeD,
}

impl Form {
    fn for_dim(dim: usize) -> Self {
        if dim == 1 {
            Self::OneD
        } else {
            Self::TwoOrThreeD
        }
    }
}

/// Wendland C2: (1 - R/2)^4 (2R + 1) in 2D/3D; (1 - R/2)^3 (1.5R + 1) in 1D.
#[derive(Clone, Copy, Debug)]
pub struct WendlandC2 {
    form: Form,
}

impl WendlandC2 {
    /// The profile suited to dimension `dim`.
    pub fn for_dim(dim: usize) -> Self {
        Self {
            form: Form::for_dim(dim),
        }
    }
}

impl Shape for WendlandC2 {
    fn support(&self) -> f64 {
        2.0
    }

    #[inline]
    fn f(&self, r: f64) -> f64 {
        let s = (1.0 - 0.5 * r).max(0.0);
        match self.form {
            Form::OneD => s.powi(3) * (1.5 * r + 1.0),
            Form::TwoOrThreeD => s.powi(4) * (2.0 * r + 1.0),
        }
    }

    /// f' = -3R (1 - R/2)^2 in 1D; -5R (1 - R/2)^3 in 2D/3D.
    #[inline]
    fn df(&self, r: f64) -> f64 {
        r * self.df_over_r(r)
    }

    #[inline]
    fn df_over_r(&self, r: f64) -> f64 {
        let s = (1.0 - 0.5 * r).max(0.0);
        match self.form {
            Form::OneD => -3.0 * s * s,
            Form::TwoOrThreeD => -5.0 * s.powi(3),
        }
    }

    /// alpha_d = 5/8, 7/(4 pi), 21/(16 pi) (over h^d) inverted.
    fn integral(&self, dim: usize) -> f64 {
        match dim {
            1 => 1.6,
            2 => 4.0 * PI / 7.0,
            _ => 16.0 * PI / 21.0,
        }
    }
}

impl Normalised for WendlandC2 {}

/// Wendland C4: (1 - R/2)^6 (35/12 R^2 + 3R + 1) in 2D/3D; (1 - R/2)^5 (2R^2 + 2.5R + 1) in 1D.
#[derive(Clone, Copy, Debug)]
pub struct WendlandC4 {
    form: Form,
}

impl WendlandC4 {
    /// The profile suited to dimension `dim`.
    pub fn for_dim(dim: usize) -> Self {
        Self {
            form: Form::for_dim(dim),
        }
    }
}

impl Shape for WendlandC4 {
    fn support(&self) -> f64 {
        2.0
    }

    #[inline]
    fn f(&self, r: f64) -> f64 {
        let s = (1.0 - 0.5 * r).max(0.0);
        match self.form {
            Form::OneD => s.powi(5) * (2.0 * r * r + 2.5 * r + 1.0),
            Form::TwoOrThreeD => s.powi(6) * (35.0 / 12.0 * r * r + 3.0 * r + 1.0),
        }
    }

    /// f' = -3.5R (1 + 2R) (1 - R/2)^4 in 1D; -14/3 R (1 + 2.5R) (1 - R/2)^5 in 2D/3D.
    #[inline]
    fn df(&self, r: f64) -> f64 {
        r * self.df_over_r(r)
    }

    #[inline]
    fn df_over_r(&self, r: f64) -> f64 {
        let s = (1.0 - 0.5 * r).max(0.0);
        match self.form {
            Form::OneD => -3.5 * (1.0 + 2.0 * r) * s.powi(4),
            Form::TwoOrThreeD => -14.0 / 3.0 * (1.0 + 2.5 * r) * s.powi(5),
        }
    }

    /// alpha_d = 3/4, 9/(4 pi), 495/(256 pi) (over h^d) inverted.
    fn integral(&self, dim: usize) -> f64 {
        match dim {
            1 => 4.0 / 3.0,
            2 => 4.0 * PI / 9.0,
            _ => 256.0 * PI / 495.0,
        }
    }
}

impl Normalised for WendlandC4 {}
