"""The one input model of a release case: every field a case has, its unit, type, range and
default, where each front end takes it from, the checks on it, and the manoeuvre mapping.

Four front ends build a Scenario, and all of them go through this table:

- a scenario script (release/scenario.py): the XML place in ``Field.xml``;
- a sweep matrix TOML (studies/cases.py): the key ``Field.name`` in ``[defaults]`` or ``[[cases]]``;
- the Python API (api.py): the keyword ``Field.name`` (``storesep.scenario``, ``run_sweep``'s
  case dicts, ``Scenario.with_``);
- a Monte Carlo's ``[base]`` table (studies/mc_config.py): the key ``Field.name``.

A value is refused with the same words whichever front end gave it (:func:`check_value`,
:func:`maneuver_problem`); only the place in front of them (the file, then ``[[cases]] number 2``
or ``<criteria>``) names the front end. This module is core: no JSBSim, FCL or matplotlib (the
checks that need the models, part names and loadouts, import them when called).
"""

from __future__ import annotations

import difflib
import math
import re
from dataclasses import dataclass

from storesep import defaults
from storesep.errors import InputError
from storesep.io.names import check_name
from storesep.release.carrier import CARRIERS
from storesep.release.modes import Coupling, Cutoff, StoreRates
# The manoeuvres live with the trim that flies them; the case model reads and re-exports them.
from storesep.trimming.maneuvers import (MANEUVER_TABLE, MANEUVERS, TRIM_KEYS, Maneuver,  # noqa: F401
                                        given_trim_keys, maneuver_of, maneuver_problem, trim_fields)


@dataclass(frozen=True)
class Field:
    """One input of a case. ``name``: the matrix TOML key, the Monte Carlo ``[base]`` key and the
    API keyword (the unit in its suffix); ``kind`` float, str or bool; ``default`` what a case
    that does not say gets (None: absent unless given); ``xml`` where a scenario script gives it;
    ``rule`` the range of a number ("positive", "nonneg", "": any finite number), ``choices`` the
    values of a text field ((): any); ``doc`` what it is; ``matrix`` whether a matrix, a [base]
    table and the API's case dicts take it; ``always`` whether it is a results column of every
    sweep (else only of a sweep in which a case gives it, and a case that does not say gets the
    Scenario's default, not a value written into the case)."""

    name: str
    kind: type
    default: object
    xml: str
    doc: str
    rule: str = ""
    choices: tuple = ()
    matrix: bool = True
    always: bool = True

    @property
    def storesep_attribute(self) -> tuple[str, str] | None:
        """(element, attribute) when a scenario script gives the field inside <storesep>."""
        m = re.match(r"<(\w+) (\w+)>", self.xml)
        return (m[1], m[2]) if m and m[1] in STORESEP_ELEMENTS else None


COUPLINGS, CUTOFFS, STORE_RATES = tuple(Coupling), tuple(Cutoff), tuple(StoreRates)  # release/modes.py

STORESEP_ELEMENTS = ("store", "release", "ejectors", "options", "loadout", "criteria")  # <storesep>'s children
SEPARATION_DISTANCE_FT = 32.8  # 10 m, the seed's criterion (chapter 6)
_CRIT = "<criteria {}>"

# Every field of a case, in the order of the results table's input columns.
FIELDS = (
    Field("name", str, None, "<runscript name> (else the file's name)", "the case's name (its output folder)"),
    Field("mach", float, 0.8, "the initialisation file's <mach>", "release Mach"),
    Field("altitude_ft", float, 10000.0, "the initialisation file's <altitude unit='FT'>",
          "release altitude above sea level, ft"),
    Field("maneuver", str, Maneuver.LEVEL, "<set name='simulation/do_simple_trim'> (1 with gamma 0, > 0, < 0; 3; 5)",
          "what the aircraft flies at release", choices=MANEUVERS),
    Field("gamma_deg", float, None, "<set name='ic/gamma-deg'> (else the initialisation file's <gamma>)",
          "flight-path angle of a climb, descent or pull-up, deg"),
    Field("nz", float, None, "<set name='ic/targetNlf'>", "normal load factor of a pull-up, g"),
    Field("phi_deg", float, None, "<set name='ic/phi-deg'> (else the initialisation file's <phi>)",
          "bank of a coordinated level turn, deg"),
    Field("station", str, defaults.STATION, "<store station>", "the carrier's station the store leaves"),
    Field("ejector_fwd_lbf", float, None, "<ejectors fwd_lbf>", "forward ejector force (default the store's), lbf"),
    Field("ejector_aft_lbf", float, None, "<ejectors aft_lbf>", "aft ejector force (default the store's), lbf"),
    Field("run_time_s", float, 3.0, "<run end> less <run start> and the release time",
          "time flown after the release, s", "positive"),
    Field("dt_s", float, 1.0 / 600.0, "<run dt>", "integration step, s", "positive"),
    Field("cutoff", str, "cg", "<ejectors cutoff>", "where the ejectors' stroke ends: the store's CG or its foot",
          choices=CUTOFFS),
    Field("store_rates", str, "aircraft", "<options store_rates>",
          "the store's rates at release: the aircraft's, or none (the seed's)", choices=STORE_RATES),
    Field("release_time_s", float, 0.0, "<release time_s>", "release time after the trim, s", "nonneg"),
    Field("coupling", str, "two-way", "<options coupling>",
          "two-way: the store is part of the trimmed aircraft and pushes it back; seed: it is not",
          choices=COUPLINGS),
    Field("carrier", str, "fcs", "<options carrier>",
          "what flies the aircraft after release (release/carrier.py)", choices=CARRIERS),
    Field("release_compensation", bool, False, "<options release_compensation>",
          "the FCS's feed-forward of the release (release/compensation.py)"),
    Field("separation_distance_ft", float, SEPARATION_DISTANCE_FT, _CRIT.format("separation_distance_ft"),
          "separation criterion, ft", "positive", matrix=False),
    Field("criteria_window_ft", float, 20.0, _CRIT.format("criteria_window_ft"),
          "the attitude and rate limits hold while the store is this near its carriage point, ft", "positive"),
    Field("max_theta_rel_deg", float, 30.0, _CRIT.format("max_theta_rel_deg"), "pitch limit, deg", "positive"),
    Field("max_psi_rel_deg", float, 30.0, _CRIT.format("max_psi_rel_deg"), "yaw limit, deg", "positive"),
    Field("max_p_rel_rad_s", float, 5.0, _CRIT.format("max_p_rel_rad_s"), "roll-rate limit, rad/s", "positive"),
    Field("max_q_rel_rad_s", float, 2.0, _CRIT.format("max_q_rel_rad_s"), "pitch-rate limit, rad/s", "positive"),
    Field("max_r_rel_rad_s", float, 2.0, _CRIT.format("max_r_rel_rad_s"), "yaw-rate limit, rad/s", "positive"),
    Field("min_miss_margin_ft", float, 0.5, _CRIT.format("min_miss_margin_ft"), "least miss distance, ft",
          "positive"),
    Field("min_launcher_clearance_ft", float, 1.0 / 12.0, _CRIT.format("min_launcher_clearance_ft"),
          "a rail launch's least distance to its launcher from the forward shoe's release on, ft", "positive",
          always=False),
    Field("part_factor", float, 1.0, _CRIT.format("part_factor"), "safety factor on every part (ratio)",
          "positive"),
    Field("store_factor", float, 1.0, _CRIT.format("store_factor"), "safety factor on the store's boxes (ratio)",
          "positive"),
    Field("part_factors", str, "", _CRIT.format("part_factors"), "per-part factors, 'name=factor,prefix*=factor'"),
    Field("loadout", str, "", "<loadout stores>", "other stores carried, 'station=kind,...' (models/loadout.py)"),
    Field("aircraft", str, defaults.CARRIER, "<use aircraft>", "carrier model on the model search path"),
    Field("store_model", str, defaults.STORE, "<store model>", "store model on the model search path"),
    Field("launch", str, "ejector", "<release launch>",
          "how the store leaves: pushed by the ejectors, or slid off a rail by its motor", choices=("ejector", "rail"),
          always=False),
    Field("rail_length_ft", float, None, "<release rail_length_ft>",
          "a rail launch's rail, forward of the aft shoe's carriage place, ft", "positive", always=False),
    Field("detent_force_lbf", float, 0.0, "<release detent_force_lbf>",
          "the forward force at which a rail's detent lets the store go, lbf", "nonneg", always=False),
    Field("rail_friction", float, 0.0, "<release rail_friction>", "the shoes' friction coefficient on the rail",
          "nonneg", always=False),
    Field("ignition_delay_s", float, None, "<store ignition_delay_s>",
          "the store's motor lights this long after the release (none: it does not), s", "nonneg", always=False),
    Field("grid", str, "", "<store grid> (relative to the scenario's folder)",
          "grid database folder (relative to the file that names it; '' the station's own)"),
)
FIELD = {f.name: f for f in FIELDS}
CASE_KEYS = {f.name: f.kind for f in FIELDS if f.matrix}  # key -> type: what a matrix, [base] and the API take
# The results table's input columns: those of every sweep, in this order, then those of the
# powered and rail-launched stores, in a sweep in which a case gives one.
INPUT_COLUMNS = tuple(f.name for f in FIELDS if f.matrix and f.always)
OPTIONAL_COLUMNS = tuple(f.name for f in FIELDS if f.matrix and not f.always)
RESULT_INPUTS = INPUT_COLUMNS + OPTIONAL_COLUMNS  # every input column a results table may have, in order
CRITERIA_FLOATS = tuple(f.name for f in FIELDS if f.xml.startswith("<criteria") and f.kind is float
                        and f.name != "separation_distance_ft")
# A case's defaults (the fields with one): what a matrix, a [base] table, the API and a scenario
# script that do not say get.
DEFAULTS = {f.name: f.default for f in FIELDS if f.default is not None and f.matrix and f.always}
# What <storesep> may hold: element -> its attributes (anything else is refused: a misspelt
# attribute would otherwise be ignored and the run flown on the default).
STORESEP_SCHEMA = {e: tuple(f.storesep_attribute[1] for f in FIELDS if f.storesep_attribute
                            and f.storesep_attribute[0] == e) for e in STORESEP_ELEMENTS}
_RULES = {"positive": (lambda v: v > 0, "a positive number"), "nonneg": (lambda v: v >= 0, "a number >= 0"),
          "": (lambda v: True, "a number")}


def _shown(v) -> str:
    """A number field's value as a message shows it, the same whichever front end gave it (a
    number as a float: a TOML's -1 and an XML attribute's '-1' both -1.0)."""
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return repr(float(v))
    return repr(v)


def from_text(key: str, raw: str):
    """A field's value from an XML attribute's text: a number or true/false where the field is one
    (the text itself when it is not, for :func:`check_value` to refuse in its words)."""
    kind = FIELD[key].kind if key in FIELD else str
    if kind is float:
        try:
            return float(raw)
        except ValueError:
            return raw
    if kind is bool:
        return {"true": True, "false": False}.get(raw, raw)
    return raw


def unknown_field(key: str, known) -> str:
    """The words for a field the front end does not know (a misspelt one would otherwise fly the
    default): the nearest known name when one is near (the same words from every front end),
    else the known names."""
    near = difflib.get_close_matches(key, list(known), n=1)
    return f"unknown field '{key}' " + (f"(did you mean '{near[0]}'?)" if near else f"(known: {', '.join(known)})")


def check_value(src, where: str, key: str, value, front: str = "case"):
    """One value (or a matrix's list of values) of the field ``key``, checked and normalised (a
    number as a float); InputError naming ``src`` and ``where`` otherwise. ``front``: "case" (a
    matrix, a [base] table, the API's case dicts: the CASE_KEYS, a number for ``station`` its
    name), "xml" (a scenario script: every field) or "scenario" (a Scenario's own field: every
    field, its type as it is)."""
    pre = f"{where}: " if where else ""
    field = FIELD.get(key)
    if field is None or (front == "case" and not field.matrix):
        raise InputError(src, pre + unknown_field(key, CASE_KEYS if front == "case" else FIELD))
    values = value if isinstance(value, list) else [value]
    if not values:
        raise InputError(src, f"{pre}'{key}' is an empty list")
    out: list = []
    for v in values:
        if field.kind is float:
            ok, what = _RULES[field.rule]
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or not ok(v):
                raise InputError(src, f"{pre}{key} = {_shown(v)}, expected {what}")
            out.append(float(v))
        elif field.kind is bool:
            if not isinstance(v, bool):
                raise InputError(src, f"{pre}{key} = {v!r}, expected true or false")
            out.append(v)
        else:
            if front == "case" and key == "station" and isinstance(v, (int, float)) and not isinstance(v, bool):
                v = f"{v:g}"
            if not isinstance(v, str):
                raise InputError(src, f"{pre}{key} = {v!r}, expected a string")
            if field.choices and v not in field.choices:
                raise InputError(src, f"{pre}{key} '{v}', expected one of {', '.join(field.choices)}")
            if key == "name":
                check_name(src, f"{pre}name", v)
            elif key == "part_factors":
                from storesep.release.criteria import part_factors

                part_factors(src, v)
            elif key == "loadout":
                from storesep.models.loadout import parse as parse_loadout

                parse_loadout(src, v)
            out.append(v)
    return out if isinstance(value, list) else out[0]


def _takes(f: Field) -> str:
    """The case-inputs table's "matrix, [base], API" cell of a field."""
    if not f.matrix:
        return "no"
    return "yes" if f.always else "yes (a results column of a sweep that gives it)"


def fields_markdown() -> str:
    """The fields as a Markdown table (``python -m storesep.release.case_schema``; docs/case_inputs.md
    holds it, a test keeps the two equal)."""
    from storesep.models import data_ranges as r

    data = {"mach": f"0 < mach <= {r.MACH_RANGE[1]:g}", "altitude_ft": f"{r.ALTITUDE_FT_RANGE[0]:g} to "
            f"{r.ALTITUDE_FT_RANGE[1]:g}", "gamma_deg": "-90 < gamma_deg < 90 (the trim's)", "nz": f"{r.NZ_RANGE[0]:g} to "
            f"{r.NZ_RANGE[1]:g}", "phi_deg": f"abs <= {r.PHI_DEG_MAX:.1f}", "dt_s": f"{r.DT_S_MIN:g} to {r.DT_S_MAX:g}",
            "ejector_fwd_lbf": f"abs <= {r.EJECTOR_FORCE_LBF_MAX:g}", "ejector_aft_lbf": f"abs <= {r.EJECTOR_FORCE_LBF_MAX:g}"}

    def allowed(f: Field) -> str:
        if f.name in data:  # the models' data (models/data_ranges.py), the trim's for gamma_deg
            return data[f.name]
        if f.choices:
            return ", ".join(f.choices)
        if f.kind is float:
            return {"positive": "> 0", "nonneg": ">= 0", "": "finite"}[f.rule]
        return "true, false" if f.kind is bool else ""

    rows = ["| field | type | default | allowed | scenario script | matrix, [base], API | what |",
            "|---|---|---|---|---|---|---|"]
    for f in FIELDS:
        default = ("" if f.default is None else f"{f.default:.6g}" if isinstance(f.default, float)
                   else repr(str(f.default)) if isinstance(f.default, str) else repr(f.default))
        rows.append(f"| `{f.name}` | {f.kind.__name__} | {default} | {allowed(f)} | `{f.xml}` | "
                    f"{_takes(f)} | {f.doc} |")
    return "\n".join(rows) + "\n"


if __name__ == "__main__":
    print(fields_markdown(), end="")
