"""The register of unknowns (worlds/calibration/unknowns.yaml): load and check it, map points of
the unit cube onto values, and draw values per trial from stable random streams.

An entry is a dict with the file's fields (key, unit, kind, range or choices, value, source, group,
optional mirror). `load` checks every field and that today's value lies in the range; with
`world_keys` (the key column of `zumotwin list`) it also checks that every key is a world key.
"""

import math
import subprocess

from zumotwin.common import InputError, read_yaml

KINDS = ("real", "int", "choice")
GROUPS = ("controller", "camera", "field", "physics", "noise", "geometry")
REQUIRED = ("key", "unit", "kind", "value", "source", "group")
OPTIONAL = ("range", "choices", "mirror")

MASK64 = (1 << 64) - 1
NO_ROBOT = MASK64  # core/rng.hpp kNoRobot (-1) as the uint64 deriveSeed mixes in


def _number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def inside(domain, v):
    """Whether v is a value of a register entry or a narrowed domain (`narrow`): one of its
    choices, or a number of its kind inside its range."""
    if domain["kind"] == "choice":
        return v in domain["choices"]
    if not _number(v) or (domain["kind"] == "int" and not float(v).is_integer()):
        return False
    return domain["range"][0] <= v <= domain["range"][1]


def _check_entry(path, i, e):
    where = f"unknowns[{i}]"
    if not isinstance(e, dict):
        raise InputError(path, where, "a map with " + ", ".join(REQUIRED))
    for f in REQUIRED:
        if f not in e:
            raise InputError(path, f"{where}.{f}", "missing")
    for f in e:
        if f not in REQUIRED + OPTIONAL:
            raise InputError(path, f"{where}.{f}", "unknown field (known: " +
                             ", ".join(REQUIRED + OPTIONAL) + ")")
    key = e["key"]
    if not isinstance(key, str) or not key:
        raise InputError(path, f"{where}.key", "a dotted world key")
    where = f"unknowns[{i}] ({key})"
    if e["kind"] not in KINDS:
        raise InputError(path, f"{where}.kind", f"one of {', '.join(KINDS)}, got {e['kind']!r}")
    if e["group"] not in GROUPS:
        raise InputError(path, f"{where}.group",
                         f"one of {', '.join(GROUPS)}, got {e['group']!r}")
    if not isinstance(e["source"], str) or not e["source"].strip():
        raise InputError(path, f"{where}.source", "why this range, as text")
    value = e["value"]
    if e["kind"] == "choice":
        if "range" in e:
            raise InputError(path, f"{where}.range", "a choice takes choices:, not range:")
        ch = e.get("choices")
        if not isinstance(ch, list) or len(ch) < 2:
            raise InputError(path, f"{where}.choices", "a list of at least two values")
        if not inside(e, value):
            raise InputError(path, f"{where}.value", f"one of the choices, got {value!r}")
        return
    if "choices" in e:
        raise InputError(path, f"{where}.choices", f"a {e['kind']} takes range:, not choices:")
    r = e.get("range")
    if (not isinstance(r, list) or len(r) != 2 or not all(_number(x) for x in r)
            or not r[0] < r[1]):
        raise InputError(path, f"{where}.range", f"[lo, hi] with lo < hi, got {r!r}")
    if e["kind"] == "int" and not all(float(x).is_integer() for x in r):
        raise InputError(path, f"{where}.range", f"whole numbers for an int, got {r!r}")
    if not _number(value):
        raise InputError(path, f"{where}.value", f"a number, got {value!r}")
    if e["kind"] == "int" and not float(value).is_integer():
        raise InputError(path, f"{where}.value", f"a whole number, got {value!r}")
    if not inside(e, value):
        raise InputError(path, f"{where}.range",
                         f"[{r[0]}, {r[1]}] does not contain today's value {value}")
    if "mirror" in e and (not isinstance(e["mirror"], str) or not e["mirror"]):
        raise InputError(path, f"{where}.mirror", "a dotted world key")


def load(path, world_keys=None):
    """The entries of a register file, checked; InputError names the file and the field."""
    doc = read_yaml(path, "unknowns")
    if not isinstance(doc, dict) or not isinstance(doc.get("unknowns"), list):
        raise InputError(path, "unknowns", "a top-level list `unknowns:`")
    for f in doc:
        if f != "unknowns":
            raise InputError(path, str(f), "unknown field (the file holds `unknowns:` only)")
    entries = doc["unknowns"]
    if not entries:
        raise InputError(path, "unknowns", "at least one entry")
    seen = set()
    for i, e in enumerate(entries):
        _check_entry(path, i, e)
        for k in (e["key"], e.get("mirror")):
            if k is None:
                continue
            if k in seen:
                raise InputError(path, f"unknowns[{i}] ({e['key']})", f"{k} named twice")
            seen.add(k)
            if world_keys is not None and k not in world_keys:
                raise InputError(path, f"unknowns[{i}] ({e['key']})",
                                 f"{k} is not a world key (see `zumotwin list`)")
    return entries


def world_keys(zumotwin_bin):
    """The key column of `zumotwin list`."""
    out = subprocess.run([str(zumotwin_bin), "list"], check=True, capture_output=True,
                         text=True).stdout
    return {line.split()[0] for line in out.splitlines()[1:] if line.strip()}


def select(entries, names, path="--randomize"):
    """The entries named by keys or group names (all entries for an empty list)."""
    if not names:
        return list(entries)
    picked = []
    for n in names:
        hit = [e for e in entries if e["key"] == n or e["group"] == n]
        if not hit:
            raise InputError(path, n, "neither a key nor a group of the register ("
                             + ", ".join(GROUPS) + ")")
        picked += [e for e in hit if e not in picked]
    return picked


def narrow(entry, spec, path, field):
    """The entry's domain narrowed by a study file's `range: [lo, hi]` or `choices: [...]`
    (inside the register's; the calibration's unknowns, the sensitivity's ranges)."""
    if spec is None:
        spec = {}
    if not isinstance(spec, dict):
        raise InputError(path, field, "a map with an optional range: [lo, hi] or choices: [...]")
    for k in spec:
        if k not in ("range", "choices"):
            raise InputError(path, f"{field}.{k}", "unknown key (range, choices)")
    kind = entry["kind"]
    out = {"key": entry["key"], "kind": kind, "unit": entry.get("unit", ""),
           "value": entry.get("value")}
    if kind in ("real", "int"):
        lo, hi = entry["range"]
        if "choices" in spec:
            raise InputError(path, f"{field}.choices", f"a {kind} unknown takes a range")
        if "range" in spec:
            r = spec["range"]
            if (not isinstance(r, list) or len(r) != 2
                    or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in r)
                    or r[0] >= r[1]):
                raise InputError(path, f"{field}.range", "[lo, hi] with lo < hi")
            if r[0] < lo or r[1] > hi:
                raise InputError(path, f"{field}.range",
                                 f"[{r[0]}, {r[1]}] outside the register's [{lo}, {hi}]")
            if kind == "int" and not all(isinstance(x, int) for x in r):
                raise InputError(path, f"{field}.range", "whole numbers for an int unknown")
            lo, hi = r
        out["range"] = [lo, hi]
    else:
        choices = list(entry["choices"])
        if "range" in spec:
            raise InputError(path, f"{field}.range", "a choice unknown takes choices")
        if "choices" in spec:
            c = spec["choices"]
            if not isinstance(c, list) or len(c) < 2:
                raise InputError(path, f"{field}.choices", "a list of at least 2 alternatives")
            for i, x in enumerate(c):
                if x not in choices:
                    raise InputError(path, f"{field}.choices[{i}]",
                                     f"{x!r} is not one of the register's {choices}")
            choices = c
        out["choices"] = choices
    return out


def value_at(entry, u):
    """The value of one entry at u in [0, 1]: linear for real, equal bins for int and choice."""
    if not 0.0 <= u <= 1.0:
        raise ValueError(f"u = {u} outside [0, 1]")
    if entry["kind"] == "choice":
        ch = entry["choices"]
        return ch[min(int(u * len(ch)), len(ch) - 1)]
    lo, hi = entry["range"]
    if entry["kind"] == "int":
        lo, hi = int(lo), int(hi)
        return min(lo + int(u * (hi - lo + 1)), hi)
    return lo + u * (hi - lo)


def sample(entries, u):
    """{key: value} for a point u of the unit cube, one coordinate per entry, in entry order."""
    if len(u) != len(entries):
        raise ValueError(f"{len(u)} coordinates for {len(entries)} entries")
    return {e["key"]: value_at(e, float(x)) for e, x in zip(entries, u)}


def overrides(entries, values):
    """World overrides for values keyed by register keys: each mirror key gets minus its value."""
    out = dict(values)
    for e in entries:
        if e.get("mirror") and e["key"] in values:
            out[e["mirror"]] = -values[e["key"]]
    return out


# --- stable random streams: the C++ core/rng.hpp functions, bit for bit ---

def _splitmix64(state):
    state = (state + 0x9E3779B97F4A7C15) & MASK64
    z = state
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK64
    return state, z ^ (z >> 31)


def _fnv1a(text):
    h = 0xCBF29CE484222325
    for c in text.encode("utf-8"):
        h = ((h ^ c) * 0x100000001B3) & MASK64
    return h


def derive_seed(seed, trial, robot, stream):
    """core/rng.hpp deriveSeed(seed, trial, robot, stream); robot None = kNoRobot."""
    r = NO_ROBOT if robot is None else robot & MASK64
    _, h = _splitmix64(seed & MASK64)
    _, h = _splitmix64(h ^ (trial & MASK64))
    _, h = _splitmix64(h ^ r)
    _, h = _splitmix64(h ^ _fnv1a(stream))
    return h


def _first_uniform(seed):
    """The first uniform() of core/rng.hpp Rng(seed): xoshiro256** seeded by splitmix64."""
    state, s = seed, []
    for _ in range(4):
        state, w = _splitmix64(state)
        s.append(w)
    x = (s[1] * 5) & MASK64
    x = ((x << 7) | (x >> 57)) & MASK64
    x = (x * 9) & MASK64
    return (x >> 11) * 2.0 ** -53


def stream_name(key):
    return "randomize:" + key


def unit_draw(seed, trial, key):
    """u in [0, 1) for one key of one trial: Rng(deriveSeed(seed, trial, kNoRobot,
    "randomize:<key>")).uniform(), so a key's draw does not depend on which other keys are drawn."""
    return _first_uniform(derive_seed(seed, trial, None, stream_name(key)))


def draw(entries, seed, trial):
    """{key: value} drawn uniformly inside each entry's range (choices with equal weight) for the
    trial with this trial.seed and trial.index."""
    return {e["key"]: value_at(e, unit_draw(seed, trial, e["key"])) for e in entries}


# --- the register as a table a person can read (docs/unknowns.md) ---

def _shown(e):
    if e["kind"] == "choice":
        return " / ".join(f"`{c}`".replace("`true`", "true").replace("`false`", "false")
                          for c in e["choices"])
    lo, hi = e["range"]
    return f"{lo:g} .. {hi:g}"


def markdown_table(entries):
    """One row per entry, grouped as the file is: key, unit, range or choices, today, source."""
    rows = ["| group | key | unit | range or choices | today | why this range |",
            "|---|---|---|---|---|---|"]
    for e in entries:
        today = e["value"] if e["kind"] != "choice" else f"`{e['value']}`"
        key = f"`{e['key']}`" + (f" (and `{e['mirror']}` = minus it)" if e.get("mirror") else "")
        src = " ".join(str(e["source"]).split())
        rows.append(f"| {e['group']} | {key} | {e['unit']} | {_shown(e)} | {today} | {src} |")
    return "\n".join(rows) + "\n"


if __name__ == "__main__":
    import sys
    print(markdown_table(load(sys.argv[1] if len(sys.argv) > 1 else
                              "worlds/calibration/unknowns.yaml")), end="")
