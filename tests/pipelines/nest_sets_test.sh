#!/usr/bin/env bash
# pipelines/houses/nest_sets.sh (houses.mk WAVE=2d): the --set arguments that nest a 2D run's frame
# into the 3D house scene. On a made-up 2D run: the frame of t = 0.55 s is named, the block starts
# where the 2D block is at 0.55 s but never below 2 h (where the 3D free block would stop), its
# table follows the 2D path from there with the same clamp (a block held there the whole time is
# fixed), the 3D end is 2.2 - 0.55 s; a run that has not reached 0.55 s is refused. With a cut
# (CUT_X), the fluid box and the end wall start there and the block is fixed, without particles;
# a cut outside the flume's deep part and slope is refused.
set -euo pipefail
src=$1
work=$2/test_scratch/pipelines/nest_sets
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work/run/frames"
: > "$work/run/frames/frame_000011.h5"
{ echo "time_s,body,pos_x,pos_y,vel_x,vel_y,force_x,force_y,stopped"
  awk 'BEGIN { for (i = 0; i <= 220; i++) { t = i * 0.005; z = 0.21 * exp(-3 * t); printf "%.6f,block,2,%.8f,0,0,0,0,0\n", t, z } }'
} > "$work/run/bodies.csv"
args=$(bash "$src/pipelines/houses/nest_sets.sh" "$work/run" 0.55 2.2 "$work/path.csv" 0.02 | tr '\n' ' ')
echo "$args"
z055=$(awk 'BEGIN { printf "%.8f", 0.21 * exp(-3 * 0.55) }')   # 0.0403: above 2 h = 0.04
[[ "$args" == *"fluid[0].frame=\"$work/run/frames/frame_000011.h5\""* ]] || fail "frame not named: $args"
[[ "$args" == *"time.end=1.65"* ]] || fail "end not 2.2 - 0.55: $args"
[[ "$args" == *"body[0].min=[2.0,0.0,$z055]"* ]] || fail "block not at the 2D block's z $z055: $args"
# the path: offsets from z(0.55), never below 2 h - z(0.55), decreasing to that clamp
awk -F, -v z0="$z055" 'NR > 1 { if ($2 > 1e-12 || $2 < 0.04 - z0 - 1e-9) bad = 1; last = $2 } END { if (bad || last > 0.04 - z0 + 1e-9) exit 1 }' \
  "$work/path.csv" || fail "path offsets out of [2 h - z0, 0]: $(head -3 "$work/path.csv") ... $(tail -1 "$work/path.csv")"
# a finer 3D h: the block's z at 0.55 s is kept as it is
args=$(bash "$src/pipelines/houses/nest_sets.sh" "$work/run" 0.55 2.2 "$work/path.csv" 0.01 | tr '\n' ' ')
[[ "$args" == *"body[0].min=[2.0,0.0,$z055]"* ]] || fail "h = 0.01: block not at $z055: $args"
# coarser: held at 2 h = 0.06
args=$(bash "$src/pipelines/houses/nest_sets.sh" "$work/run" 0.55 2.2 "$work/path.csv" 0.03 | tr '\n' ' ')
[[ "$args" == *"body[0].min=[2.0,0.0,0.06]"* ]] || fail "h = 0.03: block not held at 0.06: $args"
[[ "$args" == *'body[0].motion="fixed"'* && "$args" != *"table="* ]] || fail "h = 0.03: a held block is not fixed: $args"
[[ "$(bash "$src/pipelines/houses/nest_sets.sh" "$work/run" 0.55 2.2 "$work/path.csv" 0.02 | tr '\n' ' ')" == *'motion="table"'* ]] ||
  fail "h = 0.02: a moving block has no table"
if out=$(bash "$src/pipelines/houses/nest_sets.sh" "$work/run" 0.6 2.2 "$work/path.csv" 0.02 2>&1); then fail "t0 = 0.6 accepted"; fi
[[ "$out" == *"frame_000012.h5 missing"* ]] || fail "wrong message: $out"
# CUT_X: the flume from the cut on, its end wall a patch there, the block fixed and analytic upstream
: > "$work/run/frames/frame_000020.h5"
args=$(bash "$src/pipelines/houses/nest_sets.sh" "$work/run" 1.0 2.2 "$work/path.csv" 0.01 2.85 | tr '\n' ' ')
for want in 'fluid[0].min=[2.85,0,0]' 'fluid[0].max=[4.8,0.4,0.21]' 'wall[1].point=[2.85,0,0]' 'wall[1].type="patch"' \
    'body[0].motion="fixed"' 'body[0].representation="analytic"' 'time.end=1.2' "frame_000020.h5"; do
  [[ "$args" == *"$want"* ]] || fail "cut: $want missing: $args"
done
[[ "$args" != *"table="* && "$args" != *"body[0].min"* ]] || fail "cut: the block still moved or placed: $args"
if out=$(bash "$src/pipelines/houses/nest_sets.sh" "$work/run" 1.0 2.2 "$work/path.csv" 0.01 2.2 2>&1); then fail "CUT_X = 2.2 accepted"; fi
[[ "$out" == *"CUT_X = 2.2: must lie between"* ]] || fail "wrong message for CUT_X = 2.2: $out"
echo "ok"
