"""The figures README.md and docs/benchmark.md state about the default trial and study 4 are the
ones the suite pins: the default trial's golden results (tests/data/golden/results.json, which
Golden.* checks against a fresh run of `zumotwin run worlds/line.yaml`) and the example report's
aggregate.csv (`zumotwin experiment worlds/experiments/hardware.yaml`, whose runs Golden.* also
pins). A figure that drifts from them fails here."""
import csv
import json
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[2]


def text(rel):
    """The file with its line breaks and runs of spaces folded into one space."""
    return re.sub(r"\s+", " ", (ROOT / rel).read_text())


def default_trial():
    return json.loads((ROOT / "tests/data/golden/results.json").read_text())["default_trial"]


def test_readme_states_the_default_trials_golden_results():
    g = default_trial()
    readme = text("README.md")
    assert f"**{g['pucks_in_goal']} of 40 pucks in or touching the goal**" in readme
    assert f"(proportion {g['pucks_in_goal'] / 40:.3f}, {g['pucks_wholly_in_goal']} wholly inside)" in readme
    assert f"{g['stuck_events']} stuck events" in readme
    assert f"state hash **{g['state_hash']}**" in readme
    assert "`./build/zumotwin run worlds/line.yaml --out /tmp/q`" in readme


def test_benchmark_states_the_default_trials_golden_results():
    g = default_trial()
    bench = text("docs/benchmark.md")
    assert f"state hash {g['state_hash']}, {g['pucks_in_goal']} of 40 pucks in or touching the goal" in bench
    assert f"({g['pucks_wholly_in_goal']} wholly inside), {g['stuck_events']} stuck events, " \
           f"{g['recovery_episodes']} recovery episodes" in bench


def final_means(report):
    """Mean pucks in the goal at the last time of each robot count."""
    rows = list(csv.DictReader((ROOT / report / "aggregate.csv").open()))
    last = {}
    for r in rows:
        n, t = int(r["robots.count"]), float(r["time"])
        if n not in last or t > last[n][0]:
            last[n] = (t, float(r["pucks_in_goal_mean"]))
    return {n: m for n, (_, m) in last.items()}


def test_readme_states_study_4s_means_from_the_example_report():
    means = final_means("docs/example-report/hardware")
    readme = text("README.md")
    assert f"One robot ends with {means[1]:.1f} of 40 pucks" in readme
    swarm = [means[n] for n in (2, 3, 4)]
    assert f"2-4 robots get {round(min(swarm))}-{round(max(swarm))}" in readme
    assert "`zumotwin experiment worlds/experiments/hardware.yaml`" in readme
