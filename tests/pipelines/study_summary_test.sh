#!/usr/bin/env bash
# pipelines/houses/study_summary.sh (the house loads' convergence bands) on a made-up study.csv whose
# loads follow f(h) = f0 + C h^p with a known limit f0 and a round-off scatter of +-0.01 N: the
# observed order is found (2 and 1), the converged value's band holds the limit, the ratio to the
# traditional design is the ratio of the means, the tolerance columns name the coarsest h from which
# the means lie within 10 % and 5 %, and a series that goes up and down is reported as not monotone.
set -euo pipefail
src=$1
work=$2/test_scratch/pipelines/study_summary
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
awk 'BEGIN { print "h3_m,design,member,cpu_s,particles,front_p10_N,front_impulse_Ns,front_p02_N,roof_p10_N,roof_impulse_Ns,roof_p02_N"
  split("0.015 0.01 0.0075 0.005", H, " "); split("1 -1 1 1", W, " ")
  for (i = 1; i <= 4; i++) for (k = 0; k < 2; k++) { h = H[i]; e = (k ? 0.01 : -0.01)
    printf "%s,traditional,%d,10,1000,%.6f,%.6f,40,%.6f,%.6f,15\n", h, k, 25 - 20000 * h * h + e, 6.4 + 5 * h, 8 + W[i] * 0.5, 1.0
    printf "%s,modified,%d,10,1000,%.6f,%.6f,20,%.6f,%.6f,8\n", h, k, 10 + 4000 * h * h + e, 2.9, 4, 0.8 } }' > "$work/study.csv"
out=$(bash "$src/pipelines/houses/study_summary.sh" "$work/study.csv")
echo "$out"
bands=$(bash "$src/pipelines/houses/study_summary.sh" "$work/study.csv" --bands)
row() { echo "$bands" | awk -F, -v q="$1" -v h="$2" '$1 == q && $2 == h'; }
# front wall: order 2, limit 25 inside converged +- band, band narrower than 1 N
r=$(row traditional:front_wall:p10 0.005)
[[ "$r" == *"observed order 2.0"* ]] || fail "order 2 not found: $r"
echo "$r" | awk -F, '{ exit !($6 - $7 <= 25 && 25 <= $6 + $7 && $7 < 1) }' || fail "band does not hold the limit 25: $r"
# impulse: first order over unequal refinement ratios (1.5, 1.33)
[[ "$(row traditional:front_wall:impulse 0.005)" == *"observed order 1.0"* ]] || fail "order 1 not found: $(row traditional:front_wall:impulse 0.005)"
# ratio modified / traditional at h = 0.01: (10 + 0.4) / (25 - 2)
echo "$(row ratio:modified:front_wall:p10 0.01)" | awk -F, '{ exit !(($3 - 10.4 / 23) ^ 2 < 1e-8) }' || fail "ratio at 0.01: $(row ratio:modified:front_wall:p10 0.01)"
# 25 - 20000 h^2 is within 10 % of 24.5 (+- scatter) from h = 0.01 (23.0), within 5 % from 0.0075 (23.875)
echo "$out" | grep -q '^| traditional:front_wall: peak 0.1 s (N) |.*| 0.01 | 0.0075 |$' || fail "tolerance columns of the front wall"
# the roof goes 8.5, 7.5, 8.5, 8.5: not monotone
[[ "$(row traditional:roof:p10 0.005)" == *"not monotone"* ]] || fail "roof not reported as not monotone: $(row traditional:roof:p10 0.005)"
# a second configuration (column inset) against the reference's (inset 0) converged values
awk -F, 'BEGIN { OFS = "," } NR == 1 { $5 = $5 ",inset"; print; next } { $5 = $5 ",0"; print }' "$work/study.csv" > "$work/study2.csv"
awk 'BEGIN { for (k = 0; k < 2; k++) { e = (k ? 0.001 : -0.001)
    printf "0.01,traditional,%d,10,1000,0.5,%.6f,6.425,40,8.5,1.0,15\n", k, 24.5 + e
    printf "0.01,modified,%d,10,1000,0.5,%.6f,2.9,20,4,0.8,8\n", k, 10.1 + e
    printf "0.015,traditional,%d,10,1000,0.5,%.6f,6.425,40,8.5,1.0,15\n", k, 24.5 + e
    printf "0.015,modified,%d,10,1000,0.5,%.6f,2.9,20,4,0.8,8\n", k, 13 + e } }' >> "$work/study2.csv"
out2=$(bash "$src/pipelines/houses/study_summary.sh" "$work/study2.csv")
echo "$out2" | tail -6
[ "$(bash "$src/pipelines/houses/study_summary.sh" "$work/study2.csv" --bands)" = "$bands" ] || fail "the reference's bands changed with a second configuration"
bash "$src/pipelines/houses/study_summary.sh" "$work/study2.csv" --means 0.5 |
  awk -F, '$1 == "ratio:modified:front_wall:p10" && $2 == 0.01 { f = ($3 - 10.1 / 24.5) ^ 2 < 1e-8 } END { exit !f }' ||
  fail "inset 0.5: ratio at h = 0.01"
echo "$out2" | grep -q '^| 0.5 | 0.01 | 10 | [0-9]* % | yes | yes | +0 % |$' || fail "inset 0.5 at h = 0.01 not within the bands"
echo "$out2" | grep -q '^| 0.5 | 0.015 | 10 | [0-9]* % | no | no | +0 % |$' || fail "inset 0.5 at h = 0.015 not outside the bands"
# the other configuration at the reference's finest h widens the band by its distance (1.5 N here):
# sqrt(band^2 + 1.5^2) with the band below 1 N (checked above)
{ cat "$work/study2.csv"; printf '0.005,traditional,0,10,1000,0.5,26,6.425,40,8.5,1.0,15\n0.005,modified,0,10,1000,0.5,10.1,2.9,20,4,0.8,8\n'; } > "$work/study3.csv"
r3=$(bash "$src/pipelines/houses/study_summary.sh" "$work/study3.csv" --bands | awk -F, '$1 == "traditional:front_wall:p10" && $2 == 0.005')
echo "$r3" | awk -F, '{ exit !($7 >= 1.5 && $7 < 1.81) }' || fail "the model term of the band: $r3"
[[ "$r3" == *"+ the other configuration at h = 0.005 (26)"* ]] || fail "the model term not named: $r3"
echo "ok"
