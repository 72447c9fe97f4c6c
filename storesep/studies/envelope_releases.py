"""The envelope search (storesep/studies/envelope.py) on real releases: each evaluation is one release
flown from pristine models (local processes or a Dask cluster), and the outputs: envelope.csv
(one row per flight condition), evaluations.csv (every release flown), envelope.json, figure.

The releases are a resumable batch (storesep.studies.batch): each is appended to evaluations.csv
as it finishes, with the fingerprint of its case (storesep.studies.sweep.fingerprint_of); a
search started again into the same folder reuses every release of the same case and models
instead of flying it, so an interrupted search goes on where it stopped. At the end
evaluations.csv holds this search's releases only, by condition and value."""

from __future__ import annotations

import json

from storesep import __version__
from storesep.studies.envelope import MAX_HALVINGS, PARAMETERS, Evaluation, finest_tolerance, search
from storesep.errors import InputError
from storesep.io import study_folder
from storesep.io.atomic import write_or_refuse
from storesep.io.tables import cell, has_header, output_folder, write_csv_atomic
from storesep.release.metrics import Outcome, Verdict
from storesep.studies.batch import Batch, Table
# At the top (not in the worker task): imported before the forks, so no child pays for it.
from storesep.studies.sweep import fingerprint_of, run_case
from storesep.trimming.maneuvers import Maneuver

ENVELOPE_COLUMNS = ("mach", "altitude_ft", "parameter", "status", "cleared_value", "first_unsafe_value",
                    "tolerance", "criterion", "releases")
EVALUATION_COLUMNS = ("mach", "altitude_ft", "parameter", "value", "verdict", "reason", "min_miss_distance_ft",
                      "min_miss_part", "trim_status", "case_fingerprint")
# The columns a release's sweep row gives (after the evaluation's own condition and value).
RESULT_FIELDS = ("verdict", "reason", "min_miss_distance_ft", "min_miss_part", "trim_status")


def case_for(base: dict, parameter: str, mach: float, altitude_ft: float, value: float, nominal_lbf: dict) -> dict:
    """The sweep-style case of one evaluation."""
    man = PARAMETERS[parameter][0] or base.get("maneuver", Maneuver.LEVEL)
    case = dict(base, mach=mach, altitude_ft=altitude_ft, maneuver=man)
    if parameter == "ejector_ratio":
        for foot in ("fwd", "aft"):
            nom = base.get(f"ejector_{foot}_lbf")
            case[f"ejector_{foot}_lbf"] = value * (nom if nom is not None else nominal_lbf[foot])
    else:
        case[parameter] = value
    case["name"] = f"{parameter}_{value:.6g}_m{mach:g}_h{altitude_ft:g}"
    return case


def evaluation_row(job, outcome: Outcome) -> dict:
    """The evaluations.csv row of ``job`` = (fingerprint, evaluation fields, case dict) from its
    release's Outcome; "job" (not a column) keys it in the batch, also when it has no fingerprint."""
    fingerprint, fields, _ = job
    return {**fields, **outcome.row(RESULT_FIELDS), "case_fingerprint": fingerprint, "job": fingerprint}


def _evaluate(job) -> dict:
    """Worker task: one evaluation flown (storesep.studies.sweep.run_case), as its row."""
    return evaluation_row(job, run_case(job[2]).outcome)


def lost_evaluation(job, reason: str) -> dict:
    """The row of an evaluation whose worker process died: a failed release, so unsafe; no
    fingerprint (a resumed search flies it again)."""
    return evaluation_row(job, Outcome.failed(reason)) | {"case_fingerprint": ""}


def _criterion(row: dict) -> str:
    """What made an evaluations.csv row (its text) not safe: "" when safe."""
    if row["verdict"] == Verdict.SAFE:
        return ""
    if row["verdict"] == Verdict.FAILED:
        return f"failed: {row['reason']}"
    return row["reason"]


def run_envelope(base: dict, parameter: str, machs, altitudes_ft, lo: float, hi: float, tol: float, out_dir,
                 workers: int = 1, figures: bool = True, progress: bool = True, executor=None,
                 find: str | None = None) -> list[dict]:
    """``find``: "highest" or "lowest" safe value (default: the parameter's, envelope.PARAMETERS)."""
    if parameter not in PARAMETERS:
        raise InputError("--parameter", f"'{parameter}', expected one of {', '.join(PARAMETERS)}")
    if not tol > 0:
        raise InputError("--tol", f"{tol:g}, expected > 0")
    if lo == hi:
        raise InputError("--range", "the two ends are equal")
    if find not in (None, "highest", "lowest"):
        raise InputError("--find", f"'{find}', expected 'highest' or 'lowest'")
    lo, hi = sorted((lo, hi))
    if tol < finest_tolerance(lo, hi):
        raise InputError("--tol", f"{tol:g} is finer than the range over 2**{MAX_HALVINGS} "
                                  f"({finest_tolerance(lo, hi):.3g}), the finest the bisection resolves")
    # The safe end is low when the highest safe value is sought.
    find = find or ("highest" if PARAMETERS[parameter][1] == "low" else "lowest")
    safe_end, unsafe_end = (lo, hi) if find == "highest" else (hi, lo)
    out = output_folder(out_dir)
    with study_folder.FolderLock(out, "envelope") as lock:
        return _run_locked(base, parameter, machs, altitudes_ft, lo, hi, tol, out, workers, figures, progress,
                           executor, find, safe_end, unsafe_end, lock)


FILES = ("envelope.csv", "evaluations.csv", "envelope.json", "cleared_envelope.png")


def _run_locked(base, parameter, machs, altitudes_ft, lo, hi, tol, out, workers, figures, progress, executor,
                find, safe_end, unsafe_end, lock):
    from storesep.studies.cases import scenario_from_case
    from storesep.studies.montecarlo import Nominal
    from storesep.parallel.runner import configurations

    table = Table(out / "evaluations.csv", EVALUATION_COLUMNS, "case_fingerprint", "evaluation")
    # A search replaces an earlier one's files, never someone else's.
    ours = has_header(out / "envelope.csv", ENVELOPE_COLUMNS) or has_header(table.path, EVALUATION_COLUMNS)
    study_folder.claim(out, "envelope", ours, [out / f for f in FILES], lambda record: True, lambda record: "")
    lock.keep()
    if table.path.exists() and not has_header(table.path, EVALUATION_COLUMNS):
        table.path.unlink()  # an earlier version's search's, in a folder of ours: replaced, as before

    base_scn = scenario_from_case({**base, "name": base.get("name") or "envelope_base"})
    if parameter == "ejector_ratio" and base_scn.launch == "rail":
        raise InputError("--parameter", "ejector_ratio: the base case is a rail launch, which has no ejectors")
    models = configurations([base_scn])
    nominal_lbf = Nominal.read(base_scn).ejector_lbf if parameter == "ejector_ratio" else {}
    keys = [(float(m), float(a)) for a in altitudes_ft for m in machs]
    # Rows of earlier searches by fingerprint: the same case flown with the same models is reused.
    recorded = {r["case_fingerprint"]: r for r in table.recorded("envelope evaluations file") if r["case_fingerprint"]}
    flown = []  # (altitude, mach, value, fingerprint) of every release of this search

    def evaluate_many(pairs):
        jobs = []
        for k, v in pairs:
            case = case_for(base, parameter, k[0], k[1], v, nominal_lbf)
            fields = {"mach": k[0], "altitude_ft": k[1], "parameter": parameter, "value": v}
            jobs.append((fingerprint_of(case), fields, case))
        reused = [j for j in jobs if j[0] in recorded]
        for fp, _, _ in reused:
            batch.done[fp] = recorded[fp]
        batch.tick(len(reused))
        for _ in batch.fly(_evaluate, [j for j in jobs if j[0] not in recorded], workers, executor, models=models,
                           lost=lost_evaluation):
            pass
        res = []
        for (k, v), (fp, _, _) in zip(pairs, jobs):
            row = batch.done[fp]
            flown.append((k[1], k[0], v, fp))
            res.append(Evaluation(v, row["verdict"] == Verdict.SAFE, _criterion(row)))
        return res

    # The ends of every condition first; the total is set once they are known (search's planned).
    with Batch(table, key=lambda row: row["job"], total=2 * len(keys), progress=progress, desc="envelope",
               unit="release") as batch:
        bounds = search(keys, safe_end, unsafe_end, tol, evaluate_many, batch.set_total)
    flown.sort()
    batch.rewrite([fp for *_, fp in flown], "condition order")
    rows = [{"mach": b.key[0], "altitude_ft": b.key[1], "parameter": parameter, "status": b.status,
             "cleared_value": b.safe_value, "first_unsafe_value": b.unsafe_value, "tolerance": tol,
             "criterion": b.criterion, "releases": len(b.evaluations)} for b in bounds]
    write_csv_atomic(out / "envelope.csv", ENVELOPE_COLUMNS, [[cell(r[c]) for c in ENVELOPE_COLUMNS] for r in rows])
    write_or_refuse(out / "envelope.json", json.dumps({
        "storesep_version": __version__, "parameter": parameter, "unit": PARAMETERS[parameter][2],
        "maneuver": PARAMETERS[parameter][0] or base.get("maneuver", Maneuver.LEVEL),
        "find": f"{find} safe", "range": [lo, hi], "tolerance": tol,
        "base_case": base,
        "conditions": rows}, indent=2, default=str))
    if figures:
        from storesep.plots._mpl import plt
        from storesep.plots.release_envelope import cleared_envelope_figure

        plt.close(cleared_envelope_figure(rows, parameter, PARAMETERS[parameter][2], (lo, hi),
                                          out / "cleared_envelope.png", find=find))
    return rows
