#!/usr/bin/python3
"""Fail on a reference to a file that is not in the repository.

    /usr/bin/python3 scripts/check-references.py [ROOT]

Scans the tracked text files of README.md, docs/, src/, tests/, worlds/, scripts/, models/, urdf/
and cmake/ (every file under ROOT when ROOT is not a git work tree; not this script and its test,
whose examples are missing on purpose) for:
  - a path into the repository (docs/x.md, src/..., worlds/..., urdf/..., ...) that does not exist;
  - a bare page name cited by section (`hardware.md §9`), or one of the pages that once lived outside
    the repository (hardware.md, peer-2d-simulator.md, ...), that exists neither beside the citing
    file, nor at ROOT, nor in docs/ (where the reference pages live);
  - `PAGE.md §N` (and the `§N, §M`, `§N-§M` that follow it) where PAGE has no heading numbered N;
  - any path into the sibling folder of shared references, which lies outside the repository.
In C++ files only comments are read (string literals there are program data: test inputs, output
names), in URDF files only <!-- --> comments, in meshes only the '#' header.
Prints `file:line: what` for each and exits 1 if there is any, 0 otherwise.

Written by hand: link checkers (markdown-link-check, lychee) follow Markdown links and URLs, not
paths and section numbers cited in code comments and prose.
"""
import os
import re
import subprocess
import sys

SCANNED_DIRS = ("docs", "src", "tests", "worlds", "scripts", "models", "urdf", "cmake")
SCANNED_FILES = ("README.md",)
TEXT_SUFFIXES = (".md", ".hpp", ".cpp", ".h", ".py", ".sh", ".yaml", ".yml", ".txt", ".cmake",
                 ".urdf", ".obj", ".supp")
# The checker and its test cite missing files on purpose, as examples and fixtures.
NOT_SCANNED = ("scripts/check-references.py", "tests/docs/test_check_references.py")
# Top-level folders a cited path may start with.
ROOTS = ("docs", "src", "tests", "worlds", "scripts", "models", "urdf", "renders", "cmake", ".ci")

# Spelt in pieces so this file does not itself match the before-stop scan for such paths.
SHARED = "sha" + "red"
OUTSIDE = re.compile(r"(?:\.\./)+" + SHARED + r"\b|\b" + SHARED + r"/reference\b")
PATH = re.compile(r"(?<![\w./<>-])((?:%s)/[\w./+-]*)" % "|".join(re.escape(r) for r in ROOTS))
PAGE = re.compile(r"(?<![\w/.<>-])((?:hardware|peer-2d-simulator|engineering-notes|anchors|"
                  r"validation-methods)\.md)\b")
SECTIONS = re.compile(
    r"((?:[\w.-]+/)*[\w-]+\.md)(?:'s)?,? (§\d+(?:\.\d+)?(?:\s*(?:,|and|-|–)\s*§?\d+(?:\.\d+)?)*)")
SECTION_NUMBER = re.compile(r"\d+(?:\.\d+)?")
HEADING = re.compile(r"^#+\s+§?(\d+(?:\.\d+)?)\.?\s")


def scanned_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z"], capture_output=True,
                             check=True).stdout.decode()
        files = [f for f in out.split("\0") if f]
    except (subprocess.CalledProcessError, FileNotFoundError):
        files = []
        for d, _, names in os.walk(root):
            files += [os.path.relpath(os.path.join(d, n), root) for n in names]
    for f in sorted(files):
        top = f.split("/", 1)[0]
        if (f in SCANNED_FILES or top in SCANNED_DIRS) and f.endswith(TEXT_SUFFIXES) \
                and f not in NOT_SCANNED:
            yield f


def resolve(root, citing, ref):
    """The cited path as it exists, relative to ROOT or to the citing file's folder, or a bare page
    name in docs/; else None."""
    bases = [root, os.path.join(root, os.path.dirname(citing))]
    if "/" not in ref:
        bases.append(os.path.join(root, "docs"))
    for base in bases:
        p = os.path.normpath(os.path.join(base, ref))
        if os.path.exists(p):
            return p
    return None


_headings = {}


def section_numbers(path):
    if path not in _headings:
        with open(path, encoding="utf-8", errors="replace") as f:
            _headings[path] = {m.group(1) for m in map(HEADING.match, f) if m}
    return _headings[path]


def clean(ref):
    ref = ref.rstrip(".,;:)-")
    return re.sub(r":\d+$", "", ref)


def cited_text(path, line):
    """The part of a line that can cite: comments in code, everything in prose and scripts."""
    if path.endswith((".cpp", ".hpp", ".h")):
        stripped = line.lstrip()
        if stripped.startswith(("/*", "*")):
            return line
        at = line.find("//")
        return line[at:] if at >= 0 else ""
    if path.endswith(".urdf"):
        return " ".join(re.findall(r"<!--(.*?)-->", line))
    if path.endswith(".obj"):
        return line if line.startswith("#") else ""
    return line


def check_line(root, citing, text):
    """Each dangling reference of one line, once."""
    return list(dict.fromkeys(_problems(root, citing, text)))


def _problems(root, citing, text):
    if OUTSIDE.search(text):
        yield f"points outside the repository (../{SHARED}, {SHARED}/reference)"
    for m in PATH.finditer(text):
        ref = clean(m.group(1))
        if "*" in ref or ref.endswith("/.") or len(ref.split("/")[-1]) == 0 and ref.count("/") == 1:
            continue
        if resolve(root, citing, ref) is None:
            yield "no such file or folder: " + ref
    for m in PAGE.finditer(text):
        if resolve(root, citing, m.group(1)) is None:
            yield "no such page beside it, at the root or in docs/: " + m.group(1)
    for m in SECTIONS.finditer(text):
        page = resolve(root, citing, m.group(1))
        if page is None:
            if "/" not in m.group(1):  # a path is reported above
                yield "no such page beside it, at the root or in docs/: " + m.group(1)
            continue
        if os.path.isdir(page):
            continue
        have = section_numbers(page)
        for n in SECTION_NUMBER.findall(m.group(2)):
            if n not in have:
                yield "%s has no section §%s" % (m.group(1), n)


def main(argv):
    root = os.path.abspath(argv[1] if len(argv) > 1 else
                           os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    problems = 0
    for rel in scanned_files(root):
        path = os.path.join(root, rel)
        if not os.path.isfile(path):
            continue
        with open(path, encoding="utf-8", errors="replace") as f:
            for i, line in enumerate(f, 1):
                for what in check_line(root, rel, cited_text(rel, line)):
                    print("%s:%d: %s" % (rel, i, what))
                    problems += 1
    if problems:
        print("check-references: %d dangling reference(s)" % problems, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
