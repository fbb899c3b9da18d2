"""The figures README.md and docs/benchmark.md state about the default trial and study 4 are the
ones the suite pins: the default trial's and the quick start's golden results
(tests/data/golden/results.json, which Golden.* checks against fresh runs of worlds/line.yaml
without and with worlds/profiles/calibrated.yaml) and the example report's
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


def golden(key):
    return json.loads((ROOT / "tests/data/golden/results.json").read_text())[key]


def test_readme_states_the_default_trials_golden_results_with_both_profiles():
    readme = text("README.md")
    world = (ROOT / "worlds/line.yaml").read_text()
    assert "\nprofile: worlds/profiles/calibrated.yaml\n" in world
    q = golden("default_trial")  # worlds/line.yaml as shipped: the calibrated profile
    assert f"**{q['pucks_in_goal']} of 40 pucks in or touching the goal** " \
           f"({q['pucks_wholly_in_goal']} wholly inside), {q['stuck_events']} stuck events and " \
           f"state hash **{q['state_hash']}**" in readme
    quickstart = text("scripts/quickstart.sh")
    assert "./build/zumotwin run worlds/line.yaml --out out/line" in quickstart
    g = golden("published_trial")
    assert "`./build/zumotwin run worlds/line.yaml --profile worlds/profiles/published.yaml " \
           "--out /tmp/q`" in readme
    assert f"**{g['pucks_in_goal']} of 40** ({g['pucks_wholly_in_goal']} wholly inside), " \
           f"{g['stuck_events']} stuck events, state hash **{g['state_hash']}**" in readme


def test_benchmark_states_the_published_trials_golden_results():
    g = golden("published_trial")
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


def test_readme_states_study_4s_means_from_the_example_report_for_both_profiles():
    readme = text("README.md")
    for folder in ("docs/example-report/hardware-calibrated", "docs/example-report/hardware"):
        m = final_means(folder)
        assert " / ".join(f"{m[n]:.1f}" for n in (1, 2, 3, 4)) in readme, folder
    assert "`zumotwin experiment worlds/experiments/hardware.yaml --profile " \
           "worlds/profiles/calibrated.yaml`" in readme
