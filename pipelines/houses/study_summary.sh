#!/usr/bin/env bash
# The converged house loads and their bands from a study.csv of study.sh (issue 21, point 3).
# Usage: study_summary.sh STUDY_CSV [--bands | --means] [INSET]
# The study may hold several configurations (column inset: the house's boundary particles set that
# fraction of dx into the solid, houses.mk HOUSE_INSET; a study.csv without the column is inset 0).
# The converged values and bands come from the reference configuration, inset 0 (the paper's
# particles on the surface), each band widened by the distance of another configuration's mean at
# the reference's finest h, sqrt(band^2 + d^2) (the model's share of the uncertainty); INSET selects the rows of one configuration for --bands and --means
# (default 0). Without a mode: the reference's tables, then every configuration's h against the
# reference's converged values (the cost-accuracy front a user picks from).
# Per design, part and measure (the 0.1 s-average peak, the impulse): the mean and standard
# deviation over the members at each h; from the three finest h the observed order p and the
# grid-convergence index of the finest (Celik et al. 2008, safety factor 1.25, for unequal
# refinement ratios) where the three are monotone; the band of the converged value is
# sqrt(GCI^2 + (2 std)^2) (std of the finest h with more than one member), or, not monotone, the largest distance between the
# finest h's mean and the next two plus 2 std. The same for the ratios to the traditional design
# (ratio of the means at each h). Then, per quantity, the coarsest h whose mean lies within 10 % and
# within 5 % of the converged value, its own 2 std included, and every finer h too ("-" where the
# converged value's band is itself wider than the tolerance); last, per h, the CPU per run against
# the ratios' largest deviation and whether they all lie within their converged bands.
# With --bands: one CSV row per quantity and h instead (what report.sh reads):
#   quantity,h3_m,mean,std,members,converged,band,method,dev_pct
# quantity = design:part:measure (measure p10 or impulse) or ratio:design:part:measure.
# With --means: quantity,h3_m,mean,std,members,cpu_per_run_s of the configuration INSET.
set -euo pipefail
csv=$1; mode=${2:-}; cfg=${3:-0}
summary() {  # MODE CONFIG [OTHER_MEANS: --means rows of the other configurations, for the model term]
awk -F, -v mode="$1" -v cfg="$2" -v others="${3:-}" '
function sq(x) { return x * x }
function abs(x) { return x < 0 ? -x : x }
BEGIN { no = split(others, OL, "\n"); for (i = 1; i <= no; i++) { split(OL[i], oc, ","); if (oc[1] != "quantity" && oc[1] != "") other[oc[1] SUBSEP (oc[2] + 0)] = oc[3] } }
NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
{
  if ((("inset" in col) ? $col["inset"] + 0 : 0) != cfg + 0) next
  h = $col["h3_m"] + 0; d = $col["design"]
  if (!(h in seenh)) { seenh[h] = 1; H[++nh] = h }
  split("front_wall:front roof:roof", parts, " ")
  for (p = 1; p <= 2; p++) {
    split(parts[p], pp, ":")
    v["p10"] = $col[pp[2] "_p10_N"] + 0; v["impulse"] = $col[pp[2] "_impulse_Ns"] + 0
    for (mi = 1; mi <= 2; mi++) { m = mi == 1 ? "p10" : "impulse"; q = d ":" pp[1] ":" m
      if (!(q in seenq)) { seenq[q] = 1; Q[++nq] = q }
      k = q SUBSEP h; n[k]++; s[k] += v[m]; s2[k] += v[m] * v[m] }
  }
  cpu[h] += $col["cpu_s"]; runs[h]++
}
END {
  # h from fine to coarse
  for (i = 1; i <= nh; i++) for (j = i + 1; j <= nh; j++) if (H[j] < H[i]) { t = H[i]; H[i] = H[j]; H[j] = t }
  for (qi = 1; qi <= nq; qi++) { q = Q[qi]
    for (i = 1; i <= nh; i++) { k = q SUBSEP H[i]; if (!(k in n)) continue
      mean[k] = s[k] / n[k]; var = n[k] > 1 ? (s2[k] - n[k] * sq(mean[k])) / (n[k] - 1) : 0; sd[k] = var > 0 ? sqrt(var) : 0 } }
  # the ratios to the traditional design: ratio of the means, std by first-order propagation
  nr = 0
  for (qi = 1; qi <= nq; qi++) { q = Q[qi]; split(q, a, ":"); if (a[1] == "traditional") continue
    r = "ratio:" q; R[++nr] = r; ref = "traditional:" a[2] ":" a[3]
    for (i = 1; i <= nh; i++) { k = q SUBSEP H[i]; kr = ref SUBSEP H[i]; if (!(k in mean) || !(kr in mean) || mean[kr] == 0) continue
      kk = r SUBSEP H[i]; mean[kk] = mean[k] / mean[kr]; n[kk] = n[k] < n[kr] ? n[k] : n[kr]
      sd[kk] = mean[kk] * sqrt(sq(mean[k] ? sd[k] / mean[k] : 0) + sq(sd[kr] / mean[kr])) } }
  for (ri = 1; ri <= nr; ri++) Q[nq + ri] = R[ri]
  nall = nq + nr
  for (qi = 1; qi <= nall; qi++) { q = Q[qi]
    # the finest three h this quantity has
    c = 0; for (i = 1; i <= nh && c < 3; i++) if ((q SUBSEP H[i]) in mean) { f[++c] = mean[q SUBSEP H[i]]; hh[c] = H[i] }
    # the scatter: that of the finest h with more than one member
    sdf = 0; for (i = 1; i <= c; i++) if (n[q SUBSEP hh[i]] > 1) { sdf = sd[q SUBSEP hh[i]]; break }
    conv[q] = f[1]; method[q] = "finest h only"; band[q] = 2 * sdf
    if (c == 3) {
      e21 = f[2] - f[1]; e32 = f[3] - f[2]; r21 = hh[2] / hh[1]; r32 = hh[3] / hh[2]
      p = 0
      if (e21 * e32 > 0) {  # monotone: the observed order by fixed-point iteration (Celik et al. 2008)
        p = log(abs(e32 / e21)) / log(r21); if (p < 0.1) p = 0.1
        for (it = 0; it < 100 && p > 0.05 && p < 20; it++) p = abs(log(abs(e32 / e21)) + log((r21 ^ p - 1) / (r32 ^ p - 1))) / log(r21)
      }
      if (p >= 0.5 && p <= 8) {  # converging at a credible order: GCI of the finest h
        gci = 1.25 * abs(e21) / (r21 ^ p - 1)
        band[q] = sqrt(sq(gci) + sq(2 * sdf)); method[q] = sprintf("GCI (observed order %.2f)", p)
      } else {
        dmax = abs(e21) > abs(f[3] - f[1]) ? abs(e21) : abs(f[3] - f[1])
        band[q] = dmax + 2 * sdf
        method[q] = (e21 * e32 > 0 ? sprintf("monotone (order %.2f outside [0.5 8])", p) : "not monotone") ": largest difference to the next two h"
      }
    } else if (c == 2) { band[q] = abs(f[2] - f[1]) + 2 * sdf; method[q] = "difference to the next h" }
    # the model: another configuration at the same finest h widens the band by its distance
    if ((q SUBSEP hh[1]) in other) { dm = abs(other[q SUBSEP hh[1]] - f[1])
      band[q] = sqrt(sq(band[q]) + sq(dm)); method[q] = method[q] sprintf("; + the other configuration at h = %g (%.3g)", hh[1], other[q SUBSEP hh[1]]) }
  }
  # per quantity, the coarsest h from which every finer h lies within the tolerance
  for (qi = 1; qi <= nall; qi++) { q = Q[qi]
    for (tol = 10; tol >= 5; tol -= 5) { best = "-"
      for (i = 1; i <= nh && band[q] <= tol / 100 * abs(conv[q]); i++) { k = q SUBSEP H[i]; if (!(k in mean)) continue
        if (abs(mean[k] - conv[q]) + 2 * sd[k] <= tol / 100 * abs(conv[q])) best = H[i]; else break }
      if (tol == 10) h10[q] = best; else h5[q] = best } }
  if (mode == "--means") {
    print "quantity,h3_m,mean,std,members,cpu_per_run_s"
    for (qi = 1; qi <= nall; qi++) { q = Q[qi]
      for (i = 1; i <= nh; i++) { k = q SUBSEP H[i]; if (!(k in mean)) continue
        printf "%s,%g,%.5g,%.3g,%d,%.0f\n", q, H[i], mean[k], sd[k], n[k], cpu[H[i]] / runs[H[i]] } }
    exit
  }
  if (mode == "--bands") {
    print "quantity,h3_m,mean,std,members,converged,band,method,dev_pct,within10_from_h,within5_from_h"
    for (qi = 1; qi <= nall; qi++) { q = Q[qi]
      for (i = 1; i <= nh; i++) { k = q SUBSEP H[i]; if (!(k in mean)) continue
        printf "%s,%g,%.5g,%.3g,%d,%.5g,%.3g,%s,%.1f,%s,%s\n", q, H[i], mean[k], sd[k], n[k], conv[q], band[q], method[q],
          conv[q] ? 100 * (mean[k] - conv[q]) / conv[q] : 0, h10[q], h5[q] } }
    exit
  }
  print "# House loads: convergence study (pipelines/houses/study.sh)\n"
  printf "3D h:"; for (i = nh; i >= 1; i--) printf " %g (%d runs, %.0f s of CPU)", H[i], runs[H[i]], cpu[H[i]]; print ".\n"
  print "Mean +- standard deviation over the members (time steps perturbed by 1e-3) at each h; the converged"
  print "value is the finest h'"'"'s mean, its band from the grid-convergence index (GCI) of the three finest h"
  print "where they are monotone, with twice the finest h'"'"'s scatter.\n"
  printf "| quantity |"; for (i = nh; i >= 1; i--) printf " h = %g |", H[i]; print " converged +- band | method | within 10 % from h | within 5 % from h |"
  printf "|---|"; for (i = nh; i >= 1; i--) printf "---|"; print "---|---|---|---|"
  for (qi = 1; qi <= nall; qi++) { q = Q[qi]; label = q; sub(/:p10$/, ": peak 0.1 s (N)", label); sub(/:impulse$/, ": impulse (N s)", label)
    if (q ~ /^ratio:/) sub(/ \(N( s)?\)$/, "", label)
    printf "| %s |", label
    for (i = nh; i >= 1; i--) { k = q SUBSEP H[i]
      if (!(k in mean)) { printf " |"; continue }
      if (n[k] > 1) printf " %.3g +- %.2g |", mean[k], sd[k]; else printf " %.3g |", mean[k] }
    printf " %.3g +- %.2g | %s | %s | %s |\n", conv[q], band[q], method[q], h10[q], h5[q]
  }
  # cost against accuracy per h: what a user picks from
  print "\nCost against accuracy (the ratios to the traditional design: their largest distance from the"
  print "converged value, and whether every ratio lies within the converged band):\n"
  print "| 3D h | CPU per run (s) | largest ratio deviation | ratios within the band |"
  print "|---|---|---|---|"
  for (i = nh; i >= 1; i--) { worst = 0; inb = 1; any = 0; gci = 1
    for (ri = 1; ri <= nr; ri++) { q = R[ri]; k = q SUBSEP H[i]; if (!(k in mean) || !conv[q]) continue
      any = 1; dev = abs(mean[k] - conv[q]) / abs(conv[q]); if (dev > worst) worst = dev
      if (abs(mean[k] - conv[q]) > band[q]) inb = 0; if (method[q] !~ /^GCI/) gci = 0 }
    # a band taken from the differences between the h themselves holds the next h by construction
    verdict = (!gci && i > 1) ? "- (not every band from a GCI)" : (inb ? "yes" : "no")
    if (any) printf "| %g | %.0f | %.0f %% | %s |\n", H[i], cpu[H[i]] / runs[H[i]], 100 * worst, verdict }
}' "$csv"
}
if [ "$mode" = --means ]; then summary "$mode" "$cfg"; exit; fi
# the other configurations (inset != 0): their means at the reference's finest h widen its bands
others=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "inset") c = i; next } c && $c + 0 != 0 { print $c + 0 }' "$csv" | sort -gu)
om=$(for c in $others; do summary --means "$c"; done)
if [ -n "$mode" ]; then summary "$mode" "$cfg" "$om"; exit; fi
summary "" 0 "$om"
[ -n "$others" ] || exit 0
echo
echo "Every configuration against the converged values above (inset: the house's boundary particles set"
echo "that fraction of dx into the solid; the ratios to the traditional design: their largest distance from"
echo "the converged value, and whether every one lies within its band; the front wall's alone too):"
echo
echo "| inset | 3D h | CPU per run (s) | largest ratio deviation | ratios within the band | front-wall ratios within the band | traditional front wall vs converged |"
echo "|---|---|---|---|---|---|---|"
bands=$(summary --bands 0 "$om")
{ summary --means 0; echo "$om"; } | awk -F, -v bands="$bands" -v list="0 $others" '
  function abs(x) { return x < 0 ? -x : x }
  BEGIN { n = split(bands, L, "\n"); for (i = 2; i <= n; i++) { split(L[i], b, ","); cv[b[1]] = b[6]; bd[b[1]] = b[7] } }
  $1 == "quantity" { cfg = substr(list, 1, index(list " ", " ") - 1); list = substr(list, index(list " ", " ") + 1); next }
  { k = cfg SUBSEP $2; if (!(k in seen)) { seen[k] = 1; K[++nk] = k; cpu[k] = $6 }
    if ($1 == "traditional:front_wall:p10" && cv[$1]) tf[k] = 100 * ($3 - cv[$1]) / cv[$1]
    if ($1 !~ /^ratio:/ || !($1 in cv) || !cv[$1]) next
    dev = abs($3 - cv[$1]) / abs(cv[$1]); if (dev > worst[k]) worst[k] = dev
    if (abs($3 - cv[$1]) > bd[$1]) { out[k] = 1; if ($1 ~ /front_wall/) fout[k] = 1 } }
  END { for (i = 1; i <= nk; i++) { k = K[i]; split(k, a, SUBSEP)
    printf "| %g | %g | %.0f | %.0f %% | %s | %s | %s |\n", a[1], a[2], cpu[k], 100 * worst[k], out[k] ? "no" : "yes",
      fout[k] ? "no" : "yes", (k in tf) ? sprintf("%+.0f %%", tf[k]) : "-" } }'

