#!/usr/bin/env bash
# The sphgeom --set arguments that nest a 2D run of house2d.toml into the 3D scene of houses.toml
# (houses.mk, WAVE=2d): the fluid from the 2D run's frame at time T0 ([[fluid]] wave =
# "from_frame"), the block where the 2D block is then, moving down as the 2D block did after T0
# (motion = "table", written to OUT_CSV; "fixed" when it does not move), no damping phase (the frame's water is already settled and
# moving), and the 3D run's end at END - T0 (its t = 0 is the 2D run's T0). The block is held at
# least 2 H above the bed, where the 3D case's free block would stop (stop_gap = 2h): below it a
# lattice of the 3D spacing leaves fluid particles under the block that its descent would crush.
# With CUT_X, the 3D flume starts at x = CUT_X instead: the upstream end wall moved there (a patch
# as high as the flume, so that the block stays behind it), the fluid from CUT_X to the outflow, the
# block fixed and without particles. Where the 2D flow at T0 is nearly at rest the water behind
# the wave does not act on the house before the run ends (the cut is measured in
# pipelines/houses/README.md); OUT_CSV is not written.
# Usage: nest_sets.sh RUN2D T0 END OUT_CSV H [CUT_X]   (prints one argument per line)
set -euo pipefail
run=$1; t0=$2; end=$3; csv=$4; h=$5; cut=${6:-}
frames=$run/frames
f=$(awk -v t="$t0" 'BEGIN { printf "%06d", t / 0.05 + 0.5 }')   # house2d.toml writes a frame every 0.05 s
frame=$frames/frame_$f.h5
[ -f "$frame" ] || { echo "nest_sets.sh: $frame missing (the 2D run must reach t = $t0 s)" >&2; exit 2; }
t3=$(awk -v a="$end" -v b="$t0" 'BEGIN { print a - b }')
if [ -n "$cut" ]; then
  awk -v c="$cut" 'BEGIN { exit !(c > 2.3 && c < 3.9) }' ||
    { echo "nest_sets.sh: CUT_X = $cut: must lie between the block (x = 2.3 m) and the top of the slope (3.9 m)" >&2; exit 2; }
  printf '%s\n' --set 'damping.enabled=false' --set "time.end=$t3" \
    --set 'fluid[0].wave="from_frame"' --set "fluid[0].frame=\"$(realpath "$frame")\"" \
    --set "fluid[0].min=[$cut,0,0]" --set 'fluid[0].max=[4.8,0.4,0.21]' --set "wall[1].point=[$cut,0,0]" \
    --set 'wall[1].type="patch"' --set 'wall[1].edges=[[0,0.4,0],[0,0,0.6]]' --set 'wall[1].solid_behind=true' \
    --set 'body[0].motion="fixed"' --set 'body[0].representation="analytic"'
  exit 0
fi
# the block's lower corner z at T0 and its path after it (offsets from its T0 position)
zb=$(awk -F, -v t="$t0" -v h="$h" 'NR > 1 && $1 <= t + 1e-9 { z = $4 } END { print (z > 2 * h ? z : 2 * h) }' "$run/bodies.csv")
awk -F, -v t="$t0" -v h="$h" 'NR == 1 { print "t_s,offset_m" }
  NR > 1 && $1 >= t - 1e-3 { z = ($4 > 2 * h ? $4 : 2 * h); if (!s) { t1 = $1; z1 = z; s = 1 }
    if (n == 0 || $1 - lt >= 0.005) { printf "%.6f,%.9f\n", $1 - t1, z - z1; lt = $1; n++ } }' \
  "$run/bodies.csv" > "$csv"
[ "$(wc -l < "$csv")" -ge 2 ] || { echo "nest_sets.sh: no block position at t = $t0 s in $run/bodies.csv" >&2; exit 2; }
printf '%s\n' --set 'damping.enabled=false' --set "time.end=$t3" \
  --set 'fluid[0].wave="from_frame"' --set "fluid[0].frame=\"$(realpath "$frame")\"" \
  --set "body[0].min=[2.0,0.0,$zb]" --set "body[0].max=[2.3,0.4,$(awk -v z="$zb" 'BEGIN { print z + 0.4 }')]"
# a block that does not move past T0 (held at 2 h, or a 2D run that ends at T0) is fixed; else the table
if awk -F, 'NR > 2 && $2 + 0 != 0 { moved = 1 } END { exit !moved }' "$csv"; then
  printf '%s\n' --set 'body[0].motion="table"' --set 'body[0].axis="z"' --set "body[0].table=\"$(realpath "$csv")\""
else
  printf '%s\n' --set 'body[0].motion="fixed"'
fi
