"""The Python API (storesep.read_scenario, run_release, trim, run_sweep, ...): its documented
example runs as it stands, and so does every python block of docs/python_api.md; a release's
series are the history columns, one array each, all of one length; its metrics are the
results.csv metric columns, with the values the sweep writes for the same case; run_sweep writes
results.csv as `storesep sweep` does and returns one row per case, as numbers."""

import csv
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

import storesep
from storesep.paths import PROJECT_ROOT, SCRIPTS_DIR
from storesep.release.coupler import HISTORY_COLUMNS
from storesep.studies.cases import DEFAULTS, scenario_from_case
from storesep.release.metrics import OUTCOME_COLUMNS
from storesep.studies.sweep import RESULT_COLUMNS

CASES = [
    {"name": "level", "run_time_s": 0.3},
    {"name": "pull", "maneuver": "pullup", "nz": 3.0, "altitude_ft": 20000.0, "run_time_s": 0.3},
    # a part the clearance model does not have: found once the case is flown, a failed row
    {"name": "bad", "part_factors": "pylon7=50", "run_time_s": 0.3},
]


def _first_python_block() -> tuple[str, str]:
    """The README's first ```python block, or docs/python_api.md's while the README has none."""
    for rel in ("README.md", "docs/python_api.md"):
        path = PROJECT_ROOT / rel
        found = re.search(r"^```python\n(.*?)^```", path.read_text(), re.S | re.M) if path.is_file() else None
        if found:
            return rel, found.group(1)
    pytest.fail("no ```python block in README.md or docs/python_api.md")


@pytest.mark.slow
def test_documented_example_runs(tmp_path):
    """In a folder holding only a copy of scripts/: exit 0, a verdict printed, and the 2-case
    sweep's results.csv (the one results.csv the example leaves) has 2 rows with verdicts."""
    where, code = _first_python_block()
    shutil.copytree(SCRIPTS_DIR, tmp_path / "scripts")
    env = dict(os.environ, MPLBACKEND="Agg",
               PYTHONPATH=os.pathsep.join(filter(None, [str(PROJECT_ROOT), os.environ.get("PYTHONPATH")])))
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, f"the example in {where} failed:\n{r.stderr}"
    assert re.search(r"\b(safe|unsafe|inconclusive)\b", r.stdout), r.stdout
    results = [p for p in tmp_path.rglob("results.csv") if "scripts" not in p.relative_to(tmp_path).parts]
    assert len(results) == 1, results
    with open(results[0], newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 2 and all(row["verdict"] in ("safe", "unsafe", "inconclusive") for row in rows)


@pytest.mark.slow
def test_every_python_block_of_the_api_doc_runs(tmp_path):
    """docs/python_api.md's python blocks, in order in one interpreter (a notebook's cells), in
    a folder holding only a copy of scripts/: exit 0, and the files the notebook section says
    it writes are there."""
    text = (PROJECT_ROOT / "docs" / "python_api.md").read_text()
    blocks = re.findall(r"^```python\n(.*?)^```", text, re.S | re.M)
    assert len(blocks) >= 2
    for name in ("write_case", "figures", "write_acmi", "run_montecarlo", "run_envelope"):
        assert f"storesep.{name}(" in text, name
    shutil.copytree(SCRIPTS_DIR, tmp_path / "scripts")
    env = dict(os.environ, MPLBACKEND="Agg",
               PYTHONPATH=os.pathsep.join(filter(None, [str(PROJECT_ROOT), os.environ.get("PYTHONPATH")])))
    r = subprocess.run([sys.executable, "-c", "\n".join(blocks)], cwd=tmp_path, env=env, capture_output=True,
                       text=True, timeout=900)
    assert r.returncode == 0, f"docs/python_api.md's blocks failed:\n{r.stderr}"
    out = tmp_path / "out"
    for rel in ("cruise_m085/trajectory.csv", "cruise_m085/summary.json", "cruise_m085/release.acmi",
                "cruise_m085/separation.png", "cruise_m085/relative.png", "cruise_m085/time_history.png",
                "cruise_m085.acmi", "mc/runs.csv", "mc/summary.json", "envelope/envelope.csv"):
        assert (out / rel).is_file(), rel


@pytest.fixture(scope="module")
def release():
    scn = storesep.read_scenario(SCRIPTS_DIR / "examples" / "cruise_release.xml")
    return storesep.run_release(scn.with_(run_time_s=0.3))


def test_series_are_the_history_columns(release):
    series = release.series
    assert list(series) == list(HISTORY_COLUMNS)
    n = len(release.result.history)
    assert n > 100  # 0.3 s at 600 Hz, from the release on
    for name, values in series.items():
        assert isinstance(values, np.ndarray) and values.shape == (n,), name
        np.testing.assert_array_equal(values, release.result.column(name))
    assert series["t_s"][0] == 0.0 and np.all(np.diff(series["t_s"]) > 0)
    assert series["z_rel_ft"][-1] > 1.0  # pushed down and away from the rack
    with pytest.raises(TypeError):
        series["t_s"] = np.zeros(n)  # read-only: it describes the flown release


def test_metrics_are_the_results_csv_metric_columns(release):
    m = release.metrics
    assert list(m) == list(OUTCOME_COLUMNS)
    assert RESULT_COLUMNS[-len(OUTCOME_COLUMNS) - 1:-1] == OUTCOME_COLUMNS  # the fingerprint last
    assert m["verdict"] == release.result.verdict == release.outcome.verdict
    assert m["reason"] == release.result.reason == release.outcome.reason
    assert m["trim_status"] == release.result.trim.status == "trimmed"
    assert m["min_miss_distance_ft"] == release.result.metrics.min_miss_distance_ft
    assert release.outcome.metrics is release.result.metrics
    # the verdict's minimum is over every step; the series samples it every 0.05 s
    assert m["min_miss_distance_ft"] <= np.nanmin(release.series["miss_distance_ft"])


def _as_in_file(v) -> str:
    """A value as results.csv writes it (storesep.studies.sweep: 9 significant digits)."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return f"{v:.9g}" if isinstance(v, float) else str(v)


def test_run_sweep_rows_and_run_release_metrics_agree(tmp_path):
    """One row per case in order, its values numbers (float, bool, str, None), results.csv the
    same values to 9 digits; the failed case recorded; each flown case's metrics the ones
    run_release gives for it; a resumed sweep's rows (read back from results.csv) of the same
    types."""
    out = tmp_path / "sweep"
    rows = storesep.run_sweep(CASES, out, workers=2, progress=False)
    assert [r["name"] for r in rows] == [c["name"] for c in CASES]
    with open(out / "results.csv", newline="") as fh:
        text = list(csv.DictReader(fh))
    assert [{k: _as_in_file(v) for k, v in row.items()} for row in rows] == text
    assert (out / "report" / "index.html").is_file() and (out / "cases" / "level" / "trajectory.csv").is_file()
    assert rows[2]["verdict"] == "failed" and "no part 'pylon7'" in rows[2]["reason"]
    assert rows[2]["min_miss_distance_ft"] is None
    for k in RESULT_COLUMNS:  # one type per column, numbers as float: a DataFrame's numeric dtypes
        kinds = {type(r[k]) for r in rows} - {type(None)}
        assert len(kinds) <= 1 and kinds <= {float, bool, str}, (k, kinds)
    assert {type(rows[0][k]) for k in ("mach", "altitude_ft", "min_miss_distance_ft", "trim_alpha_deg")} == {float}
    assert rows[0]["station"] == "7" and rows[0]["release_compensation"] is False
    for case, row in zip(CASES[:2], rows):
        assert row["altitude_ft"] == (DEFAULTS | case)["altitude_ft"]
        m = storesep.run_release(scenario_from_case(DEFAULTS | case)).metrics
        for k in OUTCOME_COLUMNS:
            if isinstance(m[k], float) and math.isfinite(m[k]):
                assert row[k] == pytest.approx(m[k], rel=1e-12, abs=1e-12), (case["name"], k)
            else:
                assert _as_in_file(row[k]) == _as_in_file(m[k]), (case["name"], k)
    again = storesep.run_sweep(CASES, out, workers=1, progress=False)  # every case reused from results.csv
    assert [{k: _as_in_file(v) for k, v in row.items()} for row in again] == text
    assert all(type(a[k]) is type(b[k]) for a, b in zip(rows, again) for k in RESULT_COLUMNS)


def test_run_sweep_reads_a_matrix_file(tmp_path):
    matrix = tmp_path / "m.toml"
    matrix.write_text('[defaults]\nrun_time_s = 0.2\n\n[[cases]]\nname = "lvl"\naltitude_ft = [10000, 20000]\n')
    rows = storesep.run_sweep(matrix, tmp_path / "out", workers=1, progress=False)
    assert [r["name"] for r in rows] == ["lvl_altitude_ft10000", "lvl_altitude_ft20000"]
    assert all(r["verdict"] in ("safe", "unsafe", "inconclusive") for r in rows)


def test_trim_pullup():
    """A 4 g pull-up at Mach 0.8, 10,000 ft: the state docs/f16_and_trim.md records for the seed
    matrix's M0.8_h10k_pullup_nz4 (trimmed, alpha 4.95 deg, elevator -2.48 deg, to 2 decimals)."""
    t = storesep.trim(0.8, 10000.0, maneuver="pullup", nz=4.0)
    assert t.status == "trimmed" and t.aircraft == "f16"
    assert abs(t.nz - 4.0) < 0.01
    assert abs(t.alpha_deg - 4.95) <= 0.005 and abs(t.elevator_deg + 2.48) <= 0.005
