"""scripts/lshape-interior.py on planted final states: pucks along the whole L cover it, pucks
piled on one arm do not, and the verdict compares the longest range with the middle one."""

import importlib.util
import json
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("lshape_interior",
                                              REPO / "scripts" / "lshape-interior.py")
li = importlib.util.module_from_spec(spec)
spec.loader.exec_module(li)

POINTS = [(0.62, 0.72), (0.62, 0.22), (1.02, 0.22)]  # worlds/fields/L/shape.yaml


def along_the_l(n):
    segs = li.pieces(POINTS)
    return [((a[0] + b[0]) / 2, (a[1] + b[1]) / 2) for a, b in segs][:n]


def folder(tmp_path, finals):
    """An lshape-like folder: one condition per puck range, the given final puck lists per run."""
    exp = {"world": str(REPO / "worlds" / "lshape.yaml"), "set": {},
           "conditions": [[str(r)] for r in finals]}
    tmp_path.mkdir(parents=True)
    (tmp_path / "experiment.json").write_text(json.dumps(exp))
    for c, runs in enumerate(finals.values()):
        for t, pucks in enumerate(runs):
            d = tmp_path / "runs" / f"c{c:03d}-t{t:02d}"
            d.mkdir(parents=True)
            (d / "summary.json").write_text(json.dumps({"pucks": [list(p) for p in pucks]}))
    return tmp_path


def test_pucks_along_the_whole_l_cover_it_and_pucks_on_one_arm_cover_that_arm():
    segs = li.pieces(POINTS)
    assert len(segs) == 18  # 0.5 m + 0.4 m in 0.05 m pieces
    assert li.coverage(along_the_l(18), segs, 0.1007) == 1.0
    foot_beyond_the_corner = [(0.695 + 0.05 * k, 0.22) for k in range(7)]  # piece midpoints
    assert abs(li.coverage(foot_beyond_the_corner, segs, 0.1007) - 7 / 18) < 1e-9


ACROSS = [(0.70 + 0.02 * k, 0.55 - 0.02 * k) for k in range(10)]  # the inner corner's diagonal


def test_pucks_across_the_inner_corner_count_as_interior_and_pucks_on_the_stroke_do_not():
    segs = li.pieces(POINTS)
    assert li.interior(ACROSS, POINTS, segs, 0.1007) == 1.0
    assert li.interior(along_the_l(18), POINTS, segs, 0.1007) == 0.0
    outside = [(0.3, 0.5), (1.3, 0.6), (0.8, 0.1)]  # beyond the L's arms
    assert li.interior(outside, POINTS, segs, 0.1007) == 0.0


def test_the_verdict_holds_only_when_the_longest_range_gathers_across_the_interior(tmp_path,
                                                                                  capsys):
    along, across = along_the_l(18), along_the_l(8) + ACROSS
    li.report(folder(tmp_path / "a", {0.726: [across, across, across],
                                      0.173: [along, along, along_the_l(16) + ACROSS[:2]]}))
    out = capsys.readouterr().out
    assert "holds (0.726 m: 0.56, 0.173 m: 0.04)" in out and "does not hold" not in out
    li.report(folder(tmp_path / "b", {0.726: [along, along, along],
                                      0.173: [along, along, along_the_l(16) + ACROSS[:2]]}))
    assert "does not hold" in capsys.readouterr().out


def test_a_folder_without_its_runs_is_one_line_naming_it_and_exit_2(tmp_path, capsys):
    shipped = folder(tmp_path / "shipped", {0.726: [], 0.173: []})  # runs.csv only, no runs/
    assert li.main([str(shipped)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"zumotwin: {shipped}: runs: ")
