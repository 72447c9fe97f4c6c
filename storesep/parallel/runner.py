"""Running many independent releases: each in a child forked from this process, which holds
pristine models (storesep/parallel/pristine.py, storesep/parallel/forking.py: bit-identical results for any worker
count), or through an executor (storesep/parallel/distributed.py: a dask.distributed cluster)."""

from __future__ import annotations

import multiprocessing as mp
from contextlib import contextmanager

from storesep.parallel import forking
from storesep.parallel import pristine

# Modules a release imports lazily: imported here, before the forks, so that no child pays for
# them (~40 ms a release, as much as a third of one).
WARM_IMPORTS = ("storesep.release.coupler", "storesep.studies.sweep", "storesep.models.cg", "fcl",
                "storesep.clearance.minima", "storesep.release.outputs")


def warm_up() -> None:
    import importlib

    for name in WARM_IMPORTS:
        importlib.import_module(name)


def prepare_fork() -> None:
    """Make this process the parent of forked releases: imports done, pristine models loaded."""
    from storesep.io import tomlfile
    from storesep.paths import AIRCRAFT_DIR
    from storesep.trimming.matrix import model_hash

    warm_up()
    pristine.preload(aircraft={"f16"}, stores={"eglin_store"})
    for model in ("f16", "eglin_store"):
        model_hash(model)  # the hash each release's summary stamps, of the models just loaded
    # What every release of these models parses (geometry and clearance), parsed once here.
    tomlfile.preload([AIRCRAFT_DIR / "f16" / "geometry.toml", AIRCRAFT_DIR / "f16" / "clearance.toml",
                      AIRCRAFT_DIR / "eglin_store" / "clearance.toml"])


@contextmanager
def stream(func, jobs, workers: int = 1, executor=None):
    """Yields an iterator of ``func(job)`` over ``jobs``, in completion order (results that must
    be matched to their jobs carry a key). ``executor(jobs, func)``, when given, runs them
    instead (e.g. on a Dask cluster)."""
    pool = None
    try:
        if executor is not None:
            yield executor(jobs, func)  # completion order: callers key their results
        elif pristine.fork_available():
            prepare_fork()
            gen = forking.stream(func, jobs, workers)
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
