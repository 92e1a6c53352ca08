"""Fluid-property layer: liquid-drop and ambient-gas properties from fluid cards.

A card (``properties/fluids/<name>.yaml`` for liquids, ``properties/gases/<name>.yaml`` for
ambient gases: package data of dropwall, see paths.py) names a CoolProp fluid and records, per
quantity, which CoolProp model supplies it.  Loading a card checks those records against the CoolProp build
in use, so a card never claims a source that is not the one evaluated.

Properties are evaluated with CoolProp's Helmholtz-energy backend (HEOS):

    I.H. Bell, J. Wronski, S. Quoilin, V. Lemort (2014), Pure and Pseudo-pure Fluid
    Thermophysical Property Evaluation and the Open-Source Thermophysical Property
    Library CoolProp, Ind. Eng. Chem. Res. 53:2498-2508, doi:10.1021/ie4033999

The equation-of-state and transport-model references for each fluid are in its card.
``Fluid.liquid(T, p)`` and ``Gas.state(T, p)`` give one state; ``Fluid.liquid_curves``,
``Fluid.saturation_curves``, ``Fluid.vapour_curves`` and ``Gas.curves`` give the same
quantities on an array of temperatures (one vectorised CoolProp call per quantity), from
which ``dropwall.property_tables`` builds its lookup tables.  ``thermo_liquid`` evaluates
the liquid quantities with independent correlations through ``thermo``, the cross-check
of the CoolProp values.

Each card also carries the vapour's (or gas's) diffusion volume for the Fuller et al.
vapour-gas diffusivity, with the atoms it is summed from and the source of the atomic values.

Units are SI throughout: K, Pa, kg/m3, Pa s, N/m, W/m/K, J/kg/K, J/kg, kg/mol.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from functools import lru_cache

import numpy as np
import yaml

from . import table_cache
from .paths import PROPERTIES, card_names

FLUID_CARDS = PROPERTIES / "fluids"
GAS_CARDS = PROPERTIES / "gases"

# CoolProp model that supplies each quantity; its references are CoolProp's
# "BibTeX-<model>" entries (plus "BibTeX-CP0", the ideal-gas part, for the EOS).
_MODEL = {
    "rho": "EOS", "cp": "EOS", "p_sat": "EOS", "h_fg": "EOS", "T_sat": "EOS",
    "mu": "VISCOSITY", "k": "CONDUCTIVITY", "sigma": "SURFACE_TENSION",
}
_CARD_KEYS = {"display_name", "coolprop_name", "cas", "molar_mass", "diffusion_volume", "sources", "notes"}
_SOURCE_KEYS = {"quantities", "provider", "model", "keys", "cite"}
_DIFFUSION_VOLUME_KEYS = {"value", "source"}
# Tiny molar density [mol/m3] standing for the zero-density (dilute-gas) limit; CoolProp refuses 0. It must
# sit below the saturated-vapour density at the triple point of every card's fluid (ethanol: 3.6e-7 mol/m3 at
# 159 K), since CoolProp >= 8 refuses transport properties of two-phase states.
_DILUTE_MOLAR_DENSITY = 1e-9
_PROVIDERS = ("CoolProp",)


class PropertyError(ValueError):
    """A card or a requested state refused by the property layer.

    The message names the fluid, the quantity, the offending value and what is allowed.
    """


class PropertyWarning(UserWarning):
    """A request the property layer serves by clamping to the end of a valid range; the message says where."""


@dataclass(frozen=True)
class LiquidState:
    """Liquid properties at (T_K [K], p_Pa [Pa]).

    rho [kg/m3], mu [Pa s], k [W/m/K], cp [J/kg/K]: compressed/subcooled liquid at (T, p).
    sigma [N/m], p_sat [Pa], h_fg [J/kg]: saturation at T (sigma is T-only in CoolProp).
    T_sat [K]: boiling point at p_Pa.
    """

    T_K: float
    p_Pa: float
    rho: float
    mu: float
    sigma: float
    k: float
    cp: float
    p_sat: float
    h_fg: float
    T_sat: float


@dataclass(frozen=True)
class GasState:
    """Gas properties at (T_K [K], p_Pa [Pa]): rho [kg/m3], mu [Pa s], k [W/m/K], cp [J/kg/K]."""

    T_K: float
    p_Pa: float
    rho: float
    mu: float
    k: float
    cp: float


@dataclass(frozen=True)
class Source:
    """Where ``quantities`` come from: provider, its model, BibTeX keys and full citations."""

    quantities: tuple[str, ...]
    provider: str
    model: str
    keys: tuple[str, ...]
    cite: tuple[str, ...]


@dataclass(frozen=True)
class _Card:
    """Fields common to liquid and gas cards; ``name`` is the card's file stem."""

    name: str
    display_name: str
    coolprop_name: str
    cas: str
    molar_mass: float  # kg/mol
    diffusion_volume: float  # Fuller et al. diffusion volume (sum of atomic volumes, cm3/mol by convention)
    diffusion_volume_source: str
    sources: tuple[Source, ...]

    def source_of(self, quantity: str) -> Source:
        """The recorded source of ``quantity`` (a LiquidState/GasState field name)."""
        for source in self.sources:
            if quantity in source.quantities:
                return source
        raise PropertyError(f"{self.name}: no source recorded for quantity {quantity!r}")

    def _query(self, quantity: str, output: str, in1: str, v1: float, in2: str, v2: float) -> float:
        return _propssi(self.name, self.coolprop_name, quantity, output, in1, v1, in2, v2)

    def _checked(self, T, p, values: dict) -> dict:
        """``values`` (quantity -> scalar or array over T) after checking every entry is finite and > 0."""
        for quantity, value in values.items():
            bad = np.flatnonzero(~(np.isfinite(value) & (np.asarray(value) > 0.0)))
            if bad.size:
                at = np.ravel(T)[bad[0]] if np.ndim(T) else T
                where = f"T = {at:.2f} K" + ("" if p is None else f", p = {_fmt_p(p)}")
                raise PropertyError(
                    f"{self.name}: CoolProp gave {quantity} = {float(np.ravel(value)[bad[0]])!r} at {where}; "
                    f"a finite positive value is required")
        return values


@dataclass(frozen=True)
class Fluid(_Card):
    """A liquid-drop fluid; constants from CoolProp's EOS: T_critical [K], p_critical [Pa],
    T_triple [K], p_triple [Pa], and its upper temperature limit T_max [K]."""

    T_critical: float
    p_critical: float
    T_triple: float
    p_triple: float
    T_max: float

    def T_sat(self, p: float) -> float:
        """Boiling point [K] at pressure p [Pa] (saturated liquid, Q = 0); needs p_triple < p < p_critical."""
        p = _positive_input(self.name, "pressure", p, "Pa")
        if not self.p_triple < p < self.p_critical:
            raise PropertyError(
                f"{self.name}: pressure {_fmt_p(p)} has no boiling point; T_sat needs "
                f"{_fmt_p(self.p_triple)} (triple point) < p < {_fmt_p(self.p_critical)} (critical point)")
        return self._query("T_sat", "T", "P", p, "Q", 0.0)

    def check_liquid(self, T: float, p: float, T_sat: float | None = None) -> None:
        """Raise PropertyError unless (T [K], p [Pa]) is a liquid state:
        p_triple < p < p_critical and T_triple < T < T_sat(p) (< T_critical). ``T_sat`` [K], when the
        caller has it (from the tables), saves the CoolProp query."""
        self._check_liquid(T, p, T_sat=T_sat)

    def liquid(self, T: float, p: float) -> LiquidState:
        """Liquid properties at T [K], p [Pa]; see LiquidState. Refuses non-liquid states."""
        T, p, T_sat = self._check_liquid(T, p)
        saturation = self._saturation_values(T)
        values = self._checked(T, p, {**self._liquid_values(T, p), "p_sat": saturation["p_sat"],
                                      "h_fg": saturation["h_fg"]})
        return LiquidState(T_K=T, p_Pa=p, **values, T_sat=T_sat)

    def liquid_curves(self, T, p: float) -> dict[str, np.ndarray]:
        """rho [kg/m3], mu [Pa s], k [W/m/K], cp [J/kg/K] of the liquid at pressure p [Pa] and sigma [N/m]
        (saturation, T only) on the temperatures T [K] (1-D array), each in the closed liquid range
        T_triple <= T <= T_sat(p): the ends are the triple-point and the saturated liquid."""
        T = _temperatures(self.name, T)
        p = self._check_liquid(T.min(), p, closed=True)[1]
        self._check_liquid(T.max(), p, closed=True)
        return self._checked(T, p, self._liquid_values(T, p))

    def saturation_curves(self, T) -> dict[str, np.ndarray]:
        """On the temperatures T [K] (1-D array, T_triple <= T < T_critical): p_sat [Pa], h_fg [J/kg],
        and the saturated liquid and vapour densities rho_l_sat, rho_v_sat [kg/m3]."""
        T = _temperatures(self.name, T)
        if not (T.min() >= self.T_triple and T.max() < self.T_critical):
            raise PropertyError(
                f"{self.name}: saturation temperatures {T.min():.2f}-{T.max():.2f} K requested; the saturation "
                f"curve needs {self.T_triple:.2f} K (triple point) <= T < {self.T_critical:.2f} K (critical point)")
        return self._checked(T, None, self._saturation_values(T))

    def vapour_curves(self, T) -> dict[str, np.ndarray]:
        """The vapour in the zero-density (dilute-gas) limit on the temperatures T [K] (1-D array,
        T_triple <= T <= T_max of the EOS): ideal-gas cp [J/kg/K], mu [Pa s], k [W/m/K]. These are
        the pure-component values the kinetic-theory mixture rules for vapour + gas take."""
        T = _temperatures(self.name, T)
        if not (T.min() >= self.T_triple and T.max() <= self.T_max):
            raise PropertyError(
                f"{self.name}: vapour temperatures {T.min():.2f}-{T.max():.2f} K requested; the vapour "
                f"correlations cover {self.T_triple:.2f} K (triple point) <= T <= {self.T_max:.2f} K (EOS limit)")
        q, dilute = self._query, _DILUTE_MOLAR_DENSITY
        return self._checked(T, None, {
            "cp": q("cp", "Cp0mass", "T", T, "Dmolar", dilute),
            "mu": q("mu", "V", "T", T, "Dmolar", dilute),
            "k": q("k", "L", "T", T, "Dmolar", dilute),
        })

    def _liquid_values(self, T, p: float) -> dict:
        q = self._query
        return {
            "rho": q("rho", "D", "T", T, "P|liquid", p),
            "mu": q("mu", "V", "T", T, "P|liquid", p),
            "sigma": q("sigma", "I", "T", T, "Q", 0.0),
            "k": q("k", "L", "T", T, "P|liquid", p),
            "cp": q("cp", "C", "T", T, "P|liquid", p),
        }

    def _saturation_values(self, T) -> dict:
        q = self._query
        return {
            "p_sat": q("p_sat", "P", "T", T, "Q", 0.0),
            "h_fg": q("h_fg", "H", "T", T, "Q", 1.0) - q("h_fg", "H", "T", T, "Q", 0.0),
            "rho_l_sat": q("rho_l_sat", "D", "T", T, "Q", 0.0),
            "rho_v_sat": q("rho_v_sat", "D", "T", T, "Q", 1.0),
        }

    def _check_liquid(self, T: float, p: float, closed: bool = False,
                      T_sat: float | None = None) -> tuple[float, float, float]:
        """Checked (T, p, T_sat(p)); ``closed`` also admits the ends T = T_triple and T = T_sat(p)."""
        T = _positive_input(self.name, "temperature", T, "K")
        p = _positive_input(self.name, "pressure", p, "Pa")
        if p >= self.p_critical:
            raise PropertyError(
                f"{self.name}: pressure {_fmt_p(p)} is at or above the critical pressure of {self.name} "
                f"({_fmt_p(self.p_critical)}): a liquid drop needs p < p_c")
        if p <= self.p_triple:
            raise PropertyError(
                f"{self.name}: pressure {_fmt_p(p)} is below the triple-point pressure of {self.name} "
                f"({_fmt_p(self.p_triple)}): a liquid drop needs p > p_triple")
        T_sat = self.T_sat(p) if T_sat is None else T_sat
        le = "<=" if closed else "<"
        allowed = f"a liquid drop at {_fmt_p(p)} needs {self.T_triple:.2f} K {le} T {le} {T_sat:.2f} K"
        if T >= self.T_critical:
            reason = f"at or above the critical temperature of {self.name} ({self.T_critical:.2f} K)"
        elif T > T_sat or (T == T_sat and not closed):
            reason = f"{'above' if closed else 'at or above'} the boiling point of {self.name} at this pressure ({T_sat:.2f} K)"
        elif T < self.T_triple or (T == self.T_triple and not closed):
            reason = f"{'below' if closed else 'at or below'} the triple-point temperature of {self.name} ({self.T_triple:.2f} K)"
        else:
            return T, p, T_sat
        raise PropertyError(f"{self.name}: temperature {T:.2f} K is {reason}; {allowed}")


@dataclass(frozen=True)
class Gas(_Card):
    """An ambient gas; T_critical [K] and the EOS limits T_max [K], p_max [Pa] from CoolProp."""

    T_critical: float
    T_max: float
    p_max: float

    def check_state(self, T: float, p: float) -> None:
        """Raise PropertyError unless T_critical < T <= T_max and 0 < p <= p_max (single-phase gas)."""
        self._check_state(T, p)

    def state(self, T: float, p: float) -> GasState:
        """Gas properties at T [K], p [Pa]; see GasState."""
        T, p = self._check_state(T, p)
        return GasState(T_K=T, p_Pa=p, **self._checked(T, p, self._values(T, p)))

    def curves(self, T, p: float) -> dict[str, np.ndarray]:
        """rho [kg/m3], mu [Pa s], k [W/m/K], cp [J/kg/K] at pressure p [Pa] on the temperatures T [K]
        (1-D array, each in the single-phase range of check_state)."""
        T = _temperatures(self.name, T)
        p = self._check_state(T.min(), p)[1]
        self._check_state(T.max(), p)
        return self._checked(T, p, self._values(T, p))

    def _values(self, T, p: float) -> dict:
        q = self._query
        return {
            "rho": q("rho", "D", "T", T, "P", p),
            "mu": q("mu", "V", "T", T, "P", p),
            "k": q("k", "L", "T", T, "P", p),
            "cp": q("cp", "C", "T", T, "P", p),
        }

    def _check_state(self, T: float, p: float) -> tuple[float, float]:
        T = _positive_input(self.name, "temperature", T, "K")
        p = _positive_input(self.name, "pressure", p, "Pa")
        if not self.T_critical < T <= self.T_max:
            raise PropertyError(
                f"{self.name}: temperature {T:.2f} K is outside the ambient-gas range "
                f"{self.T_critical:.2f} K (critical point) < T <= {self.T_max:.2f} K (EOS limit)")
        if p > self.p_max:
            raise PropertyError(
                f"{self.name}: pressure {_fmt_p(p)} is above the EOS limit; allowed 0 < p <= {_fmt_p(self.p_max)}")
        return T, p


def available_fluids() -> list[str]:
    """Names of the liquid cards (``FLUID_CARDS``)."""
    return card_names(FLUID_CARDS, "fluid")


def available_gases() -> list[str]:
    """Names of the gas cards (``GAS_CARDS``)."""
    return card_names(GAS_CARDS, "gas")


def load_fluid(name: str) -> Fluid:
    """Load and check the liquid card ``name`` (see available_fluids()); cached in the process and on
    disk (table_cache.py), keyed by the card's bytes."""
    return _load_card(Fluid, FLUID_CARDS, name, _card_bytes(FLUID_CARDS, name))


def load_gas(name: str) -> Gas:
    """Load and check the gas card ``name`` (see available_gases()); cached like load_fluid."""
    return _load_card(Gas, GAS_CARDS, name, _card_bytes(GAS_CARDS, name))


def _card_bytes(directory, name: str) -> bytes:
    path = directory / f"{name}.yaml"
    return path.read_bytes() if path.is_file() else b""


@lru_cache(maxsize=None)
def _load_card(kind, directory, name: str, card_bytes: bytes):
    def build():
        if kind is Fluid:
            card = _read_card(directory, "fluid", name, _quantities(LiquidState))
            const = _constants(card, ("Tcrit", "pcrit", "Ttriple", "ptriple", "Tmax"))
            return Fluid(**card, T_critical=const[0], p_critical=const[1], T_triple=const[2], p_triple=const[3],
                         T_max=const[4])
        card = _read_card(directory, "gas", name, _quantities(GasState))
        const = _constants(card, ("Tcrit", "Tmax", "pmax"))
        return Gas(**card, T_critical=const[0], T_max=const[1], p_max=const[2])
    return table_cache.cached((kind.__name__, str(directory), name, card_bytes), build)[0]


# Independent correlations for the cross-check, by thermo method name (none is a CoolProp or REFPROP
# fit): DIPPR = Perry's Chemical Engineers' Handbook, 8th ed. (2008), Table 2; VDI_PPDS and VDI_TABULAR =
# VDI Heat Atlas, 2nd ed. (2010), D3.1; ZABRANSKY_SPLINE_C = M. Zabransky, V. Ruzicka, E.S. Domalski (2001),
# Heat Capacity of Liquids: Critical Review and Recommended Values. Supplement I, J. Phys. Chem. Ref. Data
# 30:1199-1689, doi:10.1063/1.1407866; CRCSTD = CRC Handbook of Chemistry and Physics, standard-state value
# at 298.15 K (thermo has no temperature-dependent independent n-heptane liquid cp below its boiling point).
# Entry: quantity -> (thermo class, method, per-fluid method or (method, (T_low, T_high) [K])).
THERMO_METHODS = {
    "rho": ("VolumeLiquid", "DIPPR_PERRY_8E", {"water": "VDI_PPDS"}),
    "cp": ("HeatCapacityLiquid", "ZABRANSKY_SPLINE_C", {"n-heptane": ("CRCSTD", (298.15, 298.15))}),
    "mu": ("ViscosityLiquid", "DIPPR_PERRY_8E", {}),
    "k": ("ThermalConductivityLiquid", "DIPPR_PERRY_8E", {}),
    "sigma": ("SurfaceTension", "VDI_PPDS", {}),
    "p_sat": ("VaporPressure", "DIPPR_PERRY_8E", {}),
    "h_fg": ("EnthalpyVaporization", "DIPPR_PERRY_8E", {}),
}


def thermo_liquid(fluid: Fluid, T: float) -> dict[str, tuple[float, str]]:
    """The liquid quantities of THERMO_METHODS at T [K] from ``thermo`` (C. Bell et al.,
    https://github.com/CalebBell/thermo), each as (value in SI per kg, thermo method).

    These correlations are fits along the saturation line: compare them with CoolProp at a pressure
    near 1 atm. Outside a method's temperature limits (thermo's ``T_limits`` or those of THERMO_METHODS)
    the value is NaN.
    """
    import thermo  # imported here: loading its data takes about a second and only the cross-check needs it

    values = {}
    for quantity, (class_name, method, per_fluid) in THERMO_METHODS.items():
        correlation = getattr(thermo, class_name)(CASRN=fluid.cas)
        choice = per_fluid.get(fluid.name, method)
        correlation.method, (T_low, T_high) = (choice, correlation.T_limits[choice]) if isinstance(choice, str) else choice
        value = correlation.T_dependent_property(T) if T_low <= T <= T_high else None
        if value is None:
            value = math.nan
        elif quantity == "rho":
            value = fluid.molar_mass / value      # m3/mol -> kg/m3
        elif quantity in ("cp", "h_fg"):
            value = value / fluid.molar_mass      # per mol -> per kg
        values[quantity] = (value, correlation.method)
    return values


def _quantities(state_class) -> list[str]:
    """The property fields of a state class (all but the state point T_K, p_Pa)."""
    return [f.name for f in fields(state_class) if f.name not in ("T_K", "p_Pa")]


def _read_card(directory, kind: str, name: str, quantities: list[str]) -> dict:
    """Parse and validate the ``kind`` ("fluid" or "gas") card ``name``; returns the _Card fields."""
    names = card_names(directory, kind)
    if name not in names:
        raise PropertyError(f"unknown {kind} {name!r}; available {kind} cards: {', '.join(names)}")
    path = directory / f"{name}.yaml"
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise PropertyError(f"{name}: card {path} is not valid YAML ({exc})") from exc
    if not isinstance(data, dict):
        raise PropertyError(f"{name}: card {path} must be a mapping of {sorted(_CARD_KEYS)}")
    keys = set(data)
    if keys - _CARD_KEYS or (_CARD_KEYS - {"notes"}) - keys:
        raise PropertyError(
            f"{name}: card {path} has keys {sorted(keys)}; required "
            f"{sorted(_CARD_KEYS - {'notes'})}, optional ['notes']")
    coolprop_name = str(data["coolprop_name"])
    molar_mass = _positive_input(name, "molar_mass", data["molar_mass"], "kg/mol")
    M = _propssi(name, coolprop_name, "molar mass", "M", "", 0.0, "", 0.0)
    if abs(molar_mass - M) > 1e-6 * M:
        raise PropertyError(
            f"{name}: card molar_mass {molar_mass} kg/mol differs from CoolProp's {M} kg/mol for {coolprop_name}")
    sources = tuple(_read_source(name, coolprop_name, entry) for entry in _as_list(name, "sources", data["sources"]))
    recorded = [q for source in sources for q in source.quantities]
    if sorted(recorded) != sorted(quantities):
        raise PropertyError(
            f"{name}: sources cover quantities {sorted(recorded)}; each of {sorted(quantities)} must appear once")
    volume = data["diffusion_volume"]
    if not isinstance(volume, dict) or set(volume) != _DIFFUSION_VOLUME_KEYS:
        raise PropertyError(
            f"{name}: diffusion_volume must be a mapping with exactly the keys {sorted(_DIFFUSION_VOLUME_KEYS)}; "
            f"got {volume!r}")
    return dict(name=name, display_name=str(data["display_name"]), coolprop_name=coolprop_name,
                cas=str(data["cas"]), molar_mass=molar_mass,
                diffusion_volume=_positive_input(name, "diffusion_volume", volume["value"], "cm3/mol"),
                diffusion_volume_source=str(volume["source"]), sources=sources)


def _read_source(name: str, coolprop_name: str, entry) -> Source:
    """Validate one ``sources`` entry against the model CoolProp actually uses."""
    if not isinstance(entry, dict) or set(entry) != _SOURCE_KEYS:
        raise PropertyError(f"{name}: each sources entry needs exactly the keys {sorted(_SOURCE_KEYS)}; got {entry!r}")
    source = Source(
        quantities=tuple(str(q) for q in _as_list(name, "quantities", entry["quantities"])),
        provider=str(entry["provider"]),
        model=str(entry["model"]),
        keys=tuple(str(k) for k in _as_list(name, "keys", entry["keys"])),
        cite=tuple(str(c) for c in _as_list(name, "cite", entry["cite"])),
    )
    if source.provider not in _PROVIDERS:
        raise PropertyError(f"{name}: provider {source.provider!r} is not supported; allowed: {', '.join(_PROVIDERS)}")
    for q in source.quantities:
        if _MODEL.get(q) != source.model:
            raise PropertyError(
                f"{name}: quantity {q!r} is recorded as model {source.model!r}; "
                f"dropwall.fluids evaluates it with CoolProp model {_MODEL.get(q, 'none')!r}")
    used = [get_fluid_param_string(coolprop_name, "BibTeX-" + source.model)]
    if source.model == "EOS":
        used.append(get_fluid_param_string(coolprop_name, "BibTeX-CP0"))
    used = tuple(key for key in used if key)
    if not used:
        raise PropertyError(f"{name}: CoolProp has no {source.model} model for {coolprop_name}")
    if source.keys != used:
        raise PropertyError(
            f"{name}: card records {source.model} references {list(source.keys)}, "
            f"but CoolProp uses {list(used)} for {coolprop_name}")
    if len(source.cite) != len(source.keys):
        raise PropertyError(f"{name}: {source.model} entry needs one citation per key {list(source.keys)}")
    return source


def _as_list(name: str, key: str, value) -> list:
    if not isinstance(value, list) or not value:
        raise PropertyError(f"{name}: {key} must be a non-empty list; got {value!r}")
    return value


def PropsSI(*args):  # noqa: N802 (CoolProp's name)
    """CoolProp.CoolProp.PropsSI, imported on first use: the import takes 2 s and 70 MB, which a run whose
    tables come from the cache (property_tables.py) never pays."""
    from CoolProp.CoolProp import PropsSI as props_si
    return props_si(*args)


def get_fluid_param_string(*args):
    """CoolProp.CoolProp.get_fluid_param_string, imported on first use (see PropsSI)."""
    from CoolProp.CoolProp import get_fluid_param_string as param_string
    return param_string(*args)


def _constants(card: dict, keys: tuple[str, ...]) -> list[float]:
    return [_propssi(card["name"], card["coolprop_name"], key, key, "", 0.0, "", 0.0) for key in keys]


def _propssi(name: str, coolprop_name: str, quantity: str, output: str, in1: str, v1, in2: str, v2: float):
    """CoolProp PropsSI on the HEOS backend for a scalar or a 1-D array v1; a failure, or a non-finite
    result (a vector call returns inf for the points it could not evaluate), becomes a PropertyError."""
    def where(at):
        return f" at {in1} = {at:g}, {in2.split('|')[0]} = {v2:g}" if in1 else ""
    try:
        value = PropsSI(output, in1, v1, in2, v2, "HEOS::" + coolprop_name)
    except ValueError as exc:
        at = np.ravel(v1)[0]
        raise PropertyError(f"{name}: CoolProp ({coolprop_name}) could not evaluate {quantity}{where(at)}") from exc
    bad = np.flatnonzero(~np.isfinite(value))
    if bad.size:
        raise PropertyError(f"{name}: CoolProp ({coolprop_name}) gave {quantity} = "
                            f"{float(np.ravel(value)[bad[0]])!r}{where(np.ravel(v1)[bad[0]])}")
    return value


def _temperatures(name: str, T) -> np.ndarray:
    """T as a non-empty 1-D float array of finite values > 0 K, else a PropertyError."""
    T = np.asarray(T, dtype=float)
    if T.ndim != 1 or T.size == 0 or not np.all(np.isfinite(T) & (T > 0.0)):
        raise PropertyError(f"{name}: temperatures must be a non-empty 1-D array of finite values > 0 K")
    return T


def _positive_input(name: str, quantity: str, value, unit: str) -> float:
    try:
        value = float(value)
    except (TypeError, ValueError):
        raise PropertyError(f"{name}: {quantity} {value!r} is not a number; a finite value > 0 {unit} is required") from None
    if not (math.isfinite(value) and value > 0.0):
        raise PropertyError(f"{name}: {quantity} {value!r} {unit} is not allowed; a finite value > 0 {unit} is required")
    return value


def _fmt_p(p: float) -> str:
    if p >= 1e6:
        return f"{p / 1e6:.4g} MPa"
    if p >= 1e3:
        return f"{p / 1e3:.4g} kPa"
    return f"{p:.4g} Pa"
