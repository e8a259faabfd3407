"""The kernels from Python: normalised, with dW/dr the derivative of W, and the lattice sums
that `sphlab kernels` prints."""

import numpy as np
import pytest

import sphlab
from sphlab import kernels


def trapezoid(y, x):
    return float(np.sum((y[1:] + y[:-1]) * np.diff(x)) / 2)


@pytest.mark.parametrize("kernel", kernels.catalogue(h=0.02, dim=2), ids=lambda k: k.label)
def test_every_kernel_integrates_to_what_its_normalisation_says_in_2d(kernel):
    r = np.linspace(0.0, kernel.radius, 200001)
    integral = trapezoid(2 * np.pi * r * kernel.w(r), r)
    assert integral == pytest.approx(kernel.properties()["integrals"][1], rel=1e-6)
    if "paper" not in kernel.label:
        assert integral == pytest.approx(1.0, rel=1e-6)


@pytest.mark.parametrize("kernel", kernels.catalogue(h=1.0, dim=3), ids=lambda k: k.label)
def test_dw_dr_is_the_derivative_of_w(kernel):
    r = np.linspace(0.05, 0.95 * kernel.radius, 50)
    step = 1e-6
    finite = (kernel.w(r + step) - kernel.w(r - step)) / (2 * step)
    np.testing.assert_allclose(kernel.dw_dr(r), finite, rtol=1e-5, atol=1e-8)


def test_the_lattice_sums_explain_the_uncorrected_still_tank():
    k = kernels.Kernel("rational", kappa=4)
    p = k.properties(h_over_dp=1.3)
    assert p["integrals"][1] == pytest.approx(1.0, abs=1e-12)
    # c = -sum_j x_j^2 W'(r_j) / r_j on the unit square lattice, summed here in numpy.
    reach = int(np.ceil(k.radius * 1.3))
    x, y = np.meshgrid(np.arange(-reach, reach + 1.0), np.arange(-reach, reach + 1.0))
    r = np.hypot(x, y).ravel()
    x = x.ravel()
    h = kernels.Kernel("rational", kappa=4, h=1.3)
    mask = r > 0
    c = -np.sum(x[mask] ** 2 * h.dw_dr(r[mask]) / r[mask])
    s0 = np.sum(h.w(r))
    # The laminar term's sum: c with the pair terms' eta^2 = 0.01 h^2.
    laplacian = -np.sum(x[mask] ** 2 * h.dw_dr(r[mask]) * r[mask] / (r[mask] ** 2 + 0.01 * 1.3**2))
    assert p["laplacian"] == pytest.approx(laplacian, rel=1e-12)
    assert p["c"] == pytest.approx(c, rel=1e-12)
    assert p["s0"] == pytest.approx(s0, rel=1e-12)
    assert not p["stable"] and p["lambda"] < 0
    assert "rational(kappa=4)" in kernels.table(dim=2, h_over_dp=1.3)


def test_bad_kernel_names_and_parameters_are_case_errors():
    with pytest.raises(sphlab.CaseError, match="wendland_c2"):
        kernels.Kernel("spline")
    with pytest.raises(sphlab.CaseError, match="kappa"):
        kernels.Kernel("rational")
    with pytest.raises(sphlab.CaseError, match="kappa"):
        kernels.Kernel("gaussian", kappa=2)
    with pytest.raises(sphlab.CaseError):
        kernels.Kernel("rational", kappa=2, normalisation="printed")
