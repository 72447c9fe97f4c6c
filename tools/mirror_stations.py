"""Stations 3 and 7 (or 4 and 6) in one symmetric condition: how far from mirror images they fly.

Flies the same case from a station and from its mirror and prints, over the first T seconds, the
largest difference of every relative-motion column after the reflection in the aircraft's x-z
plane (y, v, psi, phi, p, r change sign; x, z, u, w, theta, q do not).

    python tools/mirror_stations.py [--stations 3 7] [--maneuver level|climb|pullup] [--time-s 1.5]
                                    [--models DIR] [--symmetric-store]

``--symmetric-store`` flies a copy of the built-in store whose isolated aerodynamics are made
mirror-symmetric (each coefficient's table averaged with its reflection in beta: CY, CLL, CLN odd
in beta, the rest even), the interference increment unchanged: the third-party isolated table has
a side force, rolling and yawing moment at zero sideslip, the same on both wings, and with it
removed what is left of the difference is everything else's asymmetry.
"""

from __future__ import annotations

import argparse

import numpy as np

ODD = ("y_rel_ft", "psi_rel_deg", "phi_rel_deg", "p_rel_rad_s", "r_rel_rad_s", "v_rel_fps")
EVEN = ("x_rel_ft", "z_rel_ft", "theta_rel_deg", "q_rel_rad_s", "u_rel_fps", "w_rel_fps")
CASES = {
    "level": {"mach": 0.85, "altitude_ft": 15000.0, "maneuver": "level"},
    "climb": {"mach": 0.8, "altitude_ft": 10000.0, "maneuver": "climb", "gamma_deg": 10.0},
    "pullup": {"mach": 0.8, "altitude_ft": 10000.0, "maneuver": "pullup", "nz": 4.0},
}


def mirror_differences(case: dict, stations=("3", "7"), time_s: float = 1.5, **extra) -> dict[str, float]:
    """Column -> max |a - R(b)| over t <= time_s, a flown from stations[0], b from stations[1]."""
    from storesep.release.coupler import run_release
    from storesep.studies.cases import DEFAULTS, scenario_from_case

    runs = []
    for st in stations:
        scn = scenario_from_case(DEFAULTS | case | extra | {"name": f"mirror_{st}", "station": st, "run_time_s": time_s})
        runs.append(run_release(scn))
    a, b = runs
    n = min(len(a.column("t_s")), len(b.column("t_s")))
    keep = a.column("t_s")[:n] <= time_s + 1e-9
    out = {}
    for c in ODD + EVEN:
        sign = -1.0 if c in ODD else 1.0
        out[c] = float(np.max(np.abs(a.column(c)[:n][keep] - sign * b.column(c)[:n][keep])))
    return out


def symmetric_store_folder(folder) -> None:
    """A copy of the built-in store into ``folder``/<store>/ with its isolated tables symmetrised in beta."""
    import shutil
    from pathlib import Path

    from storesep import defaults
    from storesep.grid import isolated_model as im
    from storesep.grid import isolated_xml
    from storesep.models.library import model_dir

    dst = Path(folder) / defaults.STORE
    shutil.copytree(model_dir(defaults.STORE), dst)
    original = im.values()
    sym = {c: 0.5 * (v + (-1.0 if c in ("CY", "CLL", "CLN") else 1.0) * v[:, :, ::-1]) for c, v in original.items()}
    saved = im.values
    im.values = lambda: sym  # only while the XML text is written; the grid build keeps the original
    try:
        (dst / "Systems" / "isolated_aero.xml").write_text(isolated_xml.isolated_xml())
    finally:
        im.values = saved


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stations", nargs=2, default=["3", "7"])
    ap.add_argument("--maneuver", choices=sorted(CASES), default="level")
    ap.add_argument("--time-s", type=float, default=1.5)
    ap.add_argument("--carrier", default="fcs", help="after release: fcs, prescribed or open")
    ap.add_argument("--models", action="append", default=[], help="a folder of model folders searched first")
    ap.add_argument("--symmetric-store", action="store_true", help="the store's isolated tables symmetrised in beta")
    args = ap.parse_args()
    import tempfile

    from storesep.models.library import set_user_dirs

    tmp = tempfile.mkdtemp(prefix="storesep_mirror_")
    if args.symmetric_store:
        symmetric_store_folder(tmp)
    set_user_dirs([*args.models, tmp])
    d = mirror_differences(CASES[args.maneuver], tuple(args.stations), args.time_s, carrier=args.carrier)
    print(f"stations {args.stations[0]} vs {args.stations[1]} mirrored, {args.maneuver}, carrier {args.carrier}, "
          f"first {args.time_s:g} s: largest difference")
    for c, v in d.items():
        print(f"  {c:14s} {v:.3g}")


if __name__ == "__main__":
    main()
