# The strongest frequency of a gauge record (time_s,eta_m) over t1 <= t < t2: the DFT power scanned
# from f1 to f2 Hz in steps of df. Prints the frequency (Hz) and the mean level (m).
# Usage: awk -v t1=1 -v t2=12 -v f1=0.5 -v f2=2 -v df=0.001 -f slosh_peak.awk gauge.csv
BEGIN { FS = "," }
FNR > 1 && $2 != "nan" && $1 >= t1 && $1 < t2 { n++; t[n] = $1; e[n] = $2; s += $2 }
END {
  m = s / n; pi = atan2(0, -1); best = -1
  for (f = f1; f <= f2 + 1e-12; f += df) {
    w = 2 * pi * f; c = 0; q = 0
    for (i = 1; i <= n; i++) { c += (e[i] - m) * cos(w * t[i]); q += (e[i] - m) * sin(w * t[i]) }
    if (c * c + q * q > best) { best = c * c + q * q; fb = f }
  }
  printf "%.4f %.5f\n", fb, m
}
