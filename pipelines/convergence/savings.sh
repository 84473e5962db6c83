#!/usr/bin/env bash
# What modelling only what a scene requires saves on the paper's cases (issue 8, item 5):
# particles (sphgeom) and wall time per step (a short sphrun, 1 thread, no damping phase) of
#   - the house case as shortened by the paper (tank from x = 2 m, pipelines/houses/houses.toml)
#     against the same scene in a flume from x = 0 (water behind the block), and that flume
#     cropped back by sphgeom ([domain] crop_min x = 1.99 m; its end wall stays at x = 0, so sphgeom
#     notes that the cut is open: the run would need a wall there, as houses.toml has);
#   - analytic walls against the same walls as boundary particles (solitary 2D; house flume);
#   - the solitary case in 2D against 3D (laterally uniform, pipelines/convergence/solitary3d.toml).
# Usage: savings.sh OUT_DIR BIN_DIR H   (writes OUT_DIR/savings.csv and OUT_DIR/savings.md)
set -euo pipefail
out=$1; BIN=$2; H=${3:-0.02}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out/savings"
HO=pipelines/houses/houses.toml; SO=pipelines/solitary/solitary.toml
full=(--set 'fluid[0].min=[0, 0, 0]' --set 'wall[1].point=[0, 0, 0]' --set 'domain.min=[-0.1, -0.1, -0.1]')
particles_house=(--set 'wall[0].type="patch"' --set 'wall[0].representation="particles"' --set 'wall[0].point=[2.0, 0, 0]' --set 'wall[0].edges=[[0.9, 0, 0], [0, 0.4, 0]]'
  --set 'wall[1].type="patch"' --set 'wall[1].representation="particles"' --set 'wall[1].point=[2.0, 0, 0]' --set 'wall[1].edges=[[0, 0.4, 0], [0, 0, 0.7]]'
  --set 'wall[2].type="patch"' --set 'wall[2].representation="particles"' --set 'wall[2].point=[2.0, 0, 0]' --set 'wall[2].edges=[[3.0, 0, 0], [0, 0, 0.7]]'
  --set 'wall[3].type="patch"' --set 'wall[3].representation="particles"' --set 'wall[3].point=[2.0, 0.4, 0]' --set 'wall[3].edges=[[3.0, 0, 0], [0, 0, 0.7]]'
  --set 'wall[4].representation="particles"' --set 'wall[5].representation="particles"')
particles_sol=(--set 'wall[0].type="patch"' --set 'wall[0].representation="particles"' --set 'wall[0].edges=[[3.0, 0]]'
  --set 'wall[1].type="patch"' --set 'wall[1].representation="particles"' --set 'wall[1].edges=[[0, 1.0]]'
  --set 'wall[2].type="patch"' --set 'wall[2].representation="particles"' --set 'wall[2].edges=[[0, 1.0]]')

echo "scenario,case,fluid,boundary,particles,steps,wall_s,s_per_step" > "$out/savings.csv"
measure() {  # name toml sets...
  local name=$1 toml=$2; shift 2
  local d=$out/savings/$name
  mkdir -p "$d"
  "$BIN/sphgeom" "$toml" -o "$d/case.h5" --set "resolution.h=$H" "$@" > "$d/sphgeom.txt"
  read -r fl bd < <(awk '/^total:/ { print $2, $4 }' "$d/sphgeom.txt")
  OMP_NUM_THREADS=1 "$BIN/sphrun" "$d/case.h5" -o "$d/run" -q -t 1 --set time.end=0.1 --set damping.enabled=false \
    --set output.interval=1 || true
  read -r steps wall < <(awk '/^done:/ { print $2, $(NF - 3) }' "$d/run/run.log")
  rm -rf "$d/run/frames"
  awk -v n="$name" -v c="$(basename "$toml")" -v f="$fl" -v b="$bd" -v s="$steps" -v w="$wall" \
    'BEGIN { printf "%s,%s,%s,%s,%d,%s,%s,%.4g\n", n, c, f, b, f + b, s, w, w / s }' >> "$out/savings.csv"
}
measure house_shortened "$HO"
measure house_full_flume "$HO" "${full[@]}"
measure house_full_flume_cropped "$HO" "${full[@]}" --set 'domain.crop_min=[1.99, -0.1, -0.1]' --set 'domain.crop_max=[5.0, 0.5, 1.2]'
measure house_wall_particles "$HO" "${particles_house[@]}"
measure sol2d_analytic "$SO"
measure sol2d_wall_particles "$SO" "${particles_sol[@]}"
measure sol3d_analytic "$here/solitary3d.toml"

{
  echo "# Modelling only what a scene requires: savings (h = $H m)"
  echo
  echo "Particles from sphgeom; wall time per step from sphrun on 1 thread over 0.1 s without the damping phase."
  echo
  echo "| scenario | fluid | boundary | particles | s per step | particles / reference | time / reference |"
  echo "|---|---|---|---|---|---|---|"
  awk -F, 'NR > 1 { n[$1] = $5; t[$1] = $8; row[NR] = $0 }
    END { ref["house_shortened"] = "house_shortened"; ref["house_full_flume"] = "house_shortened"
      ref["house_full_flume_cropped"] = "house_shortened"; ref["house_wall_particles"] = "house_shortened"
      ref["sol2d_analytic"] = "sol2d_analytic"; ref["sol2d_wall_particles"] = "sol2d_analytic"; ref["sol3d_analytic"] = "sol2d_analytic"
      for (i = 2; i <= NR; i++) { split(row[i], x, ","); r = ref[x[1]]
        printf "| %s | %s | %s | %s | %.4g | %.2f | %.2f |\n", x[1], x[3], x[4], x[5], x[8], x[5] / n[r], x[8] / t[r] } }' "$out/savings.csv"
  echo
  echo "sphgeom on the cropped flume:"
  echo
  grep -hE '^(crop|note)' "$out/savings/house_full_flume_cropped/sphgeom.txt" | sed 's/^/    /'
  echo
  echo "The time per step of the cropped flume is that of a run with the cut open (the water runs out there);"
  echo "houses.toml closes it with its end wall at x = 2 m, which chops the fluid behind it the same way."
} > "$out/savings.md"
cat "$out/savings.md"
