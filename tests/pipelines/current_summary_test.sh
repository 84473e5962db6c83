#!/bin/bash
# pipelines/current/current_summary.sh on a made-up run with known answers: a gauge whose level is
# 0.1 m at rest and 0.102 m over the window (+2.0 %), a probe at 0.19 m/s there (-5.0 % of U = 0.2),
# samples outside the window ignored, and run.log's ledger line passed through.
set -euo pipefail
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
run=$tmp/made_up/run
mkdir -p "$run/monitors"
awk -v g="$run/monitors/g10.csv" -v u="$run/monitors/u10.csv" 'BEGIN { print "time_s,eta_m" > g; print "time_s,vx_m_s,vy_m_s" > u;
  for (i = 0; i <= 400; i++) { t = i * 0.05; in_window = t >= 10;
    printf "%.2f,%.4f\n", t, t == 0 ? 0.1 : (in_window ? 0.102 + 0.001 * (i % 2 ? 1 : -1) : 0.5) >> g;
    printf "%.2f,%.4f,0\n", t, in_window ? 0.19 : 3.0 >> u } }'
echo "fluid mass: initial 1 + created by inflow 2 (20 particles) = present 1 + removed by outflow 2 (20 particles); unaccounted 0" > "$run/run.log"
out=$(bash "$src/pipelines/current/current_summary.sh" 0.2 10 20 "$run")
echo "$out" | grep -F "| made_up | g10 (level, m) | 0.1000 | 0.1020 | 0.0010 | +2.0 % |" > /dev/null || fail "gauge row: $out"
echo "$out" | grep -F "| made_up | u10 (u, m/s) | " | grep -F "| 0.1900 | 0.0000 | -5.0 % |" > /dev/null || fail "probe row: $out"
echo "$out" | grep -F "created by inflow 2 (20 particles)" > /dev/null || fail "ledger line: $out"
echo "ok"
