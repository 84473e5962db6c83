# Goda & Suzuki (1976) two-gauge separation of incident and reflected regular waves. Input: two
# gauge records (time_s,eta_m), the first at x1, the second at x2; the Fourier coefficient of
# each at omega = 2 pi / T over [t1, t2] (whole periods), Z = a - i b for eta = a cos wt + b sin wt;
# with eta = Re[(A_I e^{-ikx} + A_R e^{ikx}) e^{iwt}]:
#   A_I = (Z1 e^{ik x2} - Z2 e^{ik x1}) / (2i sin k(x2 - x1)), A_R = -(Z1 e^{-ik x2} - Z2 e^{-ik x1}) / (2i sin k(x2 - x1)).
# Prints: H_I = 2|A_I|, H_R = 2|A_R|, K_r = |A_R| / |A_I|, and each gauge's mean crest-to-trough
# height 2 |Z| (incident and reflected together). Variables: T, k, x1, x2, t1, t2.
BEGIN { FS = ","; w = 2 * atan2(0, -1) / T }
FNR == 1 { f++ }
FNR > 1 && $2 != "nan" && $1 >= t1 && $1 < t2 { n[f]++; s[f] += $2; tt[f, n[f]] = $1; ee[f, n[f]] = $2 }
END {
  for (j = 1; j <= 2; j++) {
    m = s[j] / n[j]; a = 0; b = 0
    for (i = 1; i <= n[j]; i++) { a += (ee[j, i] - m) * cos(w * tt[j, i]); b += (ee[j, i] - m) * sin(w * tt[j, i]) }
    zr[j] = 2 * a / n[j]; zi[j] = -2 * b / n[j]
  }
  # P = Z1 e^{ik x2} - Z2 e^{ik x1}; Q = Z1 e^{-ik x2} - Z2 e^{-ik x1}; |A_I| = |P| / (2 |sin|), |A_R| = |Q| / (2 |sin|)
  pr = zr[1] * cos(k * x2) - zi[1] * sin(k * x2) - (zr[2] * cos(k * x1) - zi[2] * sin(k * x1))
  pi_ = zr[1] * sin(k * x2) + zi[1] * cos(k * x2) - (zr[2] * sin(k * x1) + zi[2] * cos(k * x1))
  qr = zr[1] * cos(k * x2) + zi[1] * sin(k * x2) - (zr[2] * cos(k * x1) + zi[2] * sin(k * x1))
  qi = -zr[1] * sin(k * x2) + zi[1] * cos(k * x2) - (-zr[2] * sin(k * x1) + zi[2] * cos(k * x1))
  sn = 2 * sin(k * (x2 - x1)); if (sn < 0) sn = -sn
  AI = sqrt(pr * pr + pi_ * pi_) / sn; AR = sqrt(qr * qr + qi * qi) / sn
  printf "%.5f %.5f %.4f %.5f %.5f\n", 2 * AI, 2 * AR, AR / AI, 2 * sqrt(zr[1]^2 + zi[1]^2), 2 * sqrt(zr[2]^2 + zi[2]^2)
}
