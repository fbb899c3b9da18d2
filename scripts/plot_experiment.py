#!/usr/bin/python3
"""Plots of an experiment folder (zumotwin experiment / aggregate): reads DIR/experiment.json,
DIR/aggregate.csv and DIR/runs.csv, writes DIR/plots/<metric>.png (mean over time per condition
with its 95 % confidence band) and, for a `cross:` experiment, DIR/plots/cross_<metric>.png (the
final mean and 95 % interval along each key's sweep through the centre), both from aggregate.csv,
and, when the experiment names a heatmap, DIR/plots/heatmap_<metric>.png (the mean over each
cell's ok runs of the metric's final value, from runs.csv: the values the report ranks, and a
folder holding only experiment.json and runs.csv, like docs/example-report/masks, can be
redrawn). Needs Debian's python3-matplotlib; exits 3 without it.

Usage: /usr/bin/python3 scripts/plot_experiment.py DIR
"""
import csv
import json
import math
import os
import sys

MAX_LINES = 12  # more conditions than this make a line plot unreadable: heatmap or none



def save(fig, path):
    """The figure to path.part, then renamed: a killed plotter leaves no half-written PNG."""
    part = f"{path}.{os.getpid()}.part"
    fig.savefig(part, dpi=120, format="png")
    os.replace(part, path)

def read_csv(path):
    """Its rows, or [] when the file does not exist."""
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def load(dir_):
    with open(os.path.join(dir_, "experiment.json")) as f:
        exp = json.load(f)
    rows = read_csv(os.path.join(dir_, "aggregate.csv"))
    return exp, rows, read_csv(os.path.join(dir_, "runs.csv"))


def metrics_of(rows):
    if not rows:
        return []
    return [c[: -len("_mean")] for c in rows[0].keys() if c.endswith("_mean")]


def num(text):
    return float(text) if text not in ("", None) else math.nan


def label(exp, cond_values):
    keys = exp.get("keys", [])
    return ", ".join(f"{k.split('.')[-1]}={v}" for k, v in zip(keys, cond_values)) or "all runs"


def line_plot(plt, exp, rows, metric, path):
    by_cond = {}
    for r in rows:
        by_cond.setdefault(int(r["condition"]), []).append(r)
    fig, ax = plt.subplots(figsize=(8, 5))
    for cond, rs in sorted(by_cond.items()):
        t = [num(r["time"]) for r in rs]
        mean = [num(r[metric + "_mean"]) for r in rs]
        lo = [num(r[metric + "_ci_low"]) for r in rs]
        hi = [num(r[metric + "_ci_high"]) for r in rs]
        n = max(int(r["n"]) for r in rs)
        (line,) = ax.plot(t, mean, label=f"{label(exp, exp['conditions'][cond])} (n={n})")
        ax.fill_between(t, lo, hi, color=line.get_color(), alpha=0.25, linewidth=0)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(metric)
    ax.set_title(f"{exp.get('name', '')}: {metric}, mean and 95 % confidence band")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    fig.tight_layout()
    save(fig, path)
    plt.close(fig)


def final_rows(rows):
    """condition -> its aggregate row at the last time."""
    last = {}
    for r in rows:
        c = int(r["condition"])
        if c not in last or num(r["time"]) > num(last[c]["time"]):
            last[c] = r
    return last


def final_values(runs, metric):
    """condition -> the metric's final value of each of its ok runs (runs.csv)."""
    values = {}
    for r in runs:
        if r.get("status") == "ok" and r.get(metric, "") != "":
            values.setdefault(int(r["condition"]), []).append(float(r[metric]))
    return values


def heatmap(plt, exp, finals, spec, path):
    keys = exp["keys"]
    xi, yi = keys.index(spec["x"]), keys.index(spec["y"])
    metric = spec["metric"]
    xs = sorted({v[xi] for v in exp["conditions"]}, key=lambda s: float(s))
    ys = sorted({v[yi] for v in exp["conditions"]}, key=lambda s: float(s))
    grid = [[math.nan] * len(xs) for _ in ys]
    trials = set()
    for c, vs in finals.items():
        v = exp["conditions"][c]
        grid[ys.index(v[yi])][xs.index(v[xi])] = sum(vs) / len(vs)
        trials.add(len(vs))
    fig, ax = plt.subplots(figsize=(8, 7))
    im = ax.imshow(grid, origin="lower", aspect="auto", interpolation="nearest",
                   extent=(-0.5, len(xs) - 0.5, -0.5, len(ys) - 0.5))
    step = max(1, len(xs) // 16)
    ax.set_xticks(range(0, len(xs), step), [xs[i] for i in range(0, len(xs), step)])
    step = max(1, len(ys) // 16)
    ax.set_yticks(range(0, len(ys), step), [ys[i] for i in range(0, len(ys), step)])
    ax.set_xlabel(spec["x"])
    ax.set_ylabel(spec["y"])
    lo, hi = min(trials, default=0), max(trials, default=0)
    n = f"{lo}" if lo == hi else f"{lo}-{hi}"
    ax.set_title(f"{exp.get('name', '')}: final {metric} (mean of {n} trials per cell)")
    fig.colorbar(im, ax=ax, label=metric)
    if exp.get("report") == "masks" and "13" in xs and "18" in ys:  # the paper's choice
        ax.plot(xs.index("13"), ys.index("18"), marker="o", markersize=12, markerfacecolor="none",
                markeredgecolor="red", markeredgewidth=2, label="paper: (13, 18)")
        ax.legend(loc="upper right", fontsize="small")
    fig.tight_layout()
    save(fig, path)
    plt.close(fig)


def cross_plot(plt, exp, rows, metric, path):
    keys, centre = exp["keys"], exp["cross"]
    last = final_rows(rows)
    fig, axes = plt.subplots(len(keys), 1, figsize=(9, 3.2 * len(keys)), squeeze=False)
    for k, (key, ax) in enumerate(zip(keys, axes[:, 0])):
        others = [i for i in range(len(keys)) if i != k]
        sweep = [(float(v[k]), c) for c, v in enumerate(exp["conditions"])
                 if all(v[i] == centre[keys[i]] for i in others) and c in last]
        sweep.sort()
        x = [v for v, _ in sweep]
        mean = [num(last[c][metric + "_mean"]) for _, c in sweep]
        lo = [m - num(last[c][metric + "_ci_low"]) for m, (_, c) in zip(mean, sweep)]
        hi = [num(last[c][metric + "_ci_high"]) - m for m, (_, c) in zip(mean, sweep)]
        ax.errorbar(x, mean, yerr=[lo, hi], fmt="o", markersize=3, capsize=2, linewidth=0.8)
        ax.axvline(float(centre[key]), color="red", linewidth=1, alpha=0.6,
                   label=f"centre {key.split('.')[-1]} = {centre[key]}")
        fixed = ", ".join(f"{keys[i].split('.')[-1]}={centre[keys[i]]}" for i in others)
        ax.set_xlabel(f"{key}" + (f"  ({fixed})" if fixed else ""))
        ax.set_ylabel(metric)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="small", loc="upper right")
    axes[0, 0].set_title(f"{exp.get('name', '')}: final {metric}, mean and 95 % interval "
                         "along each key through the centre")
    fig.tight_layout()
    save(fig, path)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    dir_ = sys.argv[1]
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_experiment.py: python3-matplotlib is not installed (apt-get install "
              "python3-matplotlib): no plots", file=sys.stderr)
        return 3
    exp, rows, runs = load(dir_)
    spec = exp.get("heatmap")
    finals = final_values(runs, spec["metric"]) if spec else {}
    if not rows and not finals:
        print(f"plot_experiment.py: {dir_}/aggregate.csv has no rows (no metrics.csv in any run): "
              "no plots", file=sys.stderr)
        return 0
    out = os.path.join(dir_, "plots")
    os.makedirs(out, exist_ok=True)
    wanted = exp.get("plots") or metrics_of(rows)
    if len(exp["conditions"]) <= MAX_LINES:
        for m in wanted:
            if m in metrics_of(rows):
                line_plot(plt, exp, rows, m, os.path.join(out, f"{m}.png"))
    if exp.get("cross"):
        for m in wanted:
            if m in metrics_of(rows):
                cross_plot(plt, exp, rows, m, os.path.join(out, f"cross_{m}.png"))
    if finals:
        heatmap(plt, exp, finals, spec, os.path.join(out, f"heatmap_{spec['metric']}.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
