# When a force history starts to rise: the first time its centred moving average (width w
# seconds, as in force_peak.awk) reaches frac (default 0.2) of the average's peak.
# Usage: awk -F, -v c=COLUMN -v w=0.02 [-v frac=0.2] -f force_rise.awk FILE
# Prints: rise_time peak_time (of the average)
NR > 1 { n++; t[n] = $1; f[n] = $c + 0 }
END {
  if (frac == "") frac = 0.2
  lo = 1; hi = 0; s = 0; best = -1e30; bt = 0
  for (i = 1; i <= n; i++) {
    while (hi < n && t[hi + 1] <= t[i] + w / 2) { hi++; s += f[hi] }
    while (t[lo] < t[i] - w / 2) { s -= f[lo]; lo++ }
    m[i] = s / (hi - lo + 1); if (m[i] > best) { best = m[i]; bt = t[i] }
  }
  for (i = 1; i <= n; i++) if (m[i] >= frac * best) { print t[i], bt; exit }
  print "nan", bt
}
