"""``storesep scripts generate``: the seed's 64 conditions as scenario scripts."""

from __future__ import annotations

from pathlib import Path


def register(sub) -> None:
    p = sub.add_parser("scripts", help="write scenario scripts")
    s = p.add_subparsers(dest="scripts_command", metavar="ACTION")
    s.required = True
    g = s.add_parser("generate", help="write the seed's 64 conditions as scenario scripts (and any init file "
                                      "the aircraft's folder lacks)")
    g.add_argument("--output", "-o", type=Path, default=Path("scripts") / "seed",
                   help="folder (default scripts/seed under the working folder)")
    g.set_defaults(func=generate)


def generate(args) -> int:
    from storesep.studies.cases import scenario_from_case, seed_cases
    from storesep.release.scriptgen import write_scenarios

    paths = write_scenarios([scenario_from_case(c) for c in seed_cases()], args.output)
    print(f"wrote {len(paths)} scenario scripts to {paths[0].parent}/")
    return 0
