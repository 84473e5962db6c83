# Impulse of a force history: the integral of column c over time (trapezoids), N s, over the
# whole record or [t0, t1]. A structure whose natural period is longer than the impact feels the
# impulse rather than the peak; it is also what converges first with resolution
# (pipelines/houses/README.md).
# Usage: awk -F, -v c=COLUMN [-v t0=T -v t1=T] -f impulse.awk FILE
NR > 1 && (t0 == "" || $1 + 0 >= t0 + 0) && (t1 == "" || $1 + 0 <= t1 + 0) {
  if (n++) s += 0.5 * ($c + f) * ($1 - t)
  t = $1; f = $c
}
END { printf "%.6g\n", s }
