"""zumotwin equivalence on a tiny study: identical sides are equivalent, a planted difference is not."""

import subprocess
from pathlib import Path

import pandas as pd
import pytest
import yaml

from zumotwin import common, equivalence

ROOT = Path(__file__).resolve().parents[2]


def tiny_study(tmp_path):
    # One robot for 2 s among 100 pucks: the score is mostly where placement put the pucks
    # (about 6 lie on the goal, +- 2.5), and runs take well under a second each.
    exp = tmp_path / "tiny.yaml"
    exp.write_text(f"""name: tiny
world: {ROOT / 'worlds/line.yaml'}
set:
  pucks.count: 100
  trial.record_rate: 0
grid:
  robots.count: [1]
trials: 8
seed: 3
duration: 2
""")
    return exp


def run(args):
    return subprocess.run([common.zumotwin_binary(), "equivalence", *map(str, args)],
                          capture_output=True, text=True, cwd=ROOT)


@pytest.fixture(scope="module")
def same(tmp_path_factory):
    """Both sides run at full: the method's control (identical settings, identical runs)."""
    tmp = tmp_path_factory.mktemp("same")
    exp, out = tiny_study(tmp), tmp / "same"
    r = run([exp, "--out", out, "--fast-fidelity", "full", "--margin", "5"])
    assert r.returncode == 0, r.stderr
    return exp, out


def test_identical_sides_are_equivalent(same):
    _, out = same
    t = pd.read_csv(out / "equivalence.csv")
    assert len(t) == 1 and t.verdict[0] == "equivalent"
    assert t["diff"][0] == 0 and t.ks_p[0] == 1.0
    md = (out / "equivalence.md").read_text()
    assert "| full | full | 250 | 8 |" in md and "| compared | full | 250 | 8 |" in md


def test_planted_difference_is_not_equivalent(same, tmp_path):
    # The compared side gets 5 pucks instead of 100: about 0.3 on the goal against 6. The full
    # side is the control's, reused by seed.
    exp, first = same
    out = tmp_path / "planted"
    r = run([exp, "--out", out, "--full", first / "full", "--fast-fidelity", "full",
             "--margin", "2", "--fast-set", "pucks.count=5"])
    assert r.returncode == 0, r.stderr
    t = pd.read_csv(out / "equivalence.csv")
    assert t.verdict[0].startswith("not equivalent")
    assert t.ci90_high[0] < -2


def test_reused_full_side_is_matched_by_seed(same, tmp_path):
    # Only the full runs whose seeds the other side ran count; the full side is not run again.
    exp, first = same
    out = tmp_path / "reuse"
    r = run([exp, "--out", out, "--full", first / "full", "--trials", "3",
             "--fast-fidelity", "full"])
    assert r.returncode == 0, r.stderr
    t = pd.read_csv(out / "equivalence.csv")
    assert t.n_full[0] == 3 and t.n_fast[0] == 3
    assert not (out / "full").exists()


def test_two_existing_sides_are_compared_without_running_either(same, tmp_path):
    # The control's two folders, given as they are: nothing runs, and the table is the control's.
    exp, first = same
    out = tmp_path / "both"
    r = run([exp, "--out", out, "--full", first / "full", "--compared", first / "fast",
             "--fast-fidelity", "full", "--margin", "5"])
    assert r.returncode == 0, r.stderr
    assert not (out / "full").exists() and not (out / "fast").exists()
    a = pd.read_csv(out / "equivalence.csv")
    b = pd.read_csv(first / "equivalence.csv")
    assert a.drop(columns="ks_p").equals(b.drop(columns="ks_p")) and a.verdict[0] == "equivalent"


def test_sides_pooled_from_folders_of_other_seeds_give_the_whole_table(same, tmp_path):
    # The control's runs split in two folders a side (trials 0-3 and 4-7, other seeds): pooled,
    # they are the control's table; the same folder twice is one line and exit 2.
    exp, first = same
    halves = {}
    for side in ("full", "fast"):
        runs = pd.read_csv(first / side / "runs.csv")
        for name, part in (("a", runs[runs.trial < 4]), ("b", runs[runs.trial >= 4])):
            folder = tmp_path / f"{side}-{name}"
            folder.mkdir()
            part.to_csv(folder / "runs.csv", index=False)
            halves[side, name] = folder
    r = run([exp, "--out", tmp_path / "pooled", "--full", halves["full", "a"], "--full",
             halves["full", "b"], "--compared", halves["fast", "a"], "--compared",
             halves["fast", "b"], "--fast-fidelity", "full", "--margin", "5"])
    assert r.returncode == 0, r.stderr
    a = pd.read_csv(tmp_path / "pooled" / "equivalence.csv")
    b = pd.read_csv(first / "equivalence.csv")
    assert a.drop(columns="ks_p").equals(b.drop(columns="ks_p"))
    twice = run([exp, "--out", tmp_path / "twice", "--full", halves["full", "a"], "--full",
                 halves["full", "a"], "--compared", first / "fast", "--fast-fidelity", "full"])
    assert twice.returncode == 2 and twice.stderr.count("\n") == 1
    assert f"{halves['full', 'a']}: seed: a seed already in another full folder" in twice.stderr
    assert not (tmp_path / "twice" / "equivalence.md").exists()


def test_health_gives_each_sides_mean_share_of_pucks_lifted(same, tmp_path):
    # The control's runs lie flat (no puck on another); the compared copy is made to say a
    # quarter of its pucks rode on others, and the table says so beside full's none.
    exp, first = same
    lifted = tmp_path / "lifted"
    lifted.mkdir()
    runs = pd.read_csv(first / "fast" / "runs.csv")
    assert set(runs.lifted_puck_fraction) == {0.0}
    runs["lifted_puck_fraction"] = 0.25
    runs.to_csv(lifted / "runs.csv", index=False)
    r = run([exp, "--out", tmp_path / "eq", "--full", first / "full", "--compared", lifted,
             "--fast-fidelity", "full", "--margin", "5"])
    assert r.returncode == 0, r.stderr
    health = (tmp_path / "eq" / "equivalence.md").read_text().split("Health per side")[1]
    assert "mean % pucks lifted | run s (sum of wall times) |" in health
    rows = {line.split(" | ")[0]: line.split(" | ") for line in health.splitlines()
            if line.startswith("| full") or line.startswith("| compared")}
    assert rows["| full"][-2] == "0.00" and rows["| compared"][-2] == "25.00"


def test_fast_side_runs_say_their_fidelity(same, tmp_path):
    exp, first = same
    out = tmp_path / "fast"
    r = run([exp, "--out", out, "--full", first / "full", "--trials", "2", "--margin", "40"])
    assert r.returncode == 0, r.stderr
    runs = pd.read_csv(out / "fast" / "runs.csv")
    assert set(runs.physics_fidelity) == {"fast"}
    assert set(runs.physics_rate_hz) == {200.0}  # fast's own rate (docs/fidelity.md)
    assert set(pd.read_csv(first / "full" / "runs.csv").physics_fidelity) == {"full"}


def test_side_files_name_a_profile_beside_the_experiment_by_absolute_path(tmp_path):
    # The sides' files are written into the output folder, where the experiment's relative
    # profile path would name nothing.
    study = tmp_path / "study"
    study.mkdir()
    (study / "mine.yaml").write_text("drive.track_friction: 0.9\n")
    exp = {"name": "t", "world": str(ROOT / "worlds/line.yaml"), "profile": "mine.yaml"}
    side = equivalence.side_experiment(study / "t.yaml", exp, "full", "full", {}, tmp_path / "o")
    written = yaml.safe_load(side.read_text())
    assert written["profile"] == str((study / "mine.yaml").resolve())
    assert written["set"]["physics.fidelity"] == "full"


def test_bad_margin_is_one_line_and_exit_2(tmp_path):
    r = run([tiny_study(tmp_path), "--out", tmp_path / "x", "--margin", "0"])
    assert r.returncode == 2
    assert r.stderr.strip().splitlines() == ["zumotwin: --margin: 0.0: a positive number"]


def test_tost_and_power_match_hand_figures():
    # diff 0, se 1, df large: p = P(T > 4) ~ 3e-5; power at se = 10 sqrt(2/150), margin 4: 0.93.
    assert equivalence.tost(0.0, 1.0, 1e6, 4.0) == pytest.approx(3.17e-5, rel=1e-2)
    assert equivalence.power_at_zero(10.0, 150, 150, 4.0) == pytest.approx(0.93, abs=0.01)


def skirt_bench(out, skirt, fidelity):
    r = subprocess.run([common.zumotwin_binary(), "skirt-bench", skirt, "--scenario", "clearance",
                        "--trials", "6", "--render-width", "0", "--fidelity", fidelity,
                        "--out", out], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    return out


def test_bench_compares_two_skirt_benches_cell_by_cell(tmp_path):
    skirt = ROOT / "worlds/skirt/skirts/default.yaml"
    full = skirt_bench(tmp_path / "full", skirt, "full")
    fast = skirt_bench(tmp_path / "fast", skirt, "fast")
    assert "physics.fidelity fast" in (fast / "bench.md").read_text()
    r = run(["--bench", full, fast, "--out", tmp_path / "eq", "--margin", "0.1"])
    assert r.returncode == 0, r.stderr
    t = pd.read_csv(tmp_path / "eq" / "equivalence.csv")
    # The default skirt keeps the 4x4 plate out in every trial at both fidelities.
    assert list(zip(t.skirt, t.scenario, t.n_full, t.mean_full, t.mean_fast, t.verdict)) == [
        ("default", "clearance", 6, 1.0, 1.0, "equivalent")]
    # bench.csv records escapes only: the other health cells say "not recorded", not "nan".
    health = (tmp_path / "eq" / "equivalence.md").read_text().split("Health per side")[1]
    assert "| compared | fast | — | 6 | 0 | — |" in health and "nan" not in health


def test_bench_with_a_planted_skirt_difference_is_not_equivalent(tmp_path):
    # The compared side's "default" skirt is lifted 12 mm: the plate slips under it every trial.
    lifted = tmp_path / "lifted.yaml"
    lifted.write_text("name: default\nstyle: tangent\nclearance: 0.012\n")
    full = skirt_bench(tmp_path / "full", ROOT / "worlds/skirt/skirts/default.yaml", "full")
    fast = skirt_bench(tmp_path / "fast", lifted, "fast")
    r = run(["--bench", full, fast, "--out", tmp_path / "eq", "--margin", "0.1"])
    assert r.returncode == 0, r.stderr
    t = pd.read_csv(tmp_path / "eq" / "equivalence.csv")
    assert t.mean_full[0] == 1.0 and t.mean_fast[0] == 0.0
    assert t.verdict[0] == "not equivalent (different)"


def test_bench_without_a_bench_csv_is_one_line_and_exit_2(tmp_path):
    r = run(["--bench", tmp_path, tmp_path, "--out", tmp_path / "eq"])
    assert r.returncode == 2
    assert r.stderr.strip().splitlines() == [
        f"zumotwin: {tmp_path}: bench.csv: a skirt-bench folder (zumotwin skirt-bench)"]
    assert not (tmp_path / "eq").exists()
