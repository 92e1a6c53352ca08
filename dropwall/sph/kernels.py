"""SPH smoothing kernels W(r, h) and their radial derivatives (all with support radius 2h).

Kernel ids are integers so one compiled loop serves every kernel:

* ``WENDLAND_C2`` -- Wendland (1995), Adv. Comput. Math. 4:389, the C2 function
  (1 - q/2)^4 (2q + 1) in the normalisation of Dehnen & Aly (2012), MNRAS 425:1068, Table 1.
* ``CUBIC_SPLINE`` -- Monaghan & Lattanzio (1985), A&A 149:135, Eq. (21) (M4 B-spline).
* ``HYPERBOLIC`` -- Yang, Liu & Peng (2014), Appl. Math. Model. 38:3822, Eq. (13):
  q^3 - 6q + 6 on [0, 1), (2 - q)^3 on [1, 2); positive second derivative, no pairing.

``q = r/h``; every kernel integrates to one over its support (tested in tests/test_kernels.py).
"""
import math

from numba import njit

WENDLAND_C2 = 0
CUBIC_SPLINE = 1
HYPERBOLIC = 2
KERNEL_IDS = {"wendland_c2": WENDLAND_C2, "cubic_spline": CUBIC_SPLINE, "hyperbolic": HYPERBOLIC}
SUPPORT_RADIUS = 2.0  # in units of h, for every kernel here
DEFAULT_KERNEL = "hyperbolic"
# The default: at h = 1.3 dx the Wendland C2 kernel lets a slowly growing mode develop along the side
# walls of a resting 3-D tank (e-folding ~0.1 s, after ~5000 steps; validation/results/hydrostatic.json
# history); the cubic spline and the hyperbolic kernel stay at rest, and the hyperbolic kernel is the
# more accurate of the two on the elliptical drop (0.28 % vs 0.54 % at nx = 80).


@njit(cache=True)
def kernel_norm(kernel, dim, h):
    """Normalisation alpha_d (1/m^dim) so that the kernel integrates to one in ``dim`` (2 or 3)."""
    if kernel == WENDLAND_C2:
        return 7.0 / (4.0 * math.pi * h * h) if dim == 2 else 21.0 / (16.0 * math.pi * h ** 3)
    if kernel == CUBIC_SPLINE:
        return 10.0 / (7.0 * math.pi * h * h) if dim == 2 else 1.0 / (math.pi * h ** 3)
    return 1.0 / (3.0 * math.pi * h * h) if dim == 2 else 15.0 / (62.0 * math.pi * h ** 3)


@njit(cache=True)
def kernel_value(kernel, q, norm):
    """W(q) in 1/m^dim, ``norm`` from :func:`kernel_norm`."""
    if q >= 2.0:
        return 0.0
    if kernel == WENDLAND_C2:
        s = 1.0 - 0.5 * q
        return norm * s * s * s * s * (2.0 * q + 1.0)
    if kernel == CUBIC_SPLINE:
        if q < 1.0:
            return norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
        s = 2.0 - q
        return norm * 0.25 * s * s * s
    if q < 1.0:
        return norm * (q * q * q - 6.0 * q + 6.0)
    s = 2.0 - q
    return norm * s * s * s


@njit(cache=True)
def kernel_dwdq(kernel, q, norm):
    """dW/dq in 1/m^dim; the gradient is grad_a W_ab = dW/dq * x_ab / (h r)."""
    if q >= 2.0:
        return 0.0
    if kernel == WENDLAND_C2:
        s = 1.0 - 0.5 * q
        return -5.0 * norm * q * s * s * s
    if kernel == CUBIC_SPLINE:
        if q < 1.0:
            return norm * (-3.0 * q + 2.25 * q * q)
        s = 2.0 - q
        return -0.75 * norm * s * s
    if q < 1.0:
        return norm * (3.0 * q * q - 6.0)
    s = 2.0 - q
    return -3.0 * norm * s * s
