#!/usr/bin/env bash
# Ties the three house runs together: Fig. 10 (forces on front wall and roof), peaks.csv,
# the momentum estimate of Section 6, Froude scaling, Fig. 9-style side views, report.md.
# Usage: report.sh RESULTS_DIR BIN_DIR "traditional original modified" H [INSET]
#   INSET: the house's [mesh] inset of the runs (houses.mk HOUSE_INSET; default 0)
set -euo pipefail
HO=$1; BIN=$2; DESIGNS=$3; H=$4; INSET=${5:-0}
here=$(dirname "$0")
first=${DESIGNS%% *}
# a run nested from a 2D wave (houses.mk WAVE=2d) starts at the 2D run's t = T0: every time below is
# the block's release time, T0 added to the run's own
T0=$(grep -o "this run's t = 0 is the frame's t = [0-9.eE+-]* s" "$HO/$first/sphgeom.txt" 2>/dev/null | awk '{ print $(NF - 1) }' | head -1 || true)
T0=${T0:-0}

nest=$(grep -o "fluid from a 2D run's frame (t = [^)]*)" "$HO/$first/sphgeom.txt" 2>/dev/null | head -1 | grep -o "(.*)" || true)
# a nested run whose fluid box starts past the block (houses.mk CUT_X): where its x-range begins
cut=$(grep -o "of water over x = \[[0-9.]*" "$HO/$first/sphgeom.txt" 2>/dev/null | head -1 | grep -o "[0-9.]*$" || true)
awk -v c="${cut:-0}" 'BEGIN { exit !(c > 2.3) }' || cut=""

# Fig. 10 data: time, design, front-wall Fx, roof Fz (N, model scale)
echo "design,time_s,front_wall_Fx_N,roof_Fz_N" > "$HO/fig10.csv"
for d in $DESIGNS; do
  paste -d, "$HO/$d/run/monitors/front_wall.csv" "$HO/$d/run/monitors/roof.csv" |
    awk -F, -v d="$d" -v t0="$T0" 'NR > 1 { printf "%s,%.6f,%s,%s\n", d, $1 + t0, $2, $8 }' >> "$HO/fig10.csv"
done

# peaks: front wall horizontal (Fx), roof uplift (Fz), whole house (Fx). The monitors sample the
# force of eq. (8) every step; its step-to-step spikes (single particles entering r0 of the
# wall) are not a load a structure feels, so peak_N is the peak of a 0.02 s moving average
# (peaks_raw.csv has the unsmoothed maxima).
SMOOTH=0.02
peak_of() {  # file column [window] -> "peak time" of the moving average, the raw maximum, the noise, the rise time
  awk -F, -v c="$2" -v w="${3:-$SMOOTH}" -f "$here/force_peak.awk" "$1" | awk -v t0="$T0" '{ printf "%s %.6f %s %.6f %s %.6f\n", $1, $2 + t0, $3, $4 + t0, $5, $6 + t0 }'
}
echo "design,part,peak_N,time_s,ratio_to_traditional" > "$HO/peaks.csv"
echo "design,part,peak_N,time_s,ratio_to_traditional" > "$HO/peaks_raw.csv"
for part in front_wall:2 roof:4 house:2; do
  name=${part%%:*}; col=${part##*:}
  ref=""; rref=""
  for d in $DESIGNS; do
    read -r peak t raw rt _ _ < <(peak_of "$HO/$d/run/monitors/$name.csv" "$col")
    [ -z "$ref" ] && ref=$peak && rref=$raw
    awk -v d="$d" -v n="$name" -v p="$peak" -v t="$t" -v r="$ref" \
      'BEGIN { printf "%s,%s,%.3f,%.4f,%.3f\n", d, n, p, t, (r > 0 ? p / r : 0) }' >> "$HO/peaks.csv"
    awk -v d="$d" -v n="$name" -v p="$raw" -v t="$rt" -v r="$rref" \
      'BEGIN { printf "%s,%s,%.3f,%.4f,%.3f\n", d, n, p, t, (r > 0 ? p / r : 0) }' >> "$HO/peaks_raw.csv"
  done
done

# the other load measures: the peak of a 0.1 s moving average and the impulse over the record
echo "design,part,peak_avg0.1_N,ratio_to_traditional,impulse_Ns,ratio_to_traditional" > "$HO/loads.csv"
for part in front_wall:2 roof:4 house:2; do
  name=${part%%:*}; col=${part##*:}
  ref=""; iref=""
  for d in $DESIGNS; do
    read -r p10 imp _ < <(bash "$here/part_loads.sh" "$HO/$d/run/monitors/$name.csv" "$col")
    [ -z "$ref" ] && ref=$p10 && iref=$imp
    awk -v d="$d" -v n="$name" -v p="$p10" -v r="$ref" -v i="$imp" -v ir="$iref" \
      'BEGIN { printf "%s,%s,%.3f,%.3f,%.4f,%.3f\n", d, n, p, (r > 0 ? p / r : 0), i, (ir > 0 ? i / ir : 0) }' >> "$HO/loads.csv"
  done
done

gnuplot -e "in='$HO/fig10.csv'; out='$HO/fig10.png'" "$here/fig10.gp"

# Fig. 9-style side views: particles in the middle slab of the house (y = 0.15-0.25 m)
for d in $DESIGNS; do
  for t in 1.2 1.4 1.6 1.8; do
    f=$(awk -v t="$t" -v t0="$T0" 'BEGIN { printf "%06d", (t - t0) / 0.05 + 0.5 }')
    fr="$HO/$d/run/frames/frame_$f.h5"
    [ -f "$fr" ] || continue
    "$BIN/sphpost" csv "$fr" -o "$HO/$d/side_t$t.csv"
    gnuplot -e "in='$HO/$d/side_t$t.csv'; out='$HO/$d/side_t$t.png'; ttl='$d, t = $t s'" "$here/side_view.gp"
  done
done

# report
trad_front=$(awk -F, '$1 == "traditional" && $2 == "front_wall" { print $3 }' "$HO/peaks.csv")
{
  echo "# Solitary-wave impact on three house designs (Liang et al. 2010, Section 6)"
  echo
  model=$(grep -o "wall particles [0-9]* boundary particles ([^)]*)" "$HO/$first/run/run.log" 2>/dev/null | sed 's/.*(\(.*\))/\1/' || true)
  echo "Boundary model: ${model:-not recorded in run.log} (pipelines/boundary/README.md)$(awk -v i="$INSET" -v h="$H" 'BEGIN { if (i > 0) printf "; the house'"'"'s particles set %g dx = %g m into its solid ([mesh] inset = %g: the fluid fills up to its surface, pipelines/houses/README.md, \"The inset\")", i, i * h, i }')."
  scheme=$(grep -o "time scheme [a-z]*" "$HO/$first/run/run.log" 2>/dev/null | head -1 | sed 's/time scheme //' || true)
  echo "Time scheme: ${scheme:-leapfrog (not recorded in run.log)} (time.scheme; houses.mk HOUSE_SCHEME)."
  sym=$(grep -o "symmetry plane [a-z] = [0-9.]*" "$HO/$first/run/run.log" 2>/dev/null | head -1 || true)
  if [ -n "$nest" ] && [ -n "$cut" ]; then
    echo "Wave: made by the falling block in 2D (pipelines/houses/house2d.toml, the flume's x-z plane) and carried into the 3D scene at t = ${T0} s, the 2D run ${nest}; the 3D flume starts at x = $cut m, where the 2D flow was then at rest: the water behind the wave and the block are left out (houses.mk WAVE=2d, CUT_X). Times are from the block's release."
  elif [ -n "$nest" ]; then
    echo "Wave: made by the falling block in 2D (pipelines/houses/house2d.toml, the flume's x-z plane) and carried into the 3D scene at t = ${T0} s, the 2D run ${nest}; the block follows the 2D block's path (houses.mk WAVE=2d). Times are from the block's release."
  else
    echo "Wave: made by the falling block in 3D (the paper's setup)."
  fi
  if [ -n "$sym" ]; then
    echo "Domain: half the flume, ${sym} (mirror ghosts; the forces are those of the whole house, each part with its mirror image)."
  else
    echo "Domain: the whole flume."
  fi
  for d in $DESIGNS; do  # sphgeom's warnings: a room the fluid cannot enter at this h (opening_check.hpp)
    [ -f "$HO/$d/sphgeom.err" ] || continue
    { grep -o "warning: mesh .*" "$HO/$d/sphgeom.err" || true; } | sed "s|^warning: |**$d**: |" | while read -r w; do echo; echo "$w"; echo; done
  done
  # Table 2: the original design's floor stands 0.02 m above the ground; the fluid keeps r0 = h from
  # both, so the gap carries flow only for h <= 0.01 (measured: its ratios change most there)
  case " $DESIGNS " in *" original "*)
    if awk -v h="$H" -v i="$INSET" 'BEGIN { exit !(2 * h * (1 - i) > 0.02 + 1e-9) }'; then
      echo "**original**: its 0.02 m gap under the floor is narrower than the 2 r0 = $(awk -v h="$H" 'BEGIN { print 2 * h }') m the fluid needs at h = $H m: closed to the flow here; at h <= 0.01 (the default, RES=quick) it opens, and its ratios to the traditional design fall (pipelines/houses/README.md)."
      echo
    fi ;;
  esac
  echo "Resolution h = $H m. Forces at model scale (1/25), from the force monitors (eq. 8); peaks of a"
  echo "${SMOOTH} s moving average (unsmoothed maxima in peaks_raw.csv)."
  echo "Prototype (Froude scaling, 1/25): velocities x 5, pressures x 25, forces x 15625."
  echo
  echo "| design | part | peak (N) | at t (s) | / traditional | prototype (kN) |"
  echo "|---|---|---|---|---|---|"
  awk -F, 'NR > 1 { printf "| %s | %s | %.2f | %.3f | %.2f | %.0f |\n", $1, $2, $3, $4, $5, $3 * 15625 / 1000 }' "$HO/peaks.csv"
  echo
  echo "Other load measures: the peak of a 0.1 s moving average, and the impulse (the force integrated"
  echo "over the record, which a structure slower than the impact feels; loads.csv):"
  echo
  echo "| design | part | peak, 0.1 s average (N) | / traditional | impulse (N s) | / traditional |"
  echo "|---|---|---|---|---|---|"
  awk -F, 'NR > 1 { printf "| %s | %s | %.2f | %.2f | %.3f | %.2f |\n", $1, $2, $3, $4, $5, $6 }' "$HO/loads.csv"
  echo
  # the bands: this run against the measured convergence study of its configuration (study.csv,
  # from `make houses-study`; study_summary.sh)
  study="$here/study.csv"
  if [ -n "$cut" ] && [ -f "$study" ] && awk -F, -v h="$H" -v i="$INSET" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == "inset") c = k; next }
      $1 + 0 == h + 0 && (c ? $c : 0) + 0 == i + 0 { f = 1 } END { exit !f }' "$study"; then
    bands=$(bash "$here/study_summary.sh" "$study" --bands)
    means=$(bash "$here/study_summary.sh" "$study" --means "$INSET")
    ref_h=$(awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == "inset") c = k; next } (c ? $c : 0) + 0 == 0 { print $1 }' "$study" | sort -gu)
    finest=$(echo "$ref_h" | head -1)
    echo "How converged (the measured study, pipelines/houses/study.csv, study.md and README.md): the converged"
    echo "value is the mean of the reference configuration (the house's particles on its surface, inset 0) at its"
    echo "finest h ($finest m; it ran at 3D h = $(echo "$ref_h" | sort -gr | tr '\n' ' ')m, with ensembles of perturbed time"
    echo "steps), its band from the grid-convergence index of the three finest h where monotone, with twice the"
    echo "ensemble scatter; \"study at h\": the study's runs of this run's configuration (inset $INSET) at its h; \"within"
    echo "10 % from h\": the coarsest h from which the reference's means (+- 2 std) lie within 10 % of the converged"
    echo "value (- where the band itself is wider). Every configuration against the bands: study.md's last table."
    echo
    echo "| design | part | measure | this run | study at h = $H: mean +- std (members) | converged +- band | this run vs converged | within 10 % from h | within 5 % from h | band from |"
    echo "|---|---|---|---|---|---|---|---|---|---|"
    awk -F, -v H="$H" -v bands="$bands" -v means="$means" 'BEGIN { n = split(bands, L, "\n")
        for (i = 2; i <= n; i++) { split(L[i], c, ","); k = c[1]; cv[k] = c[6]; b[k] = c[7]; me[k] = c[8]; t10[k] = c[10]; t5[k] = c[11] }
        n = split(means, L, "\n")
        for (i = 2; i <= n; i++) { split(L[i], c, ","); k = c[1]; if (c[2] + 0 == H + 0) { m[k] = c[3]; s[k] = c[4]; nm[k] = c[5] } } }
      function line(d, part, meas, v, k, unit) {
        if (!(k in cv)) return
        if (k ~ /^ratio:/) { nr++; dv = v - cv[k]; if (dv < 0) dv = -dv; if (dv <= b[k]) nin++
          if (cv[k] && dv / cv[k] > worst) { worst = dv / cv[k]; wk = d " " part " " meas } }
        printf "| %s | %s | %s | %.3g | %s | %.3g +- %.2g%s | %+.0f %% | %s | %s | %s |\n", d, part, meas, v,
          (k in m) ? sprintf("%.3g +- %.2g (%d)", m[k], s[k], nm[k]) : "-", cv[k], b[k], unit, cv[k] ? 100 * (v - cv[k]) / cv[k] : 0,
          t10[k], t5[k], me[k] }
      NR > 1 && ($2 == "front_wall" || $2 == "roof") {
        line($1, $2, "peak 0.1 s (N)", $3, $1 ":" $2 ":p10", " N")
        line($1, $2, "impulse (N s)", $5, $1 ":" $2 ":impulse", " N s")
        if ($1 != "traditional") {
          line($1, $2, "peak 0.1 s / traditional", $4, "ratio:" $1 ":" $2 ":p10", "")
          line($1, $2, "impulse / traditional", $6, "ratio:" $1 ":" $2 ":impulse", "")
        } }
      END { if (nr) printf "\nThis run'"'"'s ratios to the traditional design: %d of %d within their converged bands (largest distance %.0f %%, %s).\n", nin, nr, 100 * worst, wk }' "$HO/loads.csv"
    echo
  else
    echo "How converged: no measured study of this configuration (WAVE=2d with the cut at the h of this run:"
    echo "pipelines/houses/study.csv), so no band; \`make houses-study\` measures one (pipelines/houses/README.md)."
    echo
  fi
  echo "Paper (Section 6): traditional front-wall peak about 32 N; modified/traditional about 1/3 for"
  echo "front wall and roof; the original design has the smallest roof uplift; about 0.1 s between the"
  echo "rise of the horizontal and of the lift force."
  echo
  # the lag between the horizontal and the lift force: when each 0.02 s average first reaches
  # 20 % of its peak, and the times of the two peaks
  echo "Lag horizontal -> lift (front-wall Fx, roof Fz; 0.02 s moving averages):"
  echo
  echo "| design | Fx reaches 20 % of peak (s) | Fz reaches 20 % of peak (s) | rise lag (s) | Fx peak (s) | Fz peak (s) | peak lag (s) |"
  echo "|---|---|---|---|---|---|---|"
  for d in $DESIGNS; do
    read -r _ fp _ _ _ fr < <(peak_of "$HO/$d/run/monitors/front_wall.csv" 2)
    read -r _ rp _ _ _ rr < <(peak_of "$HO/$d/run/monitors/roof.csv" 4)
    awk -v d="$d" -v a="$fr" -v b="$rr" -v c="$fp" -v e="$rp" \
      'BEGIN { printf "| %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", d, a, b, b - a, c, e, e - c }'
  done
  echo
  if [ -f "$HO/traditional/run/monitors/gauge_upstream.csv" ] && [ -f "$HO/traditional/run/monitors/probe_upstream.csv" ]; then
    # the incoming front just upstream of the house: its largest speed at the probe, and the
    # depth at the gauge at that moment (before the reflection off the wall piles water up)
    # (the probe and the gauge sample the same times: only where the gauge sees water, since the
    # probe's first value can be a run-up tip thinner than the gauge resolves)
    read -r speed ts < <(paste -d, "$HO/traditional/run/monitors/probe_upstream.csv" "$HO/traditional/run/monitors/gauge_upstream.csv" |
      awk -F, 'NR > 1 && $2 != "" && $2 != "nan" && $6 != "" && $6 != "nan" && $2 + 0 > m { m = $2 + 0; t = $1 } END { print m, t }')
    depth=$(awk -F, -v t="$ts" 'NR > 1 && $1 <= t + 1e-9 && $2 != "" && $2 != "nan" { e = $2 } END { print e - 0.23 }' \
      "$HO/traditional/run/monitors/gauge_upstream.csv")
    ts=$(awk -v t="$ts" -v t0="$T0" 'BEGIN { printf "%.3f", t + t0 }')
    dmax=$(awk -F, 'NR > 1 && $2 != "" && $2 != "nan" && $2 + 0 > m { m = $2 + 0 } END { print m - 0.23 }' \
      "$HO/traditional/run/monitors/gauge_upstream.csv")
    echo "Upstream probe/gauge (x = 4.0 m, centreline): largest speed ${speed} m/s at t = ${ts} s, depth then ${depth} m (largest depth there ${dmax} m, with the reflection)."
    echo
    awk -v h="$depth" -v u="$speed" -v F="$trad_front" 'BEGIN {
      hs = 1000 * 9.8 * h / 2 * (0.2 * h); mf = 1000 * u * u * (0.2 * h);
      printf "Momentum estimate (Section 6): front depth %.3f m, speed %.2f m/s upstream of the house:\n", h, u;
      printf "hydrostatic %.1f N + momentum flux %.1f N = %.1f N, against the simulated traditional front-wall peak %.1f N\n", hs, mf, hs + mf, F;
      printf "(paper: 0.08 m, 1.0 m/s, 6.3 + 16.0 = 22.3 N, about 10 N below its simulated peak).\n" }'
  else
    echo "Momentum estimate: needs the upstream gauge and probe monitors (gauge_upstream, probe_upstream)."
  fi
  echo
  echo "Unsmoothed maxima:"
  echo
  echo "| design | part | raw peak (N) | at t (s) | / traditional |"
  echo "|---|---|---|---|---|"
  awk -F, 'NR > 1 { printf "| %s | %s | %.2f | %.3f | %.2f |\n", $1, $2, $3, $4, $5 }' "$HO/peaks_raw.csv"
  echo
  if [ -n "$nest" ]; then
    echo "Scatter: the wave comes from a 2D run and the 3D block is held still or left out, so the 3D"
    echo "run's own perturbations grow only through the impact (the study's members above measure it); the"
    echo "peaks above are still one sample:"
  else
    echo "Scatter: the solitary wave comes from the falling block, moved by the fluid force on it, so"
    echo "round-off-level differences grow into different peaks. The peaks above are one sample:"
  fi
  if [ -f "$HO/ensemble/ensemble.md" ]; then
    echo "from \`make houses-ensemble\` (ensemble/ensemble.md):"
    echo
    tail -n +3 "$HO/ensemble/ensemble.md"
  else
    echo "\`make -f Makefile.cases houses-ensemble\` reruns each design with round-off-level perturbations"
    echo "and reports mean, spread and ratios (4 runs per design, each as long as the run above)."
  fi
  echo
  echo "Files: fig10.png / fig10.csv (front-wall Fx and roof Fz, three designs), peaks.csv, <design>/side_t*.png"
  echo "(Fig. 9-style side views), <design>/run/frames/series.xdmf (ParaView), <design>/run/monitors/*.csv."
} > "$HO/report.md"
