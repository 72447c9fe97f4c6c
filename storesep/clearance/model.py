"""The carrier's and the store's clearance boxes, from ``aircraft/<carrier>/clearance.toml``
(and the planform, fuselage and pylons of ``geometry.toml``) and
``aircraft/<store>/clearance.toml``.

Part boxes come out in the carrier's body axes about the geometry's reference point (the
aerodynamic reference point, 0.35 cbar); the coupler shifts them to the actual CG it reads from
JSBSim. The store box comes out in store body axes about the store CG. Core: no JSBSim here.
"""

from __future__ import annotations

import math
import pickle
from dataclasses import dataclass

import numpy as np

from storesep.clearance.box import Box
from storesep.errors import InputError
from storesep.io.tomlfile import file_stamp, read_toml
from storesep.frames import euler321_to_dcm, structural_in_to_body_ft
from storesep.models.carriage import store_carriage
from storesep.models.geometry import CarrierGeometry, Panel
from storesep.models.library import model_dir
from storesep.units import IN_PER_FT



@dataclass(frozen=True)
class ClearanceConfig:
    parts: list[Box]  # carrier body axes about the geometry reference point, safety factor applied
    store_boxes: list[Box]  # store body axes about its CG, safety factor applied


def _num(path, table, key, where, default=None, positive=False):
    v = table.get(key, default)
    if v is None:
        raise InputError(path, f"field [{where}] {key}: missing")
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise InputError(path, f"field [{where}] {key}: expected a number, got {v!r}")
    if positive and v <= 0:
        raise InputError(path, f"field [{where}] {key}: expected a positive number, got {v!r}")
    return float(v)


def _range(path, table, key, where):
    v = table.get(key)
    if not (isinstance(v, list) and len(v) == 2 and all(isinstance(x, (int, float)) for x in v) and v[1] > v[0]):
        raise InputError(path, f"field [{where}] {key}: expected [low, high] in ft with high > low, got {v!r}")
    return float(v[0]), float(v[1])


def structural_box(geom: CarrierGeometry, name, x, y, z, roll_deg=0.0) -> Box:
    """A box given by structural-frame ranges (ft), in body axes about the reference point."""
    center_structural_ft = np.array([sum(x), sum(y), sum(z)]) / 2.0
    half = np.array([x[1] - x[0], y[1] - y[0], z[1] - z[0]]) / 2.0
    return Box(name, geom.to_body_ft(center_structural_ft), half, euler321_to_dcm(0.0, 0.0, math.radians(roll_deg)))


def _panel_strips(geom, panel: Panel, side: str, n: int, half_thickness: float, y_start: float) -> list[Box]:
    sign = 1.0 if side == "right" else -1.0
    x0, y0, z0 = panel.root_le_ft
    tan_le = math.tan(math.radians(panel.le_sweep_deg))
    span_y = panel.span_ft * math.cos(math.radians(panel.dihedral_deg))
    tan_dih = math.tan(math.radians(panel.dihedral_deg))
    y_root, y_tip = max(y0, y_start), y0 + span_y
    boxes = []
    edges = np.linspace(y_root, y_tip, n + 1)
    for i, (a, b) in enumerate(zip(edges[:-1], edges[1:])):
        def le(y):
            return x0 + (y - y0) * tan_le

        def chord(y):
            return panel.root_chord_ft + (panel.tip_chord_ft - panel.root_chord_ft) * (y - y0) / span_y

        xs = (min(le(a), le(b)), max(le(a) + chord(a), le(b) + chord(b)))
        zs = sorted((z0 + (a - y0) * tan_dih, z0 + (b - y0) * tan_dih))
        ys = (a, b) if sign > 0 else (-b, -a)
        boxes.append(structural_box(geom, f"{panel.name}_{side}_{i + 1}", xs, ys,
                                    (zs[0] - half_thickness, zs[1] + half_thickness)))
    return boxes


# What the clearance files give before a case's store CG enters, kept per file (and geometry):
# the parsed, checked boxes every release of a configuration rebuilds otherwise. Keyed by the
# file's path and (size, mtime, inode) stamp (storesep.io.tomlfile.file_stamp) and, for the
# carrier's, the geometry's every field (pickled): whatever makes a different box makes a
# different key. Up to _MOST_KEPT entries (a long-lived worker over many models), the rest
# worked out each time. The kept arrays are read-only: a case's boxes are new ones made from them.
_KEPT: dict[tuple, object] = {}
_MOST_KEPT = 64


def _kept(key, make):
    """The value kept under ``key`` (None: not to be kept), or ``make()``'s, kept."""
    got = _KEPT.get(key) if key is not None else None
    if got is None:
        got = make()
        if key is not None and len(_KEPT) < _MOST_KEPT:
            _KEPT[key] = got
    return got


def _frozen(a) -> np.ndarray:
    a = np.array(a, float)
    a.flags.writeable = False
    return a


def _file_key(kind: str, path, *more):
    stamp = file_stamp(path)
    return None if stamp is None or None in more else (kind, str(path), stamp, *more)


def _every_field(value) -> bytes | None:
    """``value`` pickled: equal bytes for equal fields (None if it cannot be pickled: not kept)."""
    try:
        return pickle.dumps(value)
    except (pickle.PicklingError, TypeError, AttributeError):
        return None


def _store_box_specs(path) -> list[tuple]:
    """The store clearance file's boxes as (name, mid x (in, structural), centre y, z (in), half
    extents (ft), store-to-box rotation)."""
    doc = read_toml(path, "clearance")
    boxes = doc.get("box")
    if not isinstance(boxes, list) or not boxes:
        raise InputError(path, "no [[box]] table")
    out = []
    for i, box in enumerate(boxes):
        where = f"box {i + 1}"
        name = box.get("name", f"store_{i + 1}")
        x = _range(path, box, "x_in", where)
        hw = _num(path, box, "half_width_in", where, positive=True)
        hh = _num(path, box, "half_height_in", where, positive=True)
        cy = _num(path, box, "center_y_in", where, 0.0)
        cz = _num(path, box, "center_z_in", where, 0.0)
        roll = _num(path, box, "roll_deg", where, 0.0)
        half = np.array([(x[1] - x[0]) / 2.0, hw, hh]) / IN_PER_FT
        out.append((f"store_{name}", sum(x) / 2.0, cy, cz, _frozen(half),
                    _frozen(euler321_to_dcm(0.0, 0.0, math.radians(roll)))))
    return out


def store_boxes(store_model: str, cg_x_in: float) -> list[Box]:
    """The store's boxes in store body axes about the CG (``cg_x_in`` read from JSBSim)."""
    path = model_dir(store_model) / "clearance.toml"
    specs = _kept(_file_key("store", path), lambda: _store_box_specs(path))
    return [Box(name, structural_in_to_body_ft(np.array([mid_x - cg_x_in, cy, cz])), half, rot)
            for name, mid_x, cy, cz, half, rot in specs]


def _carrier_parts(path, geom: CarrierGeometry):
    """The carrier clearance file's safety factors (parts, store), its part boxes (body axes about
    the reference point, unscaled) before the other stores' and after them (its [[box]] tables),
    and the stations of its other stores."""
    doc = read_toml(path, "clearance")
    safety = doc.get("safety", {})
    part_f = _num(path, safety, "part_factor", "safety", 1.0, positive=True)
    store_f = _num(path, safety, "store_factor", "safety", 1.0, positive=True)
    parts: list[Box] = []

    fus = doc.get("fuselage", {})
    xs = fus.get("sections_x_ft", [0.0, geom.fuselage.length_ft])
    if not (isinstance(xs, list) and len(xs) >= 2 and all(b > a for a, b in zip(xs, xs[1:]))):
        raise InputError(path, f"field [fuselage] sections_x_ft: expected increasing x stations, got {xs!r}")
    f = geom.fuselage
    for i, (a, b) in enumerate(zip(xs[:-1], xs[1:])):
        inside = f.profile_x_ft[(f.profile_x_ft > a) & (f.profile_x_ft < b)]
        r = float(max(f.radius_ft(np.r_[a, b, inside])))
        if r <= 0:
            continue
        parts.append(structural_box(geom, f"fuselage_{i + 1}", (a, b), (-r, r), (f.axis_z_ft - r, f.axis_z_ft + r)))
    r_max = float(max(f.profile_radius_ft))

    for key, panel in (("wing", geom.wing), ("horizontal_tail", geom.horizontal_tail)):
        t = doc.get(key, {})
        n = int(_num(path, t, "strips", key, 1, positive=True))
        ht = _num(path, t, "half_thickness_ft", key, positive=True)
        start = r_max if key == "wing" else panel.root_le_ft[1]
        for side in ("left", "right"):
            parts += _panel_strips(geom, panel, side, n, ht, start)

    pyl = doc.get("pylons", {})
    hw = _num(path, pyl, "half_width_ft", "pylons", 0.25, positive=True)
    for name in pyl.get("stations", []):
        st = geom.station(name)
        parts.append(structural_box(geom, pylon_name(st.name), (st.pylon_le_x_ft, st.pylon_le_x_ft + st.pylon_chord_ft),
                                    (st.y_ft - hw, st.y_ft + hw), (st.pylon_z_bottom_ft, st.pylon_z_top_ft)))
    others = [geom.station(name) for name in doc.get("other_stores", {}).get("stations", [])]

    listed = []
    for i, b in enumerate(doc.get("box", [])):
        where = f"box {i + 1}"
        name = b.get("name")
        if not isinstance(name, str) or not name:
            raise InputError(path, f"[[box]] number {i + 1}: 'name' missing")
        listed.append(structural_box(geom, name, _range(path, b, "x_ft", where), _range(path, b, "y_ft", where),
                                     _range(path, b, "z_ft", where), _num(path, b, "roll_deg", where, 0.0)))

    def frozen(boxes):
        return [Box(b.name, _frozen(b.center_ft), _frozen(b.half_extent_ft), _frozen(b.parent_to_box)) for b in boxes]

    return part_f, store_f, frozen(parts), others, frozen(listed)


def load_clearance(carrier: str, store_model: str, store_cg_x_in: float, geom: CarrierGeometry) -> ClearanceConfig:
    path = model_dir(carrier) / "clearance.toml"
    part_f, store_f, before, others, listed = _kept(_file_key("carrier", path, _every_field(geom)),
                                                    lambda: _carrier_parts(path, geom))
    parts = list(before)
    sboxes = store_boxes(store_model, store_cg_x_in)
    for st in others:
        for b in sboxes:
            at = geom.to_body_ft(store_carriage(st, store_model, cg_x_in=store_cg_x_in).cg_ft)
            parts.append(Box(f"{b.name}_sta{st.name}", at + b.center_ft,
                             b.half_extent_ft, b.parent_to_box))
    parts += listed
    names = [p.name for p in parts]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise InputError(path, f"duplicate box names {sorted(dup)}")
    return ClearanceConfig([p.scaled(part_f) for p in parts], [b.scaled(store_f) for b in sboxes])


def pylon_name(station: str) -> str:
    return f"pylon_{station}"
