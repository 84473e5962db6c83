# Summary of bench.csv (see bench.mk): per case and thread count the medians over the repeated
# runs, and the speed-up of 2 threads over 1, of the whole run (wall) and of the time
# stepping alone (wall less the frame output, which is serial: HDF5 + deflate); and the
# ceiling of that speed-up, 2 x the 1-thread stepping time over that of two 1-thread runs side
# by side (threads "1+1"). Then, per case, the medians of each phase per time step on 1 and
# 2 threads and their ratio: where a 2-thread run loses its time.
function median(a, n,    i, j, t) {
  for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
  return n % 2 ? a[(n + 1) / 2] : 0.5 * (a[n / 2] + a[n / 2 + 1])
}
BEGIN { FS = "," }
NR > 1 {
  k = $1 SUBSEP $2; n[k]++; cases[$1] = 1; threads[$2] = 1
  ps[k, n[k]] = $9; pr[k, n[k]] = $10; wall[k, n[k]] = $8; step[k, n[k]] = $8 - $14
  N[k] = $4; B[k] = $17; M[k] = $16
  for (f = 11; f <= 15; f++) ph[k, f, n[k]] = $f / $7 * 1e6
}
END {
  printf "%-11s %7s %9s %16s %14s %8s %10s %8s %9s %9s\n", "case", "threads", "particles", "particle-steps/s",
         "pairs/s", "wall_s", "output_s", "B/part", "peak_MB", "speed-up"; fflush()
  for (c in cases) for (t in threads) {
    k = c SUBSEP t; if (!(k in n)) continue
    for (i = 1; i <= n[k]; i++) { a[i] = ps[k, i] } mps = median(a, n[k])
    for (i = 1; i <= n[k]; i++) { a[i] = pr[k, i] } mpr = median(a, n[k])
    for (i = 1; i <= n[k]; i++) { a[i] = wall[k, i] } mw[k] = median(a, n[k])
    for (i = 1; i <= n[k]; i++) { a[i] = step[k, i] } msw[k] = median(a, n[k])
    line[k] = sprintf("%-11s %7s %9s %16.4g %14.4g %8.3f %10.3f %8s %9s", c, t, N[k], mps, mpr, mw[k], mw[k] - msw[k], B[k], M[k])
  }
  for (k in line) {
    split(k, ck, SUBSEP); k1 = ck[1] SUBSEP 1
    if (ck[2] ~ /^cpu/) continue
    kp = ck[1] SUBSEP "1+1"
    su = (ck[2] == 2 && (k1 in mw)) ? sprintf("x%.2f wall, x%.2f stepping", mw[k1] / mw[k], msw[k1] / msw[k]) : ""
    if (ck[2] == 2 && (kp in msw)) su = su sprintf(" (ceiling x%.2f)", 2 * msw[k1] / msw[kp])
    if (ck[2] == "1+1" && (k1 in msw)) su = sprintf("each at x%.2f of one alone", msw[k1] / msw[kp])
    print line[k], su | "sort"
  }
  close("sort")
  # the cores alone (threads "cpu0", "cpu1"): how unequal they are, and the 2-thread ceiling
  # that follows for a perfectly balanced run
  for (c in cases) {
    k0 = c SUBSEP "cpu0"; k1 = c SUBSEP "cpu1"
    if (!(k0 in msw) || !(k1 in msw)) continue
    fast = msw[k0] < msw[k1] ? msw[k0] : msw[k1]; slow = msw[k0] < msw[k1] ? msw[k1] : msw[k0]
    printf "\n%s, one thread pinned to each core: cpu0 %.3f s, cpu1 %.3f s stepping (medians); the slower core " \
           "takes x%.2f the time of the faster, so a 2-thread run balanced perfectly over them is at most x%.2f the " \
           "faster core alone\n", c, msw[k0], msw[k1], slow / fast, 1 + fast / slow
  }
  split("neighbour forces integration output other", pname, " ")
  printf "\nper time step (us):\n%-11s %-12s %14s %14s %8s\n", "case", "phase", "1 thread", "2 threads", "ratio"
  for (c in cases) {
    k1 = c SUBSEP 1; k2 = c SUBSEP 2
    if (!(k1 in n) || !(k2 in n)) continue
    for (f = 11; f <= 15; f++) {
      for (i = 1; i <= n[k1]; i++) { a[i] = ph[k1, f, i] } m1 = median(a, n[k1])
      for (i = 1; i <= n[k2]; i++) { a[i] = ph[k2, f, i] } m2 = median(a, n[k2])
      printf "%-11s %-12s %14.1f %14.1f %8s\n", c, pname[f - 10], m1, m2, (m2 > 0 ? sprintf("x%.2f", m1 / m2) : "-") | "sort"
    }
  }
  close("sort")
}
