#!/bin/bash
# The wave-maker pipeline's analyses on synthetic records with known answers:
# two_gauge.awk separates a partial standing wave (incident height 0.02 m, reflected 0.006 m) at
# two gauges a quarter wavelength apart; gauge_wave.awk reads a record of eq. (9) itself (height,
# width and shape equal to the theory's; crest time where it was put).
set -euo pipefail
src=$1
wm=$src/pipelines/wavemaker
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
awk -v f1="$tmp/g1.csv" -v f2="$tmp/g2.csv" 'BEGIN { k = 5.2; w = 2 * atan2(0, -1); print "t,eta" > f1; print "t,eta" > f2;
  for (i = 0; i < 2000; i++) { t = i * 0.01;
    printf "%.2f,%.7f\n", t, 0.2 + 0.01 * cos(w * t - k * 1.5) + 0.003 * cos(w * t + k * 1.5 + 0.7) >> f1;
    printf "%.2f,%.7f\n", t, 0.2 + 0.01 * cos(w * t - k * 1.8) + 0.003 * cos(w * t + k * 1.8 + 0.7) >> f2 } }'
read -r HI HR Kr h1 h2 < <(awk -v T=1 -v k=5.2 -v x1=1.5 -v x2=1.8 -v t1=10 -v t2=15 -f "$wm/two_gauge.awk" "$tmp/g1.csv" "$tmp/g2.csv")
awk -v a="$HI" 'BEGIN { exit !(a > 0.0199 && a < 0.0201) }' || fail "incident height $HI, expected 0.02"
awk -v a="$Kr" 'BEGIN { exit !(a > 0.299 && a < 0.301) }' || fail "reflection coefficient $Kr, expected 0.3"
# eq. (9) at x = 1 m, H = 0.06 m, d = 0.2 m, crest at t = 1.5 s, level 0.203 m
awk -v f="$tmp/sol.csv" 'BEGIN { H = 0.06; d = 0.2; k = sqrt(3 * H / (4 * d^3)); c = sqrt(9.8 * (d + H)); print "t,eta" > f;
  for (i = 0; i < 400; i++) { t = i * 0.01; x = k * c * (t - 1.5); printf "%.2f,%.7f\n", t, 0.203 + H * 4 / (exp(x) + exp(-x))^2 >> f } }'
read -r level A tc fw fwt rh ra tail < <(awk -v H=0.06 -v d=0.2 -v g=9.8 -v t_still=0.3 -f "$wm/gauge_wave.awk" "$tmp/sol.csv")
awk -v a="$level" 'BEGIN { exit !(a > 0.2029 && a < 0.2032) }' || fail "still level $level, expected 0.203"
awk -v a="$A" 'BEGIN { exit !(a > 0.0598 && a < 0.0601) }' || fail "height $A, expected 0.06"
awk -v a="$tc" 'BEGIN { exit !(a > 1.495 && a < 1.505) }' || fail "crest time $tc, expected 1.5"
awk -v a="$fw" -v b="$fwt" 'BEGIN { exit !(a / b > 0.97 && a / b < 1.03) }' || fail "width $fw, eq. 9 $fwt"
awk -v a="$rh" 'BEGIN { exit !(a < 0.01) }' || fail "shape RMS / H $rh, expected about 0"
# paddle_power.awk: a piston pushing with F = -10 cos(wt) N/m at V = 0.05 cos(wt) m/s puts in 0.25 W/m on
# average; a flap with M = -20 cos(wt) N m/m at omega = 0.1 cos(wt) rad/s 1 W/m (the mean of -F.V, -M omega)
awk -v f1="$tmp/piston.csv" -v f2="$tmp/flap.csv" 'BEGIN { w = 2 * atan2(0, -1);
  print "time_s,body,pos_x,pos_y,vel_x,vel_y,force_x,force_y,stopped" > f1
  print "time_s,body,pos_x,pos_y,vel_x,vel_y,force_x,force_y,stopped,angle_rad,omega_rad_s,moment" > f2
  for (i = 0; i <= 20000; i++) { t = i * 0.001; c = cos(w * t);
    printf "%.3f,paddle,0,0,%.9f,0,%.9f,0,0\n", t, 0.05 * c, -10 * c >> f1;
    printf "%.3f,paddle,0,0,0,0,-150,0,0,0,%.9f,%.9f\n", t, 0.1 * c, -20 * c >> f2 } }'
read -r Pp rp < <(awk -v t1=5 -v t2=15 -v H=0.02 -v k=5.186 -v d=0.2 -v T=1 -f "$wm/paddle_power.awk" "$tmp/piston.csv")
read -r Pf rf < <(awk -v t1=5 -v t2=15 -v H=0.02 -v k=5.186 -v d=0.2 -v T=1 -f "$wm/paddle_power.awk" "$tmp/flap.csv")
awk -v a="$Pp" 'BEGIN { exit !(a > 0.2495 && a < 0.2505) }' || fail "piston power $Pp, expected 0.25"
awk -v a="$Pf" 'BEGIN { exit !(a > 0.998 && a < 1.002) }' || fail "flap power $Pf, expected 1"
# E c_g of H = 0.02 m, T = 1 s, d = 0.2 m: 0.49 J/m^2 * 0.927 m/s = 0.454 W/m
awk -v a="$Pp" -v r="$rp" 'BEGIN { exit !(a / r > 0.452 && a / r < 0.456) }' || fail "energy flux $Pp / $rp, expected 0.454"
# slosh_peak.awk: a decaying 1.1 Hz oscillation with a weaker 1.75 Hz one about 0.203 m
awk -v f="$tmp/slosh.csv" 'BEGIN { pi = atan2(0, -1); print "time_s,eta_m" > f;
  for (i = 0; i < 2400; i++) { t = i * 0.005;
    printf "%.3f,%.7f\n", t, 0.203 + 0.006 * exp(-0.05 * t) * cos(2 * pi * 1.1 * t) + 0.002 * sin(2 * pi * 1.75 * t) >> f } }'
read -r fs level_s < <(awk -v t1=1 -v t2=12 -v f1=0.5 -v f2=2 -v df=0.001 -f "$wm/slosh_peak.awk" "$tmp/slosh.csv")
awk -v a="$fs" 'BEGIN { exit !(a > 1.095 && a < 1.105) }' || fail "sloshing frequency $fs, expected 1.1 (0.5 %)"
awk -v a="$level_s" 'BEGIN { exit !(a > 0.2029 && a < 0.2031) }' || fail "sloshing level $level_s, expected 0.203"
echo "wavemaker analyses: two-gauge H_I $HI K_r $Kr; gauge A $A t_c $tc width $fw / $fwt shape $rh; paddle power $Pp, $Pf W/m; sloshing $fs Hz"
