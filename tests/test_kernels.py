"""Quintic spline: normalisation, support and derivative (Morris et al. 1997)."""
import numpy as np
import pytest
from scipy.integrate import quad

from solver.kernels import dw_dr, w


@pytest.mark.parametrize("h", [0.012, 1.0])
def test_normalisation_by_quadrature(h):
    total, _ = quad(lambda r: 2 * np.pi * r * w(r, h), 0, 3 * h, points=[h, 2 * h], epsabs=1e-13)
    assert total == pytest.approx(1.0, abs=1e-10)


def test_support_and_positivity():
    h = 0.5
    r = np.linspace(0, 4 * h, 401)
    values = np.array([w(x, h) for x in r])
    assert np.all(values[r < 3 * h] > 0)
    assert np.all(values[r >= 3 * h] == 0)
    assert w(0.0, h) == pytest.approx(66 * 7 / (478 * np.pi * h * h))


def test_gradient_against_finite_differences():
    h, eps = 0.3, 1e-7
    for r in np.linspace(0.01, 2.99, 97) * h:
        fd = (w(r + eps, h) - w(r - eps, h)) / (2 * eps)
        assert dw_dr(r, h) == pytest.approx(fd, rel=1e-6, abs=1e-9)
    assert dw_dr(3.0 * h, h) == 0.0
