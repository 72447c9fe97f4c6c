"""A rail launch flown by the release (from the wingtip rail, station 9): the free flight starts
where the rail and tip-off left the missile, the end-of-stroke metrics are the last shoe's, the
launcher clearance is measured over tip-off and the free flight and judged, and bad rail input
(an ejector release from the rail-only wingtip among it) is one line."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from storesep.cli.main import main
from storesep.paths import SCRIPTS_DIR
from storesep.release import criteria
from storesep.release.coupler import run_release
from storesep.release.metrics import Verdict
from storesep.release.scenario import read_scenario

SCRIPT = SCRIPTS_DIR / "examples" / "missile_rail_launch.xml"


@pytest.fixture(scope="module")
def flown():
    return run_release(read_scenario(SCRIPT).with_(run_time_s=0.5))


def test_free_flight_starts_at_the_last_shoe(flown):
    r = flown.info["rail_launch"]
    dt = flown.scenario.dt_s
    t0 = flown.column("t_s")[0]
    assert r.aft_exit_time_s <= t0 < r.aft_exit_time_s + dt
    tau = t0 - r.aft_exit_time_s
    first = {c: flown.column(c)[0] for c in ("x_rel_ft", "y_rel_ft", "z_rel_ft", "u_rel_fps", "theta_rel_deg",
                                             "q_rel_rad_s")}
    d = r.cg_from_carriage_b_ft + r.cg_velocity_b_fps * tau
    assert [first["x_rel_ft"], first["y_rel_ft"], first["z_rel_ft"]] == pytest.approx(d, abs=1e-6)
    assert first["u_rel_fps"] == pytest.approx(r.cg_velocity_b_fps[0], abs=1e-6)
    # Nose down about the aft shoe: a negative relative pitch and pitch rate (body axes).
    assert first["theta_rel_deg"] == pytest.approx(-math.degrees(r.tipoff_pitch_rad + r.tipoff_rate_rad_s * tau),
                                                   abs=1e-6)
    assert first["q_rel_rad_s"] == pytest.approx(-r.tipoff_rate_rad_s, abs=1e-6)
    assert flown.metrics.end_of_stroke_time_s == r.aft_exit_time_s
    assert r.rail_exit_speed_fps > 50.0 and np.isfinite(flown.metrics.min_miss_distance_ft)


@pytest.mark.parametrize("attrs, field", [
    ('launch="rail"', "rail_length_ft"),
    ('launch="rail" rail_length_ft="2.0"', "rail_length_ft"),
    ('launch="rail" rail_length_ft="8.0" rail_friction="-0.1"', "rail_friction"),
    ('rail_length_ft="8.0"', "rail_length_ft"),
])
def test_bad_rail_input_is_one_line(tmp_path, capsys, attrs, field):
    text = SCRIPT.read_text(encoding="utf-8")
    old = '<release time_s="0.0" launch="rail" rail_length_ft="8.0" detent_force_lbf="1000" rail_friction="0.1"/>'
    assert old in text
    bad = tmp_path / "bad.xml"
    bad.write_text(text.replace(old, f'<release time_s="0.0" {attrs}/>'), encoding="utf-8")
    assert main(["run", str(bad), "--no-figures", "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and field in err, err


def test_a_store_without_a_motor_cannot_rail_launch(tmp_path, capsys):
    text = (SCRIPTS_DIR / "examples" / "cruise_release.xml").read_text(encoding="utf-8")
    bad = tmp_path / "eglin_rail.xml"
    bad.write_text(text.replace('<release time_s="0.0"/>', '<release time_s="0.0" launch="rail" rail_length_ft="8.0"/>'),
                   encoding="utf-8")
    assert main(["run", str(bad), "--no-figures", "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "launch 'rail'" in err, err


def test_a_rail_launch_takes_no_ignition_delay(tmp_path, capsys):
    bad = tmp_path / "rail_delay.xml"
    bad.write_text(SCRIPT.read_text(encoding="utf-8").replace('<store model="aam7" station="9"/>',
                                                              '<store model="aam7" station="9" ignition_delay_s="0.2"/>'),
                   encoding="utf-8")
    assert main(["run", str(bad), "--no-figures", "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "ignition_delay_s = 0.2 with launch 'rail'" in err, err


def test_the_launcher_clearance_covers_tip_off_and_free_flight(flown):
    """From the forward shoe's release on: tip-off's poses and the free flight's, the least of
    them no more than the free flight's own, the margin that less the criterion's 1 in; the
    launcher is judged by it, not by the miss margin's no-return rule."""
    m, r = flown.metrics, flown.info["rail_launch"]
    assert flown.scenario.station == "9"
    assert m.launcher_clearance_ft <= m.min_miss_own_pylon_after_stroke_ft
    assert r.forward_exit_time_s <= m.launcher_clearance_time_s <= flown.column("t_s")[-1]
    assert m.margin_launcher_ft == pytest.approx(m.launcher_clearance_ft - 1.0 / 12.0, abs=1e-15)
    assert m.miss_return_part != "pylon_9" and m.margin_miss_part != "pylon_9"


def test_too_little_launcher_clearance_is_unsafe(flown):
    m = dataclasses.replace(flown.metrics, launcher_clearance_ft=0.05, launcher_clearance_time_s=0.2,
                            margin_launcher_ft=0.05 - 1.0 / 12.0, miss_return_ft=0.0,
                            margin_miss_ft=0.1, first_contact_time_s=None, attitude_failure_time_s=None)
    v, reason = criteria.verdict(flown.scenario, m)
    assert v == Verdict.UNSAFE and reason.startswith("launcher clearance: 0.050 ft") and "0.200 s" in reason


def test_the_launcher_clearance_is_the_cases_criterion(flown, tmp_path, capsys):
    """A case that asks for more clearance than the flight keeps is unsafe for it, the margin
    measured against what it asked (the flight itself unchanged); the XML gives it in
    <criteria>, and a clearance that is not a positive number is one line."""
    asked = flown.metrics.launcher_clearance_ft + 0.05
    strict = run_release(flown.scenario.with_(min_launcher_clearance_ft=asked))
    m = strict.metrics
    assert m.launcher_clearance_ft == flown.metrics.launcher_clearance_ft
    assert m.margin_launcher_ft == pytest.approx(-0.05, abs=1e-12)
    v, reason = criteria.verdict(strict.scenario, m)
    assert v == Verdict.UNSAFE and reason.startswith("launcher clearance: ")
    assert f"< {asked * 12:g} in" in reason
    text = SCRIPT.read_text(encoding="utf-8")
    old = '<criteria separation_distance_ft="32.8"/>'
    assert old in text
    for value, code in (("0.2", None), ("-0.1", 2)):
        path = tmp_path / f"clearance_{value}.xml"
        path.write_text(text.replace(old, f'<criteria separation_distance_ft="32.8" '
                                          f'min_launcher_clearance_ft="{value}"/>'), encoding="utf-8")
        if code is None:
            assert read_scenario(path).min_launcher_clearance_ft == 0.2
        else:
            assert main(["run", str(path), "--no-figures", "-o", str(tmp_path / "out")]) == code
            err = capsys.readouterr().err.strip()
            assert "\n" not in err and "min_launcher_clearance_ft" in err, err


def test_a_far_field_database_is_at_best_inconclusive(flown):
    """The example flies the aam7's far-field database: no criterion may call it safe without
    the aircraft's flow field, and a failed criterion still makes it unsafe."""
    m = flown.metrics
    assert m.far_field_grid == 1
    passing = dataclasses.replace(m, margin_launcher_ft=0.01, miss_return_ft=0.0, margin_miss_ft=0.1,
                                  first_contact_time_s=None, attitude_failure_time_s=None, separation_time_s=0.4)
    assert criteria.verdict(flown.scenario, passing)[0] == Verdict.INCONCLUSIVE
    assert "far-field grid database" in criteria.verdict(flown.scenario, passing)[1]
    assert criteria.verdict(flown.scenario, dataclasses.replace(passing, far_field_grid=0)) == (Verdict.SAFE, "")
    failing = dataclasses.replace(passing, first_contact_time_s=0.3, first_contact_part="pylon_9")
    assert criteria.verdict(flown.scenario, failing)[0] == Verdict.UNSAFE


def test_an_ejector_release_from_the_wingtip_rail_is_one_line(tmp_path, capsys):
    text = SCRIPT.read_text(encoding="utf-8")
    old = '<release time_s="0.0" launch="rail" rail_length_ft="8.0" detent_force_lbf="1000" rail_friction="0.1"/>'
    bad = tmp_path / "eject_at_tip.xml"
    bad.write_text(text.replace(old, '<release time_s="0.0"/>'), encoding="utf-8")
    assert main(["run", str(bad), "--no-figures", "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "launch='ejector'" in err and "[stations.9] launch" in err and "eject_at_tip.xml" in err, err


def test_the_left_wingtip_flies_the_right_ones_database_mirrored(flown):
    """Station 1 is station 9's reflection: its launch flies the right wingtip's database
    mirrored, and its launcher clearance is station 9's but for the carrier's and the isolated
    table's small asymmetries (docs/grid_database.md), well inside the criterion's margin."""
    left = run_release(flown.scenario.with_(station="1"))
    assert left.metrics.launcher_clearance_ft == pytest.approx(flown.metrics.launcher_clearance_ft, abs=1e-3)
    assert left.metrics.min_miss_excl_own_pylon_part == flown.metrics.min_miss_excl_own_pylon_part.replace("right",
                                                                                                         "left")


def test_the_summary_carries_the_rail_and_the_wing_and_tail_misses(flown):
    """summary.json's ``rail_launch``: the rail exit speed and the tip-off rate as the rail phase
    computed them; the wing's and the tails' least misses after the last shoe, each no less than
    the least miss to every part but the launcher."""
    from storesep.release.outputs import summary

    s = summary(flown)
    r = flown.info["rail_launch"]
    assert s["rail_launch"]["rail_exit_speed_fps"] == r.rail_exit_speed_fps
    assert s["rail_launch"]["tipoff_rate_rad_s"] == r.tipoff_rate_rad_s
    assert s["rail_launch"]["forward_exit_time_s"] < s["rail_launch"]["aft_exit_time_s"]
    m = flown.metrics
    assert m.min_miss_wing_after_stroke_ft >= m.min_miss_excl_own_pylon_after_stroke_ft - 1e-12
    assert m.min_miss_horizontal_tail_after_stroke_ft >= m.min_miss_excl_own_pylon_after_stroke_ft - 1e-12
    # the wingtip missile passes nearest the wing's tip strip, far from the tails
    assert m.min_miss_wing_after_stroke_ft < 0.5 < m.min_miss_horizontal_tail_after_stroke_ft


def test_tip_off_looks_at_every_part_and_a_contact_there_is_unsafe(flown):
    """Pivoting on its aft shoe the missile is looked at against every part but its launcher:
    the least of it is no more than the first free-flight step's, and a contact is unsafe."""
    m = flown.metrics
    assert m.tipoff_min_miss_part not in ("", "pylon_9")
    assert m.tipoff_min_miss_time_s <= flown.info["rail_launch"].aft_exit_time_s + 1e-12
    touched = dataclasses.replace(m, tipoff_min_miss_ft=-0.01, tipoff_min_miss_time_s=0.17,
                                  tipoff_min_miss_part="wing_right_5")
    v, reason = criteria.verdict(flown.scenario, touched)
    assert v == Verdict.UNSAFE and reason == "contact with wing_right_5 during tip-off at 0.170 s"
