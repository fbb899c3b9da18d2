#!/usr/bin/env python3
"""How well the L is formed, per puck range: how many pucks lie across its interior, off the
stroke, and how much of the stroke the pucks cover.

Usage: scripts/lshape-interior.py DIR [DIR ...]
DIR: a folder of `zumotwin experiment` of worlds/experiments/lshape.yaml (or lshape-calibrated.yaml)
with its runs/ (each run's summary.json gives the pucks' final positions). Prints a Markdown table
per folder and the verdict.

The paper (§IV-A) says that at the default puck range "the interior of the shape is not
well-formed" and that at the middle range "the shape is much more accurate"; the fraction of
pucks in the goal does not see that (pucks piled on one arm count as much as pucks along the whole
L). Measures, from the L's centreline (the polyline of the field's shape.yaml):
- interior: the share of the pucks inside the L's concavity (the triangle its three points span)
  and off the stroke (farther than half its width plus half a puck's side): pucks gathered across
  the inner corner instead of along the arms;
- coverage: the centreline cut into 0.05 m pieces; a piece is built when a puck lies on the stroke
  beside it; built pieces / pieces.
Rule: the interior is malformed at the longest range when its mean interior share lies above the
middle range's 95 % interval (as the report judges "worse": a mean outside the other's interval).
"""

import json
import math
import sys
from pathlib import Path

import yaml
from scipy import stats

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
from zumotwin.evaluate import resolve  # noqa: E402  (the field's path as zumotwin resolves it)

PIECE = 0.05  # m of centreline per piece
PUCK_HALF = 0.016  # m, half a 4x4 brick's side (docs/hardware.md)


def shape_of(folder):
    """The polyline points and width of the L the folder's runs showed (its field's shape.yaml)."""
    exp = json.loads((Path(folder) / "experiment.json").read_text())
    field = exp.get("set", {}).get("arena.field")
    if field is None:
        world = yaml.safe_load(open(exp["world"]))
        field = world["arena"]["field"]
    shape = yaml.safe_load(open(resolve(field, exp["world"]).parent / "shape.yaml"))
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


def on_stroke(p, segs, width):
    reach = width / 2 + PUCK_HALF
    return any(near(p, s, reach) for s in segs) or any(
        math.dist(p, end) <= reach for seg in segs for end in seg)


def in_triangle(p, a, b, c):
    def side(u, v):
        return (v[0] - u[0]) * (p[1] - u[1]) - (v[1] - u[1]) * (p[0] - u[0])
    s1, s2, s3 = side(a, b), side(b, c), side(c, a)
    return (s1 >= 0 and s2 >= 0 and s3 >= 0) or (s1 <= 0 and s2 <= 0 and s3 <= 0)


def interior(pucks, points, segs, width):
    """The share of the pucks across the L's concavity, off its stroke."""
    a, b, c = points
    inside = [p for p in pucks if in_triangle(p, a, b, c) and not on_stroke(p, segs, width)]
    return len(inside) / len(pucks)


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
        pucks = [tuple(p[:2]) for p in s["pucks"]]
        out.setdefault(r, []).append((interior(pucks, points, segs, width),
                                      coverage(pucks, segs, width)))
    return out


def _text(ci):
    return f"{ci[0]:.2f}-{ci[1]:.2f}" if ci else "-"


def report(folder):
    per_run = by_range(folder)
    if len(per_run) < 2:
        # Shipped example folders keep runs.csv but not runs/: say so instead of a traceback.
        print(f"zumotwin: {folder}: runs: finished runs of at least two puck ranges needed "
              f"(runs/*/summary.json); found {len(per_run)}", file=sys.stderr)
        return False
    print(f"### {folder}\n")
    print("| puck range (m) | interior share, mean | 95 % interval | stroke coverage, mean | "
          "95 % interval | n |\n|---|---|---|---|---|---|")
    rows = {}
    for r in sorted(per_run, reverse=True):
        m_in, ci_in = interval([x[0] for x in per_run[r]])
        m_cov, ci_cov = interval([x[1] for x in per_run[r]])
        rows[r] = (m_in, ci_in)
        print(f"| {r:.3f} | {m_in:.2f} | {_text(ci_in)} | {m_cov:.2f} | {_text(ci_cov)} | "
              f"{len(per_run[r])} |")
    longest, middle = sorted(rows, reverse=True)[:2]
    (m_long, _), (m_mid, ci_mid) = rows[longest], rows[middle]
    holds = ci_mid is not None and m_long > ci_mid[1]
    print(f"\n- Interior malformed at the longest range (its mean interior share above the middle "
          f"range's interval): {'holds' if holds else 'does not hold'} ({longest:.3f} m: "
          f"{m_long:.2f}, {middle:.3f} m: {m_mid:.2f}).\n")
    return True


def main(argv):
    if not argv:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    for folder in argv:
        if not report(folder):
            return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
