"""Property tables of a case over temperature, and the numba lookups that read them per particle.

``build_property_tables(fluid, gas, pressure_Pa)`` evaluates, once per case, three tables on uniform
temperature grids (values from the cards of ``dropwall.fluids``, i.e. CoolProp HEOS):

=============  ==============================  ============================================================
table          temperature range               columns (SI)
=============  ==============================  ============================================================
``liquid``     T_triple .. T_sat(p)            rho_l, cp_l, mu_l, k_l at the case pressure p; sigma
``saturation`` T_triple .. T_sat(p_top)        ln p_sat, h_fg, rho_l_sat, ln rho_v_sat
``gas``        T_triple .. T_gas_max           ambient gas at p: rho_g, cp_g, mu_g, k_g; vapour in the
                                               dilute-gas limit: cp_v, mu_v, k_v; vapour-gas D_vg at p
=============  ==============================  ============================================================

p_top = max(p, min(2 p, 0.9 p_c)): the saturation curve reaches pressures above the case pressure
(impact raises the local pressure) but stays away from the critical point, where h_fg and rho_v_sat
are too steep for a linear table.  T_gas_max defaults to the lower of the vapour's and the gas's
EOS limits.

Accuracy: a table starts at ``points`` nodes (500) and is doubled, up to 16 times that, until the
lookup error at every cell midpoint, measured against CoolProp, is below 5e-4 relative.  The error
of linear interpolation, (T - T_i)(T_i+1 - T) f''/2, peaks at the midpoint where f'' is nearly
constant over a cell; the factor two below the 0.1 % requirement covers its variation within a
cell; where a property has a kink inside a cell (found by its second differences) the error is also
measured across the cells beside it.  The measured errors are kept in ``PropertyTables.interpolation_error``.

Out-of-range policy: a case the property layer cannot represent is refused with a PropertyError
(pressure at or above p_c, a liquid above T_critical or at or below the triple point, i.e. water
below its melting line).  Ends that are harmless to clamp are clamped with a PropertyWarning
(a gas table limited to the EOS range; a superheated liquid held at its saturated-liquid values,
see ``check_liquid_temperatures``).  The numba lookups themselves clamp silently at the table
ends (a per-particle warning is not possible inside numba); call the ``check_*`` methods on the
particle temperatures to get the warning or the error.

Numba use: ``interpolate(tables.liquid, MU_L, T)``, ``saturation_pressure(tables.saturation, T)``,
``interpolate_log(tables.saturation, LN_RHO_V_SAT, T)`` inside an ``@njit`` loop; the tables are
``UniformTable`` named tuples, the column indices module-level integer constants.  Columns named
``ln_*`` hold logarithms and are read with ``interpolate_log`` (linear in 1/T, for the quantities
that vary like exp(-b/T) along the saturation curve).
"""
from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass, replace
from functools import lru_cache
from importlib.metadata import version
from typing import NamedTuple

import numpy as np
from numba import njit

from . import table_cache
from .fluids import Fluid, Gas, PropertyError, PropertyWarning, load_fluid, load_gas

R_GAS = 8.314462618  # J/mol/K, molar gas constant (CODATA 2018)

LIQUID_COLUMNS = ("rho_l", "cp_l", "mu_l", "k_l", "sigma")
RHO_L, CP_L, MU_L, K_L, SIGMA = range(5)
SATURATION_COLUMNS = ("ln_p_sat", "h_fg", "rho_l_sat", "ln_rho_v_sat")
LN_P_SAT, H_FG, RHO_L_SAT, LN_RHO_V_SAT = range(4)
GAS_COLUMNS = ("rho_g", "cp_g", "mu_g", "k_g", "cp_v", "mu_v", "k_v", "D_vg")
RHO_G, CP_G, MU_G, K_G, CP_V, MU_V, K_V, D_VG = range(8)

TABLE_POINTS = 500
MIDPOINT_ERROR_TARGET = 5e-4
MAX_REFINEMENT = 16
MASON_SAXENA_EPSILON = 1.065

WILKE = ("C.R. Wilke (1950), A Viscosity Equation for Gas Mixtures, J. Chem. Phys. 18:517-519, "
         "doi:10.1063/1.1747673, eqs. for mu_mix and phi_ij (Poling et al. 2001, eqs. 9-5.13, 9-5.14)")
MASON_SAXENA = ("A. Wassiljewa (1904), Physik. Z. 5:737, mixture form; coefficients of E.A. Mason, S.C. Saxena "
                "(1958), Approximate Formula for the Thermal Conductivity of Gas Mixtures, Phys. Fluids "
                "1:361-369, doi:10.1063/1.1724352, with epsilon = 1.065 (Poling et al. 2001, eqs. 10-6.1, 10-6.2)")
FULLER = ("E.N. Fuller, P.D. Schettler, J.C. Giddings (1966), A New Method for Prediction of Binary Gas-Phase "
          "Diffusion Coefficients, Ind. Eng. Chem. 58(5):18-27, doi:10.1021/ie50677a007 "
          "(Poling et al. 2001, eq. 11-4.4)")
AMAGAT = ("Amagat's law of additive volumes: real ambient gas at (T, p) from its table plus the vapour as an "
          "ideal gas, V_m = x_v R T / p + x_g M_g / rho_g")
MASS_WEIGHTED = "ideal mixture: cp_mix = w_v cp_v + w_g cp_g (mass fractions)"


class UniformTable(NamedTuple):
    """Columns ``values[column, i]`` at T_i = T_first + i T_step [K]; passed as is to the numba lookups."""

    T_first: float
    T_step: float
    values: np.ndarray


def table_temperatures(table: UniformTable) -> np.ndarray:
    """The grid temperatures [K] of ``table``."""
    return table.T_first + table.T_step * np.arange(table.values.shape[1])


# -- numba lookups ------------------------------------------------------------------------------------
@njit(cache=True)
def interpolate(table, column, T):
    """``table`` column ``column`` at T [K]: linear interpolation on the uniform grid; T outside the
    grid gets the end value, NaN gives NaN."""
    values = table.values
    x = (T - table.T_first) / table.T_step
    last = values.shape[1] - 1
    if x != x:
        return np.nan
    if x <= 0.0:
        return values[column, 0]
    if x >= last:
        return values[column, last]
    i = int(x)
    w = x - i
    return values[column, i] + w * (values[column, i + 1] - values[column, i])


@njit(cache=True)
def interpolate_log(table, column, T):
    """exp of the logarithm column ``column`` at T [K], the logarithm interpolated linearly in 1/T
    between the grid nodes (exact for the Clausius-Clapeyron form ln p = a - b/T); clamped at the ends."""
    values = table.values
    x = (T - table.T_first) / table.T_step
    last = values.shape[1] - 1
    if x != x:
        return np.nan
    if x <= 0.0:
        return math.exp(values[column, 0])
    if x >= last:
        return math.exp(values[column, last])
    i = int(x)
    T_i = table.T_first + i * table.T_step
    w = (T - T_i) * (T_i + table.T_step) / (T * table.T_step)   # (1/T - 1/T_i) / (1/T_i+1 - 1/T_i)
    return math.exp(values[column, i] + w * (values[column, i + 1] - values[column, i]))


@njit(cache=True)
def saturation_pressure(table, T):
    """p_sat [Pa] at T [K] from a saturation table (interpolate_log of ln p_sat)."""
    return interpolate_log(table, LN_P_SAT, T)


@njit(cache=True)
def saturation_temperature(table, p):
    """T_sat [K] at p [Pa]: the exact inverse of saturation_pressure; clamped at the grid ends."""
    ln_p_sat = table.values[LN_P_SAT]
    ln_p = math.log(p)
    last = ln_p_sat.shape[0] - 1
    if ln_p != ln_p:
        return np.nan
    if ln_p <= ln_p_sat[0]:
        return table.T_first
    if ln_p >= ln_p_sat[last]:
        return table.T_first + last * table.T_step
    i = np.searchsorted(ln_p_sat, ln_p) - 1
    T_i = table.T_first + i * table.T_step
    T_j = T_i + table.T_step
    w = (ln_p - ln_p_sat[i]) / (ln_p_sat[i + 1] - ln_p_sat[i])
    return 1.0 / (1.0 / T_i + w * (1.0 / T_j - 1.0 / T_i))


@njit(cache=True)
def interpolate_array(table, column, T, log=False):
    """interpolate() over an array of temperatures T [K]; interpolate_log() with ``log``."""
    out = np.empty(T.shape[0])
    for n in range(T.shape[0]):
        out[n] = interpolate_log(table, column, T[n]) if log else interpolate(table, column, T[n])
    return out


# -- vapour + gas mixture rules (binary, mole fraction x_v of vapour) ---------------------------------
@njit(cache=True)
def wilke_phi(mu_i, mu_j, M_i, M_j):
    """Wilke's interaction coefficient phi_ij = [1 + (mu_i/mu_j)^1/2 (M_j/M_i)^1/4]^2 / [8 (1 + M_i/M_j)]^1/2
    (Wilke 1950; Poling et al. 2001 eq. 9-5.14)."""
    return (1.0 + math.sqrt(mu_i / mu_j) * (M_j / M_i) ** 0.25) ** 2 / math.sqrt(8.0 * (1.0 + M_i / M_j))


@njit(cache=True)
def mixture_viscosity(x_v, mu_v, mu_g, M_v, M_g):
    """Viscosity [Pa s] of vapour (mole fraction x_v, mu_v, M_v) + gas (mu_g, M_g):
    mu = sum_i x_i mu_i / sum_j x_j phi_ij (Wilke 1950; Poling et al. 2001 eq. 9-5.13)."""
    x_g = 1.0 - x_v
    return (x_v * mu_v / (x_v + x_g * wilke_phi(mu_v, mu_g, M_v, M_g))
            + x_g * mu_g / (x_g + x_v * wilke_phi(mu_g, mu_v, M_g, M_v)))


@njit(cache=True)
def mixture_conductivity(x_v, k_v, k_g, mu_v, mu_g, M_v, M_g):
    """Thermal conductivity [W/m/K] of vapour + gas: Wassiljewa's k = sum_i x_i k_i / sum_j x_j A_ij
    with Mason & Saxena's (1958) A_ij = 1.065 phi_ij, phi_ij Wilke's coefficient from the viscosities
    (the ratio of translational conductivities taken as (mu_i M_j)/(mu_j M_i); Poling et al. 2001
    eqs. 10-6.1, 10-6.2)."""
    x_g = 1.0 - x_v
    a_vg = MASON_SAXENA_EPSILON * wilke_phi(mu_v, mu_g, M_v, M_g)
    a_gv = MASON_SAXENA_EPSILON * wilke_phi(mu_g, mu_v, M_g, M_v)
    return x_v * k_v / (x_v + x_g * a_vg) + x_g * k_g / (x_g + x_v * a_gv)


@njit(cache=True)
def mixture_density(x_v, T, p, rho_g, M_v, M_g):
    """Density [kg/m3] of vapour + gas at T [K], p [Pa] by additive volumes (Amagat): the gas at its
    real density rho_g(T, p), the vapour as an ideal gas (it is at its partial pressure <= p_sat)."""
    x_g = 1.0 - x_v
    return (x_v * M_v + x_g * M_g) / (x_v * R_GAS * T / p + x_g * M_g / rho_g)


@njit(cache=True)
def mixture_heat_capacity(w_v, cp_v, cp_g):
    """Isobaric heat capacity [J/kg/K] of vapour (mass fraction w_v) + gas as an ideal mixture."""
    return w_v * cp_v + (1.0 - w_v) * cp_g


def fuller_diffusivity(T, p, M_a, M_b, V_a, V_b):
    """Binary diffusivity [m2/s] of gases a, b at T [K], p [Pa] (Fuller, Schettler & Giddings 1966;
    Poling et al. 2001 eq. 11-4.4): D = 1.43e-7 T^1.75 / (p_bar M_ab^1/2 (V_a^1/3 + V_b^1/3)^2)
    with p_bar = p / 1e5, M_ab = 2 / (1/M_a + 1/M_b) in g/mol (M_a, M_b given in kg/mol) and the
    diffusion volumes V_a, V_b of the cards. Fuller et al. fitted it at low pressure, where D p
    does not depend on p."""
    M_ab = 2.0 / (1.0 / (1e3 * M_a) + 1.0 / (1e3 * M_b))
    return 1.43e-7 * np.power(T, 1.75) / (p / 1e5 * math.sqrt(M_ab) * (V_a ** (1 / 3) + V_b ** (1 / 3)) ** 2)


# -- the tables of a case -----------------------------------------------------------------------------
@dataclass(frozen=True)
class PropertyTables:
    """The tables of one (fluid, gas, pressure); see the module docstring for columns and ranges.

    fluid, gas: the cards; pressure_Pa: the case pressure; T_sat_K: boiling point at it;
    interpolation_error: column -> largest relative lookup error found at the cell midpoints and across
    the cells beside a kink;
    notes: the warnings issued while building; build_time_s: wall time of the build; from_cache: this
    copy was read from the disk cache (table_cache.py) rather than built.
    """

    fluid: Fluid
    gas: Gas
    pressure_Pa: float
    T_sat_K: float
    liquid: UniformTable
    saturation: UniformTable
    gas_side: UniformTable
    interpolation_error: dict
    notes: tuple
    build_time_s: float
    from_cache: bool = False

    def check_liquid_temperatures(self, T) -> None:
        """Refuse liquid temperatures T [K] at or below T_triple or at or above T_critical (PropertyError);
        warn (PropertyWarning) above T_sat(p), where the lookups give the saturated-liquid values."""
        T = np.asarray(T, dtype=float)
        fluid = self.fluid
        if T.size == 0:
            return
        if not np.all(np.isfinite(T)):
            raise PropertyError(f"{fluid.name}: liquid temperatures contain non-finite values")
        if T.min() <= fluid.T_triple or T.max() >= fluid.T_critical:
            raise PropertyError(
                f"{fluid.name}: liquid temperatures {T.min():.2f}-{T.max():.2f} K; a liquid needs "
                f"{fluid.T_triple:.2f} K (triple point) < T < {fluid.T_critical:.2f} K (critical point)")
        if T.max() > self.T_sat_K:
            warnings.warn(
                f"{fluid.name}: liquid at up to {T.max():.2f} K is superheated at {self.pressure_Pa:g} Pa "
                f"(T_sat = {self.T_sat_K:.2f} K); its properties are held at the saturated liquid", PropertyWarning,
                stacklevel=2)

    def check_gas_temperatures(self, T) -> None:
        """Warn (PropertyWarning) for gas temperatures T [K] outside the gas table, where the lookups
        give the end values."""
        T = np.asarray(T, dtype=float)
        T_grid = table_temperatures(self.gas_side)
        if T.size and (T.min() < T_grid[0] or T.max() > T_grid[-1]):
            warnings.warn(
                f"{self.fluid.name} + {self.gas.name}: gas temperatures {T.min():.2f}-{T.max():.2f} K leave the "
                f"gas table {T_grid[0]:.2f}-{T_grid[-1]:.2f} K; the end values are used", PropertyWarning,
                stacklevel=2)

    def sources(self) -> dict:
        """Column (and mixture rule) -> where its values come from: provider, model and citations."""
        coolprop = f"CoolProp {version('CoolProp')} (HEOS)"

        def card(card, quantity, note=""):
            source = card.source_of(quantity)
            entry = {"provider": coolprop, "fluid": card.coolprop_name, "model": source.model,
                     "references": list(source.cite)}
            return {**entry, "note": note} if note else entry

        fluid, gas = self.fluid, self.gas
        fuller = {"provider": "dropwall", "correlation": FULLER,
                  "diffusion_volumes": {fluid.name: fluid.diffusion_volume_source,
                                        gas.name: gas.diffusion_volume_source}}
        return {
            "rho_l": card(fluid, "rho"), "cp_l": card(fluid, "cp"), "mu_l": card(fluid, "mu"),
            "k_l": card(fluid, "k"), "sigma": card(fluid, "sigma"),
            "p_sat": card(fluid, "p_sat"), "T_sat": card(fluid, "T_sat"), "h_fg": card(fluid, "h_fg"),
            "rho_l_sat": card(fluid, "rho"), "rho_v_sat": card(fluid, "rho"),
            "rho_g": card(gas, "rho"), "cp_g": card(gas, "cp"), "mu_g": card(gas, "mu"), "k_g": card(gas, "k"),
            "cp_v": card(fluid, "cp", "ideal-gas part of the EOS"),
            "mu_v": card(fluid, "mu", "dilute-gas (zero-density) limit"),
            "k_v": card(fluid, "k", "dilute-gas (zero-density) limit"),
            "D_vg": fuller,
            "mixture_viscosity": {"provider": "dropwall", "correlation": WILKE},
            "mixture_conductivity": {"provider": "dropwall", "correlation": MASON_SAXENA},
            "mixture_density": {"provider": "dropwall", "correlation": AMAGAT},
            "mixture_heat_capacity": {"provider": "dropwall", "correlation": MASS_WEIGHTED},
        }

    def record(self) -> dict:
        """A JSON-ready record for a run's summary.json: ranges, sizes, measured errors, notes, sources."""
        def extent(table):
            T = table_temperatures(table)
            return {"T_K": [float(T[0]), float(T[-1])], "points": int(T.size)}

        return {
            "fluid": self.fluid.name, "gas": self.gas.name, "pressure_Pa": self.pressure_Pa, "T_sat_K": self.T_sat_K,
            "tables": {"liquid": extent(self.liquid), "saturation": extent(self.saturation),
                       "gas": extent(self.gas_side)},
            "interpolation_error": dict(self.interpolation_error),
            "notes": list(self.notes), "build_time_s": self.build_time_s, "from_cache": self.from_cache,
            "sources": self.sources(),
        }


@lru_cache(maxsize=32)
def build_property_tables(fluid: str, gas: str, pressure_Pa: float, T_gas_max_K: float | None = None,
                          points: int = TABLE_POINTS) -> PropertyTables:
    """The tables for a drop of ``fluid`` in ambient ``gas`` at ``pressure_Pa`` [Pa] (card names as in a
    case), the gas table up to ``T_gas_max_K`` [K] (default: the EOS limits). Cached in the process and
    on disk (table_cache.py): a case builds once; a cached build re-issues its warnings.

    Raises PropertyError where the case has no liquid drop (p >= p_c, p <= p_triple)."""
    request = (fluid, gas, float(pressure_Pa), T_gas_max_K, points)
    key = table_cache.cache_key(*request)
    tables = table_cache.load(key)
    if isinstance(tables, PropertyTables):
        for note in tables.notes:
            warnings.warn(f"{fluid} in {gas} at {float(pressure_Pa):g} Pa: {note}", PropertyWarning, stacklevel=2)
        return replace(tables, from_cache=True)
    tables = _build(*request)
    table_cache.store(key, tables)
    return tables


def _build(fluid, gas, pressure_Pa, T_gas_max_K, points) -> PropertyTables:
    """build_property_tables without the caches."""
    start = time.perf_counter()
    liquid_card, gas_card = load_fluid(fluid), load_gas(gas)
    T_sat = liquid_card.T_sat(pressure_Pa)          # refuses p outside (p_triple, p_c) with a clear message
    p = float(pressure_Pa)
    notes = []
    T_lo = liquid_card.T_triple

    def liquid_values(T):
        v = liquid_card.liquid_curves(T, p)
        return [v["rho"], v["cp"], v["mu"], v["k"], v["sigma"]]

    def saturation_values(T):
        v = liquid_card.saturation_curves(T)
        return [np.log(v["p_sat"]), v["h_fg"], v["rho_l_sat"], np.log(v["rho_v_sat"])]

    def gas_values(T):
        g, v = gas_card.curves(T, p), liquid_card.vapour_curves(T)
        D = fuller_diffusivity(T, p, liquid_card.molar_mass, gas_card.molar_mass,
                               liquid_card.diffusion_volume, gas_card.diffusion_volume)
        return [g["rho"], g["cp"], g["mu"], g["k"], v["cp"], v["mu"], v["k"], D]

    p_top = max(p, min(2.0 * p, 0.9 * liquid_card.p_critical))
    T_gas_limit = min(liquid_card.T_max, gas_card.T_max)
    T_gas_hi = T_gas_limit if T_gas_max_K is None else float(T_gas_max_K)
    if T_gas_hi > T_gas_limit:
        notes.append(f"gas table ends at {T_gas_limit:.1f} K, the EOS limit of {liquid_card.name} vapour or "
                     f"{gas_card.name}, not at the requested {T_gas_hi:.1f} K: hotter gas gets the end values")
        T_gas_hi = T_gas_limit
    errors = {}
    liquid = _tabulate(LIQUID_COLUMNS, liquid_values, T_lo, T_sat, points, errors, notes)
    saturation = _tabulate(SATURATION_COLUMNS, saturation_values, T_lo, liquid_card.T_sat(p_top), points,
                           errors, notes)
    gas_side = _tabulate(GAS_COLUMNS, gas_values, T_lo, T_gas_hi, points, errors, notes)
    for note in notes:
        warnings.warn(f"{fluid} in {gas} at {p:g} Pa: {note}", PropertyWarning, stacklevel=3)
    return PropertyTables(liquid_card, gas_card, p, T_sat, liquid, saturation, gas_side, errors, tuple(notes),
                          time.perf_counter() - start)


KINK_RATIO = 3.0      # a node whose |second difference| exceeds this many times its neighbours' median
KINK_WINDOW = 9       # nodes in that median
KINK_SAMPLES = 64     # lookups per cell on either side of such a node


def _kinked_cells(values):
    """Indices of the cells beside a kink in any column of ``values`` (columns x nodes): a node whose
    second difference stands out of its neighbours' (a smooth column's stays within 1.0 x their
    median), beyond round-off. CoolProp's n-heptane liquid conductivity at 15 bar changes its slope by
    16 % within 0.003 K at 287.40 K; its error peaks there at 1.9 x the largest at the cell midpoints."""
    cells = []
    for f in values:
        d2 = np.abs(f[:-2] - 2.0 * f[1:-1] + f[2:])
        half = KINK_WINDOW // 2
        local = np.median(np.lib.stride_tricks.sliding_window_view(np.pad(d2, half, mode="edge"), KINK_WINDOW),
                          axis=1)
        nodes = np.flatnonzero((d2 > KINK_RATIO * local) & (d2 > 1e-12 * np.abs(f[1:-1]))) + 1
        cells.extend([nodes - 1, nodes])
    return np.unique(np.concatenate(cells))


def _lookup_errors(table, columns, T, exact):
    """{property: largest relative lookup error of ``table`` at the temperatures ``T``} against ``exact``
    (the columns' values there; ``ln_`` columns hold logarithms, looked up and compared as values)."""
    worst = {}
    for c, name in enumerate(columns):
        if name.startswith("ln_"):
            got, want, name = interpolate_array(table, c, T, True), np.exp(exact[c]), name[3:]
        else:
            got, want = interpolate_array(table, c, T), exact[c]
        worst[name] = float(np.max(np.abs(got / want - 1.0)))
    return worst


def _tabulate(columns, evaluate, T_lo, T_hi, points, errors, notes) -> UniformTable:
    """A UniformTable of ``evaluate(T) -> [column arrays]`` on [T_lo, T_hi], refined until the midpoint
    lookup error is below MIDPOINT_ERROR_TARGET; a failure goes into ``notes``. The errors recorded in
    ``errors`` are the largest at the cell midpoints and, in the cells beside a kink (_kinked_cells),
    at KINK_SAMPLES points across each: a kink's error peaks at the kink, not at the midpoint."""
    n = points
    while True:
        T = np.linspace(T_lo, T_hi, n)
        mid = 0.5 * (T[1:] + T[:-1])
        values = np.array(evaluate(np.concatenate([T, mid])))
        table = UniformTable(float(T[0]), float(T[1] - T[0]), np.ascontiguousarray(values[:, :n]))
        worst = _lookup_errors(table, columns, mid, values[:, n:])
        if max(worst.values()) <= MIDPOINT_ERROR_TARGET or n >= MAX_REFINEMENT * points:
            break
        n *= 2
    bad = {name: e for name, e in worst.items() if e > MIDPOINT_ERROR_TARGET}
    if bad:
        notes.append(f"table {T_lo:.1f}-{T_hi:.1f} K at {n} points still has midpoint errors "
                     + ", ".join(f"{k} {v:.2e}" for k, v in bad.items()))
    cells = _kinked_cells(table.values)
    across = (T[cells, None] + np.linspace(0.0, 1.0, KINK_SAMPLES + 2)[1:-1] * (T[1] - T[0])).ravel()
    at_kinks = _lookup_errors(table, columns, across, np.array(evaluate(across))) if across.size else {}
    errors.update({name: max(e, at_kinks.get(name, 0.0)) for name, e in worst.items()})
    return table
