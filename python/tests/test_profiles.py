"""Profiles against the register: a value outside an unknown's range is refused unless allowed,
and the summary and runs.csv record which profile (file and content hash) a run used."""

import csv
import json
import os
import subprocess
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
LINE = ROOT / "worlds" / "line.yaml"
TINY = ["--set", "robots.count=1", "pucks.count=0", "trial.duration=0.1", "trial.record_rate=0"]


def zumotwin(*args):
    return subprocess.run([os.environ["ZUMOTWIN_BIN"], *map(str, args)], capture_output=True,
                          text=True)


def profile(tmp_path, values, name="p.yaml"):
    p = tmp_path / name
    p.write_text(yaml.safe_dump(values))
    return p


def test_a_profile_value_outside_its_register_range_exits_2_naming_file_key_and_range(tmp_path):
    p = profile(tmp_path, {"camera.latency": 0.03, "robots.controller.omega_max": 9.0})
    r = zumotwin("run", LINE, "--profile", p, "--out", tmp_path / "out", *TINY)
    assert r.returncode == 2
    assert r.stderr.startswith(f"zumotwin: {p}: robots.controller.omega_max: inside the "
                               "register's range [2, 6.25] rad/s")
    assert len(r.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_allow_outside_range_runs_it_and_the_summary_names_the_profile_and_its_hash(tmp_path):
    p = profile(tmp_path, {"robots.controller.omega_max": 9.0})
    r = zumotwin("run", LINE, "--profile", p, "--allow-outside-range", "--out", tmp_path / "out",
                 *TINY)
    assert r.returncode == 0, r.stderr
    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert s["profile"] == str(p) and len(s["profile_hash"]) == 16
    q = profile(tmp_path, {"robots.controller.omega_max": 9.5}, "q.yaml")
    zumotwin("run", LINE, "--profile", q, "--allow-outside-range", "--out", tmp_path / "q", *TINY)
    assert json.loads((tmp_path / "q" / "summary.json").read_text())["profile_hash"] != \
        s["profile_hash"]


def tiny_experiment(tmp_path):
    """An experiment of 2 empty 0.05 s trials naming the published profile: (file, its map)."""
    exp = tmp_path / "e.yaml"
    doc = {"world": str(LINE), "profile": str(ROOT / "worlds" / "profiles" / "published.yaml"),
           "set": {"robots.count": 0, "pucks.count": 0, "trial.record_rate": 0},
           "trials": 2, "duration": 0.05}
    exp.write_text(yaml.safe_dump(doc))
    return exp, doc


def test_an_experiments_profile_is_checked_and_recorded_in_runs_csv(tmp_path):
    exp, doc = tiny_experiment(tmp_path)
    r = zumotwin("experiment", exp, "--out", tmp_path / "out", "-j", "2", "-q", "--no-plots")
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(tmp_path / "out" / "runs.csv", encoding="utf-8")))
    assert {row["profile"] for row in rows} == {doc["profile"]}
    assert len({row["profile_hash"] for row in rows}) == 1
    bad = profile(tmp_path, {"camera.robot_range": 0.5}, "bad.yaml")
    exp.write_text(yaml.safe_dump(dict(doc, profile=str(bad))))
    r = zumotwin("experiment", exp, "--out", tmp_path / "out2")
    assert r.returncode == 2 and r.stderr.startswith(f"zumotwin: {bad}: camera.robot_range: ")
    assert not (tmp_path / "out2").exists()


def test_experiment_profile_option_replaces_the_files_profile_for_every_run(tmp_path):
    exp, _ = tiny_experiment(tmp_path)
    p = profile(tmp_path, {"camera.latency": 0.05})
    r = zumotwin("experiment", exp, "--profile", p, "--out", tmp_path / "out", "-j", "2", "-q",
                 "--no-plots")
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(tmp_path / "out" / "runs.csv", encoding="utf-8")))
    assert {row["profile"] for row in rows} == {str(p)}
    bad = profile(tmp_path, {"camera.latency": 0.5}, "bad.yaml")
    r = zumotwin("experiment", exp, "--profile", bad, "--out", tmp_path / "bad", "-q")
    assert r.returncode == 2 and r.stderr.startswith(f"zumotwin: {bad}: camera.latency: inside")
    assert not (tmp_path / "bad").exists()
