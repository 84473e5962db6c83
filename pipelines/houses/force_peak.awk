# Peak of a force history (a monitor CSV, or bodies.csv) smoothed by a centred moving average of
# width w seconds, and its noise. The force of eq. (8) is sampled every step and is spiky (single
# particles entering r0 of a wall), so the peak a structure feels is that of the average.
# Usage: awk -F, -v c=COLUMN -v w=0.02 [-v t0=T -v t1=T] -f force_peak.awk FILE
# Prints: peak_of_average time_of_it raw_peak time_of_it noise rise, where noise is the RMS of
# the force about its moving average over the samples whose average exceeds 10 % of the peak,
# divided by the peak (0 = smooth), and rise the first time the average reaches frac (default
# 0.2) of its peak. Samples outside [t0, t1] (if given) are left out.
NR > 1 && (t0 == "" || $1 + 0 >= t0 + 0) && (t1 == "" || $1 + 0 <= t1 + 0) { n++; t[n] = $1; f[n] = $c + 0 }
END {
  lo = 1; hi = 0; s = 0; best = -1e30; bt = 0; raw = -1e30; rt = 0
  for (i = 1; i <= n; i++) {
    while (hi < n && t[hi + 1] <= t[i] + w / 2) { hi++; s += f[hi] }
    while (t[lo] < t[i] - w / 2) { s -= f[lo]; lo++ }
    m[i] = s / (hi - lo + 1); if (m[i] > best) { best = m[i]; bt = t[i] }
    if (f[i] > raw) { raw = f[i]; rt = t[i] }
  }
  q = 0; k = 0; rise = "nan"
  if (frac == "") frac = 0.2
  for (i = 1; i <= n; i++) {
    if (m[i] > 0.1 * best) { q += (f[i] - m[i]) ^ 2; k++ }
    if (rise == "nan" && m[i] >= frac * best) rise = t[i]
  }
  print best, bt, raw, rt, (k > 0 && best > 0 ? sqrt(q / k) / best : "nan"), rise
}
