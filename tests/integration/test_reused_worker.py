"""A long-lived worker (storesep.parallel.forking.stream_reusing, the Monte Carlo's) flies a
release bit for bit as a child forked for it alone does, whatever it flew before: its models go
back as loaded after each release (storesep.parallel.pristine.give_back) and each release makes
their initial condition canonical (storesep.models.fdm.canonical_ic). Flown here for the shipped
configurations and the carrier's modes, each case after other cases of its own models."""

import math

import pytest

from storesep.parallel import forking, pristine, runner
from storesep.paths import SCRIPTS_DIR
from storesep.release.scenario import read_scenario

pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(not pristine.fork_available(), reason="long-lived workers are forked (Linux)")]

SCRIPTS = ("examples/cruise_release.xml", "examples/pullup_weak_ejector.xml", "examples/release_next_to_loaded.xml",
           "examples/missile_rail_launch.xml", "examples/missile_eject_ignite.xml",
           "seed/seed_pullup_m090_h20k_nz7.xml", "seed/seed_turn_m080_h10k_phi75.xml")


def _cases():
    cases = [read_scenario(SCRIPTS_DIR / p).with_(run_time_s=1.0) for p in SCRIPTS]
    cruise = cases[0]
    cases += [cruise.with_(name="prescribed", carrier="prescribed"), cruise.with_(name="open", carrier="open"),
              cruise.with_(name="seed_coupling", coupling="seed", store_rates="none"),
              cruise.with_(name="mk82", store_model="mk82"),
              cruise.with_(name="mk82_sta3", store_model="mk82", station="3")]
    return cases


def _fly(scn) -> dict:
    from storesep.release.coupler import run_release

    return run_release(scn, history_every_s=None).outcome.row()


def _same(a, b) -> bool:
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


def test_a_reused_worker_flies_every_case_as_a_fresh_fork():
    from storesep.release.bodies import configuration_key

    cases = _cases()
    runner.prepare_fork(runner.configurations(cases))
    fresh = {scn.name: row for scn, row in zip(cases, [forking.run(_fly, scn) for scn in cases])}
    # One worker, every case twice in another order: each flies on models other cases used.
    order = cases + cases[::-1]
    keyed = lambda scn: (scn.name, _pid(0)[1], _fly(scn))  # noqa: E731 - forked, never pickled
    refused = set()
    reused = list(forking.stream_reusing(keyed, order, 1, pristine.give_back, key=configuration_key,
                                         refused=refused))
    assert len(reused) == len(order)
    for name, _, row in reused:
        differ = [k for k in row if not _same(row[k], fresh[name][k])]
        assert not differ, f"{name}: {differ[:6]} differ from a fresh fork's"
        assert row["verdict"] != "failed", (name, row.get("failure_reason"))
    # A lit motor's thrust survives JSBSim's reset (its thruster's force vector is not reset and a
    # rocket is not evaluated while the initial condition runs): measured, and flown fresh.
    lit = {configuration_key(c) for c in cases if c.name.startswith("missile")}
    assert refused <= lit, refused - lit
    kept = [pid for name, pid, _ in reused if not name.startswith("missile")]
    assert len(set(kept)) <= 4, "the other cases were not flown by reused workers"


def _pid(i):
    import os

    return i, os.getpid()


def test_a_worker_that_cannot_give_its_models_back_is_replaced():
    """The first job is flown twice (both given back), then reused; a give-back that fails
    ends its worker and another is forked; every result arrives."""
    calls = iter([True, True, False, True, True])
    got = list(forking.stream_reusing(_pid, range(4), 1, lambda: next(calls)))
    pids = [p for _, p in got]
    assert [i for i, _ in got] == [0, 1, 2, 3]
    assert pids[0] == pids[1] and pids[2] == pids[3] and pids[1] != pids[2]


_FLOWN = []


def _remembers(i):
    """A job whose result depends on what its process flew before."""
    import os

    _FLOWN.append(i)
    return len(_FLOWN), os.getpid()


def test_a_kind_of_job_that_does_not_fly_again_alike_gets_a_fork_each():
    refused = set()
    got = list(forking.stream_reusing(_remembers, range(4), 1, lambda: True, key=lambda i: "k", refused=refused))
    assert refused == {"k"}
    assert [n for n, _ in got] == [1, 1, 1, 1]  # each flown in a fresh fork (the first one's probe aside)
    assert len({p for _, p in got}) == 4


def test_a_worker_that_dies_is_a_lost_job_and_the_rest_go_on():
    def job(i):
        import os

        if i == 1:
            os._exit(3)
        return i

    got = list(forking.stream_reusing(job, range(4), 1, lambda: True, lost=lambda i, why: (i, why)))
    assert got[0] == 0 and got[2:] == [2, 3]
    assert got[1][0] == 1 and "exit status 3" in got[1][1]


def test_a_job_that_raises_is_reported_and_the_worker_goes_on():
    def job(i):
        if i == 2:
            raise ValueError("no such case")
        return i

    got = list(forking.stream_reusing(job, range(4), 2, lambda: True, lost=lambda i, why: ("lost", i, why)))
    assert sorted(g for g in got if isinstance(g, int)) == [0, 1, 3]
    lost = [g for g in got if isinstance(g, tuple)]
    assert lost == [("lost", 2, "worker error: ValueError: no such case")]


def test_every_worker_ends_when_the_jobs_do_in_any_order():
    """Workers forked later do not hold earlier workers' job pipes open: the stream ends (each
    worker sees its pipe close) whichever worker is idle first."""
    import signal

    def job(i):
        import time

        time.sleep(0.05 if i % 2 else 0.0)
        return i

    def hung(signum, frame):
        raise TimeoutError("a worker never saw its jobs pipe close")

    before = signal.signal(signal.SIGALRM, hung)
    signal.alarm(20)
    try:
        for workers in (2, 3):
            assert sorted(forking.stream_reusing(job, range(7), workers, lambda: True)) == list(range(7))
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, before)
