"""The sweep driver: a matrix of cases run in parallel, one results row per case, written as
the cases finish, resumable, with a report folder at the end.

- ``results.csv`` gets a row per finished case (appended and flushed at once); an interrupted
  sweep started again skips the cases already there and loses none of them. At the end the
  file is rewritten in matrix order, so 1 and 2 workers give identical files.
- A case that cannot be flown (bad input, trim failure, anything raised) is a row with
  ``verdict = failed`` and its reason; the sweep goes on.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import sys
import traceback
from pathlib import Path

from . import __version__
from .cases import INPUT_COLUMNS, scenario_from_case
from .errors import InputError
from .runner import stream
from .trajectory_io import write_csv_atomic

RESULT_COLUMNS = INPUT_COLUMNS + (
    "trim_status", "verdict", "reason", "min_miss_distance_ft", "min_miss_part", "min_miss_time_s",
    "first_contact_time_s", "first_contact_part", "separation_time_s", "end_of_stroke_time_s",
    "eos_cg_velocity_fps", "eos_pitch_rate_rad_s", "max_abs_p_store_rad_s", "max_abs_q_store_rad_s",
    "max_abs_r_store_rad_s", "time_outside_grid_s", "max_distance_from_carriage_ft",
    "trim_alpha_deg", "trim_theta_deg", "trim_phi_deg", "trim_elevator_deg", "trim_aileron_deg", "trim_rudder_deg",
    "trim_throttle", "trim_nz",
    # the aircraft's response to the release (two-way coupling), first second
    "ac_delta_nz_1s", "ac_max_abs_roll_rate_1s_rad_s", "ac_bank_change_1s_deg",
)


def _fmt(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return "" if not math.isfinite(v) else f"{v:.9g}"
    return str(v)


def run_case(case: dict, out_dir: str | None = None, figures: bool = False) -> dict:
    """Fly one case; always returns a results row (failures included)."""
    from .release import CaseFailure, run_release

    row = {k: case.get(k) for k in INPUT_COLUMNS}
    try:
        scn = scenario_from_case(case)
        res = run_release(scn)
    except (InputError, CaseFailure) as exc:
        row.update(verdict="failed", reason=str(exc), trim_status="failed" if isinstance(exc, CaseFailure) else "")
        return row
    except Exception as exc:  # noqa: BLE001 - a sweep records every failure and goes on
        last = traceback.extract_tb(exc.__traceback__)[-1]
        row.update(verdict="failed", reason=f"{type(exc).__name__}: {exc} ({Path(last.filename).name}:{last.lineno})")
        return row
    m, t = res.metrics, res.trim
    row.update({k: m.get(k) for k in RESULT_COLUMNS if k in m})
    row.update(trim_status=t.status, verdict=res.verdict, reason=res.reason,
               trim_alpha_deg=t.alpha_deg, trim_theta_deg=t.theta_deg, trim_phi_deg=t.phi_deg,
               trim_elevator_deg=t.elevator_deg, trim_aileron_deg=t.aileron_deg, trim_rudder_deg=t.rudder_deg,
               trim_throttle=t.throttle, trim_nz=t.nz)
    if out_dir is not None:
        from .case_outputs import write_case

        write_case(res, Path(out_dir) / "cases" / case["name"], figures=figures)
    return row


def _run_star(args):
    return run_case(*args)


def read_results(path: Path) -> list[dict]:
    """Rows already in a results file; a torn last line (a kill mid-write) is dropped."""
    if not path.exists():
        return []
    text = path.read_text()
    rows = list(csv.reader(io.StringIO(text)))
    if not rows or tuple(rows[0]) != RESULT_COLUMNS:
        raise InputError(path, "exists but is not a storesep results file of this version "
                               "(use another --output folder)")
    out = []
    for r in rows[1:]:
        if len(r) == len(RESULT_COLUMNS) and r[RESULT_COLUMNS.index("verdict")]:
            out.append(dict(zip(RESULT_COLUMNS, r)))
    if not text.endswith("\n") or len(out) != len(rows) - 1:
        write_csv_atomic(path, RESULT_COLUMNS, [[row[c] for c in RESULT_COLUMNS] for row in out])
    return out


class _Appender:
    def __init__(self, path: Path):
        new = not path.exists()
        self.fh = path.open("a", newline="")
        self.w = csv.writer(self.fh)
        if new:
            self.w.writerow(RESULT_COLUMNS)
            self._sync()

    def _sync(self):
        self.fh.flush()
        os.fsync(self.fh.fileno())

    def add(self, text: dict):
        """One row, already formatted (``_fmt``)."""
        self.w.writerow([text[c] for c in RESULT_COLUMNS])
        self._sync()

    def close(self):
        self.fh.close()


def run_sweep(cases: list[dict], out_dir, workers: int = 1, figures: bool = True, progress: bool = True,
              executor=None) -> list[dict]:
    """Run (or finish) a sweep into ``out_dir``; returns the rows in matrix order."""
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(out, "--output must be a folder")
    out.mkdir(parents=True, exist_ok=True)
    results = out / "results.csv"
    done = {r["name"]: r for r in read_results(results)}
    pending = [c for c in cases if c["name"] not in done]
    appender = _Appender(results)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(cases), initial=len(cases) - len(pending), unit="case", file=sys.stderr,
                   desc="sweep", dynamic_ncols=True)
    jobs = [(c, str(out), figures) for c in pending]
    try:
        # Every case in a fresh child of this process, which holds untouched models (forked
        # directly: a Pool with maxtasksperchild=1 idles ~0.1 s per case); see runner.stream.
        with stream(_run_star, jobs, workers, executor) as rows:
            for row in rows:
                text = {c: _fmt(row.get(c)) for c in RESULT_COLUMNS}
                appender.add(text)
                done[row["name"]] = text
                if bar is not None:
                    bar.update(1)
                    bar.set_postfix_str(f"{row['name']}: {row['verdict']}", refresh=False)
    finally:
        appender.close()
        if bar is not None:
            bar.close()
    ordered = [done[c["name"]] for c in cases if c["name"] in done]
    write_csv_atomic(results, RESULT_COLUMNS, [[r[c] for c in RESULT_COLUMNS] for r in ordered])
    (out / "sweep.json").write_text(json.dumps({
        "storesep_version": __version__, "cases": len(cases), "workers": workers,
        "verdicts": {v: sum(r["verdict"] == v for r in ordered) for v in ("safe", "unsafe", "failed")},
    }, indent=2))
    return ordered
