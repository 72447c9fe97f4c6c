"""``storesep sweep``: a matrix of releases in parallel, results.csv as it goes, a report."""

from __future__ import annotations

from pathlib import Path

from storesep.cli import args as argtypes


def register(sub) -> None:
    p = sub.add_parser("sweep", help="run a matrix of releases (the seed's 64 by default)",
                       description="Run a matrix of release cases in parallel; writes results.csv as cases "
                       "finish (an interrupted sweep resumes), per-case outputs and a report folder.")
    p.add_argument("--matrix", default="seed", help="'seed' (seed Table 5.3, 64 cases) or a TOML matrix file")
    p.add_argument("--output", "-o", type=Path, default=Path("out/sweep"), help="output folder (default out/sweep)")
    p.add_argument("--station", default=None,
                   help="fly every case from this station (its own grid database, or its mirror's reflected)")
    p.add_argument("--store", default=None,
                   help="fly this store in every case (a model folder on the search path; its grid database at "
                        "each case's station)")
    argtypes.add_batch_options(p, "skip per-case and envelope figures")
    p.add_argument("--acmi", action="store_true",
                   help="also write each case's Tacview ACMI recording (cases/<name>/release.acmi)")
    p.set_defaults(func=run)


def run(args) -> int:
    from storesep.studies.cases import check_case, read_matrix, seed_cases
    from storesep.studies import size
    from storesep.studies.report import write_report
    from storesep.parallel.distributed import open_executor
    from storesep.studies.sweep import run_sweep

    if args.matrix != "seed":
        expected = size.matrix_size(args.matrix)  # from the list lengths: before anything is built
        if expected is not None:
            size.check("sweep", args.matrix, expected, args.workers, args.large)
    cases = seed_cases() if args.matrix == "seed" else read_matrix(args.matrix)
    if args.station is not None:
        cases = [dict(c, station=str(args.station)) for c in cases]
    if args.store is not None:
        cases = [dict(c, store_model=args.store) for c in cases]
    if args.station is not None or args.store is not None:
        check_case("--store" if args.store is not None else "--station", cases[0])  # one line, exit 2, when no database
    if args.matrix == "seed":
        steps = max(size.release_steps(c["release_time_s"], c["run_time_s"], c["dt_s"]) for c in cases)
        size.check("sweep", "--matrix seed", size.Size(len(cases), steps), args.workers, args.large)
    with open_executor(args.scheduler) as executor:
        rows = run_sweep(cases, args.output, workers=args.workers, figures=not args.no_figures, executor=executor,
                         acmi=args.acmi)
    index = write_report(rows, args.output, figures=not args.no_figures)
    from storesep.release.criteria import verdict_summary

    print(f"{len(rows)} cases: {verdict_summary(rows)}")
    print(f"results: {args.output / 'results.csv'}; report: {index}")
    return 0
