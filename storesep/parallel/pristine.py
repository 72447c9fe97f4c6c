"""Pristine models by fork: load each JSBSim model once, then fly every case in a fresh
process forked from the loader, so that every case starts from the same untouched FDM.

Loading the store is slow (its generated grid tables are a large XML file). A forked child's
FDM *is* the parent's untouched one, so results are bit-identical for any number of workers, at
the cost of a fork per case. ``preload`` hands the models to the release layer
(storesep.release.bodies.take_loaded_models_from), which does not import this one.

A long-lived worker (storesep.parallel.forking.stream_reusing) instead gives its models back
after each case (``give_back``): JSBSim's models reset without running their initial condition,
every writable property put back to the value it had when loaded, and the case's own start made
canonical by the release (storesep.models.fdm.canonical_ic). What else a flight leaves inside
JSBSim no property shows; tests/integration/test_reused_worker.py flies releases both ways and
requires identical rows. A model whose flight created a property it did not have when loaded
cannot be put back: ``give_back`` says so and the worker is replaced by a fresh fork.
"""

from __future__ import annotations

import os
import sys

_PRISTINE: dict[str, tuple] = {}
_OWNER_PID = None
# Models handed out in a forked child, kept referenced until the child ends: a child leaves by
# os._exit (storesep/parallel/forking.py), so nothing needs them freed, and tearing down the two
# FDMs when the release lets go of them would cost a few per cent of a Monte Carlo release.
_TAKEN: list = []
# Every writable property's node and value as loaded, per key: what give_back puts back.
_AS_LOADED: dict[tuple, tuple] = {}
# JSBSim's ResetToInitialConditions mode flag: reset the models without running the IC.
_DONT_EXECUTE_RUN_IC = 0x2


def fork_available() -> bool:
    return sys.platform.startswith("linux")


def preload(aircraft=(), stores=()) -> None:
    """Load models in this process, to be taken (once each) by forked children: ``aircraft`` model
    names, ``stores`` (store name, grid tables folder) pairs (storesep.release.bodies.store_tables)."""
    global _OWNER_PID
    from storesep.models.fdm import Props, new_fdm
    from storesep.models.library import model_dir
    from storesep.models.store import load_store

    for m in aircraft:
        key = ("aircraft", str(model_dir(m)))
        if key not in _PRISTINE:
            fdm = new_fdm(m)
            _PRISTINE[key] = (fdm, Props(fdm))
            _AS_LOADED[key] = as_loaded(fdm)
    for m, tables in stores:
        key = ("store", store_key(m, tables))
        if key not in _PRISTINE:
            _PRISTINE[key] = load_store(m, tables_dir=tables)
            _AS_LOADED[key] = as_loaded(_PRISTINE[key][0])
    _OWNER_PID = os.getpid()
    from storesep.release.bodies import take_loaded_models_from

    take_loaded_models_from(take_model)  # the releases of the forked children take them


def store_key(model: str, tables) -> tuple:
    """``take``'s key of a store: its folder and the folder of the grid tables it flies."""
    from storesep.models.library import model_dir

    return str(model_dir(model)), str(tables)


def take_model(kind: str, model: str, tables=None):
    """``take`` by the model's name (and, for a store, its grid tables folder): how a release
    asks for its aircraft and store (storesep.release.bodies.take_loaded_models_from)."""
    from storesep.models.library import model_dir

    return take(kind, store_key(model, tables) if kind == "store" else str(model_dir(model)))


def holds(kind: str, model) -> bool:
    """Whether this process loaded that model to hand to its children (``take``'s key)."""
    return _OWNER_PID == os.getpid() and (kind, model) in _PRISTINE


def in_child(func, arg):
    """``func(arg)`` in a child forked from this process, where ``take`` hands out the pristine
    models: reading a loaded model without touching this process's copy or loading another."""
    from storesep.parallel import forking

    return forking.run(func, arg)


def take(kind: str, model):
    """A pristine (fdm, props) in a forked child, or None (then the caller loads one); ``model``:
    the key preload gave it (the model's folder; for a store, with its tables' folder)."""
    if _OWNER_PID is None or os.getpid() == _OWNER_PID:
        return None  # never hand the loader's own copy out: it must stay untouched
    got = _PRISTINE.pop((kind, model), None)
    if got is not None:
        _TAKEN.append(((kind, model), got))
    return got


def as_loaded(fdm) -> tuple:
    """(catalog size, nodes, values): how many properties a just-loaded FDM has, and the node
    and value of each writable one (JSBSim's catalog marks each entry "(RW)" or "(R)") but the
    initial condition's: ``ic/`` values are views of one state that each write converts (they do
    not read back what was written), and a release makes that state canonical before it uses it
    (storesep.models.fdm.canonical_ic)."""
    catalog = fdm.get_property_catalog()
    pm = fdm.get_property_manager()
    names = [e.rsplit(" (", 1) for e in catalog]
    nodes = tuple(pm.get_node(name) for name, flags in names if "W" in flags and not name.startswith("ic/"))
    return len(catalog), nodes, tuple(n.get_double_value() for n in nodes)


def _same(now: float, loaded: float) -> bool:
    return now == loaded or (now != now and loaded != loaded)  # NaN as loaded is NaN again


def _put_back(fdm, loaded: tuple) -> bool:
    """The FDM's models reset and its writable properties as loaded; False when its flight made
    a property it did not have when loaded (nothing can take that back)."""
    n_catalog, nodes, values = loaded
    if len(fdm.get_property_catalog()) != n_catalog:
        return False
    fdm.reset_to_initial_conditions(_DONT_EXECUTE_RUN_IC)
    for node, v in zip(nodes, values):
        if not _same(node.get_double_value(), v):
            node.set_double_value(v)
    return all(_same(node.get_double_value(), v) for node, v in zip(nodes, values))


def give_back() -> bool:
    """After a case in a long-lived worker: every model the case took, put back as loaded and
    offered again by ``take``. False when one cannot be (the worker must then be replaced)."""
    ok = True
    while _TAKEN:
        key, (fdm, props) = _TAKEN.pop()
        if ok and key in _AS_LOADED and _put_back(fdm, _AS_LOADED[key]):
            _PRISTINE[key] = (fdm, props)
        else:
            ok = False
    return ok
