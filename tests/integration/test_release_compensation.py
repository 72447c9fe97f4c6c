"""Release compensation (storesep/release/compensation.py, the FCS's storesep/fcs/ff/*): the
feed-forward started before the release meets the first-second targets in the seed matrix's
hardest cases, its one-degree-of-freedom plan predicts the flown roll, and the option is
checked like the other carrier options."""

import subprocess
import sys

import numpy as np
import pytest

from storesep.errors import InputError
from storesep.paths import SCRIPTS_DIR
from storesep.release import compensation
from storesep.release.bodies import new_store, station_of, trimmed_aircraft
from storesep.release.coupler import run_release
from storesep.release.scenario import read_scenario
from storesep.studies.cases import read_matrix

# Its tests take over ~5 s together (releases with the FCS and a subprocess): out of the quick loop,
# python -m pytest -m "not slow" (tests/README.md).
pytestmark = pytest.mark.slow

SEED = SCRIPTS_DIR / "seed"
# the largest roll rate and mass step (7 g, 20 kft), the largest ejector share (cruise), a 75 deg turn
HARD = ("seed_pullup_m080_h20k_nz7", "seed_cruise_m080_h10k", "seed_turn_m090_h20k_phi75")


@pytest.fixture(scope="module", params=HARD)
def flown(request):
    scn = read_scenario(SEED / f"{request.param}.xml").with_(run_time_s=1.0, release_compensation=True)
    return scn, run_release(scn, history_every_s=None)


def test_targets_met_before_and_after_the_release(flown):
    scn, r = flown
    m = r.metrics
    phi = r.column("ac_phi_deg")
    # roll rate, first second and the lead before it
    assert max(m.ac_max_abs_roll_rate_1s_rad_s, m.ac_lead_max_abs_roll_rate_rad_s) <= 0.3
    # bank excursion: from the bank at the release, and from the trim's through the lead
    assert m.ac_max_abs_bank_change_1s_deg <= 5.0
    assert max(np.abs(phi - r.trim.phi_deg).max(), m.ac_lead_max_abs_bank_change_deg) <= 5.0
    # load factor from the trim's, before the release and after the stroke
    assert m.ac_lead_max_abs_delta_nz_g <= 0.5
    assert m.ac_max_abs_delta_nz_after_stroke_1s_g <= 0.5


def test_without_it_the_roll_rate_is_the_actuator_floor(flown):
    # The same case feedback-only: what the compensation takes out (the floor is over 0.4 rad/s
    # in every seed case, tests/integration/test_fcs_floors.py).
    scn, r = flown
    plain = run_release(scn.with_(release_compensation=False), history_every_s=None).metrics
    assert plain.ac_max_abs_roll_rate_1s_rad_s > 0.4
    assert plain.ac_lead_max_abs_roll_rate_rad_s is None
    assert r.metrics.ac_max_abs_roll_rate_1s_rad_s < 0.75 * plain.ac_max_abs_roll_rate_1s_rad_s


def test_plan_predicts_the_roll_rate_at_the_release(flown):
    # The plan's model (read back from the models: moments, inertia, actuator) against JSBSim's
    # roll rate at the release instant, the lead's end.
    scn, r = flown
    geom, station = station_of(scn)
    store = new_store(scn)
    ac = trimmed_aircraft(scn, geom, station, store.mass)
    roll = compensation.roll_release(ac.props, store.props, ac.carriage_in, store.mass,
                                     np.array(station.rack_axis_body, float), scn.ejector_force_lbf, scn.cutoff)
    plan = compensation.plan(roll)
    t, p = compensation.fly_roll(roll, plan.lead_s, plan.aileron_lead_deg, plan.switch_s)
    assert r.column("ac_p_rad_s")[0] == pytest.approx(p[np.searchsorted(t, 0.0)], rel=0.05)
    assert plan.planned_max_abs_p_rad_s <= 0.3


OPTIONS = '<options store_rates="aircraft" coupling="two-way"/>'
GOOD = (SEED / "seed_cruise_m080_h10k.xml").read_text()


@pytest.mark.parametrize("options,expected", [
    ('<options release_compensation="yes"/>', "<options>: release_compensation = 'yes', expected true or false"),
    ('<options carrier="open" release_compensation="true"/>', "expected carrier 'fcs'"),
])
def test_bad_option_in_a_scenario_is_one_line_exit_2(tmp_path, options, expected):
    assert OPTIONS in GOOD
    path = tmp_path / "bad.xml"
    path.write_text(GOOD.replace(OPTIONS, options))
    with pytest.raises(InputError):
        read_scenario(path)
    r = subprocess.run([sys.executable, "-m", "storesep.cli.main", "run", str(path), "--output", str(tmp_path / "o"),
                        "--no-figures"], capture_output=True, text=True)
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2 and len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert expected in lines[0] and str(path) in lines[0]


def test_scenario_option_reads_true(tmp_path):
    path = tmp_path / "comp.xml"
    path.write_text(GOOD.replace(OPTIONS, '<options release_compensation="true"/>'))
    assert read_scenario(path).release_compensation is True
    assert read_scenario(SEED / "seed_cruise_m080_h10k.xml").release_compensation is False


@pytest.mark.parametrize("value,expected", [('"true"', "expected true or false"), ("1", "expected true or false")])
def test_bad_value_in_a_matrix_names_file_and_key(tmp_path, value, expected):
    path = tmp_path / "m.toml"
    path.write_text(f"[defaults]\nrelease_compensation = {value}\n\n[[cases]]\nname = \"a\"\n")
    with pytest.raises(InputError) as e:
        read_matrix(path)
    assert str(path) in str(e.value) and "release_compensation" in str(e.value) and expected in str(e.value)


def test_matrix_and_api_take_it():
    path = SEED / "seed_cruise_m080_h10k.xml"
    assert read_scenario(path).with_(release_compensation=True).release_compensation
    with pytest.raises(InputError, match="release_compensation = 1, expected true or false"):
        read_scenario(path).with_(release_compensation=1)
    with pytest.raises(InputError, match="expected carrier 'fcs'"):
        read_scenario(path).with_(carrier="prescribed", release_compensation=True)
