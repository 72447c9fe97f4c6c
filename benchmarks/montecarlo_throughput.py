"""Monte Carlo throughput against the floor that its two JSBSim models set, both measured in one
run: releases per second on WORKERS local workers, on a sample of the shipped cruise Monte Carlo
(data/montecarlo/cruise_dispersions.toml: 18 dispersed inputs, 3 s runs at the Monte Carlo
default step of 1/300 s, on long-lived workers that give their models back after each release),
and the projected time for 10,000 releases (target: at most 10 minutes on this 2-core machine).

    python benchmarks/montecarlo_throughput.py [N=300] [WORKERS=2] [--fork-per-release]

``--fork-per-release``: each release in a child forked for it alone instead (as a sweep flies).

The whole Monte Carlo call is timed (sampling, model loading, every release, the CSV, the
summary; figures off), and the CPU it took per release, in the forked workers (user and
system: forks, copy-on-write faults and exits included) and in the parent.

The floor: what the two JSBSim models' own steps alone allow. WORKERS forked children at once
(so that they share the machine as the Monte Carlo's workers do) each fly the base release once,
then step its two FDMs bare for the release's number of steps, ROUNDS times, in turn (the
aircraft, then the store with its grid tables, step after step: as a coupled release must step
them, each model's step evicting some of the other's data from the caches); a child's floor is
1 / (steps x the two bare steps' median time), the floor the sum over the children. Each model
stepped alone for all the steps (one model's steps, then the other's: warmer caches than any
coupled run has) is printed beside it. It is measured just before and just after the Monte
Carlo (this machine's speed drifts) and their mean is the floor. The line before the last
compares CPU instead (a release's bare steps over the CPU a release took, children and parent),
which other jobs on the machine move less.

Paired in the workers: this machine's speed drifts by a factor up to 1.5 over seconds, so a floor
measured apart from the releases, even just before and after, can be off by as much. So every
PAIR_EVERY-th run of the Monte Carlo (by run number) is followed, in its worker, by its two FDMs stepped bare
for its number of steps, in turn and then each alone (before the models are given back; not part
of any release), timed with the release. The ratio paired this way: those bare steps' CPU over the CPU a release
took (the children's CPU less the paired bare steps', plus the parent's, over N), and over the
release's own CPU alone (run_one, which leaves out the parent, the worker's pipes and the
give-back). The wall time's share of the paired steps (summed over the workers, divided by their
number) is taken off the Monte Carlo's wall time for its throughput. The last line ends in the
CPU ratio paired in the workers (goal: at least 0.5).
"""

import functools
import os
import resource
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from storesep.parallel import forking  # noqa: E402
from storesep.studies.mc_config import read_config  # noqa: E402
from storesep.studies import montecarlo as mc  # noqa: E402
from storesep.studies.montecarlo import base_scenario, run_montecarlo  # noqa: E402

CONFIG = ROOT / "data" / "montecarlo" / "cruise_dispersions.toml"
ROUNDS = 5
PAIR_EVERY = 3


def _bare_s(fdm, steps: int) -> tuple[float, float]:
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(steps):
        fdm.run()
    return time.perf_counter() - t0, time.process_time() - c0


def _in_turn_s(fdm_a, fdm_s, steps: int) -> tuple[float, float]:
    run_a, run_s = fdm_a.run, fdm_s.run
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(steps):
        run_a()
        run_s()
    return time.perf_counter() - t0, time.process_time() - c0


def bare_release(scn) -> tuple[int, tuple[float, float], tuple[float, float]]:
    """In a child: (steps of one release's flight loop, (median wall s, median CPU s) of that many
    bare steps of both of its FDMs in turn, and the same stepped alone, one model after the
    other). The rounds alternate the two ways."""
    from storesep.release.coupler import run_release

    res = run_release(scn, history_every_s=None, keep_fdms=True)
    steps = res.info["loop_steps"]
    fdm_a, fdm_s = res.info["fdms"]
    turn, alone = [], []
    for _ in range(ROUNDS):
        turn.append(_in_turn_s(fdm_a, fdm_s, steps))
        alone.append([a + b for a, b in zip(_bare_s(fdm_a, steps), _bare_s(fdm_s, steps))])
    return steps, *((statistics.median(r[0] for r in way), statistics.median(r[1] for r in way)) for way in (turn, alone))


class Floor:
    """The bare steps on ``workers`` cores at once: steps a release, and for the two models in
    turn (``turn``) and alone (``alone``): (releases/s they allow, median us of the two bare
    steps, median CPU ms of a release's bare steps)."""

    def __init__(self, scn, workers: int):
        started = [forking.start(bare_release, scn) for _ in range(workers)]
        got = []
        for pid, fd in started:
            with os.fdopen(fd, "rb") as fh:
                got.append(forking.finish(pid, fh.read()))
        self.steps = steps = got[0][0]
        self.turn, self.alone = ((sum(1.0 / g[way][0] for g in got), statistics.median(g[way][0] / steps for g in got) * 1e6,
                                  statistics.median(g[way][1] for g in got) * 1e3) for way in (1, 2))


class Paired:
    """The releases' floor paired in the workers (module docstring): each worker appends one line
    a paired release to its own file in ``folder``: the release's CPU and wall s (run_one), its two
    FDMs' bare steps' in turn, and the same steps each model alone."""

    def __init__(self, folder: Path):
        from storesep.release import coupler

        self.folder, self.kept = folder, []
        self._run_one, self._run_release = mc.run_one, coupler.run_release

        def keeping_fdms(scn, **kwargs):
            self.kept.append(self._run_release(scn, keep_fdms=True, **kwargs))
            return self.kept[-1]

        def paired_run_one(job, trim_from=None):
            c0, t0 = time.process_time(), time.perf_counter()
            row = self._run_one(job, trim_from)
            c1, t1 = time.process_time(), time.perf_counter()
            if job[0] % PAIR_EVERY == 0 and self.kept:  # by run number: a fork per release counts none
                res = self.kept[-1]
                (fdm_a, fdm_s), steps = res.info["fdms"], res.info["loop_steps"]
                wall, cpu = _in_turn_s(fdm_a, fdm_s, steps)
                alone = [a + b for a, b in zip(_bare_s(fdm_a, steps), _bare_s(fdm_s, steps))]
                with open(self.folder / f"{os.getpid()}.txt", "a") as fh:
                    fh.write(f"{c1 - c0!r} {t1 - t0!r} {cpu!r} {wall!r} {alone[1]!r} {alone[0]!r}\n")
            self.kept.clear()
            return row

        coupler.run_release, mc.run_one = keeping_fdms, paired_run_one

    def undo(self):
        from storesep.release import coupler

        coupler.run_release, mc.run_one = self._run_release, self._run_one

    def lines(self) -> list[tuple[float, ...]]:
        return [tuple(map(float, line.split())) for f in sorted(self.folder.glob("*.txt"))
                for line in f.read_text().splitlines()]


def timing_releases(fork_per_release: bool) -> list:
    """The perf_counter times at which the Monte Carlo's releases start ("fork": its first worker
    forked) and end ("reap": each result received). ``fork_per_release``: fly them as the sweep
    does, each in a child of its own (forking.stream), for comparison."""
    times = []
    reusing = forking.stream_reusing

    @functools.wraps(reusing)
    def timed(func, jobs, workers, between, lost=None, **kw):
        times.append(("fork", time.perf_counter()))
        gen = forking.stream(func, jobs, workers, lost=lost) if fork_per_release else reusing(
            func, jobs, workers, between, lost=lost, **kw)
        for result in gen:
            times.append(("reap", time.perf_counter()))
            yield result

    forking.stream_reusing = timed
    return times


def main():
    args = [a for a in sys.argv[1:] if a != "--fork-per-release"]
    n = int(args[0]) if args else 300
    workers = int(args[1]) if len(args) > 1 else 2
    cfg = read_config(CONFIG, n=n)
    scn = base_scenario(cfg)
    print(f"load average before: {os.getloadavg()[0]:.2f} ({os.cpu_count()} cores)")
    before = Floor(scn, workers)
    forks = timing_releases("--fork-per-release" in sys.argv)
    with tempfile.TemporaryDirectory() as tmp, tempfile.TemporaryDirectory() as pairs:
        paired = Paired(Path(pairs))
        kids0, t0, cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN), time.perf_counter(), time.process_time()
        s = run_montecarlo(cfg, tmp, workers=workers, figures=False, progress=False)
        wall, cpu = time.perf_counter() - t0, time.process_time() - cpu0
        kids1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        paired.undo()
        pairs_got = paired.lines()
    forking.stream_reusing = forking.stream_reusing.__wrapped__
    first_fork = min(t for k, t in forks if k == "fork")
    last_reap = max(t for k, t in forks if k == "reap")
    kids = (kids1.ru_utime + kids1.ru_stime) - (kids0.ru_utime + kids0.ru_stime)
    kids_sys = kids1.ru_stime - kids0.ru_stime
    after = Floor(scn, workers)
    # The paired bare steps are no part of the Monte Carlo: their CPU and their wall share are
    # taken off it.
    bare_cpu, bare_wall = (sum(p[i] + p[i + 2] for p in pairs_got) for i in (2, 3))
    kids -= bare_cpu
    wall_all, wall = wall, wall - bare_wall / workers
    rate = n / wall
    release_ms = (kids + cpu) / n * 1e3
    print(f"load average after: {os.getloadavg()[0]:.2f}")
    print(f"{n} releases ({s['runs_flown']} flown, {s['runs_failed']} failed), dt {cfg.dt_s:.6g} s, "
          f"{workers} workers: {wall:.1f} s ({wall_all:.1f} s with the paired bare steps)")
    print(f"serial wall time: {first_fork - t0:.2f} s before the first release (sampling, models, hashes), "
          f"{t0 + wall_all - last_reap:.2f} s after the last release (the CSV in run order, the summary)")
    print(f"CPU per release: {kids / n * 1e3:.1f} ms in the children (of it {kids_sys / n * 1e3:.1f} ms system), "
          f"{cpu / n * 1e3:.1f} ms in the parent (the study's set-up included)")
    print(f"throughput: {rate:.2f} releases/s; projected time for 10,000 releases, min: {10000 / rate / 60:.2f}")
    ratios = {}
    for way, what in (("alone", "each model stepped alone"), ("turn", "the two models in turn")):
        (floor0, us0, cpu_ms0), (floor1, us1, cpu_ms1) = getattr(before, way), getattr(after, way)
        floor, bare_ms = 0.5 * (floor0 + floor1), 0.5 * (cpu_ms0 + cpu_ms1)
        print(f"floor, {what}: {before.steps} steps a release, two bare JSBSim steps {us0:.2f} us before, "
              f"{us1:.2f} us after: {floor0:.1f} and {floor1:.1f} releases/s, mean {floor:.1f}")
        # The same comparison in CPU, which a shared machine's load moves less than wall time.
        ratios[way] = (bare_ms / release_ms, rate / floor, bare_ms)
    for way, what in (("alone", "each model stepped alone"), ("turn", "the two models in turn")):
        print(f"CPU: a release {release_ms:.1f} ms (children and parent), its bare JSBSim steps ({what}) "
              f"{ratios[way][2]:.1f} ms: {ratios[way][0]:.3f}")
    print(f"throughput / floor of the JSBSim steps, each model alone: {ratios['alone'][1]:.3f}")
    print(f"throughput / floor of the JSBSim steps, the two models in turn: {ratios['turn'][1]:.3f}")
    floor_ms = statistics.mean(p[2] for p in pairs_got) * 1e3
    own_ms = statistics.mean(p[0] for p in pairs_got) * 1e3
    print(f"paired in the workers ({len(pairs_got)} releases, one run in {PAIR_EVERY}): a release's bare JSBSim steps in "
          f"turn {floor_ms:.1f} ms of CPU (mean), the release itself (run_one) {own_ms:.1f} ms: {floor_ms / own_ms:.3f}")
    floor_wall_s = statistics.mean(p[3] for p in pairs_got)
    print(f"throughput / floor of the JSBSim steps in turn paired in the workers ({workers / floor_wall_s:.1f} "
          f"releases/s): {rate * floor_wall_s / workers:.3f}")
    alone_ms = statistics.mean(p[4] for p in pairs_got) * 1e3
    print(f"CPU: a release {release_ms:.1f} ms (children and parent), its bare JSBSim steps paired in the workers, "
          f"each model alone {alone_ms:.1f} ms: {alone_ms / release_ms:.3f}")
    print(f"CPU: a release {release_ms:.1f} ms (children and parent), its bare JSBSim steps in turn paired in the "
          f"workers {floor_ms:.1f} ms: {floor_ms / release_ms:.3f}")

if __name__ == "__main__":
    main()
