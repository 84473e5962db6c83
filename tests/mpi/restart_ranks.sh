#!/usr/bin/env bash
# A run restarted on another number of ranks goes on as on one process: the 2D solitary case (its
# falling block, 1.6 k fluid particles) on one process to t = 0.3 s, against the same run on 2
# ranks to 0.15 s, restarted on 3 ranks to 0.3 s, and against 2 ranks to 0.15 s restarted on one
# process; energy.csv and bodies.csv (every step of the block) must be the same bytes.
# Usage: restart_ranks.sh BIN_DIR SOURCE_DIR MPIEXEC
set -euo pipefail
BIN=$1 SRC=$2 MPIEXEC=$3
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
"$BIN/sphgeom" "$SRC/pipelines/solitary/solitary.toml" -o "$W/case.h5" --set resolution.h=0.02 \
  --set damping.min_time=0.05 --set damping.max_time=0.1 --set output.interval=0.05 > /dev/null
run() { "$@" -t 1 -q --set checkpoint.every_steps=100; }
mpi() { local n=$1; shift; "$MPIEXEC" -n "$n" --oversubscribe "$@"; }
run "$BIN/sphrun" "$W/case.h5" -o "$W/one" --set time.end=0.3
run mpi 2 "$BIN/sphrun" "$W/case.h5" -o "$W/two_three" --set time.end=0.15
ls "$W/two_three/checkpoints/"*.h5 > /dev/null
run mpi 3 "$BIN/sphrun" "$W/case.h5" -o "$W/two_three" --set time.end=0.3 --restart
run mpi 2 "$BIN/sphrun" "$W/case.h5" -o "$W/two_one" --set time.end=0.15
run "$BIN/sphrun" "$W/case.h5" -o "$W/two_one" --set time.end=0.3 --restart
status=0
for r in two_three two_one; do
  for f in energy.csv bodies.csv; do
    if cmp -s "$W/one/$f" "$W/$r/$f"; then
      echo "$r: $f the same as on one process ($(wc -l < "$W/$r/$f") lines)"
    else
      echo "$r: $f differs from one process's:"; diff "$W/one/$f" "$W/$r/$f" | head -5; status=1
    fi
  done
done
grep -h "restart from" "$W/two_three/run.log" "$W/two_one/run.log"
exit $status
