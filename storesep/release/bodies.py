"""The two bodies of a release as the coupler sets them up: the store's FDM, the trimmed aircraft
carrying it, reading a body's state each step, and the ejectors' reaction on the aircraft."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from storesep.errors import InputError
from storesep.inherited import inherited
from storesep.kernels import step as kernel
from storesep.models.carriage import store_carriage
from storesep.models.fdm import Props, canonical_ic, new_fdm
from storesep.models.geometry import CarrierGeometry, Station, load_geometry
from storesep.release.carried import set_point_masses
from storesep.models.store import MassProperties, load_store, mass_properties
from storesep.grid.configuration import grid_tables, scenario_grid
from storesep.grid.select import is_far_field
from storesep.models.library import model_dir
from storesep.release.modes import Coupling, StoreRates
from storesep.kernels.record import BODY, BODY_PROPERTIES
from storesep.release.scenario import Scenario
from storesep.trimming.solve import TrimResult, trim_aircraft
from storesep.trimming.status import TrimStatus
from storesep.units import IN_PER_FT


ATTITUDE_INTEGRATOR = 4  # JSBSim code 4: Adams-Bashforth 3


def _none_loaded(kind: str, model: str, tables=None):
    return None


# Where a release takes a loaded, untouched model from instead of loading one: ``take(kind,
# model, tables)`` ("aircraft" or "store", the model's name, a store's grid tables folder) gives
# (fdm, props), or None and the release loads its own. The layer that forks releases hands its
# pristine models in (take_loaded_models_from); a release knows nothing of forking.
_take_loaded = _none_loaded


def take_loaded_models_from(take) -> None:
    """Have every release of this process (and of the processes it forks) ask ``take`` first for
    its aircraft and store (storesep.parallel.pristine.preload does)."""
    global _take_loaded
    _take_loaded = take


class CaseFailure(Exception):
    """A case that cannot be flown (the aircraft cannot be trimmed): ``str(err)`` says why
    ("trim failed: ..."). ``storesep.run_release`` raises it; a sweep or Monte Carlo records the
    case as verdict "failed" with that reason and goes on."""


@dataclass
class Body:
    """Reads one FDM's state each step (cached property nodes, ECEF frame)."""

    props: Props

    def __post_init__(self):
        self._get = [self.props.node(n).get_double_value for n in BODY_PROPERTIES]

    @property
    def getters(self):
        """The getters of the body's raw state, in record.BODY order."""
        return self._get

    def read(self):
        """ECEF position (ft), ECEF-to-body matrix, ECEF velocity (ft/s), body rates (rad/s)."""
        x = [g() for g in self._get]
        c = np.array(kernel.ecef_to_body9(*x[BODY.orient])).reshape(3, 3)
        n = np.array(x)
        return n[BODY.pos_ecef_ft], c, n[BODY.uvw_fps] @ c, n[BODY.pqr_rad_s]



def set_properties(scn, props, values: dict, field: str) -> None:
    """A case's JSBSim property overrides written to its model; a name the model does not have
    is an InputError naming the case and ``field`` (it would otherwise change nothing)."""
    for name, value in values.items():
        try:
            props[name] = value
        except KeyError as exc:
            raise InputError(scn.source or scn.name, f"{field}: {exc.args[0]}") from None

def carriage_state(r_ec_a, ec_to_a, v_ec_a, w_a, carriage_a, store_rates=StoreRates.AIRCRAFT):
    """The store's ECEF position, ECEF velocity and body rates at release, from the aircraft's
    (ECEF position, ECEF-to-body matrix, ECEF velocity, body rates) and the carriage point in
    aircraft body axes. The store keeps the aircraft's attitude. With ``store_rates="aircraft"``
    it moves with the carriage point (v + w x r) and turns with the aircraft; with "none" (the
    seed's simplification) it gets the aircraft CG's velocity and no rates."""
    r_ec_s = r_ec_a + ec_to_a.T @ carriage_a
    if store_rates == StoreRates.AIRCRAFT:
        return r_ec_s, v_ec_a + ec_to_a.T @ np.cross(w_a, carriage_a), np.array(w_a, float)
    return r_ec_s, np.array(v_ec_a, float), np.zeros(3)


def station_of(scn: Scenario) -> tuple[CarrierGeometry, Station]:
    """The aircraft's geometry and the scenario's store station on it."""
    geom = load_geometry(model_dir(scn.aircraft, scn.source) / "geometry.toml")
    try:
        station = geom.station(scn.station)
    except InputError as exc:
        raise InputError(scn.source, f"<store station='{scn.station}'>: {exc.problem}") from None
    if scn.launch not in station.launch:
        raise InputError(scn.source, f"<release launch='{scn.launch}'>: station {station.name} takes launch "
                                     f"{' or '.join(map(repr, station.launch))} only ({geom.path.name} "
                                     f"[stations.{station.name}] launch)")
    return geom, station


@dataclass
class Store:
    fdm: object
    props: Props
    mass: MassProperties


def configuration_key(scn: Scenario) -> tuple:
    """What decides a scenario's models and grid tables: carrier, store, station, grid database."""
    return (scn.aircraft, scn.store_model, scn.station, scn.grid)


def store_tables(scn: Scenario):
    """The folder of the grid tables the scenario's store flies at its station (built on first use;
    in a forked child, the folder its parent found for this configuration: finding it reads and
    hashes the store's XML)."""
    got = inherited("tables", configuration_key(scn))
    return got if got is not None else grid_tables(scenario_grid(scn), scn.store_model)


def flies_far_field(scn: Scenario) -> bool:
    """Whether the scenario's store flies a far-field database (no aircraft flow field; in a
    forked child, what its parent found for this configuration)."""
    got = inherited("far_field", configuration_key(scn))
    return got if got is not None else is_far_field(scenario_grid(scn))


def new_store(scn: Scenario) -> Store:
    """The store's FDM with the scenario's properties, initialised (placed at the release)."""
    # A fresh (or a pristine forked one, _take_loaded) store every release: a reused FDM does
    # not fly bit-identically to a fresh one (benchmarks/reused_fdm.py).
    tables = store_tables(scn)
    got = _take_loaded("store", scn.store_model, tables)
    fdm, props = got if got else load_store(scn.store_model, tables_dir=tables)
    canonical_ic(fdm)  # the case's start independent of what the FDM held before
    set_properties(scn, props, scn.store_properties, "store_properties")
    fdm.set_dt(scn.dt_s)
    fdm.run_ic()
    return Store(fdm, props, mass_properties(props))


def setup_aircraft(scn: Scenario, before_trim=None, trim_start=None):
    """The aircraft FDM, trimmed for the scenario; ``before_trim(props)`` may load it first;
    ``trim_start``: where the trim's Newton starts (storesep.trimming.solve.TrimStart)."""
    got = _take_loaded("aircraft", scn.aircraft)
    fdm = got[0] if got else new_fdm(scn.aircraft)
    canonical_ic(fdm)  # the case's start independent of what the FDM held before
    fdm.set_dt(scn.dt_s)
    props = Props(fdm)
    # The ejector reaction's force samples (ejector.NodeSampler) are exact for one rate
    # integrator; JSBSim's defaults differ for rotation (Euler) and translation (AB2): fly both
    # with the translational one, so that the reaction's moment impulse is exact too.
    props["simulation/integrator/rate/rotational"] = props["simulation/integrator/rate/translational"]
    # The attitude as the store's (aircraft/eglin_store/Systems/integration.xml): Adams-Bashforth
    # 3, not JSBSim's default rectangular Euler, so both bodies' attitudes carry the same error.
    props["simulation/integrator/position/rotational"] = ATTITUDE_INTEGRATOR
    extra = before_trim(props) if before_trim else None
    trim = trim_aircraft(fdm, scn.trim, start=trim_start)
    if trim.status == TrimStatus.FAILED:
        raise CaseFailure(f"trim failed: {trim.reason}")
    fdm.set_dt(scn.dt_s)
    return fdm, trim, extra


@dataclass
class Aircraft:
    fdm: object
    props: Props
    trim: TrimResult
    carriage_in: np.ndarray  # the store's carriage CG, structural frame (in)
    ref_in: np.ndarray  # the aerodynamic reference point, structural frame (in)


def trimmed_aircraft(scn: Scenario, geom: CarrierGeometry, station: Station, store_mass: MassProperties,
                     loadout=(), trim_start=None) -> Aircraft:
    """The aircraft with the scenario's properties, trimmed (from ``trim_start``, a TrimStart,
    when given); with two-way coupling it carries the store's weight at the carriage point; it
    carries the ``loadout``'s stores (release/carried.CarriedStore) in any coupling."""

    def before_trim(pa):
        # geometry.toml's reference point is the aircraft's aerodynamic reference point.
        ref_in = np.array([pa["metrics/aero-rp-x-in"], pa["metrics/aero-rp-y-in"], pa["metrics/aero-rp-z-in"]])
        # Hung by its lugs: a CG the store flies with off its nominal one (a dispersed CG) moves
        # the CG against the rack, not the store's structure.
        pose = store_carriage(station, scn.store_model, scn.source or scn.name, store_mass.cg_x_in)
        carriage_in = ref_in + (np.array(pose.cg_ft) - np.array(geom.cg_ft)) * IN_PER_FT
        if loadout:
            set_point_masses(pa, list(loadout), geom, ref_in)
        set_properties(scn, pa, scn.aircraft_properties, "aircraft_properties")
        if scn.coupling == Coupling.TWO_WAY:
            # The store is part of the aircraft until release: its weight at the carriage point.
            set_carried_store(pa, store_mass.weight_lbf, carriage_in)
        return carriage_in, ref_in

    fdm, trim, (carriage_in, ref_in) = setup_aircraft(scn, before_trim, trim_start)
    return Aircraft(fdm, Props(fdm), trim, carriage_in, ref_in)


def set_carried_store(props: Props, weight_lbf: float, location_in) -> None:
    """The carried store as the aircraft's point mass 0 (weight 0: released)."""
    props["inertia/pointmass-weight-lbs[0]"] = weight_lbf
    for axis, v in zip("XYZ", location_in):
        props[f"inertia/pointmass-location-{axis}-inches[0]"] = v
