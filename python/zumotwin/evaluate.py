"""Evaluate one candidate (a dict {world key: value}) on the paper's Table I design.

The design is worlds/experiments/hardware.yaml's: worlds/line.yaml with its `set:`, the robot
counts of its grid, 240 s; the candidate's keys are added to the set. Every candidate runs the same
experiment seed, so run c<k>-t<j> has the same trial.seed for every candidate (common random
numbers: differences between candidates carry less noise than the outcomes themselves).

Each evaluation lives in its own folder DIR: DIR/experiment.yaml (what is run) and DIR/out/ (the
runner's folder). `zumotwin experiment --resume` keeps the runs a killed evaluation finished, so
calling evaluate() again with the same arguments redoes only the rest; with other arguments the
runner refuses the folder (one experiment per folder).
"""

import csv
from pathlib import Path

import yaml

from zumotwin.common import InputError, run_zumotwin, write_atomic

ROOT = Path(__file__).resolve().parents[2]
TABLE_I_EXPERIMENT = ROOT / "worlds" / "experiments" / "hardware.yaml"
TABLE_I_COUNTS = (1, 2, 3, 4)
TABLE_I_DURATION = 240.0  # s, paper §IV-B


def table_i_set():
    """The `set:` of worlds/experiments/hardware.yaml and its world (an absolute path)."""
    with open(TABLE_I_EXPERIMENT, encoding="utf-8") as f:
        doc = yaml.safe_load(f)
    return dict(doc.get("set") or {}), resolve(doc["world"], TABLE_I_EXPERIMENT)


def resolve(path, referrer):
    """A path as zumotwin resolves one a file names: relative to the current folder if it exists
    there, else to the naming file's folder, else to the source root (core/paths.hpp)."""
    p = Path(path)
    for base in (Path.cwd(), Path(referrer).resolve().parent, ROOT):
        if (base / p).exists():
            return (base / p).resolve()
    return (ROOT / p).resolve()


def experiment_text(candidate, *, trials, seed, counts, duration, world=None, base_set=None):
    """The experiment file of one evaluation, as YAML text (keys sorted: the same candidate gives
    the same file, so --resume accepts it)."""
    hw_set, hw_world = table_i_set()
    fixed = dict(hw_set if base_set is None else base_set)
    fixed.update(candidate)
    doc = {
        "name": "evaluate",
        "world": str(Path(world).resolve() if world is not None else hw_world),
        "set": {k: fixed[k] for k in sorted(fixed)},
        "grid": {"robots.count": [int(c) for c in counts]},
        "trials": int(trials),
        "seed": int(seed),
        "duration": float(duration),
        "plots": ["pucks_in_goal"],
    }
    return yaml.safe_dump(doc, sort_keys=False, default_flow_style=None)


def check_design(trials, seed, counts, duration, source="evaluate"):
    if not isinstance(trials, int) or trials < 1:
        raise InputError(source, "trials", f"a whole number >= 1, got {trials!r}")
    if not isinstance(seed, int) or seed < 0:
        raise InputError(source, "seed", f"a whole number >= 0, got {seed!r}")
    if not counts or any(not isinstance(c, int) or c < 0 for c in counts):
        raise InputError(source, "counts", f"robot counts >= 0, got {counts!r}")
    if not duration > 0:
        raise InputError(source, "duration", f"seconds > 0, got {duration!r}")


def read_runs(out_dir):
    """Per robot count: {"pucks_in_goal": [...], "stuck_events": [...]} in trial order, from
    runs.csv; raises RuntimeError naming the first failed run."""
    rows = list(csv.DictReader(open(Path(out_dir) / "runs.csv", encoding="utf-8")))
    result = {}
    for r in sorted(rows, key=lambda r: r["run_id"]):
        if r["status"] != "ok":
            raise RuntimeError(f"{out_dir}: run {r['run_id']} failed: {r['error']}")
        c = int(r["robots.count"])
        slot = result.setdefault(c, {"pucks_in_goal": [], "stuck_events": [], "seeds": []})
        slot["pucks_in_goal"].append(int(float(r["pucks_in_goal"])))
        slot["stuck_events"].append(int(float(r["stuck_events"])))
        slot["seeds"].append(int(r["seed"]))
    return result


def evaluate(candidate, out_dir, *, trials=1, seed=1, counts=TABLE_I_COUNTS,
             duration=TABLE_I_DURATION, jobs=1, world=None, base_set=None, quiet=True):
    """Run (or resume) one candidate in out_dir and return read_runs' per-count results."""
    check_design(trials, seed, counts, duration)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    exp_file = out_dir / "experiment.yaml"
    write_atomic(exp_file, experiment_text(candidate, trials=trials, seed=seed, counts=counts,
                                           duration=duration, world=world, base_set=base_set))
    args = ["experiment", str(exp_file), "--out", str(out_dir / "out"), "-j", str(jobs),
            "--resume", "--no-plots"]
    if quiet:
        args.append("--quiet")
    run_zumotwin(args)
    return read_runs(out_dir / "out")


def means(result):
    """{count: (mean pucks, mean stuck events)} of a read_runs result."""
    return {c: (sum(v["pucks_in_goal"]) / len(v["pucks_in_goal"]),
                sum(v["stuck_events"]) / len(v["stuck_events"])) for c, v in result.items()}

