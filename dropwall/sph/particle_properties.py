"""Per-particle liquid properties: mu (Pa s), k (W/m/K), c_p (J/kg/K) and sigma (N/m) at each
particle's temperature, looked up in the case's property tables (property_tables.py).

The pair loops read ``mu[a]`` and ``sigma[a]``; ``k`` and ``c_p`` are held for the heat equation and
written to the output. In an isothermal run the temperatures never change, so the lookups only follow
the particles through the cell sort; the cost is a few nanoseconds per particle and property
(benchmarks/property_lookup.py, ``core_refresh``).

Synthetic test fluids (the analytic validations) have no tables: :meth:`ParticleProperties.uniform`
holds their constants.
"""
import numpy as np
from numba import njit, prange

from ..property_tables import CP_L, K_L, MU_L, SIGMA, interpolate


@njit(parallel=True, cache=True)
def fill_liquid_properties(table, T, mu, k, cp, sigma):
    """Fill mu, k, cp, sigma (each (N,)) with the liquid table's values at T (K), in place."""
    for a in prange(T.shape[0]):
        mu[a] = interpolate(table, MU_L, T[a])
        k[a] = interpolate(table, K_L, T[a])
        cp[a] = interpolate(table, CP_L, T[a])
        sigma[a] = interpolate(table, SIGMA, T[a])


class ParticleProperties:
    """The liquid's properties per fluid particle; ``table`` (property_tables.UniformTable of the liquid)
    is None for a fluid given by constants. ``mu_max`` and ``sigma_max`` feed the time-step limits."""

    def __init__(self, mu, k, cp, sigma, table=None):
        self.mu, self.k, self.cp, self.sigma = mu, k, cp, sigma
        self.table = table
        self._extremes()

    @classmethod
    def uniform(cls, n, mu, sigma, k=0.0, cp=0.0):
        """Constant properties for ``n`` particles (a synthetic fluid without tables)."""
        return cls(np.full(n, float(mu)), np.full(n, float(k)), np.full(n, float(cp)), np.full(n, float(sigma)))

    @classmethod
    def from_table(cls, table, T):
        """Properties from the liquid table at the particle temperatures ``T`` (K)."""
        n = T.shape[0]
        props = cls(np.empty(n), np.empty(n), np.empty(n), np.empty(n), table)
        props.update(T)
        return props

    def update(self, T):
        """Look the properties up again at the temperatures ``T`` (K), in the particles' current order."""
        if self.table is None:
            return
        fill_liquid_properties(self.table, T, self.mu, self.k, self.cp, self.sigma)
        self._extremes()

    def _extremes(self):
        self.mu_max = float(self.mu.max()) if self.mu.size else 0.0
        self.sigma_max = float(self.sigma.max()) if self.sigma.size else 0.0

    def fields(self):
        """Snapshot field name -> array (SI units)."""
        return {"viscosity": self.mu, "conductivity": self.k, "heat_capacity": self.cp, "surface_tension": self.sigma}
