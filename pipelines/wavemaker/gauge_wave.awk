# One gauge's record (RUN/monitors/NAME.csv: time_s,eta_m) against a solitary wave of height H
# in depth d (eq. 9 in time at a fixed x: H sech^2(k c (t - t_c)), k = sqrt(3H / (4d^3)), c of eq. 10).
# Prints: level A t_c fwhm fwhm_theory rms_H rms_A, with
#   level  mean surface over t < t_still (still water before the wave)
#   A      highest 3-sample (0.03 s) running mean above the level
#   t_c    crest time: centroid of the record above A/2
#   fwhm   duration above A/2; fwhm_theory = 2 asech(sqrt(1/2)) / (k c) of the target H
#   rms_H  RMS of record - eq. 9 (target H, crest at t_c) over |t - t_c| < 2.5 / (k c), over H
#   rms_A  the same for the wave of the measured height A (its own k, c): the shape alone
# Variables: H, d, g, t_still; level_ref (optional): the still level, instead of the record's mean over
# t < t_still (a gauge the wave already covers at t = 0). Also printed: tail, the lowest surface after
# the crest (over the record's last part, t > t_c + fwhm), below the level, over H.
BEGIN { FS = "," }
NR > 1 && $2 != "nan" { n++; t[n] = $1; e[n] = $2; if ($1 < t_still) { sl += $2; ns++ } }
function sech2(x) { return 4 / (exp(x) + exp(-x))^2 }
function rms(h, tc,   k, c, s, m, i, th, w) {
  k = sqrt(3 * h / (4 * d^3)); c = sqrt(g * (d + h)); w = 2.5 / (k * c)
  for (i = 1; i <= n; i++) if (t[i] > tc - w && t[i] < tc + w) { th = h * sech2(k * c * (t[i] - tc)); s += (e[i] - level - th)^2; m++ }
  return m ? sqrt(s / m) : -1
}
END {
  level = level_ref != "" ? level_ref + 0 : sl / ns
  for (i = 2; i < n; i++) { es[i] = (e[i - 1] + e[i] + e[i + 1]) / 3; if (es[i] - level > A) { A = es[i] - level; im = i } }
  for (i = 2; i < n; i++) { w = es[i] - level - A / 2; if (w > 0) { sw += w; stw += w * t[i] } }
  tc = stw / sw
  for (i = im; i > 1 && es[i] - level > A / 2; i--) lo = t[i]
  for (i = im; i < n && es[i] - level > A / 2; i++) hi = t[i]
  k = sqrt(3 * H / (4 * d^3)); c = sqrt(g * (d + H))
  low = 0; after = 0
  for (i = 2; i < n; i++) if (t[i] > tc + (hi - lo)) { after++; if (level - es[i] > low) low = level - es[i] }
  if (after < 10) low = "nan"  # the record ends before the crest has passed
  printf "%.5f %.5f %.4f %.4f %.4f %.4f %.4f %s\n", level, A, tc, hi - lo, 2 * 0.881374 / (k * c), rms(H, tc) / H, rms(A, tc) / A, low == "nan" ? "nan" : sprintf("%.4f", low / H)
}
