"""The reflection of a grid database in the aircraft's x-z plane (storesep/grid/mirror.py), as the
store's JSBSim model flies it: on the mirror station, at y, the tables' interference increment is
the own station's at -y with CY, CLL and CLN negated and the rest equal; the isolated store's own
level is not reflected. Checked through JSBSim (storesep aero's evaluation), not the numpy arrays
the mirror wrote, and on the numbers of grid.csv read back independently."""

import csv
import gzip

import pytest

from storesep.grid.format import load_database
from storesep.grid.mirror import ODD, mirrored
from storesep.grid.pose import evaluate, store_model
from storesep.paths import GRIDS_DIR

# Poses off the grid's nodes (interpolated), inside the box and in the fade: below it, and beyond
# its outboard and inboard faces (which trade places in the reflection: each fades by its own law).
POSES = [(0.83, 3.0, 0.7, 0.3, -0.6, 0.8), (0.87, 7.5, -2.0, 1.7, 1.2, 2.5), (0.9, -2.0, 0.2, -3.1, 0.4, 12.0),
         (0.85, 3.0, 0.0, 0.5, 9.0, 1.0), (0.85, 3.0, 0.0, 0.5, -11.0, 1.0)]


@pytest.fixture(scope="module")
def models():
    return {st: store_model(station=st) for st in ("3", "4", "6", "7")}


@pytest.mark.parametrize("own,mirror", [("7", "3"), ("6", "4")])
@pytest.mark.parametrize("pose", POSES)
def test_mirror_station_flies_the_reflected_increment(models, own, mirror, pose):
    mach, aoa, alpha, x, y, z = pose
    a = evaluate(mach, aoa, alpha, 0.0, x, y, z, models[own])
    b = evaluate(mach, aoa, alpha, 0.0, x, -y, z, models[mirror])
    for c, v in a.increment.items():
        want = -v if c in ODD else v
        assert b.increment[c] == pytest.approx(want, abs=1e-12), c
    assert b.fade == pytest.approx(a.fade, abs=1e-15)
    assert b.isolated == a.isolated  # the store's own level is not the aircraft's to reflect


def test_stations_of_one_side_fly_their_own_databases(models):
    """Station 6 (inboard) is not station 7's database: the two differ at the same pose."""
    a = evaluate(0.85, 3.0, 0.0, 0.0, 0.0, 0.0, 0.5, models["7"])
    b = evaluate(0.85, 3.0, 0.0, 0.0, 0.0, 0.0, 0.5, models["6"])
    assert max(abs(a.increment[c] - b.increment[c]) for c in a.increment) > 1e-3


@pytest.mark.slow
def test_mirrored_values_against_the_csv_read_apart():
    """At every node: mirrored(y) - iso == +-(value(-y) - iso), iso the node's isolated level."""
    db = load_database(GRIDS_DIR / "f16_sta7_generic")
    m = mirrored(db, "3")
    assert list(m.breakpoints["y_ft"]) == sorted(-v for v in db.breakpoints["y_ft"])
    text = gzip.decompress((GRIDS_DIR / "f16_sta7_generic" / "grid.csv.gz").read_bytes()).decode()
    rows = [r for r in csv.reader(line for line in text.splitlines() if not line.startswith("#"))]
    head, body = rows[0], rows[1:]
    pick = body[:: max(1, len(body) // 300)]
    from storesep.grid.isolated_model import isolated

    bps = {d: list(db.breakpoints[d]) for d in db.breakpoints}
    for r in pick:
        p = dict(zip(head, map(float, r)))
        i = tuple(bps[d].index(p[d]) for d in ("mach", "x_ft"))
        j = list(m.breakpoints["y_ft"]).index(-p["y_ft"])
        k = tuple(bps[d].index(p[d]) for d in ("z_ft", "theta_deg", "aoa_deg"))
        for c in ("CN", "CLM", "CY", "CLN", "CLL", "CAT"):
            iso = float(isolated(c, p["mach"], p["aoa_deg"] + p["theta_deg"], 0.0))
            got = m.values[c][i + (j,) + k] - iso
            want = (-1.0 if c in ODD else 1.0) * (p[c] - iso)
            assert got == pytest.approx(want, abs=1e-12), (c, p)
