#!/usr/bin/env python3
"""Wall episodes and robot pairing from the trace of OC2 runs (docs/oc2-diagnosis.md §9).

    scripts/wall_episodes.py RUN_DIR [RUN_DIR ...] [--width 1.649] [--height 0.928]

Each RUN_DIR is a `zumotwin run` output with trace.csv (record it at 2 Hz or more:
`--set trial.record_rate=2`). A wall episode is a stretch of at least --min-episode seconds with
the robot's centre within --wall metres of a wall (0.13 m: the skirt at or within 6 cm of it).
Episodes are split by the nearest other robot: already within --near metres when the episode
began, came that near during it, or never. Also prints the share of robot-time with another
robot within --near (and touching, centres < 0.15 m).
"""
import argparse
import collections
import csv
import math
import os
import sys


def fail(message):
    print(f"wall_episodes.py: {message}", file=sys.stderr)
    sys.exit(2)


def read_positions(run_dir):
    """{time: {robot index: (x, y)}} from trace.csv, robots only."""
    path = os.path.join(run_dir, "trace.csv")
    if not os.path.exists(path):
        fail(f"{run_dir}: trace.csv: missing (run with --set trial.record_rate=2)")
    positions = collections.defaultdict(dict)
    with open(path) as f:
        for row in csv.DictReader(f):
            if row["kind"] == "robot":
                positions[float(row["t"])][row["index"]] = (float(row["x"]), float(row["y"]))
    return [positions[t] for t in sorted(positions)], sorted(positions)


def nearest_other(frame, robot):
    others = [math.dist(frame[robot], p) for k, p in frame.items() if k != robot]
    return min(others) if others else math.inf


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--width", type=float, default=1.649, help="m, arena x extent")
    ap.add_argument("--height", type=float, default=0.928, help="m, arena y extent")
    ap.add_argument("--wall", type=float, default=0.13, help="m, centre-to-wall distance")
    ap.add_argument("--near", type=float, default=0.3, help="m, centre-to-centre distance")
    ap.add_argument("--min-episode", type=float, default=4.0, help="s, shortest wall episode")
    a = ap.parse_args()

    def wall_distance(p):
        return min(p[0], a.width - p[0], p[1], a.height - p[1])

    kinds = collections.defaultdict(list)  # kind -> episode lengths, s
    samples = near = touching = 0
    for run in a.runs:
        frames, times = read_positions(run)
        if len(times) < 2:
            continue
        dt = times[1] - times[0]
        for robot in frames[0]:
            dist = [nearest_other(f, robot) for f in frames]
            at_wall = [wall_distance(f[robot]) < a.wall for f in frames] + [False]
            samples += len(frames)
            near += sum(d < a.near for d in dist)
            touching += sum(d < 0.15 for d in dist)
            start = None
            for i, w in enumerate(at_wall):
                if w and start is None:
                    start = i
                elif not w and start is not None:
                    length = (i - start) * dt
                    if length >= a.min_episode:
                        span = dist[start:i]
                        if span[0] < a.near:
                            kinds["other robot near when it began"].append(length)
                        elif min(span) < a.near:
                            kinds["other robot came near during it"].append(length)
                        else:
                            kinds["no other robot near"].append(length)
                    start = None
    if not samples:
        fail("RUN_DIR: trace.csv: no robot rows in the given runs")
    print(f"robot-time with another robot within {a.near} m: {near / samples:.2f} "
          f"(touching, < 0.15 m: {touching / samples:.2f})")
    print(f"wall episodes (>= {a.min_episode} s within {a.wall} m of a wall):")
    for kind, lengths in sorted(kinds.items()):
        print(f"  {kind:34s} {len(lengths):4d}  mean {sum(lengths) / len(lengths):5.1f} s"
              f"  total {sum(lengths):6.0f} s")


if __name__ == "__main__":
    main()
