# Medians of peer.csv (peer.sh) per code, configuration and h, and each sphcoast configuration
# against the peer at the same h: time to t = END (the peer's runtime over ours: > 1 is faster),
# particle-steps per second, time per ordered neighbour interaction (ours: fluid-fluid pairs of
# all passes; the peer's: its fluid particles' neighbours, boundary ones included) and peak RSS.
#   awk -F, -f peer_summary.awk peer.csv
function median(key, field,   i, j, t, m, v) {
  m = n[key]
  for (i = 1; i <= m; i++) v[i] = val[key, i, field]
  for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
  return m % 2 ? v[(m + 1) / 2] : 0.5 * (v[m / 2] + v[m / 2 + 1])
}
/^#/ { print; next }
$1 == "code" { next }
{
  key = $1 SUBSEP $2 SUBSEP $3
  if (!(key in n)) { order[++keys] = key; h[key] = $3; code[key] = $1; config[key] = $2 }
  k = ++n[key]
  for (f = 5; f <= 12; f++) val[key, k, f] = $f
  if (code[key] != "sphcoast") peer[$3] = key
}
END {
  printf "%-10s %-16s %8s %4s %6s %11s %12s %9s %7s %9s   %-9s %-9s %-9s %-9s\n", "code", "config", "h", "runs", "steps",
         "runtime_s", "p-steps/s", "ns/inter", "neighb", "rss_MB", "x_time", "x_p-step", "x_inter", "x_rss"
  for (q = 1; q <= keys; q++) {
    key = order[q]
    rt = median(key, 7); ps = median(key, 8); ns = median(key, 10); rss = median(key, 11) / 1024
    line = sprintf("%-10s %-16s %8s %4d %6d %11.3f %12.4g %9.2f %7.2f %9.1f", code[key], config[key], h[key], n[key],
                   val[key, 1, 6], rt, ps, ns, val[key, 1, 9], rss)
    p = peer[h[key]]
    if (code[key] == "sphcoast" && p != "")
      line = line sprintf("   x%-8.2f x%-8.2f x%-8.2f x%-8.2f", median(p, 7) / rt, ps / median(p, 8), median(p, 10) / ns,
                          rss / (median(p, 11) / 1024))
    print line
  }
}
