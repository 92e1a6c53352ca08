"""Wall material cards (properties/materials/*.yaml): density, heat capacity, conductivity at 300 K."""
from dataclasses import dataclass

import yaml

from .paths import PROPERTIES


@dataclass(frozen=True)
class Material:
    name: str
    density: float         # kg/m^3
    heat_capacity: float   # J/(kg K)
    conductivity: float    # W/(m K)


def available_materials():
    return sorted(p.stem for p in (PROPERTIES / "materials").glob("*.yaml"))


def load_material(name):
    card = yaml.safe_load((PROPERTIES / "materials" / f"{name}.yaml").read_text())
    return Material(card["name"], float(card["density"]), float(card["heat_capacity"]), float(card["conductivity"]))
