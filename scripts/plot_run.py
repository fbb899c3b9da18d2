#!/usr/bin/python3
"""Plot of one trial (zumotwin run): reads DIR/metrics.csv and DIR/summary.json and writes DIR/proportion_in_goal.png,
the share of pucks within or touching the goal region over time, with the share wholly inside.
Needs Debian's python3-matplotlib; exits 3 without it (the trial's results are not affected).

Usage: /usr/bin/python3 scripts/plot_run.py DIR
"""
import csv
import json
import os
import sys


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run_dir = sys.argv[1]
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_run.py: python3-matplotlib is missing; no plot written", file=sys.stderr)
        sys.exit(3)
    with open(os.path.join(run_dir, "metrics.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_run.py: {run_dir}/metrics.csv: no rows")
    t = [float(r["time"]) for r in rows]
    touching = [float(r["proportion_in_goal"]) for r in rows]
    with open(os.path.join(run_dir, "summary.json")) as f:
        pucks = len(json.load(f)["pucks"]) or 1
    wholly = [float(r["pucks_wholly_in_goal"]) / pucks for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4), dpi=110)
    ax.plot(t, touching, label="within or touching the goal", color="tab:red")
    ax.plot(t, wholly, label="wholly inside the goal", color="tab:blue", linestyle="--")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("proportion of pucks")
    ax.set_ylim(0, 1)
    ax.set_xlim(0, t[-1] if t[-1] > 0 else 1)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left")
    ax.set_title(os.path.basename(os.path.normpath(run_dir)))
    fig.tight_layout()
    out = os.path.join(run_dir, "proportion_in_goal.png")
    fig.savefig(out + ".part.png")
    os.replace(out + ".part.png", out)
    print(f"plot: {out}")


if __name__ == "__main__":
    main()
