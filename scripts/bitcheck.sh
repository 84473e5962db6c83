#!/usr/bin/env bash
# Runs a few short cases and keeps their CSV outputs, so that two builds can be compared to the bit:
#   scripts/bitcheck.sh BUILD OUT   then   diff -r OUT_a OUT_b
# The 2D solitary case (falling block, damping phase + 0.3 s) on 1 and 2 threads, the same with
# Wendland C2 and delta-SPH, and the traditional house (3D, mesh, outflow, monitors) to 0.6 s.
set -euo pipefail
BUILD=${1:?build dir}; OUT=${2:?output dir}
cd "$(dirname "$0")/.."
BIN=$BUILD/tools
mkdir -p "$OUT"
keep() {  # the CSV series of a run, flattened into OUT/NAME.*
  local run=$1 name=$2
  cp "$run/energy.csv" "$OUT/$name.energy.csv"
  [ -f "$run/bodies.csv" ] && cp "$run/bodies.csv" "$OUT/$name.bodies.csv"
  if [ -d "$run/monitors" ]; then for f in "$run"/monitors/*.csv; do cp "$f" "$OUT/$name.$(basename "$f")"; done; fi
  grep -v "^sphrun \|wall\|threads\|free in\|particle-steps\|bench:\|time per phase" "$run/run.log" > "$OUT/$name.log" || true
}
T=$(mktemp -d)
"$BIN/sphgeom" pipelines/solitary/solitary.toml -o "$T/sol.h5" > /dev/null
"$BIN/sphrun" "$T/sol.h5" -o "$T/sol1" -t 1 -q --set time.end=0.3 --set output.interval=0.05
keep "$T/sol1" "solitary_t1"
# two threads (passive waiting: on a busy machine spinning barriers stall)
OMP_WAIT_POLICY=passive "$BIN/sphrun" "$T/sol.h5" -o "$T/sol2" -t 2 -q --set time.end=0.1 --set output.interval=0.05
keep "$T/sol2" "solitary_t2"
"$BIN/sphrun" "$T/sol.h5" -o "$T/solw" -t 1 -q --set time.end=0.1 --set physics.kernel=\"wendland_c2\" --set physics.delta=0.1
keep "$T/solw" "solitary_wendland_delta"
"$BIN/sphgeom" pipelines/houses/houses.toml -o "$T/house.h5" --set mesh.file=\"../../meshes/house_traditional.obj\" > /dev/null
"$BIN/sphrun" "$T/house.h5" -o "$T/house" -t 1 -q --set time.end=0.4
keep "$T/house" "house"
rm -rf "$T"
echo "bitcheck: $(ls "$OUT" | wc -l) files in $OUT"
