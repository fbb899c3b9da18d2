"""Domain randomisation: `zumotwin run --randomize` and the experiment key `randomize:` draw the
register's unknowns inside their ranges, per (seed, trial, key), as register.draw does."""

import json
import os
import shlex
import subprocess
from pathlib import Path

import yaml

from zumotwin import register

ROOT = Path(__file__).resolve().parents[2]
REGISTER = ROOT / "worlds" / "calibration" / "unknowns.yaml"
TINY = ["--set", "robots.count=0", "pucks.count=0", "trial.duration=0.02", "trial.record_rate=0"]


def zumotwin(*args):
    return subprocess.run([os.environ["ZUMOTWIN_BIN"], *map(str, args)], capture_output=True,
                          text=True)


def drawn(tmp_path, name, *args):
    out = tmp_path / name
    r = zumotwin("run", ROOT / "worlds" / "line.yaml", "--out", out, *args)
    assert r.returncode == 0, r.stderr
    return yaml.safe_load((out / "randomized.yaml").read_text())


def test_run_draws_every_unknown_as_register_draw_does_and_repeats_per_seed(tmp_path):
    entries = register.load(REGISTER)
    a = drawn(tmp_path, "a", "--randomize", *TINY, "trial.seed=5")
    assert a == register.overrides(entries, register.draw(entries, 5, 0))
    assert drawn(tmp_path, "again", "--randomize", *TINY, "trial.seed=5") == a
    assert drawn(tmp_path, "other", "--randomize", *TINY, "trial.seed=6") != a


def test_a_subset_draws_only_its_keys_and_set_keys_keep_their_values(tmp_path):
    d = drawn(tmp_path, "cam", "--randomize", "camera,robots.controller.omega_max", *TINY,
              "camera.latency=0.03")
    cam = [e["key"] for e in register.load(REGISTER) if e["group"] == "camera"]
    assert set(d) == (set(cam) - {"camera.latency"}) | {"robots.controller.omega_max"}


def test_an_unknown_subset_name_is_one_line_and_exit_2(tmp_path):
    r = zumotwin("run", ROOT / "worlds" / "line.yaml", "--out", tmp_path / "x", "--randomize",
                 "optics", *TINY)
    assert r.returncode == 2 and r.stderr.startswith("zumotwin: --randomize: optics: ")
    assert not (tmp_path / "x").exists()


def test_an_experiment_randomizes_each_run_by_its_own_seed(tmp_path):
    exp = tmp_path / "rand.yaml"
    exp.write_text(yaml.safe_dump({
        "world": str(ROOT / "worlds" / "line.yaml"), "trials": 3, "seed": 11, "duration": 0.02,
        "set": {"robots.count": 0, "pucks.count": 0, "trial.record_rate": 0,
                "camera.latency": 0.03},
        "randomize": ["camera"]}))
    r = zumotwin("experiment", exp, "--out", tmp_path / "out", "-j", "2", "--no-plots", "-q")
    assert r.returncode == 0, r.stderr
    cam = [e for e in register.load(REGISTER) if e["group"] == "camera"
           and e["key"] != "camera.latency"]
    seen = []
    for t in range(3):
        run_dir = sorted((tmp_path / "out" / "runs").iterdir())[t]
        cmd = shlex.split((run_dir / "command").read_text())
        sets = dict(cmd[i + 1].split("=", 1) for i, a in enumerate(cmd) if a == "--set")
        assert "camera.latency=0.03" in " ".join(f"{k}={v}" for k, v in sets.items())
        want = register.draw(cam, register.derive_seed(11, 0, t, "trial"), t)
        got = {k: yaml.safe_load(sets[k]) for k in want}
        assert got == want
        for e in cam:
            assert e["range"][0] <= got[e["key"]] <= e["range"][1]
        seen.append(got)
    assert seen[0] != seen[1] != seen[2]
    # experiment.json names what was drawn, for the report's side-by-side Table I
    assert json.loads((tmp_path / "out" / "experiment.json").read_text())["randomize"] == ["camera"]


def test_an_experiment_naming_no_unknown_is_refused(tmp_path):
    exp = tmp_path / "bad.yaml"
    exp.write_text(yaml.safe_dump({"world": str(ROOT / "worlds" / "line.yaml"),
                                   "randomize": ["optics"]}))
    r = zumotwin("experiment", exp, "--out", tmp_path / "out")
    assert r.returncode == 2 and r.stderr.startswith(f"zumotwin: {exp}: randomize: ")
