"""The Monte Carlo summary's three statistics, on scipy.special's distribution functions alone:
a binomial proportion's exact (Clopper-Pearson) interval, a binomial quantile (for the order
statistics that bound a percentile) and Spearman's rank correlation with its two-sided p-value.

scipy.stats gives the same numbers (tests/unit/test_mc_statistics.py compares them) but takes
several times as long to import as scipy.special, once per study, which a short Monte Carlo
pays in full.
"""

from __future__ import annotations

import numpy as np
from scipy import special


def clopper_pearson(k: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """The exact two-sided interval of a proportion with k successes in n trials (n >= 1): the
    bounds where the binomial tail beyond k holds (1 - confidence) / 2, from the inverse of the
    regularized incomplete beta function (P(X >= k | p) = I_p(k, n - k + 1))."""
    tail = 0.5 * (1.0 - confidence)
    low = 0.0 if k == 0 else float(special.betaincinv(k, n - k + 1, tail))
    high = 1.0 if k == n else float(special.betaincinv(k + 1, n - k, 1.0 - tail))
    return low, high


def binomial_quantile(q: float, n: int, p: float) -> int:
    """The smallest k in 0 .. n with P(X <= k) >= q for X ~ Binomial(n, p): bisection on the
    cumulative distribution (special.bdtr), which rises with k."""
    lo, hi = 0, n
    while lo < hi:
        mid = (lo + hi) // 2
        if special.bdtr(mid, n, p) >= q:
            hi = mid
        else:
            lo = mid + 1
    return lo


def average_ranks(x) -> np.ndarray:
    """Ranks 1 .. n of the values, tied values sharing the mean of the ranks they span."""
    _, inverse, counts = np.unique(np.asarray(x, float), return_inverse=True, return_counts=True)
    first = np.cumsum(counts) - counts  # the 0-based position where each distinct value starts
    return (first + 0.5 * (counts + 1.0))[inverse]


def spearman(x, y) -> tuple[float, float]:
    """Spearman's rank correlation of two samples of the same length n >= 3, neither constant,
    and its two-sided p-value from Student's t with n - 2 degrees of freedom."""
    rho = np.corrcoef(average_ranks(x), average_ranks(y))[1, 0]
    dof = len(x) - 2
    with np.errstate(divide="ignore"):  # |rho| = 1: t is infinite, the p-value 0
        t = rho * np.sqrt(max(dof / ((rho + 1.0) * (1.0 - rho)), 0.0))
    return float(rho), float(2.0 * special.stdtr(dof, -abs(t)))
