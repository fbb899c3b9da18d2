#!/usr/bin/env python3
"""One unknown at a time at each end of its register range (each alternative of a choice), all
others at today's values: the 2-robot Table I trial (worlds/line.yaml, OC2, 40 pucks, 240 s) on
seeds 1 and 2, and today's values on seeds 1-4. A value at which the two robots gather no more
than 5 pucks on both seeds breaks the swarm by itself; the hardware's Table I (29-39 of 40) rules
it out. docs/sensitivity.md ("Stage 2") uses the list to cut the register for the second study.

    scripts/register-extremes.py OUT [--bin build/zumotwin]

Runs land in OUT/runs/<key>=<value>@<seed>/ (a finished run is not run again, so a killed call
resumes); OUT/extremes.csv and OUT/extremes.md are written at the end from every finished run.
Runs one trial at a time: about 150 runs of 4-5 CPU-seconds each.
"""

import argparse
import csv
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from zumotwin import register  # noqa: E402

TRIAL = ["--set", "robots.controller.type=oc2", "--set", "robots.count=2", "--set",
         "pucks.count=40", "--set", "pucks.min_wall_distance=0.05", "--set",
         "trial.duration=240", "--set", "trial.record_rate=0"]
SEEDS = (1, 2)
TODAY_SEEDS = (1, 2, 3, 4)
BROKEN = 5  # pucks: at most this many on every seed


def shown(v):
    return str(v).lower() if isinstance(v, bool) else str(v)


def jobs(entries):
    """(key, value, seed, extra --set arguments) for every extreme, then today's values."""
    out = []
    for e in entries:
        ends = e["choices"] if e["kind"] == "choice" else e["range"]
        for v in ends:
            if v == e["value"]:
                continue
            sets = ["--set", f"{e['key']}={shown(v)}"]
            if e.get("mirror"):
                sets += ["--set", f"{e['mirror']}={-v}"]
            out += [(e["key"], shown(v), s, sets) for s in SEEDS]
    out += [("today", "", s, []) for s in TODAY_SEEDS]
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out")
    p.add_argument("--bin", default=str(ROOT / "build" / "zumotwin"))
    a = p.parse_args()
    out = Path(a.out)
    rows = []
    for key, value, seed, sets in jobs(register.load(ROOT / "worlds/calibration/unknowns.yaml")):
        tag = (f"{key}={value}" if key != "today" else "today").replace("/", "_") + f"@{seed}"
        run = out / "runs" / tag
        if not (run / "summary.json").is_file():
            subprocess.run([a.bin, "run", str(ROOT / "worlds/line.yaml"), *TRIAL, *sets,
                            "--seed", str(seed), "--out", str(run)], check=True,
                           stdout=subprocess.DEVNULL)
        s = json.loads((run / "summary.json").read_text())
        rows.append({"key": key, "value": value, "seed": seed,
                     "pucks_in_goal": s["pucks_in_goal"], "stuck_events": s["stuck_events"]})
    with open(out / "extremes.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    cells = {}
    for r in rows:
        cells.setdefault((r["key"], r["value"]), []).append(r)
    lines = ["| unknown | value | pucks in the goal (seeds) | stuck events | breaks the swarm |",
             "|---|---|---|---|---|"]
    for (key, value), rs in cells.items():
        pucks = [r["pucks_in_goal"] for r in rs]
        broken = key != "today" and max(pucks) <= BROKEN
        lines.append(f"| `{key}` | {value or 'today'} | {', '.join(map(str, pucks))} | "
                     f"{', '.join(str(r['stuck_events']) for r in rs)} | "
                     f"{'**yes**' if broken else ''} |")
    (out / "extremes.md").write_text("\n".join(lines) + "\n")
    print(f"register-extremes: {len(rows)} runs -> {out / 'extremes.md'}")


if __name__ == "__main__":
    main()
