"""Two-way coupling: the store's weight in the trim and its removal at release, the
ejectors' reaction on the aircraft, and the aircraft's response."""

import numpy as np
import pytest

from storesep.paths import SCRIPTS_DIR
from storesep.release.coupler import run_release
from storesep.release.scenario import read_scenario

CRUISE = SCRIPTS_DIR / "seed" / "seed_cruise_m080_h10k.xml"


@pytest.fixture(scope="module")
def runs():
    # The open carrier: the aircraft's own response to the release, no FCS.
    base = read_scenario(CRUISE).with_(run_time_s=1.0, carrier="open")
    return {(cpl, sta): run_release(base.with_(coupling=cpl, station=sta))
            for cpl in ("two-way", "seed") for sta in ("7", "3")}


def test_asymmetric_store_needs_aileron_in_the_trim(runs):
    # The 2000 lb store 9.5 ft out on one wing must be trimmed out with aileron (and rudder);
    # without it (the seed's trim) the aircraft is symmetric.
    seed, two = runs[("seed", "7")].trim, runs[("two-way", "7")].trim
    assert abs(two.aileron_deg - seed.aileron_deg) > 0.5
    left = runs[("two-way", "3")].trim
    # The left station asks for the opposite aileron about the symmetric trim.
    assert np.sign(left.aileron_deg - seed.aileron_deg) == -np.sign(two.aileron_deg - seed.aileron_deg)
    assert two.status == "trimmed" and left.status == "trimmed"


@pytest.mark.parametrize("station,away", [("7", -1.0), ("3", 1.0)])
def test_aircraft_rolls_away_from_the_released_side(runs, station, away):
    # Right station 7 released: the aircraft rolls left (bank decreasing); left station 3: right.
    m = runs[("two-way", station)].metrics
    assert np.sign(m.ac_bank_change_at_1s_deg) == away
    assert abs(m.ac_bank_change_at_1s_deg) > 1.0
    seed = runs[("seed", station)].metrics
    assert seed.ac_max_abs_bank_change_1s_deg < 0.1  # the seed's aircraft is unchanged at release


def _ab2_impulse(forces, dt):
    """Velocity-change impulse JSBSim's Adams-Bashforth 2 rate integrator (rectangular Euler on
    its first step) delivers from per-step force samples."""
    total, prev = np.zeros(3), None
    for f in forces:
        total += dt * (f if prev is None else 1.5 * f - 0.5 * prev)
        prev = f
    return total


def test_ejector_reaction_impulse_equals_and_opposes_the_stores(runs):
    # The external forces JSBSim reports for each body (the store's only external forces are
    # its ejectors; the aircraft's y/z external forces are only the reaction, its engine pushing
    # along body x), through the rate integrator both models use, in ECEF.
    res = runs[("two-way", "7")]
    dt = res.scenario.dt_s
    f_store = [np.asarray(f) for _, f, _ in res.info["stroke_forces"]]
    f_air = [np.asarray(f) for _, _, f in res.info["stroke_forces"]]
    i_store, i_air = _ab2_impulse(f_store, dt), _ab2_impulse(f_air, dt)
    assert np.linalg.norm(i_store) > 500.0  # ~12,000 lbf for ~0.05 s
    assert np.linalg.norm(i_store + i_air) < 0.01 * np.linalg.norm(i_store)
