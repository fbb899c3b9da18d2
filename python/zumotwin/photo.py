"""`zumotwin photo-to-arena PIXELS.csv --corners ...`: puck positions clicked in an overhead photo of
the TV, in arena metres, for a hardware trial record (docs/validation-records.md).

The four screen corners clicked in the photo fix a homography (a plane seen through a pinhole
camera: the screen is flat) from photo pixels to the arena frame, estimated by the direct linear
transform on Hartley-normalised points with numpy's least squares. Corners are given in the arena
frame's order: the screen's bottom-left corner (arena origin, where the field image's bottom-left
pixel shows), bottom-right (x = W), top-right (W, H), top-left (0, H). Lens distortion is not
modelled: with a wide-angle photo, undistort it first or click more points than the corners.
"""

import argparse
import csv
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from zumotwin import common


def _normaliser(pts):
    """Hartley: centroid to the origin, mean distance sqrt(2)."""
    c = pts.mean(axis=0)
    d = np.mean(np.linalg.norm(pts - c, axis=1))
    s = np.sqrt(2) / d if d > 0 else 1.0
    return np.array([[s, 0, -s * c[0]], [0, s, -s * c[1]], [0, 0, 1]])


def homography(src, dst):
    """H (3 x 3, H[2, 2] = 1) with dst ~ H src, from >= 4 point pairs (DLT, least squares)."""
    src, dst = np.asarray(src, float), np.asarray(dst, float)
    ts, td = _normaliser(src), _normaliser(dst)
    s = (ts @ np.c_[src, np.ones(len(src))].T).T
    d = (td @ np.c_[dst, np.ones(len(dst))].T).T
    rows = []
    for (x, y, _), (u, v, _) in zip(s, d):
        rows.append([-x, -y, -1, 0, 0, 0, u * x, u * y, u])
        rows.append([0, 0, 0, -x, -y, -1, v * x, v * y, v])
    _, _, vt = np.linalg.svd(np.asarray(rows))
    h = vt[-1].reshape(3, 3)
    h = np.linalg.inv(td) @ h @ ts
    return h / h[2, 2]


def apply(h, pts):
    pts = np.asarray(pts, float)
    q = (h @ np.c_[pts, np.ones(len(pts))].T).T
    return q[:, :2] / q[:, 2:3]


def _convex_in_order(corners):
    """The four clicked corners go once around a convex quadrilateral."""
    c = np.asarray(corners)
    cross = [np.cross(c[(i + 1) % 4] - c[i], c[(i + 2) % 4] - c[(i + 1) % 4]) for i in range(4)]
    return all(x > 0 for x in cross) or all(x < 0 for x in cross)


def parse_corners(text):
    try:
        v = [float(x) for x in text.replace(";", ",").replace(" ", ",").split(",") if x]
    except ValueError:
        v = []
    if len(v) != 8:
        raise common.InputError("--corners", text, "eight numbers: u,v of the screen's "
                                "bottom-left, bottom-right, top-right and top-left corners (px)")
    corners = np.asarray(v).reshape(4, 2)
    if not _convex_in_order(corners):
        raise common.InputError("--corners", text, "corners in order around the screen (a convex "
                                "quadrilateral: bottom-left, bottom-right, top-right, top-left)")
    return corners


def arena_size(world):
    """(W, H) of the world's screen, from a one-step run of the twin."""
    with tempfile.TemporaryDirectory(prefix="zumotwin-photo-") as tmp:
        common.run_zumotwin(["run", world, "--set", "trial.duration=0.001", "--set",
                             "trial.record_rate=0", "--out", tmp], stdout=subprocess.DEVNULL)
        s = json.loads((Path(tmp) / "summary.json").read_text())
    return s["arena_width_m"], s["arena_height_m"]


def read_pixels(path):
    path = Path(path)
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise common.InputError(path, "file", f"a readable CSV ({e.strerror})")
    if not rows or not {"u", "v"} <= set(rows[0]):
        raise common.InputError(path, "header", "a CSV with columns u (pixel column) and v "
                                "(pixel row), one row per puck")
    pts = []
    for n, r in enumerate(rows, start=2):
        try:
            pts.append((float(r["u"]), float(r["v"])))
        except (TypeError, ValueError):
            raise common.InputError(path, f"line {n}", f"numbers u, v (px), got {r['u']}, {r['v']}")
    return rows, np.asarray(pts)


def to_arena(pixels_file, corners, width, height, tolerance=0.0):
    """Rows of the pixel CSV with x, y (m) added; a point off the screen is an InputError."""
    rows, pts = read_pixels(pixels_file)
    h = homography(corners, [(0, 0), (width, 0), (width, height), (0, height)])
    xy = apply(h, pts)
    for n, ((x, y), r) in enumerate(zip(xy, rows), start=2):
        if not (-tolerance <= x <= width + tolerance and -tolerance <= y <= height + tolerance):
            raise common.InputError(pixels_file, f"line {n}",
                                    f"a pixel inside the clicked screen corners; ({r['u']}, "
                                    f"{r['v']}) px is at ({x:.3f}, {y:.3f}) m, off the screen "
                                    f"[0, {width:g}] x [0, {height:g}] m")
    return [{**r, "x": f"{x:.5f}", "y": f"{y:.5f}"} for r, (x, y) in zip(rows, xy)]


def main(argv):
    p = argparse.ArgumentParser(prog="zumotwin photo-to-arena", description=__doc__.split("\n")[0])
    p.add_argument("pixels", help="CSV with columns u, v (px), one row per puck")
    p.add_argument("--corners", required=True,
                   help="u,v of the screen's bottom-left, bottom-right, top-right, top-left "
                        "corners in the photo (8 numbers, px)")
    size = p.add_mutually_exclusive_group(required=True)
    size.add_argument("--world", help="world file whose screen size to use")
    size.add_argument("--size", help="W,H of the screen's active area (m)")
    p.add_argument("--out", help="CSV to write (the input's columns plus x, y in m); "
                                 "default: a YAML list of [x, y] on stdout")
    a = p.parse_args(argv)
    corners = parse_corners(a.corners)
    if a.world:
        width, height = arena_size(a.world)
    else:
        try:
            width, height = (float(x) for x in a.size.split(","))
        except ValueError:
            raise common.InputError("--size", a.size, "W,H in m")
    rows = to_arena(a.pixels, corners, width, height)
    if a.out:
        cols = list(rows[0])
        text = ",".join(cols) + "\n" + "".join(",".join(r[c] for c in cols) + "\n" for r in rows)
        common.write_atomic(a.out, text)
    else:
        sys.stdout.write("pucks: [" + ", ".join(f"[{r['x']}, {r['y']}]" for r in rows) + "]\n")
    return 0


if __name__ == "__main__":
    common.main_guard(main)
