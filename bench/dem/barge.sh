#!/bin/sh
# Wall time of samples/barge-300t.json (about 3 000 stones with DEM contacts) and its landing
# result per size class, against a named baseline (bench/dem/barge-baseline.json: the figures of
# an earlier build of the same scene and end time). Accuracy target: every class's mean drift
# within 2 % (and 0.05 m) of the baseline and its mean settling time within 2 %.
# The run is the one-way contact run (--set fluid.coupling=one_way): under the default coupling
# "auto" the sample is a two-way run now, and every baseline below was taken one-way.
# Usage: bench/dem/barge.sh [BUILD_DIR] [END_TIME|auto] [--save NAME]
#   END_TIME shortens the run (--set time.end=...); the baseline must have the same end time.
#   --save NAME writes this run as the baseline NAME (into bench/dem/barge-baseline.json).
set -eu
build=${1:-build}
end=${2:-auto}
save=""
[ "${3:-}" = "--save" ] && save=${4:?name}
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${TMPDIR:-/tmp}/riprap-bench-barge
rm -rf "$out"
echo "ran: $build/app/riprap run samples/barge-300t.json --set time.end=$end --set fluid.coupling=one_way (no vtk/hdf5/report), threads ${OMP_NUM_THREADS:-default}"
t0=$(date +%s.%N)
"$build/app/riprap" run "$root/samples/barge-300t.json" -o "$out" -q --set time.end="$end" \
  --set fluid.coupling=one_way \
  --set output.vtk=false --set output.hdf5=false --set output.report=false
t1=$(date +%s.%N)
python3 - "$out" "$t0" "$t1" "$end" "$root/bench/dem/barge-baseline.json" "$save" <<'PY'
import json, os, sys, statistics as st
out, t0, t1, end, base_file, save = sys.argv[1:7]
wall = float(t1) - float(t0)
s = json.load(open(f"{out}/summary.json"))
ts = s["run"]["time_stepping"]
classes = {}
for x in s["stones"]:
    if x.get("drift_x") is None: continue
    c = classes.setdefault(str(x["class"]), {"n": 0, "drift": [], "settle": []})
    c["n"] += 1; c["drift"].append(x["drift_x"]); c["settle"].append(x["settling_time"])
res = {"end": end, "wall_s": round(wall, 2), "stones": s["run"]["stones"],
       "landed": s["run"]["landed"], "exited": s["run"]["exited"],
       "simulated_time": s["run"]["simulated_time"],
       "contact_substeps": ts["contact_substeps"], "contact_particle_steps": ts["contact_particle_steps"],
       "free_flight_substeps": ts["free_flight_substeps"], "max_contact_mode": ts["max_contact_mode"],
       "fell_asleep": ts["sleep"]["fell_asleep"], "woken": ts["sleep"]["woken"],
       "classes": {k: {"n": v["n"], "drift_mean": round(st.mean(v["drift"]), 4),
                       "settling_mean": round(st.mean(v["settle"]), 4)} for k, v in sorted(classes.items())}}
print(f"wall {wall:.1f} s for {res['simulated_time']:.2f} s simulated; {res['stones']} stones, "
      f"{res['landed']} landed, {res['exited']} exited")
print(f"contact substeps {res['contact_substeps']}, contact particle-steps {res['contact_particle_steps']}, "
      f"free-flight steps {res['free_flight_substeps']}, most in contact mode {res['max_contact_mode']}, "
      f"sleeps {res['fell_asleep']}, wakes {res['woken']}")
base = json.load(open(base_file)) if os.path.exists(base_file) else {}
ref = None
for name, b in base.items():
    if b.get("kind") == "scaling": continue  # bench/dem/scaling.sh's table, not a barge run
    if b["end"] == end and name != save:
        ref = (name, b)
if ref:
    name, b = ref
    print(f"baseline '{name}': wall {b['wall_s']:.1f} s -> ratio {b['wall_s'] / wall:.2f}x faster "
          f"(contact particle-steps {b['contact_particle_steps'] / max(res['contact_particle_steps'], 1):.2f}x fewer)")
    worst = 0.0
    for k, c in res["classes"].items():
        r = b["classes"].get(k)
        if not r: continue
        dd = c["drift_mean"] - r["drift_mean"]
        rel = abs(dd) / max(abs(r["drift_mean"]), 1e-9)
        rs = (c["settling_mean"] - r["settling_mean"]) / r["settling_mean"]
        ok = (rel <= 0.02 or abs(dd) <= 0.05) and abs(rs) <= 0.02
        worst = max(worst, rel)
        print(f"  class {k}: {c['n']} stones, drift {c['drift_mean']:.3f} m (baseline {r['drift_mean']:.3f}, "
              f"{100 * rel:.2f} %), settling {c['settling_mean']:.3f} s ({100 * rs:+.2f} %) "
              f"{'within' if ok else 'OUTSIDE'} target")
else:
    print("no baseline with this end time; per class:")
    for k, c in res["classes"].items():
        print(f"  class {k}: {c['n']} stones, drift {c['drift_mean']:.3f} m, settling {c['settling_mean']:.3f} s")
if save:
    base[save] = res
    json.dump(base, open(base_file, "w"), indent=1)
    print(f"saved as baseline '{save}' in {base_file}")
PY
