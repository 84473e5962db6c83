#!/bin/bash
# Side by side with a peer code (../shared/peer/README.md): the 3D dam break of dambreak3d.toml at
# each h, 1 thread, sphcoast's time schemes and SIMD paths and the peer's run alternated, REPEAT
# rounds; one CSV row per run with the load before it and the peak RSS.
#   pipelines/bench/peer.sh OUT_DIR PEER_CMD [H ...]
# PEER_CMD H runs the peer once at h = dp = H and prints one line
#   NAME,H,fluid_particles,steps,runtime_s,particle_steps_per_s,neighbours_per_fluid_particle
# (lines starting with # are skipped). sphcoast's runtime is its time loop (wall_s - output_s of
# perf.csv), the peer's what it reports. Env: BIN (build/tools), REPEAT (3), SCHEMES
# ("leapfrog verlet"), PATHS (the SIMD paths this CPU runs), END (0.02 s).
set -eu
OUT=${1:?usage: peer.sh OUT_DIR PEER_CMD [H ...]}
PEER=${2:?usage: peer.sh OUT_DIR PEER_CMD [H ...]}
shift 2
HS=${*:-0.0112 0.0072 0.004536}
BIN=${BIN:-build/tools}
REPEAT=${REPEAT:-3}
SCHEMES=${SCHEMES:-leapfrog verlet}
END=${END:-0.02}
PATHS=${PATHS:-$("$BIN/sphrun" --cpu-info | sed -n 's/^SIMD paths it runs: //p')}
mkdir -p "$OUT"
CSV=$OUT/peer.csv
{ "$BIN/sphrun" --cpu-info | sed 's/^/# host: /'; echo "# nproc: $(nproc)"; } > "$CSV"
echo "code,config,h,round,fluid_particles,steps,runtime_s,particle_steps_per_s,neighbours_per_particle,ns_per_interaction,peak_rss_kB,load1" >> "$CSV"
load() { cut -d' ' -f1 /proc/loadavg; }
for h in $HS; do
  "$BIN/sphgeom" pipelines/bench/dambreak3d.toml -o "$OUT/case_$h.h5" --set resolution.h="$h" > /dev/null 2>&1
  for k in $(seq "$REPEAT"); do
    for s in $SCHEMES; do
      for p in $PATHS; do
        l=$(load)
        rss=$( { /usr/bin/time -f "%M" "$BIN/sphrun" "$OUT/case_$h.h5" -o "$OUT/run" -q -t 1 --simd "$p" \
                  --set time.scheme="\"$s\"" --set physics.delta=0.1 --set time.end="$END" \
                  --set damping.enabled=false > /dev/null; } 2>&1 | tail -1)
        awk -F, -v h="$h" -v k="$k" -v c="$s/$p" -v rss="$rss" -v l="$l" 'NR == 2 {
          t = $6 - $12; ps = $3 * $5 / t;
          printf "sphcoast,%s,%s,%d,%d,%d,%.4f,%.4g,%.2f,%.2f,%s,%s\n", c, h, k, $3, $5, t, ps, $4, 1e9 / (ps * $4), rss, l
        }' "$OUT/run/perf.csv" >> "$CSV"
        tail -1 "$CSV"
      done
    done
    l=$(load)
    line=$( { /usr/bin/time -f "RSS %M" $PEER "$h"; } 2>&1 | grep -v '^#')
    rss=$(echo "$line" | awk '/^RSS/ {print $2}')
    echo "$line" | grep -v '^RSS' | awk -F, -v k="$k" -v rss="$rss" -v l="$l" '{
      printf "%s,peer,%s,%d,%d,%d,%.4f,%.4g,%.2f,%.2f,%s,%s\n", $1, $2, k, $3, $4, $5, $6, $7, ($7 > 0 ? 1e9 / ($6 * $7) : 0), rss, l
    }' >> "$CSV"
    tail -1 "$CSV"
  done
done
