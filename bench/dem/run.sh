#!/bin/bash
# Builds and runs bench_dem (DEM-A, DEM-B vs LAMMPS if `lmp` is installed; Debian: apt-get
# install -y lammps). Usage: bench/dem/run.sh [extra bench_dem options]
set -e
REPO=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${BUILD:-$REPO/build-bench-dem}
cmake -S "$REPO" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$BUILD" --target bench_dem -j1
"$BUILD/bench/dem/bench_dem" "$REPO/../shared/bench/peers/dem" "$@"
