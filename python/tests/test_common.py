import subprocess
import sys
from pathlib import Path

import pytest

from zumotwin import common

PYTHON_DIR = Path(__file__).resolve().parents[1]


def test_input_error_exits_2_with_one_line_naming_file_and_field(tmp_path):
    script = tmp_path / "bad.py"
    script.write_text("from zumotwin import common\n"
                      "def main(argv):\n"
                      "    raise common.InputError('cal.yaml', 'budget', 'must be positive')\n"
                      "common.main_guard(main)\n")
    r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                       env={"PYTHONPATH": str(PYTHON_DIR)})
    assert r.returncode == 2
    assert r.stderr == "zumotwin: cal.yaml: budget: must be positive\n"


def test_write_atomic_leaves_no_part_file(tmp_path):
    common.write_atomic(tmp_path / "a" / "x.csv", "1,2\n")
    assert (tmp_path / "a" / "x.csv").read_text() == "1,2\n"
    assert [p.name for p in (tmp_path / "a").iterdir()] == ["x.csv"]


def test_a_zumotwin_bad_input_becomes_an_input_error_with_its_line(tmp_path):
    with pytest.raises(common.InputError) as e:
        common.run_zumotwin(["run", str(tmp_path / "nope.yaml"), "--out", str(tmp_path / "o")])
    assert str(e.value).startswith(f"zumotwin: {tmp_path / 'nope.yaml'}: ")
