"""Argument types for the subcommands: a number that is not what the option needs is refused by
the parser (one line, exit 2) before anything runs, instead of reaching the models as NaN,
infinity, zero or a negative step. Also the options the three batch studies (sweep, Monte Carlo,
envelope) share, given once (``add_batch_options``)."""

import argparse
import math
import os


def _number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text}: expected a finite number")
    return value


def finite(text: str) -> float:
    """Any finite number."""
    return _number(text)


def positive(text: str) -> float:
    """A finite number > 0 (a time step, a length, a tolerance)."""
    value = _number(text)
    if not value > 0.0:
        raise argparse.ArgumentTypeError(f"{text}: expected a number > 0")
    return value


def nonnegative(text: str) -> float:
    """A finite number >= 0 (an altitude above sea level, a time from release)."""
    value = _number(text)
    if value < 0.0:
        raise argparse.ArgumentTypeError(f"{text}: expected a number >= 0")
    return value


def _whole(text: str, minimum: int) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if value < minimum:
        raise argparse.ArgumentTypeError(f"{text}: expected a whole number >= {minimum}")
    return value


def count(text: str) -> int:
    """A whole number >= 1 (runs, workers)."""
    return _whole(text, 1)


def seed(text: str) -> int:
    """A whole number >= 0 (a random seed)."""
    return _whole(text, 0)


class Parser(argparse.ArgumentParser):
    """argparse with its errors on one line (the usage is one --help away), exit status 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def add_batch_options(p, figures_help: str) -> None:
    """The options of a batch study: local workers (default 2, or the cores if fewer), no figures
    (``figures_help`` says which), a dask scheduler, and the size caps lifted."""
    p.add_argument("--workers", "-j", type=count, default=max(1, min(2, os.cpu_count() or 1)),
                   help="local worker processes (default: 2 or the number of cores, if fewer)")
    p.add_argument("--no-figures", action="store_true", help=figures_help)
    p.add_argument("--scheduler", default=None, help="dask.distributed scheduler address (needs the 'dask' extra)")
    p.add_argument("--large", action="store_true",
                   help="run a study above the size caps (storesep/studies/size.py: releases, steps, core-hours)")
