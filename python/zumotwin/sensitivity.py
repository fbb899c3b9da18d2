"""`zumotwin sensitivity CAL.yaml --out DIR [-j N]`: Morris elementary effects of the register's
unknowns on the Table I outcome (pucks in the goal at the end, stuck events), with a planted dummy
factor for the noise floor.

Design (Morris 1991, trajectories as in Campolongo et al. 2007 without the spread selection):
r trajectories through a p-level grid of the unit cube, each moving one factor at a time by
delta = p / (2 (p - 1)); r (k + 1) points for k factors. No Debian package implements Morris
(scipy 1.10 has qmc sampling but no screening design), so the trajectories, the effects and the
bootstrap are written here; scipy.stats.bootstrap draws the intervals.

The dummy factor changes nothing in the world: its level only shifts the evaluation seed. An
elementary effect of the dummy is therefore the difference between two sets of trials that differ
in their random stream alone, the noise floor every real factor's effect is measured against (a
real factor's step keeps the seeds: common random numbers).

Output folder DIR:
  DIR/sensitivity.yaml   the file as given (with its hash in design.json)
  DIR/design.json        the points (unit-cube coordinates and world values), trajectories, order
  DIR/points/pNNNN/      one evaluation each (evaluate.py: experiment.yaml, out/runs.csv)
  DIR/outputs.csv        every finished point's outputs, rewritten after each point
  DIR/effects.csv, effects.md, effects.png   ranked effects; while trajectories are missing
                         these are named effects-partial.* and say how many trajectories they use
A killed run resumes from what landed: call it again with the same file and DIR.
"""

import argparse
import hashlib
import json
import sys
from pathlib import Path

import numpy as np

from zumotwin import register
from zumotwin.common import InputError, main_guard, read_yaml, write_atomic, zumotwin_binary
from zumotwin import evaluate as ev

ROOT = ev.ROOT
DUMMY = "dummy (seed only)"
FIELDS = ("register", "factors", "ranges", "dummy", "trajectories", "levels", "design_seed",
          "evaluation", "primary", "bootstrap")
EVAL_FIELDS = ("trials", "seed", "counts", "duration", "world", "set", "jobs")


def _positive_int(path, field, v):
    if not isinstance(v, int) or isinstance(v, bool) or v < 1:
        raise InputError(path, field, f"a whole number >= 1, got {v!r}")
    return v


def load_config(path, world_keys=None):
    """The sensitivity file, checked; returns a dict with the entries resolved."""
    doc = read_yaml(path)
    if not isinstance(doc, dict):
        raise InputError(path, "file", "a map of " + ", ".join(FIELDS))
    for k in doc:
        if k not in FIELDS:
            raise InputError(path, str(k), "unknown field (known: " + ", ".join(FIELDS) + ")")
    reg_path = ev.resolve(doc.get("register", "worlds/calibration/unknowns.yaml"), path)
    entries = register.load(reg_path, world_keys)
    names = doc.get("factors", [])
    if names == "all" or names is None:
        names = []
    if not isinstance(names, list):
        raise InputError(path, "factors", "a list of register keys or groups, or all")
    entries = register.select(entries, names, f"{path}: factors")
    entries = _narrowed(entries, doc.get("ranges"), path)
    r = _positive_int(path, "trajectories", doc.get("trajectories", 10))
    p = doc.get("levels", 4)
    if not isinstance(p, int) or p < 2 or p % 2:
        raise InputError(path, "levels", f"an even whole number >= 2, got {p!r}")
    e = doc.get("evaluation", {}) or {}
    if not isinstance(e, dict):
        raise InputError(path, "evaluation", "a map of " + ", ".join(EVAL_FIELDS))
    for k in e:
        if k not in EVAL_FIELDS:
            raise InputError(path, f"evaluation.{k}",
                             "unknown field (known: " + ", ".join(EVAL_FIELDS) + ")")
    trials = _positive_int(path, "evaluation.trials", e.get("trials", 1))
    seed = e.get("seed", 1)
    if not isinstance(seed, int) or seed < 0:
        raise InputError(path, "evaluation.seed", f"a whole number >= 0, got {seed!r}")
    counts = e.get("counts", list(ev.TABLE_I_COUNTS))
    if (not isinstance(counts, list) or not counts
            or any(not isinstance(c, int) or c < 0 for c in counts)):
        raise InputError(path, "evaluation.counts", f"a list of robot counts >= 0, got {counts!r}")
    duration = e.get("duration", ev.TABLE_I_DURATION)
    if not isinstance(duration, (int, float)) or not duration > 0:
        raise InputError(path, "evaluation.duration", f"seconds > 0, got {duration!r}")
    world = e.get("world")
    base_set = e.get("set")
    if base_set is not None and not isinstance(base_set, dict):
        raise InputError(path, "evaluation.set", "a map of world keys")
    boot = _positive_int(path, "bootstrap", doc.get("bootstrap", 1000))
    dummy = doc.get("dummy", True)
    if not isinstance(dummy, bool):
        raise InputError(path, "dummy", f"true or false, got {dummy!r}")
    primary = doc.get("primary", _default_primary(counts))
    if primary not in output_names(counts):
        raise InputError(path, "primary", "one of " + ", ".join(output_names(counts)))
    return {
        "entries": entries, "register": str(reg_path), "trajectories": r, "levels": p,
        "design_seed": int(doc.get("design_seed", 1)), "dummy": dummy, "bootstrap": boot,
        "primary": primary,
        "evaluation": {"trials": trials, "seed": seed, "counts": counts,
                       "duration": float(duration),
                       "world": str(ev.resolve(world, path)) if world else None, "set": base_set},
    }


def _narrowed(entries, ranges, path):
    """The factors with the file's `ranges:` (key -> {range: [lo, hi]} or {choices: [...]}, inside
    the register's) in place of the register's own; the other fields of each entry kept."""
    if ranges is None:
        return entries
    if not isinstance(ranges, dict):
        raise InputError(path, "ranges", "a map of factor key -> {range: [lo, hi]} or {choices}")
    by_key = {e["key"]: e for e in entries}
    for key in ranges:
        if key not in by_key:
            raise InputError(path, f"ranges.{key}", "not a factor of this study")
    out = []
    for e in entries:
        if e["key"] in ranges:
            domain = register.narrow(e, ranges[e["key"]], path, f"ranges.{e['key']}")
            e = {**e, **{k: domain[k] for k in ("range", "choices") if k in domain}}
        out.append(e)
    return out


def _default_primary(counts):
    multi = [c for c in counts if c >= 2]
    return "pucks_multi" if multi else f"pucks_{counts[0]}"


def output_names(counts):
    names = [f"{m}_{c}" for c in counts for m in ("pucks", "stuck")]
    if any(c >= 2 for c in counts):
        names += ["pucks_multi", "stuck_multi"]
    return names


def outputs_of(result, counts):
    """Means over trials per count, and over the counts >= 2 (the multi-robot mean)."""
    out = {}
    for c in counts:
        r = result[c]
        out[f"pucks_{c}"] = float(np.mean(r["pucks_in_goal"]))
        out[f"stuck_{c}"] = float(np.mean(r["stuck_events"]))
    multi = [c for c in counts if c >= 2]
    if multi:
        out["pucks_multi"] = float(np.mean([out[f"pucks_{c}"] for c in multi]))
        out["stuck_multi"] = float(np.mean([out[f"stuck_{c}"] for c in multi]))
    return out


# --- the design ---

def morris_trajectories(k, r, p, seed):
    """r trajectories of k + 1 points in [0, 1]^k: (points, changed) where changed[t][j] is the
    factor moved between point j and j + 1 of trajectory t."""
    rng = np.random.default_rng(seed)
    delta = p / (2.0 * (p - 1))
    low = np.arange(p // 2) / (p - 1)  # start levels from which +delta stays inside
    trajs, changed = [], []
    for _ in range(r):
        up = rng.integers(0, 2, size=k).astype(bool)
        x = rng.choice(low, size=k)
        x = np.where(up, x, x + delta)  # start high for the factors that step down
        order = rng.permutation(k)
        pts = [x.copy()]
        for i in order:
            x = x.copy()
            x[i] = x[i] + delta if up[i] else x[i] - delta
            pts.append(x)
        trajs.append(np.clip(np.array(pts), 0.0, 1.0))
        changed.append([int(i) for i in order])
    return trajs, changed


def build_design(cfg):
    entries = cfg["entries"]
    names = [e["key"] for e in entries] + ([DUMMY] if cfg["dummy"] else [])
    trajs, changed = morris_trajectories(len(names), cfg["trajectories"], cfg["levels"],
                                         cfg["design_seed"])
    points = []
    for t, pts in enumerate(trajs):
        for j, u in enumerate(pts):
            values = register.sample(entries, u[:len(entries)])
            seed_shift = 0
            if cfg["dummy"]:
                seed_shift = int(round(u[-1] * (cfg["levels"] - 1)))
            points.append({"id": f"p{len(points):04d}", "trajectory": t, "step": j,
                           "u": [float(x) for x in u], "values": _plain(values),
                           "seed": cfg["evaluation"]["seed"] + seed_shift})
    return {"factors": names, "levels": cfg["levels"], "changed": changed, "points": points}


def _plain(values):
    return {k: (v.item() if hasattr(v, "item") else v) for k, v in values.items()}


# --- the effects ---

def elementary_effects(design, outputs, name):
    """{factor: [EE per complete trajectory]} for one output: (y_after - y_before) / (u_after -
    u_before), in units of the output per whole range of the factor."""
    per = {f: [] for f in design["factors"]}
    pts = design["points"]
    k = len(design["factors"])
    for t, order in enumerate(design["changed"]):
        tp = [q for q in pts if q["trajectory"] == t]
        if any(q["id"] not in outputs for q in tp):
            continue
        for j, i in enumerate(order):
            a, b = tp[j], tp[j + 1]
            du = b["u"][i] - a["u"][i]
            per[design["factors"][i]].append(
                (outputs[b["id"]][name] - outputs[a["id"]][name]) / du)
        assert len(order) == k
    return per


def summarise(ees, boot, seed=0):
    """mu* (mean |EE|), its 95 % bootstrap interval, mu and sigma for each factor."""
    from scipy import stats
    rows = []
    for f, e in ees.items():
        e = np.asarray(e, dtype=float)
        n = len(e)
        if n == 0:
            continue
        mu_star = float(np.mean(np.abs(e)))
        if n >= 2 and np.ptp(np.abs(e)) > 0:
            ci = stats.bootstrap((np.abs(e),), np.mean, n_resamples=boot, method="percentile",
                                 random_state=np.random.default_rng(seed)).confidence_interval
            lo, hi = float(ci.low), float(ci.high)
        else:
            lo = hi = mu_star
        rows.append({"factor": f, "mu_star": mu_star, "mu_star_lo": lo, "mu_star_hi": hi,
                     "mu": float(np.mean(e)), "sigma": float(np.std(e, ddof=1)) if n > 1 else 0.0,
                     "n": n})
    rows.sort(key=lambda r: -r["mu_star"])
    return rows


def write_effects(out, cfg, design, outputs):
    counts = cfg["evaluation"]["counts"]
    r_done = len({q["trajectory"] for q in design["points"]}
                 - {q["trajectory"] for q in design["points"] if q["id"] not in outputs})
    complete = r_done == cfg["trajectories"]
    stem = "effects" if complete else "effects-partial"
    if r_done == 0:
        return None
    tables = {}
    for name in output_names(counts):
        tables[name] = summarise(elementary_effects(design, outputs, name), cfg["bootstrap"])
    lines = ["factor,output,mu_star,mu_star_lo,mu_star_hi,mu,sigma,n"]
    for name, rows in tables.items():
        for r in rows:
            lines.append(f"{r['factor']},{name},{r['mu_star']:.6g},{r['mu_star_lo']:.6g},"
                         f"{r['mu_star_hi']:.6g},{r['mu']:.6g},{r['sigma']:.6g},{r['n']}")
    write_atomic(out / f"{stem}.csv", "\n".join(lines) + "\n")
    write_atomic(out / f"{stem}.md", effects_markdown(cfg, design, outputs, tables, r_done))
    plot_effects(out / f"{stem}.png", cfg, tables, r_done)
    if complete:
        for old in ("effects-partial.csv", "effects-partial.md", "effects-partial.png"):
            (out / old).unlink(missing_ok=True)
    return stem


def effects_markdown(cfg, design, outputs, tables, r_done):
    e = cfg["evaluation"]
    prim = cfg["primary"]
    n_pts = len(outputs)
    head = [f"# Morris elementary effects: {len(design['factors'])} factors, "
            f"{r_done} of {cfg['trajectories']} trajectories ({n_pts} points)", "",
            f"Each point: robot counts {e['counts']}, {e['trials']} trial(s) each, "
            f"{e['duration']:g} s, evaluation seed {e['seed']} (+ the dummy's level). "
            f"Levels {cfg['levels']}; an effect is the change of the output over the factor's "
            "whole range (outputs per unit of the normalised range). mu* = mean |effect| with its "
            f"95 % bootstrap interval over trajectories ({cfg['bootstrap']} resamples); "
            "sigma = standard deviation of the effects (interactions, non-linearity). "
            f"`{DUMMY}` changes only the random stream: its mu* is the noise floor.", ""]
    floor = next((r for r in tables[prim] if r["factor"] == DUMMY), None)
    body = [f"## {prim} (ranked)", "",
            "| rank | factor | mu* | 95 % interval | mu | sigma | above the dummy's mu* |",
            "|---|---|---|---|---|---|---|"]
    for i, r in enumerate(tables[prim], 1):
        above = "" if floor is None or r["factor"] == DUMMY else (
            "yes" if r["mu_star_lo"] > floor["mu_star"] else "no")
        body.append(f"| {i} | {r['factor']} | {r['mu_star']:.2f} | {r['mu_star_lo']:.2f}-"
                    f"{r['mu_star_hi']:.2f} | {r['mu']:+.2f} | {r['sigma']:.2f} | {above} |")
    other = [n for n in tables if n != prim]
    body += ["", "## mu* of every output", "",
             "| factor | " + " | ".join(other) + " |", "|---" * (len(other) + 1) + "|"]
    by = {n: {r["factor"]: r for r in tables[n]} for n in other}
    for r in tables[prim]:
        f = r["factor"]
        body.append(f"| {f} | " + " | ".join(f"{by[n][f]['mu_star']:.2f}" for n in other) + " |")
    best = max(outputs.items(), key=lambda kv: kv[1].get("pucks_2", -1.0))
    bp = next(q for q in design["points"] if q["id"] == best[0])
    body += ["", "## Best point for 2 robots", "",
             f"{best[0]}: " + ", ".join(f"{k} {v:.1f}" for k, v in best[1].items()), "",
             "```yaml"] + [f"{k}: {v}" for k, v in bp["values"].items()] + ["```", ""]
    return "\n".join(head + body) + "\n"


def plot_effects(png, cfg, tables, r_done):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    prim = cfg["primary"]
    rows = tables[prim][::-1]
    fig, (a, b) = plt.subplots(1, 2, figsize=(13, 0.28 * len(rows) + 2.0))
    y = np.arange(len(rows))
    mu = np.array([r["mu_star"] for r in rows])
    err = np.array([[r["mu_star"] - r["mu_star_lo"] for r in rows],
                    [r["mu_star_hi"] - r["mu_star"] for r in rows]])
    colours = ["0.6" if r["factor"] == DUMMY else "C0" for r in rows]
    a.barh(y, mu, xerr=err, color=colours, capsize=2)
    a.set_yticks(y, [r["factor"] for r in rows], fontsize=7)
    floor = next((r["mu_star"] for r in rows if r["factor"] == DUMMY), None)
    if floor is not None:
        a.axvline(floor, color="0.4", ls="--", lw=1, label="dummy (noise floor)")
        a.legend(fontsize=7, loc="lower right")
    a.set_xlabel(f"mu* of {prim} (per whole range), 95 % bootstrap interval")
    a.set_title(f"Morris, {r_done} trajectories", fontsize=9)
    b.scatter(mu, [r["sigma"] for r in rows], c=colours, s=14)
    for r in rows[-5:]:
        b.annotate(r["factor"].split(".")[-1], (r["mu_star"], r["sigma"]), fontsize=7)
    b.set_xlabel("mu*")
    b.set_ylabel("sigma")
    fig.tight_layout()
    tmp = png.with_name(png.name + ".part.png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    tmp.replace(png)


# --- the run ---

def _file_hash(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]


def prepare(cal, out, cfg):
    out.mkdir(parents=True, exist_ok=True)
    design = build_design(cfg)
    stamp = {"file_hash": _file_hash(cal), "register_hash": _file_hash(cfg["register"])}
    dj = out / "design.json"
    if dj.exists():
        old = json.loads(dj.read_text())
        if {k: old.get(k) for k in stamp} != stamp:
            raise InputError(str(out), "design.json", "this folder holds another sensitivity "
                             "study (a different file or register); use another --out")
        return old
    design.update(stamp)
    write_atomic(out / "sensitivity.yaml", Path(cal).read_text())
    write_atomic(dj, json.dumps(design, indent=1) + "\n")
    return design


def read_outputs(out, design, counts, trials):
    """Outputs of every point whose evaluation finished."""
    done = {}
    for q in design["points"]:
        runs = out / "points" / q["id"] / "out" / "runs.csv"
        if not runs.exists():
            continue
        try:
            res = ev.read_runs(runs.parent)
        except (RuntimeError, KeyError, ValueError):
            continue
        if sorted(res) == sorted(counts):
            if all(len(res[c]["pucks_in_goal"]) == trials for c in counts):
                done[q["id"]] = outputs_of(res, counts)
    return done


def write_outputs(out, design, outputs, counts):
    names = output_names(counts)
    head = ["point", "trajectory", "step", "seed"] + names + list(design["points"][0]["values"])
    lines = [",".join(head)]
    for q in design["points"]:
        if q["id"] not in outputs:
            continue
        o = outputs[q["id"]]
        lines.append(",".join([q["id"], str(q["trajectory"]), str(q["step"]), str(q["seed"])]
                              + [f"{o[n]:.4g}" for n in names]
                              + [str(v) for v in q["values"].values()]))
    write_atomic(out / "outputs.csv", "\n".join(lines) + "\n")


def run(cal, out, jobs=1, world_keys=None, log=sys.stderr):
    cfg = load_config(cal, world_keys)
    out = Path(out)
    design = prepare(cal, out, cfg)
    e = cfg["evaluation"]
    outputs = read_outputs(out, design, e["counts"], e["trials"])
    todo = [q for q in design["points"] if q["id"] not in outputs]
    print(f"zumotwin: sensitivity: {len(design['points'])} points, {len(outputs)} done, "
          f"{len(todo)} to run -> {out}", file=log)
    for q in todo:
        res = ev.evaluate(register.overrides(cfg["entries"], q["values"]),
                          out / "points" / q["id"], trials=e["trials"], seed=q["seed"],
                          counts=e["counts"], duration=e["duration"], jobs=jobs,
                          world=e["world"], base_set=e["set"])
        outputs[q["id"]] = outputs_of(res, e["counts"])
        write_outputs(out, design, outputs, e["counts"])
        if q["step"] == len(design["factors"]):  # a trajectory's last point
            write_effects(out, cfg, design, outputs)
        print(f"zumotwin: sensitivity: {q['id']} done ({len(outputs)} of "
              f"{len(design['points'])})", file=log, flush=True)
    write_outputs(out, design, outputs, e["counts"])
    stem = write_effects(out, cfg, design, outputs)
    print(f"zumotwin: sensitivity: {out / (stem or 'effects')}.md", file=log)
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(prog="zumotwin sensitivity", description=__doc__.split("\n")[0])
    ap.add_argument("file", help="sensitivity file (worlds/calibration/sensitivity-*.yaml)")
    ap.add_argument("--out", required=True, help="output folder; run again to resume")
    ap.add_argument("-j", "--jobs", type=int, default=1, help="runs in parallel per point")
    a = ap.parse_args(argv)
    if a.jobs < 1:
        raise InputError("--jobs", str(a.jobs), "a number of processes >= 1")
    keys = register.world_keys(zumotwin_binary())
    return run(a.file, a.out, a.jobs, keys)


if __name__ == "__main__":
    main_guard(main)
