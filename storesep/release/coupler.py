"""The coupler: trim the aircraft, release the store, fly both FDMs in lockstep, check clearance.

``run_release`` strings the release's phases together: the bodies set up (bodies.py), carriage
and the release instant, then the stroke and free flight step by step (phases.py), the history
from the per-step record (history.py, record.py) and the verdict (verdict.py).
"""

from __future__ import annotations

import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from storesep.clearance.boxes import Box, Clearance
from storesep.clearance.model import load_clearance, pylon_name
from storesep.clearance.monitor import ClearanceMonitor
from storesep.errors import InputError
from storesep.models.fdm import body_offset_ft
from storesep.models.library import model_dir
from storesep.release.carried import boxes_in_aircraft_axes, carried_stores as carried_stores_of
from storesep.models.geometry import CarrierGeometry, Station
from storesep.release import carrier, compensation, criteria, phases
from storesep.release.bodies import (Aircraft, CaseFailure, Store, carriage_state, flies_far_field, new_store,  # noqa: F401
                                     setup_aircraft, station_of, trimmed_aircraft)
from storesep.release.history import COL, HISTORY_COLUMNS, Steps, history, miss_distances
from storesep.release.rail_launch import tipoff_poses
from storesep.release.metrics import Outcome, ReleaseMetrics, TrimStatus, Verdict
from storesep.kernels.record import RECORD
from storesep.release.release_point import ReleasePoint
from storesep.release.scenario import Scenario
from storesep.release.gridzones import grid_box, zone_times
from storesep.release.verdict import aircraft_response, metrics
from storesep.trimming.solve import TrimResult, TrimStart, trim_start

# carriage_state, setup_aircraft and CaseFailure live in bodies.py and HISTORY_COLUMNS in
# history.py; they are imported here too, where the rest of storesep finds them.
__all__ = ["CaseFailure", "HISTORY_COLUMNS", "ReleaseResult", "carriage_state", "failure_outcome", "run_release",
           "setup_aircraft"]


def failure_outcome(exc: BaseException) -> Outcome:
    """How a case that raised reads in a results table (sweeps and Monte Carlo record every
    failure and go on): verdict failed, the reason, and the trim status where the trim failed.
    Anything but bad input or a failed trim also names where it was raised."""
    if isinstance(exc, (InputError, CaseFailure)):
        return Outcome.failed(str(exc), TrimStatus.FAILED if isinstance(exc, CaseFailure) else None)
    last = traceback.extract_tb(exc.__traceback__)[-1]
    return Outcome.failed(f"{type(exc).__name__}: {exc} ({Path(last.filename).name}:{last.lineno})")


@dataclass
class ReleaseResult:
    """A flown release, as the coupler returns it: the ``scenario``, the aircraft's ``trim``
    (TrimResult), the ``verdict`` (Verdict: safe, unsafe or inconclusive) and its ``reason`` (""
    when safe), ``metrics`` (ReleaseMetrics: units in the field names, ft, s, deg, rad/s, g),
    ``outcome`` (all three, a results row's columns after the inputs), ``history``
    (one row per recorded step, the columns of HISTORY_COLUMNS: ``column(name)`` gives one),
    the clearance boxes (``parts`` of the aircraft and ``store_boxes``, ft, in body axes about
    each CG), ``carriage_b_ft`` the store's carriage position (ft, aircraft body axes about its
    CG), ``ref_to_cg_b_ft`` the aircraft's CG from its geometry's reference point at release (ft,
    body axes: what moves geometry.toml's outline onto the boxes), ``release_point`` the aircraft CG's geodetic position at release (deg, deg, ft) and
    ``info`` facts of the run (wall time; with ``keep_fdms`` both FDMs' final properties)."""

    scenario: Scenario
    trim: TrimResult
    verdict: Verdict
    reason: str
    metrics: ReleaseMetrics
    history: np.ndarray  # rows of HISTORY_COLUMNS
    parts: list[Box] = field(default_factory=list)  # aircraft body axes about the CG
    store_boxes: list[Box] = field(default_factory=list)
    carriage_b_ft: np.ndarray | None = None
    ref_to_cg_b_ft: np.ndarray | None = None
    info: dict = field(default_factory=dict)  # run facts (wall time of the loop), not results
    release_point: ReleasePoint | None = None  # the aircraft CG at release: the earth axes' origin

    def column(self, name: str) -> np.ndarray:
        return self.history[:, COL[name]]

    @property
    def outcome(self) -> Outcome:
        return Outcome(self.trim.status, self.verdict, self.reason, self.metrics)


def _clearance(scn: Scenario, geom: CarrierGeometry, station: Station, store: Store, ref_to_cg, carried=()):
    """The aircraft's part boxes about its CG (after the release; ``ref_to_cg`` ft, body axes,
    from the geometry's reference point), the loadout's stores among them, against the store's
    boxes, and the index of the pylon the store hangs from (None if the model has none)."""
    cfg = load_clearance(scn.aircraft, scn.store_model, store.mass.cg_x_in, geom)
    cfg.parts.extend(boxes_in_aircraft_axes(list(carried), geom))
    # The case's safety factors on top of the model's (criteria.py): all parts, per part, store.
    per_part = criteria.part_factors(scn.source, scn.part_factors)
    criteria.check_part_names(scn.source, per_part, [b.name for b in cfg.parts])
    parts = [Box(b.name, b.center_ft + ref_to_cg,
                 b.half_extent_ft * (scn.part_factor * criteria.factor_of(b.name, per_part)), b.parent_to_box)
             for b in cfg.parts]
    store_boxes = [b.scaled(scn.store_factor) for b in cfg.store_boxes]
    return Clearance(parts, store_boxes), own_part(scn, station, [p.name for p in parts])


def own_part(scn: Scenario, station: Station, names: list[str]) -> int | None:
    """The index among the clearance model's part ``names`` of the pylon the store hangs from
    (None if the model has none); a rail launch's launcher must be there (its launcher clearance
    is measured to it): InputError naming the carrier's clearance.toml otherwise."""
    own = pylon_name(station.name)
    if own in names:
        return names.index(own)
    if scn.launch == "rail":
        raise InputError(model_dir(scn.aircraft, scn.source) / "clearance.toml",
                         f"[pylons] stations: no '{station.name}' (a rail launch from it needs its launcher as a "
                         "part, for the launcher clearance)")
    return None


def _lead(scn: Scenario, ac: Aircraft, store: Store, station: Station, refs) -> phases.Lead | None:
    """The release compensation's lead (None unless the case asks for it): planned at the trim
    from the models, started ``lead_s`` before the release with the FCS engaged on the trim."""
    if not scn.release_compensation:
        return None
    if not compensation.has_compensation(ac.props):
        raise InputError(scn.source, f"release_compensation: aircraft '{scn.aircraft}' has no release compensation "
                                     f"in its flight-control system ({compensation.FF}engaged)")
    roll = compensation.roll_release(ac.props, store.props, ac.carriage_in, store.mass,
                                     np.array(station.rack_axis_body, float), scn.ejector_force_lbf, scn.cutoff)
    schedule = compensation.plan(roll)

    def start():
        carrier.engage(ac.props, refs)
        compensation.engage(ac.props, schedule)

    return phases.Lead(int(round(schedule.lead_s / scn.dt_s)), start, [])


def trim_start_of(scn: Scenario) -> TrimStart | None:
    """Where the trims of releases dispersed about ``scn`` start: ``scn``'s own trim, as
    run_release sets it up, solved (storesep.trimming.solve.trim_start). None where it gives
    no solver's trim (then every run trims from scratch). Flies nothing, but leaves the models
    it sets up in another state: call it where they are thrown away after (a forked child)."""
    geom, station = station_of(scn)
    store = new_store(scn)
    try:
        ac = trimmed_aircraft(scn, geom, station, store.mass, carried_stores_of(scn, geom))
    except CaseFailure:
        return None
    return trim_start(scn.trim, ac.trim)


def run_release(scn: Scenario, history_every_s: float | None = 0.05, progress=None, keep_fdms=False,
                trim_start=None) -> ReleaseResult:
    """Fly one release. ``history_every_s``: spacing of the miss-distance samples in the history
    (None: none; the verdict's minimum is exact at every step either way). ``trim_start``: where
    the aircraft's trim starts (storesep.trimming.solve.TrimStart; ``trim_start_of``)."""
    geom, station = station_of(scn)
    store = new_store(scn)
    carried_stores = carried_stores_of(scn, geom)
    ac = trimmed_aircraft(scn, geom, station, store.mass, carried_stores, trim_start)
    fcs_refs = carrier.references_for(scn, ac.props)  # the trimmed state, before the carriage
    nz_trim, w_trim_lbf = ac.props["accelerations/Nz"], ac.props["inertia/weight-lbs"]
    lead = _lead(scn, ac, store, station, fcs_refs)
    carried = phases.carriage(scn, ac, lead)
    w_release_lbf = ac.props["inertia/weight-lbs"]  # without the store's mass if it recoils
    ref_to_cg_b_ft = body_offset_ft(ac.props, ac.ref_in)
    clearance, pylon = _clearance(scn, geom, station, store, ref_to_cg_b_ft, carried_stores)
    monitor = ClearanceMonitor(clearance)
    names = [p.name for p in clearance.parts]
    rig, flight, ec_to_l = phases.release(scn, ac, store, carried, np.array(station.rack_axis_body, float),
                                            monitor, pylon, names, progress, station.rail_axis_body)
    point = ReleasePoint.of(ac.props)
    carrier.engage(ac.props, fcs_refs)
    wall0 = time.perf_counter()
    phases.fly(rig, flight)
    loop_wall_s = time.perf_counter() - wall0

    rec = phases.recorded(rig)
    steps = Steps.of(rec, carried.carriage_a)
    every = max(1, int(round(history_every_s / scn.dt_s))) if history_every_s else 0
    miss = miss_distances(rec, steps, carried.carriage_a, clearance, every, {names[pylon]} if pylon is not None else ())
    hist = history(rec, steps, miss, ec_to_l, carried.r_ec_a)
    # A rail launch's "end of stroke" is its last shoe's release: the rates there are tip-off's.
    eos_s = rig.launched.end_s if rig.launched else rig.driver.ejectors.end_of_stroke_s()
    m = metrics(hist, monitor, names, flight, eos_s, scn.dt_s)
    m.update(aircraft_response(hist, eos_s, nz_trim, w_trim_lbf, w_release_lbf, scn.dt_s))
    m.update(zone_times(hist, grid_box(store.props), scn.dt_s))
    m.update(criteria.discriminating_metrics(scn, hist, rec[:, RECORD.t_s], steps, carried.carriage_a, clearance, pylon,
                                             eos_s, (m["min_miss_distance_ft"], m["min_miss_part"]),
                                             m["max_distance_from_carriage_ft"],
                                             tipoff_poses(rig.launched.result) if rig.launched else None))
    m.update(compensation.lead_metrics(lead.samples if lead else None, nz_trim, ac.trim.phi_deg))
    t = ac.trim
    flown = ReleaseMetrics(**m, trim_alpha_deg=t.alpha_deg, trim_theta_deg=t.theta_deg, trim_phi_deg=t.phi_deg,
                           trim_elevator_deg=t.elevator_deg, trim_aileron_deg=t.aileron_deg,
                           trim_rudder_deg=t.rudder_deg, trim_throttle=t.throttle, trim_nz=t.nz,
                           store_mass_slug=store.mass.mass_slug, far_field_grid=int(flies_far_field(scn)))
    res = ReleaseResult(scn, t, *criteria.verdict(scn, flown), flown, hist, clearance.parts, clearance.store_boxes,
                        carried.carriage_a, ref_to_cg_b_ft, release_point=point)
    res.info = {"loop_wall_s": loop_wall_s, "loop_steps": flight.k + 1, "stroke_forces": rig.driver.stroke.applied}
    if rig.launched:
        res.info["rail_launch"] = rig.launched.result
    if keep_fdms:
        res.info["fdms"] = (ac.fdm, store.fdm)
    return res
