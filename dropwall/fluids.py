"""Fluid-property layer: liquid-drop and ambient-gas properties from fluid cards.

A card (``properties/fluids/<name>.yaml`` for liquids, ``properties/gases/<name>.yaml``
for ambient gases) names a CoolProp fluid and records, per quantity, which CoolProp
model supplies it.  Loading a card checks those records against the CoolProp build
in use, so a card never claims a source that is not the one evaluated.

Properties are constants evaluated at the case temperature and pressure with
CoolProp's Helmholtz-energy backend (HEOS):

    I.H. Bell, J. Wronski, S. Quoilin, V. Lemort (2014), Pure and Pseudo-pure Fluid
    Thermophysical Property Evaluation and the Open-Source Thermophysical Property
    Library CoolProp, Ind. Eng. Chem. Res. 53:2498-2508, doi:10.1021/ie4033999

The equation-of-state and transport-model references for each fluid are in its card.
``Fluid.liquid(T, p)`` and ``Gas.state(T, p)`` are pure functions of (T, p); a
temperature-dependent table is built by calling them on a grid.

Units are SI throughout: K, Pa, kg/m3, Pa s, N/m, W/m/K, J/kg/K, J/kg, kg/mol.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path

import yaml
from CoolProp.CoolProp import PropsSI, get_fluid_param_string

from .paths import PROPERTIES as PROPERTIES_DIR
FLUID_CARDS = PROPERTIES_DIR / "fluids"
GAS_CARDS = PROPERTIES_DIR / "gases"

# CoolProp model that supplies each quantity; its references are CoolProp's
# "BibTeX-<model>" entries (plus "BibTeX-CP0", the ideal-gas part, for the EOS).
_MODEL = {
    "rho": "EOS", "cp": "EOS", "p_sat": "EOS", "h_fg": "EOS", "T_sat": "EOS",
    "mu": "VISCOSITY", "k": "CONDUCTIVITY", "sigma": "SURFACE_TENSION",
}
_CARD_KEYS = {"display_name", "coolprop_name", "cas", "molar_mass", "sources", "notes"}
_SOURCE_KEYS = {"quantities", "provider", "model", "keys", "cite"}
_PROVIDERS = ("CoolProp",)


class PropertyError(ValueError):
    """A card or a requested state refused by the property layer.

    The message names the fluid, the quantity, the offending value and what is allowed.
    """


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
    sources: tuple[Source, ...]

    def source_of(self, quantity: str) -> Source:
        """The recorded source of ``quantity`` (a LiquidState/GasState field name)."""
        for source in self.sources:
            if quantity in source.quantities:
                return source
        raise PropertyError(f"{self.name}: no source recorded for quantity {quantity!r}")

    def _query(self, quantity: str, output: str, in1: str, v1: float, in2: str, v2: float) -> float:
        return _propssi(self.name, self.coolprop_name, quantity, output, in1, v1, in2, v2)

    def _checked(self, state):
        for f in fields(state):
            value = getattr(state, f.name)
            if not (math.isfinite(value) and value > 0.0):
                raise PropertyError(
                    f"{self.name}: CoolProp gave {f.name} = {value!r} at T = {state.T_K:.2f} K, "
                    f"p = {_fmt_p(state.p_Pa)}; a finite positive value is required")
        return state


@dataclass(frozen=True)
class Fluid(_Card):
    """A liquid-drop fluid; constants from CoolProp's EOS: T_critical [K], p_critical [Pa],
    T_triple [K], p_triple [Pa]."""

    T_critical: float
    p_critical: float
    T_triple: float
    p_triple: float

    def T_sat(self, p: float) -> float:
        """Boiling point [K] at pressure p [Pa] (saturated liquid, Q = 0); needs p_triple < p < p_critical."""
        p = _positive_input(self.name, "pressure", p, "Pa")
        if not self.p_triple < p < self.p_critical:
            raise PropertyError(
                f"{self.name}: pressure {_fmt_p(p)} has no boiling point; T_sat needs "
                f"{_fmt_p(self.p_triple)} (triple point) < p < {_fmt_p(self.p_critical)} (critical point)")
        return self._query("T_sat", "T", "P", p, "Q", 0.0)

    def check_liquid(self, T: float, p: float) -> None:
        """Raise PropertyError unless (T [K], p [Pa]) is a liquid state:
        p_triple < p < p_critical and T_triple < T < T_sat(p) (< T_critical)."""
        self._check_liquid(T, p)

    def liquid(self, T: float, p: float) -> LiquidState:
        """Liquid properties at T [K], p [Pa]; see LiquidState. Refuses non-liquid states."""
        T, p, T_sat = self._check_liquid(T, p)
        q = self._query
        return self._checked(LiquidState(
            T_K=T,
            p_Pa=p,
            rho=q("rho", "D", "T", T, "P|liquid", p),
            mu=q("mu", "V", "T", T, "P|liquid", p),
            sigma=q("sigma", "I", "T", T, "Q", 0.0),
            k=q("k", "L", "T", T, "P|liquid", p),
            cp=q("cp", "C", "T", T, "P|liquid", p),
            p_sat=q("p_sat", "P", "T", T, "Q", 0.0),
            h_fg=q("h_fg", "H", "T", T, "Q", 1.0) - q("h_fg", "H", "T", T, "Q", 0.0),
            T_sat=T_sat,
        ))

    def _check_liquid(self, T: float, p: float) -> tuple[float, float, float]:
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
        T_sat = self.T_sat(p)
        allowed = f"a liquid drop at {_fmt_p(p)} needs {self.T_triple:.2f} K < T < {T_sat:.2f} K"
        if T >= self.T_critical:
            reason = f"at or above the critical temperature of {self.name} ({self.T_critical:.2f} K)"
        elif T >= T_sat:
            reason = f"at or above the boiling point of {self.name} at this pressure ({T_sat:.2f} K)"
        elif T <= self.T_triple:
            reason = f"at or below the triple-point temperature of {self.name} ({self.T_triple:.2f} K)"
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
        q = self._query
        return self._checked(GasState(
            T_K=T,
            p_Pa=p,
            rho=q("rho", "D", "T", T, "P", p),
            mu=q("mu", "V", "T", T, "P", p),
            k=q("k", "L", "T", T, "P", p),
            cp=q("cp", "C", "T", T, "P", p),
        ))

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
    """Names of the liquid cards in properties/fluids."""
    return _card_names(FLUID_CARDS)


def available_gases() -> list[str]:
    """Names of the gas cards in properties/gases."""
    return _card_names(GAS_CARDS)


def load_fluid(name: str) -> Fluid:
    """Load and check the liquid card ``name`` (see available_fluids())."""
    card = _read_card(FLUID_CARDS, "fluid", name, _quantities(LiquidState))
    const = _constants(card, ("Tcrit", "pcrit", "Ttriple", "ptriple"))
    return Fluid(**card, T_critical=const[0], p_critical=const[1], T_triple=const[2], p_triple=const[3])


def load_gas(name: str) -> Gas:
    """Load and check the gas card ``name`` (see available_gases())."""
    card = _read_card(GAS_CARDS, "gas", name, _quantities(GasState))
    const = _constants(card, ("Tcrit", "Tmax", "pmax"))
    return Gas(**card, T_critical=const[0], T_max=const[1], p_max=const[2])


def _quantities(state_class) -> list[str]:
    """The property fields of a state class (all but the state point T_K, p_Pa)."""
    return [f.name for f in fields(state_class) if f.name not in ("T_K", "p_Pa")]


def _card_names(directory: Path) -> list[str]:
    return sorted(path.stem for path in directory.glob("*.yaml"))


def _read_card(directory: Path, kind: str, name: str, quantities: list[str]) -> dict:
    """Parse and validate the ``kind`` ("fluid" or "gas") card ``name``; returns the _Card fields."""
    names = _card_names(directory)
    if name not in names:
        raise PropertyError(f"unknown {kind} {name!r}; available {kind} cards: {', '.join(names) or 'none'}")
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
    return dict(name=name, display_name=str(data["display_name"]), coolprop_name=coolprop_name,
                cas=str(data["cas"]), molar_mass=molar_mass, sources=sources)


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


def _constants(card: dict, keys: tuple[str, ...]) -> list[float]:
    return [_propssi(card["name"], card["coolprop_name"], key, key, "", 0.0, "", 0.0) for key in keys]


def _propssi(name: str, coolprop_name: str, quantity: str,
             output: str, in1: str, v1: float, in2: str, v2: float) -> float:
    """CoolProp PropsSI on the HEOS backend; any failure or non-finite result becomes a PropertyError."""
    where = f" at {in1} = {v1:g}, {in2.split('|')[0]} = {v2:g}" if in1 else ""
    try:
        value = PropsSI(output, in1, v1, in2, v2, "HEOS::" + coolprop_name)
    except ValueError as exc:
        raise PropertyError(f"{name}: CoolProp ({coolprop_name}) could not evaluate {quantity}{where}") from exc
    if not math.isfinite(value):
        raise PropertyError(f"{name}: CoolProp ({coolprop_name}) gave {quantity} = {value!r}{where}")
    return value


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
