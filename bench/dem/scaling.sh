#!/bin/sh
# Cost of a DEM barge release against the number of stones: samples/barge-300t.json (split-hopper
# barge, EN 13383 LMA 40-200 spheres, ~3 000 stones for 300 t) with the load and the hold's plan
# area scaled by 0.1, 1 and 10 (about 277, 2 770 and 27 700 stones; the hold height, the door
# opening time and so the release rate per hold area stay), every run cut at the same end time.
# Prints per run the stones, wall time, contact particle-steps and the exponents b of
# cost ~ N^b fitted (least squares in log-log) over the three. Baseline: linear cost (b = 1).
# Usage: bench/dem/scaling.sh [BUILD_DIR] [END_TIME]   (default build, 4 s)
#   COUPLING=two_way bench/dem/scaling.sh ...: the same releases two-way (default one_way, the
#   DEM alone: under fluid.coupling auto the sample is a two-way run); two-way also prints the
#   fluid steps and the fluid and DEM wall seconds of each run (the one-way companion, which
#   runs beside it on its own thread, is in the wall time).
set -eu
build=${1:-build}
end=${2:-4}
coupling=${COUPLING:-one_way}
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${TMPDIR:-/tmp}/riprap-bench-scaling
mkdir -p "$out"
for f in 0.1 1 10; do
  s=$(python3 -c "import math; print(math.sqrt($f))")
  mass=$(python3 -c "print(300000 * $f)")
  hl=$(python3 -c "print(30 * $s)"); hw=$(python3 -c "print(8 * $s)")
  dx0=$(python3 -c "print(-40 * $s if $f > 1 else -40)"); dx1=$(python3 -c "print(60 * $s if $f > 1 else 60)")
  dy=$(python3 -c "print(20 * $s if $f > 1 else 20)")
  rm -rf "$out/f$f"
  echo "ran: riprap run samples/barge-300t.json --set fluid.coupling=$coupling release.load_mass=$mass release.hold_length=$hl release.hold_width=$hw domain.x=[$dx0,$dx1] domain.y=[-$dy,$dy] time.end=$end (no vtk/hdf5/report)"
  t0=$(date +%s.%N)
  "$build/app/riprap" run "$root/samples/barge-300t.json" -o "$out/f$f" -q --set time.end="$end" \
    --set fluid.coupling="$coupling" \
    --set release.load_mass="$mass" --set release.hold_length="$hl" --set release.hold_width="$hw" \
    --set "domain.x=[$dx0,$dx1]" --set "domain.y=[-$dy,$dy]" \
    --set output.vtk=false --set output.hdf5=false --set output.report=false
  t1=$(date +%s.%N)
  echo "$t0 $t1" > "$out/f$f.time"
done
python3 - "$out" <<'PY'
import json, math, sys
out = sys.argv[1]
rows = []
for f in ("0.1", "1", "10"):
    t0, t1 = map(float, open(f"{out}/f{f}.time").read().split())
    s = json.load(open(f"{out}/f{f}/summary.json"))
    ts = s["run"]["time_stepping"]
    rows.append((s["run"]["stones"], t1 - t0, ts["contact_particle_steps"], ts["particle_steps"],
                 s["run"]["landed"], s["run"]["simulated_time"]))
for (n, w, c, p, l, t), f in zip(rows, ("0.1", "1", "10")):
    print(f"{n:6d} stones: wall {w:7.2f} s, contact particle-steps {c:.3e}, all particle-steps {p:.3e}, "
          f"landed by {t:.1f} s: {l}")
    s = json.load(open(f"{out}/f{f}/summary.json"))
    tw = s["run"].get("fidelity", {}).get("two_way")
    if tw:
        wt = s["wall_time"]
        print(f"        two-way: {tw['fluid_steps']} fluid steps on {tw['grid_cells']} cells, fluid "
              f"{wt['fluid_s']:.2f} s, DEM {wt['dem_s']:.2f} s, one-way companion {wt['one_way_companion_s']:.2f} s")
def fit(ys):
    xs = [math.log(r[0]) for r in rows]; ys = [math.log(max(y, 1e-9)) for y in ys]
    mx = sum(xs) / 3; my = sum(ys) / 3
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
print(f"fitted exponent b (cost ~ N^b): wall time {fit([r[1] for r in rows]):.2f}, "
      f"contact particle-steps {fit([r[2] for r in rows]):.2f}, all particle-steps {fit([r[3] for r in rows]):.2f} "
      f"(baseline: linear, b = 1)")
(n1, w1), (n2, w2) = (rows[1][0], rows[1][1]), (rows[2][0], rows[2][1])
print(f"local exponent of the wall time between {n1} and {n2} stones: "
      f"{math.log(w2 / w1) / math.log(n2 / n1):.2f}")
PY
