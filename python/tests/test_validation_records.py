"""Malformed hardware trial records: one line naming the file, the record and the field, exit 2,
and nothing written."""
import os
import subprocess
from pathlib import Path

import pytest

from zumotwin import common, records
from zumotwin import validate as validate_mod

ROOT = Path(__file__).resolve().parents[2]
WORLD = ROOT / "worlds" / "line.yaml"

GOOD = {
    "start": "{robots: [[0.5, 0.4, 0.0]], pucks: [[0.8, 0.5], [1.0, 0.3, 0.2]]}",
    "goal": "{4: 1}",
}


def write(tmp_path, start=GOOD["start"], goal=GOOD["goal"], extra=""):
    f = tmp_path / "lab.yaml"
    f.write_text(f"defaults:\n  world: {WORLD}\n  duration: 4\n"
                 f"  uncertainty: {{position: 0.005, yaw: 0.05}}\n"
                 f"records:\n  - id: ok-1\n    start: {GOOD['start']}\n    pucks_in_goal: {{4: 0}}\n"
                 f"  - id: t03\n    start: {start}\n    pucks_in_goal: {goal}\n{extra}")
    return f


def validate(*args):
    return subprocess.run([os.environ["ZUMOTWIN_BIN"], "validate", *map(str, args)],
                          capture_output=True, text=True)


def test_a_well_formed_record_loads_with_its_defaults(tmp_path):
    recs = records.load_records(write(tmp_path))
    assert [r.id for r in recs] == ["ok-1", "t03"]
    assert recs[1].duration == 4 and recs[1].uncertainty.position == 0.005
    assert recs[1].start_pucks[0] == [0.8, 0.5] and recs[1].pucks_in_goal == {4.0: 1}


@pytest.mark.parametrize("case, line", [
    (dict(start="{robots: [[]], pucks: [[0.8, 0.5]]}"),  # a pose with its three numbers missing
     "records[t03].start.robots[0]: a pose [x, y, yaw] (m, m, rad), got 0 numbers"),
    (dict(goal="{300: 1}"),  # a time past the duration
     "records[t03].pucks_in_goal[300]: a time in (0, duration = 4] s, got 300"),
    (dict(start="{robots: [[0.5, 0.4, 0.0]], pucks: [[0.8, 0.5], [2.5, 0.3]]}"),  # off the screen
     # (worlds/line.yaml's calibrated walls stand 1 cm outside the lit area)
     "records[t03].start.pucks[1]: a position inside the arena, x in [-0.01, 1.659] m and y in "
     "[-0.01, 0.938] m, got (2.5, 0.3)"),
])
def test_a_malformed_record_is_one_line_naming_record_and_field_and_nothing_written(
        tmp_path, case, line):
    f = write(tmp_path, **case)
    r = validate(f, "--out", tmp_path / "out")
    assert r.returncode == 2
    assert r.stderr == f"zumotwin: {f}: {line}\n"
    assert not (tmp_path / "out").exists()


def test_an_end_puck_off_the_screen_is_caught_too(tmp_path):
    f = write(tmp_path, extra="    end: {pucks: [[0.8, 0.5], [0.3, -0.2]]}\n")
    r = validate(f, "--out", tmp_path / "out")
    assert r.returncode == 2
    assert r.stderr == (f"zumotwin: {f}: records[t03].end.pucks[1]: a position inside the "
                        "arena, x in [-0.01, 1.659] m and y in [-0.01, 0.938] m, got (0.3, -0.2)\n")


def test_an_unknown_profile_key_is_reported_against_the_record(tmp_path):
    (tmp_path / "p.yaml").write_text("robots.controller.no_such_key: 3\n")
    f = write(tmp_path, extra="    profile: p.yaml\n")
    r = validate(f, "--out", tmp_path / "out")
    assert r.returncode == 2
    assert r.stderr.startswith(f"zumotwin: {f}: records[t03].profile: ")
    assert len(r.stderr.splitlines()) == 1


@pytest.mark.parametrize("body, field", [
    ("records: []", "records"),
    ("records:\n  - {id: a, world: nowhere.yaml, duration: 4, start: {robots: [], pucks: []}}",
     "records[a].world"),
    ("records:\n  - {id: a b}", "records[0].id"),
])
def test_structural_errors_name_their_field(tmp_path, body, field):
    f = tmp_path / "r.yaml"
    f.write_text(body + "\n")
    with pytest.raises(common.InputError) as e:
        records.load_records(f)
    assert e.value.field == field


def test_the_shipped_example_record_is_well_formed_and_its_start_accepted_by_the_twin():
    f = ROOT / "worlds" / "validation" / "example-record.yaml"
    recs = records.load_records(f)
    assert len(recs) == 1 and len(recs[0].start_pucks) == 5
    assert sorted(recs[0].paths) == [0, 1] and recs[0].pucks_in_goal == {120.0: 1, 240.0: 3}
    arena = validate_mod.check_records(recs, f)[recs[0].id]
    assert arena.width > arena.height > 0.5


def test_a_pose_beyond_the_lit_area_is_inside_as_far_as_the_walls_stand_out():
    from zumotwin import records
    walls_out = records.Arena(1.0, 0.5, 0.01)
    assert walls_out.inside(-0.009, 0.509) and not walls_out.inside(-0.011, 0.2)
    assert walls_out.bounds() == "x in [-0.01, 1.01] m and y in [-0.01, 0.51] m"
    assert not records.Arena(1.0, 0.5).inside(-0.001, 0.2)
