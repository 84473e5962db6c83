#!/usr/bin/env bash
# Scatter of the house peak forces under perturbations at the level of floating-point round-off.
# The solitary wave comes from the falling block, whose motion is driven by the fluid force of
# eq. (8), a sum over thousands of particles: changing only the order of that sum (two solver
# versions) moved the quick-resolution traditional front-wall peak from 15.4 N to 19.1 N. So a
# single run's peak is one sample. This runs each design N times with the CFL factor changed in
# its 9th digit (time.cfl = 0.25 (1 + k 1e-8)), which perturbs every step by a relative 1e-8,
# and reports per design and part the mean, standard deviation, min and max of the peaks (0.02 s
# moving average, as report.md) over those runs and the houses target's own run (k = 0), and the
# ratio of each design's mean to the traditional design's. A run whose run.log ends with its
# "done:" line is kept (delete RESULTS_DIR/ensemble to redo them).
# Usage: ensemble.sh RESULTS_DIR BIN_DIR "traditional original modified" N JOBS
# (RESULTS_DIR/<design>/case.h5 from the houses target). Writes RESULTS_DIR/ensemble/.
set -euo pipefail
HO=$1; BIN=$2; DESIGNS=$3; N=$4; JOBS=${5:-2}
here=$(dirname "$0")
EN="$HO/ensemble"
mkdir -p "$EN"
for d in $DESIGNS; do
  test -f "$HO/$d/case.h5" || { echo "ensemble.sh: $HO/$d/case.h5 missing (run the houses target first)" >&2; exit 2; }
done
# one run: ho bin design k (JOBS of them side by side, one thread each)
run_one='ho=$0; bin=$1; d=$2; k=$3
  cfl=$(awk -v k="$k" "BEGIN { printf \"%.12f\", 0.25 * (1 + k * 1e-8) }")
  grep -qs "^done:" "$ho/ensemble/$d/run_$k/run.log" && exit 0
  rm -rf "$ho/ensemble/$d/run_$k"
  "$bin/sphrun" "$ho/$d/case.h5" -o "$ho/ensemble/$d/run_$k" -q -t 1 --set time.cfl="$cfl" \
    --set output.interval=1 > /dev/null || { echo "ensemble.sh: run $d $k failed" >&2; exit 255; }
  echo "ensemble: $d run $k done (time.cfl = $cfl)"'
for d in $DESIGNS; do for k in $(seq "$N"); do echo "$d $k"; done; done |
  xargs -P "$JOBS" -n 2 sh -c "$run_one" "$HO" "$BIN"
echo "design,run,part,peak_N,time_s" > "$EN/peaks.csv"
for d in $DESIGNS; do
  for k in $(seq 0 "$N"); do
    r="$EN/$d/run_$k/monitors"
    [ "$k" = 0 ] && r="$HO/$d/run/monitors"
    test -f "$r/front_wall.csv" || { echo "ensemble.sh: run $d $k missing" >&2; exit 1; }
    for part in front_wall:2 roof:4 house:2; do
      name=${part%%:*}; col=${part##*:}
      read -r peak t _ < <(awk -F, -v c="$col" -v w=0.02 -f "$here/force_peak.awk" "$r/$name.csv")
      echo "$d,$k,$name,$peak,$t" >> "$EN/peaks.csv"
    done
  done
done
awk -F, -v designs="$DESIGNS" 'NR > 1 { k = $1 SUBSEP $3; n[k]++; s[k] += $4; q[k] += $4 * $4;
    if (!(k in lo) || $4 < lo[k]) lo[k] = $4; if (!(k in hi) || $4 > hi[k]) hi[k] = $4 }
  END {
    nd = split(designs, D, " ")
    print "# House peak forces: scatter under round-off-level perturbations\n"
    printf "%d runs per design: the houses target'"'"'s own and time.cfl = 0.25 (1 + k 1e-8), k = 1..%d; peaks of a 0.02 s moving average.\n\n", n[D[1] SUBSEP "front_wall"], n[D[1] SUBSEP "front_wall"] - 1
    print "| design | part | mean (N) | std (N) | min (N) | max (N) | mean / traditional mean |"
    print "|---|---|---|---|---|---|---|"
    split("front_wall roof house", parts, " ")
    for (p = 1; p <= 3; p++) for (i = 1; i <= nd; i++) {
      k = D[i] SUBSEP parts[p]; m = s[k] / n[k]; sd = sqrt(q[k] / n[k] - m * m > 0 ? q[k] / n[k] - m * m : 0)
      r = s[D[1] SUBSEP parts[p]] / n[D[1] SUBSEP parts[p]]
      printf "| %s | %s | %.2f | %.2f | %.2f | %.2f | %.2f |\n", D[i], parts[p], m, sd, lo[k], hi[k], m / r
    }
  }' "$EN/peaks.csv" > "$EN/ensemble.md"
cat "$EN/ensemble.md"
