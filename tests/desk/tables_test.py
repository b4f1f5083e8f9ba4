"""DIR/stones.csv and DIR/classes.csv (docs/outputs.md) read back with Python's csv module:
one row per stone (per class), a column for every per-stone (per-class) field of summary.json,
vectors as _x/_y/_z, statistics as _mean/_std/_min/_max, SI units in the header, and every
value equal to the summary's (null = empty cell).
usage: tables_test.py RIPRAP
"""
import csv
import json
import os
import re
import sys

from desk_util import Scratch, check, init_run

riprap = sys.argv[1]
UNITLESS = {"id", "class", "status", "count", "landed", "exited", "reached_bed", "practice_k"}
HEADER = re.compile(r"^([a-z0-9_]+)(?: \[([^\]]+)\])?$")
SI = {"m", "s", "kg", "kg/m^3", "m/s", "rad/s"}
UNITS = {"diameter": "m", "mass": "kg", "density": "kg/m^3", "release_time": "s",
         "settling_time": "s", "rest_time": "s", "drift_x": "m", "drift": "m",
         "final_velocity": "m/s", "final_angular_velocity": "rad/s", "terminal_speed": "m/s",
         "landing_point": "m", "final_position": "m"}


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def flatten(obj, names):
    """summary.json row -> {column name without unit: value}; a null vector or statistic is
    null in each of its columns."""
    out = {}
    for k, v in obj.items():
        if v is None and k not in names:
            parts = [k + "_" + p for p in ("x", "y", "z", "mean", "std", "min", "max")]
            for name in [p for p in parts if p in names] or [k]:
                out[name] = None
            continue
        if isinstance(v, list) and len(v) == 3:
            for axis, x in zip("xyz", v):
                out[k + "_" + axis] = x
        elif isinstance(v, dict):
            for stat in ("mean", "std", "min", "max"):
                out[k + "_" + stat] = v[stat]
        else:
            out[k] = v
    return out


def compare(csv_path, summary_rows, what):
    header, rows = read(csv_path)
    check(len(rows) == len(summary_rows), "%s: %d rows, summary has %d %s" % (
        csv_path, len(rows), len(summary_rows), what))
    names, units = [], {}
    for h in header:
        m = HEADER.match(h)
        check(m, "%s: header %r is not 'name [unit]'" % (csv_path, h))
        names.append(m.group(1))
        units[m.group(1)] = m.group(2)
    for name in names:
        base = re.sub(r"_(x|y|z|mean|std|min|max)$", "", name)
        if units[name] is None:
            check(base in UNITLESS, "%s: column %s has no unit" % (csv_path, name))
        else:
            check(units[name] in SI, "%s: %s [%s] is not an SI unit" % (csv_path, name, units[name]))
            if base in UNITS:
                check(units[name] == UNITS[base], "%s: %s in [%s], expected [%s]" % (
                    csv_path, name, units[name], UNITS[base]))
    for i, (row, ref) in enumerate(zip(rows, summary_rows)):
        flat = flatten(ref, names)
        # every field of the summary has its column, and no column is made up
        check(set(flat) <= set(names), "%s row %d: no column for %s" % (
            csv_path, i, sorted(set(flat) - set(names))))
        for name, cell in zip(names, row):
            want = flat.get(name)
            if want is None:
                check(cell == "", "%s row %d %s: %r, summary has null" % (csv_path, i, name, cell))
            elif isinstance(want, str):
                check(cell == want, "%s row %d %s: %r != %r" % (csv_path, i, name, cell, want))
            else:
                check(float(cell) == float(want), "%s row %d %s: %r != %r" % (
                    csv_path, i, name, cell, want))
    return len(rows), len(header)


with Scratch("csv") as tmp:
    # The point starter: two classes, null rest/exit fields beside numbers.
    _, out = init_run(riprap, "point", tmp, ["--set", "output.report=false"])
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    n, cols = compare(os.path.join(out, "stones.csv"), s["stones"], "stones")
    nc, ccols = compare(os.path.join(out, "classes.csv"), s["classes"], "classes")
    check(n == s["run"]["stones"] and nc == len(s["classes"]) >= 2, "row counts")
    print("ok: stones.csv %d rows x %d columns, classes.csv %d rows x %d columns equal summary.json"
          % (n, cols, nc, ccols))
