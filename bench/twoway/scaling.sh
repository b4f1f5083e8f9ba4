#!/bin/sh
# Fluid cost against the number of cells (issue 15 item 3): the paper sample two-way, shortened
# to the first TIME_END seconds (default 1.5 s: the cloud descending, every stone in the grid),
# at three cell sizes; per run the fluid wall seconds per fluid step (from summary.json
# run.fidelity.two_way) and the pressure iterations per step, then the exponent p of
# cost per step ~ cells^p fitted by least squares in log-log (p = 1: linear in the cells, what
# a multigrid-preconditioned solver should give).
# Usage: bench/twoway/scaling.sh [BUILD_DIR] [sample] [cell sizes in m...]
#   default: build paper-1.50 0.9 0.6 0.45
# Each run takes well under a minute; on the shared machine:
#   flock /work/wt/heavy.lock timeout 240 bench/twoway/scaling.sh build
set -eu
build=${1:-build}
sample=${2:-paper-1.50}
[ $# -gt 0 ] && shift
[ $# -gt 0 ] && shift
sizes=${*:-"0.9 0.6 0.45"}
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${TMPDIR:-/tmp}/riprap-bench-scaling
mkdir -p "$out"
t_end=${TIME_END:-1.5}
echo "riprap bench/twoway/scaling: $(nproc) cores, $sample two-way to t = $t_end s, cells of: $sizes m"
for h in $sizes; do
  rm -rf "${out:?}/$h"
  "$build/app/riprap" run "$root/samples/$sample.json" -o "$out/$h" -q \
    --set fluid.coupling=two_way --set time.end="$t_end" --set fluid.cell_size="$h" \
    --set output.vtk=false --set output.hdf5=false --set output.report=false
done
python3 - "$out" $sizes <<'PY'
import json, math, sys
out, sizes = sys.argv[1], sys.argv[2:]
xs, ys = [], []
print("cell [m]  cells    fluid steps  p-iter/step  fluid wall [s]  per step [ms]  per cell-step [us]")
for h in sizes:
    sm = json.load(open(f"{out}/{h}/summary.json"))
    tw, wall_fluid = sm["run"]["fidelity"]["two_way"], sm["wall_time"]["fluid_s"]
    n = tw["grid_cells"][0] * tw["grid_cells"][1] * tw["grid_cells"][2]
    steps = tw["fluid_steps"]
    per = wall_fluid / steps
    xs.append(math.log(n)); ys.append(math.log(per))
    print(f"{float(h):7.3f}  {n:7d}  {steps:11d}  {tw['pressure_iterations'] / steps:11.1f}  "
          f"{wall_fluid:14.2f}  {1e3 * per:13.2f}  {1e6 * per / n:18.3f}")
m = len(xs); mx = sum(xs) / m; my = sum(ys) / m
p = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
print(f"fitted exponent: fluid wall per step ~ cells^{p:.2f} (baseline 1.00: linear)")
PY
