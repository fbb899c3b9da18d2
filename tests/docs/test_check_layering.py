"""scripts/check-layering.py on a tiny src/ tree: links that match the includes pass; an include
without its link, a link without an include, and OSMesa outside render/ fail, linked directly or
reached through another library by one that renders nothing."""
import pathlib

import pytest

from script_tree import run, tree

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "check-layering.py"

BASE = {
    "core/CMakeLists.txt": "add_library(zt_core a.cpp)\n",
    "core/a.cpp": "#include <vector>\n",
    "render/CMakeLists.txt": ("add_library(zt_render r.cpp)\n"
                              "target_link_libraries(zt_render PUBLIC zt_core PRIVATE "
                              "PkgConfig::OSMESA)\n"),
    "render/r.cpp": '#include "core/a.hpp"\n',
}


def sim_tree(tmp_path, links, includes):
    tree(tmp_path / "src", {
        **BASE,
        "sim/CMakeLists.txt": f"add_library(zt_sim w.cpp)\ntarget_link_libraries(zt_sim {links})\n",
        "sim/w.cpp": "".join(f'#include "{i}"\n' for i in includes),
    })
    return tmp_path


def test_links_that_match_the_includes_pass(tmp_path):
    root = sim_tree(tmp_path, "\n  PUBLIC zt_render  # draws\n         zt_core",
                    ["sim/w.hpp", "render/r.hpp"])
    tree(root / "src", {"sim/detail/d.hpp": '#include "core/a.hpp"\n'})
    assert run(SCRIPT, root) == (0, [])


@pytest.mark.parametrize("links, includes, problem", [
    ("PUBLIC zt_render", ["render/r.hpp", "core/a.hpp"],
     "zt_sim includes core/ but does not link zt_core"),
    ("PUBLIC zt_render zt_core", ["core/a.hpp"],
     "zt_sim links zt_render but includes nothing of render/"),
    ("PUBLIC zt_core PRIVATE PkgConfig::OSMESA", ["core/a.hpp"],
     "zt_sim links OSMesa, which only render/ may"),
])
def test_a_mismatch_fails_naming_the_library(tmp_path, links, includes, problem):
    root = sim_tree(tmp_path, links, includes)
    assert run(SCRIPT, root) == (1, ["src/sim/CMakeLists.txt: " + problem])


SENSORS = {
    "sensors/CMakeLists.txt": ("add_library(zt_sensors p.cpp)\n"
                               "target_link_libraries(zt_sensors PUBLIC zt_render)\n"),
    "sensors/p.cpp": '#include "render/r.hpp"\n',
}


def test_osmesa_reached_through_a_link_fails_where_nothing_is_rendered(tmp_path):
    tree(tmp_path / "src", SENSORS)
    root = sim_tree(tmp_path, "PUBLIC zt_sensors", ["sensors/p.hpp"])
    assert run(SCRIPT, root) == (1, [
        "src/sim/CMakeLists.txt: zt_sim reaches OSMesa through zt_sensors -> zt_render but "
        "renders nothing (includes nothing of render/)"])


def test_osmesa_reached_through_a_link_passes_where_the_library_renders(tmp_path):
    tree(tmp_path / "src", SENSORS)
    root = sim_tree(tmp_path, "PUBLIC zt_sensors zt_render", ["sensors/p.hpp", "render/r.hpp"])
    assert run(SCRIPT, root) == (0, [])
