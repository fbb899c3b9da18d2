"""`zumotwin validate RECORDS.yaml --out DIR`: each hardware trial record's start, run N times by the
twin, and where the real outcome falls in that ensemble (docs/validation-records.md).

Every replica is one `zumotwin run` from the record's start poses jittered within the stated
uncertainty, with its own trial seed; the jitter's and the trial's seeds are derived from the
record's id and the replica's number, so a replica is the same whatever -j, --resume or the other
records. Layout of DIR:
  DIR/validation.json                   what is validated (hash of the records and their files)
  DIR/records/<id>/replicas/rNNN.part/  a replica in progress or failed (error.txt says why)
  DIR/records/<id>/replicas/rNNN/       a complete replica: the run's files and its `command`
  DIR/records/<id>/outcomes.csv         every outcome of every replica  } written as soon as the
  DIR/records/<id>/verdict.csv          rank, intervals, coverage       } record's replicas are in
  DIR/results.csv, DIR/summary.csv, DIR/report.md, DIR/plots/*.png   over the records that are in
"""

import argparse
import concurrent.futures
import csv
import hashlib
import json
import math
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

from zumotwin import common, ensemble, records as rec_mod

VALIDATION_FILE = "validation.json"
FORMAT = 1
TRACE_RATE = 2.0  # Hz: the replicas' trace rate when a record has paths (robot rows are kept)


# ---------------------------------------------------------------------------------------------
# Seeds and the world a replica runs in

def stable_seed(*parts):
    """A 53-bit seed from a stable key (never from creation order)."""
    digest = hashlib.sha256("/".join(map(str, parts)).encode()).digest()
    return int.from_bytes(digest[:8], "little") >> 11


def yaml_value(v):
    """A value as --set takes it (YAML text; JSON is YAML)."""
    return json.dumps(v)


def profile_args(profile):
    """The overlay of a record's profile (a YAML map of dotted world keys), applied by the twin
    before the record's own `set:`."""
    return [] if profile is None else ["--profile", str(profile)]


REGISTER = Path(__file__).resolve().parents[2] / "worlds" / "calibration" / "unknowns.yaml"


def randomized_values(rec, replica, seed):
    """Every unknown of the register drawn for this replica (--randomize), after the profile."""
    try:
        from zumotwin import register
    except ImportError:
        raise common.InputError("--randomize", "register",
                                "the register of unknowns (python/zumotwin/register.py), which "
                                "this build does not have")
    entries = register.load(REGISTER)
    drawn = register.draw(entries, stable_seed("validate", seed, rec.id, "unknowns"), replica)
    return register.overrides(entries, drawn)


def world_args(rec, randomized=None):
    """The world of a record: its file, profile, `set:`, then the drawn unknowns."""
    args = [str(rec.world), *profile_args(rec.profile)]
    for k, v in rec.sets.items():
        args += ["--set", f"{k}={yaml_value(v)}"]
    for k, v in (randomized or {}).items():
        args += ["--set", f"{k}={yaml_value(v)}"]
    return args


def jittered_start(rec, arena, rng):
    """The start poses of one replica: each stated pose moved uniformly within the stated
    uncertainty and kept on the screen; a puck stated without yaw gets a uniform yaw."""
    u = rec.uncertainty

    def move(p, yaw_known):
        x = float(np.clip(p[0] + rng.uniform(-u.position, u.position), 0.0, arena.width))
        y = float(np.clip(p[1] + rng.uniform(-u.position, u.position), 0.0, arena.height))
        yaw = p[2] + rng.uniform(-u.yaw, u.yaw) if yaw_known else rng.uniform(0.0, 2 * math.pi)
        return [x, y, float(yaw)]

    robots = [move(p, True) for p in rec.start_robots]
    pucks = [move(p, len(p) == 3) for p in rec.start_pucks]
    return robots, pucks


def start_sets(robots, pucks, duration, trace_rate):
    return ["--set", f"robots.count={len(robots)}", "--set", f"pucks.count={len(pucks)}",
            "--set", f"robots.poses={yaml_value(robots)}",
            "--set", f"pucks.poses={yaml_value(pucks)}",
            "--set", f"trial.duration={yaml_value(duration)}",
            "--set", f"trial.record_rate={yaml_value(trace_rate)}"]


# ---------------------------------------------------------------------------------------------
# Checking records against their worlds (before anything is written)

def dry_run(rec, records_file):
    """Loads the record's world with its stated start for one physics step: the twin's own checks
    of the world, the profile and the poses; returns the run's summary (arena size, goal)."""
    stated_robots = [list(p) for p in rec.start_robots]
    stated_pucks = [list(p) for p in rec.start_pucks]
    with tempfile.TemporaryDirectory(prefix="zumotwin-validate-") as tmp:
        args = ["run", *world_args(rec), *start_sets(stated_robots, stated_pucks, 1e-3, 0),
                "--out", tmp]
        try:
            common.run_zumotwin(args, stdout=subprocess.DEVNULL)
        except common.InputError as e:
            fld = _record_field(e.field)
            if fld == "world" and rec.profile and \
                    os.path.abspath(e.file) == os.path.abspath(rec.profile):
                fld = "profile"
            where = "" if fld not in ("world", "profile") else f" ({e.file}: {e.field})"
            raise common.InputError(records_file, f"records[{rec.id}].{fld}", e.what + where)
        return json.loads((Path(tmp) / "summary.json").read_text())


def _record_field(world_field):
    """Which record field a world key the twin rejected came from."""
    for key, fld in (("robots.poses", "start.robots"), ("pucks.poses", "start.pucks"),
                     ("trial.duration", "duration")):
        if world_field.startswith(key):
            return fld + world_field[len(key):]
    return "world"


def check_records(records, records_file, jobs=1):
    """Every record checked against its world (in parallel); returns {id: Arena}. The first bad
    record in file order is the one reported, whatever -j."""
    def check(rec):
        try:
            summary = dry_run(rec, records_file)
            arena = rec_mod.Arena(summary["arena_width_m"], summary["arena_height_m"],
                                  summary["arena_wall_offset_m"])
            rec_mod.check_on_screen(rec, arena, records_file)
            if rec.pucks_in_goal and summary.get("pucks_in_goal") is None:
                raise common.InputError(records_file, f"records[{rec.id}].pucks_in_goal",
                                        "a world with a goal to count in (arena.eval), got "
                                        f"{rec.world} without one")
            return arena
        except common.InputError as e:
            return e

    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        results = list(pool.map(check, records))
    for r in results:
        if isinstance(r, common.InputError):
            raise r
    return {rec.id: a for rec, a in zip(records, results)}


# ---------------------------------------------------------------------------------------------
# The output folder: one validation per folder, resumable

def validation_hash(records_file, records, seed, randomize):
    h = hashlib.sha256()
    h.update(Path(records_file).read_bytes())
    files = set()
    for r in records:
        files |= {r.world, r.profile, r.paths_file} - {None}
    base = Path(records_file).resolve().parent
    named = {os.path.relpath(Path(f).resolve(), base): f for f in files}
    for name in sorted(named):  # named relative to the records file: cwd does not matter
        h.update(name.encode())
        h.update(Path(named[name]).read_bytes())
    h.update(f"seed={seed} randomize={randomize} format={FORMAT}".encode())
    return h.hexdigest()[:16]


def prepare_folder(out, records_file, records, args):
    meta_path = out / VALIDATION_FILE
    digest = validation_hash(records_file, records, args.seed, args.randomize)
    if meta_path.exists():
        meta = json.loads(meta_path.read_text())
        if meta.get("hash") != digest:
            raise common.InputError(out, "--out",
                                    f"a folder for this validation; it holds another "
                                    f"({meta.get('records')}, hash {meta.get('hash')}, this one "
                                    f"{digest}): choose another --out")
        if not args.resume:
            raise common.InputError(out, "--resume",
                                    "given to keep the results this folder holds and run the rest "
                                    "(or choose another --out)")
    elif out.exists() and any(out.iterdir()):
        raise common.InputError(out, "--out", "an empty or new folder (it holds other files)")
    else:
        meta = {"format": FORMAT, "records": str(records_file), "hash": digest,
                "seed": args.seed, "randomize": args.randomize, "invocations": []}
        common.write_atomic(meta_path, json.dumps(meta, indent=2) + "\n")
    return meta


def log_invocation(out, meta, entry):
    meta.setdefault("invocations", []).append(entry)
    common.write_atomic(out / VALIDATION_FILE, json.dumps(meta, indent=2) + "\n")


# ---------------------------------------------------------------------------------------------
# Replicas

MAX_START_DRAWS = 100  # jittered starts tried per replica before it counts as failed


def start_draws(rec, arena, *key):
    """Jittered starts, one per attempt, each from its own stable seed: the twin refuses a start
    where bodies overlap or a footprint leaves the screen (sim/placement.cpp keeps 5 mm between
    bodies), and the next attempt redraws the whole start (rejection sampling, so a replica's start
    depends on its key alone)."""
    for attempt in range(MAX_START_DRAWS):
        rng = np.random.default_rng(stable_seed(*key, "start", attempt))
        yield attempt, jittered_start(rec, arena, rng)


def start_refused(log_text):
    """The twin's one line says a start pose was refused (overlap or footprint off the screen)."""
    lines = log_text.strip().splitlines()
    return bool(lines) and (": robots.poses[" in lines[-1] or ": pucks.poses[" in lines[-1])


def run_from_start(rec, arena, key, base_args, out_dir, log, trace=None):
    """`zumotwin run BASE_ARGS` from the first jittered start the twin accepts; returns (exit code,
    the arguments of the run that counted). Traced at TRACE_RATE when the record has paths."""
    trace = trace if trace is not None else TRACE_RATE if rec.paths else 0
    for attempt, (robots, pucks) in start_draws(rec, arena, *key):
        args = [*base_args, *start_sets(robots, pucks, rec.duration, trace)]
        log.write(f"start draw {attempt}\n")
        log.flush()
        r = subprocess.run([common.zumotwin_binary(), *args, "--out", str(out_dir)],
                           stdout=log, stderr=subprocess.PIPE, text=True)
        log.write(r.stderr)
        log.flush()
        if r.returncode == 2 and start_refused(r.stderr):
            continue
        return r.returncode, args
    return 2, None


class Replica:
    def __init__(self, rec, index, out, arena, seed, randomize):
        self.rec, self.index, self.arena = rec, index, arena
        self.dir = out / "records" / rec.id / "replicas" / f"r{index:03d}"
        self.key = ("validate", seed, rec.id, index)
        self.trial_seed = stable_seed(*self.key, "trial")
        drawn = randomized_values(rec, index, seed) if randomize else None
        self.base_args = ["run", *world_args(rec, drawn), "--seed", str(self.trial_seed)]

    def complete(self):
        return (self.dir / "summary.json").is_file() and (self.dir / "command").is_file()

    def failed(self):
        return not self.complete() and (self.dir.with_name(self.dir.name + ".part") /
                                        "error.txt").is_file()


def run_replica(rep):
    """One replica in DIR/.../rNNN.part, renamed to rNNN when the run succeeded."""
    part = rep.dir.with_name(rep.dir.name + ".part")
    shutil.rmtree(part, ignore_errors=True)
    part.mkdir(parents=True)
    with open(part / "log.txt", "w") as log:
        code, args = run_from_start(rep.rec, rep.arena, rep.key, rep.base_args, part, log)
    if code != 0:
        why = (f"no start of {MAX_START_DRAWS} jittered draws without overlap" if args is None
               else f"zumotwin run exited {code}")
        (part / "error.txt").write_text(why + "; see log.txt\n")
        return False
    if rep.rec.paths:
        keep_robot_rows(part / "trace.csv", part / "robot_paths.csv")
    (part / "command").write_text(
        shlex.join([common.zumotwin_binary(), *args, "--out", str(rep.dir)]) + "\n")
    shutil.rmtree(rep.dir, ignore_errors=True)
    os.replace(part, rep.dir)
    return True


def keep_robot_rows(trace, out):
    """The robots' rows of trace.csv (time, robot, x, y, yaw); the pucks' rows, most of the file,
    go (the `command` file reruns the replica bit for bit when they are wanted)."""
    with open(trace, newline="") as f, open(out, "w", newline="") as g:
        rows = csv.reader(f)
        header = next(rows)
        col = {name: i for i, name in enumerate(header)}
        w = csv.writer(g)
        w.writerow(rec_mod.PATH_COLUMNS)
        for row in rows:
            if row[col["kind"]] == "robot":
                w.writerow([row[col["t"]], row[col["index"]], row[col["x"]], row[col["y"]],
                            row[col["yaw"]]])
    trace.unlink()


def run_all(replicas, jobs, progress=True, on_record_done=None):
    """Runs the replicas not complete yet; when the last replica of a record is in, calls
    on_record_done(record) so its outcomes land while the others run."""
    todo = [r for r in replicas if not r.complete()]
    left = {}
    for r in todo:
        left[r.rec.id] = left.get(r.rec.id, 0) + 1
    done, failed, lock = 0, 0, threading.Lock()
    start = time.monotonic()

    span = {}  # record id -> [first start, last end] of its replicas run now (s, wall clock)

    def one(rep):
        nonlocal done, failed
        t_start = time.time()
        ok = run_replica(rep)
        with lock:
            done += 1
            failed += 0 if ok else 1
            left[rep.rec.id] -= 1
            last = left[rep.rec.id] == 0
            s = span.setdefault(rep.rec.id, [t_start, t_start])
            s[0], s[1] = min(s[0], t_start), max(s[1], time.time())
            if last:
                common.write_atomic(rep.dir.parents[1] / "timing.json", json.dumps(
                    {"replicas_run": sum(1 for r in todo if r.rec is rep.rec), "jobs": jobs,
                     "wall_s": round(s[1] - s[0], 2)}) + "\n")
        if last and on_record_done and record_state([r for r in replicas if r.rec is rep.rec]) \
                == "complete":
            on_record_done(rep.rec)
        with lock:
            if progress:
                sys.stderr.write(f"\rzumotwin validate: {done}/{len(todo)} replicas run "
                                 f"({failed} failed), {time.monotonic() - start:.0f} s")
                sys.stderr.flush()
        return ok

    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        list(pool.map(one, todo))
    if progress and todo:
        sys.stderr.write("\n")
    return len(replicas) - len(todo), len(todo) - failed, failed


# ---------------------------------------------------------------------------------------------
# Outcomes of a replica (and of the real trial)

def goal_count_at(metrics_rows, t):
    """pucks_in_goal of the last metrics.csv sample at or before t."""
    best = None
    for row in metrics_rows:
        if float(row["time"]) <= t + 1e-9:
            best = row
    return int(best["pucks_in_goal"]) if best else 0


def pose_outcomes(robots, pucks, prefix):
    out = {}
    if robots is not None:
        for i, p in enumerate(robots):
            out[f"robot{i}_{prefix}_x"] = p[0]
            out[f"robot{i}_{prefix}_y"] = p[1]
    if pucks is not None:
        xy = np.asarray([p[:2] for p in pucks], dtype=float)
        c = xy.mean(axis=0)
        out[f"pucks_{prefix}_centroid_x"] = float(c[0])
        out[f"pucks_{prefix}_centroid_y"] = float(c[1])
        out[f"pucks_{prefix}_spread"] = float(np.sqrt(np.mean(np.sum((xy - c) ** 2, axis=1))))
    return out


def goal_key(t):
    return f"pucks_in_goal@{t:g}s"


def real_outcomes(rec):
    out = {goal_key(t): float(n) for t, n in sorted(rec.pucks_in_goal.items())}
    out.update(pose_outcomes(rec.end_robots, rec.end_pucks, "end"))
    return out


def replica_outcomes(rec, rep_dir):
    summary = json.loads((rep_dir / "summary.json").read_text())
    out = {}
    if rec.pucks_in_goal:
        with open(rep_dir / "metrics.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        out.update({goal_key(t): float(goal_count_at(rows, t)) for t in sorted(rec.pucks_in_goal)})
    robots = [r["pose"] for r in summary["robots"]] if rec.end_robots is not None else None
    pucks = summary["pucks"] if rec.end_pucks is not None else None
    out.update(pose_outcomes(robots, pucks, "end"))
    return out, summary


def read_paths(file):
    paths = {}
    with open(file, newline="") as f:
        for row in csv.DictReader(f):
            paths.setdefault(int(row["robot"]), []).append(
                (float(row["time"]), float(row["x"]), float(row["y"])))
    return {r: np.asarray(sorted(p)) for r, p in paths.items()}


def path_positions(paths, times_per_robot):
    """Each robot's (x, y) at the given times, linearly interpolated in a path."""
    out = {}
    for r, times in times_per_robot.items():
        p = paths[r]
        out[r] = np.stack([np.interp(times, p[:, 0], p[:, 1]),
                           np.interp(times, p[:, 0], p[:, 2])], axis=1)
    return out


def path_distances(rec, replica_dirs):
    """Distances at the real path's times, averaged over robots: real to each replica (R x T) and
    each replica to every other (R x R x T), on the real path's times of its first robot."""
    real = {r: np.asarray([(t, x, y) for t, x, y, _ in s]) for r, s in rec.paths.items()}
    times = {r: p[:, 0] for r, p in real.items()}
    ref_times = times[min(times)]
    reps = [path_positions(read_paths(d / "robot_paths.csv"), times) for d in replica_dirs]

    def dist(a, b):  # mean over robots of the distance at each robot's times, on ref_times
        per_robot = [np.interp(ref_times, times[r], np.linalg.norm(a[r] - b[r], axis=1))
                     for r in times]
        return np.mean(per_robot, axis=0)

    real_xy = {r: p[:, 1:3] for r, p in real.items()}
    to_real = np.asarray([dist(real_xy, rep) for rep in reps])
    between = np.asarray([[dist(a, b) for b in reps] for a in reps])
    return ref_times, to_real, between


# ---------------------------------------------------------------------------------------------
# One record's verdict

LEVELS = (0.5, 0.9)


def judge(rec, values, real, seed, one_sided=()):
    """Per outcome: the replicas' values, the real value, its rank and the intervals."""
    rows = []
    for name in sorted(real, key=_outcome_order):
        x = np.asarray(values[name], dtype=float)
        rng = np.random.default_rng(stable_seed("validate", seed, rec.id, name, "rank"))
        rank = ensemble.randomized_rank(real[name], x, rng)
        side = name in one_sided
        row = {"record": rec.id, "outcome": name, "real": real[name], "replicas": len(x),
               "median": float(np.median(x)), "rank": rank, "one_sided": side}
        for level in LEVELS:
            lo, hi = ensemble.interval(x, level, side)
            tag = f"{round(level * 100)}"
            row[f"pi{tag}_low"], row[f"pi{tag}_high"] = lo, hi
            row[f"covered{tag}"] = ensemble.covered(rank, len(x), level, side)
            row[f"nominal{tag}"] = ensemble.nominal_coverage(len(x), level, side)
        rows.append(row)
    return rows


def judge_record(rec, rep_dirs, seed):
    values, walls = {}, []
    for d in rep_dirs:
        o, summary = replica_outcomes(rec, d)
        walls.append(summary.get("wall_time_s", 0.0))
        for k, v in o.items():
            values.setdefault(k, []).append(v)
    real = real_outcomes(rec)
    paths = None
    one_sided = set()
    if rec.paths:
        t, to_real, between = path_distances(rec, rep_dirs)
        n = len(rep_dirs)
        # average-distance pre-rank: how far the real path is from the ensemble, beside how far
        # each replica is from the others (Thorarinsdottir et al. 2016)
        real["path_distance"] = float(np.mean(to_real))
        mask = ~np.eye(n, dtype=bool)
        values["path_distance"] = [float(np.mean(between[i][mask[i]])) for i in range(n)]
        one_sided.add("path_distance")
        paths = (t, to_real, between)
    return judge(rec, values, real, seed, one_sided), values, walls, paths


# ---------------------------------------------------------------------------------------------
# Over all records

def summarize(rows, seed):
    """Per outcome: records, coverage rates with Clopper-Pearson 95 % intervals, the rank
    histogram's uniformity p-value and the verdict."""
    out = []
    for name in sorted({r["outcome"] for r in rows}, key=_outcome_order):
        rs = [r for r in rows if r["outcome"] == name]
        ranks = [r["rank"] for r in rs]
        sizes = [r["replicas"] for r in rs]
        bins = ensemble.rank_bins(len(rs))
        one_sided = rs[0]["one_sided"]
        stat, p = ensemble.uniformity_pvalue(ranks, sizes, bins, stable_seed("chi2", seed, name))
        s = {"outcome": name, "records": len(rs), "bins": bins, "chi2": stat, "p_uniform": p,
             "one_sided": one_sided}
        typical = p >= 0.05
        for level in LEVELS:
            tag = f"{round(level * 100)}"
            k = sum(bool(r[f"covered{tag}"]) for r in rs)
            lo, hi = ensemble.clopper_pearson(k, len(rs))
            nominal = float(np.mean([r[f"nominal{tag}"] for r in rs]))
            s.update({f"covered{tag}": k, f"rate{tag}": k / len(rs), f"rate{tag}_low": lo,
                      f"rate{tag}_high": hi, f"nominal{tag}": nominal})
            typical &= lo <= nominal <= hi
        s["verdict"] = "typical" if typical else "atypical"
        out.append(s)
    return out


def _outcome_order(name):
    kind = 0 if name.startswith("pucks_in_goal@") else 1 if name.startswith("pucks_") else \
        2 if name.startswith("robot") else 3
    t = float(name.split("@")[1].rstrip("s")) if "@" in name else 0.0
    return (kind, t, name)


VERDICT_RULE = ("an outcome is *typical* of the twin when the rank histogram is not "
                "distinguishable from uniform (Monte-Carlo chi-square p >= 0.05) and the nominal "
                "coverage of both the 50 % and the 90 % intervals lies inside the 95 % "
                "Clopper-Pearson interval of the observed coverage; otherwise *atypical*")


# ---------------------------------------------------------------------------------------------
# Files

def fmt(v):
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return f"{v:.4g}"
    return str(v)


def csv_text(rows, columns):
    lines = [",".join(columns)]
    for r in rows:
        lines.append(",".join(_csv_cell(r.get(c, "")) for c in columns))
    return "\n".join(lines) + "\n"


def _csv_cell(v):
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float):
        return repr(v)
    s = str(v)
    return '"' + s.replace('"', '""') + '"' if any(c in s for c in ',"\n') else s


ROW_COLUMNS = ["record", "outcome", "real", "replicas", "median", "rank", "one_sided",
               "pi50_low", "pi50_high", "covered50", "nominal50",
               "pi90_low", "pi90_high", "covered90", "nominal90"]
SUMMARY_COLUMNS = ["outcome", "records", "covered50", "rate50", "rate50_low", "rate50_high",
                   "nominal50", "covered90", "rate90", "rate90_low", "rate90_high", "nominal90",
                   "bins", "chi2", "p_uniform", "one_sided", "verdict"]


def write_record_outcomes(out, rec, values, rows):
    names = sorted(values, key=_outcome_order)
    n = len(next(iter(values.values())))
    lines = ["replica," + ",".join(names)]
    for i in range(n):
        lines.append(f"{i}," + ",".join(repr(float(values[k][i])) for k in names))
    common.write_atomic(out / "records" / rec.id / "outcomes.csv", "\n".join(lines) + "\n")
    common.write_atomic(out / "records" / rec.id / "verdict.csv", csv_text(rows, ROW_COLUMNS))


def report_markdown(records_file, records, pending, n, rows, summary, walls, meta, failed, args):
    total = sum(len(w) for w in walls.values())
    counts = sorted({len(w) for w in walls.values()})
    each = f"{n} replicas each" if counts == [n] else (
        f"{'-'.join(map(str, sorted({counts[0], counts[-1]})))} replicas each of the {n} planned "
        "(a partial report: `--report-only --partial`)")
    lines = [f"# Validation of {Path(records_file).name}", "",
             f"{len(records)} records, {each} ({total} runs of the twin), seed "
             f"{args.seed}{', unknowns drawn per replica (--randomize)' if args.randomize else ''}. "
             f"Made by `zumotwin validate {records_file} --replicas {n}`; "
             f"folder hash {meta['hash']}.", ""]
    combos = sorted({(str(r.world), str(r.profile) if r.profile else "none (the world's own "
                      "values)", json.dumps(r.sets)) for r in records})
    lines += [f"Twin: world {w}, profile {p}" + (f", set {s}" if s != "{}" else "") + "."
              for w, p, s in combos] + [""]
    if pending:
        lines += [f"**{len(pending)} records not in yet** (replicas still to run: "
                  f"{', '.join(r.id for r in pending)}); `zumotwin validate {records_file} "
                  f"--out DIR --replicas {n} --resume` runs them. Every figure below is over "
                  f"the {len(records)} records that are in.", ""]
    if failed:
        lines += [f"**{failed} replicas failed** (their folders end in .part with error.txt) "
                  "and are left out of every figure below.", ""]
    runs = meta.get("invocations", [])
    if runs:
        lines += ["Runs of this folder (wall time of the whole command; trial wall times per "
                  "record below):", "", "| when | replicas | -j | run | already in | failed | "
                  "wall time |", "|---|---|---|---|---|---|---|"]
        lines += [f"| {r['at']} | {r['replicas']} | {r['jobs']} | {r['ran']} | {r['skipped']} | "
                  f"{r['failed']} | {r['elapsed_s']:.0f} s |" for r in runs]
        lines += [""]
    lines += ["## Over all records", "", f"Rule: {VERDICT_RULE}.", "",
              "| outcome | records | 50 % covered (95 % CI) | nominal | 90 % covered (95 % CI) "
              "| nominal | rank histogram chi2 (bins) | p uniform | verdict |",
              "|---|---|---|---|---|---|---|---|---|"]
    for s in summary:
        lines.append(
            f"| {s['outcome']}{' (one-sided)' if s['one_sided'] else ''} | {s['records']} | "
            f"{s['covered50']}/{s['records']} = {100 * s['rate50']:.0f} % "
            f"({100 * s['rate50_low']:.0f}-{100 * s['rate50_high']:.0f} %) | "
            f"{100 * s['nominal50']:.1f} % | "
            f"{s['covered90']}/{s['records']} = {100 * s['rate90']:.0f} % "
            f"({100 * s['rate90_low']:.0f}-{100 * s['rate90_high']:.0f} %) | "
            f"{100 * s['nominal90']:.1f} % | {s['chi2']:.2f} ({s['bins']}) | {s['p_uniform']:.3f} | "
            f"{s['verdict']} |")
    atyp = sum(s["verdict"] == "atypical" for s in summary)
    lines += ["", f"{atyp} of {len(summary)} outcomes judged atypical (each test at 5 %: a "
              "calibrated twin has about 1 in 20 judged atypical by chance, more where outcomes "
              "are correlated).", "",
              "The nominal coverage is the exact coverage of the order-statistic interval at "
              f"N = {n} (ensemble.py); a rank is the number of replicas below the real value, "
              "ties broken at random from a seed of the record and outcome.", "",
              "![rank histograms](plots/rank_histogram.png)", "",
              "![coverage](plots/coverage.png)", "", "## Per record", ""]
    for rec in records:
        w = walls[rec.id]
        lines += [f"### {rec.id}", ""]
        if rec.notes:
            lines += [f"Notes: {rec.notes}", ""]
        timing = out_timing(records_file, meta, rec)
        lines += [f"{len(w)} replicas, {sum(w):.1f} s of trial wall time in all "
                  f"({np.mean(w):.2f} s each){timing}.", "",
                  "| outcome | real | median | 50 % interval | 90 % interval | rank / N | "
                  "in 50 % | in 90 % |", "|---|---|---|---|---|---|---|---|"]
        for r in (r for r in rows if r["record"] == rec.id):
            lines.append(f"| {r['outcome']} | {fmt(r['real'])} | {fmt(r['median'])} | "
                         f"[{fmt(r['pi50_low'])}, {fmt(r['pi50_high'])}] | "
                         f"[{fmt(r['pi90_low'])}, {fmt(r['pi90_high'])}] | "
                         f"{r['rank']} / {r['replicas']} | {fmt(r['covered50'])} | "
                         f"{fmt(r['covered90'])} |")
        lines += ["", f"![{rec.id}](plots/{rec.id}_outcomes.png)", ""]
        if rec.paths:
            lines += [f"![{rec.id} paths](plots/{rec.id}_paths.png)", ""]
    return "\n".join(lines) + "\n"


def out_timing(records_file, meta, rec):
    """The record's wall time from its first replica's start to its last one's end, when its
    replicas all ran in one invocation."""
    f = Path(meta["out"]) / "records" / rec.id / "timing.json"
    if not f.is_file():
        return ""
    t = json.loads(f.read_text())
    return (f"; {t['wall_s']:.0f} s from its first replica's start to its last one's end "
            f"({t['replicas_run']} replicas run then, -j {t['jobs']})")


def main(argv):
    p = argparse.ArgumentParser(prog="zumotwin validate", description=__doc__.split("\n")[0])
    p.add_argument("records", help="records file (docs/validation-records.md)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--replicas", type=int, default=30, help="replicas per record (default 30)")
    p.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 1,
                   help="replicas run in parallel (default: all cores)")
    p.add_argument("--resume", action="store_true", help="keep complete replicas, run the rest")
    p.add_argument("--randomize", action="store_true",
                   help="draw every unknown of the register per replica")
    p.add_argument("--seed", type=int, default=1, help="base of every derived seed (default 1)")
    p.add_argument("--report-only", action="store_true",
                   help="run nothing: the report over the records whose replicas are all in")
    p.add_argument("--partial", action="store_true",
                   help="with --report-only: judge every record on the replicas it has so far "
                        "(at least 2), each record's count in the report")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress line")
    args = p.parse_args(argv)
    if args.replicas < 2:
        raise common.InputError("--replicas", str(args.replicas), "at least 2 replicas")
    if args.jobs < 1:
        raise common.InputError("--jobs", str(args.jobs), "at least 1 process")

    records_file = Path(args.records)
    records = rec_mod.load_records(records_file)
    arenas = check_records(records, records_file, args.jobs)
    out = Path(args.out)
    if args.report_only and not (out / VALIDATION_FILE).is_file():
        raise common.InputError(out, "--report-only", "a folder validate has run in")
    meta = prepare_folder(out, records_file, records, args if not args.report_only else
                          argparse.Namespace(**{**vars(args), "resume": True}))
    meta["out"] = str(out)

    replicas = [Replica(rec, i, out, arenas[rec.id], args.seed, args.randomize)
                for rec in records for i in range(args.replicas)]
    failed = 0
    if not args.report_only:
        by_record = {rec.id: [r for r in replicas if r.rec is rec] for rec in records}
        t0 = time.monotonic()
        skipped, ran, failed = run_all(
            replicas, args.jobs, progress=not args.quiet,
            on_record_done=lambda rec: judge_and_write(out, rec, by_record[rec.id], args.seed))
        elapsed = time.monotonic() - t0
        log_invocation(out, meta, {"replicas": args.replicas, "jobs": args.jobs,
                                   "skipped": skipped, "ran": ran, "failed": failed,
                                   "elapsed_s": round(elapsed, 2),
                                   "at": time.strftime("%Y-%m-%d %H:%M:%S %Z")})
        print(f"zumotwin validate: {len(replicas)} replicas: {ran} run now, {skipped} complete "
              f"already, {failed} failed ({elapsed:.1f} s) -> {out}", file=sys.stderr)
    write_report(out, records_file, records, replicas, args, meta)
    return 1 if failed else 0


def record_state(reps):
    """'complete' when every replica ran (complete or failed), else 'pending'."""
    ran = all(r.complete() or r.failed() for r in reps)
    return "complete" if ran and sum(r.complete() for r in reps) >= 2 else "pending"


def judge_and_write(out, rec, reps, seed):
    """A record judged on its complete replicas; its outcomes.csv and verdict.csv only once every
    replica ran, so a partial judgement never looks like a finished one."""
    dirs = [r.dir for r in reps if r.complete()]
    rrows, values, walls, paths = judge_record(rec, dirs, seed)
    if record_state(reps) == "complete":
        write_record_outcomes(out, rec, values, rrows)
    return rrows, values, walls, paths


def write_report(out, records_file, records, replicas, args, meta):
    from zumotwin import validation_plots as plots
    rows, walls, per_record, judged, pending = [], {}, {}, [], []
    failed = 0
    for rec in records:
        reps = [r for r in replicas if r.rec is rec]
        failed += sum(r.failed() for r in reps)
        in_now = sum(r.complete() for r in reps)
        if record_state(reps) != "complete" and not (args.partial and in_now >= 2):
            pending.append(rec)
            continue
        rrows, values, w, paths = judge_and_write(out, rec, reps, args.seed)
        rows += rrows
        walls[rec.id] = w
        per_record[rec.id] = (values, rrows, paths)
        judged.append(rec)
    if not judged:
        print("zumotwin validate: no record has all its replicas yet; no report", file=sys.stderr)
        return
    summary = summarize(rows, args.seed)
    common.write_atomic(out / "results.csv", csv_text(rows, ROW_COLUMNS))
    common.write_atomic(out / "summary.csv", csv_text(summary, SUMMARY_COLUMNS))
    plots.draw_all(out / "plots", judged, per_record, rows, summary)
    common.write_atomic(out / "report.md",
                        report_markdown(records_file, judged, pending, args.replicas, rows,
                                        summary, walls, meta, failed, args))


if __name__ == "__main__":
    common.main_guard(main)
