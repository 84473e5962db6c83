#!/usr/bin/env bash
# The three load measures of one force history (a monitor CSV): the peak of a 0.1 s moving average,
# the impulse over the record and the peak of a 0.02 s moving average (force_peak.awk, impulse.awk).
# Usage: part_loads.sh FILE COLUMN   (prints "p10 impulse p02")
set -euo pipefail
here=$(dirname "$0")
p10=$(awk -F, -v c="$2" -v w=0.1 -f "$here/force_peak.awk" "$1" | cut -d' ' -f1)
imp=$(awk -F, -v c="$2" -f "$here/impulse.awk" "$1")
p02=$(awk -F, -v c="$2" -v w=0.02 -f "$here/force_peak.awk" "$1" | cut -d' ' -f1)
echo "$p10 $imp $p02"
