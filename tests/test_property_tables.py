"""Tests for dropwall.property_tables and `dropwall fluid`: tables against direct CoolProp, lookups, range policy.

Tolerances: the tables are built so that the lookup error at every cell midpoint is below 5e-4
(property_tables.MIDPOINT_ERROR_TARGET) and record the largest midpoint error per column.  Linear
interpolation errs by (T - T_i)(T_i+1 - T) f''/2, largest at the midpoint for a slowly varying f'';
at any other temperature the error is therefore at most the recorded one times 1 + O(h f'''/f''),
bounded here by 1.5x, and in every case within the 0.1 % requirement.
"""
import json
import math
import warnings

import chemicals
import numpy as np
import pytest
from chemicals.elements import simple_formula_parser
from chemicals.viscosity import Wilke
from CoolProp.CoolProp import PropsSI
from hypothesis import example, given, settings
from hypothesis import strategies as st

from dropwall import fluids as F
from dropwall import property_tables as pt
from dropwall.cli import main

pytestmark = pytest.mark.filterwarnings("ignore:The 'float_precision' argument is deprecated")

BAR = 1e5
PRESSURES = (1 * BAR, 5 * BAR, 15 * BAR)


def tables(fluid, p):
    return pt.build_property_tables(fluid, "air", p)


def within_bound(got, want, recorded):
    error = abs(got / want - 1.0)
    return error <= 1e-3 and error <= max(1.5 * recorded, 1e-8), error


def at_fraction(table, u):
    T = pt.table_temperatures(table)
    # the last node sits on T_sat (or the EOS limit), where the direct CoolProp call refuses a liquid:
    # stay a relative 1e-12 inside it
    return T[0] + u * (T[-1] - T[0]) * (1.0 - 1e-12)


@settings(max_examples=60, deadline=None)
@given(fluid=st.sampled_from(F.available_fluids()), p=st.sampled_from(PRESSURES), u=st.floats(0.0, 1.0))
# CoolProp's n-heptane liquid conductivity at 15 bar has a kink at 287.40 K, inside a cell: its error
# there is 1.9 x the largest at the cell midpoints, so the tables measure it across that cell too
@example(fluid="n-heptane", p=15 * BAR, u=0.3310829832309388)
def test_liquid_and_saturation_tables_match_coolprop(fluid, p, u):
    tb = tables(fluid, p)
    card, err = tb.fluid, tb.interpolation_error
    T = at_fraction(tb.liquid, u)
    direct = card.liquid_curves([T], p)
    for name, column, quantity in (("rho_l", pt.RHO_L, "rho"), ("cp_l", pt.CP_L, "cp"), ("mu_l", pt.MU_L, "mu"),
                                   ("k_l", pt.K_L, "k"), ("sigma", pt.SIGMA, "sigma")):
        ok, error = within_bound(pt.interpolate(tb.liquid, column, T), direct[quantity][0], err[name])
        assert ok, (name, T, error, err[name])
    T = at_fraction(tb.saturation, u)
    sat = card.saturation_curves([T])
    for name, got in (("p_sat", pt.saturation_pressure(tb.saturation, T)),
                      ("h_fg", pt.interpolate(tb.saturation, pt.H_FG, T)),
                      ("rho_l_sat", pt.interpolate(tb.saturation, pt.RHO_L_SAT, T)),
                      ("rho_v_sat", pt.interpolate_log(tb.saturation, pt.LN_RHO_V_SAT, T))):
        ok, error = within_bound(got, sat[name][0], err[name])
        assert ok, (name, T, error, err[name])


@settings(max_examples=40, deadline=None)
@given(fluid=st.sampled_from(F.available_fluids()), p=st.sampled_from(PRESSURES), u=st.floats(0.0, 1.0))
def test_gas_table_matches_coolprop_and_fuller(fluid, p, u):
    tb = tables(fluid, p)
    T = at_fraction(tb.gas_side, u)
    gas, vapour = tb.gas.state(T, p), tb.fluid.vapour_curves([T])
    D = pt.fuller_diffusivity(T, p, tb.fluid.molar_mass, tb.gas.molar_mass, tb.fluid.diffusion_volume,
                              tb.gas.diffusion_volume)
    for name, column, want in (("rho_g", pt.RHO_G, gas.rho), ("cp_g", pt.CP_G, gas.cp), ("mu_g", pt.MU_G, gas.mu),
                               ("k_g", pt.K_G, gas.k), ("cp_v", pt.CP_V, vapour["cp"][0]),
                               ("mu_v", pt.MU_V, vapour["mu"][0]), ("k_v", pt.K_V, vapour["k"][0]),
                               ("D_vg", pt.D_VG, D)):
        ok, error = within_bound(pt.interpolate(tb.gas_side, column, T), want, tb.interpolation_error[name])
        assert ok, (name, T, error)


def test_every_500_point_table_meets_the_target_except_near_critical():
    for fluid in F.available_fluids():
        for p in PRESSURES:
            tb = tables(fluid, p)
            assert max(tb.interpolation_error.values()) <= pt.MIDPOINT_ERROR_TARGET, (fluid, p)
            assert tb.build_time_s < 2.0
    with pytest.warns(F.PropertyWarning, match=r"n-decane in air at 2e\+06 Pa: table .* at 8016 points still"):
        near_critical = pt.build_property_tables("n-decane", "air", 20 * BAR, points=501)  # uncached build
    # 0.95 p_c: cp_l diverges towards T_c = 617.7 K; refinement stops at 16 x 501 points
    assert near_critical.liquid.values.shape[1] == pt.MAX_REFINEMENT * 501
    assert near_critical.notes and max(near_critical.interpolation_error.values()) < 1e-3


def test_saturation_round_trip_and_heptane_boiling_points():
    tb = tables("n-heptane", 20 * BAR)
    T = pt.table_temperatures(tb.saturation)
    for T_i in np.linspace(T[0] + 0.1, T[-1] - 0.1, 97):
        p = pt.saturation_pressure(tb.saturation, T_i)
        assert pt.saturation_temperature(tb.saturation, p) == pytest.approx(T_i, rel=1e-12)
    # T_sat error = p_sat error / (d ln p_sat / d ln T); that slope exceeds 5 below 0.9 p_c, so the p_sat
    # error bound also bounds T_sat, with a margin of 5.
    heptane = F.load_fluid("n-heptane")
    for p_bar in (1, 5, 15, 20):
        T_sat = pt.saturation_temperature(tb.saturation, p_bar * BAR)
        assert T_sat == pytest.approx(heptane.T_sat(p_bar * BAR), rel=tb.interpolation_error["p_sat"])
        assert tables("n-heptane", p_bar * BAR).T_sat_K == heptane.T_sat(p_bar * BAR)


def test_lookups_clamp_at_the_ends_and_propagate_nan():
    tb = tables("water", BAR)
    T = pt.table_temperatures(tb.liquid)
    assert pt.interpolate(tb.liquid, pt.MU_L, T[0] - 50.0) == tb.liquid.values[pt.MU_L, 0]
    assert pt.interpolate(tb.liquid, pt.MU_L, T[-1] + 50.0) == tb.liquid.values[pt.MU_L, -1]
    assert pt.interpolate(tb.liquid, pt.MU_L, T[7]) == pytest.approx(tb.liquid.values[pt.MU_L, 7], rel=1e-14)
    assert math.isnan(pt.interpolate(tb.liquid, pt.MU_L, math.nan))
    assert math.isnan(pt.saturation_pressure(tb.saturation, math.nan))
    assert pt.saturation_temperature(tb.saturation, 1.0) == tb.saturation.T_first


def test_out_of_range_requests():
    with pytest.raises(F.PropertyError, match=r"n-dodecane: pressure 2 MPa has no boiling point; .*< p < 1.818 MPa"):
        tables("n-dodecane", 20 * BAR)
    water = tables("water", BAR)
    with pytest.raises(F.PropertyError, match=r"water: liquid temperatures 270.00-300.00 K; a liquid needs "
                                              r"273.16 K \(triple point\) < T < 647.10 K"):
        water.check_liquid_temperatures([300.0, 270.0])
    with pytest.raises(F.PropertyError, match=r"critical point"):
        tables("n-heptane", BAR).check_liquid_temperatures([545.0])
    with pytest.warns(F.PropertyWarning, match=r"water: liquid at up to 375.00 K is superheated .*T_sat = 372.76 K"):
        water.check_liquid_temperatures([300.0, 375.0])
    with pytest.warns(F.PropertyWarning, match=r"gas temperatures 300.00-900.00 K leave the gas table"):
        tables("n-heptane", BAR).check_gas_temperatures([300.0, 900.0])
    with pytest.warns(F.PropertyWarning, match=r"gas table ends at 600.0 K, the EOS limit"):
        hot = pt.build_property_tables("n-heptane", "air", BAR, 1200.0)
    assert pt.table_temperatures(hot.gas_side)[-1] == pytest.approx(600.0, rel=1e-14) and hot.notes
    with pytest.raises(F.PropertyError, match=r"n-heptane: vapour temperatures .* <= 600.00 K \(EOS limit\)"):
        F.load_fluid("n-heptane").vapour_curves([300.0, 700.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        water.check_liquid_temperatures([280.0, 370.0])     # inside: neither error nor warning


def test_coolprop_inf_in_a_vector_call_is_refused(monkeypatch):
    real = F.PropsSI

    def inf_at_second_point(output, *args):
        values = np.array(real(output, *args), dtype=float)
        if output == "V" and values.ndim:
            values[1] = np.inf
        return values
    monkeypatch.setattr(F, "PropsSI", inf_at_second_point)
    with pytest.raises(F.PropertyError, match=r"n-heptane: CoolProp \(n-Heptane\) gave mu = inf at T = 250"):
        F.load_fluid("n-heptane").liquid_curves([200.0, 250.0, 300.0], BAR)


def test_mixture_rules():
    M_v, M_g = 0.100202, 0.02896546
    mu_v, mu_g, k_v, k_g = 7e-6, 1.85e-5, 0.012, 0.026
    for x in (0.0, 1.0):
        assert pt.mixture_viscosity(x, mu_v, mu_g, M_v, M_g) == pytest.approx(x * mu_v + (1 - x) * mu_g, rel=1e-14)
        assert pt.mixture_conductivity(x, k_v, k_g, mu_v, mu_g, M_v, M_g) == pytest.approx(x * k_v + (1 - x) * k_g)
    for x in (0.05, 0.3, 0.8):   # independent implementation of Wilke (1950) in `chemicals`
        assert pt.mixture_viscosity(x, mu_v, mu_g, M_v, M_g) == pytest.approx(
            Wilke([x, 1 - x], [mu_v, mu_g], [1e3 * M_v, 1e3 * M_g]), rel=1e-12)
    # Mason & Saxena: the vapour-gas coefficient is 1.065 times Wilke's phi (written out by hand here)
    phi_vg = (1 + (mu_v / mu_g) ** 0.5 * (M_g / M_v) ** 0.25) ** 2 / (8 * (1 + M_v / M_g)) ** 0.5
    phi_gv = (1 + (mu_g / mu_v) ** 0.5 * (M_v / M_g) ** 0.25) ** 2 / (8 * (1 + M_g / M_v)) ** 0.5
    x = 0.3
    want = x * k_v / (x + 0.7 * 1.065 * phi_vg) + 0.7 * k_g / (0.7 + x * 1.065 * phi_gv)
    assert pt.mixture_conductivity(x, k_v, k_g, mu_v, mu_g, M_v, M_g) == pytest.approx(want, rel=1e-14)
    # ideal-gas limit of Amagat mixing, and mass-weighted cp
    T, p = 300.0, BAR
    rho_g_ideal = p * M_g / (pt.R_GAS * T)
    assert pt.mixture_density(0.2, T, p, rho_g_ideal, M_v, M_g) == pytest.approx(
        p * (0.2 * M_v + 0.8 * M_g) / (pt.R_GAS * T), rel=1e-14)
    assert pt.mixture_heat_capacity(0.25, 1600.0, 1000.0) == 1150.0


def test_fuller_diffusivity_against_measured_water_air():
    # Massman (1998), Atmos. Environ. 32:1111-1127, doi:10.1016/S1352-2310(97)00391-9, recommends
    # D(H2O-air) = 0.2178 cm2/s at 273.15 K, 101.325 kPa, scaling as T^1.81. Fuller et al. fit their
    # correlation to within several percent of measurements; the 3 % bound is the measured 1.4-2.2 %
    # disagreement at 273-313 K rounded up.
    water, air = F.load_fluid("water"), F.load_gas("air")
    for T in (273.15, 298.15, 313.15):
        measured = 0.2178e-4 * (T / 273.15) ** 1.81
        D = pt.fuller_diffusivity(T, 101325.0, water.molar_mass, air.molar_mass, water.diffusion_volume,
                                  air.diffusion_volume)
        assert D == pytest.approx(measured, rel=0.03), T
    assert pt.fuller_diffusivity(300.0, 2e5, 0.1, 0.029, 148.26, 19.7) == pytest.approx(
        0.5 * pt.fuller_diffusivity(300.0, 1e5, 0.1, 0.029, 148.26, 19.7), rel=1e-14)


ATOMIC_DIFFUSION_VOLUME = {"C": 15.9, "H": 2.31, "O": 6.11}   # Poling et al. (2001) Table 11-1 (Fuller 1969)


def test_card_diffusion_volumes_are_the_atomic_sums():
    for name in F.available_fluids():
        card = F.load_fluid(name)
        if name == "water":
            assert card.diffusion_volume == 13.1       # tabulated molecular value
            continue
        atoms = simple_formula_parser(chemicals.search_chemical(card.cas).formula)
        assert card.diffusion_volume == pytest.approx(
            sum(ATOMIC_DIFFUSION_VOLUME[a] * n for a, n in atoms.items()), abs=1e-9), name
        assert chemicals.search_chemical(card.cas).formula in card.diffusion_volume_source


def test_sources_and_record_are_json_ready():
    tb = tables("ethanol", 5 * BAR)
    record = tb.record()
    json.dumps(record, allow_nan=False)
    sources = record["sources"]
    assert set(pt.LIQUID_COLUMNS) <= set(sources)
    assert {"p_sat", "h_fg", "rho_l_sat", "rho_v_sat"} <= set(sources)
    assert {c for c in pt.GAS_COLUMNS} <= set(sources)
    assert sources["sigma"]["references"][0].startswith("A. Mulero")
    assert sources["mu_v"]["model"] == "VISCOSITY" and "dilute" in sources["mu_v"]["note"]
    assert "Fuller" in sources["D_vg"]["correlation"] and "Wilke" in sources["mixture_viscosity"]["correlation"]
    assert record["tables"]["liquid"]["T_K"] == pytest.approx([tb.fluid.T_triple, tb.T_sat_K], rel=1e-14)


def test_materials_complete():
    # thermal diffusivity alpha = k / (rho cp) against the alpha printed in the same Incropera tables
    from dropwall.materials import available_materials, load_material
    alpha = {"aluminium": 97.1e-6, "copper": 117e-6, "glass": 0.754e-6, "sapphire": 15.1e-6,
             "stainless-steel": 3.95e-6}
    assert available_materials() == sorted(alpha)
    for name, value in alpha.items():
        m = load_material(name)
        assert m.conductivity / (m.density * m.heat_capacity) == pytest.approx(value, rel=6e-3), name


# --- the command line
def test_cli_fluid_json(tmp_path, capsys):
    plot = tmp_path / "h.png"
    assert main(["fluid", "n-heptane", "--pressure", "5 bar", "--json", "--out", str(plot)]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["fluid"] == "n-heptane" and data["pressure_Pa"] == 5e5
    assert data["T_sat_K"] == pytest.approx(PropsSI("T", "P", 5e5, "Q", 0, "n-Heptane"), rel=1e-12)
    assert data["T_crit_K"] == pytest.approx(541.2259, abs=1e-3) and data["molar_mass_kg_per_mol"] == 0.100202
    keys = ("rho_l", "cp_l", "mu_l", "k_l", "sigma", "p_sat_Pa", "h_fg", "rho_v_sat")
    assert all(len(data[k]) == len(data["T_K"]) for k in keys)
    above = [i for i, T in enumerate(data["T_K"]) if T > data["T_sat_K"]]
    assert above and all(data["rho_l"][i] is None for i in above)        # no liquid branch: null
    assert all(v is not None for v in data["p_sat_Pa"])
    i = 5
    assert data["mu_l"][i] == pytest.approx(PropsSI("V", "T", data["T_K"][i], "P|liquid", 5e5, "n-Heptane"), rel=1e-3)
    assert "sources" in data and plot.stat().st_size > 10_000


def test_cli_fluid_text(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["fluid", "water"]) == 0
    out = capsys.readouterr().out
    assert "T_sat = 373.12 K" in out and "thermo" in out and "DIPPR_PERRY_8E" in out
    assert (tmp_path / "fluid-water.png").exists()


@pytest.mark.parametrize("args, message", [
    (["fluid", "n-heptane", "--pressure", "5 bra"], "fluid --pressure '5 bra': unknown unit 'bra'; allowed:"),
    (["fluid", "n-heptane", "--pressure", "5"], "fluid --pressure '5': expected '<number> <unit>'"),
    (["fluid", "n-heptane", "--pressure", "3 MPa"], "has no boiling point; T_sat needs"),
    (["fluid", "diesel"], "unknown fluid 'diesel'; available fluid cards: ethanol, n-decane"),
])
def test_cli_fluid_bad_input_exits_2_with_one_line(args, message, capsys):
    assert main(args) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def test_tables_come_back_from_the_disk_cache_without_coolprop(monkeypatch, tmp_path):
    """A second process (here: an emptied in-process cache) reads the tables from disk, equal to the
    built ones, without evaluating a property; another pressure or a changed card is a miss."""
    monkeypatch.setenv("DROPWALL_CACHE_DIR", str(tmp_path))
    pt.build_property_tables.cache_clear()
    built = pt.build_property_tables("water", "air", 2 * BAR)
    pt.build_property_tables.cache_clear()

    def no_coolprop(*args):
        raise AssertionError("CoolProp was called on a cache hit")
    monkeypatch.setattr(F, "PropsSI", no_coolprop)
    cached = pt.build_property_tables("water", "air", 2 * BAR)
    assert cached.from_cache and not built.from_cache
    for name in ("liquid", "saturation", "gas_side"):
        np.testing.assert_array_equal(getattr(cached, name).values, getattr(built, name).values)
    assert cached.fluid == built.fluid and cached.T_sat_K == built.T_sat_K
    with pytest.raises(AssertionError, match="cache hit"):
        pt.build_property_tables("water", "air", 3 * BAR)      # a miss: it must build, so it calls CoolProp
    assert pt.table_cache.cache_key("water", "air", 2 * BAR, None, 500) != pt.table_cache.cache_key(
        "water", "air", 2 * BAR, None, 501)
    pt.build_property_tables.cache_clear()


def test_an_unreadable_cache_entry_is_rebuilt(monkeypatch, tmp_path):
    monkeypatch.setenv("DROPWALL_CACHE_DIR", str(tmp_path))
    key = pt.table_cache.cache_key("water", "air", 2 * BAR, None, pt.TABLE_POINTS)
    (tmp_path / "property-tables").mkdir()
    (tmp_path / "property-tables" / f"{key}.pickle").write_bytes(b"not a pickle")
    pt.build_property_tables.cache_clear()
    tables = pt.build_property_tables("water", "air", 2 * BAR)
    assert not tables.from_cache and tables.liquid.values.shape[1] >= pt.TABLE_POINTS
    pt.build_property_tables.cache_clear()


def test_kinked_cells_are_the_two_beside_a_slope_change_and_none_in_a_smooth_column():
    T = np.linspace(280.0, 300.0, 201)               # nodes 0.1 K apart; the kink at 290.03 K, in cell 100
    smooth = 1.0 + 1e-3 * (T - 280.0) ** 2
    kinked = 0.15 - 6e-5 * (T - 280.0) + 1e-5 * np.maximum(T - 290.03, 0.0)
    assert pt._kinked_cells(np.array([smooth])).size == 0
    assert set(pt._kinked_cells(np.array([kinked]))) <= {99, 100, 101}
    assert 100 in set(pt._kinked_cells(np.array([smooth, kinked])))
