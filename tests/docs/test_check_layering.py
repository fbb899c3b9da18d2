"""scripts/check-layering.py on a tiny src/ tree: links that match the includes pass; an include
without its link, a link without an include, and OSMesa outside render/ fail."""
import pathlib
import subprocess
import sys

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "check-layering.py"


def run(root):
    out = subprocess.run([sys.executable, str(SCRIPT), str(root)], capture_output=True, text=True)
    return out.returncode, out.stdout.splitlines()


def tree(tmp_path, files):
    for rel, text in files.items():
        p = tmp_path / "src" / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
    return tmp_path


BASE = {
    "core/CMakeLists.txt": "add_library(zt_core a.cpp)\n",
    "core/a.cpp": "#include <vector>\n",
    "render/CMakeLists.txt": ("add_library(zt_render r.cpp)\n"
                              "target_link_libraries(zt_render PUBLIC zt_core PRIVATE "
                              "PkgConfig::OSMESA)\n"),
    "render/r.cpp": '#include "core/a.hpp"\n',
}


def test_links_that_match_the_includes_pass(tmp_path):
    root = tree(tmp_path, {
        **BASE,
        "sim/CMakeLists.txt": ("add_library(zt_sim w.cpp)\n"
                               "target_link_libraries(zt_sim\n  PUBLIC zt_render  # draws\n"
                               "         zt_core)\n"),
        "sim/w.cpp": '#include "sim/w.hpp"\n#include "render/r.hpp"\n',
        "sim/detail/d.hpp": '#include "core/a.hpp"\n',
    })
    assert run(root) == (0, [])


def test_an_include_without_its_link_fails(tmp_path):
    root = tree(tmp_path, {
        **BASE,
        "sim/CMakeLists.txt": "add_library(zt_sim w.cpp)\ntarget_link_libraries(zt_sim PUBLIC zt_render)\n",
        "sim/w.cpp": '#include "render/r.hpp"\n#include "core/a.hpp"\n',
    })
    code, lines = run(root)
    assert code == 1
    assert lines == ["src/sim/CMakeLists.txt: zt_sim includes core/ but does not link zt_core"]


def test_a_link_without_an_include_fails(tmp_path):
    root = tree(tmp_path, {
        **BASE,
        "sim/CMakeLists.txt": "add_library(zt_sim w.cpp)\ntarget_link_libraries(zt_sim PUBLIC zt_render zt_core)\n",
        "sim/w.cpp": '#include "core/a.hpp"\n',
    })
    code, lines = run(root)
    assert code == 1
    assert lines == ["src/sim/CMakeLists.txt: zt_sim links zt_render but includes nothing of render/"]


def test_osmesa_outside_render_fails(tmp_path):
    root = tree(tmp_path, {
        **BASE,
        "sim/CMakeLists.txt": ("add_library(zt_sim w.cpp)\n"
                               "target_link_libraries(zt_sim PUBLIC zt_core PRIVATE PkgConfig::OSMESA)\n"),
        "sim/w.cpp": '#include "core/a.hpp"\n',
    })
    code, lines = run(root)
    assert code == 1
    assert lines == ["src/sim/CMakeLists.txt: zt_sim links OSMesa, which only render/ may"]
