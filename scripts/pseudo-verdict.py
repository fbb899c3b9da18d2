#!/usr/bin/env python3
"""The verdict of a pseudo-reality check (docs/calibration.md): did `zumotwin calibrate` on
pseudo-hardware counts find the hidden profile again?

    scripts/pseudo-verdict.py CALDIR TRUTH.yaml TABLE1.yaml [--tolerance KEY=ABS ...]

CALDIR: the calibration's output folder (confirm.json: the winner's fresh-seed runs).
TRUTH.yaml: the hidden profile. TABLE1.yaml: the pseudo-hardware counts the fit was given.
Prints two Markdown tables: per robot count, the winner's fresh-seed mean against the
pseudo-hardware's own 95 % interval; per fitted key, the fitted value against the truth, judged by
--tolerance (a choice key must match exactly; a real key without a tolerance is shown, not judged).
"""
import argparse
import json
import sys
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
from zumotwin import objective as obj  # noqa: E402


def fail(path, field, what):
    sys.exit(f"zumotwin: {path}: {field}: {what}")


def tolerance(text):
    key, _, value = text.partition("=")
    try:
        return key, float(value)
    except ValueError:
        fail("command line", "--tolerance", f"KEY=ABS with ABS a number, got {text!r}")


def winner_of(caldir):
    path = caldir / "confirm.json"
    if not path.exists():
        fail(path, "file", "missing: the calibration's confirmation has not finished")
    rows = json.loads(path.read_text())
    if not rows:
        fail(path, "file", "no confirmed candidate (confirm.candidates 0)")
    return rows[0]  # calibrate writes the candidates best first by its objective


def judged(value, truth, tolerance):
    """(found, rule) for one fitted key: a choice (a file, a flag) must be the truth exactly, a
    number within its tolerance; a number given no tolerance is not judged (found None)."""
    if not isinstance(value, (int, float)) or isinstance(value, bool) or isinstance(truth, str):
        return value == truth, "exact"
    if tolerance is None:
        return None, "not judged"
    return abs(value - truth) <= tolerance, f"±{tolerance:g}"


def main(argv):
    ap = argparse.ArgumentParser(prog="pseudo-verdict.py", description=__doc__.split("\n")[0])
    ap.add_argument("caldir", type=Path)
    ap.add_argument("truth", type=Path)
    ap.add_argument("table1", type=Path)
    ap.add_argument("--tolerance", type=tolerance, action="append", default=[])
    a = ap.parse_args(argv)
    winner = winner_of(a.caldir)
    table = obj.load_hardware(str(a.table1))
    hw, pucks = table["counts"], table["pucks"]
    truth = yaml.safe_load(a.truth.read_text())
    tol = dict(a.tolerance)

    print(f"Winner: trial {winner['trial']} (fresh-seed nll {winner['fresh']['nll']:.2f}).\n")
    print("| robots | pseudo-hardware | its mean [95 %] | winner's fresh mean (n) | inside |")
    print("|---|---|---|---|---|")
    inside_all = True
    for r in sorted(hw, key=int):
        m, lo, hi = obj.t_interval(hw[r])
        lo, hi = max(lo, 0.0), min(hi, float(pucks))  # counts are bounded, as calibrate's report
        xs = winner["design"][str(r)]["pucks_in_goal"]
        fm = sum(xs) / len(xs)
        ok = lo <= fm <= hi
        inside_all &= ok
        print(f"| {r} | {' '.join(map(str, hw[r]))} | {m:.1f} [{lo:.1f}, {hi:.1f}] | "
              f"{fm:.1f} ({len(xs)}) | {'yes' if ok else 'no'} |")
    print("\n| key | truth | fitted | tolerance | found |\n|---|---|---|---|---|")
    found_all = True
    for key, value in winner["params"].items():
        t = truth.get(key)
        ok, rule = judged(value, t, tol.get(key))
        if ok is not None:
            found_all &= ok
        shown = f"{value:.4g}" if isinstance(value, float) else str(value)
        print(f"| {key} | {t} | {shown} | {rule} | "
              f"{'-' if ok is None else 'yes' if ok else 'no'} |")
    print(f"\n- Predicted inside the pseudo-hardware's intervals at every count: "
          f"{'holds' if inside_all else 'does not hold'}.")
    print(f"- The judged keys found within their tolerances: {'holds' if found_all else 'does not hold'}.")


if __name__ == "__main__":
    main(sys.argv[1:])
