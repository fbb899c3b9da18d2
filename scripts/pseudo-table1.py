#!/usr/bin/env python3
"""Write a Table I file (the shape of worlds/calibration/table1.yaml) from an experiment folder:
its runs' final pucks in the goal per robot count, so `zumotwin calibrate` can take twin trials
with a hidden profile as if they were the hardware's (a pseudo-reality, docs/calibration.md).

    scripts/pseudo-table1.py FOLDER OUT.yaml

FOLDER is what `zumotwin experiment` wrote for a robots.count grid (experiment.json, runs.csv).
"""
import csv
import json
import sys
from pathlib import Path


def counts_by_robots(folder):
    """{robot count: [pucks in goal of each ok run, in trial order]}."""
    exp = json.loads((folder / "experiment.json").read_text())
    if exp.get("keys") != ["robots.count"]:
        sys.exit(f"zumotwin: {folder / 'experiment.json'}: keys: the grid must be robots.count alone")
    robots = [int(c[0]) for c in exp["conditions"]]
    with open(folder / "runs.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "ok"]
    rows.sort(key=lambda r: (int(r["condition"]), int(r["trial"])))
    out = {n: [] for n in robots}
    for r in rows:
        out[robots[int(r["condition"])]].append(int(r["pucks_in_goal"]))
    if any(len(v) < exp["trials"] for v in out.values()):
        sys.exit(f"zumotwin: {folder / 'runs.csv'}: status: runs missing or failed; resume the experiment")
    return exp, out


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__.strip().split("\n\n")[1].strip())
    folder, out_path = Path(argv[1]), Path(argv[2])
    exp, counts = counts_by_robots(folder)
    lines = [f"# Pseudo-hardware Table I: `{exp['name']}` ({exp['trials']} trials a count, seed "
             f"{exp['base_seed']}), written by scripts/pseudo-table1.py from {folder.name}/runs.csv.",
             f"pucks: {int(exp['set'].get('pucks.count', 40))}",
             f"duration: {exp['duration']:g}", "counts:"]
    lines += [f"  {n}: [{', '.join(map(str, v))}]" for n, v in counts.items()]
    out_path.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv)
