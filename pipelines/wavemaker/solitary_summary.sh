#!/bin/bash
# The piston solitary-wave runs against eqs. (9)-(10): per run (results/wavemaker/sol_<H/d>_<d/h>/)
# the four gauges' height, crest time, width and shape (gauge_wave.awk), the celerity fitted to
# the crest times (least squares of x against t_c), and a plot of the records against eq. (9).
# Usage: solitary_summary.sh WM_DIR d STEM... (STEM = <H/d>_<d/h>, or 3d_<H/d>_<d/h> for the narrow 3D
# flume of piston_solitary3d.toml, results/wavemaker/sol3d_<H/d>_<d/h>/). Markdown on stdout.
set -euo pipefail
wm=$1; d=$2; shift 2
here=$(dirname "$0")
g=9.8
gauges="g05:1.0 g10:2.0 g15:3.0 g20:4.0"  # pipelines/wavemaker/piston_solitary.toml: x from the paddle's face
echo "# Piston solitary-wave generator (Goring 1978) against eqs. (9)-(10)"
echo
echo "2D flume, d = $d m, the paddle's face at x = 0, gauges at x = 5, 10, 15, 20 d (d/40: 5, 10, 15 d). A: highest 0.03 s"
echo "running mean above the still level at the gauge; width: time above A/2 over eq. (9)'s; shape: RMS of"
echo "the record minus eq. (9) over |t - t_c| < 2.5/(k c), divided by H (target H) or A (the measured height's own"
echo "profile); c: least-squares slope of x against the crest times (centroid above A/2) of the gauges; crest"
echo "time - theory: against Goring's crest, at the stroke's middle S/2 at t0 = (3.8 + H/d) / (k c), then moving at c."
echo
echo "| H/d | d/h | x/d | still level (m) | A/H | width / eq. 9 | shape RMS / H | shape RMS / A (own profile) | crest time - theory (s) |"
echo "|---|---|---|---|---|---|---|---|---|"
summary=""
for s in "$@"; do
  dir=sol_$s; dims=2D
  case $s in 3d_*) s=${s#3d_}; dir=sol3d_$s; dims=3D ;; esac
  tag=''; if [ $dims = 3D ]; then tag=' (3D)'; fi
  hd=${s%_*}; n=${s#*_}; run=$wm/$dir/run
  H=$(awk -v a="$hd" -v d="$d" 'BEGIN{print a * d}')
  xs=(); ts=(); plot=""
  gs=$gauges; { [ "$n" -ge 40 ] || [ $dims = 3D ]; } && gs=${gauges% g20:*}  # the shorter flume (wavemaker.mk)
  for gx in $gs; do
    name=${gx%%:*}; x=${gx#*:}
    read -r level A tc fw fwt rh ra tail < <(awk -v H="$H" -v d="$d" -v g=$g -v t_still=0.3 -f "$here/gauge_wave.awk" "$run/monitors/$name.csv")
    xs+=("$x"); ts+=("$tc")
    awk -v hd="$hd" -v n="$n" -v dims="$tag" -v x="$x" -v d="$d" -v l="$level" -v A="$A" -v H="$H" -v fw="$fw" -v fwt="$fwt" -v rh="$rh" -v ra="$ra" -v tc="$tc" -v g=$g \
      'BEGIN{k = sqrt(3 * H / (4 * d^3)); c = sqrt(g * (d + H)); S = sqrt(16 * H * d / 3); t0 = (3.8 + H / d) / (k * c);
             printf "| %s | %s%s | %g | %.4f | %.3f | %.3f | %.3f | %.3f | %+.3f |\n", hd, n, dims, x / d, l, A / H, fw / fwt, rh, ra, tc - t0 - (x - S / 2) / c}'
    plot="$plot '$run/monitors/$name.csv' u 1:(\$2 - $level) w l lw 2 t '$name (x = $x m)', H * sech2(k * c * (x - $tc)) w l dt 2 lc rgb 'black' notitle,"
  done
  fit=$(printf '%s %s\n' $(paste -d' ' <(printf '%s\n' "${xs[@]}") <(printf '%s\n' "${ts[@]}")) | \
        awk '{n++; sx += $2; sy += $1; sxx += $2 * $2; sxy += $1 * $2} END {printf "%.4f", (n * sxy - sx * sy) / (n * sxx - sx * sx)}')
  c10=$(awk -v H="$H" -v d="$d" -v g=$g 'BEGIN{printf "%.4f", sqrt(g * (d + H))}')
  cost=$(grep -E '^done:' "$run/run.log" | sed 's/^done: //')
  np=$(grep -E '^bench:' "$run/run.log" | awk '{print $3}')
  summary="$summary| $hd | $n$tag | $fit | $c10 | $(awk -v a="$fit" -v b="$c10" 'BEGIN{printf "%+.1f %%", 100 * (a / b - 1)}') | $np | $cost |
"
  gnuplot -e "set terminal pngcairo size 1000,500; set output '$wm/${dir/sol/solitary}.png'; set datafile separator ','; \
    H = $H; d = $d; k = sqrt(3 * H / (4 * d**3)); c = sqrt(9.8 * (d + H)); sech2(x) = 4 / (exp(x) + exp(-x))**2; \
    set xlabel 't (s)'; set ylabel 'eta - still level (m)'; set key top left; \
    set title 'piston solitary wave ($dims), H/d = $hd, h = d/$n: gauges (solid) against eq. (9) at their crest times (dashed)'; \
    plot [0:*] $plot" 2> /dev/null || true
done
echo
echo "| H/d | d/h | celerity c (m/s), fit over the gauges | eq. (10) sqrt(g (d + H)) | difference | particles | run |"
echo "|---|---|---|---|---|---|---|"
printf '%s' "$summary"
