#!/bin/bash
# The initial solitary-wave runs (results/wavemaker/init_<H/d>_<d/h>/): the wave's height at 0,
# 2.5, 5, 7.5 and 10 d of travel from the gauges (gauge_wave.awk, the still level from the gauge far
# ahead, x = 5.6 m, over t < 1 s), its celerity fitted to the crest times at 2.5-10 d, its shape
# against eq. (9), and the depression behind it (tail).
# Usage: initial_summary.sh WM_DIR d STEM... (STEM = <H/d>_<d/h>). Markdown on stdout.
set -euo pipefail
wm=$1; d=$2; shift 2
here=$(dirname "$0")
g=9.8
gauges="g00:2.0 g025:2.5 g05:3.0 g075:3.5 g10:4.0"  # pipelines/wavemaker/initial_solitary.toml, crest at x = 2 m at t = 0
echo "# A solitary wave from its theory ([[fluid]] wave = \"solitary\")"
echo
echo "2D flume, d = $d m, crest at x = 2 m at t = 0; A: the gauge's highest 0.03 s running mean above the still level"
echo "(the gauge at x = 5.6 m before the wave); shape: RMS of the record minus eq. (9) of the target H at the record's"
echo "crest time, over H; tail: the lowest surface after the crest, below the still level, over H."
echo
echo "| H/d | d/h | travel (d) | A/H | A / A(0) | width / eq. 9 | shape RMS / H | tail / H |"
echo "|---|---|---|---|---|---|---|---|"
summary=""
for s in "$@"; do
  hd=${s%_*}; n=${s#*_}; run=$wm/init_$s/run
  H=$(awk -v a="$hd" -v d="$d" 'BEGIN{print a * d}')
  lref=$(awk -F, 'NR > 1 && $2 != "nan" && $1 < 1.0 {s += $2; n++} END {printf "%.6f", s / n}' "$run/monitors/gref.csv")
  xs=""; A0=""
  for gx in $gauges; do
    name=${gx%%:*}; x=${gx#*:}
    read -r level A tc fw fwt rh ra tail < <(awk -v H="$H" -v d="$d" -v g=$g -v t_still=0 -v level_ref="$lref" -f "$here/gauge_wave.awk" "$run/monitors/$name.csv")
    [ -z "$A0" ] && A0=$A
    [ "$name" != g00 ] && xs="$xs $x $tc"
    awk -v hd="$hd" -v n="$n" -v x="$x" -v d="$d" -v A="$A" -v A0="$A0" -v H="$H" -v fw="$fw" -v fwt="$fwt" -v rh="$rh" -v tl="$tail" -v nm="$name" \
      'BEGIN{printf "| %s | %s | %g | %.3f | %.3f | %s | %s | %s |\n", hd, n, (x - 2.0) / d, A / H, A / A0, nm == "g00" ? "-" : sprintf("%.3f", fw / fwt), nm == "g00" ? "-" : sprintf("%.3f", rh), tl == "nan" ? "-" : sprintf("%.3f", tl)}'
  done
  fit=$(echo $xs | awk '{for (i = 1; i < NF; i += 2) {n++; x = $i; t = $(i + 1); sx += t; sy += x; sxx += t * t; sxy += x * t}} END {printf "%.4f", (n * sxy - sx * sy) / (n * sxx - sx * sx)}')
  c10=$(awk -v H="$H" -v d="$d" -v g=$g 'BEGIN{printf "%.4f", sqrt(g * (d + H))}')
  cost=$(grep -E '^done:' "$run/run.log" | sed 's/^done: //')
  np=$(grep -E '^bench:' "$run/run.log" | awk '{print $3}')
  summary="$summary| $hd | $n | $fit | $c10 | $(awk -v a="$fit" -v b="$c10" 'BEGIN{printf "%+.1f %%", 100 * (a / b - 1)}') | $lref | $np | $cost |
"
done
echo
echo "| H/d | d/h | celerity (m/s), fit over 2.5-10 d | eq. (10) | difference | still level (m) | particles | run |"
echo "|---|---|---|---|---|---|---|---|"
printf '%s' "$summary"
