"""The store's 6-DOF against the public Eglin CFD trajectory: replaying the CFD's own pressure
loads (no damping: CFD loads hold the rate effects) plus gravity and the ejectors.

Tolerances (max |error| over 0-0.5 s) are the validation goal's: x 0.3 ft, y 0.05 ft, z 0.3 ft, yaw 0.6 deg,
pitch 2.5 deg, roll 4.0 deg. An independent rigid-body integration reaches x 0.15, y 0.01,
z 0.23 ft, yaw 0.43, pitch 2.0, roll 3.5 deg (data/reference/eglin/README.md).
"""

import csv
import subprocess
import sys

import pytest

from storesep.replay.eglin import validate

# Its tests take over ~5 s together (subprocesses, many releases or grid builds): out of the
# quick loop, python -m pytest -m "not slow" (tests/README.md).
pytestmark = pytest.mark.slow

TOLERANCE = {"x_ft": 0.3, "y_ft": 0.05, "z_ft": 0.3, "psi_deg": 0.6, "theta_deg": 2.5, "phi_deg": 4.0}


@pytest.fixture(scope="module")
def validation(eglin_dir):
    return validate(eglin_dir)


@pytest.mark.parametrize("channel", sorted(TOLERANCE))
def test_replay_matches_cfd_trajectory(validation, channel):
    err = validation.comparisons[0].max_abs_error[channel]
    assert err < TOLERANCE[channel], f"{channel}: max |error| {err:.3f} >= {TOLERANCE[channel]}"


def test_four_load_histories_are_replayed_at_their_conditions(validation):
    assert set(validation.replays) == {"M085_A0", "M085_A4", "M095_A0", "M095_A4"}
    # The freestream q of M0.95 at 26,000 ft is 474.9 psf (data/reference/eglin/freestream_isa_26000ft.csv).
    assert validation.replays["M095_A0"].qbar_psf == pytest.approx(474.85, abs=1.0)
    assert validation.replays["M085_A0"].qbar_psf == pytest.approx(380.14, abs=1.0)


def test_validate_command_writes_table_and_figure(tmp_path, eglin_dir):
    out = tmp_path / "val"
    r = subprocess.run([sys.executable, "-m", "storesep.cli.main", "validate", "eglin", "--data", str(eglin_dir),
                        "--output", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "theta_deg" in r.stdout
    assert (out / "eglin_validation.png").stat().st_size > 10_000
    rows = list(csv.DictReader((out / "max_abs_error.csv").open()))
    assert float(next(r for r in rows if r["channel"] == "theta_deg")["vs_cfd_0_0p5s"]) < 2.5


def test_validate_without_data_is_one_clear_line(tmp_path):
    r = subprocess.run([sys.executable, "-m", "storesep.cli.main", "validate", "eglin", "--data", str(tmp_path / "nope"),
                        "--output", str(tmp_path / "o")], capture_output=True, text=True)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert "nope" in r.stderr and "not found" in r.stderr
