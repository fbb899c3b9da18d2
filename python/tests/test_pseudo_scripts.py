"""scripts/pseudo-table1.py and scripts/pseudo-verdict.py on planted folders: a robots.count
experiment becomes a Table I file, and a winner is judged against a hidden profile."""

import json
import subprocess
import sys
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[2]


def script(name, *args):
    return subprocess.run([sys.executable, str(REPO / "scripts" / name), *map(str, args)],
                          capture_output=True, text=True)


def test_an_experiment_folder_becomes_a_table_i_file_in_trial_order(tmp_path):
    (tmp_path / "experiment.json").write_text(json.dumps({
        "name": "truth", "keys": ["robots.count"], "conditions": [["1"], ["2"]], "trials": 2,
        "base_seed": 5, "duration": 240.0, "set": {"pucks.count": "40"}}))
    (tmp_path / "runs.csv").write_text(
        "condition,trial,status,pucks_in_goal\n1,1,ok,7\n0,1,ok,31\n0,0,ok,30\n1,0,ok,9\n")
    done = script("pseudo-table1.py", tmp_path, tmp_path / "t.yaml")
    assert done.returncode == 0, done.stderr
    doc = yaml.safe_load((tmp_path / "t.yaml").read_text())
    assert doc == {"pucks": 40, "duration": 240, "counts": {1: [30, 31], 2: [9, 7]}}


def test_a_missing_run_is_one_line_and_no_table(tmp_path):
    (tmp_path / "experiment.json").write_text(json.dumps({
        "name": "truth", "keys": ["robots.count"], "conditions": [["1"]], "trials": 2,
        "base_seed": 5, "duration": 240.0, "set": {}}))
    (tmp_path / "runs.csv").write_text("condition,trial,status,pucks_in_goal\n0,0,ok,30\n")
    done = script("pseudo-table1.py", tmp_path, tmp_path / "t.yaml")
    assert done.returncode != 0 and done.stderr.startswith("zumotwin: ")
    assert not (tmp_path / "t.yaml").exists()


def planted(tmp_path, fitted_friction, fresh):
    (tmp_path / "cal").mkdir()
    (tmp_path / "cal" / "confirm.json").write_text(json.dumps([{
        "trial": 3, "fresh": {"nll": 10.0},
        "params": {"physics.wall_friction": fitted_friction, "arena.field": "a.png"},
        "design": {"1": {"pucks_in_goal": fresh}}}]))
    (tmp_path / "truth.yaml").write_text("physics.wall_friction: 0.2\narena.field: a.png\n")
    (tmp_path / "t.yaml").write_text("pucks: 40\nduration: 240\ncounts:\n  1: [20, 22, 24]\n")
    return script("pseudo-verdict.py", tmp_path / "cal", tmp_path / "truth.yaml",
                  tmp_path / "t.yaml", "--tolerance", "physics.wall_friction=0.05")


def test_a_winner_near_the_truth_and_inside_the_interval_passes(tmp_path):
    out = planted(tmp_path, 0.23, [21, 23]).stdout
    assert "intervals at every count: holds" in out and "tolerances: holds" in out


def test_a_winner_off_the_truth_or_outside_the_interval_fails(tmp_path):
    out = planted(tmp_path, 0.3, [35, 36]).stdout
    assert "intervals at every count: does not hold" in out
    assert "tolerances: does not hold" in out
