"""Kernels: unit integral, consistent derivative, compact support (tests against analytic values)."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.integrate import quad

from dropwall.sph.kernels import KERNEL_IDS, kernel_dwdq, kernel_norm, kernel_value

KERNELS = list(KERNEL_IDS.values())


@pytest.mark.parametrize("kernel", KERNELS)
@pytest.mark.parametrize("dim", [2, 3])
def test_kernel_integrates_to_one(kernel, dim):
    h = 0.7
    norm = kernel_norm(kernel, dim, h)
    shell = 2 * np.pi if dim == 2 else 4 * np.pi
    total, _ = quad(lambda r: kernel_value(kernel, r / h, norm) * shell * r ** (dim - 1), 0, 2 * h,
                    points=[h], epsabs=1e-13)
    assert total == pytest.approx(1.0, abs=1e-9)


@pytest.mark.parametrize("kernel", KERNELS)
@given(q=st.floats(min_value=0.01, max_value=1.99))
@settings(max_examples=60, deadline=None)
def test_derivative_matches_finite_difference(kernel, q):
    norm = kernel_norm(kernel, 3, 1.0)
    step = 1e-6
    fd = (kernel_value(kernel, q + step, norm) - kernel_value(kernel, q - step, norm)) / (2 * step)
    # central difference error O(step^2 W''') is below 1e-8 here; the kernels' second derivatives jump
    # at q = 1 for the splines, so stay a few steps away from it
    if abs(q - 1.0) > 10 * step:
        assert kernel_dwdq(kernel, q, norm) == pytest.approx(fd, rel=1e-6, abs=1e-8)


@pytest.mark.parametrize("kernel", KERNELS)
def test_compact_support_and_positivity(kernel):
    norm = kernel_norm(kernel, 2, 1.0)
    assert kernel_value(kernel, 2.0, norm) == 0.0
    assert kernel_dwdq(kernel, 2.5, norm) == 0.0
    q = np.linspace(0, 1.999, 500)
    values = np.array([kernel_value(kernel, x, norm) for x in q])
    assert (values > 0).all()
    assert (np.diff(values) < 0).all()


def test_hyperbolic_kernel_matches_published_form():
    """Yang, Liu & Peng 2014, Eq. (13), 3-D normalisation 15/(62 pi h^3)."""
    h = 1.0
    norm = kernel_norm(KERNEL_IDS["hyperbolic"], 3, h)
    assert norm == pytest.approx(15 / (62 * np.pi))
    assert kernel_value(KERNEL_IDS["hyperbolic"], 0.5, norm) == pytest.approx(norm * (0.125 - 3 + 6))
    assert kernel_value(KERNEL_IDS["hyperbolic"], 1.5, norm) == pytest.approx(norm * 0.125)
