#!/usr/bin/python3
"""A grid of `zumotwin kinematic` runs: which settings make OC2 orbit clockwise and off the goal band
from every start (docs/oc2-diagnosis.md §6-§7). Each --grid KEY=V1,V2,... is a world key (as for
--set), or field_dir=DIR1,DIR2 for fields made by `zumotwin field` (DIR/field.png and
DIR/eval.png); every combination runs the kinematic model over the default starts and prints one row:
the slowest and the mean clockwise speed (m/s) and the largest share of time on black. Rows are
sorted best first (slowest start fastest clockwise). Two runs at a time.

Usage: /usr/bin/python3 scripts/kinematic_grid.py [--exe BUILD/zumotwin] [--world worlds/line.yaml]
         [--footprint M] [--duration S] --grid robots.controller.omega_max=2,3,6.25 [--grid ...]
"""
import argparse
import itertools
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor


def run(args, combo):
    cmd = [args.exe, "kinematic", args.world, "--footprint", str(args.footprint),
           "--duration", str(args.duration)]
    for key, value in combo:
        if key == "field_dir":
            cmd += ["--set", f"arena.field={value}/field.png", "--set", f"arena.eval={value}/eval.png"]
        else:
            cmd += ["--set", f"{key}={value}"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        print(done.stderr.strip(), file=sys.stderr)
        sys.exit(done.returncode)
    rows = [line.split() for line in done.stdout.splitlines() if line.startswith("[")]
    cw = [float(r[-3]) for r in rows]
    black = [float(r[-2]) for r in rows]
    return combo, min(cw), sum(cw) / len(cw), max(black)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--exe", default="build/zumotwin")
    p.add_argument("--world", default="worlds/line.yaml")
    p.add_argument("--footprint", type=float, default=0.004, help="m, sensor footprint radius")
    p.add_argument("--duration", type=float, default=80.0, help="s per start")
    p.add_argument("--grid", action="append", required=True, help="KEY=V1,V2,... (repeatable)")
    args = p.parse_args()
    axes = []
    for g in args.grid:
        key, sep, values = g.partition("=")
        if not sep or not values:
            print(f"kinematic_grid.py: --grid: {g}: KEY=V1,V2,... expected", file=sys.stderr)
            sys.exit(2)
        axes.append([(key, v) for v in values.split(",")])
    combos = list(itertools.product(*axes))
    with ThreadPoolExecutor(2) as pool:
        results = list(pool.map(lambda c: run(args, c), combos))
    results.sort(key=lambda r: -r[1])
    print("| " + " | ".join(key for key, _ in combos[0]) + " | slowest cw m/s | mean cw m/s | max on black |")
    print("|" + "---|" * (len(axes) + 3))
    for combo, slowest, mean, black in results:
        print("| " + " | ".join(v for _, v in combo) + f" | {slowest:+.3f} | {mean:+.3f} | {black:.2f} |")


if __name__ == "__main__":
    main()
