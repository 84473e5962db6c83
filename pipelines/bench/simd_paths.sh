#!/usr/bin/env bash
# The SIMD paths of the pair passes (sphrun --simd) on one case, 1 thread, alternated:
#   simd_paths.sh BIN CASE.h5 OUTDIR REPEAT [sphrun options...]
# writes OUTDIR/simd.csv (path, run, then perf.csv's columns) and prints the medians per path:
# particle-steps/s and ns per ordered neighbour interaction (wall time over the pairs, both
# passes included, as pipelines/bench/README.md defines it). Never fails on a timing.
set -euo pipefail
BIN=$1 CASE=$2 OUT=$3 REPEAT=$4
shift 4
mkdir -p "$OUT"
read -ra paths <<< "$("$BIN/sphrun" --cpu-info | sed -n 's/^SIMD paths it runs: //p')"
echo "SIMD paths this CPU runs: ${paths[*]}"
echo "path,run,threads,particles,fluid_particles,neighbours_per_particle,steps,wall_s,particle_steps_per_s,pair_interactions_per_s,neighbour_s,forces_s,integration_s,output_s,other_s,peak_rss_MB,bytes_per_particle" > "$OUT/simd.csv"
for k in $(seq "$REPEAT"); do
  for p in "${paths[@]}"; do
    "$BIN/sphrun" "$CASE" -o "$OUT/run_simd" -q -t 1 --simd "$p" "$@"
    echo "$p,$k,$(tail -1 "$OUT/run_simd/perf.csv")" >> "$OUT/simd.csv"
  done
done
awk -F, 'function median(a, n,  i, j, t) {
    for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
    return n % 2 ? a[(n + 1) / 2] : 0.5 * (a[n / 2] + a[n / 2 + 1]) }
  NR > 1 { n[$1]++; ps[$1, n[$1]] = $9; ns[$1, n[$1]] = 1e9 / $10; order[$1] = NR }
  END {
    printf "%-8s %5s %16s %16s\n", "path", "runs", "particle-steps/s", "ns/interaction"
    for (p in n) {
      for (i = 1; i <= n[p]; i++) a[i] = ps[p, i]; m1 = median(a, n[p])
      for (i = 1; i <= n[p]; i++) a[i] = ns[p, i]; m2 = median(a, n[p])
      printf "%-8s %5d %16.4g %16.1f\n", p, n[p], m1, m2
    }
  }' "$OUT/simd.csv" | sort -k3 -g
rm -rf "$OUT/run_simd"
