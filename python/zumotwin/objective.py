"""The calibration's objectives: how far the twin's trials per robot count are from the hardware's.

Both compare distributions per robot count, never one twin run with one hardware number
(docs/calibration.md states and justifies them):

- ``nll``: negative log-likelihood of every hardware count under a smoothed twin distribution,
  per robot count a beta-binomial over 0..pucks fitted to the twin's trials by the method of
  moments, mixed with a uniform floor of weight 1 / (n + 1) (n twin trials).
- ``mean_z2``: sum over robot counts of (m_twin - m_hw)^2 / (s_twin^2 / n_twin + s_hw^2 / n_hw),
  the standardised distance of the means with both sample variances.

The hardware data come from a Table I file (worlds/calibration/table1.yaml).
"""

import math

import yaml
from scipy import stats

from zumotwin.common import InputError

OBJECTIVES = ("nll", "mean_z2")


def load_hardware(path):
    """{robot count: [pucks at the end of each trial]}, the puck total and the trial duration (s)."""
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except OSError as e:
        raise InputError(path, "file", f"cannot read: {e.strerror}")
    except yaml.YAMLError as e:
        raise InputError(path, "file", f"not YAML: {str(e).splitlines()[0]}")
    if not isinstance(doc, dict):
        raise InputError(path, "file", "a map with pucks, duration and counts")
    for key in doc:
        if key not in ("pucks", "duration", "counts"):
            raise InputError(path, key, "unknown key (pucks, duration, counts)")
    pucks = doc.get("pucks")
    if not isinstance(pucks, int) or isinstance(pucks, bool) or pucks < 1:
        raise InputError(path, "pucks", "a whole number of pucks >= 1")
    duration = doc.get("duration")
    if not isinstance(duration, (int, float)) or isinstance(duration, bool) or duration <= 0:
        raise InputError(path, "duration", "a trial length in s > 0")
    counts = doc.get("counts")
    if not isinstance(counts, dict) or not counts:
        raise InputError(path, "counts", "a map robot count -> list of pucks per trial")
    out = {}
    for robots, trials in counts.items():
        field = f"counts.{robots}"
        if not isinstance(robots, int) or isinstance(robots, bool) or robots < 1:
            raise InputError(path, field, "robot counts are whole numbers >= 1")
        if not isinstance(trials, list) or len(trials) < 2:
            raise InputError(path, field, "a list of at least 2 trials (a variance needs two)")
        for i, k in enumerate(trials):
            if not isinstance(k, int) or isinstance(k, bool) or not 0 <= k <= pucks:
                raise InputError(path, f"{field}[{i}]", f"a whole number of pucks in 0..{pucks}")
        out[robots] = list(trials)
    return {"counts": dict(sorted(out.items())), "pucks": pucks, "duration": float(duration)}


def mean_and_var(xs):
    """Sample mean and variance (n - 1 in the denominator)."""
    n = len(xs)
    m = sum(xs) / n
    v = sum((x - m) ** 2 for x in xs) / (n - 1) if n > 1 else 0.0
    return m, v


def twin_pmf(trials, pucks):
    """P(k) for k = 0..pucks: the smoothed distribution of one twin trial's count.

    A beta-binomial by moments keeps the twin's mean and spread, and with alpha, beta < 1 it is
    U-shaped, as the outcomes are at 2-4 robots (a swarm gathers or jams). Fewer than two trials or
    a spread below the binomial's gives the binomial; all trials at 0 or at ``pucks`` a point mass.
    The uniform floor of weight 1 / (n + 1) is a Dirichlet posterior's prior mass of one trial
    spread over the pucks + 1 outcomes: after n trials an outcome the twin did not produce is
    unlikely, not impossible, and the floor shrinks as the twin's sample grows.
    """
    n = len(trials)
    m, v = mean_and_var(trials)
    p = m / pucks
    ks = range(pucks + 1)
    if p <= 0.0 or p >= 1.0:
        core = [1.0 if k == round(m) else 0.0 for k in ks]
    else:
        binomial_var = pucks * p * (1 - p)
        rho = (v / binomial_var - 1) / (pucks - 1) if pucks > 1 else 0.0
        if rho <= 0.0:
            core = list(stats.binom.pmf(list(ks), pucks, p))
        else:
            rho = min(rho, 1 - 1e-9)  # v at most the two-point (0 or pucks) variance
            scale = 1 / rho - 1
            core = list(stats.betabinom.pmf(list(ks), pucks, p * scale, (1 - p) * scale))
    eps = 1.0 / (n + 1)
    return [(1 - eps) * c + eps / (pucks + 1) for c in core]


def nll(twin, hardware, pucks):
    """Sum over robot counts and hardware trials of -ln P_twin(hardware count)."""
    total = 0.0
    for robots, hw in hardware.items():
        pmf = twin_pmf(twin[robots], pucks)
        total -= sum(math.log(pmf[k]) for k in hw)
    return total


def mean_z2(twin, hardware):
    """Sum over robot counts of the squared standardised difference of the means."""
    total = 0.0
    for robots, hw in hardware.items():
        mt, vt = mean_and_var(twin[robots])
        mh, vh = mean_and_var(hw)
        se2 = vt / len(twin[robots]) + vh / len(hw)
        # Both samples without spread: a difference is infinitely many standard errors away.
        total += (mt - mh) ** 2 / se2 if se2 > 0 else (0.0 if mt == mh else math.inf)
    return total


def score(name, twin, hardware, pucks):
    """The objective ``name`` of the twin's trials {robots: [pucks]} against the hardware's."""
    missing = [r for r in hardware if not twin.get(r)]
    if missing:
        raise ValueError(f"no twin trials for robot counts {missing}")
    if name == "nll":
        return nll(twin, hardware, pucks)
    if name == "mean_z2":
        return mean_z2(twin, hardware)
    raise ValueError(f"unknown objective {name}")


def t_interval(xs, level=0.95):
    """Mean and its Student-t interval (n - 1 dof); None bounds for one trial."""
    n = len(xs)
    m, v = mean_and_var(xs)
    if n < 2:
        return m, None, None
    half = stats.t.ppf(0.5 + level / 2, n - 1) * math.sqrt(v / n)
    return m, m - half, m + half
