#!/usr/bin/env bash
# Compare the flood-wave run with the Yeh & Petroff data (Section 5, Fig. 6).
# Usage: compare.sh RUN_DIR REF_DIR OUT_DIR [BIN_S] [THRESHOLD_N]
# The digitised data are unsorted scatter (CR line ends, one or two tabs between the columns):
# they are sorted by time and averaged in bins of BIN_S seconds (default 0.05 s; a bin's time is
# its centre). The simulated series (force every step, probes every 5 ms) are averaged in the
# same bins after the time shift. Time shift: the experiment's t = 0 is not the gate opening,
# so the simulation is shifted by the difference of the bore's arrival: the first time the force
# exceeds THRESHOLD_N (default 10 N, about 40 % of the peak), both binned the same way in 0.02 s bins (the
# per-step force is noisy, and at coarse resolution a thick wet bed gives a few N before the
# bore; the first bin above the threshold, by its centre), for the velocity the first time the probe reads
# vx > 0.5 m/s against the first data point. errors.csv: peaks (binned), their times
# (shifted), RMS of sim - data over the bins where both exist.
set -euo pipefail
run=$1; ref=$2; out=$3; bin=${4:-0.05}; thr=${5:-10}
mkdir -p "$out"
binned() {  # file [bin] -> t_centre,mean,n
  tr -d '\r' < "$1" | awk 'NF >= 2 {print $1, $2}' | sort -g -k1,1 |
    awk -v b="${2:-$bin}" '{k = int(($1 + 1e-9) / b); if ($1 < 0) k = -1; s[k] += $2; n[k]++; if (!(k in seen)) {seen[k] = 1; ks[++m] = k}}
      END {print "t_s,value,n"; for (i = 1; i <= m; i++) {k = ks[i]; if (k >= 0) printf "%.4f,%.5g,%d\n", (k + 0.5) * b, s[k] / n[k], n[k]}}'
}
for f in force_anuga force_raad_bidoae velocity_raad_bidoae; do  # sorted copies as CSV, for the plots
  { echo "t_s,value"; tr -d '\r' < "$ref/$f.txt" | awk 'NF >= 2 {print $1 "," $2}' | sort -t, -g -k1,1; } > "$out/ref_${f}_sorted.csv"
done
binned "$ref/force_anuga.txt" > "$out/ref_force_anuga_binned.csv"
binned "$ref/force_raad_bidoae.txt" > "$out/ref_force_raad_binned.csv"
binned "$ref/velocity_raad_bidoae.txt" > "$out/ref_velocity_raad_binned.csv"

# arrival times
abin=0.02  # finer bins for the arrival time
t_ref_f=$(binned "$ref/force_anuga.txt" $abin | awk -F, -v thr="$thr" 'NR > 1 && $2 > thr {print $1; exit}')
t_sim_f=$(awk -F, -v b="$abin" 'NR > 1 && $1 >= 0 {k = int(($1 + 1e-9) / b); s[k] += $2; n[k]++; if (k > m) m = k}
  END {for (k = 0; k <= m; k++) if (n[k] && s[k] / n[k] > thr) {printf "%.4f\n", (k + 0.5) * b; exit}}' thr="$thr" \
  "$run/monitors/column_force.csv")
t_ref_v=$(tr -d '\r' < "$ref/velocity_raad_bidoae.txt" | awk 'NF >= 2 {print $1}' | sort -g | head -1)
t_sim_v=$(awk -F, 'NR > 1 && $2 != "nan" && $2 > 0.5 {print $1; exit}' "$run/monitors/probe_paper.csv")
: "${t_sim_f:?the binned column force never exceeded the threshold}"
: "${t_sim_v:=nan}"
shift_f=$(awk -v a="$t_sim_f" -v b="$t_ref_f" 'BEGIN{printf "%.4f", a - b}')
shift_v=$(awk -v a="$t_sim_v" -v b="$t_ref_v" 'BEGIN{if (a == "nan") print "nan"; else printf "%.4f", a - b}')

# simulated series, shifted, raw and binned
awk -F, -v s="$shift_f" 'NR == 1 {print "time_s,time_shifted_s,Fx_N"; next} {printf "%s,%.6f,%s\n", $1, $1 - s, $2}' \
  "$run/monitors/column_force.csv" > "$out/force_sim.csv"
for p in paper pysph; do
  sv=$shift_v; [ "$sv" = nan ] && sv=$shift_f
  awk -F, -v s="$sv" 'NR == 1 {print "time_s,time_shifted_s,vx_m_s"; next} {printf "%s,%.6f,%s\n", $1, $1 - s, $2}' \
    "$run/monitors/probe_$p.csv" > "$out/velocity_sim_$p.csv"
done
binsim() {  # csv (col 2 shifted time, col 3 value) -> binned
  awk -F, -v b="$bin" 'NR > 1 && $3 != "nan" && $2 >= 0 {k = int(($2 + 1e-9) / b); s[k] += $3; n[k]++; if (k > m) m = k}
    END {print "t_s,value,n"; for (k = 0; k <= m; k++) if (n[k]) printf "%.4f,%.5g,%d\n", (k + 0.5) * b, s[k] / n[k], n[k]}' "$1"
}
binsim "$out/force_sim.csv" > "$out/force_sim_binned.csv"
binsim "$out/velocity_sim_paper.csv" > "$out/velocity_sim_paper_binned.csv"
binsim "$out/velocity_sim_pysph.csv" > "$out/velocity_sim_pysph_binned.csv"

errs() {  # quantity probe sim_binned ref_binned shift
  awk -F, -v q="$1" -v pr="$2" -v sh="$5" -v rf="$(basename "$4")" '
    FNR == 1 {f++; next}
    f == 1 {S[$1] = $2; if (ps == "" || $2 > ps) {ps = $2; pts = $1}}
    f == 2 {R[$1] = $2; if (pr_ == "" || $2 > pr_) {pr_ = $2; ptr = $1}}
    END {n = 0; e = 0; for (t in R) if (t in S) {n++; e += (S[t] - R[t]) ^ 2}
         printf "%s,%s,%s,%s,%.4g,%.3f,%.4g,%.3f,%.4g,%d\n", q, pr, rf, sh, ps, pts, pr_, ptr, n ? sqrt(e / n) : "nan", n}' "$3" "$4"
}
{
  echo "quantity,probe,reference,time_shift_s,sim_peak,sim_peak_time_s,ref_peak,ref_peak_time_s,rms_error,bins"
  errs force_N column "$out/force_sim_binned.csv" "$out/ref_force_anuga_binned.csv" "$shift_f"
  errs force_N column "$out/force_sim_binned.csv" "$out/ref_force_raad_binned.csv" "$shift_f"
  errs vx_m_s paper_0.754_0.31 "$out/velocity_sim_paper_binned.csv" "$out/ref_velocity_raad_binned.csv" "$shift_v"
  errs vx_m_s pysph_0.814_0.305 "$out/velocity_sim_pysph_binned.csv" "$out/ref_velocity_raad_binned.csv" "$shift_v"
} > "$out/errors.csv"
{
  echo "time shift (sim - data): force ${shift_f} s (first ${abin} s bin with mean force > ${thr} N: sim ${t_sim_f} s, data ${t_ref_f} s; the ANUGA set)"
  echo "time shift (sim - data): velocity ${shift_v} s (first vx > 0.5 m/s at the paper's probe: sim ${t_sim_v} s; first data point ${t_ref_v} s)"
  echo "bins: ${bin} s"
} > "$out/time_shift.txt"
cat "$out/time_shift.txt"; column -s, -t "$out/errors.csv"
