"""Figures of the property tables: build time, interpolation error, lookup cost, thermo-CoolProp disagreement.

    dropwall bench property-lookup --threads 1      # writes benchmarks/results/property-lookup.json

* build time: each liquid with air at 1, 5 and 20 bar (below p_c), a fresh build (no disk cache),
  best of 3, plus the first build in the process (CoolProp import and fluid loading, numba cache
  load) and the read of a case's tables from the disk cache;
* interpolation error: lookups at 2000 random temperatures per table against direct CoolProp calls,
  the worst relative error per column over all cases (independent of the builder's midpoint check);
* lookup cost: a single-threaded numba loop over 10^6 particles at random temperatures reading
  mu_l, k_l, sigma, cp_l (liquid) and p_sat (saturation), best of 7 runs, in ns per particle;
* core refresh: the per-step lookup the core does (sph/particle_properties.py), ns per particle;
* thermo-CoolProp: the relative deviation of CoolProp from thermo's independent correlations
  (dropwall.fluids.THERMO_METHODS) at 24 degC, the normal boiling point minus 5 K and midway, 1 atm.
"""
import math
import os
import tempfile
import time
import warnings

import numpy as np
import numba
from numba import njit

from dropwall import fluids as F
from dropwall import property_tables as pt
from dropwall import table_cache
from dropwall.sph.particle_properties import ParticleProperties

BAR = 1e5
PARTICLES = 1_000_000


@njit(cache=True)
def _particle_loop(liquid, saturation, T, out):
    for n in range(T.shape[0]):
        out[n] = (pt.interpolate(liquid, pt.MU_L, T[n]) + pt.interpolate(liquid, pt.K_L, T[n])
                  + pt.interpolate(liquid, pt.SIGMA, T[n]) + pt.interpolate(liquid, pt.CP_L, T[n])
                  + pt.saturation_pressure(saturation, T[n]))


@njit(cache=True)
def _empty_loop(T, out):
    for n in range(T.shape[0]):
        out[n] = T[n]


def build_times():
    """Fresh builds (the disk cache off), best of 3 per case, and what a repeated case pays instead:
    the read of its tables from the disk cache (table_cache.py)."""
    previous = os.environ.get(table_cache.CACHE_ENV)
    os.environ[table_cache.CACHE_ENV] = "off"
    try:
        pt.build_property_tables.cache_clear()
        t = time.perf_counter()
        pt.build_property_tables("n-heptane", "air", BAR)
        first = time.perf_counter() - t
        times = {}
        for fluid in F.available_fluids():
            for p in (BAR, 5 * BAR, 20 * BAR):
                if p >= F.load_fluid(fluid).p_critical:
                    continue
                best = math.inf
                for _ in range(3):
                    pt.build_property_tables.cache_clear()
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore", F.PropertyWarning)
                        best = min(best, pt.build_property_tables(fluid, "air", p).build_time_s)
                times[f"{fluid} {p / BAR:g} bar"] = best
        with tempfile.TemporaryDirectory() as cache:
            os.environ[table_cache.CACHE_ENV] = cache
            pt.build_property_tables.cache_clear()
            pt.build_property_tables("n-heptane", "air", BAR)
            pt.build_property_tables.cache_clear()
            t = time.perf_counter()
            pt.build_property_tables("n-heptane", "air", BAR)
            hit = time.perf_counter() - t
    finally:
        if previous is None:
            os.environ.pop(table_cache.CACHE_ENV)
        else:
            os.environ[table_cache.CACHE_ENV] = previous
        pt.build_property_tables.cache_clear()
    return {"first_build_in_process_s": first, "best_of_3_s": times, "disk_cache_read_s": hit}


def interpolation_errors(rng):
    worst = {}

    def note(name, got, want, case):
        e = float(np.max(np.abs(got / want - 1.0)))
        if e > worst.get(name, (0.0, ""))[0]:
            worst[name] = (e, case)

    for fluid in F.available_fluids():
        for p in (BAR, 5 * BAR, 20 * BAR):
            card = F.load_fluid(fluid)
            if p >= card.p_critical:
                continue
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", F.PropertyWarning)
                tb = pt.build_property_tables(fluid, "air", p)
            case = f"{fluid} {p / BAR:g} bar"

            def sample(table):
                grid = pt.table_temperatures(table)
                return np.sort(rng.uniform(grid[0], grid[-1], 2000))
            T = sample(tb.liquid)
            direct = card.liquid_curves(T, p)
            for name, column, q in (("rho_l", pt.RHO_L, "rho"), ("cp_l", pt.CP_L, "cp"), ("mu_l", pt.MU_L, "mu"),
                                    ("k_l", pt.K_L, "k"), ("sigma", pt.SIGMA, "sigma")):
                note(name, pt.interpolate_array(tb.liquid, column, T), direct[q], case)
            T = sample(tb.saturation)
            sat = card.saturation_curves(T)
            note("p_sat", pt.interpolate_array(tb.saturation, pt.LN_P_SAT, T, True), sat["p_sat"], case)
            note("h_fg", pt.interpolate_array(tb.saturation, pt.H_FG, T), sat["h_fg"], case)
            note("rho_l_sat", pt.interpolate_array(tb.saturation, pt.RHO_L_SAT, T), sat["rho_l_sat"], case)
            note("rho_v_sat", pt.interpolate_array(tb.saturation, pt.LN_RHO_V_SAT, T, True), sat["rho_v_sat"], case)
            T = sample(tb.gas_side)
            gas, vap = tb.gas.curves(T, p), card.vapour_curves(T)
            for name, column, want in (("rho_g", pt.RHO_G, gas["rho"]), ("cp_g", pt.CP_G, gas["cp"]),
                                       ("mu_g", pt.MU_G, gas["mu"]), ("k_g", pt.K_G, gas["k"]),
                                       ("cp_v", pt.CP_V, vap["cp"]), ("mu_v", pt.MU_V, vap["mu"]),
                                       ("k_v", pt.K_V, vap["k"])):
                note(name, pt.interpolate_array(tb.gas_side, column, T), want, case)
            note("D_vg", pt.interpolate_array(tb.gas_side, pt.D_VG, T),
                 pt.fuller_diffusivity(T, p, card.molar_mass, tb.gas.molar_mass, card.diffusion_volume,
                                       tb.gas.diffusion_volume), case)
    return {name: {"worst_relative_error": e, "case": case} for name, (e, case) in worst.items()}


def lookup_cost(rng):
    tb = pt.build_property_tables("n-heptane", "air", BAR)
    grid = pt.table_temperatures(tb.liquid)
    T = rng.uniform(grid[0], grid[-1], PARTICLES)
    out = np.empty_like(T)
    _particle_loop(tb.liquid, tb.saturation, T[:10], out[:10])
    _empty_loop(T[:10], out[:10])

    def best(run):
        times = []
        for _ in range(7):
            t = time.perf_counter()
            run()
            times.append(time.perf_counter() - t)
        return min(times) / PARTICLES * 1e9
    total = best(lambda: _particle_loop(tb.liquid, tb.saturation, T, out))
    memory = best(lambda: _empty_loop(T, out))
    return {"particles": PARTICLES, "lookups_per_particle": 5,
            "what": "mu_l, k_l, sigma, cp_l (linear) + p_sat (ln p vs 1/T), random T, one thread",
            "ns_per_particle": total, "ns_per_particle_copy_loop_only": memory,
            "ns_per_lookup": (total - memory) / 5}


def core_refresh(rng):
    """The core's per-step refresh (ParticleProperties.update: mu, k, c_p, sigma into four arrays) over
    10^6 particles at random temperatures, best of 7, ns per particle."""
    tb = pt.build_property_tables("n-heptane", "air", BAR)
    grid = pt.table_temperatures(tb.liquid)
    T = rng.uniform(grid[0], grid[-1], PARTICLES)
    props = ParticleProperties.from_table(tb.liquid, T[:10])
    props = ParticleProperties.from_table(tb.liquid, T)
    times = []
    for _ in range(7):
        t = time.perf_counter()
        props.update(T)
        times.append(time.perf_counter() - t)
    return {"particles": PARTICLES, "what": "ParticleProperties.update: mu, k, cp, sigma written per particle",
            "threads": numba.get_num_threads(), "ns_per_particle": min(times) / PARTICLES * 1e9}


def thermo_vs_coolprop():
    table = {}
    for fluid in F.available_fluids():
        card = F.load_fluid(fluid)
        T_b = card.T_sat(101325.0)
        rows = {}
        for T in (298.15, 0.5 * (298.15 + T_b - 5.0), T_b - 5.0):
            state = card.liquid(T, 101325.0)
            for q, (value, method) in F.thermo_liquid(card, T).items():
                d = None if math.isnan(value) else 100.0 * (getattr(state, q) / value - 1.0)
                rows.setdefault(q, {"thermo_method": method, "deviation_percent": {}})
                rows[q]["deviation_percent"][f"{T:.2f} K"] = d
        table[fluid] = rows
    return table


def run(threads=(1,), quick=False):
    """All four figures (``quick``: the same, it takes seconds); lookups on ``threads[0]`` threads."""
    numba.set_num_threads(threads[0])
    warnings.filterwarnings("ignore", message="The 'float_precision' argument is deprecated")
    rng = np.random.default_rng(2024)
    return {
        "build_time": build_times(),
        "interpolation_error": interpolation_errors(rng),
        "lookup_cost": lookup_cost(rng),
        "core_refresh": core_refresh(rng),
        "thermo_vs_coolprop_percent": thermo_vs_coolprop(),
    }
