"""`zumotwin pseudo-records WORLD --out RECORDS.yaml`: hardware trial records made by the twin itself
(pseudo-realities, Ligot & Birattari 2020), to test `zumotwin validate` where no hardware is.

Each record's stated start is a random placement of the world; its true start is the stated one
moved within the stated uncertainty (as a photo's measurement error would be); the trial runs from
the true start with --truth-profile (a planted profile, or none for the world as it is) and its
outcomes are recorded as a lab would: pucks in the goal at the given times, the end poses and,
with --paths RATE, the robots' paths. The records name --profile (default none) as the profile to
validate against, so the same trials judged against a planted and a typical profile differ only in
that field. Seeds derive from --seed and the record's number.
"""

import argparse
import concurrent.futures
import csv
import json
import os
import subprocess
import tempfile
from pathlib import Path

import yaml

from zumotwin import common, records as rec_mod, validate


def placement(args_world, robots, pucks, seed):
    """The world's own random start for `seed`: the trace's first rows."""
    with tempfile.TemporaryDirectory(prefix="zumotwin-pseudo-") as tmp:
        common.run_zumotwin(["run", *args_world, "--set", f"robots.count={robots}",
                             "--set", f"pucks.count={pucks}", "--set", "trial.duration=0.001",
                             "--set", "trial.record_rate=1000", "--seed", str(seed),
                             "--out", tmp], stdout=subprocess.DEVNULL)
        with open(Path(tmp) / "trace.csv", newline="") as f:
            rows = [r for r in csv.DictReader(f) if float(r["t"]) == 0.0]
        summary = json.loads((Path(tmp) / "summary.json").read_text())
    pose = {k: [[float(r["x"]), float(r["y"]), float(r["yaw"])] for r in rows if r["kind"] == k]
            for k in ("robot", "puck")}
    return pose["robot"], pose["puck"], rec_mod.Arena(summary["arena_width_m"],
                                                      summary["arena_height_m"],
                                                      summary["arena_wall_offset_m"])


def make_record(i, a, out):
    rid = f"{a.prefix}{i + 1:02d}"
    truth = rec_mod.Record(id=rid, index=i, world=Path(a.world),
                           profile=Path(a.truth_profile) if a.truth_profile else None,
                           sets=dict(s.split("=", 1) for s in a.set), duration=a.duration,
                           uncertainty=rec_mod.Uncertainty(a.position_uncertainty,
                                                           a.yaw_uncertainty),
                           start_robots=[], start_pucks=[])
    truth.sets = {k: yaml.safe_load(v) for k, v in truth.sets.items()}
    world = validate.world_args(truth)
    stated_r, stated_p, arena = placement(world, a.robots, a.pucks,
                                          validate.stable_seed("pseudo", a.seed, i, "place"))
    truth.start_robots, truth.start_pucks = stated_r, stated_p
    trial_seed = validate.stable_seed("pseudo", a.seed, i, "trial")
    with tempfile.TemporaryDirectory(prefix="zumotwin-pseudo-") as tmp:
        with open(Path(tmp) / "log.txt", "w") as log:
            code, args = validate.run_from_start(
                truth, arena, ("pseudo", a.seed, i), ["run", *world, "--seed", str(trial_seed)],
                Path(tmp) / "run", log, trace=validate.TRACE_RATE if a.paths else 0)
        if code != 0:
            raise RuntimeError(f"pseudo-record {rid}: the truth run failed: "
                               + (Path(tmp) / "log.txt").read_text()[-400:])
        tmp = Path(tmp) / "run"
        summary = json.loads((Path(tmp) / "summary.json").read_text())
        rec = {"id": rid,
               "notes": f"pseudo-hardware: the twin with truth profile "
                        f"{Path(a.truth_profile).name if a.truth_profile else '(none)'}, "
                        f"trial seed {trial_seed}, from the stated start moved within the "
                        "uncertainty",
               "start": {"robots": _round(stated_r), "pucks": _round(stated_p)}}
        if a.goal_times:
            with open(Path(tmp) / "metrics.csv", newline="") as f:
                rows = list(csv.DictReader(f))
            rec["pucks_in_goal"] = {t: validate.goal_count_at(rows, t) for t in a.goal_times}
        if a.end:
            rec["end"] = {"robots": _round([r["pose"] for r in summary["robots"]]),
                          "pucks": _round(summary["pucks"])}
        if a.paths:
            paths_file = out.parent / f"{out.stem}_{rid}_paths.csv"
            keep_robot_rows_at(tmp / "trace.csv", paths_file, a.paths)
            rec["paths"] = paths_file.name
    return rec


def keep_robot_rows_at(trace, out, rate):
    """The robots' rows of the truth run's trace, at `rate` Hz (the replicas trace at 2 Hz)."""
    validate.keep_robot_rows(trace, out)
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    step = 1.0 / rate
    kept = [r for r in rows[1:] if abs(float(r[0]) / step - round(float(r[0]) / step)) < 1e-6]
    common.write_atomic(out, "\n".join(",".join(r) for r in [rows[0], *kept]) + "\n")


def _round(poses):
    return [[round(float(v), 5) for v in p] for p in poses]


def main(argv):
    p = argparse.ArgumentParser(prog="zumotwin pseudo-records", description=__doc__.split("\n")[0])
    p.add_argument("world")
    p.add_argument("--out", required=True, help="records file to write")
    p.add_argument("--count", type=int, default=12, help="records (default 12)")
    p.add_argument("--truth-profile", help="profile the pseudo-hardware runs with (planted)")
    p.add_argument("--profile", help="profile the records name, to validate against")
    p.add_argument("--set", action="append", default=[], help="KEY=VALUE for the truth runs too")
    p.add_argument("--robots", type=int, default=4)
    p.add_argument("--pucks", type=int, default=40)
    p.add_argument("--duration", type=float, default=240.0, help="s")
    p.add_argument("--goal-times", default="240", help="comma-separated times in s ('' = none)")
    p.add_argument("--end", action="store_true", help="record the end poses")
    p.add_argument("--paths", type=float, default=0.0, help="record robot paths at this rate, Hz")
    p.add_argument("--position-uncertainty", type=float, default=0.005, help="m, half-width")
    p.add_argument("--yaw-uncertainty", type=float, default=0.05, help="rad, half-width")
    p.add_argument("--prefix", default="trial-")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 1)
    a = p.parse_args(argv)
    a.goal_times = [float(t) for t in a.goal_times.split(",") if t.strip()]
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        recs = list(pool.map(lambda i: make_record(i, a, out), range(a.count)))
    base = out.parent.resolve()
    defaults = {"world": os.path.relpath(Path(a.world).resolve(), base), "duration": a.duration,
                "uncertainty": {"position": a.position_uncertainty, "yaw": a.yaw_uncertainty}}
    if a.profile:
        defaults["profile"] = os.path.relpath(Path(a.profile).resolve(), base)
    if a.set:
        defaults["set"] = {k: yaml.safe_load(v) for k, v in (s.split("=", 1) for s in a.set)}
    header = (f"# Pseudo-hardware records made by `zumotwin pseudo-records` (seed {a.seed}, truth "
              f"profile {a.truth_profile or 'none'}); format: docs/validation-records.md\n")
    body = yaml.safe_dump({"defaults": defaults, "records": recs}, sort_keys=False,
                          default_flow_style=None, width=100)
    common.write_atomic(out, header + body)
    return 0


if __name__ == "__main__":
    common.main_guard(main)
