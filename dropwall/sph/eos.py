"""Equations of state p(rho) for weakly compressible SPH and their inverses.

* Tait (Monaghan 1994, J. Comput. Phys. 110:399, Eq. (3.4); Batchelor 1967):
  p = B [(rho/rho0)^gamma - 1] + p_back,  B = c0^2 rho0 / gamma.
* Linear (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214, Eq. (10) form):
  p = c0^2 (rho - rho0) + p_back.

Both have dp/drho = c0^2 at rho = rho0. Units: Pa, kg/m^3, m/s.
"""
from numba import njit

TAIT = 0
LINEAR = 1
EOS_IDS = {"tait": TAIT, "linear": LINEAR}


@njit(cache=True)
def pressure(eos, rho, rho0, c0, gamma, p_back):
    """Pressure (Pa) at density ``rho`` (kg/m^3)."""
    if eos == TAIT:
        return c0 * c0 * rho0 / gamma * ((rho / rho0) ** gamma - 1.0) + p_back
    return c0 * c0 * (rho - rho0) + p_back


@njit(cache=True)
def sound_speed_squared(eos, rho, rho0, c0, gamma):
    """dp/drho (m^2/s^2) at density ``rho``: c0^2 (rho/rho0)^(gamma-1) for Tait, c0^2 for linear."""
    if eos == TAIT:
        return c0 * c0 * (rho / rho0) ** (gamma - 1.0)
    return c0 * c0


@njit(cache=True)
def density(eos, p, rho0, c0, gamma, p_back):
    """Density (kg/m^3) at pressure ``p`` (Pa): the inverse of :func:`pressure`.

    Tait is clipped at 1e-3 rho0 where the requested tension exceeds what the EOS can give.
    """
    if eos == TAIT:
        ratio = 1.0 + (p - p_back) * gamma / (c0 * c0 * rho0)
        return rho0 * max(ratio, 1e-21) ** (1.0 / gamma)
    return rho0 + (p - p_back) / (c0 * c0)


@njit(cache=True)
def pressure_field(eos, rho, rho0, c0, gamma, p_back, out):
    """Fill ``out`` with the pressure (Pa) of every density in ``rho``."""
    for i in range(rho.shape[0]):
        out[i] = pressure(eos, rho[i], rho0, c0, gamma, p_back)
