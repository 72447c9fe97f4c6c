"""A table column's unit, read from its name's suffix (docs/conventions.md: a name ends in its
unit), and so whether it holds text: the one rule of every column of the results tables, the
trajectory and the typed results' fields (storesep.release.metrics). The docs' column tables
(tools/outputs_doc.py), the report page's units row and the API's typed rows (storesep.api) all
use it, so none can disagree."""

from __future__ import annotations

# Suffix -> unit, longest first.
SUFFIXES = (("_rad_s2", "rad/s²"), ("_ft_s2", "ft/s²"), ("_slugft2", "slug·ft²"), ("_rad_s", "rad/s"),
            ("_fps", "ft/s"), ("_lbf", "lbf"), ("_slug", "slug"), ("_deg", "deg"), ("_ft", "ft"), ("_in", "in"),
            ("_s", "s"), ("_g", "g"), ("_nz", "g"), ("nz", "g"), ("_nz_1s", "g"))
DIMENSIONLESS = ("mach", "trim_throttle", "phase", "grid_outside", "contact", "run", "clearance_queries", "far_field_grid",
                 "rail_friction")
FLAGS = ("release_compensation",)  # True or False
LOAD_FACTORS = ("nz", "ac_nz", "trim_nz")


def unit(col: str) -> str:
    """The unit of column ``col``: "–" for a pure number, "text" for a name or a reason."""
    if col in DIMENSIONLESS or col.endswith(("_bias", "_scale", "_factor")):
        return "–"
    if col in FLAGS:
        return "true/false"
    for suffix, u in SUFFIXES:
        if col.endswith(suffix) or col == suffix.lstrip("_"):
            return u
    return "g" if col in LOAD_FACTORS else "text"


def is_text(col: str) -> bool:
    """Whether column ``col`` holds text (a name, a verdict, a reason, a part, a fingerprint): its
    name carries no unit."""
    return unit(col) == "text"
