"""evaluate.py: one candidate on the Table I design, with the same seeds for every candidate."""

import yaml

from zumotwin import evaluate, register


def test_the_experiment_is_table_i_with_the_candidates_keys_added():
    text = evaluate.experiment_text({"camera.latency": 0.05}, trials=3, seed=4,
                                    counts=(1, 2, 3, 4), duration=240)
    doc = yaml.safe_load(text)
    hw = yaml.safe_load(evaluate.TABLE_I_EXPERIMENT.read_text())
    assert doc["world"] == str(evaluate.ROOT / "worlds" / "line.yaml")
    assert doc["set"] == dict(hw["set"], **{"camera.latency": 0.05})
    assert doc["grid"] == {"robots.count": [1, 2, 3, 4]}
    assert (doc["trials"], doc["seed"], doc["duration"]) == (3, 4, 240.0)


def test_two_candidates_run_the_same_seeds_and_read_back_per_count(tmp_path):
    kw = dict(trials=2, seed=9, counts=(0, 1), duration=0.2)
    a = evaluate.evaluate({"camera.latency": 0.02}, tmp_path / "a", **kw)
    b = evaluate.evaluate({"camera.latency": 0.06}, tmp_path / "b", **kw)
    assert sorted(a) == [0, 1]
    for c in (0, 1):
        assert a[c]["seeds"] == b[c]["seeds"]
        assert len(a[c]["pucks_in_goal"]) == len(a[c]["stuck_events"]) == 2
    # the seeds are the runner's deriveSeed(seed, condition, trial, "trial"), as register.py
    # computes core/rng.hpp's streams
    assert a[1]["seeds"] == [register.derive_seed(9, 1, t, "trial") for t in (0, 1)]
    # no robot: nothing moves, the same pucks lie on the goal in both
    assert a[0]["pucks_in_goal"] == b[0]["pucks_in_goal"]


def test_an_evaluation_called_again_resumes_and_runs_nothing(tmp_path):
    kw = dict(trials=1, seed=2, counts=(0,), duration=0.1)
    first = evaluate.evaluate({}, tmp_path / "e", **kw)
    runs = next((tmp_path / "e" / "out" / "runs").iterdir())
    stamp = (runs / "summary.json").stat().st_mtime_ns
    assert evaluate.evaluate({}, tmp_path / "e", **kw) == first
    assert (runs / "summary.json").stat().st_mtime_ns == stamp
