"""``storesep aero``: the store's JSBSim aerodynamic model at one pose (parsing and printing only)."""

from __future__ import annotations

import json

from storesep import defaults
from storesep.cli import args as argtypes
from storesep.coefficients import COEFFICIENTS


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "aero", help="the store's six coefficients at one pose (isolated + increment x fade), zero rates",
        description="The six coefficients the store's JSBSim model gives at a pose with zero rates, with the "
                    "isolated store, the grid's interference increment and its fade. x, y, z as in the grid "
                    "(store CG from its carriage position, aircraft body axes, ft); alpha, beta the store's own; "
                    "aoa and Mach the aircraft's.")
    p.add_argument("--mach", type=argtypes.finite, required=True, help="Mach number, 0.6 to 1.1")
    p.add_argument("--aoa-deg", type=argtypes.finite, default=0.0, help="aircraft angle of attack, deg (default 0)")
    p.add_argument("--alpha-deg", type=argtypes.finite, default=0.0, help="store angle of attack, deg, -180..180")
    p.add_argument("--beta-deg", type=argtypes.finite, default=0.0, help="store sideslip, deg, -90..90")
    for axis, what in (("x", "forward"), ("y", "right"), ("z", "down")):
        p.add_argument(f"--{axis}-ft", type=argtypes.finite, default=0.0,
                       help=f"store CG from carriage, aircraft body axes ({what}), ft (default 0)")
    p.add_argument("--station", default=defaults.STATION, help=f"station of the carrier (default {defaults.STATION})")
    p.add_argument("--aircraft", default=defaults.CARRIER, help=f"carrier model (default {defaults.CARRIER})")
    p.add_argument("--store", default=defaults.STORE, help=f"store model (default {defaults.STORE})")
    p.add_argument("--grid", default="", help="grid database folder (default: the station's own)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=_aero)


def _aero(args) -> int:
    from storesep.grid.pose import check_pose, evaluate, store_model

    check_pose(args.mach, args.alpha_deg, args.beta_deg)  # before the model loads
    model = store_model(args.aircraft, args.station, args.store, args.grid)
    r = evaluate(args.mach, args.aoa_deg, args.alpha_deg, args.beta_deg, args.x_ft, args.y_ft, args.z_ft, model)
    if args.json:
        print(json.dumps({"totals": r.totals, "isolated": r.isolated, "increment": r.increment, "fade": r.fade,
                          "outside_ft": r.outside_ft, "outside_grid": r.outside_grid}))
        return 0
    print(f"fade {r.fade:.6g} (distance from the grid's x, y, z box {r.outside_ft:.6g} ft); "
          f"grid inputs {'outside' if r.outside_grid else 'inside'} the breakpoints")
    print(f"{'':4s} {'total':>11s} {'isolated':>11s} {'increment':>11s}")
    for c in COEFFICIENTS:
        print(f"{c:4s} {r.totals[c]:11.6g} {r.isolated[c]:11.6g} {r.increment[c]:11.6g}")
    print("total = isolated + fade x increment (dispersions at nominal; damping 0 at zero rates)")
    return 0
