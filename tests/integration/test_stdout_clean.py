"""stdout is the command's alone: what JSBSim prints while loading a user's grid (a dimension of
one breakpoint makes it warn) goes to stderr, and --json output stays one JSON document."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from storesep.grid.format import load_database, write_database
from storesep.paths import GRIDS_DIR, SCRIPTS_DIR


@pytest.fixture(scope="module")
def one_mach(tmp_path_factory):
    """The shipped station-7 database cut to its first Mach number: one breakpoint in mach."""
    db = load_database(GRIDS_DIR / "f16_sta7_generic")
    bps = dict(db.breakpoints, mach=db.breakpoints["mach"][:1])
    meta = {k: v for k, v in db.meta.items() if k not in ("breakpoints", "units")}
    meta["database"] = dict(meta["database"], name="one_mach")
    return write_database(tmp_path_factory.mktemp("grids") / "one_mach", meta, bps,
                          {c: v[:1] for c, v in db.values.items()})


def _storesep(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "storesep.cli.main", *map(str, args)], capture_output=True,
                          text=True, cwd=cwd, timeout=600)


def test_aero_json_with_a_one_breakpoint_grid(one_mach):
    done = _storesep("aero", "--mach", "0.8", "--z-ft", "1", "--json", "--grid", one_mach)
    assert done.returncode == 0, done.stderr
    assert "one argument" in done.stderr  # JSBSim did warn, and it went to stderr
    doc = json.loads(done.stdout)
    assert set(doc) >= {"totals", "isolated", "increment", "fade"}


@pytest.mark.slow
def test_run_json_with_a_one_breakpoint_grid(one_mach, tmp_path):
    text = (SCRIPTS_DIR / "examples" / "cruise_release.xml").read_text()
    text = text.replace('<store model="eglin_store" station="7"/>', f'<store model="eglin_store" station="7" grid="{one_mach}"/>')
    text = text.replace('end="3.0"', 'end="0.3"')
    scn = tmp_path / "scenario.xml"
    scn.write_text(text)
    (tmp_path / "init_m080_h10k.xml").write_text((Path(SCRIPTS_DIR).parent / "aircraft" / "f16" / "init_m080_h10k.xml").read_text())
    done = _storesep("run", scn, "--json", "--output", tmp_path / "out")
    assert done.returncode == 0, done.stderr
    assert "one argument" in done.stderr
    doc = json.loads(done.stdout)
    assert doc["grid_database"]["name"] == "one_mach"
