"""Quintic spline kernel in 2D (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214).

.. math::
    W(r, h) = \\sigma \\begin{cases}
        (3-q)^5 - 6(2-q)^5 + 15(1-q)^5 & 0 \\le q < 1 \\\\
        (3-q)^5 - 6(2-q)^5 & 1 \\le q < 2 \\\\
        (3-q)^5 & 2 \\le q < 3 \\\\
        0 & q \\ge 3
    \\end{cases},
    \\qquad q = r/h, \\quad \\sigma = \\frac{7}{478 \\pi h^2}.

Support radius ``3 h`` (paper, section 3.2; METHOD.md section 2).
"""
import math

from .jit import njit

SUPPORT_RADIUS_OVER_H = 3.0


@njit
def normalisation(h):
    """2D normalisation constant ``7 / (478 pi h^2)``."""
    return 7.0 / (478.0 * math.pi * h * h)


@njit
def w_and_dw_dr(r, h):
    """``(W(r, h), dW/dr)`` (``dW/dr <= 0``; ``grad_i W_ij = (r_ij / r) dW/dr``), with ``q`` and the
    normalisation computed once: the pair loop needs both."""
    q = r / h
    if q >= 3.0:
        return 0.0, 0.0
    a = (3.0 - q) ** 5
    da = -5.0 * (3.0 - q) ** 4
    if q < 2.0:
        a -= 6.0 * (2.0 - q) ** 5
        da += 30.0 * (2.0 - q) ** 4
        if q < 1.0:
            a += 15.0 * (1.0 - q) ** 5
            da -= 75.0 * (1.0 - q) ** 4
    sigma = normalisation(h)
    return sigma * a, sigma * da / h


@njit
def w(r, h):
    """Kernel value ``W(r, h)``."""
    return w_and_dw_dr(r, h)[0]


@njit
def dw_dr(r, h):
    """Radial derivative ``dW/dr`` (<= 0); ``grad_i W_ij = (r_ij / r) dW/dr``."""
    return w_and_dw_dr(r, h)[1]
