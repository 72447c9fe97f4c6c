"""Creating JSBSim executives for the project's models, and guarded property access.

JSBSim silently creates a property on an unknown write (docs/DESIGN.md): every write the
project makes goes through ``Props`` so that a mistyped name is an error, not a new property.
"""

from __future__ import annotations

import contextlib
import os
import sys
import tempfile
from pathlib import Path

os.environ.setdefault("JSBSIM_DEBUG", "0")  # the debug level is process-wide; set before loading

import warnings  # noqa: E402

import jsbsim  # noqa: E402
import numpy as np  # noqa: E402

# jsbsim's Python binding returns its matrices (get_Tec2b, get_Tl2b) as numpy.matrix, which
# warns on every call; storesep converts them to ndarrays at once.
warnings.filterwarnings("ignore", message="the matrix subclass", category=PendingDeprecationWarning)

from storesep.errors import InputError  # noqa: E402
from storesep.frames import structural_in_to_body_ft  # noqa: E402
from storesep.models.library import model_dir  # noqa: E402

jsbsim.FGJSBBase().debug_lvl = 0


@contextlib.contextmanager
def jsbsim_messages():
    """What JSBSim prints to the C stdout meanwhile (warnings about a user's tables, load errors),
    kept off stdout, which is the command's own (its --json, its CSV). Yields a list that holds the
    messages' lines afterwards; the caller puts them into its error, or on stderr."""
    sys.stdout.flush()
    saved = os.dup(1)
    lines: list[str] = []
    with tempfile.TemporaryFile(mode="w+b") as sink:
        try:
            os.dup2(sink.fileno(), 1)
            yield lines
        finally:
            os.dup2(saved, 1)
            os.close(saved)
            sink.seek(0)
            lines += [ln.strip() for ln in sink.read().decode("utf-8", "replace").splitlines() if ln.strip()]


def new_fdm(model: str, root=None, dt_s: float | None = None, planet=None, systems_dir=None) -> jsbsim.FGFDMExec:
    """Load model ``model`` quietly: the folder of that name on the model search path
    (storesep/models/library.py), or, with ``root``, ``root/aircraft/<model>`` (JSBSim's own tree).

    ``planet`` is an optional planet XML path (e.g. a flat, non-rotating earth) loaded before
    the model; ``systems_dir`` a folder searched for the model's ``<system file=...>`` after the
    model's own Systems/ (the grid tables' cache, storesep/grid/cache.py).
    """
    if root is None:
        folder = model_dir(model)
        root = folder.parent
        aircraft_path = folder.parent
    else:
        root = Path(root)
        aircraft_path = root / "aircraft"
        folder = aircraft_path / model
    with jsbsim_messages() as said:
        fdm = jsbsim.FGFDMExec(str(root))
        fdm.set_debug_level(0)
        fdm.disable_output()
        fdm.set_aircraft_path(str(aircraft_path))
        if systems_dir is not None:
            fdm.set_systems_path(str(systems_dir))
        planet_ok = planet is None or fdm.load_planet(str(planet), False)
        model_ok = planet_ok and fdm.load_model(model)
    if not planet_ok:
        raise InputError(planet, "JSBSim could not load this planet file: " + "; ".join(said[-3:]))
    if not model_ok:
        raise InputError(folder, f"JSBSim could not load aircraft '{model}': " + "; ".join(said[-4:]))
    if said:  # warnings of a model that loaded: the user's to see, on stderr
        print("\n".join(said), file=sys.stderr)
    if dt_s is not None:
        fdm.set_dt(dt_s)
    return fdm


CANONICAL_IC = Path(__file__).with_name("canonical_ic.xml")


def canonical_ic(fdm: jsbsim.FGFDMExec) -> None:
    """Put the FDM's initial-condition object into one exact state, whatever it held before.

    JSBSim's ``ic/`` setters convert through the orientation and velocity the object holds (a new
    pitch angle keeps the body velocity, a new latitude the altitude), so the state they leave
    carries the round-off of every earlier setting: the same ``ic/`` values written after another
    history start a release a few ulps apart. A format-2 initialization file sets position,
    orientation, velocity and rates outright (JSBSim's FGInitialCondition::Load_v2); the two
    setters before it fix the flags that decide how later latitude and altitude writes are read.
    """
    fdm["ic/lat-gc-deg"] = 0.0
    fdm["ic/h-sl-ft"] = 0.0
    fdm["ic/targetNlf"] = 1.0
    if not fdm.get_ic().load(str(CANONICAL_IC), False):
        raise RuntimeError(f"JSBSim refused the initial-condition file {CANONICAL_IC}")


class Props:
    """Cached property nodes of one FDM; reading or writing an unknown name raises KeyError."""

    def __init__(self, fdm: jsbsim.FGFDMExec):
        self.fdm = fdm
        self._pm = fdm.get_property_manager()
        self._nodes: dict[str, object] = {}

    def node(self, name: str):
        n = self._nodes.get(name)
        if n is None:
            if not self._pm.hasNode(name):
                raise KeyError(f"JSBSim property '{name}' does not exist in model "
                               f"'{self.fdm.get_model_name()}'")
            n = self._pm.get_node(name)
            self._nodes[name] = n
        return n

    def __getitem__(self, name: str) -> float:
        return self.node(name).get_double_value()

    def __setitem__(self, name: str, value: float) -> None:
        self.node(name).set_double_value(float(value))

    def has(self, name: str) -> bool:
        return name in self._nodes or self._pm.hasNode(name)


def cg_in(props: Props) -> np.ndarray:
    """The model's current CG, structural frame (in)."""
    return np.array([props["inertia/cg-x-in"], props["inertia/cg-y-in"], props["inertia/cg-z-in"]])


def body_offset_ft(props: Props, point_in) -> np.ndarray:
    """Body-axis vector (ft) from the model's current CG to a structural-frame point (in)."""
    return structural_in_to_body_ft(np.asarray(point_in, float) - cg_in(props))
