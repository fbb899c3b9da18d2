"""Hardware trial records (docs/validation-records.md): read and checked, every error one line.

A records file is YAML: `records:` (a list, one hardware trial each) and optional `defaults:`
(fields every record gets unless it gives its own). Paths are relative to the records file. The
checks that need the world (the screen's size) take it from `Arena`, which the caller gets from
the twin; everything else is checked here, naming the file, the record (by its id) and the field.
"""

import csv
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from zumotwin.common import InputError

RECORD_FIELDS = {"id", "world", "profile", "set", "duration", "uncertainty", "start", "end",
                 "pucks_in_goal", "paths", "notes"}
DEFAULT_FIELDS = RECORD_FIELDS - {"id", "start", "end", "pucks_in_goal", "paths", "notes"}
PATH_COLUMNS = ["time", "robot", "x", "y", "yaw"]


@dataclass
class Uncertainty:
    position: float = 0.0  # m: each stated x and y is within +-position of the true one
    yaw: float = 0.0       # rad: each stated yaw is within +-yaw of the true one


@dataclass
class Record:
    id: str
    index: int                 # position in the file's `records:` list
    world: Path
    profile: Path | None
    sets: dict                 # dotted world key -> value, applied after the profile
    duration: float            # s
    uncertainty: Uncertainty
    start_robots: list         # [[x, y, yaw], ...] m, m, rad
    start_pucks: list          # [[x, y] or [x, y, yaw], ...]
    end_robots: list | None = None
    end_pucks: list | None = None
    pucks_in_goal: dict = field(default_factory=dict)  # time s -> count
    paths: dict | None = None  # robot -> list of (t, x, y, yaw), time-sorted
    paths_file: Path | None = None
    notes: str = ""


@dataclass
class Arena:
    width: float   # m, the screen's active area along x
    height: float  # m, along y
    wall_offset: float = 0.0  # m, the walls stand this far outside it (arena.wall_offset)

    def inside(self, x, y):
        """Inside the walls: a body pressed against one lies wall_offset beyond the lit area."""
        o = self.wall_offset
        return -o <= x <= self.width + o and -o <= y <= self.height + o

    def bounds(self):
        """The inside as an error message states it."""
        o = self.wall_offset
        return (f"x in [{-o if o else 0:g}, {self.width + o:g}] m and y in "
                f"[{-o if o else 0:g}, {self.height + o:g}] m")


class _Where:
    """Names a record's field in errors: records[<id>].<field>."""

    def __init__(self, file, label):
        self.file, self.label = str(file), label

    def fail(self, fld, what):
        raise InputError(self.file, f"records[{self.label}].{fld}" if fld else
                         f"records[{self.label}]", what)


def load_records(path):
    """The records of a file, defaults applied; InputError for anything malformed."""
    path = Path(path)
    try:
        root = yaml.safe_load(path.read_text())
    except OSError as e:
        raise InputError(path, "file", f"a readable records file ({e.strerror})")
    except yaml.YAMLError as e:
        raise InputError(path, "file", "a YAML records file (" + " ".join(str(e).split()) + ")")
    if not isinstance(root, dict) or not isinstance(root.get("records"), list):
        raise InputError(path, "records", "a list of hardware trial records")
    unknown = set(root) - {"records", "defaults"}
    if unknown:
        raise InputError(path, sorted(unknown)[0], "one of records, defaults")
    defaults = root.get("defaults") or {}
    if not isinstance(defaults, dict):
        raise InputError(path, "defaults", "a map of record fields")
    for key in defaults:
        if key not in DEFAULT_FIELDS:
            raise InputError(path, f"defaults.{key}", "one of " + ", ".join(sorted(DEFAULT_FIELDS)))
    if not root["records"]:
        raise InputError(path, "records", "at least one record")
    records, seen = [], set()
    for i, raw in enumerate(root["records"]):
        rec = _record(path, i, raw, defaults)
        if rec.id in seen:
            raise InputError(path, f"records[{i}].id", f"an id no other record has, got {rec.id}")
        seen.add(rec.id)
        records.append(rec)
    return records


def _record(path, index, raw, defaults):
    if not isinstance(raw, dict):
        raise InputError(path, f"records[{index}]", "a map (id, world, start, ...)")
    rid = raw.get("id")
    if not isinstance(rid, (str, int)) or isinstance(rid, bool) or not str(rid).strip():
        raise InputError(path, f"records[{index}].id", "a name for the trial")
    rid = str(rid)
    if any(c in rid for c in "/\\ \t") or rid.startswith("."):
        raise InputError(path, f"records[{index}].id",
                         f"a name usable as a folder (no slash, space or leading dot), got {rid}")
    where = _Where(path, rid)
    for key in raw:
        if key not in RECORD_FIELDS:
            where.fail(key, "one of " + ", ".join(sorted(RECORD_FIELDS)))
    merged = {**defaults, **raw}
    base = path.parent

    world = _file(merged.get("world"), base, where, "world", "the world file of the trial")
    profile = None
    if merged.get("profile") is not None:
        profile = _file(merged["profile"], base, where, "profile", "a profile file")
    sets = merged.get("set") or {}
    if not isinstance(sets, dict):
        where.fail("set", "a map of world keys to values")
    duration = _number(merged.get("duration"), where, "duration", "the trial's length in s")
    if duration <= 0:
        where.fail("duration", f"a length in s > 0, got {duration:g}")
    unc = _uncertainty(merged.get("uncertainty"), where)

    start = raw.get("start")
    if not isinstance(start, dict) or "robots" not in start or "pucks" not in start:
        where.fail("start", "a map with robots ([[x, y, yaw], ...]) and pucks ([[x, y], ...])")
    rec = Record(id=rid, index=index, world=world, profile=profile, sets=dict(sets),
                 duration=duration, uncertainty=unc,
                 start_robots=_poses(start["robots"], where, "start.robots", robot=True),
                 start_pucks=_poses(start["pucks"], where, "start.pucks", robot=False),
                 notes=str(raw.get("notes") or ""))
    if not rec.start_robots:
        where.fail("start.robots", "at least one robot")

    end = raw.get("end")
    if end is not None:
        if not isinstance(end, dict) or not set(end) <= {"robots", "pucks"} or not end:
            where.fail("end", "a map with robots and/or pucks, as in start")
        if "robots" in end:
            rec.end_robots = _poses(end["robots"], where, "end.robots", robot=True)
            _same_count(rec.end_robots, rec.start_robots, where, "end.robots", "robot")
        if "pucks" in end:
            rec.end_pucks = _poses(end["pucks"], where, "end.pucks", robot=False)
            _same_count(rec.end_pucks, rec.start_pucks, where, "end.pucks", "puck")
            if not rec.end_pucks:
                where.fail("end.pucks", "at least one puck (the puck outcomes need one)")

    goal = raw.get("pucks_in_goal")
    if goal is not None:
        if not isinstance(goal, dict) or not goal:
            where.fail("pucks_in_goal", "a map of times (s) to counts, e.g. {120: 18, 240: 31}")
        for t, n in goal.items():
            fld = f"pucks_in_goal[{t}]"
            t = _number(t, where, fld, "a time in s")
            if not 0 < t <= duration:
                where.fail(fld, f"a time in (0, duration = {duration:g}] s, got {t:g}")
            if isinstance(n, bool) or not isinstance(n, int) or not 0 <= n <= len(rec.start_pucks):
                where.fail(fld, f"a count of pucks from 0 to {len(rec.start_pucks)}, got {n}")
            rec.pucks_in_goal[float(t)] = n

    if raw.get("paths") is not None:
        rec.paths_file = _file(raw["paths"], base, where, "paths", "a CSV of robot paths")
        rec.paths = _read_paths(rec.paths_file, len(rec.start_robots), duration, where)
    if not (rec.pucks_in_goal or rec.end_robots or rec.end_pucks or rec.paths):
        where.fail("", "at least one outcome: pucks_in_goal, end or paths")
    return rec


def _file(value, base, where, fld, what):
    if not isinstance(value, str) or not value:
        where.fail(fld, f"the path of {what}")
    p = Path(os.path.normpath(base / value))
    if not p.is_file():
        where.fail(fld, f"an existing file ({what}), got {value}")
    return p


def _number(v, where, fld, what):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        where.fail(fld, f"{what}, got {v!r}" if v is not None else f"{what} (missing)")
    return float(v)


def _uncertainty(v, where):
    if v is None:
        return Uncertainty()
    if not isinstance(v, dict) or not set(v) <= {"position", "yaw"}:
        where.fail("uncertainty", "a map with position (m) and yaw (rad)")
    u = Uncertainty(position=_number(v.get("position", 0.0), where, "uncertainty.position",
                                     "a half-width in m"),
                    yaw=_number(v.get("yaw", 0.0), where, "uncertainty.yaw",
                                "a half-width in rad"))
    if u.position < 0 or u.yaw < 0:
        where.fail("uncertainty", "half-widths >= 0")
    return u


def _poses(v, where, fld, robot):
    form = "[x, y, yaw] (m, m, rad)" if robot else "[x, y] (m) or [x, y, yaw] (m, m, rad)"
    if not isinstance(v, list):
        where.fail(fld, f"a list of poses {form}")
    out = []
    for i, p in enumerate(v):
        sizes = (3,) if robot else (2, 3)
        if not isinstance(p, list) or len(p) not in sizes:
            got = f"{len(p)} numbers" if isinstance(p, list) else repr(p)
            where.fail(f"{fld}[{i}]", f"a pose {form}, got {got}")
        out.append([_number(x, where, f"{fld}[{i}]", f"a pose {form} of numbers") for x in p])
    return out


def _same_count(poses, start, where, fld, what):
    if len(poses) != len(start):
        where.fail(fld, f"one pose per {what} of start ({len(start)}), got {len(poses)}")


def _read_paths(file, robots, duration, where):
    try:
        with open(file, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        where.fail("paths", f"a readable CSV ({e.strerror})")
    if not rows or [c.strip() for c in rows[0]] != PATH_COLUMNS:
        where.fail("paths", f"a CSV with the header {','.join(PATH_COLUMNS)} ({file})")
    paths = {}
    for n, row in enumerate(rows[1:], start=2):
        fld = f"paths ({file.name} line {n})"
        try:
            t, r, x, y, yaw = float(row[0]), int(row[1]), *map(float, row[2:5])
        except (ValueError, IndexError):
            where.fail(fld, "time,robot,x,y,yaw as numbers")
        if not 0 <= r < robots:
            where.fail(fld, f"a robot index from 0 to {robots - 1}, got {r}")
        if not 0 <= t <= duration:
            where.fail(fld, f"a time in [0, duration = {duration:g}] s, got {t:g}")
        paths.setdefault(r, []).append((t, x, y, yaw))
    if not paths:
        where.fail("paths", f"at least one row ({file})")
    return {r: sorted(p) for r, p in sorted(paths.items())}


def check_on_screen(rec, arena, file):
    """Every stated pose lies inside the walls: the screen's active area [0, W] x [0, H], grown
    by the walls' offset."""
    where = _Where(file, rec.id)
    lists = [("start.robots", rec.start_robots), ("start.pucks", rec.start_pucks),
             ("end.robots", rec.end_robots), ("end.pucks", rec.end_pucks)]
    for fld, poses in lists:
        for i, p in enumerate(poses or []):
            if not arena.inside(p[0], p[1]):
                where.fail(f"{fld}[{i}]", f"a position inside the arena, {arena.bounds()}, "
                           f"got ({p[0]:g}, {p[1]:g})")
    for r, samples in (rec.paths or {}).items():
        for t, x, y, _ in samples:
            if not arena.inside(x, y):
                where.fail(f"paths ({rec.paths_file.name}, robot {r}, t = {t:g} s)",
                           f"a position inside the arena, {arena.bounds()}, got ({x:g}, {y:g})")
