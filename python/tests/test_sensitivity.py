"""zumotwin sensitivity: the Morris design, a planted effect ranked right, bad input, resume."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from zumotwin import sensitivity

PYTHON_DIR = Path(__file__).resolve().parents[1]


def test_every_morris_step_moves_one_factor_by_delta_inside_the_cube():
    trajs, changed = sensitivity.morris_trajectories(k=5, r=6, p=4, seed=3)
    assert len(trajs) == 6
    for pts, order in zip(trajs, changed):
        assert pts.shape == (6, 5) and sorted(order) == list(range(5))
        assert ((pts >= 0) & (pts <= 1)).all()
        for j, i in enumerate(order):
            d = pts[j + 1] - pts[j]
            assert np.count_nonzero(d) == 1 and abs(d[i]) == pytest.approx(2 / 3)


def tiny_study(tmp_path, **extra):
    """No robots, 40 pucks placed at random on the line world for 0.04 s: pucks.count decides
    how many lie on the goal, camera.latency (no camera) does nothing."""
    reg = tmp_path / "reg.yaml"
    reg.write_text(yaml.safe_dump({"unknowns": [
        {"key": "camera.latency", "unit": "s", "kind": "real", "range": [0.0, 0.06],
         "value": 0.03, "source": "test", "group": "camera"},
        {"key": "pucks.count", "unit": "-", "kind": "int", "range": [0, 40], "value": 40,
         "source": "test", "group": "geometry"}]}))
    doc = {"register": str(reg), "trajectories": 3, "levels": 4, "design_seed": 5,
           "evaluation": {"trials": 1, "seed": 3, "counts": [0], "duration": 0.04}}
    doc.update(extra)
    cal = tmp_path / "sens.yaml"
    cal.write_text(yaml.safe_dump(doc))
    return cal


def zumotwin_sensitivity(*args):
    env = dict(os.environ, PYTHONPATH=str(PYTHON_DIR))
    return subprocess.run([sys.executable, "-m", "zumotwin.sensitivity", *map(str, args)],
                          capture_output=True, text=True, env=env)


def read_effects(path):
    rows = [line.split(",") for line in path.read_text().splitlines()[1:]]
    return {(r[0], r[1]): float(r[2]) for r in rows}


def test_a_planted_effect_ranks_first_and_a_dead_key_gets_nothing(tmp_path):
    out = tmp_path / "out"
    r = zumotwin_sensitivity(tiny_study(tmp_path), "--out", out, "-j", "2")
    assert r.returncode == 0, r.stderr
    mu = read_effects(out / "effects.csv")
    assert mu[("pucks.count", "pucks_0")] > mu[(sensitivity.DUMMY, "pucks_0")]
    assert mu[("camera.latency", "pucks_0")] == 0.0
    assert not (out / "effects-partial.csv").exists()
    assert (out / "effects.png").stat().st_size > 0
    md = (out / "effects.md").read_text()
    assert md.index("| 1 | pucks.count |") < md.index("camera.latency")


def test_a_killed_study_resumes_with_only_the_missing_points_and_keeps_its_folder(tmp_path):
    cal, out = tiny_study(tmp_path, trajectories=1), tmp_path / "out"
    assert zumotwin_sensitivity(cal, "--out", out).returncode == 0
    import shutil
    shutil.rmtree(out / "points" / "p0002")
    (out / "effects.csv").unlink()
    r = zumotwin_sensitivity(cal, "--out", out)
    assert r.returncode == 0 and "3 done, 1 to run" in r.stderr
    assert (out / "effects.csv").exists()
    # another study in the same folder is refused
    (tmp_path / "other").mkdir()
    r = zumotwin_sensitivity(tiny_study(tmp_path / "other", trajectories=2), "--out", out)
    assert r.returncode == 2 and "another sensitivity study" in r.stderr


def test_bad_input_is_one_line_exit_2_and_no_folder(tmp_path):
    for field, bad in (("trajectories", 0), ("levels", 3), ("factors", ["optics"])):
        out = tmp_path / f"out-{field}"
        r = zumotwin_sensitivity(tiny_study(tmp_path, **{field: bad}), "--out", out)
        assert r.returncode == 2, (field, r.stderr)
        assert len(r.stderr.strip().splitlines()) == 1 and f"{field}" in r.stderr
        assert not out.exists()


def test_the_shipped_study_files_load():
    keys = sensitivity.register.world_keys(os.environ["ZUMOTWIN_BIN"])
    for f in sorted((sensitivity.ROOT / "worlds" / "calibration").glob("sensitivity-*.yaml")):
        cfg = sensitivity.load_config(f, keys)
        assert cfg["trajectories"] >= 1 and cfg["entries"], f


def test_ranges_narrow_a_factor_inside_the_register_and_reject_one_outside(tmp_path):
    keys = sensitivity.register.world_keys(os.environ["ZUMOTWIN_BIN"])
    cfg = sensitivity.load_config(
        tiny_study(tmp_path, ranges={"pucks.count": {"range": [10, 20]}}), keys)
    counts = next(e for e in cfg["entries"] if e["key"] == "pucks.count")
    assert counts["range"] == [10, 20] and counts["group"] == "geometry"
    design = sensitivity.build_design(cfg)
    assert {p["values"]["pucks.count"] for p in design["points"]} <= set(range(10, 21))
    for ranges, field in (({"pucks.count": {"range": [10, 50]}}, "ranges.pucks.count.range"),
                          ({"robots.count": {"range": [1, 2]}}, "ranges.robots.count")):
        out = tmp_path / "out"
        r = zumotwin_sensitivity(tiny_study(tmp_path, ranges=ranges), "--out", out)
        assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
        assert f": {field}: " in r.stderr and not out.exists()
