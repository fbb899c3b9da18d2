"""What every Python subcommand shares: the one-line error contract, the YAML file reader, the
binary, atomic writes."""

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml


class InputError(Exception):
    """Bad input: reported as `zumotwin: <file>: <field>: <what>` with exit code 2."""

    def __init__(self, file, field, what):
        super().__init__(f"zumotwin: {file}: {field}: {what}")
        self.file, self.field, self.what = str(file), field, what


def read_yaml(path, field="file"):
    """The YAML document in a file; an unreadable or malformed file is an InputError on `field`."""
    try:
        with open(path, encoding="utf-8") as f:
            return yaml.safe_load(f)
    except OSError as err:
        raise InputError(path, field, f"cannot read ({err.strerror})") from None
    except yaml.YAMLError as err:
        raise InputError(path, field, "not YAML: " + " ".join(str(err).split())) from None


def main_guard(main):
    """Runs main(argv); an InputError becomes its one line on stderr and exit 2."""
    try:
        code = main(sys.argv[1:])
    except InputError as e:
        print(e, file=sys.stderr)
        code = 2
    except KeyboardInterrupt:
        code = 130
    sys.exit(code or 0)


def zumotwin_binary():
    """The `zumotwin` that started this module ($ZUMOTWIN_BIN), else the one on PATH."""
    exe = os.environ.get("ZUMOTWIN_BIN") or shutil.which("zumotwin")
    if not exe or not os.access(exe, os.X_OK):
        raise InputError("$ZUMOTWIN_BIN", "zumotwin", "no zumotwin binary to run trials with")
    return exe


def run_zumotwin(args, **kwargs):
    """Runs `zumotwin ARGS`; its exit code 2 (bad input) is passed on as an InputError's line."""
    r = subprocess.run([zumotwin_binary(), *map(str, args)], stderr=subprocess.PIPE, text=True,
                       **kwargs)
    if r.returncode == 2:
        line = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else "bad input"
        raise InputError(*_split_error(line))
    if r.returncode != 0:
        sys.stderr.write(r.stderr)
        raise RuntimeError(f"zumotwin {' '.join(map(str, args))}: exit {r.returncode}")
    return r


def _split_error(line):
    parts = line.removeprefix("zumotwin: ").split(": ", 2)
    while len(parts) < 3:
        parts.insert(0, "zumotwin")
    return parts


def write_atomic(path, text):
    """Writes a whole file or nothing: a killed run never leaves a half-written result."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".part")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise
