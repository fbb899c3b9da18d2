#!/usr/bin/python3
"""Fail where a src/ library's links and its includes disagree.

    /usr/bin/python3 scripts/check-layering.py [ROOT]

Every folder of src/ is one CMake target: the library zt_<folder> (src/cli/ is the `zumotwin`
executable). For each, the project headers its files include (`#include "<other folder>/..."`)
must be exactly the zt_<other folder> its target_link_libraries names: an include without the
link compiles only through another library's PUBLIC links, and a link without an include is a
dependency nothing uses. And only render/ may link OSMesa; a library that does not render (includes
nothing of render/) must not reach it through the libraries it links either (sensors/ keeps the
rendered Pixy in sensors_rendered/ for this). Prints `<folder's CMakeLists.txt>: what` for each
disagreement and exits 1 if there is any.

Written by hand: CMake checks neither (include-what-you-use checks headers, not targets).
"""
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([\w-]+)/', re.M)
LINKS = re.compile(r"target_link_libraries\(\s*([\w:-]+)(.*?)\)", re.S)
TARGET = re.compile(r"add_(?:library|executable)\(\s*([\w-]+)")
SOURCES = (".cpp", ".hpp", ".h")
RENDERER = "render"  # the one folder that may link OSMesa


def parse_folder(folder, folders):
    """(target, linked names, included src/ folders other than its own), or None without a target."""
    cmake = (folder / "CMakeLists.txt").read_text()
    targets = TARGET.findall(cmake)
    if not targets:
        return None
    target = targets[0]
    linked = set()
    for name, body in LINKS.findall(cmake):
        if name == target:
            linked.update(re.findall(r"[\w:-]+", re.sub(r"#[^\n]*", "", body)))
    included = set()
    for f in sorted(folder.rglob("*")):
        if f.suffix in SOURCES:
            included.update(y for y in INCLUDE.findall(f.read_text(errors="replace"))
                            if y in folders and y != folder.name)
    return target, linked, included


def links_osmesa(linked):
    return any("OSMESA" in lib.upper() for lib in linked)


def osmesa_path(name, parsed):
    """The zt_ link chain by which folder `name` reaches a library that links OSMesa directly
    (shortest first, breadth-first), or None."""
    seen, queue = {name}, [(name, [])]
    while queue:
        here, path = queue.pop(0)
        for lib in sorted(parsed[here][1]):
            there = lib[3:] if lib.startswith("zt_") else None
            if there not in parsed or there in seen:
                continue
            seen.add(there)
            if links_osmesa(parsed[there][1]):
                return path + [lib]
            queue.append((there, path + [lib]))
    return None


def folder_report(name, parsed):
    target, linked, included = parsed[name]
    wanted = {"zt_" + y for y in included}
    have = {lib for lib in linked if lib.startswith("zt_")}
    where = f"src/{name}/CMakeLists.txt"
    out = [f"{where}: {target} includes {lib[3:]}/ but does not link {lib}"
           for lib in sorted(wanted - have)]
    out += [f"{where}: {target} links {lib} but includes nothing of {lib[3:]}/"
            for lib in sorted(have - wanted)]
    if name != RENDERER and links_osmesa(linked):
        out.append(f"{where}: {target} links OSMesa, which only {RENDERER}/ may")
    elif name != RENDERER and RENDERER not in included:
        path = osmesa_path(name, parsed)
        if path and path[0] in wanted:  # an unused first link is reported above already
            out.append(f"{where}: {target} reaches OSMesa through {' -> '.join(path)} but "
                       f"renders nothing (includes nothing of {RENDERER}/)")
    return out


def main(argv):
    root = pathlib.Path(argv[1] if len(argv) > 1 else ".")
    src = root / "src"
    folders = {d.name for d in src.iterdir() if (d / "CMakeLists.txt").is_file()}
    parsed = {name: parse_folder(src / name, folders) for name in sorted(folders)}
    parsed = {name: info for name, info in parsed.items() if info}
    problems = [p for name in sorted(parsed) for p in folder_report(name, parsed)]
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
