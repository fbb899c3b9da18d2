"""`zumotwin calibrate` on a tiny world with known answers (python/tests/data/frame/world.yaml):
robots stand still for 0.2 s, so the pucks in the goal are the pucks placed inside the goal, which
covers the screen but a 0.15 m frame. With pucks.min_wall_distance >= 0.134 m every puck touches
the goal and the count is pucks.count exactly; below it some land in the frame."""

import csv
import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[2]
DATA = Path(__file__).resolve().parent / "data" / "frame"


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO / "python") + os.pathsep + env.get("PYTHONPATH", "")
    env.setdefault("ZUMOTWIN_BIN", str(REPO / "build" / "zumotwin"))
    return env


def _cmd(args):
    return [sys.executable, "-m", "zumotwin.calibrate", *map(str, args)]


def calibrate(*args, check=True):
    done = subprocess.run(_cmd(args), env=_env(), cwd=REPO, capture_output=True, text=True)
    if check:
        assert done.returncode == 0, done.stderr
    return done


def write_cal(tmp_path, name="cal.yaml", **over):
    cal = {
        "name": "frame",
        "world": str(DATA / "world.yaml"),
        "register": str(DATA / "register.yaml"),
        "hardware": str(DATA / "hardware.yaml"),
        "unknowns": ["pucks.count", "pucks.min_wall_distance"],
        "objective": "nll",
        "trials": 2,
        "seed": 11,
        "budget": 10,
        "sampler": {"type": "tpe", "seed": 3, "startup": 6},
        "confirm": {"candidates": 1, "trials": 3, "seed": 12},
    }
    cal.update(over)
    f = tmp_path / name
    f.write_text(yaml.safe_dump(cal))
    return f


def rows(out):
    with open(out / "evaluations.csv") as f:
        return list(csv.DictReader(f))


def starts(out):
    """How many times each candidate's evaluation began."""
    return {p.parent.name: len(p.read_text().splitlines())
            for p in (out / "evals").glob("*/starts")}


def test_two_unknowns_on_a_tiny_world_find_the_known_optimum(tmp_path):
    out = tmp_path / "out"
    calibrate(write_cal(tmp_path), "--out", out, "-j", "2")
    best = yaml.safe_load((out / "best_profile.yaml").read_text())
    # Tolerance: the count exact; the distance inside the region where every puck touches the
    # goal, less 5 mm (a puck at 0.129-0.134 m still touches it unless it lies at the frame).
    assert best["pucks.count"] == 6
    assert best["pucks.min_wall_distance"] >= 0.129
    ev = rows(out)
    assert len(ev) == 10 and len({r["candidate"] for r in ev}) == 10
    imp = dict(csv.reader(open(out / "importance.csv")))
    assert float(imp["pucks.count"]) > float(imp["pucks.min_wall_distance"])
    assert (out / "convergence.png").stat().st_size > 1000
    report = (out / "report.md").read_text()
    assert "| 1 | 6 6 6 | 6.0 | 6.0 |" in report


def test_a_pseudo_reality_is_predicted_and_its_count_recovered(tmp_path):
    # The "hardware" is the twin itself with a hidden profile (6 pucks, placed from 0.08 m: about
    # 85 % touch the goal), 10 trials on seeds the calibration does not use. The range 3..8 is
    # small enough for the budget to see all of it: this test is about the prediction.
    hidden = {"pucks.count": 6, "pucks.min_wall_distance": 0.08}
    exp = {"name": "pseudo", "world": str(DATA / "world.yaml"), "set": hidden,
           "grid": {"robots.count": [1]}, "trials": 10, "seed": 99, "plots": []}
    (tmp_path / "pseudo.yaml").write_text(yaml.safe_dump(exp))
    subprocess.run([_env()["ZUMOTWIN_BIN"], "experiment", tmp_path / "pseudo.yaml", "--out",
                    tmp_path / "pseudo", "-q", "-j", "2"], check=True, cwd=REPO)
    with open(tmp_path / "pseudo" / "runs.csv") as f:
        counts = [int(r["pucks_in_goal"]) for r in csv.DictReader(f)]
    hw = tmp_path / "pseudo-hardware.yaml"
    hw.write_text(yaml.safe_dump({"pucks": 8, "duration": 0.2, "counts": {1: counts}}))
    out = tmp_path / "out"
    calibrate(write_cal(tmp_path, hardware=str(hw), objective="mean_z2", trials=4, budget=6,
                        set={"pucks.min_wall_distance": 0.08},
                        unknowns={"pucks.count": {"range": [3, 8]}},
                        confirm={"candidates": 2, "trials": 8, "seed": 12}),
              "--out", out, "-j", "2")
    best = yaml.safe_load((out / "best_profile.yaml").read_text())
    assert abs(best["pucks.count"] - hidden["pucks.count"]) <= 1  # stated tolerance: one puck
    # The fitted profile's fresh-seed mean inside the pseudo-hardware's own 95 % interval.
    from zumotwin import objective as obj

    rows = json.loads((out / "confirm.json").read_text())
    # Best first by the calibration's own objective (here mean_z2, not nll): the first is the winner.
    assert [r["fresh"]["mean_z2"] for r in rows] == sorted(r["fresh"]["mean_z2"] for r in rows)
    winner = rows[0]
    assert best["pucks.count"] == winner["params"]["pucks.count"]
    predicted = obj.mean_and_var(winner["design"]["1"]["pucks_in_goal"])[0]
    _, lo, hi = obj.t_interval(counts)
    assert lo <= predicted <= hi, (counts, predicted)


def _study_counts(db):
    with sqlite3.connect(db) as c:
        return dict(c.execute("select state, count(*) from trials group by state").fetchall())


def test_a_killed_calibration_resumes_without_repeating_an_evaluation(tmp_path):
    out = tmp_path / "out"
    cal = write_cal(tmp_path, budget=5, trials=3, confirm={"candidates": 0})
    p = subprocess.Popen(_cmd([cal, "--out", out, "-j", "1"]), env=_env(), cwd=REPO,
                         start_new_session=True, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    # Kill it (and its runs) once two evaluations are complete and a third has runs done.
    deadline = time.time() + 300
    while time.time() < deadline:
        done = [p for p in (out / "evals").glob("*/result.json")] if out.exists() else []
        partial = [d for d in (out / "evals").glob("*/out/runs")
                   if not (d.parent.parent / "result.json").exists()
                   and any(x.is_dir() and not x.name.endswith(".part") for x in d.iterdir())] \
            if len(done) >= 2 else []
        if partial:
            break
        time.sleep(0.05)
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    before = {d.parent.name: d.stat().st_mtime_ns for d in (out / "evals").glob("*/result.json")}
    assert len(before) >= 2
    kept = {r: (r / "run.json").stat().st_mtime_ns for r in partial[0].iterdir()
            if r.is_dir() and not r.name.endswith(".part")}
    assert _study_counts(out / "study.db").get("RUNNING", 0) == 1

    calibrate(cal, "--out", out, "--resume", "-j", "1")
    ev = rows(out)
    assert len(ev) == 5 and len({r["candidate"] for r in ev}) == 5
    s = starts(out)
    for h in before:  # complete before the kill: never begun again
        assert s[h] == 1
        assert (out / "evals" / h / "result.json").stat().st_mtime_ns == before[h]
    assert s[partial[0].parent.parent.name] == 2  # the one in flight: redone once
    for r, t in kept.items():  # ... keeping the runs it had finished
        assert (r / "run.json").stat().st_mtime_ns == t
    assert sum(s.values()) == 6


def _study_exists(db, name):
    """Whether the first worker has created its study (the database may still be half made)."""
    if not db.exists():
        return False
    try:
        with sqlite3.connect(db) as c:
            return (name,) in c.execute("select study_name from studies").fetchall()
    except sqlite3.OperationalError:
        return False


def test_two_workers_on_one_study_evaluate_no_candidate_twice(tmp_path):
    # Five candidates in all (pucks.count 4..8): the samplers of two workers propose the same
    # ones again and again; each is evaluated once and reused after.
    out = tmp_path / "out"
    cal = write_cal(tmp_path, unknowns={"pucks.count": {"range": [4, 8]}}, budget=5,
                    set={"pucks.min_wall_distance": 0.2}, confirm={"candidates": 0})
    a = subprocess.Popen(_cmd([cal, "--out", out, "-j", "1"]), env=_env(), cwd=REPO,
                         stderr=subprocess.PIPE, text=True)
    while not _study_exists(out / "study.db", "frame"):
        time.sleep(0.05)
    b = subprocess.Popen(_cmd([cal, "--out", out, "--resume", "-j", "1"]), env=_env(), cwd=REPO,
                         stderr=subprocess.PIPE, text=True)
    assert a.wait(timeout=600) == 0, a.stderr.read()
    assert b.wait(timeout=600) == 0, b.stderr.read()
    ev = rows(out)
    assert sorted(int(r["pucks.count"]) for r in ev) == [4, 5, 6, 7, 8]
    assert set(starts(out).values()) == {1}
    with sqlite3.connect(out / "study.db") as c:
        workers = {w for (w,) in c.execute(
            "select value_json from trial_user_attributes where key = 'worker'")}
    assert len(workers) == 2  # both took part


def _bad(tmp_path, **over):
    return write_cal(tmp_path, **over)


@pytest.mark.parametrize("over,field", [
    ({"unknowns": ["pucks.count", "physics.no_such_key"]}, "unknowns.physics.no_such_key"),
    ({"unknowns": {"pucks.min_wall_distance": {"range": [0.01, 0.2]}}},
     "unknowns.pucks.min_wall_distance.range"),
    ({"budget": 0}, "budget"),
    ({"objective": "rmse"}, "objective"),
    ({"seed": 4}, "seed"),
    ({"colour": "red"}, "colour"),
    ({"start": {"pucks.count": 6}}, "start.pucks.min_wall_distance"),
    ({"start": {"pucks.count": 99, "pucks.min_wall_distance": 0.1}}, "start.pucks.count"),
    ({"start": "profile"}, "start"),
])
def test_a_bad_calibration_file_exits_2_naming_the_field_and_writes_nothing(tmp_path, over,
                                                                            field):
    out = tmp_path / "out"
    done = calibrate(_bad(tmp_path, **over), "--out", out, check=False)
    assert done.returncode == 2
    assert len(done.stderr.strip().splitlines()) == 1
    assert f"cal.yaml: {field}: " in done.stderr
    assert not out.exists()


def test_resume_without_a_study_or_with_a_corrupt_one_exits_2(tmp_path):
    cal = write_cal(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    done = calibrate(cal, "--out", out, "--resume", check=False)
    assert done.returncode == 2 and "study.db: file: no study database" in done.stderr
    (out / "study.db").write_text("not a database")
    done = calibrate(cal, "--out", out, "--resume", check=False)
    assert done.returncode == 2 and "study.db: file: not an SQLite study database" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1
    assert sorted(p.name for p in out.iterdir()) == ["study.db"]


def test_a_folder_with_results_is_not_overwritten_without_resume(tmp_path):
    cal = write_cal(tmp_path, budget=1, confirm={"candidates": 0})
    out = tmp_path / "out"
    calibrate(cal, "--out", out)
    done = calibrate(cal, "--out", out, check=False)
    assert done.returncode == 2 and "--out: holds results" in done.stderr
    # A changed design is refused on resume: the study's results would mix two designs.
    done = calibrate(write_cal(tmp_path, budget=1, trials=3, confirm={"candidates": 0}),
                     "--out", out, "--resume", check=False)
    assert done.returncode == 2 and "differs from the study's" in done.stderr


def test_a_held_out_robot_count_is_predicted_and_judged(tmp_path):
    # Fit on 1 robot only; 2 robots (held out) end with pucks.count pucks whatever it is.
    out = tmp_path / "out"
    calibrate(write_cal(tmp_path, unknowns={"pucks.count": {"range": [5, 7]}}, budget=3,
                        set={"pucks.min_wall_distance": 0.2}, fit_counts=[1],
                        confirm={"candidates": 1, "trials": 2, "seed": 12}), "--out", out)
    report = (out / "report.md").read_text()
    assert "| 2 | 6 6 6 | 6.0 | 6.0 | 6.0-6.0 | 0.0 | 2 | yes | no (held out) |" in report
    assert "Held out: 2 robots predicted 6.0 against the hardware's 6.0 (rule: within 4 pucks: " \
        "holds)" in report


def test_hold_out_fits_the_other_counts_and_a_count_the_hardware_lacks_exits_2(tmp_path):
    cal = write_cal(tmp_path, unknowns={"pucks.count": {"range": [5, 7]}}, budget=2,
                    set={"pucks.min_wall_distance": 0.2},
                    confirm={"candidates": 1, "trials": 2, "seed": 12})
    done = calibrate(cal, "--out", tmp_path / "bad", "--hold-out", "3", check=False)
    assert done.returncode == 2 and "command line: --hold-out: one of the hardware's" in \
        done.stderr
    assert not (tmp_path / "bad").exists()
    calibrate(cal, "--out", tmp_path / "out", "--hold-out", "2")
    report = (tmp_path / "out" / "report.md").read_text()
    assert "no (held out) |" in report and "Held out: 2 robots predicted" in report
    with sqlite3.connect(tmp_path / "out" / "study.db") as c:
        assert c.execute("select study_name from studies").fetchall() == [("frame-without-2",)]


def test_the_orbit_check_tells_the_shipped_clockwise_orbit_from_the_papers_line_17():
    # docs/oc2-diagnosis.md §6-7: the published defaults orbit clockwise from every start; line 17 on the
    # queued R with the 2D simulator's 6.25 rad/s turns the orbit round on the same field.
    from zumotwin import calibrate as c

    os.environ.setdefault("ZUMOTWIN_BIN", _env()["ZUMOTWIN_BIN"])
    published = yaml.safe_load((REPO / "worlds/profiles/published.yaml").read_text())
    cal = {"world": REPO / "worlds/line.yaml", "set": published, "entries": []}
    shipped = c.orbit_check(cal, {})
    assert c.orbits_clockwise(shipped) and len(shipped[0.003]) == 4
    paper = c.orbit_check(cal, {"robots.controller.black_from_current_right": False,
                                "robots.controller.omega_max": 6.25})
    assert all(v < 0 for vs in paper.values() for v in vs)


def test_a_profile_is_the_base_and_its_fitted_values_the_first_candidate(tmp_path):
    # The profile fixes the restitution and names a value of the fitted pucks.count: that value is
    # evaluated first (start: profile), and the best profile keeps the base's other keys.
    prof = tmp_path / "base.yaml"
    prof.write_text(yaml.safe_dump({"pucks.count": 5, "physics.restitution": 0.2}))
    out = tmp_path / "out"
    calibrate(write_cal(tmp_path, profile=str(prof), start="profile", budget=2,
                        set={"pucks.min_wall_distance": 0.14}, unknowns=["pucks.count"],
                        confirm={"candidates": 0}), "--out", out)
    first = rows(out)[0]
    assert first["pucks.count"] == "5" and first["pucks_1"] == "5 5"
    best = yaml.safe_load((out / "best_profile.yaml").read_text())
    assert best["physics.restitution"] == 0.2 and "pucks.count" in best


@pytest.mark.parametrize("name", ["table1-fit.yaml", "table1-loco.yaml", "pseudo/fit.yaml"])
def test_the_shipped_calibration_files_load_inside_the_register(name):
    from zumotwin import calibrate as cal_mod

    cal = cal_mod.load_cal(REPO / "worlds" / "calibration" / name)
    assert cal["start"] and set(cal["start"]) == {u["key"] for u in cal["unknowns"]}
    assert not set(cal["start"]) & set(cal["set"])


def test_the_default_world_is_told_by_content_so_another_checkouts_copy_runs_the_table_i_design(
        tmp_path):
    from zumotwin import calibrate as cal_mod

    copy = tmp_path / "line.yaml"
    copy.write_bytes((REPO / "worlds" / "line.yaml").read_bytes())
    f = tmp_path / "cal.yaml"
    f.write_text(yaml.safe_dump({"world": str(copy), "unknowns": ["camera.latency"],
                                 "budget": 1}))
    cal = cal_mod.load_cal(f)
    assert cal["set"]["trial.record_rate"] == 0 and cal["orbit_check"]


def test_without_a_confirmation_the_report_and_profile_give_the_best_on_the_search_seeds(tmp_path):
    out = tmp_path / "out"
    calibrate(write_cal(tmp_path, budget=3, confirm={"candidates": 0}), "--out", out)
    best = min(rows(out), key=lambda r: float(r["objective"]))
    table = [line.split("|") for line in (out / "report.md").read_text().splitlines()
             if line.startswith("| pucks.")]
    assert {c[1].strip(): c[4].strip() for c in table} == {
        "pucks.count": best["pucks.count"],
        "pucks.min_wall_distance": best["pucks.min_wall_distance"]}
    profile = (out / "best_profile.yaml").read_text()
    assert "not re-evaluated (confirm.candidates 0)" in profile
    assert yaml.safe_load(profile)["pucks.count"] == int(best["pucks.count"])
