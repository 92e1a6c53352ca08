"""Named validations: each module has SUMMARY and ``run(quick=False) -> result dict``.

Results go to validation/results/NAME.json (+ NAME.png); the fields are documented in
:func:`dropwall.validations.common.finish`.
"""
from . import elliptical_drop, hydrostatic, impact_chandra, poiseuille

REGISTRY = {
    "elliptical-drop": elliptical_drop,
    "hydrostatic": hydrostatic,
    "poiseuille": poiseuille,
    "impact-chandra-24C": impact_chandra,
}
