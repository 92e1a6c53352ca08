"""Where dropwall's data lives.

The fluid, gas and material cards (``properties/``), the example cases (``cases/``) and the validation
references (``validations/reference/``) ship inside the package and are read through importlib.resources,
so an installed dropwall finds them from any directory. Results (``dropwall validate``, ``dropwall bench``,
``dropwall run``) are written under the current directory or ``--out``, never into the package.
"""
from importlib.resources import files

PACKAGE = files("dropwall")
PROPERTIES = PACKAGE / "properties"
CASES = PACKAGE / "cases"
REFERENCE = PACKAGE / "validations" / "reference"


class MissingPackageData(LookupError):
    """A directory of the package's data that holds none of the files it should (a broken install)."""


def yaml_names(directory):
    """Sorted names (file names less ``.yaml``) of the YAML files in ``directory``; [] if it does not exist."""
    if not directory.is_dir():
        return []
    return sorted(entry.name.removesuffix(".yaml") for entry in directory.iterdir()
                  if entry.name.endswith(".yaml") and entry.is_file())


def card_names(directory, kind):
    """``yaml_names(directory)``; raises MissingPackageData, naming where it looked, when there are none."""
    names = yaml_names(directory)
    if not names:
        raise MissingPackageData(f"no {kind} cards found in {directory}: dropwall's package data is missing "
                                 "(reinstall dropwall)")
    return names
