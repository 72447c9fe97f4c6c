"""Wall time of the main job as a user runs it: ``storesep sweep`` (the seed's 64 releases, the
report and every figure: each case's separation picture and time history, and the envelope),
started as a new process from an empty temporary folder, process start and imports included.

    python benchmarks/main_job.py [EXTRA SWEEP ARGS...]

Target: at most 20 s on the 2-core machine (goal 10 s). The last line ends in the
number of seconds; the CPU seconds (user + sys of the job and its children) are printed too,
a measure the machine's other load moves less. ``--keep DIR`` copies the output folder to DIR (to look at the figures).
"""

import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def main(argv):
    keep = None
    if "--keep" in argv:
        i = argv.index("--keep")
        keep = Path(argv[i + 1]).resolve()
        argv = argv[:i] + argv[i + 2:]
    storesep = shutil.which("storesep") or sys.exit("storesep is not on PATH (pip install -e .)")
    print(f"load average before: {os.getloadavg()[0]:.2f} ({os.cpu_count()} cores)")
    with tempfile.TemporaryDirectory() as tmp:
        ru0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        done = subprocess.run([storesep, "sweep", *argv], cwd=tmp, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        ru1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        # CPU of the job and every process it waited for (the forked cases): with other work
        # sharing the cores the wall time grows, this much less.
        cpu = (ru1.ru_utime - ru0.ru_utime) + (ru1.ru_stime - ru0.ru_stime)
        if done.returncode != 0:
            sys.exit(f"storesep sweep failed ({done.returncode}):\n{done.stderr[-2000:]}")
        out = Path(tmp) / "out" / "sweep"
        pngs = sorted(out.rglob("*.png"))
        print(done.stdout.strip().splitlines()[0] if done.stdout.strip() else "(no output)")
        print(f"{len(pngs)} figures, {sum(p.stat().st_size for p in pngs) / 1e6:.1f} MB")
        for line in done.stderr.splitlines():  # a figure that failed is reported, its case kept
            if "figure not drawn" in line:
                print(line)
        if keep is not None:
            shutil.rmtree(keep, ignore_errors=True)
            shutil.copytree(out, keep)
    print(f"load average after: {os.getloadavg()[0]:.2f}")
    print(f"CPU seconds (user + sys, the job and its children): {cpu:.1f}")
    what = " ".join(["storesep sweep", *argv]) + ("" if "--no-figures" in argv else " with figures")
    print(f"{what}, from an empty folder, wall seconds: {wall:.1f}")


if __name__ == "__main__":
    main(sys.argv[1:])
