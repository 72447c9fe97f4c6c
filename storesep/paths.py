"""Where the built-in models, scripts and data live, the third-party reference data included.

``PROJECT_ROOT`` is the folder holding the built-in ``aircraft/``, ``scripts/`` and ``data/``: the
checkout for a developer (an editable install), the package's own ``_builtin/`` copy for an
installed wheel (setup.py copies the three folders there at build time). The user's own models,
grids and scenarios are found elsewhere (storesep/models/library.py); nothing is written here.
"""

from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
_INSTALLED = PACKAGE_DIR / "_builtin"
PROJECT_ROOT = _INSTALLED if (_INSTALLED / "aircraft").is_dir() else PACKAGE_DIR.parent
AIRCRAFT_DIR = PROJECT_ROOT / "aircraft"
SCRIPTS_DIR = PROJECT_ROOT / "scripts"
DATA_DIR = PROJECT_ROOT / "data"
# The built-in grid databases (data/grids/<name>/): each names its carrier, station and store.
GRIDS_DIR = DATA_DIR / "grids"
# A flat, non-rotating earth with g = 32.174 ft/s^2 (the published F-16 trims assume it).
FLAT_EARTH_XML = AIRCRAFT_DIR / "f16_lofi" / "flat_earth.xml"


# Third-party reference data shipped unchanged with the project (origins: data/reference/SOURCES.md).
REFERENCE_DIR = DATA_DIR / "reference"


def reference_data(*parts: str) -> Path:
    """A file or folder under ``data/reference/`` (e.g. ``reference_data("eglin", "x.csv")``)."""
    return REFERENCE_DIR.joinpath(*parts)
