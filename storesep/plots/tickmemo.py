"""Each axis's ticks and their label boxes computed once per draw of a figure, not three times.

Why: in one draw matplotlib (3.8-3.11) asks every axis for its ticks (locator, formatter, tick
positions and label texts: ``Axis._update_ticks``) and for its tick labels' boxes (a text layout
each: ``Axis._get_ticklabel_bboxes``) once to draw them and again to place the axis label clear
of them, and an axes with a title asks its y axis a third time. Measured on the seed cases'
time histories (8 axes): ~40 % of a forked case's figure time is these calls, half or more of
them repeats with the same answer (benchmarks/README.md, issue 14).

``ticks_once(fig)`` remembers both answers per axis for the length of a ``with`` block, keyed
on what they are computed from (the view interval, the axes' box in pixels and the dpi; the
ticks and the renderer): a repeat with the same key gets the first answer, anything else is
computed anew. The pictures are pixel-identical to a plain draw's
(tests/integration/test_release_figures.py); a matplotlib without these two methods is drawn
plainly.
"""

from __future__ import annotations

from contextlib import contextmanager

from matplotlib.axis import Axis

AVAILABLE = all(callable(getattr(Axis, name, None)) for name in ("_update_ticks", "_get_ticklabel_bboxes"))


def _ticks_key(axis) -> tuple:
    ax = axis.axes
    return (tuple(axis.get_view_interval()), tuple(ax.bbox.bounds), ax.get_figure(root=True).dpi)


def _remember(axis) -> None:
    update, boxes = type(axis)._update_ticks, type(axis)._get_ticklabel_bboxes
    memo: dict = {}

    def update_ticks():
        key = _ticks_key(axis)
        if memo.get("ticks_key") != key:
            memo.clear()
            memo["ticks_key"], memo["ticks"] = key, update(axis)
        return memo["ticks"]

    def ticklabel_bboxes(ticks, renderer):
        key = (memo.get("ticks_key"), tuple(map(id, ticks)), id(renderer))
        if memo.get("boxes_key") != key or memo.get("ticks_key") != _ticks_key(axis):
            memo["boxes_key"], memo["boxes"] = key, boxes(axis, ticks, renderer)
        return memo["boxes"]

    axis._update_ticks = update_ticks  # instance attributes: this axis only, until forget
    axis._get_ticklabel_bboxes = ticklabel_bboxes


def _forget(axis) -> None:
    for name in ("_update_ticks", "_get_ticklabel_bboxes"):
        axis.__dict__.pop(name, None)


@contextmanager
def ticks_once(fig):
    """Within the block, each of ``fig``'s axes computes its ticks and tick label boxes once per
    distinct view (for one draw: once)."""
    axes = [axis for ax in fig.axes for axis in ax._axis_map.values()] if AVAILABLE else []
    for axis in axes:
        _remember(axis)
    try:
        yield
    finally:
        for axis in axes:
            _forget(axis)
