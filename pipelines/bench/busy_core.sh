#!/usr/bin/env bash
# A run beside a busy process on one core (a shell busy loop, started and killed here): the
# speed of sphrun's default thread count (chosen by timing, solver/thread_chooser.hpp) against
# -t 1 and -t 2, alternated:
#   busy_core.sh BIN CASE.h5 OUTDIR REPEAT [sphrun options...]
# writes OUTDIR/busy.csv (mode, run, then perf.csv's columns) and prints the medians of the
# particle-steps/s and their ratio to -t 1, and the choice the default runs logged. Never fails
# on a timing.
set -euo pipefail
BIN=$1 CASE=$2 OUT=$3 REPEAT=$4
shift 4
mkdir -p "$OUT"
nice -n 0 sh -c 'while :; do :; done' &
busy=$!
trap 'kill "$busy" 2> /dev/null || true' EXIT
echo "busy loop (pid $busy) beside the runs; $(uptime)"
echo "mode,run,threads,particles,fluid_particles,neighbours_per_particle,steps,wall_s,particle_steps_per_s,pair_interactions_per_s,neighbour_s,forces_s,integration_s,output_s,other_s,peak_rss_MB,bytes_per_particle" > "$OUT/busy.csv"
: > "$OUT/busy_choices.txt"
for k in $(seq "$REPEAT"); do
  for mode in default 1 2; do
    opt=()
    [ "$mode" != default ] && opt=(-t "$mode")
    env -u OMP_NUM_THREADS "$BIN/sphrun" "$CASE" -o "$OUT/run_busy" -q "${opt[@]}" "$@"
    echo "$mode,$k,$(tail -1 "$OUT/run_busy/perf.csv")" >> "$OUT/busy.csv"
    [ "$mode" = default ] && grep "% of the steps" "$OUT/run_busy/run.log" >> "$OUT/busy_choices.txt" || true
  done
done
kill "$busy" 2> /dev/null || true
awk -F, 'function median(a, n,  i, j, t) {
    for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
    return n % 2 ? a[(n + 1) / 2] : 0.5 * (a[n / 2] + a[n / 2 + 1]) }
  NR > 1 { n[$1]++; ps[$1, n[$1]] = $9 }
  END {
    for (m in n) { for (i = 1; i <= n[m]; i++) a[i] = ps[m, i]; med[m] = median(a, n[m]) }
    printf "%-14s %5s %16s %10s\n", "threads", "runs", "particle-steps/s", "vs -t 1"
    split("default 1 2", order, " ")
    for (q = 1; q <= 3; q++) { m = order[q]; if (!(m in n)) continue
      printf "%-14s %5d %16.4g %10.2f\n", (m == "default" ? "default" : "-t " m), n[m], med[m], med[m] / med["1"] }
  }' "$OUT/busy.csv"
echo "default runs' choice (run.log):"
sed 's/^/  /' "$OUT/busy_choices.txt"
rm -rf "$OUT/run_busy"
