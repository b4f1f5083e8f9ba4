#!/bin/sh
# Two-way CFD-DEM wall time on the paper samples, and the landing shift per size class against
# the one-way run of the same scene (baseline: one-way with contacts, the default loop).
# Usage: bench/twoway/run.sh [BUILD_DIR] [sample names...]   (default: build, all four paper-*)
# Prints per sample: wall seconds one-way and two-way, their ratio, the grid, fluid steps, and
# per class the mean landing x of both runs and the shift.
set -eu
build=${1:-build}
[ $# -gt 0 ] && shift
samples=${*:-"paper-1.00 paper-1.25 paper-1.50 paper-2.00"}
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${TMPDIR:-/tmp}/riprap-bench-twoway
mkdir -p "$out"
for s in $samples; do
  for c in one_way two_way; do
    rm -rf "$out/$s-$c"
    t0=$(date +%s.%N)
    "$build/app/riprap" run "$root/samples/$s.json" -o "$out/$s-$c" -q --set fluid.coupling=$c
    t1=$(date +%s.%N)
    echo "$t0 $t1" > "$out/$s-$c.time"
  done
  python3 - "$out" "$s" <<'PY'
import json, sys
out, s = sys.argv[1], sys.argv[2]
def load(c):
    t0, t1 = map(float, open(f"{out}/{s}-{c}.time").read().split())
    return json.load(open(f"{out}/{s}-{c}/summary.json")), t1 - t0
a, ta = load("one_way"); b, tb = load("two_way")
tw = b["run"]["fidelity"].get("two_way", {})
print(f"{s}: wall one-way {ta:.1f} s, two-way {tb:.1f} s (x{tb / ta:.1f}); grid {tw.get('grid_cells')} "
      f"cells of {tw.get('cell_size', [0])[0]:.3f} m, {tw.get('fluid_steps')} fluid steps, "
      f"audit max {tw.get('momentum_audit_max')}")
stones_a = {st["id"]: st for st in a["stones"]}
by = {}
for st in b["stones"]:
    o = stones_a[st["id"]]
    if st.get("landing_point") and o.get("landing_point"):
        by.setdefault(st["class"], []).append((o["landing_point"][0], st["landing_point"][0],
                                               o["landing_time"], st["landing_time"]))
for k in sorted(by):
    v = by[k]; n = len(v)
    xa = sum(r[0] for r in v) / n; xb = sum(r[1] for r in v) / n
    ta_ = sum(r[2] for r in v) / n; tb_ = sum(r[3] for r in v) / n
    print(f"  class {k}: {n} stones, landing x one-way {xa:.2f} m, two-way {xb:.2f} m, shift {xb - xa:+.2f} m; "
          f"landing time {ta_:.2f} -> {tb_:.2f} s")
PY
done
