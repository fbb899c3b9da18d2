"""scripts/check-references.py on a tiny tree: one good and one bad reference of each kind."""
import importlib.util
import os
import pathlib

import script_tree
from script_tree import tree

SHARED = "sha" + "red"  # spelt in pieces, as in scripts/check-references.py

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "check-references.py"


def run(root):
    return script_tree.run(SCRIPT, root)


PAGE = "# Page\n\n## 1. One\n\n## 2. Two\n\n### 2.1 Two and a bit\n"


def test_a_tree_whose_references_all_exist_passes(tmp_path):
    root = tree(tmp_path, {
        "docs/page.md": PAGE,
        "src/a/code.hpp": "// see docs/page.md §1, §2.1 and worlds/w.yaml\nconst char* s = \"docs/gone.md\";\n",
        "worlds/w.yaml": "# field as in docs/page.md §2\n",
        "README.md": "Start at docs/page.md and src/a/.\n",
    })
    assert run(root) == (0, [])


def test_a_missing_file_is_named_with_its_line(tmp_path):
    root = tree(tmp_path, {
        "docs/page.md": PAGE,
        "src/a/code.hpp": "// fine: docs/page.md\n// gone: docs/missing.md\n",
    })
    code, lines = run(root)
    assert code == 1
    assert lines == ["src/a/code.hpp:2: no such file or folder: docs/missing.md"]


def test_a_section_the_page_does_not_have_is_named(tmp_path):
    root = tree(tmp_path, {
        "docs/page.md": PAGE,
        "worlds/w.yaml": "# docs/page.md §2 is there\n# docs/page.md §1-§3 is not all there\n",
    })
    code, lines = run(root)
    assert code == 1
    assert lines == ["worlds/w.yaml:2: docs/page.md has no section §3"]


def test_a_reference_outside_the_repository_is_named(tmp_path):
    root = tree(tmp_path, {
        "docs/page.md": PAGE + "\nAs ../" + SHARED + "/reference/hardware.md says.\n",
    })
    code, lines = run(root)
    assert code == 1
    assert lines[0] == f"docs/page.md:9: points outside the repository (../{SHARED}, {SHARED}/reference)"


def test_a_bare_page_name_resolves_beside_the_citing_file_or_in_docs(tmp_path):
    root = tree(tmp_path, {
        "docs/hardware.md": PAGE,
        "docs/other.md": "See hardware.md §2.\n",
        "src/a/code.cpp": "// hardware.md §2 is in docs/; hardware.md §9 is not a section of it\n",
        "src/a/more.cpp": "// anchors.md §1 is nowhere\n",
    })
    code, lines = run(root)
    assert code == 1
    assert lines == ["src/a/code.cpp:1: hardware.md has no section §9",
                     "src/a/more.cpp:1: no such page beside it, at the root or in docs/: anchors.md"]


def test_string_literals_in_code_are_not_references(tmp_path):
    root = tree(tmp_path, {
        "tests/t.cpp": 'load("urdf/no_such_file.urdf");  // expects an error\n',
    })
    assert run(root) == (0, [])
