"""Where an observed value falls in an ensemble of N replicas: rank, prediction intervals, coverage,
and over many records the rank histogram and coverage rates with binomial intervals.

A calibrated ensemble and the observation are exchangeable, so the observation's rank r (replicas
below it, 0..N) is uniform on 0..N. Ties (counts of pucks tie often) are broken at random, from a
seed the caller derives from a stable key, so the rank stays uniform for discrete outcomes too.
The central p prediction interval is the order-statistic interval [x_(k), x_(N+1-k)] with the
largest k whose coverage (N+1-2k)/(N+1) is at least p; the observation is covered exactly when
k <= r <= N-k, which is what makes that nominal coverage exact (it is 54.8 % and 93.5 % at N = 30
for the 50 % and 90 % intervals). One-sided outcomes (a distance, where only "too far" is
atypical) use [0, x_(c+1)] with c = ceil(p(N+1)) - 1: covered when r <= c.
"""

import math

import numpy as np
from scipy import stats


def randomized_rank(value, replicas, rng):
    """Replicas below `value`, plus a uniform share of those equal to it."""
    x = np.asarray(replicas, dtype=float)
    below = int(np.sum(x < value))
    ties = int(np.sum(x == value))
    return below + (int(rng.integers(0, ties + 1)) if ties else 0)


def central_k(n, level):
    """k of the central order-statistic interval of at least `level` coverage among n replicas."""
    return max(0, math.floor((1.0 - level) * (n + 1) / 2.0 + 1e-12))


def upper_c(n, level):
    return min(n, math.ceil(level * (n + 1) - 1e-12) - 1)


def nominal_coverage(n, level, one_sided=False):
    if one_sided:
        return (upper_c(n, level) + 1) / (n + 1)
    return (n + 1 - 2 * central_k(n, level)) / (n + 1)


def interval(replicas, level, one_sided=False):
    """(low, high) of the prediction interval; -inf/inf where k = 0 leaves a side open."""
    x = np.sort(np.asarray(replicas, dtype=float))
    n = len(x)
    if one_sided:
        c = upper_c(n, level)
        return (min(0.0, float(x[0])), float(x[c]) if c < n else math.inf)
    k = central_k(n, level)
    if k == 0:
        return (-math.inf, math.inf)
    return (float(x[k - 1]), float(x[n - k]))


def covered(rank, n, level, one_sided=False):
    if one_sided:
        return rank <= upper_c(n, level)
    k = central_k(n, level)
    return k <= rank <= n - k


def clopper_pearson(successes, trials, confidence=0.95):
    if trials == 0:
        return (0.0, 1.0)
    ci = stats.binomtest(successes, trials).proportion_ci(confidence_level=confidence,
                                                          method="exact")
    return (float(ci.low), float(ci.high))


def rank_bins(n_records):
    """Bins of the rank histogram: about three expected ranks per bin, 2 to 10 bins."""
    return int(min(10, max(2, n_records // 3)))


def rank_histogram(ranks, sizes, bins):
    """Observed and expected counts per bin of the normalised rank r/(N+1), for ranks of ensembles
    of possibly different sizes: rank r of an N-replica ensemble falls in bin floor(r*B/(N+1)),
    and its expected share of each bin is the share of 0..N that falls there."""
    observed = np.zeros(bins)
    expected = np.zeros(bins)
    for r, n in zip(ranks, sizes):
        observed[min(bins - 1, r * bins // (n + 1))] += 1
        for b in range(bins):
            expected[b] += sum(1 for q in range(n + 1) if q * bins // (n + 1) == b) / (n + 1)
    return observed, expected


def uniformity_pvalue(ranks, sizes, bins, seed, draws=20000):
    """p-value of the chi-square statistic of the rank histogram against uniform ranks, by Monte
    Carlo under the null (exact at small counts, where the chi-square law is not)."""
    obs, exp = rank_histogram(ranks, sizes, bins)
    stat = float(np.sum((obs - exp) ** 2 / exp))
    rng = np.random.default_rng(seed)
    sizes = np.asarray(sizes)
    sim = rng.integers(0, sizes + 1, size=(draws, len(sizes)))
    sim_bins = np.minimum(bins - 1, sim * bins // (sizes + 1))
    counts = np.stack([np.sum(sim_bins == b, axis=1) for b in range(bins)], axis=1)
    sim_stat = np.sum((counts - exp) ** 2 / exp, axis=1)
    p = (1 + int(np.sum(sim_stat >= stat - 1e-12))) / (draws + 1)
    return stat, p
