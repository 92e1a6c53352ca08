"""Where the project's data lives (the repository's properties/, cases/ and validation/)."""
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PROPERTIES = ROOT / "properties"
CASES = ROOT / "cases"
VALIDATION = ROOT / "validation"
