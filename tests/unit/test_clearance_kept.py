"""The clearance files' boxes kept per file (storesep/clearance/model.py): a case's boxes are
those of reading the files afresh, a changed file or another geometry gives other boxes, what
is kept stops growing at its bound, and no case can change the kept boxes through its own."""

from __future__ import annotations

import dataclasses
import os
import shutil

import pytest

from storesep.clearance import model
from storesep.models.geometry import load_geometry
from storesep.models.library import model_dir


def _as_numbers(cfg):
    return [(b.name, b.center_ft.tolist(), b.half_extent_ft.tolist(), b.parent_to_box.tolist())
            for b in cfg.parts + cfg.store_boxes]


@pytest.fixture
def carrier(tmp_path, monkeypatch):
    """A copy of the F-16's clearance file, found where the model's is, and nothing kept yet."""
    here = tmp_path / "f16"
    here.mkdir()
    shutil.copy(model_dir("f16") / "clearance.toml", here / "clearance.toml")
    real = model.model_dir
    monkeypatch.setattr(model, "model_dir", lambda name, *a: here if name == "f16" else real(name, *a))
    monkeypatch.setattr(model, "_KEPT", {})
    return here / "clearance.toml"


def test_kept_boxes_are_those_read_afresh(carrier, monkeypatch):
    geom = load_geometry()
    first = model.load_clearance("f16", "eglin_store", 55.0, geom)
    assert len(model._KEPT) == 2  # the carrier's and the store's
    again = [model.load_clearance("f16", "eglin_store", cg, geom) for cg in (55.0, 57.5)]
    monkeypatch.setattr(model, "_KEPT", {})
    fresh = [model.load_clearance("f16", "eglin_store", cg, geom) for cg in (55.0, 57.5)]
    assert _as_numbers(first) == _as_numbers(again[0]) == _as_numbers(fresh[0])
    assert _as_numbers(again[1]) == _as_numbers(fresh[1]) != _as_numbers(fresh[0])  # the store's CG moved them


def test_a_changed_file_or_geometry_gives_other_boxes(carrier):
    geom = load_geometry()
    before = _as_numbers(model.load_clearance("f16", "eglin_store", 55.0, geom))
    text = carrier.read_text(encoding="utf-8")
    assert "half_thickness_ft = 0.33" in text
    carrier.write_text(text.replace("half_thickness_ft = 0.33", "half_thickness_ft = 0.5"), encoding="utf-8")
    os.utime(carrier, ns=(1, 1))  # a stamp of its own even within the clock's resolution
    thicker = _as_numbers(model.load_clearance("f16", "eglin_store", 55.0, geom))
    assert thicker != before
    wider = dataclasses.replace(geom, wing=dataclasses.replace(geom.wing, root_chord_ft=geom.wing.root_chord_ft + 1))
    assert _as_numbers(model.load_clearance("f16", "eglin_store", 55.0, wider)) != thicker


def test_what_is_kept_stops_growing(carrier, monkeypatch):
    monkeypatch.setattr(model, "_MOST_KEPT", 3)
    geom = load_geometry()
    got = [_as_numbers(model.load_clearance("f16", "eglin_store", 55.0,
                                            dataclasses.replace(geom, wing=dataclasses.replace(
                                                geom.wing, root_chord_ft=geom.wing.root_chord_ft + i))))
           for i in range(5)]
    assert len(model._KEPT) == 3
    assert len({str(g) for g in got}) == 5


def test_a_case_cannot_change_the_kept_boxes(carrier):
    geom = load_geometry()
    cfg = model.load_clearance("f16", "eglin_store", 55.0, geom)
    want = _as_numbers(cfg)
    for b in cfg.parts[:3]:
        with pytest.raises(ValueError):
            b.center_ft[0] = 99.0
    for b in cfg.parts[:3] + cfg.store_boxes[:2]:
        with pytest.raises(ValueError):
            b.parent_to_box[0, 0] = 2.0
        b.half_extent_ft[0] = 99.0  # the case's own, scaled by the safety factor
    cfg.parts.clear()  # and its own list
    assert _as_numbers(model.load_clearance("f16", "eglin_store", 55.0, geom)) == want


class _Unpicklable:
    def __reduce__(self):
        raise TypeError("not picklable")


def test_a_geometry_that_cannot_be_keyed_is_read_each_time(carrier):
    geom = load_geometry()
    odd = dataclasses.replace(geom, path=_Unpicklable())
    assert _as_numbers(model.load_clearance("f16", "eglin_store", 55.0, odd)) == \
        _as_numbers(model.load_clearance("f16", "eglin_store", 55.0, geom))
    assert [k[0] for k in model._KEPT] == ["store", "carrier"]  # the store's and the readable geometry's
