"""Pins the grid figure: it returns a Figure, writes the optional path, and needs no JSBSim."""

import pytest

from storesep.models.geometry import load_geometry
from storesep.grid.format import load_database
from storesep.paths import DATA_DIR


@pytest.mark.slow
def test_grid_figure_returns_figure_and_writes(tmp_path):
    from storesep.plots.grid import grid_figure

    db = load_database(DATA_DIR / "grids" / "f16_sta7_generic")
    out = tmp_path / "grid.png"
    fig = grid_figure(db, out, load_geometry())
    assert fig.axes and out.stat().st_size > 10_000


def test_core_modules_do_not_import_matplotlib_or_jsbsim():
    import subprocess
    import sys

    code = ("import sys; import storesep.models.geometry, storesep.grid.format, storesep.grid.check, storesep.grid.generate, "
            "storesep.grid.build; bad = [m for m in ('matplotlib', 'jsbsim') if m in sys.modules]; "
            "print(bad); sys.exit(1 if bad else 0)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stdout + r.stderr


def test_isolated_store_figure_shows_the_checked_slopes(tmp_path):
    """The figure's slopes are the ones tests/test_grid_flowfield.py checks (same secant, same table)."""
    import math

    from storesep.grid import isolated
    from storesep.grid.isolated_compare import compare
    from storesep.plots.grid import isolated_store_figure

    res = compare()
    for m in (0.85, 0.95):
        assert res[m]["slopes"]["CN"][1] == isolated.slope_per_rad("CN", m)
        a = list(res[m]["alpha_deg"])
        model_secant = (res[m]["model"]["CN"][a.index(5.0)] - res[m]["model"]["CN"][a.index(-5.0)]) / math.radians(10)
        assert res[m]["slopes"]["CN"][0] == model_secant
    out = tmp_path / "iso.png"
    fig = isolated_store_figure(res, out)
    assert len(fig.axes) == 2 and out.stat().st_size > 10_000
