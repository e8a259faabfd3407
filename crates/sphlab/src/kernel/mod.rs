//! Smoothing kernels W(r, h) = alpha_d(h) f(R), R = r / h (docs/method.md section 1).
//!
//! A kernel is a [`Shape`] (the dimensionless profile f and its derivative, with its support
//! radius and the integral that normalises it) wrapped in a [`Kernel`], which fixes h and the
//! dimension and evaluates W, dW/dr and grad W. The solver is generic over the shape, so the
//! per-pair work is monomorphised; [`KernelSpec`] is the run-time choice a case file makes.

mod catalogue;
mod consistency;
mod gaussian;
mod quadrature;
mod rational;
mod splines;
mod stability;
mod wendland;

pub use catalogue::{catalogue, properties, Properties, SEED_KAPPAS};
pub use consistency::{lattice_sums, LatticeSums};
pub use gaussian::Gaussian;
pub use quadrature::radial_integral;
pub use rational::{Normalisation, Rational};
pub use splines::{CubicSpline, QuinticSpline};
pub use stability::{lattice_stability, LatticeStability};
pub use wendland::{WendlandC2, WendlandC4};

use nalgebra::{SMatrix, SVector};

/// The dimensionless profile f(R) of a radial kernel with compact support.
pub trait Shape: Copy + Send + Sync + std::fmt::Debug + 'static {
    /// Support radius R_c in units of h: f(R) = 0 for R > R_c.
    fn support(&self) -> f64;
    /// The profile f(R) on 0 <= R <= R_c.
    fn f(&self, r: f64) -> f64;
    /// The derivative f'(R) on 0 <= R <= R_c.
    fn df(&self, r: f64) -> f64;
    /// f'(R) / R on 0 < R <= R_c, the factor of the gradient; shapes whose f' carries a
    /// factor R override it to spare the division.
    #[inline]
    fn df_over_r(&self, r: f64) -> f64 {
        self.df(r) / r
    }
    /// N_d, the integral of f(|x|) over R^d (x dimensionless), so that alpha_d = 1 / (h^d N_d)
    /// makes W integrate to 1; `dim` is 1, 2 or 3.
    fn integral(&self, dim: usize) -> f64;
}

/// eta^2 / h^2: the pair terms divide by r^2 + eta^2 rather than r^2 (Monaghan 1992), so that
/// coincident particles stay finite.
pub const ETA2_OVER_H2: f64 = 0.01;

/// A kernel shape at a fixed smoothing length h and dimension d.
#[derive(Clone, Copy, Debug)]
pub struct Kernel<S: Shape> {
    shape: S,
    h: f64,
    inv_h: f64,
    alpha: f64,
    /// alpha / h^2, the factor of the gradient in terms of f'(R) / R.
    alpha_h2: f64,
    radius: f64,
}

impl<S: Shape> Kernel<S> {
    /// The kernel normalised to unit integral in `dim` dimensions (1, 2 or 3).
    pub fn new(shape: S, h: f64, dim: usize) -> Self {
        Self::with_normaliser(shape, h, dim, shape.integral(dim))
    }

    /// The kernel with alpha_d = 1 / (h^d n_d) for a given constant n_d.
    pub(crate) fn with_normaliser(shape: S, h: f64, dim: usize, n_d: f64) -> Self {
        let exponent = i32::try_from(dim).expect("dimension is 1, 2 or 3");
        let alpha = 1.0 / (h.powi(exponent) * n_d);
        Self {
            shape,
            h,
            inv_h: 1.0 / h,
            alpha,
            alpha_h2: alpha / (h * h),
            radius: shape.support() * h,
        }
    }

    /// The profile this kernel evaluates.
    pub fn shape(&self) -> &S {
        &self.shape
    }

    /// Smoothing length h.
    pub fn h(&self) -> f64 {
        self.h
    }

    /// Support radius R_c h: W vanishes beyond it.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The normalisation constant alpha_d(h).
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// W(r, h).
    #[inline]
    pub fn w(&self, r: f64) -> f64 {
        if r > self.radius {
            0.0
        } else {
            self.alpha * self.shape.f(r / self.h)
        }
    }

    /// dW/dr = alpha_d f'(R) / h, zero outside the support.
    #[inline]
    pub fn dw_dr(&self, r: f64) -> f64 {
        if r > self.radius {
            0.0
        } else {
            self.alpha * self.shape.df(r / self.h) / self.h
        }
    }

    /// grad_i W_ij = (r_ij / r) dW/dr, defined as zero at r = 0 (no self-contribution).
    #[inline]
    pub fn grad<const D: usize>(&self, r_ij: &SVector<f64, D>, r: f64) -> SVector<f64, D> {
        if r <= 0.0 || r > self.radius {
            SVector::zeros()
        } else {
            r_ij * (self.alpha_h2 * self.shape.df_over_r(r * self.inv_h))
        }
    }

    /// The Hessian of W at `x` (x != 0), by central differences of [`Kernel::grad`] with a step
    /// of 1e-6 h, symmetrised: the second derivatives of the gradient the solver sums.
    pub fn hessian<const D: usize>(&self, x: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        let step = 1e-6 * self.h;
        let grad = |x: &SVector<f64, D>| self.grad(x, x.norm());
        let hessian = SMatrix::<f64, D, D>::from_fn(|row, col| {
            let e = SVector::<f64, D>::from_fn(|a, _| if a == col { step } else { 0.0 });
            (grad(&(x + e))[row] - grad(&(x - e))[row]) / (2.0 * step)
        });
        (hessian + hessian.transpose()) * 0.5
    }
}

/// The kernels a case may name (`kernel.name`), with their parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum KernelSpec {
    /// Kusakabe & Kakuda's rational kernel with sharpness kappa > 0.
    Rational {
        /// Sharpness parameter kappa.
        kappa: f64,
        /// Exact or as printed in the paper.
        normalisation: Normalisation,
    },
    /// Gaussian truncated at R = 3, renormalised.
    Gaussian,
    /// Monaghan's M4 cubic spline.
    CubicSpline,
    /// Morris's M6 quintic spline.
    QuinticSpline,
    /// Wendland C2.
    WendlandC2,
    /// Wendland C4.
    WendlandC4,
}

impl KernelSpec {
    /// The names `kernel.name` takes.
    pub const NAMES: [&'static str; 6] = [
        "rational",
        "gaussian",
        "cubic_spline",
        "quintic_spline",
        "wendland_c2",
        "wendland_c4",
    ];

    /// The kernel called `name` if it has no parameter (every one but the rational kernel).
    pub fn without_parameter(name: &str) -> Option<Self> {
        match name {
            "gaussian" => Some(Self::Gaussian),
            "cubic_spline" => Some(Self::CubicSpline),
            "quintic_spline" => Some(Self::QuinticSpline),
            "wendland_c2" => Some(Self::WendlandC2),
            "wendland_c4" => Some(Self::WendlandC4),
            _ => None,
        }
    }

    /// The case-file name of this kernel.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Rational { .. } => "rational",
            Self::Gaussian => "gaussian",
            Self::CubicSpline => "cubic_spline",
            Self::QuinticSpline => "quintic_spline",
            Self::WendlandC2 => "wendland_c2",
            Self::WendlandC4 => "wendland_c4",
        }
    }

    /// A label for tables and legends, e.g. `rational(kappa=4)`.
    pub fn label(&self) -> String {
        match self {
            Self::Rational {
                kappa,
                normalisation: Normalisation::Exact,
            } => format!("rational(kappa={kappa})"),
            Self::Rational {
                kappa,
                normalisation: Normalisation::Paper,
            } => format!("rational(kappa={kappa}, paper)"),
            other => other.name().to_string(),
        }
    }

    /// A name for folders and keys, e.g. `rational_k4`, `rational_k4_paper`, `wendland_c2`.
    pub fn slug(&self) -> String {
        match self {
            Self::Rational {
                kappa,
                normalisation,
            } => format!(
                "rational_k{kappa}{}",
                match normalisation {
                    Normalisation::Exact => "",
                    Normalisation::Paper => "_paper",
                }
            ),
            other => other.name().to_string(),
        }
    }

    /// Support radius R_c in units of h.
    pub fn support(&self) -> f64 {
        self.visit(SupportOf)
    }

    /// Calls `visitor` with this kernel's shape, built for `dim`, so that generic code runs
    /// monomorphised for the chosen kernel: the one dynamic dispatch of a run.
    pub fn visit<V: ShapeVisitor>(&self, visitor: V) -> V::Output {
        self.visit_in(3, visitor)
    }

    /// As [`KernelSpec::visit`], with the shape's dimension-dependent form for `dim`
    /// (Wendland kernels have their own 1D profiles).
    pub fn visit_in<V: ShapeVisitor>(&self, dim: usize, visitor: V) -> V::Output {
        match *self {
            Self::Rational {
                kappa,
                normalisation,
            } => visitor.visit(Rational::new(kappa, normalisation)),
            Self::Gaussian => visitor.visit(Gaussian),
            Self::CubicSpline => visitor.visit(CubicSpline),
            Self::QuinticSpline => visitor.visit(QuinticSpline),
            Self::WendlandC2 => visitor.visit(WendlandC2::for_dim(dim)),
            Self::WendlandC4 => visitor.visit(WendlandC4::for_dim(dim)),
        }
    }
}

/// Generic code to run with a concrete kernel shape (see [`KernelSpec::visit`]).
pub trait ShapeVisitor {
    /// What the visit returns.
    type Output;
    /// Runs with the concrete shape.
    fn visit<S: Shape + Normalised>(self, shape: S) -> Self::Output;
}

/// A shape that knows which normalisation constant it wants (exact unless a kernel offers
/// another, as the rational kernel's `normalisation = "paper"`).
pub trait Normalised: Shape {
    /// The constant N_d used for alpha_d = 1 / (h^d N_d).
    fn normaliser(&self, dim: usize) -> f64 {
        self.integral(dim)
    }

    /// The kernel at smoothing length `h` in `dim` dimensions with this shape's normaliser.
    fn kernel(self, h: f64, dim: usize) -> Kernel<Self> {
        Kernel::with_normaliser(self, h, dim, self.normaliser(dim))
    }
}

struct SupportOf;

impl ShapeVisitor for SupportOf {
    type Output = f64;
    fn visit<S: Shape + Normalised>(self, shape: S) -> f64 {
        shape.support()
    }
}

#[cfg(test)]
mod tests;
