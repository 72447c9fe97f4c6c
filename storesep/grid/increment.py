"""What-if databases: a generated database's interference increments scaled.

A database made by ``storesep grid generate`` is, at every grid point, the isolated store's table
value at its own angle of attack (aoa + theta; the level) plus the flow-field model's interference
increment. Scaling the increment of one coefficient by k (k = 0: the isolated store everywhere;
k = 1: the database itself) asks how much a verdict leans on the model's share, e.g. on its
pitching moment, whose isolated slope is a half to a quarter of the table's
(docs/grid_database.md, "Corrections examined").

    python -m storesep.grid.increment SRC DST --coef CLM --factor 2

Only CN, CLM and CAT have a level that depends on the grid point alone (the isolated store in
its own pitch plane: beta 0, so its CY, CLN and CLL levels are the table's beta-0 values too);
the other columns are copied.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from ..errors import InputError
from . import isolated
from .format import COEFFICIENTS, load_database, write_database


def isolated_level(db, coef: str) -> np.ndarray:
    """The isolated store's value at every grid point (store alpha = aoa + theta, beta 0)."""
    b = db.breakpoints
    mach, theta, aoa = np.meshgrid(b["mach"], b["theta_deg"], b["aoa_deg"], indexing="ij")
    lvl = np.vectorize(lambda m, a: float(isolated.beta0(coef, m, a)))(mach, aoa + theta)  # [mach, theta, aoa]
    # Broadcast over x, y, z (DIMENSIONS order: mach, x, y, z, theta, aoa).
    return np.broadcast_to(lvl[:, None, None, None, :, :], db.values[coef].shape)


def scaled(db, coef: str, factor: float) -> dict[str, np.ndarray]:
    """The database's values with ``coef``'s increment over the isolated level times ``factor``."""
    if coef not in COEFFICIENTS:
        raise InputError("--coef", f"one of {', '.join(COEFFICIENTS)} expected, got {coef!r}")
    level = isolated_level(db, coef)
    values = dict(db.values)
    values[coef] = level + factor * (db.values[coef] - level)
    return values


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m storesep.grid.increment", description=__doc__.split("\n\n")[0])
    ap.add_argument("src", type=Path)
    ap.add_argument("dst", type=Path)
    ap.add_argument("--coef", default="CLM")
    ap.add_argument("--factor", type=float, required=True)
    args = ap.parse_args(argv)
    try:
        db = load_database(args.src)
        values = scaled(db, args.coef, args.factor)
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    meta = {k: dict(v) for k, v in db.meta.items() if k not in ("breakpoints", "units")}
    meta["database"]["name"] = args.dst.name
    meta["database"]["source"] = (f"{db.meta['database'].get('source', '')}; then {args.coef}'s increment over the "
                                  f"isolated store times {args.factor:g} (storesep.grid.increment, from {db.name})")
    write_database(args.dst, meta, db.breakpoints, values,
                   header_comments=[f"{args.dst.name}: {db.name} with {args.coef}'s interference increment "
                                    f"times {args.factor:g} (storesep.grid.increment)"])
    print(f"wrote {args.dst}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
