# The mean power a paddle puts into the fluid over t1 <= t < t2, from sphrun's bodies.csv: -F.V
# (force_x * vel_x of a piston) or, for a turning body (columns omega_rad_s, moment), -M omega.
# Prints the power (W/m in 2D) and its ratio to the linear energy flux E c_g = rho g H^2 / 8 * n c
# of the target wave (k: the linear wave number, d the depth, T the period; rho = 1000, g = 9.8).
# Usage: awk -v t1=.. -v t2=.. -v H=.. -v k=.. -v d=.. -v T=.. -f paddle_power.awk bodies.csv
BEGIN { FS = "," }
NR == 1 {
  for (i = 1; i <= NF; i++) col[$i] = i
  turning = ("moment" in col)
  next
}
{
  t = $1
  p = turning ? -$(col["moment"]) * $(col["omega_rad_s"]) : -$(col["force_x"]) * $(col["vel_x"])
  if (have && t >= t1 && t < t2) work += p * (t - tp)
  tp = t; have = 1
}
END {
  pi = atan2(0, -1); w = 2 * pi / T; c = w / k
  n = 0.5 * (1 + 2 * k * d / ((exp(2 * k * d) - exp(-2 * k * d)) / 2))
  flux = 1000 * 9.8 * H * H / 8 * n * c
  P = work / (t2 - t1)
  printf "%.4f %.3f\n", P, P / flux
}
