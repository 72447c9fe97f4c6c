"""What the report page's table shows, and in which order: the case's inputs first, then its
verdict, its criteria margins, its other metrics and the aircraft's response, each a group the
reader can show or hide. Columns are picked by name pattern, so that a new criterion or margin
column lands in its group without a change here; a column of no group counts as a metric.

Also the cross-case plots' axes: the margin columns and the matrix's parameters (the inputs that
vary over the cases)."""

from __future__ import annotations

import fnmatch

from storesep.io.column_units import unit
from storesep.io.tables import number
from storesep.studies.cases import RESULT_INPUTS

HIDDEN = ("case_fingerprint",)  # the resume key: not for reading
# (group id, its label, its patterns, shown when the page opens)
GROUPS = (
    ("inputs", "inputs", (), True),
    ("fixed", "fixed inputs", (), False),
    ("verdict", "verdict", ("verdict", "reason", "trim_status", "*criterion*", "*failing*", "min_miss_distance_ft",
                            "min_miss_part", "first_contact_*", "separation_time_s", "attitude_failure_time_s"), True),
    ("margins", "margins", ("margin_*", "miss_return_*"), True),
    ("metrics", "other metrics", ("*",), False),
    ("aircraft", "aircraft response", ("ac_*",), False),
)
MARGIN_SUFFIXES = ("_ft", "_deg", "_rad_s")


def group_of(col: str) -> str:
    """The id of the group column ``col`` belongs to (an input: "inputs"; column_groups tells
    the fixed ones apart)."""
    if col in RESULT_INPUTS:
        return "inputs"
    # aircraft response before the catch-all "*"
    for gid, _, patterns, _ in sorted(GROUPS, key=lambda g: g[2] == ("*",)):
        if any(fnmatch.fnmatchcase(col, p) for p in patterns):
            return gid
    return "metrics"


def _has_value(rows, col) -> bool:
    return any(r.get(col) not in (None, "") for r in rows)


def _same_in_every_row(rows, col) -> bool:
    """Whether every row has the same value of ``col``, a blank (an input a case does not give)
    counting as a value of its own."""
    return len({"" if r.get(col) is None else str(r.get(col)) for r in rows}) == 1


def _rank(col: str) -> int:
    """Order within a group: a verdict column by its pattern's place (the verdict first)."""
    patterns = next(g[2] for g in GROUPS if g[0] == "verdict")
    return next((i for i, p in enumerate(patterns) if fnmatch.fnmatchcase(col, p)), len(patterns))


def column_groups(rows: list[dict]) -> dict[str, str]:
    """Column -> group id for the columns shown after the case's name: every key with a value in
    some row (HIDDEN aside), group by group in GROUPS' order: the inputs that vary over the cases
    or that some case leaves blank ("inputs"), those with one value in every case ("fixed"), then
    the outputs; the verdict columns verdict first, the others in their results.csv order."""
    keys = [k for k in dict.fromkeys(k for r in rows for k in r) if k not in HIDDEN and k != "name"]
    present = [k for k in keys if k == "verdict" or _has_value(rows, k)]
    groups = {k: ("fixed" if group_of(k) == "inputs" and _same_in_every_row(rows, k) else group_of(k)) for k in present}
    return {k: gid for gid, *_ in GROUPS
            for k in sorted((k for k in present if groups[k] == gid), key=_rank if gid == "verdict" else lambda k: 0)}


def columns(rows: list[dict]) -> list[str]:
    """The columns shown after the case's name, in order (column_groups)."""
    return list(column_groups(rows))


def shown_unit(col: str) -> str:
    """The units row's text: blank for text columns."""
    u = unit(col)
    return "" if u == "text" else u


def margin_columns(rows: list[dict]) -> list[str]:
    """The criteria margins (margin_* in ft, deg or rad/s) with a number in some row."""
    return [c for c in columns(rows) if c.startswith("margin_") and c.endswith(MARGIN_SUFFIXES)
            and any(number(r.get(c)) is not None for r in rows)]


def parameters(rows: list[dict]) -> list[str]:
    """The matrix's parameters: the input columns (the name aside) with more than one distinct
    value over the cases (a blank counts as none)."""
    return [c for c in RESULT_INPUTS if c != "name"
            and len({str(r.get(c)) for r in rows if r.get(c) not in (None, "")}) > 1]
