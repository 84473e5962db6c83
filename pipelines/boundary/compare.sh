#!/usr/bin/env bash
# The two boundary models side by side (README.md): still water, the dam break, the 2D solitary
# wave at three resolutions and the flood wave on the column, each with physics.boundary =
# repulsive (the paper's eq. 6) and dummy (Adami et al. 2012). Writes OUT/table.md.
#   bash pipelines/boundary/compare.sh BUILD OUT [REF]
set -euo pipefail
BUILD=${1:?build dir}; OUT=${2:?output dir}; REF=${3:-../shared/reference/yeh-petroff}
cd "$(dirname "$0")/../.."
BIN=$BUILD/tools
mkdir -p "$OUT"
T="$OUT/table.md"
echo "| case | quantity | repulsive | dummy | reference |" > "$T"
echo "|---|---|---|---|---|" >> "$T"
mean_sd() { awk -F, -v c="$2" -v t0="$3" 'NR>1 && $1>=t0 && $c!="nan" {n++; s+=$c; ss+=$c*$c} END {m=s/n; printf "%.1f (sd %.1f)", m, sqrt(ss/n-m*m)}' "$1"; }
run() {  # NAME CASE MODEL [sphgeom --set ...]; a run that stops is reported in the table, not fatal
  local name=$1 case=$2 m=$3; shift 3
  "$BIN/sphgeom" "$case" -o "$OUT/$name.$m.h5" --set physics.boundary=\""$m"\" "$@" > "$OUT/$name.$m.sphgeom.txt"
  "$BIN/sphrun" "$OUT/$name.$m.h5" -o "$OUT/$name.$m" -q -t 1 || echo "$name $m: sphrun exit $?" >> "$OUT/failed.txt"
}
for m in repulsive dummy; do
  run still pipelines/boundary/still2d_gauged.toml $m
  # c = 40 m/s: the surge runs at 3 m/s and its run-up jet at 7 m/s; at the paper's 20 m/s the
  # dummy walls let a particle of that jet into the far wall (density +30 %, stopped at 0.48 s)
  run dambreak pipelines/boundary/dambreak2d_gauged.toml $m --set physics.c=40
  for h in 0.02 0.015 0.01; do run solitary_h$h pipelines/solitary/solitary.toml $m --set resolution.h=$h; done
  run flood pipelines/floodwave/floodwave.toml $m --set resolution.h=0.02 --set 'fluid[1].max=[1.6, 0.61, 0.02]'
done
row() { echo "| $1 | $2 | $3 | $4 | $5 |" >> "$T"; }
bed_ratio() {  # mean bed force after t = 0.5 over g x the fluid mass sphgeom reports
  local m; m=$(grep -o 'fluid mass [0-9.e+]*' "$2" | head -1 | cut -d' ' -f3)
  awk -F, -v m="$m" 'NR>1 && $1>=0.5 {n++; s+=$3} END {printf "%.4f", -s/n/(9.8*m)}' "$1"
}
row still "bed force / weight" "$(bed_ratio "$OUT/still.repulsive/monitors/f_bed.csv" "$OUT/still.repulsive.sphgeom.txt")" \
  "$(bed_ratio "$OUT/still.dummy/monitors/f_bed.csv" "$OUT/still.dummy.sphgeom.txt")" "1"
row still "largest speed after damping (% of sqrt(g d))" \
  "$(awk -F, 'NR>1 && $5>m {m=$5} END {printf "%.3f", 100*m/sqrt(9.8*0.21)}' "$OUT/still.repulsive/energy.csv")" \
  "$(awk -F, 'NR>1 && $5>m {m=$5} END {printf "%.3f", 100*m/sqrt(9.8*0.21)}' "$OUT/still.dummy/energy.csv")" "1 % (foundation issue)"
row still "damping phase (s of simulated time)" "$(grep -o 'damping phase: [0-9.]* s' "$OUT/still.repulsive/run.log" | grep -o '[0-9.]* s')" \
  "$(grep -o 'damping phase: [0-9.]* s' "$OUT/still.dummy/run.log" | grep -o '[0-9.]* s')" ""
row still "bed pressure at x = 0.2 (Pa)" "$(mean_sd "$OUT/still.repulsive/monitors/p_bed.csv" 2 0.5)" "$(mean_sd "$OUT/still.dummy/monitors/p_bed.csv" 2 0.5)" "rho g d = 2058"
for m in repulsive dummy; do
  "$BIN/sphpost" front "$OUT/dambreak.$m" -o "$OUT/front.$m.csv" --width 0.1 > /dev/null
  for h in 0.02 0.015 0.01; do
    "$BIN/sphpost" wave "$OUT/solitary_h$h.$m" -o "$OUT/wave_h$h.$m.csv" 2>&1 | tail -1 | grep -o "A/d = [0-9.]*" | cut -d' ' -f3 > "$OUT/ad_h$h.$m.txt"
  done
  mkdir -p "$OUT/flood_cmp.$m"
  bash pipelines/floodwave/compare.sh "$OUT/flood.$m" "$REF" "$OUT/flood_cmp.$m" > "$OUT/flood_cmp.$m/summary.txt" 2>&1 || true
done
front_at() { awk -F, -v T="$2" 'NR>1 && $2>=T {printf "%.3f", $3; exit}' "$1"; }
row "dam break" "front Z at T = 1.5 / 2.3" "$(front_at "$OUT/front.repulsive.csv" 1.5) / $(front_at "$OUT/front.repulsive.csv" 2.3)" \
  "$(front_at "$OUT/front.dummy.csv" 1.5) / $(front_at "$OUT/front.dummy.csv" 2.3)" "1.89 / 2.62 (Koshizuka & Oka)"
row "dam break" "energy rise (stability guard)" "$(grep -o 'largest rise [^=]*= [^ ]* %' "$OUT/dambreak.repulsive/run.log" | grep -o '[-+0-9.]* %$')" \
  "$(grep -o 'largest rise [^=]*= [^ ]* %' "$OUT/dambreak.dummy/run.log" | grep -o '[-+0-9.]* %$')" "limit 5 %"
for h in 0.02 0.015 0.01; do
  row "solitary 2D" "A/d, h = $h" "$(cat "$OUT/ad_h$h.repulsive.txt")" "$(cat "$OUT/ad_h$h.dummy.txt")" "0.48 (paper), 0.429 (eq. 12)"
done
peak() { awk '$1=="force_N" && $3 ~ /anuga/ {print $5}' "$1"; }
vrms() { awk '$1=="vx_m_s" && $2 ~ /^paper/ {print $5 " m/s peak, RMS error " $9}' "$1"; }
wall() { grep -o 'wall [0-9.]* s,' "$1" | head -1 | grep -o '[0-9.]* s'; }
row "flood, h = 0.02" "column force peak (N)" "$(peak "$OUT/flood_cmp.repulsive/summary.txt")" "$(peak "$OUT/flood_cmp.dummy/summary.txt")" "29.7 (data)"
row "flood, h = 0.02" "velocity at the paper's probe" "$(vrms "$OUT/flood_cmp.repulsive/summary.txt")" "$(vrms "$OUT/flood_cmp.dummy/summary.txt")" "1.99 m/s peak"
row "flood, h = 0.02" "wall time, 1 thread" "$(wall "$OUT/flood.repulsive/run.log")" "$(wall "$OUT/flood.dummy/run.log")" ""
[ -f "$OUT/failed.txt" ] && { echo; echo "Runs that stopped:"; cat "$OUT/failed.txt"; } >> "$T"
cat "$T"
