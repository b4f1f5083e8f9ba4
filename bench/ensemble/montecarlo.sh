#!/bin/sh
# Monte Carlo wall time and the 1/sqrt(N) shrink of the ensemble mean's confidence band.
# Usage: bench/ensemble/montecarlo.sh [BUILD_DIR] [SCENE] [MEMBERS] [--set key=value ...]
#   default: build, samples/paper-2.00.json, 64 members, turbulence nezu_nakagawa, positioning
#   error 0.5 m, fluid.coupling one_way (the fast tier; pass --set fluid.coupling=... to change).
# Environment: OUT=folder (default $TMPDIR/riprap-bench-montecarlo), JOBS=members at a time.
# Prints what it ran, the wall time (total and per member, members run JOBS at a time), and per
# class: the ensemble mean of the class mean drift, its 95 % band at N (1.96 sd / sqrt(N)), the
# band of every disjoint block of N/4 members (members 0..N/4-1 are also what an N/4-member run
# gives: member m's seed depends on m only), and the ratio band(N/4) / band(N) against the
# baseline 2 = sqrt(4) that a 1/sqrt(N) band gives. The ratio of one block has its own sampling
# error: sd of a sample sd of n normal values is about sd / sqrt(2 (n - 1)), 18 % at n = 16, so
# the mean ratio over the blocks is the figure to read.
set -eu
build=${1:-build}
[ $# -gt 0 ] && shift
root=$(cd "$(dirname "$0")/../.." && pwd)
scene=${1:-$root/samples/paper-2.00.json}
[ $# -gt 0 ] && shift
members=${1:-64}
[ $# -gt 0 ] && shift
sets=${*:-"--set current.turbulence=nezu_nakagawa --set uncertainty.position_error=0.5 --set fluid.coupling=one_way"}
out=${OUT:-${TMPDIR:-/tmp}/riprap-bench-montecarlo}
jobs=${JOBS:-$(nproc)}
rm -rf "${out:?}"
echo "riprap bench/ensemble/montecarlo: $(nproc) cores, $jobs members at a time, build $build"
echo "  run: riprap montecarlo $scene --out $out --members $members --jobs $jobs $sets"
t0=$(date +%s.%N)
# shellcheck disable=SC2086
"$build/app/riprap" montecarlo "$scene" --out "$out" --members "$members" --jobs "$jobs" $sets \
  >"$out.log" 2>&1
t1=$(date +%s.%N)
python3 - "$out" "$t0" "$t1" "$jobs" <<'PY'
import glob, json, math, statistics as st, sys
out, t0, t1, jobs = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
files = sorted(glob.glob(f"{out}/members/*/summary.json"))
rows = [[c["drift_x"]["mean"] for c in json.load(open(f))["classes"]] for f in files]
sim = [json.load(open(f))["wall_time"]["simulation_s"] for f in files]
n = len(rows)
wall = t1 - t0
print(f"wall {wall:.1f} s for {n} members: {wall / n:.2f} s per member on {jobs} at a time; "
      f"member simulation {st.mean(sim):.2f} s mean ({min(sim):.2f}-{max(sim):.2f})")
agg = json.load(open(f"{out}/montecarlo.json"))
blk = n // 4
def band(vals):
    return 1.96 * st.stdev(vals) / math.sqrt(len(vals))
print(f"band ratio band({blk}) / band({n}), baseline sqrt(4) = 2:")
ratios_all = []
for k in range(len(rows[0])):
    col = [r[k] for r in rows]
    bn = band(col)
    blocks = [band(col[i * blk:(i + 1) * blk]) for i in range(4)]
    ratios = [b / bn for b in blocks]
    ratios_all += ratios
    print(f"  class {k}: drift mean {st.mean(col):.3f} m, band({n}) {bn:.4f} m, "
          f"band({blk}) per block " + " ".join(f"{b:.4f}" for b in blocks) +
          f", ratios " + " ".join(f"{r:.2f}" for r in ratios) +
          f", mean {st.mean(ratios):.2f} ({st.mean(ratios) / 2:.2f} of baseline)")
print(f"all classes and blocks: mean ratio {st.mean(ratios_all):.2f}, "
      f"range {min(ratios_all):.2f}-{max(ratios_all):.2f} (baseline 2)")
# The aggregate's own band must be the one computed here from the member files.
for k, c in enumerate(agg["classes"]):
    col = [r[k] for r in rows]
    b = c["drift_x"]["ci95"]
    if abs(b - band(col)) > 1e-9 * max(1.0, band(col)):
        print(f"  MISMATCH class {k}: montecarlo.json band {b} vs {band(col)}")
PY
