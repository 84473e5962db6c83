#!/usr/bin/env bash
# Ties the runs of the convergence study together (convergence.mk):
#   table.csv       one row per run (run_case.sh --header gives the columns)
#   richardson.csv  for A/d (2D solitary series) and the front-wall peak (house series): the change
#                   between successive resolutions, and from the three finest the observed order p,
#                   the extrapolated value and its uncertainty (Celik et al. 2008: Richardson
#                   extrapolation with the grid convergence index, safety factor 1.25)
#   pareto.png      relative error against wall time, with the Pareto front per case
#   summary.md      the above in tables, the option effects and sphgeom's estimates against the runs
# Usage: summarize.sh OUT_DIR ROW_FILE...
set -euo pipefail
CV=$1; shift
here=$(cd "$(dirname "$0")" && pwd)
bash "$here/run_case.sh" --header > "$CV/table.csv"
cat "$@" >> "$CV/table.csv"

# column number by name
col() { head -1 "$CV/table.csv" | tr ',' '\n' | grep -nx "$1" | cut -d: -f1; }
cH=$(col h_m); cAd=$(col A_over_d); cF=$(col front_peak_N); cV=$(col variant); cC=$(col case)

# series: case variant column -> "h value" lines, finest first (runs that blew up are left out)
series() {
  awk -F, -v c="$1" -v v="$2" -v k="$3" -v hh="$cH" -v cc="$cC" -v cv="$cV" \
    'NR > 1 && $cc == c && $cv == v && $NF == "ok" && $k != "nan" { print $hh, $k }' "$CV/table.csv" | sort -g
}

richardson() {  # name < "h value" lines, finest first
  awk -v q="$1" '{ h[++n] = $1; f[n] = $2 }
    END {
      for (i = n; i > 1; i--)  # quantity,change,h_fine,,h_coarse,value_fine,,value_coarse,,,,note
        printf "%s,change,%s,,%s,%s,,%s,,,,%+.2f %% from h = %s to %s\n", q, h[i - 1], h[i], f[i - 1], f[i],
          (f[i] != 0 ? 100 * (f[i - 1] - f[i]) / f[i] : 0), h[i], h[i - 1]
      if (n < 3) { printf "%s,extrapolation,,,,,,,,,fewer than three resolutions\n", q; exit }
      h1 = h[1]; h2 = h[2]; h3 = h[3]; p1 = f[1]; p2 = f[2]; p3 = f[3]
      r21 = h2 / h1; r32 = h3 / h2; e21 = p2 - p1; e32 = p3 - p2
      lo = p1; hi = p1; for (i = 2; i <= 3; i++) { if (f[i] < lo) lo = f[i]; if (f[i] > hi) hi = f[i] }
      if (e21 == 0) { printf "%s,extrapolation,%s,%s,%s,%s,%s,%s,,%s,0,converged\n", q, h1, h2, h3, p1, p2, p3, p1; exit }
      R = (e32 != 0) ? e21 / e32 : 1e30  # convergence ratio: in (0, 1) monotone convergence
      p = "nan"; ext = p1; u = hi - lo
      if (R > 0 && R < 1) {
        qq = 0
        for (it = 0; it < 200; it++) {  # Celik et al. (2008), eq. for p with non-constant refinement ratios
          p = (log(1 / R) + qq) / log(r21); if (p < 1e-3) p = 1e-3
          qq = log((r21 ^ p - 1) / (r32 ^ p - 1))
        }
        x = (r21 ^ p * p1 - p2) / (r21 ^ p - 1)
        if (p < 0.5 || p > 6) note = sprintf("monotone but order %.2f outside [0.5; 6]: finest value; spread of the three", p)
        else if ((x - p1) ^ 2 > p1 ^ 2) note = sprintf("monotone with order %.2f but the extrapolation (%.4g) lies further from the finest value than that value from 0: not credible; finest value; spread of the three", p, x)
        else {
          ext = x
          u = 1.25 * (p1 - p2) / (r21 ^ p - 1); if (u < 0) u = -u  # GCI of the finest grid, absolute
          note = "monotone convergence; uncertainty = GCI (safety factor 1.25)"
        }
      } else if (R < 0) note = "oscillatory: finest value; spread of the three"
      else note = "the change grows with refinement (not yet in the asymptotic range): finest value; spread of the three"
      printf "%s,extrapolation,%s,%s,%s,%s,%s,%s,%s,%.8g,%.5g,%s\n", q, h1, h2, h3, p1, p2, p3, (p == "nan" ? "nan" : sprintf("%.3f", p)), ext, u, note
    }'
}
{
  echo "quantity,what,h_fine_m,h_mid_m,h_coarse_m,value_fine,value_mid,value_coarse,order_p,extrapolated,uncertainty,note"
  series sol2d base "$cAd" | richardson A_over_d_sol2d
  series sol2d dummy "$cAd" | richardson A_over_d_sol2d_dummy
  series house base "$cF" | richardson front_peak_N_house
  series house sym "$cF" | richardson front_peak_N_house_sym
} > "$CV/richardson.csv"
ref_Ad=$(awk -F, '$1 == "A_over_d_sol2d" && $2 == "extrapolation" && $10 != "" { print $10 }' "$CV/richardson.csv")
ref_F=$(awk -F, '$1 == "front_peak_N_house" && $2 == "extrapolation" && $10 != "" { print $10 }' "$CV/richardson.csv")
# without an extrapolation, the finest run is the reference
[ -n "$ref_Ad" ] || ref_Ad=$(series sol2d base "$cAd" | head -1 | cut -d' ' -f2)
[ -n "$ref_F" ] || ref_F=$(series house base "$cF" | head -1 | cut -d' ' -f2)

# Pareto data: relative error against the reference, per run; the front per case
awk -F, -v ra="${ref_Ad:-nan}" -v rf="${ref_F:-nan}" -v cw="$(col cpu_s)" -v ca="$cAd" -v cf="$cF" -v cc="$cC" \
  -v cv="$cV" -v ch="$cH" 'NR > 1 && $NF == "ok" {
    if ($cc == "house") { v = $cf; r = rf } else { v = $ca; r = ra }
    if (v == "nan" || r == "nan" || r == 0) next
    e = (v - r) / r; if (e < 0) e = -e; if (e < 1e-6) next  # the reference run itself
    print ($cc == "house" ? "house" : "solitary"), $cw, e, $cc "_" $cv "@" $ch }' "$CV/table.csv" | sort -k1,1 -k2,2g > "$CV/pareto.dat"
awk '{ if ($1 != c) { c = $1; best = 1e30; print "" } if ($3 < best) { best = $3; print } }' "$CV/pareto.dat" | sed 1d > "$CV/pareto_front.dat"
if [ -s "$CV/pareto.dat" ]; then
  gnuplot -e "in='$CV/pareto.dat'; front='$CV/pareto_front.dat'; out='$CV/pareto.png'" "$here/pareto.gp"
else
  echo "summarize: no run with an error against a reference: no pareto.png" >&2
fi

# summary.md
{
  echo "# Speed against accuracy: convergence and options (issue 8)"
  echo
  echo "Runs: $(($(wc -l < "$CV/table.csv") - 1)), one thread each ($(hostname), $(nproc) cores; other jobs may have shared them)."
  echo "Errors: A/d above the still level measured at t = 0 (sphpost wave), against the paper's Table 1 (0.48) and"
  echo "eq. (12) (0.429); V_rms = RMS of V/sqrt(gd) - eq. (11) over 0.05 < Z/d < 1 (sphpost block); profile = RMS of"
  echo "eta - eq. (9) over |x - crest| <= 3/k when the crest passes x = 1.6 m, divided by A; noise = RMS of the force"
  echo "about its 0.02 s moving average, divided by the peak of that average (block: from release to its stop;"
  echo "house: front wall, where the average exceeds 10 % of its peak)."
  echo
  echo "| run | particles | steps | wall (s) | CPU (s) | peak mem (MB) | A/d | V_rms | profile/A | block-force noise | front peak (N) | front noise | status |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $(c["particles"]),
      $(c["damping_steps"]) + $(c["steps"]), $(c["wall_s"]), $(c["cpu_s"]), $(c["peak_mem_mb"]), $(c["A_over_d"]), $(c["V_rms_eq11"]),
      $(c["profile_rms_over_A"]), $(c["block_force_noise"]), $(c["front_peak_N"]), $(c["front_noise"]), $(c["status"]) }' "$CV/table.csv"
  echo
  echo "## Richardson extrapolation (three finest resolutions)"
  echo
  echo "| quantity | h (m) | values | order p | extrapolated | uncertainty | note |"
  echo "|---|---|---|---|---|---|---|"
  awk -F, '$2 == "extrapolation" { printf "| %s | %s, %s, %s | %s, %s, %s | %s | %s | %s | %s |\n", $1, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12 }' "$CV/richardson.csv"
  echo
  echo "Change between successive resolutions:"
  echo
  awk -F, '$2 == "change" { printf "- %s: %s -> %s, %s\n", $1, $8, $6, $12 }' "$CV/richardson.csv"
  echo
  echo "## Options against the base run at the same h"
  echo
  echo "| run | CPU / base | particles / base | A/d - base | V_rms - base | block-force noise / base | front noise / base |"
  echo "|---|---|---|---|---|---|---|"
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } { key = $2 "@" $5; row[NR] = $0
      if ($3 == "base") { w[key] = $(c["cpu_s"]); n[key] = $(c["particles"]); a[key] = $(c["A_over_d"]); v[key] = $(c["V_rms_eq11"])
        b[key] = $(c["block_force_noise"]); f[key] = $(c["front_noise"]) } }
    END { for (i = 2; i <= NR; i++) { split(row[i], x, ","); key = x[2] "@" x[5]
        if (x[3] == "base" || !(key in w)) continue
        printf "| %s | %s | %s | %s | %s | %s | %s |\n", x[1], r(x[c["cpu_s"]], w[key]), r(x[c["particles"]], n[key]),
          d(x[c["A_over_d"]], a[key]), d(x[c["V_rms_eq11"]], v[key]), r(x[c["block_force_noise"]], b[key]), r(x[c["front_noise"]], f[key]) } }
    function r(a, b) { return (a == "nan" || b == "nan" || b == 0) ? "-" : sprintf("%.2f", a / b) }
    function d(a, b) { return (a == "nan" || b == "nan") ? "-" : sprintf("%+.3f", a - b) }' "$CV/table.csv"
  echo
  echo "2D against 3D: sol3d_base_h<h> against sol2d_base_h<h> (same case, laterally uniform)."
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } $3 == "base" && ($2 == "sol2d" || $2 == "sol3d") { k = $5; w = $(c["cpu_s"]); n = $(c["particles"]); a = $(c["A_over_d"])
      if ($2 == "sol2d") { w2[k] = w; n2[k] = n; a2[k] = a } else { w3[k] = w; n3[k] = n; a3[k] = a } }
    END { for (k in w3) if (k in w2) printf "- h = %s m: 3D has %d particles against %d (x%.1f), CPU %.1f s against %.1f s (x%.1f); A/d %s against %s\n",
      k, n3[k], n2[k], n3[k] / n2[k], w3[k], w2[k], (w2[k] > 0 ? w3[k] / w2[k] : 0), a3[k], a2[k] }' "$CV/table.csv"
  echo
  echo "## sphgeom's estimate against the run (ratio run / estimate; the issue asks for 1/1.5 to 1.5)"
  echo
  echo "The estimate is for a core of its own: compare it with the CPU time; the wall time also counts the"
  echo "waiting for a core on a shared machine."
  echo
  echo "| run | particles | steps | peak memory | CPU time | wall time |"
  echo "|---|---|---|---|---|---|"
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } $NF == "ok" { printf "| %s | %.2f | %.2f | %.2f | %.2f | %.2f |\n", $1, $(c["particles"]) / $(c["est_particles"]),
      ($(c["damping_steps"]) + $(c["steps"])) / $(c["est_steps"]), $(c["peak_mem_mb"]) / $(c["est_mem_mb"]),
      $(c["cpu_s"]) / $(c["est_wall_s"]), $(c["wall_s"]) / $(c["est_wall_s"]) }' "$CV/table.csv"
  echo
  echo "Files: table.csv, richardson.csv, pareto.png (error against CPU time; reference: the extrapolated A/d"
  echo "${ref_Ad:-?} and front-wall peak ${ref_F:-?} N, or the finest run), runs/NAME/ (sphgeom.txt, run/run.log, time.txt, analyses)."
} > "$CV/summary.md"
