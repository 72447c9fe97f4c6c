"""Running many independent releases: each in a child forked from this process, which holds
pristine models (storesep/parallel/pristine.py, storesep/parallel/forking.py: bit-identical results for any worker
count), or through an executor (storesep/parallel/distributed.py: a dask.distributed cluster)."""

from __future__ import annotations

import multiprocessing as mp
import os
from contextlib import contextmanager

from storesep.inherited import keep
from storesep.parallel import forking
from storesep.parallel import pristine

# Modules a release imports lazily: imported here, before the forks, so that no child pays for
# them (their import costs a good part of a release).
WARM_IMPORTS = ("storesep.release.coupler", "storesep.models.cg", "fcl", "storesep.clearance.minima",
                "storesep.release.outputs", "storesep.plots.case")


# (pid, carriers, stores) of the last prepare_fork in this process: what it need not do again.
_PREPARED = None


def warm_up() -> None:
    import importlib

    for name in WARM_IMPORTS:
        importlib.import_module(name)


def configurations(scenarios) -> tuple[set, set]:
    """The models a set of scenarios flies, as ``prepare_fork`` takes them: carrier names and
    (store name, grid tables folder) pairs. Scenarios of one configuration cost one lookup, here
    and not in the children forked afterwards."""
    from storesep.release.bodies import configuration_key, flies_far_field, store_tables

    aircraft, stores, seen = set(), set(), {}
    for scn in scenarios:
        key = configuration_key(scn)
        if key not in seen:
            seen[key] = store_tables(scn)
            keep("tables", key, seen[key])  # for the children: found once here
            keep("far_field", key, flies_far_field(scn))
            aircraft.add(scn.aircraft)
            stores.add((scn.store_model, str(seen[key])))
    return aircraft, stores


def default_configuration() -> tuple[set, set]:
    """The defaults table's carrier and store at its default station."""
    from storesep import defaults
    from storesep.grid.configuration import default_store_tables

    return {defaults.CARRIER}, {(defaults.STORE, str(default_store_tables(defaults.STORE)))}


def prepare_fork(models=None) -> None:
    """Make this process the parent of forked releases: imports done, pristine models loaded.
    ``models``: (carrier names, (store, tables folder) pairs), see ``configurations``; default the
    defaults table's configuration. A case of another configuration loads its own models."""
    from storesep.io import tomlfile
    from storesep.models.content_hash import model_sha256
    from storesep.clearance.boxes import keep_shapes
    from storesep.clearance.model import load_clearance
    from storesep.models.carriage import store_lugs
    from storesep.models.geometry import keep_for_children, load_geometry
    from storesep.models.library import model_dir

    global _PREPARED
    aircraft, stores = models if models is not None else default_configuration()
    done = (os.getpid(), frozenset(aircraft), frozenset(stores))
    if done == _PREPARED:  # a study that read its nominal values from these models first
        return
    warm_up()
    pristine.preload(aircraft=sorted(aircraft), stores=sorted(stores))
    names = sorted(aircraft | {s for s, _ in stores})
    for model in names:
        model_sha256(model)  # what each release's summary and fingerprint stamp, hashed once here
    # What every release of these models parses (geometry, clearance, loadout kinds), parsed once here.
    files = [model_dir(m) / f for m in sorted(aircraft) for f in ("geometry.toml", "clearance.toml", "loadout.toml")]
    tomlfile.preload([p for p in files + [model_dir(s) / "clearance.toml" for s, _ in stores] if p.is_file()])
    for m in sorted(aircraft):  # and the geometry read from it, which every release reads too
        if (model_dir(m) / "geometry.toml").is_file():
            keep_for_children(model_dir(m) / "geometry.toml")
    for s in sorted({s for s, _ in stores}):  # and each store's lugs (its XML parsed: the carriage pose)
        store_lugs(s)
    for m in sorted(aircraft):  # and the FCL shapes of the boxes every release of a pair checks
        if (model_dir(m) / "clearance.toml").is_file() and (model_dir(m) / "geometry.toml").is_file():
            geom = load_geometry(model_dir(m) / "geometry.toml")
            for s in sorted({s for s, _ in stores}):
                if (model_dir(s) / "clearance.toml").is_file():
                    cfg = load_clearance(m, s, store_lugs(s).cg_in[0], geom)
                    keep_shapes(cfg.parts + cfg.store_boxes)
    _PREPARED = done


@contextmanager
def stream(func, jobs, workers: int = 1, executor=None, models=None, lost=None, reuse_key=None):
    """Yields an iterator of ``func(job)`` over ``jobs``, in completion order (results that must
    be matched to their jobs carry a key). ``executor(jobs, func)``, when given, runs them
    instead (e.g. on a Dask cluster). ``models``: what the forked children fly (prepare_fork).
    ``lost(job, reason)``: the result of a job whose process died or raised, so that one job's
    death is that job's result and the others go on (forking.stream). ``reuse_key``, when given: the
    jobs run in long-lived forked workers that give their models back after each, a kind of job
    (``reuse_key(job)``, e.g. its configuration) reused once measured to fly again bit for bit
    (forking.stream_reusing, pristine.give_back); for jobs that leave nothing else behind (a
    release without figures)."""
    pool = None
    try:
        if executor is not None:
            # completion order: callers key their results
            yield executor(jobs, func) if lost is None else executor(jobs, func, lost=lost)
        elif pristine.fork_available():
            prepare_fork(models)
            if reuse_key is not None:
                gen = forking.stream_reusing(func, jobs, workers, pristine.give_back, lost=lost, key=reuse_key)
            else:
                gen = forking.stream(func, jobs, workers, lost=lost)
            try:
                yield gen
            finally:
                gen.close()
        elif workers <= 1:
            yield map(func, jobs)
        else:
            pool = mp.get_context("spawn").Pool(workers)
            yield pool.imap_unordered(func, jobs)
    finally:
        if pool is not None:
            pool.terminate()
            pool.join()
