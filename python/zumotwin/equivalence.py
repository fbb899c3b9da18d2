"""`zumotwin equivalence EXP.yaml --out DIR`: are two fidelities the same on outcomes?

Runs the experiment's conditions and seeds twice, once at physics.fidelity full and once at fast
(each side one `zumotwin experiment` folder, so -j and --resume are the runner's), or takes the
full side from an existing folder (--full DIR: an experiment folder or any folder with a runs.csv,
e.g. docs/example-report/robots). Per condition it writes both means, the difference fast - full
with its 90 % Welch interval, the two one-sided tests (TOST) against +-margin, the two-sample
Kolmogorov-Smirnov p-value on the metric, the stuck-event means and a verdict: equivalent when the
90 % interval lies inside the margin. Also the health of each side (escaped pucks, NaN bodies,
rejected contacts, penetration, pucks lifted off the screen's plane). Output: DIR/equivalence.md,
DIR/equivalence.csv.

`zumotwin equivalence --bench FULL FAST --out DIR` compares two skirt-bench folders instead
(`zumotwin skirt-bench ... --fidelity full` and `--fidelity fast`, the same skirts, trials and
seed): per skirt and scenario the success rate (or --metric: a bench.csv column), paired by trial,
with the margin in its unit (--margin 0.1 for a rate).
"""

import argparse
import math
from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from scipy import stats

from zumotwin import common

SIDES = ("full", "fast")
ALPHA = 0.05  # each one-sided test; the 90 % interval is its two-sided picture


def parse_args(argv):
    p = argparse.ArgumentParser(prog="zumotwin equivalence", description=__doc__.split("\n")[0])
    p.add_argument("experiment", nargs="?", help="experiment file (worlds/experiments/*.yaml)")
    p.add_argument("--bench", nargs=2, metavar=("FULL", "FAST"),
                   help="compare two skirt-bench folders (bench.csv) instead of an experiment")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--full", action="append", default=[],
                   help="existing full-side folder with a runs.csv (not run again); repeat it "
                        "to pool folders run on other seeds")
    p.add_argument("--compared", action="append", default=[],
                   help="existing compared-side folder with a runs.csv (not run again; e.g. an "
                        "experiment run at fast by itself); repeatable as --full")
    p.add_argument("--trials", type=int, default=0, help="trials per condition (both sides)")
    p.add_argument("-j", "--jobs", type=int, default=1, help="parallel runs (the runner's -j)")
    p.add_argument("--metric", default="pucks_in_goal", help="runs.csv column compared")
    p.add_argument("--margin", type=float, default=4.0,
                   help="equivalence margin, in the metric's unit (default 4 pucks)")
    p.add_argument("--fast-fidelity", default="fast", choices=["fast", "full"],
                   help="physics.fidelity of the compared side (full: a side identical to the "
                        "reference, a check of the method)")
    p.add_argument("--fast-set", action="append", default=[], metavar="KEY=VALUE",
                   help="extra world override for the compared side only (repeatable)")
    p.add_argument("--resume", action="store_true", help="keep complete runs of both sides")
    p.add_argument("--compare-only", action="store_true",
                   help="run nothing: compare the runs.csv each side's folder already has "
                        "(e.g. after `zumotwin aggregate DIR/fast` on an unfinished side)")
    return p.parse_args(argv)


def parse_set(text):
    if "=" not in text:
        raise common.InputError("--fast-set", text, "KEY=VALUE")
    k, v = text.split("=", 1)
    return k.strip(), yaml.safe_load(v)


def resolve_file(exp_path, ref, field="world"):
    """A file the experiment names (its world, its profile) as zumotwin finds it
    (core/paths.hpp): as given, beside the experiment file, or in the source tree (this package's
    parent folder)."""
    p = Path(ref)
    for c in (p, exp_path.parent / p, Path(__file__).resolve().parents[2] / p):
        if c.exists():
            return c.resolve()
    raise common.InputError(exp_path, field, f"an existing {field} file, got {ref}")


def side_experiment(exp_path, exp, side, fidelity, extra_sets, out):
    """The experiment file of one side: the original with physics.fidelity (and any extra
    overrides) added to its `set:` and the world and profile named by absolute path (the side's
    file is written elsewhere, so a path relative to the experiment would no longer resolve)."""
    e = dict(exp)
    e["name"] = f"{exp.get('name', exp_path.stem)}-{side}"
    e["world"] = str(resolve_file(exp_path, exp["world"]))
    if exp.get("profile"):
        e["profile"] = str(resolve_file(exp_path, exp["profile"], "profile"))
    e.pop("report", None)  # the side folders are not the paper study's report
    sets = dict(exp.get("set") or {})
    sets["physics.fidelity"] = fidelity
    sets.update(extra_sets)
    e["set"] = sets
    path = out / "sides" / f"{side}.yaml"
    text = yaml.safe_dump(e, sort_keys=False)
    if not path.exists() or path.read_text() != text:
        common.write_atomic(path, text)
    return path


def run_side(exp_file, folder, args):
    if args.compare_only:
        return Path(folder) / "runs.csv"
    cmd = ["experiment", exp_file, "--out", folder, "-j", args.jobs, "--quiet"]
    if args.trials > 0:
        cmd += ["--trials", args.trials]
    if args.resume or (Path(folder) / "experiment.json").exists():
        cmd.append("--resume")
    common.run_zumotwin(cmd)
    runs = Path(folder) / "runs.csv"
    if not runs.exists():
        raise RuntimeError(f"{folder}: no runs.csv after the experiment")
    return runs


def read_table(csv, where, missing, columns):
    """A side's CSV (runs.csv, bench.csv) with the columns the comparison needs, checked."""
    if not csv.is_file():
        raise common.InputError(where, csv.name, missing)
    d = pd.read_csv(csv)
    for col in columns:
        if col not in d.columns:
            raise common.InputError(csv, col, f"a {csv.name} column the comparison needs")
    return d


def pooled_runs(paths, side, fidelity):
    """The runs of one side from several folders (the same conditions run on other seeds). A
    seed twice in one condition would pair one run with two: one line naming the folder."""
    runs = []
    for path in paths:
        d = read_runs(path, side, fidelity)
        for prev in runs:
            both = d.merge(prev, on=["condition", "seed"])
            if not both.empty:
                raise common.InputError(path, "seed", f"a seed already in another {side} folder "
                                        f"({int(both['seed'].iloc[0])}): pool runs of other seeds")
        runs.append(d)
    return pd.concat(runs, ignore_index=True)


def read_runs(path, side, fidelity):
    path = Path(path)
    csv = path / "runs.csv" if path.is_dir() else path
    d = read_table(csv, path, "no runs.csv in this folder",
                   ("condition", "trial", "seed", "status"))
    d = d[d["status"] == "ok"].copy()
    # Runs written by a zumotwin older than the column (a whole folder, or the first runs of a
    # resumed one): the side's own fidelity (what its experiment file sets), which is "full" for
    # runs from before physics.fidelity.
    if "physics_fidelity" not in d.columns:
        d["physics_fidelity"] = fidelity
    d["physics_fidelity"] = d["physics_fidelity"].fillna(fidelity)
    d["side"] = side
    return d


def grid_keys(exp):
    return [k for k in (exp.get("grid") or {})]


def welch(a, b):
    """Difference mean(b) - mean(a), its standard error and Welch's degrees of freedom."""
    na, nb = len(a), len(b)
    va, vb = np.var(a, ddof=1) / na, np.var(b, ddof=1) / nb
    se = math.sqrt(va + vb)
    if se == 0:
        return float(np.mean(b) - np.mean(a)), 0.0, float(na + nb - 2)
    df = (va + vb) ** 2 / (va**2 / (na - 1) + vb**2 / (nb - 1))
    return float(np.mean(b) - np.mean(a)), se, df


def tost(diff, se, df, margin):
    """The larger of the two one-sided p-values (H0: |true difference| >= margin)."""
    if se == 0:
        return 0.0 if abs(diff) < margin else 1.0
    p_low = stats.t.sf((diff + margin) / se, df)
    p_high = stats.t.cdf((diff - margin) / se, df)
    return float(max(p_low, p_high))


def power_at_zero(sd, n_a, n_b, margin):
    """TOST power if the fidelities were truly equal (normal approximation)."""
    se = sd * math.sqrt(1 / n_a + 1 / n_b)
    if se == 0:
        return 1.0
    z = stats.norm.ppf(1 - ALPHA)
    return float(max(0.0, 2 * stats.norm.cdf(margin / se - z) - 1))


def compare(full, fast, keys, metric, margin):
    rows = []
    for cond in sorted(set(full["condition"]) | set(fast["condition"])):
        a = full[full["condition"] == cond]
        b = fast[fast["condition"] == cond]
        # The same seeds on both sides: a run missing on one side is left out of both.
        common_seeds = set(a["seed"]) & set(b["seed"])
        a = a[a["seed"].isin(common_seeds)]
        b = b[b["seed"].isin(common_seeds)]
        if len(a) < 2 or len(b) < 2:
            continue
        x, y = a[metric].to_numpy(float), b[metric].to_numpy(float)
        diff, se, df = welch(x, y)
        t = stats.t.ppf(1 - ALPHA, df) if se > 0 else 0.0
        lo, hi = diff - t * se, diff + t * se
        ks = float(stats.ks_2samp(x, y).pvalue)
        pooled_sd = math.sqrt((np.var(x, ddof=1) + np.var(y, ddof=1)) / 2)
        if -margin < lo and hi < margin:
            verdict = "equivalent"
        elif hi < -margin or lo > margin:
            verdict = "not equivalent (different)"
        else:
            verdict = "not equivalent (interval crosses the margin)"
        row = {k: a[k].iloc[0] if k in a.columns else "" for k in keys}
        row.update({
            "condition": int(cond), "n_full": len(x), "n_fast": len(y),
            "mean_full": x.mean(), "mean_fast": y.mean(), "diff": diff, "ci90_low": lo,
            "ci90_high": hi, "margin": margin, "p_tost": tost(diff, se, df, margin),
            "ks_p": ks, "power_if_equal": power_at_zero(pooled_sd, len(x), len(y), margin),
            "stuck_full": a["stuck_events"].mean() if "stuck_events" in a else float("nan"),
            "stuck_fast": b["stuck_events"].mean() if "stuck_events" in b else float("nan"),
            "verdict": verdict,
        })
        rows.append(row)
    return pd.DataFrame(rows)


def health(d):
    def col(name, how):
        return getattr(d[name], how)() if name in d.columns else float("nan")
    return {
        "runs": len(d), "fidelity": ",".join(sorted(set(map(str, d["physics_fidelity"])))),
        "rate_hz": ",".join(sorted({f"{r:g}" for r in d["physics_rate_hz"]}))
        if "physics_rate_hz" in d.columns else "",
        "escaped": col("escaped_pucks", "sum"), "nan": col("nan_count", "sum"),
        "rejected": col("rejected_contacts", "sum"),
        "max_depth_mm": 1e3 * col("max_penetration_m", "max"),
        "p999_mean_mm": 1e3 * col("penetration_p999_m", "mean"),
        "steps_over_2mm_pct": 100 * col("steps_over_2mm_fraction", "mean"),
        "lifted_pct": 100 * col("lifted_puck_fraction", "mean"),  # pucks on another body
        "run_s": col("run_wall_time_s", "sum"),  # wall time: comparable only run side by side
    }


def fmt(v, digits=2):
    if isinstance(v, (float, np.floating)):
        return "—" if math.isnan(v) else f"{v:.{digits}f}"  # not recorded
    return str(v)


def markdown(exp_path, table, sides, args, keys):
    lines = [f"# Equivalence: {exp_path}", "",
             f"Metric `{args.metric}`, margin +-{args.margin:g}; compared side: physics.fidelity "
             f"{args.fast_fidelity}" + (f" with {', '.join(args.fast_set)}" if args.fast_set else "")
             + ". Difference = compared - full, 90 % Welch interval; equivalent when the interval "
             "lies inside the margin (two one-sided tests at 5 %). KS: two-sample "
             "Kolmogorov-Smirnov p-value on the metric. Power: TOST power at this n and the "
             "observed spread if the fidelities were equal.", ""]
    head = keys + ["n full / fast", "mean full", "mean fast", "diff [90 % CI]", "p TOST", "KS p",
                   "power", "stuck full / fast", "verdict"]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, r in table.iterrows():
        cells = [fmt(r[k]) for k in keys] + [
            f"{r.n_full} / {r.n_fast}", fmt(r.mean_full), fmt(r.mean_fast),
            f"{r['diff']:+.2f} [{r.ci90_low:+.2f}, {r.ci90_high:+.2f}]", fmt(r.p_tost, 3),
            fmt(r.ks_p, 3), fmt(r.power_if_equal), f"{r.stuck_full:.1f} / {r.stuck_fast:.1f}",
            r.verdict]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "Health per side (all runs compared):", "",
              "| side | fidelity | rate Hz | runs | escaped | NaN | rejected contacts | "
              "deepest mm | mean p99.9 mm | mean % steps > 2 mm | mean % pucks lifted | "
              "run s (sum of wall times) |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for side, h in sides.items():
        lines.append(f"| {side} | {h['fidelity']} | {h['rate_hz']} | {h['runs']} | "
                     f"{fmt(h['escaped'], 0)} | {fmt(h['nan'], 0)} | {fmt(h['rejected'], 0)} | "
                     f"{fmt(h['max_depth_mm'])} | {fmt(h['p999_mean_mm'])} | "
                     f"{fmt(h['steps_over_2mm_pct'], 3)} | {fmt(h['lifted_pct'])} | "
                     f"{fmt(h['run_s'], 0)} |")
    return "\n".join(lines) + "\n"


def read_bench(path, side):
    """A skirt-bench folder's bench.csv as runs: one condition per (skirt, scenario), the trial
    as the seed that pairs the two sides, failed (non-finite) trials left out."""
    d = read_table(Path(path) / "bench.csv", path, "a skirt-bench folder (zumotwin skirt-bench)",
                   ("skirt", "scenario", "trial", "ok"))
    d["status"] = np.where(d["ok"] == 1, "ok", "failed")
    d["seed"] = d["trial"]
    d["stuck_events"] = d["stuck"] if "stuck" in d.columns else float("nan")
    d["escaped_pucks"] = d["escaped"] if "escaped" in d.columns else float("nan")
    d["physics_fidelity"] = side
    d["side"] = side
    return d[d["status"] == "ok"].copy()


def bench_main(args):
    """--bench FULL FAST: the two skirt benches' cells side by side."""
    if args.margin <= 0:
        raise common.InputError("--margin", str(args.margin), "a positive number")
    full, fast = (read_bench(p, s) for p, s in zip(args.bench, SIDES))
    if args.metric == "pucks_in_goal":
        args.metric = "success"  # the bench's own outcome; pucks_in_goal is the experiments'
    for d, where in ((full, args.bench[0]), (fast, args.bench[1])):
        if args.metric not in d.columns:
            raise common.InputError(where, args.metric, "not a bench.csv column")
    cells = sorted(set(zip(full["skirt"], full["scenario"])) | set(zip(fast["skirt"],
                                                                       fast["scenario"])))
    index = {c: i for i, c in enumerate(cells)}
    for d in (full, fast):
        d["condition"] = [index[c] for c in zip(d["skirt"], d["scenario"])]
    table = compare(full, fast, ["skirt", "scenario"], args.metric, args.margin)
    if table.empty:
        raise common.InputError(args.out, "runs", "no skirt and scenario with two or more trials "
                                "on both sides")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    sides = {"full": bench_health(full), "compared": bench_health(fast)}
    args.fast_fidelity = "fast"
    common.write_atomic(out / "equivalence.csv", table.to_csv(index=False))
    common.write_atomic(out / "equivalence.md",
                        markdown(f"skirt benches {args.bench[0]} and {args.bench[1]}", table,
                                 sides, args, ["skirt", "scenario"]))
    print((out / "equivalence.md").read_text(), end="")
    return 0


def bench_health(d):
    h = {k: float("nan") for k in ("nan", "rejected", "max_depth_mm", "p999_mean_mm",
                                   "steps_over_2mm_pct", "lifted_pct", "run_s")}
    h.update({"runs": len(d), "fidelity": d["physics_fidelity"].iloc[0], "rate_hz": "—",
              "escaped": d["escaped_pucks"].sum()})
    return h


def main(argv):
    args = parse_args(argv)
    if args.bench:
        return bench_main(args)
    if not args.experiment:
        raise common.InputError("equivalence", "experiment", "an experiment file, or --bench "
                                "FULL FAST")
    exp_path = Path(args.experiment)
    if not exp_path.is_file():
        raise common.InputError(exp_path, "file", "no such experiment file")
    try:
        exp = yaml.safe_load(exp_path.read_text())
    except yaml.YAMLError as e:
        raise common.InputError(exp_path, "file", f"not YAML ({e.__class__.__name__})")
    if not isinstance(exp, dict) or "world" not in exp:
        raise common.InputError(exp_path, "world", "an experiment file with a world")
    if args.margin <= 0:
        raise common.InputError("--margin", str(args.margin), "a positive number")
    extra = dict(parse_set(s) for s in args.fast_set)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    if args.full:
        full_runs = pooled_runs(args.full, "full", "full")
    else:
        f = side_experiment(exp_path, exp, "full", "full", {}, out)
        full_runs = read_runs(run_side(f, out / "full", args), "full", "full")
    if args.compared:
        fast_runs = pooled_runs(args.compared, "fast", args.fast_fidelity)
    else:
        g = side_experiment(exp_path, exp, "fast", args.fast_fidelity, extra, out)
        fast_runs = read_runs(run_side(g, out / "fast", args), "fast", args.fast_fidelity)
    for d, where in ((full_runs, "full side"), (fast_runs, "compared side")):
        if args.metric not in d.columns:
            raise common.InputError(where, args.metric, "not a runs.csv column")

    keys = grid_keys(exp)
    table = compare(full_runs, fast_runs, keys, args.metric, args.margin)
    if table.empty:
        raise common.InputError(out, "runs", "no condition with two or more runs on both sides "
                                "at the same seeds")
    used_full = full_runs[full_runs["seed"].isin(set(fast_runs["seed"]))]
    used_fast = fast_runs[fast_runs["seed"].isin(set(full_runs["seed"]))]
    sides = {"full": health(used_full), "compared": health(used_fast)}
    common.write_atomic(out / "equivalence.csv", table.to_csv(index=False))
    common.write_atomic(out / "equivalence.md", markdown(exp_path, table, sides, args, keys))
    print((out / "equivalence.md").read_text(), end="")
    return 0


if __name__ == "__main__":
    common.main_guard(main)
