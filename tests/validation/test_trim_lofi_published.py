"""Pins: the low-fi twin (aircraft/f16_lofi) trimmed by ``storesep.trimming.solve`` reproduces the published
Stevens & Lewis trims: alpha within 0.05 deg, elevator within 0.1 deg, throttle within 0.005.

Reference numbers: data/reference/f16/trim_targets_published.csv, i.e. Stevens, Lewis & Johnson,
Aircraft Control and Simulation, 3rd ed., Table 3.6-2 (p. 193, 16 wings-level speeds, sea level,
xcg 0.35) and Table 3.6-3 (p. 195, nominal 502 ft/s point), plus the AeroBenchVVPython 1000 ft
equilibrium (its low_level_controller.py) listed in the same file. S&L fly a flat,
non-rotating earth: the trims use aircraft/f16_lofi/flat_earth.xml.
"""

import csv

import pytest

from storesep.paths import FLAT_EARTH_XML, reference_data
from storesep.trimming.solve import TrimCondition, trim_aircraft

from support import sl_trim_numpy

FLAT = FLAT_EARTH_XML

# Table 3.6-2's 130 ft/s elevator (20.1 deg) is not what the S&L equations give: an exact solve
# of them in the textbook's own environment (tests/sl_trim_numpy.py) gives alpha 45.5972 deg,
# elevator 20.2250 deg, throttle 0.81614; this model gives 45.5974, 20.2355, 0.81615. At this
# point (alpha past the table's 45 deg, Cm nearly flat in elevator) the trim elevator moves 47
# deg per deg of alpha, so the published value, rounded and from an iterative trim, misses by
# 0.125 deg. The check is kept at 0.1 deg and recorded as failing; the point is pinned against
# the exact solve instead (test_lofi_130fps_matches_exact_sl_solve).
KNOWN_MISS = {("130", "0"): "published elevator 20.1 deg; exact S&L solve 20.225 deg; this model 20.236 deg"}


def _targets():
    path = reference_data("f16", "trim_targets_published.csv")
    with path.open() as fh:
        rows = list(csv.DictReader(line for line in fh if not line.startswith("#")))
    out = []
    for r in rows:
        known = KNOWN_MISS.get((r["Vt_fps"], r["alt_ft"]))
        marks = [pytest.mark.xfail(strict=True, reason=known)] if known else []
        out.append(pytest.param(r, id=f"{r['source'].split()[0]}-{r['Vt_fps']}fps-{r['alt_ft']}ft", marks=marks))
    return out


@pytest.mark.parametrize("row", _targets())
def test_lofi_trim_matches_published(row):
    cond = TrimCondition(vt_fps=float(row["Vt_fps"]), altitude_ft=float(row["alt_ft"]),
                         gamma_deg=float(row["gamma_deg"]), xcg_cbar=float(row["xcg_cbar"]))
    r = trim_aircraft("f16_lofi", cond, planet=FLAT)
    d_alpha = r.alpha_deg - float(row["alpha_deg"])
    d_de = r.elevator_deg - float(row["elevator_deg"])
    d_thr = r.throttle - float(row["throttle_0to1"])
    print(f"{row['Vt_fps']} ft/s {row['alt_ft']} ft: {r.status} ({r.solver}) d_alpha {d_alpha:+.4f} deg, "
          f"d_elevator {d_de:+.4f} deg, d_throttle {d_thr:+.5f}")
    assert r.status == "trimmed", r.reason
    assert abs(d_alpha) < 0.05
    assert abs(d_de) < 0.1
    assert abs(d_thr) < 0.005


def test_lofi_130fps_matches_exact_sl_solve():
    """The 130 ft/s point (alpha 45.6 deg, past the tables) against the exact S&L solve: alpha
    within 0.005 deg, elevator within 0.05 deg, throttle within 0.001. The remaining difference
    is the atmosphere (JSBSim's standard density 2.37689e-3 vs S&L's 2.377e-3 slug/ft^3, which
    moves the elevator 0.013 deg here)."""
    a_ref, de_ref, thr_ref = sl_trim_numpy.trim_sea_level(130.0, guess=(45.6, 20.1, 0.816))
    r = trim_aircraft("f16_lofi", TrimCondition(vt_fps=130.0, altitude_ft=0.0, xcg_cbar=0.35), planet=FLAT)
    print(f"exact S&L: {a_ref:.4f} {de_ref:.4f} {thr_ref:.5f}; model: {r.alpha_deg:.4f} {r.elevator_deg:.4f} {r.throttle:.5f}")
    assert r.status == "trimmed"
    assert abs(r.alpha_deg - a_ref) < 0.005
    assert abs(r.elevator_deg - de_ref) < 0.05
    assert abs(r.throttle - thr_ref) < 0.001


def test_exact_sl_solve_reproduces_the_nominal_point():
    """The reference solver itself against Table 3.6-3 (502 ft/s: alpha 2.1148 deg, elevator
    -0.7588 deg, throttle 0.1385), within the same tolerances as the model."""
    a, de, thr = sl_trim_numpy.trim_sea_level(502.0)
    assert abs(a - 2.1148) < 0.05 and abs(de + 0.7588) < 0.1 and abs(thr - 0.1385) < 0.005
