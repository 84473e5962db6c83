#!/bin/bash
# The piston regular-wave runs (results/wavemaker/reg_<absorber|wall>/): incident wave height and
# reflection coefficient by the two-gauge method (two_gauge.awk) on four gauge pairs 0.3 m apart
# (a quarter wavelength) and two near the paddle (0.3-0.6, 0.6-0.9 m), over t = T1-T2, against the target height of the case.
# Usage: regular_summary.sh WM_DIR H T d T1 T2 RUN... (RUN = absorber, wall: the piston; flap: the
# flap with the absorbing zone; delta, flap_delta: piston and flap with delta-SPH 0.1). Markdown on stdout.
set -euo pipefail
wm=$1; H=$2; T=$3; d=$4; t1=$5; t2=$6; shift 6
runs=("$@")  # (the loop below sets the positional parameters)
here=$(dirname "$0")
k=$(awk -v T="$T" -v d="$d" 'BEGIN { g = 9.8; w = 2 * atan2(0, -1) / T; k = w * w / g;
  for (i = 0; i < 100; i++) { th = (exp(2 * k * d) - 1) / (exp(2 * k * d) + 1); k -= (g * k * th - w * w) / (g * th + g * k * d * (1 - th * th)) }
  printf "%.6f", k }')
echo "# Regular waves from a piston and a flap (first-order Biesel strokes) and the absorbing zone"
echo
echo "2D flume, d = $d m, target H = $H m, T = $T s (linear k = $k 1/m, wavelength $(awk -v k="$k" 'BEGIN{printf "%.3f", 2 * atan2(0, -1) / k}') m);"
echo "two-gauge separation (Goda & Suzuki 1976) over t = $t1-$t2 s; H_I: incident height, K_r = H_R / H_I; gauge"
echo "height: 2 |Z| of the gauge's own record at the wave frequency (incident and reflected together)."
echo
label() {
  case $1 in
    wall) echo "piston, wall" ;;
    flap) echo "flap, absorbing zone + wall" ;;
    delta) echo "piston, absorbing zone + wall, delta-SPH 0.1" ;;
    flap_delta) echo "flap, absorbing zone + wall, delta-SPH 0.1" ;;
    *) echo "piston, absorbing zone + wall" ;;
  esac
}
echo "| paddle, far end | gauges (m) | H_I / H | K_r | gauge heights / H | particles | run |"
echo "|---|---|---|---|---|---|---|"
for r in "$@"; do
  run=$wm/reg_$r/run
  cost=$(grep -E '^done:' "$run/run.log" | sed 's/^done: //')
  np=$(grep -E '^bench:' "$run/run.log" | awk '{print $3}')
  for p in "g030:0.3 g060:0.6" "g060:0.6 g090:0.9" "g120:1.2 g150:1.5" "g150:1.5 g180:1.8" "g180:1.8 g210:2.1" "g240:2.4 g270:2.7"; do
    set -- $p; a=${1%%:*}; x1=${1#*:}; b=${2%%:*}; x2=${2#*:}
    read -r HI HR Kr h1 h2 < <(awk -v T="$T" -v k="$k" -v x1="$x1" -v x2="$x2" -v t1="$t1" -v t2="$t2" \
      -f "$here/two_gauge.awk" "$run/monitors/$a.csv" "$run/monitors/$b.csv")
    awk -v r="$(label "$r")" -v x1="$x1" -v x2="$x2" -v H="$H" -v HI="$HI" -v Kr="$Kr" -v h1="$h1" -v h2="$h2" -v np="$np" -v cost="$cost" \
      'BEGIN{printf "| %s | %s, %s | %.3f | %.3f | %.3f, %.3f | %s | %s |\n", r, x1, x2, HI / H, Kr, h1 / H, h2 / H, np, cost}'
  done
done
echo
echo "Power the paddle puts in over t = $t1-$t2 s (paddle_power.awk: the mean of -F.V, or -M omega for the flap),"
echo "against the linear energy flux E c_g of the target wave; sqrt of the ratio: the height that flux would carry."
echo
echo "| paddle, far end | power (W/m) | / E c_g of H | height of that flux / H |"
echo "|---|---|---|---|"
for r in "${runs[@]}"; do
  read -r P ratio < <(awk -v t1="$t1" -v t2="$t2" -v H="$H" -v k="$k" -v d="$d" -v T="$T" -f "$here/paddle_power.awk" "$wm/reg_$r/run/bodies.csv")
  awk -v r="$(label "$r")" -v P="$P" -v q="$ratio" 'BEGIN{printf "| %s | %.4f | %.3f | %.3f |\n", r, P, q, sqrt(q)}'
done
