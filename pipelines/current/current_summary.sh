#!/bin/bash
# The steady current's figures (current.mk): per run, the water level at each gauge and the
# velocity at each probe averaged over t = T0..T1 (with their standard deviation), against the
# level at t = 0 (the water at rest after the damping phase) and the inflow's U; then run.log's
# mass ledger and stability-guard lines.
# Usage: current_summary.sh U T0 T1 RUN_DIR...
set -euo pipefail
U=$1 T0=$2 T1=$3
shift 3
echo "Steady current, U = $U m/s; means over t = $T0-$T1 s (sd: the standard deviation of the samples)"
echo
echo "| run | monitor | at t = 0 | mean | sd | mean / target - 1 |"
echo "|---|---|---|---|---|---|"
for run in "$@"; do
  name=$(basename "$(dirname "$run")")
  for f in "$run"/monitors/*.csv; do
    m=$(basename "$f" .csv)
    awk -F, -v m="$m" -v run="$name" -v U="$U" -v t0="$T0" -v t1="$T1" '
      NR == 2 { first = $2 }
      NR > 1 && $1 >= t0 && $1 <= t1 && $2 != "nan" { n++; s += $2; ss += $2 * $2 }
      END {
        if (n == 0) { printf "| %s | %s | %.4f | - | - | - |\n", run, m, first; exit }
        mean = s / n; sd = sqrt(ss / n - mean * mean > 0 ? ss / n - mean * mean : 0)
        target = (substr(m, 1, 1) == "u") ? U : first  # probes against U, gauges against the level at rest
        printf "| %s | %s (%s) | %.4f | %.4f | %.4f | %+.1f %% |\n", run, m,
               substr(m, 1, 1) == "u" ? "u, m/s" : "level, m", first, mean, sd, 100 * (mean / target - 1)
      }' "$f"
  done
done
echo
for run in "$@"; do
  echo "$(basename "$(dirname "$run")"):"
  grep -E "^(fluid mass|stability guard|damping phase)" "$run/run.log" | sed 's/^/    /'
done
