"""Shared by the tests of tests/desk: run riprap, read scene files with // comments."""
import json
import os
import shutil
import subprocess
import sys
import tempfile


def fail(msg):
    print("FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)


def run(args, **kw):
    """Runs a command; returns (exit code, stdout, stderr)."""
    p = subprocess.run(args, capture_output=True, text=True, errors="replace", **kw)
    return p.returncode, p.stdout, p.stderr


def must(args, **kw):
    rc, out, err = run(args, **kw)
    check(rc == 0, "%s exited %d\n%s\n%s" % (" ".join(map(str, args)), rc, out, err))
    return out


def strip_comments(text):
    """JSON with // and /* */ comments (as riprap reads it) -> plain JSON text."""
    out, i, n, in_str = [], 0, len(text), False
    while i < n:
        c = text[i]
        if in_str:
            out.append(c)
            if c == "\\" and i + 1 < n:
                out.append(text[i + 1])
                i += 2
                continue
            in_str = c != '"'
            i += 1
        elif c == '"':
            in_str = True
            out.append(c)
            i += 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            i = n if j < 0 else j + 2
        else:
            out.append(c)
            i += 1
    return "".join(out)


def load_scene(path):
    with open(path) as f:
        return json.loads(strip_comments(f.read()))


class Scratch:
    """A temporary folder removed at exit (kept when RIPRAP_KEEP_SCRATCH is set)."""

    def __init__(self, name):
        self.path = tempfile.mkdtemp(prefix="riprap_desk_%s_" % name)

    def __enter__(self):
        return self.path

    def __exit__(self, *exc):
        if not os.environ.get("RIPRAP_KEEP_SCRATCH"):
            shutil.rmtree(self.path, ignore_errors=True)


def init_run(riprap, preset, folder, extra=()):
    """`riprap init --preset P > folder/P.json`, then runs it into folder/out-P."""
    scene = os.path.join(folder, preset + ".json")
    with open(scene, "w") as f:
        f.write(must([riprap, "init", "--preset", preset]))
    out = os.path.join(folder, "out-" + preset)
    must([riprap, "run", scene, "--out", out, "--quiet"] + list(extra))
    return scene, out
