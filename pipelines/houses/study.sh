#!/usr/bin/env bash
# The convergence study of the house loads (issue 21; houses.mk `houses-study`): each design at each
# 3D h of the list, nested from one 2D wave (houses.mk WAVE=2d), with MEMBERS runs per (h, design)
# whose time steps differ by a relative 1e-3 (time.cfl = 0.25 (1 + k 1e-3)): the 1e-8 of ensemble.sh
# has no time to grow in a run that meets the house 0.15 s after it starts (two such members agreed
# to 4 digits at h = 0.015 where another step sequence moved the front wall's peak 6 %). One thread per run,
# JOBS side by side; a run whose run.log ends with "done:" is kept, so the study resumes.
# Usage: study.sh OUT_DIR BIN_DIR "designs" "h list" MEMBERS JOBS -- SPHGEOM_SETS...
#   h list: 3D h values, each optionally with its own number of members (0.005:1)
#   SPHGEOM_SETS: the --set arguments of the nesting and the domain (houses.mk passes them), without
#   resolution.h and mesh.file, which this script adds per run.
# Writes OUT_DIR/study.csv: one row per run, h3_m, design, member, cpu_s, particles, inset (the
# house's [mesh] inset among the sets, 0 without one) and per part
# (front_wall Fx, roof Fz) the peak of a 0.1 s moving average, the impulse over the record and the
# 0.02 s peak; then study_summary.sh OUT_DIR/study.csv > OUT_DIR/study.md.
set -euo pipefail
OUT=$1; BIN=$2; DESIGNS=$3; HS=$4; M=$5; JOBS=$6
shift 6
[ "${1:-}" = "--" ] && shift
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mkdir -p "$OUT"
printf '%s\n' "$@" > "$OUT/sets.txt"
inset=$(sed -n 's/^mesh\(\[0\]\)\{0,1\}\.inset=//p' "$OUT/sets.txt" | tail -1)
inset=${inset:-0}
# the cases, one per (h, design), built here one after the other (sphgeom is quick)
members() { case $1 in *:*) echo "${1#*:}" ;; *) echo "$M" ;; esac; }
for hm in $HS; do
  h=${hm%%:*}
  for d in $DESIGNS; do
    c="$OUT/h$h/$d"
    [ -f "$c/case.h5" ] && continue
    mkdir -p "$c"
    "$BIN/sphgeom" "$root/pipelines/houses/houses.toml" -o "$c/case.h5" --set "mesh.file=\"$root/meshes/house_$d.obj\"" \
      --set "resolution.h=$h" "$@" > "$c/sphgeom.txt" 2> "$c/sphgeom.err" || { cat "$c/sphgeom.err" >&2; exit 2; }
  done
done
# the runs, the most expensive first so that the cheap ones fill the cores at the end
run_one='out=$0; bin=$1; h=$2; d=$3; k=$4
  r="$out/h$h/$d/run_$k"
  grep -qs "^done:" "$r/run.log" && exit 0
  rm -rf "$r"
  cfl=$(awk -v k="$k" "BEGIN { printf \"%.12f\", 0.25 * (1 + k * 1e-3) }")
  /usr/bin/time -f "%U" -o "$out/h$h/$d/cpu_$k.txt" "$bin/sphrun" "$out/h$h/$d/case.h5" -o "$r" -q -t 1 \
    --set time.cfl="$cfl" --set output.interval=1 > /dev/null 2>&1 || { echo "study.sh: run h = $h $d $k failed ($r/run.log)" >&2; exit 255; }
  rm -rf "$r/checkpoints"
  echo "study: h = $h $d member $k done ($(tail -1 "$out/h$h/$d/cpu_$k.txt") s of CPU)"'
for hm in $(printf '%s\n' $HS | sort -g); do
  h=${hm%%:*}
  for k in $(seq 0 $(($(members "$hm") - 1))); do for d in $DESIGNS; do echo "$h $d $k"; done; done
done | xargs -P "$JOBS" -n 3 sh -c "$run_one" "$OUT" "$BIN"
echo "h3_m,design,member,cpu_s,particles,inset,front_p10_N,front_impulse_Ns,front_p02_N,roof_p10_N,roof_impulse_Ns,roof_p02_N" > "$OUT/study.csv"
for hm in $HS; do
  h=${hm%%:*}
  for d in $DESIGNS; do
    n=$(awk '/^estimate:/ { print $3 }' "$OUT/h$h/$d/sphgeom.txt")
    for k in $(seq 0 $(($(members "$hm") - 1))); do
      m="$OUT/h$h/$d/run_$k/monitors"
      row="$h,$d,$k,$(tail -1 "$OUT/h$h/$d/cpu_$k.txt"),$n,$inset"
      for part in front_wall:2 roof:4; do
        row="$row,$(bash "$here/part_loads.sh" "$m/${part%%:*}.csv" "${part##*:}" | tr ' ' ',')"
      done
      echo "$row" >> "$OUT/study.csv"
    done
  done
done
bash "$here/study_summary.sh" "$OUT/study.csv" > "$OUT/study.md"
cat "$OUT/study.md"
