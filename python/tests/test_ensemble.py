import numpy as np
import pytest

from zumotwin import ensemble


def test_nominal_coverage_at_30_replicas_is_that_of_the_order_statistic_interval():
    assert ensemble.nominal_coverage(30, 0.9) == pytest.approx(29 / 31)
    assert ensemble.nominal_coverage(30, 0.5) == pytest.approx(17 / 31)
    assert ensemble.nominal_coverage(19, 0.9) == pytest.approx(0.9)


def test_an_exchangeable_observation_is_covered_at_the_nominal_rate():
    rng = np.random.default_rng(3)
    n, trials = 19, 4000
    hits50 = hits90 = 0
    for _ in range(trials):
        x = rng.integers(0, 4, size=n + 1).astype(float)  # discrete: many ties
        r = ensemble.randomized_rank(x[0], x[1:], rng)
        hits50 += ensemble.covered(r, n, 0.5)
        hits90 += ensemble.covered(r, n, 0.9)
    assert hits90 / trials == pytest.approx(ensemble.nominal_coverage(n, 0.9), abs=0.015)
    assert hits50 / trials == pytest.approx(ensemble.nominal_coverage(n, 0.5), abs=0.025)


def test_interval_and_covered_agree_for_untied_values():
    x = np.arange(30.0)
    lo, hi = ensemble.interval(x, 0.9)
    assert (lo, hi) == (0.0, 29.0)
    assert ensemble.covered(ensemble.randomized_rank(-1.0, x, None), 30, 0.9) is False
    assert ensemble.covered(ensemble.randomized_rank(0.5, x, None), 30, 0.9) is True
    lo50, hi50 = ensemble.interval(x, 0.5)
    assert (lo50, hi50) == (6.0, 23.0)


def test_uniform_ranks_pass_and_ranks_piled_at_the_ends_fail():
    rng = np.random.default_rng(5)
    sizes = [30] * 24
    uniform = list(rng.integers(0, 31, size=24))
    _, p = ensemble.uniformity_pvalue(uniform, sizes, ensemble.rank_bins(24), seed=1)
    assert p > 0.05
    ends = [0] * 12 + [30] * 12
    _, p = ensemble.uniformity_pvalue(ends, sizes, ensemble.rank_bins(24), seed=1)
    assert p < 0.001


def test_rank_histogram_expects_each_ensemble_size_its_share():
    obs, exp = ensemble.rank_histogram([0, 5], [4, 9], 2)
    assert obs.tolist() == [1, 1]
    assert exp.sum() == pytest.approx(2)
    assert exp[0] == pytest.approx(3 / 5 + 5 / 10)
