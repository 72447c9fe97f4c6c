"""Where the project's models, scripts and data live, and where the shared reference data are."""

import os
from pathlib import Path

PROJECT_ROOT = Path(__file__).resolve().parent.parent
AIRCRAFT_DIR = PROJECT_ROOT / "aircraft"
SCRIPTS_DIR = PROJECT_ROOT / "scripts"
DATA_DIR = PROJECT_ROOT / "data"
# A flat, non-rotating earth with g = 32.174 ft/s^2 (the published F-16 trims assume it).
FLAT_EARTH_XML = AIRCRAFT_DIR / "f16_lofi" / "flat_earth.xml"


def shared_dir() -> Path:
    """The read-only reference folder: $STORESEP_SHARED, else ../shared beside the project."""
    env = os.environ.get("STORESEP_SHARED")
    return Path(env) if env else PROJECT_ROOT.parent / "shared"


def shared_data(*parts: str) -> Path:
    return shared_dir().joinpath("data", *parts)
