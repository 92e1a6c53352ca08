"""Tests for dropwall.fluids: CoolProp values against independent references.

Independent references:
  * water: IAPWS-95 / IAPWS 2008 / IAPWS 2011 / IAPWS 2014 as coded in `chemicals`
    (C. Bell et al., https://github.com/CalebBell/chemicals), a separate
    implementation of the formulations CoolProp uses;
  * all liquids: DIPPR correlations (Perry's Chemical Engineers' Handbook, 8th ed.),
    VDI Heat Atlas PPDS/tabular data and Zabransky et al. liquid heat capacities,
    through `thermo` (C. Bell et al., https://github.com/CalebBell/thermo),
    with the methods named explicitly so that no CoolProp-derived fit is used;
  * air: Lemmon et al. (2000) EOS and Lemmon & Jacobsen (2004) transport as coded in `chemicals`.
"""

import math
import shutil

import chemicals
import pytest
from chemicals.air import lemmon2000_rho
from chemicals.iapws import iapws95_properties, iapws95_Psat, iapws95_rho, iapws95_Tsat
from chemicals.interface import sigma_IAPWS
from chemicals.thermal_conductivity import k_air_lemmon, k_IAPWS
from chemicals.viscosity import mu_air_lemmon, mu_IAPWS
from thermo import HeatCapacityGas, ThermalConductivityGas, ViscosityGas

from dropwall import fluids as F
from dropwall.fluids import PropertyError

# chemicals' CSV loader triggers a pandas deprecation warning; it is not ours to fix.
pytestmark = pytest.mark.filterwarnings("ignore:The 'float_precision' argument is deprecated")

ATM = 101325.0
T24 = 297.15  # 24 degC


@pytest.fixture(scope="module")
def liquids():
    return {name: F.load_fluid(name) for name in F.available_fluids()}


def test_cards_listed():
    assert F.available_fluids() == ["ethanol", "n-decane", "n-dodecane", "n-heptane", "water"]
    assert F.available_gases() == ["air", "nitrogen"]


# --- reference values quoted in the task brief (IAPWS for water; n-heptane to 3-4 digits)
@pytest.mark.parametrize("name, ref, rel", [
    ("water", dict(rho=997.3, mu=9.1e-4, sigma=0.0721, h_fg=2444.1e3), dict(rho=1e-4, mu=5e-3, sigma=3e-3, h_fg=1e-3)),
    ("n-heptane", dict(rho=680.7, mu=3.96e-4, sigma=0.0199), dict(rho=2e-3, mu=1e-2, sigma=1e-2)),
])
def test_quoted_reference_values(liquids, name, ref, rel):
    # tolerance: half a unit in the last quoted digit, or 1 % for the approximate n-heptane values;
    # water h_fg = 2444.1 kJ/kg is the IAPWS-IF97 steam-table value interpolated to 24 degC.
    state = liquids[name].liquid(T24, ATM)
    for quantity, value in ref.items():
        assert getattr(state, quantity) == pytest.approx(value, rel=rel[quantity]), quantity


def test_water_matches_independent_iapws_code(liquids):
    # Same formulations, independent code: agreement to solver precision (1e-6) is required.
    # Surface tension: CoolProp uses the Mulero et al. (2012) fit, the reference is the IAPWS 2014
    # release; they differ by ~0.1 % at 20-60 degC, so 0.3 % is allowed.
    water = liquids["water"]
    for T in (T24, 333.15, 353.15):
        for p in (ATM, 2e6):
            s = water.liquid(T, p)
            rho = iapws95_rho(T, p)
            cp = iapws95_properties(T, p)[5]
            assert s.rho == pytest.approx(rho, rel=1e-6)
            assert s.cp == pytest.approx(cp, rel=1e-6)
            assert s.mu == pytest.approx(mu_IAPWS(T, rho), rel=1e-6)
            assert s.k == pytest.approx(k_IAPWS(T, rho), rel=1e-4)  # reference omits the tiny critical enhancement
            assert s.p_sat == pytest.approx(iapws95_Psat(T), rel=1e-6)
            assert s.sigma == pytest.approx(sigma_IAPWS(T), rel=3e-3)
    assert water.T_sat(ATM) == pytest.approx(iapws95_Tsat(ATM), rel=1e-8)


def test_water_boiling_point():
    assert F.load_fluid("water").T_sat(ATM) == pytest.approx(373.12, abs=0.05)


def test_critical_and_triple_points_from_coolprop8(liquids):
    # CoolProp 8 reports the critical point of the n-heptane EOS itself (541.2259 K, 2.7738 MPa),
    # not the Span & Wagner (2003) reducing values 540.13 K / 2.736 MPa.
    heptane = liquids["n-heptane"]
    assert heptane.T_critical == pytest.approx(541.2259, abs=1e-3)
    assert heptane.p_critical == pytest.approx(2.7738e6, rel=1e-4)
    assert heptane.T_triple == pytest.approx(182.55, abs=1e-6)
    water = liquids["water"]
    assert (water.T_critical, water.p_critical, water.T_triple) == pytest.approx((647.096, 22.064e6, 273.16))


# --- cross-check against independent correlations through `thermo` (fluids.THERMO_METHODS: DIPPR,
# VDI Heat Atlas, Zabransky et al., CRC), at 24 degC, the normal boiling point minus 5 K and midway.
# Bounds: the measured disagreement (dropwall/benchmarks/property_lookup.py, "thermo_vs_coolprop") rounded up to
# the next 0.5 %, at least 1 %; each is within the few-percent uncertainty of generic DIPPR/VDI fits.
# The large ones are documented in dropwall/properties/README.md: n-dodecane sigma, mu, k near its boiling point
# (DIPPR/VDI vs the Huber 2004 and Mulero 2012 correlations), ethanol sigma (see the dedicated test).
DISAGREEMENT_BOUND_PERCENT = {
    "ethanol":    dict(rho=1.0, cp=2.5, mu=1.0, k=3.0, sigma=4.0, p_sat=1.0, h_fg=1.0),
    "n-decane":   dict(rho=1.0, cp=1.5, mu=1.0, k=2.0, sigma=1.5, p_sat=1.0, h_fg=1.0),
    "n-dodecane": dict(rho=1.0, cp=1.0, mu=5.5, k=4.5, sigma=7.5, p_sat=1.0, h_fg=2.0),
    "n-heptane":  dict(rho=1.0, cp=1.0, mu=3.5, k=2.0, sigma=1.0, p_sat=1.0, h_fg=1.0),
    "water":      dict(rho=1.0, cp=1.0, mu=2.5, k=1.0, sigma=1.5, p_sat=1.0, h_fg=1.0),
}


@pytest.mark.parametrize("name", sorted(DISAGREEMENT_BOUND_PERCENT))
def test_liquid_against_independent_correlations(liquids, name):
    fluid = liquids[name]
    T_b = fluid.T_sat(ATM)
    compared = set()
    for T in (298.15, 0.5 * (298.15 + T_b - 5.0), T_b - 5.0):
        state = fluid.liquid(T, ATM)
        for quantity, (value, method) in F.thermo_liquid(fluid, T).items():
            if math.isnan(value):
                continue                                  # T outside the method's range
            compared.add(quantity)
            deviation = 100.0 * abs(getattr(state, quantity) / value - 1.0)
            assert deviation <= DISAGREEMENT_BOUND_PERCENT[name][quantity], (quantity, T, method, deviation)
    assert compared == set(F.THERMO_METHODS)              # every quantity checked at least once


def test_ethanol_surface_tension_disagreement_is_the_documented_one(liquids):
    # Known: Mulero et al. (2012), CoolProp's correlation and the one dropwall uses, lies 3-6 % below the
    # VDI Heat Atlas PPDS fit at 340-390 K (Jasper 1972 and Somayajulu 1988 in thermo agree with VDI).
    # The test fails if either source changes, so that dropwall/properties/README.md is revisited.
    ethanol = liquids["ethanol"]
    for T, low, high in ((340.0, 3.0, 3.5), (360.0, 4.0, 4.7), (390.0, 5.2, 6.0)):
        coolprop = ethanol.liquid(T, 1e6).sigma           # sigma depends on T only; 10 bar keeps 390 K liquid
        vdi, method = F.thermo_liquid(ethanol, T)["sigma"]
        assert method == "VDI_PPDS"
        assert low <= 100.0 * (1.0 - coolprop / vdi) <= high, T


def test_cas_identifies_same_compound_in_chemicals(liquids):
    for fluid in liquids.values():
        metadata = chemicals.search_chemical(fluid.cas)
        assert metadata.CASs == fluid.cas
        assert metadata.MW / 1e3 == pytest.approx(fluid.molar_mass, rel=1e-4)


def test_compressed_liquid_at_80C_20bar(liquids):
    for fluid in liquids.values():
        p = min(2e6, 0.95 * fluid.p_critical)       # n-dodecane: p_c = 1.82 MPa
        hot = fluid.liquid(353.15, p)
        assert hot.T_sat > 353.15
        assert all(math.isfinite(v) and v > 0 for v in vars(hot).values())
        # saturation quantities depend on T only
        same_T_low_p = fluid.liquid(353.15, 0.75 * p)
        assert (hot.sigma, hot.p_sat, hot.h_fg) == (same_T_low_p.sigma, same_T_low_p.p_sat, same_T_low_p.h_fg)
        assert hot.rho > same_T_low_p.rho  # compressibility
    water = liquids["water"]
    assert water.liquid(353.15, 2e6).rho == pytest.approx(iapws95_rho(353.15, 2e6), rel=1e-6)


def test_liquid_right_up_to_saturation(liquids):
    heptane = liquids["n-heptane"]
    T_sat = heptane.T_sat(ATM)
    assert heptane.liquid(T_sat - 1e-6, ATM).rho == pytest.approx(heptane.liquid(T_sat - 1e-3, ATM).rho, rel=1e-5)


# --- recorded sources
EXPECTED_SOURCES = {
    "water": dict(rho="Wagner-JPCRD-2002", mu="Huber-JPCRD-2009", k="Huber-JPCRD-2012", sigma="Mulero-JPCRD-2012"),
    "ethanol": dict(rho="Schroeder-JPCRD-2014", mu="Kiselev-IECR-2005", k="Assael-JPCRD-2013-Ethanol",
                    sigma="Mulero-JPCRD-2012"),
    "n-heptane": dict(rho="Span-IJT-2003B", mu="Michailidou-JPCRD-2014-Heptane", k="Assael-JPCRD-2013-Heptane",
                      sigma="Mulero-JPCRD-2012"),
    "n-decane": dict(rho="Lemmon-JCED-2006", mu="Huber-FPE-2004", k="Huber-FPE-2005", sigma="Mulero-JPCRD-2012"),
    "n-dodecane": dict(rho="Lemmon-EF-2004", mu="Huber-EF-2004", k="Huber-EF-2004", sigma="Mulero-JPCRD-2012"),
    "air": dict(rho="Lemmon-JPCRD-2000", mu="Lemmon-IJT-2004", k="Lemmon-IJT-2004"),
    "nitrogen": dict(rho="Span-JPCRD-2000", mu="Lemmon-IJT-2004", k="Lemmon-IJT-2004"),
}


@pytest.mark.parametrize("name", sorted(EXPECTED_SOURCES))
def test_sources_recorded_per_quantity(name):
    card = F.load_fluid(name) if name in F.available_fluids() else F.load_gas(name)
    for quantity, key in EXPECTED_SOURCES[name].items():
        source = card.source_of(quantity)
        assert source.provider == "CoolProp"
        assert source.keys[0] == key
        assert len(source.cite) == len(source.keys)
    assert card.source_of("cp") is card.source_of("rho")  # both from the EOS


def test_card_claiming_wrong_source_is_refused(tmp_path, monkeypatch):
    text = (F.FLUID_CARDS / "ethanol.yaml").read_text().replace("Kiselev-IECR-2005", "Made-Up-2020")
    (tmp_path / "ethanol.yaml").write_text(text)
    monkeypatch.setattr(F, "FLUID_CARDS", tmp_path)
    with pytest.raises(PropertyError, match=r"ethanol.*Made-Up-2020.*CoolProp uses \['Kiselev-IECR-2005'\]"):
        F.load_fluid("ethanol")


def test_card_missing_a_quantity_is_refused(tmp_path, monkeypatch):
    text = (F.FLUID_CARDS / "water.yaml").read_text().replace("[rho, cp, p_sat, h_fg, T_sat]", "[rho, cp, p_sat, T_sat]")
    (tmp_path / "water.yaml").write_text(text)
    monkeypatch.setattr(F, "FLUID_CARDS", tmp_path)
    with pytest.raises(PropertyError, match=r"water: sources cover.*h_fg"):
        F.load_fluid("water")


# --- refusals
def test_above_critical_pressure(liquids):
    with pytest.raises(PropertyError) as err:
        liquids["n-heptane"].check_liquid(300.0, 3e6)
    assert str(err.value) == ("n-heptane: pressure 3 MPa is at or above the critical pressure of n-heptane "
                              "(2.774 MPa): a liquid drop needs p < p_c")


@pytest.mark.parametrize("T", [273.16, 270.0])
def test_triple_point_wall(liquids, T):
    with pytest.raises(PropertyError) as err:
        liquids["water"].liquid(T, ATM)
    message = str(err.value)
    assert message.startswith(f"water: temperature {T:.2f} K is at or below the triple-point temperature")
    assert "needs 273.16 K < T < 373.12 K" in message


def test_boiling_and_critical_temperature(liquids):
    heptane = liquids["n-heptane"]
    with pytest.raises(PropertyError, match=r"n-heptane: temperature 380.00 K .* boiling point .* "
                                            r"101.3 kPa needs 182.55 K < T < 371.53 K"):
        heptane.liquid(380.0, ATM)
    with pytest.raises(PropertyError, match=r"n-heptane: temperature 545.00 K .* critical temperature .*541.23 K"):
        heptane.check_liquid(545.0, 2e6)
    with pytest.raises(PropertyError, match=r"water: pressure 500 Pa is below the triple-point pressure .*611.7 Pa"):
        liquids["water"].check_liquid(300.0, 500.0)


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -5.0, "hot"])
def test_non_physical_inputs(liquids, bad):
    with pytest.raises(PropertyError, match=r"n-heptane: temperature .* a finite value > 0 K is required"):
        liquids["n-heptane"].liquid(bad, ATM)


def test_unknown_names():
    with pytest.raises(PropertyError, match=r"unknown fluid 'diesel'; available fluid cards: ethanol, n-decane, "
                                            r"n-dodecane, n-heptane, water"):
        F.load_fluid("diesel")
    with pytest.raises(PropertyError, match=r"unknown gas 'argon'; available gas cards: air, nitrogen"):
        F.load_gas("argon")


def test_coolprop_failures_and_bad_values_become_property_errors(liquids, monkeypatch):
    heptane = liquids["n-heptane"]
    monkeypatch.setattr(F, "PropsSI", lambda *args: float("nan"))
    with pytest.raises(PropertyError, match=r"n-heptane: CoolProp \(n-Heptane\) gave T_sat = nan"):
        heptane.liquid(300.0, ATM)

    def fails(*args):
        raise ValueError("internal CoolProp text")
    monkeypatch.setattr(F, "PropsSI", fails)
    with pytest.raises(PropertyError) as err:
        heptane.T_sat(ATM)
    assert "internal CoolProp text" not in str(err.value)
    assert "n-heptane: CoolProp (n-Heptane) could not evaluate T_sat" in str(err.value)


def test_non_positive_result_is_refused(liquids, monkeypatch):
    heptane = liquids["n-heptane"]
    real = F.PropsSI
    monkeypatch.setattr(F, "PropsSI", lambda out, *args: -1.0 if out == "V" else real(out, *args))
    with pytest.raises(PropertyError, match=r"n-heptane: CoolProp gave mu = -1.0 at T = 300.00 K"):
        heptane.liquid(300.0, ATM)


def test_unknown_coolprop_name_is_refused(tmp_path, monkeypatch):
    shutil.copy(F.GAS_CARDS / "nitrogen.yaml", tmp_path / "argon.yaml")
    text = (tmp_path / "argon.yaml").read_text().replace("coolprop_name: Nitrogen", "coolprop_name: NoSuchGas")
    (tmp_path / "argon.yaml").write_text(text)
    monkeypatch.setattr(F, "GAS_CARDS", tmp_path)
    with pytest.raises(PropertyError, match=r"argon: CoolProp \(NoSuchGas\) could not evaluate molar mass"):
        F.load_gas("argon")


# --- gases
def test_air_matches_independent_lemmon_code():
    # Same formulations (Lemmon 2000 EOS, Lemmon & Jacobsen 2004 transport), independent code.
    # cp against the usual 1006 J/kg/K at 24 degC, 1 atm (air tables, e.g. Incropera Table A.4).
    air = F.load_gas("air")
    for T, p in ((T24, ATM), (400.0, 2e6)):
        s = air.state(T, p)
        rho_molar = lemmon2000_rho(T, p)
        assert s.rho / air.molar_mass == pytest.approx(rho_molar, rel=1e-6)
        assert s.mu == pytest.approx(mu_air_lemmon(T, rho_molar), rel=1e-6)
        assert s.k == pytest.approx(k_air_lemmon(T, rho_molar), rel=1e-3)  # reference omits critical enhancement
    assert air.state(T24, ATM).cp == pytest.approx(1006.0, rel=2e-3)


def test_nitrogen_against_independent_correlations():
    # DIPPR (Perry's 8th ed.) gas viscosity/conductivity: spread 0.5 % and 1.4 %, allowed 2 % and 3 %;
    # ideal-gas density and TRC ideal-gas cp: real-gas corrections at 1 atm are < 0.2 %, allowed 0.5 %.
    gas = F.load_gas("nitrogen")
    s = gas.state(T24, ATM)
    assert s.rho == pytest.approx(ATM * gas.molar_mass / (8.314462618 * T24), rel=5e-3)
    for cls, method, quantity, rel in ((ViscosityGas, "DIPPR_PERRY_8E", "mu", 2e-2),
                                       (ThermalConductivityGas, "DIPPR_PERRY_8E", "k", 3e-2),
                                       (HeatCapacityGas, "TRCIG", "cp", 5e-3)):
        ref = cls(CASRN=gas.cas)
        ref.method = method
        value = ref.T_dependent_property(T24) / (gas.molar_mass if quantity == "cp" else 1.0)
        assert getattr(s, quantity) == pytest.approx(value, rel=rel), quantity


def test_gas_refuses_condensing_or_out_of_range_states():
    air = F.load_gas("air")
    with pytest.raises(PropertyError, match=r"air: temperature 100.00 K is outside .* 132.53 K .* < T <= 2000.00 K"):
        air.state(100.0, ATM)
    with pytest.raises(PropertyError, match=r"air: pressure 3000 MPa is above the EOS limit; allowed 0 < p <= 2000 MPa"):
        air.check_state(300.0, 3e9)
