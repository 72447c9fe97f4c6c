"""The F-16's wingtip rail stations (1 and 9): where geometry.toml puts them and their launcher,
that they mirror each other, that the missile hangs with a hanger gap at least the launcher
clearance, and that a bad launch or rail axis is one line naming the field."""

from __future__ import annotations

import numpy as np
import pytest

from storesep.clearance.model import load_clearance, pylon_name
from storesep.errors import InputError
from storesep.models.carriage import store_carriage, store_lugs
from storesep.models.geometry import DEFAULT_GEOMETRY, load_geometry
from storesep.release.case_schema import FIELD


@pytest.fixture(scope="module")
def geo():
    return load_geometry()


def test_wingtip_stations_are_rail_stations_that_mirror(geo):
    tip, left = geo.station("9"), geo.station("1")
    assert tip.launch == ("rail",) and left.launch == ("rail",)
    assert geo.station("7").launch == ("ejector", "rail")  # a pylon's rack takes either
    assert geo.mirror_station("9") == "1" and geo.mirror_station("1") == "9"
    assert tip.rail_axis_body == (1.0, 0.0, 0.0) and geo.station("7").rail_axis_body is None
    # Outboard of the 30 ft reference wing's tip, the launcher's top above its lower face.
    assert tip.y_ft - 0.25 > geo.span_ft / 2 and tip.pylon_z_bottom_ft < tip.pylon_z_top_ft


def test_the_missile_hangs_under_the_launcher_with_the_hanger_gap(geo):
    tip = geo.station("9")
    pose = store_carriage(tip, "aam7")
    lugs = store_lugs("aam7")
    top_ft = pose.cg_ft[2] + lugs.radius_in / 12.0  # the missile's top above its axis (structural z up)
    gap_ft = tip.pylon_z_bottom_ft - top_ft
    assert gap_ft >= FIELD["min_launcher_clearance_ft"].default
    # Its aft hanger on the launcher, ahead of the launcher's aft end.
    aft_hanger_x_ft = pose.cg_ft[0] + (lugs.x_in[1] - lugs.cg_in[0]) / 12.0
    assert tip.pylon_le_x_ft < aft_hanger_x_ft < tip.pylon_le_x_ft + tip.pylon_chord_ft


def test_the_launcher_is_a_clearance_part(geo):
    cfg = load_clearance("f16", "aam7", 70.0, geo)
    names = [p.name for p in cfg.parts]
    assert pylon_name("9") in names and pylon_name("1") in names
    box = cfg.parts[names.index(pylon_name("9"))]
    r = geo.to_body_ft((geo.station("9").pylon_le_x_ft, geo.station("9").y_ft, 0.0))
    # Its centre on the station's line, half the launcher's 9 ft length aft of its nose.
    assert box.center_ft[1] == pytest.approx(r[1]) and box.center_ft[0] == pytest.approx(r[0] - 4.5)


@pytest.mark.parametrize("old, new, field", [
    ('launch = ["rail"]\nrail_axis_body = [1.0, 0.0, 0.0]\npylon_le_x_ft = 22.0\npylon_chord_ft = 9.0\n'
     'pylon_z_top_ft = 0.1\npylon_z_bottom_ft = -0.4\npylon_thickness_ratio = 0.05555555555555555\nstore = "aam7"\n\n'
     '[stations.1]',
     'launch = ["sling"]\nrail_axis_body = [1.0, 0.0, 0.0]\npylon_le_x_ft = 22.0\npylon_chord_ft = 9.0\n'
     'pylon_z_top_ft = 0.1\npylon_z_bottom_ft = -0.4\npylon_thickness_ratio = 0.05555555555555555\nstore = "aam7"\n\n'
     '[stations.1]', "[stations.9] launch"),
    ('launch = ["rail"]\nrail_axis_body = [1.0, 0.0, 0.0]\npylon_le_x_ft = 22.0\npylon_chord_ft = 9.0\n'
     'pylon_z_top_ft = 0.1\npylon_z_bottom_ft = -0.4\npylon_thickness_ratio = 0.05555555555555555\nstore = "aam7"\n\n'
     '[stations.1]',
     'launch = ["rail"]\nrail_axis_body = [0.0, 0.0, 1.0]\npylon_le_x_ft = 22.0\npylon_chord_ft = 9.0\n'
     'pylon_z_top_ft = 0.1\npylon_z_bottom_ft = -0.4\npylon_thickness_ratio = 0.05555555555555555\nstore = "aam7"\n\n'
     '[stations.1]', "[stations.9] rail_axis_body"),
])
def test_bad_launch_or_rail_axis_is_one_line(tmp_path, old, new, field):
    text = DEFAULT_GEOMETRY.read_text(encoding="utf-8")
    assert old in text
    bad = tmp_path / "geometry.toml"
    bad.write_text(text.replace(old, new), encoding="utf-8")
    with pytest.raises(InputError) as exc:
        load_geometry(bad)
    assert field in str(exc.value) and "\n" not in str(exc.value)


@pytest.mark.parametrize("axis", ["[0.9961946980917455, 0.08715574274765817, 0.0]", '["a", "b", "c"]'])
def test_a_toed_or_bad_rail_axis_is_one_line(tmp_path, axis):
    """A rail toed against the store's carried axes is not modelled; text is not a vector."""
    text = DEFAULT_GEOMETRY.read_text(encoding="utf-8")
    old = 'launch = ["rail"]\nrail_axis_body = [1.0, 0.0, 0.0]\n'
    assert text.count(old) == 2
    bad = tmp_path / "geometry.toml"
    bad.write_text(text.replace(old, f'launch = ["rail"]\nrail_axis_body = {axis}\n', 1), encoding="utf-8")
    with pytest.raises(InputError) as exc:
        load_geometry(bad)
    assert "rail_axis_body" in str(exc.value) and "\n" not in str(exc.value)


def test_a_rail_axis_on_an_ejector_only_station_is_refused(tmp_path):
    text = DEFAULT_GEOMETRY.read_text(encoding="utf-8")
    old = '[stations.3]\ny_ft = -9.5\n'
    assert old in text
    bad = tmp_path / "geometry.toml"
    bad.write_text(text.replace(old, old + 'launch = ["ejector"]\nrail_axis_body = [1.0, 0.0, 0.0]\n'),
                   encoding="utf-8")
    with pytest.raises(InputError, match=r"\[stations.3\] rail_axis_body"):
        load_geometry(bad)
    assert np.isfinite(load_geometry().station("3").y_ft)


def test_a_rail_launch_needs_its_launcher_among_the_parts(geo):
    from types import SimpleNamespace

    from storesep.release.coupler import own_part

    names = ["wing_right_5", pylon_name("9")]
    rail = SimpleNamespace(launch="rail", aircraft="f16", source="case.xml")
    assert own_part(rail, geo.station("9"), names) == 1
    assert own_part(SimpleNamespace(launch="ejector", aircraft="f16", source="case.xml"), geo.station("7"),
                    names) is None
    with pytest.raises(InputError) as exc:
        own_part(rail, geo.station("7"), names)
    assert "clearance.toml" in str(exc.value) and "[pylons] stations" in str(exc.value)
    assert "\n" not in str(exc.value)
