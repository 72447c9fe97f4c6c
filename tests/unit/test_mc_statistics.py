"""The Monte Carlo summary's statistics: each percentile with its distribution-free interval,
and a sensitivity ranking that puts first only what is significant at the sample size."""

import numpy as np
import pytest

from storesep.studies.montecarlo import RANKED, quantile_ci95, sensitivity


def test_percentile_interval_covers_the_true_quantile_95_percent_of_the_time():
    # Exponential(1): the p-quantile is -ln(1 - p). Drawn 2000 times, the interval holds it in
    # 95 % of samples or more (order-statistic intervals are conservative); 2000 draws put the
    # coverage's own standard error at 0.5 %.
    rng = np.random.default_rng(7)
    for p, n in ((0.5, 40), (0.05, 200)):
        true = -np.log(1 - p)
        hits = 0
        for _ in range(2000):
            lo, hi = quantile_ci95(rng.exponential(size=n), p)
            hits += lo <= true <= hi
        assert 0.94 <= hits / 2000 <= 0.99, (p, n, hits / 2000)


def test_a_far_tail_on_few_runs_has_no_bound():
    # 20 runs cannot bound the 1 % quantile from below: the smallest of 20 is above it with
    # probability 0.99^20 = 0.82
    lo, hi = quantile_ci95(np.arange(20.0), 0.01)
    assert lo is None and hi is not None


def _rows(n, rng):
    a = rng.normal(size=n)
    noise = rng.normal(size=n)
    return [{"verdict": "safe", "strong": str(x), "inert": str(z), RANKED: str(2.0 * x + 0.1 * e)}
            for x, z, e in zip(a, noise, rng.normal(size=n))]


def test_only_a_significant_input_ranks_first_and_an_inert_one_is_flagged():
    ranking = sensitivity(_rows(20, np.random.default_rng(3)), ["inert", "strong"])
    assert [r["input"] for r in ranking] == ["strong", "inert"]
    assert ranking[0]["significant"] and not ranking[1]["significant"]
    assert ranking[0]["spearman_rho"] == pytest.approx(1.0, abs=0.1)


def test_the_ranking_ignores_the_overall_minimum():
    # The own pylon's gap at the stroke's end (min_miss_distance_ft) is the stroke's geometry:
    # an input that moves only it must not rank.
    rng = np.random.default_rng(5)
    rows = _rows(50, rng)
    for r in rows:
        r["stroke"] = r["strong"]
        r["min_miss_distance_ft"] = r["strong"]
        r["strong"] = str(rng.normal())
        r[RANKED] = str(rng.normal())
    assert not any(e["significant"] for e in sensitivity(rows, ["stroke"]))


def test_a_numpy_float_is_written_as_its_number():
    # runs.csv held "np.float64(0.375...)" for a metric computed in numpy: pandas read text
    from storesep.io.tables import cell

    assert cell(np.float64(0.375), exact=True) == "0.375" and cell(0.1, exact=True) == "0.1"
    assert cell(float("nan"), exact=True) == "" and cell(None, exact=True) == ""


def test_one_formatter_for_every_study_table():
    """runs.csv's cells exact (repr), results.csv's and envelope.csv's to 9 significant digits."""
    from storesep.io.tables import cell

    third = 1.0 / 3.0
    assert cell(third, exact=True) == repr(third) and float(cell(third, exact=True)) == third
    assert cell(third) == "0.333333333" and cell(np.float64(third)) == "0.333333333"
    assert cell(float("inf")) == "" and cell(None) == "" and cell(3) == "3" and cell("x") == "x"


# The summary's statistics on scipy.special against scipy.stats' own (an independent evaluation:
# scipy.stats finds the Clopper-Pearson bounds by root-finding on the binomial tails, to its
# solver's tolerance of 2e-12, and its binomial quantile and Spearman's test by other code).

@pytest.mark.parametrize("n", [1, 2, 5, 20, 100, 1000, 10000])
def test_clopper_pearson_matches_scipy_stats(n):
    from scipy.stats import binomtest

    from storesep.studies.mc_statistics import clopper_pearson

    for k in sorted({0, 1, n // 3, n // 2, n - 1, n}):
        ci = binomtest(k, n).proportion_ci(0.95, method="exact")
        low, high = clopper_pearson(k, n)
        assert low == pytest.approx(ci.low, abs=1e-11) and high == pytest.approx(ci.high, abs=1e-11), (k, n)


def test_binomial_quantile_matches_scipy_stats():
    from scipy.stats import binom

    from storesep.studies.mc_statistics import binomial_quantile

    for n in (1, 3, 20, 40, 200, 1000, 10000):
        for p in (0.01, 0.05, 0.5, 0.95):
            for q in (0.025, 0.975):
                assert binomial_quantile(q, n, p) == int(binom.ppf(q, n, p)), (q, n, p)


@pytest.mark.parametrize("n,ties", [(3, False), (20, False), (20, True), (500, True)])
def test_spearman_matches_scipy_stats(n, ties):
    from scipy.stats import spearmanr

    from storesep.studies.mc_statistics import spearman

    rng = np.random.default_rng(n)
    x = rng.normal(size=n)
    y = x + rng.normal(size=n)
    if ties:
        x, y = np.round(x, 1), np.round(y, 1)
    ref = spearmanr(x, y)
    rho, p_value = spearman(x, y)
    assert rho == pytest.approx(ref.statistic, abs=1e-14) and p_value == pytest.approx(ref.pvalue, rel=1e-12, abs=1e-300)
