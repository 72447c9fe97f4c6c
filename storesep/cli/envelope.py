"""``storesep envelope``: the safe/unsafe boundary along one parameter at each Mach and altitude."""

from __future__ import annotations

from pathlib import Path

from storesep.cli import args as argtypes
from storesep.trimming.maneuvers import Maneuver


def register(sub) -> None:
    from storesep.release.carrier import CARRIERS
    from storesep.studies.envelope import PARAMETERS

    p = sub.add_parser("envelope", help="search the release envelope along one parameter by bisection",
                       description="At each Mach and altitude, find the boundary between safe and unsafe releases "
                       "along one parameter (nz: lowest safe pull-up/push-over load factor; phi_deg: largest safe "
                       "bank; ejector_ratio: lowest safe ejector force ratio; --find flips the side) by bisection "
                       "to --tol; writes envelope.csv, "
                       "evaluations.csv, envelope.json and the cleared-envelope figure.")
    p.add_argument("--parameter", required=True, choices=sorted(PARAMETERS))
    p.add_argument("--mach", type=argtypes.positive, nargs="+", default=[0.8, 0.9])
    p.add_argument("--altitude-ft", type=argtypes.nonnegative, nargs="+", default=[10000.0, 20000.0])
    p.add_argument("--range", type=argtypes.finite, nargs=2, metavar=("LO", "HI"), default=None,
                   help="search range (default: nz -2 to 2 g, phi_deg 0-80 deg, ejector_ratio 0-1.5)")
    p.add_argument("--tol", type=argtypes.positive, default=None,
                   help="tolerance (default: nz 0.05, phi_deg 1, ejector_ratio 0.02)")
    p.add_argument("--find", choices=("highest", "lowest"), default=None,
                   help="the highest or lowest safe value (default: nz lowest, phi_deg highest, ejector_ratio lowest)")
    p.add_argument("--maneuver", default=Maneuver.LEVEL,
                   help="manoeuvre for ejector_ratio (level, climb, descent, ...)")
    p.add_argument("--gamma-deg", type=argtypes.finite, default=None, help="flight-path angle (climb/descent)")
    p.add_argument("--nz", type=argtypes.finite, default=None, help="load factor when the manoeuvre is a pull-up")
    p.add_argument("--phi-deg", type=argtypes.finite, default=None, help="bank when the manoeuvre is a turn")
    p.add_argument("--station", default="7")
    p.add_argument("--carrier", choices=CARRIERS, default=CARRIERS[0],
                   help=f"what flies the aircraft after release (default: {CARRIERS[0]})")
    p.add_argument("--run-time-s", type=argtypes.positive, default=3.0)
    p.add_argument("--dt-s", type=argtypes.positive, default=1.0 / 300.0, help="time step (default 1/300 s)")
    p.add_argument("--output", "-o", type=Path, default=Path("out/envelope"))
    argtypes.add_batch_options(p, "skip the figures")
    p.set_defaults(func=run)


def run(args) -> int:
    from storesep.studies.cases import DEFAULTS
    from storesep.studies.envelope import PARAMETERS
    from storesep.parallel.distributed import open_executor
    from storesep.studies.envelope_releases import run_envelope
    from storesep.errors import InputError
    from storesep.release.scenario import MANEUVERS

    if args.maneuver not in MANEUVERS:
        raise InputError("--maneuver", f"'{args.maneuver}', expected one of {', '.join(MANEUVERS)}")
    for name in ("run_time_s", "dt_s"):
        if not getattr(args, name) > 0:
            raise InputError(f"--{name.replace('_', '-')}", f"{getattr(args, name):g}, expected > 0")
    _, _, unit, rng, tol = PARAMETERS[args.parameter]
    lo, hi = args.range or rng
    from storesep.studies import size
    from storesep.studies.envelope import finest_tolerance, rounds_needed

    step = args.tol if args.tol is not None else tol
    if lo != hi and step >= finest_tolerance(lo, hi):  # else run_envelope refuses the tolerance
        releases = len(args.mach) * len(args.altitude_ft) * rounds_needed(lo, hi, step)
        size.check("envelope", "--run-time-s/--dt-s",
                   size.Size(releases, size.release_steps(DEFAULTS["release_time_s"], args.run_time_s, args.dt_s)),
                   args.workers, args.large)
    base = dict(DEFAULTS, name="envelope", maneuver=args.maneuver, station=args.station, carrier=args.carrier,
                run_time_s=args.run_time_s, dt_s=args.dt_s)
    for k in ("gamma_deg", "nz", "phi_deg"):
        if getattr(args, k) is not None:
            base[k] = getattr(args, k)
    with open_executor(args.scheduler) as executor:
        rows = run_envelope(base, args.parameter, args.mach, args.altitude_ft, lo, hi,
                            args.tol if args.tol is not None else tol, args.output,
                            workers=args.workers, figures=not args.no_figures, executor=executor,
                            find=args.find)
    for r in rows:
        v = r["cleared_value"]
        where = f"M{r['mach']:g} {r['altitude_ft'] / 1000:g} kft"
        if r["status"] == "boundary":
            print(f"{where}: {args.parameter} cleared to {v:.4g} {unit} (unsafe at {r['first_unsafe_value']:.4g}: "
                  f"{r['criterion']})")
        elif r["status"] == "cleared":
            print(f"{where}: cleared over the whole range (to {v:.4g}{(' ' + unit) if unit else ''})")
        else:
            print(f"{where}: not cleared ({r['criterion']})")
    print(f"results: {args.output / 'envelope.csv'}")
    return 0
