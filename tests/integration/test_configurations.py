"""A user's configuration from the user's own folders: a store model found on the search path
(--models), its grid database in that folder, a flight condition beside the scenario, two
databases side by side in one matrix, and the refusals (one line, exit 2) when a case's station
has no database or its database is another station's, store's or carrier's."""

import csv
import shutil
import subprocess
import sys

import pytest

from storesep.paths import AIRCRAFT_DIR, GRIDS_DIR, SCRIPTS_DIR

SCENARIO = (SCRIPTS_DIR / "examples" / "cruise_release.xml").read_text().replace('end="3.0"', 'end="0.4"')


def _storesep(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "storesep.cli.main", *map(str, args)], capture_output=True,
                          text=True, cwd=cwd, timeout=600)


def _one_line_exit_2(done, *words):
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in done.stderr, done.stderr
    for w in words:
        assert w in lines[0], lines[0]


@pytest.fixture
def user_models(tmp_path):
    """A store of the user's, 'my_store' (the built-in store's files), with a grid database of its own."""
    models = tmp_path / "models"
    shutil.copytree(AIRCRAFT_DIR / "eglin_store", models / "my_store")
    (models / "my_store" / "eglin_store.xml").rename(models / "my_store" / "my_store.xml")
    shutil.copytree(GRIDS_DIR / "f16_sta7_generic", models / "grids" / "my_sta7")
    toml = models / "grids" / "my_sta7" / "grid.toml"
    toml.write_text(toml.read_text().replace('store = "eglin_store"', 'store = "my_store"')
                    .replace('name = "f16_sta7_generic"', 'name = "my_sta7"'))
    return models


def _scenario(folder, text=SCENARIO, name="case.xml"):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_text(text)
    return folder / name


@pytest.mark.slow
def test_user_store_and_condition_from_the_users_folders(tmp_path, user_models):
    init = (AIRCRAFT_DIR / "f16" / "init_m080_h10k.xml").read_text().replace("> 10000 <", "> 12500 <")
    assert "> 12500 <" in init
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "init_mine.xml").write_text(init)  # not in the project: beside the scenario
    text = SCENARIO.replace('model="eglin_store"', 'model="my_store"').replace('initialize="init_m080_h10k"',
                                                                             'initialize="init_mine"')
    scn = _scenario(tmp_path / "mine", text)
    done = _storesep("--models", user_models, "run", scn, "--json", "--output", tmp_path / "out")
    assert done.returncode == 0, done.stderr
    import json

    doc = json.loads(done.stdout)
    assert doc["store"] == "my_store" and doc["grid_database"]["name"] == "my_sta7"
    assert doc["trim"]["altitude_ft"] == pytest.approx(12500.0)
    # Without --models the store is not found: one line naming the search path.
    _one_line_exit_2(_storesep("run", scn, "--output", tmp_path / "out2"), "my_store", "search path")


def test_grid_of_another_station_is_refused(tmp_path):
    scn = _scenario(tmp_path, SCENARIO.replace('station="7"/>', f'station="7" grid="{GRIDS_DIR / "f16_sta6_generic"}"/>'))
    _one_line_exit_2(_storesep("run", scn, "--output", tmp_path / "out"), "station = '6'", "station '7'")


def test_grid_of_another_store_is_refused(tmp_path, user_models):
    grid = user_models / "grids" / "my_sta7"
    scn = _scenario(tmp_path, SCENARIO.replace('station="7"/>', f'station="7" grid="{grid}"/>'))
    _one_line_exit_2(_storesep("run", scn, "--output", tmp_path / "out"), "store = 'my_store'", "eglin_store")


def test_station_without_a_database_is_refused(tmp_path, user_models):
    """A carrier of the user's with a station no database serves (station 8, its mirror 2 has none either)."""
    shutil.copytree(AIRCRAFT_DIR / "f16", user_models / "f16")
    geo = user_models / "f16" / "geometry.toml"
    geo.write_text(geo.read_text() + "\n[stations.8]\ny_ft = 12.0\nrack_x_ft = 27.2\nrack_z_ft = -0.8\n"
                   "rack_axis_body = [0.0, 0.0, 1.0]\npylon_le_x_ft = 24.5\npylon_chord_ft = 5.0\n"
                   "pylon_z_top_ft = -0.12\npylon_z_bottom_ft = -1.0\npylon_thickness_ratio = 0.08\n")
    scn = _scenario(tmp_path, SCENARIO.replace('station="7"', 'station="8"'))
    done = _storesep("--models", user_models, "run", scn, "--output", tmp_path / "out")
    _one_line_exit_2(done, "station '8'", "no grid database")
    assert done.stderr.count("station '8'") == 1, done.stderr  # the place said once


def test_station_without_a_rack_point_is_refused(tmp_path, user_models):
    """A carrier whose station has no rack suspension point: the store cannot be hung (one line)."""
    shutil.copytree(AIRCRAFT_DIR / "f16", user_models / "f16")
    geo = user_models / "f16" / "geometry.toml"
    text = geo.read_text()
    cut = text.replace("rack_z_ft = -1.0666666666666667\n", "", 1)
    assert cut != text
    geo.write_text(cut)
    scn = _scenario(tmp_path, SCENARIO.replace('station="7"', 'station="3"'))
    _one_line_exit_2(_storesep("--models", user_models, "run", scn, "--output", tmp_path / "out"),
                     str(geo), "[stations.3] rack_z_ft", "missing")


@pytest.mark.slow
def test_two_databases_side_by_side_in_one_matrix(tmp_path):
    shutil.copytree(GRIDS_DIR / "f16_sta7_generic", tmp_path / "what_if")
    done = _storesep("grid", "increment", GRIDS_DIR / "f16_sta7_generic", tmp_path / "clm_x2", "--coef", "CLM",
                     "--factor", "2")
    assert done.returncode == 0, done.stderr
    (tmp_path / "m.toml").write_text('[defaults]\nrun_time_s = 0.4\n[[cases]]\nname = "c"\n'
                                     'grid = ["", "clm_x2"]\n')
    done = _storesep("sweep", "--matrix", tmp_path / "m.toml", "--no-figures", "--output", tmp_path / "out")
    assert done.returncode == 0, done.stderr
    rows = list(csv.DictReader(open(tmp_path / "out" / "results.csv")))
    assert len(rows) == 2 and rows[0]["grid"] == "" and rows[1]["grid"] == str((tmp_path / "clm_x2").resolve())
    assert rows[0]["max_abs_theta_rel_deg"] != rows[1]["max_abs_theta_rel_deg"]
    assert rows[0]["case_fingerprint"] != rows[1]["case_fingerprint"]
