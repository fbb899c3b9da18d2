"""`zumotwin validate` on pseudo-hardware records of a tiny world (1 robot, 3 pucks, 4 s): records
the twin made with its own profile are judged typical, records made with a planted profile (the
robot's cruise speed 0.26 m/s instead of 0.173) atypical, nothing depends on -j or resuming, and
--randomize draws every unknown of the register per replica."""
import csv
import json
import os
import shlex
import subprocess
from pathlib import Path

import pytest
import yaml
from scipy import stats

from zumotwin import register

ROOT = Path(__file__).resolve().parents[2]
WORLD = ROOT / "worlds" / "line.yaml"
TINY = ["--robots", "1", "--pucks", "3", "--duration", "4", "--goal-times", "2,4", "--end",
        "--paths", "2", "--position-uncertainty", "0.005", "--yaw-uncertainty", "0.05",
        "--set", "trial.metric_rate=1"]
RECORDS = 12
REPLICAS = 19  # the smallest N whose order-statistic 90 % interval has coverage 90 % exactly
PLANTED_REPLICAS = 9  # enough to place the planted trials at the ensemble's edge


def tool(name, *args, cwd=None):
    """`zumotwin NAME ARGS` through the binary's Python dispatch."""
    return subprocess.run([os.environ["ZUMOTWIN_BIN"], name, *map(str, args)],
                          capture_output=True, text=True, cwd=cwd)


def ok(r):
    assert r.returncode == 0, r.stderr
    return r


def summary(folder):
    with open(folder / "summary.csv", newline="") as f:
        return {row["outcome"]: row for row in csv.DictReader(f)}


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    """The pseudo-hardware records, made with the twin's profile and with the planted one."""
    d = tmp_path_factory.mktemp("validate")
    planted = d / "planted.yaml"
    planted.write_text("robots.controller.v_max: 0.26\n")
    ok(tool("pseudo-records", WORLD, "--out", d / "same.yaml", "--count", RECORDS, "--seed", 7,
            "-j", 2, *TINY))
    ok(tool("pseudo-records", WORLD, "--out", d / "planted.yaml.records", "--count", RECORDS,
            "--seed", 7, "--truth-profile", planted, "-j", 2, *TINY))
    return d


@pytest.fixture(scope="module")
def work(records):
    """Both sets of records validated."""
    d = records
    ok(tool("validate", d / "same.yaml", "--out", d / "same", "--replicas", REPLICAS, "-j", 2,
            "-q"))
    ok(tool("validate", d / "planted.yaml.records", "--out", d / "planted", "--replicas",
            PLANTED_REPLICAS, "-j", 2, "-q"))
    return d


# The suite's own level: the report judges each outcome at 5 %, but with 8 outcomes a calibrated
# twin would then fail this test about a third of the time; at 0.1 % per outcome it fails it less
# than 1 % of the time, and a planted profile is still far beyond (p ~ 1e-4).
ALPHA = 0.001


def test_records_made_with_the_twins_own_profile_are_judged_typical(work):
    s = summary(work / "same")
    assert set(s) >= {"robot0_end_x", "robot0_end_y", "path_distance", "pucks_in_goal@4s",
                      "pucks_end_spread"}
    for name, row in s.items():
        assert int(row["records"]) == RECORDS
        assert float(row["p_uniform"]) >= ALPHA, (name, row)  # rank histogram ~ uniform
        for tag in ("50", "90"):  # coverage within its binomial interval
            k, nominal = int(row[f"covered{tag}"]), float(row[f"nominal{tag}"])
            assert stats.binomtest(k, RECORDS, nominal).pvalue >= ALPHA, (name, tag, row)
    report = (work / "same" / "report.md").read_text()
    assert "## Over all records" in report and "trial-12" in report
    for png in ("rank_histogram.png", "coverage.png", "trial-01_outcomes.png",
                "trial-01_paths.png"):
        assert (work / "same" / "plots" / png).stat().st_size > 1000


def test_records_made_with_a_planted_cruise_speed_are_judged_atypical(work):
    s = summary(work / "planted")
    assert s["path_distance"]["verdict"] == "atypical"
    assert float(s["path_distance"]["p_uniform"]) < ALPHA
    assert int(s["path_distance"]["covered90"]) < RECORDS // 2
    assert "atypical" in (work / "planted" / "report.md").read_text()


def test_replicas_do_not_depend_on_jobs_how_many_run_or_where_validate_is_started(work):
    # two of the records, alone in a file beside the others' paths files
    two = yaml.safe_load((work / "same.yaml").read_text())
    two["records"] = [r for r in two["records"] if r["id"] in ("trial-01", "trial-07")]
    (work / "two.yaml").write_text(yaml.safe_dump(two))
    out = work / "j1"
    ok(tool("validate", work / "two.yaml", "--out", out, "--replicas", 3, "-j", 1, "-q"))
    for rec in ("trial-01", "trial-07"):
        for i in range(3):
            a = json.loads((out / "records" / rec / "replicas" / f"r{i:03d}" / "summary.json")
                           .read_text())
            b = json.loads((work / "same" / "records" / rec / "replicas" / f"r{i:03d}" /
                            "summary.json").read_text())
            assert a["state_hash"] == b["state_hash"]
    # resuming with more replicas runs only the new ones, and a rerun without --resume is refused
    # from another directory, with relative paths: the same validation
    r = tool("validate", "two.yaml", "--out", "j1", "--replicas", 4, "-j", 2, "-q", "--resume",
             cwd=work)
    ok(r)
    assert json.loads((out / "validation.json").read_text())["invocations"][-1]["ran"] == 2
    r = tool("validate", work / "two.yaml", "--out", out, "--replicas", 4, "-q")
    assert r.returncode == 2
    assert r.stderr == f"zumotwin: {out}: --resume: given to keep the results this folder " \
                       "holds and run the rest (or choose another --out)\n"


def set_values(command_file):
    """The --set KEY=VALUE pairs of a replica's command, as {key: value text}."""
    words = shlex.split(command_file.read_text())
    return dict(words[i + 1].split("=", 1) for i, w in enumerate(words) if w == "--set")


def test_randomize_draws_every_unknown_per_replica_within_its_range_whatever_jobs(records):
    work = records
    entries = register.load(ROOT / "worlds" / "calibration" / "unknowns.yaml")
    one = yaml.safe_load((work / "same.yaml").read_text())
    one["records"] = [r for r in one["records"] if r["id"] == "trial-03"]
    (work / "one.yaml").write_text(yaml.safe_dump(one))
    drawn = {}
    for jobs in (1, 2):
        out = work / f"randomized-j{jobs}"
        ok(tool("validate", work / "one.yaml", "--out", out, "--replicas", 3, "-j", jobs,
                "--randomize", "-q"))
        assert json.loads((out / "validation.json").read_text())["randomize"] is True
        drawn[jobs] = [set_values(out / "records" / "trial-03" / "replicas" / f"r{i:03d}" /
                                  "command") for i in range(3)]
    assert drawn[1] == drawn[2]  # the draws come from the replica's key, not from -j
    for e in entries:
        values = [yaml.safe_load(d[e["key"]]) for d in drawn[1]]
        if e["kind"] == "choice":
            assert all(v in e["choices"] for v in values), (e["key"], values)
        else:
            assert all(e["range"][0] <= v <= e["range"][1] for v in values), (e["key"], values)
    reals = [e["key"] for e in entries if e["kind"] == "real"]
    assert all(len({d[k] for d in drawn[1]}) == 3 for k in reals)  # each replica its own draw
    # a folder of plain replicas is another validation than a randomized one
    r = tool("validate", work / "one.yaml", "--out", work / "randomized-j1", "--replicas", 3,
             "--resume", "-q")
    assert r.returncode == 2 and "--out" in r.stderr, r.stderr
