#!/usr/bin/env python3
"""How well the L is formed: the share of the L's stroke that the pucks on it cover, per puck range.

Usage: scripts/lshape-interior.py DIR [DIR ...]
DIR: a folder of `zumotwin experiment worlds/experiments/lshape*.yaml` with its runs/ (each run's
summary.json gives the pucks' final positions). Prints a Markdown table per folder and the verdict.

The paper (§IV-A) says that at the default puck range "the interior of the shape is not
well-formed" and that at the middle range "the shape is much more accurate"; the fraction of
pucks in the goal does not see that (pucks piled on one arm count as much as pucks along the whole
L). Measure: the L's centreline (the polyline of the field's shape.yaml) cut into 0.05 m pieces;
a piece is built when a puck lies on the stroke (within half its width plus half a puck's side)
beside it. Coverage = built pieces / pieces. Rule: the interior is malformed at the longest range
when its mean coverage lies below the middle range's 95 % interval (as the report judges "worse").
"""

import json
import math
import sys
from pathlib import Path

import yaml
from scipy import stats

PIECE = 0.05  # m of centreline per piece
PUCK_HALF = 0.016  # m, half a 4x4 brick's side (docs/hardware.md)


def shape_of(folder):
    """The polyline points and width of the L the folder's runs showed (its field's shape.yaml)."""
    exp = json.loads((Path(folder) / "experiment.json").read_text())
    field = exp.get("set", {}).get("arena.field")
    if field is None:
        world = yaml.safe_load(open(exp["world"]))
        field = world["arena"]["field"]
    root = Path(exp["world"]).parent.parent  # worlds/<file> -> the checkout
    shape = yaml.safe_load(open(root / Path(field).parent / "shape.yaml"))
    (line,) = [s for s in shape["shapes"] if s["type"] == "polyline"]
    return [tuple(p) for p in line["points"]], line["width"]


def pieces(points):
    """(start, end) of every PIECE-long stretch of the polyline."""
    out = []
    for a, b in zip(points, points[1:]):
        n = max(1, round(math.dist(a, b) / PIECE))
        for k in range(n):
            t0, t1 = k / n, (k + 1) / n
            out.append(((a[0] + t0 * (b[0] - a[0]), a[1] + t0 * (b[1] - a[1])),
                        (a[0] + t1 * (b[0] - a[0]), a[1] + t1 * (b[1] - a[1]))))
    return out


def near(p, seg, reach):
    """Whether point p lies within reach of the segment and beside it (its foot on the segment)."""
    (ax, ay), (bx, by) = seg
    dx, dy = bx - ax, by - ay
    t = ((p[0] - ax) * dx + (p[1] - ay) * dy) / (dx * dx + dy * dy)
    if t < 0.0 or t > 1.0:
        return False
    return math.hypot(p[0] - (ax + t * dx), p[1] - (ay + t * dy)) <= reach


def coverage(pucks, segs, width):
    reach = width / 2 + PUCK_HALF
    return sum(any(near(p, s, reach) for p in pucks) for s in segs) / len(segs)


def interval(xs):
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return m, None
    h = stats.t.ppf(0.975, len(xs) - 1) * stats.tstd(xs) / math.sqrt(len(xs))
    return m, (m - h, m + h)


def by_range(folder):
    """{puck range (m): [coverage per run]} over the folder's finished runs."""
    points, width = shape_of(folder)
    segs = pieces(points)
    exp = json.loads((Path(folder) / "experiment.json").read_text())
    ranges = [float(c[0]) for c in exp["conditions"]]
    out = {}
    for run in sorted((Path(folder) / "runs").glob("c*-t*")):
        summary = run / "summary.json"
        if not summary.exists():
            continue
        s = json.loads(summary.read_text())
        r = ranges[int(run.name[1:4])]
        out.setdefault(r, []).append(coverage([tuple(p[:2]) for p in s["pucks"]], segs, width))
    return out


def report(folder):
    cov = by_range(folder)
    print(f"### {folder}\n")
    print("| puck range (m) | stroke coverage, mean | 95 % interval | n |\n|---|---|---|---|")
    rows = {}
    for r in sorted(cov, reverse=True):
        m, ci = interval(cov[r])
        rows[r] = (m, ci)
        ci_text = f"{ci[0]:.2f}-{ci[1]:.2f}" if ci else "-"
        print(f"| {r:.3f} | {m:.2f} | {ci_text} | {len(cov[r])} |")
    longest, middle = sorted(rows, reverse=True)[:2]
    (m_long, _), (m_mid, ci_mid) = rows[longest], rows[middle]
    holds = ci_mid is not None and m_long < ci_mid[0]
    print(f"\n- Interior malformed at the longest range (its mean coverage below the middle range's "
          f"interval): {'holds' if holds else 'does not hold'} ({longest:.3f} m: {m_long:.2f}, "
          f"{middle:.3f} m: {m_mid:.2f}).\n")


def main(argv):
    if not argv:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    for folder in argv:
        report(folder)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
