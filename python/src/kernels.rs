//! `sphlab.kernels`: every kernel's W(r) and dW/dr, its integrals and its lattice sums, as
//! `sphlab kernels` prints them.

use crate::errors::case_error;
use numpy::{AllowTypeChange, IntoPyArray, PyArrayDyn, PyArrayLikeDyn};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sphlab::case::{kernel_spec, KernelFile};
use sphlab::kernel::{
    catalogue as all_kernels, properties, KernelSpec, Normalised, Shape, ShapeVisitor,
};

/// A smoothing kernel at smoothing length `h` in `dim` dimensions, named as a case file's
/// `[kernel]` names it: `name` one of "rational", "gaussian", "cubic_spline",
/// "quintic_spline", "wendland_c2", "wendland_c4"; `kappa` for the rational kernel, with
/// `normalisation` "exact" or "paper" (the paper's printed 2D constant).
#[pyclass(module = "sphlab.kernels", frozen)]
pub struct Kernel {
    spec: KernelSpec,
    h: f64,
    dim: usize,
}

/// W(r) or dW/dr at every r of an array, with the kernel built once.
struct Profile<'a> {
    h: f64,
    dim: usize,
    r: numpy::ndarray::ArrayViewD<'a, f64>,
    derivative: bool,
}

impl ShapeVisitor for Profile<'_> {
    type Output = numpy::ndarray::ArrayD<f64>;
    fn visit<S: Shape + Normalised>(self, shape: S) -> Self::Output {
        let kernel = shape.kernel(self.h, self.dim);
        if self.derivative {
            self.r.mapv(|r| kernel.dw_dr(r))
        } else {
            self.r.mapv(|r| kernel.w(r))
        }
    }
}

impl Kernel {
    fn profile<'py>(
        &self,
        r: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
        derivative: bool,
    ) -> Bound<'py, PyArrayDyn<f64>> {
        let py = r.py();
        let profile = Profile {
            h: self.h,
            dim: self.dim,
            r: r.as_array(),
            derivative,
        };
        self.spec.visit_in(self.dim, profile).into_pyarray(py)
    }
}

#[pymethods]
impl Kernel {
    #[new]
    #[pyo3(signature = (name, kappa = None, normalisation = "exact", h = 1.0, dim = 2))]
    fn new(
        py: Python<'_>,
        name: &str,
        kappa: Option<f64>,
        normalisation: &str,
        h: f64,
        dim: usize,
    ) -> PyResult<Self> {
        let label = "sphlab.kernels.Kernel";
        let bad = |key: &str, message: String| {
            case_error(py, &sphlab::case::CaseError::new(label, key, message))
        };
        if !(1..=3).contains(&dim) {
            return Err(bad("dim", format!("must be 1, 2 or 3 (got {dim})")));
        }
        if !(h > 0.0 && h.is_finite()) {
            return Err(bad("h", format!("must be a positive length (got {h})")));
        }
        let mut table = toml::Table::new();
        table.insert("name".into(), name.into());
        if let Some(kappa) = kappa {
            table.insert("kappa".into(), kappa.into());
        }
        table.insert("normalisation".into(), normalisation.into());
        let file: KernelFile = toml::Value::Table(table)
            .try_into()
            .map_err(|e: toml::de::Error| bad("normalisation", e.message().to_string()))?;
        let spec = kernel_spec(&file, dim.max(2), label).map_err(|e| case_error(py, &e))?;
        Ok(Self { spec, h, dim })
    }

    /// W(r) [1/m^dim] at the distances `r` [m] (any shape).
    fn w<'py>(&self, r: PyArrayLikeDyn<'py, f64, AllowTypeChange>) -> Bound<'py, PyArrayDyn<f64>> {
        self.profile(r, false)
    }

    /// dW/dr [1/m^(dim+1)] at the distances `r` [m] (any shape); grad W = dW/dr x / r.
    fn dw_dr<'py>(
        &self,
        r: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    ) -> Bound<'py, PyArrayDyn<f64>> {
        self.profile(r, true)
    }

    /// The support radius [m]: W = 0 beyond it.
    #[getter]
    fn radius(&self) -> f64 {
        self.spec.support() * self.h
    }

    /// Smoothing length h [m].
    #[getter]
    fn h(&self) -> f64 {
        self.h
    }

    /// 1, 2 or 3.
    #[getter]
    fn dim(&self) -> usize {
        self.dim
    }

    /// The label of tables and legends, e.g. "rational(kappa=4)".
    #[getter]
    fn label(&self) -> String {
        self.spec.label()
    }

    /// The integral of W over R^d for d = 1, 2, 3 with W normalised for d dimensions (1 when
    /// the normalisation is right; None where it does not exist), and, on the square (cubic)
    /// lattice of this dimension at `h_over_dp`: the lattice sums s0 = sum_j W_ij V_j and
    /// c = -sum_j V_j x_ij^2 W'(r) / r (still-tank pressure comes out as rho g h / c),
    /// laplacian = -sum_j V_j x_ij^2 W'(r) r / (r^2 + 0.01 h^2) (the laminar term's factor),
    /// and the lattice's least shear stiffness lambda (below zero: unstable) with its wave.
    #[pyo3(signature = (h_over_dp = 1.3))]
    fn properties<'py>(&self, py: Python<'py>, h_over_dp: f64) -> PyResult<Bound<'py, PyDict>> {
        let p = properties(&self.spec, self.dim, h_over_dp);
        let d = PyDict::new(py);
        d.set_item("integrals", p.integrals.to_vec())?;
        d.set_item("s0", p.lattice.s0)?;
        d.set_item("c", p.lattice.c)?;
        d.set_item("laplacian", p.lattice.laplacian)?;
        d.set_item("lambda", p.stability.lambda)?;
        d.set_item("wave", p.stability.wave.to_vec())?;
        d.set_item("stable", p.stability.is_stable())?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "Kernel({}, h = {} m, {}D)",
            self.spec.label(),
            self.h,
            self.dim
        )
    }
}

/// Every kernel of `sphlab kernels`: the rational kernel at each of the seed study's kappas
/// (and kappa = 4 with the paper's constant), then the standard kernels, at `h` in `dim`
/// dimensions.
#[pyfunction]
#[pyo3(signature = (h = 1.0, dim = 2))]
pub fn catalogue(h: f64, dim: usize) -> Vec<Kernel> {
    all_kernels()
        .into_iter()
        .map(|spec| Kernel { spec, h, dim })
        .collect()
}

/// The table `sphlab kernels --dim DIM --h-over-dp H` prints.
#[pyfunction]
#[pyo3(signature = (dim = 2, h_over_dp = 1.3))]
pub fn table(dim: usize, h_over_dp: f64) -> String {
    sphlab_viz::kernels::table(dim, h_over_dp)
}
