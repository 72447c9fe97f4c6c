"""Scenario files: JSBSim scripts that also carry the release.

A scenario is a plain JSBSim script (plain JSBSim runs it for the aircraft alone: trim, then
fly) with one extra element that JSBSim ignores::

    <runscript name="...">
      <use aircraft="f16" initialize="init_m080_h10k"/>     <!-- init_m080_h10k.xml beside this file,
                                                               else in the aircraft's folder -->
      <storesep version="1">
        <store model="eglin_store" station="7"/>             <!-- grid="DIR": a grid database folder
                                                               (default: the station's own) -->
        <release time_s="0.0"/>                              <!-- after the trim, s -->
        <ejectors fwd_lbf="2400" aft_lbf="9600" cutoff="cg"/> <!-- optional: override the store XML -->
        <options store_rates="aircraft" coupling="two-way" carrier="fcs"/>  <!-- "none" / "seed": the seed's
                                         simplifications; carrier "fcs" / "prescribed" / "open";
                                         release_compensation="true": the FCS's feed-forward -->
        <criteria separation_distance_ft="32.8"/>
      </storesep>
      <run start="0.0" end="3.0" dt="0.0016666666666666667">
        <event name="trim">
          <condition> simulation/sim-time-sec ge 0.0 </condition>
          <set name="ic/phi-deg" value="45.0"/>
          <set name="simulation/do_simple_trim" value="5"/>
        </event>
      </run>
    </runscript>

The trim event says the manoeuvre the way JSBSim does (do_simple_trim 1 with ic/gamma-deg for
level flight, climbs and descents, 3 with ic/targetNlf for pull-ups, 5 with ic/phi-deg for
coordinated turns); the initialisation file gives Mach (or true airspeed) and altitude.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import MISSING, dataclass, field, fields, replace
from pathlib import Path
from types import MappingProxyType

from storesep.errors import InputError
from storesep.io.inputs import input_file
from storesep.models import data_ranges
from storesep.models.library import model_dir
from storesep.release import case_schema
from storesep.release.modes import Carrier, Coupling
# Re-exported for the modules that name them here: the choices, the criteria and <storesep>'s schema.
from storesep.release.case_schema import (COUPLINGS, CRITERIA_FLOATS, CUTOFFS, MANEUVER_TABLE, MANEUVERS,  # noqa: F401
                                          SEPARATION_DISTANCE_FT, STORE_RATES, STORESEP_SCHEMA, TRIM_KEYS,
                                          check_value, from_text, given_trim_keys, maneuver_of, maneuver_problem,
                                          trim_fields, unknown_field)
from storesep.trimming.solve import TrimCondition
from storesep.units import FPS_PER_KT, FT_PER_M

SCENARIO_VERSION = "1"
TRIM_FIELDS = tuple(f.name for f in fields(TrimCondition) if f.name != "name")
# The Scenario fields that are case fields too: checked by case_schema.check_value, as every
# front end's values are.
_CASE_FIELDS = ("name", "maneuver", "station", "run_time_s", "dt_s", "cutoff", "store_rates", "release_time_s",
                "coupling", "carrier", "release_compensation", "separation_distance_ft", *CRITERIA_FLOATS,
                "part_factors", "loadout", "aircraft", "store_model", "grid", "launch", "detent_force_lbf",
                "rail_friction")
_D = {f.name: f.default for f in case_schema.FIELDS}


@dataclass(frozen=True)
class Scenario:
    """One release to fly: the aircraft and its trim condition, the store and its station, the
    ejector, the run's times and the criteria; frozen (``with_(...)`` gives a checked copy).

    ``name``; ``source`` the file it was read from ("" when built in Python); ``aircraft`` and
    ``store_model`` model names under aircraft/; ``trim`` the TrimCondition (``mach`` or
    ``vt_fps`` ft/s, ``altitude_ft`` ft above sea level, ``gamma_deg`` deg, ``nz`` g, ``phi_deg``
    deg); ``maneuver`` level/climb/descent/pullup/turn; ``station``; ``release_time_s`` s after
    the trim, ``run_time_s`` s after the release, ``dt_s`` s the step; ``ejector_force_lbf``
    per-foot overrides (lbf); ``cutoff``, ``store_rates``, ``coupling``, ``carrier``,
    ``release_compensation`` (see the comments below); ``separation_distance_ft`` ft; the
    criteria: ``criteria_window_ft`` ft, ``max_theta/psi_rel_deg`` deg,
    ``max_p/q/r_rel_rad_s`` rad/s, ``min_miss_margin_ft`` ft, ``min_launcher_clearance_ft`` ft
    (rail launches), the safety factors (ratios);
    ``loadout`` the other stores carried, "station=kind,..."."""

    name: str
    source: str
    aircraft: str
    trim: TrimCondition
    maneuver: str
    store_model: str = _D["store_model"]
    station: str = _D["station"]
    # The grid database folder the store flies (absolute); "": the station's default
    # (storesep.grid.configuration.choose_grid).
    grid: str = _D["grid"]
    release_time_s: float = _D["release_time_s"]
    run_time_s: float = _D["run_time_s"]  # after release
    dt_s: float = _D["dt_s"]
    ejector_force_lbf: dict = field(default_factory=dict)  # per-foot overrides (lbf), else the store's
    cutoff: str = _D["cutoff"]
    store_rates: str = _D["store_rates"]  # "aircraft": store starts with the aircraft's rates; "none": seed
    separation_distance_ft: float = _D["separation_distance_ft"]
    # "two-way": the store is a point mass of the aircraft in the trim, removed at release, and
    # the ejectors push the aircraft back; "seed": the store is absent from the trim and the
    # aircraft is unchanged at release (the seed's choice).
    coupling: str = _D["coupling"]
    # What flies the aircraft after the release (release/carrier.py): "fcs" its flight-control
    # system, "prescribed" its trimmed motion, "open" the trim's controls.
    carrier: str = _D["carrier"]
    # With the FCS carrier: feed-forward of the release's known roll moment and mass step,
    # started before the release (release/compensation.py); off, the FCS is feedback only.
    release_compensation: bool = _D["release_compensation"]
    # The criteria (release/criteria.py, where the defaults are justified; their units and
    # ranges in release/case_schema.py, where every default is): the attitude and
    # rate limits hold while the store's CG is within criteria_window_ft of its carriage point;
    # the safety factors multiply the clearance model's ([safety] in clearance.toml): all
    # parts, the store's boxes, and per part ("name=factor,prefix*=factor").
    criteria_window_ft: float = _D["criteria_window_ft"]
    max_theta_rel_deg: float = _D["max_theta_rel_deg"]
    max_psi_rel_deg: float = _D["max_psi_rel_deg"]
    max_p_rel_rad_s: float = _D["max_p_rel_rad_s"]
    max_q_rel_rad_s: float = _D["max_q_rel_rad_s"]
    max_r_rel_rad_s: float = _D["max_r_rel_rad_s"]
    min_miss_margin_ft: float = _D["min_miss_margin_ft"]
    min_launcher_clearance_ft: float = _D["min_launcher_clearance_ft"]  # rail launches only
    part_factor: float = _D["part_factor"]
    store_factor: float = _D["store_factor"]
    part_factors: str = _D["part_factors"]
    # Other stores carried at release, "station=kind,..." (models/loadout.py).
    loadout: str = _D["loadout"]
    # The store's motor lights this long after the release (s; None: it does not light).
    ignition_delay_s: float | None = None
    # A rail launch (release/rail_launch.py): the rail's length (ft), the detent (lbf), friction.
    launch: str = _D["launch"]
    rail_length_ft: float | None = None
    detent_force_lbf: float = _D["detent_force_lbf"]
    rail_friction: float = _D["rail_friction"]
    # JSBSim property overrides (name -> value) of the store / aircraft models for this case
    # (dispersions, what-ifs): applied after loading, before the trim and the release.
    store_properties: dict = field(default_factory=dict)
    aircraft_properties: dict = field(default_factory=dict)

    def __post_init__(self):
        # A Scenario built in Python (the API, dataclasses.replace) gets the readers' checks: the
        # case fields' own (case_schema.check_value, in the same words), the manoeuvre against
        # the trim condition, and the fields only a Scenario has.
        src = self.source or self.name
        for name in _CASE_FIELDS:
            check_value(src, "", name, getattr(self, name), front="scenario")
        for name in ("ignition_delay_s", "rail_length_ft"):
            if getattr(self, name) is not None:
                check_value(src, "", name, getattr(self, name), front="scenario")
        if (self.launch == "rail") != (self.rail_length_ft is not None):
            raise InputError(src, "rail_length_ft: expected with launch 'rail' only" if self.launch != "rail"
                             else "launch 'rail': expected rail_length_ft too")
        if self.launch == "rail" and self.ejector_force_lbf:
            given = ", ".join(f"ejector_{foot}_lbf" for foot in sorted(self.ejector_force_lbf))
            raise InputError(src, f"{given} with launch 'rail': a rail launch has no ejector push (leave them out)")
        if self.launch == "rail" and self.ignition_delay_s is not None:
            raise InputError(src, f"ignition_delay_s = {self.ignition_delay_s:g} with launch 'rail': a rail-launched "
                                  "motor lights at the launch (leave ignition_delay_s out)")
        if self.release_compensation and (self.carrier != Carrier.FCS or self.coupling != Coupling.TWO_WAY):
            raise InputError(src, f"release_compensation with carrier '{self.carrier}' and "
                                  f"coupling '{self.coupling}': expected carrier 'fcs' and "
                                  "coupling 'two-way' (the FCS flies it, on the aircraft "
                                  "that feels the release)")
        if not isinstance(self.trim, TrimCondition):
            raise InputError(src, f"trim = {self.trim!r}: expected a TrimCondition")
        try:
            self.trim.validate()
        except InputError as exc:
            raise InputError(src, exc.problem) from None
        t = self.trim
        wrong = maneuver_problem(self.maneuver, **given_trim_keys(self.maneuver, t.gamma_deg, t.nz, t.phi_deg))
        if wrong:
            raise InputError(src, wrong)
        for name in ("ejector_force_lbf", "store_properties", "aircraft_properties"):
            # The ejector forces' finiteness and range are data_ranges.release_problems' below.
            value, finite = getattr(self, name), (lambda v: True) if name == "ejector_force_lbf" else math.isfinite
            if not (isinstance(value, dict) and all(isinstance(k, str) and isinstance(v, (int, float))
                                                    and not isinstance(v, bool) and finite(v)
                                                    for k, v in value.items())):
                raise InputError(src, f"{name} = {value!r}: expected a mapping of names to finite numbers")
        if set(self.ejector_force_lbf) - {"fwd", "aft"}:
            raise InputError(src, f"ejector_force_lbf {sorted(self.ejector_force_lbf)}: "
                                  "expected the feet 'fwd' and 'aft'")
        bad = data_ranges.release_problems(self.dt_s, self.ejector_force_lbf)
        if bad:
            raise InputError(src, bad[0])

    def with_(self, **kw) -> "Scenario":
        """A copy with fields changed, checked as the readers check: the Scenario's own, and the
        trim condition's by name (``mach``, ``vt_fps`` ft/s, ``altitude_ft`` ft, ``gamma_deg``
        deg, ``nz`` g, ``phi_deg`` deg, ``xcg_cbar``), e.g. ``with_(maneuver="pullup", nz=4)``."""
        for k in kw:
            if k not in _WITH_NAMES:
                raise InputError(self.source or self.name, unknown_field(k, _WITH_NAMES))
        trim_kw = {k: kw.pop(k) for k in list(kw) if k in TRIM_FIELDS}
        if trim_kw:
            if "trim" in kw:
                raise TypeError("give either trim= or the trim condition's fields, not both")
            kw["trim"] = replace(self.trim, **trim_kw)
        return replace(self, **kw)


_WITH_NAMES = (*(f.name for f in fields(Scenario)), *TRIM_FIELDS)  # what with_ takes
# The release defaults (field -> value) a Scenario gets where nothing says: release/case_schema.py's.
DEFAULTS = MappingProxyType({f.name: f.default for f in fields(Scenario) if f.default is not MISSING})


def scenario_from_case(case: dict, source: str = "", vt_fps: float | None = None) -> Scenario:
    """The Scenario of a case: the fields of release/case_schema.py (each already checked by
    case_schema.check_value; a missing one takes its default), built the one way every front end
    builds it (scenario script, matrix TOML, API, Monte Carlo base). ``vt_fps`` (ft/s): a true
    airspeed in place of Mach (a scenario script's initialisation file may give one).
    ``source``: the file the case came from (the Scenario's ``source``; "" is ``case NAME``).
    InputError naming ``source`` (else the case's name) when the case cannot be flown as given:
    its trim keys contradict its manoeuvre, its condition is outside the models' data, or its
    carrier lacks the station or a grid database."""
    d = case_schema.DEFAULTS | {k: v for k, v in case.items() if v is not None}
    for key in ("aircraft", "store_model"):  # "" (an empty results cell read back) is the default model
        d[key] = d[key] or case_schema.DEFAULTS[key]
    d["station"] = str(d["station"])
    name = d["name"]
    src = source or name
    trim_keys = {k: d.get(k) for k in TRIM_KEYS}
    wrong = maneuver_problem(d["maneuver"], **trim_keys)
    if wrong:
        raise InputError(src, wrong)
    cond = TrimCondition(mach=None if vt_fps is not None else d["mach"], vt_fps=vt_fps, altitude_ft=d["altitude_ft"],
                         name=name, **trim_fields(d["maneuver"], **trim_keys))
    try:
        cond.validate()
    except InputError as exc:
        raise InputError(src, exc.problem) from None
    for key in ("aircraft", "store_model"):
        try:
            model_dir(d[key], src)
        except InputError as exc:
            raise InputError(src, f"{key} '{d[key]}': {exc.problem}") from None
    station, grid = d["station"], d["grid"]
    check_grid(src, d["aircraft"], station, d["store_model"], grid, f"grid '{grid}'" if grid else f"station '{station}'")
    forces = {f: d[f"ejector_{f}_lbf"] for f in ("fwd", "aft") if d.get(f"ejector_{f}_lbf") is not None}
    return Scenario(name=name, source=source or f"case {name}", trim=cond, ejector_force_lbf=forces,
                    ignition_delay_s=d.get("ignition_delay_s"), rail_length_ft=d.get("rail_length_ft"),
                    **{k: d[k] for k in _CASE_FIELDS if k in d and k != "name"})


def _float(src, elem, attr, default=None):
    """A number attribute outside the case fields (<run start/end>, a <set value>)."""
    raw = elem.get(attr) if elem is not None else None
    if raw is None:
        if default is None:
            raise InputError(src, f"<{elem.tag if elem is not None else '?'}> needs attribute '{attr}'")
        return default
    try:
        return float(raw)
    except ValueError:
        raise InputError(src, f"<{elem.tag} {attr}='{raw}'>: expected a number") from None


def _unit_value(src, elem, name, units):
    node = elem.find(name)
    if node is None:
        return None
    try:
        v = float(node.text)
    except (TypeError, ValueError):
        raise InputError(src, f"<{name}>: '{(node.text or '').strip()}' is not a number") from None
    unit = node.get("unit", next(iter(units)))
    if unit not in units:
        raise InputError(src, f"<{name} unit='{unit}'>: expected one of {', '.join(units)}")
    return v * units[unit]


def _parse_xml(path: Path):
    input_file(path, "scenario XML file")
    try:
        return ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise InputError(path, f"malformed XML ({exc})") from None


def read_initialize(aircraft: str, name: str, src) -> dict:
    """The initialisation file ``<name>.xml``: beside the scenario ``src`` first (a user's flight
    condition lives with the user's scenario), else in the aircraft's folder (as JSBSim looks)."""
    if not name or Path(name).name != name:
        raise InputError(src, f"<use initialize='{name}'>: expected a file name without a folder")
    candidates = [Path(src).parent / f"{name}.xml", model_dir(aircraft, src) / f"{name}.xml"]
    path = next((p for p in candidates if p.is_file()), None)
    if path is None:
        raise InputError(src, f"<use initialize='{name}'>: no file {candidates[0]} nor {candidates[1]}")
    root = _parse_xml(path)
    out = {
        "mach": _unit_value(path, root, "mach", {"": 1.0}),
        "vt_fps": _unit_value(path, root, "vt", {"FT/SEC": 1.0, "KTS": FPS_PER_KT}),
        "altitude_ft": _unit_value(path, root, "altitude", {"FT": 1.0, "M": FT_PER_M}),
        "gamma_deg": _unit_value(path, root, "gamma", {"DEG": 1.0}),
        "phi_deg": _unit_value(path, root, "phi", {"DEG": 1.0}),
    }
    if out["altitude_ft"] is None:
        raise InputError(path, "<altitude unit='FT'> is missing")
    if (out["mach"] is None) == (out["vt_fps"] is None):
        raise InputError(path, "give exactly one of <mach> and <vt unit='FT/SEC'>")
    return out


def read_scenario(path) -> Scenario:
    """A scenario script: the JSBSim part (aircraft, initial condition, trim event, run) and the
    <storesep> element (store, station, release, ejectors, options, loadout, criteria), read into
    the case fields of release/case_schema.py (each where ``Field.xml`` says) and built by
    :func:`scenario_from_case`, as a matrix's case is."""
    path = Path(path)
    root = _parse_xml(path)
    if root.tag != "runscript":
        raise InputError(path, f"root element <{root.tag}>, expected <runscript>")
    for tag in ("use", "run", "storesep"):
        if len(root.findall(tag)) > 1:
            raise InputError(path, f"<{tag}> appears twice: expected one")
    aircraft, init = _aircraft_and_init(path, root)
    run = root.find("run")
    if run is None:
        raise InputError(path, "<run> is missing")
    start = _float(path, run, "start", 0.0)
    end = _float(path, run, "end")
    if run.get("dt") is None:
        raise InputError(path, "<run> needs attribute 'dt'")
    ss = root.find("storesep")
    if ss is None:
        raise InputError(path, "<storesep> is missing: it names the store, the station and the release")
    _check_storesep_element(path, ss)
    given = root.get("name")
    case = {"name": check_value(path, "<runscript>" if given else "file name", "name", given or path.stem, "xml"),
            "aircraft": aircraft, "mach": init["mach"], "altitude_ft": init["altitude_ft"],
            "dt_s": check_value(path, "<run>", "dt_s", from_text("dt_s", run.get("dt")), "xml"),
            **_trim_keys(path, run, init), **_storesep_fields(path, ss)}
    release = case.get("release_time_s", DEFAULTS["release_time_s"])
    case["run_time_s"] = run_time = end - start - release
    if not run_time > 0:
        raise InputError(path, f"<run end='{end:g}'>: the run must end after the release at {start + release:g} s "
                               f"(run time after release {run_time:g} s)")
    if case.get("grid"):
        case["grid"] = str((path.parent / case["grid"]).resolve())  # relative to the scenario's folder
    return scenario_from_case(case, source=str(path), vt_fps=init["vt_fps"])


def _aircraft_and_init(path, root) -> tuple[str, dict]:
    """<use aircraft=... initialize=...>: the model's name and its initialisation file's fields."""
    use = root.find("use")
    if use is None or not use.get("aircraft"):
        raise InputError(path, "<use aircraft='...'> is missing")
    aircraft = use.get("aircraft")
    try:
        model_dir(aircraft, path)
    except InputError as exc:
        raise InputError(path, f"<use aircraft='{aircraft}'>: {exc.problem}") from None
    if not use.get("initialize"):
        raise InputError(path, "<use initialize='...'> is missing")
    return aircraft, read_initialize(aircraft, use.get("initialize"), path)


# The trim event's <set>s that give a trim key, and where the initialisation file gives it otherwise.
TRIM_SETS = {"gamma_deg": ("ic/gamma-deg", "gamma_deg"), "nz": ("ic/targetNlf", None),
              "phi_deg": ("ic/phi-deg", "phi_deg")}


def _trim_keys(path, run, init: dict) -> dict:
    """The manoeuvre and the trim keys the trim event's <set>s say, the way JSBSim reads them
    (do_simple_trim: 1 level flight, a climb or a descent by the sign of ic/gamma-deg; 3 a
    pull-up; 5 a turn). A flight-path angle or bank of 0 is JSBSim's "none" and says nothing for
    a manoeuvre that does not read it; any other value a manoeuvre does not read is refused, as
    a matrix's is (case_schema.maneuver_problem)."""
    sets = {}
    for ev in run.iter("event"):
        for s in ev.iter("set"):
            if s.get("name"):
                sets[s.get("name")] = _float(path, s, "value")
    mode = sets.get("simulation/do_simple_trim")
    if mode is None:
        raise InputError(path, "no trim event: a <set name='simulation/do_simple_trim'> is expected")
    keys = {}
    for key, (prop, init_key) in TRIM_SETS.items():
        value = sets.get(prop, init.get(init_key) if init_key else None)
        keys[key] = None if value is None else check_value(path, f"<set name='{prop}'>", key, value, "xml")
    mode = int(mode)
    maneuver = maneuver_of(mode, keys["gamma_deg"] or 0.0)
    if maneuver is None:
        raise InputError(path, f"do_simple_trim {mode}: expected 1 (level/climb/descent), 3 (pull-up) or 5 (turn)")
    reads = MANEUVER_TABLE[maneuver].reads
    keys = {k: (None if v == 0.0 and k != "nz" and k not in reads else v) for k, v in keys.items()}
    wrong = maneuver_problem(maneuver, **keys)
    if wrong:
        raise InputError(path, f"trim event (do_simple_trim {mode}): {wrong}")
    return {"maneuver": maneuver, **keys}


def _storesep_fields(path, ss) -> dict:
    """The case fields <storesep>'s children give (case_schema.Field.xml), each checked as every
    front end checks it; a field not given is left out (it takes its default)."""
    out = {}
    for f in case_schema.FIELDS:
        where = f.storesep_attribute
        elem = ss.find(where[0]) if where else None
        if elem is not None and elem.get(where[1]) is not None:
            out[f.name] = check_value(path, f"<{where[0]}>", f.name, from_text(f.name, elem.get(where[1])), "xml")
    return out


def check_grid(src, aircraft: str, station: str, store: str, grid: str, what: str) -> None:
    """InputError (naming ``src`` and ``what``) unless the carrier has the station and the case a
    grid database for it."""
    from storesep.grid.configuration import choose_grid

    try:
        choose_grid(aircraft, str(station), store, grid, src)
    except InputError as exc:
        said = exc.problem if exc.source == InputError(src, "").source else f"{exc.source}: {exc.problem}"
        said = said if said.startswith(f"{what}:") else f"{what}: {said}"
        raise InputError(src, said) from None


def _check_storesep_element(path, ss) -> None:
    """<storesep version="1"> with only the elements and attributes of STORESEP_SCHEMA."""
    extra = set(ss.attrib) - {"version"}
    if extra:
        raise InputError(path, f"<storesep {sorted(extra)[0]}=...>: unknown attribute (expected version)")
    if ss.get("version", SCENARIO_VERSION) != SCENARIO_VERSION:
        raise InputError(path, f"<storesep version='{ss.get('version')}'>: this storesep reads version {SCENARIO_VERSION}")
    seen = set()
    for child in ss:
        if child.tag in seen:
            raise InputError(path, f"<storesep><{child.tag}> appears twice: expected it at most once")
        seen.add(child.tag)
        if child.tag not in STORESEP_SCHEMA:
            raise InputError(path, f"<storesep><{child.tag}>: unknown element (expected one of "
                                   f"{', '.join(STORESEP_SCHEMA)})")
        bad = sorted(set(child.attrib) - set(STORESEP_SCHEMA[child.tag]))
        if bad:
            raise InputError(path, f"<{child.tag}>: {unknown_field(bad[0], STORESEP_SCHEMA[child.tag])}")
