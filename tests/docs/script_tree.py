"""What the source-check tests share: a tiny tree written from a dict, and a check script run on it."""
import subprocess
import sys


def run(script, root):
    """Exit code and stdout lines of `script ROOT`, run by this interpreter."""
    out = subprocess.run([sys.executable, str(script), str(root)], capture_output=True, text=True)
    return out.returncode, out.stdout.splitlines()


def tree(base, files):
    """Writes {relative path: text} below base; returns base."""
    for rel, text in files.items():
        p = base / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
    return base
