"""The calibration's objectives on planted data sets with values worked out by hand."""

import math
from pathlib import Path

import pytest

from zumotwin import objective as obj
from zumotwin.common import InputError

REPO = Path(__file__).resolve().parents[2]


def test_table1_holds_the_papers_twelve_counts_and_means():
    hw = obj.load_hardware(REPO / "worlds/calibration/table1.yaml")
    assert hw["pucks"] == 40 and hw["duration"] == 240
    assert {r: len(x) for r, x in hw["counts"].items()} == {1: 3, 2: 3, 3: 3, 4: 3}
    means = {r: round(sum(x) / 3, 1) for r, x in hw["counts"].items()}
    assert means == {1: 35.3, 2: 38.7, 3: 29.7, 4: 28.3}


def test_nll_of_a_uniform_twin_is_three_ln41_per_count():
    # 6 10 22 28 34: mean 20, sample variance 140 = the uniform's on 0..40, so the moments give
    # beta-binomial(1, 1), uniform; the floor mixes uniform with uniform.
    twin = {1: [6, 10, 22, 28, 34], 2: [6, 10, 22, 28, 34]}
    hw = {1: [0, 17, 40], 2: [3, 3, 39]}
    assert obj.nll(twin, hw, 40) == pytest.approx(6 * math.log(41), rel=1e-9)


def test_nll_of_an_underdispersed_twin_is_the_binomials_with_the_floor():
    # 19, 21: mean 20, variance 2 < binomial 10 -> binomial(40, 0.5); floor 1 / (2 + 1).
    p20 = math.comb(40, 20) / 2**40
    p25 = math.comb(40, 25) / 2**40
    want = -math.log(2 / 3 * p20 + 1 / 3 / 41) - math.log(2 / 3 * p25 + 1 / 3 / 41)
    assert obj.nll({1: [19, 21]}, {1: [20, 25]}, 40) == pytest.approx(want, rel=1e-9)


def test_nll_of_a_count_the_twin_never_produced_is_finite_by_the_floor():
    # All three twin trials at 40: a point mass, floor 1/4: P(40) = 3/4 + 1/164, P(36) = 1/164.
    got = obj.nll({2: [40, 40, 40]}, {2: [40, 36, 40]}, 40)
    want = -2 * math.log(0.75 + 0.25 / 41) - math.log(0.25 / 41)
    assert got == pytest.approx(want, rel=1e-12)


def test_mean_z2_adds_both_variances():
    # twin 30, 34: mean 32, var 8, n 2; hardware 39 36 31: mean 35.333, var 16.333, n 3.
    got = obj.mean_z2({1: [30, 34]}, {1: [39, 36, 31]})
    want = (32 - 106 / 3) ** 2 / (8 / 2 + (49 / 3) / 3)
    assert got == pytest.approx(want, rel=1e-12)


def test_mean_z2_is_zero_when_the_means_agree_and_sums_over_counts():
    assert obj.mean_z2({1: [1, 3], 2: [0, 4]}, {1: [2, 2, 2], 2: [1, 3]}) == 0.0
    one = obj.mean_z2({1: [30, 34]}, {1: [39, 36, 31]})
    assert obj.mean_z2({1: [30, 34], 2: [30, 34]}, {1: [39, 36, 31], 2: [39, 36, 31]}) == \
        pytest.approx(2 * one)


def test_nll_prefers_a_twin_that_reproduces_a_bimodal_count():
    # 4 robots on the hardware: 6, 40, 39. A twin that also gathers or jams beats one that
    # always ends in the middle with the same mean.
    hw = {4: [6, 40, 39]}
    split = obj.nll({4: [5, 40, 38, 7, 39, 40]}, hw, 40)
    middle = obj.nll({4: [27, 29, 28, 30, 27, 29]}, hw, 40)
    assert split < middle


def test_t_interval_matches_student():
    m, lo, hi = obj.t_interval([1, 2, 3, 4])
    half = 3.182446305284263 * math.sqrt((5 / 3) / 4)
    assert (m, lo, hi) == pytest.approx((2.5, 2.5 - half, 2.5 + half))


@pytest.mark.parametrize("text,field", [
    ("pucks: 40\nduration: 240\ncounts: {1: [39]}\n", "counts.1"),
    ("pucks: 40\nduration: 240\ncounts: {1: [39, 41]}\n", "counts.1[1]"),
    ("pucks: 40\nduration: 0\ncounts: {1: [1, 2]}\n", "duration"),
    ("pucks: 40\nduration: 240\ncounts: {1: [1, 2]}\nnotes: x\n", "notes"),
])
def test_a_bad_hardware_file_names_its_field(tmp_path, text, field):
    f = tmp_path / "hw.yaml"
    f.write_text(text)
    with pytest.raises(InputError) as e:
        obj.load_hardware(f)
    assert f": {field}: " in str(e.value)
