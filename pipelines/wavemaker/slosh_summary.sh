#!/bin/bash
# The sloshing runs (results/wavemaker/slosh_<pulse>_<d/h>/): the first mode's frequency at the
# far-end gauge (slosh_peak.awk, t = 1-12 s) against linear theory for the tank's length and the
# run's mean level. Usage: slosh_summary.sh WM_DIR RUN... (RUN = small_20, large_20, small_40).
set -euo pipefail
wm=$1; shift
here=$(dirname "$0")
echo "# Free sloshing: the SPH waves' dispersion (0.6 m tank, d = 0.2 m)"
echo
echo "| pulse, d/h | level range at the gauge (m) | SPH f (Hz) | linear f at the mean level (Hz) | difference |"
echo "|---|---|---|---|---|"
for r in "$@"; do
  g=$wm/slosh_$r/run/monitors/gend.csv
  read -r f m < <(awk -v t1=1 -v t2=12 -v f1=0.5 -v f2=2 -v df=0.001 -f "$here/slosh_peak.awk" "$g")
  range=$(awk -F, 'NR > 1 && $1 >= 1 && $1 < 12 { if (n++ == 0 || $2 < lo) lo = $2; if (n == 1 || $2 > hi) hi = $2 } END { printf "%.4f-%.4f", lo, hi }' "$g")
  awk -v r="$r" -v f="$f" -v m="$m" -v range="$range" 'BEGIN { pi = atan2(0, -1); k = pi / 0.6; x = exp(2 * k * m);
    fl = sqrt(9.8 * k * (x - 1) / (x + 1)) / (2 * pi); split(r, a, "_");
    printf "| %s m, d/%s | %s | %.4f | %.4f | %+.1f %% |\n", a[1] == "small" ? "0.01" : "0.03", a[2], range, f, fl, 100 * (f / fl - 1) }'
done
