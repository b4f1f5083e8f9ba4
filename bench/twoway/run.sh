#!/bin/sh
# Two-way CFD-DEM wall time on the paper samples against the baseline, the one-way run of the
# same scene with contacts (the default loop), and the landing shift per size class.
# Usage: bench/twoway/run.sh [BUILD_DIR] [sample names...]   (default: build, all four paper-*)
# Environment: TIME_END=seconds shortens both runs (--set time.end=...; say so when quoting);
# EXTRA="--set key=value ..." is passed to both runs; TWO_WAY_ONLY=1 skips the one-way run.
# On the shared machine run one sample per command:
#   flock /work/wt/heavy.lock timeout 240 bench/twoway/run.sh build paper-1.50
# Prints per sample: the command, wall seconds (total and simulation only, from summary.json)
# one-way and two-way and their ratio; the grid, fluid steps and their dt, pressure iterations,
# the fluid and DEM wall split, sleeps and wakes; per class the mean landing x, landing time and
# the shift two-way minus one-way.
set -eu
build=${1:-build}
[ $# -gt 0 ] && shift
samples=${*:-"paper-1.00 paper-1.25 paper-1.50 paper-2.00"}
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${TMPDIR:-/tmp}/riprap-bench-twoway
mkdir -p "$out"
extra=${EXTRA:-}
[ -n "${TIME_END:-}" ] && extra="$extra --set time.end=$TIME_END"
couplings="one_way two_way"
[ -n "${TWO_WAY_ONLY:-}" ] && couplings="two_way"
echo "riprap bench/twoway: $(nproc) cores, build $build, extra:${extra:- none}"
for s in $samples; do
  for c in $couplings; do
    rm -rf "${out:?}/$s-$c"
    echo "  run: riprap run samples/$s.json -q --set fluid.coupling=$c$extra"
    t0=$(date +%s.%N)
    # shellcheck disable=SC2086
    "$build/app/riprap" run "$root/samples/$s.json" -o "$out/$s-$c" -q \
      --set fluid.coupling=$c $extra
    t1=$(date +%s.%N)
    echo "$t0 $t1" >"$out/$s-$c.time"
  done
  python3 - "$out" "$s" "$couplings" <<'PY'
import json, os, sys
out, s, couplings = sys.argv[1], sys.argv[2], sys.argv[3].split()
def load(c):
    t0, t1 = map(float, open(f"{out}/{s}-{c}.time").read().split())
    return json.load(open(f"{out}/{s}-{c}/summary.json")), t1 - t0
runs = {c: load(c) for c in couplings}
b, tb = runs["two_way"]
run = b["run"]
tw = run["fidelity"].get("two_way", {})
sl = run.get("time_stepping", {}).get("sleep", {})
print(f"{s} two-way: wall {tb:.1f} s (simulation {b['wall_time']['simulation_s']:.1f} s, "
      f"output {b['wall_time']['output_s']:.1f} s) for {run['simulated_time']:.2f} s simulated "
      f"(end {run['end']}); landed {run['landed']}, exited {run['exited']}, "
      f"in flight {run['in_flight']}")
print(f"  grid {tw.get('grid_cells')} cells of {tw.get('cell_size', [0])[0]:.3f} m; "
      f"{tw.get('fluid_steps')} fluid steps, dt {tw.get('dt_min', 0):.4f}-{tw.get('dt_max', 0):.4f} s; "
      f"{tw.get('pressure_iterations')} pressure iterations; wall fluid "
      f"{b['wall_time'].get('fluid_s', 0):.1f} s, DEM {b['wall_time'].get('dem_s', 0):.1f} s; "
      f"audit max {tw.get('momentum_audit_max')}; sleeps {sl.get('fell_asleep')}, "
      f"wakes {sl.get('woken')}, asleep at end {sl.get('asleep_at_end')}")
if "one_way" not in runs:
    sys.exit(0)
a, ta = runs["one_way"]
print(f"  one-way (baseline): wall {ta:.1f} s (simulation {a['wall_time']['simulation_s']:.1f} s) "
      f"for {a['run']['simulated_time']:.2f} s simulated; two-way / one-way = {tb / ta:.1f}")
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
    print(f"  class {k}: {n} stones, landing x one-way {xa:.2f} m, two-way {xb:.2f} m, "
          f"shift {xb - xa:+.2f} m; landing time {ta_:.2f} -> {tb_:.2f} s")
PY
done
