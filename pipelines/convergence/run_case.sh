#!/usr/bin/env bash
# One run of the convergence study (convergence.mk) and its row of results/convergence/table.csv.
# Usage: run_case.sh NAME OUT_DIR BIN_DIR [THREADS]
# NAME = <case>_<variant>_h<h>:
#   case     sol2d (pipelines/solitary/solitary.toml, 38.2 kg), sol3d (solitary3d.toml beside this
#            script), house (pipelines/houses/houses.toml, traditional design)
#   variant  base; hdx1.3 (h/dx = 1.3: h kept, dx = h/1.3); wendland (Wendland C2 kernel);
#            cfl0.125, cfl0.5 (time.cfl); particles (the tank's bed and end walls as boundary
#            particles instead of analytic planes, sol2d only); delta0.1 (delta-SPH on); sym (house
#            only: half the flume about its centreline y = 0.2, mirror ghosts)
# Writes OUT_DIR/row.csv (the columns of HEADER below; wall_s and cpu_s from /usr/bin/time -v: on a
# shared machine the wall time includes waiting for a core, the CPU time does not) and keeps the tools' outputs beside it;
# the frames are deleted after the analysis unless CONV_KEEP_FRAMES=1. A run that blows up
# gives a row with status "blowup" (its error in OUT_DIR/run/run.log) and does not fail the make.
set -euo pipefail
HEADER="name,case,variant,dim,h_m,particles,fluid,damping_steps,steps,wall_s,cpu_s,peak_mem_mb,est_particles,est_steps,est_mem_mb,est_wall_s,A_over_d,A_over_d_paper,A_over_d_eq12,V_rms_eq11,profile_rms_over_A,block_force_noise,front_peak_N,front_raw_peak_N,front_noise,roof_peak_N,roof_noise,lift_lag_s,status"
[ "${1:-}" = "--header" ] && { echo "$HEADER"; exit 0; }
name=$1; dir=$2; BIN=$3; threads=${4:-1}
here=$(cd "$(dirname "$0")" && pwd)

cas=${name%%_*}; rest=${name#*_}; variant=${rest%_h*}; h=${name##*_h}
[ -n "$h" ] && [ "$h" != "$name" ] || { echo "run_case: '$name' is not <case>_<variant>_h<h>" >&2; exit 2; }
sets=(--set "resolution.h=$h")
case $cas in
  sol2d) toml=pipelines/solitary/solitary.toml; kind=solitary; dim=2 ;;
  sol3d) toml=$here/solitary3d.toml; kind=solitary; dim=3 ;;
  house) toml=pipelines/houses/houses.toml; kind=house; dim=3 ;;
  *) echo "run_case: unknown case '$cas' in '$name'; allowed: sol2d, sol3d, house" >&2; exit 2 ;;
esac
case $variant in
  base) ;;
  hdx1.3) sets+=(--set resolution.h_over_dx=1.3) ;;
  wendland) sets+=(--set 'physics.kernel="wendland_c2"') ;;
  cfl0.125|cfl0.5) sets+=(--set "time.cfl=${variant#cfl}") ;;
  delta0.1) sets+=(--set physics.delta=0.1) ;;
  dummy) sets+=(--set 'physics.boundary="dummy"') ;;               # pipelines/boundary/README.md
  analytic) sets+=(--set 'body[0].representation="analytic"') ;;   # the block as analytic faces
  sym)                                                               # half the flume, mirror ghosts
    [ "$cas" = house ] || { echo "run_case: variant 'sym' is for house only" >&2; exit 2; }
    sets+=(--set 'domain.symmetry_axis="y"' --set domain.symmetry_at=0.2) ;;
  particles)
    [ "$cas" = sol2d ] || { echo "run_case: variant 'particles' is for sol2d only" >&2; exit 2; }
    sets+=(--set 'wall[0].type="patch"' --set 'wall[0].representation="particles"' --set 'wall[0].edges=[[3.0, 0]]'
           --set 'wall[1].type="patch"' --set 'wall[1].representation="particles"' --set 'wall[1].edges=[[0, 1.0]]'
           --set 'wall[2].type="patch"' --set 'wall[2].representation="particles"' --set 'wall[2].edges=[[0, 1.0]]') ;;
  *) echo "run_case: unknown variant '$variant' in '$name'; allowed: base, hdx1.3, wendland, cfl0.125, cfl0.5, particles, delta0.1, dummy, analytic, sym" >&2
     exit 2 ;;
esac

mkdir -p "$dir"
"$BIN/sphgeom" "$toml" -o "$dir/case.h5" --threads "$threads" "${sets[@]}" > "$dir/sphgeom.txt"
est=$(grep '^estimate:' "$dir/sphgeom.txt")
kv() { echo "$est" | awk -v k="$1" '{ for (i = 2; i < NF; i += 2) if ($i == k) print $(i + 1) }'; }
est_particles=$(kv particles); est_steps=$(awk -v a="$(kv damping_steps)" -v b="$(kv steps)" 'BEGIN { print a + b }')
est_mem=$(kv memory_mb); est_wall=$(kv wall_s)

rc=0
/usr/bin/time -v "$BIN/sphrun" "$dir/case.h5" -o "$dir/run" -q -t "$threads" 2> "$dir/time.txt" || rc=$?
status=ok
[ $rc -eq 0 ] || status=$([ $rc -eq 4 ] && echo blowup || echo "fail$rc")
log=$dir/run/run.log
wall=$(awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, p, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + p[i]; print s }' "$dir/time.txt")
cpu=$(awk -F': ' '/User time|System time/ { s += $2 } END { printf "%.2f", s }' "$dir/time.txt")
mem=$(awk -F': ' '/Maximum resident set size/ { printf "%.1f", $2 / 1024 }' "$dir/time.txt")
# particles at the start, from the "active:" line (fluid, wall particles, rigid bodies' particles)
fluid=$(grep -m1 '^active:' "$log" | grep -oE 'fluid [0-9]+ particles' | grep -oE '[0-9]+' || echo nan)
particles=$(grep -m1 '^active:' "$log" | awk -v f="$fluid" '{ n = f
  if (match($0, /wall particles [0-9]+/)) n += substr($0, RSTART + 15, RLENGTH - 15)
  if (match($0, /\([0-9]+ particles\)/)) n += substr($0, RSTART + 1, RLENGTH - 12)
  print n }')
dsteps=$(grep -oE '^damping phase: [0-9.]+ s in [0-9]+ steps' "$log" | grep -oE '[0-9]+ steps' | grep -oE '[0-9]+' || echo 0)
steps=$(grep -oE '^done: [0-9]+ steps' "$log" | grep -oE '[0-9]+' || echo nan)

Ad=nan; Ad_paper=0.48; Ad_eq12=nan; Vrms=nan; prof=nan; bnoise=nan; fpeak=nan; fraw=nan; fnoise=nan; rpeak=nan; rnoise=nan; lag=nan
if [ $status = ok ] && [ $kind = solitary ]; then
  y=(); [ $dim = 3 ] && y=(--y 0.2)
  # Table 1 and eq. (12) (M/W = 38.2 / 0.4 kg/m, L = 0.3 m, d = 0.21 m)
  "$BIN/sphpost" wave "$dir/run" -o "$dir/wave.csv" --summary "$dir/wave_summary.csv" "${y[@]}" > "$dir/wave_summary.txt" || true
  Ad=$(awk -F, 'NR == 2 { print $2 }' "$dir/wave_summary.csv" 2> /dev/null || echo nan); Ad=${Ad:-nan}
  Ad_eq12=$(awk 'BEGIN { m = 38.2 / 0.4; printf "%.4f", 3 * exp(2 / 3 * log(m / (40 * 1000 * 0.3 * 0.21))) * exp(2 / 3 * log(0.3 / 0.21)) }')
  # Fig. 2: V(Z) against eq. (11)
  "$BIN/sphpost" block "$dir/run" -o "$dir/block.csv" --mass 38.2 > "$dir/block_summary.txt"
  Vrms=$(grep -oE 'eq\. \(11\) = [0-9.naninf]+' "$dir/block_summary.txt" | awk '{ print $4 }')
  # Fig. 1e: the profile when the crest has passed x = 1.6 m, against eq. (9) with the frame's own
  # amplitude and crest position, over |x - crest| <= 3 / k (sech^2 > 0.01), RMS / A
  row=$(awk -F, 'NR > 1 && $2 >= 1.6 && $4 > 0.05 { print $1, $2, $3; exit }' "$dir/wave.csv" 2> /dev/null || true)
  if [ -n "$row" ]; then
    read -r tc xc A <<< "$row"
    level=$(awk -F, 'NR == 2 { print $7 }' "$dir/wave_summary.csv")
    f=$(awk -v t="$tc" 'BEGIN { printf "%06d", t / 0.02 + 0.5 }')
    "$BIN/sphpost" surface "$dir/run/frames/frame_$f.h5" -o "$dir/profile.csv" --x-min 0.5 --x-max 3.0 --step 0.005 "${y[@]}"
    prof=$(awk -F, -v xc="$xc" -v A="$A" -v l="$level" 'BEGIN { d = 0.21; k = sqrt(3 * A / (4 * d ^ 3)) }
      NR > 1 && ($1 - xc) ^ 2 <= (3 / k) ^ 2 { s = 1 / (exp(k * ($1 - xc)) + exp(-k * ($1 - xc))); e = $2 - l - 4 * A * s * s
        q += e * e; n++ } END { if (n) printf "%.4f", sqrt(q / n) / A; else print "nan" }' "$dir/profile.csv")
  fi
  # noise of the fluid force on the block (bodies.csv), from release to its stop
  col=$([ $dim = 2 ] && echo 8 || echo 11); scol=$([ $dim = 2 ] && echo 9 || echo 12)
  tstop=$(awk -F, -v s="$scol" 'NR > 1 && $s == 1 { print $1; exit }' "$dir/run/bodies.csv")
  read -r _ _ _ _ bnoise _ < <(awk -F, -v c="$col" -v w=0.02 -v t0=0 -v t1="${tstop:-1e30}" -f pipelines/houses/force_peak.awk "$dir/run/bodies.csv")
fi
if [ $status = ok ] && [ $kind = house ]; then
  read -r fpeak _ fraw _ fnoise frise < <(awk -F, -v c=2 -v w=0.02 -f pipelines/houses/force_peak.awk "$dir/run/monitors/front_wall.csv")
  # the uplift on the roof, and how long after the horizontal force it rises (issue 21.7: paper ~0.1 s)
  read -r rpeak _ _ _ rnoise rrise < <(awk -F, -v c=4 -v w=0.02 -f pipelines/houses/force_peak.awk "$dir/run/monitors/roof.csv")
  lag=$(awk -v a="$frise" -v b="$rrise" 'BEGIN { printf "%.4f", b - a }')
fi
[ "${CONV_KEEP_FRAMES:-0}" = 1 ] || rm -rf "$dir/run/frames"

echo "$name,$cas,$variant,$dim,$h,$particles,$fluid,$dsteps,$steps,$wall,$cpu,$mem,$est_particles,$est_steps,$est_mem,$est_wall,$Ad,$Ad_paper,$Ad_eq12,$Vrms,$prof,$bnoise,$fpeak,$fraw,$fnoise,$rpeak,$rnoise,$lag,$status" > "$dir/row.csv"
cat "$dir/row.csv"
