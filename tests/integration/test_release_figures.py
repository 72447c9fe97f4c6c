"""A release's figures: drawn on a frame a forking parent made (as a sweep's cases draw them),
each is the same picture, pixel for pixel, as one drawn on a new figure."""

import os

import numpy as np
import pytest

from storesep.paths import SCRIPTS_DIR
from storesep.release.coupler import run_release
from storesep.release.scenario import read_scenario

pytest.importorskip("matplotlib")
from PIL import Image  # noqa: E402  (matplotlib's own dependency)

from storesep.plots import relative  # noqa: E402
from storesep.plots import release as figures  # noqa: E402
from storesep.plots._mpl import plt  # noqa: E402

# Its tests take over ~5 s together (many releases drawn): out of the quick loop,
# python -m pytest -m "not slow" (tests/README.md).
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def res():
    return run_release(read_scenario(SCRIPTS_DIR / "seed" / "seed_cruise_m080_h10k.xml"))


def _pixels(path):
    return np.asarray(Image.open(path))


def _figure(name):
    return getattr(figures, name, None) or getattr(relative, name)


@pytest.mark.parametrize("kind, draw", [("history", "time_history_figure"), ("separation", "release_figure"),
                                        ("relative", "relative_figure")])
def test_a_figure_on_a_parents_frame_is_the_same_picture(res, tmp_path, monkeypatch, kind, draw):
    plt.close(_figure(draw)(res, tmp_path / "new.png"))
    monkeypatch.setattr(figures, "_FRAMES", {})
    figures.warm_up()  # as the sweep's parent does before it forks
    frame = figures._FRAMES[kind][0]
    monkeypatch.setattr(figures, "_FRAMES_OWNER", os.getpid() + 1)  # this process seen as a child
    fig = _figure(draw)(res, tmp_path / "reused.png")
    assert fig is frame and kind not in figures._FRAMES  # taken once
    for f in [fig] + [v[0] for v in figures._FRAMES.values()]:
        plt.close(f)
    assert np.array_equal(_pixels(tmp_path / "new.png"), _pixels(tmp_path / "reused.png"))


def test_the_owner_never_draws_on_its_frame(res, tmp_path, monkeypatch):
    monkeypatch.setattr(figures, "_FRAMES", {})
    figures.warm_up()
    frame = figures._FRAMES["history"][0]
    fig = figures.time_history_figure(res, tmp_path / "a.png")
    assert fig is not frame and figures._FRAMES["history"][0] is frame
    plt.close(fig)
    for f in [v[0] for v in figures._FRAMES.values()]:
        plt.close(f)


def test_separation_picture_draws_every_snapshot_of_both_bodies(res, tmp_path):
    fig = figures.release_figure(res, tmp_path / "s.png")
    top = fig.axes[0]
    # two CG tracks and one outline polyline per body; the snapshots' labels
    assert len(top.lines) == 4
    snaps = figures._snapshots(res)
    assert [t.get_text() for t in top.texts] == [f"{res.column('t_s')[k]:.0f} s" for k in snaps]
    ac_outline = top.lines[2].get_xydata()
    breaks = int(np.isnan(ac_outline[:, 0]).sum())
    n_lines = len(figures.aircraft_outline(figures.load_geometry(figures.model_dir("f16") / "geometry.toml"),
                                           boxes=[p for p in res.parts if p.name in figures.SHOWN_PARTS]))
    assert breaks == n_lines * len(snaps)
    plt.close(fig)
    assert (tmp_path / "s.png").stat().st_size > 50_000


@pytest.mark.parametrize("draw", ["time_history_figure", "release_figure"])
def test_once_per_draw_draws_the_same_picture_with_fewer_tick_computations(res, tmp_path, monkeypatch, draw):
    from matplotlib.axis import Axis

    from storesep.plots import drawmemo

    assert drawmemo.AVAILABLE
    calls = {"ticks": 0, "boxes": 0}
    update, boxes = Axis._update_ticks, Axis._get_ticklabel_bboxes

    def counted_update(self):
        calls["ticks"] += 1
        return update(self)

    def counted_boxes(self, ticks, renderer):
        calls["boxes"] += 1
        return boxes(self, ticks, renderer)

    monkeypatch.setattr(Axis, "_update_ticks", counted_update)
    monkeypatch.setattr(Axis, "_get_ticklabel_bboxes", counted_boxes)
    plt.close(getattr(figures, draw)(res, tmp_path / "memo.png"))  # the figures draw inside once_per_draw
    with_memo = dict(calls)
    calls.update(ticks=0, boxes=0)
    monkeypatch.setattr(figures, "once_per_draw", lambda fig: __import__("contextlib").nullcontext())
    plt.close(getattr(figures, draw)(res, tmp_path / "plain.png"))
    assert np.array_equal(_pixels(tmp_path / "memo.png"), _pixels(tmp_path / "plain.png"))
    assert with_memo["ticks"] < calls["ticks"] and with_memo["boxes"] < calls["boxes"]


def test_a_figure_that_fails_loses_neither_the_case_nor_the_other_figure(res, tmp_path, monkeypatch, capsys):
    from storesep.plots.case import write_figures
    from storesep.release.outputs import write_case

    def broken(res, path):
        raise RuntimeError("FT_Load_Glyph failed")

    monkeypatch.setattr(figures, "release_figure", broken)
    write_case(res, tmp_path)
    write_figures(res, tmp_path)
    assert (tmp_path / "trajectory.csv").exists() and (tmp_path / "summary.json").exists()
    assert (tmp_path / "time_history.png").exists() and not (tmp_path / "separation.png").exists()
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"storesep: {tmp_path / 'separation.png'}: figure not drawn (RuntimeError: FT_Load_Glyph failed)"]
